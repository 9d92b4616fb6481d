"""Validate the parameters of the checkers (a bad one raises ``ValueError``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import sympy as sp

from oscillators.core import validate as val

__all__ = []

def finite_param(name: str, value: Any) -> float:
    """A finite number of the package's bounded magnitude (|value| <= 1e6): an exercise's
    parameter beyond it means nothing and would overflow the references."""
    if isinstance(value, bool):  # True is not a parameter value
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return val.magnitude(name, value)


def positive_param(name: str, value: Any) -> float:
    return val.positive(name, finite_param(name, value))


def rtol_param(rtol: Any) -> float:
    out = finite_param("rtol", rtol)
    if not 0 < out < 1:
        raise ValueError(f"rtol must lie in (0, 1), got {rtol!r}")
    return out


def int_param(name: str, value: Any, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    return int(value)


def text_param(name: str, value: Any) -> str:
    if not isinstance(value, (str, sp.Basic)):
        raise ValueError(f"{name} must be a formula string or a SymPy expression, got {value!r}")
    return value if isinstance(value, str) else sp.sstr(value)
