"""`auto`, the default: the exact `polygon` walk where the mesh is a triangulated polygon, else `lsq`."""

from __future__ import annotations

from ..options import FIRST_EDGES, ITERATIONS
from .least_squares import LeastSquares
from .walks import Polygon


class Auto:
    """Not a decoder of its own: the choice between two (`chosen`), made once the mesh's dual graph
    is known; the factorisation `lsq` would need is begun early unless the faces can be a polygon's."""

    name = "auto"
    summary = "polygon for a triangulated polygon, else lsq"
    options = (ITERATIONS, FIRST_EDGES)

    @classmethod
    def chosen(cls, space):
        return Polygon if space.is_polygon else LeastSquares

    @classmethod
    def weight(cls, options):
        """Before the mesh is known, the costlier of the two (`lsq`'s)."""
        return LeastSquares.weight(options)

    @classmethod
    def begin(cls, faces, valid, n_vertices, cached, options):
        """`LeastSquares.begin` unless the faces may be a triangulated polygon (n - 2 faces, all valid)."""
        if faces.shape[0] == n_vertices - 2 and valid.all():
            return None
        return LeastSquares.begin(faces, valid, n_vertices, cached, options)
