"""For live notebooks: the explorers (ipywidgets) and the answer checkers.

- :mod:`.explorers` (``osc.explorers``): sliders that redraw a figure of
  :mod:`oscillators.figures`;
- :mod:`.check` (``osc.check``): one checker per question of the exercises, which reads a
  student's answer (a number, a list, a formula as text) and says whether it is right,
  with a hint, never the answer.

Examples
--------
>>> import oscillators as osc
>>> osc.check.exercise_5_3_period(6.312).status
'correct'
>>> osc.check.exercise_5_3_period(6.0).status
'wrong'
"""

from oscillators.teaching import check, explorers

__all__ = ["check", "explorers"]
