"""Grid, dense field and the exact narrow band (clothwild.recon.grid)."""

from __future__ import annotations

import logging

import numpy as np
import pytest
import torch
from skimage.measure import marching_cubes

from clothwild.recon import grid as G
from clothwild.recon.grid import (
    GridSpec,
    dense_field,
    mc_inside,
    mc_level,
    narrow_band_field,
    outside_value,
    region_field,
    region_for_box,
    region_mask,
)

D_MAX = 0.1

# --------------------------------------------------------------------------------------------
# analytic unsigned distance fields, (N, 3) float32 -> (N,) float32, truncated at D_MAX


def shell(center=(0.02, -0.01, 0.03), radius=0.3, gain=1.0):
    """``| |p - c| - r |``: unsigned distance to a sphere."""
    c = torch.tensor(center)

    def f(p: torch.Tensor) -> torch.Tensor:
        return torch.clamp(gain * torch.abs(torch.linalg.norm(p - c, dim=1) - radius), max=D_MAX)

    return f


def hemisphere(center=(0.0, 0.05, 0.0), radius=0.35):
    """Unsigned distance to the open upper hemisphere ``|p - c| = r, z >= c_z``."""
    c = torch.tensor(center)

    def f(p: torch.Tensor) -> torch.Tensor:
        q = p - c
        up = torch.abs(torch.linalg.norm(q, dim=1) - radius)
        rim = torch.sqrt((torch.linalg.norm(q[:, :2], dim=1) - radius) ** 2 + q[:, 2] ** 2)
        return torch.clamp(torch.where(q[:, 2] >= 0, up, rim), max=D_MAX)

    return f


def slab_sphere(t, center=(0.01, 0.02, -0.02), radius=0.33):
    """``clamp(|d| - t, 0, d_max)``, ``d`` the signed distance to a sphere: a thin slab."""
    c = torch.tensor(center)

    def f(p: torch.Tensor) -> torch.Tensor:
        d = torch.linalg.norm(p - c, dim=1) - radius
        return torch.clamp(torch.abs(d) - t, min=0.0, max=D_MAX)

    return f


def slab_cylinder(t, radius=0.15, half_height=0.35):
    """A slab around an open cylinder sheet (axis y), like a sleeve or a trouser leg."""

    def f(p: torch.Tensor) -> torch.Tensor:
        rho = torch.sqrt(p[:, 0] ** 2 + p[:, 2] ** 2)
        dy = torch.clamp(torch.abs(p[:, 1]) - half_height, min=0.0)
        d = torch.sqrt((rho - radius) ** 2 + dy**2)
        return torch.clamp(d - t, min=0.0, max=D_MAX)

    return f


CUBE = ((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5))
ANISO = ((-0.45, -0.6, -0.3), (0.5, 0.55, 0.28))


def _mc(volume: np.ndarray, iso: float):
    try:
        v, f, _, _ = marching_cubes(-100 * volume.astype(np.float32), mc_level(iso),
                                    method="lewiner")
    except (RuntimeError, ValueError):
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return v, f


def _assert_same_mesh(dense: np.ndarray, nb: G.NarrowBandResult, iso: float) -> int:
    v1, f1 = _mc(dense, iso)
    v2, f2 = _mc(nb.volume, iso)
    assert np.array_equal(f1, f2), "faces differ"
    assert v1.shape == v2.shape
    if len(v1):
        # in index units, i.e. relative to the grid spacing
        assert np.abs(v1 - v2).max() <= 1e-5
    return len(f1)


def _assert_valid_volume(dense: np.ndarray, nb: G.NarrowBandResult, iso: float) -> None:
    m = nb.evaluated_mask
    assert np.array_equal(nb.volume[m], dense[m]), "evaluated points must be exact"
    assert not mc_inside(nb.volume[~m], iso).any(), "unevaluated points must be outside"
    assert not mc_inside(dense[~m], iso).any(), "a skipped point was really inside"
    assert np.all(dense[~m] >= nb.volume[~m] - 1e-6), "fill must bound f from below"
    assert nb.evaluated >= int(m.sum())
    assert nb.fraction == pytest.approx(nb.evaluated / dense.size)


