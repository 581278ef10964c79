"""The silhouette-loss ablation: crop cloth maps, posed query pixels, a training step."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
import torch

from clothwild.data import load_dataset
from clothwild.data.labels import cloth_label
from clothwild.data.parsing import lookup_parsing, parsing_in_crop
from clothwild.data.person import read_body_pose
from clothwild.data.sample import DataError, collate
from clothwild.names import GARMENTS
from clothwild.train.loop import (
    ClothNetTrainConfig,
    DataSource,
    _body_model,
    _Collate,
    sample_body_shape,
    train_clothnet,
)
from clothwild.train.losses import LossConfig, silhouette_loss
from clothwild.train.silhouette import (
    posed_body,
    posed_pixels,
    silhouette_pixels,
    silhouette_targets,
)


def test_parsing_in_crop_reads_the_nearest_parsing_pixel():
    parsing = np.arange(12, dtype=np.int64).reshape(3, 4)
    ident = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    assert np.array_equal(parsing_in_crop(parsing, "image", ident, (3, 4)), parsing)
    # crop pixel (x, y) is image point (x / 2 + 1, y / 2): a 2x zoom shifted right by one
    zoom = np.array([[0.5, 0, 1.0], [0, 0.5, 0]])
    got = parsing_in_crop(parsing, "image", zoom, (6, 8))
    rows, cols = np.mgrid[0:6, 0:8]
    pts = np.stack([cols.ravel() / 2 + 1, rows.ravel() / 2], 1)
    assert np.array_equal(got.ravel(), lookup_parsing(parsing, pts, "image"))
    assert (got[:, -1] == -1).all() and got[0, 0] == 1  # off the parsing on the right
    box = np.array([10.0, 20.0, 4.0, 3.0])  # frame "box": the PNG stretched over the box
    shift = np.array([[1.0, 0, 10.0], [0, 1.0, 20.0]])
    assert np.array_equal(parsing_in_crop(parsing, "box", shift, (3, 4), box), parsing)


def test_cloth_map_agrees_with_the_point_labels(tiny_synth):
    ds = load_dataset("synthetic", tiny_synth, "val", augment=False)
    agree = total = 0
    for i in range(len(ds)):
        s = ds[i]
        assert s.cloth_map is not None and s.cloth_map.shape == s.image.shape[:2]
        assert s.cloth_map.dtype == np.int8 and set(np.unique(s.cloth_map)) <= set(range(-1, 6))
        xy = np.rint(s.dp_xy).astype(int)
        ok = (xy[:, 0] >= 0) & (xy[:, 0] < 192) & (xy[:, 1] >= 0) & (xy[:, 1] < 256)
        agree += int((s.cloth_map[xy[ok, 1], xy[ok, 0]] == s.cloth_label[ok]).sum())
        total += int(ok.sum())
    assert total > 100 and agree / total > 0.9  # they differ only at label boundaries
    batch = collate([ds[0], ds[1]])
    assert batch["cloth_map"].shape == (2, 256, 192) and batch["cloth_map"].dtype == torch.int8


def test_read_body_pose(tiny_synth, tmp_path):
    gt = tiny_synth / "gt" / "val" / "00000000.json"
    doc = json.loads(gt.read_text())
    person = doc["people"][0]
    pose = read_body_pose(gt, person["ann_id"])
    assert pose is not None and np.allclose(pose["axis_angle"], person["pose"]["axis_angle"])
    assert np.allclose(pose["camera"]["focal"], [doc["camera"]["focal"]] * 2)
    del doc["camera"]
    (tmp_path / "nocam.json").write_text(json.dumps(doc))
    assert read_body_pose(tmp_path / "nocam.json", person["ann_id"]) is None
    doc = json.loads(gt.read_text())
    doc["camera"]["R"] = [1.0, 2.0]
    (tmp_path / "bad.json").write_text(json.dumps(doc))
    with pytest.raises(DataError, match=r"bad\.json.*wrong shape: R"):
        read_body_pose(tmp_path / "bad.json", person["ann_id"])


def test_posed_body_vertices_project_onto_their_densepose_points(tiny_synth, anny_body):
    """The posing + camera + crop chain against the rendered DensePose points."""
    from clothwild.train.loop import sample_body_shape

    ds = load_dataset("synthetic", tiny_synth, "val", augment=False)
    errors = []
    for i in range(4):
        s = ds[i]
        shape = sample_body_shape(s.meta, s.gender, anny_body)
        canon = anny_body.canonical(shape, "tpose")
        pts = canon.verts.detach()[torch.as_tensor(s.dp_vertex)]
        target = posed_body(anny_body, shape, s.meta["body_pose"])
        pix = posed_pixels(pts, canon, target, s.meta["body_pose"]["camera"], s.crop_to_image)
        errors.append(np.linalg.norm(pix.numpy() - 0.5 - s.dp_xy, axis=1))
    err = np.concatenate(errors)
    # a DensePose point is a pixel of the triangle its vertex belongs to (crop pixels are
    # 4x the 64x48 render's here), and a vertex behind another part misses by more
    assert np.median(err) < 3.0, np.median(err)


def test_a_silhouette_training_step(tiny_synth, anny_body, tmp_path):
    ds = load_dataset("synthetic", tiny_synth, "val", augment=False)
    items = [((0, 0, i), ds[i]) for i in range(2)]
    batch = _Collate(0, "anny", None, LossConfig())(items)
    pixels = batch["silhouette_pixels"]
    assert set(pixels) == set(GARMENTS)
    assert all(p.shape[0] == 2 and p.shape[2] == 2 for p in pixels.values())
    # a garment a sample's parsing lacks is not posed (NaN); the others equal posing all
    model = _body_model("anny", None)
    shapes = [sample_body_shape(m, int(g), model)
              for m, g in zip(batch["meta"], batch["gender"].tolist(), strict=True)]
    bodies = {k: [model.canonical(sh, k) for sh in shapes] for k in batch["canonical"]}
    every = silhouette_pixels(model, shapes, bodies, batch["canonical"], batch["meta"],
                              batch["crop_to_image"].double().numpy(), LossConfig())
    skipped = 0
    for g in GARMENTS:
        for i in range(2):
            if bool((batch["cloth_map"][i] == cloth_label(g)).any()):
                torch.testing.assert_close(pixels[g][i], every[g][i])
            else:
                assert bool(pixels[g][i].isnan().all()) and not every[g][i].isnan().any()
                skipped += 1
    assert 0 < skipped < 2 * len(GARMENTS)
    targets = silhouette_targets(pixels, batch["cloth_map"])
    upper = targets["uppercloth"]
    assert set(upper.mask.unique().tolist()) <= {-1, 0, 1}
    # all-saturated values: the loss is the count of garment pixels the points hit
    n = upper.pixels.shape[1]
    full = silhouette_loss(torch.full((2, n), 0.1), upper.pixels, upper.mask, 0.1)
    zero = silhouette_loss(torch.zeros(2, n), upper.pixels, upper.mask, 0.1)
    # at d_max every garment pixel hit costs d_max, at 0 every other pixel hit does, each
    # pixel once however many points hit it (per H W, and only where the mask has it)
    h, w = upper.mask.shape[1:]
    for i in range(2):
        xy = upper.pixels[i]
        ok = ~xy.isnan().any(1)
        x, y = xy[ok, 0].long(), xy[ok, 1].long()
        inside = (x >= 0) & (x < w) & (y >= 0) & (y < h)
        hit = torch.unique(y[inside] * w + x[inside])
        labels = upper.mask[i].reshape(-1)[hit]
        has = bool((upper.mask[i] == 1).any())
        assert float(full[i]) == pytest.approx(has * 0.1 * int((labels == 1).sum()) / (h * w))
        assert float(zero[i]) == pytest.approx(has * 0.1 * int((labels == 0).sum()) / (h * w))
    assert float((full + zero).sum()) > 0

    bad = [((0, 0, 0), replace(ds[0], meta={k: v for k, v in ds[0].meta.items()
                                            if k != "body_pose"}))]
    with pytest.raises(DataError, match="posed body and camera"):
        _Collate(0, "anny", None, LossConfig())(bad)

    cfg = ClothNetTrainConfig(data=(DataSource("synthetic", str(tiny_synth), "val"),),
                              batch_size=2, max_steps=1, log_every=1, threads=1,
                              silhouette=True, loss_weights={"weight_dp": 0.0})
    result = train_clothnet(cfg, tmp_path / "run", progress=False)
    assert result.steps == 1 and result.last["silhouette"] > 0
    assert np.isfinite(result.last["total"])
    header, row = (tmp_path / "run" / "log.csv").read_text().splitlines()[:2]
    assert header.split(",")[-2:] == ["silhouette", "images_per_s"]
    assert float(row.split(",")[-2]) == pytest.approx(result.last["silhouette"], rel=1e-5)


def test_silhouette_pixels_need_a_posed_body(anny_body):
    with pytest.raises(DataError, match=r"a\.jpg.*posed body and camera"):
        silhouette_pixels(anny_body, [], {}, {}, [{"image_path": "a.jpg"}], np.zeros((1, 2, 3)))
