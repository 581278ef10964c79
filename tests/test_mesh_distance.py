"""Exact point-to-mesh distance: the closest-point kernel, the certified search, sampling."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from clothwild.ops.mesh_distance import (
    MeshDistance,
    MeshQuery,
    _FarGrid,
    closest_point_on_triangles,
    sample_surface,
)

# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------


def _grid_samples(a: np.ndarray, b: np.ndarray, c: np.ndarray, n: int) -> np.ndarray:
    """``((n + 1)(n + 2) / 2, 3)`` points of the barycentric grid of step ``1/n``."""
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    keep = i + j <= n
    v, w = i[keep] / n, j[keep] / n
    return a + v[:, None] * (b - a) + w[:, None] * (c - a)


def _brute(points: np.ndarray, verts: np.ndarray, faces: np.ndarray):
    """Distance, closest face and closest point by a loop over every face."""
    best = np.full(len(points), np.inf)
    face = np.full(len(points), -1, dtype=np.int64)
    closest = np.full((len(points), 3), np.nan)
    for f, (i, j, k) in enumerate(faces):
        cp, d2 = closest_point_on_triangles(points, verts[i], verts[j], verts[k])
        better = d2 < best
        best[better], face[better], closest[better] = d2[better], f, cp[better]
    return np.sqrt(best), face, closest


def _random_triangles(rng: np.random.Generator, n: int) -> tuple[np.ndarray, ...]:
    a = rng.normal(size=(n, 3))
    return a, a + rng.normal(size=(n, 3)), a + rng.normal(size=(n, 3))


def _degenerate_triangles(rng: np.random.Generator) -> list[tuple[np.ndarray, ...]]:
    """Zero-area, collinear, repeated-vertex and nearly flat triangles."""
    out = []
    for _ in range(4):
        a, d = rng.normal(size=3), rng.normal(size=3)
        out.append((a, a + d, a + 0.3 * d))  # collinear, c between a and b
        out.append((a, a + d, a - 0.7 * d))  # collinear, a between b and c
        out.append((a, a + d, a + 2.5 * d))  # collinear, b between a and c
        out.append((a, a, a + d))  # a == b
        out.append((a, a + d, a + d))  # b == c
        out.append((a + d, a, a + d))  # c == a
        out.append((a, a, a))  # a point
        e = np.cross(d, rng.normal(size=3))
        out.append((a, a + d, a + 0.5 * d + 1e-9 * e))  # a sliver
        out.append((a, a + d, a + 1e-7 * e))  # a needle
    return out


def _noisy_sphere(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    m = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    verts = np.asarray(m.vertices) + rng.normal(scale=0.004, size=m.vertices.shape)
    return verts, np.asarray(m.faces, dtype=np.int64)


def _soup(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    n = 400
    a = rng.uniform(-0.3, 0.3, (n, 3))
    size = np.exp(rng.uniform(np.log(0.005), np.log(0.1), (n, 1)))
    verts = np.concatenate([a, a + size * rng.normal(size=(n, 3)),
                            a + size * rng.normal(size=(n, 3))])
    faces = np.arange(3 * n).reshape(3, n).T
    return verts, faces


def _uneven(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Two metre-sized triangles, a fine 2 cm sphere, a strip of slivers and degenerates."""
    big_v = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.02], [-1.0, 1.0, 0.0]])
    big_f = np.array([[0, 1, 2], [0, 2, 3]])
    s = trimesh.creation.icosphere(subdivisions=3, radius=0.02)
    sv = np.asarray(s.vertices) + [0.1, 0.05, 0.03]
    sf = np.asarray(s.faces) + len(big_v)
    x = np.linspace(-0.5, 0.5, 41)
    strip_v = np.concatenate([np.stack([x, np.full_like(x, 0.3), np.full_like(x, 0.05)], 1),
                              np.stack([x, np.full_like(x, 0.3 + 1e-6), np.full_like(x, 0.05)],
                                       1)])
    o = len(big_v) + len(sv)
    i = np.arange(40)
    strip_f = np.concatenate([np.stack([i, i + 1, i + 41], 1),
                              np.stack([i + 1, i + 42, i + 41], 1)]) + o
    dv = rng.normal(scale=0.05, size=(3, 3)) + [0.0, -0.3, 0.1]
    o2 = o + len(strip_v)
    deg_f = np.array([[o2, o2, o2 + 1], [o2 + 2, o2 + 2, o2 + 2], [o2, o2 + 1, o2 + 1]])
    verts = np.concatenate([big_v, sv, strip_v, dv])
    faces = np.concatenate([big_f, sf, strip_f, deg_f])
    return verts, faces