# --------------------------------------------------------------------------------------------
# GridSpec


def test_grid_points_follow_the_release_convention():
    g = GridSpec((-0.4, -0.7, 0.1), (0.6, 0.5, 0.3), 5)
    h = (np.array(g.b_max) - np.array(g.b_min)) / 5
    np.testing.assert_array_equal(g.spacing, h)
    # the release: np.mgrid indices, scaled by length / res and shifted by b_min (float64)
    idx = np.mgrid[:5, :5, :5].reshape(3, -1)
    ref = (idx * h[:, None] + np.array(g.b_min)[:, None]).T.astype(np.float32)
    pts = g.points()
    assert pts.dtype == np.float32 and pts.shape == (125, 3)
    np.testing.assert_array_equal(pts, ref)
    # b_max excluded, C order over (i, j, k)
    assert pts[:, 0].max() < g.b_max[0]
    np.testing.assert_array_equal(pts[1 * 25 + 2 * 5 + 3], ref[1 * 25 + 2 * 5 + 3])
    w = g.index_to_world(np.array([[1.5, 0.0, 4.0]]))
    np.testing.assert_allclose(w, [np.array(g.b_min) + np.array([1.5, 0.0, 4.0]) * h])
    np.testing.assert_allclose(g.axis_coords(1), g.b_min[1] + np.arange(5) * h[1])


@pytest.mark.parametrize(
    ("kwargs", "msg"),
    [
        (dict(b_min=(0, 0, 0), b_max=(1, 0, 1), resolution=4), "b_max must exceed b_min"),
        (dict(b_min=(0, 0), b_max=(1, 1, 1), resolution=4), r"b_min: expected 3 floats"),
        (dict(b_min=(0, 0, 0), b_max=(1, 1, 1), resolution=1),
         "resolution: expected an int >= 2, got 1$"),
        (dict(b_min=(0, 0, 0), b_max=(1, 1, 1), resolution=4.0),
         r"resolution: expected an int >= 2, got 4\.0"),
        (dict(b_min=(0, 0, np.nan), b_max=(1, 1, 1), resolution=4),
         r"b_min: expected finite values"),
    ],
)
def test_grid_rejects_bad_input(kwargs, msg):
    with pytest.raises(ValueError, match=msg):
        GridSpec(**kwargs)


def test_index_to_world_checks_shape():
    with pytest.raises(ValueError, match=r"\(\.\.\., 3\)"):
        GridSpec((0, 0, 0), (1, 1, 1), 4).index_to_world(np.zeros((2, 2)))


# --------------------------------------------------------------------------------------------
# classification


def test_inside_matches_marching_cubes_and_outside_value():
    for iso in (0.0003, 0.0008, 0.0036, 0.003, 0.00055):
        t = outside_value(iso)
        assert not mc_inside(np.float32(t), iso)
        assert mc_inside(np.nextafter(np.float32(t), np.float32(0)), iso)
        vals = np.float32(iso) + np.arange(-50, 50, dtype=np.float32) * np.float32(1e-10)
        np.testing.assert_array_equal(mc_inside(vals, iso), vals < np.float32(t))
        # scikit-image finds a surface around one voxel iff that voxel is inside
        for v in (np.nextafter(np.float32(t), np.float32(0)), np.float32(t)):
            vol = np.full((3, 3, 3), 0.05, dtype=np.float32)
            vol[1, 1, 1] = v
            found = len(_mc(vol, iso)[1]) > 0
            assert found == bool(mc_inside(v, iso))


# --------------------------------------------------------------------------------------------
# dense field


def test_dense_field_is_fn_on_every_point():
    g = GridSpec(*ANISO, 12)
    fn = shell()
    vol = dense_field(fn, g, chunk=333)
    assert vol.shape == (12, 12, 12) and vol.dtype == np.float32
    ref = fn(torch.from_numpy(g.points())).numpy().reshape(12, 12, 12)
    np.testing.assert_array_equal(vol, ref)
    np.testing.assert_array_equal(dense_field(fn, g), vol)


