"""swing_circles: circles fitted to the swings of a motion, against closed forms.

References independent of the fit: the harmonic oscillator's orbit (a circle of radius
``sqrt(x0^2 + v0^2/omega^2)`` about the origin, from energy conservation), the Coulomb
oscillator's half circles computed by hand (radius ``|x_i| - c0`` about ``-/+ c0``), and
synthetic samples of known circles and of an ellipse.
"""

import math

import numpy as np
import pytest

import oscillators as osc
from oscillators.analysis import swing_circles
from oscillators.core.system import Trajectory


def _synthetic(centres, radii, n=200, scale=(1.0, 1.0)):
    """Half turns of given circles, joined at y = 0, with 'turning' events at the joins."""
    t, x, v, ev, states, t0 = [], [], [], [], [], 0.0
    for i, (c, r) in enumerate(zip(centres, radii, strict=True)):
        th = np.linspace(0.0, math.pi, n + 1)
        th = math.pi - th if i % 2 == 0 else -th       # right over the top, left below
        tt = t0 + np.linspace(0.0, math.pi, n + 1)
        t.append(tt[:-1]), x.append(c + scale[0] * r * np.cos(th[:-1]))
        v.append(scale[1] * r * np.sin(th[:-1]))
        t0 = tt[-1]
        ev.append(t0), states.append((c + scale[0] * r * math.cos(th[-1]), 0.0))
    return Trajectory(np.concatenate(t), np.concatenate(x), np.concatenate(v), osc.harmonic(),
                      events={"turning": np.array(ev)},
                      event_states={"turning": np.array(states)})


def test_harmonic_orbit_is_one_circle_about_the_origin():
    tr = osc.simulate(osc.harmonic(), (1.5, 2.0), 12.0, events="turning", rtol=1e-12,
                      atol=1e-14)
    fit = swing_circles(tr)
    assert len(fit.radius) == len(tr.events["turning"])
    np.testing.assert_allclose(fit.radius, math.hypot(1.5, 2.0), atol=1e-9)
    np.testing.assert_allclose(np.c_[fit.centre_x, fit.centre_y], 0.0, atol=1e-9)
    assert fit.residual.max() < 1e-9
    assert fit.start[0] == 1.5


def test_omega0_scales_the_velocity_axis():
    # x'' + 4 x = 0 from (1, 0): x = cos 2t, x'/2 = -sin 2t, a unit circle
    t = np.linspace(0.0, 3.0, 3001)
    tr = Trajectory(t, np.cos(2 * t), -2 * np.sin(2 * t), osc.harmonic(),
                    events={"turning": np.array([math.pi / 2, math.pi])},
                    event_states={"turning": np.array([(-1.0, 0.0), (1.0, 0.0)])})
    fit = swing_circles(tr, omega0=2.0)
    np.testing.assert_allclose(fit.radius, 1.0, atol=1e-12)
    assert fit.residual.max() < 1e-12
    assert swing_circles(tr).residual.max() > 0.1       # without the scale: an ellipse


def test_coulomb_half_circles_match_the_hand_computed_ones():
    c0, x0 = 0.4, 3.1
    tr = osc.coulomb(c0).integrate((x0, 0.0), 30.0)
    fit = swing_circles(tr)
    # by hand: amplitudes 3.1, 2.3, 1.5, 0.7, then rest at -0.1 (|x| <= 0.4)
    np.testing.assert_allclose(fit.radius, [2.7, 1.9, 1.1, 0.3], atol=1e-9)
    np.testing.assert_allclose(fit.centre_x, [0.4, -0.4, 0.4, -0.4], atol=1e-9)
    np.testing.assert_allclose(fit.centre_y, 0.0, atol=1e-9)
    np.testing.assert_allclose(fit.start, [3.1, -2.3, 1.5, -0.7], atol=1e-9)
    assert fit.direction.tolist() == [-1.0, 1.0, -1.0, 1.0]


def test_synthetic_circles_are_recovered_and_an_ellipse_is_not_a_circle():
    fit = swing_circles(_synthetic([-0.3, 0.3, -0.3], [2.0, 1.4, 0.8]))
    np.testing.assert_allclose(fit.centre_x, [-0.3, 0.3, -0.3], atol=1e-12)
    np.testing.assert_allclose(fit.radius, [2.0, 1.4, 0.8], atol=1e-12)
    assert fit.direction.tolist() == [1.0, -1.0, 1.0]
    assert np.all(fit.samples == 199)
    squashed = swing_circles(_synthetic([0.0], [1.0], scale=(1.0, 0.7)))
    assert squashed.residual[0] > 0.02             # semi-axes 1 and 0.7: no circle fits


def test_bad_input_is_refused():
    tr = osc.simulate(osc.harmonic(), (1.0, 0.0), 7.0, events="turning")
    with pytest.raises(ValueError, match="omega0"):
        swing_circles(tr, omega0=0.0)
    with pytest.raises(ValueError, match="min_samples"):
        swing_circles(tr, min_samples=2)
    with pytest.raises(ValueError, match="no event 'section'"):
        swing_circles(tr, event="section")
    with pytest.raises(ValueError, match="trajectory must be a Trajectory"):
        swing_circles((tr.t, tr.x, tr.v))
    ens = osc.simulate(osc.harmonic(), [(1.0, 0.0), (2.0, 0.0)], 7.0, events="turning")
    with pytest.raises(ValueError, match="ensemble"):
        swing_circles(ens)
    sparse = osc.simulate(osc.harmonic(), (1.0, 0.0), 7.0, events="turning", n_points=5)
    with pytest.raises(ValueError, match="samples"):
        swing_circles(sparse)
