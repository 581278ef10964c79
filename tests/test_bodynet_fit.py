"""BodyNet by fitting: recover a body posed and projected with known parameters."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from clothwild.body import lbs
from clothwild.body.model import BodyShape
from clothwild.bodynet.fit import (
    ANNY_FIT_BONES,
    FACING_CAMERA,
    SMPL_FIT_BONES,
    FitConfig,
    PosedKeypoints,
    _yaw,
    fit_body,
    keypoint_model,
    project,
    stature_to_anny_height,
)
from clothwild.bodynet.landmarks import PoseLandmarks


def _landmarks(model, keys, rotations, translation, size=(640, 480), hidden=()):
    out = model.forward(model.rest(BodyShape("female", (0.8, 0.5, 0.5, 0.4, 0.5))),
                        rotations, translation)
    k3 = keys(out.verts[:, torch.as_tensor(keys.vertex_index)], out.joints)[0]
    w, h = size
    f = 1.2 * max(size)
    xy = project(k3, (f, f), ((w - 1) / 2, (h - 1) / 2)).numpy()
    mp = keys.mp_index.tolist()
    hip = 0.5 * (k3[mp.index(23)] + k3[mp.index(24)])
    full_xy, full_w, vis = np.zeros((33, 2)), np.zeros((33, 3)), np.zeros(33)
    full_xy[mp], full_w[mp], vis[mp] = xy, (k3 - hip).numpy(), 1.0
    for i in hidden:  # an occluded landmark: wrong position, low visibility
        full_xy[i] += 200.0
        vis[i] = 0.1
    return PoseLandmarks(full_xy, vis, full_w, None, size), k3, out


@pytest.mark.parametrize("yaw", [0.3, np.pi - 0.3])
def test_fit_recovers_a_known_body(anny_body, yaw):
    keys = keypoint_model(anny_body)
    rng = np.random.default_rng(1)
    rot = anny_body.identity_rotations(1)
    names = list(anny_body.joint_names)
    for b in ANNY_FIT_BONES:
        aa = torch.as_tensor(rng.normal(0, 0.2, 3), dtype=torch.float32)
        rot[0, names.index(b)] = lbs.axis_angle_to_matrix(aa)
    rot[0, 0] = _yaw(yaw) @ FACING_CAMERA @ rot[0, 0]
    lm, k3, _ = _landmarks(anny_body, keys, rot, torch.tensor([[0.1, 0.05, 3.0]]),
                           hidden=(15,))
    fit = fit_body(anny_body, lm, BodyShape("female"))
    assert fit.reprojection_px < 4.0
    # the stature measured on the world landmarks gives the true height phenotype
    assert fit.shape.betas[3] == pytest.approx(0.4, abs=0.03)
    out = anny_body.forward(anny_body.rest(fit.shape), fit.rotations, fit.translation)
    k3b = keys(out.verts[:, torch.as_tensor(keys.vertex_index)], out.joints)[0]
    err = (k3b - k3).norm(dim=-1)
    assert float(err.mean()) < 0.12  # metres, depth included
    # facing: the fitted body's front points the same way as the truth's
    assert torch.allclose(fit.rotations[0, 0][:, 2], rot[0, 0][:, 2], atol=0.35)
    assert len(fit.pose_vector()) == 3 * anny_body.num_joints
    assert np.isnan(fit.keypoints_2d[1]).all() and not np.isnan(fit.keypoints_2d[0]).any()


def test_fit_needs_visible_landmarks(anny_body):
    lm = PoseLandmarks(np.zeros((33, 2)), np.full(33, 0.2), np.zeros((33, 3)), None,
                       (100, 100))
    with pytest.raises(ValueError, match="visible"):
        fit_body(anny_body, lm, BodyShape("male"), FitConfig(iterations=5))


def test_stature_to_height():
    assert stature_to_anny_height(1.352 + 1.089 * 0.4, "male") == pytest.approx(0.4)
    assert stature_to_anny_height(3.0, "female") == 0.95


def test_landmark_box():
    xy = np.array([[10.0, 20.0]] * 33)
    xy[5] = [50, 80]
    vis = np.ones(33)
    vis[6] = 0.0
    xy[6] = [500, 500]  # invisible: ignored
    box = PoseLandmarks(xy, vis, np.zeros((33, 3)), None, (200, 100)).box()
    assert box.tolist() == [10.0, 20.0, 41.0, 61.0]


def test_fit_works_for_the_smpl_backend(smpl_body):
    from clothwild.bodynet.fit import SMPL_FIT_BONES

    keys = keypoint_model(smpl_body)  # a fake SMPL of 300 vertices: joints only
    assert len(keys.mp_index) == 12
    rng = np.random.default_rng(2)
    rot = smpl_body.identity_rotations(1)
    from clothwild.body.model import SMPL_JOINT_NAMES

    for b in SMPL_FIT_BONES:
        aa = torch.as_tensor(rng.normal(0, 0.15, 3), dtype=torch.float32)
        rot[0, SMPL_JOINT_NAMES.index(b)] = lbs.axis_angle_to_matrix(aa)
    rot[0, 0] = FACING_CAMERA @ rot[0, 0]
    out = smpl_body.forward(smpl_body.rest(BodyShape("neutral")), rot,
                            torch.tensor([[0.0, 0.1, 3.0]]))
    k3 = keys(out.verts[:, torch.as_tensor(keys.vertex_index)], out.joints)[0]
    f = 1.2 * 640
    xy = project(k3, (f, f), (319.5, 239.5)).numpy()
    mp = keys.mp_index.tolist()
    full_xy, full_w, vis = np.zeros((33, 2)), np.zeros((33, 3)), np.zeros(33)
    full_xy[mp], vis[mp] = xy, 1.0
    full_w[mp] = (k3 - 0.5 * (k3[mp.index(23)] + k3[mp.index(24)])).numpy()
    fit = fit_body(smpl_body, PoseLandmarks(full_xy, vis, full_w, None, (640, 480)),
                   BodyShape("neutral"))
    assert fit.reprojection_px < 5.0
    assert fit.shape == BodyShape("neutral")  # SMPL keeps its mean shape


@pytest.mark.parametrize("backend", ["anny", "smpl"])
def test_posed_keypoints_equal_the_general_skinning(backend, anny_body, smpl_body):
    from clothwild.body.model import SMPL_JOINT_NAMES

    model = anny_body if backend == "anny" else smpl_body
    keys = keypoint_model(model)
    bones = ANNY_FIT_BONES if backend == "anny" else SMPL_FIT_BONES
    names = list(model.joint_names) if backend == "anny" else list(SMPL_JOINT_NAMES)
    idx = torch.as_tensor([names.index(b) for b in bones])
    rest = model.rest(BodyShape("male", (0.3, 0.6, 0.5)) if backend == "anny"
                      else BodyShape("neutral"))
    vi = torch.as_tensor(keys.vertex_index)
    fast = PosedKeypoints(model, rest.frames.float(), keys, idx)
    gen = torch.Generator().manual_seed(3)
    for _ in range(3):
        theta = 0.4 * torch.randn(len(bones), 3, generator=gen)
        root = lbs.axis_angle_to_matrix(torch.randn(1, 3, generator=gen))[0]
        rot = torch.eye(3).expand(model.num_joints, 3, 3).index_put(
            (idx,), lbs.axis_angle_to_matrix(theta)).clone()
        rot[0] = root @ rot[0]
        out = model.forward(rest, rot[None])
        want = keys(out.verts[:, vi], out.joints)[0]
        got = fast(rest.verts[vi].float(), root, lbs.axis_angle_to_matrix(theta))
        assert torch.allclose(got, want, atol=2e-6), (got - want).abs().max()
    assert fast.n < model.num_joints or backend == "smpl"


@pytest.mark.parametrize("backend", ["anny", "smpl"])
def test_posed_keypoints_of_a_batch_are_each_poses_own(backend, anny_body, smpl_body):
    """The fit's two starts run their first steps as one batch: every row must be, bit for
    bit, what the pose gives alone (so the fit is the one of two separate starts)."""
    from clothwild.body.model import SMPL_JOINT_NAMES

    model = anny_body if backend == "anny" else smpl_body
    keys = keypoint_model(model)
    bones = ANNY_FIT_BONES if backend == "anny" else SMPL_FIT_BONES
    names = list(model.joint_names) if backend == "anny" else list(SMPL_JOINT_NAMES)
    idx = torch.as_tensor([names.index(b) for b in bones])
    rest = model.rest(BodyShape("female") if backend == "anny" else BodyShape("neutral"))
    rest_v = rest.verts[torch.as_tensor(keys.vertex_index)].float()
    fast = PosedKeypoints(model, rest.frames.float(), keys, idx)
    gen = torch.Generator().manual_seed(7)
    theta = 0.4 * torch.randn(2, len(bones), 3, generator=gen)
    root = lbs.axis_angle_to_matrix(torch.randn(2, 3, generator=gen))
    both = fast(rest_v, root, lbs.axis_angle_to_matrix(theta))
    assert both.shape == (2, len(keys.mp_index), 3)
    for b in range(2):
        alone = fast(rest_v, root[b], lbs.axis_angle_to_matrix(theta[b]))
        assert torch.equal(both[b], alone)
