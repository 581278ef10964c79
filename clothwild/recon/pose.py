"""Pose deformation of garments (ClothWild Sec. 3.4, "Pose deformation").

Every garment vertex takes the skinning of its nearest canonical body vertex
(SMPLicit's rule). The release searches all 6890 vertices by brute force in chunks of
1000; we use a KD-tree over the body's surface vertices: ``pykdtree``'s OpenMP tree, about
1.6x faster than scipy's for these queries, run with as many OpenMP threads as torch runs
on the calling thread (set in pykdtree's own bundled OpenMP runtime, which reads only
``OMP_NUM_THREADS`` otherwise: the pipeline's garment workers, one torch thread each, no
longer start two OpenMP threads each beside the other worker's network). Scipy's
``cKDTree`` serves a caller that fixes the number of threads and a process forked from one
that has run a pykdtree query (the OpenMP thread pool does not survive the fork; a query
there would hang).

With ``T_c``/``o_c`` the canonical pose's per-vertex transform and pose offset of that
body vertex and ``T_t``/``o_t`` the target pose's, a garment point ``x`` moves to::

    x_rest = T_c^-1 x - o_c                # un-pose from the canonical pose (A* for
    x_t    = T_t (x_rest + o_t)            # pants and skirts, T for the rest)

For SMPL's T-pose ``T_c = I`` and ``o_c = 0``, which is exactly the release's
``deform_clothed_smpl``; for A* it is ``unpose_and_deform_cloth``. A garment vertex that
coincides with a body vertex therefore moves exactly with it.
"""

from __future__ import annotations

import ctypes
import functools
import glob
import os

import numpy as np
import torch
from pykdtree.kdtree import KDTree
from scipy.spatial import cKDTree
from torch import Tensor

from clothwild.body.model import BodyOutput, CanonicalBody

__all__ = [
    "nearest_body_vertices",
    "nearest_body_vertices_naive",
    "nearest_body_vertices_release",
    "release_nearest",
    "repose_points",
    "pose_garment",
]

_TREES: dict[tuple[int, bool], tuple[CanonicalBody, KDTree | cKDTree]] = {}
#: The process that ran the first pykdtree query (its OpenMP pool); None before that.
_OPENMP_PID: int | None = None


def _openmp_safe() -> bool:
    """Whether pykdtree may run here: not in a child forked after the parent's OpenMP
    pool was started (libgomp's pool is not fork-safe)."""
    global _OPENMP_PID
    if _OPENMP_PID is None:
        _OPENMP_PID = os.getpid()
    return _OPENMP_PID == os.getpid()


@functools.cache
def _pykdtree_openmp() -> ctypes.CDLL | None:
    """The OpenMP runtime pykdtree's wheel bundles (its ``pykdtree.libs`` folder; loading it
    again gives the loaded library's handle), or None where there is no single such library
    (another build: pykdtree then keeps its own default)."""
    import pykdtree

    libs = glob.glob(os.path.join(os.path.dirname(pykdtree.__file__) + ".libs", "libgomp*.so*"))
    if len(libs) != 1:
        return None
    try:
        lib = ctypes.CDLL(libs[0])
        lib.omp_set_num_threads.argtypes, lib.omp_set_num_threads.restype = [ctypes.c_int], None
    except (OSError, AttributeError):
        return None
    return lib


def _tree(body: CanonicalBody, openmp: bool) -> KDTree | cKDTree:
    key = (id(body), openmp)
    hit = _TREES.get(key)
    if hit is not None and hit[0] is body:
        return hit[1]
    pts = body.verts.detach().cpu().numpy()[body.surface_index].astype(np.float64)
    # scipy: sliding-midpoint tree, 32 points a leaf, builds in half the time of the
    # default (median, 16) and queries as fast; the nearest vertex is the same in any tree
    tree = KDTree(pts) if openmp else cKDTree(pts, leafsize=32, balanced_tree=False)
    if len(_TREES) > 16:
        _TREES.clear()
    _TREES[key] = (body, tree)
    return tree


