"""Exact unsigned distance from points to a triangle mesh, optionally truncated.

* :func:`closest_point_on_triangles` is Ericson's region method (*Real-Time Collision
  Detection*, §5.1.5, ``ClosestPtPointTriangle``) vectorised over point/triangle pairs. The
  six dot products of the book reduce to two per pair (``d1 = ab.ap``, ``d2 = ac.ap``; the
  others differ from them by per-triangle constants), and the barycentric numerators
  ``vb``/``vc`` are taken in their expanded form ``|ac|^2 d1 - (ab.ac) d2`` and
  ``|ab|^2 d2 - (ab.ac) d1`` (algebraically the book's ``d5 d2 - d1 d6`` and ``d1 d4 - d3 d2``,
  with fewer roundings). Degenerate and near-degenerate triangles (zero area, collinear or
  repeated vertices, an angle at ``a`` under 0.6 degrees) take the minimum over their three
  edges as segments and the projection onto their plane clamped into the triangle (its
  barycentrics from triple products, better conditioned than the book's Gram determinants):
  exact for them, accurate to ~1e-13 m on 1 cm slivers, and never a division by zero.
* :class:`MeshDistance` finds, for every point, the exact minimum over all triangles without
  visiting them all. Every triangle ``t`` lies in the ball of radius ``R_t`` (centroid to
  farthest vertex) around its centroid ``c_t``, so ``dist(p, t) >= |p - c_t| - R_t >=
  |p - c_t| - R_max``. A ``cKDTree`` over the centroids gives the ``k`` nearest triangles and
  their exact minimum ``best``. If the ``k``-th nearest centroid is ``best + R_max`` away or
  farther, no other triangle can be closer: the answer is certified. Every other point visits
  all centroids within ``best + R_max`` (``query_ball_point``), which certifies it too.
  Before a triangle is evaluated exactly, the distance from the point to the triangle's
  bounding disk (in its plane, centred on the centroid, radius ``R_t``) is compared with the
  point's upper bound; most candidates end there, at a fraction of the kernel's cost.
  With ``max_distance`` nothing beyond it needs an answer: the search is cut at
  ``max_distance + R_max``, and points whose grid cell is that far from every centroid (a
  distance transform of the cells holding centroids, built once per ``max_distance``) are
  skipped without a tree query. (A point that is nearly equidistant from much of the mesh,
  such as the centre of a sphere without ``max_distance``, visits most of its triangles.)
  The ordinary triangles are split into radius classes (up to 3x and 9x the median radius,
  and the rest), each with its own tree and its own ``R_max``, searched from the smallest
  up with the best distance so far as the bound: a coarse garment beside a fine body then
  widens only its own class's balls (6-8x faster on such pairs, the same answers).
  ``R_max`` counts only ordinary triangles: the few whose radius exceeds
  :data:`_BIG_FACTOR` times the 99th percentile (at most :data:`_BIG_FACES`; a stray vertex
  a metre away makes one) are kept out of the tree and measured against every point
  directly, since one of them would otherwise widen every point's search ball to its size.
* :func:`sample_surface` draws area-weighted uniform points on a mesh.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import chain

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from clothwild.ops.checks import check_mesh

__all__ = ["MeshDistance", "MeshQuery", "closest_point_on_triangles", "sample_surface"]

# A triangle whose squared double area |ab x ac|^2 is at most this fraction of |ab|^2 |ac|^2
# (sin^2 of the angle at a, here an angle under 0.6 degrees) takes the degenerate path (plane
# projection clamped onto the triangle, and the three edges); the path is exact for every
# triangle, only slower. Above it the book's formulas lose at most ~1e-12 (relative).
_DEGENERATE_SIN2 = 1e-4
# Pairs evaluated by one call of the kernel: small enough for the temporaries to stay in
# cache (twice as fast as 64k pairs), large enough for numpy's per-call overhead not to count.
_PAIR_BATCH = 1 << 13
# Centroid balls of the fallback search: at most _BALL_POINTS points a query_ball_point call,
# fewer on big meshes so that a call's lists hold about _BALL_ENTRIES indices at worst (every
# ball holding every face); candidates are evaluated _BALL_PAIRS or more at a time.
_BALL_POINTS = 1 << 14
# Radius classes of the ordinary triangles: class i holds radii up to _LEVEL_FACTOR^(i+1)
# times the median (the last class the rest), each searched with its own tree and R_max.
_LEVELS = 3
_LEVEL_FACTOR = 3.0
_BALL_ENTRIES = 1 << 22
_BALL_PAIRS = 1 << 20
# Most cells of the truncation grid (:class:`_FarGrid`), 64^3.
_GRID_CELLS = 1 << 18
# Triangles with a bounding radius over _BIG_FACTOR x the 99th percentile (at most
# _BIG_FACES of them, the largest) are measured by brute force instead of through the tree.
_BIG_FACTOR = 4.0
_BIG_FACES = 256
# Relative slack on the fallback radius: including more centroids is always safe.
_RADIUS_SLACK = 1e-9

# Rows of the per-triangle table (:func:`_triangle_table`).
_AX, _AY, _AZ, _ABX, _ABY, _ABZ, _ACX, _ACY, _ACZ = range(9)
_ABAB, _ACAC, _ABAC, _INV_AB, _INV_AC, _INV_BC, _INV_DEN, _DEG = range(9, 17)
_TABLE_ROWS = 17


def _safe_inv(x: np.ndarray) -> np.ndarray:
    """``1 / x`` where ``x > 0``, else 0 (a zero-length edge projects to its start)."""
    out = np.zeros_like(x)
    np.divide(1.0, x, out=out, where=x > 0)
    return out


def _triangle_table(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """The per-triangle constants of the kernel, one column a triangle.

    Args:
        a, b, c: ``(M, 3)`` float64 vertices.

    Returns:
        ``(17, M)`` float64: ``a`` (3 rows), ``ab`` (3), ``ac`` (3), ``|ab|^2``, ``|ac|^2``,
        ``ab.ac``, ``1/|ab|^2``, ``1/|ac|^2``, ``1/|bc|^2``, ``1/|ab x ac|^2`` (0 where
        the length or area is 0) and the degenerate flag (1.0 or 0.0).
    """
    ab = b - a
    ac = c - a
    bc = c - b
    abab = np.einsum("ij,ij->i", ab, ab)
    acac = np.einsum("ij,ij->i", ac, ac)
    abac = np.einsum("ij,ij->i", ab, ac)
    bcbc = np.einsum("ij,ij->i", bc, bc)
    n = np.cross(ab, ac)
    den = np.einsum("ij,ij->i", n, n)
    tab = np.empty((_TABLE_ROWS, len(a)), dtype=np.float64)
    tab[_AX:_AZ + 1] = a.T
    tab[_ABX:_ABZ + 1] = ab.T
    tab[_ACX:_ACZ + 1] = ac.T
    tab[_ABAB], tab[_ACAC], tab[_ABAC] = abab, acac, abac
    tab[_INV_AB], tab[_INV_AC], tab[_INV_BC] = _safe_inv(abab), _safe_inv(acac), _safe_inv(bcbc)
    tab[_INV_DEN] = _safe_inv(den)
    # not (den > tol) rather than (den <= tol): a non-finite product counts as degenerate
    tab[_DEG] = ~(den > _DEGENERATE_SIN2 * (abab * acac))
    return tab


def _segment_t(apx, apy, apz, sx, sy, sz, ex, ey, ez):
    """Clamped parameter of the closest point to ``ap`` on the segment ``s -> e``."""
    dx, dy, dz = ex - sx, ey - sy, ez - sz
    dd = dx * dx + dy * dy + dz * dz
    num = (apx - sx) * dx + (apy - sy) * dy + (apz - sz) * dz
    return np.clip(num * _safe_inv(dd), 0.0, 1.0)


def _degenerate_vw(apx, apy, apz, t: np.ndarray):
    """``(v, w)`` of the closest point for (near-)degenerate triangles.

    The minimum over four points that all lie on the triangle: the projection onto its plane
    clamped into the triangle (exact when the true closest point is inside, and well defined
    at zero area where ``1/|n|^2`` is 0) and the closest points on the edges ``ab``, ``ac`` and
    ``bc``, one of which is the answer whenever the closest point is on the boundary.
    """
    abx, aby, abz = t[_ABX], t[_ABY], t[_ABZ]
    acx, acy, acz = t[_ACX], t[_ACY], t[_ACZ]
    zero = np.zeros_like(apx)
    # barycentrics from triple products, (ap x ac).n and (ab x ap).n over |n|^2: their error
    # grows as 1/sin of the angle at a, where vb and vc (Gram determinants) grow as 1/sin^2
    nx, ny, nz = aby * acz - abz * acy, abz * acx - abx * acz, abx * acy - aby * acx
    v0 = ((apy * acz - apz * acy) * nx + (apz * acx - apx * acz) * ny
          + (apx * acy - apy * acx) * nz) * t[_INV_DEN]
    w0 = ((aby * apz - abz * apy) * nx + (abz * apx - abx * apz) * ny
          + (abx * apy - aby * apx) * nz) * t[_INV_DEN]
    v0 = np.maximum(v0, 0.0)
    w0 = np.maximum(w0, 0.0)
    s = v0 + w0
    over = s > 1.0
    v0 = np.where(over, v0 / np.where(over, s, 1.0), v0)
    w0 = np.where(over, 1.0 - v0, w0)
    t_ab = _segment_t(apx, apy, apz, zero, zero, zero, abx, aby, abz)
    t_ac = _segment_t(apx, apy, apz, zero, zero, zero, acx, acy, acz)
    t_bc = _segment_t(apx, apy, apz, abx, aby, abz, acx, acy, acz)
    cand_v = np.stack([v0, t_ab, zero, 1.0 - t_bc])
    cand_w = np.stack([w0, zero, t_ac, t_bc])
    ex = apx - cand_v * abx - cand_w * acx
    ey = apy - cand_v * aby - cand_w * acy
    ez = apz - cand_v * abz - cand_w * acz
    best = np.argmin(ex * ex + ey * ey + ez * ez, axis=0)
    col = np.arange(len(apx))
    return cand_v[best, col], cand_w[best, col]


def _kernel(px: np.ndarray, py: np.ndarray, pz: np.ndarray, t: np.ndarray):
    """Ericson's closest point for ``M`` point/triangle pairs.

    Args:
        px, py, pz: ``(M,)`` point coordinates.
        t: ``(17, M)`` triangle table (:func:`_triangle_table`), one column a pair.

    Returns:
        ``v, w, dist2``, each ``(M,)``: the closest point is ``a + v ab + w ac`` and
        ``dist2`` its squared distance to the point.
    """
    abx, aby, abz = t[_ABX], t[_ABY], t[_ABZ]
    acx, acy, acz = t[_ACX], t[_ACY], t[_ACZ]
    abab, acac, abac = t[_ABAB], t[_ACAC], t[_ABAC]
    apx, apy, apz = px - t[_AX], py - t[_AY], pz - t[_AZ]
    d1 = abx * apx + aby * apy + abz * apz  # ab.ap
    d2 = acx * apx + acy * apy + acz * apz  # ac.ap
    d3 = d1 - abab  # ab.bp
    d4 = d2 - abac  # ac.bp
    d5 = d1 - abac  # ab.cp
    d6 = d2 - acac  # ac.cp
    vb = acac * d1 - abac * d2  # d5 d2 - d1 d6
    vc = abab * d2 - abac * d1  # d1 d4 - d3 d2
    va = d3 * d6 - d5 * d4
    # Ericson's region tests, applied in reverse (interior, edge bc, edge ac, vertex c, edge
    # ab, vertex b, vertex a) so that, as in the book, the first region that matches wins.
    v = vb * t[_INV_DEN]
    w = vc * t[_INV_DEN]
    d43 = d4 - d3
    m = (va <= 0.0) & (d43 >= 0.0) & (d5 - d6 >= 0.0)
    tb = d43 * t[_INV_BC]
    v = np.where(m, 1.0 - tb, v)
    w = np.where(m, tb, w)
    m = (vb <= 0.0) & (d2 >= 0.0) & (d6 <= 0.0)
    v = np.where(m, 0.0, v)
    w = np.where(m, d2 * t[_INV_AC], w)
    m = (d6 >= 0.0) & (d5 <= d6)
    v = np.where(m, 0.0, v)
    w = np.where(m, 1.0, w)
    m = (vc <= 0.0) & (d1 >= 0.0) & (d3 <= 0.0)
    v = np.where(m, d1 * t[_INV_AB], v)
    w = np.where(m, 0.0, w)
    m = (d3 >= 0.0) & (d4 <= d3)
    v = np.where(m, 1.0, v)
    w = np.where(m, 0.0, w)
    m = (d1 <= 0.0) & (d2 <= 0.0)
    v = np.where(m, 0.0, v)
    w = np.where(m, 0.0, w)
    deg = np.flatnonzero(t[_DEG])
    if len(deg):
        v[deg], w[deg] = _degenerate_vw(apx[deg], apy[deg], apz[deg], t[:, deg])
    ex = apx - v * abx - w * acx
    ey = apy - v * aby - w * acy
    ez = apz - v * abz - w * acz
    return v, w, ex * ex + ey * ey + ez * ez


def closest_point_on_triangles(
    p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Exact closest point of every point on its own triangle (Ericson's region method).

    Degenerate triangles (zero area, collinear or repeated vertices) are handled exactly
    (their closest point is on an edge or a vertex) and never produce NaNs.

    Args:
        p: ``(N, 3)`` points.
        a, b, c: ``(N, 3)`` triangle vertices, row ``i`` the triangle of ``p[i]``; any of the
            four arrays may be ``(3,)`` or ``(1, 3)`` and is then broadcast.

    Returns:
        ``closest (N, 3)`` float64, the closest point of triangle ``i`` to ``p[i]``, and
        ``dist2 (N,)`` float64, the squared distance between them.
    """
    arrs = [np.asarray(x, dtype=np.float64) for x in (p, a, b, c)]
    for name, x in zip("pabc", arrs, strict=True):
        if x.ndim not in (1, 2) or x.shape[-1] != 3:
            raise ValueError(f"{name}: expected shape (N, 3), got {x.shape}")
    p, a, b, c = np.broadcast_arrays(*(np.atleast_2d(x) for x in arrs))
    tab = _triangle_table(a, b, c)
    pT = np.ascontiguousarray(p.T)
    with np.errstate(invalid="ignore", over="ignore"):
        v, w, dist2 = _kernel(pT[0], pT[1], pT[2], tab)
    closest = a + v[:, None] * (b - a) + w[:, None] * (c - a)
    return closest, dist2


