"""Stacked ensemble versus a loop of single ``solve_ivp`` calls (van der Pol, mu = 1).

Run ``python benchmarks/bench_ensemble.py`` (add ``--full`` to time the loop on all 2,500
trajectories instead of a subset scaled up). Both timings are measured in the same run at
equal tolerances; the script prints the speed ratio and the largest difference between the
two solutions. Nothing here is asserted: speed depends on the machine.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.integrate import solve_ivp

import oscillators as osc

N, T_END, RTOL, ATOL = 2500, 20.0, 1e-9, 1e-11


def stacked(system: osc.System, y0: np.ndarray, t: np.ndarray) -> tuple[float, np.ndarray]:
    start = time.perf_counter()
    tr = osc.simulate(system, y0, T_END, t_eval=t, rtol=RTOL, atol=ATOL, method="DOP853")
    elapsed = time.perf_counter() - start
    if not tr.success:
        raise RuntimeError(tr.message)
    return elapsed, np.stack([tr.x, tr.v], axis=1)  # (n, 2, m)


def looped(system: osc.System, y0: np.ndarray, t: np.ndarray) -> tuple[float, np.ndarray]:
    accel = system.accel

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:  # a lean right-hand side for one state
        return np.array([y[1], accel(y[0], y[1])])

    start = time.perf_counter()
    out = [
        solve_ivp(rhs, (0.0, T_END), y, method="DOP853", t_eval=t, rtol=RTOL, atol=ATOL).y
        for y in y0
    ]
    return time.perf_counter() - start, np.stack(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="time the loop on all 2,500")
    parser.add_argument("--subset", type=int, default=250, help="loop subset size")
    args = parser.parse_args()
    system = osc.van_der_pol(1.0)
    rng = np.random.default_rng(0)
    y0 = rng.uniform(-3.0, 3.0, size=(N, 2))
    t = np.linspace(0.0, T_END, 401)
    t_stack, y_stack = stacked(system, y0, t)
    k = N if args.full else min(args.subset, N)
    t_loop, y_loop = looped(system, y0[:k], t)
    t_loop_all = t_loop * N / k
    diff = float(np.max(np.abs(y_stack[:k] - y_loop)))
    print(
        f"van der Pol mu=1, {N} trajectories, t in [0, {T_END}], DOP853, "
        f"rtol={RTOL:g}, atol={ATOL:g}"
    )
    print(f"stacked, one solve_ivp call : {t_stack:8.3f} s")
    if k == N:
        print(f"loop of {N} calls          : {t_loop:8.3f} s")
    else:
        print(
            f"loop of {k} calls           : {t_loop:8.3f} s  -> scaled to {N}: "
            f"{t_loop_all:.2f} s (timed on a subset; use --full for all)"
        )
    print(f"speed ratio                 : {t_loop_all / t_stack:8.1f}x  (goal >= 50x)")
    print(f"max |stacked - loop| (x, v) : {diff:.2e}  over the {k} compared trajectories")


if __name__ == "__main__":
    main()
