"""The checks of the live explorers, run on each page that has one during the accessibility
audit's one visit of that page (``test_accessibility.py`` and
``test_accessibility_exercises.py``: :func:`check_live_page`), in headless Chromium, offline.

Every static twin (``osc.explorers.x_explorer(..., static=True)``) is a live explorer
that the reader's browser integrates (``bookkit/static/dopri.js`` running the right-hand
side generated from the model's one symbolic definition; ``explorer.js`` for the friction
modes; ``rosenbrock.js`` for the stiff relaxation oscillator, in Liénard's coordinates
``(x, w)``, ``w = x'/mu + Phi(x)``). On each page that has one, each of its explorers is
held to the Python engine, and worked as a reader would:

- trajectories from ten random parameter values and starts agree with ``osc.simulate``
  within 1e-6 of the trajectory's size (its largest ``|x|`` or ``|x'|``) at sampled times,
  integrated in ``page.evaluate`` and compared here (where the relaxation oscillator is
  stiff, LSODA in the engine's own Liénard coordinates stands for ``osc.simulate``:
  :func:`_stiff_reference`, itself held to ``osc.simulate`` in
  ``test_live_explorers.py``);
- the overlay it compares with (the Lindstedt–Poincaré series, the averaged envelope, the
  modified potential, the relaxation limit's curve ``Phi`` and periods), computed in the
  browser, agrees with the package's;
- for the friction explorers the stick and slip phases (their modes, starts and ends)
  agree with the Python engine's run within 1e-6;
- a click at a point of the phase plane starts a trajectory there, in data coordinates,
  within one pixel; the arrow keys and Enter do the same from the keyboard;
- moving each slider (from the keyboard) changes the drawing and the readout is announced
  (``aria-live``).

The audit's visit adds the rest: the page's console shows no error while its explorers are
worked, no request leaves the machine, and axe audits the whole page, explorers included,
in the state the reader's clicks and keys left them in.

On the first of these pages ``dopri.js`` is also held to ``solve_ivp`` directly, on a
three-dimensional system with an event, and on the first page with a stiff explorer
``rosenbrock.js`` to ``solve_ivp(method="Radau")`` on Robertson's stiff chemical kinetics.
"""

from __future__ import annotations

import functools
import json
import re
from dataclasses import dataclass

import numpy as np
import pytest
import sympy as sp
from builtsite import ROOT, chapter_pages
from scipy.integrate import odeint, solve_ivp

import oscillators as osc
from oscillators.analysis.cycles.flow import LienardCoordinates, lienard_form

_CALL = re.compile(r"osc\.explorers\.(\w+)_explorer\((.*)\)\s*$", re.S)
CASES = 10
REL = 1e-6


def _twins(page: str) -> list[str]:
    source = (ROOT / page).with_suffix(".ipynb")
    if not source.exists():
        return []
    names = []
    for cell in json.loads(source.read_text())["cells"]:
        match = _CALL.match("".join(cell["source"])) if cell["cell_type"] == "code" else None
        if match and re.search(r"\bstatic=True\s*,?\s*$", match[2]):
            names.append(match[1])
    return names


_X = sp.Symbol("x")

#: the package's symbolic analyses, done once per model rather than once per random case
#: (pure functions of the model's formula, which the spec carries as a string)
_averaging = functools.lru_cache(maxsize=None)(osc.averaging)
_relaxation = functools.lru_cache(maxsize=None)(osc.relaxation)


def _envelope(p: dict, spec: dict):
    (overlay,) = spec["overlays"]
    return osc.weakly_nonlinear(_averaging(overlay["f"]).f, p["eps"])


#: the Python system each live explorer integrates, from the slider values (and its spec)
SYSTEMS = {
    "duffing": lambda p, spec: osc.duffing(p["eps"]),
    "coulomb": lambda p, spec: osc.coulomb(p["c0"]),
    "van_der_pol": lambda p, spec: osc.van_der_pol(p["mu"]),
    "damped_pendulum": lambda p, spec: osc.damped_pendulum(p["delta"]),
    "hoop": lambda p, spec: osc.rotating_hoop(p["omega"]),
    "envelope": _envelope,
    "turbulent": lambda p, spec: osc.turbulent(
        p["alpha"] / 2, _X**2 / 2 if p["potential"] == "linear" else 1 - sp.cos(_X)),
    "stick_slip": lambda p, spec: osc.stick_slip(p["v0"], p["delta"]),
    "relaxation": lambda p, spec: osc.relaxation_system(_relaxation(spec["model"]["phi"]),
                                                        p["mu"]),
}


