"""Inertia tensors: rigid bodies, added (fluid) inertia, and their transport between frames."""

from .rigid import planar_rigid_inertia, spatial_rigid_inertia
from .transport import planar_transport_matrix, spatial_transport_matrix, transport_planar, transport_spatial

__all__ = [
    "planar_rigid_inertia",
    "spatial_rigid_inertia",
    "planar_transport_matrix",
    "spatial_transport_matrix",
    "transport_planar",
    "transport_spatial",
]
