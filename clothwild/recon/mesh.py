"""Meshes from distance volumes: marching cubes, Laplacian smoothing, mirroring (the release's way).

* :func:`extract_mesh` is the release's meshing step (REFERENCE.md §3): scikit-image's Lewiner
  marching cubes on ``-100 * volume`` at level ``-100 * iso``, faces reversed, coincident
  vertices merged as the release's ``trimesh.Trimesh(verts, faces)`` does, vertices mapped
  ``verts / R * (b_max - b_min) + b_min``. Only the cells next to inside points are visited
  (bit-identical to the full-volume call, a fraction of the time: most of a grid is outside).
* :func:`laplacian_smooth` reproduces ``trimesh.smoothing.filter_laplacian(mesh, lamb=0.5)``
  (10 explicit iterations of umbrella smoothing, volume kept by rescaling about the initial
  centre of mass) without building a ``Trimesh``, 15-20x faster; :func:`laplacian_smooth_naive`
  is trimesh itself, the slow reference. The step matrix (:class:`SmoothingOperator`) is built
  once per connectivity: the second smoothing of a garment, after posing, reuses it.
* :func:`mirror_x` makes the right shoe from the left one; :func:`concat_meshes` joins meshes.

No trimesh object is built outside the reference (STYLE.md rule 7); trimesh is imported there
only.
"""

from __future__ import annotations

import logging
import math
import threading
import warnings
import weakref
from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp
import torch
from skimage.measure import marching_cubes

from clothwild.ops.checks import check_mesh
from clothwild.recon.grid import GridSpec, mc_level, outside_value

logger = logging.getLogger(__name__)


def _empty_mesh() -> tuple[np.ndarray, np.ndarray]:
    return np.zeros((0, 3), dtype=np.float64), np.zeros((0, 3), dtype=np.int64)


# --------------------------------------------------------------------------------------------
# Marching cubes
# --------------------------------------------------------------------------------------------


