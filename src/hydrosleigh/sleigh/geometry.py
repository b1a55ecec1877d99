"""Sleighs described by their geometry: a rigid body plus the added inertia of its shape (section 3 of [1]_).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validate import finite_float, finite_vector
from ..errors import ShapeError
from ..inertia.added.ellipse import ellipse_added_inertia
from ..inertia.rigid import planar_rigid_inertia
from ..shapes import PLANAR_SHAPES, Circle, Ellipse, Superellipse
from .planar_inertia import PlanarInertia

__all__ = ["RigidSleigh", "EllipticSleigh"]


@dataclass(frozen=True)
class RigidSleigh:
    """A planar rigid body with a blade at the body origin P along E1, in a fluid.

    Parameters
    ----------
    mass : float
        Body mass ``m > 0``.
    inertia : float
        Moment of inertia about the centre of mass, ``> 0``.
    center_of_mass : (a, b)
        Body coordinates of the centre of mass (blade frame).
    shape : hydrosleigh.shapes shape, optional
        The body's outline in the blade frame; its added inertia is computed by
        :func:`hydrosleigh.inertia.added.added_inertia`. ``None`` means no fluid.
    density : float
        Fluid density per unit area (``0`` means no fluid).
    circulation : float
        Circulation ``Gamma`` around the profile, counterclockwise positive (issue 11; the sleigh with
        circulation is :class:`hydrosleigh.models.circulation.CirculationSleigh`).
    """

    mass: float
    inertia: float
    center_of_mass: tuple = (0.0, 0.0)
    shape: object = None
    density: float = 1.0
    circulation: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "mass", finite_float(self.mass, "mass", positive=True))
        object.__setattr__(self, "inertia", finite_float(self.inertia, "inertia", positive=True))
        com = finite_vector(self.center_of_mass, "center_of_mass", 2)
        object.__setattr__(self, "center_of_mass", (float(com[0]), float(com[1])))
        object.__setattr__(self, "density", finite_float(self.density, "density", nonnegative=True))
        object.__setattr__(self, "circulation", finite_float(self.circulation, "circulation"))
        if self.shape is not None and not isinstance(self.shape, PLANAR_SHAPES):
            raise ShapeError(f"shape: a planar sleigh needs a 2D shape, got {type(self.shape).__name__}")

    def body_inertia(self) -> np.ndarray:
        """The body's tensor about P (eq. (7) of [1]_)."""
        return planar_rigid_inertia(self.mass, self.inertia, self.center_of_mass)

    def added_inertia(self) -> np.ndarray:
        """The fluid's tensor about P in blade axes."""
        if self.shape is None or self.density == 0.0:
            return np.zeros((3, 3))
        from ..inertia.added import added_inertia

        return added_inertia(self.shape, density=self.density).matrix

    def total_inertia(self) -> PlanarInertia:
        """Body plus fluid, ``I = I_B + I_F``, about P in blade axes."""
        return PlanarInertia.from_matrix(self.body_inertia() + self.added_inertia())

    def conformal_center(self) -> tuple[float, float]:
        """The profile's conformal centre in blade axes relative to P (where the circulation's force acts).

        A shape symmetric under the half-turn about a point (ellipse, circle, superellipse) has it there:
        the exterior map ``z = C w + c0 + c1/w + ...`` commutes with that symmetry, so ``c0`` is the point.
        Other shapes: the boundary-integral centre of :func:`hydrosleigh.inertia.conformal.conformal_center`
        (the shape is given in the blade frame, so no transport is needed).
        """
        if self.shape is None:
            raise ShapeError("conformal_center: circulation needs a profile (a shape)")
        if isinstance(self.shape, Circle | Ellipse | Superellipse):
            centre = finite_vector(self.shape.center, "shape.center", 2)
        else:
            from ..inertia.conformal import conformal_center

            centre = conformal_center(self.shape)
        return float(centre[0]), float(centre[1])


@dataclass(frozen=True)
class EllipticSleigh:
    """The elliptic sleigh of Fig. 1 of [1]_, blade at P along E1.

    Parameters
    ----------
    semi_axes : (A, B)
        ``A >= B > 0``.
    mass, inertia, center_of_mass
        As in :class:`RigidSleigh`.
    blade_angle : float
        ``theta``, counterclockwise from the major axis to the blade E1.
    center : (2,) array
        Body coordinates of the ellipse's centre (``(0, 0)``: P at the centre, Fig. 1a).
    density : float
        Fluid density per unit area.
    circulation : float
        Circulation ``Gamma`` around the ellipse, counterclockwise positive (issue 11).
    """

    semi_axes: tuple
    mass: float
    inertia: float
    center_of_mass: tuple = (0.0, 0.0)
    blade_angle: float = 0.0
    center: tuple = (0.0, 0.0)
    density: float = 1.0
    circulation: float = 0.0
    _rigid: RigidSleigh = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        axes = finite_vector(self.semi_axes, "semi_axes", 2)
        if axes[1] <= 0.0:
            raise ShapeError(f"semi_axes: both must be positive, got {axes.tolist()}")
        if axes[0] < axes[1]:
            raise ShapeError(f"semi_axes: need A >= B (the first is the major axis), got {axes.tolist()}")
        object.__setattr__(self, "semi_axes", (float(axes[0]), float(axes[1])))
        object.__setattr__(self, "blade_angle", finite_float(self.blade_angle, "blade_angle"))
        centre = finite_vector(self.center, "center", 2)
        object.__setattr__(self, "center", (float(centre[0]), float(centre[1])))
        rigid = RigidSleigh(self.mass, self.inertia, self.center_of_mass, None, self.density, self.circulation)
        for name in ("mass", "inertia", "center_of_mass", "density", "circulation"):
            object.__setattr__(self, name, getattr(rigid, name))
        object.__setattr__(self, "_rigid", rigid)

    @property
    def orientation(self) -> float:
        """Angle from E1 to the major axis (``-blade_angle``), the convention of ``shapes.Ellipse``."""
        return -self.blade_angle

    def body_inertia(self) -> np.ndarray:
        return self._rigid.body_inertia()

    def conformal_center(self) -> tuple[float, float]:
        """The ellipse's centre: the constant term of its exterior map
        ``z = c + e^{-i theta}((A + B)/2 w + (A - B)/(2w))`` (blade axes, relative to P)."""
        return self.center

    def added_inertia(self) -> np.ndarray:
        """Eq. (15) of [1]_, rotational entry corrected to ``rho pi (A^2-B^2)^2/8`` (the paper prints ``/4``),
        transported to P when the centre is elsewhere."""
        return ellipse_added_inertia(self.semi_axes, self.density, self.center, self.orientation)

    def total_inertia(self) -> PlanarInertia:
        """Body plus fluid, ``I = I_B + I_F``, about P in blade axes (positive definite: ``m, I > 0``)."""
        return PlanarInertia.from_matrix(self.body_inertia() + self.added_inertia())
