"""A smooth model written once: ``x'' = f(x, x'; parameters)`` as one SymPy expression.

Everything that needs the right-hand side is generated from that one expression, so that
no law of motion is written twice, in either language:

- the vectorised numpy ``accel(x, v)`` and its Jacobian ``(df/dx, df/dv)``, by
  :func:`sympy.lambdify` (what :func:`oscillators.simulate` and the analyses call);
- the LaTeX of the equation of motion, by :func:`sympy.latex`;
- the browser's right-hand side, by SymPy's JavaScript code printer
  (:func:`sympy.printing.jscode`), which the live explorers of the HTML pages integrate.

The parameters stay symbols in the definition: a :class:`SmoothModel` is bound to numbers
by :meth:`SmoothModel.system`, while the browser keeps them as live slider values.

Examples
--------
>>> import sympy as sp
>>> from oscillators.core.symbols import V, X
>>> eps = sp.Symbol("eps", real=True)
>>> m = SmoothModel(-X - eps * X**3, (eps,))
>>> s = m.system("Duffing", {"eps": 0.5})
>>> float(s.accel(1.0, 0.0)), [float(d) for d in s.jac(1.0, 0.0)]
(-1.5, [-2.5, 0.0])
>>> m.javascript()
'var eps = p.eps; return -eps*Math.pow(x, 3) - x;'
>>> s.equation
'\\\\ddot x + 0.5 x^{3} + x = 0'
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from sympy.printing.jscode import jscode

from oscillators.core.symbols import V, X
from oscillators.core.system import System

__all__ = ["SmoothModel"]

Array = np.ndarray


def _zeros(x: Any, v: Any) -> Array | float:
    shape = np.broadcast(np.asarray(x), np.asarray(v)).shape
    return 0.0 if shape == () else np.zeros(shape)


@dataclass(frozen=True, eq=False)
class SmoothModel:
    """``x'' = accel`` with ``accel`` a SymPy expression in ``X``, ``V`` and parameters.

    Parameters
    ----------
    accel : sympy expression
        The acceleration in :data:`oscillators.core.symbols.X` (the coordinate),
        :data:`~oscillators.core.symbols.V` (the velocity) and the ``parameters``.
    parameters : tuple of sympy symbols
        The parameters, in the order the browser shows them; their names are the keys of
        the values given to :meth:`system` and of the browser's parameter object.
    coordinate : str
        The LaTeX of the coordinate (``"x"``, ``r"\\varphi"``).

    Examples
    --------
    >>> m = SmoothModel(-X, ())
    >>> m.latex({})
    '\\\\ddot x + x = 0'
    """

    accel: sp.Expr
    parameters: tuple[sp.Symbol, ...]
    coordinate: str = "x"

    def __post_init__(self) -> None:
        free = self.accel.free_symbols - {X, V} - set(self.parameters)
        if free:
            raise ValueError("accel may use x, v and the parameters only, got "
                             f"{sorted(map(str, free))}")

    @property
    def names(self) -> tuple[str, ...]:
        """The parameters' names."""
        return tuple(p.name for p in self.parameters)

    @functools.cached_property
    def _numpy(self) -> dict[str, Callable[..., Any]]:
        # lambdified once per model (the factories bind numbers to it many times)
        args = [X, V, *self.parameters]
        return {"accel": sp.lambdify(args, self.accel, modules="numpy"),
                "dfdx": sp.lambdify(args, sp.diff(self.accel, X), modules="numpy"),
                "dfdv": sp.lambdify(args, sp.diff(self.accel, V), modules="numpy")}

    def _bind(self, which: str, values: Mapping[str, float]) -> Callable[[Array, Array], Array]:
        fn = self._numpy[which]
        args = [float(values[n]) for n in self.names]

        def call(x: Array, v: Array) -> Array:
            x, v = np.asarray(x, dtype=float), np.asarray(v, dtype=float)
            out = np.asarray(fn(x, v, *args), dtype=float)
            if out.shape == x.shape == v.shape:  # the integrators' case: nothing to broadcast
                return out + 0.0  # a new array, as out + _zeros(x, v) is
            return out + _zeros(x, v)

        return call

    def numpy_accel(self, values: Mapping[str, float]) -> Callable[[Array, Array], Array]:
        """The vectorised ``accel(x, v)`` at these parameter values."""
        return self._bind("accel", values)

    def numpy_jac(self, values: Mapping[str, float]) -> Callable[[Array, Array], tuple]:
        """``jac(x, v) -> (df/dx, df/dv)`` at these parameter values."""
        dfdx, dfdv = self._bind("dfdx", values), self._bind("dfdv", values)
        return lambda x, v: (dfdx(x, v), dfdv(x, v))

    def latex(self, values: Mapping[str, float]) -> str:
        """The equation of motion ``\\ddot x + ... = 0`` with the parameters' values."""
        names = {X: self.coordinate, V: rf"\dot {self.coordinate}"}
        numbers = {p: sp.Float(values[p.name]) for p in self.parameters}
        rest = sp.latex(-self.accel.subs(numbers), symbol_names=names)
        sign = "" if rest.startswith("-") else "+ "
        return rf"\ddot {self.coordinate} {sign}{rest} = 0"

    def javascript(self, expr: sp.Expr | None = None) -> str:
        """The body of the browser's ``function (x, v, p)`` computing ``accel`` (or
        ``expr``, e.g. :meth:`potential`), the parameters read from ``p``."""
        reads = "".join(f"var {n} = p.{n}; " for n in self.names)
        return f"{reads}return {jscode(self.accel if expr is None else expr)};"

    def potential(self) -> sp.Expr:
        """``U(x) = -integral_0^x accel(s, 0) ds``: the potential of the restoring force.

        Examples
        --------
        >>> SmoothModel(-X - V, ()).potential()
        x**2/2
        """
        s = sp.Dummy("s", real=True)
        return -sp.integrate(self.accel.subs({V: 0, X: s}), (s, 0, X))

    def system(self, name: str, values: Mapping[str, float], **known: Any) -> System:
        """The :class:`~oscillators.core.system.System` at these (validated) values.

        ``known`` are the other fields of the system (``potential``, ``stiffness``, ...,
        and ``equation`` where a model prints its equation in a form of its own).
        """
        return self.bind(System, name, values, **known)

    def bind(self, cls: type, name: str, values: Mapping[str, float], **known: Any) -> Any:
        """Like :meth:`system`, for a subclass ``cls`` of System with fields of its own."""
        fields = {"equation": self.latex(values), "coordinate": self.coordinate, **known}
        return cls(name, self.numpy_accel(values), params=dict(values),
                   jac=self.numpy_jac(values), model=self, **fields)
