"""Per-garment settings of the cloth generative model and its reconstruction.

Values are the ClothWild release's (REFERENCE.md §3; ``SMPLicit_options.py`` of the
release): latent sizes, anchor counts, iso levels, saturation distance ``d_max``, grid
resolution, canonical pose, and the reconstruction box from body joints
(:func:`garment_box`, the release's ``get_bbox``; the paper's supplementary gives the
same formulas for the query boxes of the loss, except that the released code uses a
depth factor of 2 instead of 1.5 for skirts: we follow the code).

The iso levels are ClothWild's (``-100 d`` against upper -0.03, coat -0.08, pants -0.02,
skirts -0.05, shoes -0.36). SMPLicit's own release used others (upper -0.055, pants -0.08,
skirts -0.05, shoes -0.04: thicker shells); they are not used here, since the paper's
results are ClothWild's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from clothwild.body.model import CanonicalBody, CanonicalPose
from clothwild.names import GARMENTS, Garment, check_garment


@dataclass(frozen=True)
class GarmentConfig:
    """Settings of one garment type.

    Attributes:
        name: garment type.
        n_z_cut: length of ``z_cut`` (shoes 0).
        n_z_style: length of ``z_style`` (shoes 4).
        num_anchors: K, the body vertices the query offsets refer to.
        threshold: the release's marching-cubes level on the ``-100 * d`` scale.
        d_max: distance at which the decoder saturates (metres).
        resolution: grid points per axis.
        canonical_pose: the body pose the decoder works in.
    """

    name: Garment
    n_z_cut: int
    n_z_style: int
    num_anchors: int
    threshold: float
    d_max: float
    resolution: int
    canonical_pose: CanonicalPose

    @property
    def iso(self) -> float:
        """Iso level in metres: inside the garment where ``d < iso``."""
        return -self.threshold / 100.0


GARMENT_CONFIGS: dict[Garment, GarmentConfig] = {
    "uppercloth": GarmentConfig("uppercloth", 6, 12, 500, -0.03, 0.1, 128, "tpose"),
    "coat": GarmentConfig("coat", 6, 12, 500, -0.08, 0.1, 128, "tpose"),
    "pants": GarmentConfig("pants", 6, 12, 500, -0.02, 0.1, 128, "astar"),
    "skirts": GarmentConfig("skirts", 6, 12, 500, -0.05, 0.1, 128, "astar"),
    "shoes": GarmentConfig("shoes", 0, 4, 100, -0.36, 0.01, 64, "tpose"),
}
assert tuple(GARMENT_CONFIGS) == GARMENTS


def garment_config(name: str) -> GarmentConfig:
    """The :class:`GarmentConfig` of a garment name (``ValueError`` if unknown)."""
    return GARMENT_CONFIGS[check_garment(name)]


def garment_box(garment: str, body: CanonicalBody) -> tuple[np.ndarray, np.ndarray]:
    """Reconstruction box of a garment around its canonical body (release ``get_bbox``).

    Args:
        garment: garment type.
        body: the shaped body in the garment's canonical pose.

    Returns:
        ``(b_min, b_max)``, each ``(3,)`` float64, in metres (SMPL frame).
    """
    g = check_garment(garment)
    J = {k: v.detach().double().cpu().numpy() for k, v in body.named_joints.items()}
    surf = body.verts.detach().double().cpu().numpy()[body.surface_index]
    zlo, zhi = surf[:, 2].min(), surf[:, 2].max()
    zc, depth = (zlo + zhi) / 2, zhi - zlo
    if g in ("uppercloth", "coat"):
        xmin, xmax = J["right_hand"][0], J["left_hand"][0]
        yc = J["spine3"][1]
        h = (yc - J["pelvis"][1]) * 4
        lo = [xmin, yc - h / 2, zc - 0.75 * depth]
        hi = [xmax, yc + h / 2, zc + 0.75 * depth]
    elif g in ("pants", "skirts"):
        widen, dfac = (2.3, 1.5) if g == "pants" else (3.0, 2.0)
        xc = J["pelvis"][0]
        w = (xc - J["right_ankle"][0]) * 2 * widen
        yc = (J["pelvis"][1] + J["right_ankle"][1]) / 2
        h = (J["pelvis"][1] - yc) * 2 * 1.2
        lo = [xc - w / 2, yc - h / 2, zc - dfac * depth / 2]
        hi = [xc + w / 2, yc + h / 2, zc + dfac * depth / 2]
    else:  # shoes: the left shoe; the right one is its mirror
        ank, knee, toe = J["left_ankle"], J["left_knee"], J["left_foot"]
        h = (knee[1] - ank[1]) * 1.5
        zc = (ank[2] + toe[2]) / 2
        lo = [ank[0] - 0.15, ank[1] - h / 2, zc - 0.25]
        hi = [ank[0] + 0.15, ank[1] + h / 2, zc + 0.25]
    return np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)


def anchor_points(body: CanonicalBody, anchor_index: np.ndarray) -> Tensor:
    """``(K, 3)`` float32 anchor positions on a canonical body."""
    return body.verts[torch.as_tensor(anchor_index, dtype=torch.long)].float()
