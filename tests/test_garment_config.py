"""Per-garment constants, reconstruction boxes and Anny anchors."""

from __future__ import annotations

import numpy as np
import pytest

from clothwild.body.anny import AnnyBody
from clothwild.body.model import BodyShape, CanonicalBody
from clothwild.body.smpl import SMPLBody
from clothwild.cloth.anchors import (
    GARMENT_REGIONS,
    anny_anchor_indices,
    farthest_point_sampling,
)
from clothwild.cloth.config import GARMENT_CONFIGS, anchor_points, garment_box, garment_config
from clothwild.names import BODY_PARTS, GARMENTS

# REFERENCE.md §3 (the ClothWild / SMPLicit releases)
RELEASE = {
    # name: (threshold, d_max, K, n_z_cut, n_z_style, resolution, canonical pose)
    "uppercloth": (-0.03, 0.1, 500, 6, 12, 128, "tpose"),
    "coat": (-0.08, 0.1, 500, 6, 12, 128, "tpose"),
    "pants": (-0.02, 0.1, 500, 6, 12, 128, "astar"),
    "skirts": (-0.05, 0.1, 500, 6, 12, 128, "astar"),
    "shoes": (-0.36, 0.01, 100, 0, 4, 64, "tpose"),
}


@pytest.mark.parametrize("name", GARMENTS)
def test_constants_are_the_release(name: str) -> None:
    cfg = garment_config(name)
    assert cfg is GARMENT_CONFIGS[name] and cfg.name == name
    got = (cfg.threshold, cfg.d_max, cfg.num_anchors, cfg.n_z_cut, cfg.n_z_style,
           cfg.resolution, cfg.canonical_pose)
    assert got == RELEASE[name]
    assert cfg.iso == pytest.approx(-cfg.threshold / 100.0) and cfg.iso > 0


def test_garment_order_and_unknown_name() -> None:
    assert tuple(GARMENT_CONFIGS) == ("uppercloth", "coat", "pants", "skirts", "shoes")
    with pytest.raises(ValueError, match="hat"):
        garment_config("hat")
    with pytest.raises(ValueError, match="unknown garment 'hat'"):
        garment_box("hat", None)  # type: ignore[arg-type]


def _smpl_canonical(body: SMPLBody, garment: str) -> CanonicalBody:
    shape = BodyShape("neutral", tuple(np.random.default_rng(11).normal(0, 1, 10)))
    return body.canonical(shape, garment_config(garment).canonical_pose)


def _joints(can: CanonicalBody) -> dict[str, np.ndarray]:
    return {k: v.double().numpy() for k, v in can.named_joints.items()}


def _z_range(can: CanonicalBody) -> tuple[float, float]:
    z = can.verts.double().numpy()[can.surface_index, 2]
    return float(z.min()), float(z.max())


@pytest.mark.parametrize("garment", ["uppercloth", "coat"])
def test_upper_box_formulas(smpl_body: SMPLBody, garment: str) -> None:
    can = _smpl_canonical(smpl_body, garment)
    J = _joints(can)
    zmin, zmax = _z_range(can)
    pel, sp3 = J["pelvis"], J["spine3"]
    want_lo = [J["right_hand"][0], 2 * pel[1] - sp3[1], 1.25 * zmin - 0.25 * zmax]
    want_hi = [J["left_hand"][0], 3 * sp3[1] - 2 * pel[1], 1.25 * zmax - 0.25 * zmin]
    lo, hi = garment_box(garment, can)
    assert lo.dtype == np.float64 and lo.shape == hi.shape == (3,)
    np.testing.assert_allclose(lo, want_lo, atol=1e-9)
    np.testing.assert_allclose(hi, want_hi, atol=1e-9)
    assert (lo < hi).all()


def test_pants_box_formulas(smpl_body: SMPLBody) -> None:
    can = _smpl_canonical(smpl_body, "pants")
    assert can.kind == "astar"
    J = _joints(can)
    zmin, zmax = _z_range(can)
    pel, ra = J["pelvis"], J["right_ankle"]
    want_lo = [2.3 * ra[0] - 1.3 * pel[0], 1.1 * ra[1] - 0.1 * pel[1],
               1.25 * zmin - 0.25 * zmax]
    want_hi = [3.3 * pel[0] - 2.3 * ra[0], 1.1 * pel[1] - 0.1 * ra[1],
               1.25 * zmax - 0.25 * zmin]
    lo, hi = garment_box("pants", can)
    np.testing.assert_allclose(lo, want_lo, atol=1e-9)
    np.testing.assert_allclose(hi, want_hi, atol=1e-9)
    # skirts: the same height, wider (x 3 the pelvis-ankle offset) and deeper (the
    # release's get_bbox: depth * 2; the paper's formula gives the pants' 1.25 / 0.25)
    slo, shi = garment_box("skirts", can)
    np.testing.assert_allclose([slo[1], shi[1]], [lo[1], hi[1]], atol=1e-12)
    np.testing.assert_allclose([slo[0], slo[2]], [3 * ra[0] - 2 * pel[0],
                                                  1.5 * zmin - 0.5 * zmax], atol=1e-9)
    np.testing.assert_allclose([shi[0], shi[2]], [4 * pel[0] - 3 * ra[0],
                                                  1.5 * zmax - 0.5 * zmin], atol=1e-9)


