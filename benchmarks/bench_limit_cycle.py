"""Van der Pol at mu = 1000: the period by ``limit_cycle`` against a plain Radau run.

The plain run is what one would write without the package: ``solve_ivp(method="Radau")``
in the original coordinates ``(x, x')`` with a finite-difference Jacobian, started at
``(2, 0)``; the period is the time between the last two right turning points (``x' = 0``
downward) after the transient. It is given the shortest span that contains two such
crossings, 2.1 periods (which favours it: without knowing the period one would integrate
longer), and several tolerances; the fair comparison is at equal accuracy. Both are timed
in this run and compared with a tight reference computed twice, independently:
``limit_cycle`` at ``rtol = 1e-13`` and a Radau half-period iteration at ``rtol = 1e-12``
in Liénard coordinates written out here.

Run: ``.venv/bin/python benchmarks/bench_limit_cycle.py`` (about twenty seconds, most of it
the plain Radau runs).
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.integrate import solve_ivp

import oscillators as osc

MU = 1000.0
T_ASYMPTOTIC = MU * (3 - 2 * math.log(2))


def radau_lienard_reference(rtol: float = 1e-12) -> float:
    """Period from two half-turn maps in Liénard coordinates x' = w - F(x), w' = -x."""

    def F(x: float) -> float:
        return MU * (x**3 / 3 - x)

    def rhs(t: float, z: np.ndarray) -> list[float]:
        return [z[1] - F(z[0]), -z[0]]

    def jac(t: float, z: np.ndarray) -> list[list[float]]:
        return [[-MU * (z[0] ** 2 - 1), 1.0], [-1.0, 0.0]]

    def left_turn(t: float, z: np.ndarray) -> float:  # x' = 0 upward: the left turning point
        return z[1] - F(z[0])

    left_turn.terminal, left_turn.direction = True, 1
    a, half = 2.0, math.nan
    for _ in range(2):  # the map contracts by ~exp(-1.4e6): two evaluations converge
        sol = solve_ivp(rhs, (0, 10 * T_ASYMPTOTIC), [a, F(a)], method="Radau", jac=jac,
                        events=left_turn, rtol=rtol, atol=rtol * 1e-3)
        a, half = -float(sol.y_events[0][0][0]), float(sol.t_events[0][0])
    return 2 * half


def plain_radau(rtol: float, atol: float, periods: float = 2.1) -> tuple[float, float]:
    """(period, seconds) of the plain approach."""

    def rhs(t: float, y: np.ndarray) -> list[float]:
        return [y[1], -y[0] - MU * (y[0] ** 2 - 1) * y[1]]

    def right_turn(t: float, y: np.ndarray) -> float:
        return y[1]

    right_turn.direction = -1
    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0, periods * T_ASYMPTOTIC), [2.0, 0.0], method="Radau",
                    events=right_turn, rtol=rtol, atol=atol)
    seconds = time.perf_counter() - t0
    crossings = sol.t_events[0]
    crossings = crossings[crossings > 0.5 * T_ASYMPTOTIC]  # after the transient
    return float(crossings[-1] - crossings[-2]), seconds


def timed_limit_cycle(repeats: int = 5, **kw: float) -> tuple[float, float]:
    best, period = math.inf, math.nan
    system = osc.van_der_pol(MU)
    for _ in range(repeats):
        t0 = time.perf_counter()
        lc = osc.limit_cycle(system, **kw)
        best = min(best, time.perf_counter() - t0)
        period = lc.period
    return period, best


def best_of(repeats: int, fn, *args: float) -> tuple[float, float]:
    """``(period, seconds)``: the fastest of ``repeats`` runs of ``fn(*args)``."""
    best, period = math.inf, math.nan
    for _ in range(repeats):
        period, seconds = fn(*args)
        best = min(best, seconds)
    return period, best


def main() -> None:
    t0 = time.perf_counter()
    ref = osc.limit_cycle(osc.van_der_pol(MU), rtol=1e-13).period
    ref2 = radau_lienard_reference()
    print(f"van der Pol mu = {MU:g}: reference period {ref:.12f}")
    print(f"  independent Radau/Liénard reference  {ref2:.12f}  (relative difference "
          f"{abs(ref2 - ref) / ref:.1e})")
    lc = osc.limit_cycle(osc.van_der_pol(MU), rtol=1e-9)
    print(f"limit_cycle ({lc.method} in {lc.coordinates} coordinates, half-turn map, "
          f"{lc.iterations} evaluations of half a period; best of 5):")
    ours = []
    for rtol in (1e-8, 3e-9, 1e-9, 1e-10):
        period, seconds = timed_limit_cycle(rtol=rtol)
        err = abs(period - ref) / ref
        ours.append((rtol, seconds, err))
        print(f"  rtol {rtol:.0e}: {seconds * 1e3:8.1f} ms   period {period:.12f}   relative "
              f"error {err:.1e}{'' if err <= 1e-9 else '  (misses 1e-9)'}")
    print("plain Radau, (x, x'), finite-difference Jacobian, 2.1 periods from (2, 0); best of 3:")
    theirs = []
    for rtol in (1e-6, 3e-7, 1e-7, 1e-8, 1e-10):  # the same half-decade steps as above
        p, s = best_of(3, plain_radau, rtol, rtol * 1e-2)
        err = abs(p - ref) / ref
        theirs.append((rtol, s, err))
        print(f"  rtol {rtol:.0e}: {s * 1e3:8.1f} ms   period {p:.12f}   relative error "
              f"{err:.1e}{'' if err <= 1e-9 else '  (misses 1e-9)'}")
    # equal accuracy: the fastest setting of each method that reaches 1e-9
    r1, s1, e1 = min((r for r in ours if r[2] <= 1e-9), key=lambda r: r[1])
    r2, s2, e2 = min((r for r in theirs if r[2] <= 1e-9), key=lambda r: r[1])
    print(f"at 1e-9 relative accuracy: limit_cycle {s1 * 1e3:.0f} ms (rtol {r1:.0e}, error "
          f"{e1:.1e}) vs plain Radau {s2 * 1e3:.0f} ms (rtol {r2:.0e}, error {e2:.1e}): ratio "
          f"{s2 / s1:.1f}x (goal >= 10x; total {time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
