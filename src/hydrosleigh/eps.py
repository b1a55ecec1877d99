"""The Euler--Poincare--Suslov (EPS) equations on se(2)* and se(3)*.

A left-invariant system with kinetic energy ``1/2 xi^T I xi`` and left-invariant constraints
``<nu_i, xi> = 0`` evolves by (eq. E:Euler-Poincare-Suslov of the reference paper)

.. math:: \\dot\\mu = \\operatorname{ad}^*_{\\mathbb I^{-1}\\mu}\\,\\mu + \\sum_i \\lambda_i \\nu_i ,

the multipliers being fixed by the differentiated constraints: with ``N`` the matrix whose rows are the
``nu_i`` and ``f = ad*_xi mu``,

.. math:: (N \\mathbb I^{-1} N^T)\\,\\lambda = -N \\mathbb I^{-1} f .

Without constraints these are the Kirchhoff equations (eq. E:Kirchhoff_1_3D). Body-frame forces
(:mod:`hydrosleigh.forces`: gyroscopic, dissipative, external) add to ``f``; the multipliers then keep the
constraints exact with the forces included.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._validate import finite_vector, symmetric_positive_definite
from .errors import ConstraintError, HydrosleighError
from .forces import Force, as_force, total_force, total_power
from .lie import Algebra, get_algebra

INVARIANT_MEASURE_TOLERANCE = 1e-10


@dataclass(frozen=True)
class InvariantMeasure:
    """Outcome of Jovanovic's test for a smooth invariant measure (one constraint).

    ``residual`` is the part of ``ad*_{I^-1 nu} nu`` orthogonal to ``nu``, relative to
    ``|I^-1 nu| |nu|``; the measure exists iff it vanishes (``exists`` uses ``tolerance``).
    """

    exists: bool
    residual: float
    tolerance: float


@dataclass(frozen=True, eq=False)
class EPSSystem:
    """A rigid body in an ideal fluid with left-invariant linear constraints.

    Parameters
    ----------
    algebra : {"se2", "se3"}
        The Lie algebra.
    inertia : (n, n) array
        Total (body + added) inertia, symmetric positive definite, in the (omega, V) order.
    constraints : sequence of (n,) arrays
        Independent covectors ``nu_i`` (at most ``n - 1``): the body velocity obeys ``<nu_i, xi> = 0``.
    forces : sequence of :class:`~hydrosleigh.forces.Force` or callables ``f(t, xi)``
        Body-frame forces and torques added to the right-hand side (see :mod:`hydrosleigh.forces`).
    """

    algebra: str | Algebra
    inertia: np.ndarray
    constraints: tuple = ()
    forces: tuple = ()
    _inverse: np.ndarray = field(init=False, repr=False)
    _nu: np.ndarray = field(init=False, repr=False)
    _gram_inverse: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        algebra = get_algebra(self.algebra)
        object.__setattr__(self, "algebra", algebra)
        n = algebra.dim
        inertia = symmetric_positive_definite(self.inertia, "inertia", n)
        object.__setattr__(self, "inertia", inertia)
        rows = [finite_vector(nu, f"constraints[{i}]", n) for i, nu in enumerate(self.constraints)]
        if len(rows) > n - 1:
            raise ConstraintError(f"constraints: at most {n - 1} covectors on {algebra.name}, got {len(rows)}")
        nu = np.array(rows, dtype=np.float64).reshape(len(rows), n)
        if rows:
            singular = np.linalg.svd(nu, compute_uv=False)
            if singular[-1] <= 1e-12 * singular[0]:
                raise ConstraintError(
                    "constraints: the covectors are linearly dependent "
                    f"(smallest singular value {singular[-1]:.3g})"
                )
        inverse = np.linalg.inv(inertia)
        inverse = 0.5 * (inverse + inverse.T)
        object.__setattr__(self, "constraints", tuple(nu))
        object.__setattr__(self, "_inverse", inverse)
        object.__setattr__(self, "_nu", nu)
        gram = nu @ inverse @ nu.T
        object.__setattr__(self, "_gram_inverse", np.linalg.inv(gram) if rows else np.zeros((0, 0)))
        object.__setattr__(self, "forces", tuple(as_force(f, f"forces[{i}]") for i, f in enumerate(self.forces)))

    @property
    def conservative(self) -> bool:
        """True when no force can change the energy (none, or gyroscopic only)."""
        return not any(force.does_work for force in self.forces)

    def with_forces(self, *forces: Force) -> EPSSystem:
        """The same system with ``forces`` added to its own."""
        return EPSSystem(self.algebra, self.inertia, self.constraints, (*self.forces, *forces))

    # -- basic maps ---------------------------------------------------------------------------------
    @property
    def dim(self) -> int:
        return self.algebra.dim

    @property
    def inertia_inverse(self) -> np.ndarray:
        return self._inverse

    @property
    def constraint_matrix(self) -> np.ndarray:
        """The ``(n_constraints, dim)`` matrix whose rows are the covectors."""
        return self._nu

    def velocity(self, mu: np.ndarray) -> np.ndarray:
        """``xi = I^-1 mu`` (batched over leading axes)."""
        return np.asarray(mu, dtype=np.float64) @ self._inverse

    def momentum(self, xi: np.ndarray) -> np.ndarray:
        """``mu = I xi``."""
        return np.asarray(xi, dtype=np.float64) @ self.inertia

    def energy(self, mu: np.ndarray) -> np.ndarray:
        """``H = 1/2 mu^T I^-1 mu``."""
        mu = np.asarray(mu, dtype=np.float64)
        return 0.5 * np.einsum("...i,...i->...", mu, self.velocity(mu))

    def constraint_residual(self, xi: np.ndarray) -> np.ndarray:
        """``<nu_i, xi>`` for each constraint (shape ``(..., n_constraints)``)."""
        return np.asarray(xi, dtype=np.float64) @ self._nu.T

    # -- dynamics -----------------------------------------------------------------------------------
    def _force_and_multipliers(self, mu: np.ndarray, t=0.0) -> tuple[np.ndarray, np.ndarray]:
        """``ad*_{I^-1 mu} mu + f(t, xi)`` and the multipliers ``lambda = -G^-1 N I^-1 (ad* + f)``
        (``G = N I^-1 N^T``)."""
        mu = np.asarray(mu, dtype=np.float64)
        xi = self.velocity(mu)
        force = self.algebra.ad_star(xi, mu)
        if self.forces:
            force = force + total_force(self.forces, t, xi)
        return force, -(force @ self._inverse @ self._nu.T) @ self._gram_inverse.T

    def multipliers(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """The Lagrange multipliers ``lambda`` at ``mu`` (shape ``(..., n_constraints)``)."""
        return self._force_and_multipliers(mu, t)[1]

    def vector_field(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """``mu' = ad*_{I^-1 mu} mu + f(t, I^-1 mu) + sum_i lambda_i nu_i``."""
        if not self.constraints:
            mu = np.asarray(mu, dtype=np.float64)
            xi = self.velocity(mu)
            field_ = self.algebra.ad_star(xi, mu)
            return field_ + total_force(self.forces, t, xi) if self.forces else field_
        force, lam = self._force_and_multipliers(mu, t)
        return force + lam @ self._nu

    def power(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """``dH/dt = <f(t, xi), xi>``: the power of the forces (the constraint reaction does no work)."""
        return total_power(self.forces, t, self.velocity(mu))

    def project(self, mu: np.ndarray, energy: float | None = None) -> np.ndarray:
        """Project ``mu`` onto the constraint subspace (closest in the kinetic metric), then scale it to
        the energy level ``energy`` when given."""
        xi = self.velocity(mu)
        if self.constraints:
            residual = self.constraint_residual(xi)
            xi = xi - (residual @ self._gram_inverse.T) @ self._nu @ self._inverse
        mu_projected = self.momentum(xi)
        if energy is not None:
            current = self.energy(mu_projected)
            if current > 0.0:
                mu_projected = mu_projected * np.sqrt(energy / current)
        return mu_projected

    def check_initial_velocity(self, xi0, *, rtol: float = 1e-10) -> np.ndarray:
        """Validate an initial body velocity: finite, right length, satisfying the constraints."""
        xi0 = finite_vector(xi0, "initial velocity", self.dim)
        if self.constraints:
            residual = self.constraint_residual(xi0)
            scale = max(float(np.linalg.norm(xi0)), 1.0) * float(np.max(np.linalg.norm(self._nu, axis=1)))
            if np.max(np.abs(residual)) > rtol * scale:
                raise ConstraintError(
                    "initial velocity violates the constraints: residual <nu, xi0> = "
                    + ", ".join(f"{r:.6g}" for r in residual)
                )
        return xi0

    # -- invariant measure ----------------------------------------------------------------------------
    def invariant_measure(self, tolerance: float = INVARIANT_MEASURE_TOLERANCE) -> InvariantMeasure:
        """Jovanovic's criterion for a smooth invariant measure with one constraint.

        The EPS equations with one constraint ``nu`` preserve a smooth measure iff (reference paper,
        before eq. E:inv-measure-cond)

        .. math:: \\frac{1}{\\langle\\nu, \\mathbb I^{-1}\\nu\\rangle}
                  \\operatorname{ad}^*_{\\mathbb I^{-1}\\nu}\\nu + T = c\\,\\nu ,

        and ``T = 0`` since SE(2) and SE(3) are unimodular. In se(3) components this is eq.
        (E:inv-measure-cond): ``(a x U + F x W, F x U) = c (a, F)`` with ``(U, W) = I^-1 (a, F)``.
        """
        if len(self.constraints) != 1:
            raise ConstraintError(
                "invariant_measure: the criterion is implemented for exactly one constraint, "
                f"this system has {len(self.constraints)}"
            )
        nu = self._nu[0]
        xi_nu = self._inverse @ nu
        trace = np.array([self.algebra.module.trace_form(e) for e in np.eye(self.dim)])
        image = self.algebra.ad_star(xi_nu, nu) + float(nu @ xi_nu) * trace
        orthogonal = image - (image @ nu) / (nu @ nu) * nu
        residual = float(np.linalg.norm(orthogonal) / (np.linalg.norm(xi_nu) * np.linalg.norm(nu)))
        return InvariantMeasure(exists=residual <= tolerance, residual=residual, tolerance=tolerance)

    # -- integration --------------------------------------------------------------------------------
    def simulate(self, xi0, t, **options):
        """Integrate from the body velocity ``xi0`` at ``t = 0``; see :func:`hydrosleigh.simulate.integrate`."""
        from .simulate import integrate

        return integrate(self, xi0, t, **options)

    # -- the paper's special cases ------------------------------------------------------------------
    @classmethod
    def planar_sleigh(cls, inertia) -> EPSSystem:
        """The planar hydrodynamic Chaplygin sleigh: se(2), blade constraint ``v2 = 0`` (section 3)."""
        return cls("se2", inertia, constraints=[np.array([0.0, 0.0, 1.0])])

    @classmethod
    def underwater_sleigh(cls, inertia, fin_normal) -> EPSSystem:
        """The 3D underwater sleigh: ``a = 0``, a fin ``F . V = 0`` (section 2, case 2)."""
        fin = finite_vector(fin_normal, "fin_normal", 3)
        if not np.any(fin):
            raise HydrosleighError("fin_normal must be a non-zero vector")
        return cls("se3", inertia, constraints=[np.concatenate([np.zeros(3), fin])])

    @classmethod
    def suslov(cls, inertia, axis) -> EPSSystem:
        """The hydrodynamic Suslov problem: ``F = 0``, ``a . omega = 0`` (section 2, case 1)."""
        a = finite_vector(axis, "axis", 3)
        if not np.any(a):
            raise HydrosleighError("axis must be a non-zero vector")
        return cls("se3", inertia, constraints=[np.concatenate([a, np.zeros(3)])])

    def __repr__(self) -> str:
        return (f"EPSSystem(algebra={self.algebra.name!r}, constraints={len(self.constraints)}, "
                f"forces={len(self.forces)})")
