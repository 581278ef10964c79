"""The shared part of the image + parsing + DensePose loaders (COCO, DeepFashion2, synthetic).

A loader turns its annotation files into :class:`PersonRecord` s (paths and boxes only);
:class:`PersonDataset` turns a record into a :class:`~clothwild.data.sample.Sample`:

1. load the image (guarded loader) and process the raw box
   (:func:`~clothwild.data.crop.process_box`: sanitise, pad to 0.75, scale 1.25);
2. draw the augmentation (training only) and crop to 256x192;
3. read the DensePose points (image pixels) and the parsing id under each point
   (nearest pixel), map ids to cloth labels, apply the coat rule over *all* of the
   annotation's points (so augmentation never changes a label); the same labels for
   every crop pixel give ``Sample.cloth_map``;
4. move points and keypoints into the crop; DensePose points outside it are dropped,
   keypoints outside it get visibility 0.

Randomness: item ``i`` of epoch ``e`` draws from ``numpy.random.default_rng((seed, e,
i))``, so a sample depends only on ``(seed, epoch, index)``, not on worker scheduling;
:meth:`PersonDataset.get` takes an explicit generator instead.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from clothwild.data.crop import (
    CROP_HW,
    AugmentConfig,
    apply_affine,
    check_box_in_image,
    crop_person,
    points_in_crop,
    process_box,
    sample_augment,
)
from clothwild.data.densepose import DensePoseConvention, load_densepose
from clothwild.data.files import read_json, read_rgb
from clothwild.data.labels import (
    cloth_label,
    cloth_labels_from_lip,
    parse_gender,
    relabel_coat_without_upper,
)
from clothwild.data.parsing import ParsingFrame, lookup_parsing, parsing_in_crop, read_parsing
from clothwild.data.sample import GENDER_UNKNOWN, DataError, Sample

__all__ = [
    "PersonDataset",
    "PersonRecord",
    "build_sample",
    "load_gender_table",
    "read_body_pose",
    "log_index",
    "lookup_gender",
    "transform_keypoints",
]

logger = logging.getLogger(__name__)


@dataclass(frozen=True, eq=False)
class PersonRecord:
    """Where one person's data live (no pixels; built once per data set).

    Attributes:
        image_path: The image file.
        box_raw: ``(4,)`` raw ``xywh`` person box (the annotation's ``bbox``).
        densepose_path: The DensePose ``.npz``.
        parsing_path: The parsing PNG.
        parsing_frame: ``"image"`` or ``"box"`` (see :mod:`clothwild.data.parsing`).
        gender: ``-1`` unknown, ``0`` male, ``1`` female.
        keypoints: ``(17, 3)`` COCO keypoints in image pixels, or ``None``.
        image_wh: ``(width, height)`` the annotation claims, checked on load; or ``None``
            (the box is then checked against the image read).
        body_path: A JSON with the person's body parameters (see
            :func:`read_body_params`), or ``None``.
        meta: Entries copied into :attr:`Sample.meta`.
    """

    image_path: Path
    box_raw: np.ndarray
    densepose_path: Path
    parsing_path: Path
    parsing_frame: ParsingFrame
    gender: int = GENDER_UNKNOWN
    keypoints: np.ndarray | None = None
    image_wh: tuple[int, int] | None = None
    body_path: Path | None = None
    meta: dict[str, Any] = field(default_factory=dict)


def _find_person(path: Path, ann_id: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """``(document, person)`` of annotation ``ann_id`` in a per-image ground-truth JSON."""
    doc = read_json(path, "body parameters")
    people = doc.get("people") if isinstance(doc, dict) else None
    if not isinstance(people, list):
        raise DataError(f"{path}: expected a JSON object with a 'people' list")
    for person in people:
        if isinstance(person, dict) and person.get("ann_id") == ann_id:
            return doc, person
    raise DataError(f"{path}: no person with ann_id {ann_id!r}")


def read_body_params(path: Path, ann_id: Any) -> dict[str, Any]:
    """The body parameters of annotation ``ann_id`` from a per-image ground-truth JSON.

    Args:
        path: A JSON with ``people``: a list of dicts with ``ann_id``, ``body_model``,
            ``gender`` and ``betas`` (a dict shape name -> value, or a list).
        ann_id: The annotation.

    Returns:
        ``{"body_model": str, "gender": str, "betas": dict | list}``.

    Raises:
        DataFileNotFoundError: If the file is missing.
        DataError: If it is malformed or has no person with that ``ann_id``.
    """
    _, person = _find_person(path, ann_id)
    return _identity(path, ann_id, person)


def _identity(path: Path, ann_id: Any, person: dict[str, Any]) -> dict[str, Any]:
    missing = [k for k in ("gender", "betas") if k not in person]
    if missing:
        raise DataError(f"{path}: person {ann_id!r} lacks {', '.join(missing)}")
    return {"body_model": str(person.get("body_model", "anny")),
            "gender": str(person["gender"]), "betas": person["betas"]}


def read_body_pose(path: Path, ann_id: Any) -> dict[str, Any] | None:
    """The posed body and camera of annotation ``ann_id``, where the file has them.

    Args:
        path: A ground-truth JSON as :func:`read_body_params`'s whose person also has
            ``pose.axis_angle`` (``(J, 3)``, the body model's joints) and ``translation``,
            and whose document has a pinhole ``camera`` (``R``, ``t``, ``focal``,
            ``principal``; image pixel centres at integer coordinates), as the synthetic
            data's files do.
        ann_id: The annotation.

    Returns:
        ``{"axis_angle": (J, 3) list, "translation": (3,), "camera": {"R", "t", "focal",
        "principal"}}``, or ``None`` if the person has no pose or the file no camera.

    Raises:
        DataFileNotFoundError: If the file is missing.
        DataError: If it is malformed.
    """
    doc, person = _find_person(path, ann_id)
    return _pose(path, ann_id, doc, person)


def _pose(path: Path, ann_id: Any, doc: dict[str, Any], person: dict[str, Any]
          ) -> dict[str, Any] | None:
    pose, camera = person.get("pose"), doc.get("camera")
    if not isinstance(pose, dict) or not isinstance(camera, dict):
        return None
    try:
        axis_angle = np.asarray(pose["axis_angle"], dtype=np.float64)
        translation = np.asarray(person.get("translation", (0.0, 0.0, 0.0)), dtype=np.float64)
        cam = {"R": np.asarray(camera["R"], dtype=np.float64),
               "t": np.asarray(camera["t"], dtype=np.float64),
               "focal": np.broadcast_to(np.asarray(camera["focal"], dtype=np.float64), (2,)),
               "principal": np.asarray(camera["principal"], dtype=np.float64)}
    except (KeyError, TypeError, ValueError) as err:
        raise DataError(f"{path}: person {ann_id!r}: malformed pose or camera ({err})") from err
    shapes = {"axis_angle": (axis_angle.ndim == 2 and axis_angle.shape[1] == 3),
              "translation": translation.shape == (3,), "R": cam["R"].shape == (3, 3),
              "t": cam["t"].shape == (3,), "principal": cam["principal"].shape == (2,)}
    bad = [k for k, ok in shapes.items() if not ok]
    if bad:
        raise DataError(f"{path}: person {ann_id!r}: pose or camera fields of the wrong "
                        f"shape: {', '.join(bad)}")
    return {"axis_angle": axis_angle.tolist(), "translation": translation.tolist(),
            "camera": {k: v.tolist() for k, v in cam.items()}}


def load_gender_table(path: Path | None) -> dict[str, Any]:
    """Read a gender JSON (an object from id strings to ``"male"`` / ``"female"``).

    Args:
        path: The file, or ``None`` for "no gender labels".

    Returns:
        The raw mapping (values parsed later by :func:`~clothwild.data.labels.parse_gender`).

    Raises:
        DataFileNotFoundError: If ``path`` is given but missing.
        DataError: If it is not a JSON object.
    """
    if path is None:
        return {}
    table = read_json(path, "gender JSON (id -> 'male' / 'female')")
    if not isinstance(table, dict):
        raise DataError(
            f"{path}: top level is {type(table).__name__}; expected an object mapping ids "
            "to 'male' / 'female'"
        )
    return table


def lookup_gender(table: dict[str, Any], keys: tuple[str, ...], source: Path | None) -> int:
    """The gender of the first key of ``keys`` found in ``table`` (unknown if none).

    Raises:
        DataError: For an unrecognised value.
    """
    for key in keys:
        if key in table:
            return parse_gender(table[key], f"{source} [{key!r}]")
    return GENDER_UNKNOWN


def transform_keypoints(
    keypoints: np.ndarray | None, image_to_crop: np.ndarray
) -> np.ndarray | None:
    """Move COCO keypoints into the crop; those unlabelled or outside get visibility 0.

    Args:
        keypoints: ``(17, 3)`` ``(x, y, v)`` in image pixels, or ``None``.
        image_to_crop: ``(2, 3)`` affine.

    Returns:
        ``(17, 3)`` float32 in crop pixels (``x = y = 0`` where unlabelled), or ``None``.
    """
    if keypoints is None:
        return None
    kp = np.asarray(keypoints, dtype=np.float64).reshape(-1, 3)
    xy = apply_affine(image_to_crop, kp[:, :2])
    labelled = kp[:, 2] > 0
    vis = np.where(labelled & points_in_crop(xy, CROP_HW), kp[:, 2], 0.0)
    xy[~labelled] = 0.0
    return np.concatenate([xy, vis[:, None]], axis=1).astype(np.float32)


def build_sample(
    record: PersonRecord,
    augment: AugmentConfig,
    rng: np.random.Generator | None,
    convention: DensePoseConvention,
    num_vertices: int | None,
) -> Sample:
    """Load and crop one person (see the module docstring for the steps).

    Args:
        record: Where the person's data live.
        augment: Augmentation settings.
        rng: Random source (only used when ``augment.train``).
        convention: How the DensePose coordinates are stored.
        num_vertices: Upper bound for DensePose vertex indices, or ``None``.

    Returns:
        The :class:`Sample`.

    Raises:
        DataFileNotFoundError: For a missing image, DensePose or parsing file.
        DataError: For malformed files, a size mismatch or an empty box.
        clothwild.errors.ImageError: For an unreadable image.
    """
    image = read_rgb(record.image_path, "person image")
    height, width = image.shape[:2]
    if record.image_wh is not None and tuple(record.image_wh) != (width, height):
        raise DataError(
            f"{record.image_path}: image is {width}x{height}, the annotation says "
            f"{record.image_wh[0]}x{record.image_wh[1]}"
        )
    if record.image_wh is None:  # an index without the image sizes (DeepFashion2's)
        check_box_in_image(record.box_raw, (width, height), f"{record.image_path}: person box")
    box = process_box(record.box_raw, (width, height))
    if box is None:
        raise DataError(f"{record.image_path}: person box {record.box_raw.tolist()} is empty")
    crop = crop_person(image, box, sample_augment(augment, rng))

    dp = load_densepose(record.densepose_path, record.box_raw, convention, num_vertices)
    parsing = read_parsing(record.parsing_path)
    if record.parsing_frame == "image" and parsing.shape != (height, width):
        raise DataError(
            f"{record.parsing_path}: parsing is {parsing.shape[1]}x{parsing.shape[0]}, the "
            f"image {width}x{height}; expected a full-image parsing (frame 'image')"
        )
    lip_ids = lookup_parsing(parsing, dp.xy, record.parsing_frame, record.box_raw)
    raw_labels = cloth_labels_from_lip(lip_ids)
    labels = relabel_coat_without_upper(raw_labels)
    cloth_map = cloth_labels_from_lip(parsing_in_crop(
        parsing, record.parsing_frame, crop.crop_to_image, CROP_HW, record.box_raw))
    if not (raw_labels == cloth_label("uppercloth")).any():  # the points' coat rule
        cloth_map[cloth_map == cloth_label("coat")] = cloth_label("uppercloth")

    xy = apply_affine(crop.image_to_crop, dp.xy)
    keep = points_in_crop(xy, CROP_HW)
    return Sample(
        image=crop.image,
        box=box.astype(np.float32),
        crop_to_image=crop.crop_to_image,
        dp_xy=xy[keep].astype(np.float32),
        dp_vertex=dp.vertex[keep],
        dp_part=dp.part[keep],
        cloth_label=labels[keep],
        gender=int(record.gender),
        keypoints=transform_keypoints(record.keypoints, crop.image_to_crop),
        meta={
            **record.meta,
            "image_path": str(record.image_path),
            "bbox_raw": [float(v) for v in record.box_raw],
            "augment": crop.params,
            **({} if record.body_path is None else _body_meta(record)),
        },
        cloth_map=cloth_map.astype(np.int8),
    )


def _body_meta(record: PersonRecord) -> dict[str, Any]:
    """``{"body": ...}`` and, where the file has them, ``{"body_pose": ...}`` and
    ``{"person": key}`` (the synthetic person's identity, shared by the samples that show
    the same body and clothes: evaluations resample them together)."""
    assert record.body_path is not None
    ann_id = record.meta.get("ann_id")
    doc, person = _find_person(record.body_path, ann_id)
    out: dict[str, Any] = {"body": _identity(record.body_path, ann_id, person)}
    if isinstance(person.get("person_key"), str):
        out["person"] = person["person_key"]
    pose = _pose(record.body_path, ann_id, doc, person)
    if pose is not None:
        out["body_pose"] = pose
    return out


class PersonDataset(torch.utils.data.Dataset):
    """A ``Dataset`` of :class:`PersonRecord` s returning :class:`Sample` s.

    Attributes:
        records: The people, in order.
        augment: Augmentation settings.
        skipped: Annotations left out while indexing, per reason.
    """

    def __init__(
        self,
        records: list[PersonRecord],
        *,
        augment: AugmentConfig,
        convention: DensePoseConvention,
        num_vertices: int | None,
        seed: int = 0,
        skipped: dict[str, int] | None = None,
    ) -> None:
        """Wrap indexed records.

        Args:
            records: The people.
            augment: Augmentation settings.
            convention: How the DensePose coordinates are stored.
            num_vertices: Upper bound for DensePose vertex indices, or ``None``.
            seed: Base seed of the per-item generators.
            skipped: Indexing statistics to keep.
        """
        self.records = records
        self.augment = augment
        self.convention = convention
        self.num_vertices = num_vertices
        self.seed = int(seed)
        self.epoch = 0
        self.skipped = dict(skipped or {})

    def __len__(self) -> int:
        return len(self.records)

    def person_key(self, index: int) -> str | None:
        """Who item ``index`` shows: the synthetic person's ``person_key`` from its body
        JSON (shared by the samples of one body and clothes), or ``None`` where the data
        set does not say (real photos: each annotation its own person). Reads no pixels.

        Raises:
            IndexError: If ``index`` is out of range.
            DataError: If the body JSON is malformed.
        """
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for {len(self)} samples")
        record = self.records[index]
        if record.body_path is None:
            return None
        _, person = _find_person(record.body_path, record.meta.get("ann_id"))
        key = person.get("person_key")
        return key if isinstance(key, str) else None

    def set_epoch(self, epoch: int) -> None:
        """Select the epoch whose augmentation draws :meth:`__getitem__` makes."""
        self.epoch = int(epoch)

    def rng_for(self, index: int) -> np.random.Generator:
        """The generator of item ``index`` in the current epoch."""
        return np.random.default_rng((self.seed, self.epoch, int(index)))

    def get(self, index: int, rng: np.random.Generator | None = None) -> Sample:
        """Item ``index`` with an explicit random source (``None``: the item without its
        augmentation draws, as an evaluation reads it).

        Raises:
            IndexError: If ``index`` is out of range.
        """
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for {len(self)} samples")
        record = self.records[index]
        augment = self.augment if rng is not None or not self.augment.train else \
            replace(self.augment, train=False)
        return build_sample(record, augment, rng, self.convention, self.num_vertices)

    def __getitem__(self, index: int) -> Sample:
        if -len(self) <= index < 0:  # the same item, and draws, as its positive index
            index += len(self)
        rng = self.rng_for(index) if self.augment.train else None
        return self.get(index, rng)


def log_index(name: str, root: Path, kept: int, skipped: dict[str, int]) -> None:
    """Log what indexing kept and left out."""
    reasons = ", ".join(f"{k} {v}" for k, v in sorted(skipped.items()) if v) or "none"
    logger.info("%s at %s: %d people (skipped: %s)", name, root, kept, reasons)