@dataclass(frozen=True)
class Reference:
    """The Python engine's trajectory in the explorer's coordinates (``v`` its second)."""

    success: bool
    x: np.ndarray
    v: np.ndarray


def _lienard(spec: dict, mu: float):
    """``Phi`` of a Liénard explorer and its map (x, w) <-> (x, x')."""
    big_phi = sp.lambdify(_X, _relaxation(spec["model"]["phi"]).fast_integral, "numpy")
    return (lambda x, w: mu * (w - big_phi(x))), (lambda x, v: v / mu + big_phi(x))

LIVE_PAGES = sorted(page for page in chapter_pages()
                    if any(name in SYSTEMS for name in _twins(page)))
STIFF_PAGES = [page for page in LIVE_PAGES if "relaxation" in _twins(page)]


def _random_cases(spec: dict, rng: np.random.Generator) -> list[dict]:
    cases = []
    (x0, x1), (y0, y1) = spec["phase"]["xlim"], spec["phase"]["ylim"]
    while len(cases) < CASES:
        params = {}
        for s in spec["params"]:
            u = rng.uniform()
            if "options" in s:
                params[s["name"]] = s["options"][int(u * len(s["options"]))]
                continue
            if s["log"]:
                value = 10 ** (np.log10(s["min"]) + u * np.log10(s["max"] / s["min"]))
            else:
                value = s["min"] + u * (s["max"] - s["min"])
            params[s["name"]] = round(value) if s["integer"] else float(value)
        start = [float(rng.uniform(0.6 * x0, 0.6 * x1)), float(rng.uniform(0.6 * y0, 0.6 * y1))]
        cases.append({"params": params, "start": start})
    return cases


#: the stiff reference's tolerance: a thousand times tighter than the browser's (1e-9), so
#: that its own error (about 1e-11 of the size, see test_live_explorers.py) is far
#: below the 1e-6 the comparison allows
STIFF_RTOL = 1e-12


def _stiff_reference(system, spec: dict, case: dict, ts: np.ndarray) -> Reference:
    """The relaxation oscillator ``system`` from the browser's start ``(x, w)``, integrated
    by LSODA (``scipy.integrate.odeint``) in the Python engine's Liénard coordinates.

    The coordinates are the engine's own (:class:`LienardCoordinates`, as
    ``osc.limit_cycle`` uses them for stiff Liénard systems): ``(x, W = x' + F(x))``, where
    ``F`` is integrated by numpy from the damping read off ``system.accel``, not from the
    symbolic ``Phi`` the explorer is generated from; the trajectory is mapped to the
    browser's ``w = x'/mu + Phi(x)`` through ``x'``, so that a ``Phi`` that is not the
    integral of ``phi`` still shows. Another method than the browser's Rosenbrock and the
    engine's Radau; ``odeint`` steps in Fortran, where ``solve_ivp``'s Radau steps in
    Python: at 1e-12 it is 30 to 100 times faster than that Radau at 1e-10.
    """
    lc = LienardCoordinates(system, *lienard_form(system))
    to_v, to_w = _lienard(spec, case["params"]["mu"])
    x0 = case["start"][0]
    w0 = to_v(*case["start"]) + lc.fF(x0)

    def rhs(z: np.ndarray, t: float) -> list[float]:
        x, w = z.tolist()
        return [w - lc.fF(x), -lc.fg(x)]

    def jac(z: np.ndarray, t: float) -> list[list[float]]:
        (dxx, dxw, _), (dwx, dww, _), _ = lc.jac(t, z)
        return [[dxx, dxw], [dwx, dww]]

    z, info = odeint(rhs, [x0, w0], ts, Dfun=jac, rtol=STIFF_RTOL, atol=STIFF_RTOL / 100,
                     mxstep=10**6, full_output=True)
    x, v = z[:, 0], lc.v_of(z.T)
    return Reference(success=info["message"] == "Integration successful.", x=x, v=to_w(x, v))


