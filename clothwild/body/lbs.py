"""Linear blend skinning: the pure, batched functional core of both body models.

Every function takes and returns tensors; nothing here knows about files, SMPL or Anny.
A skeleton is described by its *rest frames* ``(J, 4, 4)``: the world pose of every joint
in the rest pose (for SMPL a pure translation to the joint, for Anny an oriented bone
frame). A pose is a *local rotation* per joint ``(B, J, 3, 3)`` applied in that joint's
rest frame, so the identity pose reproduces the rest pose exactly.

Forward kinematics (``G`` world frames, ``R`` rest frames, ``L`` local rotations, ``p(j)``
the parent of ``j``)::

    G_j = G_p(j) @ R_p(j)^-1 @ R_j @ L_j            (root: G_0 = R_0 @ L_0)

and skinning (Loper et al., SMPL, Eq. 2-4, written with oriented rest frames)::

    T_j = G_j @ R_j^-1,    v' = sum_j w_vj T_j (v + o_v)

with ``o_v`` an optional pose-corrective offset (SMPL's pose blend shapes).
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor

__all__ = [
    "axis_angle_to_matrix",
    "matrix_to_axis_angle",
    "make_transform",
    "kinematic_levels",
    "forward_kinematics",
    "skinning_transforms",
    "blend_transforms",
    "apply_transforms",
    "lbs",
]


def axis_angle_to_matrix(axis_angle: Tensor) -> Tensor:
    """Rodrigues' formula.

    Args:
        axis_angle: ``(..., 3)`` rotation vectors (axis times angle, radians).

    Returns:
        ``(..., 3, 3)`` rotation matrices.
    """
    if axis_angle.shape[-1] != 3:
        raise ValueError(f"axis_angle must end in 3, got shape {tuple(axis_angle.shape)}")
    angle = torch.linalg.vector_norm(axis_angle, dim=-1, keepdim=True)
    small = angle < 1e-8
    safe = torch.where(small, torch.ones_like(angle), angle)
    axis = axis_angle / safe
    x, y, z = axis.unbind(-1)
    zero = torch.zeros_like(x)
    K = torch.stack([zero, -z, y, z, zero, -x, -y, x, zero], dim=-1).reshape(
        axis_angle.shape[:-1] + (3, 3)
    )
    s = torch.sin(angle)[..., None]
    c = torch.cos(angle)[..., None]
    eye = torch.eye(3, dtype=axis_angle.dtype, device=axis_angle.device)
    R = eye + s * K + (1.0 - c) * (K @ K)
    # first-order expansion near zero keeps the map differentiable there
    Kraw = torch.stack(
        [
            zero, -axis_angle[..., 2], axis_angle[..., 1],
            axis_angle[..., 2], zero, -axis_angle[..., 0],
            -axis_angle[..., 1], axis_angle[..., 0], zero,
        ],
        dim=-1,
    ).reshape(axis_angle.shape[:-1] + (3, 3))
    return torch.where(small[..., None], eye + Kraw, R)


def matrix_to_axis_angle(R: Tensor) -> Tensor:
    """Inverse of :func:`axis_angle_to_matrix` (angles in ``[0, pi]``).

    Args:
        R: ``(..., 3, 3)`` rotation matrices.

    Returns:
        ``(..., 3)`` rotation vectors.
    """
    if R.shape[-2:] != (3, 3):
        raise ValueError(f"R must end in (3, 3), got shape {tuple(R.shape)}")
    # quaternion route (Shepperd): take the largest of |w|, |x|, |y|, |z| from the diagonal
    # and the other three from the off-diagonal sums/differences, so that small angles
    # keep full precision and the axis signs stay consistent at angle pi
    m = R
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    q_abs = torch.sqrt(torch.clamp(torch.stack([
        1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22,
    ], dim=-1), min=0))  # 2 |w|, 2 |x|, 2 |y|, 2 |z|
    d21, s21 = m[..., 2, 1] - m[..., 1, 2], m[..., 2, 1] + m[..., 1, 2]
    d02, s02 = m[..., 0, 2] - m[..., 2, 0], m[..., 0, 2] + m[..., 2, 0]
    d10, s10 = m[..., 1, 0] - m[..., 0, 1], m[..., 1, 0] + m[..., 0, 1]
    cand = torch.stack([
        torch.stack([q_abs[..., 0] ** 2, d21, d02, d10], dim=-1),
        torch.stack([d21, q_abs[..., 1] ** 2, s10, s02], dim=-1),
        torch.stack([d02, s10, q_abs[..., 2] ** 2, s21], dim=-1),
        torch.stack([d10, s02, s21, q_abs[..., 3] ** 2], dim=-1),
    ], dim=-2) / (2 * q_abs.clamp_min(0.1))[..., None]  # (..., 4, 4): row i uses q_i
    best = q_abs.argmax(-1)
    q = torch.gather(cand, -2, best[..., None, None].expand(best.shape + (1, 4)))[..., 0, :]
    q = torch.where(q[..., :1] < 0, -q, q)  # w >= 0: angle in [0, pi]
    w, v = q[..., 0], q[..., 1:]
    sin_half = torch.linalg.vector_norm(v, dim=-1, keepdim=True)
    angle = 2 * torch.atan2(sin_half, w[..., None])
    return torch.where(sin_half > 1e-12, v / sin_half.clamp_min(1e-12) * angle, 2 * v)


def make_transform(rotation: Tensor, translation: Tensor) -> Tensor:
    """Homogeneous transforms from rotations ``(..., 3, 3)`` and translations ``(..., 3)``.

    Returns:
        ``(..., 4, 4)``.
    """
    shape = rotation.shape[:-2]
    T = torch.zeros(shape + (4, 4), dtype=rotation.dtype, device=rotation.device)
    T[..., :3, :3] = rotation
    T[..., :3, 3] = translation
    T[..., 3, 3] = 1.0
    return T


def kinematic_levels(parents: np.ndarray) -> list[np.ndarray]:
    """Group joints by depth in the tree so forward kinematics runs one batched step per level.

    Args:
        parents: ``(J,)`` parent index per joint, ``-1`` for the root; every parent must
            come before its children.

    Returns:
        A list of index arrays, level 0 holding the root(s).
    """
    parents = np.asarray(parents, dtype=np.int64)
    depth = np.zeros(len(parents), dtype=np.int64)
    for j, p in enumerate(parents):
        if p >= j:
            raise ValueError(f"parent of joint {j} is {p}: parents must precede children")
        depth[j] = 0 if p < 0 else depth[p] + 1
    return [np.nonzero(depth == d)[0] for d in range(int(depth.max()) + 1)]


def forward_kinematics(
    local_rotations: Tensor,
    rest_frames: Tensor,
    parents: np.ndarray,
    levels: list[np.ndarray] | None = None,
) -> Tensor:
    """World frames of every joint.

    Args:
        local_rotations: ``(B, J, 3, 3)`` rotation of each joint in its rest frame.
        rest_frames: ``(J, 4, 4)`` or ``(B, J, 4, 4)`` rest world frames.
        parents: ``(J,)`` parent indices (``-1`` root), parents before children.
        levels: optional precomputed :func:`kinematic_levels`.

    Returns:
        ``(B, J, 4, 4)`` posed world frames ``G``.
    """
    B, J = local_rotations.shape[:2]
    if rest_frames.shape[-3:] != (J, 4, 4):
        raise ValueError(
            f"rest_frames must be (J, 4, 4) with J={J}, got {tuple(rest_frames.shape)}"
        )
    rest = rest_frames.expand(B, J, 4, 4)
    parents_t = torch.as_tensor(np.asarray(parents), dtype=torch.long)
    local = rest.clone()
    local[..., :3, :3] = rest[..., :3, :3] @ local_rotations
    # relative rest transform parent -> child, then the local rotation
    has_parent = parents_t >= 0
    rel = local.clone()
    idx = torch.nonzero(has_parent).squeeze(-1)
    rel[:, idx] = torch.linalg.inv(rest[:, parents_t[idx]]) @ local[:, idx]
    if levels is None:
        levels = kinematic_levels(parents)
    world = torch.empty_like(rel)
    for level in levels:
        lv = torch.as_tensor(level, dtype=torch.long)
        p = parents_t[lv]
        if bool((p < 0).all()):
            world[:, lv] = rel[:, lv]
        else:
            world[:, lv] = world[:, p] @ rel[:, lv]
    return world


def skinning_transforms(world_frames: Tensor, rest_frames: Tensor) -> Tensor:
    """Per-joint transforms from rest space to posed space, ``T_j = G_j R_j^-1``.

    Args:
        world_frames: ``(B, J, 4, 4)``.
        rest_frames: ``(J, 4, 4)`` or ``(B, J, 4, 4)``.

    Returns:
        ``(B, J, 4, 4)``.
    """
    return world_frames @ torch.linalg.inv(rest_frames)


def blend_transforms(weights: Tensor, transforms: Tensor) -> Tensor:
    """Per-vertex blended transforms ``sum_j w_vj T_j``.

    Args:
        weights: ``(V, J)`` skinning weights (rows sum to one).
        transforms: ``(B, J, 4, 4)``.

    Returns:
        ``(B, V, 4, 4)``.
    """
    B, J = transforms.shape[:2]
    if weights.shape[-1] != J:
        raise ValueError(f"weights have {weights.shape[-1]} joints, transforms {J}")
    return (weights @ transforms.reshape(B, J, 16)).reshape(B, -1, 4, 4)


def apply_transforms(transforms: Tensor, points: Tensor) -> Tensor:
    """Apply one homogeneous transform per point.

    Args:
        transforms: ``(..., N, 4, 4)``.
        points: ``(..., N, 3)``.

    Returns:
        ``(..., N, 3)``.
    """
    return (transforms[..., :3, :3] @ points[..., None])[..., 0] + transforms[..., :3, 3]


def lbs(
    verts_rest: Tensor,
    weights: Tensor,
    transforms: Tensor,
    pose_offsets: Tensor | None = None,
) -> Tensor:
    """Linear blend skinning.

    Args:
        verts_rest: ``(B, V, 3)`` or ``(V, 3)`` rest-pose vertices.
        weights: ``(V, J)`` skinning weights.
        transforms: ``(B, J, 4, 4)`` from :func:`skinning_transforms`.
        pose_offsets: optional ``(B, V, 3)`` corrective offsets added in rest space.

    Returns:
        ``(B, V, 3)`` posed vertices.
    """
    v = verts_rest if pose_offsets is None else verts_rest + pose_offsets
    return apply_transforms(blend_transforms(weights, transforms), v.expand(
        transforms.shape[0], -1, -1))
