"""Targets of the silhouette-loss ablation (ClothWild, ECCV 2022, Sec. 6.4, Table 4).

The ablation supervises ClothNet with SMPLicit's silhouette loss
(:func:`clothwild.train.losses.silhouette_loss`) instead of, or beside, the DensePose-based
loss: every garment's query points (the ``21^3`` grid of Sec. 4.1 around the canonical
body, :func:`~clothwild.train.losses.garment_query_points`) are posed with the person's
body (each point follows its nearest canonical body vertex, Sec. 3.4) and projected into
the crop, where the garment's parsing (``Sample.cloth_map``) says which pixels the surface
should cover. Nothing of this depends on the network, so the loader workers compute the
projected pixels (:func:`silhouette_pixels`) beside the training step, and the step only
decodes the points (:func:`silhouette_targets` pairs the pixels with the masks).

Not in the release: its code has the loss (``SdfParseLoss``) but never calls it, and
its training samples carry no posed body (zero pose, shape and camera), so how the
paper posed the points for this ablation is not published. We use the body the data set
itself carries (``Sample.meta["body_pose"]``: pose, translation and pinhole camera, the
synthetic data's ground truth). Data sets without one (COCO, DeepFashion2 here) cannot
train this variant, and say so.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch
from torch import Tensor

from clothwild.body.model import BodyModel, BodyOutput, BodyShape, CanonicalBody
from clothwild.cloth.config import garment_config
from clothwild.data.crop import apply_affine, invert_affine
from clothwild.data.labels import cloth_label
from clothwild.data.sample import DataError
from clothwild.names import GARMENTS, Garment
from clothwild.recon.pose import nearest_body_vertices, pose_garment
from clothwild.train.losses import (
    CanonicalBatch,
    LossConfig,
    SilhouetteTarget,
    garment_query_points,
)

__all__ = ["posed_body", "posed_pixels", "silhouette_pixels", "silhouette_targets"]


def posed_body(model: BodyModel, shape: BodyShape, body_pose: Mapping[str, Any]) -> BodyOutput:
    """The person's posed body from ``Sample.meta["body_pose"]`` (batch of one)."""
    pose = torch.as_tensor(np.asarray(body_pose["axis_angle"]), dtype=torch.float32)
    transl = torch.as_tensor(np.asarray(body_pose["translation"]), dtype=torch.float32)
    model = model.for_shape(shape)
    with torch.no_grad():
        return model.forward(model.rest(shape), model.rotations_from_pose(pose.reshape(1, -1)),
                             transl.reshape(1, 3))


def posed_pixels(points: Tensor, canonical: CanonicalBody, target: BodyOutput,
                 camera: Mapping[str, Any], crop_to_image: np.ndarray) -> Tensor:
    """Pose canonical points with a person's body and project them into its crop.

    Args:
        points: ``(N, 3)`` points around ``canonical``.
        canonical: The person's body in the points' canonical pose.
        target: The person's posed body (:func:`posed_body`).
        camera: ``body_pose["camera"]`` (``R``, ``t``, ``focal``, ``principal``).
        crop_to_image: ``(2, 3)`` the sample's crop -> image affine.

    Returns:
        ``(N, 2)`` float32 crop pixel coordinates plus ``0.5`` (the loss truncates to the
        pixel index; crop pixel centres are at integer coordinates).
    """
    pts = points.detach().cpu().double().numpy()
    # one KD-tree thread: this runs in the loader workers
    posed = pose_garment(pts, canonical, target, nearest_body_vertices(pts, canonical, workers=1))
    cam_pts = posed @ np.asarray(camera["R"]).T + np.asarray(camera["t"])
    z = np.maximum(cam_pts[:, 2:3], 1e-3)
    image = cam_pts[:, :2] / z * np.asarray(camera["focal"]) + np.asarray(camera["principal"])
    crop = apply_affine(invert_affine(np.asarray(crop_to_image, dtype=np.float64)), image)
    return torch.from_numpy(crop + 0.5).float()


