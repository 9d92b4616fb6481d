"""The foundation: the system object, trajectories and events, simulation,
section crossings, input validation, the formula grammar and the shared symbols.
"""

from oscillators.core import symbols
from oscillators.core.events import Event, as_events, section
from oscillators.core.formula import (
    FormulaError,
    Grammar,
    exact_number,
    finite,
    parse,
    to_expression,
)
from oscillators.core.simulate import BLOWUP, simulate
from oscillators.core.system import System, Trajectory

__all__ = [
    "BLOWUP",
    "Event",
    "FormulaError",
    "Grammar",
    "System",
    "Trajectory",
    "as_events",
    "exact_number",
    "finite",
    "parse",
    "section",
    "simulate",
    "symbols",
    "to_expression",
]
