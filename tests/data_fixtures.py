"""Tiny data sets in the official formats, written for the ``clothwild.data`` tests.

Everything is made here with Pillow, numpy, json and pickle: COCO JSON + LIP parsing PNGs
+ DensePose ``.npz`` + gender JSON (:func:`write_coco_fixture`), a DeepFashion2 folder
(:func:`write_df2_fixture`) and a 3DPW sequence pickle with images
(:func:`write_pw3d_fixture`). Each writer returns what the tests should find.
"""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from clothwild.data.parsing import lip_palette

__all__ = [
    "COCO_SPLIT",
    "Evil",
    "write_coco_fixture",
    "write_densepose",
    "write_df2_fixture",
    "write_image",
    "write_parsing",
    "write_pw3d_fixture",
]

COCO_SPLIT = "train2017"


class Evil:
    """Unpickling this would run a shell command creating ``marker``."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (os.system, (f"touch {self.marker}",))


def write_image(path: Path, width: int, height: int, seed: int = 0) -> np.ndarray:
    """A smooth colour image (JPEG or PNG by suffix); returns its ``(H, W, 3)`` pixels."""
    path.parent.mkdir(parents=True, exist_ok=True)
    yy, xx = np.mgrid[0:height, 0:width]
    rgb = np.stack(
        [
            xx * 255 // max(width - 1, 1),
            yy * 255 // max(height - 1, 1),
            np.full_like(xx, 40 + 20 * seed),
        ],
        axis=2,
    ).astype(np.uint8)
    Image.fromarray(rgb).save(path, quality=95)
    return rgb


def write_parsing(path: Path, ids: np.ndarray, mode: str = "L") -> None:
    """A parsing PNG of LIP ids: ``L`` (grey ids), ``P`` (indexed, LIP palette),
    ``P-odd`` (indexed with a scrambled palette and transparency) or ``RGB`` (coloured
    with the LIP palette)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    ids = np.asarray(ids, dtype=np.uint8)
    if mode == "L":
        Image.fromarray(ids, mode="L").save(path)
    elif mode in ("P", "P-odd"):
        img = Image.fromarray(ids, mode="P")
        palette = lip_palette(256)
        if mode == "P-odd":
            palette = np.random.default_rng(3).integers(0, 256, size=(256, 3)).astype(np.uint8)
        img.putpalette(palette.reshape(-1).tolist())
        kwargs = {"transparency": 0} if mode == "P-odd" else {}
        img.save(path, **kwargs)
    elif mode == "RGB":
        Image.fromarray(lip_palette(256)[ids], mode="RGB").save(path)
    else:
        raise ValueError(mode)


