"""Studies: closed forms against the OCPs (validate), parameter sweeps, the guaranteed region
and its convergence study, and the benchmark against OMPL."""
