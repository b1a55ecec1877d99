"""A self-contained HTML report of a sleigh: figures, inertia tensor, asymptotic data, verification.

The page needs nothing but a browser: figures are embedded as base64 PNG, styles are inline, there are
no scripts and no external URLs. The asymptotic data are listed with the formulas used and the equations
of the reference paper they come from, including the two documented discrepancies with the paper (the
rotational added inertia of the ellipse and the stability eigenvalue). The verification compares the
explicit solution with a numerical integration of the EPS equations on the same time grid.
"""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass

import numpy as np

from . import __version__
from ._citation import REFERENCE
from ._format import fmt
from .errors import HydrosleighError
from .io.atomic import atomic_write_text
from .sleigh.explicit import TRANSITION

__all__ = ["render_report", "write_report", "verify", "Verification", "FORMULAS", "DISCREPANCIES", "fmt"]

TITLE = "hydrosleigh report"

# (field of Asymptotics, label, formula, where it comes from)
FORMULAS = (
    ("D", "D", "D = M J − L<sub>2</sub><sup>2</sup> > 0", "after eq. (16), §3"),
    ("E", "E", "E = J Z<sup>2</sup> + 2 L<sub>1</sub> L<sub>2</sub> Z + M L<sub>1</sub><sup>2</sup>",
     "eq. (19), Proposition 3.2"),
    ("alpha", "α", "α = −D Z / E", "eq. (21), §4"),
    ("beta", "β", "β = D L<sub>1</sub> / E", "eq. (21)"),
    ("c1", "c<sub>1</sub>", "c<sub>1</sub> = √D (Z L<sub>2</sub> + M L<sub>1</sub>) / E", "eq. (21)"),
    ("c2", "c<sub>2</sub>", "c<sub>2</sub> = √D (L<sub>1</sub> L<sub>2</sub> + Z J) / E", "eq. (21)"),
    ("stability_rate", "E / D",
     "nonzero eigenvalue at the equilibrium s(−Z, L<sub>1</sub>) is −s E / D: s > 0 stable, s < 0 unstable",
     "Proposition 3.2, corrected: the paper states −s E"),
    ("radius", "r", "r = |L<sub>1</sub> / Z|", "eq. (18), §3"),
    ("center_point", "C (body)", "C = (0, β/α) = (0, −L<sub>1</sub>/Z), the centre of both limit circles",
     "Proposition 4.1"),
    ("center_distance", "d",
     "d<sup>2</sup> = (2πD / Z<sup>2</sup>) · α / (c<sub>1</sub><sup>2</sup> + α<sup>2</sup>) · "
     "(cosh απ − cos c<sub>1</sub>π) / sinh απ", "Theorem 4.2, eq. (25)"),
    ("turning_angle", "Δφ", "Δφ = σ c<sub>1</sub> π (Z = 0: angle between the limit straight lines)",
     "eq. (23), end of §4"),
    ("loops", "loops", "⌊|Δφ| / 2π⌋", "end of §4"),
    ("limit_rotation", "rotation, t → +∞", "sense of lim ω = Aα = −A D Z / E", "eqs. (20), (21)"),
    ("past_rotation", "rotation, t → −∞", "sense of −Aα", "eqs. (20), (21)"),
    ("has_invariant_measure", "invariant measure", "exists iff L<sub>1</sub> = Z = 0", "eq. (13), §3"),
    ("energy", "H", "H = ½ (J ω<sup>2</sup> + M v<sub>1</sub><sup>2</sup> − 2 L<sub>2</sub> ω v<sub>1</sub>)", "§3"),
    ("A", "A", "H = D<sup>2</sup> A<sup>2</sup> / (2E), A ≥ 0", "after eq. (21)"),
    ("sigma", "σ", "branch ±1: sign of L<sub>1</sub>ω + Z v<sub>1</sub>", "eq. (20)"),
    ("time_shift", "t<sub>0</sub>", "the centre of the transition, T = A (t − t<sub>0</sub>)",
     "eq. (20), time origin"),
    ("limit_centers", "centres (plane)", "limit positions of C for t → −∞ and t → +∞",
     "Proposition 4.1 (the drift series of C; quadrature where it does not converge)"),
)

DISCREPANCIES = (
    "Added inertia of the ellipse: the rotational entry is ρπ(A<sup>2</sup> − B<sup>2</sup>)<sup>2</sup>/8, "
    "not /4 as in eq. (15) of the paper (Lamb §72; confirmed by a "
    "boundary-element solution and the flat-plate limit ρπA<sup>4</sup>/8). hydrosleigh uses /8.",
    "Stability of the equilibria: the nonzero eigenvalue of the linearisation at s(−Z, L<sub>1</sub>) is "
    "−sE/D, not −sE as stated in Proposition 3.2 (the paper's matrix drops the factor 1/D of eq. "
    "(16)). The conclusion (s > 0 stable) is unchanged.",
)

