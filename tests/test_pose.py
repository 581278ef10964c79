"""Garment pose deformation: correspondences and exact co-motion with the body."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from clothwild.body.anny import AnnyBody
from clothwild.body.model import BodyShape
from clothwild.body.smpl import SMPLBody
from clothwild.recon.pose import (
    nearest_body_vertices,
    nearest_body_vertices_naive,
    nearest_body_vertices_release,
    pose_garment,
    repose_points,
)


def _points_around(verts: np.ndarray, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo, hi = verts.min(0) - 0.05, verts.max(0) + 0.05
    return rng.uniform(lo, hi, (n, 3))


def _smpl_shape() -> BodyShape:
    return BodyShape("neutral", tuple(np.random.default_rng(7).normal(0, 1, 10)))


def test_nearest_matches_naive_on_anny(anny_body: AnnyBody) -> None:
    can = anny_body.canonical(BodyShape("neutral"), "tpose")
    pts = _points_around(can.verts.numpy(), 600, 0)
    fast = nearest_body_vertices(pts, can)
    assert fast.dtype == np.int64 and fast.shape == (600,)
    np.testing.assert_array_equal(fast, nearest_body_vertices_naive(pts, can))
    # scipy's tree, which a caller with a fixed thread count gets, agrees
    np.testing.assert_array_equal(nearest_body_vertices(pts, can, workers=1), fast)
    assert can.surface_mask[fast].all()  # only surface vertices are ever picked
    assert len(np.unique(fast)) > 200
    assert nearest_body_vertices(np.zeros((0, 3)), can).shape == (0,)


def test_pykdtree_runs_as_many_threads_as_torch_on_the_calling_thread(smpl_body: SMPLBody
                                                                     ) -> None:
    """pykdtree's bundled OpenMP runtime is told torch's thread count of the calling thread
    (the pipeline's workers run one each), and the answer does not depend on it."""
    import ctypes
    from concurrent.futures import ThreadPoolExecutor

    from clothwild.recon import pose
    from clothwild.threads import torch_threads

    lib = pose._pykdtree_openmp()
    assert lib is not None  # the wheel this project pins bundles libgomp
    get = lib.omp_get_max_threads
    get.restype = ctypes.c_int
    can = smpl_body.canonical(_smpl_shape(), "tpose")
    pts = _points_around(can.verts.numpy(), 3000, 5)

    def query(n: int) -> tuple[np.ndarray, int]:
        with torch_threads(n):
            out = nearest_body_vertices(pts, can)
            return out, get()

    with ThreadPoolExecutor(1) as ex:
        one, one_threads = ex.submit(query, 1).result()
        two, two_threads = ex.submit(query, 2).result()
    assert (one_threads, two_threads) == (1, 2)
    np.testing.assert_array_equal(one, two)
    np.testing.assert_array_equal(one, nearest_body_vertices_naive(pts, can))


def _nearest_in_child(args: tuple) -> np.ndarray:
    pts, can = args
    return nearest_body_vertices(pts, can)


def test_nearest_in_a_process_forked_after_a_query(anny_body: AnnyBody) -> None:
    """libgomp's pool does not survive fork: a child of a process that has run pykdtree
    would hang in it; there the search takes scipy's tree, with the same answer."""
    import multiprocessing as mp

    can = anny_body.canonical(BodyShape("neutral"), "tpose")
    pts = _points_around(can.verts.numpy(), 3000, 3)
    parent = nearest_body_vertices(pts, can)  # starts this process's OpenMP pool
    with mp.get_context("fork").Pool(1) as pool:
        res = pool.map_async(_nearest_in_child, [(pts, can)])
        child = res.get(timeout=60)[0]
    np.testing.assert_array_equal(child, parent)


def test_nearest_matches_naive_on_smpl(smpl_body: SMPLBody) -> None:
    can = smpl_body.canonical(_smpl_shape(), "astar")
    pts = _points_around(can.verts.numpy(), 2500, 1)  # more than one chunk of 1000
    naive = nearest_body_vertices_naive(pts, can)
    np.testing.assert_array_equal(nearest_body_vertices(pts, can), naive)
    np.testing.assert_array_equal(nearest_body_vertices(pts, can, workers=2), naive)
    # and the naive search really is nearest
    d = np.linalg.norm(pts[:, None] - can.verts.double().numpy()[None], axis=-1)
    np.testing.assert_array_equal(nearest_body_vertices_naive(pts, can), d.argmin(1))


def test_release_search_finds_the_nearest_vertices(anny_body: AnnyBody) -> None:
    """The reference's float32 brute force (the release's) picks the float64 nearest vertex
    wherever no two vertices are within float32 rounding of equidistant, chunked or not."""
    can = anny_body.canonical(BodyShape("female"), "astar")
    pts = _points_around(can.verts.numpy(), 2300, 4)
    naive = nearest_body_vertices_naive(pts, can)
    release = nearest_body_vertices_release(pts, can)
    assert release.dtype == np.int64 and release.shape == (2300,)
    np.testing.assert_array_equal(release, naive)
    np.testing.assert_array_equal(nearest_body_vertices_release(pts, can, chunk=7), naive)
    assert nearest_body_vertices_release(np.zeros((0, 3)), can).shape == (0,)


def test_garment_on_anny_body_moves_with_it(anny_body: AnnyBody) -> None:
    shape = BodyShape("male", (0.6, 0.7))
    can = anny_body.canonical(shape, "tpose")
    garment = can.verts.double().numpy()[can.surface_index]
    corr = nearest_body_vertices(garment, can)
    np.testing.assert_array_equal(corr, can.surface_index)
    pose = torch.from_numpy(np.random.default_rng(2).normal(0, 0.3, (1, anny_body.pose_size)))
    target = anny_body.pose(shape, pose.float(), torch.tensor([[0.2, 0.0, -0.5]]))
    posed = pose_garment(garment, can, target)
    assert posed.dtype == np.float64 and posed.shape == garment.shape
    np.testing.assert_allclose(posed, target.verts[0].double().numpy()[can.surface_index],
                               atol=1e-5)
    assert np.linalg.norm(posed - garment, axis=1).max() > 0.1


def test_garment_on_smpl_astar_body_moves_with_it(smpl_body: SMPLBody) -> None:
    shape = _smpl_shape()
    can = smpl_body.canonical(shape, "astar")
    assert can.pose_offsets is not None and can.pose_offsets.abs().max() > 0
    garment = can.verts.double().numpy()
    np.testing.assert_array_equal(nearest_body_vertices(garment, can),
                                  np.arange(smpl_body.num_verts))
    pose = torch.from_numpy(np.random.default_rng(3).normal(0, 0.4, (1, 72))).float()
    target = smpl_body.pose(shape, pose, torch.tensor([[0.0, 0.3, 1.0]]))
    assert target.pose_offsets is not None and target.pose_offsets.abs().max() > 0
    posed = pose_garment(garment, can, target)
    np.testing.assert_allclose(posed, target.verts[0].double().numpy(), atol=1e-5)
    # dropping the offsets breaks it: they are really part of the deformation
    wrong = repose_points(torch.from_numpy(garment), torch.arange(smpl_body.num_verts),
                          can.vertex_transforms, None, target.vertex_transforms[0], None)
    assert np.abs(wrong.numpy() - posed).max() > 1e-4


def test_points_off_the_body_move_rigidly_with_their_vertex(smpl_body: SMPLBody) -> None:
    shape = _smpl_shape()
    can = smpl_body.canonical(shape, "tpose")
    target = smpl_body.pose(shape, torch.from_numpy(
        np.random.default_rng(4).normal(0, 0.4, (1, 72))).float())
    v = 37
    base = can.verts.double().numpy()[v]
    pts = base + np.array([[0.0, 0.0, 0.0], [0.01, 0.0, 0.0], [0.0, 0.0, 0.01]])
    posed = pose_garment(pts, can, target, corr=np.full(3, v))
    # points sharing a body vertex move by the same affine map: that vertex's transform
    M = target.vertex_transforms[0, v, :3, :3].double().numpy()
    np.testing.assert_allclose(posed[1:] - posed[0], (pts[1:] - pts[0]) @ M.T, atol=1e-7)


@pytest.mark.parametrize("kind", ["tpose", "astar"])
def test_canonical_target_reproduces_the_input_smpl(smpl_body: SMPLBody, kind: str) -> None:
    shape = _smpl_shape()
    can = smpl_body.canonical(shape, kind)  # type: ignore[arg-type]
    rest = smpl_body.rest(shape)
    target = smpl_body.forward(rest, smpl_body.canonical_rotations(kind, rest)[None])  # type: ignore[arg-type]
    pts = _points_around(can.verts.numpy(), 400, 5)
    np.testing.assert_allclose(pose_garment(pts, can, target), pts, atol=1e-6)
    if kind == "tpose":  # SMPL's T-pose is its zero pose: the transforms are the identity
        zero = smpl_body.pose(shape, torch.zeros(1, 72))
        np.testing.assert_allclose(pose_garment(pts, can, zero), pts, atol=1e-6)
        np.testing.assert_allclose(can.vertex_transforms.numpy(),
                                   np.broadcast_to(np.eye(4), can.vertex_transforms.shape),
                                   atol=1e-6)


def test_repose_points_empty() -> None:
    empty = torch.zeros(0, 3)
    eye = torch.eye(4).expand(5, 4, 4)
    out = repose_points(empty, torch.zeros(0, dtype=torch.long), eye, None, eye, None)
    assert out.shape == (0, 3)


def test_grouped_queries_equal_one_query_per_garment(anny_body):
    from clothwild.body.model import BodyShape
    from clothwild.recon.pipeline import CanonicalGarments, _nearest_by_canonical_pose
    from clothwild.recon.pose import nearest_body_vertices

    shape = BodyShape("female")
    canon = {k: anny_body.canonical(shape, k) for k in ("tpose", "astar")}
    rng = np.random.default_rng(0)

    def cloud(kind, n):
        v = canon[kind].verts.detach().double().numpy()
        return v[rng.integers(0, len(v), n)] + rng.normal(0, 0.03, (n, 3))

    meshes = {"uppercloth": (cloud("tpose", 500), 0, 0), "pants": (cloud("astar", 300), 0, 0),
              "coat": (np.zeros((0, 3)), 0, 0), "shoes": (cloud("tpose", 200), 0, 0)}
    meshes = {g: ((v, np.zeros((0, 3), dtype=np.int64)), a, b) for g, (v, a, b) in meshes.items()}
    got = _nearest_by_canonical_pose(CanonicalGarments(shape, canon, meshes))
    assert set(got) == set(meshes)
    for g, ((v, _), _, _) in meshes.items():
        kind = "astar" if g == "pants" else "tpose"
        assert np.array_equal(got[g], nearest_body_vertices(v, canon[kind])), g