def test_field_output_shape_is_checked():
    g = GridSpec(*CUBE, 8)
    with pytest.raises(ValueError, match="expected shape"):
        dense_field(lambda p: p[:, :2].sum(1, keepdim=True), g)
    with pytest.raises(ValueError, match="expected shape"):
        narrow_band_field(lambda p: p[:-1, 0], g, 0.003)


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_field_output_must_be_finite_dense_and_narrow_band(bad):
    # the dense grid passed them into its volume (the narrow band refused them)
    g = GridSpec(*CUBE, 8)

    def field(p):
        d = p.norm(dim=1)
        d[0] = bad
        return d

    for run in (lambda: dense_field(field, g), lambda: narrow_band_field(field, g, 0.003)):
        with pytest.raises(ValueError, match="field output: expected finite values, got 1"):
            run()


# --------------------------------------------------------------------------------------------
# narrow band == dense


FIELDS = {
    "shell": lambda h: (shell(), 0.003),
    "hemisphere_sheet": lambda h: (hemisphere(), 0.003),
    "slab_sphere": lambda h: (slab_sphere(h), 0.0003),
    "slab_cylinder": lambda h: (slab_cylinder(h), 0.0003),
    "shell_cut_by_box": lambda h: (shell(center=(0.38, 0.42, 0.25), radius=0.3), 0.003),
}


@pytest.mark.parametrize("box", [CUBE, ANISO], ids=["cube", "aniso"])
@pytest.mark.parametrize("name", sorted(FIELDS))
def test_narrow_band_equals_dense(name, box):
    g = GridSpec(*box, 64)
    fn, iso = FIELDS[name](float(g.spacing.mean()))
    dense = dense_field(fn, g)
    nb = narrow_band_field(fn, g, iso)
    _assert_valid_volume(dense, nb, iso)
    n_faces = _assert_same_mesh(dense, nb, iso)
    assert n_faces > 1000
    assert nb.bound_violations == 0
    assert nb.fraction < 0.2
    assert nb.levels[0].stride == 16 and nb.levels[-1].stride == 0
    assert sum(lv.evaluated for lv in nb.levels) == nb.evaluated


@pytest.mark.parametrize("res", [2, 3, 17, 37, 50])
def test_narrow_band_any_resolution(res):
    g = GridSpec(*ANISO, res)
    fn, iso = shell(), 0.01
    dense = dense_field(fn, g)
    nb = narrow_band_field(fn, g, iso)
    _assert_valid_volume(dense, nb, iso)
    _assert_same_mesh(dense, nb, iso)


def test_narrow_band_smaller_lipschitz_prunes_more():
    g = GridSpec(*ANISO, 48)
    fn, iso = shell(gain=0.5), 0.0015
    dense = dense_field(fn, g)
    loose = narrow_band_field(fn, g, iso, lipschitz=1.0)
    tight = narrow_band_field(fn, g, iso, lipschitz=0.5, coarse_stride=8)
    for nb in (loose, tight):
        _assert_valid_volume(dense, nb, iso)
        _assert_same_mesh(dense, nb, iso)
        assert nb.bound_violations == 0
    assert tight.evaluated < loose.evaluated


def test_narrow_band_reports_a_too_small_lipschitz_bound(caplog):
    g = GridSpec(*CUBE, 40)
    fn, iso = shell(gain=3.0), 0.01
    with caplog.at_level(logging.WARNING, logger="clothwild.recon.grid"):
        nb = narrow_band_field(fn, g, iso, lipschitz=0.25)
    assert nb.bound_violations > 0
    assert nb.closure_rounds >= 2  # the closure grew around the inside points it found
    assert "Lipschitz" in caplog.text