_STYLE = """
body { font-family: sans-serif; max-width: 60em; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { color: #1f4e79; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
td, th { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #eef3f8; } td.num { font-family: monospace; text-align: right; white-space: nowrap; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; } .note { background: #fff8e1; padding: 0.5em 1em; }
"""


@dataclass(frozen=True)
class Verification:
    """The explicit solution against a numerical integration on the same grid (maxima over the grid)."""

    omega: float
    v1: float
    phi: float
    position: float
    energy_drift: float
    constraint_residual: float

    def rows(self):
        return (
            ("max |Δω|", self.omega), ("max |Δv<sub>1</sub>|", self.v1), ("max |Δφ|", self.phi),
            ("max |ΔP| (position of the contact point)", self.position),
            ("relative energy drift of the integration", self.energy_drift),
            ("max |v<sub>2</sub>| of the integration (constraint)", self.constraint_residual),
        )


def verify(exact, numeric) -> Verification:
    """Compare an exact and a numerical :class:`~hydrosleigh.Trajectory` sampled on the same grid."""
    return Verification(
        omega=float(np.max(np.abs(exact.omega - numeric.omega))),
        v1=float(np.max(np.abs(exact.v1 - numeric.v1))),
        phi=float(np.max(np.abs(exact.phi - numeric.phi))),
        position=float(np.max(np.hypot(exact.x - numeric.x, exact.y - numeric.y))),
        energy_drift=numeric.energy_drift,
        constraint_residual=numeric.max_constraint_residual,
    )