def nearest_body_vertices(points: np.ndarray, body: CanonicalBody, workers: int = -1) -> np.ndarray:
    """Index of the nearest surface vertex of ``body`` for every point.

    Args:
        points: ``(N, 3)`` canonical-space points.
        body: the canonical body the points were made around.
        workers: ``-1``: pykdtree's OpenMP queries, with as many threads as torch's
            intra-op threads on the calling thread (scipy's tree, on every core, in a process
            forked after one), or a fixed number of threads (scipy's tree; the training
            loader's processes ask for one).

    Returns:
        ``(N,)`` int64 indices into the body's full vertex array.
    """
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    q = np.ascontiguousarray(points, dtype=np.float64)
    if workers == -1 and _openmp_safe():
        openmp = _pykdtree_openmp()
        if openmp is not None:  # per calling thread
            openmp.omp_set_num_threads(torch.get_num_threads())
        _, i = _tree(body, True).query(q, k=1)
    else:
        _, i = _tree(body, False).query(q, k=1, workers=workers)
    return body.surface_index[i].astype(np.int64)


def nearest_body_vertices_naive(points: np.ndarray, body: CanonicalBody) -> np.ndarray:
    """Brute-force twin of :func:`nearest_body_vertices` in float64 (the tests' oracle)."""
    verts = body.verts.detach().double().cpu().numpy()[body.surface_index]
    out = np.empty(len(points), dtype=np.int64)
    for s in range(0, len(points), 1000):
        d = ((points[s:s + 1000, None, :] - verts[None]) ** 2).sum(-1)
        out[s:s + 1000] = d.argmin(1)
    return body.surface_index[out]


def nearest_body_vertices_release(points: np.ndarray, body: CanonicalBody,
                                  chunk: int = 1000) -> np.ndarray:
    """The release's nearest-vertex search as it runs it (``clothwild bench decode``'s reference).

    SMPLicit's ``deform_clothed_smpl`` and ``unpose_and_deform_cloth`` take the garment
    vertices ``chunk`` (1000) at a time as a float32 torch tensor and compute
    ``((v_body[:, None] - v_cloth[:, :, None]) ** 2).sum(-1)`` against every body vertex,
    then ``torch.min`` over the body vertices: this function does the same on the body's
    surface vertices, on the CPU with torch's threads. In float32 a point almost equidistant
    from two vertices may get the other one than :func:`nearest_body_vertices_naive`'s
    float64 search gives it (as in the release). Only the search is the release's: the
    release also recomputes the whole body's skinning transforms for every chunk, which
    :func:`clothwild.recon.reference.release_pose` (the benchmark's reference) does around
    the same search.

    Args:
        points: ``(N, 3)`` canonical-space points.
        body: the canonical body the points were made around.
        chunk: garment vertices per distance matrix (release: 1000).

    Returns:
        ``(N,)`` int64 indices into the body's full vertex array.
    """
    verts = body.verts.detach().float().cpu()[torch.from_numpy(body.surface_index)]
    pts = torch.as_tensor(np.asarray(points), dtype=torch.float32)
    out = torch.empty(len(pts), dtype=torch.int64)
    with torch.inference_mode():
        for s in range(0, len(pts), chunk):
            out[s:s + chunk] = release_nearest(verts, pts[s:s + chunk])
    return body.surface_index[out.numpy()]


def release_nearest(body_verts: Tensor, points: Tensor) -> Tensor:
    """The release's search for one chunk of garment vertices: squared distances to every
    body vertex (``((v_body - v_cloth) ** 2).sum(-1)``) and ``torch.min`` over them.

    Args:
        body_verts: ``(V, 3)`` float32 body vertices.
        points: ``(n, 3)`` float32 garment vertices.

    Returns:
        ``(n,)`` int64 indices into ``body_verts``.
    """
    return torch.min(((body_verts[None] - points[:, None]) ** 2).sum(-1), 1).indices