def _stray_vertex(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A fine sphere with one vertex pulled a metre away (a broken reconstruction)."""
    verts, faces = _noisy_sphere(rng)
    verts = verts.copy()
    verts[7] = verts[7] * 4.0 + [1.0, 0.0, 0.0]
    return verts, faces


def _coarse_beside_fine(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A fine sphere (a body) inside a coarse open shell (a garment of few big triangles)."""
    fine = trimesh.creation.icosphere(subdivisions=4, radius=0.2)
    coarse = trimesh.creation.icosphere(subdivisions=1, radius=0.3)
    cv = np.asarray(coarse.vertices) * rng.uniform(0.95, 1.05, (len(coarse.vertices), 1))
    cf = np.asarray(coarse.faces)
    cf = cf[cv[cf].mean(1)[:, 1] < 0.1]  # open: the top cut away
    verts = np.concatenate([np.asarray(fine.vertices), cv])
    return verts, np.concatenate([np.asarray(fine.faces), cf + len(fine.vertices)])


MESHES = {"noisy_sphere": _noisy_sphere, "soup": _soup, "uneven": _uneven,
          "stray_vertex": _stray_vertex, "coarse_beside_fine": _coarse_beside_fine}


def _points_for(verts: np.ndarray, faces: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Points on, near and far from the mesh."""
    on, _ = sample_surface(verts, faces, 150, rng)
    lo, hi = verts.min(0), verts.max(0)
    span = float((hi - lo).max())
    near = on + rng.normal(scale=0.01, size=on.shape)
    mid = on + rng.normal(scale=0.1 * span, size=on.shape)
    box = rng.uniform(lo - 0.3 * span, hi + 0.3 * span, (200, 3))
    far = rng.normal(size=(20, 3)) * 50 * span
    return np.concatenate([on, near, mid, box, far, verts[:20]])


# --------------------------------------------------------------------------------------------
# closest_point_on_triangles
# --------------------------------------------------------------------------------------------


def _check_against_grid(tris: list[tuple[np.ndarray, ...]], rng: np.random.Generator) -> None:
    n = 120
    for a, b, c in tris:
        scale = max(np.linalg.norm(b - a), np.linalg.norm(c - a), np.linalg.norm(c - b), 1e-3)
        step = scale / n  # every point of the triangle is within one step of a grid point
        grid = _grid_samples(a, b, c, n)
        centre = (a + b + c) / 3
        p = centre + scale * np.concatenate([rng.normal(size=(20, 3)) * 0.5,
                                              rng.normal(size=(10, 3)) * 3.0])
        closest, d2 = closest_point_on_triangles(p, a, b, c)
        assert np.isfinite(closest).all() and np.isfinite(d2).all()
        d = np.sqrt(d2)
        np.testing.assert_allclose(d, np.linalg.norm(p - closest, axis=1), rtol=0, atol=1e-12)
        dgrid = np.sqrt(((p[:, None] - grid[None]) ** 2).sum(-1)).min(1)
        assert (d <= dgrid + 1e-12).all()  # nothing on the triangle is closer
        assert (dgrid <= d + step).all()
        # the closest point lies on the triangle
        on = np.sqrt(((closest[:, None] - grid[None]) ** 2).sum(-1)).min(1)
        assert (on <= step).all()


def test_closest_point_matches_dense_sampling_on_random_triangles() -> None:
    rng = np.random.default_rng(0)
    a, b, c = _random_triangles(rng, 25)
    _check_against_grid(list(zip(a, b, c, strict=True)), rng)


def test_closest_point_matches_dense_sampling_on_degenerate_triangles() -> None:
    rng = np.random.default_rng(1)
    _check_against_grid(_degenerate_triangles(rng), rng)


def test_closest_point_matches_trimesh_and_covers_every_region() -> None:
    rng = np.random.default_rng(2)
    a, b, c = _random_triangles(rng, 4000)
    p = a + rng.normal(size=a.shape) * 2.0
    closest, d2 = closest_point_on_triangles(p, a, b, c)
    ref = trimesh.triangles.closest_point(np.stack([a, b, c], axis=1), p)
    np.testing.assert_allclose(closest, ref, rtol=0, atol=1e-9)
    np.testing.assert_allclose(d2, ((p - ref) ** 2).sum(1), rtol=1e-9, atol=1e-12)
    # every Voronoi region of Ericson's method is exercised: vertices, edges, interior
    bary = trimesh.triangles.points_to_barycentric(np.stack([a, b, c], axis=1), closest)
    zero = np.abs(bary) < 1e-9
    kinds = {int(k) for k in zero.sum(1)}
    assert kinds == {0, 1, 2}


def test_closest_point_is_accurate_on_slivers() -> None:
    """Points on 1 cm slivers (height down to 1e-6 of the edge) are at distance ~0."""
    rng = np.random.default_rng(10)
    for s in (1e-2, 1e-3, 1e-4, 1e-5, 1e-6):
        a = rng.uniform(-0.5, 0.5, (100, 3))
        d = rng.normal(size=(100, 3))
        d *= 0.01 / np.linalg.norm(d, axis=1, keepdims=True)
        e = np.cross(d, rng.normal(size=(100, 3)))
        e *= 0.01 * s / np.linalg.norm(e, axis=1, keepdims=True)
        b, c = a + d, a + 0.5 * d + e
        r = rng.random((100, 2))
        r[r.sum(1) > 1] = 1 - r[r.sum(1) > 1]
        p = a + r[:, :1] * (b - a) + r[:, 1:] * (c - a)
        closest, d2 = closest_point_on_triangles(p, a, b, c)
        assert np.sqrt(d2).max() < 1e-12
        np.testing.assert_allclose(closest, p, rtol=0, atol=1e-12)
        # and 1 mm above the sliver's plane, the distance is 1 mm
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        _, d2 = closest_point_on_triangles(p + 1e-3 * n, a, b, c)
        np.testing.assert_allclose(np.sqrt(d2), 1e-3, rtol=0, atol=1e-12)


def test_closest_point_broadcasts_and_checks_shapes() -> None:
    a, b, c = np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    p = np.array([[0.25, 0.25, 2.0], [2.0, 2.0, 0.0], [-1.0, -1.0, 0.0]])
    closest, d2 = closest_point_on_triangles(p, a, b, c)
    np.testing.assert_allclose(closest, [[0.25, 0.25, 0], [0.5, 0.5, 0], [0, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(d2, [4.0, 4.5, 2.0], atol=1e-15)
    with pytest.raises(ValueError, match="p: expected shape"):
        closest_point_on_triangles(np.zeros((2, 2)), a, b, c)
    with pytest.raises(ValueError, match="c: expected shape"):
        closest_point_on_triangles(p, a, b, np.zeros((2, 3, 3)))


# --------------------------------------------------------------------------------------------
# MeshDistance
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(MESHES))
@pytest.mark.parametrize("k", [1, 8])
def test_mesh_distance_is_exact(name: str, k: int) -> None:
    rng = np.random.default_rng(3)
    verts, faces = MESHES[name](rng)
    pts = _points_for(verts, faces, rng)
    d_ref, _, _ = _brute(pts, verts, faces)
    md = MeshDistance(verts, faces, k=k)
    q = md.query(pts, chunk=97)
    assert isinstance(q, MeshQuery)
    assert q.distance.dtype == np.float64 and q.distance.shape == (len(pts),)
    assert q.face.dtype == np.int64 and q.face.shape == (len(pts),)
    assert q.closest.shape == (len(pts), 3)
    np.testing.assert_allclose(q.distance, d_ref, rtol=0, atol=1e-12)
    assert (q.face >= 0).all()
    # the reported face and closest point agree with the distance
    np.testing.assert_allclose(np.linalg.norm(pts - q.closest, axis=1), q.distance,
                               rtol=0, atol=1e-12)
    f = faces[q.face]
    _, d2f = closest_point_on_triangles(pts, verts[f[:, 0]], verts[f[:, 1]], verts[f[:, 2]])
    np.testing.assert_allclose(np.sqrt(d2f), q.distance, rtol=0, atol=1e-12)
    _, on = closest_point_on_triangles(q.closest, verts[f[:, 0]], verts[f[:, 1]], verts[f[:, 2]])
    assert (np.sqrt(on) < 1e-12).all()
    np.testing.assert_array_equal(md(pts), q.distance)


def test_radius_classes_split_coarse_from_fine_triangles() -> None:
    verts, faces = _coarse_beside_fine(np.random.default_rng(2))
    md = MeshDistance(verts, faces)
    sizes = [len(f) for _, f, _ in md._levels]
    assert len(sizes) >= 2 and sizes[0] == 5120  # the fine sphere's faces, alone
    radii = [r for _, _, r in md._levels]
    assert radii == sorted(radii) and radii[-1] > 5 * radii[0]
    assert sum(sizes) + len(md._big) == len(faces)


def test_oversized_triangles_stay_out_of_the_tree() -> None:
    # one stray vertex makes a few metre-sized triangles; the tree's search radius must stay
    # that of the ordinary ones (else every point's ball holds most of the mesh)
    verts, faces = _stray_vertex(np.random.default_rng(5))
    md = MeshDistance(verts, faces)
    stray = np.flatnonzero((faces == 7).any(axis=1))
    assert set(md._big.tolist()) == set(stray.tolist())
    assert md.max_radius < 0.05 and len(md._small) == len(faces) - len(stray)
    plain = MeshDistance(*_noisy_sphere(np.random.default_rng(5)))
    assert len(plain._big) == 0


@pytest.mark.parametrize("name", sorted(MESHES))
def test_truncation(name: str) -> None:
    rng = np.random.default_rng(4)
    verts, faces = MESHES[name](rng)
    pts = _points_for(verts, faces, rng)
    d_ref, _, _ = _brute(pts, verts, faces)
    md = MeshDistance(verts, faces)
    for tau in np.quantile(d_ref, [0.05, 0.3, 0.6, 0.9]).tolist() + [1e-4, 1e3]:
        q = md.query(pts, max_distance=tau, chunk=256)
        np.testing.assert_allclose(q.distance, np.minimum(d_ref, tau), rtol=0, atol=1e-12)
        cut = q.face < 0
        assert (q.distance[cut] == tau).all()
        assert np.isnan(q.closest[cut]).all()
        assert (q.distance[~cut] < tau).all()
        assert np.isfinite(q.closest[~cut]).all()
        np.testing.assert_allclose(np.linalg.norm(pts[~cut] - q.closest[~cut], axis=1),
                                   q.distance[~cut], rtol=0, atol=1e-12)
        # a point clearly inside the band is never truncated
        assert not cut[d_ref < tau - 1e-9].any()
        np.testing.assert_array_equal(md(pts, max_distance=tau), q.distance)


def test_truncation_band_is_exact() -> None:
    """Dense points on both sides of the truncation distance, inside and outside a sphere:
    nothing within ``max_distance`` is skipped (the far-cell grid is conservative)."""
    rng = np.random.default_rng(8)
    m = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    verts, faces = np.asarray(m.vertices), np.asarray(m.faces)
    tau = 0.05
    u = rng.normal(size=(4000, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    radius = 0.3 + rng.choice([-1.0, 1.0], 4000) * rng.uniform(0.0, 2.5 * tau, 4000)
    pts = u * radius[:, None]
    d_ref, _, _ = _brute(pts, verts, faces)
    md = MeshDistance(verts, faces)
    for n in (200, 4000):  # a coarse grid, then a finer one
        q = md.query(pts[:n], max_distance=tau)
        np.testing.assert_allclose(q.distance, np.minimum(d_ref[:n], tau), rtol=0, atol=1e-12)
        assert ((q.face >= 0) == (d_ref[:n] < tau)).all()
    assert (d_ref < tau).mean() > 0.3 and (d_ref > tau).mean() > 0.3


def test_far_grid_is_conservative() -> None:
    """The truncation shortcut only skips points at least ``reach`` from every centroid."""
    rng = np.random.default_rng(9)
    skipped = 0
    for cells in (4096, 30000):
        c = rng.uniform(-1, 1, (50, 3)) * [1.0, 0.5, 0.2]
        grid = _FarGrid(c, 0.3, cells)
        x = rng.uniform(c.min(0) - 0.6, c.max(0) + 0.6, (100_000, 3))
        far = grid(x)
        d = cKDTree(c).query(x)[0]
        assert (d[far] >= 0.3).all()
        skipped += far.sum()
    assert skipped > 50_000  # and it does skip


def test_query_edge_cases() -> None:
    verts = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    faces = np.array([[0, 1, 2]])
    md = MeshDistance(verts, faces, k=16)  # k larger than the face count
    q = md.query(np.zeros((0, 3)))
    assert q.distance.shape == (0,) and q.face.shape == (0,) and q.closest.shape == (0, 3)
    q = md.query(np.array([[0.2, 0.2, 0.5], [5.0, 0, 0]], dtype=np.float32), max_distance=1.0)
    np.testing.assert_allclose(q.distance, [0.5, 1.0], atol=1e-7)
    np.testing.assert_array_equal(q.face, [0, -1])
    # a single degenerate face is a segment
    md = MeshDistance(np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]]), np.array([[0, 1, 2]]))
    np.testing.assert_allclose(md(np.array([[1.5, 1.0, 0], [3.0, 0, 0]])), [1.0, 1.0], atol=1e-15)


def test_mesh_validation() -> None:
    verts = np.zeros((4, 3))
    faces = np.array([[0, 1, 2], [1, 2, 3]])
    with pytest.raises(ValueError, match="verts: expected shape"):
        MeshDistance(np.zeros((4, 2)), faces)
    with pytest.raises(ValueError, match="faces: expected shape"):
        MeshDistance(verts, np.zeros((2, 4), dtype=int))
    with pytest.raises(ValueError, match="faces: expected at least one face"):
        MeshDistance(verts, np.zeros((0, 3), dtype=int))
    with pytest.raises(ValueError, match="faces: expected integer"):
        MeshDistance(verts, faces.astype(float))
    with pytest.raises(ValueError, match=r"faces: expected indices in \[0, 4\)"):
        MeshDistance(verts, faces + 1)
    with pytest.raises(ValueError, match=r"faces: expected indices in \[0, 4\)"):
        MeshDistance(verts, faces - 1)
    for bad in (np.nan, np.inf):
        v = verts.copy()
        v[2, 1] = bad
        with pytest.raises(ValueError, match="verts: expected finite"):
            MeshDistance(v, faces)
    with pytest.raises(ValueError, match="k: expected"):
        MeshDistance(verts, faces, k=0)


def test_query_validation() -> None:
    md = MeshDistance(np.eye(3), np.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="points: expected shape"):
        md.query(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="points: expected shape"):
        md(np.zeros(3))
    with pytest.raises(ValueError, match="points: expected finite"):
        md.query(np.array([[0.0, np.nan, 0.0]]))
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="max_distance"):
            md.query(np.zeros((1, 3)), max_distance=bad)
    with pytest.raises(ValueError, match="chunk"):
        md.query(np.zeros((1, 3)), chunk=0)


# --------------------------------------------------------------------------------------------
# sample_surface
# --------------------------------------------------------------------------------------------


def test_samples_lie_on_the_mesh() -> None:
    rng = np.random.default_rng(5)
    for make in MESHES.values():
        verts, faces = make(rng)
        pts, face = sample_surface(verts, faces, 2000, rng)
        assert pts.shape == (2000, 3) and face.shape == (2000,) and face.dtype == np.int64
        q = MeshDistance(verts, faces).query(pts)
        assert (q.distance < 1e-12).all()
        f = faces[face]
        _, d2 = closest_point_on_triangles(pts, verts[f[:, 0]], verts[f[:, 1]], verts[f[:, 2]])
        assert (np.sqrt(d2) < 1e-12).all()


def test_samples_are_area_weighted_and_uniform() -> None:
    # two triangles of areas 3 : 1 (and a zero-area one that must never be drawn)
    verts = np.array([[0.0, 0, 0], [3, 0, 0], [0, 2, 0], [5, 0, 1], [6, 0, 1], [5, 2, 1],
                      [9, 9, 9]])
    faces = np.array([[0, 1, 2], [6, 6, 6], [3, 4, 5]])
    rng = np.random.default_rng(6)
    n = 40000
    pts, face = sample_surface(verts, faces, n, rng)
    assert not (face == 1).any()
    frac = np.mean(face == 0)
    assert abs(frac - 0.75) < 0.01  # 4.6 standard deviations
    # uniform within a triangle: the mean is the centroid
    for f in (0, 2):
        mean = pts[face == f].mean(0)
        np.testing.assert_allclose(mean, verts[faces[f]].mean(0), atol=0.03)
    assert sample_surface(verts, faces, 0, rng)[0].shape == (0, 3)


def test_sample_surface_validation() -> None:
    rng = np.random.default_rng(7)
    verts = np.eye(3)
    faces = np.array([[0, 1, 2]])
    with pytest.raises(ValueError, match="n: expected"):
        sample_surface(verts, faces, -1, rng)
    with pytest.raises(ValueError, match="positive area"):
        sample_surface(verts, np.array([[0, 0, 1]]), 10, rng)
    with pytest.raises(ValueError, match="faces: expected indices"):
        sample_surface(verts, np.array([[0, 1, 3]]), 10, rng)
