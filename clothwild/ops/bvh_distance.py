"""Point-to-mesh distance through a bounding volume hierarchy, for metrics over big meshes.

:class:`~clothwild.ops.mesh_distance.MeshDistance` is exact (float64) and certified, but its
search runs in numpy: a clothed person (~120k vertices against a ~40k-face scan, or 20k
scan vertices against ~250k garment faces) takes 0.7-4 s a direction, and the aligned
Chamfer distance of the evaluation (:mod:`clothwild.eval.chamfer`) measures two directions
per method and person. :class:`BVHMeshDistance` answers the same question with NVIDIA
Warp's mesh BVH (``wp.Mesh``, ``wp.mesh_query_point_no_sign``: a traversal that prunes
by node bounding boxes and returns the closest point on the closest triangle), compiled
for the CPU. Warp is a dependency of Anny, so it is always installed; its kernel is
compiled once per machine (about 4 s) and cached by Warp (``~/.cache/warp``).

Measured on the evaluation's meshes (2 CPU cores): 0.05-0.2 s a direction where
:class:`MeshDistance` took 0.7-3 s.

Deviation from the exact search: the traversal runs in float32. Coordinates are first
centred on the mesh's bounding-box centre (in float64), so their rounding is relative to
the mesh's size, not its position; distances then agree with the exact ones to about
``1e-7`` of the mesh's extent (tested to ``1e-5`` of the extent plus the distance: at most
20 micrometres on a person, where the metrics report tenths of millimetres).

Warp's closest point on a triangle of (near) zero area is wrong, so those triangles (the
degenerate class of :mod:`clothwild.ops.mesh_distance`: an angle at ``a`` under 0.6
degrees, including zero-length edges) stay out of the BVH. Every point is measured
exactly against each of them whose bounding ball could beat its BVH distance (a person's
meshes hold 0-20 of them; past :data:`_FEW_DEGENERATE` they are searched together by a
:class:`MeshDistance` of their own). A point whose float32 answer is not finite is measured again
by :class:`MeshDistance`.
"""

from __future__ import annotations

import numpy as np

from clothwild.ops.checks import check_mesh
from clothwild.ops.mesh_distance import (
    _DEGENERATE_SIN2,
    MeshDistance,
    _check_points,
    closest_point_on_triangles,
)

__all__ = ["BVHMeshDistance"]

#: Up to this many degenerate faces are measured one by one against the points their
#: bounding balls may reach; more go to one :class:`MeshDistance` over them all.
_FEW_DEGENERATE = 64

_kernel = None


def _closest_kernel():
    """The Warp kernel (defined on first use, so importing this module stays cheap)."""
    global _kernel
    if _kernel is None:
        import warp as wp

        from clothwild.ops.warp_init import init_warp

        init_warp()  # once per process (Anny has usually done it already)

        @wp.kernel
        def closest_distance(mesh: wp.uint64, points: wp.array(dtype=wp.vec3),
                             out: wp.array(dtype=wp.float32)):
            tid = wp.tid()
            p = points[tid]
            q = wp.mesh_query_point_no_sign(mesh, p, 3.0e38)
            d = wp.float32(wp.inf)
            if q.result:
                d = wp.length(p - wp.mesh_eval_position(mesh, q.face, q.u, q.v))
            out[tid] = d

        _kernel = closest_distance
    return _kernel


class BVHMeshDistance:
    """Unsigned distance from points to a triangle mesh, by a float32 BVH (module docstring).

    Build once per mesh, query many times (like :class:`MeshDistance`, without truncation
    or closest points).

    Args:
        verts: ``(V, 3)`` vertex coordinates.
        faces: ``(F, 3)`` integer vertex indices, ``F >= 1``.

    Raises:
        ValueError: on a wrong shape or dtype, an out-of-range index, no faces or
            non-finite vertices (the checks of :class:`MeshDistance`).
    """

    def __init__(self, verts: np.ndarray, faces: np.ndarray) -> None:
        import warp as wp

        v, f = check_mesh(verts, faces, min_faces=1)
        self.verts, self.faces = v, f
        self.centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
        a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
        ab, ac = b - a, c - a
        flat = (np.cross(ab, ac) ** 2).sum(1) <= _DEGENERATE_SIN2 * (
            (ab**2).sum(1) * (ac**2).sum(1))
        #: ``(D,)`` indices of the degenerate faces, measured exactly
        self.degenerate = np.flatnonzero(flat)
        self._flat_search = None
        self._flat: list[tuple[np.ndarray, ...]] = []  # (a, b, c, centroid, radius) each
        if len(self.degenerate) > _FEW_DEGENERATE:
            self._flat_search = MeshDistance(v, f[flat])
        elif len(self.degenerate):
            centroid = (a + b + c)[flat] / 3.0
            radius = np.sqrt(np.max([((x[flat] - centroid) ** 2).sum(1) for x in (a, b, c)],
                                    0))
            self._flat = list(zip(a[flat], b[flat], c[flat], centroid, radius, strict=True))
        self._exact: MeshDistance | None = None
        regular = f[~flat]
        self._mesh = None
        if len(regular):
            self._kernel = _closest_kernel()
            # the arrays must outlive the BVH that points into them
            self._points = wp.array((v - self.centre).astype(np.float32), dtype=wp.vec3,
                                    device="cpu")
            self._indices = wp.array(regular.astype(np.int32).reshape(-1), dtype=wp.int32,
                                     device="cpu")
            self._mesh = wp.Mesh(points=self._points, indices=self._indices)

    @property
    def num_faces(self) -> int:
        """Number of faces ``F``."""
        return len(self.faces)

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """``(N,)`` float64 distances of ``(N, 3)`` points to the mesh.

        Raises:
            ValueError: on wrong ``points`` (shape, dtype, non-finite values).
        """
        import warp as wp

        x = _check_points(points)
        if len(x) == 0:
            return np.zeros(0)
        d = np.full(len(x), np.inf)
        if self._mesh is not None:
            pts = wp.array((x - self.centre).astype(np.float32), dtype=wp.vec3, device="cpu")
            out = wp.empty(len(x), dtype=wp.float32, device="cpu")
            # Warp logs a line when it loads the kernel's module; keep the caller's output
            level = wp.config.log_level
            wp.config.log_level = max(level, wp.LOG_WARNING)
            try:
                wp.launch(self._kernel, dim=len(x), inputs=[self._mesh.id, pts, out],
                          device="cpu")
                wp.synchronize_device("cpu")
            finally:
                wp.config.log_level = level
            d = out.numpy().astype(np.float64)
        # a point the BVH gave no finite answer is measured again over the whole mesh
        bad = np.flatnonzero(~np.isfinite(d)) if self._mesh is not None else np.zeros(0, int)
        d[bad] = np.inf
        # the degenerate faces, exactly: all together, or each for the points its bounding
        # ball may reach
        if self._flat_search is not None:
            d = np.minimum(d, self._flat_search(x))
        for a, b, c, centre, radius in self._flat:
            near = np.flatnonzero(~(np.linalg.norm(x - centre, axis=1) - radius >= d))
            if len(near):
                _, d2 = closest_point_on_triangles(x[near], a, b, c)
                d[near] = np.minimum(d[near], np.sqrt(d2))
        if len(bad):
            if self._exact is None:
                self._exact = MeshDistance(self.verts, self.faces)
            d[bad] = self._exact(x[bad])
        return d
