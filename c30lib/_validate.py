"""Input checks shared by the physics modules.

Every check raises :class:`ValueError` naming the parameter, its value, its unit and what was
expected, so that a wrong input is found where it enters, not deep inside a computation.
"""

from __future__ import annotations

import math
from numbers import Real


def _describe(value: object, unit: str) -> str:
    if hasattr(value, "item") and getattr(value, "shape", None) == ():
        value = value.item()  # numpy scalars print as plain numbers
    return f"{value!r} {unit}".rstrip() if unit else f"{value!r}"


def require_finite(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite real number."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{name} must be a real number; got {_describe(value, unit)}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite; got {_describe(value, unit)}")
    return x


def require_positive(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float, or raise unless it is finite and > 0."""
    x = require_finite(name, value, unit)
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0; got {_describe(value, unit)}")
    return x


def require_non_negative(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float, or raise unless it is finite and >= 0."""
    x = require_finite(name, value, unit)
    if x < 0.0:
        raise ValueError(f"{name} must be >= 0; got {_describe(value, unit)}")
    return x