def silhouette_pixels(model: BodyModel, shapes: Sequence[BodyShape],
                      bodies: Mapping[str, Sequence[CanonicalBody]],
                      canonical: Mapping[str, tuple[Tensor, Tensor]],
                      metas: Sequence[Mapping[str, Any]], crop_to_image: np.ndarray,
                      config: LossConfig = LossConfig(),
                      cloth_map: Tensor | None = None) -> dict[Garment, Tensor]:
    """Every garment's query points of a batch, posed and projected into the crops.

    Args:
        model: The body model.
        shapes: ``B`` identities.
        bodies: Canonical pose kind -> the ``B`` canonical bodies.
        canonical: Kind -> ``(verts (B, V, 3), joints (B, 24, 3))`` as the trainer
            builds its :class:`CanonicalBatch` from (the same float32 values, so the query
            points here are the loss's, in the same order).
        metas: The samples' ``meta`` (each needs ``body_pose``).
        crop_to_image: ``(B, 2, 3)``.
        config: The loss settings (grid resolution, per-garment query options).
        cloth_map: Optional ``(B, H, W)`` the batch's ``cloth_map``: a garment its sample's
            parsing lacks is not posed (its silhouette loss is zero and
            :func:`~clothwild.train.losses.clothwild_loss` does not decode it); its pixels
            are NaN.

    Returns:
        Garment -> ``(B, N_q, 2)`` float32 (:attr:`SilhouetteTarget.pixels`).

    Raises:
        DataError: If a sample has no posed body and camera.
    """
    for meta in metas:
        if "body_pose" not in meta:
            raise DataError(
                f"{meta.get('image_path', 'a sample')}: the silhouette loss needs the "
                "person's posed body and camera (meta['body_pose'], e.g. the synthetic "
                "data's ground truth); this data set has none")
    mask = (None if model.surface_mask is None
            else torch.as_tensor(np.asarray(model.surface_mask, dtype=bool)))
    queries = {}
    for g in GARMENTS:
        kind = garment_config(g).canonical_pose
        verts, joints = canonical[kind]
        batch = CanonicalBatch(verts, joints, verts[:, :0], mask)
        queries[g] = garment_query_points(g, batch, config.garments[g], config.resolution).points
    per_sample = []
    for i, meta in enumerate(metas):
        target = posed_body(model, shapes[i], meta["body_pose"])
        shown = set(GARMENTS) if cloth_map is None else {
            g for g in GARMENTS if bool((cloth_map[i] == cloth_label(g)).any())}
        per_sample.append({
            g: posed_pixels(queries[g][i], bodies[garment_config(g).canonical_pose][i], target,
                            meta["body_pose"]["camera"], np.asarray(crop_to_image[i]))
            if g in shown else torch.full((queries[g].shape[1], 2), float("nan"))
            for g in GARMENTS})
    return {g: torch.stack([p[g] for p in per_sample]) for g in GARMENTS}


def silhouette_targets(pixels: Mapping[Garment, Tensor], cloth_map: Tensor,
                       device: torch.device | str = "cpu") -> dict[Garment, SilhouetteTarget]:
    """Pair each garment's projected points with its mask.

    Args:
        pixels: :func:`silhouette_pixels` output.
        cloth_map: ``(B, H, W)`` the batch's ``cloth_map`` (``-1`` off the parsing).
        device: Where the loss runs.

    Returns:
        Garment -> :class:`SilhouetteTarget` (mask ``1`` the garment, ``0`` any other
        parsed pixel, ``-1`` off the parsing).
    """
    labels = cloth_map.to(device=device, dtype=torch.int64)
    out = {}
    for g, pix in pixels.items():
        mask = (labels == cloth_label(g)).to(torch.int64)
        mask = torch.where(labels < 0, torch.full_like(mask, -1), mask)
        out[g] = SilhouetteTarget(pix.to(device), mask)
    return out
