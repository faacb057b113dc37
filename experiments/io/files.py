"""Output files that appear whole or not at all, write errors said in one line, and a lock.

- :func:`atomic_write`: ``write(tmp)`` then a rename, so a run that fails part-way (a full
  disk, Ctrl-C, a crash) leaves no partial file; any ``OSError`` on the way becomes a
  :class:`WriteError` naming the path and the errno (the CLI prints it on one line and exits
  with status 3);
- :func:`write_text`, :func:`write_json` and :func:`save_figure` on top of it;
- :func:`read_regular_file`: an input file read within bounds (regular files only, a size
  limit, a timeout), so that ``/dev/zero`` or a FIFO cannot exhaust or block a command;
- :class:`FolderLock`: an exclusive ``flock`` on ``DIR/run.lock`` for the lifetime of a run, so
  that a second run into the same output folder is refused instead of mixing the two (the
  kernel releases it when the process ends, also on ``kill -9``).
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import stat
import tempfile
import threading
from collections.abc import Callable
from pathlib import Path

__all__ = ["READ_TIMEOUT", "FolderBusy", "FolderLock", "WriteError", "atomic_write",
           "read_regular_file", "save_figure", "write_json", "write_text"]


class WriteError(OSError):
    """A file could not be written (full disk, permissions, ...): ``str()`` is one line with
    the path and the errno; nothing was left half-written.

    Parameters
    ----------
    path : Path
        The file that could not be written.
    exc : OSError
        The error the system gave (its ``errno`` is kept).
    """

    def __init__(self, path: Path, exc: OSError) -> None:
        code = errno.errorcode.get(exc.errno, str(exc.errno)) if exc.errno else "?"
        reason = exc.strerror or str(exc) or type(exc).__name__
        super().__init__(exc.errno, f"cannot write {path}: [{code}] {reason}")
        self.path = path

    def __str__(self) -> str:
        return self.strerror


def atomic_write(path: str | Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp_path)`` and move the result to ``path`` (same suffix kept).

    The folder is created if needed; on any error the temporary file is removed, and an
    ``OSError`` is raised again as :class:`WriteError` (path and errno, one line).

    Parameters
    ----------
    path : str or Path
        The file to write.
    write : callable
        ``write(tmp_path)`` writes the whole file at ``tmp_path`` (its return value is
        ignored).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    tmp_path = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix,
                                   dir=path.parent)
        os.close(fd)
        tmp_path = Path(tmp)
        write(tmp_path)
        # mkstemp creates the file 0600; give it the usual permissions (0666 less umask)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_path, 0o666 & ~umask)
        os.replace(tmp_path, path)
    except BaseException as exc:
        if tmp_path is not None:
            try:
                tmp_path.unlink(missing_ok=True)
            except OSError:
                pass  # the file system refuses even that: nothing more can be done
        if isinstance(exc, OSError) and not isinstance(exc, WriteError):
            raise WriteError(path, exc) from None
        raise
    return path


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) atomically to ``path`` (:func:`atomic_write`).

    Parameters
    ----------
    path : str or Path
        The file.
    text : str
        Its whole content.

    Returns
    -------
    Path
        ``path``.
    """
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def write_json(path: str | Path, obj: object, indent: int | None = 1) -> Path:
    """Write ``obj`` as JSON atomically (NaN and infinities refused, keys in their order).

    Parameters
    ----------
    path : str or Path
        The file.
    obj : object
        JSON-serializable data.
    indent : int or None
        JSON indentation.

    Returns
    -------
    Path
        ``path``.
    """
    return write_text(path, json.dumps(obj, indent=indent, allow_nan=False) + "\n")


def save_figure(fig, path: str | Path, **savefig_kw) -> Path:
    """Write a matplotlib figure atomically (format from the suffix of ``path``).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        The output file (.png, .pdf, ...).
    **savefig_kw
        Passed to ``fig.savefig`` (e.g. ``dpi``).

    Returns
    -------
    Path
        ``path``.
    """
    return atomic_write(path, lambda tmp: fig.savefig(tmp, **savefig_kw))


READ_TIMEOUT = 10.0
"""Seconds an input file may take to open and read (a stalled network mount) (s)."""


def read_regular_file(path: str | Path, limit: int, option: str,
                      timeout: float = READ_TIMEOUT) -> bytes:
    """The bytes of an input file: a regular file (no FIFO, device or folder) of at most
    ``limit`` bytes, opened and read within ``timeout`` seconds.

    Parameters
    ----------
    path : str or Path
        The file, as given.
    limit : int
        Largest size read (bytes).
    option : str
        The option that named it, for the messages (e.g. ``"--params"``).
    timeout : float
        Seconds to wait for the open and the read (s).

    Returns
    -------
    bytes
        Its content.

    Raises
    ------
    ValueError
        One line naming ``option`` and the fault.
    """
    if not str(path).strip():
        raise ValueError(f"{option}: the file name is empty")
    box: dict = {}

    def read() -> None:
        try:
            box["data"] = _read_regular(str(path), limit, option)
        except ValueError as exc:
            box["error"] = exc

    reader = threading.Thread(target=read, daemon=True, name="input-reader")
    reader.start()
    reader.join(timeout)
    if reader.is_alive():  # the thread stays blocked; as a daemon it does not hold the exit
        raise ValueError(f"{option}: reading {path} took more than {timeout:g} s")
    if "error" in box:
        raise box["error"]
    return box["data"]


def _read_regular(path: str, limit: int, option: str) -> bytes:
    try:  # O_NONBLOCK: opening a FIFO does not wait for a writer
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise ValueError(f"{option}: cannot read {path}: {exc.strerror}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = ("a folder" if stat.S_ISDIR(st.st_mode) else "a FIFO"
                    if stat.S_ISFIFO(st.st_mode) else "a device" if stat.S_ISCHR(st.st_mode)
                    or stat.S_ISBLK(st.st_mode) else "not a regular file")
            raise ValueError(f"{option}: {path} is {kind}; give a regular file")
        if st.st_size > limit:
            raise ValueError(f"{option}: {path} has {st.st_size} bytes, more than the "
                             f"{limit} read")
        chunks, size = [], 0
        while size <= limit:  # the file may grow while it is read
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        raise ValueError(f"{option}: cannot read {path}: {exc.strerror}") from None
    finally:
        os.close(fd)
    return b"".join(chunks)


class FolderBusy(ValueError):
    """Another running process holds the folder's lock (``str()``: one line saying so)."""


class FolderLock:
    """An exclusive lock on an output folder, held from ``acquire()`` to ``release()``
    (or the end of a ``with`` block, or of the process).

    Parameters
    ----------
    folder : str or Path
        The folder (created if missing); the lock is the file ``run.lock`` in it, which
        records the holder's process id.
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self.fd: int | None = None

    def acquire(self) -> FolderLock:
        """Take the lock, or raise :class:`FolderBusy` at once if another process holds it.

        Returns
        -------
        FolderLock
            ``self``.
        """
        path = self.folder / "run.lock"
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise WriteError(path, exc) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            os.close(fd)
            raise FolderBusy(f"another run (process {holder}) is writing into {self.folder}; "
                             "wait for it to end, or give another folder") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        """Give the lock back (``run.lock`` stays: removing it would let two runs each lock
        a file of that name)."""
        if self.fd is not None:
            os.close(self.fd)  # closing the descriptor releases the flock
            self.fd = None

    def __enter__(self) -> FolderLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()
