"""The BodyNet keypoint metrics: 2D error, PA-MPJPE, the synthetic keypoint definition."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from clothwild.eval.keypoints import keypoint_error_px, pa_mpjpe_mm, project_pinhole


def test_keypoint_error_counts_the_labelled_points_only():
    gt = np.array([[10.0, 10, 2], [20, 20, 1], [30, 30, 0]])
    pred = np.array([[13.0, 14, 0], [20, 20, 0], [0, 0, 0]])[:, :2]
    assert keypoint_error_px(pred, gt) == pytest.approx(2.5)  # (5 + 0) / 2
    assert keypoint_error_px(pred, gt * [1, 1, 0]) is None
    assert keypoint_error_px(np.array([[np.nan, 0], [0, 0], [0, 0]]), gt) is None
    with pytest.raises(ValueError, match="2 predicted keypoints for 3"):
        keypoint_error_px(pred[:2], gt)


def test_project_pinhole():
    xy = project_pinhole(np.array([[0.1, -0.2, 2.0], [0, 0, -1.0]]), (100.0, 200.0),
                         (50.0, 60.0))
    assert np.allclose(xy[0], [55.0, 40.0]) and np.isnan(xy[1]).all()


def test_pa_mpjpe_ignores_similarity_and_matches_a_slow_reference():
    rng = np.random.default_rng(0)
    gt = rng.normal(0, 0.3, (17, 3))
    R = Rotation.from_rotvec([0.3, -1.2, 0.5]).as_matrix()
    assert pa_mpjpe_mm(1.7 * gt @ R.T + [1.0, 2.0, -3.0], gt) == pytest.approx(0, abs=1e-9)
    pred = gt + rng.normal(0, 0.02, gt.shape)

    # the slow reference: the mean error minimised over scale, rotation and translation
    # (the least-squares alignment is what PA-MPJPE uses, so the mean error it leaves is at
    # least this minimum and close to it)
    def mean_err(x):
        Rx = Rotation.from_rotvec(x[1:4]).as_matrix()
        return np.linalg.norm(x[0] * pred @ Rx.T + x[4:] - gt, axis=1).mean() * 1000
    best = minimize(mean_err, np.r_[1.0, 0, 0, 0, 0, 0, 0], method="Nelder-Mead",
                    options={"maxiter": 20000, "xatol": 1e-10, "fatol": 1e-10}).fun
    got = pa_mpjpe_mm(pred, gt)
    assert best - 1e-6 <= got <= best * 1.05
    # the least-squares alignment exactly: a brute-force RMS minimum equals its RMS
    def rms(x):
        Rx = Rotation.from_rotvec(x[1:4]).as_matrix()
        return np.sqrt((np.linalg.norm(x[0] * pred @ Rx.T + x[4:] - gt, axis=1) ** 2).mean())
    from clothwild.eval.chamfer import similarity_fit
    s, Rf, t = similarity_fit(pred, gt)
    x0 = np.r_[s, Rotation.from_matrix(Rf).as_rotvec(), t]
    assert rms(x0) <= minimize(rms, np.r_[1.0, 0, 0, 0, 0, 0, 0], method="Nelder-Mead",
                               options={"maxiter": 20000, "xatol": 1e-12,
                                        "fatol": 1e-14}).fun + 1e-9
    with pytest.raises(ValueError, match="J >= 3"):
        pa_mpjpe_mm(gt[:2], gt[:2])


def test_coco_keypoints_reproduce_the_synthetic_ground_truth(tiny_synth, anny_body):
    from clothwild.body.model import BodyShape
    from clothwild.synth.charts import build_body_charts
    from clothwild.synth.render import coco_keypoints_3d

    doc = json.loads((tiny_synth / "gt" / "val" / "00000000.json").read_text())
    person = doc["people"][0]
    shape = BodyShape(person["gender"],
                      tuple(float(person["betas"][n]) for n in anny_body.shape_names))
    pose = torch.tensor(np.asarray(person["pose"]["axis_angle"]).reshape(1, -1),
                        dtype=torch.float32)
    out = anny_body.forward(anny_body.rest(shape), anny_body.rotations_from_pose(pose),
                            torch.tensor([person["translation"]], dtype=torch.float32))
    kp3 = coco_keypoints_3d(out.verts[0].detach().double().numpy(),
                            out.joints[0].detach().double().numpy(),
                            build_body_charts(anny_body), anny_body.joint_names)
    assert np.abs(kp3 - np.asarray(person["keypoints_3d"])).max() < 1e-5
    assert pa_mpjpe_mm(kp3, np.asarray(person["keypoints_3d"])) < 0.01
