"""NACA 4-digit foils with a closed trailing edge."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import _number, _pair, _shape_error
from ._polyline import _simple_polyline
from .boundary import Evaluator, PiecewiseBoundary, _arc_length, _placed

__all__ = ["Naca4"]

# polynomial in s = sqrt(x/c): y_t = 5 t (0.2969 s - 0.1260 s^2 - 0.3516 s^4 + 0.2843 s^6 - 0.1036 s^8)
_NACA_THICKNESS = np.polynomial.Polynomial([0.0, 0.2969, -0.1260, 0.0, -0.3516, 0.0, 0.2843, 0.0, -0.1036])


@dataclass(frozen=True)
class Naca4:
    """A NACA 4-digit foil with a closed (sharp) trailing edge.

    Thickness (Abbott & von Doenhoff, *Theory of Wing Sections*, 1959, section 6.4, with the trailing-edge
    coefficient changed to close the edge) and camber, in chord units ``x`` in ``[0, 1]``:

    .. math::
        y_t = 5t\\,(0.2969\\sqrt x - 0.1260x - 0.3516x^2 + 0.2843x^3 - 0.1036x^4), \\qquad
        y_c = \\frac{m}{p^2}(2px - x^2)\\ (x < p), \\quad \\frac{m}{(1-p)^2}(1 - 2p + 2px - x^2)\\ (x\\ge p),

    surfaces ``x + i y_c \\pm i y_t e^{i\\theta}``, ``tan theta = y_c'``.

    Parameters
    ----------
    code : str
        Four digits ``"MPTT"``: camber ``m = M/100`` at ``p = P/10``, thickness ``t = TT/100``.
    chord : float
        Chord length.
    center : (2,)
        Body coordinates of the mid-chord point.
    orientation : float
        Angle from E1 to the chord line, pointing from the leading to the trailing edge.

    The sharp trailing edge is a corner, and the leading edge and the point of maximum camber are
    curvature jumps: the solver grades its mesh towards all of them.
    """

    code: str
    chord: float = 1.0
    center: tuple = (0.0, 0.0)
    orientation: float = 0.0

    def __post_init__(self):
        code = self.code
        if isinstance(code, int) and not isinstance(code, bool):
            code = f"{code:04d}"
        if not isinstance(code, str) or len(code) != 4 or not code.isdigit():
            raise _shape_error("code", f"must be four digits such as \"2412\", got {self.code!r}")
        m, p, t = int(code[0]) / 100.0, int(code[1]) / 10.0, int(code[2:]) / 100.0
        if t <= 0.0:
            raise _shape_error("code", f"has zero thickness ({code!r})")
        if (m > 0.0) != (p > 0.0):
            raise _shape_error("code", f"needs both a camber and its position, or neither ({code!r})")
        object.__setattr__(self, "code", code)
        object.__setattr__(self, "chord", _number(self.chord, "chord", positive=True))
        object.__setattr__(self, "center", _pair(self.center, "center"))
        object.__setattr__(self, "orientation", _number(self.orientation, "orientation"))
        outline = np.concatenate([seg(np.linspace(0.0, 1.0, 40, endpoint=False))[0]
                                  for seg in self._local_segments()])
        _simple_polyline(np.column_stack([outline.real, outline.imag]), "code", what="point")

    @property
    def camber(self) -> tuple[float, float, float]:
        """``(m, p, t)``: maximum camber, its chordwise position, thickness (chord units)."""
        return int(self.code[0]) / 100.0, int(self.code[1]) / 10.0, int(self.code[2:]) / 100.0

    def _camber_line(self, x, front: bool):
        m, p, _ = self.camber
        if m == 0.0:
            return np.zeros_like(x), np.zeros_like(x), np.zeros_like(x)
        k = m / p**2 if front else m / (1.0 - p) ** 2
        base = 0.0 if front else 1.0 - 2.0 * p
        return k * (base + 2.0 * p * x - x * x), 2.0 * k * (p - x), np.full_like(x, -2.0 * k)

    def _surface(self, s_start: float, s_stop: float, side: float, front: bool) -> Evaluator:
        """A piece of surface ``side`` (+1 upper, -1 lower) between ``s = sqrt(x)`` = start and stop."""
        thickness = 5.0 * self.camber[2] * _NACA_THICKNESS
        d_thickness, d2_thickness = thickness.deriv(1), thickness.deriv(2)
        ds = s_stop - s_start

        def evaluate(u):
            s = s_start + ds * np.asarray(u, dtype=np.float64)
            x, dx, d2x = s * s, 2.0 * s * ds, np.full_like(s, 2.0 * ds * ds)
            yc, dyc, d2yc = self._camber_line(x, front)
            theta = np.arctan(dyc)
            dtheta_dx = d2yc / (1.0 + dyc**2)
            d2theta_dx2 = -2.0 * dyc * d2yc**2 / (1.0 + dyc**2) ** 2
            th_u, th_uu = dtheta_dx * dx, d2theta_dx2 * dx * dx + dtheta_dx * d2x
            yt, yt_u, yt_uu = thickness(s), d_thickness(s) * ds, d2_thickness(s) * ds * ds
            e = side * 1j * np.exp(1j * theta)
            z = x + 1j * yc + e * yt
            dz = dx * (1.0 + 1j * dyc) + e * (yt_u + 1j * yt * th_u)
            d2z = (d2x * (1.0 + 1j * dyc) + 1j * dx * dx * d2yc
                   + e * (yt_uu + 2j * yt_u * th_u + 1j * yt * th_uu - yt * th_u**2))
            return z, dz, d2z

        return evaluate

    def _local_segments(self) -> tuple[Evaluator, ...]:
        """Counterclockwise from the trailing edge: upper surface to the leading edge, then lower."""
        _, p, _ = self.camber
        if p == 0.0:
            return self._surface(1.0, 0.0, 1.0, False), self._surface(0.0, 1.0, -1.0, False)
        sp = math.sqrt(p)
        return (self._surface(1.0, sp, 1.0, False), self._surface(sp, 0.0, 1.0, True),
                self._surface(0.0, sp, -1.0, True), self._surface(sp, 1.0, -1.0, False))

    def boundary(self) -> PiecewiseBoundary:
        scale = self.chord

        def chord_units(segment):
            def local(u):
                z, dz, d2z = segment(u)
                return scale * (z - 0.5), scale * dz, scale * d2z

            return _placed(local, self.center, self.orientation)

        segments = tuple(chord_units(seg) for seg in self._local_segments())
        return PiecewiseBoundary(segments, tuple(_arc_length(seg) for seg in segments))

