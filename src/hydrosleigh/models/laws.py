"""Scalar input laws of time for the drive: a torque or a rotor angle ``u(t)`` with its derivatives.

A law carries its first two derivatives when they are known in closed form (a sinusoid, or an
expression differentiated symbolically by :mod:`hydrosleigh.expression`); a prescribed rotor angle needs
both (the rotor's momentum is ``J_r theta'`` and its rate of change ``J_r theta''``). ``period`` is what
the user states; nothing here guesses it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._validate import finite_float
from ..errors import HydrosleighError
from ..expression import parse_expression

__all__ = ["TimeLaw", "as_time_law"]


@dataclass(frozen=True, eq=False)
class TimeLaw:
    """``u(t)``, vectorised over NumPy arrays of times.

    Parameters
    ----------
    value : callable
        ``value(t) -> array`` broadcasting like ``t``.
    rate, acceleration : callable, optional
        ``u'(t)`` and ``u''(t)``.
    period : float, optional
        The period of ``u`` (positive), when it is periodic.
    name : str
        The field the law comes from, used in error messages.
    """

    value: Callable
    rate: Callable | None = None
    acceleration: Callable | None = None
    period: float | None = None
    name: str = "input"
    #: amplitude and angular frequency of a sinusoid (``None`` for other laws)
    amplitude: float | None = None
    frequency: float | None = None

    def __post_init__(self):
        for label in ("value", "rate", "acceleration"):
            function = getattr(self, label)
            if function is not None and not callable(function):
                raise HydrosleighError(f"{self.name}: {label} must be a callable of t")
        if self.value is None:
            raise HydrosleighError(f"{self.name}: a law needs a value")
        if self.period is not None:
            object.__setattr__(self, "period", finite_float(self.period, f"{self.name} period", positive=True))

    def __call__(self, t):
        return self._evaluate(self.value, t, "value")

    def derivative(self, t):
        if self.rate is None:
            raise HydrosleighError(f"{self.name}: the law's derivative is not known (give rate=)")
        return self._evaluate(self.rate, t, "derivative")

    def second_derivative(self, t):
        if self.acceleration is None:
            raise HydrosleighError(f"{self.name}: the law's second derivative is not known (give acceleration=)")
        return self._evaluate(self.acceleration, t, "second derivative")

    def _evaluate(self, function, t, what):
        if isinstance(t, float | int) and not isinstance(t, bool):
            value = float(function(float(t)))
            if not math.isfinite(value):
                raise HydrosleighError(f"{self.name}: the {what} is not finite at t = {t:g}")
            return value
        t = np.asarray(t, dtype=np.float64)
        out = np.broadcast_to(np.asarray(function(t), dtype=np.float64), t.shape)
        if not np.all(np.isfinite(out)):
            raise HydrosleighError(f"{self.name}: the {what} is not finite at some t in [{t.min():g}, {t.max():g}]")
        return out

    @property
    def has_derivatives(self) -> bool:
        return self.rate is not None and self.acceleration is not None

    @classmethod
    def sine(cls, amplitude: float, frequency: float, phase: float = 0.0, offset: float = 0.0,
             name: str = "input") -> TimeLaw:
        """``u(t) = offset + amplitude sin(frequency t + phase)`` (angular frequency), period ``2 pi / frequency``."""
        a = finite_float(amplitude, f"{name} amplitude")
        w = finite_float(frequency, f"{name} frequency", positive=True)
        p = finite_float(phase, f"{name} phase")
        c = finite_float(offset, f"{name} offset")
        return cls(
            value=lambda t: c + a * np.sin(w * t + p),
            rate=lambda t: a * w * np.cos(w * t + p),
            acceleration=lambda t: -a * w * w * np.sin(w * t + p),
            period=2.0 * np.pi / w, name=name, amplitude=a, frequency=w,
        )

    @classmethod
    def constant(cls, value: float, name: str = "input") -> TimeLaw:
        c = finite_float(value, name)
        return cls(value=lambda t: np.full(np.shape(t), c), rate=lambda t: np.zeros(np.shape(t)),
                   acceleration=lambda t: np.zeros(np.shape(t)), name=name)

    @classmethod
    def from_expression(cls, text: str, name: str = "input", period: float | None = None) -> TimeLaw:
        """A law from a safe expression of ``t`` (:mod:`hydrosleigh.expression`), with its derivatives
        computed symbolically; errors name the field ``name``."""
        value = parse_expression(text, name)
        rate = value.derivative()
        return cls(value=value, rate=rate, acceleration=rate.derivative(), period=period, name=name)

    def scaled(self, amplitude: float = 1.0, frequency: float = 1.0) -> TimeLaw:
        """``A u(W t)``: the same law with its amplitude and its frequency multiplied (period divided by ``W``)."""
        a = finite_float(amplitude, f"{self.name} amplitude")
        w = finite_float(frequency, f"{self.name} frequency", positive=True)
        value, rate, acceleration = self.value, self.rate, self.acceleration
        return TimeLaw(
            value=lambda t: a * value(w * t),
            rate=None if rate is None else (lambda t: a * w * rate(w * t)),
            acceleration=None if acceleration is None else (lambda t: a * w * w * acceleration(w * t)),
            period=None if self.period is None else self.period / w, name=self.name,
            amplitude=None if self.amplitude is None else a * self.amplitude,
            frequency=None if self.frequency is None else w * self.frequency,
        )


def as_time_law(value, name: str) -> TimeLaw | None:
    """A :class:`TimeLaw` from a law, a number (a constant) or a callable of ``t``; ``None`` stays ``None``."""
    if value is None or isinstance(value, TimeLaw):
        return value
    if callable(value):
        return TimeLaw(value, name=name)
    return TimeLaw.constant(value, name=name)
