"""The Euler--Poincare--Suslov (EPS) equations on se(2)* and se(3)*.

A left-invariant system with kinetic energy ``1/2 xi^T I xi`` and left-invariant constraints
``<nu_i, xi> = 0`` evolves by the Euler--Poincare--Suslov equations, eq. (10) of [1]_,

.. math:: \\dot\\mu = \\operatorname{ad}^*_{\\mathbb I^{-1}\\mu}\\,\\mu + \\sum_i \\lambda_i \\nu_i ,

the multipliers being fixed by the differentiated constraints: with ``N`` the matrix whose rows are the
``nu_i`` and ``f = ad*_xi mu``,

.. math:: (N \\mathbb I^{-1} N^T)\\,\\lambda = -N \\mathbb I^{-1} f ,

so that ``mu' = P f`` with the projector ``P = 1 - N^T (N I^-1 N^T)^-1 N I^-1``. Without constraints these
are the Kirchhoff equations, eq. (6) of [1]_. Body-frame forces (:mod:`hydrosleigh.forces`: gyroscopic,
dissipative, external) add to ``f``; the multipliers then keep the constraints exact with the forces
included.

The maps ``I^-1``, ``N``, ``(N I^-1 N^T)^-1``, ``P`` and the quadratic form of ``P ad*`` are held by an
:class:`EPSOperators`, whose arrays may carry leading axes: a stack of systems (the batch integrator of
:mod:`hydrosleigh.batch_eps`) runs the same code as one system.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
.. [2] B. Jovanovic, "Non-holonomic geodesic flows on Lie groups and the integrable Suslov problem on
   SO(4)", J. Phys. A: Math. Gen. 31 (1998) 1415-1422.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._validate import checked_options, finite_float, finite_vector, symmetric_positive_definite
from .errors import ConstraintError, HydrosleighError
from .forces import Force, GyroscopicForce, LinearDamping, as_force, total_force, total_power
from .lie import Algebra, get_algebra

__all__ = ["EPSSystem", "EPSOperators", "InvariantMeasure", "INVARIANT_MEASURE_TOLERANCE", "MAX_GRAM_CONDITION"]

INVARIANT_MEASURE_TOLERANCE = 1e-10
# The multipliers solve (N I^-1 N^T) lambda = ...; above this condition number of the (row-scaled) Gram
# matrix they would keep fewer than ~6 of float64's 16 digits, and the constraints count as dependent.
MAX_GRAM_CONDITION = 1e10


_ARRAYS = ("inertia", "inverse", "constraints", "gram_inverse", "projector", "quadratic", "force_matrix")


def _apply(matrix: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """``matrix @ vector`` over the last axes, broadcasting leading axes (plain matmul when unbatched)."""
    if matrix.ndim == 2:
        return vector @ matrix.T
    return np.einsum("...ij,...j->...i", matrix, vector)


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
class EPSOperators:
    """The maps of EPS systems of one algebra; every array may carry the same leading (batch) axes.

    ``inertia`` and ``inverse`` ``(..., d, d)`` are ``I`` and ``I^-1``; ``constraints`` ``(..., k, d)`` the
    rows ``nu_i`` of ``N``; ``gram_inverse`` ``(..., k, k)`` is ``(N I^-1 N^T)^-1``; ``projector``
    ``(..., d, d)`` is ``P = 1 - N^T (N I^-1 N^T)^-1 N I^-1`` (the constrained rate is ``P f``);
    ``quadratic`` ``(..., d, d, d)`` is ``Q`` with ``P ad*_{I^-1 mu} mu = Q_ilk mu_l mu_k``;
    ``force_matrix`` ``(..., d, d)`` is ``F`` of linear forces ``f = F xi`` carried by a stack (the batch
    integrator), ``None`` for none.
    """

    algebra: Algebra
    inertia: np.ndarray
    inverse: np.ndarray
    constraints: np.ndarray
    gram_inverse: np.ndarray
    projector: np.ndarray
    quadratic: np.ndarray
    force_matrix: np.ndarray | None = None

    @classmethod
    def build(cls, algebra: Algebra, inertia: np.ndarray, constraints: np.ndarray) -> EPSOperators:
        """The operators of one system (validated ``inertia`` and ``(k, d)`` ``constraints``)."""
        d = algebra.dim
        inverse = np.linalg.inv(inertia)
        inverse = 0.5 * (inverse + inverse.T)
        gram_inverse = _gram_inverse(constraints, inverse)
        projector = np.eye(d) - constraints.T @ gram_inverse @ constraints @ inverse
        basis = np.eye(d)
        structure = np.stack([np.stack([algebra.ad_star(basis[j], basis[k]) for k in range(d)], axis=1)
                              for j in range(d)], axis=1)  # ad*_xi mu = C_ijk xi_j mu_k
        quadratic = np.einsum("im,mjk,jl->ilk", projector, structure, inverse)
        return cls(algebra, inertia, inverse, constraints, gram_inverse, projector, quadratic)

    @classmethod
    def stack(cls, operators, force_matrices=None) -> EPSOperators:
        """One set of operators with a leading axis from several of one algebra and constraint count."""
        operators = list(operators)
        arrays = [np.stack([getattr(op, name) for op in operators]) for name in _ARRAYS[:-1]]
        forces = None
        if force_matrices is not None and any(m is not None for m in force_matrices):
            d = operators[0].algebra.dim
            forces = np.stack([np.zeros((d, d)) if m is None else m for m in force_matrices])
        return cls(operators[0].algebra, *arrays, forces)

    def _map(self, function) -> EPSOperators:
        return EPSOperators(self.algebra, *(None if (a := getattr(self, n)) is None else function(a) for n in _ARRAYS))

    def take(self, rows) -> EPSOperators:
        """The operators of the systems ``rows`` of a stack."""
        return self._map(lambda a: a[rows])

    def per_sample(self) -> EPSOperators:
        """A stack's operators with a length-1 axis after the system axis (to broadcast against samples)."""
        return self._map(lambda a: a[:, None])

    def velocity(self, mu: np.ndarray) -> np.ndarray:
        """``xi = I^-1 mu``."""
        return _apply(self.inverse, np.asarray(mu, dtype=np.float64))

    def momentum(self, xi: np.ndarray) -> np.ndarray:
        """``mu = I xi``."""
        return _apply(self.inertia, np.asarray(xi, dtype=np.float64))

    def energy(self, mu: np.ndarray) -> np.ndarray:
        """``H = 1/2 mu^T I^-1 mu``."""
        mu = np.asarray(mu, dtype=np.float64)
        return 0.5 * np.einsum("...i,...i->...", mu, self.velocity(mu))

    def constraint_residual(self, xi: np.ndarray) -> np.ndarray:
        """``<nu_i, xi>`` (shape ``(..., k)``)."""
        return _apply(self.constraints, np.asarray(xi, dtype=np.float64))

    def linear_force(self, xi: np.ndarray) -> np.ndarray | None:
        """``F xi`` of the stacked linear forces, or ``None``."""
        return None if self.force_matrix is None else _apply(self.force_matrix, xi)

    def rate(self, mu: np.ndarray, force: np.ndarray | None = None) -> np.ndarray:
        """``mu' = P (ad*_{I^-1 mu} mu + force)``, the EPS vector field."""
        mu = np.asarray(mu, dtype=np.float64)
        d = mu.shape[-1]
        if self.quadratic.ndim == 3:
            partial = (mu @ self.quadratic.reshape(d * d, d).T).reshape(mu.shape + (d,))
        else:
            partial = (self.quadratic.reshape(self.quadratic.shape[:-3] + (d * d, d)) @ mu[..., None])
            partial = partial.reshape(partial.shape[:-2] + (d, d))
        rate = (partial @ mu[..., None])[..., 0]  # Q_ilk mu_k, then times mu_l
        return rate if force is None else rate + _apply(self.projector, force)

    def multipliers(self, force: np.ndarray) -> np.ndarray:
        """``lambda = -(N I^-1 N^T)^-1 N I^-1 f`` for the total unconstrained rate ``f`` (shape ``(..., k)``)."""
        return -_apply(self.gram_inverse, self.constraint_residual(self.velocity(force)))

    def project(self, mu: np.ndarray, energy=None) -> np.ndarray:
        """``mu`` moved onto the constraint subspace (closest in the kinetic metric), then scaled to the
        energy ``energy`` (broadcasting; ``None`` or NaN entries: no scaling)."""
        xi = self.velocity(mu)
        if self.constraints.shape[-2]:
            correction = _apply(self.gram_inverse, self.constraint_residual(xi))
            xi = xi - self.velocity(np.einsum("...k,...kd->...d", correction, self.constraints))
        projected = self.momentum(xi)
        if energy is None:
            return projected
        energy = np.asarray(energy, dtype=np.float64)
        current = self.energy(projected)
        scalable = (current > 0.0) & np.isfinite(energy)
        factor = np.sqrt(np.where(scalable, energy, 1.0) / np.where(scalable, current, 1.0))
        return projected * factor[..., None]


