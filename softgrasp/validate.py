"""Input checks shared by the API, the command line and the widgets.

Every check raises :class:`ValueError` with one line of the form
``"<name> must be <allowed range>, got <value>"``, so a caller (the CLI, a
widget) can show it as it is. ``name`` is whatever the caller calls the
parameter: ``radius`` in the API, ``--radius-mm`` on the command line.
"""

from __future__ import annotations

import math

import numpy as np


def fmt(value) -> str:
    """``value`` for an error message, as given: the shortest repr of a number (``100.0000001``,
    not ``100``; ``1e+308``; no trailing ``.0``), a short numpy print for an array, ``repr`` otherwise."""
    arr = np.asarray(value)
    if arr.ndim == 0:
        if not np.issubdtype(arr.dtype, np.number):
            return repr(value)
        text = repr(arr.item())
        return text[:-2] if text.endswith(".0") else text
    return np.array2string(arr, precision=6, separator=", ", threshold=8)


def finite(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array, refusing NaN, infinity and non-numbers."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite number, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {fmt(value)}")
    return arr


def positive(name: str, value) -> np.ndarray:
    """``value > 0`` (elementwise)."""
    arr = finite(name, value)
    if np.any(arr <= 0):
        raise ValueError(f"{name} must be > 0, got {fmt(value)}")
    return arr


def nonnegative(name: str, value) -> np.ndarray:
    """``value >= 0`` (elementwise); a ``-0.0`` comes back as ``0.0`` (so it is not echoed as -0)."""
    arr = finite(name, value)
    if np.any(arr < 0):
        raise ValueError(f"{name} must be >= 0, got {fmt(value)}")
    return arr + 0.0


def in_range(name: str, value, lo: float, hi: float, unit: str = "") -> np.ndarray:
    """``lo <= value <= hi`` (elementwise); ``unit`` is only for the message."""
    arr = finite(name, value)
    if np.any(arr < lo) or np.any(arr > hi):
        u = f" {unit}" if unit else ""
        raise ValueError(f"{name} must be in [{lo:g}, {hi:g}]{u}, got {fmt(value)}")
    return arr


def interval(name: str, lo, hi, lo_allowed: float, hi_allowed: float, unit: str = "") -> tuple[float, float]:
    """A search interval ``LO HI`` inside ``[lo_allowed, hi_allowed]`` with ``LO < HI``."""
    u = f" {unit}" if unit else ""
    pair = finite(name, [lo, hi])
    a, b = float(pair[0]), float(pair[1])
    if a < lo_allowed or b > hi_allowed or not a < b:
        raise ValueError(
            f"{name} must be LO HI with {lo_allowed:g} <= LO < HI <= {hi_allowed:g}{u}, got {fmt(a)} {fmt(b)}"
        )
    return a, b


def integer(name: str, value, lo: int, hi: int | None = None) -> int:
    """A whole number ``lo <= value <= hi`` (``hi=None``: no upper bound)."""
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if not ok and isinstance(value, float) and math.isfinite(value) and value.is_integer():
        ok, value = True, int(value)
    if not ok or value < lo or (hi is not None and value > hi):
        rng = f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]"
        raise ValueError(f"{name} must be {rng}, got {value!r}")
    return int(value)


def choice(name: str, value, allowed) -> str:
    """One of a fixed set of names."""
    allowed = tuple(allowed)
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(map(str, allowed))}, got {value!r}")
    return value


def same_length(name_a: str, a, name_b: str, b) -> None:
    """Two per-contact lists must pair up."""
    if np.shape(a)[-1:] != np.shape(b)[-1:]:
        raise ValueError(
            f"{name_a} and {name_b} must have the same number of values, got {np.shape(a)[-1]} and {np.shape(b)[-1]}"
        )
