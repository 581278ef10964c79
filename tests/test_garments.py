"""Procedural garments (cloth/garments.py): regions, parameter extremes, exact distances."""

from __future__ import annotations

import numpy as np
import pytest

from clothwild.body.model import BodyShape
from clothwild.cloth.config import garment_config
from clothwild.cloth.garments import (
    GARMENT_PARAMETERS,
    Landmarks,
    clip_mesh,
    garment_extent,
    make_garment,
    param_vector,
    sample_params,
)
from clothwild.names import BODY_PARTS, GARMENTS
from clothwild.ops.mesh_distance import closest_point_on_triangles

EXPECTED_PARTS = {
    "uppercloth": {"torso", "upper_arm", "lower_arm", "hand", "upper_leg"},
    "coat": {"torso", "upper_arm", "lower_arm", "hand", "upper_leg", "lower_leg"},
    "pants": {"torso", "upper_leg", "lower_leg", "foot"},
    "skirts": {"torso", "upper_leg", "lower_leg", "foot"},
    "shoes": {"foot", "lower_leg"},
}


def _body(anny_body, garment, gender="female"):
    return anny_body.canonical(BodyShape(gender), garment_config(garment).canonical_pose)


@pytest.mark.parametrize("garment", GARMENTS)
@pytest.mark.parametrize("level", [0.0, 1.0])
def test_extremes_are_nonempty_and_in_region(anny_body, garment, level):
    body = _body(anny_body, garment)
    p = np.full(len(GARMENT_PARAMETERS[garment]), level)
    gm = make_garment(anny_body, body, garment, p)
    assert len(gm.faces) > 500 and gm.area > 0.02
    assert gm.faces.max() < len(gm.verts) and np.isfinite(gm.verts).all()
    parts = {BODY_PARTS[i] for i in anny_body.part_labels[gm.body_vertex]}
    assert parts <= EXPECTED_PARTS[garment]
    if garment == "shoes":  # only the left shoe (x > 0) is generated
        assert (gm.verts[:, 0] > 0).all()


def test_sleeveless_leaves_arms_uncovered_and_long_sleeves_reach_wrist(anny_body):
    body = _body(anny_body, "uppercloth")
    lm = Landmarks.of(body)
    v = body.verts.double().numpy()
    labels = anny_body.part_labels
    arm = np.isin(labels, [BODY_PARTS.index("upper_arm"), BODY_PARTS.index("lower_arm")])
    arm &= anny_body.surface_mask & (np.abs(v[:, 0]) > lm.shoulder_x + 0.05)
    top = make_garment(anny_body, body, "uppercloth", {"sleeve_length": 0.0})
    assert top.distance(v[arm]).min() > 0.015
    long = make_garment(anny_body, body, "uppercloth", {"sleeve_length": 1.0})
    wrist = arm & (np.abs(v[:, 0]) > lm.wrist_x - 0.03) & (np.abs(v[:, 0]) < lm.wrist_x)
    assert wrist.sum() > 10
    # every wrist-region vertex has the sleeve over it (within the offset + 1 cm)
    assert long.distance(v[wrist]).max() < 0.008 + 0.022 * 0.5 + 0.01
    assert garment_extent("uppercloth", long.verts, body) == pytest.approx(1.0, abs=0.05)


@pytest.mark.parametrize("garment,name", [
    ("uppercloth", "sleeve_length"), ("coat", "sleeve_length"), ("pants", "length"),
    ("skirts", "length"), ("shoes", "height")])
def test_length_parameters_are_realised(anny_body, garment, name):
    body = _body(anny_body, garment, "male")
    got = [garment_extent(garment, make_garment(anny_body, body, garment, {name: v}).verts, body)
           for v in (0.1, 0.5, 0.9)]
    assert np.all(np.diff(got) > 0)
    assert np.allclose(got, [0.1, 0.5, 0.9], atol=0.1)


def test_skirt_flare_widens_the_hem(anny_body):
    body = _body(anny_body, "skirts")
    tight = make_garment(anny_body, body, "skirts", {"length": 0.8, "flare": 0.0})
    wide = make_garment(anny_body, body, "skirts", {"length": 0.8, "flare": 1.0})

    def hem_width(gm):
        low = gm.verts[gm.verts[:, 1] < gm.verts[:, 1].min() + 0.01]
        return np.ptp(low[:, 0])

    assert hem_width(wide) > hem_width(tight) + 0.3


