"""The LBS core against slow, looped reference implementations written here."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from clothwild.body.lbs import (
    apply_transforms,
    axis_angle_to_matrix,
    blend_transforms,
    forward_kinematics,
    kinematic_levels,
    lbs,
    make_transform,
    matrix_to_axis_angle,
    skinning_transforms,
)

# a small tree with branching (parents precede children)
PARENTS = np.array([-1, 0, 1, 1, 0, 4, 2, 5])


def naive_rodrigues(v: np.ndarray) -> np.ndarray:
    """R = cos(t) I + sin(t) [k]x + (1 - cos(t)) k k^T, one vector at a time."""
    t = math.sqrt(float(v @ v))
    if t == 0.0:
        return np.eye(3)
    k = v / t
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return math.cos(t) * np.eye(3) + math.sin(t) * kx + (1 - math.cos(t)) * np.outer(k, k)


def random_unit(rng: np.random.Generator, n: int) -> np.ndarray:
    a = rng.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def sample_vectors() -> np.ndarray:
    rng = np.random.default_rng(0)
    axes = random_unit(rng, 40)
    angles = np.concatenate([
        rng.uniform(0, math.pi, 30),
        [1e-9, 1e-6, 1e-3, math.pi - 1e-3, math.pi - 1e-6, math.pi, 2.5, 0.7, 4.0, 6.0],
    ])
    return np.concatenate([np.zeros((1, 3)), axes * angles[:, None]])


def random_rotations(rng: np.random.Generator, shape: tuple[int, ...]) -> torch.Tensor:
    v = rng.normal(0, 1.0, shape + (3,))
    return axis_angle_to_matrix(torch.from_numpy(v))


def random_rest_frames(rng: np.random.Generator, J: int) -> torch.Tensor:
    R = random_rotations(rng, (J,))
    t = torch.from_numpy(rng.normal(0, 0.5, (J, 3)))
    return make_transform(R, t)


def test_axis_angle_to_matrix_matches_naive_rodrigues() -> None:
    vecs = sample_vectors()
    R = axis_angle_to_matrix(torch.from_numpy(vecs)).numpy()
    assert R.shape == (len(vecs), 3, 3)
    for v, Ri in zip(vecs, R, strict=True):
        np.testing.assert_allclose(Ri, naive_rodrigues(v), atol=1e-12)
        np.testing.assert_allclose(Ri @ Ri.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(Ri) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_array_equal(R[0], np.eye(3))


def test_axis_angle_to_matrix_batches_and_float32() -> None:
    vecs = sample_vectors()[:40]
    batched = axis_angle_to_matrix(torch.from_numpy(vecs).float().reshape(4, 10, 3))
    assert batched.shape == (4, 10, 3, 3) and batched.dtype == torch.float32
    for v, Ri in zip(vecs, batched.reshape(-1, 3, 3).double().numpy(), strict=True):
        np.testing.assert_allclose(Ri, naive_rodrigues(v), atol=2e-6)
    with pytest.raises(ValueError, match=r"axis_angle must end in 3, got shape \(4, 2\)"):
        axis_angle_to_matrix(torch.zeros(4, 2))


def test_matrix_to_axis_angle_round_trip() -> None:
    vecs = sample_vectors()
    angles = np.linalg.norm(vecs, axis=1)
    keep = angles < math.pi - 1e-7  # at pi, +-axis are the same rotation; beyond, 2 pi - t
    back = matrix_to_axis_angle(axis_angle_to_matrix(torch.from_numpy(vecs[keep])))
    np.testing.assert_allclose(back.numpy(), vecs[keep], atol=1e-9)
    # every rotation, pi and beyond included, maps back to the same matrix, angle <= pi
    R = axis_angle_to_matrix(torch.from_numpy(vecs))
    r = matrix_to_axis_angle(R)
    assert (np.linalg.norm(r.numpy(), axis=1) <= math.pi + 1e-12).all()
    np.testing.assert_allclose(axis_angle_to_matrix(r).numpy(), R.numpy(), atol=1e-9)
    with pytest.raises(ValueError, match=r"R must end in \(3, 3\), got shape \(2, 3, 4\)"):
        matrix_to_axis_angle(torch.zeros(2, 3, 4))


def test_matrix_to_axis_angle_exact_half_turns_keep_axis_signs() -> None:
    # R = 2 k k^T - I is symmetric: its sign information sits in the off-diagonal sums
    for k in ([1.0, -1.0, 0.0], [1.0, 2.0, -2.0], [0.0, -1.0, 1.0], [0.0, 0.0, 1.0]):
        k = np.asarray(k) / np.linalg.norm(k)
        R = torch.from_numpy(2 * np.outer(k, k) - np.eye(3))
        r = matrix_to_axis_angle(R).numpy()
        assert np.linalg.norm(r) == pytest.approx(math.pi, abs=1e-9)
        np.testing.assert_allclose(np.abs(r @ k), math.pi, atol=1e-9)
        np.testing.assert_allclose(naive_rodrigues(r), R.numpy(), atol=1e-9)


def test_matrix_to_axis_angle_small_angles_in_float32() -> None:
    rng = np.random.default_rng(3)
    axes = random_unit(rng, 20)
    for t in (1e-6, 1e-4, 1e-3, 1e-2):
        v = torch.from_numpy(axes * t).float()
        back = matrix_to_axis_angle(axis_angle_to_matrix(v))
        # a float32 rotation matrix carries its small angle to ~1e-7 absolute: the
        # direction and size come back (an all-zero answer would pass an atol of 1e-6)
        np.testing.assert_allclose(back.numpy(), v.numpy(), atol=1e-6, rtol=1e-3)
        norm = np.linalg.norm(back.numpy(), axis=1)
        np.testing.assert_allclose(norm, t, rtol=0.2 if t < 1e-5 else 1e-3)
        cos = (back.numpy() * axes).sum(1) / norm
        assert cos.min() > (0.9 if t < 1e-5 else 0.9999)


def naive_world_frames(L: np.ndarray, rest: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """G_j = G_p R_p^-1 R_j L_j, by explicit recursion per batch element and joint."""
    B, J = L.shape[:2]
    out = np.zeros((B, J, 4, 4))

    def world(b: int, j: int) -> np.ndarray:
        Lh = np.eye(4)
        Lh[:3, :3] = L[b, j]
        own = rest[j] @ Lh
        p = parents[j]
        if p < 0:
            return own
        return world(b, p) @ np.linalg.inv(rest[p]) @ own

    for b in range(B):
        for j in range(J):
            out[b, j] = world(b, j)
    return out


def test_forward_kinematics_matches_naive_recursion() -> None:
    rng = np.random.default_rng(1)
    J = len(PARENTS)
    rest = random_rest_frames(rng, J)
    L = random_rotations(rng, (3, J))
    G = forward_kinematics(L, rest, PARENTS)
    assert G.shape == (3, J, 4, 4)
    np.testing.assert_allclose(G.numpy(), naive_world_frames(L.numpy(), rest.numpy(), PARENTS),
                               atol=1e-10)
    # precomputed levels and batched rest frames give the same answer
    G2 = forward_kinematics(L, rest.expand(3, J, 4, 4), PARENTS, kinematic_levels(PARENTS))
    np.testing.assert_allclose(G2.numpy(), G.numpy(), atol=1e-12)


def test_forward_kinematics_child_follows_parent_rotation() -> None:
    # rotating only the root rigidly rotates every joint about the root
    rng = np.random.default_rng(2)
    J = len(PARENTS)
    rest = random_rest_frames(rng, J)
    L = torch.eye(3, dtype=torch.float64).expand(1, J, 3, 3).clone()
    Rr = random_rotations(rng, ())
    L[0, 0] = Rr
    G = forward_kinematics(L, rest, PARENTS)[0]
    T = (rest[0] @ make_transform(Rr, torch.zeros(3, dtype=torch.float64))
         @ torch.linalg.inv(rest[0]))
    np.testing.assert_allclose(G.numpy(), (T @ rest).numpy(), atol=1e-10)


def test_identity_rotations_reproduce_rest() -> None:
    rng = np.random.default_rng(4)
    J = len(PARENTS)
    rest = random_rest_frames(rng, J)
    L = torch.eye(3, dtype=torch.float64).expand(2, J, 3, 3)
    G = forward_kinematics(L, rest, PARENTS)
    np.testing.assert_allclose(G.numpy(), rest.expand(2, J, 4, 4).numpy(), atol=1e-12)
    T = skinning_transforms(G, rest)
    np.testing.assert_allclose(T.numpy(), np.broadcast_to(np.eye(4), T.shape), atol=1e-12)
    verts = torch.from_numpy(rng.normal(size=(10, 3)))
    w = torch.from_numpy(rng.dirichlet(np.ones(J), 10))
    np.testing.assert_allclose(lbs(verts, w, T).numpy(), np.broadcast_to(verts.numpy(),
                               (2, 10, 3)), atol=1e-12)


def test_kinematic_levels() -> None:
    levels = kinematic_levels(PARENTS)
    assert [lv.tolist() for lv in levels] == [[0], [1, 4], [2, 3, 5], [6, 7]]
    with pytest.raises(ValueError, match="parent of joint 1 is 2: parents must precede children"):
        kinematic_levels(np.array([-1, 2, 0]))
    with pytest.raises(ValueError, match=r"rest_frames must be \(J, 4, 4\) with J=3"):
        forward_kinematics(torch.eye(3).expand(1, 3, 3, 3), torch.eye(4).expand(4, 4, 4),
                           np.array([-1, 0, 1]))


def test_lbs_matches_looped_per_vertex_sum() -> None:
    rng = np.random.default_rng(5)
    B, V, J = 2, 25, len(PARENTS)
    rest = random_rest_frames(rng, J)
    G = forward_kinematics(random_rotations(rng, (B, J)), rest, PARENTS)
    T = skinning_transforms(G, rest)
    np.testing.assert_allclose((T @ rest).numpy(), G.numpy(), atol=1e-10)  # T_j = G_j R_j^-1
    verts = rng.normal(size=(V, 3))
    w = rng.dirichlet(np.ones(J), V)
    w[::3] = 0.0
    w[::3, 2] = 1.0  # some rigidly bound vertices
    offs = rng.normal(0, 0.05, (B, V, 3))
    Tn = T.numpy()
    want = np.zeros((B, V, 3))
    want_plain = np.zeros((B, V, 3))
    for b in range(B):
        for v in range(V):
            for j in range(J):
                want[b, v] += w[v, j] * (Tn[b, j] @ np.append(verts[v] + offs[b, v], 1.0))[:3]
                want_plain[b, v] += w[v, j] * (Tn[b, j] @ np.append(verts[v], 1.0))[:3]
    vt, wt = torch.from_numpy(verts), torch.from_numpy(w)
    got = lbs(vt, wt, T, torch.from_numpy(offs))
    np.testing.assert_allclose(got.numpy(), want, atol=1e-10)
    np.testing.assert_allclose(lbs(vt, wt, T).numpy(), want_plain, atol=1e-10)
    np.testing.assert_allclose(lbs(vt.expand(B, V, 3), wt, T).numpy(), want_plain, atol=1e-10)
    # rigidly bound vertices follow their joint's transform exactly
    VT = blend_transforms(wt, T)
    np.testing.assert_allclose(VT[:, ::3].numpy(), np.broadcast_to(
        Tn[:, None, 2], VT[:, ::3].shape), atol=1e-12)
    np.testing.assert_allclose(apply_transforms(VT, vt.expand(B, V, 3)).numpy(), want_plain,
                               atol=1e-10)
    with pytest.raises(ValueError, match="weights have 7 joints, transforms 8"):
        blend_transforms(wt[:, :-1], T)
