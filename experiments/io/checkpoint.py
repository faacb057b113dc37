"""Finished units of work kept on disk, so that an interrupted run's rerun reuses them.

One rule for every resumable command (``sweep``, ``validate``, ``capture-study``,
``guaranteed``, ``analyze --reading all``): a :class:`Checkpoint` is a folder with

- ``checkpoint.manifest``: the command, its inputs (JSON) and the toolkit version; a rerun
  whose inputs differ is refused (:class:`CheckpointMismatch`, one line) instead of mixing
  two runs;
- ``<key>.json`` per finished unit (a grid point, a case, an eps row, a stage), written
  atomically, holding the unit's value (:mod:`experiments.io.records`), the digest of the
  inputs and version it belongs to, and a SHA-256 of its content; ``<key>.npz`` beside it
  when the value has arrays (``numpy.load`` without pickle).

A unit is reused only when all of that checks out (and the caller's own ``check`` of the
value, e.g. its schema and finite numbers); any other unit is reported through ``warn``
(one line) and computed again. The folder is given by the command (``--out``) or is
:func:`partial_folder`, under the user's state directory, named after the command and the
digest of its inputs; a finished run removes it (:meth:`Checkpoint.discard`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from experiments.io.files import atomic_write, write_text
from experiments.io.provenance import toolkit_version
from experiments.io.records import BadRecord, NotStorable, arrays_digest, decode, encode

__all__ = ["FORMAT", "MAX_ARRAYS_BYTES", "MAX_UNIT_BYTES", "MISSING", "STATE_ENV", "Checkpoint",
           "CheckpointMismatch", "NotStorable", "inputs_digest", "kept_or_computed",
           "partial_folder", "state_dir"]

FORMAT = "dubins-defense checkpoint 1"
"""The format tag of the manifest and of every unit file."""
MAX_UNIT_BYTES = 64 * 2**20
"""Largest unit file read back (bytes); a larger one is not reused."""
MAX_ARRAYS_BYTES = 4 * 2**30
"""Largest ``.npz`` of a unit read back (bytes)."""
STATE_ENV = "DUBINS_DEFENSE_STATE"
"""Environment variable naming the state directory (default ``$XDG_STATE_HOME`` or
``~/.local/state``, then ``dubins-defense``)."""
MANIFEST = "checkpoint.manifest"
_KEY = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.=+-]{0,127}")


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"


MISSING = _Missing()
"""What :meth:`Checkpoint.load` returns for a unit that is not (usably) kept."""


class CheckpointMismatch(ValueError):
    """The folder holds the finished work of a run with other inputs (one line)."""


def _canonical(obj: Any) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


def inputs_digest(command: str, inputs: Mapping[str, Any], version: str | None = None) -> str:
    """SHA-256 of a command's name, its inputs (JSON-ready) and the toolkit version.

    Parameters
    ----------
    command : str
        The subcommand.
    inputs : mapping
        Everything the units' values depend on, JSON-ready.
    version : str, optional
        Default: :func:`~experiments.io.provenance.toolkit_version`.

    Returns
    -------
    str
        64 hex digits.
    """
    version = toolkit_version() if version is None else version
    return hashlib.sha256(_canonical([command, dict(inputs), version])).hexdigest()


def state_dir() -> Path:
    """The toolkit's state directory (:data:`STATE_ENV`, else the XDG one).

    Returns
    -------
    Path
    """
    own = os.environ.get(STATE_ENV)
    if own:
        return Path(own)
    base = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(base) / "dubins-defense"


def partial_folder(command: str, inputs: Mapping[str, Any]) -> Path:
    """Where a command without an output folder keeps its finished units.

    Parameters
    ----------
    command : str
        The subcommand.
    inputs : mapping
        Its inputs (as for :func:`inputs_digest`).

    Returns
    -------
    Path
        ``<state dir>/partial/<command>-<16 hex digits of the inputs' digest>``.
    """
    return state_dir() / "partial" / f"{command}-{inputs_digest(command, inputs)[:16]}"


class Checkpoint:
    """The finished units of one run's work in ``folder`` (module docstring).

    Parameters
    ----------
    folder : str or Path
        The folder (created with the first unit).
    command : str
        The subcommand (recorded; part of the digest).
    inputs : mapping
        Everything the units depend on (JSON-ready): parameters, seed, options.
    warn : callable, optional
        Called with one line for each unit that is kept but not usable (default: nothing).
    """

    def __init__(self, folder: str | Path, command: str, inputs: Mapping[str, Any],
                 warn: Callable[[str], object] | None = None) -> None:
        self.folder = Path(folder)
        self.command = command
        self.inputs = json.loads(_canonical(dict(inputs)))
        self.version = toolkit_version()
        self.digest = inputs_digest(command, self.inputs, self.version)
        self.warn = warn or (lambda line: None)
        self.manifest_written = False
        self.reused = 0
        self.unstorable: set[str] = set()

    # ------------------------------------------------------------------ the folder

    def check_inputs(self) -> int:
        """Refuse a folder that holds another run's units; count the units kept.

        Returns
        -------
        int
            Unit files in the folder (before verification).

        Raises
        ------
        CheckpointMismatch
            The manifest names other inputs (same toolkit version); units of another
            version are dropped with a warning instead.
        """
        path = self.folder / MANIFEST
        if not path.is_file():
            return len(self.keys())
        try:
            old = json.loads(path.read_text(encoding="utf-8")) if path.stat().st_size < 2**20 \
                else None
        except (OSError, ValueError):
            old = None
        if not isinstance(old, dict) or old.get("format") != FORMAT:
            self.warn(f"{path}: not a checkpoint manifest of this toolkit; its units are "
                      "computed again")
            return 0
        if old.get("digest") == self.digest:
            self.manifest_written = True
            return len(self.keys())
        if old.get("version") != self.version:
            self.warn(f"{self.folder}: kept by version {old.get('version')} of the toolkit, "
                      f"this is {self.version}; its units are computed again")
            return 0
        raise CheckpointMismatch(
            f"{self.folder} holds the unfinished {old.get('command')} run of other inputs "
            f"({_differences(old.get('inputs'), self.inputs)})")

    def keys(self) -> list[str]:
        """The keys of the unit files present (not yet verified), sorted."""
        try:
            names = [p.name for p in self.folder.iterdir()]
        except OSError:
            return []
        return sorted(n[:-5] for n in names if n.endswith(".json") and not n.startswith("."))

    def discard(self) -> None:
        """Remove the folder and everything in it (the run finished)."""
        shutil.rmtree(self.folder, ignore_errors=True)

    # ------------------------------------------------------------------ units

    def save(self, key: str, value: Any) -> None:
        """Keep ``value`` as unit ``key`` (atomically: the file is whole or absent).

        Parameters
        ----------
        key : str
            Letters, digits and ``_.=+-``, at most 128 characters.
        value : object
            What :func:`~experiments.io.records.encode` stores.

        Raises
        ------
        NotStorable
            The value holds something the records cannot store.
        """
        _check_key(key)
        data, arrays = encode(value)
        if not self.manifest_written:
            write_text(self.folder / MANIFEST, json.dumps({
                "format": FORMAT, "command": self.command, "version": self.version,
                "digest": self.digest, "inputs": self.inputs}, indent=1) + "\n")
            self.manifest_written = True
        npz = self.folder / f"{key}.npz"
        if arrays:
            atomic_write(npz, lambda tmp: np.savez(tmp, *arrays))
        else:
            npz.unlink(missing_ok=True)
        record = {"format": FORMAT, "command": self.command, "key": key,
                  "inputs_digest": self.digest, "version": self.version,
                  "arrays": len(arrays), "digest": self._content_digest(key, data, arrays),
                  "value": data}
        write_text(self.folder / f"{key}.json", json.dumps(record, allow_nan=False) + "\n")

    def unit(self, key: str, compute: Callable[[], Any],
             check: Callable[[Any], str | None] | None = None) -> Any:
        """Unit ``key``: reused when kept and verified (counted in ``reused``), else computed
        and kept. A value the records cannot store is returned unkept (one warning).

        Parameters
        ----------
        key : str
            The unit's key.
        compute : callable
            ``compute()`` returns the unit's value.
        check : callable, optional
            As for :meth:`load`.

        Returns
        -------
        object
            The unit's value.
        """
        value = self.load(key, check)
        if value is not MISSING:
            self.reused += 1
            return value
        value = compute()
        try:
            self.save(key, value)
        except NotStorable as exc:
            self.unstorable.add(key)
            self.warn(f"{key} is not kept for a rerun ({exc})")
        return value

    def load(self, key: str, check: Callable[[Any], str | None] | None = None) -> Any:
        """Unit ``key`` if it is kept and verified, else :data:`MISSING` (a kept but unusable
        unit is reported through ``warn``).

        Parameters
        ----------
        key : str
            The unit's key.
        check : callable, optional
            ``check(value)`` returns None for a usable value, else the reason (one line).

        Returns
        -------
        object
            The value, or :data:`MISSING`.
        """
        _check_key(key)
        path = self.folder / f"{key}.json"
        try:
            size = path.stat().st_size
        except OSError:
            return MISSING
        try:
            if size > MAX_UNIT_BYTES:
                raise BadRecord(f"{size} bytes, more than the {MAX_UNIT_BYTES} read back")
            value = self._read(key, path)
            reason = None if check is None else check(value)
            if reason:
                raise BadRecord(reason)
        except (BadRecord, OSError, ValueError) as exc:
            self.warn(f"{path}: not reused ({' '.join(str(exc).split())}); computed again")
            return MISSING
        return value

    def _read(self, key: str, path: Path) -> Any:
        rec = json.loads(path.read_text(encoding="utf-8"))
        if not isinstance(rec, dict):
            raise BadRecord(f"holds a {type(rec).__name__}, not a unit record")
        for name, want in (("format", FORMAT), ("key", key), ("version", self.version),
                           ("inputs_digest", self.digest)):
            if rec.get(name) != want:
                raise BadRecord(f"its {name} is {rec.get(name)!r}, not {want!r}")
        n = rec.get("arrays")
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise BadRecord("bad array count")
        arrays = self._arrays(key, n)
        if rec.get("digest") != self._content_digest(key, rec.get("value"), arrays):
            raise BadRecord("its content does not match its digest (edited or damaged)")
        return decode(rec.get("value"), arrays)

    def _arrays(self, key: str, n: int) -> list[np.ndarray]:
        if n == 0:
            return []
        npz = self.folder / f"{key}.npz"
        if npz.stat().st_size > MAX_ARRAYS_BYTES:
            raise BadRecord(f"{npz.name} is larger than {MAX_ARRAYS_BYTES} bytes")
        with np.load(npz, allow_pickle=False) as z:
            names = [f"arr_{i}" for i in range(n)]
            if sorted(z.files) != sorted(names):
                raise BadRecord(f"{npz.name} holds other arrays")
            return [z[name] for name in names]

    def _content_digest(self, key: str, data: Any, arrays: list[np.ndarray]) -> str:
        h = hashlib.sha256(_canonical([self.digest, self.version, key, data]))
        h.update(arrays_digest(arrays).encode())
        return h.hexdigest()


def kept_or_computed(store: Checkpoint | None, key: str, compute: Callable[[], Any],
                     check: Callable[[Any], str | None] | None = None) -> Any:
    """``store.unit(key, compute, check)``, or ``compute()`` when there is no store.

    Parameters
    ----------
    store : Checkpoint or None
        Where finished units are kept (None: nothing is kept).
    key : str
        The unit's key.
    compute : callable
        ``compute()`` returns the unit's value.
    check : callable, optional
        As for :meth:`Checkpoint.load`.

    Returns
    -------
    object
        The unit's value.
    """
    return compute() if store is None else store.unit(key, compute, check)


def _check_key(key: str) -> None:
    if not isinstance(key, str) or not _KEY.fullmatch(key):
        raise ValueError(f"checkpoint key {key!r}: letters, digits and _.=+- only")


def _differences(old: Any, new: dict) -> str:
    """The inputs that differ, as ``name kept -> given`` (or the two in full)."""
    if not isinstance(old, dict):
        return "unreadable inputs"
    diff = [f"{k} {_short(old.get(k))} there, {_short(new.get(k))} now"
            for k in sorted(set(old) | set(new)) if old.get(k) != new.get(k)]
    return "; ".join(diff[:4]) + ("; ..." if len(diff) > 4 else "")


def _short(v: Any) -> str:
    text = json.dumps(v, sort_keys=True)
    return text if len(text) <= 60 else text[:57] + "..."