def _figure_html(figure, caption: str) -> str:
    from .plots._files import figure_bytes

    data = base64.b64encode(figure_bytes(figure, "png", dpi=90)).decode("ascii")
    return (f'<figure><img alt="{html.escape(caption)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _opening(title: str, source: str) -> list[str]:
    """The title and the source line every report starts with."""
    return [f"<h1>{html.escape(title)}</h1>",
            f"<p>Source: {html.escape(source or 'library objects')}; hydrosleigh {__version__}.</p>"]


def _document(title: str, parts) -> str:
    """The HTML document around a report's ``parts``."""
    body = "\n".join(parts)
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{_STYLE}</style></head><body>\n{body}\n</body></html>\n")


def _report_asymptotics(sleigh, initial, times):
    """The asymptotic data a report shows: of ``initial`` when given (then ``times`` is required)."""
    if initial is not None and times is None:
        raise HydrosleighError("report: a time grid (times) is needed with initial data")
    if initial is None:
        return sleigh.asymptotics()
    return sleigh.asymptotics(initial.omega, initial.v1, initial.phi, initial.x, initial.y)


def _table(header, rows) -> str:
    head = "".join(f"<th>{cell}</th>" for cell in header)
    body = "".join("<tr>" + "".join(rows_cells) + "</tr>" for rows_cells in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _inertia_section(sleigh, geometry) -> str:
    matrix = sleigh.inertia.matrix
    labels = ("ω", "v<sub>1</sub>", "v<sub>2</sub>")
    rows = [[f"<th>{label}</th>"] + [f'<td class="num">{fmt(v)}</td>' for v in row]
            for label, row in zip(labels, matrix, strict=True)]
    names = [[f"<td>{name}</td>", f'<td class="num">{fmt(value)}</td>']
             for name, value in sleigh.inertia.as_dict().items()]
    parts = ["<h2>Inertia tensor</h2>",
             "<p>Total (body + fluid) inertia about the contact point P in blade axes, in the paper's layout "
             "[[J, −L<sub>2</sub>, L<sub>1</sub>], [−L<sub>2</sub>, M, Z], [L<sub>1</sub>, Z, N]] (§3), "
             "order (ω, v<sub>1</sub>, v<sub>2</sub>):</p>",
             _table(("",) + labels, rows), _table(["entry", "value"], names)]
    if geometry is not None:
        fields = {name: getattr(geometry, name) for name in ("semi_axes", "mass", "inertia", "center_of_mass",
                                                                "blade_angle", "center", "density")
                  if hasattr(geometry, name)}
        parts += ["<h3>Geometry</h3>", _table(["parameter", "value"], [
            [f"<td>{html.escape(name)}</td>", f'<td class="num">{fmt(value)}</td>'] for name, value in fields.items()
        ])]
    return "".join(parts)


def _asymptotics_section(asymptotics) -> str:
    rows = []
    for name, label, formula, where in FORMULAS:
        value = getattr(asymptotics, name)
        if value is None and name in ("energy", "A", "sigma", "time_shift", "limit_centers"):
            continue
        rows.append([f"<td>{label}</td>", f'<td class="num" id="value-{name}">{html.escape(fmt(value))}</td>',
                     f"<td>{formula}</td>", f"<td>{where}</td>"])
    notes = "".join(f"<li>{text}</li>" for text in DISCREPANCIES)
    return ("<h2>Asymptotic data</h2>" + _table(["quantity", "value", "formula", "in [1]"], rows)
            + f"<p>Sections, equations and propositions as numbered in {html.escape(REFERENCE)}</p>"
            + f'<div class="note"><p>Documented discrepancies with [1]:</p><ul>{notes}</ul></div>')


def _verification_section(verification: Verification, times) -> str:
    rows = [[f"<td>{label}</td>", f'<td class="num">{value:.3e}</td>'] for label, value in verification.rows()]
    return ("<h2>Verification</h2><p>Explicit solution (eqs. (20)–(22) of [1]; positions by Gauss–Legendre "
            "quadrature) against the numerical integration of the Euler–Poincaré–Suslov equations with "
            f"reconstruction (SciPy DOP853, rtol 1e-10, atol 1e-12), {len(times)} samples, t in "
            f"[{fmt(times[0])}, {fmt(times[-1])}].</p>" + _table(["residual", "value"], rows))


def _initial_section(initial, regime: str) -> str:
    rows = [[f"<td>{name}</td>", f'<td class="num">{fmt(getattr(initial, name))}</td>']
            for name in ("omega", "v1", "phi", "x", "y")]
    return (f"<h2>Initial data (t = 0)</h2>{_table(['', 'value'], rows)}"
            f"<p>Regime of the explicit solution: {html.escape(regime)}.</p>")


def _diagram_html(geometry) -> list[str]:
    from .plots import sleigh_diagram
    from .sleigh import EllipticSleigh

    if not isinstance(geometry, EllipticSleigh):
        return []
    return [_figure_html(sleigh_diagram(geometry), "The elliptic sleigh in its body frame (cf. Fig. 1).")]


def _motion_sections(sleigh, initial, times, geometry, asymptotics) -> list[str]:
    from .plots import path_figure, phase_portrait, timeseries_figure
    from .plots.phase import portrait_states

    state = (initial.omega, initial.v1)
    args = (initial.omega, initial.v1, times, initial.phi, initial.x, initial.y)
    exact = sleigh.trajectory(*args, method="exact")
    numeric = sleigh.trajectory(*args, method="numeric")
    sol = sleigh.solution(initial.omega, initial.v1, initial.phi)
    states = portrait_states(sleigh, state)
    return [
        _initial_section(initial, sol.regime),
        "<h2>Figures</h2>",
        *_diagram_html(geometry),
        _figure_html(phase_portrait(sleigh, states), "Reduced phase portrait (cf. Fig. 2a of the paper): the "
                     "energy ellipse through the initial data (its two arcs: the solution through the data and the "
                     "one through the opposite state) and ellipses of half and one and a half its size."),
        _figure_html(path_figure(exact, asymptotics, geometry), "Path of the contact point with the body at "
                     "intervals and the limit circles (cf. Fig. 2b)."),
        _figure_html(timeseries_figure(exact, numeric), "Exact solution (solid) and numerical integration "
                     "(dashed) against time."),
        _verification_section(verify(exact, numeric), times),
    ]


def render_report(sleigh, initial=None, times=None, geometry=None, *, source: str = "", title: str = TITLE) -> str:
    """The report as one HTML document (a string).

    Parameters
    ----------
    sleigh : hydrosleigh.PlanarSleigh
    initial : object with ``omega, v1, phi, x, y``, optional
        The state at ``t = 0`` (e.g. ``Scenario.initial``). Without it the report has the tensor and the
        initial-data-free asymptotic data only.
    times : (N,) array, optional
        The time grid of the trajectories and of the verification; needed with ``initial``.
    geometry : EllipticSleigh or RigidSleigh, optional
        Drawn in the path figure and listed.
    source : str
        Where the data came from (a scenario path), printed at the top.
    title : str
    """
    asymptotics = _report_asymptotics(sleigh, initial, times)
    parts = [*_opening(title, source), _inertia_section(sleigh, geometry), _asymptotics_section(asymptotics)]
    if initial is not None:
        parts += _motion_sections(sleigh, initial, np.asarray(times), geometry, asymptotics)
    else:
        parts.append("<p>No initial data: no trajectory, figures of the motion or verification.</p>")
    if asymptotics.regime not in (None, TRANSITION):
        parts.append(f"<p>The motion is {html.escape(asymptotics.regime)}: no transition between limit motions.</p>")
    return _document(title, parts)


def write_report(path, sleigh, initial=None, times=None, geometry=None, *, source: str = "", title: str = TITLE):
    """Write :func:`render_report` to ``path`` atomically (a temporary file beside it, then renamed).

    Returns
    -------
    pathlib.Path
    """
    return atomic_write_text(path, render_report(sleigh, initial, times, geometry, source=source, title=title))
