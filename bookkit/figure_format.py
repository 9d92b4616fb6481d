"""Figures of the book drawn at twice their size, so that they are crisp on high-DPI screens.

Every chapter's first cell imports :mod:`bookkit`, which calls :func:`use_high_dpi` once: in
a running IPython kernel (the book's build, nbval, JupyterLab) the inline backend then
renders figures as ``retina`` PNGs, at twice the pixels with their displayed size (width
and height) in the output's metadata; myst-nb writes that size on the ``<img>``, so the page
layout is unchanged and only the pixel density doubles. This is the one place where the
figure format is set. Outside a kernel (Sphinx, plain Python, the tests) it does nothing.

IPython's own configuration (``InlineBackend.figure_formats`` in an
``ipython_kernel_config.py``) would do the same but needs a profile directory or an
environment variable in every command that starts a kernel; matplotlib's ``figure.dpi``
alone would double the displayed size as well.
"""

from __future__ import annotations

__all__ = ["FIGURE_FORMATS", "use_high_dpi"]

#: The inline backend's formats: PNG at twice the resolution, shown at the normal size.
FIGURE_FORMATS = frozenset({"retina"})


def use_high_dpi() -> bool:
    """Render inline figures as 2x PNGs in the running IPython kernel, if there is one.

    Returns True when a kernel was configured, False outside IPython.

    Examples
    --------
    >>> use_high_dpi()   # the doctests run outside a kernel
    False
    """
    try:
        from IPython import get_ipython
    except ImportError:  # IPython is not installed: no inline figures to configure
        return False
    shell = get_ipython()
    if shell is None:
        return False
    from IPython.core.pylabtools import select_figure_formats
    from matplotlib_inline.config import InlineBackend

    backend = InlineBackend.instance()
    backend.figure_formats = set(FIGURE_FORMATS)  # kept when the backend is (re)activated
    select_figure_formats(shell, set(FIGURE_FORMATS), **backend.print_figure_kwargs)
    return True
