"""3DPW test sequences for the Chamfer distance evaluation (REFERENCE.md §5).

Layout under ``root`` (:class:`PW3DLayout`; the official release's):

* ``sequenceFiles/{split}/*.pkl``: one pickle per sequence (Python 2, latin-1), a dict
  with ``poses`` (per person ``(F, 72)`` SMPL axis-angle, world frame), ``betas``
  (per person ``(>=10,)``), ``trans`` (per person ``(F, 3)``), ``cam_poses``
  ``(F, 4, 4)`` world-to-camera, ``cam_intrinsics`` ``(3, 3)``, ``genders`` (per person
  ``'m'`` / ``'f'``), ``img_frame_ids`` ``(F,)``, ``campose_valid`` (per person
  ``(F,)``), ``v_template_clothed`` (per person ``(V, 3)``, the registered clothed
  template, SMPL topology), ``poses2d`` (per person ``(F, 3, 18)``, OpenPose-18
  ``x, y, confidence`` rows), and optionally ``betas_clothed`` and ``jointPositions``
  (per person ``(F, 72)``, the 24 SMPL joints in world coordinates);
* ``imageFiles/{sequence}/image_{frame:05d}.jpg`` with ``frame = img_frame_ids[f]``.

The pickles are read **only** through the restricted unpickler
(:func:`clothwild.io.safe_pickle.restricted_load` with
:data:`~clothwild.io.safe_pickle.NUMPY_ARRAY_GLOBALS`: numpy arrays, dtypes and scalars,
plain containers; nothing else is imported or called), so a pickle that names any other
global, such as ``os.system``, raises :class:`~clothwild.errors.UnsafePickleError`.

Samples: every ``frame_stride``-th frame (25, as the paper), ``f = 0, 25, 50, ...`` of
each sequence, and every person whose ``campose_valid`` is set there. (The release
instead takes every 25th entry of its own person-frame JSON.) The person box
(:func:`joints_box`, the release's ``get_bbox``): the bounding box of the valid 2D
joints, grown by 1.2 about its centre, then processed as every crop
(:func:`clothwild.data.crop.process_box`: clipped to the image, padded to aspect 0.75,
scaled by 1.25). The joints are, by default (``box_from="poses2d"``), the ``poses2d``
keypoints with confidence > 0; ``box_from="joints"`` projects the GT SMPL joints
``jointPositions`` with the camera instead. Person-frames with fewer than two valid
joints are skipped.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch

from clothwild.data.coco import format_template
from clothwild.data.crop import apply_affine, crop_person, points_in_crop, process_box
from clothwild.data.files import is_coco_id, is_positive_int, read_rgb, require_dir
from clothwild.data.labels import parse_gender
from clothwild.data.sample import DataError
from clothwild.errors import AssetError, UnsafePickleError
from clothwild.io.safe_pickle import NUMPY_ARRAY_GLOBALS, restricted_load

__all__ = [
    "EvalSample",
    "PW3DDataset",
    "PW3DLayout",
    "PW3DReleaseList",
    "PW3DSequence",
    "collate_eval",
    "joints_box",
    "read_pw3d_sequence",
]

logger = logging.getLogger(__name__)

BoxSource = Literal["poses2d", "joints"]

_PER_PERSON = ("poses", "betas", "trans", "genders", "campose_valid", "v_template_clothed")


@dataclass(frozen=True)
class PW3DLayout:
    """Where the 3DPW files live (templates relative to the root).

    Attributes:
        sequences: The folder of sequence pickles.
        image: An image (``{sequence}``, ``{frame}``).
    """

    sequences: str = "sequenceFiles/{split}"
    image: str = "imageFiles/{sequence}/image_{frame:05d}.jpg"


@dataclass
class PW3DSequence:
    """The fields of one 3DPW sequence the evaluation uses (``P`` people, ``F`` frames).

    Attributes:
        name: The sequence name (pickle stem).
        path: The pickle.
        poses: ``P`` arrays ``(F, 72)``.
        betas: ``P`` arrays ``(10,)``.
        betas_clothed: ``P`` arrays ``(10,)``, or ``None`` if absent.
        trans: ``P`` arrays ``(F, 3)``.
        cam_poses: ``(F, 4, 4)`` world-to-camera.
        cam_intrinsics: ``(3, 3)``.
        genders: ``P`` ints (0 male, 1 female, -1 unknown).
        img_frame_ids: ``(F,)`` int64.
        campose_valid: ``P`` bool arrays ``(F,)``.
        v_template_clothed: ``P`` arrays ``(V, 3)``.
        poses2d: ``P`` arrays ``(F, J, 3)`` (transposed from the file's ``(F, 3, J)``),
            or ``None``.
        joints3d: ``P`` arrays ``(F, 24, 3)`` world joints, or ``None``.
    """

    name: str
    path: Path
    poses: list[np.ndarray]
    betas: list[np.ndarray]
    betas_clothed: list[np.ndarray] | None
    trans: list[np.ndarray]
    cam_poses: np.ndarray
    cam_intrinsics: np.ndarray
    genders: list[int]
    img_frame_ids: np.ndarray
    campose_valid: list[np.ndarray]
    v_template_clothed: list[np.ndarray]
    poses2d: list[np.ndarray] | None = None
    joints3d: list[np.ndarray] | None = None

    @property
    def num_frames(self) -> int:
        """``F``."""
        return int(self.img_frame_ids.shape[0])

    @property
    def num_people(self) -> int:
        """``P``."""
        return len(self.poses)


def _array(value: Any, shape: tuple[int | None, ...], key: str, name: str) -> np.ndarray:
    """``value`` as a float or int array of the given shape (``None`` = any size).

    Raises:
        DataError: Naming the file and key, for a wrong type or shape.
    """
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise DataError(f"{name}: {key} is not an array ({exc})") from exc
    ok = arr.dtype.kind in "biuf" and arr.ndim == len(shape)
    ok = ok and all(s is None or s == d for s, d in zip(shape, arr.shape, strict=False))
    if not ok:
        want = "(" + ", ".join("N" if s is None else str(s) for s in shape) + ")"
        raise DataError(
            f"{name}: {key} has shape {arr.shape} dtype {arr.dtype}; expected numbers {want}"
        )
    if arr.dtype.kind == "f" and not np.isfinite(arr).all():
        raise DataError(f"{name}: {key} holds NaN or infinite values; expected finite numbers")
    return arr


def _intrinsics(value: Any, name: str) -> np.ndarray:
    """``cam_intrinsics``: a ``(3, 3)`` pinhole with positive focal lengths."""
    K = _array(value, (3, 3), "cam_intrinsics", name).astype(np.float64)
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise DataError(f"{name}: cam_intrinsics has focal lengths {K[0, 0]:g}, {K[1, 1]:g}; "
                        "expected a pinhole camera matrix with positive focal lengths")
    return K


def _people(doc: dict[str, Any], key: str, count: int, name: str) -> list[Any]:
    """The per-person list under ``key`` (length ``count``)."""
    value = doc[key]
    if isinstance(value, np.ndarray) and value.ndim == 0:
        raise DataError(f"{name}: {key} is a single value; expected one entry per person "
                        f"({count})")
    if isinstance(value, np.ndarray) and value.dtype.kind != "O":
        value = list(value)
    if not isinstance(value, list | tuple | np.ndarray) or len(value) != count:
        got = len(value) if isinstance(value, list | tuple | np.ndarray) else type(value).__name__
        raise DataError(f"{name}: {key} has {got} entries; expected one per person ({count})")
    return list(value)


def _load_pickle(path: Path) -> dict[str, Any]:
    """Unpickle a sequence file through the restricted unpickler.

    Raises:
        UnsafePickleError: If the pickle names a global beyond numpy array parts.
        DataError: If it is not a pickle of a dict.
    """
    try:
        with open(path, "rb") as fh:
            doc = restricted_load(fh, NUMPY_ARRAY_GLOBALS, source=str(path))
    except UnsafePickleError:
        raise
    except AssetError as exc:
        raise DataError(str(exc)) from exc
    except OSError as exc:
        raise DataError(f"{path}: cannot read ({exc}); expected a 3DPW sequence pickle") from exc
    if not isinstance(doc, dict):
        raise DataError(f"{path}: holds a {type(doc).__name__}; expected a 3DPW sequence dict")
    return doc


def read_pw3d_sequence(
    path: str | os.PathLike[str], box_from: BoxSource = "poses2d"
) -> PW3DSequence:
    """Read and validate a 3DPW sequence pickle (see the module docstring for the keys).

    Args:
        path: The ``.pkl`` file.
        box_from: Which 2D joints build the box (``poses2d`` or ``jointPositions`` is
            then required).

    Returns:
        The sequence.

    Raises:
        UnsafePickleError: For a pickle that carries code.
        DataError: For a missing key or a wrong shape (naming the file and key).
    """
    p = Path(path)
    name = str(p)
    doc = _load_pickle(p)
    extra = ("poses2d",) if box_from == "poses2d" else ("jointPositions",)
    required = (*_PER_PERSON, "cam_poses", "cam_intrinsics", "img_frame_ids", *extra)
    missing = [k for k in required if k not in doc]
    if missing:
        raise DataError(f"{name}: missing key(s) {', '.join(missing)}; expected a 3DPW sequence")
    frames = _array(doc["img_frame_ids"], (None,), "img_frame_ids", name)
    if frames.dtype.kind == "f" and (frames != np.round(frames)).any():
        raise DataError(f"{name}: img_frame_ids holds fractional values; expected frame "
                        "numbers")
    frames = frames.astype(np.int64)
    n_frames = frames.shape[0]
    poses = doc["poses"]
    count = (len(poses) if isinstance(poses, list | tuple)
             or (isinstance(poses, np.ndarray) and poses.ndim >= 1) else -1)
    if count < 1:
        raise DataError(f"{name}: poses is not a non-empty per-person list")

    def per_person(key: str, shape: tuple[int | None, ...]) -> list[np.ndarray]:
        return [
            _array(v, shape, f"{key}[{i}]", name)
            for i, v in enumerate(_people(doc, key, count, name))
        ]

    betas = [b.reshape(-1)[:10].astype(np.float32) for b in per_person("betas", (None,))]
    clothed = None
    if "betas_clothed" in doc:
        clothed = [
            b.reshape(-1)[:10].astype(np.float32) for b in per_person("betas_clothed", (None,))
        ]
    poses2d = None
    if "poses2d" in doc:
        poses2d = [
            a.transpose(0, 2, 1).astype(np.float64)
            for a in per_person("poses2d", (n_frames, 3, None))
        ]
    joints3d = None
    if "jointPositions" in doc:
        joints3d = [
            a.reshape(n_frames, 24, 3) for a in per_person("jointPositions", (n_frames, 72))
        ]
    genders = [
        parse_gender(g, f"{name} [genders][{i}]")
        for i, g in enumerate(_people(doc, "genders", count, name))
    ]
    return PW3DSequence(
        name=p.stem,
        path=p,
        poses=[a.astype(np.float32) for a in per_person("poses", (n_frames, 72))],
        betas=betas,
        betas_clothed=clothed,
        trans=[a.astype(np.float32) for a in per_person("trans", (n_frames, 3))],
        cam_poses=_array(doc["cam_poses"], (n_frames, 4, 4), "cam_poses", name).astype(np.float64),
        cam_intrinsics=_intrinsics(doc["cam_intrinsics"], name),
        genders=genders,
        img_frame_ids=frames,
        campose_valid=[a.astype(bool) for a in per_person("campose_valid", (n_frames,))],
        v_template_clothed=[
            a.astype(np.float32) for a in per_person("v_template_clothed", (None, 3))
        ],
        poses2d=poses2d,
        joints3d=joints3d,
    )


def joints_box(xy: np.ndarray, valid: np.ndarray, extend: float = 1.2) -> np.ndarray | None:
    """The release's ``get_bbox``: the valid joints' box grown by ``extend`` about its centre.

    Args:
        xy: ``(J, 2)`` joint pixels.
        valid: ``(J,)`` bool.
        extend: Growth factor of width and height.

    Returns:
        ``(4,)`` ``xywh``, or ``None`` with fewer than two valid joints or no extent.
    """
    pts = np.asarray(xy, dtype=np.float64)[np.asarray(valid, dtype=bool)]
    if pts.shape[0] < 2:
        return None
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    size = (hi - lo) * extend
    if (size <= 0).any():
        return None
    centre = (lo + hi) / 2.0
    return np.concatenate([centre - size / 2.0, size])


def project_points(
    points: np.ndarray, cam_pose: np.ndarray, intrinsics: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Project world points: ``x ~ K (R X + t)``.

    Args:
        points: ``(N, 3)`` world coordinates.
        cam_pose: ``(4, 4)`` world-to-camera.
        intrinsics: ``(3, 3)``.

    Returns:
        ``(N, 2)`` pixels and ``(N,)`` bool (in front of the camera).
    """
    cam = points @ cam_pose[:3, :3].T + cam_pose[:3, 3]
    front = cam[:, 2] > 1e-6
    proj = cam @ intrinsics.T
    z = np.where(front, proj[:, 2], 1.0)
    return proj[:, :2] / z[:, None], front


@dataclass
class EvalSample:
    """One 3DPW person-frame for the Chamfer distance evaluation.

    Attributes:
        image: ``(256, 192, 3)`` float32 in ``[0, 1]``, the crop (no augmentation).
        box: ``(4,)`` float32 processed ``xywh`` box in the original image.
        crop_to_image: ``(2, 3)`` float64 affine.
        pose: ``(72,)`` float32 GT SMPL pose (axis-angle, world frame as 3DPW stores it).
        betas: ``(10,)`` float32 GT shape.
        betas_clothed: ``(10,)`` float32 shape of the clothed registration, or ``None``.
        trans: ``(3,)`` float32 GT translation (world).
        gender: 0 male, 1 female.
        cam_pose: ``(4, 4)`` float64 world-to-camera of this frame.
        cam_intrinsics: ``(3, 3)`` float64 of the original image.
        crop_intrinsics: ``(3, 3)`` float64, the camera of the crop
            (``[image_to_crop; 0 0 1] @ K``), for rasterising into the 256x192 crop.
        v_template_clothed: ``(V, 3)`` float32 registered clothed template (T-pose).
        joints2d: ``(J, 3)`` float32 ``poses2d`` in crop pixels with confidence (0 outside
            the crop), or ``None`` if the file has none.
        meta: ``dataset``, ``sequence``, ``frame`` (index ``f``), ``image_frame``,
            ``person``, ``image_path``, ``bbox_raw``.
    """

    image: np.ndarray
    box: np.ndarray
    crop_to_image: np.ndarray
    pose: np.ndarray
    betas: np.ndarray
    betas_clothed: np.ndarray | None
    trans: np.ndarray
    gender: int
    cam_pose: np.ndarray
    cam_intrinsics: np.ndarray
    crop_intrinsics: np.ndarray
    v_template_clothed: np.ndarray
    joints2d: np.ndarray | None
    meta: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class _Entry:
    """One indexed person-frame."""

    sequence: int
    person: int
    frame: int
    box_raw: np.ndarray


class PW3DDataset(torch.utils.data.Dataset):
    """3DPW person-frames as :class:`EvalSample` s (see the module docstring).

    Attributes:
        sequences: The sequences, by name order.
        skipped: Person-frames left out, per reason (``campose``, ``box``).
    """

    def __init__(
        self,
        root: str | os.PathLike[str],
        split: str = "test",
        *,
        layout: PW3DLayout = PW3DLayout(),
        frame_stride: int = 25,
        box_from: BoxSource = "poses2d",
        box_extend: float = 1.2,
    ) -> None:
        """Read every sequence pickle of the split and index the person-frames.

        Args:
            root: The 3DPW folder.
            split: Fills ``{split}`` (``test``).
            layout: File layout.
            frame_stride: Use frames ``0, stride, 2 * stride, ...``.
            box_from: ``"poses2d"`` or ``"joints"`` (projected ``jointPositions``).
            box_extend: Growth of the joints' box before processing (1.2).

        Raises:
            ValueError: For a bad stride or box source.
            DataFileNotFoundError: If the sequence folder is missing.
            UnsafePickleError: If a pickle carries code.
            DataError: For a malformed pickle or no usable person-frame.
        """
        if isinstance(frame_stride, bool) or not isinstance(frame_stride, int) or frame_stride < 1:
            raise ValueError(f"frame_stride={frame_stride!r}; expected a positive int")
        if box_from not in ("poses2d", "joints"):
            raise ValueError(f"box_from={box_from!r}; expected 'poses2d' or 'joints'")
        self.root = require_dir(root, "3DPW folder")
        self.split = split
        self.layout = layout
        self.frame_stride = frame_stride
        self.box_from = box_from
        self.box_extend = float(box_extend)
        seq_dir = require_dir(
            self.root / format_template(layout.sequences, split=split), "3DPW sequenceFiles folder"
        )
        paths = sorted(p for p in seq_dir.iterdir() if p.suffix == ".pkl" and p.is_file())
        if not paths:
            raise DataError(f"{seq_dir}: no .pkl sequence files; expected 3DPW sequences")
        self.sequences = [read_pw3d_sequence(p, box_from) for p in paths]
        self.skipped = {"campose": 0, "box": 0}
        self.entries = [e for i in range(len(self.sequences)) for e in self._index(i)]
        if not self.entries:
            raise DataError(f"{seq_dir}: no usable person-frame (skipped: {self.skipped})")
        logger.info(
            "3DPW %s: %d person-frames (skipped %s)", split, len(self.entries), self.skipped
        )

    def _joints2d(
        self, seq: PW3DSequence, person: int, frame: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(J, 2)`` joint pixels and ``(J,)`` validity used for the box."""
        if self.box_from == "poses2d" and seq.poses2d is not None:
            joints = seq.poses2d[person][frame]
            return joints[:, :2], joints[:, 2] > 0
        if self.box_from == "joints" and seq.joints3d is not None:
            return project_points(
                seq.joints3d[person][frame], seq.cam_poses[frame], seq.cam_intrinsics
            )
        raise DataError(f"{seq.path}: no joints for box_from={self.box_from!r}")

    def _index(self, seq_index: int) -> list[_Entry]:
        """The person-frames of one sequence."""
        seq = self.sequences[seq_index]
        entries: list[_Entry] = []
        for frame in range(0, seq.num_frames, self.frame_stride):
            for person in range(seq.num_people):
                if not seq.campose_valid[person][frame]:
                    self.skipped["campose"] += 1
                    continue
                box = joints_box(*self._joints2d(seq, person, frame), extend=self.box_extend)
                if box is None:
                    self.skipped["box"] += 1
                    continue
                entries.append(_Entry(seq_index, person, frame, box))
        return entries

    def __len__(self) -> int:
        return len(self.entries)

    def __getitem__(self, index: int) -> EvalSample:
        """Load and crop one person-frame.

        Raises:
            IndexError: If ``index`` is out of range.
            DataFileNotFoundError: If the image is missing.
            DataError: If the box is empty inside the image.
        """
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for {len(self)} samples")
        entry = self.entries[index]
        seq = self.sequences[entry.sequence]
        f, p = entry.frame, entry.person
        image_frame = int(seq.img_frame_ids[f])
        path = self.root / format_template(self.layout.image, sequence=seq.name, frame=image_frame)
        image = read_rgb(path, "3DPW image")
        box = process_box(entry.box_raw, (image.shape[1], image.shape[0]))
        if box is None:
            raise DataError(f"{path}: person box {entry.box_raw.tolist()} is outside the image")
        crop = crop_person(image, box)
        to_crop = np.vstack([crop.image_to_crop, [0.0, 0.0, 1.0]])
        return EvalSample(
            image=crop.image,
            box=box.astype(np.float32),
            crop_to_image=crop.crop_to_image,
            pose=seq.poses[p][f].copy(),
            betas=seq.betas[p].copy(),
            betas_clothed=None if seq.betas_clothed is None else seq.betas_clothed[p].copy(),
            trans=seq.trans[p][f].copy(),
            gender=seq.genders[p],
            cam_pose=seq.cam_poses[f].copy(),
            cam_intrinsics=seq.cam_intrinsics.copy(),
            crop_intrinsics=to_crop @ seq.cam_intrinsics,
            v_template_clothed=seq.v_template_clothed[p],
            joints2d=self._crop_joints(seq, p, f, crop.image_to_crop),
            meta={
                "dataset": "pw3d",
                "sequence": seq.name,
                "frame": f,
                "image_frame": image_frame,
                "person": p,
                "image_path": str(path),
                "bbox_raw": [float(v) for v in entry.box_raw],
            },
        )

    @staticmethod
    def _crop_joints(
        seq: PW3DSequence, person: int, frame: int, image_to_crop: np.ndarray
    ) -> np.ndarray | None:
        """``poses2d`` of one person-frame in crop pixels (confidence 0 outside)."""
        if seq.poses2d is None:
            return None
        joints = seq.poses2d[person][frame]
        xy = apply_affine(image_to_crop, joints[:, :2])
        conf = np.where(points_in_crop(xy) & (joints[:, 2] > 0), joints[:, 2], 0.0)
        return np.concatenate([xy, conf[:, None]], axis=1).astype(np.float32)


def collate_eval(samples: list[EvalSample]) -> dict[str, Any]:
    """Batch :class:`EvalSample` s: arrays stacked into tensors, ``image`` as
    ``(B, 3, H, W)``; optional fields and templates of different sizes stay lists;
    ``meta`` is a list.

    Raises:
        ValueError: For an empty batch.
    """
    if not samples:
        raise ValueError("collate_eval: empty batch; expected at least one EvalSample")
    out: dict[str, Any] = {"meta": [s.meta for s in samples]}
    images = np.stack([s.image for s in samples]).transpose(0, 3, 1, 2)
    out["image"] = torch.from_numpy(np.ascontiguousarray(images, dtype=np.float32))
    out["gender"] = torch.as_tensor([s.gender for s in samples], dtype=torch.int64)
    for key in (
        "box",
        "crop_to_image",
        "pose",
        "betas",
        "trans",
        "cam_pose",
        "cam_intrinsics",
        "crop_intrinsics",
        "v_template_clothed",
        "betas_clothed",
        "joints2d",
    ):
        values = [getattr(s, key) for s in samples]
        if any(v is None for v in values) or len({v.shape for v in values}) != 1:
            out[key] = values
        else:
            out[key] = torch.as_tensor(np.stack(values))
    return out


def _release_number(value: Any, shape: tuple[int, ...], what: str, name: str) -> np.ndarray:
    """A list of numbers from the release's JSON as a float64 array of ``shape``."""
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise DataError(f"{name}: {what} is not numeric ({e})") from e
    if a.size != int(np.prod(shape)) or not np.all(np.isfinite(a)):
        raise DataError(f"{name}: {what}: expected {int(np.prod(shape))} finite numbers, got "
                        f"shape {a.shape}")
    return a.reshape(shape)


class PW3DReleaseList:
    """3DPW's person-frames as the release evaluates them: its own list.

    The release (``data/PW3D/PW3D.py``) reads a COCO-style file of the test split
    (``3DPW_test.json``, made by the Pose2Pose / I2L-MeshNet preprocessing; not part of
    3DPW) and takes every 25th of its annotations, in file order. Each annotation carries
    the box, the person index and the true SMPL parameters in the **camera** frame
    (``smpl_param``: ``pose`` 72, ``shape`` 10, ``trans`` 3, ``gender``); each image its
    ``sequence``, ``file_name`` and intrinsics (``cam_param``: ``focal``, ``princpt``). The
    clothed templates and ``betas_clothed`` still come from the sequence pickles. With this
    list, :mod:`clothwild.eval.pw3d` measures on the paper's person-frames, and the
    release's Pose2Pose bodies (``3DPW_test_Pose2Pose.json``, keyed by annotation id) can
    stand in for BodyNet.

    Items are :class:`EvalSample` s (``cam_pose`` the identity, ``joints2d`` ``None``,
    ``meta["ann_id"]`` the annotation id; ``frame`` the image's frame number).

    Attributes:
        root: The 3DPW folder.
        list_path: The release's list.
        entries: ``(annotation, image)`` of every person-frame taken.
        skipped: Annotations the stride took whose box lies outside their image (the
            release skips them too).
        sequences: Sequence name -> :class:`PW3DSequence` (read on first use).
        frame_stride: Every ``frame_stride``-th annotation is taken (25).
    """

    def __init__(self, root: str | os.PathLike[str], list_path: str | os.PathLike[str],
                 split: str = "test", *, layout: PW3DLayout = PW3DLayout(),
                 frame_stride: int = 25) -> None:
        """Read the list (plain JSON) and index its person-frames.

        Raises:
            DataFileNotFoundError: If the list or the 3DPW folder is missing.
            DataError: For a list without ``images`` and ``annotations`` or an
                annotation without the fields the evaluation needs.
        """
        from clothwild.data.files import read_json

        if isinstance(frame_stride, bool) or not isinstance(frame_stride, int) or frame_stride < 1:
            raise ValueError(f"frame_stride={frame_stride!r}; expected a positive int")
        self.root = require_dir(root, "3DPW folder")
        self.list_path = Path(list_path)
        self.split = split
        self.layout = layout
        self.frame_stride = frame_stride
        doc = read_json(self.list_path, "release's 3DPW list (3DPW_test.json)")
        name = str(self.list_path)
        if not isinstance(doc, dict) or not isinstance(doc.get("images"), list) or \
                not isinstance(doc.get("annotations"), list):
            raise DataError(f"{name}: expected a COCO-style document with images and "
                            "annotations (the release's 3DPW_test.json)")
        images = {img.get("id"): img for img in doc["images"]
                  if isinstance(img, dict) and is_coco_id(img.get("id"))}
        self.entries: list[tuple[dict, dict]] = []
        self._boxes: list[tuple[np.ndarray, np.ndarray]] = []  # (the file's, processed)
        self.skipped = 0
        for i, ann in enumerate(doc["annotations"]):
            if i % frame_stride:
                continue
            img = (images.get(ann.get("image_id"))
                   if isinstance(ann, dict) and is_coco_id(ann.get("image_id")) else None)
            if img is None:
                raise DataError(f"{name}: annotation {i} names no image of the file")
            for key in ("id", "person_id", "bbox", "smpl_param"):
                if key not in ann:
                    raise DataError(f"{name}: annotation {ann.get('id', i)} has no {key!r}")
            for key in ("sequence", "file_name", "width", "height", "cam_param"):
                if key not in img:
                    raise DataError(f"{name}: image {img.get('id')} has no {key!r}")
            for key in ("width", "height"):
                if not is_positive_int(img[key]):
                    raise DataError(f"{name}: image {img.get('id')} {key} {img[key]!r}; "
                                    "expected a positive integer (pixels)")
            if isinstance(ann["person_id"], bool) or not isinstance(ann["person_id"], int):
                raise DataError(f"{name}: annotation {ann['id']} person_id "
                                f"{ann['person_id']!r}; expected an integer")
            for where, key in ((img, "cam_param"), (ann, "smpl_param")):
                if not isinstance(where[key], dict):
                    raise DataError(f"{name}: {key} of annotation {ann['id']} is a "
                                    f"{type(where[key]).__name__}; expected an object")
            raw = _release_number(ann["bbox"], (4,), f"annotation {ann['id']}: bbox", name)
            box = process_box(raw, (int(img["width"]), int(img["height"])))  # as the release
            if box is None:  # the release skips these (after the stride)
                self.skipped += 1
                continue
            self.entries.append((ann, img))
            self._boxes.append((raw, box))
        if not self.entries:
            raise DataError(f"{name}: no annotations with a box in their image")
        self._sequences: dict[str, PW3DSequence] = {}

    @property
    def sequences(self) -> list[PW3DSequence]:
        """Every sequence the list names (read now if not yet)."""
        for _, img in self.entries:
            self.sequence(str(img["sequence"]))
        return [self._sequences[k] for k in sorted(self._sequences)]

    def sequence(self, name: str) -> PW3DSequence:
        """The sequence pickle ``name`` (read once)."""
        if name not in self._sequences:
            path = self.root / format_template(self.layout.sequences, split=self.split) / \
                f"{name}.pkl"
            if not path.is_file():
                from clothwild.data.sample import DataFileNotFoundError

                raise DataFileNotFoundError(f"{path}: missing; the release's list "
                                            f"{self.list_path} names sequence {name!r}")
            self._sequences[name] = read_pw3d_sequence(path)
        return self._sequences[name]

    def __len__(self) -> int:
        return len(self.entries)

    def __getitem__(self, index: int) -> EvalSample:
        """Load and crop one person-frame (see the class docstring).

        Raises:
            IndexError: If ``index`` is out of range.
            DataError: For malformed parameters (boxes outside their image were left out
                when the list was read).
        """
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for {len(self)} samples")
        ann, img = self.entries[index]
        name = str(self.list_path)
        seq = self.sequence(str(img["sequence"]))
        person = int(ann["person_id"])
        if not 0 <= person < seq.num_people:
            raise DataError(f"{name}: annotation {ann['id']}: person {person} of "
                            f"{seq.num_people} in {seq.path}")
        folder = Path(format_template(self.layout.image, sequence=str(img["sequence"]),
                                      frame=0)).parent
        path = self.root / folder / str(img["file_name"])
        image = read_rgb(path, "3DPW image")
        raw, box = self._boxes[index]
        crop = crop_person(image, box)
        cam = img["cam_param"]
        f = _release_number(cam.get("focal"), (2,), "cam_param.focal", name)
        c = _release_number(cam.get("princpt"), (2,), "cam_param.princpt", name)
        K = np.array([[f[0], 0.0, c[0]], [0.0, f[1], c[1]], [0.0, 0.0, 1.0]])
        smpl = ann["smpl_param"]
        to_crop = np.vstack([crop.image_to_crop, [0.0, 0.0, 1.0]])
        stem = Path(str(img["file_name"])).stem
        frame = int(stem.rsplit("_", 1)[-1]) if stem.rsplit("_", 1)[-1].isdigit() else -1
        return EvalSample(
            image=crop.image,
            box=box.astype(np.float32),
            crop_to_image=crop.crop_to_image,
            pose=_release_number(smpl.get("pose"), (72,), "smpl_param.pose", name)
            .astype(np.float32),
            betas=_release_number(smpl.get("shape"), (10,), "smpl_param.shape", name)
            .astype(np.float32),
            betas_clothed=None if seq.betas_clothed is None
            else seq.betas_clothed[person].copy(),
            trans=_release_number(smpl.get("trans"), (3,), "smpl_param.trans", name)
            .astype(np.float32),
            gender=parse_gender(smpl.get("gender"), f"{name}: annotation {ann['id']}"),
            cam_pose=np.eye(4),
            cam_intrinsics=K,
            crop_intrinsics=to_crop @ K,
            v_template_clothed=seq.v_template_clothed[person],
            joints2d=None,
            meta={"dataset": "pw3d", "sequence": str(img["sequence"]), "frame": frame,
                  "image_frame": frame, "person": person, "image_path": str(path),
                  "bbox_raw": [float(v) for v in raw], "ann_id": ann["id"]},
        )
