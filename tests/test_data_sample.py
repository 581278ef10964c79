"""Sample batching, label rules and parsing PNG formats (clothwild.data.sample / labels /
parsing / densepose)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from data_fixtures import write_densepose, write_parsing

from clothwild.data.densepose import DensePoseConvention, load_densepose
from clothwild.data.labels import (
    cloth_labels_from_lip,
    parse_gender,
    relabel_coat_without_upper,
)
from clothwild.data.parsing import lip_palette, lookup_parsing, read_parsing
from clothwild.data.sample import DP_POINTS, DataError, DataFileNotFoundError, Sample, collate


def _sample(n: int, seed: int = 0, keypoints: bool = True) -> Sample:
    rng = np.random.default_rng(seed)
    return Sample(
        image=rng.random((256, 192, 3), dtype=np.float32),
        box=np.array([1, 2, 3, 4], dtype=np.float32),
        crop_to_image=np.eye(2, 3),
        dp_xy=rng.uniform(0, 190, size=(n, 2)).astype(np.float32),
        dp_vertex=np.arange(n, dtype=np.int64) + 1000,
        dp_part=np.full(n, 2, dtype=np.int64),
        cloth_label=np.arange(n, dtype=np.int64) % 6 - 1,
        gender=1,
        keypoints=np.ones((17, 3), dtype=np.float32) if keypoints else None,
        meta={"n": n},
    )


def test_collate_pads_to_196_with_mask() -> None:
    samples = [_sample(3), _sample(300, 1), _sample(0, 2, keypoints=False)]
    batch = collate(samples, generator=torch.Generator().manual_seed(0))
    assert batch["image"].shape == (3, 3, 256, 192)
    assert batch["dp_xy"].shape == (3, DP_POINTS, 2)
    for key in ("dp_vertex", "dp_part", "cloth_label", "dp_mask"):
        assert batch[key].shape == (3, DP_POINTS)
    assert batch["dp_vertex"].dtype == torch.int64 and batch["dp_mask"].dtype == torch.bool
    mask = batch["dp_mask"]
    assert mask[0, :3].all() and not mask[0, 3:].any()
    assert mask[1].all() and not mask[2].any()
    # Few points: every point once, in order, then draws from the same points.
    assert batch["dp_vertex"][0, :3].tolist() == [1000, 1001, 1002]
    assert set(batch["dp_vertex"][0].tolist()) <= {1000, 1001, 1002}
    assert set(batch["dp_vertex"][1].tolist()) <= set(range(1000, 1300))
    assert (batch["cloth_label"][2] == -1).all()
    assert batch["keypoints_valid"].tolist() == [True, True, False]
    assert batch["gender"].tolist() == [1, 1, 1]
    assert [m["n"] for m in batch["meta"]] == [3, 300, 0]
    # Rows stay consistent: the drawn xy belongs to the drawn vertex.
    idx = batch["dp_vertex"][1] - 1000
    np.testing.assert_allclose(batch["dp_xy"][1].numpy(), samples[1].dp_xy[idx.numpy()])


def test_collate_is_deterministic_given_a_generator() -> None:
    samples = [_sample(5), _sample(250, 1)]
    a = collate(samples, generator=torch.Generator().manual_seed(7))
    b = collate(samples, generator=torch.Generator().manual_seed(7))
    c = collate(samples, generator=torch.Generator().manual_seed(8))
    assert torch.equal(a["dp_vertex"], b["dp_vertex"])
    assert not torch.equal(a["dp_vertex"], c["dp_vertex"])
    with pytest.raises(ValueError, match="empty batch"):
        collate([])


def test_lip_ids_to_cloth_labels() -> None:
    lip = np.array([0, 1, 2, 5, 6, 7, 9, 12, 13, 14, 18, 19, 20, 255, -1])
    assert cloth_labels_from_lip(lip).tolist() == [-1, 0, 0, 1, 0, 2, 3, 4, 0, 0, 5, 5, -1, -1, -1]


def test_coat_relabelled_only_without_upper_cloth() -> None:
    assert relabel_coat_without_upper(np.array([2, 2, 3, -1])).tolist() == [1, 1, 3, -1]
    assert relabel_coat_without_upper(np.array([2, 1, 3])).tolist() == [2, 1, 3]


def test_gender_parsing() -> None:
    assert [parse_gender(v, "x") for v in ("male", "Female", "m", "f", "neutral", None)] == [
        0,
        1,
        0,
        1,
        -1,
        -1,
    ]
    with pytest.raises(DataError, match=r"g\.json \['7'\].*'robot'"):
        parse_gender("robot", "g.json ['7']")


@pytest.mark.parametrize("mode", ["L", "P", "P-odd", "RGB"])
def test_parsing_formats_keep_the_ids(tmp_path: Path, mode: str) -> None:
    ids = (np.arange(12 * 10).reshape(12, 10) % 20).astype(np.uint8)
    path = tmp_path / f"p_{mode}.png"
    write_parsing(path, ids, mode)
    np.testing.assert_array_equal(read_parsing(path), ids)


def test_parsing_errors(tmp_path: Path) -> None:
    with pytest.raises(DataFileNotFoundError, match="missing.png"):
        read_parsing(tmp_path / "missing.png")
    from PIL import Image

    odd = np.zeros((4, 4, 3), dtype=np.uint8)
    odd[0, 0] = (1, 2, 3)
    Image.fromarray(odd).save(tmp_path / "odd.png")
    with pytest.raises(DataError, match=r"odd\.png.*\(1, 2, 3\)"):
        read_parsing(tmp_path / "odd.png")
    (tmp_path / "junk.png").write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    with pytest.raises(DataError, match="junk.png"):
        read_parsing(tmp_path / "junk.png")
    assert lip_palette(3).tolist() == [[0, 0, 0], [128, 0, 0], [0, 128, 0]]


def test_parsing_lookup_frames() -> None:
    parsing = np.arange(6 * 4).reshape(6, 4)
    pts = np.array([[0.0, 0.0], [3.0, 5.0], [4.0, 0.0], [-1.0, 2.0]])
    assert lookup_parsing(parsing, pts, "image").tolist() == [0, 23, -1, -1]
    # Box [10, 20, 8, 12] stretched onto the 4x6 PNG: (x - 10) / 2, (y - 20) / 2.
    box_pts = np.array([[10.0, 20.0], [16.0, 30.0]])
    assert lookup_parsing(parsing, box_pts, "box", np.array([10, 20, 8, 12])).tolist() == [0, 23]


def test_densepose_box_convention_and_errors(tmp_path: Path) -> None:
    path = tmp_path / "dp.npz"
    write_densepose(
        path,
        np.array([[20.0, 10.0], [80.0, 130.0]]),
        (20, 10, 60, 120),
        parts=[1, 24],
        vertices=[0, 6889],
    )
    dp = load_densepose(path, np.array([20, 10, 60, 120]), num_vertices=6890)
    np.testing.assert_allclose(dp.xy, [[20, 10], [80, 130]], atol=1e-4)
    assert dp.part.tolist() == [1, 24] and dp.vertex.tolist() == [0, 6889]
    with pytest.raises(DataError, match="smpl_v_idx up to 6889"):
        load_densepose(path, np.array([20, 10, 60, 120]), num_vertices=100)
    raw = load_densepose(path, np.zeros(4), DensePoseConvention(frame="image"))
    assert raw.xy[1, 0] == pytest.approx(255.0)
    np.savez(tmp_path / "bad.npz", dp_x=np.zeros(2), dp_y=np.zeros(2), dp_I=np.ones(2))
    with pytest.raises(DataError, match=r"bad\.npz: missing key\(s\) smpl_v_idx"):
        load_densepose(tmp_path / "bad.npz", np.zeros(4))
    np.savez(
        tmp_path / "obj.npz",
        dp_x=np.zeros(2),
        dp_y=np.zeros(2),
        dp_I=np.ones(2),
        smpl_v_idx=np.array([{"a": 1}, None], dtype=object),
    )
    with pytest.raises(DataError, match="obj.npz.*pickled"):
        load_densepose(tmp_path / "obj.npz", np.zeros(4))


def test_release_npz_with_pickled_fg_mask_is_read_without_unpickling(tmp_path: Path) -> None:
    path = tmp_path / "release.npz"
    rle = np.array({"size": [4, 4], "counts": "abc"}, dtype=object)
    np.savez(
        path,
        dp_x=np.array([5.0, 6.0]),
        dp_y=np.array([7.0, 8.0]),
        dp_I=np.array([0, 3]),
        dp_U=np.zeros(2),
        dp_V=np.zeros(2),
        smpl_v_idx=np.array([1, 2]),
        dp_fg=rle,
    )
    dp = load_densepose(path, np.zeros(4), DensePoseConvention(frame="image"))
    # The I = 0 point is background and dropped; the rest are image pixels.
    np.testing.assert_allclose(dp.xy, [[6.0, 8.0]])
    assert dp.part.tolist() == [3] and dp.vertex.tolist() == [2] and len(dp) == 1
