"""Circles fitted to the swings of a simulated motion (textbook Fig. 5.10).

Between two turning points a Coulomb oscillator moves on a half circle in the plane
``(x, x'/omega0)``, about ``-c0`` when it moves right and ``+c0`` when it moves left.
:func:`swing_circles` measures those circles on a simulated trajectory: it cuts the motion
at its ``"turning"`` events and fits, by linear least squares, a circle
``(x - a)^2 + (y - b)^2 = r^2`` to the samples of each swing, so that the centres and
radii can be compared with the textbook's instead of being assumed.

Examples
--------
>>> import numpy as np
>>> import oscillators as osc
>>> tr = osc.simulate(osc.harmonic(), (2.0, 0.0), 7.0, events="turning")
>>> fit = swing_circles(tr)
>>> np.round(fit.radius, 9).tolist(), bool(np.all(np.abs(fit.centre_x) < 1e-9))
([2.0, 2.0], True)
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from oscillators.core import validate as val
from oscillators.core.system import Trajectory

__all__ = ["SwingCircles", "swing_circles"]

Array = np.ndarray


@dataclass
class SwingCircles:
    """The circle fitted to each swing of a trajectory (see :func:`swing_circles`).

    Attributes
    ----------
    centre_x, centre_y : ndarray
        Centre ``(a, b)`` of the circle of swing ``i`` in the plane ``(x, x'/omega0)``.
    radius : ndarray
        Its radius ``r``.
    residual : ndarray
        Largest distance of a sample of the swing from its fitted circle.
    start : ndarray
        Where swing ``i`` starts: the release point, then the turning points.
    direction : ndarray
        ``+1`` for a swing to the right (``x' > 0``), ``-1`` to the left.
    samples : ndarray
        Number of samples each fit used.

    Examples
    --------
    >>> import oscillators as osc
    >>> tr = osc.coulomb(0.5).integrate((-2.5, 0.0), 20.0)
    >>> fit = swing_circles(tr)
    >>> fit.direction.tolist(), np.round(fit.centre_x, 8).tolist()
    ([1.0, -1.0], [-0.5, 0.5])
    """

    centre_x: Array
    centre_y: Array
    radius: Array
    residual: Array
    start: Array
    direction: Array
    samples: Array


def swing_circles(
    trajectory: Trajectory, *, omega0: float = 1.0, event: str = "turning", min_samples: int = 5
) -> SwingCircles:
    """Fit a circle to the samples of each swing of a simulated motion.

    The swings are the stretches between the start of the trajectory and its successive
    ``event`` times (the instants where ``x' = 0``). On each, the samples strictly inside
    the stretch are fitted by linear least squares to ``x^2 + y^2 = 2 a x + 2 b y + d``
    with ``y = x'/omega0``; then ``r^2 = d + a^2 + b^2``. Nothing about the motion is
    assumed: a swing that is not a circle shows up in ``residual``.

    Parameters
    ----------
    trajectory : Trajectory
        One simulated motion (``x``, ``v`` of shape ``(m,)``) with ``events[event]``.
    omega0 : float
        Frequency that scales the velocity axis, ``y = x'/omega0``, > 0.
    event : str
        Name of the event that ends each swing.
    min_samples : int
        Fewest samples a swing must have to be fitted, >= 3.

    Returns
    -------
    SwingCircles
        One entry per swing that ends at an event.

    Raises
    ------
    ValueError
        If ``trajectory`` is an ensemble or has no ``event`` times, if a swing has fewer
        than ``min_samples`` samples, or if ``omega0`` or ``min_samples`` is out of range.

    Examples
    --------
    >>> import oscillators as osc
    >>> tr = osc.coulomb(0.25).integrate((1.5, 0.0), 10.0)
    >>> fit = swing_circles(tr)
    >>> np.round(fit.radius, 8).tolist(), float(fit.residual.max()) < 1e-8
    ([1.25, 0.75, 0.25], True)
    """
    if not isinstance(trajectory, Trajectory):
        raise ValueError(f"trajectory must be a Trajectory, got {type(trajectory).__name__}")
    omega0 = val.positive("omega0", omega0)
    min_samples = val.integer("min_samples", min_samples, 3)
    t, x, v = (np.asarray(a, float) for a in (trajectory.t, trajectory.x, trajectory.v))
    if x.ndim != 1:
        raise ValueError("trajectory must be one motion, not an ensemble (x has shape "
                         f"{x.shape})")
    if event not in trajectory.events:
        raise ValueError(f"trajectory has no event {event!r}: simulate with events=[{event!r}]")
    ends = np.asarray(trajectory.events[event], float)
    states = np.asarray(trajectory.event_states[event], float).reshape(-1, 2)
    edges = np.r_[t[0], ends]
    start = np.r_[x[0], states[:-1, 0]] if len(ends) else np.empty(0)
    rows = []
    for i, (ta, tb) in enumerate(itertools.pairwise(edges)):
        inside = (t > ta) & (t < tb)
        n = int(inside.sum())
        if n < min_samples:
            raise ValueError(f"trajectory: swing {i} (t in ({ta:g}, {tb:g})) has {n} samples, "
                             f"fewer than min_samples = {min_samples}; sample it more densely")
        xs, ys = x[inside], v[inside] / omega0
        design = np.column_stack([2 * xs, 2 * ys, np.ones(n)])
        (a, b, d), *_ = np.linalg.lstsq(design, xs**2 + ys**2, rcond=None)
        r = float(np.sqrt(d + a * a + b * b))
        rows.append((a, b, r, float(np.max(np.abs(np.hypot(xs - a, ys - b) - r))),
                     1.0 if np.mean(ys) > 0 else -1.0, n))
    cols = list(zip(*rows, strict=True)) if rows else [()] * 6
    return SwingCircles(
        centre_x=np.array(cols[0], float), centre_y=np.array(cols[1], float),
        radius=np.array(cols[2], float), residual=np.array(cols[3], float), start=start,
        direction=np.array(cols[4], float), samples=np.array(cols[5], int),
    )