def test_narrow_band_starts_again_with_a_larger_bound_on_violations(caplog):
    """With retries, a bound 8x too small is doubled until no point violates it, and the
    result is the dense mesh; only a last pass that still violates warns."""
    g = GridSpec(*CUBE, 40)
    fn, iso = shell(gain=3.0), 0.01
    dense = dense_field(fn, g)
    with caplog.at_level(logging.WARNING, logger="clothwild.recon.grid"):
        nb = narrow_band_field(fn, g, iso, lipschitz=0.375, retries=3)
    assert nb.bound_violations == 0 and nb.lipschitz >= 3.0 and 2 <= nb.attempts <= 4
    assert "Lipschitz" not in caplog.text
    _assert_valid_volume(dense, nb, iso)
    _assert_same_mesh(dense, nb, iso)
    with caplog.at_level(logging.WARNING, logger="clothwild.recon.grid"):
        short = narrow_band_field(fn, g, iso, lipschitz=0.375, retries=1)
    assert short.attempts == 2 and short.lipschitz == 0.75 and short.bound_violations > 0
    assert "Lipschitz" in caplog.text
    once = narrow_band_field(fn, g, iso, lipschitz=4.0, retries=2)
    assert (once.attempts, once.lipschitz, once.bound_violations) == (1, 4.0, 0)
    with pytest.raises(ValueError, match="retries"):
        narrow_band_field(fn, g, iso, retries=-1)


def _counting(fn):
    seen = []

    def f(p: torch.Tensor) -> torch.Tensor:
        seen.append(p.clone())
        return fn(p)

    return f, seen


@pytest.mark.parametrize("cut", [False, True], ids=["around", "cutting"])
def test_narrow_band_region_equals_the_restricted_dense_grid(cut):
    g = GridSpec(*ANISO, 64)
    fn, iso = slab_sphere(0.004, center=(0.2, 0.1, 0.0), radius=0.12), 0.002
    # a region around the sphere, or one that cuts it in half along x
    lo, hi = np.array([0.2 - 0.18, 0.1 - 0.18, -0.18]), np.array([0.2 + 0.18, 0.28, 0.18])
    if cut:
        hi[0] = 0.2
    region = region_for_box(g, lo, hi)
    counted, seen = _counting(fn)
    nb = narrow_band_field(counted, g, iso, region=region)
    dense = region_field(dense_field(fn, g), g, region, iso)
    full = narrow_band_field(fn, g, iso)
    _assert_valid_volume(dense, nb, iso)
    n_faces = _assert_same_mesh(dense, nb, iso)
    assert n_faces > 500 and nb.bound_violations == 0 and nb.region == region
    # nothing outside the region is evaluated (points rounded to float32 on the grid)
    pts = torch.cat(seen).double().numpy()
    ijk = np.rint((pts - np.asarray(g.b_min)) / g.spacing).astype(int)
    assert ((ijk >= region[0]) & (ijk < region[1])).all()
    assert nb.evaluated < full.evaluated
    if not cut:  # the region holds the whole surface: the very same mesh as without it
        _assert_same_mesh(full.volume, nb, iso)


def _ball_mask(g, center, radius):
    pts = g.points().reshape(*g.shape, 3).astype(np.float64)
    return np.linalg.norm(pts - np.asarray(center), axis=-1) <= radius


@pytest.mark.parametrize("cut", [False, True], ids=["around", "cutting"])
@pytest.mark.parametrize("with_region", [False, True], ids=["mask", "mask_and_region"])
def test_narrow_band_mask_equals_the_masked_dense_grid(cut, with_region):
    """A mask of any shape restricts the grid like a region: the masked dense volume's
    mesh, nothing evaluated outside it; a mask that holds the whole surface changes
    nothing but the work."""
    g = GridSpec(*ANISO, 64)
    center, radius = (0.2, 0.1, 0.0), 0.12
    fn, iso = slab_sphere(0.004, center=center, radius=radius), 0.002
    # a ball around the whole sphere, or one that cuts a cap off it
    mask = _ball_mask(g, center, 0.16) if not cut else _ball_mask(g, (0.3, 0.1, 0.0), 0.14)
    region = region_for_box(g, np.array(center) - 0.2, np.array(center) + 0.2) \
        if with_region else None
    counted, seen = _counting(fn)
    nb = narrow_band_field(counted, g, iso, region=region, mask=mask)
    dense = region_field(dense_field(fn, g), g, region, iso, mask=mask)
    full = narrow_band_field(fn, g, iso)
    _assert_valid_volume(dense, nb, iso)
    n_faces = _assert_same_mesh(dense, nb, iso)
    assert n_faces > 500 and nb.bound_violations == 0
    pts = torch.cat(seen).double().numpy()
    ijk = np.rint((pts - np.asarray(g.b_min)) / g.spacing).astype(int)
    assert mask[ijk[:, 0], ijk[:, 1], ijk[:, 2]].all()
    assert nb.evaluated < full.evaluated
    if not cut:
        _assert_same_mesh(full.volume, nb, iso)
    empty = narrow_band_field(fn, g, iso, mask=np.zeros(g.shape, bool))
    assert empty.evaluated == 0 and not mc_inside(empty.volume, iso).any()