def _reference(name: str, spec: dict, case: dict, ts: np.ndarray):
    system = SYSTEMS[name](case["params"], spec)
    lienard = spec["model"]["kind"] == "lienard"  # the relaxation oscillator, in (x, w)
    if lienard and system.is_stiff:  # mu from about 10 to 1000
        return system, _stiff_reference(system, spec, case, ts)
    # DOP853 even where simulate would choose Radau (van der Pol from mu = 10 on): as
    # accurate, and far faster at this tolerance for mu <= 31.6
    method = {"method": "DOP853"} if system.smooth else {}
    # at least as tight as the browser's tolerance (the hoop's is tighter near separatrices)
    rtol = min(1e-10, spec["model"].get("rtol", 1e-10))
    start = case["start"]
    if lienard:  # the browser's start is (x, w): simulate starts from (x, x')
        to_v, to_w = _lienard(spec, case["params"]["mu"])
        start = [start[0], to_v(*start)]
    tr = osc.simulate(system, start, float(ts[-1]), t_eval=ts, rtol=rtol, atol=rtol / 100,
                      **method)
    return system, Reference(success=tr.success, x=tr.x, v=to_w(tr.x, tr.v) if lienard else tr.v)


RUN_CASES = """([id, cases]) => {
  const ex = OscLive.explorers[id];
  return cases.map(c => {
    const run = ex.run(c.params, c.start, c.ts[c.ts.length - 1]);
    const s = OscLive.sample(run, c.ts);
    return {x: s.x, v: s.v, status: run.status,
            phases: run.segments.map(g => [g.mode, g.t0, g.t1])};
  });
}"""


def _check_integration(page, ex_id: str, name: str, spec: dict, rng) -> None:
    cases, refs = [], []
    for case in _random_cases(spec, rng):
        t_end = page.evaluate("([id, p]) => OscLive.explorers[id].tEnd(p)", [ex_id, case["params"]])
        ts = np.linspace(0.0, t_end, 61)
        case["ts"] = ts.tolist()
        system, tr = _reference(name, spec, case, ts)
        scale = max(np.max(np.abs(tr.x)), np.max(np.abs(tr.v)))
        if not (tr.success and np.all(np.isfinite(tr.x)) and scale < 1e3):
            continue  # an escaping start (e.g. beyond a softening spring's separatrix)
        cases.append(case)
        refs.append((system, tr, scale))
    assert len(cases) >= CASES // 2, f"{ex_id}: too few bounded random starts"
    got = page.evaluate(RUN_CASES, [ex_id, cases])
    for case, (system, tr, scale), js in zip(cases, refs, got, strict=True):
        for key, ref in (("x", tr.x), ("v", tr.v)):
            err = np.max(np.abs(np.array(js[key]) - ref)) / scale
            assert err <= REL, f"{ex_id} {case}: {key} differs by {err:.2e} of its size"
        if not system.smooth:  # the phases: same modes, starting and ending together
            run = system.run(case["start"], case["ts"][-1])
            want = [(s.mode, s.t0, s.t1) for s in run.segments]
            assert [p[0] for p in js["phases"]] == [w[0] for w in want], (ex_id, case)
            times = np.array([p[1:] for p in js["phases"]]) - np.array([w[1:] for w in want])
            assert np.max(np.abs(times)) <= REL, f"{ex_id} {case}: phases {js['phases']}"


DOPRI = """() => {
  const f = (t, y) => [10 * (y[1] - y[0]), y[0] * (28 - y[2]) - y[1], y[0] * y[1] - 8 / 3 * y[2]];
  const r = OscDopri.solve(f, 0, [1, 1, 1], 2, {rtol: 1e-10, atol: 1e-12});
  const hit = OscDopri.solve(f, 0, [1, 1, 1], 2, {rtol: 1e-10, atol: 1e-12,
    events: [{g: (t, y) => y[0] - 10, direction: 1}]});
  const ts = Array.from({length: 41}, (_, k) => k * 0.05);
  return {y: ts.map(t => r.sol(t)), ts: ts, event: hit.event && hit.event.t};
}"""


def _check_dopri_against_solve_ivp(page) -> None:
    """dopri.js itself (the general n-dimensional stepper and its events) against scipy."""

    def lorenz(t, y):
        return [10 * (y[1] - y[0]), y[0] * (28 - y[2]) - y[1], y[0] * y[1] - 8 / 3 * y[2]]

    def up(t, y):
        return y[0] - 10

    up.terminal, up.direction = True, 1
    got = page.evaluate(DOPRI)
    ref = solve_ivp(lorenz, (0, 2), [1, 1, 1], method="DOP853", rtol=1e-12, atol=1e-14,
                    t_eval=got["ts"])
    err = np.max(np.abs(np.array(got["y"]).T - ref.y)) / np.max(np.abs(ref.y))
    assert err <= REL, f"dopri.js differs from solve_ivp by {err:.2e} on Lorenz's system"
    hit = solve_ivp(lorenz, (0, 2), [1, 1, 1], method="DOP853", rtol=1e-12, atol=1e-14,
                    events=up)
    assert got["event"] == pytest.approx(hit.t_events[0][0], abs=REL)


