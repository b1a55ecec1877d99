"""Added inertia of a closed 3D surface mesh by Capytaine's boundary-element solver (optional).

Capytaine (Ancellin & Dias, *J. Open Source Softw.* 4(36), 2019) solves the radiation problems of the six
rigid modes. With ``free_surface = inf`` and ``water_depth = inf`` its Green function is the Rankine
source ``1/(4 pi r)`` of an unbounded fluid, so the "added masses" it returns are the frequency-independent
added-inertia tensor ``m_jk = -rho \\iint_S phi_j n_k dS`` (Newman, *Marine Hydrodynamics*, § 4.13).
The direct (Green's identity) formulation is used: the default indirect (source) formulation is biased
by about 1.4% on coarse meshes. The matrix is symmetrised, reordered from Capytaine's
(surge, sway, heave, roll, pitch, yaw) to hydrosleigh's (omega, V), and moved from the rotation centre to
the body origin with :func:`hydrosleigh.inertia.transport.transport_spatial`.

Capytaine is imported inside the functions only, through :func:`hydrosleigh._optional.import_optional`;
without it, :class:`~hydrosleigh.errors.OptionalDependencyError` gives the install command
``pip install "hydrosleigh[bem3d]"``.
"""

from __future__ import annotations

import contextlib
import logging

import numpy as np

from ..._optional import import_optional
from ..transport import transport_spatial

__all__ = ["capytaine_added_inertia", "import_capytaine"]

_CAPYTAINE_ORDER = ("Roll", "Pitch", "Yaw", "Surge", "Sway", "Heave")  # (omega, V)


def import_capytaine():
    """Import Capytaine, or raise :class:`~hydrosleigh.errors.OptionalDependencyError` with the install
    command."""
    return import_optional("capytaine", extra="bem3d", purpose="the added inertia of 3D meshes")


@contextlib.contextmanager
def _quiet_capytaine():
    """Silence Capytaine's informational warnings (rotation centre, tabulation) for one call."""
    logger = logging.getLogger("capytaine")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


def _faces_as_lists(faces: np.ndarray) -> list[list[int]]:
    """Triangles stored as quads with a repeated last vertex become 3-lists."""
    return [row[:3] if row[2] == row[3] else row for row in np.asarray(faces, dtype=int).tolist()]


def _volume_centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Centroid of the enclosed volume (tetrahedra from the origin), a well-conditioned rotation centre."""
    triangles = [faces[:, [0, 1, 2]], faces[:, [0, 2, 3]]]
    volume, moment = 0.0, np.zeros(3)
    for tri in triangles:
        a, b, c = (vertices[tri[:, k]] for k in range(3))
        v = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0
        volume += v.sum()
        moment += (v[:, None] * (a + b + c) / 4.0).sum(axis=0)
    return moment / volume


def capytaine_added_inertia(vertices, faces, density: float = 1.0, rotation_center=None) -> np.ndarray:
    """The 6x6 added inertia of a closed mesh about the body origin, in body axes, (omega, V) order.

    Parameters
    ----------
    vertices : (n, 3) array
        Body coordinates.
    faces : (m, 4) int array
        Outward-oriented quads (triangles repeat their last vertex), as stored by
        :class:`hydrosleigh.shapes.Mesh`.
    density : float
        Fluid density.
    rotation_center : (3,), optional
        The point about which Capytaine's rotation modes are defined (default: the volume centroid); the
        result is transported to the origin either way.
    """
    cpt = import_capytaine()
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=int)
    center = _volume_centroid(vertices, faces) if rotation_center is None else np.asarray(
        rotation_center, dtype=np.float64)
    with _quiet_capytaine():
        mesh = cpt.Mesh(vertices, _faces_as_lists(faces))
        body = cpt.FloatingBody(mesh=mesh, center_of_mass=tuple(center))
        body.add_all_rigid_body_dofs(rotation_center=tuple(center))
        solver = cpt.BEMSolver(method="direct")
        matrix = np.zeros((6, 6))
        for column, dof in enumerate(_CAPYTAINE_ORDER):
            problem = cpt.RadiationProblem(body=body, radiating_dof=dof, free_surface=np.inf,
                                           water_depth=np.inf, rho=float(density), omega=1.0)
            result = solver.solve(problem, keep_details=False)
            matrix[:, column] = [result.added_masses[name] for name in _CAPYTAINE_ORDER]
    matrix = 0.5 * (matrix + matrix.T)
    return transport_spatial(matrix, center)
