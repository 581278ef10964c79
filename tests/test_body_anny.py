"""The body-model protocol on the Anny backend (one model per session, ``anny_body``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from clothwild.body.anny import ANNY_SHAPE_DEFAULTS, ANNY_SHAPE_NAMES, AnnyBody
from clothwild.body.model import SMPL_JOINT_NAMES, BodyShape
from clothwild.names import BODY_PARTS

NEUTRAL = BodyShape("neutral")


def stature(body: AnnyBody, shape: BodyShape) -> float:
    v = body.rest(shape).verts.numpy()[body.surface_mask]
    return float(v[:, 1].max() - v[:, 1].min())


def test_mesh_protocol(anny_body: AnnyBody) -> None:
    b = anny_body
    V, J = b.num_verts, b.num_joints
    assert b.name == "anny" and V > 10000 and J == len(b.joint_names) == len(b.parents)
    assert b.faces.dtype == np.int64 and b.faces.ndim == 2 and b.faces.shape[1] == 3
    assert b.faces.min() >= 0 and b.faces.max() < V
    assert len(np.unique(b.faces)) == V  # every vertex is used by a face
    assert b.weights.shape == (V, J) and b.weights.dtype == torch.float32
    assert (b.weights >= 0).all()
    np.testing.assert_allclose(b.weights.sum(1).numpy(), 1.0, atol=1e-5)
    assert (b.parents[1:] < np.arange(1, J)).all() and b.parents[0] == -1
    assert b.pose_size == 3 * J


def test_part_labels_cover_every_vertex(anny_body: AnnyBody) -> None:
    labels = anny_body.part_labels
    assert labels.shape == (anny_body.num_verts,)
    assert labels.min() >= 0 and labels.max() < len(BODY_PARTS)
    counts = np.bincount(labels, minlength=len(BODY_PARTS))
    assert (counts > 0).all(), dict(zip(BODY_PARTS, counts, strict=True))
    # the parts sit where they should on the tpose body
    can = anny_body.canonical(NEUTRAL, "tpose")
    y = can.verts[:, 1].numpy()
    mean_y = {p: y[labels == i].mean() for i, p in enumerate(BODY_PARTS)}
    assert mean_y["head"] > mean_y["torso"] > mean_y["upper_leg"] > mean_y["lower_leg"]
    assert mean_y["lower_leg"] > mean_y["foot"]


def test_surface_mask_excludes_eyes_and_tongue(anny_body: AnnyBody) -> None:
    b = anny_body
    mask = b.surface_mask
    assert mask.dtype == bool and mask.shape == (b.num_verts,)
    assert 0.8 < mask.mean() < 1.0
    W = b.weights.numpy()
    for eye in ("eye.L", "eye.R"):
        on_eye = W[:, b.joint_names.index(eye)] > 0.5
        assert on_eye.sum() > 10 and not mask[on_eye].any()
    # the eyeballs and the tongue are separate pieces of the mesh: none is surface
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    f = b.faces
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    A = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(b.num_verts,) * 2)
    n, comp = connected_components(A, directed=False)
    main = np.bincount(comp).argmax()
    assert n >= 4  # body, tongue, two eyeballs
    assert not mask[comp != main].any()
    # the head's separate, non-eye piece (the tongue) is there and excluded
    head_only = [c for c in range(n) if c != main
                 and (W[comp == c][:, b.joint_names.index("head")] > 0.5).all()]
    assert head_only


def test_tpose_joints(anny_body: AnnyBody) -> None:
    can = anny_body.canonical(NEUTRAL, "tpose")
    assert can.kind == "tpose" and can.verts.shape == (anny_body.num_verts, 3)
    J = {k: v.numpy() for k, v in can.named_joints.items()}
    assert tuple(J) == SMPL_JOINT_NAMES
    for name in ("pelvis", "spine3", "left_hand", "right_hand", "left_knee", "right_knee",
                 "left_ankle", "right_ankle", "left_foot", "right_foot"):
        assert J[name].shape == (3,) and np.isfinite(J[name]).all()
    for side, sign in (("left", 1.0), ("right", -1.0)):
        hand, shoulder = J[f"{side}_hand"], J[f"{side}_shoulder"]
        assert sign * hand[0] > 0.6
        assert abs(hand[1] - shoulder[1]) < 0.05  # arms horizontal
        assert abs(hand[2] - shoulder[2]) < 0.05
        # the arm chain is straight along +-x
        for j in ("shoulder", "elbow", "wrist", "hand"):
            assert abs(J[f"{side}_{j}"][1] - shoulder[1]) < 0.05
        assert sign * J[f"{side}_elbow"][0] < sign * J[f"{side}_wrist"][0] < sign * hand[0]
    # left joints at +x, mirrored right
    for j in ("hip", "knee", "ankle", "foot", "shoulder", "hand"):
        assert J[f"left_{j}"][0] > 0.02 and J[f"right_{j}"][0] < -0.02
        np.testing.assert_allclose(J[f"left_{j}"][0], -J[f"right_{j}"][0], atol=1e-3)
    # y up
    assert J["head"][1] > J["spine3"][1] > J["pelvis"][1] > J["left_knee"][1]
    assert J["left_knee"][1] > J["left_ankle"][1] and J["right_knee"][1] > J["right_ankle"][1]
    # feet near y = -0.8, toes forward (+z) of the ankles
    for side in ("left", "right"):
        assert J[f"{side}_foot"][1] == pytest.approx(-0.8, abs=0.1)
        assert J[f"{side}_foot"][2] > J[f"{side}_ankle"][2]
    surf = can.verts.numpy()[can.surface_index]
    assert surf[:, 1].min() == pytest.approx(-0.8, abs=0.1)
    assert surf[:, 1].max() > J["head"][1]


def test_astar_is_a_valid_canonical_pose(anny_body: AnnyBody) -> None:
    a = anny_body.canonical(NEUTRAL, "astar")
    assert a.kind == "astar"
    left, right = a.named_joints["left_ankle"], a.named_joints["right_ankle"]
    assert float(left[0] - right[0]) > 0.2  # legs apart
    with pytest.raises(ValueError, match="canonical pose must be 'tpose' or 'astar', got 'apose'"):
        anny_body.canonical(NEUTRAL, "apose")  # type: ignore[arg-type]


def test_gender_changes_the_shape(anny_body: AnnyBody) -> None:
    male = anny_body.rest(BodyShape("male")).verts
    female = anny_body.rest(BodyShape("female")).verts
    neutral = anny_body.rest(NEUTRAL).verts
    assert (male - female).norm(dim=1).max() > 0.02
    assert (male - neutral).norm(dim=1).max() > 0.01
    assert stature(anny_body, BodyShape("male")) > stature(anny_body, BodyShape("female"))


def test_height_phenotype_changes_stature(anny_body: AnnyBody) -> None:
    h = ANNY_SHAPE_NAMES.index("height")
    def with_height(x: float) -> BodyShape:
        betas = list(ANNY_SHAPE_DEFAULTS)
        betas[h] = x
        return BodyShape("neutral", tuple(betas))
    short, default, tall = (stature(anny_body, with_height(x)) for x in (0.1, 0.4, 0.9))
    assert short + 0.1 < default < tall - 0.1
    assert 1.5 < default < 1.9


def test_phenotype_validation(anny_body: AnnyBody) -> None:
    p = anny_body.phenotype(BodyShape("female", (0.3,)))
    assert p["gender"] == 1.0 and p["age"] == 0.3
    assert [p[n] for n in ANNY_SHAPE_NAMES[1:]] == list(ANNY_SHAPE_DEFAULTS[1:])
    with pytest.raises(ValueError, match="age"):
        anny_body.rest(BodyShape("neutral", (1.5,)))
    with pytest.raises(ValueError, match="height"):
        anny_body.rest(BodyShape("neutral", (0.5, 0.5, 0.5, -0.1)))
    with pytest.raises(ValueError, match=r"at most 5 shape values .*got 6"):
        anny_body.rest(BodyShape("neutral", (0.5,) * (len(ANNY_SHAPE_NAMES) + 1)))


def naive_world(L: np.ndarray, rest: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """Looped G_j = G_p R_p^-1 R_j L_j (parents precede children)."""
    G = np.zeros_like(rest)
    for j, p in enumerate(parents):
        Lh = np.eye(4)
        Lh[:3, :3] = L[j]
        G[j] = rest[j] @ Lh if p < 0 else G[p] @ np.linalg.inv(rest[p]) @ rest[j] @ Lh
    return G


def test_lbs_moves_a_vertex_as_its_weights_say(anny_body: AnnyBody) -> None:
    b = anny_body
    rng = np.random.default_rng(0)
    shape = BodyShape("female", (0.7, 0.4))
    rest = b.rest(shape)
    pose = torch.from_numpy(rng.normal(0, 0.3, (1, b.pose_size))).float()
    trans = torch.tensor([[0.1, -0.2, 0.3]])
    out = b.pose(shape, pose, trans)
    assert out.verts.shape == (1, b.num_verts, 3) and out.pose_offsets is None
    L = b.rotations_from_pose(pose)[0].double().numpy()
    R = rest.frames.double().numpy()
    G = naive_world(L, R, b.parents)
    T = G @ np.linalg.inv(R)
    np.testing.assert_allclose(out.joints[0].numpy(), G[:, :3, 3] + trans.numpy(), atol=1e-4)
    W = b.weights.double().numpy()
    vr = rest.verts.double().numpy()
    for v in rng.choice(b.num_verts, 40, replace=False):
        want = np.zeros(3)
        for j in np.nonzero(W[v])[0]:
            want += W[v, j] * (T[j] @ np.append(vr[v], 1.0))[:3]
        np.testing.assert_allclose(out.verts[0, v].numpy(), want + trans.numpy()[0], atol=1e-4)
    # the pose really moved the body
    assert (out.verts[0] - rest.verts).norm(dim=1).max() > 0.1


def test_identity_pose_is_the_rest_pose(anny_body: AnnyBody) -> None:
    rest = anny_body.rest(NEUTRAL)
    out = anny_body.pose(NEUTRAL, torch.zeros(2, anny_body.pose_size))
    np.testing.assert_allclose(out.verts.numpy(), rest.verts.expand(2, -1, -1).numpy(),
                               atol=1e-5)
    np.testing.assert_allclose(out.joints[0].numpy(), rest.joints.numpy(), atol=1e-5)


def test_wrong_pose_length_raises(anny_body: AnnyBody) -> None:
    with pytest.raises(ValueError, match="pose"):
        anny_body.pose(NEUTRAL, torch.zeros(1, 72))
    with pytest.raises(ValueError, match=r"Anny pose must be \(B, 312\), got \(312,\)"):
        anny_body.rotations_from_pose(torch.zeros(anny_body.pose_size))
    with pytest.raises(ValueError, match=r"rotations must be \(B, 104, 3, 3\), got \(1, 24,"):
        anny_body.forward(anny_body.rest(NEUTRAL), torch.eye(3).expand(1, 24, 3, 3))


def test_cached_shapes_do_not_depend_on_the_thread_count(anny_body: AnnyBody) -> None:
    from clothwild.threads import torch_threads

    shape = BodyShape("female", (0.3, 0.6, 0.4, 0.7, 0.5))
    got = []
    for n in (2, 1):
        anny_body._cache.clear()
        with torch_threads(n):
            assert torch.get_num_threads() == n
            rest = anny_body.rest(shape)
            rot = anny_body.canonical_rotations("tpose", rest)
        got.append((rest.verts.clone(), rest.frames.clone(), rot.clone()))
    anny_body._cache.clear()
    for a, b in zip(got[0], got[1], strict=True):
        assert torch.equal(a, b)


def test_torch_threads_restores_the_count() -> None:
    from clothwild.threads import torch_threads

    before = torch.get_num_threads()
    with pytest.raises(RuntimeError, match="inside"), torch_threads(1):
        assert torch.get_num_threads() == 1
        raise RuntimeError("inside")
    assert torch.get_num_threads() == before
    with pytest.raises(ValueError, match="positive integer"), torch_threads(0):
        pass