ROBERTSON = """() => {
  const f = y => [-0.04 * y[0] + 1e4 * y[1] * y[2],
                  0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] * y[1], 3e7 * y[1] * y[1]];
  const jac = y => [[-0.04, 1e4 * y[2], 1e4 * y[1]],
                    [0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1]], [0, 6e7 * y[1], 0]];
  const r = OscRosenbrock.solve(f, jac, 0, [1, 0, 0], 1e3, {rtol: 1e-9, atol: 1e-14});
  const ts = [0, 1e-3, 0.01, 0.1, 1, 10, 100, 400, 1000];
  return {y: ts.map(t => r.sol(t)), ts: ts, status: r.status, steps: r.t.length};
}"""


def _check_rosenbrock_against_radau(page) -> None:
    """rosenbrock.js itself (the n-dimensional stepper) against scipy's Radau, on
    Robertson's stiff kinetics (Hairer and Wanner, Sec. IV.1), where an explicit method
    would need millions of steps."""

    def f(t, y):
        return [-0.04 * y[0] + 1e4 * y[1] * y[2],
                0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] ** 2, 3e7 * y[1] ** 2]

    def jac(t, y):
        return [[-0.04, 1e4 * y[2], 1e4 * y[1]],
                [0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1]], [0, 6e7 * y[1], 0]]

    got = page.evaluate(ROBERTSON)
    assert got["status"] == "done" and got["steps"] < 5000, got["status"]
    ref = solve_ivp(f, (0, 1e3), [1, 0, 0], method="Radau", jac=jac, rtol=1e-12,
                    atol=1e-16, t_eval=got["ts"])
    # each species relative to its own size (y2 is about 1e-5 of the others)
    y = np.array(got["y"]).T
    for k in range(3):
        err = np.max(np.abs(y[k] - ref.y[k])) / np.max(np.abs(ref.y[k]))
        assert err <= REL, f"rosenbrock.js differs from Radau by {err:.2e} in y{k + 1}"


OVERLAY = """([id, kind, p, xs]) => {
  const o = OscLive.explorers[id].overlay(kind);
  if (kind === "relaxation") {
    return xs.map(x => o.Phi(x)).concat(xs.map(x => o.S(x)), o.periods(p.mu));
  }
  return kind === "potential" ? xs.map(x => o.U(x, p)) : o.curve(p, xs);
}"""


def _check_overlays(page, ex_id: str, spec: dict) -> None:
    """What the explorer compares with, computed in the browser, against the package."""
    for overlay in spec["overlays"]:
        kind = overlay["kind"]
        if kind == "lindstedt":
            p, ts = {"eps": 0.7, "a": 0.9, "order": 4}, np.linspace(0.0, 60.0, 31)
            series = osc.lindstedt("x**3", 4)
            want = series.x_at(series.omega_at(0.7, 0.9) * ts, 0.7, 0.9)
        elif kind == "envelope":
            p, ts = {"eps": 0.2, "a0": 3.0}, np.linspace(0.0, 30.0, 31)
            want = _averaging(overlay["f"]).envelope(3.0, 0.2 * ts)
        elif kind == "potential":
            p, ts = {"omega": 1.7}, np.linspace(-3.0, 3.0, 31)
            u = osc.rotating_hoop(1.7).potential
            want = u(ts) - u(0.0)
        elif kind == "relaxation":  # Phi and S on a grid, then c mu and c mu + d mu^(-1/3)
            p, ts = {"mu": 300.0}, np.linspace(-2.9, 3.1, 31)  # not at 0, where S is infinite
            result = _relaxation(spec["model"]["phi"])
            big_phi = sp.lambdify(_X, result.fast_integral, "numpy")
            slow = sp.lambdify(_X, result.slow_integral, "numpy")
            want = np.concatenate([big_phi(ts), slow(ts), [result.period(300.0),
                                                           result.period(300.0, terms=2)]])
        else:
            continue
        got = page.evaluate(OVERLAY, [ex_id, kind, p, ts.tolist()])
        np.testing.assert_allclose(got, want, rtol=REL, atol=REL * np.max(np.abs(want)),
                                   err_msg=f"{ex_id}: the {kind} overlay")


