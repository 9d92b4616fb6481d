"""Equilibria of one-parameter families: scans, branches, critical parameters, normal forms."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import oscillators as osc
from oscillators.analysis.bifurcation import (
    EquilibriumScan,
    classify_bifurcation,
    critical_parameter,
    scan_equilibria,
)
from oscillators.figures.bifurcation import draw_equilibria


def normal_form(rhs, drhs):
    """The family ``x'' = rhs(mu, x) - x'`` (damped, so that stable points attract)."""

    def family(mu):
        return osc.System("normal form", lambda x, v: rhs(mu, x) - v + 0 * x * v,
                          jac=lambda x, v: (drhs(mu, x) + 0 * v, -1.0 + 0 * x * v))

    return family


SADDLE_NODE = normal_form(lambda mu, x: mu - x**2, lambda mu, x: -2 * x)
SUPER = normal_form(lambda mu, x: mu * x - x**3, lambda mu, x: mu - 3 * x**2)
SUB = normal_form(lambda mu, x: mu * x + x**3, lambda mu, x: mu + 3 * x**2)
TRANS = normal_form(lambda mu, x: mu * x - x**2, lambda mu, x: mu - 2 * x)


def test_hoop_positions_follow_the_closed_form():
    omegas = np.array([0.3, 0.9, 1.2, 2.0, 3.0])
    scan = scan_equilibria(osc.rotating_hoop, omegas, (-3.0, 3.0))
    assert scan.count().tolist() == [1, 1, 3, 3, 3]
    for w in omegas[2:]:
        left, mid, right = scan.at(w)
        theta0 = math.acos(1.0 / w**2)  # U'(theta) = sin(theta) (1 - w^2 cos(theta)) = 0
        np.testing.assert_allclose([left.x, mid.x, right.x], [-theta0, 0.0, theta0], atol=1e-12)
        assert [left.kind, mid.kind, right.kind] == ["centre", "saddle", "centre"]


def test_hoop_branches_join_by_type():
    scan = scan_equilibria(osc.rotating_hoop, np.linspace(0.2, 2.0, 19), (-3.0, 3.0))
    got = [(b.kind, b.stable, round(b.parameter[0], 6), round(b.parameter[-1], 6))
           for b in scan.branches()]
    assert got == [
        ("centre", True, 0.2, 0.9),
        ("degenerate", False, 1.0, 1.0),
        ("centre", True, 1.1, 2.0),
        ("saddle", False, 1.1, 2.0),
        ("centre", True, 1.1, 2.0),
    ]
    upper = scan.branches()[-1]
    np.testing.assert_allclose(upper.x, np.arccos(1 / upper.parameter**2), atol=1e-12)


def test_eigenvalues_of_the_damped_pendulum_origin():
    deltas = np.array([0.0, 0.3, 0.8, 1.5, 2.5])
    scan = scan_equilibria(osc.damped_pendulum, deltas, (-1.0, 1.0))
    lam = scan.eigenvalues(0.0)
    root = np.sqrt((deltas**2 - 1).astype(complex))
    expected = np.sort_complex(np.stack([-deltas - root, -deltas + root], axis=1))
    np.testing.assert_allclose(lam, expected, atol=1e-12)
    assert np.all(np.isnan(scan.eigenvalues(0.5)))  # no fixed point there


def test_critical_parameters():
    assert critical_parameter(osc.rotating_hoop, (0.5, 2.0)) == pytest.approx(1.0, abs=1e-13)
    d = critical_parameter(osc.damped_pendulum, (0.2, 3.0), quantity="discriminant")
    assert d == pytest.approx(1.0, abs=1e-13)
    mu = critical_parameter(SUPER, (-0.7, 0.4))
    assert mu == pytest.approx(0.0, abs=1e-13)


@pytest.mark.parametrize(
    ("family", "kind"),
    [
        (SADDLE_NODE, "saddle-node"),
        (SUPER, "supercritical pitchfork"),
        (SUB, "subcritical pitchfork"),
        (TRANS, "transcritical"),
    ],
)
def test_normal_forms_are_named(family, kind):
    assert classify_bifurcation(family, 0.0, step=0.01).kind == kind


def test_no_bifurcation_when_only_the_type_of_approach_changes():
    r = classify_bifurcation(osc.damped_pendulum, 1.0, step=0.05)
    assert r.kind == "none"
    assert [p.kind for p in r.below] == ["stable focus"]
    assert [p.kind for p in r.above] == ["stable node"]


def test_plot_draws_stable_solid_unstable_dashed():
    scan = scan_equilibria(osc.rotating_hoop, np.linspace(0.0, 2.0, 21), (-3.5, 3.5))
    ax = draw_equilibria(scan).axes[0]
    styles = {line.get_linestyle() for line in ax.lines if len(line.get_xdata()) > 1}
    assert styles == {"-", "--"}


def test_bad_input():
    with pytest.raises(ValueError, match="family"):
        scan_equilibria(42, [1.0])
    with pytest.raises(ValueError, match="must be an oscillators System"):
        scan_equilibria(lambda p: p, [1.0])
    with pytest.raises(ValueError, match="values"):
        scan_equilibria(osc.rotating_hoop, [])
    with pytest.raises(ValueError, match="values"):
        scan_equilibria(osc.rotating_hoop, [1.0, math.nan])
    with pytest.raises(ValueError, match="region"):
        scan_equilibria(osc.rotating_hoop, [1.0], (2.0, 1.0))
    with pytest.raises(ValueError, match="region"):
        scan_equilibria(osc.rotating_hoop, [1.0], 3.0)
    scan = scan_equilibria(osc.rotating_hoop, [1.0], (-1.0, 1.0))
    with pytest.raises(ValueError, match="tol"):
        scan.eigenvalues(0.0, tol=0.0)
    with pytest.raises(ValueError, match="value"):
        scan.at(math.nan)
    with pytest.raises(ValueError, match="max_jump"):
        scan.branches(max_jump=-1.0)
    with pytest.raises(ValueError, match="quantity"):
        critical_parameter(osc.rotating_hoop, (0.5, 2.0), quantity="trace")
    with pytest.raises(ValueError, match="bracket"):
        critical_parameter(osc.rotating_hoop, (2.0, 0.5))
    with pytest.raises(ValueError, match="bracket"):
        critical_parameter(osc.rotating_hoop, 1.0)
    with pytest.raises(ValueError, match="same sign"):
        critical_parameter(osc.rotating_hoop, (1.5, 2.0))
    with pytest.raises(ValueError, match="not a fixed point"):
        critical_parameter(osc.rotating_hoop, (0.5, 2.0), x=1.0)
    with pytest.raises(ValueError, match="step"):
        classify_bifurcation(osc.rotating_hoop, 1.0, step=0.0)
    with pytest.raises(ValueError, match="window"):
        classify_bifurcation(osc.rotating_hoop, 1.0, window=-1.0)
    with pytest.raises(ValueError, match="critical"):
        classify_bifurcation(osc.rotating_hoop, math.inf)
    with pytest.raises(ValueError, match="scan"):
        draw_equilibria("not a scan")
    assert isinstance(scan, EquilibriumScan)
