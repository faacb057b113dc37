"""Where the studies touch the machine: files, worker processes, progress, finished work.

- :mod:`~experiments.io.files`: atomic output files (whole or absent), write errors in one
  line (:class:`WriteError`), a lock on an output folder;
- :mod:`~experiments.io.workers`: worker processes started fresh, ended with their driver;
- :mod:`~experiments.io.progress`: a progress bar that counts what it says, a stage spinner;
- :mod:`~experiments.io.records`: results as JSON and arrays (the storage format);
- :mod:`~experiments.io.checkpoint`: finished units kept for a rerun (one resume rule);
- :mod:`~experiments.io.provenance`: version, command line, parameters, seed, UTC time;
- :mod:`~experiments.io.tables`: raw data (trajectories, per-trial outcomes) as CSV or
  Parquet.

These formats are independent of how results are presented (:mod:`experiments.present`).
The names are re-exported lazily, so that the command line can import the light modules
(provenance, files) without numpy's or tqdm's start-up cost.
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "experiments.io.checkpoint": ("MISSING", "Checkpoint", "CheckpointMismatch", "NotStorable",
                                  "kept_or_computed", "partial_folder"),
    "experiments.io.files": ("FolderBusy", "FolderLock", "WriteError", "atomic_write",
                             "read_regular_file", "save_figure", "write_json", "write_text"),
    "experiments.io.progress": ("StageSpinner", "progress_bar"),
    # not provenance(): the package attribute of that name is the submodule
    "experiments.io.provenance": ("toolkit_version", "utc_now"),
    "experiments.io.tables": ("table_format", "write_columns"),
    "experiments.io.workers": ("default_workers", "end_with_parent", "process_pool",
                               "run_jobs", "stop_workers"),
})
