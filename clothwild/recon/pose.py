"""Pose deformation of garments (ClothWild Sec. 3.4, "Pose deformation").

Every garment vertex takes the skinning of its nearest canonical body vertex
(SMPLicit's rule; the release searches all 6890 vertices by brute force in chunks of
1000, we use a KD-tree over the body's surface vertices). With ``T_c``/``o_c`` the
canonical pose's per-vertex transform and pose offset of that body vertex and
``T_t``/``o_t`` the target pose's, a garment point ``x`` moves to::

    x_rest = T_c^-1 x - o_c                # un-pose from the canonical pose (A* for
    x_t    = T_t (x_rest + o_t)            # pants and skirts, T for the rest)

For SMPL's T-pose ``T_c = I`` and ``o_c = 0``, which is exactly the release's
``deform_clothed_smpl``; for A* it is ``unpose_and_deform_cloth``. A garment vertex that
coincides with a body vertex therefore moves exactly with it.
"""

from __future__ import annotations

import numpy as np
import torch
from scipy.spatial import cKDTree
from torch import Tensor

from clothwild.body.model import BodyOutput, CanonicalBody

__all__ = ["nearest_body_vertices", "nearest_body_vertices_naive", "repose_points", "pose_garment"]

_TREES: dict[int, tuple[CanonicalBody, cKDTree]] = {}


def _tree(body: CanonicalBody) -> cKDTree:
    key = id(body)
    hit = _TREES.get(key)
    if hit is not None and hit[0] is body:
        return hit[1]
    tree = cKDTree(body.verts.detach().cpu().numpy()[body.surface_index].astype(np.float64))
    if len(_TREES) > 16:
        _TREES.clear()
    _TREES[key] = (body, tree)
    return tree


def nearest_body_vertices(points: np.ndarray, body: CanonicalBody, workers: int = -1) -> np.ndarray:
    """Index of the nearest surface vertex of ``body`` for every point.

    Args:
        points: ``(N, 3)`` canonical-space points.
        body: the canonical body the points were made around.

    Returns:
        ``(N,)`` int64 indices into the body's full vertex array.
    """
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    _, i = _tree(body).query(np.asarray(points, dtype=np.float64), k=1, workers=workers)
    return body.surface_index[i].astype(np.int64)


def nearest_body_vertices_naive(points: np.ndarray, body: CanonicalBody) -> np.ndarray:
    """Brute-force twin of :func:`nearest_body_vertices` (the release's algorithm)."""
    verts = body.verts.detach().double().cpu().numpy()[body.surface_index]
    out = np.empty(len(points), dtype=np.int64)
    for s in range(0, len(points), 1000):
        d = ((points[s:s + 1000, None, :] - verts[None]) ** 2).sum(-1)
        out[s:s + 1000] = d.argmin(1)
    return body.surface_index[out]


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
    uniq, inv = torch.unique(corr, return_inverse=True)
    Tc = canonical_transforms[uniq].double()
    Tt = target_transforms[uniq].double()
    M = Tt @ torch.linalg.inv(Tc)
    d = torch.zeros(len(uniq), 3, dtype=torch.float64)
    if target_offsets is not None:
        d = d + target_offsets[uniq].double()
    if canonical_offsets is not None:
        d = d - canonical_offsets[uniq].double()
    b = (Tt[:, :3, :3] @ d[..., None])[..., 0] + M[:, :3, 3]
    R = M[:, :3, :3]
    p = points.double()
    out = (R[inv] @ p[..., None])[..., 0] + b[inv]
    return out.to(points.dtype)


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
    if corr is None:
        corr = nearest_body_vertices(verts, canonical)
    out = repose_points(
        torch.as_tensor(verts, dtype=torch.float64),
        torch.as_tensor(corr),
        canonical.vertex_transforms,
        canonical.pose_offsets,
        target.vertex_transforms[0],
        None if target.pose_offsets is None else target.pose_offsets[0],
    )
    return out.numpy()
