"""Speed of ``oscillators.asymptotics.lindstedt`` against a plain SymPy Poincaré–Lindstedt route.

Run with ``python benchmarks/bench_lindstedt.py`` (``make bench``). It prints the time of
``lindstedt(x**3, 8)`` and of order 12, then runs the straightforward SymPy route on the same
Duffing problem (substitute the series into the equation, ``expand``, product-to-sum with
``TR8``, ``solve`` for the frequency, ``dsolve`` for the correction) order by order until
its cumulative time passes a budget (30 s by default), checks that both routes give the
same frequency, and prints the ratio at the highest order both reached. No assertions on
time: the numbers are for reading.
"""

from __future__ import annotations

import argparse
import time

import sympy as sp
from sympy.simplify.fu import TR8

from oscillators.asymptotics.lindstedt import lindstedt

TAU = sp.Symbol("tau", real=True)
A = sp.Symbol("a", positive=True)
EPS = sp.Symbol("epsilon", real=True)


def _timed(func, *args, repeat: int = 3):
    best, result = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        result = func(*args)
        best = min(best, time.perf_counter() - start)
    return best, result


def plain_sympy_orders(budget: float):
    """Yield (order, cumulative seconds, omega series) of the plain SymPy route."""
    y = sp.Function("y")
    xs = [A * sp.cos(TAU)]
    ws: list[sp.Expr] = [sp.Integer(1)]
    start = time.perf_counter()
    k = 0
    while time.perf_counter() - start < budget:
        k += 1
        wk = sp.Symbol(f"w{k}")
        x = sum(EPS**j * xj for j, xj in enumerate(xs)) + EPS**k * y(TAU)
        omega = sum(EPS**j * wj for j, wj in enumerate(ws)) + EPS**k * wk
        equation = sp.expand(omega**2 * sp.diff(x, TAU, 2) + x + EPS * x**3)
        order_k = equation.coeff(EPS, k)
        forcing = -order_k.subs(y(TAU), 0).subs(sp.Derivative(y(TAU), (TAU, 2)), 0).doit()
        forcing = sp.expand(TR8(sp.expand(forcing)))
        (w_value,) = sp.solve(sp.Eq(forcing.coeff(sp.cos(TAU)), 0), wk)
        forcing = sp.expand(forcing.subs(wk, w_value))
        ode = sp.Eq(sp.diff(y(TAU), TAU, 2) + y(TAU), forcing)
        ics = {y(0): 0, sp.diff(y(TAU), TAU).subs(TAU, 0): 0}
        solution = sp.dsolve(ode, y(TAU), ics=ics).rhs
        xs.append(sp.expand(sp.simplify(solution)))
        ws.append(w_value)
        yield k, time.perf_counter() - start, sp.expand(sum(EPS**j * w for j, w in enumerate(ws)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=float, default=30.0, help="seconds for plain SymPy")
    args = parser.parse_args()
    x = sp.Symbol("x")
    t8, _ = _timed(lindstedt, x**3, 8)
    t12, _ = _timed(lindstedt, x**3, 12)
    print(f"oscillators.asymptotics.lindstedt(x**3, 8):  {t8 * 1e3:8.1f} ms")
    print(f"oscillators.asymptotics.lindstedt(x**3, 12): {t12 * 1e3:8.1f} ms")
    print(f"plain SymPy route (expand/TR8/solve/dsolve), budget {args.budget:g} s:")
    reached, plain_time = 0, 0.0
    for order, elapsed, omega in plain_sympy_orders(args.budget):
        ours, res = _timed(lindstedt, x**3, order)
        assert sp.expand(res.omega - omega) == 0, "the two routes disagree"
        print(
            f"  order {order:2d}: plain SymPy {elapsed:8.2f} s (cumulative), "
            f"lindstedt {ours * 1e3:7.2f} ms, ratio {elapsed / ours:9.0f}x"
        )
        reached, plain_time = order, elapsed
    ours, _ = _timed(lindstedt, x**3, reached)
    print(
        f"highest order the plain route reached within the budget: {reached}; "
        f"there lindstedt is {plain_time / ours:.0f}x faster "
        f"({plain_time:.2f} s vs {ours * 1e3:.2f} ms)"
    )


if __name__ == "__main__":
    main()