@dataclass(frozen=True)
class MeshQuery:
    """What :meth:`MeshDistance.query` finds for ``N`` points.

    Attributes:
        distance: ``(N,)`` float64 unsigned distance to the mesh (``max_distance`` where
            truncated).
        face: ``(N,)`` int64 index of the closest face, ``-1`` where truncated.
        closest: ``(N, 3)`` float64 closest point on the mesh, NaN where truncated.
    """

    distance: np.ndarray
    face: np.ndarray
    closest: np.ndarray


def _check_points(points: np.ndarray) -> np.ndarray:
    x = np.asarray(points)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"points: expected shape (N, 3), got {x.shape}")
    if not np.issubdtype(x.dtype, np.number) or np.iscomplexobj(x):
        raise ValueError(f"points: expected real numbers, got dtype {x.dtype}")
    x = x.astype(np.float64, copy=False)
    if not np.isfinite(x).all():
        raise ValueError("points: expected finite coordinates, got NaN or inf")
    return x


class _FarGrid:
    """Cells of a regular grid where every point is ``>= reach`` from every centroid.

    Centroids mark the cells they fall in; the Euclidean distance transform gives every
    cell's distance ``D`` (in cells, centre to centre) to the nearest marked cell. Two points
    in cells ``D`` apart are more than ``s (D - sqrt(3))`` apart, so a cell with
    ``s (D - sqrt(3)) >= reach`` holds no point closer than ``reach`` to a centroid. The grid
    covers the centroids' bounding box grown by ``reach``; outside it every point is farther.
    """

    def __init__(self, centroids: np.ndarray, reach: float, cells: int) -> None:
        self.cells = cells
        self.lo = centroids.min(axis=0) - reach
        extent = centroids.max(axis=0) + reach - self.lo
        step = float(np.prod(extent) / cells) ** (1.0 / 3.0)
        step = max(step, float(extent.max()) / 512, 1e-300)  # a flat mesh: a thin slab
        self.step = step
        self.shape = np.maximum(np.ceil(extent / step).astype(np.int64), 1)
        self.hi = self.lo + extent
        marked = np.ones(tuple(self.shape), dtype=bool)
        marked[tuple(self._cell(centroids).T)] = False
        dist = ndimage.distance_transform_edt(marked)
        # 1.7321 > sqrt(3): a margin for the rounding of the cell of a point near a wall
        self.far = step * (dist - 1.7321) >= reach

    def _cell(self, x: np.ndarray) -> np.ndarray:
        i = np.floor((x - self.lo) / self.step).astype(np.int64)
        return np.clip(i, 0, self.shape - 1)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """``(N,)`` bool: the point is ``>= reach`` from every centroid."""
        outside = ((x < self.lo) | (x > self.hi)).any(axis=1)
        return outside | self.far[tuple(self._cell(x).T)]


