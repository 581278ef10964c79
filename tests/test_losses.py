"""ClothWild's training losses against slow looped references, the dense release
computation, and toy decoders whose field is known in closed form."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import torch
from fakes import FAKE_SMPL_JOINTS, SMPL_KINTREE_PARENTS

from clothwild.body.model import SMPL_JOINT_NAMES, CanonicalBody
from clothwild.cloth.config import garment_box
from clothwild.cloth.decoder import ClothDecoder, DecoderWidths, encode_offsets
from clothwild.cloth.train import batched_forward
from clothwild.names import GARMENTS
from clothwild.net.clothnet import ClothNetOutput
from clothwild.train.labels import (
    TARGET_LABELS,
    VertexLabels,
    existence_targets,
    existence_valid,
    garment_present,
)
from clothwild.train.losses import (
    RELEASE_GARMENT_LOSS,
    CanonicalBatch,
    LossConfig,
    SilhouetteTarget,
    clothwild_loss,
    dense_reference_loss,
    densepose_loss,
    existence_loss,
    garment_query_points,
    gender_loss,
    grid_points,
    nearest_labelled_vertex,
    query_box,
    regulariser_loss,
    silhouette_loss,
    upper_body_empty_cells,
)

TINY = DecoderWidths(cloth=8, query=(8, 16), trunk=(16, 16, 16, 8))
K = 12  # anchors of the tiny decoders


# ----------------------------------------------------------------------------- fixtures


def fake_bodies(batch: int, seed: int = 0, per_bone: int = 14) -> tuple[CanonicalBatch, np.ndarray]:
    """Tiny fake bodies: points scattered around the bones of an adult SMPL skeleton.

    Returns:
        The bodies (slightly scaled per sample) and each vertex's bone (child joint).
    """
    rng = np.random.default_rng(seed)
    joints0 = FAKE_SMPL_JOINTS.astype(np.float64)
    verts, bones = [], []
    for child, parent in enumerate(SMPL_KINTREE_PARENTS):
        if parent < 0:
            continue
        t = rng.random((per_bone, 1))
        centre = joints0[parent] + t * (joints0[child] - joints0[parent])
        offset = rng.normal(size=(per_bone, 3))
        offset /= np.linalg.norm(offset, axis=1, keepdims=True)
        verts.append(centre + offset * rng.uniform(0.03, 0.07, (per_bone, 1)))
        bones += [child] * per_bone
    v0 = np.concatenate(verts)
    scales = 1.0 + 0.05 * rng.standard_normal(batch)
    verts_b = torch.tensor(np.stack([v0 * s for s in scales]), dtype=torch.float32)
    joints_b = torch.tensor(np.stack([joints0 * s for s in scales]), dtype=torch.float32)
    anchor_index = rng.choice(len(v0), K, replace=False)
    return CanonicalBatch(verts_b, joints_b, verts_b[:, anchor_index]), np.asarray(bones)


_UPPER = {3, 6, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21, 22, 23}
_LOWER = {1, 2, 4, 5}
_FEET = {7, 8, 10, 11}


def fake_batch(bones: np.ndarray, batch: int, points: int = 60, seed: int = 0) -> dict:
    """A collate-style batch of DensePose points with labels consistent with the bones."""
    rng = np.random.default_rng(seed)
    V = len(bones)
    dp_vertex = rng.integers(0, V, (batch, points))
    label = np.zeros((batch, points), dtype=np.int64)
    part = np.zeros((batch, points), dtype=np.int64)
    for b in range(batch):
        upper_kind = rng.choice([1, 2], p=[0.7, 0.3])
        lower_kind = rng.choice([3, 4])
        for p in range(points):
            bone = bones[dp_vertex[b, p]]
            r = rng.random()
            if bone in _UPPER:
                label[b, p] = upper_kind if r < 0.7 else (2 if r < 0.8 else 0)
                part[b, p] = rng.choice([1, 2, 15, 16, 17, 18, 19, 20, 21, 22])
            elif bone in _LOWER:
                label[b, p] = lower_kind if r < 0.8 else 0
                part[b, p] = rng.integers(7, 15)
            elif bone in _FEET:
                label[b, p] = 5 if r < 0.8 else 0
                part[b, p] = rng.choice([5, 6])
            else:
                label[b, p] = 0
                part[b, p] = rng.choice([23, 24])
            if rng.random() < 0.1:
                label[b, p] = -1
    mask = np.ones((batch, points), dtype=bool)
    mask[0, -7:] = False  # padding
    return {
        "dp_vertex": torch.as_tensor(dp_vertex),
        "cloth_label": torch.as_tensor(label),
        "dp_part": torch.as_tensor(part),
        "dp_mask": torch.as_tensor(mask),
        "gender": torch.as_tensor([(b % 3) - 1 for b in range(batch)]),
    }


def tiny_decoders(seed: int = 0) -> dict:
    torch.manual_seed(seed)
    decs = {}
    for g in GARMENTS:
        n_cut, n_style = (0, 4) if g == "shoes" else (6, 12)
        dec = ClothDecoder(n_cut, n_style, K, TINY)
        with torch.no_grad():  # outputs around 0..0.1 so that both terms are active
            dec.fc4.bias.fill_(0.05)
            dec.fc4.weight_g.mul_(0.05)
        decs[g] = dec.requires_grad_(False)
    return decs


def random_codes(batch: int, seed: int = 0, requires_grad: bool = True):
    gen = torch.Generator().manual_seed(seed)
    z_cut, z_style = {}, {}
    for g in GARMENTS:
        n_cut, n_style = (0, 4) if g == "shoes" else (6, 12)
        z_cut[g] = (torch.randn(batch, n_cut, generator=gen) * 0.5).requires_grad_(requires_grad)
        z_style[g] = (torch.randn(batch, n_style, generator=gen) * 0.5).requires_grad_(
            requires_grad)
    return z_cut, z_style


@pytest.fixture(scope="module")
def setup():
    bodies, bones = fake_bodies(3, seed=1)
    batch = fake_batch(bones, 3, points=60, seed=2)
    labels = VertexLabels.from_batch(batch, bodies.num_verts)
    return bodies, bones, batch, labels


# ----------------------------------------------------------------------------- query points


def _canonical_body(bodies: CanonicalBatch, b: int) -> CanonicalBody:
    v = bodies.verts[b].double()
    named = {n: bodies.joints[b, i].double() for i, n in enumerate(SMPL_JOINT_NAMES)}
    return CanonicalBody("tpose", v, named, torch.eye(4).expand(len(v), 4, 4), None,
                         np.ones(len(v), dtype=bool))


@pytest.mark.parametrize("garment", GARMENTS)
def test_query_box_equals_the_release_reconstruction_box(setup, garment):
    """The supplementary formulas are the release's ``get_bbox`` (skirt depth as the code)."""
    bodies = setup[0]
    b_min, b_max = query_box(garment, bodies.joints.double(), bodies.verts.double())
    for b in range(bodies.batch_size):
        lo, hi = garment_box(garment, _canonical_body(bodies, b))
        np.testing.assert_allclose(b_min[b].numpy(), lo, atol=1e-12)
        np.testing.assert_allclose(b_max[b].numpy(), hi, atol=1e-12)


