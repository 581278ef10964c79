"""The DeepFashion2 loader: union boxes, stride, category mapping (clothwild.data.deepfashion2)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from data_fixtures import write_df2_fixture

from clothwild.data import DataError, DeepFashion2Dataset, load_dataset
from clothwild.data.deepfashion2 import (
    DF2_CATEGORIES,
    DF2_TO_GARMENT,
    df2_garment_presence,
    df2_garments,
    read_df2_annotation,
)


@pytest.fixture(scope="module")
def df2_root(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    root = tmp_path_factory.mktemp("df2")
    return root, write_df2_fixture(root)


def test_category_mapping() -> None:
    assert set(DF2_TO_GARMENT) == set(DF2_CATEGORIES) == set(range(1, 14))
    assert df2_garments([1, 2, 5, 6]) == ("uppercloth",)
    assert df2_garments([4, 3]) == ("coat",)
    assert df2_garments([8, 7, 9]) == ("pants", "skirts")
    assert df2_garments([10, 11, 12, 13]) == ()
    assert df2_garment_presence([9, 1]).tolist() == [1, 0, 0, 1, 0]
    with pytest.raises(ValueError, match="category 14"):
        df2_garments([14])


def test_stride_keeps_every_fourth_annotation(df2_root: tuple[Path, dict]) -> None:
    root, _ = df2_root
    ds = load_dataset("deepfashion2", root, "train", augment=False)
    assert [r.meta["image_id"] for r in ds.records] == ["000004", "000008"]
    assert ds.skipped["stride"] == 6
    every = DeepFashion2Dataset(root, "train", stride=1)
    assert len(every) == 8
    third = DeepFashion2Dataset(root, "train", stride=3)
    assert [r.meta["image_id"] for r in third.records] == ["000003", "000006"]
    users = DeepFashion2Dataset(root, "train", stride=4, sources=("user",))
    assert [r.meta["image_id"] for r in users.records] == ["000004"]
    with pytest.raises(ValueError, match="stride=0"):
        DeepFashion2Dataset(root, "train", stride=0)


def test_union_box_labels_gender_and_garments(df2_root: tuple[Path, dict]) -> None:
    root, expected = df2_root
    ds = DeepFashion2Dataset(root, "train")
    first, second = ds[0], ds[1]
    np.testing.assert_allclose(first.meta["bbox_raw"], expected["union_000004"])
    assert first.cloth_label.tolist() == expected["labels"]
    assert first.meta["garments"] == ("uppercloth", "pants")
    assert first.meta["categories"] == (1, 8)  # item1, item2 in numeric order
    assert first.gender == 1 and first.keypoints is None
    assert second.meta["garments"] == ("coat",) and second.gender == -1
    assert second.meta["source"] == "shop"
    assert first.image.shape == (256, 192, 3)


def test_malformed_annotation_is_named(tmp_path: Path) -> None:
    path = tmp_path / "000001.json"
    path.write_text(json.dumps({"item1": {"category_id": 1}}))
    with pytest.raises(DataError, match=r"000001\.json: item1 has no 'bounding_box'"):
        read_df2_annotation(path)
    path.write_text(json.dumps({"item1": {"category_id": 99, "bounding_box": [0, 0, 1, 1]}}))
    with pytest.raises(DataError, match="category_id 99"):
        read_df2_annotation(path)
    path.write_text("[1, 2")
    with pytest.raises(DataError, match="malformed JSON"):
        read_df2_annotation(path)


def test_a_box_beyond_the_image_is_refused_on_load(tmp_path: Path) -> None:
    """DeepFashion2's annotations hold no image size, so its union box was never checked
    against the image: a box of another image (or convention) cropped the wrong pixels
    without a word. It is checked once the image is read, naming the file."""
    root = tmp_path / "df2"
    write_df2_fixture(root)
    anno = root / "train" / "annos" / "000004.json"
    doc = json.loads(anno.read_text())
    doc["item1"]["bounding_box"] = [10, 10, 400, 60]  # the fixture's images are 96x128
    anno.write_text(json.dumps(doc))
    ds = DeepFashion2Dataset(root, "train")
    with pytest.raises(DataError, match=r"000004\.jpg: person box: box \[x, y, w, h\] = "
                                        r"\[10\.0, 10\.0, 390\.0, 110\.0\] reaches beyond the "
                                        r"96x128 image"):
        ds.get(0)
    assert ds.get(1).meta["image_id"] == "000008"  # the others load as before