def _drawing(page, ex_id: str) -> str:
    return page.evaluate("id => OscLive.explorers[id].canvas.toDataURL()", ex_id)


def _check_click_keys_and_sliders(page, ex_id: str, spec: dict) -> None:
    root = page.locator(f"#{ex_id}")
    canvas = root.locator("canvas")
    canvas.scroll_into_view_if_needed()
    box = page.evaluate("id => OscLive.explorers[id].phase.box", ex_id)
    bb = canvas.bounding_box()
    (x0, x1), (y0, y1) = spec["phase"]["xlim"], spec["phase"]["ylim"]
    target = (x0 + 0.37 * (x1 - x0), y0 + 0.71 * (y1 - y0))
    px = bb["x"] + box["x"] + (target[0] - x0) / (x1 - x0) * box["w"]
    py = bb["y"] + box["y"] + box["h"] - (target[1] - y0) / (y1 - y0) * box["h"]
    before = _drawing(page, ex_id)
    page.mouse.click(px, py)
    start = page.evaluate("id => OscLive.explorers[id].lastStart", ex_id)
    pixel = ((x1 - x0) / box["w"], (y1 - y0) / box["h"])
    assert abs(start[0] - target[0]) <= pixel[0] and abs(start[1] - target[1]) <= pixel[1], \
        f"{ex_id}: clicked {target}, started at {start}"
    first = page.evaluate("""([id, s]) => { const ex = OscLive.explorers[id];
        const run = ex.run(ex.values, s, 1.0); return OscLive.sample(run, [0])}""", [ex_id, start])
    assert [first["x"][0], first["v"][0]] == pytest.approx(start, abs=1e-12)
    after = _drawing(page, ex_id)
    assert after != before, f"{ex_id}: the click drew nothing"
    # the keyboard: the arrow keys move a cross, Enter starts a trajectory there
    n = page.evaluate("id => OscLive.explorers[id].clicked.length", ex_id)
    canvas.focus()
    page.keyboard.press("ArrowRight")
    page.keyboard.press("Enter")
    assert page.evaluate("id => OscLive.explorers[id].clicked.length", ex_id) == min(n + 1, 6)
    readout = root.locator("[aria-live=polite]")
    assert readout.count() == 1 and readout.inner_text().strip()
    # every slider (and choice) changes the drawing
    sliders = root.locator("input[type=range]")
    choices = [p for p in spec["params"] if "options" in p]
    assert sliders.count() == len(spec["params"]) - len(choices)
    for p in choices:
        select = root.locator(f"select#{ex_id}-{p['name']}")
        before = _drawing(page, ex_id)
        other = next(o for o in p["options"] if o != select.input_value())
        select.select_option(other)
        assert _drawing(page, ex_id) != before, f"{ex_id}: choosing {other} changed nothing"
    for k in range(sliders.count()):
        slider = sliders.nth(k)
        at_max = slider.input_value() == slider.get_attribute("max")
        before = _drawing(page, ex_id)
        slider.focus()
        page.keyboard.press("ArrowLeft" if at_max else "ArrowRight")
        assert _drawing(page, ex_id) != before, f"{ex_id}: slider {k} changed nothing"


def check_live_page(page, path: str) -> None:
    """Every check of the module docstring on the page ``path``, open in ``page`` (its
    collapsed blocks may be open or not); raises ``AssertionError`` at the first failure."""
    names = _twins(path)
    roots = page.locator("div.osc-live")
    assert roots.count() == len([n for n in names if n in SYSTEMS])
    rng = np.random.default_rng(25)
    if path == LIVE_PAGES[0]:
        _check_dopri_against_solve_ivp(page)
    if path == STIFF_PAGES[0]:
        _check_rosenbrock_against_radau(page)
    for k in range(roots.count()):
        root = roots.nth(k)
        ex_id = root.get_attribute("id")
        name = ex_id.split("-")[2]
        solution = root.locator("xpath=ancestor::div[contains(@class, 'solution')]")
        if solution.count() and not root.is_visible():  # in a collapsed solution: open it
            solution.first.locator(":scope > .admonition-title").click()
            root.wait_for(state="visible", timeout=5000)
        spec = json.loads(root.get_attribute("data-spec"))
        _check_integration(page, ex_id, name, spec, rng)
        _check_overlays(page, ex_id, spec)
        _check_click_keys_and_sliders(page, ex_id, spec)
