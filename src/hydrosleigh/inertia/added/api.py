"""One entry point for the added inertia of any shape: :func:`added_inertia`.

The result is the symmetric tensor of the fluid's kinetic energy ``T_F = 1/2 xi^T I_F xi`` about the body
frame's origin, in body axes, with ``xi`` in the (omega, v) order: 3x3 for a planar shape (per unit
length, density per unit area) and 6x6 for a spatial one. The closed forms are Lamb's (H. Lamb,
*Hydrodynamics*, 6th ed., Cambridge University Press, 1932, §§ 72 and 115), the planar numerical
solver a Nyström boundary integral (:mod:`.boundary_integral`), the spatial one Capytaine's panel method.

============  ========================================  ==================================================
shape         "auto" / "closed-form"                    numerical
============  ========================================  ==================================================
Ellipse       Lamb § 72 (:mod:`.ellipse`)               "boundary-integral"
Circle        Lamb § 72 (``A = B = R``)                 "boundary-integral"
Superellipse  --                                        "boundary-integral" (auto, graded if n not even)
FourierCurve  --                                        "boundary-integral" (auto)
Polygon       --                                        "boundary-integral" (auto, graded at the corners)
Naca4         --                                        "boundary-integral" (auto, graded at the edges)
Points        --                                        "boundary-integral" (auto)
Ellipsoid     Lamb § 115 (:mod:`.ellipsoid`)            "capytaine" (meshed with ``Ellipsoid.to_mesh``)
Mesh          --                                        "capytaine" (auto)
============  ========================================  ==================================================
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..._validate import finite_float
from ...errors import HydrosleighError, InertiaError, ShapeError
from ...shapes import PLANAR_SHAPES, SPATIAL_SHAPES, Circle, Ellipse, Ellipsoid, Mesh, Polygon
from ..transport import planar_transport_matrix, spatial_transport_matrix
from .boundary_integral import boundary_integral_added_inertia
from .ellipse import ellipse_added_inertia
from .ellipsoid import ellipsoid_added_inertia
from .polygon import polygon_outline

__all__ = ["AddedInertia", "added_inertia", "METHODS", "PLANAR_LABELS", "SPATIAL_LABELS"]

METHODS = ("auto", "closed-form", "boundary-integral", "capytaine")
PLANAR_LABELS = ("omega", "v1", "v2")
SPATIAL_LABELS = ("omega1", "omega2", "omega3", "v1", "v2", "v3")


@dataclass(frozen=True, eq=False)
class AddedInertia:
    """The added-inertia tensor of a shape about the body origin, in body axes.

    Attributes
    ----------
    matrix : ndarray
        3x3 (planar) or 6x6 (spatial), symmetric, (omega, v) order; read-only.
    labels : tuple of str
        The names of the rows and columns.
    method : str
        The solver that ran: ``"closed-form"``, ``"boundary-integral"`` or ``"capytaine"``.
    error_estimate : float or None
        The boundary integral's estimated relative error (the change at the last refinement; for
        polygons with near-flat vertices that of the Richardson extrapolation, see
        :func:`~.boundary_integral.boundary_integral_added_inertia`), 0 for a closed form, ``None`` when
        unknown (Capytaine: the mesh decides; see its documentation).
    nodes : int or None
        Boundary nodes (boundary integral) or mesh faces (Capytaine).
    """

    matrix: np.ndarray
    labels: tuple[str, ...]
    method: str
    error_estimate: float | None = None
    nodes: int | None = None
    density: float = field(default=1.0)

    def about(self, point, rotation=None) -> np.ndarray:
        """The tensor about another point (body coordinates) and, optionally, in turned axes.

        ``rotation`` is an angle (planar: from E1 to the new first axis) or a 3x3 matrix whose columns
        are the new axes (spatial). The inverse of the transport ``I_P = T^T I_O T`` gives
        ``I_O = T^{-T} I_P T^{-1}``.
        """
        planar = self.matrix.shape == (3, 3)
        size = 2 if planar else 3
        point = np.asarray(point, dtype=np.float64)
        if point.shape != (size,) or not np.all(np.isfinite(point)):
            raise HydrosleighError(f"point must be {size} finite numbers, got {point.tolist()}")
        if planar:
            transport = planar_transport_matrix(point, 0.0 if rotation is None else float(rotation))
        else:
            transport = spatial_transport_matrix(point, rotation)
        inverse = np.linalg.inv(transport)
        tensor = inverse.T @ self.matrix @ inverse
        return 0.5 * (tensor + tensor.T)


def _closed_form(shape):
    if isinstance(shape, Circle):
        shape = shape.as_ellipse()
    if isinstance(shape, Ellipse):
        return ellipse_added_inertia(shape.semi_axes, 1.0, shape.center, shape.orientation)
    if isinstance(shape, Ellipsoid):
        return ellipsoid_added_inertia(shape.semi_axes, 1.0, shape.center, shape.rotation)
    return None


def _choose(shape, method: str) -> str:
    if method not in METHODS:
        raise HydrosleighError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    has_closed_form = isinstance(shape, Ellipse | Circle | Ellipsoid)
    if method == "auto":
        if has_closed_form:
            return "closed-form"
        return "boundary-integral" if isinstance(shape, PLANAR_SHAPES) else "capytaine"
    if method == "closed-form" and not has_closed_form:
        raise HydrosleighError(f"method 'closed-form' exists for Ellipse, Circle and Ellipsoid only, not "
                               f"{type(shape).__name__} (use method='auto')")
    if method == "boundary-integral" and not isinstance(shape, PLANAR_SHAPES):
        raise HydrosleighError(f"method 'boundary-integral' is for planar shapes, not {type(shape).__name__}")
    if method == "capytaine" and not isinstance(shape, SPATIAL_SHAPES):
        raise HydrosleighError(f"method 'capytaine' is for Ellipsoid and Mesh, not {type(shape).__name__}")
    return method


def _readonly(matrix: np.ndarray) -> np.ndarray:
    matrix = np.array(0.5 * (matrix + matrix.T), dtype=np.float64)
    matrix.setflags(write=False)
    return matrix


def added_inertia(shape, density: float = 1.0, method: str = "auto", *, nodes: int | None = None,
                  rtol: float | None = None, max_nodes: int = 2048, mesh_resolution=(40, 80),
                  rotation_center=None) -> AddedInertia:
    """The added inertia of ``shape`` in an unbounded ideal fluid, about the body origin, in body axes.

    Parameters
    ----------
    shape : hydrosleigh.shapes shape
        Planar (Ellipse, Circle, Superellipse, FourierCurve, Polygon, Naca4, Points) or spatial
        (Ellipsoid, Mesh).
    density : float
        Fluid density (per unit area for planar shapes).
    method : {"auto", "closed-form", "boundary-integral", "capytaine"}
        "auto" takes the closed form where one exists (ellipse, circle, ellipsoid), else the boundary
        integral (planar) or Capytaine (meshes).
    nodes, rtol, max_nodes :
        Boundary-integral controls (see
        :func:`~hydrosleigh.inertia.added.boundary_integral.boundary_integral_added_inertia`). A polygon
        is solved with its collinear vertices merged and graded nodes at its true corners only
        (:mod:`.polygon`). A refinement that misses ``rtol`` by ``max_nodes`` raises
        :class:`~.boundary_integral.ConvergenceError`, and a tensor that is not finite or not positive
        semidefinite :class:`~.boundary_integral.BoundaryIntegralError`: no such result is returned.
    mesh_resolution : (int, int)
        Divisions ``(polar, azimuthal)`` when an Ellipsoid is meshed for Capytaine.
    rotation_center : (3,), optional
        Capytaine's rotation centre (default: the volume centroid); the result is at the origin anyway.

    Returns
    -------
    AddedInertia
        ``.matrix`` (the tensor), ``.labels``, ``.method``, ``.about(point)``.

    Notes
    -----
    The tensor scales linearly with ``density``; it is computed for unit density and multiplied.
    """
    density = finite_float(density, "density", nonnegative=True)
    if not isinstance(shape, PLANAR_SHAPES + SPATIAL_SHAPES):
        names = ", ".join(s.__name__ for s in PLANAR_SHAPES + SPATIAL_SHAPES)
        raise ShapeError(f"shape must be one of hydrosleigh.shapes ({names}), got {type(shape).__name__}")
    chosen = _choose(shape, method)
    labels = PLANAR_LABELS if isinstance(shape, PLANAR_SHAPES) else SPATIAL_LABELS
    error, count = 0.0, None
    if chosen == "closed-form":
        matrix = _closed_form(shape)
    elif chosen == "boundary-integral":
        boundary = polygon_outline(shape.vertices) if isinstance(shape, Polygon) else shape.boundary()
        solution = boundary_integral_added_inertia(boundary, 1.0, nodes=nodes, rtol=rtol,
                                                   max_nodes=max_nodes, on_unconverged="raise")
        matrix, error, count = solution.matrix, solution.error_estimate, solution.nodes
    else:
        from .capytaine_backend import capytaine_added_inertia

        mesh = shape if isinstance(shape, Mesh) else shape.to_mesh(mesh_resolution)
        matrix = capytaine_added_inertia(mesh.vertices, mesh.faces, 1.0, rotation_center)
        error, count = None, int(mesh.faces.shape[0])
    with np.errstate(over="ignore"):
        matrix = density * matrix
    if not np.all(np.isfinite(matrix)):
        raise InertiaError(f"density {density:g} times the added inertia of the {type(shape).__name__} "
                           f"overflows float64")
    return AddedInertia(_readonly(matrix), labels, chosen, error, count, density)
