"""The accuracy of the stiff reference the live relaxation explorers are held to.

The live explorers themselves are checked during the accessibility audit's one visit of each
page that has one (:func:`live_explorers.check_live_page`, called by
``test_accessibility.py`` and ``test_accessibility_exercises.py``). Where the relaxation
oscillator is stiff, those checks compare the browser with
:func:`live_explorers._stiff_reference`, which integrates it by LSODA in the engine's
Liénard coordinates at a thousandth of the browser's tolerance. Here that reference is held
to ``osc.simulate`` in the phase plane ``(x, x')`` (the engine's own choice, Radau with the
analytic Jacobian) at 1e-11, on both models of the book at the largest ``mu`` of the
explorer's slider, across the fast jumps: they agree within 1e-10 of the size (measured:
1e-11), a ten-thousandth of the 1e-6 the browser is allowed.
"""

from __future__ import annotations

import numpy as np
import pytest
from live_explorers import SYSTEMS, _lienard, _relaxation, _stiff_reference

import oscillators as osc
from oscillators.teaching.live import relaxation_live


@pytest.mark.parametrize("phi", ["x**2 - 1", "-(1 + x - x**2)"])  # sec. 5-4, exercise 5-12
def test_the_stiff_reference_agrees_with_simulate_in_the_phase_plane(phi):
    mu = 1000.0  # the slider's largest, the stiffest
    result = _relaxation(phi)
    spec = relaxation_live(result, mu).spec
    case = {"params": {"mu": mu}, "start": [0.5, 0.3]}
    ts = np.linspace(0.0, 0.7 * float(result.period(mu)), 61)  # both jumps of a turn
    system = SYSTEMS["relaxation"](case["params"], spec)
    assert system.is_stiff
    new = _stiff_reference(system, spec, case, ts)
    to_v, to_w = _lienard(spec, mu)
    ref = osc.simulate(system, [0.5, to_v(0.5, 0.3)], float(ts[-1]), t_eval=ts,
                       rtol=1e-11, atol=1e-13)
    assert new.success and ref.success
    scale = max(np.max(np.abs(ref.x)), np.max(np.abs(to_w(ref.x, ref.v))))
    err = max(np.max(np.abs(new.x - ref.x)), np.max(np.abs(new.v - to_w(ref.x, ref.v))))
    assert err <= 1e-10 * scale, f"{phi}: the stiff reference is {err / scale:.1e} off"
