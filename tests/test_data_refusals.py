"""Data files that were read wrongly without a word, or crashed with a raw traceback,
are refused with an error that names the file and what was expected."""

from __future__ import annotations

import json
import pickle
import re
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from clothwild.data import load_dataset
from clothwild.data.coco import CocoDataset
from clothwild.data.crop import AugmentConfig
from clothwild.data.densepose import DensePoseConvention, load_densepose
from clothwild.data.files import load_npz, read_json, split_photos
from clothwild.data.parsing import lip_palette, read_parsing
from clothwild.data.sample import DataError
from tests.data_fixtures import COCO_SPLIT, write_coco_fixture, write_pw3d_fixture

BOX = np.array([300.0, 100.0, 200.0, 300.0])


def _dp(path: Path, x, y) -> Path:
    n = len(x)
    np.savez(path, dp_x=np.asarray(x, np.float32), dp_y=np.asarray(y, np.float32),
             dp_I=np.ones(n, np.float32), smpl_v_idx=np.arange(n, dtype=np.int32))
    return path


def test_densepose_points_in_another_frame_are_refused(tmp_path):
    """Image-pixel points read in the box frame kept 2 of 100 points (or squeezed them into
    the box's corner), and box-frame points read as pixels lay in the image's corner."""
    rng = np.random.default_rng(0)
    x, y = rng.uniform(300, 500, 100), rng.uniform(100, 400, 100)  # image pixels
    pixels = _dp(tmp_path / "pixels.npz", x, y)
    with pytest.raises(DataError, match=re.escape(f"{pixels}: ")
                       + "100 of 100 points .*outside the box frame 0..255.*frame='image'"):
        load_densepose(pixels, BOX)
    got = load_densepose(pixels, BOX, DensePoseConvention(frame="image"))
    np.testing.assert_allclose(got.xy, np.stack([x, y], 1), rtol=1e-6)
    box = _dp(tmp_path / "box.npz", rng.uniform(0, 255, 50), rng.uniform(0, 255, 50))
    assert len(load_densepose(box, BOX).xy) == 50
    with pytest.raises(DataError, match="lie outside the person box.*frame='box'"):
        load_densepose(box, BOX, DensePoseConvention(frame="image"))
    # (N, 2) arrays were flattened into 2N points
    pairs = tmp_path / "pairs.npz"
    np.savez(pairs, dp_x=np.zeros((5, 2)), dp_y=np.zeros((5, 2)), dp_I=np.ones((5, 2)),
             smpl_v_idx=np.zeros((5, 2), np.int32))
    with pytest.raises(DataError, match=r"key 'dp_x' has shape \(5, 2\); expected one "):
        load_densepose(pairs, BOX)


def _png(path: Path, array: np.ndarray, mode: str, fmt: str = "PNG") -> Path:
    Image.fromarray(array, mode).save(path, fmt)
    return path


def test_parsing_formats_are_read_by_what_the_file_says(tmp_path):
    ids = np.zeros((20, 30), np.uint8)
    ids[5:10, 5:10] = 7  # coat, whose LIP colour is grey (128, 128, 128)
    bands = ids.copy()
    bands[12:15] = 5
    # a colour parsing of background and coat only is all grey: it was read as ids 0, 128
    coloured = _png(tmp_path / "c.png", lip_palette()[ids].astype(np.uint8), "RGB")
    np.testing.assert_array_equal(read_parsing(coloured), ids)
    np.testing.assert_array_equal(read_parsing(_png(tmp_path / "g.png", ids, "L")), ids)
    # ids written into three grey channels (a colour PNG) are still ids
    np.testing.assert_array_equal(
        read_parsing(_png(tmp_path / "g3.png", np.repeat(bands[..., None], 3, 2), "RGB")),
        bands)
    opaque = np.stack([ids, np.full_like(ids, 255)], -1)
    np.testing.assert_array_equal(read_parsing(_png(tmp_path / "o.png", opaque, "LA")), ids)
    refused = (
        (_png(tmp_path / "j.jpg", ids, "L", "JPEG"), "a JPEG; expected a lossless"),
        (_png(tmp_path / "s.png", bands * 12, "L"), "hold ids 20-84; expected LIP ids 0..19"),
        (_png(tmp_path / "a.png", np.stack([ids, np.full_like(ids, 128)], -1), "LA"),
         "transparent pixels"),
    )
    for path, needle in refused:
        with pytest.raises(DataError, match=re.escape(f"{path}: ") + ".*" + re.escape(needle)):
            read_parsing(path)
    # a trace of PASCAL-style 255 "ignore" pixels stays unknown
    border = ids.copy()
    border[0, :10] = 255
    assert (read_parsing(_png(tmp_path / "b.png", border, "L")) == 255).sum() == 10


def test_npz_and_json_that_crashed_are_named(tmp_path):
    bomb = tmp_path / "bomb.npz"
    header = np.lib.format
    with zipfile.ZipFile(bomb, "w") as z:  # headers declaring a 7 TiB array
        for key in ("dp_x", "dp_y", "dp_I", "smpl_v_idx"):
            with z.open(f"{key}.npy", "w") as fh:
                header.write_array_header_1_0(fh, {"descr": "<f8", "fortran_order": False,
                                                   "shape": (10 ** 12,)})
    with pytest.raises(DataError, match=re.escape(f"{bomb}: key 'dp_x' ")):
        load_npz(bomb, ("dp_x",))
    broken = tmp_path / "broken.npz"
    broken.write_bytes(b"PK\x03\x04 not a zip at all")
    with warnings.catch_warnings():
        warnings.simplefilter("error", ResourceWarning)  # the file was left open
        with pytest.raises(DataError, match="broken.npz: not a readable .npz"):
            load_npz(broken, ("dp_x",))
    text = tmp_path / "text.npz"  # numpy: "contains pickled (object) data ... unsafely"
    text.write_text("dp_x = 1, 2, 3\n")
    with pytest.raises(DataError, match="text.npz: not a readable .npz archive \\(neither a "
                                        "zip archive of arrays") as err:
        load_npz(text, ("dp_x",))
    assert "allow_pickle" not in str(err.value) and "unsafely" not in str(err.value)
    digits = tmp_path / "digits.json"
    digits.write_text('{"width": ' + "9" * 5000 + "}")
    with pytest.raises(DataError, match="digits.json: unreadable JSON"):
        read_json(digits, "a COCO file")


