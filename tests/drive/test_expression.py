"""The safe expression evaluator: values against NumPy, symbolic derivatives against finite differences and
sympy, and hostile inputs refused with the field named."""

import warnings

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hydrosleigh.expression import ExpressionError, parse_expression
from hydrosleigh.models.laws import TimeLaw

CASES = [
    ("0.5*sin(2*t)", lambda t: 0.5 * np.sin(2 * t)),
    ("-t**2 + 3*t - 1/4", lambda t: -(t**2) + 3 * t - 0.25),
    ("exp(-t/3)*cos(pi*t) + e", lambda t: np.exp(-t / 3) * np.cos(np.pi * t) + np.e),
    ("sqrt(1 + t**2) - log(2 + cos(t))", lambda t: np.sqrt(1 + t**2) - np.log(2 + np.cos(t))),
    ("tanh(t) * abs(sin(t)) + tan(t/4)", lambda t: np.tanh(t) * np.abs(np.sin(t)) + np.tan(t / 4)),
    ("(1 + 0.1*t)**t / (2 + sin(t))", lambda t: (1 + 0.1 * t) ** t / (2 + np.sin(t))),
    ("+3 - -t", lambda t: 3 + t),
]
T = np.linspace(0.1, 3.0, 37)


@pytest.mark.parametrize(("text", "reference"), CASES)
def test_values_are_vectorised_and_match_numpy(text, reference):
    expression = parse_expression(text, "drive.torque")
    np.testing.assert_allclose(expression(T), reference(T), rtol=1e-14)
    assert expression(1.3) == pytest.approx(reference(1.3), rel=1e-14)


@pytest.mark.parametrize(("text", "reference"), CASES)
def test_symbolic_derivatives_against_sympy(text, reference):
    law = TimeLaw.from_expression(text, "drive.angle")
    t = sp.symbols("t", real=True)
    exact = sp.sympify(text.replace("abs", "Abs"), locals={"t": t, "e": sp.E, "pi": sp.pi})
    first = sp.lambdify(t, sp.diff(exact, t), "numpy")
    # abs'' carries a Dirac delta at the zeros of its argument, none of which lies on the grid
    second = sp.lambdify(t, sp.diff(exact, t, 2).replace(lambda x: isinstance(x, sp.DiracDelta), lambda x: 0), "numpy")
    np.testing.assert_allclose(law.derivative(T), first(T), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(law.second_derivative(T), second(T), rtol=1e-11, atol=1e-11)
    h = 1e-5  # and a central difference, independent of both
    np.testing.assert_allclose(law.derivative(T), (law(T + h) - law(T - h)) / (2 * h), rtol=1e-7, atol=1e-7)


HOSTILE = [
    ("__import__('os').system('true')", "not allowed"),
    ("t.__class__", "attribute"),
    ("().__class__.__bases__[0]", "Subscript"),
    ("sin.__globals__", "attribute"),
    ("open('x')", "open"),
    ("lambda t: t", "Lambda"),
    ("[t for t in (1, 2)]", "ListComp"),
    ("9**9**9", "exponent"),
    ("2**1000", "exponent"),
    ("x + 1", "'x'"),
    ("'abc'", "real numbers"),
    ("sin(t, 2)", "one argument"),
    ("sin(t=1)", "one argument"),
    ("t if t else 1", "IfExp"),
    ("t == 1", "Compare"),
    ("sin(t", "not a valid expression"),
    ("", "empty"),
    ("1j*t", "real numbers"),
    ("True + t", "real numbers"),
    ("(" * 400 + "t" + ")" * 400, "expression"),
    ("t+" * 400 + "t", "longer than"),
    ("1" * 400 + "*t", "too large"),  # an integer beyond float64 (found by trying)
    ("1e999*t", "not finite"),
    ("2t", "not a valid expression"),
]


@pytest.mark.parametrize(("text", "words"), HOSTILE)
def test_hostile_inputs_are_refused_naming_the_field(text, words):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # and no warning escapes
        with pytest.raises(ExpressionError, match="^drive.torque: ") as caught:
            parse_expression(text, "drive.torque")
    assert words in str(caught.value)


def test_non_finite_values_and_bad_types_are_errors():
    with pytest.raises(ExpressionError, match="drive.angle: .* not finite at t = 0"):
        parse_expression("1/t", "drive.angle")(np.array([0.0, 1.0]))
    with pytest.raises(ExpressionError, match="not finite"):
        parse_expression("exp(t)**60", "drive.torque")(20.0)
    with pytest.raises(ExpressionError, match="string"):
        parse_expression(3.0, "drive.torque")


@settings(max_examples=60, deadline=None)
@given(st.floats(-5, 5), st.floats(0.1, 4), st.floats(-3, 3))
def test_sine_expression_matches_the_sine_law(amplitude, frequency, t):
    text = f"{amplitude!r}*sin({frequency!r}*t)"
    law, sine = TimeLaw.from_expression(text, "drive.torque"), TimeLaw.sine(amplitude, frequency)
    for a, b in ((law(t), sine(t)), (law.derivative(t), sine.derivative(t)),
                 (law.second_derivative(t), sine.second_derivative(t))):
        assert a == pytest.approx(b, rel=1e-12, abs=1e-12)


@settings(max_examples=400, deadline=None)
@given(st.text(alphabet="t0123456789.e+-*/() sincoxplqrabh_,[]'", max_size=40))
def test_any_text_parses_or_is_refused_as_an_expression_error(text):
    try:
        expression = parse_expression(text, "drive.torque")
    except ExpressionError as exc:
        assert str(exc).startswith("drive.torque: ")
        return
    try:
        values = expression(T)
        rate = expression.derivative()(T)
    except ExpressionError:
        return
    assert np.all(np.isfinite(values)) and np.all(np.isfinite(rate))