def test_mask_counts_equal_a_brute_force_count():
    from clothwild.recon.grid import _MaskCounts

    rng = np.random.default_rng(0)
    mask = np.zeros((20, 20, 20), bool)
    mask[3:15, 5:9, 2:18] = rng.random((12, 4, 16)) < 0.05
    counts = _MaskCounts(mask)
    org = rng.integers(-3, 20, (3, 500))
    for size in (1, 2, 4, 8):
        want = [mask[max(0, a):max(0, a + size + 1), max(0, b):max(0, b + size + 1),
                     max(0, c):max(0, c + size + 1)].any() for a, b, c in org.T]
        np.testing.assert_array_equal(counts.meets(org, size), want)


def test_region_helpers_and_errors():
    g = GridSpec(*CUBE, 10)  # spacing 0.1, points at -0.5 .. 0.4
    assert region_for_box(g, [-0.26, -9, 0.0], [0.05, 9, 0.0]) == ((2, 0, 5), (7, 10, 6))
    m = region_mask(g, ((1, 2, 3), (4, 5, 6)))
    assert m.sum() == 27 and m[1, 2, 3] and not m[4, 2, 3]
    vol = np.zeros(g.shape, np.float32)
    out = region_field(vol, g, ((1, 2, 3), (4, 5, 6)), 0.01)
    assert (out[m] == 0).all() and not mc_inside(out[~m], 0.01).any()
    assert region_field(vol, g, None, 0.01) is vol
    for bad in [((0, 0, 0), (0, 5, 5)), ((0, 0, 0), (11, 5, 5)), ((0, 0), (5, 5)), "abc"]:
        with pytest.raises(ValueError, match="region: expected"):
            narrow_band_field(shell(), g, 0.01, region=bad)
    for bad in [np.ones((10, 10, 9), bool), np.ones(g.shape, np.uint8)]:
        with pytest.raises(ValueError, match="mask: expected"):
            narrow_band_field(shell(), g, 0.01, mask=bad)
    half = np.zeros(g.shape, bool)
    half[:5] = True
    out = region_field(vol, g, ((1, 2, 3), (4, 5, 6)), 0.01, mask=half)
    assert (out[m & half] == 0).all() and not mc_inside(out[~(m & half)], 0.01).any()


def test_narrow_band_empty_field():
    g = GridSpec(*CUBE, 64)
    nb = narrow_band_field(lambda p: torch.full((len(p),), D_MAX), g, 0.003)
    assert not mc_inside(nb.volume, 0.003).any()
    assert nb.fraction < 0.01
    assert nb.closure_rounds == 0


def test_narrow_band_rejects_bad_arguments():
    g = GridSpec(*CUBE, 16)
    fn = shell()
    for kwargs in (dict(lipschitz=0.0), dict(lipschitz=np.inf), dict(coarse_stride=12),
                   dict(coarse_stride=0), dict(margin=-1.0), dict(chunk=0)):
        with pytest.raises(ValueError, match=f"{next(iter(kwargs))}: expected"):
            narrow_band_field(fn, g, 0.003, **kwargs)
    with pytest.raises(ValueError, match="iso: expected a finite float, got nan"):
        narrow_band_field(fn, g, float("nan"))
    with pytest.raises(ValueError, match="finite"):
        narrow_band_field(lambda p: torch.full((len(p),), float("nan")), g, 0.003)