def test_shoes_box_formulas(smpl_body: SMPLBody) -> None:
    can = _smpl_canonical(smpl_body, "shoes")
    J = _joints(can)
    ank, knee, toe = J["left_ankle"], J["left_knee"], J["left_foot"]
    zc = (ank[2] + toe[2]) / 2
    want_lo = [ank[0] - 0.15, 1.75 * ank[1] - 0.75 * knee[1], zc - 0.25]
    want_hi = [ank[0] + 0.15, 0.25 * ank[1] + 0.75 * knee[1], zc + 0.25]
    lo, hi = garment_box("shoes", can)
    np.testing.assert_allclose(lo, want_lo, atol=1e-9)
    np.testing.assert_allclose(hi, want_hi, atol=1e-9)
    assert ank[0] > 0 and lo[0] < ank[0] < hi[0]  # the left shoe (+x)


def test_boxes_hold_their_body_regions_on_anny(anny_body: AnnyBody) -> None:
    tpose = anny_body.canonical(BodyShape("neutral"), "tpose")
    J = _joints(tpose)
    lo, hi = garment_box("uppercloth", tpose)
    for name in ("spine3", "left_shoulder", "right_elbow", "neck"):
        assert (lo <= J[name]).all() and (J[name] <= hi).all(), name
    astar = anny_body.canonical(BodyShape("neutral"), "astar")
    lo, hi = garment_box("pants", astar)
    Ja = _joints(astar)  # the pants' box is built on the A* body: its joints must lie in it
    for name in ("pelvis", "left_knee", "right_knee", "left_ankle", "right_ankle"):
        assert (lo <= Ja[name]).all() and (Ja[name] <= hi).all(), name
    lo, hi = garment_box("shoes", tpose)
    for name in ("left_ankle", "left_foot"):
        assert (lo <= J[name]).all() and (J[name] <= hi).all(), name
    assert not (lo <= J["right_ankle"]).all()


@pytest.mark.parametrize("garment", GARMENTS)
def test_anny_anchor_indices(anny_body: AnnyBody, garment: str) -> None:
    cfg = garment_config(garment)
    idx = anny_anchor_indices(anny_body, garment)
    assert idx.dtype == np.int64 and idx.shape == (cfg.num_anchors,)
    assert len(np.unique(idx)) == cfg.num_anchors
    assert anny_body.surface_mask[idx].all()
    allowed = [BODY_PARTS.index(p) for p in GARMENT_REGIONS[garment]]  # type: ignore[index]
    assert np.isin(anny_body.part_labels[idx], allowed).all()
    np.testing.assert_array_equal(anny_anchor_indices(anny_body, garment), idx)
    can = anny_body.canonical(BodyShape("neutral"), cfg.canonical_pose)
    pts = anchor_points(can, idx)
    assert pts.shape == (cfg.num_anchors, 3)
    J = _joints(can)
    y = pts[:, 1].numpy()
    if garment in ("uppercloth", "coat"):
        assert y.max() < J["neck"][1] and y.min() > J["left_knee"][1]
    elif garment in ("pants", "skirts"):
        assert y.max() < J["pelvis"][1] + 0.12 + 1e-6 and y.min() < J["left_knee"][1]
    else:
        assert (pts[:, 0].numpy() > 0).all() and y.max() < J["left_knee"][1]


def test_anny_anchor_indices_custom_k(anny_body: AnnyBody) -> None:
    small = anny_anchor_indices(anny_body, "pants", k=20)
    assert len(np.unique(small)) == 20
    # farthest-point order: a smaller K is a prefix of a larger one
    np.testing.assert_array_equal(anny_anchor_indices(anny_body, "pants")[:20], small)


def test_farthest_point_sampling() -> None:
    pts = np.random.default_rng(0).normal(size=(200, 3))
    picks = farthest_point_sampling(pts, 30, start=17)
    assert picks.dtype == np.int64 and picks.shape == (30,)
    assert picks[0] == 17 and len(np.unique(picks)) == 30
    # greedy: every pick is the point farthest from the ones before it
    for i in range(1, 30):
        d = np.linalg.norm(pts[:, None] - pts[picks[:i]][None], axis=-1).min(1)
        assert d[picks[i]] == pytest.approx(d.max())
    everything = farthest_point_sampling(pts[:10], 10)
    assert sorted(everything.tolist()) == list(range(10))
    for k in (0, 11):
        with pytest.raises(ValueError, match=f"cannot pick {k} of 10 points"):
            farthest_point_sampling(pts[:10], k)
