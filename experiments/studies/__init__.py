"""Studies: closed forms against the OCPs (validate), parameter sweeps, the guaranteed region
and its convergence study, the benchmark against OMPL, the paper's figures (figures:
computes each figure's inputs and has paper_figures draw them), and the capture-radius study
(capture_study)."""
