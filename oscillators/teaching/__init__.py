"""For live notebooks: the explorers (ipywidgets) and the answer checkers.
"""

from oscillators.teaching import check, explorers

__all__ = ["check", "explorers"]
