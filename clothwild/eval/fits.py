"""The "SMPLicit fits" baseline (ClothWild, Tables 1-3): latent codes fitted per image.

Instead of regressing codes, SMPLicit fits them at test time to the person's cloth
segmentation. The paper's comparison (Sec. 6.3) gave the fits cloth segmentations from
SCHP, a parsing network; here, as the evaluation issue asks, they get the ground-truth
parsing (no parsing network ships with clothwild; a perfect parsing is the fits' best
case), and the same body as the other methods:

* the garments are those the parsing shows (LIP ids, :mod:`clothwild.data.labels`);
* per garment, its ``21^3`` query grid around the canonical body
  (:func:`clothwild.train.losses.garment_query_points`) is posed with the fitted body
  (each point follows its nearest body vertex) and projected into the photo;
* its code starts at ``z = 0`` and takes :attr:`FitsConfig.iterations` Adam steps (200 as
  the release) on the silhouette loss (:func:`clothwild.train.losses.silhouette_loss`:
  per pixel, the smallest field value of the points in it should be 0 on the garment's
  mask and the largest ``d_max`` off it), taken per pixel of the garment's mask, plus
  ``lambda`` times the mean square of the code (a weak pull to the mean garment).

Cost: the decoder's query branch sees only the points and anchors, so it runs once per
garment (:func:`clothwild.cloth.train.query_features`); each step runs the code-dependent
rest (:func:`clothwild.cloth.train.code_forward`) with gradients for the codes alone. The
fitted codes are bit for bit those of running the whole network with the decoder's
weights trainable every step, in about half the time (8.9-10.2 s against 17.7-19.5 s for
two garments, 2 CPU threads).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from clothwild.cloth.config import garment_config
from clothwild.cloth.train import code_forward, frozen_weights, query_features
from clothwild.data.labels import cloth_labels_from_lip
from clothwild.names import GARMENTS
from clothwild.recon.pose import pose_garment
from clothwild.train.losses import (
    RELEASE_GARMENT_LOSS,
    CanonicalBatch,
    garment_query_points,
    silhouette_loss,
)

__all__ = ["FitsConfig", "fit_garment_codes", "garments_in_parsing"]


@dataclass(frozen=True)
class FitsConfig:
    """Settings of :func:`fit_garment_codes`.

    Attributes:
        iterations: Adam steps per garment (the release: 200).
        lr: Adam learning rate.
        weight_reg: Weight of the code's mean square.
    """

    iterations: int = 200
    lr: float = 0.05
    weight_reg: float = 1e-3


def garments_in_parsing(parsing: np.ndarray, min_pixels: int = 20) -> dict[str, np.ndarray]:
    """Garment -> ``(H, W)`` bool mask, for the garments a LIP parsing shows."""
    labels = cloth_labels_from_lip(parsing)
    out = {}
    for i, g in enumerate(GARMENTS, start=1):
        m = labels == i
        if int(m.sum()) >= min_pixels:
            out[g] = m
    return out


def fit_garment_codes(body_model: Any, assets: Any, fit: Any, target: Any,
                      masks: dict[str, np.ndarray], config: FitsConfig = FitsConfig()
                      ) -> tuple[dict[str, tuple[torch.Tensor, torch.Tensor]], float]:
    """Fit each garment's code to its mask (see the module docstring).

    Args:
        body_model: The body model.
        assets: The cloth model (decoders, anchors).
        fit: The body fit (:class:`clothwild.bodynet.fit.BodyFit`: shape, camera).
        target: The posed body (:class:`clothwild.body.model.BodyOutput` of the fit).
        masks: Garment -> ``(H, W)`` bool mask in the photo.
        config: Settings.

    Returns:
        ``(garment -> (z_cut, z_style), seconds)``.
    """
    t0 = time.perf_counter()
    out = {}
    f = torch.tensor(fit.focal, dtype=torch.float64)
    c = torch.tensor(fit.principal, dtype=torch.float64)
    for g, mask in masks.items():
        cfg = garment_config(g)
        canon = body_model.canonical(fit.shape, cfg.canonical_pose)
        verts = canon.verts.detach().float()
        joints = torch.stack([canon.named_joints[n].detach().float()
                              for n in _joint_names()])
        idx = torch.as_tensor(np.asarray(assets.anchor_index(g)), dtype=torch.long)
        mask_t = None if body_model.surface_mask is None else torch.as_tensor(
            np.asarray(body_model.surface_mask, dtype=bool))
        cb = CanonicalBatch(verts[None], joints[None], verts[idx][None], mask_t)
        q = garment_query_points(g, cb, RELEASE_GARMENT_LOSS[g])
        pts = q.points[0].double()
        posed = torch.from_numpy(pose_garment(pts.numpy(), canon, target))
        z = posed[:, 2:3].clamp_min(1e-3)
        # +0.5: the loss truncates, the fit's pixel centres are at integers
        pixels = (posed[:, :2] / z * f + c + 0.5).float()[None]
        target_mask = torch.as_tensor(mask.astype(np.int64))[None]
        scale = mask.size / max(int(mask.sum()), 1)
        decoder = assets.decoder(g)
        z_cut = torch.zeros(1, cfg.n_z_cut, requires_grad=True)
        z_style = torch.zeros(1, cfg.n_z_style, requires_grad=True)
        opt = torch.optim.Adam([z_cut, z_style], lr=config.lr)
        # Only the codes move: the decoder's weights need no gradients, and its query
        # branch (points and anchors only) is the same every step, so it runs once.
        with frozen_weights(decoder):
            with torch.no_grad():
                features = query_features(decoder, q.decode.float(), cb.anchors.float())
            for _ in range(config.iterations):
                opt.zero_grad()
                values = code_forward(decoder, features, z_cut, z_style)[:, q.source]
                # per pixel of the garment (the loss itself is over the whole image)
                loss = silhouette_loss(values, pixels, target_mask, cfg.d_max).sum() * scale
                loss = loss + config.weight_reg * (z_cut.square().mean()
                                                   + z_style.square().mean())
                loss.backward()
                opt.step()
        out[g] = (z_cut.detach()[0], z_style.detach()[0])
    return out, time.perf_counter() - t0


def _joint_names() -> tuple[str, ...]:
    from clothwild.body.model import SMPL_JOINT_NAMES

    return SMPL_JOINT_NAMES