def _gram_inverse(constraints: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """``(N I^-1 N^T)^-1``, refusing covectors the solve cannot separate.

    The rows are scaled to unit kinetic length first (``G_ii = 1``, which makes the condition number a
    measure of the angles between the constraints, not of their units); the inverse is computed from the
    scaled matrix, so the test and the solve see the same numbers.
    """
    k = constraints.shape[0]
    if k == 0:
        return np.zeros((0, 0))
    gram = constraints @ inverse @ constraints.T
    gram = 0.5 * (gram + gram.T)
    lengths = np.sqrt(np.diag(gram))
    if not np.all(lengths > 0.0):
        zero = int(np.argmin(lengths))
        raise ConstraintError(f"constraints[{zero}] is the zero covector")
    scaled = gram / np.outer(lengths, lengths)
    eigenvalues = np.linalg.eigvalsh(scaled)
    condition = eigenvalues[-1] / eigenvalues[0] if eigenvalues[0] > 0.0 else np.inf
    if not condition <= MAX_GRAM_CONDITION:
        raise ConstraintError(
            "constraints: the covectors are linearly dependent or nearly so (condition number of the "
            f"Gram matrix N I^-1 N^T with unit rows {condition:.3g}, more than {MAX_GRAM_CONDITION:.0e})"
        )
    inverse_scaled = np.linalg.inv(scaled)
    return 0.5 * (inverse_scaled + inverse_scaled.T) / np.outer(lengths, lengths)


def linear_force_matrix(forces, dim: int) -> np.ndarray | None:
    """``F`` with ``sum of forces = F xi`` when every force is linear and time-independent (gyroscopic or
    linear damping); ``None`` without forces. Raises for forces of another kind."""
    if not forces:
        return None
    total = np.zeros((dim, dim))
    for i, force in enumerate(forces):
        if isinstance(force, GyroscopicForce):
            total = total + force.matrix
        elif isinstance(force, LinearDamping):
            total = total - force.coefficients
        else:
            raise HydrosleighError(
                f"forces[{i}]: a {type(force).__name__} cannot be stacked for the batch integrator (only "
                "GyroscopicForce and LinearDamping); integrate this system with hydrosleigh.simulate.integrate"
            )
        if total.shape != (dim, dim):
            raise HydrosleighError(f"forces[{i}] acts on {total.shape[0]} components, the system has {dim}")
    return total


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
        Covectors whose Gram matrix ``N I^-1 N^T`` (rows scaled to unit length) has a condition number
        above :data:`MAX_GRAM_CONDITION` are refused as dependent.
    forces : sequence of :class:`~hydrosleigh.forces.Force` or callables ``f(t, xi)``
        Body-frame forces and torques added to the right-hand side (see :mod:`hydrosleigh.forces`).
    """

    algebra: str | Algebra
    inertia: np.ndarray
    constraints: tuple = ()
    forces: tuple = ()
    operators: EPSOperators = field(init=False, repr=False)

    def __post_init__(self):
        algebra = get_algebra(self.algebra)
        object.__setattr__(self, "algebra", algebra)
        n = algebra.dim
        inertia = symmetric_positive_definite(self.inertia, "inertia", n)
        object.__setattr__(self, "inertia", inertia)
        if isinstance(self.constraints, str | bytes) or not hasattr(self.constraints, "__len__"):
            raise ConstraintError("constraints must be a sequence of covectors")
        rows = [finite_vector(nu, f"constraints[{i}]", n) for i, nu in enumerate(self.constraints)]
        if len(rows) > n - 1:
            raise ConstraintError(f"constraints: at most {n - 1} covectors on {algebra.name}, got {len(rows)}")
        nu = np.array(rows, dtype=np.float64).reshape(len(rows), n)
        object.__setattr__(self, "constraints", tuple(nu))
        object.__setattr__(self, "operators", EPSOperators.build(algebra, inertia, nu))
        if isinstance(self.forces, str | bytes) or not hasattr(self.forces, "__iter__"):
            raise HydrosleighError("forces must be a sequence of hydrosleigh.forces.Force or callables")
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
        return self.operators.inverse

    @property
    def constraint_matrix(self) -> np.ndarray:
        """The ``(n_constraints, dim)`` matrix whose rows are the covectors."""
        return self.operators.constraints

    def velocity(self, mu: np.ndarray) -> np.ndarray:
        """``xi = I^-1 mu`` (batched over leading axes)."""
        return self.operators.velocity(mu)

    def momentum(self, xi: np.ndarray) -> np.ndarray:
        """``mu = I xi``."""
        return self.operators.momentum(xi)

    def energy(self, mu: np.ndarray) -> np.ndarray:
        """``H = 1/2 mu^T I^-1 mu``."""
        return self.operators.energy(mu)

    def constraint_residual(self, xi: np.ndarray) -> np.ndarray:
        """``<nu_i, xi>`` for each constraint (shape ``(..., n_constraints)``)."""
        return self.operators.constraint_residual(xi)

    # -- dynamics -----------------------------------------------------------------------------------
    def _forces_at(self, mu: np.ndarray, t) -> np.ndarray | None:
        return total_force(self.forces, t, self.velocity(mu)) if self.forces else None

    def multipliers(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """The Lagrange multipliers ``lambda`` at ``mu`` (shape ``(..., n_constraints)``)."""
        mu = np.asarray(mu, dtype=np.float64)
        rate = self.algebra.ad_star(self.velocity(mu), mu)
        force = self._forces_at(mu, t)
        return self.operators.multipliers(rate if force is None else rate + force)

    def vector_field(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """``mu' = ad*_{I^-1 mu} mu + f(t, I^-1 mu) + sum_i lambda_i nu_i``."""
        return self.operators.rate(mu, self._forces_at(np.asarray(mu, dtype=np.float64), t))

    def power(self, mu: np.ndarray, t=0.0) -> np.ndarray:
        """``dH/dt = <f(t, xi), xi>``: the power of the forces (the constraint reaction does no work)."""
        return total_power(self.forces, t, self.velocity(mu))

    def project(self, mu: np.ndarray, energy: float | None = None) -> np.ndarray:
        """Project ``mu`` onto the constraint subspace (closest in the kinetic metric), then scale it to
        the energy level ``energy`` when given."""
        return self.operators.project(mu, energy)

    def check_initial_velocity(self, xi0, *, rtol: float = 1e-10) -> np.ndarray:
        """Validate an initial body velocity: finite, right length, satisfying the constraints."""
        xi0 = finite_vector(xi0, "xi0", self.dim)
        rtol = finite_float(rtol, "rtol", positive=True)
        if self.constraints:
            residual = self.constraint_residual(xi0)
            nu = self.operators.constraints
            scale = max(float(np.linalg.norm(xi0)), 1.0) * float(np.max(np.linalg.norm(nu, axis=1)))
            if np.max(np.abs(residual)) > rtol * scale:
                raise ConstraintError(
                    "initial velocity violates the constraints: residual <nu, xi0> = "
                    + ", ".join(f"{r:.6g}" for r in residual)
                )
        return xi0

    # -- invariant measure ----------------------------------------------------------------------------
    def invariant_measure(self, tolerance: float = INVARIANT_MEASURE_TOLERANCE) -> InvariantMeasure:
        """Jovanovic's criterion [2]_ for a smooth invariant measure with one constraint.

        The EPS equations with one constraint ``nu`` preserve a smooth measure iff (section 2 of [1]_,
        the display before eq. (13))

        .. math:: \\frac{1}{\\langle\\nu, \\mathbb I^{-1}\\nu\\rangle}
                  \\operatorname{ad}^*_{\\mathbb I^{-1}\\nu}\\nu + T = c\\,\\nu ,

        and ``T = 0`` since SE(2) and SE(3) are unimodular. In se(3) components this is eq. (13) of [1]_:
        ``(a x U + F x W, F x U) = c (a, F)`` with ``(U, W) = I^-1 (a, F)``.
        """
        tolerance = finite_float(tolerance, "tolerance", nonnegative=True)
        if len(self.constraints) != 1:
            raise ConstraintError(
                "invariant_measure: the criterion is implemented for exactly one constraint, "
                f"this system has {len(self.constraints)}"
            )
        nu = self.operators.constraints[0]
        xi_nu = self.operators.inverse @ nu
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
        """The planar hydrodynamic Chaplygin sleigh: se(2), blade constraint ``v2 = 0`` (section 3 of [1]_)."""
        return cls("se2", inertia, constraints=[np.array([0.0, 0.0, 1.0])])

    @classmethod
    def underwater_sleigh(cls, inertia, fin_normal) -> EPSSystem:
        """The 3D underwater sleigh: ``a = 0``, a fin ``F . V = 0`` (section 2 of [1]_, case 2)."""
        fin = finite_vector(fin_normal, "fin_normal", 3)
        if not np.any(fin):
            raise HydrosleighError("fin_normal must be a non-zero vector")
        return cls("se3", inertia, constraints=[np.concatenate([np.zeros(3), fin])])

    @classmethod
    def suslov(cls, inertia, axis) -> EPSSystem:
        """The hydrodynamic Suslov problem: ``F = 0``, ``a . omega = 0`` (section 2 of [1]_, case 1)."""
        a = finite_vector(axis, "axis", 3)
        if not np.any(a):
            raise HydrosleighError("axis must be a non-zero vector")
        return cls("se3", inertia, constraints=[np.concatenate([a, np.zeros(3)])])

    def __repr__(self) -> str:
        return (f"EPSSystem(algebra={self.algebra.name!r}, constraints={len(self.constraints)}, "
                f"forces={len(self.forces)})")


EPSSystem.__init__ = checked_options(EPSSystem.__init__)