def test_grid_and_empty_cells_as_the_release():
    b_min = torch.tensor([[0.0, -1.0, 2.0]])
    b_max = torch.tensor([[1.0, 1.0, 3.0]])
    g = grid_points(b_min, b_max, 4)
    assert g.shape == (1, 64, 3)
    i = 1 * 16 + 2 * 4 + 3  # x-major flattening, b_max excluded
    torch.testing.assert_close(g[0, i], torch.tensor([0.25, 0.0, 2.75]))
    empty = upper_body_empty_cells(21)
    assert int((~empty).sum()) == 6601
    e = empty.reshape(21, 21, 21)
    assert e[0, 0, 20] and e[20, 9, 0] and not e[4, 10, 0] and not e[10, 0, 0]
    assert e[10, 7, 6] and not e[10, 7, 7] and not e[10, 4, 0]


def test_query_points_counts_and_mirrored_shoes(setup):
    bodies = setup[0]
    for g, n in (("uppercloth", 6601), ("coat", 6601), ("pants", 9261), ("shoes", 18522)):
        q = garment_query_points(g, bodies, RELEASE_GARMENT_LOSS[g], 21)
        assert q.num_queries == n
    q = garment_query_points("shoes", bodies, RELEASE_GARMENT_LOSS["shoes"], 21)
    left, right = q.points[:, :9261], q.points[:, 9261:]
    torch.testing.assert_close(right[..., 0], -left[..., 0])
    torch.testing.assert_close(right[..., 1:], left[..., 1:])
    assert torch.equal(q.source[9261:], q.source[:9261])
    assert q.decode.shape == (3, 9261, 3)


def test_nearest_labelled_vertex_against_loops(setup):
    bodies, _, _, labels = setup
    gen = torch.Generator().manual_seed(3)
    pts = bodies.verts[:, :40] + 0.05 * torch.randn(3, 40, 3, generator=gen)
    for min_dist in (0.0, 0.03):
        dist, lab = nearest_labelled_vertex(pts, bodies.verts, labels.cloth, min_dist)
        for b in range(3):
            for j in range(40):
                best, best_lab = math.inf, -1
                for v in range(bodies.num_verts):
                    if labels.cloth[b, v] < 0:
                        continue
                    d = math.dist(pts[b, j].tolist(), bodies.verts[b, v].tolist())
                    d = d if d >= min_dist else 9999.0  # the release's exclusion
                    if d < best:
                        best, best_lab = d, int(labels.cloth[b, v])
                assert dist[b, j].item() == pytest.approx(best, abs=1e-6)
                assert int(lab[b, j]) == best_lab


# ----------------------------------------------------------------------------- DensePose loss


