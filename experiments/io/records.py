"""Result values as JSON and arrays, and back: the storage format of finished work.

:func:`encode` turns a result (frozen dataclasses of the toolkit, numbers, strings, tuples,
lists, dicts, numpy arrays) into JSON-ready data plus a list of arrays; :func:`decode`
rebuilds the value. Plain JSON data (a dict of str keys, lists, finite floats, str, bool,
None) encodes as itself, so a stored record of plain data reads like the data; anything else
is tagged:

- ``{"$float": "nan" | "inf" | "-inf"}``; ``{"$scalar": DTYPE, "value": v}`` a numpy scalar;
- ``{"$tuple": [...]}``; ``{"$dict": [[key, value], ...]}`` a dict whose keys are not all
  plain strings;
- ``{"$array": i}``: the i-th array of the list (numeric or boolean dtypes only);
- ``{"$dataclass": "module:QualName", "fields": {...}}``: an instance of a dataclass defined
  in the toolkit's own packages (:data:`OWN_PACKAGES`), rebuilt by its constructor (so its
  own checks run again), from its ``init`` fields.

Decoding never runs code from the data: it builds only the toolkit's dataclasses, through
their constructors, from data of the kinds above (no pickle). A value outside those kinds
raises :class:`NotStorable` when encoded; malformed data raises :class:`BadRecord` when
decoded.
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib
import math
from typing import Any

import numpy as np

__all__ = ["OWN_PACKAGES", "BadRecord", "NotStorable", "arrays_digest", "decode", "encode"]

OWN_PACKAGES = ("reach", "ocp", "experiments")
"""The packages whose dataclasses :func:`decode` may build."""

_TAGS = ("$float", "$scalar", "$tuple", "$dict", "$array", "$dataclass")


class NotStorable(TypeError):
    """A value that :func:`encode` cannot store (a function, a foreign object, ...)."""


class BadRecord(ValueError):
    """Data that :func:`decode` cannot turn back into a value (edited, truncated, foreign)."""


def encode(value: Any) -> tuple[Any, list[np.ndarray]]:
    """``value`` as JSON-ready data and the arrays it refers to.

    Parameters
    ----------
    value : object
        A result: toolkit dataclasses, numbers, str, tuples, lists, dicts, arrays.

    Returns
    -------
    data : object
        JSON-ready (finite floats only; nothing that ``json.dumps`` refuses).
    arrays : list of ndarray
        The arrays, referred to by index from ``data``.
    """
    arrays: list[np.ndarray] = []
    return _enc(value, arrays, "$"), arrays


def _enc(v: Any, arrays: list[np.ndarray], where: str) -> Any:
    if v is None or isinstance(v, bool | str):
        return v
    if isinstance(v, int) and not isinstance(v, bool):
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else {"$float": repr(v)}
    if isinstance(v, np.generic):
        if v.dtype.kind not in "biuf":
            raise NotStorable(f"{where}: numpy scalar of dtype {v.dtype} is not stored")
        return {"$scalar": v.dtype.str, "value": _enc(v.item(), arrays, where)}
    if isinstance(v, np.ndarray):
        if v.dtype.kind not in "biuf":
            raise NotStorable(f"{where}: array of dtype {v.dtype} is not stored")
        arrays.append(np.ascontiguousarray(v))
        return {"$array": len(arrays) - 1}
    if isinstance(v, tuple) and not hasattr(v, "_fields"):
        return {"$tuple": [_enc(x, arrays, f"{where}[{i}]") for i, x in enumerate(v)]}
    if isinstance(v, list):
        return [_enc(x, arrays, f"{where}[{i}]") for i, x in enumerate(v)]
    if isinstance(v, dict):
        if all(isinstance(k, str) and k not in _TAGS for k in v):
            return {k: _enc(x, arrays, f"{where}.{k}") for k, x in v.items()}
        return {"$dict": [[_enc(k, arrays, f"{where} key"), _enc(x, arrays, f"{where}[{k!r}]")]
                          for k, x in v.items()]}
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        cls = type(v)
        if cls.__module__.split(".")[0] not in OWN_PACKAGES:
            raise NotStorable(f"{where}: {cls.__module__}.{cls.__qualname__} is not a "
                              "dataclass of the toolkit")
        fields = {f.name: _enc(getattr(v, f.name), arrays, f"{where}.{f.name}")
                  for f in dataclasses.fields(v) if f.init}
        return {"$dataclass": f"{cls.__module__}:{cls.__qualname__}", "fields": fields}
    raise NotStorable(f"{where}: a {type(v).__module__}.{type(v).__qualname__} is not stored")


def decode(data: Any, arrays: list[np.ndarray]) -> Any:
    """The value that :func:`encode` stored as ``data`` and ``arrays``.

    Parameters
    ----------
    data : object
        JSON data from :func:`encode`.
    arrays : list of ndarray
        Its arrays, in order.

    Returns
    -------
    object
        The value.
    """
    try:
        return _dec(data, arrays, "$")
    except BadRecord:
        raise
    except (TypeError, ValueError, KeyError, IndexError, AttributeError) as exc:
        raise BadRecord(f"cannot rebuild the value: {type(exc).__name__}: {exc}") from None


def _dec(d: Any, arrays: list[np.ndarray], where: str) -> Any:
    if d is None or isinstance(d, bool | str | int):
        return d
    if isinstance(d, float):
        if not math.isfinite(d):
            raise BadRecord(f"{where}: a non-finite number stored untagged")
        return d
    if isinstance(d, list):
        return [_dec(x, arrays, f"{where}[{i}]") for i, x in enumerate(d)]
    if not isinstance(d, dict):
        raise BadRecord(f"{where}: unexpected {type(d).__name__}")
    tag = next((t for t in _TAGS if t in d), None)
    if tag is None:
        return {k: _dec(x, arrays, f"{where}.{k}") for k, x in d.items()}
    body = d[tag]
    if tag == "$float":
        if body not in ("nan", "inf", "-inf"):
            raise BadRecord(f"{where}: bad $float {body!r}")
        return float(body)
    if tag == "$scalar":
        return np.dtype(body).type(_dec(d["value"], arrays, where))
    if tag == "$tuple":
        return tuple(_dec(x, arrays, f"{where}[{i}]") for i, x in enumerate(_list(body, where)))
    if tag == "$dict":
        return {_dec(k, arrays, where): _dec(x, arrays, where) for k, x in _list(body, where)}
    if tag == "$array":
        if isinstance(body, bool) or not isinstance(body, int) or not 0 <= body < len(arrays):
            raise BadRecord(f"{where}: no array {body!r}")
        return arrays[body]
    return _dataclass(body, d.get("fields"), arrays, where)


def _list(body: Any, where: str) -> list:
    if not isinstance(body, list):
        raise BadRecord(f"{where}: expected a list")
    return body


def _dataclass(name: Any, fields: Any, arrays: list[np.ndarray], where: str) -> Any:
    if not isinstance(name, str) or ":" not in name or not isinstance(fields, dict):
        raise BadRecord(f"{where}: bad $dataclass")
    module, qualname = name.split(":", 1)
    if module.split(".")[0] not in OWN_PACKAGES:
        raise BadRecord(f"{where}: {module} is not a module of the toolkit")
    try:
        cls: Any = importlib.import_module(module)
    except ImportError:
        raise BadRecord(f"{where}: no module {module}") from None
    for part in qualname.split("."):
        cls = getattr(cls, part, None)
    if not (isinstance(cls, type) and dataclasses.is_dataclass(cls)):
        raise BadRecord(f"{where}: {name} is not a dataclass")
    init = {f.name for f in dataclasses.fields(cls) if f.init}
    if set(fields) - init:
        raise BadRecord(f"{where}: {name} has no field(s) {sorted(set(fields) - init)}")
    return cls(**{k: _dec(v, arrays, f"{where}.{k}") for k, v in fields.items()})


def arrays_digest(arrays: list[np.ndarray]) -> str:
    """SHA-256 of the arrays' dtypes, shapes and bytes, in order.

    Parameters
    ----------
    arrays : list of ndarray

    Returns
    -------
    str
        64 hex digits.
    """
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(a.tobytes())
    return h.hexdigest()