def extract_mesh(
    volume: np.ndarray, grid: GridSpec, iso: float, merge: bool = True, crop: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """The release's marching cubes on a distance volume.

    ``skimage.measure.marching_cubes(-100 * volume, level=-100 * iso, method="lewiner")``
    (the volume cast to float32 first, as the network's output is), faces reversed
    (``faces[:, ::-1]``), then what the release's ``trimesh.Trimesh(np.float64(verts), faces)``
    does by default (``process=True``): vertices that round to the same ``1e-8`` (in grid
    index units) are merged (:func:`merge_close_vertices`); then vertices are mapped to the
    world as ``verts / R * (b_max - b_min) + b_min`` in float64. Inside is ``volume < iso``.

    With ``crop`` (the default) marching cubes only visits the cells that can hold a triangle
    (:func:`_lewiner_near_inside`); the result is bit-identical to the full-volume call
    (``crop=False``), same vertices, faces and order, in a fraction of the time (most of a
    garment's grid is far outside).

    Args:
        volume: ``(R, R, R)`` distances indexed ``[i, j, k]`` (:func:`~clothwild.recon.grid.
            dense_field` or :func:`~clothwild.recon.grid.narrow_band_field`'s ``.volume``).
        grid: the grid the volume was sampled on.
        iso: distance threshold (metres).
        merge: merge coincident vertices as the release's ``Trimesh`` does (rarely changes
            anything: a vertex lands on a grid point within float32 precision), then drop
            the faces the merge left with a repeated vertex. Dropping them is a deviation:
            trimesh keeps them, and their repeated directed edges make its Laplacian rows
            sum to less than one, so the release's smoothing pulls their vertex towards the
            origin (measured: a shoe vertex moved 0.47 m, to the crotch, and posing then tore
            the shoe). They have no area, so the surface is unchanged.
        crop: skip the cells with no inside corner (exact); ``False`` runs scikit-image on
            the whole volume, the plain path it is tested against.

    Returns:
        ``verts (V, 3)`` float64 world coordinates and ``faces (F, 3)`` int64; both empty
        when the volume never crosses the level.
    """
    if not isinstance(grid, GridSpec):
        raise ValueError(f"grid: expected a GridSpec, got {type(grid).__name__}")
    vol = np.asarray(volume)
    if vol.shape != grid.shape:
        raise ValueError(f"volume: expected shape {grid.shape}, got {vol.shape}")
    iso = float(iso)
    if not math.isfinite(iso):
        raise ValueError(f"iso: expected a finite float, got {iso!r}")
    v32 = np.ascontiguousarray(vol, dtype=np.float32)
    if np.isnan(v32).any():  # marching cubes meshed around them without a word
        raise ValueError(f"volume: expected distances, got {int(np.isnan(v32).sum())} NaN "
                         "(the field is undefined there)")
    inside = v32 < np.float32(outside_value(iso))  # == mc_inside(v32, iso)
    n_in = int(np.count_nonzero(inside))
    if n_in == 0 or n_in == v32.size:
        return _empty_mesh()
    try:
        if crop:
            verts, faces = _lewiner_near_inside(v32, inside, mc_level(iso))
        else:
            verts, faces, _, _ = marching_cubes(
                np.float32(-100.0) * v32, level=mc_level(iso), method="lewiner"
            )
    except (RuntimeError, ValueError) as exc:  # no crossing at this level
        logger.debug("marching cubes found no surface: %s", exc)
        return _empty_mesh()
    faces = np.ascontiguousarray(faces[:, ::-1], dtype=np.int64)
    verts = np.float64(verts)
    if merge:
        verts, faces = merge_close_vertices(verts, faces)
        verts, faces = drop_repeated_vertex_faces(verts, faces)
    lo = np.asarray(grid.b_min, dtype=np.float64)
    size = np.asarray(grid.b_max, dtype=np.float64) - lo
    verts = verts / grid.resolution  # in place from here: (v / R) * size + lo, as before
    verts *= size
    verts += lo
    return verts, faces


def _inside_bounds(inside: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per axis, the first and last index holding an inside point (``inside`` not empty)."""
    a0 = np.flatnonzero(inside.reshape(inside.shape[0], -1).any(axis=1))
    plane = inside.any(axis=0)
    a1 = np.flatnonzero(plane.any(axis=1))
    a2 = np.flatnonzero(plane.any(axis=0))
    return np.array([a0[0], a1[0], a2[0]]), np.array([a0[-1], a1[-1], a2[-1]])


def _dilate(mask: np.ndarray) -> np.ndarray:
    """``mask`` grown by one index along every axis (a 3x3x3 box), within its bounds."""
    out = mask
    for axis in range(out.ndim):
        o = np.moveaxis(out, axis, 0)
        if len(o) < 2:
            continue
        pair = o[:-1] | o[1:]  # pair[i] = o[i] | o[i + 1]
        grown = np.empty_like(o)
        grown[0], grown[-1] = pair[0], pair[-1]
        np.bitwise_or(pair[:-1], pair[1:], out=grown[1:-1])  # o[i - 1] | o[i] | o[i + 1]
        out = np.moveaxis(grown, 0, axis)
    return out


def _lewiner_near_inside(
    v32: np.ndarray, inside: np.ndarray, level: float
) -> tuple[np.ndarray, np.ndarray]:
    """scikit-image's Lewiner marching cubes on ``-100 * v32``, visiting only useful cells.

    A cell makes triangles only if its eight corners are mixed, so one of them is inside and
    the cell lies in the bounding box of the inside points grown by one index. Two exact
    shortcuts follow, and the output is the full-volume call's, bit for bit:

    * the volume is cut *above* that box (``[:hi]`` on every axis): the cells are still
      visited in the same order from the same origin, so every vertex gets the same float32
      coordinates, the same index and every face the same place;
    * the other cells are skipped with scikit-image's ``mask`` (a boolean per point;
      scikit-image visits a cell when the mask holds at one of its corners), rather than cut
      away below the box, which would shift the coordinates and change their float32
      rounding. The mask is the inside set grown by one index along every axis (3x3x3), so
      whichever corner scikit-image tests, every mixed cell is visited; a cell it skips has
      no inside corner and would give no triangle.

    Args:
        v32: ``(R, R, R)`` float32 distances, C-contiguous.
        inside: ``v32``'s inside points (``mc_inside``); neither empty nor full.
        level: the marching-cubes level (``mc_level(iso)``).

    Returns:
        ``verts (V, 3)`` float32 (grid index units) and ``faces (F, 3)`` int32, as
        ``marching_cubes(-100 * v32, level, method="lewiner")[:2]``.
    """
    first, last = _inside_bounds(inside)
    shape = np.asarray(v32.shape)
    lo = np.maximum(first - 1, 0)
    hi = np.minimum(last + 2, shape)
    sub = np.multiply(v32[: hi[0], : hi[1], : hi[2]], np.float32(-100.0))
    box = tuple(slice(a, b) for a, b in zip(lo.tolist(), hi.tolist(), strict=True))
    mask = np.zeros(sub.shape, dtype=bool)
    mask[box] = _dilate(inside[box])
    verts, faces, _, _ = marching_cubes(sub, level=level, method="lewiner", mask=mask)
    return verts, faces


def drop_repeated_vertex_faces(verts: np.ndarray, faces: np.ndarray
                               ) -> tuple[np.ndarray, np.ndarray]:
    """Remove the faces that name a vertex twice (no area) and the vertices left unused.

    Returns:
        ``verts (V', 3)`` and ``faces (F', 3)``, order kept (the input itself when no face
        repeats a vertex).
    """
    v, f = check_mesh(verts, faces)
    bad = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
    if not bad.any():
        return v, f
    f = f[~bad]
    used = np.zeros(len(v), dtype=bool)
    used[f.reshape(-1)] = True
    new_index = np.cumsum(used) - 1
    return v[used], new_index[f]


def merge_close_vertices(
    verts: np.ndarray, faces: np.ndarray, digits: int = 8
) -> tuple[np.ndarray, np.ndarray]:
    """trimesh's ``merge_vertices`` as ``Trimesh(..., process=True)`` runs it.

    Vertices whose coordinates agree after ``round(v * 10**digits)`` become one (the first in
    order is kept, order is kept); vertices no face references are dropped; faces are
    re-indexed (a face may become degenerate; it is kept, as trimesh keeps it).

    Marching cubes puts every vertex on a grid edge, at integer coordinates but along the
    edge's axis, so two can only coincide at (within ``1e-8`` of) a grid point: only those
    candidates are compared, which keeps this linear.

    Args:
        verts: ``(V, 3)`` float64 (marching-cubes vertices, grid index units).
        faces: ``(F, 3)`` int64.

    Returns:
        ``verts (V', 3)`` and ``faces (F, 3)`` int64.

    Raises:
        ValueError: For ``digits`` outside 0-12, or coordinates too large to round at
            ``digits`` in 64-bit integers (every vertex would merge into one).
    """
    if isinstance(digits, bool) or not isinstance(digits, int) or not 0 <= digits <= 12:
        raise ValueError(f"digits: expected an integer from 0 to 12, got {digits!r}")
    v, f = check_mesh(verts, faces)
    if len(v) and float(np.abs(v).max()) * 10.0 ** digits >= 2.0 ** 62:
        raise ValueError(f"verts: coordinates up to {float(np.abs(v).max()):.3g} cannot be "
                         f"rounded at {digits} digits in 64-bit integers")
    referenced = np.zeros(len(v), dtype=bool)
    referenced[f.reshape(-1)] = True
    off = v - np.round(v)  # distance to the nearest grid point, per axis
    np.abs(off, out=off)
    near = np.maximum(np.maximum(off[:, 0], off[:, 1]), off[:, 2]) <= 1e-6  # max over axis 1
    cand = np.flatnonzero(near & referenced)
    keep = referenced.copy()
    target = np.arange(len(v))
    if len(cand) > 1:
        q = np.round(v[cand] * (10**digits)).astype(np.int64)
        _, first, inverse = np.unique(q, axis=0, return_index=True, return_inverse=True)
        owner = cand[first][inverse.reshape(-1)]  # first candidate with the same rounded row
        dup = owner != cand
        if dup.any():
            keep[cand[dup]] = False
            target[cand] = owner
    if keep.all():
        return v, f
    new_index = np.cumsum(keep) - 1
    return v[keep], new_index[target][f]


# --------------------------------------------------------------------------------------------
# Laplacian smoothing
# --------------------------------------------------------------------------------------------


def _mass_origin(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """trimesh's integration origin: the bounding-box centre of every ``(F // 10 + 1)``-th face.

    For an open mesh the "volume" depends on this origin, so it is reproduced exactly; it moves
    with the mesh under translation and scaling, as the volume constraint needs.
    """
    pts = verts[faces[:: len(faces) // 10 + 1].reshape(-1)]
    return (pts.min(axis=0) + pts.max(axis=0)) / 2.0


_FACE_BLOCK = 4096  # faces per block in the volume sums: the scratch arrays stay in cache


def _face_blocks(verts: np.ndarray, faces_t: np.ndarray, origin: np.ndarray):  # noqa: ANN202
    """Yield ``p (3 coords, 3 corners, B)``: corner coordinates less ``origin``, block by block.

    The arrays are reused from block to block (copy what must outlive one).
    """
    vt = np.ascontiguousarray(verts.T) - origin[:, None]  # == gathering, then subtracting
    n_faces = faces_t.shape[1]
    buf = np.empty((3, 3, min(_FACE_BLOCK, n_faces)))
    for start in range(0, n_faces, _FACE_BLOCK):
        fb = faces_t[:, start:start + _FACE_BLOCK]
        p = buf[..., : fb.shape[1]]
        np.take(vt, fb, axis=1, out=p)
        yield p


def _signed_volume(verts: np.ndarray, faces_t: np.ndarray) -> float:
    """trimesh's ``mass_properties(...)["volume"]``: ``sum n_x (x0 + x1 + x2) / 6``.

    The flux of ``(x, 0, 0)`` through the faces about :func:`_mass_origin`, ``n`` the
    (unnormalised) face normal; the enclosed volume for a closed mesh. Summed over blocks
    of faces (:func:`_face_blocks`), which changes the rounding of the sum only (1e-16).

    Args:
        verts: ``(V, 3)`` float64.
        faces_t: ``(3, F)`` int, the faces transposed.
    """
    o = _mass_origin(verts, faces_t.T)
    total = 0.0
    nx = tmp = sx = None
    for (x0, x1, x2), (y0, y1, y2), (z0, z1, z2) in _face_blocks(verts, faces_t, o):
        if nx is None or len(nx) != len(x0):
            nx, tmp, sx = np.empty(len(x0)), np.empty(len(x0)), np.empty(len(x0))
        np.subtract(y1, y0, out=nx)  # nx = (y1 - y0) (z2 - z1) - (z1 - z0) (y2 - y1)
        np.subtract(z2, z1, out=tmp)
        nx *= tmp
        np.subtract(z1, z0, out=tmp)
        np.subtract(y2, y1, out=sx)
        tmp *= sx
        nx -= tmp
        np.add(x0, x1, out=sx)
        sx += x2
        total += float(nx @ sx)
    return total / 6.0


def _volume_centroid(verts: np.ndarray, faces_t: np.ndarray) -> tuple[float, np.ndarray]:
    """trimesh's ``mesh.volume`` and ``mesh.center_mass`` (divergence theorem).

    About the origin ``o`` of :func:`_mass_origin`, with face normal ``n = (x1 - x0) x
    (x2 - x1)``: volume ``sum n_x (x0 + x1 + x2)_x / 6`` and centre of mass
    ``o + sum n * q / 24 / volume`` per coordinate, ``q = x0^2 + x1^2 + x0 x1 + x2 (x0 + x1 +
    x2)`` (the flux of ``x^2 / 2`` along each axis). Summed over blocks of faces
    (:func:`_face_blocks`), which changes the rounding of the sums only (1e-16).

    Args:
        verts: ``(V, 3)`` float64.
        faces_t: ``(3, F)`` int, the faces transposed.

    Returns:
        ``(volume, (3,) centre)``; the centre is NaN or inf when the volume is 0.
    """
    o = _mass_origin(verts, faces_t.T)
    vol6 = 0.0
    moment = np.zeros(3)
    e1 = e2 = n = tmp = s = q = None
    for p in _face_blocks(verts, faces_t, o):  # p[c, corner]
        if e1 is None or e1.shape != p[:, 0].shape:
            e1, e2, n = np.empty_like(p[:, 0]), np.empty_like(p[:, 0]), np.empty_like(p[:, 0])
            tmp, s, q = np.empty_like(p[0, 0]), np.empty_like(p[0, 0]), np.empty_like(p[0, 0])
        np.subtract(p[:, 1], p[:, 0], out=e1)
        np.subtract(p[:, 2], p[:, 1], out=e2)
        for c in range(3):
            a, b = (c + 1) % 3, (c + 2) % 3
            np.multiply(e1[a], e2[b], out=n[c])
            np.multiply(e1[b], e2[a], out=tmp)
            n[c] -= tmp
        for c in range(3):
            a, b, d = p[c]
            np.add(a, b, out=s)
            s += d
            if c == 0:
                vol6 += float(n[0] @ s)
            np.multiply(a, a, out=q)
            np.multiply(b, b, out=tmp)
            q += tmp
            np.multiply(a, b, out=tmp)
            q += tmp
            np.multiply(d, s, out=tmp)
            q += tmp
            moment[c] += n[c] @ q
    vol = vol6 / 6.0
    with np.errstate(divide="ignore", invalid="ignore"):
        centre = moment / 24.0 / vol + o
    return vol, centre


def _volume_scale(vol_ini: float, vol_new: float) -> np.float64:
    """trimesh's ``(vol_ini / vol_new) ** (1 / 3)`` in numpy float64 (NaN if negative)."""
    return (np.float64(vol_ini) / np.float64(vol_new)) ** (1.0 / 3.0)


def _edge_lists(n_verts: int, faces: np.ndarray, diagonal: bool) -> tuple[np.ndarray, ...]:
    """trimesh's directed edges ``(f0, f1), (f1, f2), (f2, f0)``, optionally plus ``(i, i)``.

    Returns:
        ``(rows, cols, count)``: int32 (int64 past 2^31 vertices) entry lists, the diagonal
        entries last, and the number of directed edges leaving each vertex (repeats counted).
    """
    idx = np.int32 if n_verts < 2**31 else np.int64
    f = np.asarray(faces)
    m = 3 * len(f)
    total = m + n_verts if diagonal else m
    rows = np.empty(total, dtype=idx)
    cols = np.empty(total, dtype=idx)
    rows[:m].reshape(3, -1)[...] = f.T
    c3 = cols[:m].reshape(3, -1)
    for k in range(3):
        c3[k] = f[:, (k + 1) % 3]
    if diagonal:
        rows[m:] = np.arange(n_verts, dtype=idx)
        cols[m:] = rows[m:]
    count = np.bincount(rows[:m], minlength=n_verts)
    return rows, cols, count


def umbrella_operator(
    n_verts: int, faces: np.ndarray, lamb: float | None = None
) -> tuple[sp.csr_matrix, bool]:
    """trimesh's default Laplacian operator (``laplacian_calculation(mesh)``) as CSR.

    trimesh takes the directed edges ``(f0, f1), (f1, f2), (f2, f0)`` of every face, sets
    ``L[i, j] = 1`` for every distinct directed edge and divides row ``i`` by the number of
    directed edges leaving ``i`` *counting repeats*. So rows sum to one unless a directed edge
    repeats (inconsistently oriented or non-manifold faces) or a vertex has no edge (its row is
    zero, and smoothing pulls it towards the origin).

    Args:
        n_verts: ``V``; vertices past the largest face index are treated as isolated
            (trimesh itself would fail on them).
        faces: ``(F, 3)`` int.
        lamb: if given, return the smoothing step ``(1 - lamb) I + lamb L`` instead of ``L``
            (column indices sorted, explicit zeros on the diagonal of edge-free rows).

    Returns:
        ``(L or step (V, V) csr float64, rows of L sum to one)``.

    Raises:
        ValueError: If a face index lies outside ``[0, V)``.
    """
    f = np.asarray(faces)
    if f.size and (f.min() < 0 or f.max() >= n_verts):
        raise ValueError(f"faces: expected indices in [0, {n_verts}), got "
                         f"[{f.min()}, {f.max()}]")
    if lamb is not None and n_verts < 2**31:
        fast = _step_without_repeats(n_verts, f, float(lamb))
        if fast is not None:
            return fast
    return _umbrella_general(n_verts, faces, lamb)


def _umbrella_general(
    n_verts: int, faces: np.ndarray, lamb: float | None
) -> tuple[sp.csr_matrix, bool]:
    """:func:`umbrella_operator` for any faces (repeated directed edges and loops included)."""
    diagonal = lamb is not None
    rows, cols, count = _edge_lists(n_verts, faces, diagonal)
    m = len(rows) - n_verts if diagonal else len(rows)
    data = np.ones(len(rows))
    data[m:] = 0.5  # a marker on every diagonal entry (edges weigh 1): summed, 0.5 + #edges
    op = sp.csr_matrix((data, (rows, cols)), shape=(n_verts, n_verts))  # summed, sorted
    op.sum_duplicates()
    op.sort_indices()
    per_row = np.diff(op.indptr)
    with np.errstate(divide="ignore"):
        inv = np.where(count > 0, 1.0 / count.astype(np.float64), 0.0)  # edge-free rows stay 0
    if not diagonal:
        op.data = np.repeat(inv, per_row)
        return op, bool(np.all(per_row == count) and np.all(count > 0))
    lamb = float(lamb)
    summed = op.data
    is_edge = summed >= 1.0  # some edge behind the entry (the diagonal marker alone is 0.5)
    is_diag = summed - np.floor(summed) == 0.5  # sums of 1s and one 0.5 are exact
    loops = rows[:m] == cols[:m]  # directed edges (i, i): a degenerate face
    # distinct edges per row: entries less a diagonal entry that holds no edge
    edges_per_row = per_row - 1
    if loops.any():
        edges_per_row += np.bincount(rows[:m][loops], minlength=n_verts) > 0
    op.data = np.repeat(lamb * inv, per_row) * is_edge + (1.0 - lamb) * is_diag
    return op, bool(np.all(edges_per_row == count) and np.all(count > 0))


def _step_without_repeats(
    n_verts: int, faces: np.ndarray, lamb: float
) -> tuple[sp.csr_matrix, bool] | None:
    """:func:`umbrella_operator`'s step matrix by one sort, or ``None`` if an edge repeats.

    Each directed edge ``(i, j)`` and each diagonal entry ``(i, i)`` becomes the key
    ``i * V + j`` (uint32 while ``V^2 < 2^32``); sorted, they are the CSR entries in row-major
    order with sorted columns. When no key repeats (no directed edge twice, no loop ``(i,
    i)``: every marching-cubes mesh) each row holds its distinct out-edges plus the diagonal,
    and the values are ``lamb / count`` off the diagonal and ``1 - lamb`` on it: the same
    matrix, array for array, as the general path, in half the time. Otherwise ``None``.
    """
    if faces.size and (faces.min() < 0 or faces.max() >= n_verts):
        return None  # the general path reports it
    key_t = np.uint32 if n_verts * n_verts < 2**32 else np.uint64
    m = 3 * len(faces)
    keys = np.empty(m + n_verts, dtype=key_t)
    edge_keys = keys[:m].reshape(3, -1)
    ft = faces.T.astype(key_t)
    np.multiply(ft, key_t(n_verts), out=edge_keys)  # row * V ...
    for k in range(3):
        edge_keys[k] += ft[(k + 1) % 3]  # ... + col, for (f0, f1), (f1, f2), (f2, f0)
    keys[m:] = np.arange(n_verts, dtype=key_t) * key_t(n_verts + 1)
    keys.sort()
    if np.any(keys[1:] == keys[:-1]):
        return None
    rows = keys // key_t(n_verts)
    cols = keys - rows * key_t(n_verts)
    indptr = np.empty(n_verts + 1, dtype=np.int32)
    indptr[0] = 0
    indptr[1:n_verts] = np.flatnonzero(rows[1:] != rows[:-1]) + 1  # every row has its (i, i)
    indptr[n_verts] = len(keys)
    per_row = np.diff(indptr)
    count = per_row - 1  # out-edges of each vertex (none repeats)
    with np.errstate(divide="ignore"):
        inv = np.where(count > 0, 1.0 / count.astype(np.float64), 0.0)
    data = np.repeat(lamb * inv, per_row)
    data[cols == rows] = 1.0 - lamb
    indices = cols.view(np.int32) if key_t is np.uint32 else cols.astype(np.int32)
    op = sp.csr_matrix((data, indices, indptr), shape=(n_verts, n_verts))
    op.has_sorted_indices = True
    return op, bool(np.all(count > 0))


class SmoothingOperator:
    """One mesh connectivity's smoothing step, built once and applied to any vertex positions.

    The pipeline smooths every garment twice with the same faces (after marching cubes and
    after posing); :func:`laplacian_smooth` keeps the last few operators it built (keyed by
    the faces array, checked against its content) and reuses them, or takes one explicitly.

    Attributes:
        n_verts: ``V``.
        lamb: the diffusion speed the step was built for.
        step: ``(V, V)`` csr ``(1 - lamb) I + lamb L`` (:func:`umbrella_operator`).
        stochastic: ``L``'s rows sum to one (the fast path of :func:`laplacian_smooth`).
        faces_t: ``(3, F)`` intp, the faces transposed (C-contiguous).
    """

    def __init__(self, n_verts: int, faces: np.ndarray, lamb: float = 0.5) -> None:
        f = np.asarray(faces)
        self.n_verts = int(n_verts)
        self.lamb = float(lamb)
        self.step, self.stochastic = umbrella_operator(self.n_verts, f, self.lamb)
        self.faces_t = np.ascontiguousarray(f.T, dtype=np.intp)
        self._torch: torch.Tensor | None = None

    def matches(self, n_verts: int, faces: np.ndarray, lamb: float) -> bool:
        """Whether this operator is the one of ``(n_verts, faces, lamb)`` (compares content)."""
        f = np.asarray(faces)
        return (self.n_verts == n_verts and self.lamb == lamb and f.shape[::-1] ==
                self.faces_t.shape and bool(np.array_equal(self.faces_t, f.T)))

    def apply(self, verts: np.ndarray, times: int = 1) -> np.ndarray:
        """``step^times @ verts`` for ``(V, 3)`` float64 ``verts`` (a new array).

        A torch CSR product (multithreaded where torch is); it equals scipy's ``step @ v``
        to rounding (a few 1e-16: the order of the sums differs).
        """
        if self._torch is None:
            s = self.step
            with warnings.catch_warnings():
                warnings.filterwarnings("ignore", message=".*[Ss]parse CSR tensor support")
                self._torch = torch.sparse_csr_tensor(
                    torch.from_numpy(s.indptr), torch.from_numpy(s.indices),
                    torch.from_numpy(s.data), s.shape, check_invariants=False,
                )
        copy = True if times == 0 else None  # never hand back the caller's array
        x = torch.from_numpy(np.array(verts, dtype=np.float64, order="C", copy=copy))
        for _ in range(times):
            x = self._torch @ x
        return x.numpy()


_OPERATORS: list[tuple[weakref.ref, SmoothingOperator]] = []
#: Operators kept: one per mesh a reconstruction smooths (at most five garments, the shoes
#: twice: the left shoe after meshing, the pair after posing), so that the smoothing after
#: posing finds the one the smoothing after meshing built.
_OPERATORS_KEPT = 6
#: The pipeline smooths garments in several threads at once (``ReconConfig.workers``).
_OPERATORS_LOCK = threading.Lock()


def smoothing_operator(n_verts: int, faces: np.ndarray, lamb: float = 0.5) -> SmoothingOperator:
    """The :class:`SmoothingOperator` of a mesh, reused if one of the last few calls built it.

    A hit needs the very same faces array (held weakly) with unchanged content (compared).
    """
    lamb = float(lamb)
    if isinstance(faces, np.ndarray):
        with _OPERATORS_LOCK:
            for ref, op in _OPERATORS:
                if ref() is faces and op.matches(n_verts, faces, lamb):
                    return op
    op = SmoothingOperator(n_verts, faces, lamb)
    if isinstance(faces, np.ndarray):
        with _OPERATORS_LOCK:
            kept = [e for e in _OPERATORS if e[0]() is not None][-(_OPERATORS_KEPT - 1):]
            _OPERATORS[:] = [*kept, (weakref.ref(faces), op)]
    return op


def laplacian_smooth(
    verts: np.ndarray,
    faces: np.ndarray,
    lamb: float = 0.5,
    iterations: int = 10,
    volume_constraint: bool = True,
    nan_fallback: bool = False,
    operator: SmoothingOperator | None = None,
) -> np.ndarray:
    """``trimesh.smoothing.filter_laplacian`` (explicit, umbrella weights), fast.

    Each iteration ``v <- v + lamb * (L v - v)`` with trimesh's operator
    (:func:`umbrella_operator`), applied as one sparse product with ``(1 - lamb) I + lamb L``;
    with ``volume_constraint``, then ``v <- (v - c) * (V0 / V(v))^(1/3) + c`` where ``V0`` and
    ``c`` are the initial volume and centre of mass, computed with trimesh's formulas and
    integration origin (:func:`_volume_centroid`; for an open mesh the "volume" depends on that
    origin, which moves with the mesh). When ``L``'s rows sum to one (every vertex on a face,
    no repeated directed edge: marching-cubes meshes) a step commutes with scaling about
    ``c``, so the ten rescales collapse into one at the end and only two volumes are computed.
    That equals trimesh to rounding (1e-15 here), except that trimesh turns the mesh into NaN
    when an *intermediate* volume ratio is negative or infinite and this path does so only
    for the last. Otherwise every iteration is rescaled, as trimesh does. Isolated vertices
    (an empty row of ``L``) move towards the origin by ``1 - lamb`` per step, as in trimesh.

    The step matrix is built once per connectivity (:func:`smoothing_operator`: smoothing the
    same faces array again, e.g. after posing, reuses it) and applied with torch's CSR product,
    which sums in another order than scipy's: results agree with it to a few 1e-16.

    Args:
        verts: ``(V, 3)`` vertices.
        faces: ``(F, 3)`` int triangles.
        lamb: diffusion speed (release: 0.5).
        iterations: passes (trimesh's default 10).
        volume_constraint: rescale to the initial volume (trimesh's default True).
        nan_fallback: return the input unchanged when the result holds NaN: what the release's
            check after meshing (``if not np.isnan(smooth.vertices).any()``) means to do. A
            deviation in effect: ``trimesh.smoothing.filter_laplacian`` writes into the mesh
            it smooths, so the release keeps the NaN mesh all the same.
        operator: the :class:`SmoothingOperator` of ``(len(verts), faces, lamb)``, if the
            caller has it (not checked against ``faces`` beyond its size).

    Returns:
        ``(V, 3)`` float64 smoothed vertices (NaN where trimesh gives NaN: a volume ratio that
        is negative, zero or infinite, e.g. an open or flat mesh). A mesh without faces is
        returned unchanged.
    """
    v0, f = check_mesh(verts, faces)
    if isinstance(lamb, bool) or not isinstance(lamb, int | float | np.number) or \
            not math.isfinite(float(lamb)):
        raise ValueError(f"lamb: expected a finite number, got {lamb!r}")
    lamb = float(lamb)
    if isinstance(iterations, bool) or not isinstance(iterations, int | np.integer) or \
            iterations < 0:
        raise ValueError(f"iterations: expected an int >= 0, got {iterations!r}")
    if len(f) == 0 or iterations == 0:
        return v0.copy()
    if operator is None:
        operator = smoothing_operator(len(v0), faces if isinstance(faces, np.ndarray) else f,
                                      lamb)
    elif (operator.n_verts, operator.lamb, operator.faces_t.shape) != (len(v0), lamb, f.T.shape):
        raise ValueError("operator: built for another mesh or lamb")
    faces_t = operator.faces_t
    v = v0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if volume_constraint:
            vol_ini, center = _volume_centroid(v0, faces_t)
        if not volume_constraint or operator.stochastic:
            v = operator.apply(v0, int(iterations))
            if volume_constraint:
                scale = _volume_scale(vol_ini, _signed_volume(v, faces_t))
                v -= center
                v *= scale
                v += center
        else:
            for _ in range(int(iterations)):
                v = operator.apply(v)
                scale = _volume_scale(vol_ini, _signed_volume(v, faces_t))
                v = (v - center) * scale + center
    if nan_fallback and np.isnan(v).any():
        logger.warning("laplacian smoothing produced NaN (volume ratio <= 0); keeping the "
                       "unsmoothed mesh, as the release's check means to")
        return v0.copy()
    return v


def laplacian_smooth_naive(
    verts: np.ndarray, faces: np.ndarray, lamb: float = 0.5, iterations: int = 10,
    volume_constraint: bool = True,
) -> np.ndarray:
    """The slow reference: ``trimesh.smoothing.filter_laplacian`` on ``Trimesh(process=False)``.

    Returns:
        ``(V, 3)`` float64.
    """
    import trimesh

    v, f = check_mesh(verts, faces)
    mesh = trimesh.Trimesh(v.copy(), f, process=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = trimesh.smoothing.filter_laplacian(
            mesh, lamb=lamb, iterations=iterations, volume_constraint=volume_constraint
        )
    return np.asarray(out.vertices, dtype=np.float64)


# --------------------------------------------------------------------------------------------
# Mirroring and concatenation
# --------------------------------------------------------------------------------------------


def mirror_x(verts: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Reflect a mesh in the plane ``x = 0`` (the right shoe from the left one).

    The reflection flips orientation, so the winding is reversed (``faces[:, ::-1]``, as the
    release does) and normals keep pointing outwards.

    Args:
        verts: ``(V, 3)`` vertices.
        faces: ``(F, 3)`` int triangles.

    Returns:
        ``verts (V, 3)`` float64 with ``x`` negated and ``faces (F, 3)`` int64, indexing the
        new vertices (offset them to concatenate, or use :func:`concat_meshes`).
    """
    v, f = check_mesh(verts, faces)
    out = v.copy()
    out[:, 0] = -out[:, 0]
    return out, np.ascontiguousarray(f[:, ::-1])


def with_mirror_x(verts: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mesh followed by its :func:`mirror_x` image (left shoe + right shoe, as the
    release's ``get_right_shoe``)."""
    return concat_meshes([(verts, faces), mirror_x(verts, faces)])


def concat_meshes(
    meshes: Sequence[tuple[np.ndarray, np.ndarray]],
) -> tuple[np.ndarray, np.ndarray]:
    """Concatenate meshes into one, offsetting each one's face indices.

    Args:
        meshes: ``[(verts (V_i, 3), faces (F_i, 3))]``.

    Returns:
        ``verts (sum V_i, 3)`` float64 and ``faces (sum F_i, 3)`` int64.
    """
    vs, fs = [], []
    offset = 0
    for i, mesh in enumerate(meshes):
        if not (isinstance(mesh, tuple | list) and len(mesh) == 2):
            raise ValueError(f"meshes[{i}]: expected a (verts, faces) pair, got {type(mesh)}")
        v, f = check_mesh(*mesh)
        vs.append(v)
        fs.append(f + offset)
        offset += len(v)
    if not vs:
        return _empty_mesh()
    return np.concatenate(vs), np.concatenate(fs)
