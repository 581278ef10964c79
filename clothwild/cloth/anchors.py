"""Anchor vertices of the cloth decoders' query encoding (SMPLicit, Sec. 3 of its paper).

The decoder sees a query point ``p`` through its offsets ``p - v_k`` to K fixed body
vertices (K=500; shoes 100). With SMPL they come from the SMPLicit cluster files
(:func:`clothwild.cloth.smplicit.load_smplicit_anchors`). For Anny we choose them the same
way in spirit: K vertices spread evenly (farthest-point sampling) over the garment's
region of the canonical Anny body, fixed per garment type, so that their positions
follow the body's shape and gender.
"""

from __future__ import annotations

import numpy as np

from clothwild.body.model import BodyModel, BodyShape, CanonicalBody
from clothwild.names import BODY_PARTS, Garment, check_garment

#: Body parts a garment's anchors are drawn from.
GARMENT_REGIONS: dict[Garment, tuple[str, ...]] = {
    "uppercloth": ("torso", "upper_arm", "lower_arm"),
    "coat": ("torso", "upper_arm", "lower_arm"),
    "pants": ("torso", "upper_leg", "lower_leg"),
    "skirts": ("torso", "upper_leg", "lower_leg"),
    "shoes": ("foot", "lower_leg"),
}


def farthest_point_sampling(points: np.ndarray, k: int, start: int = 0) -> np.ndarray:
    """Greedy farthest-point sampling.

    Args:
        points: ``(N, 3)``.
        k: how many to pick (``k <= N``).
        start: index of the first pick.

    Returns:
        ``(k,)`` int64 indices into ``points``, in pick order.
    """
    n = len(points)
    if not 0 < k <= n:
        raise ValueError(f"cannot pick {k} of {n} points")
    picks = np.empty(k, dtype=np.int64)
    picks[0] = start
    d = np.linalg.norm(points - points[start], axis=1)
    for i in range(1, k):
        picks[i] = int(d.argmax())
        d = np.minimum(d, np.linalg.norm(points - points[picks[i]], axis=1))
    return picks


def region_vertices(model: BodyModel, body: CanonicalBody, garment: str) -> np.ndarray:
    """Surface vertices of a garment's body region (``(N,)`` int64)."""
    g = check_garment(garment)
    parts = [BODY_PARTS.index(p) for p in GARMENT_REGIONS[g]]
    mask = np.isin(model.part_labels, parts) & model.surface_mask
    verts = body.verts.detach().cpu().numpy()
    y = verts[:, 1]
    pelvis_y = float(body.named_joints["pelvis"][1])
    if g in ("pants", "skirts"):  # the torso only below the waist
        mask &= (model.part_labels != BODY_PARTS.index("torso")) | (y < pelvis_y + 0.12)
    if g in ("uppercloth", "coat"):  # the torso only below the neck
        mask &= y < float(body.named_joints["neck"][1])
    if g == "shoes":  # the left foot and ankle only
        knee_y = float(body.named_joints["left_knee"][1])
        ankle_y = float(body.named_joints["left_ankle"][1])
        mask &= (verts[:, 0] > 0) & (y < ankle_y + 0.3 * (knee_y - ankle_y))
    return np.nonzero(mask)[0]


def anny_anchor_indices(model: BodyModel, garment: str, k: int | None = None) -> np.ndarray:
    """Anchor vertex indices of a garment on the Anny body (deterministic).

    Computed on the default neutral body in the garment's canonical pose.

    Returns:
        ``(K,)`` int64 vertex indices.
    """
    from clothwild.cloth.config import garment_config

    cfg = garment_config(garment)
    k = cfg.num_anchors if k is None else k
    body = model.canonical(BodyShape("neutral"), cfg.canonical_pose)
    region = region_vertices(model, body, garment)
    pts = body.verts.detach().cpu().numpy()[region].astype(np.float64)
    start = int(np.linalg.norm(pts - pts.mean(0), axis=1).argmin())
    return region[farthest_point_sampling(pts, k, start)]