class MeshDistance:
    """Exact (optionally truncated) unsigned distance from points to a triangle mesh.

    Build once per mesh, query many times; see the module docstring for the search and its
    certificate. Degenerate faces are allowed (they are segments or points); faces need not
    form a manifold or even be connected.

    Args:
        verts: ``(V, 3)`` vertex coordinates.
        faces: ``(F, 3)`` integer vertex indices, ``F >= 1``.
        k: centroids visited first per point; the result does not depend on it, only the
            speed (8 suits meshes of even triangle sizes).

    Raises:
        ValueError: on a wrong shape or dtype, an out-of-range index, no faces, non-finite
            vertices, or ``k < 1``.
    """

    def __init__(self, verts: np.ndarray, faces: np.ndarray, k: int = 8) -> None:
        v, f = check_mesh(verts, faces, min_faces=1)
        if isinstance(k, bool) or int(k) != k or k < 1:
            raise ValueError(f"k: expected an integer >= 1, got {k!r}")
        self.verts = v
        self.faces = f
        self.k = int(min(k, len(f)))
        a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
        centroids = (a + b + c) / 3.0
        radius = np.sqrt(np.max([((x - centroids) ** 2).sum(axis=1) for x in (a, b, c)], axis=0))
        self.centroids = centroids
        self.radius = radius
        self._tab = _triangle_table(a, b, c)
        # Bounding disk of each triangle: centroid, unit normal, radius a hair larger than
        # R_t (the bounds must hold after rounding too). A degenerate triangle gets a zero
        # normal, which turns the disk bound into the ball bound |p - c_t| - R_t.
        normal = np.cross(b - a, c - a)
        length = np.linalg.norm(normal, axis=1, keepdims=True)
        flat = self._tab[_DEG] == 0.0
        normal = np.where(flat[:, None], normal / np.where(length > 0, length, 1.0), 0.0)
        self._disk = np.ascontiguousarray(
            np.concatenate([centroids, normal, radius[:, None] * (1.0 + 1e-12)], axis=1).T
        )
        # the tree holds the ordinary triangles; the oversized few are brute-forced
        cut = _BIG_FACTOR * float(np.quantile(radius, 0.99))
        big = np.flatnonzero(radius > cut)
        if len(big) > _BIG_FACES:
            big = np.argsort(radius)[len(radius) - _BIG_FACES:]
        if len(big) == len(f):  # a tiny mesh: nothing is oversized
            big = big[:0]
        small = np.ones(len(f), dtype=bool)
        small[big] = False
        self._big = np.sort(big)
        self._small = np.flatnonzero(small)  # tree index -> face index
        self.max_radius = float(self._disk[6, self._small].max())
        # radius classes of the ordinary triangles, each with its own tree and R_max, so
        # that a few large triangles (a coarse garment beside a fine body) do not widen the
        # search balls among the many small ones
        self._levels = []
        r_small = self._disk[6, self._small]
        edges = _LEVEL_FACTOR ** np.arange(1, _LEVELS) * float(np.median(r_small))
        level_of = np.searchsorted(edges, r_small)
        for lv in range(_LEVELS):
            idx = self._small[level_of == lv]
            if len(idx):
                self._levels.append((cKDTree(centroids[idx], leafsize=64, balanced_tree=False),
                                     idx, float(self._disk[6, idx].max())))
        self._workers = -1
        self._grids: dict[float, _FarGrid] = {}

    @property
    def num_faces(self) -> int:
        """Number of faces ``F``."""
        return len(self.faces)

    # ----------------------------------------------------------------------------------------

    def _candidates(
        self, xT: np.ndarray, rows: np.ndarray, fidx: np.ndarray, upper: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Exact squared distances of the pairs (point ``rows[j]``, face ``fidx[j]``) that can
        beat ``upper[rows[j]]``.

        A pair is evaluated only if the distance from the point to the triangle's bounding
        disk (a lower bound of the distance to the triangle) is below its point's upper bound
        (plus a relative slack, far above the rounding of the bound).

        Returns:
            ``rows``, ``faces`` and ``dist2`` of the evaluated pairs.
        """
        out_r, out_f, out_d = [], [], []
        for s in range(0, len(rows), _PAIR_BATCH):
            r, f = rows[s:s + _PAIR_BATCH], fidx[s:s + _PAIR_BATCH]
            p = np.take(xT, r, axis=1)
            dk = np.take(self._disk, f, axis=1)
            dx, dy, dz = p[0] - dk[0], p[1] - dk[1], p[2] - dk[2]
            z = dx * dk[3] + dy * dk[4] + dz * dk[5]
            qx, qy, qz = dx - z * dk[3], dy - z * dk[4], dz - z * dk[5]
            rho = np.sqrt(qx * qx + qy * qy + qz * qz)
            out = np.maximum(rho - dk[6], 0.0)
            lb2 = z * z + out * out
            u = upper[r] * (1.0 + _RADIUS_SLACK) + _RADIUS_SLACK * dk[6]
            keep = np.flatnonzero(lb2 < u * u)
            if len(keep) == 0:
                continue
            r, f, p = r[keep], f[keep], p[:, keep]
            out_r.append(r)
            out_f.append(f)
            out_d.append(_kernel(p[0], p[1], p[2], np.take(self._tab, f, axis=1))[2])
        if not out_r:
            empty = np.zeros(0, dtype=np.int64)
            return empty, empty, np.zeros(0)
        return np.concatenate(out_r), np.concatenate(out_f), np.concatenate(out_d)

    def _improve(
        self,
        xT: np.ndarray,
        rows: np.ndarray,
        fidx: np.ndarray,
        upper: np.ndarray,
        best2: np.ndarray,
        face: np.ndarray,
    ) -> None:
        """Lower ``best2``/``face`` (in place) to the best evaluated candidate of every row."""
        r, f, d2 = self._candidates(xT, rows, fidx, upper)
        if len(r) == 0:
            return
        low = best2.copy()
        np.minimum.at(low, r, d2)
        win = d2 == low[r]
        win &= d2 < best2[r]
        face[r[win]] = f[win]  # among ties, whichever is written last
        best2[:] = low

    def _far_grid(self, limit: float, n_points: int) -> _FarGrid:
        """The (cached) grid of cells at ``limit + R_max`` or farther from every centroid,
        with about two cells a query point (4 096 to 262 144 cells)."""
        cells = int(np.clip(2 * n_points, 1 << 12, _GRID_CELLS))
        grid = self._grids.get(limit)
        if grid is None or grid.cells < cells // 8:
            if len(self._grids) >= 4:
                self._grids.clear()
            grid = _FarGrid(self.centroids[self._small], limit + self.max_radius, cells)
            self._grids[limit] = grid
        return grid

    def _search(self, x: np.ndarray, limit: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact squared distance and closest face of ``x``, certified up to ``limit``.

        Rows whose distance is ``>= limit`` may come back with any ``dist2 >= limit**2``
        (inf included) and face ``-1``. The radius classes are searched from the smallest
        triangles up, each bounded by the best distance found so far.
        """
        n = len(x)
        xT = np.ascontiguousarray(x.T)
        best2 = np.full(n, np.inf)
        face = np.full(n, -1, dtype=np.int64)
        upper = np.full(n, limit)
        for tree, faces, r_max in self._levels:
            self._search_level(x, xT, tree, faces, r_max, limit, upper, best2, face)
        return best2, face

    def _search_level(self, x: np.ndarray, xT: np.ndarray, tree: cKDTree, faces: np.ndarray,
                      r_max: float, limit: float, upper: np.ndarray, best2: np.ndarray,
                      face: np.ndarray) -> None:
        """Lower ``best2``/``face``/``upper`` (in place) with one radius class's triangles
        (``faces``: tree index -> face index; ``r_max``: their largest radius)."""
        n, n_faces = len(x), len(faces)
        k = min(self.k, n_faces)
        # 1. the k nearest centroids; none within upper + R_max: no triangle can do better
        bound = limit + r_max if math.isfinite(limit) else np.inf
        d, idx = tree.query(x, k=k, distance_upper_bound=bound, workers=self._workers)
        d, idx = d.reshape(n, -1), idx.reshape(n, -1)
        # the nearest centroid lies on the mesh: its distance bounds the point's from above
        np.minimum(upper, d[:, 0], out=upper)
        rows, cols = np.nonzero(idx < n_faces)
        self._improve(xT, rows, faces[idx[rows, cols]], upper, best2, face)
        # 2. certified: every triangle beyond the k-th centroid is at least d_k - R_max away
        np.minimum(upper, np.sqrt(best2), out=upper)
        todo = np.flatnonzero(d[:, -1] - r_max < upper)
        # 3. the others: every centroid within upper + R_max, fetched as lists, a group of
        # points at a time (a group's lists hold at most about _BALL_ENTRIES indices even if
        # every ball holds every face); small groups query on one thread, as starting the
        # threads would cost more than they save
        group = int(np.clip(_BALL_ENTRIES // n_faces, 256, _BALL_POINTS))
        workers = self._workers if group >= 4096 else 1
        acc_r: list[np.ndarray] = []
        acc_f: list[np.ndarray] = []
        acc_n = 0
        for s in range(0, len(todo), group):
            g = todo[s:s + group]
            radius = (upper[g] + r_max) * (1.0 + _RADIUS_SLACK)
            lists = tree.query_ball_point(x[g], radius, workers=workers, return_sorted=False)
            length = np.fromiter(map(len, lists), dtype=np.int64, count=len(g))
            acc_f.append(faces[np.fromiter(chain.from_iterable(lists), dtype=np.int64,
                                           count=int(length.sum()))])
            acc_r.append(np.repeat(g, length))
            acc_n += len(acc_f[-1])
            if acc_n >= _BALL_PAIRS or s + group >= len(todo):
                self._improve(xT, np.concatenate(acc_r), np.concatenate(acc_f), upper, best2,
                              face)
                acc_r, acc_f, acc_n = [], [], 0
        np.minimum(upper, np.sqrt(best2), out=upper)

    def _brute_big(self, x: np.ndarray, best2: np.ndarray, face: np.ndarray) -> None:
        """Lower ``best2``/``face`` (in place) with the oversized triangles, every point
        against every one of them."""
        if len(self._big) == 0 or len(x) == 0:
            return
        xT = np.ascontiguousarray(x.T)
        per = max(1, _PAIR_BATCH // len(self._big))
        for s in range(0, len(x), per):
            r = np.repeat(np.arange(s, min(s + per, len(x))), len(self._big))
            f = np.tile(self._big, len(r) // len(self._big))
            p = np.take(xT, r, axis=1)
            d2 = _kernel(p[0], p[1], p[2], np.take(self._tab, f, axis=1))[2]
            d2 = d2.reshape(-1, len(self._big))
            j = np.argmin(d2, axis=1)
            m = d2[np.arange(len(d2)), j]
            rows = np.arange(s, s + len(d2))
            win = m < best2[rows]
            best2[rows[win]] = m[win]
            face[rows[win]] = self._big[j[win]]

    # ----------------------------------------------------------------------------------------

    def query(
        self, points: np.ndarray, max_distance: float | None = None, chunk: int = 65536
    ) -> MeshQuery:
        """Exact distance, closest face and closest point of every point.

        Args:
            points: ``(N, 3)`` query points.
            max_distance: truncation distance (``> 0``), or ``None`` for none. Points at or
                beyond it get ``distance == max_distance``, ``face == -1`` and a NaN closest
                point; the others get their exact values.
            chunk: points searched at a time (bounds the memory, not the result).

        Returns:
            A :class:`MeshQuery`: ``distance (N,)`` float64 (``min(exact, max_distance)``),
            ``face (N,)`` int64 and ``closest (N, 3)`` float64.

        Raises:
            ValueError: on wrong ``points`` (shape, dtype, non-finite values), a
                ``max_distance`` that is not positive, or ``chunk < 1``.
        """
        x, limit, distance, face = self._distances(points, max_distance, chunk)
        closest = np.full((len(x), 3), np.nan)
        hit = np.flatnonzero(face >= 0)
        for s in range(0, len(hit), _PAIR_BATCH):
            h = hit[s:s + _PAIR_BATCH]
            p = np.take(x, h, axis=0).T
            tab = np.take(self._tab, face[h], axis=1)
            v, w, _ = _kernel(p[0], p[1], p[2], tab)
            for i in range(3):
                closest[h, i] = tab[_AX + i] + v * tab[_ABX + i] + w * tab[_ACX + i]
        return MeshQuery(distance=distance, face=face, closest=closest)

    def _distances(
        self, points: np.ndarray, max_distance: float | None, chunk: int
    ) -> tuple[np.ndarray, float, np.ndarray, np.ndarray]:
        """Validated points, the limit (inf for none), distances and faces."""
        x = _check_points(points)
        if max_distance is None:
            limit = math.inf
        else:
            limit = float(max_distance)
            if not limit > 0.0:
                raise ValueError(f"max_distance: expected a positive float or None, "
                                 f"got {max_distance!r}")
        if isinstance(chunk, bool) or int(chunk) != chunk or chunk < 1:
            raise ValueError(f"chunk: expected an integer >= 1, got {chunk!r}")
        chunk = int(chunk)
        n = len(x)
        best2 = np.full(n, np.inf)
        face = np.full(n, -1, dtype=np.int64)
        # points with no centroid within limit + R_max are at limit or beyond: no search
        if math.isfinite(limit) and n:
            todo = np.flatnonzero(~self._far_grid(limit, n)(x))
        else:
            todo = np.arange(n)
        for s in range(0, len(todo), chunk):
            g = todo[s:s + chunk]
            best2[g], face[g] = self._search(x[g], limit)
        self._brute_big(x, best2, face)
        distance = np.sqrt(best2)
        if math.isfinite(limit):
            cut = ~(distance < limit)  # not searched, or a face at limit or beyond
            distance[cut] = limit
            face[cut] = -1
        return x, limit, distance, face

    def __call__(self, points: np.ndarray, max_distance: float | None = None) -> np.ndarray:
        """``(N,)`` distances of ``points`` (see :meth:`query`; no closest points made)."""
        return self._distances(points, max_distance, 65536)[2]


def sample_surface(
    verts: np.ndarray, faces: np.ndarray, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted uniform samples on a triangle mesh.

    Args:
        verts: ``(V, 3)`` vertex coordinates.
        faces: ``(F, 3)`` integer vertex indices.
        n: number of samples (``>= 0``).
        rng: the random generator drawn from.

    Returns:
        ``points (n, 3)`` float64 on the surface and ``face (n,)`` int64, the face each was
        drawn on (with probability proportional to its area).

    Raises:
        ValueError: on a malformed mesh (as :class:`MeshDistance`), ``n < 0`` or a mesh of
            zero total area.
    """
    v, f = check_mesh(verts, faces, min_faces=1)
    if int(n) != n or n < 0:
        raise ValueError(f"n: expected an integer >= 0, got {n!r}")
    n = int(n)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    cdf = np.cumsum(area)
    total = cdf[-1]
    if not total > 0.0:
        raise ValueError("verts/faces: expected a mesh of positive area, got zero area")
    # u in [0, total): searchsorted(side="right") never picks a zero-area face
    face = np.searchsorted(cdf, rng.random(n) * total, side="right")
    # u rounded up to the total: the last face of positive area
    face = np.minimum(face, np.flatnonzero(area > 0)[-1]).astype(np.int64)
    r = rng.random((n, 2))
    flip = r.sum(axis=1) > 1.0
    r[flip] = 1.0 - r[flip]
    fa = a[face]
    points = fa + r[:, :1] * (b[face] - fa) + r[:, 1:] * (c[face] - fa)
    return points, face