# --------------------------------------------------------------------------------------------
# internals against their slow twins


def test_fast_batches_match_the_generic_provider_tables():
    rng = np.random.default_rng(0)
    h = np.array([0.007, 0.009, 0.0045])
    lip, s, nc = 0.8, 2, 50
    block = rng.uniform(0.0, 0.1, (27, nc)).astype(np.float32)
    ref = block.astype(np.float64)
    fast = block.copy()
    steps = G._fast_batches(fast.reshape(3, 3, 3, nc), h, lip, s)
    for (targets, compute), batch in zip(steps, G._block_batches(h), strict=True):
        assert sorted(targets.tolist()) == sorted(batch.targets.tolist())
        got = compute()
        want = np.max(
            [ref[p].max(axis=0) - lip * s * d[:, None] for p, d in batch.groups], axis=0
        )
        ref[batch.targets] = want
        order = [batch.targets.tolist().index(t) for t in targets]
        # lower bounds up to float32 rounding of the subtractions (covered by the margin)
        assert np.all(got <= want[order] + 3e-8)
        np.testing.assert_allclose(got, want[order], atol=1e-6)
        np.testing.assert_array_equal(fast[targets], got)


@pytest.mark.parametrize("shape", [(16, 16, 16), (13, 9, 21)])
def test_closure_targets_match_naive_dilation(shape):
    rng = np.random.default_rng(1)
    frontier = rng.random(shape) < 0.02
    evaluated = rng.random(shape) < 0.5
    got = np.sort(G._closure_targets(frontier, evaluated))
    want = np.flatnonzero(G._dilate26(frontier) & ~evaluated)
    np.testing.assert_array_equal(got, want)
    # the naive dilation itself: brute force over the 27 offsets
    brute = np.zeros(shape, dtype=bool)
    for idx in np.argwhere(frontier):
        lo = np.maximum(idx - 1, 0)
        hi = np.minimum(idx + 2, shape)
        brute[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]] = True
    np.testing.assert_array_equal(G._dilate26(frontier), brute)


def test_octant_test_only_drops_certified_cells():
    rng = np.random.default_rng(2)
    h = np.array([0.01, 0.012, 0.006])
    size, lip = 4, 1.0
    corners = rng.uniform(0.0, 0.1, (8, 400)).astype(np.float32)
    thr = np.float32(0.003)
    keep = G._octant_keep(corners, G._far_table(size, h, lip), thr)
    # brute force: the Lipschitz bound from the corners on a fine sample of each dropped cell
    t = np.linspace(0.0, 1.0, 9)
    q = np.stack(np.meshgrid(t, t, t, indexing="ij"), -1).reshape(-1, 3) * size * h
    cpos = np.array([(a, b, c) for a in (0, 1) for b in (0, 1) for c in (0, 1)]) * size * h
    dist = np.linalg.norm(q[:, None] - cpos[None], axis=-1)  # (Q, 8)
    bound = (corners.T[:, None, :].astype(np.float64) - lip * dist[None]).max(-1)  # (n, Q)
    assert np.all(bound[~keep] >= thr - 1e-7)
    assert (~keep).any() and keep.any()


def test_closure_band_is_the_3x3x3_neighbourhood_of_the_inside_points():
    from scipy.ndimage import binary_dilation

    from clothwild.recon.grid import closure_band

    g = GridSpec(*ANISO, 32)
    fn, iso = shell(), 0.01
    vol = dense_field(fn, g)
    want = binary_dilation(mc_inside(vol, iso), structure=np.ones((3, 3, 3), bool))
    np.testing.assert_array_equal(closure_band(vol, iso), want)
    # the narrow band evaluates all of it
    nb = narrow_band_field(fn, g, iso)
    assert want.any() and (nb.evaluated_mask | ~want).all()