def test_garments_follow_body_shape(anny_body):
    thin = anny_body.canonical(BodyShape("male", (0.8, 0.5, 0.1, 0.4, 0.5)), "tpose")
    heavy = anny_body.canonical(BodyShape("male", (0.8, 0.5, 0.9, 0.4, 0.5)), "tpose")
    a = make_garment(anny_body, thin, "uppercloth")
    b = make_garment(anny_body, heavy, "uppercloth")
    torso = (anny_body.part_labels == BODY_PARTS.index("torso")) & anny_body.surface_mask

    def chest_depth(v, y):
        band = np.abs(v[:, 1] - y) < 0.02
        return np.ptp(v[band, 2])

    y = float(thin.named_joints["spine2"][1])
    body_gain = chest_depth(heavy.verts.double().numpy()[torso], y) - chest_depth(
        thin.verts.double().numpy()[torso], y)
    assert body_gain > 0.01
    assert chest_depth(b.verts, y) - chest_depth(a.verts, y) == pytest.approx(body_gain,
                                                                              abs=0.006)


def test_exact_distance_matches_brute_force(anny_body):
    body = _body(anny_body, "pants")
    gm = make_garment(anny_body, body, "pants", {"length": 0.3})
    rng = np.random.default_rng(0)
    lo, hi = gm.verts.min(0) - 0.05, gm.verts.max(0) + 0.05
    near = gm.verts[rng.integers(0, len(gm.verts), 50)] + rng.normal(size=(50, 3)) * 0.004
    pts = np.concatenate([lo + rng.random((150, 3)) * (hi - lo), near])
    tri = gm.verts[gm.faces]
    brute = np.full(len(pts), np.inf)
    for i, p in enumerate(pts):
        _, d2 = closest_point_on_triangles(np.broadcast_to(p, (len(tri), 3)), tri[:, 0], tri[:, 1],
                                           tri[:, 2])
        brute[i] = np.sqrt(d2.min())
    got = gm.distance(pts, d_max=10.0)
    np.testing.assert_allclose(got, brute, atol=1e-12)
    np.testing.assert_allclose(gm.distance(pts), np.minimum(brute, 0.1), atol=1e-12)


def test_clip_mesh_cuts_exactly_on_the_zero_line():
    n = 6
    xs, ys = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    verts = np.stack([xs.ravel(), ys.ravel(), np.zeros(n * n)], 1)
    idx = np.arange(n * n).reshape(n, n)
    a, b = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
    c, d = idx[:-1, 1:].ravel(), idx[1:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
    s = 0.37 - verts[:, 0] + 0.2 * verts[:, 1]  # keep x <= 0.37 + 0.2 y
    v, f, src = clip_mesh(verts, faces, s)
    tri = v[f]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1).sum()
    assert area == pytest.approx(0.37 + 0.1, abs=1e-12)  # integral of (0.37 + 0.2 y) dy
    assert (v[:, 0] <= 0.37 + 0.2 * v[:, 1] + 1e-12).all()
    assert len(src) == len(v) and src.max() < n * n


def test_parameter_validation():
    with pytest.raises(ValueError, match="unknown uppercloth parameter"):
        param_vector("uppercloth", {"sleeves": 0.2})
    with pytest.raises(ValueError, match="outside"):
        param_vector("pants", {"length": 1.5})
    with pytest.raises(ValueError, match="unknown garment"):
        param_vector("hat")
    p = sample_params("coat", np.random.default_rng(0))
    assert p.shape == (4,) and ((p >= 0) & (p <= 1)).all()
    draws = np.stack([sample_params("coat", np.random.default_rng(i)) for i in range(200)])
    assert draws[:, 0].min() >= 0.4  # coats are trained with sleeves of 0.4-1
    short = np.stack([sample_params("coat", np.random.default_rng(i),
                                    {"sleeve_length": (0.0, 0.4)}) for i in range(200)])
    assert short[:, 0].max() <= 0.4 and short[:, 0].min() < 0.05
    np.testing.assert_array_equal(short[:, 1:], draws[:, 1:])  # the others as usual
    with pytest.raises(ValueError, match="unknown coat parameter"):
        sample_params("coat", np.random.default_rng(0), {"hem": (0, 1)})
    with pytest.raises(ValueError, match="not within"):
        sample_params("coat", np.random.default_rng(0), {"length": (0.5, 1.2)})


@pytest.mark.parametrize("garment", GARMENTS)
def test_library_box_holds_every_extreme_garment(anny_body, garment):
    from clothwild.cloth.config import garment_box
    from clothwild.cloth.garments import garment_library_box

    body = _body(anny_body, garment)
    lo, hi = garment_library_box(garment, body)
    r_lo, r_hi = garment_box(garment, body)
    assert (lo <= r_lo).all() and (hi >= r_hi).all()  # grows the release's box, never shrinks
    for level in (0.0, 1.0):
        gm = make_garment(anny_body, body, garment,
                          np.full(len(GARMENT_PARAMETERS[garment]), level))
        assert (gm.verts >= lo).all() and (gm.verts <= hi).all(), level
