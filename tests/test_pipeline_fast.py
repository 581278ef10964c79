"""The mesh pipeline's shortcuts against the plain paths they replace.

Marching cubes on the cells near inside points == marching cubes on the whole volume (same
vertices, faces and order); the one-sort smoothing step == the general construction; a
reused smoothing operator == a fresh one; the blocked volume sums and torch's CSR product ==
the one-shot numpy / scipy versions to rounding; the KD-tree settings and the numpy reposing
== the previous ones. Small synthetic inputs only.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
import torch
from scipy.ndimage import binary_dilation
from scipy.spatial import cKDTree

from clothwild.body.anny import AnnyBody
from clothwild.body.model import BodyShape
from clothwild.body.smpl import SMPLBody
from clothwild.recon import mesh as M
from clothwild.recon.grid import GridSpec, dense_field, narrow_band_field
from clothwild.recon.pose import nearest_body_vertices, pose_garment, repose_points

ANISO = ((-0.45, -0.6, -0.3), (0.5, 0.55, 0.28))


def _shell(center, radius):
    c = torch.tensor(center)

    def f(p: torch.Tensor) -> torch.Tensor:
        return torch.clamp(torch.abs(torch.linalg.norm(p - c, dim=1) - radius), max=0.1)

    return f


def _slab(axis: int, at: float):
    def f(p: torch.Tensor) -> torch.Tensor:
        return torch.clamp(torch.abs(p[:, axis] - at), max=0.1)

    return f


def _assert_same_mesh(a, b) -> None:
    assert a[0].dtype == b[0].dtype and a[1].dtype == b[1].dtype
    np.testing.assert_array_equal(a[1], b[1])
    np.testing.assert_array_equal(a[0], b[0])


# --------------------------------------------------------------------------------------------
# marching cubes: cells near inside points == the whole volume


@pytest.mark.parametrize(
    "name, fn, iso",
    [
        ("shell", _shell((0.02, -0.01, 0.03), 0.2), 0.004),
        ("shell_cut_by_the_box", _shell((0.0, 0.0, 0.0), 0.3), 0.004),  # touches every face
        ("shell_in_a_corner", _shell((-0.4, 0.5, 0.25), 0.12), 0.006),  # low and high borders
        ("slab_x", _slab(0, 0.1), 0.03),  # a slab spans two axes from border to border
        ("slab_z_at_the_low_border", _slab(2, -0.29), 0.03),
        ("slab_y_at_the_high_border", _slab(1, 0.53), 0.03),
    ],
)
@pytest.mark.parametrize("res", [24, 37])
def test_cropped_marching_cubes_equals_the_full_volume(name, fn, iso, res):
    g = GridSpec(*ANISO, res)  # anisotropic voxels
    vol = dense_field(fn, g)
    for merge in (True, False):
        full = M.extract_mesh(vol, g, iso, merge=merge, crop=False)
        assert len(full[1]) > 0
        _assert_same_mesh(M.extract_mesh(vol, g, iso, merge=merge), full)
    nb = narrow_band_field(fn, g, iso).volume  # the pipeline's volume: fill values outside
    _assert_same_mesh(M.extract_mesh(nb, g, iso), M.extract_mesh(nb, g, iso, crop=False))


def test_cropped_marching_cubes_on_hard_volumes():
    """Noise (every Lewiner case, centre vertices), values on the level, blobs, tiny grids."""
    rng = np.random.default_rng(0)
    iso = 0.003
    on_level = np.array([0.0, iso, np.nextafter(np.float32(iso), 0), 0.002], np.float32)
    for trial in range(90):
        r = int(rng.integers(2, 14))
        g = GridSpec((0, 0, 0), (1, 1, 1), r)
        kind = trial % 3
        if kind == 0:
            vol = rng.uniform(0, 0.006, (r, r, r)).astype(np.float32)
        else:
            vol = np.full((r, r, r), 0.01, np.float32)
            for _ in range(int(rng.integers(1, 4))):
                lo = rng.integers(0, r, 3)
                width = rng.integers(1, 5, 3)
                box = tuple(slice(int(a), int(a + w)) for a, w in zip(lo, width, strict=True))
                vals = rng.uniform(0, 0.006, vol[box].shape) if kind == 1 else rng.choice(
                    on_level, vol[box].shape)
                vol[box] = vals
        for merge in (True, False):
            _assert_same_mesh(M.extract_mesh(vol, g, iso, merge=merge),
                              M.extract_mesh(vol, g, iso, merge=merge, crop=False))


def test_dilate_is_a_3x3x3_binary_dilation():
    rng = np.random.default_rng(1)
    for shape in [(1, 4, 6), (2, 2, 2), (5, 1, 3), (9, 11, 7)]:
        m = rng.random(shape) < 0.1
        want = binary_dilation(m, structure=np.ones((3, 3, 3), bool))
        np.testing.assert_array_equal(M._dilate(m), want)


def test_merge_close_vertices_near_test_unchanged():
    """The per-axis max written without ``max(axis=1)`` picks the same candidates."""
    rng = np.random.default_rng(2)
    base = rng.integers(0, 5, (300, 3)).astype(np.float64)
    offs = rng.choice([0.0, 1e-9, -1e-9, 5e-7, 2e-6, 0.3], (300, 3))
    v = base + offs
    f = rng.integers(0, len(v), (200, 3))
    bad = v.copy()
    bad[::7] = np.nan  # (NaN fails the near test either way; it is refused since)
    with pytest.raises(ValueError, match="verts: expected finite coordinates"):
        M.merge_close_vertices(bad, f)
    near_ref = np.abs(v - np.round(v)).max(axis=1) <= 1e-6
    keep_ref = np.zeros(len(v), bool)
    keep_ref[f.reshape(-1)] = True
    got_v, got_f = M.merge_close_vertices(v, f)
    # the reference: merge by hand with the old candidate test
    cand = np.flatnonzero(near_ref & keep_ref)
    q = np.round(v[cand] * 1e8).astype(np.int64)
    _, first, inverse = np.unique(q, axis=0, return_index=True, return_inverse=True)
    owner = cand[first][inverse.reshape(-1)]
    keep, target = keep_ref.copy(), np.arange(len(v))
    keep[cand[owner != cand]] = False
    target[cand] = owner
    np.testing.assert_array_equal(got_v, v[keep])
    np.testing.assert_array_equal(got_f, (np.cumsum(keep) - 1)[target][f])


# --------------------------------------------------------------------------------------------
# smoothing


@pytest.fixture(scope="module")
def mc_mesh():
    g = GridSpec(*ANISO, 40)
    return M.extract_mesh(dense_field(_shell((0.0, 0.0, 0.0), 0.3), g), g, 0.004)  # open


def _same_csr(a: sp.csr_matrix, b: sp.csr_matrix) -> None:
    for k in ("indptr", "indices", "data"):
        assert getattr(a, k).dtype == getattr(b, k).dtype, k
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k))


@pytest.mark.parametrize("lamb", [0.5, 0.3, 1.0])
def test_one_sort_step_equals_the_general_construction(mc_mesh, lamb):
    verts, faces = mc_mesh
    fast = M._step_without_repeats(len(verts) + 2, faces, lamb)  # + 2 isolated vertices
    assert fast is not None
    general = M._umbrella_general(len(verts) + 2, faces, lamb)
    _same_csr(fast[0], general[0])
    assert fast[1] == general[1] is False  # isolated vertices: not stochastic
    fast, general = M._step_without_repeats(len(verts), faces, lamb), M._umbrella_general(
        len(verts), faces, lamb)
    _same_csr(fast[0], general[0])
    assert fast[1] == general[1] is True
    # the wide-key path (V^2 >= 2^32) builds the same matrix
    big = 70_000
    wide = M._step_without_repeats(big, faces + big - len(verts), lamb)
    _same_csr(wide[0], M._umbrella_general(big, faces + big - len(verts), lamb)[0])


def test_one_sort_step_declines_repeated_edges():
    faces = np.array([[0, 1, 2], [0, 1, 3], [2, 3, 4]])  # (0, 1) twice
    assert M._step_without_repeats(5, faces, 0.5) is None
    assert M._step_without_repeats(5, np.array([[0, 0, 1], [1, 2, 3]]), 0.5) is None  # loop
    op, stochastic = M.umbrella_operator(5, faces, 0.5)
    _same_csr(op, M._umbrella_general(5, faces, 0.5)[0])
    assert not stochastic
    # out of range: no wrapped keys, an error naming the range (it was scipy's or numpy's)
    for bad, msg in (([[0, 1, 70_000]], r"faces: expected indices in \[0, 65535\), got "
                                        r"\[0, 70000\]"),
                     ([[0, -1, 2]], r"faces: expected indices in \[0, 65535\), got \[-1, 2\]")):
        assert M._step_without_repeats(65_535, np.array(bad), 0.5) is None
        with pytest.raises(ValueError, match=msg):
            M.umbrella_operator(65_535, np.array(bad), 0.5)


def _volume_centroid_plain(verts, faces_t):
    """The one-shot formula (the previous implementation)."""
    o = M._mass_origin(verts, faces_t.T)
    vt = np.ascontiguousarray(verts.T)
    p = [[vt[c][f] - o[c] for f in faces_t] for c in range(3)]
    e1 = [p[c][1] - p[c][0] for c in range(3)]
    e2 = [p[c][2] - p[c][1] for c in range(3)]
    n = [e1[(c + 1) % 3] * e2[(c + 2) % 3] - e1[(c + 2) % 3] * e2[(c + 1) % 3] for c in range(3)]
    moment = np.empty(3)
    for c in range(3):
        a, b, d = p[c]
        s = a + b + d
        if c == 0:
            vol = float(n[0] @ s) / 6.0
        moment[c] = n[c] @ (a * a + b * b + a * b + d * s)
    return vol, moment / 24.0 / vol + o


def _signed_volume_plain(verts, faces_t):
    ox = M._mass_origin(verts, faces_t.T)[0]
    x, y, z = np.ascontiguousarray(verts.T)
    f0, f1, f2 = faces_t
    nx = (y[f1] - y[f0]) * (z[f2] - z[f1]) - (z[f1] - z[f0]) * (y[f2] - y[f1])
    return float(nx @ (x[f0] + x[f1] + x[f2] - 3.0 * ox)) / 6.0


@pytest.mark.parametrize("block", [7, 64, 4096])
def test_blocked_volume_sums_equal_the_one_shot_formula(mc_mesh, block, monkeypatch):
    verts, faces = mc_mesh
    monkeypatch.setattr(M, "_FACE_BLOCK", block)
    ft = np.ascontiguousarray(faces.T, dtype=np.intp)
    shifted = verts * 1.7 + np.array([0.3, -2.0, 5.0])
    for v in (verts, shifted):
        vol, centre = M._volume_centroid(v, ft)
        ref_vol, ref_centre = _volume_centroid_plain(v, ft)
        assert vol == pytest.approx(ref_vol, rel=1e-12, abs=0)
        np.testing.assert_allclose(centre, ref_centre, rtol=0, atol=1e-12)
        assert M._signed_volume(v, ft) == pytest.approx(_signed_volume_plain(v, ft), rel=1e-12)


def test_torch_product_equals_scipy(mc_mesh):
    verts, faces = mc_mesh
    op = M.SmoothingOperator(len(verts), faces)
    x = verts.copy()
    for _ in range(10):
        x = op.step @ x
    got = op.apply(verts, 10)
    np.testing.assert_allclose(got, x, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(op.apply(verts, 10), got)  # deterministic
    zero = op.apply(verts, 0)
    assert zero is not verts and not np.shares_memory(zero, verts)
    np.testing.assert_array_equal(zero, verts)


def test_reused_operator_equals_a_fresh_one(mc_mesh):
    verts, faces = mc_mesh
    faces = faces.copy()
    M._OPERATORS.clear()
    fresh = M.laplacian_smooth(verts, faces)
    op = M._OPERATORS[-1][1]
    moved = verts * 1.1 + 0.05
    again = M.laplacian_smooth(moved, faces)  # reuses the operator built above
    assert M._OPERATORS[-1][1] is op and len(M._OPERATORS) == 1
    np.testing.assert_array_equal(fresh, M.laplacian_smooth(verts, faces))
    M._OPERATORS.clear()
    np.testing.assert_array_equal(again, M.laplacian_smooth(moved, faces))  # built anew
    np.testing.assert_array_equal(again, M.laplacian_smooth(moved, faces, operator=op))
    # the same array edited in place is not mistaken for the old mesh
    faces[:, [0, 1]] = faces[:, [1, 0]]
    flipped = M.laplacian_smooth(verts, faces)
    assert M._OPERATORS[-1][1] is not op
    M._OPERATORS.clear()
    np.testing.assert_array_equal(flipped, M.laplacian_smooth(verts, faces.copy()))
    with pytest.raises(ValueError, match="operator"):
        M.laplacian_smooth(verts[:-1], faces[faces.max(1) < len(verts) - 1], operator=op)
    # the cache holds a few entries only, and only while their faces live
    for _ in range(5):
        M.laplacian_smooth(verts, faces.copy())
    assert len(M._OPERATORS) <= M._OPERATORS_KEPT


def test_smoothing_matches_the_scipy_path(mc_mesh):
    """laplacian_smooth against the same algorithm written with scipy and the plain sums."""
    verts, faces = mc_mesh
    step, stochastic = M._umbrella_general(len(verts), faces, 0.5)
    assert stochastic
    ft = np.ascontiguousarray(faces.T, dtype=np.intp)
    vol_ini, centre = _volume_centroid_plain(verts, ft)
    v = verts
    for _ in range(10):
        v = step @ v
    scale = (vol_ini / _signed_volume_plain(v, ft)) ** (1.0 / 3.0)
    want = (v - centre) * scale + centre
    np.testing.assert_allclose(M.laplacian_smooth(verts, faces), want, rtol=0, atol=1e-13)


# --------------------------------------------------------------------------------------------
# posing


def _repose_plain(points, corr, tc, oc, tt, ot):
    """The previous torch implementation of repose_points."""
    uniq, inv = torch.unique(corr, return_inverse=True)
    Tc, Tt = tc[uniq].double(), tt[uniq].double()
    Mt = Tt @ torch.linalg.inv(Tc)
    d = torch.zeros(len(uniq), 3, dtype=torch.float64)
    if ot is not None:
        d = d + ot[uniq].double()
    if oc is not None:
        d = d - oc[uniq].double()
    b = (Tt[:, :3, :3] @ d[..., None])[..., 0] + Mt[:, :3, 3]
    out = (Mt[:, :3, :3][inv] @ points.double()[..., None])[..., 0] + b[inv]
    return out.to(points.dtype)


def _around(verts: np.ndarray, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(verts.min(0) - 0.05, verts.max(0) + 0.05, (n, 3))


@pytest.mark.parametrize("kind", ["tpose", "astar"])
def test_reposing_equals_the_previous_path(smpl_body: SMPLBody, kind: str) -> None:
    shape = BodyShape("neutral", tuple(np.random.default_rng(7).normal(0, 1, 10)))
    can = smpl_body.canonical(shape, kind)  # type: ignore[arg-type]
    target = smpl_body.pose(shape, torch.from_numpy(
        np.random.default_rng(8).normal(0, 0.4, (1, 72))).float())
    pts = _around(can.verts.numpy(), 3000, 9)
    corr = nearest_body_vertices(pts, can)
    args = (can.vertex_transforms, can.pose_offsets, target.vertex_transforms[0],
            None if target.pose_offsets is None else target.pose_offsets[0])
    want = _repose_plain(torch.from_numpy(pts), torch.from_numpy(corr), *args)
    np.testing.assert_allclose(pose_garment(pts, can, target, corr), want.numpy(), rtol=0,
                               atol=1e-12)
    got32 = repose_points(torch.from_numpy(pts).float(), torch.from_numpy(corr), *args)
    assert got32.dtype == torch.float32
    np.testing.assert_allclose(got32.numpy(), _repose_plain(
        torch.from_numpy(pts).float(), torch.from_numpy(corr), *args).numpy(), atol=1e-6)
    assert pose_garment(np.zeros((0, 3)), can, target).shape == (0, 3)


def test_tree_settings_find_the_same_vertices(anny_body: AnnyBody) -> None:
    can = anny_body.canonical(BodyShape("female"), "tpose")
    surf = can.verts.double().numpy()[can.surface_index]
    pts = np.concatenate([_around(surf, 4000, 10), surf + 1e-4])
    _, i = cKDTree(surf).query(pts, k=1)  # scipy's default tree
    np.testing.assert_array_equal(nearest_body_vertices(pts, can), can.surface_index[i])
    np.testing.assert_array_equal(nearest_body_vertices(pts, can, workers=1),
                                  can.surface_index[i])


def test_recon_config_refuses_what_it_cannot_run(capsys):
    """Each bad setting fails where it is made, naming the field (``resolution=0`` ran at
    the default 128, ``field="bogus"`` as the narrow band, the others deep in a run)."""
    from clothwild import cli
    from clothwild.recon.pipeline import MAX_RESOLUTION, MIN_RESOLUTION, ReconConfig

    for bad in ({"resolution": 0}, {"resolution": 2}, {"resolution": 32.0},
                {"resolution": MAX_RESOLUTION + 1}, {"resolution": 100_000},
                {"field": "bogus"}, {"precision": "fp16"}, {"lipschitz": float("nan")},
                {"lipschitz": 0.0}, {"lipschitz_retries": -3}, {"workers": 0},
                {"smooth": "yes"}):
        name = next(iter(bad))
        with pytest.raises(ValueError, match=f"ReconConfig.{name}: expected"):
            ReconConfig(**bad)
    ReconConfig(resolution=MIN_RESOLUTION, lipschitz=0.5, workers=1, lipschitz_retries=0)
    # the CLI's --resolution type holds the same bound
    with pytest.raises(SystemExit, match="^2$"):  # argparse's usage error
        cli._build_parser().parse_args(["reconstruct-params", "p.json", "-o", "o",
                                       "--resolution", str(MIN_RESOLUTION - 1)])
    assert "argument --resolution: expected a grid resolution" in capsys.readouterr().err
    with pytest.raises(SystemExit, match="^2$"):  # it allocated 7 PiB before failing
        cli._build_parser().parse_args(["reconstruct-params", "p.json", "-o", "o",
                                       "--resolution", str(MAX_RESOLUTION + 1)])
    assert "expected a grid resolution from 8 to 512, got 513" in capsys.readouterr().err
    args = cli._build_parser().parse_args(["reconstruct-params", "p.json", "-o", "o",
                                          "--resolution", str(MIN_RESOLUTION)])
    assert args.resolution == MIN_RESOLUTION