def _loop_dp_loss(dec, z_cut, z_style, bodies, labels, garment, cfg, resolution):
    """Eq. 3 of one garment written out with Python loops (release semantics)."""
    out = []
    r = resolution
    for b in range(bodies.batch_size):
        lo, hi = query_box(garment, bodies.joints[b:b + 1], bodies.verts[b:b + 1])
        lo, hi = lo[0].tolist(), hi[0].tolist()
        pts = []
        for ix in range(r):
            for iy in range(r):
                for iz in range(r):
                    if cfg.drop_empty and (
                        (ix < r // 4 and iy < r // 2) or (ix >= r // 4 * 3 and iy < r // 2)
                        or (r // 4 <= ix < r // 4 * 3 and r // 4 <= iy < r // 2
                            and iz < r // 3)):
                        continue
                    pts.append([lo[0] + ix * (hi[0] - lo[0]) / r,
                                lo[1] + iy * (hi[1] - lo[1]) / r,
                                lo[2] + iz * (hi[2] - lo[2]) / r])
        p = torch.tensor(pts, dtype=torch.float32)
        with torch.no_grad():
            vals = dec(z_cut[b:b + 1], z_style[b:b + 1],
                       encode_offsets(p[None], bodies.anchors[b:b + 1]))[0]
        items = [(q, vals[i]) for i, q in enumerate(pts)]
        if cfg.mirror_x:
            items += [([-q[0], q[1], q[2]], vals[i]) for i, q in enumerate(pts)]
        total, exist = 0.0, False
        for q, val in items:
            best, best_lab = math.inf, -1
            for v in range(bodies.num_verts):
                lab = int(labels[b, v])
                if lab < 0:
                    continue
                d = math.dist(q, bodies.verts[b, v].tolist())
                d = d if d >= cfg.min_dist else 9999.0
                if d < best:
                    best, best_lab = d, lab
            target = best_lab in TARGET_LABELS[garment]
            exist |= target
            if best < cfg.tau:
                total += abs(float(val)) if target else abs(float(val) - cfg.d_max)
        out.append(total / len(items) * exist)
    return torch.tensor(out)


@pytest.mark.parametrize("garment", GARMENTS)
def test_densepose_loss_against_loops(setup, garment):
    bodies, _, _, labels = setup
    decs = tiny_decoders()
    z_cut, z_style = random_codes(3, requires_grad=False)
    config = LossConfig(resolution=6)
    fast = densepose_loss(z_cut, z_style, {garment: decs[garment]}, {garment: bodies},
                          labels.cloth, config)[garment]
    ref = _loop_dp_loss(decs[garment], z_cut[garment], z_style[garment], bodies, labels.cloth,
                        garment, config.garments[garment], 6)
    assert ref.abs().sum() > 0
    torch.testing.assert_close(fast, ref, atol=1e-6, rtol=1e-5)


def test_grid_offset_shifts_the_query_grid_and_the_fast_loss_follows(setup):
    """``LossConfig.grid_jitter``'s per-sample shift: the grid moves by ``offset * step``
    (its box size and point count unchanged), a zero shift is the release's grid, and the
    fast loss still equals the dense reference on the shifted grid."""
    bodies, _, _, labels = setup
    offset = torch.rand(3, 3, generator=torch.Generator().manual_seed(8))
    cfg = RELEASE_GARMENT_LOSS["uppercloth"]
    plain = garment_query_points("uppercloth", bodies, cfg)
    moved = garment_query_points("uppercloth", bodies, cfg, offset=offset)
    zero = garment_query_points("uppercloth", bodies, cfg, offset=torch.zeros(3, 3))
    torch.testing.assert_close(zero.points, plain.points, atol=0, rtol=0)
    assert moved.points.shape == plain.points.shape
    torch.testing.assert_close(moved.step, plain.step)
    torch.testing.assert_close(moved.points - plain.points,
                               (offset * plain.step)[:, None, :].expand_as(plain.points),
                               atol=1e-6, rtol=0)
    with pytest.raises(ValueError, match=r"grid offset is \(3, 2\)"):
        garment_query_points("uppercloth", bodies, cfg, offset=torch.zeros(3, 2))

    decs = tiny_decoders(seed=9)
    all_bodies = dict.fromkeys(GARMENTS, bodies)
    z_cut, z_style = random_codes(3, seed=10, requires_grad=False)
    fast = densepose_loss(z_cut, z_style, decs, all_bodies, labels.cloth, offset=offset)
    dense = dense_reference_loss(z_cut, z_style, decs, all_bodies, labels.cloth,
                                 offset=offset, collapsed=True)
    unshifted = densepose_loss(z_cut, z_style, decs, all_bodies, labels.cloth)
    for g in GARMENTS:
        torch.testing.assert_close(fast[g], dense[g], atol=1e-7, rtol=1e-5)
    assert any(not torch.allclose(fast[g], unshifted[g]) for g in GARMENTS)


def test_fast_loss_equals_dense_reference_values_and_gradients(setup):
    bodies, _, _, labels = setup
    decs = tiny_decoders(seed=4)
    all_bodies = dict.fromkeys(GARMENTS, bodies)
    z_cut, z_style = random_codes(3, seed=5)
    fast = densepose_loss(z_cut, z_style, decs, all_bodies, labels.cloth)
    leaves = [*z_cut.values(), *z_style.values()]
    grads_fast = torch.autograd.grad(sum(v.sum() for v in fast.values()), leaves,
                                     allow_unused=True)
    for collapsed in (False, True):
        dense = dense_reference_loss(z_cut, z_style, decs, all_bodies, labels.cloth,
                                     collapsed=collapsed)
        grads = torch.autograd.grad(sum(v.sum() for v in dense.values()), leaves,
                                    allow_unused=True)
        for g in GARMENTS:
            torch.testing.assert_close(fast[g], dense[g], atol=1e-7, rtol=1e-5)
        for a, b in zip(grads_fast, grads, strict=True):
            if a is None or b is None:
                assert a is None or not a.abs().any()
                continue
            torch.testing.assert_close(a, b, atol=1e-7, rtol=1e-4)
    assert all(bool((v > 0).any()) for v in fast.values())


@pytest.mark.parametrize("garment", ["coat", "shoes", "skirts"])
def test_grid_search_finds_the_all_pairs_nearest_of_near_points(setup, garment):
    from clothwild.train.losses import _compact_labelled, _near_labelled_vertex

    bodies, _, _, labels = setup
    cfg = RELEASE_GARMENT_LOSS[garment]
    q = garment_query_points(garment, bodies, cfg, 21)
    lv, ll, ok = _compact_labelled(bodies.verts, labels.cloth)
    dist, lab = _near_labelled_vertex(q, lv, ll, ok, cfg.tau, cfg.min_dist)
    ref_d, ref_l = nearest_labelled_vertex(q.points, bodies.verts, labels.cloth, cfg.min_dist)
    near = ref_d < cfg.tau
    assert int(near.sum()) > 100
    assert torch.equal(dist < cfg.tau, near)
    assert torch.equal(dist[near], ref_d[near]) and torch.equal(lab[near], ref_l[near])


def test_existence_through_far_query_points_as_the_release(setup):
    """A target label that is the nearest label only of far grid points still switches the
    garment on (the release's ``cloth_exist``); the fast path then searches all pairs."""
    bodies, bones, _, _ = setup
    extra = torch.tensor([0.09, -0.6, 0.3]).expand(3, 1, 3)
    verts = torch.cat([bodies.verts, extra], dim=1)
    body = CanonicalBatch(verts, bodies.joints, bodies.anchors)
    labels = torch.full((3, verts.shape[1]), -1)
    feet = torch.as_tensor(np.isin(bones, [7, 8, 10, 11]))
    labels[:, :-1][:, feet] = 0
    labels[1, -1] = 5  # sample 1: a shoe label far above the feet
    decs = tiny_decoders(seed=6)
    z_cut, z_style = random_codes(3, seed=7, requires_grad=False)
    args = ({"shoes": decs["shoes"]}, {"shoes": body}, labels)
    fast = densepose_loss(z_cut, z_style, *args)["shoes"]
    dense = dense_reference_loss(z_cut, z_style, *args)["shoes"]
    torch.testing.assert_close(fast, dense, atol=1e-7, rtol=1e-5)
    assert fast[0] == 0 and fast[2] == 0 and fast[1] > 0


def test_absent_garment_costs_nothing_and_keeps_the_graph(setup):
    bodies, _, batch, _ = setup
    labels = VertexLabels.from_batch(batch, bodies.num_verts).cloth.clone()
    labels[labels == 4] = 0  # no skirt anywhere
    decs = tiny_decoders()
    z_cut, z_style = random_codes(3)
    loss = densepose_loss(z_cut, z_style, {"skirts": decs["skirts"]}, {"skirts": bodies},
                          labels)["skirts"]
    assert torch.equal(loss, torch.zeros(3))
    (grad,) = torch.autograd.grad(loss.sum(), z_style["skirts"])
    assert not grad.any()


# ----------------------------------------------------------------------------- toy decoder


def _set(layer, weight: torch.Tensor, bias: torch.Tensor) -> None:
    """Set a weight-normalised layer to the exact matrix ``weight`` (zero rows: g = 0)."""
    out, inp = weight.shape
    v = torch.where(weight.abs().sum(1, keepdim=True) > 0, weight, torch.ones_like(weight))
    g = torch.where(weight.abs().sum(1) > 0, torch.linalg.vector_norm(v, dim=1),
                    torch.zeros(out))
    layer.weight_v.copy_(v.reshape(layer.weight_v.shape))
    layer.weight_g.copy_(g.reshape(layer.weight_g.shape))
    layer.bias.copy_(bias)


def sleeve_decoder(k: float) -> ClothDecoder:
    """``C(p) = 0.1 - relu(0.1 - relu(k (p_x - a_0x - z_style[0] - z_cut[0])))``.

    The garment covers ``x <= s`` with ``s = a_0x + z_style[0] + z_cut[0]`` (a sleeve
    ending at ``s``): 0 there, saturating at 0.1 beyond, a ramp of width ``0.1 / k``.
    """
    dec = ClothDecoder(6, 12, K, TINY)
    c, (q0, q1), (t0, t1, t2, t3) = TINY.cloth, TINY.query, TINY.trunk

    def unit(rows: int, cols: int, entries: dict) -> torch.Tensor:
        w = torch.zeros(rows, cols)
        for (i, j), val in entries.items():
            w[i, j] = val
        return w

    def bias(n: int, val: float = 0.0) -> torch.Tensor:
        b = torch.zeros(n)
        b[0] = val
        return b

    with torch.no_grad():
        _set(dec.fc0_query, unit(q0, 3 * K, {(0, 0): 1.0}), bias(q0, 2.0))  # p_x - a0x + 2
        _set(dec.fc1_query, unit(q1, q0, {(0, 0): 1.0}), bias(q1))
        _set(dec.fc0_cloth, unit(c, 12, {(0, 0): 1.0}), bias(c, 2.0))  # z_style0 + 2
        _set(dec.fc1_cloth, unit(c, c, {(0, 0): 1.0}), bias(c))
        # fc0 input: [style (c), point (q1), z_cut (6)]
        _set(dec.fc0, unit(t0, c + q1 + 6, {(0, c): k, (0, 0): -k, (0, c + q1): -k}), bias(t0))
        _set(dec.fc1, unit(t1, t0, {(0, 0): -1.0}), bias(t1, 0.1))
        _set(dec.fc2, unit(t2, t1, {(0, 0): 1.0}), bias(t2))
        _set(dec.fc3, unit(t3, t2, {(0, 0): 1.0}), bias(t3))
        _set(dec.fc4, unit(1, t3, {(0, 0): -1.0}), torch.tensor([0.1]))
    return dec.requires_grad_(False)


def sheet_bodies(batch: int = 1) -> CanonicalBatch:
    """A flat "body": a vertex sheet at z = 0 over the upper-body box (arms along x)."""
    xs = torch.arange(-20, 21) * 0.04
    ys = torch.arange(-7, 13) * 0.04
    gx, gy = torch.meshgrid(xs, ys, indexing="ij")
    sheet = torch.stack([gx.flatten(), gy.flatten(), torch.zeros(gx.numel())], 1)
    depth = torch.tensor([[0.0, 0.0, -0.1], [0.0, 0.0, 0.1]])  # sets the box depth
    verts = torch.cat([sheet, depth])
    joints = torch.zeros(24, 3)
    joints[SMPL_JOINT_NAMES.index("right_hand"), 0] = -0.8
    joints[SMPL_JOINT_NAMES.index("left_hand"), 0] = 0.8
    joints[SMPL_JOINT_NAMES.index("pelvis"), 1] = -0.2
    joints[SMPL_JOINT_NAMES.index("spine3"), 1] = 0.1
    anchors = torch.zeros(K, 3)  # anchor 0 at the origin
    return CanonicalBatch(verts[None].expand(batch, -1, -1).clone(),
                          joints[None].expand(batch, -1, -1).clone(),
                          anchors[None].expand(batch, -1, -1).clone())


def sleeve_labels(bodies: CanonicalBatch, end: float) -> torch.Tensor:
    """Upper cloth on the sheet up to ``x = end``, non-cloth beyond, depth markers unlabelled."""
    v = bodies.verts
    labels = torch.where(v[..., 0] <= end + 1e-6, 1, 0)
    labels[:, -2:] = -1
    return labels.long()


def _codes(batch: int, s: float):
    z_cut = torch.zeros(batch, 6)
    z_style = torch.zeros(batch, 12)
    z_style[:, 0] = s
    return z_cut, z_style


def test_toy_field_is_what_it_claims():
    dec = sleeve_decoder(k=1.0)
    pts = torch.tensor([[[0.2, 0.1, 0.0], [0.45, 0.0, 0.01], [0.9, 0.0, 0.0]]])
    z_cut, z_style = _codes(1, 0.3)
    z_cut[:, 0] = 0.1
    with torch.no_grad():
        out = dec(z_cut, z_style, encode_offsets(pts, torch.zeros(1, K, 3)))
    torch.testing.assert_close(out, torch.tensor([[0.0, 0.05, 0.1]]), atol=1e-6, rtol=0)


def test_loss_is_zero_when_the_decoded_garment_matches_the_labels():
    bodies = sheet_bodies(2)
    labels = sleeve_labels(bodies, 0.6)
    dec = sleeve_decoder(k=1000.0)  # a step at x = s
    z_cut, z_style = _codes(2, 0.6)
    config = LossConfig()
    queries = garment_query_points("uppercloth", bodies, config.garments["uppercloth"])
    dist, lab = nearest_labelled_vertex(queries.points, bodies.verts, labels)
    near = dist < 0.03
    assert int((near & (lab == 1)).sum()) > 50 and int((near & (lab == 0)).sum()) > 50
    loss = densepose_loss({"uppercloth": z_cut}, {"uppercloth": z_style},
                          {"uppercloth": dec}, {"uppercloth": bodies}, labels)["uppercloth"]
    assert torch.equal(loss, torch.zeros(2))
    # a shorter or longer garment is penalised
    for s in (0.45, 0.75):
        z_cut, z_style = _codes(2, s)
        loss = densepose_loss({"uppercloth": z_cut}, {"uppercloth": z_style},
                              {"uppercloth": dec}, {"uppercloth": bodies}, labels)["uppercloth"]
        assert bool((loss > 1e-4).all())


def _fit_sleeve(end: float, start: float, steps: int = 30) -> tuple[float, float]:
    """Gradient of L_dp w.r.t. the sleeve code at ``start``, and the code after Adam."""
    bodies = sheet_bodies(1)
    labels = sleeve_labels(bodies, end)
    dec = sleeve_decoder(k=1.0)
    z_cut, z_style = _codes(1, start)
    z = torch.nn.Parameter(z_style)
    opt = torch.optim.Adam([z], lr=0.01)
    first = None
    for _ in range(steps):
        loss = densepose_loss({"uppercloth": z_cut}, {"uppercloth": z}, {"uppercloth": dec},
                              {"uppercloth": bodies}, labels)["uppercloth"].mean()
        opt.zero_grad()
        loss.backward()
        if first is None:
            first = float(z.grad[0, 0])
            assert not z.grad[0, 1:].any()  # the field ignores the other dimensions
        opt.step()
    return first, float(z.detach()[0, 0])


def test_gradient_moves_the_code_toward_the_labelled_sleeve_length():
    grad_long, s_long = _fit_sleeve(end=0.6, start=0.4)
    grad_short, s_short = _fit_sleeve(end=0.2, start=0.4)
    assert grad_long < 0 < grad_short  # longer sleeve labels -> s grows, shorter -> shrinks
    # the optimum lies between the last positive and the first negative grid column (the
    # toy ramp is 10 cm wide, the grid spacing 7.6 cm)
    assert s_long > 0.5
    assert s_short < 0.25


# ----------------------------------------------------------------------------- other terms


def test_regulariser_against_loops(setup):
    _, _, _, labels = setup
    z_cut, z_style = random_codes(3, seed=7, requires_grad=False)
    config = LossConfig()
    got = regulariser_loss(z_cut, z_style, labels.cloth, config)
    cut = style = 0.0
    for g in GARMENTS:
        w = config.garments[g].reg_weight
        for zs, which in ((z_cut[g], "cut"), (z_style[g], "style")):
            if zs.shape[1] == 0:
                continue
            acc = 0.0
            for b in range(3):
                present = any(int(lab) in TARGET_LABELS[g] for lab in labels.cloth[b])
                acc += sum(float(x) ** 2 for x in zs[b]) if present else 0.0
            term = w * acc / zs.numel()
            cut, style = (cut + term, style) if which == "cut" else (cut, style + term)
    assert float(got) == pytest.approx((cut + style) / 2, rel=1e-6)


def test_existence_loss_against_loops(setup):
    _, _, _, labels = setup
    gen = torch.Generator().manual_seed(8)
    logits = torch.randn(3, 5, generator=gen)
    targets = existence_targets(labels.cloth)
    valid = existence_valid(labels.part)
    got = existence_loss(logits, targets, valid)
    groups = {"uppercloth": {0, 1, *range(14, 22)}, "coat": {0, 1, *range(14, 22)},
              "pants": set(range(6, 14)), "skirts": set(range(6, 14)), "shoes": {4, 5}}
    terms = []
    for b in range(3):
        for i, g in enumerate(GARMENTS):
            if not any(int(p) in groups[g] for p in labels.part[b]):
                continue
            t = float(any(int(lab) == i + 1 for lab in labels.cloth[b]))
            c = 1 / (1 + math.exp(-float(logits[b, i])))
            terms.append(-(t * math.log(c) + (1 - t) * math.log(1 - c)))
    assert float(got) == pytest.approx(sum(terms) / len(terms), rel=1e-6)
    assert float(existence_loss(logits, targets, torch.zeros_like(valid))) == 0.0


def test_gender_loss_against_loops():
    logits = torch.tensor([[0.3, -1.0], [2.0, 0.5], [0.1, 0.2], [-0.4, 0.9]])
    gender = torch.tensor([0, -1, 1, 1])
    ref = []
    for b in (0, 2, 3):
        p = [math.exp(float(x)) for x in logits[b]]
        ref.append(-math.log(p[int(gender[b])] / sum(p)))
    assert float(gender_loss(logits, gender)) == pytest.approx(sum(ref) / 3, rel=1e-6)
    assert float(gender_loss(logits, torch.full((4,), -1))) == 0.0


def test_silhouette_loss_against_loops():
    gen = torch.Generator().manual_seed(9)
    b, n, h, w, d_max = 2, 80, 6, 5, 0.1
    values = (torch.rand(b, n, generator=gen) * 0.12).requires_grad_(True)
    pixels = torch.rand(b, n, 2, generator=gen) * torch.tensor([w + 2.0, h + 2.0]) - 1.0
    mask = torch.randint(-1, 2, (b, h, w), generator=gen)
    mask[1] = torch.where(mask[1] == 1, 0, mask[1])  # no garment in sample 1
    got = silhouette_loss(values, pixels, mask, d_max)
    for s in range(b):
        cells: dict = {}
        for j in range(n):
            x, y = int(pixels[s, j, 0]), int(pixels[s, j, 1])  # truncation
            if 0 <= x < w and 0 <= y < h:
                cells.setdefault((y, x), []).append(float(values[s, j].detach()))
        total = 0.0
        for y in range(h):
            for x in range(w):
                vals = cells.get((y, x))
                m = int(mask[s, y, x])
                if m == 1:
                    total += abs(min(vals)) if vals else 0.0
                elif m == 0:
                    total += abs(max(vals) - d_max) if vals else 0.0
        exist = bool((mask[s] == 1).any())
        assert float(got[s].detach()) == pytest.approx(total / (h * w) * exist, abs=1e-7)
    got.sum().backward()
    assert values.grad is not None and values.grad.abs().sum() > 0


# ----------------------------------------------------------------------------- total


def _output(batch_size: int, seed: int = 0) -> ClothNetOutput:
    z_cut, z_style = random_codes(batch_size, seed=seed)
    gen = torch.Generator().manual_seed(seed + 1)
    return ClothNetOutput(z_cut, z_style,
                          torch.randn(batch_size, 5, generator=gen).requires_grad_(True),
                          torch.randn(batch_size, 2, generator=gen).requires_grad_(True))


def test_total_loss_combines_the_terms_with_the_release_weights(setup):
    bodies, _, batch, labels = setup
    decs = tiny_decoders(seed=10)
    out = _output(3, seed=11)
    all_bodies = dict.fromkeys(GARMENTS, bodies)
    terms = clothwild_loss(out, batch, decs, all_bodies)
    per = densepose_loss(out.z_cut, out.z_style, decs, all_bodies, labels.cloth)
    dp = sum(per.values()).mean()
    reg = regulariser_loss(out.z_cut, out.z_style, labels.cloth)
    ex = existence_loss(out.existence_logits, existence_targets(labels.cloth),
                        existence_valid(labels.part))
    ge = gender_loss(out.gender_logits, batch["gender"])
    torch.testing.assert_close(terms.dp, dp)
    torch.testing.assert_close(terms.total, dp + 0.1 * reg + 0.01 * ex + 0.01 * ge)
    assert terms.silhouette is None and set(terms.as_floats()) == {
        "total", "dp", "reg", "existence", "gender"}
    terms.total.backward()
    assert out.existence_logits.grad is not None and out.gender_logits.grad is not None
    assert all(out.z_style[g].grad is not None for g in GARMENTS)
    # presence gates the regulariser: a garment absent from every sample gets no pull
    present = {g: bool(garment_present(labels.cloth, g).any()) for g in GARMENTS}
    assert present["uppercloth"] and present["shoes"]
    cloth = labels.cloth.clone()
    for i in range(len(cloth)):  # take the upper cloth off every sample
        cloth[i][torch.isin(cloth[i], torch.as_tensor(sorted(TARGET_LABELS["uppercloth"])))] = 0
    gone = {g: bool(garment_present(cloth, g).any()) for g in GARMENTS}
    assert not gone["uppercloth"] and any(gone.values())
    cut = {g: v.detach().clone().requires_grad_(True) for g, v in out.z_cut.items()}
    style = {g: v.detach().clone().requires_grad_(True) for g, v in out.z_style.items()}
    regulariser_loss(cut, style, cloth).backward()
    for g in GARMENTS:
        pulled = style[g].grad is not None and bool(style[g].grad.abs().sum() > 0)
        assert pulled == gone[g], g
    # grid_jitter takes L_dp on the grid shifted by the batch's offsets, and needs them
    jitter = LossConfig(grid_jitter=True)
    offset = torch.rand(3, 3, generator=torch.Generator().manual_seed(3))
    shifted = clothwild_loss(out, {**batch, "grid_offset": offset}, decs, all_bodies, jitter)
    per = densepose_loss(out.z_cut, out.z_style, decs, all_bodies, labels.cloth,
                         offset=offset)
    torch.testing.assert_close(shifted.dp, sum(per.values()).mean())
    with pytest.raises(ValueError, match="grid_jitter needs batch"):
        clothwild_loss(out, batch, decs, all_bodies, jitter)


def test_total_loss_with_silhouette_and_validation(setup):
    bodies, _, batch, _ = setup
    decs = tiny_decoders(seed=12)
    out = _output(3, seed=13)
    q = garment_query_points("pants", bodies, RELEASE_GARMENT_LOSS["pants"])
    pixels = q.points[..., :2] * 100 + torch.tensor([96.0, 128.0])
    mask = torch.zeros(3, 256, 192, dtype=torch.long)
    mask[:, 150:250, 60:130] = 1
    sil = {"pants": SilhouetteTarget(pixels, mask)}
    terms = clothwild_loss(out, batch, {"pants": decs["pants"]}, {"pants": bodies},
                           silhouette=sil)
    assert terms.silhouette is not None and float(terms.silhouette.detach()) > 0
    base = clothwild_loss(out, batch, {"pants": decs["pants"]}, {"pants": bodies})
    torch.testing.assert_close(terms.total, base.total + terms.silhouette)
    # a sample whose parsing lacks the garment is not decoded: the term and its gradients
    # equal decoding every sample and zeroing that one's loss
    mask[1] = 0
    mask[1, :5] = -1
    terms = clothwild_loss(out, batch, {"pants": decs["pants"]}, {"pants": bodies},
                           silhouette={"pants": SilhouetteTarget(pixels, mask)})
    values = batched_forward(decs["pants"], q.decode.to(bodies.anchors.dtype), bodies.anchors,
                             out.z_cut["pants"], out.z_style["pants"])
    slow = silhouette_loss(values[:, q.source], pixels, mask,
                           RELEASE_GARMENT_LOSS["pants"].d_max)
    assert float(slow[1].detach()) == 0.0 and float(slow[0].detach()) > 0
    torch.testing.assert_close(terms.silhouette, slow.mean())
    grads = torch.autograd.grad(terms.silhouette, [out.z_cut["pants"], out.z_style["pants"]])
    slow_grads = torch.autograd.grad(slow.mean(), [out.z_cut["pants"], out.z_style["pants"]])
    for a, b in zip(grads, slow_grads, strict=True):
        torch.testing.assert_close(a, b)
    assert float(grads[1][1].abs().sum()) == 0.0 and float(grads[1][0].abs().sum()) > 0
    mask[:] = 0  # nobody shows it: no term at all, and no decoding
    none = clothwild_loss(out, batch, {"pants": decs["pants"]}, {"pants": bodies},
                          silhouette={"pants": SilhouetteTarget(pixels, mask)})
    assert none.silhouette is not None and float(none.silhouette.detach()) == 0.0
    with pytest.raises(ValueError, match="vertex count"):
        clothwild_loss(out, batch, {}, {})
    with pytest.raises(ValueError, match="five garments"):
        LossConfig(garments={"uppercloth": RELEASE_GARMENT_LOSS["uppercloth"]})
    with pytest.raises(ValueError, match="tau"):
        replace(RELEASE_GARMENT_LOSS["coat"], tau=0.0)


@pytest.mark.parametrize("garment", ["coat", "skirts"])
def test_canonical_batch_from_a_body_model(smpl_body, garment):
    from clothwild.body.model import BodyShape
    from clothwild.train.losses import canonical_batch

    shapes = [BodyShape("neutral", (0.5,) + (0.0,) * 9), BodyShape("neutral")]
    index = np.arange(0, 40, 4)
    batch = canonical_batch(smpl_body, shapes, garment, index)
    assert batch.verts.shape == (2, smpl_body.num_verts, 3) and batch.anchors.shape == (2, 10, 3)
    kind = "astar" if garment == "skirts" else "tpose"
    body = smpl_body.canonical(shapes[0], kind)
    torch.testing.assert_close(batch.verts[0], body.verts.float())
    torch.testing.assert_close(batch.anchors[0], body.verts[index].float())
    torch.testing.assert_close(batch.joints[0, SMPL_JOINT_NAMES.index("spine3")],
                               body.named_joints["spine3"].float())
    b_min, b_max = query_box(garment, batch.joints.double(), batch.verts.double(),
                             batch.surface_mask)
    lo, hi = garment_box(garment, body)
    np.testing.assert_allclose(b_min[0].numpy(), lo, atol=1e-6)
    np.testing.assert_allclose(b_max[0].numpy(), hi, atol=1e-6)


def test_project_points_is_the_crop_pinhole():
    from clothwild.train.losses import project_points

    pts = torch.tensor([[[0.1, -0.2, 2.0], [0.0, 0.0, 4.0]]])
    # the release's crop camera: focal 5000, principal point (96, 128) = (x, y)
    expected = torch.tensor([[[0.1 / 2 * 5000 + 96, -0.2 / 2 * 5000 + 128], [96.0, 128.0]]])
    assert torch.allclose(project_points(pts), expected)
    got = project_points(pts, focal=(10.0, 20.0), princpt=(1.0, 2.0))
    assert torch.allclose(got[0, 0], torch.tensor([0.1 / 2 * 10 + 1, -0.2 / 2 * 20 + 2]))
