"""Body keypoint error of the BodyNet fit (ClothWild evaluation, issue "Evaluation").

The paper's reconstructions stand on the body fit, so the report measures it too, on the
synthetic benchmark whose people have exact COCO-17 keypoints
(:func:`clothwild.synth.render.coco_keypoints_3d` of the true body):

* **2D keypoint error**: mean pixel distance between the fitted body's keypoints,
  projected with the fitted camera, and the true image keypoints, over the keypoints the
  annotation marks as labelled (``v > 0``);
* **PA-MPJPE**: mean 3D distance (mm) after the similarity alignment that fits the
  predicted keypoints best to the true ones (:func:`clothwild.eval.chamfer.similarity_fit`;
  scale, rotation, translation), the usual "Procrustes-aligned" joint error.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from clothwild.eval.chamfer import similarity_fit

__all__ = ["fit_keypoint_errors", "keypoint_error_px", "pa_mpjpe_mm", "project_pinhole"]


def project_pinhole(points: np.ndarray, focal: tuple[float, float] | np.ndarray,
                    principal: tuple[float, float] | np.ndarray) -> np.ndarray:
    """``(N, 2)`` pixels ``f X / Z + c`` of camera-frame points ``(N, 3)`` (the fit's
    convention: pixel centres at integer coordinates); ``nan`` for points with ``Z <= 0``."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    z = p[:, 2:3]
    with np.errstate(divide="ignore", invalid="ignore"):
        xy = p[:, :2] / z * np.asarray(focal, dtype=np.float64) + np.asarray(principal)
    xy[(z <= 0)[:, 0]] = np.nan
    return xy


def keypoint_error_px(pred_xy: np.ndarray, gt: np.ndarray) -> float | None:
    """Mean 2D distance over the labelled keypoints.

    Args:
        pred_xy: ``(J, 2)`` predicted pixels.
        gt: ``(J, 3)`` true ``(x, y, v)`` (COCO visibility; ``v > 0`` counts).

    Returns:
        Pixels, or ``None`` when no keypoint is labelled or a labelled one has no
        prediction (behind the camera).
    """
    pred = np.asarray(pred_xy, dtype=np.float64).reshape(-1, 2)
    g = np.asarray(gt, dtype=np.float64).reshape(-1, 3)
    if pred.shape[0] != g.shape[0]:
        raise ValueError(f"{pred.shape[0]} predicted keypoints for {g.shape[0]} true ones")
    use = g[:, 2] > 0
    if not use.any() or not np.isfinite(pred[use]).all():
        return None
    return float(np.linalg.norm(pred[use] - g[use, :2], axis=1).mean())


def pa_mpjpe_mm(pred: np.ndarray, gt: np.ndarray) -> float:
    """Procrustes-aligned mean per-joint position error.

    Args:
        pred: ``(J, 3)`` predicted joints (any frame and scale), metres.
        gt: ``(J, 3)`` true joints, metres; ``J >= 3``.

    Returns:
        Millimetres.
    """
    p = np.asarray(pred, dtype=np.float64).reshape(-1, 3)
    g = np.asarray(gt, dtype=np.float64).reshape(-1, 3)
    if p.shape != g.shape or len(p) < 3:
        raise ValueError(f"pa_mpjpe: expected two (J, 3) arrays with J >= 3, got {p.shape} "
                         f"and {g.shape}")
    s, R, t = similarity_fit(p, g)
    aligned = s * p @ R.T + t
    return float(np.linalg.norm(aligned - g, axis=1).mean() * 1000.0)


def fit_keypoint_errors(verts: np.ndarray, joints: np.ndarray, charts: Any,
                        joint_names: Sequence[str], focal: tuple[float, float],
                        principal: tuple[float, float], person: dict[str, Any]
                        ) -> tuple[float | None, float | None]:
    """``(2D error px, PA-MPJPE mm)`` of a fitted Anny body against a synthetic person.

    Args:
        verts: ``(V, 3)`` the fitted body's posed vertices, camera frame.
        joints: ``(J, 3)`` its posed bone heads.
        charts: The body's :class:`~clothwild.synth.charts.BodyCharts`.
        joint_names: The model's joint names.
        focal, principal: The fitted camera.
        person: The person's ground truth (``keypoints`` ``(17, 3)`` pixels and COCO
            visibility, ``keypoints_3d`` ``(17, 3)`` metres; either may be absent).

    Returns:
        Each ``None`` where the ground truth lacks it (or, for the 2D error, where no
        keypoint is labelled or one lies behind the camera).
    """
    from clothwild.synth.render import coco_keypoints_3d

    kp3 = coco_keypoints_3d(np.asarray(verts), np.asarray(joints), charts, joint_names)
    px = mm = None
    if "keypoints" in person:
        px = keypoint_error_px(project_pinhole(kp3, focal, principal),
                               np.asarray(person["keypoints"]))
    if "keypoints_3d" in person:
        mm = pa_mpjpe_mm(kp3, np.asarray(person["keypoints_3d"]))
    return px, mm