def repose_points(
    points: Tensor,
    corr: Tensor,
    canonical_transforms: Tensor,
    canonical_offsets: Tensor | None,
    target_transforms: Tensor,
    target_offsets: Tensor | None,
) -> Tensor:
    """Move canonical points with the skinning of their corresponding body vertices.

    Args:
        points: ``(N, 3)`` canonical-space points.
        corr: ``(N,)`` body vertex index per point.
        canonical_transforms: ``(V, 4, 4)`` rest -> canonical per-vertex transforms.
        canonical_offsets: ``(V, 3)`` or ``None``.
        target_transforms: ``(V, 4, 4)`` rest -> target per-vertex transforms.
        target_offsets: ``(V, 3)`` or ``None``.

    Returns:
        ``(N, 3)`` posed points.
    """
    if points.shape[0] == 0:
        return points.clone()
    out = _repose(
        points.detach().cpu().double().numpy(), corr.detach().cpu().numpy(),
        canonical_transforms, canonical_offsets, target_transforms, target_offsets,
    )
    return torch.from_numpy(out).to(points.dtype)


def _repose(
    points: np.ndarray,
    corr: np.ndarray,
    canonical_transforms: Tensor,
    canonical_offsets: Tensor | None,
    target_transforms: Tensor,
    target_offsets: Tensor | None,
) -> np.ndarray:
    """:func:`repose_points` on ``(N, 3)`` float64 numpy points (non-empty); float64 out.

    Per distinct body vertex (float64): the affine map ``x -> R x + b`` with ``M = T_t
    T_c^-1``, ``R = M[:3, :3]``, ``b = T_t[:3, :3] (o_t - o_c) + M[:3, 3]``; per point
    ``((R0 x + R1 y) + R2 z) + b`` per coordinate, the order of torch's batched ``R @ p + b``
    (the previous implementation; it agrees with it to the last bit on the benchmark's
    garments), with one gather per point instead of a ``(N, 3, 3)`` one and no sort.
    """
    n_body = canonical_transforms.shape[0]
    used = np.zeros(n_body, dtype=bool)
    used[corr] = True
    uniq = np.flatnonzero(used)  # == torch.unique(corr), sorted
    slot = np.empty(n_body, dtype=np.intp)
    slot[uniq] = np.arange(len(uniq))
    inv = slot[corr]
    u = torch.from_numpy(uniq).to(canonical_transforms.device)
    Tc = canonical_transforms[u].double()
    Tt = target_transforms[u].double()
    M = Tt @ torch.linalg.inv(Tc)
    d = torch.zeros(len(uniq), 3, dtype=torch.float64)
    if target_offsets is not None:
        d = d + target_offsets[u].double()
    if canonical_offsets is not None:
        d = d - canonical_offsets[u].double()
    b = (Tt[:, :3, :3] @ d[..., None])[..., 0] + M[:, :3, 3]
    affine = torch.cat([M[:, :3, :3], b[:, :, None]], dim=2).cpu().numpy()  # (K, 3, 4)
    # one gather of the 12 coefficients per point, row by row: (12, N) contiguous
    coef = np.take(np.ascontiguousarray(affine.reshape(-1, 12).T), inv, axis=1)
    xyz = np.ascontiguousarray(points.T)
    out = np.empty_like(xyz)
    tmp = np.empty(len(points))
    for c in range(3):
        o = out[c]
        np.multiply(coef[4 * c], xyz[0], out=o)
        np.multiply(coef[4 * c + 1], xyz[1], out=tmp)
        o += tmp
        np.multiply(coef[4 * c + 2], xyz[2], out=tmp)
        o += tmp
        o += coef[4 * c + 3]
    return np.ascontiguousarray(out.T)


def pose_garment(
    verts: np.ndarray,
    canonical: CanonicalBody,
    target: BodyOutput,
    corr: np.ndarray | None = None,
) -> np.ndarray:
    """Pose a canonical garment mesh to the target body (batch element 0).

    Args:
        verts: ``(N, 3)`` garment vertices in ``canonical``'s space.
        canonical: the canonical body the garment was decoded around.
        target: the posed body (same shape).
        corr: optional precomputed nearest body vertices.

    Returns:
        ``(N, 3)`` float64 posed vertices.
    """
    v = np.asarray(verts, dtype=np.float64)
    if corr is None:
        corr = nearest_body_vertices(v, canonical)
    if len(v) == 0:
        return v.copy()
    return _repose(
        v,
        np.asarray(corr),
        canonical.vertex_transforms,
        canonical.pose_offsets,
        target.vertex_transforms[0],
        None if target.pose_offsets is None else target.pose_offsets[0],
    )