def write_densepose(
    path: Path,
    xy_image: np.ndarray,
    box: tuple[float, float, float, float],
    parts: list[int],
    vertices: list[int],
) -> None:
    """A DensePose ``.npz`` with points given in image pixels, stored in the box's
    0..255 convention (``dp_x = (x - box_x) / box_w * 255``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    xy = np.asarray(xy_image, dtype=np.float64).reshape(-1, 2)
    x, y, w, h = box
    n = xy.shape[0]
    np.savez(
        path,
        dp_x=((xy[:, 0] - x) / w * 255).astype(np.float32),
        dp_y=((xy[:, 1] - y) / h * 255).astype(np.float32),
        dp_I=np.asarray(parts, dtype=np.float32),
        dp_U=np.linspace(0, 1, n, dtype=np.float32),
        dp_V=np.linspace(1, 0, n, dtype=np.float32),
        smpl_v_idx=np.asarray(vertices, dtype=np.int32),
        dp_fg=np.ones((4, 4), dtype=np.uint8),
    )


def _keypoints(labelled: dict[int, tuple[float, float]]) -> list[float]:
    """COCO-17 flat keypoints, ``v = 2`` for the given joints, zeros elsewhere."""
    flat = [0.0] * 51
    for joint, (x, y) in labelled.items():
        flat[3 * joint : 3 * joint + 3] = [x, y, 2.0]
    return flat


def write_coco_fixture(root: Path) -> dict[str, Any]:
    """Two 200x160 images, five usable-or-not annotations on image 2, two people on 1.

    Annotation 101 (image 1, box ``[20, 10, 60, 120]``, male): a box-frame parsing
    (60x120, grey ids) with hair rows 0-29, coat 30-59, pants 60-99, then shoe (cols
    0-29) and background (cols 30-59); one DensePose point in each region plus one far
    outside the crop. Annotation 102 (image 1, box ``[110, 20, 50, 110]``, female, no
    keypoints): a half-resolution indexed parsing (25x55) with upper cloth, coat, skirt
    and dress bands. Annotation 201 (image 2): usable, all upper cloth, gender keyed
    ``"2_201"`` as neutral. 202 crowd, 203 tiny, 204 without DensePose, 205 with three
    keypoints, 206 not a person.

    Returns:
        ``expected`` data: label lists, vertex lists, keypoint positions, skip counts.
    """
    split = COCO_SPLIT
    images = [
        {"id": 1, "file_name": "000000000001.jpg", "width": 200, "height": 160},
        {"id": 2, "file_name": "000000000002.jpg", "width": 200, "height": 160},
    ]
    for i, img in enumerate(images):
        write_image(root / "images" / split / img["file_name"], 200, 160, seed=i)

    many_kp = _keypoints(
        {0: (49.5, 69.5), 1: (190.0, 150.0), **{j: (40.0, 20.0 + 8 * j) for j in range(5, 11)}}
    )
    anns: list[dict[str, Any]] = [
        {
            "id": 101,
            "image_id": 1,
            "bbox": [20, 10, 60, 120],
            "iscrowd": 0,
            "area": 7200,
            "category_id": 1,
            "keypoints": many_kp,
            "num_keypoints": 8,
        },
        {
            "id": 102,
            "image_id": 1,
            "bbox": [110, 20, 50, 110],
            "iscrowd": 0,
            "area": 5500,
            "category_id": 1,
        },
        {
            "id": 201,
            "image_id": 2,
            "bbox": [30, 20, 80, 120],
            "iscrowd": 0,
            "area": 9600,
            "category_id": 1,
            "keypoints": _keypoints({j: (50.0, 30.0 + 5 * j) for j in range(10)}),
        },
        {"id": 202, "image_id": 2, "bbox": [0, 0, 100, 100], "iscrowd": 1, "category_id": 1},
        {"id": 203, "image_id": 2, "bbox": [5, 5, 4, 4], "iscrowd": 0, "category_id": 1},
        {"id": 204, "image_id": 2, "bbox": [120, 20, 60, 100], "iscrowd": 0, "category_id": 1},
        {
            "id": 205,
            "image_id": 2,
            "bbox": [120, 20, 60, 100],
            "iscrowd": 0,
            "category_id": 1,
            "keypoints": _keypoints({j: (130.0, 30.0 + 5 * j) for j in range(3)}),
        },
        {"id": 206, "image_id": 2, "bbox": [120, 20, 60, 100], "iscrowd": 0, "category_id": 2},
    ]
    ann_dir = root / "annotations"
    ann_dir.mkdir(parents=True, exist_ok=True)
    doc = {"images": images, "annotations": anns, "categories": [{"id": 1, "name": "person"}]}
    (ann_dir / f"person_keypoints_{split}.json").write_text(json.dumps(doc))

    parse_dir, dp_dir = root / "parsing" / split, root / "densepose" / split
    # 101: box-frame parsing at the box's own resolution (u = x - 20, v = y - 10).
    p101 = np.zeros((120, 60), dtype=np.uint8)
    p101[0:30], p101[30:60], p101[60:100] = 2, 7, 9
    p101[100:, 0:30] = 18
    write_parsing(parse_dir / "1_101.png", p101, "L")
    pts101 = [(50, 25), (50, 55), (50, 90), (35, 120), (65, 120), (150, 70)]
    write_densepose(
        dp_dir / "101.npz",
        np.array(pts101),
        (20, 10, 60, 120),
        parts=[1, 2, 9, 5, 1, 3],
        vertices=[10, 11, 12, 13, 14, 15],
    )
    # 102: half-resolution box-frame parsing (u = (x - 110) / 2, v = (y - 20) / 2), indexed.
    p102 = np.zeros((55, 25), dtype=np.uint8)
    p102[0:14], p102[14:28], p102[28:42], p102[42:] = 5, 7, 12, 6
    write_parsing(parse_dir / "1_102.png", p102, "P")
    pts102 = [(135, 30), (135, 60), (135, 90), (135, 120)]
    write_densepose(
        dp_dir / "102.npz",
        np.array(pts102),
        (110, 20, 50, 110),
        parts=[2, 2, 7, 8],
        vertices=[20, 21, 22, 23],
    )
    # 201: all upper cloth.
    write_parsing(parse_dir / "2_201.png", np.full((40, 30), 5, dtype=np.uint8), "L")
    write_densepose(
        dp_dir / "201.npz",
        np.array([(60, 60), (70, 80), (50, 100)]),
        (30, 20, 80, 120),
        parts=[1, 1, 2],
        vertices=[1, 2, 3],
    )
    # 204 has parsing only; 205 and 206 have both (they are skipped for other reasons).
    for ann_id in (204, 205, 206):
        write_parsing(parse_dir / f"2_{ann_id}.png", np.full((10, 6), 5, dtype=np.uint8), "L")
    for ann_id in (205, 206):
        write_densepose(
            dp_dir / f"{ann_id}.npz",
            np.array([(150, 50)]),
            (120, 20, 60, 100),
            parts=[1],
            vertices=[0],
        )

    gender_dir = root / "gender"
    gender_dir.mkdir(parents=True, exist_ok=True)
    (gender_dir / f"{split}.json").write_text(
        json.dumps({"101": "male", "102": "female", "2_201": "neutral"})
    )
    return {
        "ann_ids": [101, 102, 201],
        "labels_101": [0, 1, 3, 5, -1],  # the 6th point is outside the crop
        "vertices_101": [10, 11, 12, 13, 14],
        "parts_101": [1, 2, 9, 5, 1],
        "labels_102": [1, 2, 4, 0],
        "genders": {101: 0, 102: 1, 201: -1},
        "skipped": {
            "crowd": 1,
            "box": 1,
            "densepose": 1,
            "keypoints": 1,
            "category": 1,
            "parsing": 0,
        },
    }


def write_synthetic_fixture(root: Path, split: str = "train") -> dict[str, Any]:
    """A one-person synthetic set: COCO JSON, full-image parsing, Anny vertex ids."""
    write_image(root / "images" / split / "s0.png", 120, 100)
    doc = {
        "images": [{"id": 7, "file_name": "s0.png", "width": 120, "height": 100}],
        "annotations": [
            {"id": 70, "image_id": 7, "bbox": [30, 10, 50, 80], "iscrowd": 0, "category_id": 1}
        ],
    }
    (root / "annotations").mkdir(parents=True, exist_ok=True)
    (root / "annotations" / f"person_keypoints_{split}.json").write_text(json.dumps(doc))
    ids = np.zeros((100, 120), dtype=np.uint8)
    ids[10:50, 30:80] = 5
    ids[50:90, 30:80] = 9
    write_parsing(root / "parsing" / split / "7_70.png", ids, "L")
    write_densepose(
        root / "densepose" / split / "70.npz",
        np.array([(55, 30), (55, 70), (25, 95)]),
        (30, 10, 50, 80),
        parts=[2, 9, 1],
        vertices=[12000, 5, 7],
    )
    (root / "gender").mkdir(parents=True, exist_ok=True)
    (root / "gender" / f"{split}.json").write_text(json.dumps({"70": "female"}))
    body = {"ann_id": 70, "body_model": "anny", "gender": "female",
            "betas": {"age": 0.5, "muscle": 0.4, "weight": 0.6, "height": 0.7,
                      "proportions": 0.5}}
    (root / "gt" / split).mkdir(parents=True, exist_ok=True)
    (root / "gt" / split / "s0.json").write_text(json.dumps({"people": [
        {"ann_id": 71, "body_model": "anny", "gender": "male", "betas": {}}, body]}))
    return {"labels": [1, 3, -1], "vertices": [12000, 5, 7],
            "body": {k: body[k] for k in ("body_model", "gender", "betas")}}


def write_df2_fixture(root: Path, split: str = "train") -> dict[str, Any]:
    """Eight DeepFashion2 images ``000001 .. 000008`` (96x128) with annos, SCHP parsing
    (indexed PNGs at image size) and DensePose. ``000004``: short sleeve top + trousers;
    ``000008``: long sleeve dress + short sleeve outwear; the rest one skirt each."""
    items: dict[str, list[tuple[int, list[float]]]] = {
        f"{i:06d}": [(9, [20, 60, 70, 110])] for i in range(1, 9)
    }
    items["000004"] = [(1, [10, 10, 70, 60]), (8, [15, 55, 65, 120])]
    items["000008"] = [(11, [20, 20, 70, 110]), (3, [15, 15, 75, 70])]
    annos = root / split / "annos"
    annos.mkdir(parents=True, exist_ok=True)
    for stem, its in items.items():
        doc: dict[str, Any] = {"source": "user" if stem != "000008" else "shop", "pair_id": 1}
        for k, (cid, box) in reversed(list(enumerate(its, start=1))):
            doc[f"item{k}"] = {
                "category_id": cid,
                "bounding_box": box,
                "style": 0,
                "landmarks": [],
                "segmentation": [],
            }
        (annos / f"{stem}.json").write_text(json.dumps(doc))
        write_image(root / split / "image" / f"{stem}.jpg", 96, 128)
        x1 = min(b[0] for _, b in its)
        y1 = min(b[1] for _, b in its)
        x2 = max(b[2] for _, b in its)
        y2 = max(b[3] for _, b in its)
        ids = np.zeros((128, 96), dtype=np.uint8)
        ids[10:58, :] = 5
        ids[58:, :] = 9
        write_parsing(root / "parsing" / split / f"{stem}.png", ids, "P")
        write_densepose(
            root / "densepose" / split / f"{stem}.npz",
            np.array([(40, 30), (40, 90)]),
            (x1, y1, x2 - x1, y2 - y1),
            parts=[2, 9],
            vertices=[3, 4],
        )
    (root / "gender").mkdir(parents=True, exist_ok=True)
    (root / "gender" / f"{split}.json").write_text(json.dumps({"000004": "female"}))
    return {"union_000004": [10, 10, 60, 110], "labels": [1, 3]}


def write_pw3d_fixture(root: Path, name: str = "seqA", frames: int = 60) -> dict[str, Any]:
    """One 3DPW test sequence (2 people, ``frames`` frames, 160x120 images at frames
    0, 25, 50), pickled with protocol 2 from plain numpy arrays, lists and a dict.

    ``poses[p][f] = 100 p + f``; ``img_frame_ids = f + 7``; person 1 is invalid at
    frame 25; ``poses2d`` has 14 confident joints per person (the rest have confidence 0
    and far-away coordinates that must not count)."""
    rng = np.random.default_rng(0)
    people = 2
    poses2d = []
    for p in range(people):
        joints = np.zeros((frames, 3, 18))
        x0 = 20 + 70 * p
        joints[:, 0, :14] = np.linspace(x0, x0 + 40, 14)
        joints[:, 1, :14] = np.linspace(20, 100, 14)
        joints[:, 2, :14] = 1.0
        joints[:, 0, 14:] = 1000.0
        poses2d.append(joints)
    valid = [np.ones(frames, dtype=bool), np.ones(frames, dtype=bool)]
    valid[1][25] = False
    seq = {
        "sequence": name,
        "poses": [
            np.full((frames, 72), 100.0 * p, dtype=np.float64) + np.arange(frames)[:, None]
            for p in range(people)
        ],
        "betas": [np.arange(10, dtype=np.float64) + p for p in range(people)],
        "betas_clothed": [np.arange(10, dtype=np.float64) * 0.5 for _ in range(people)],
        "trans": [np.tile([0.1 * p, 0.0, 3.0], (frames, 1)) for p in range(people)],
        "cam_poses": np.tile(np.eye(4), (frames, 1, 1)),
        "cam_intrinsics": np.array([[100.0, 0, 80], [0, 100.0, 60], [0, 0, 1]]),
        "genders": ["m", "f"],
        "img_frame_ids": np.arange(frames) + 7,
        "poses2d": poses2d,
        "jointPositions": [
            rng.normal(size=(frames, 72)) * 0.1 + np.tile([0, 0, 3.0], 24) for _ in range(people)
        ],
        "campose_valid": valid,
        "v_template_clothed": [rng.normal(size=(30, 3)) for _ in range(people)],
        "poses_60Hz": [np.zeros((2 * frames, 72)) for _ in range(people)],
    }
    seq_dir = root / "sequenceFiles" / "test"
    seq_dir.mkdir(parents=True, exist_ok=True)
    with open(seq_dir / f"{name}.pkl", "wb") as fh:
        pickle.dump(seq, fh, protocol=2)
    for f in range(0, frames, 25):
        write_image(root / "imageFiles" / name / f"image_{f + 7:05d}.jpg", 160, 120)
    return {"entries": [(0, 0), (0, 1), (25, 0), (50, 0), (50, 1)], "sequence": seq}
