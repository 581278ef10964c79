"""The 3DPW evaluation loader and its restricted unpickling (clothwild.data.pw3d)."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
from data_fixtures import Evil, write_pw3d_fixture

from clothwild.data import DataError, EvalSample, PW3DDataset, collate_eval, load_dataset
from clothwild.data.crop import process_box
from clothwild.data.pw3d import joints_box
from clothwild.errors import UnsafePickleError


@pytest.fixture(scope="module")
def pw3d_root(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    root = tmp_path_factory.mktemp("pw3d")
    return root, write_pw3d_fixture(root)


def test_frame_stride_and_campose_validity(pw3d_root: tuple[Path, dict]) -> None:
    root, expected = pw3d_root
    ds = load_dataset("pw3d", root, "test")
    assert isinstance(ds, PW3DDataset)
    assert [(e.frame, e.person) for e in ds.entries] == expected["entries"]
    assert ds.skipped == {"campose": 1, "box": 0}
    assert len(PW3DDataset(root, frame_stride=10)) == 12  # 6 frames x 2; frame 25 unused
    with pytest.raises(ValueError, match="evaluation-only"):
        load_dataset("pw3d", root, "test", augment=True)


def test_fields_of_an_eval_sample(pw3d_root: tuple[Path, dict]) -> None:
    root, expected = pw3d_root
    seq = expected["sequence"]
    ds = PW3DDataset(root)
    s = ds[3]  # frame 50, person 0
    assert isinstance(s, EvalSample)
    assert s.meta["frame"] == 50 and s.meta["image_frame"] == 57 and s.meta["person"] == 0
    assert s.meta["image_path"].endswith("imageFiles/seqA/image_00057.jpg")
    assert s.image.shape == (256, 192, 3) and s.image.dtype == np.float32
    np.testing.assert_allclose(s.pose, np.full(72, 50.0))
    np.testing.assert_allclose(s.betas, np.arange(10))
    np.testing.assert_allclose(s.betas_clothed, np.arange(10) * 0.5)
    np.testing.assert_allclose(s.trans, [0.0, 0.0, 3.0])
    np.testing.assert_allclose(s.v_template_clothed, seq["v_template_clothed"][0], rtol=1e-6)
    np.testing.assert_allclose(s.cam_pose, np.eye(4))
    assert s.gender == 0 and ds[4].gender == 1
    np.testing.assert_allclose(ds[4].pose, np.full(72, 150.0))
    # The box: valid poses2d joints, grown by 1.2, then processed like every crop.
    joints = seq["poses2d"][0][50].T
    raw = joints_box(joints[:, :2], joints[:, 2] > 0)
    np.testing.assert_allclose(s.meta["bbox_raw"], raw)
    np.testing.assert_allclose(s.box, process_box(raw, (160, 120)), rtol=1e-6)
    # The crop camera maps a world point to the same place as image camera + crop affine.
    point = np.array([0.2, -0.1, 3.0])
    pix = s.cam_intrinsics @ point
    crop = s.crop_intrinsics @ point
    to_crop = np.linalg.inv(np.vstack([s.crop_to_image, [0, 0, 1]]))
    np.testing.assert_allclose(crop[:2] / crop[2], (to_crop @ (pix / pix[2]))[:2], atol=1e-9)
    assert s.joints2d is not None and s.joints2d.shape == (18, 3)
    assert (s.joints2d[14:, 2] == 0).all() and (s.joints2d[:14, 2] == 1).all()
    batch = collate_eval([ds[0], ds[1]])
    assert batch["image"].shape == (2, 3, 256, 192) and batch["pose"].shape == (2, 72)


def test_projected_joints_box_option(pw3d_root: tuple[Path, dict]) -> None:
    root, _ = pw3d_root
    ds = PW3DDataset(root, box_from="joints")
    assert len(ds) == 5
    assert ds[0].image.shape == (256, 192, 3)
    # each box is the release's box of the projected true joints, not of poses2d
    from clothwild.data.pw3d import joints_box, project_points

    by_2d = PW3DDataset(root)
    differ = 0
    for e, f in zip(ds.entries, by_2d.entries, strict=True):
        seq = ds.sequences[e.sequence]
        xy, front = project_points(seq.joints3d[e.person][e.frame], seq.cam_poses[e.frame],
                                   seq.cam_intrinsics)
        np.testing.assert_allclose(e.box_raw, joints_box(xy, front, extend=ds.box_extend))
        differ += not np.allclose(e.box_raw, f.box_raw)
    assert differ == len(ds.entries)


def test_pickle_that_carries_code_is_refused(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    seq_dir = tmp_path / "sequenceFiles" / "test"
    seq_dir.mkdir(parents=True)
    with open(seq_dir / "evil.pkl", "wb") as fh:
        pickle.dump({"poses": [Evil(marker)], "genders": ["m"]}, fh, protocol=2)
    with pytest.raises(UnsafePickleError, match=r"evil\.pkl.*posix\.system|evil\.pkl.*system"):
        PW3DDataset(tmp_path)
    assert not marker.exists()


def test_malformed_sequences(tmp_path: Path) -> None:
    seq_dir = tmp_path / "sequenceFiles" / "test"
    seq_dir.mkdir(parents=True)
    with open(seq_dir / "short.pkl", "wb") as fh:
        pickle.dump({"poses": [np.zeros((3, 72))], "genders": ["m"]}, fh, protocol=2)
    with pytest.raises(DataError, match=r"short\.pkl: missing key\(s\) betas"):
        PW3DDataset(tmp_path)
    (seq_dir / "short.pkl").write_bytes(b"\x80\x02}q\x00(")
    with pytest.raises(DataError, match="short.pkl"):
        PW3DDataset(tmp_path)
    (seq_dir / "short.pkl").unlink()
    write_pw3d_fixture(tmp_path, name="seqB", frames=30)
    bad = pickle.loads((seq_dir / "seqB.pkl").read_bytes())
    bad["trans"] = [np.zeros((29, 3)), np.zeros((30, 3))]
    (seq_dir / "seqB.pkl").write_bytes(pickle.dumps(bad, protocol=2))
    with pytest.raises(DataError, match=r"seqB\.pkl: trans\[0\] has shape \(29, 3\)"):
        PW3DDataset(tmp_path)
