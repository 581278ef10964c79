"""The float32 BVH point-to-mesh distance against the exact search and a brute-force loop."""

from __future__ import annotations

import numpy as np
import pytest
from test_mesh_distance import MESHES, _brute, _degenerate_triangles, _points_for

from clothwild.ops import bvh_distance
from clothwild.ops.bvh_distance import BVHMeshDistance
from clothwild.ops.mesh_distance import MeshDistance


def _tolerance(verts: np.ndarray, exact: np.ndarray) -> np.ndarray:
    """float32 rounding, relative to the mesh's extent and to the distance itself."""
    extent = float((verts.max(0) - verts.min(0)).max())
    return 1e-5 * (extent + exact)


@pytest.mark.parametrize("name", sorted(MESHES))
def test_bvh_distance_matches_the_exact_search(name: str) -> None:
    rng = np.random.default_rng(7)
    verts, faces = MESHES[name](rng)
    pts = _points_for(verts, faces, rng)
    exact, _, _ = _brute(pts, verts, faces)
    d = BVHMeshDistance(verts, faces)(pts)
    assert d.dtype == np.float64 and d.shape == (len(pts),)
    err = np.abs(d - exact)
    assert (err <= _tolerance(verts, exact)).all(), float(err.max())
    # and it is not the exact search: float32 shows in the last digits somewhere
    assert np.abs(d - MeshDistance(verts, faces)(pts)).max() > 0


def test_far_from_the_origin_is_as_accurate_as_near_it() -> None:
    # the coordinates are centred before the float32 cast: a mesh 1 km away keeps its
    # micrometres
    rng = np.random.default_rng(1)
    verts, faces = MESHES["noisy_sphere"](rng)
    pts = _points_for(verts, faces, rng)
    exact, _, _ = _brute(pts, verts, faces)
    shift = np.array([1000.0, -250.0, 40.0])
    d = BVHMeshDistance(verts + shift, faces)(pts + shift)
    assert (np.abs(d - exact) <= _tolerance(verts, exact)).all()


def test_degenerate_triangles_get_finite_exact_answers() -> None:
    rng = np.random.default_rng(2)
    tris = _degenerate_triangles(rng)
    verts = np.concatenate([np.stack(t) for t in tris])
    faces = np.arange(len(verts)).reshape(-1, 3)
    pts = rng.normal(size=(300, 3)) * 2.0
    exact, _, _ = _brute(pts, verts, faces)
    d = BVHMeshDistance(verts, faces)(pts)
    assert np.isfinite(d).all()
    assert (np.abs(d - exact) <= _tolerance(verts, exact)).all()


def test_many_degenerate_triangles_beside_regular_ones() -> None:
    # past _FEW_DEGENERATE they are searched together, with the same answers
    rng = np.random.default_rng(4)
    sphere_v, sphere_f = MESHES["noisy_sphere"](rng)
    tris = [t for _ in range(3) for t in _degenerate_triangles(rng)]
    assert len(tris) > bvh_distance._FEW_DEGENERATE
    flat_v = np.concatenate([np.stack(t) for t in tris]) * 0.3
    verts = np.concatenate([sphere_v, flat_v])
    faces = np.concatenate([sphere_f, len(sphere_v) + np.arange(len(flat_v)).reshape(-1, 3)])
    pts = _points_for(verts, faces, rng)
    exact, _, _ = _brute(pts, verts, faces)
    bvh = BVHMeshDistance(verts, faces)
    assert len(bvh.degenerate) > bvh_distance._FEW_DEGENERATE and bvh._flat_search is not None
    assert (np.abs(bvh(pts) - exact) <= _tolerance(verts, exact)).all()


def test_one_mesh_answers_many_queries() -> None:
    rng = np.random.default_rng(3)
    verts, faces = MESHES["soup"](rng)
    bvh = BVHMeshDistance(verts, faces)
    a, b = _points_for(verts, faces, rng), rng.normal(size=(50, 3))
    both = bvh(np.concatenate([a, b]))
    np.testing.assert_array_equal(both, np.concatenate([bvh(a), bvh(b)]))
    assert bvh(np.zeros((0, 3))).shape == (0,)
    assert bvh.num_faces == len(faces)


def test_bad_input_is_refused() -> None:
    verts, faces = MESHES["noisy_sphere"](np.random.default_rng(0))
    with pytest.raises(ValueError, match="faces"):
        BVHMeshDistance(verts, np.zeros((0, 3), dtype=int))
    with pytest.raises(ValueError, match="verts"):
        BVHMeshDistance(np.full((4, 3), np.nan), np.array([[0, 1, 2]]))
    bvh = BVHMeshDistance(verts, faces)
    with pytest.raises(ValueError, match="points"):
        bvh(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="points"):
        bvh(np.array([[0.0, np.inf, 0.0]]))
