"""Output paths checked before any work: ``--out DIR`` and ``--plot FILE``.

Every subcommand that writes checks its output paths right after parsing, before the
parameters' heavy imports and any computation, so a bad path costs well under a second and
never a finished run. A failure raises :class:`~experiments.commands.args.UsageError` naming
the option (one line, exit status 2). The checks create nothing: writability is tried with a
temporary file in the nearest existing folder (not guessed from permission bits, which root
passes everywhere), and that file is removed at once. A missing ``--out`` folder is created
later, when the first file is written (the options' help says so); a ``--plot`` file's folder
must exist.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from experiments.commands import heavy
from experiments.commands.args import UsageError

__all__ = ["add_plot_option", "check_out_dir", "check_out_file", "check_plot_file",
           "check_table_file", "image_formats"]


def _nearest_existing(path: Path) -> Path:
    """``path`` or its nearest ancestor that exists (the current folder at the top)."""
    p = path
    while not p.exists():
        if p.parent == p:
            break
        p = p.parent
    return p


def _not_blank(option: str, text: str) -> None:
    """An empty or blank path is refused (``Path("")`` would be the working folder)."""
    if not text.strip():
        raise UsageError(f"{option}: the path is empty")


def _try_write(option: str, text: str, folder: Path) -> None:
    """A file can be made in ``folder`` (tried; the temporary file is removed)."""
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise UsageError(
            f"{option} {text}: cannot write in {folder} ({exc.strerror})") from None


def check_out_dir(option: str, text: str) -> Path:
    """``text`` as an output folder: an existing folder, or one that can be created.

    Nothing is created here; the command makes the folder when it writes its first file.

    Parameters
    ----------
    option : str
        The option's name, for the error message (e.g. ``"--out"``).
    text : str
        The folder as given.

    Returns
    -------
    Path
        The folder.
    """
    _not_blank(option, text)
    out = Path(text)
    if out.exists() and not out.is_dir():
        raise UsageError(f"{option} {text}: exists and is not a folder")
    base = _nearest_existing(out.absolute())
    if not base.is_dir():
        raise UsageError(f"{option} {text}: {base} is a file, so the folder cannot be made")
    _try_write(option, text, base)
    return out


def image_formats() -> dict[str, str]:
    """The image file extensions matplotlib can write (no dot) and their descriptions.

    Returns
    -------
    dict of str to str
        ``FigureCanvasBase.get_supported_filetypes()``.
    """
    return dict(heavy.backend_bases.FigureCanvasBase.get_supported_filetypes())


def check_out_file(option: str, text: str) -> Path:
    """``text`` as an output file: not a folder, in an existing folder where a file can be made.

    Parameters
    ----------
    option : str
        The option's name, for the error message (e.g. ``"--json"``).
    text : str
        The file as given.

    Returns
    -------
    Path
        The file.
    """
    _not_blank(option, text)
    path = Path(text)
    if path.is_dir():
        raise UsageError(f"{option} {text}: is a folder, expected a file")
    folder = path.absolute().parent
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raise UsageError(f"{option} {text}: the folder {folder} {what}")
    _try_write(option, text, folder)
    return path


def check_plot_file(option: str, text: str) -> Path:
    """``text`` as a figure file: a supported image extension (:func:`image_formats`), and
    :func:`check_out_file`.

    Parameters
    ----------
    option : str
        The option's name, for the error message (e.g. ``"--plot"``).
    text : str
        The file as given.

    Returns
    -------
    Path
        The file.
    """
    _not_blank(option, text)
    path = Path(text)
    formats = image_formats()
    ext = path.suffix[1:].lower()
    if ext not in formats:
        got = f"{path.suffix!r} is not an image format matplotlib writes" if ext else "no extension"
        raise UsageError(f"{option} {text}: {got}; use one of ."
                         + ", .".join(sorted(formats)))
    return check_out_file(option, text)


def check_table_file(option: str, text: str) -> Path:
    """``text`` as a raw-data table: ``.csv`` or ``.parquet`` (with pyarrow), and
    :func:`check_out_file`.

    Parameters
    ----------
    option : str
        The option's name, for the error message (e.g. ``"--out"``).
    text : str
        The file as given.

    Returns
    -------
    Path
        The file.
    """
    _not_blank(option, text)
    try:
        heavy.tables.table_format(text)
    except ValueError as exc:
        raise UsageError(f"{option} {exc}") from None
    return check_out_file(option, text)


def add_plot_option(p, drawn: str) -> None:
    """Declare ``--plot FILE``: also draw ``drawn`` to FILE (checked by
    :func:`check_plot_file`).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    drawn : str
        What ``--plot`` draws, for the help (e.g. ``"the trajectories"``).
    """
    p.add_argument("--plot", metavar="FILE", default=None,
                   help=f"also draw {drawn} to FILE, format from its extension (.png, .pdf, "
                   "...; its folder must exist) (default: no figure)")
