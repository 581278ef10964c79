"""Meshes from distance volumes: marching cubes, Laplacian smoothing, mirroring (the release's way).

* :func:`extract_mesh` is the release's meshing step (REFERENCE.md §3): scikit-image's Lewiner
  marching cubes on ``-100 * volume`` at level ``-100 * iso``, faces reversed, coincident
  vertices merged as the release's ``trimesh.Trimesh(verts, faces)`` does, vertices mapped
  ``verts / R * (b_max - b_min) + b_min``.
* :func:`laplacian_smooth` reproduces ``trimesh.smoothing.filter_laplacian(mesh, lamb=0.5)``
  (10 explicit iterations of umbrella smoothing, volume kept by rescaling about the initial
  centre of mass) without building a ``Trimesh``, 15-20x faster; :func:`laplacian_smooth_naive`
  is trimesh itself, the slow reference.
* :func:`mirror_x` makes the right shoe from the left one; :func:`concat_meshes` joins meshes.

No trimesh object is built outside the reference (STYLE.md rule 7); trimesh is imported there
only.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp
from skimage.measure import marching_cubes

from clothwild.recon.grid import GridSpec, mc_level, outside_value

logger = logging.getLogger(__name__)


def _empty_mesh() -> tuple[np.ndarray, np.ndarray]:
    return np.zeros((0, 3), dtype=np.float64), np.zeros((0, 3), dtype=np.int64)


def _check_mesh(verts: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    v = np.asarray(verts)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"verts: expected shape (V, 3), got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces: expected shape (F, 3), got {f.shape}")
    if f.size and not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces: expected integer indices, got dtype {f.dtype}")
    if f.size and (f.min() < 0 or f.max() >= len(v)):
        raise ValueError(
            f"faces: expected indices in [0, {len(v)}), got [{f.min()}, {f.max()}]"
        )
    return v.astype(np.float64, copy=False), f.astype(np.int64, copy=False)


# --------------------------------------------------------------------------------------------
# Marching cubes
# --------------------------------------------------------------------------------------------


def extract_mesh(
    volume: np.ndarray, grid: GridSpec, iso: float, merge: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """The release's marching cubes on a distance volume.

    ``skimage.measure.marching_cubes(-100 * volume, level=-100 * iso, method="lewiner")``
    (the volume cast to float32 first, as the network's output is), faces reversed
    (``faces[:, ::-1]``), then what the release's ``trimesh.Trimesh(np.float64(verts), faces)``
    does by default (``process=True``): vertices that round to the same ``1e-8`` (in grid
    index units) are merged (:func:`merge_close_vertices`); then vertices are mapped to the
    world as ``verts / R * (b_max - b_min) + b_min`` in float64. Inside is ``volume < iso``.

    Args:
        volume: ``(R, R, R)`` distances indexed ``[i, j, k]`` (:func:`~clothwild.recon.grid.
            dense_field` or :func:`~clothwild.recon.grid.narrow_band_field`'s ``.volume``).
        grid: the grid the volume was sampled on.
        iso: distance threshold (metres).
        merge: merge coincident vertices as the release's ``Trimesh`` does (rarely changes
            anything: a vertex lands on a grid point within float32 precision).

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
    fill = np.float32(outside_value(iso))
    n_in = int(np.count_nonzero(v32 < fill))  # == mc_inside(v32, iso).sum()
    if n_in == 0 or n_in == v32.size:
        return _empty_mesh()
    try:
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
    lo = np.asarray(grid.b_min, dtype=np.float64)
    size = np.asarray(grid.b_max, dtype=np.float64) - lo
    verts = verts / grid.resolution * size + lo
    return verts, faces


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
    """
    v, f = _check_mesh(verts, faces)
    referenced = np.zeros(len(v), dtype=bool)
    referenced[f.reshape(-1)] = True
    near = np.abs(v - np.round(v)).max(axis=1) <= 1e-6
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


def _signed_volume(verts: np.ndarray, faces_t: np.ndarray) -> float:
    """trimesh's ``mass_properties(...)["volume"]``: ``sum n_x (x0 + x1 + x2) / 6``.

    The flux of ``(x, 0, 0)`` through the faces about :func:`_mass_origin`, ``n`` the
    (unnormalised) face normal; the enclosed volume for a closed mesh.

    Args:
        verts: ``(V, 3)`` float64.
        faces_t: ``(3, F)`` int, the faces transposed.
    """
    ox = _mass_origin(verts, faces_t.T)[0]
    x, y, z = np.ascontiguousarray(verts.T)
    f0, f1, f2 = faces_t
    y0, y1, y2 = y[f0], y[f1], y[f2]
    z0, z1, z2 = z[f0], z[f1], z[f2]
    nx = (y1 - y0) * (z2 - z1) - (z1 - z0) * (y2 - y1)
    sx = x[f0] + x[f1] + x[f2] - 3.0 * ox
    return float(nx @ sx) / 6.0


def _volume_centroid(verts: np.ndarray, faces_t: np.ndarray) -> tuple[float, np.ndarray]:
    """trimesh's ``mesh.volume`` and ``mesh.center_mass`` (divergence theorem).

    About the origin ``o`` of :func:`_mass_origin`, with face normal ``n = (x1 - x0) x
    (x2 - x1)``: volume ``sum n_x (x0 + x1 + x2)_x / 6`` and centre of mass
    ``o + sum n * q / 24 / volume`` per coordinate, ``q = x0^2 + x1^2 + x0 x1 + x2 (x0 + x1 +
    x2)`` (the flux of ``x^2 / 2`` along each axis).

    Args:
        verts: ``(V, 3)`` float64.
        faces_t: ``(3, F)`` int, the faces transposed.

    Returns:
        ``(volume, (3,) centre)``; the centre is NaN or inf when the volume is 0.
    """
    o = _mass_origin(verts, faces_t.T)
    vt = np.ascontiguousarray(verts.T)
    p = [[vt[c][f] - o[c] for f in faces_t] for c in range(3)]  # p[c][corner]
    e1 = [p[c][1] - p[c][0] for c in range(3)]
    e2 = [p[c][2] - p[c][1] for c in range(3)]
    n = [e1[(c + 1) % 3] * e2[(c + 2) % 3] - e1[(c + 2) % 3] * e2[(c + 1) % 3] for c in range(3)]
    vol = 0.0
    moment = np.empty(3)
    for c in range(3):
        a, b, d = p[c]
        s = a + b + d
        if c == 0:
            vol = float(n[0] @ s) / 6.0
        moment[c] = n[c] @ (a * a + b * b + a * b + d * s)
    with np.errstate(divide="ignore", invalid="ignore"):
        centre = moment / 24.0 / vol + o
    return vol, centre


def _volume_scale(vol_ini: float, vol_new: float) -> np.float64:
    """trimesh's ``(vol_ini / vol_new) ** (1 / 3)`` in numpy float64 (NaN if negative)."""
    return (np.float64(vol_ini) / np.float64(vol_new)) ** (1.0 / 3.0)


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
        lamb: if given, return the smoothing step ``(1 - lamb) I + lamb L`` instead of ``L``.

    Returns:
        ``(L or step (V, V) csr float64, rows of L sum to one)``.
    """
    idx = np.int32 if n_verts < 2**31 else np.int64
    ft = np.asarray(faces).T.astype(idx)  # (3, F)
    rows = ft.reshape(-1)
    cols = ft[[1, 2, 0]].reshape(-1)
    count = np.bincount(rows, minlength=n_verts)
    diag = np.arange(n_verts, dtype=idx)
    if lamb is not None:  # a marker on every diagonal entry (weight 0.5, edges weigh 1)
        rows = np.concatenate([rows, diag])
        cols = np.concatenate([cols, diag])
        data = np.ones(len(rows))
        data[-n_verts:] = 0.5
    else:
        data = np.ones(len(rows))
    op = sp.coo_matrix((data, (rows, cols)), shape=(n_verts, n_verts)).tocsr()
    op.sum_duplicates()
    op.sort_indices()
    per_row = np.diff(op.indptr)
    entry_row = np.repeat(diag, per_row)
    with np.errstate(divide="ignore"):
        inv = np.where(count > 0, 1.0 / count.astype(np.float64), 0.0)  # edge-free rows stay 0
    if lamb is None:
        op.data = inv[entry_row]
        return op, bool(np.all(per_row == count) and np.all(count > 0))
    is_diag = op.indices == entry_row
    is_edge = op.data >= 1.0  # some edge behind the entry (diagonal markers alone are 0.5)
    edges_per_row = per_row - 1 + np.bincount(entry_row[is_diag & is_edge], minlength=n_verts)
    op.data = (float(lamb) * inv)[entry_row] * is_edge + (1.0 - float(lamb)) * is_diag
    return op, bool(np.all(edges_per_row == count) and np.all(count > 0))


def laplacian_smooth(
    verts: np.ndarray,
    faces: np.ndarray,
    lamb: float = 0.5,
    iterations: int = 10,
    volume_constraint: bool = True,
    nan_fallback: bool = False,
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

    Args:
        verts: ``(V, 3)`` vertices.
        faces: ``(F, 3)`` int triangles.
        lamb: diffusion speed (release: 0.5).
        iterations: passes (trimesh's default 10).
        volume_constraint: rescale to the initial volume (trimesh's default True).
        nan_fallback: return the input unchanged when the result holds NaN (what the release
            does after meshing: ``if not np.isnan(smooth.vertices).any()``).

    Returns:
        ``(V, 3)`` float64 smoothed vertices (NaN where trimesh gives NaN: a volume ratio that
        is negative, zero or infinite, e.g. an open or flat mesh). A mesh without faces is
        returned unchanged.
    """
    v0, f = _check_mesh(verts, faces)
    lamb = float(lamb)
    if not math.isfinite(lamb):
        raise ValueError(f"lamb: expected a finite float, got {lamb!r}")
    if isinstance(iterations, bool) or not isinstance(iterations, int | np.integer) or \
            iterations < 0:
        raise ValueError(f"iterations: expected an int >= 0, got {iterations!r}")
    if len(f) == 0 or iterations == 0:
        return v0.copy()
    # one step v <- v + lamb (L v - v) as a single matrix (1 - lamb) I + lamb L
    step, stochastic = umbrella_operator(len(v0), f, lamb)
    faces_t = np.ascontiguousarray(f.T, dtype=np.intp)
    v = v0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if volume_constraint:
            vol_ini, center = _volume_centroid(v0, faces_t)
        if not volume_constraint or stochastic:
            for _ in range(int(iterations)):
                v = step @ v
            if volume_constraint:
                scale = _volume_scale(vol_ini, _signed_volume(v, faces_t))
                v = (v - center) * scale + center
        else:
            for _ in range(int(iterations)):
                v = step @ v
                scale = _volume_scale(vol_ini, _signed_volume(v, faces_t))
                v = (v - center) * scale + center
    if nan_fallback and np.isnan(v).any():
        logger.warning("laplacian smoothing produced NaN (volume ratio <= 0); keeping the "
                       "unsmoothed mesh, as the release does")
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

    v, f = _check_mesh(verts, faces)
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
    v, f = _check_mesh(verts, faces)
    out = v.copy()
    out[:, 0] = -out[:, 0]
    return out, np.ascontiguousarray(f[:, ::-1])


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
        v, f = _check_mesh(*mesh)
        vs.append(v)
        fs.append(f + offset)
        offset += len(v)
    if not vs:
        return _empty_mesh()
    return np.concatenate(vs), np.concatenate(fs)