def _rewrite(path: Path, edit) -> None:
    doc = json.loads(path.read_text())
    edit(doc)
    path.write_text(json.dumps(doc))


def test_coco_entries_of_the_wrong_type_or_outside_their_image(tmp_path):
    cases = (
        (lambda d: d["images"][0].update(width="abc"), "width 'abc'; expected a positive"),
        (lambda d: d["images"][0].update(height=None), "height None; expected a positive"),
        (lambda d: d["images"][0].update(id=[1]), "image id [1]; expected an integer"),
        (lambda d: d["annotations"][0].update(image_id=[1]), "image_id [1]; expected"),
        # an [x1, y1, x2, y2] box on a 200x160 image
        (lambda d: d["annotations"][0].update(bbox=[120, 40, 190, 155]),
         "reaches beyond the 200x160 image"),
    )
    for i, (edit, needle) in enumerate(cases):
        root = tmp_path / str(i)
        write_coco_fixture(root)
        ann = next(root.glob("annotations/*.json"))
        _rewrite(ann, edit)
        with pytest.raises(DataError, match=re.escape(str(ann)) + ".*" + re.escape(needle)):
            CocoDataset(root, COCO_SPLIT)


def test_pw3d_reads_its_test_split_by_default_and_refuses_bad_sequences(tmp_path):
    write_pw3d_fixture(tmp_path, name="seqA", frames=30)
    assert load_dataset("pw3d", tmp_path).split == "test"  # was train
    seq = tmp_path / "sequenceFiles" / "test" / "seqA.pkl"
    good = pickle.loads(seq.read_bytes())
    for edit, needle in (
            (lambda d: d.update(img_frame_ids=np.full(30, np.nan)), "img_frame_ids holds NaN"),
            (lambda d: d.update(img_frame_ids=np.arange(30) + 0.5), "fractional"),
            (lambda d: d.update(poses=np.array(1.0)), "poses is not a non-empty"),
            (lambda d: d.update(genders=np.array("m")), "genders is a single value"),
            (lambda d: d["poses"][0].__setitem__((0, 0), np.nan), "poses[0] holds NaN"),
            (lambda d: d.update(cam_intrinsics=np.zeros((3, 3))), "positive focal lengths")):
        bad = pickle.loads(pickle.dumps(good))
        edit(bad)
        seq.write_bytes(pickle.dumps(bad, protocol=2))
        with pytest.raises(DataError, match=re.escape(f"{seq}: ") + ".*" + re.escape(needle)):
            load_dataset("pw3d", tmp_path)


def test_negative_indices_and_draw_free_reads_of_a_training_set(tmp_path):
    write_coco_fixture(tmp_path)
    ds = CocoDataset(tmp_path, COCO_SPLIT, augment=AugmentConfig(train=True))
    last = len(ds) - 1
    np.testing.assert_array_equal(ds[-1].image, ds[last].image)  # the same draws
    plain = CocoDataset(tmp_path, COCO_SPLIT)
    np.testing.assert_array_equal(ds.get(0).image, plain[0].image)  # rng None: no draws


def test_deepfashion2_sources_take_one_name(tmp_path):
    """``sources="user"`` was a substring test (a source ``"u"`` passed)."""
    from clothwild.data.deepfashion2 import DeepFashion2Dataset
    from tests.data_fixtures import write_df2_fixture

    with pytest.raises(ValueError, match="expected values of 'user' and 'shop'"):
        DeepFashion2Dataset(tmp_path, "train", sources=("users",))
    write_df2_fixture(tmp_path)
    shop = DeepFashion2Dataset(tmp_path, "train", sources="shop")
    assert shop.sources == ("shop",) and len(shop) == 1


def test_a_split_folder_that_is_missing_is_named(tmp_path):
    """A missing data folder, a file, a wrong split: each said "images/SPLIT: no photos"."""
    with pytest.raises(FileNotFoundError, match="nope: no such folder; expected a data fol"):
        split_photos(tmp_path / "nope", "test")
    (tmp_path / "f").write_text("x")
    with pytest.raises(FileNotFoundError, match="f: a file; expected a data folder"):
        split_photos(tmp_path / "f", "test")
    with pytest.raises(FileNotFoundError, match="no 'test' split .*no images/ folder"):
        split_photos(tmp_path, "test")
    (tmp_path / "images" / "val").mkdir(parents=True)
    (tmp_path / "images" / "train").mkdir()
    with pytest.raises(FileNotFoundError, match="no 'tset' split .*its splits: train, val"):
        split_photos(tmp_path, "tset")
    with pytest.raises(FileNotFoundError, match="val: no photos"):
        split_photos(tmp_path, "val")
    for name in ("00001.png", "00002.jpg", "00000.jpg", "notes.txt"):
        (tmp_path / "images" / "val" / name).write_bytes(b"")
    assert [p.name for p in split_photos(tmp_path, "val")] == [
        "00000.jpg", "00002.jpg", "00001.png"]
