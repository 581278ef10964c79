"""Marching cubes, Laplacian smoothing and mirroring (clothwild.recon.mesh)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh
from skimage.measure import marching_cubes

from clothwild.recon.grid import GridSpec, dense_field, narrow_band_field
from clothwild.recon.mesh import (
    concat_meshes,
    extract_mesh,
    laplacian_smooth,
    laplacian_smooth_naive,
    mirror_x,
    umbrella_operator,
)

ANISO = ((-0.45, -0.6, -0.3), (0.5, 0.55, 0.28))
CENTER = (0.02, -0.01, 0.03)


def shell(center=CENTER, radius=0.3):
    c = torch.tensor(center)

    def f(p: torch.Tensor) -> torch.Tensor:
        return torch.clamp(torch.abs(torch.linalg.norm(p - c, dim=1) - radius), max=0.1)

    return f


def _signed_volume(v: np.ndarray, f: np.ndarray) -> float:
    return float(np.einsum("ij,ij->", v[f[:, 0]], np.cross(v[f[:, 1]], v[f[:, 2]]))) / 6.0


@pytest.fixture(scope="module")
def shell_mesh():
    g = GridSpec((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5), 48)
    vol = dense_field(shell(radius=0.25), g)
    return extract_mesh(vol, g, 0.003)


@pytest.fixture(scope="module")
def open_mesh():
    """A sphere shell cut by the box: open boundaries, so an origin-dependent 'volume'."""
    g = GridSpec(*ANISO, 40)  # z in [-0.3, 0.28]: the sphere pokes out at both ends
    vol = dense_field(shell(radius=0.3), g)
    verts, faces = extract_mesh(vol, g, 0.004)
    assert not trimesh.Trimesh(verts, faces, process=False).is_watertight
    return verts, faces


# --------------------------------------------------------------------------------------------
# marching cubes


def test_extract_mesh_recovers_the_sphere():
    g = GridSpec(*ANISO, 64)
    r, iso = 0.24, 0.003
    vol = dense_field(shell(radius=r), g)
    verts, faces = extract_mesh(vol, g, iso)
    assert verts.dtype == np.float64 and faces.dtype == np.int64
    assert len(faces) > 1000 and faces.shape[1] == 3
    d = np.linalg.norm(verts - np.array(CENTER), axis=1)
    tol = iso + float(g.spacing.max())
    assert np.all(np.abs(d - r) <= tol)
    # both sheets of the thin shell are there
    assert (d < r).any() and (d > r).any()
    # faces reversed: the shell's material has positive volume (outward normals)
    assert _signed_volume(verts, faces) > 0


def test_extract_mesh_is_the_release_pipeline():
    g = GridSpec(*ANISO, 32)
    vol = dense_field(shell(radius=0.25), g)
    iso = 0.005
    verts, faces = extract_mesh(vol, g, iso)
    v, f, _, _ = marching_cubes(-100 * vol, -100 * iso, method="lewiner")
    mesh = trimesh.Trimesh(np.float64(v), f[:, ::-1])  # process=True, as the release
    mesh.vertices /= 32
    mesh.vertices *= np.array(g.b_max) - np.array(g.b_min)
    mesh.vertices += np.array(g.b_min)
    np.testing.assert_array_equal(faces, mesh.faces)
    np.testing.assert_allclose(verts, mesh.vertices, rtol=0, atol=1e-12)


def test_extract_mesh_merges_coincident_vertices_like_trimesh():
    vol = np.full((6, 6, 6), 0.1, np.float32)
    vol[2:4, 2:4, 2:4] = 0.0
    vol[2, 2, 2] = 0.003  # on the level: marching cubes puts several vertices there
    g = GridSpec((0, 0, 0), (1, 1, 1), 6)
    raw_v, raw_f = extract_mesh(vol, g, 0.003, merge=False)
    verts, faces = extract_mesh(vol, g, 0.003)
    v, f, _, _ = marching_cubes(-100 * vol, -100 * 0.003, method="lewiner")
    mesh = trimesh.Trimesh(np.float64(v), f[:, ::-1])  # the release: merged, as process=True
    tf = np.asarray(mesh.faces)
    empty = (tf[:, 0] == tf[:, 1]) | (tf[:, 1] == tf[:, 2]) | (tf[:, 0] == tf[:, 2])
    assert empty.any() and len(verts) < len(raw_v)
    # ours: trimesh's merge, then without the faces it left with a repeated vertex
    np.testing.assert_array_equal(verts[faces], np.asarray(mesh.vertices)[tf[~empty]] / 6)
    assert len(faces) == len(raw_f) - empty.sum()
    # trimesh's Laplacian on the kept faces pulls the merged vertex towards the origin; on
    # ours every vertex stays within a grid spacing (1/6) of where it was
    kept = laplacian_smooth_naive(np.asarray(mesh.vertices) / 6, tf, volume_constraint=False)
    assert np.abs(kept - np.asarray(mesh.vertices) / 6).max() > 0.2
    ours = laplacian_smooth(verts, faces, volume_constraint=False)
    assert np.abs(ours - verts).max() < 1 / 6


def test_extract_mesh_on_the_narrow_band_volume():
    g = GridSpec(*ANISO, 48)
    fn, iso = shell(radius=0.27), 0.003
    v1, f1 = extract_mesh(dense_field(fn, g), g, iso)
    v2, f2 = extract_mesh(narrow_band_field(fn, g, iso).volume, g, iso)
    np.testing.assert_array_equal(f1, f2)
    np.testing.assert_allclose(v1, v2, rtol=0, atol=1e-5 * float(g.spacing.min()))


def test_extract_mesh_empty_volume():
    g = GridSpec(*ANISO, 16)
    for value in (0.1, 0.0):  # all outside, all inside
        verts, faces = extract_mesh(np.full(g.shape, value, np.float32), g, 0.003)
        assert verts.shape == (0, 3) and faces.shape == (0, 3)
        assert verts.dtype == np.float64 and faces.dtype == np.int64


def test_extract_mesh_checks_input():
    g = GridSpec(*ANISO, 16)
    with pytest.raises(ValueError, match=r"\(16, 16, 16\)"):
        extract_mesh(np.zeros((16, 16, 15)), g, 0.003)
    with pytest.raises(ValueError, match="iso: expected a finite float, got nan"):
        extract_mesh(np.zeros(g.shape), g, float("nan"))
    holed = np.ones(g.shape)
    holed[4:8, 4:8, 4:8] = 0.0  # an inside block: a closed surface around it
    assert len(extract_mesh(holed, g, 0.003)[1])
    holed[6, 6, 6] = np.nan  # marching cubes meshed around a NaN without a word
    with pytest.raises(ValueError, match="volume: expected distances, got 1 NaN"):
        extract_mesh(holed, g, 0.003)


# --------------------------------------------------------------------------------------------
# mirror / concat


def test_mirror_keeps_orientation(shell_mesh):
    verts, faces = shell_mesh
    mv, mf = mirror_x(verts, faces)
    np.testing.assert_array_equal(mv[:, 0], -verts[:, 0])
    np.testing.assert_array_equal(mv[:, 1:], verts[:, 1:])
    np.testing.assert_array_equal(mf, faces[:, ::-1])
    vol, mvol = _signed_volume(verts, faces), _signed_volume(mv, mf)
    assert vol > 0 and mvol == pytest.approx(vol, rel=1e-9)
    # normals mirror with the points: outward stays outward
    n = np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]])
    mn = np.cross(mv[mf[:, 1]] - mv[mf[:, 0]], mv[mf[:, 2]] - mv[mf[:, 0]])
    np.testing.assert_allclose(mn, n * np.array([-1.0, 1.0, 1.0]), atol=1e-15)


def test_concat_meshes(shell_mesh):
    verts, faces = shell_mesh
    mv, mf = mirror_x(verts, faces)
    cv, cf = concat_meshes([(verts, faces), (mv, mf)])
    assert len(cv) == 2 * len(verts) and len(cf) == 2 * len(faces)
    np.testing.assert_array_equal(cf[len(faces):], mf + len(verts))
    np.testing.assert_array_equal(cv[len(verts):], mv)
    ev, ef = concat_meshes([])
    assert ev.shape == (0, 3) and ef.shape == (0, 3)


def test_mesh_input_is_checked():
    with pytest.raises(ValueError, match=r"\(V, 3\)"):
        mirror_x(np.zeros((4, 2)), np.zeros((1, 3), int))
    with pytest.raises(ValueError, match=r"\[0, 4\)"):
        laplacian_smooth(np.zeros((4, 3)), np.array([[0, 1, 4]]))
    with pytest.raises(ValueError, match="iterations: expected an int >= 0, got -1"):
        laplacian_smooth(np.zeros((4, 3)), np.array([[0, 1, 2]]), iterations=-1)


# --------------------------------------------------------------------------------------------
# smoothing == trimesh


@pytest.mark.parametrize("mesh_name", ["shell_mesh", "open_mesh"])
@pytest.mark.parametrize(
    "kwargs",
    [dict(), dict(lamb=0.3, iterations=4), dict(volume_constraint=False)],
    ids=["release", "lamb0.3x4", "no_volume"],
)
def test_laplacian_smooth_equals_trimesh(mesh_name, kwargs, request):
    verts, faces = request.getfixturevalue(mesh_name)
    assert umbrella_operator(len(verts), faces)[1]  # marching cubes: the fast path
    got = laplacian_smooth(verts, faces, **kwargs)
    want = laplacian_smooth_naive(verts, faces, **kwargs)
    assert not np.isnan(want).any()
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    assert np.abs(got - verts).max() > 1e-4  # it did smooth


def test_laplacian_smooth_irregular_mesh_equals_trimesh():
    """Isolated vertex (row 0 of L empty) and a repeated directed edge: the per-step path."""
    rng = np.random.default_rng(3)
    box = trimesh.creation.box()
    verts = np.concatenate([[[0.3, -0.2, 0.1]], box.vertices + rng.normal(0, 0.05, (8, 3))])
    faces = np.asarray(box.faces) + 1
    faces = np.concatenate([faces, faces[:1]])  # one face twice
    op, stochastic = umbrella_operator(len(verts), faces)
    assert not stochastic
    mesh = trimesh.Trimesh(verts, faces, process=False)
    with np.errstate(divide="ignore"):  # trimesh divides the empty row by zero
        ref = trimesh.smoothing.laplacian_calculation(mesh).toarray()
    np.testing.assert_allclose(op.toarray(), ref, atol=1e-15)
    got = laplacian_smooth(verts, faces)
    want = laplacian_smooth_naive(verts, faces)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)


def test_laplacian_smooth_degenerate_cases():
    flat = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    tris = np.array([[0, 1, 2], [1, 3, 2]])
    assert np.isnan(laplacian_smooth(flat, tris)).all()  # zero volume: trimesh gives NaN too
    assert np.isnan(laplacian_smooth_naive(flat, tris)).all()
    np.testing.assert_array_equal(laplacian_smooth(flat, tris, nan_fallback=True), flat)
    np.testing.assert_array_equal(laplacian_smooth(flat, np.zeros((0, 3), int)), flat)
    np.testing.assert_array_equal(laplacian_smooth(flat, tris, iterations=0), flat)
