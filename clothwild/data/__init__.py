"""Training and evaluation data in the official formats, behind one interface.

:func:`load_dataset` returns a ``torch.utils.data.Dataset``:

* ``coco``: MSCOCO persons + LIP parsing + DensePose + gender (:mod:`.coco`);
* ``deepfashion2``: DeepFashion2 + SCHP parsing + DensePose + gender
  (:mod:`.deepfashion2`);
* ``synthetic``: clothwild's synthetic renders, written in the COCO loader's formats
  (:data:`.coco.SYNTHETIC_LAYOUT`, Anny vertex indices);
* ``pw3d``: 3DPW test sequences for the Chamfer distance (:mod:`.pw3d`).

The first three yield :class:`Sample` (batch with :func:`collate`), ``pw3d`` yields
:class:`EvalSample` (batch with :func:`collate_eval`).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from clothwild.data.coco import SYNTHETIC_LAYOUT, CocoDataset, CocoFilter, CocoLayout
from clothwild.data.crop import AugmentConfig, AugmentParams, crop_person, process_box
from clothwild.data.deepfashion2 import (
    DF2_TO_GARMENT,
    DeepFashion2Dataset,
    DeepFashion2Layout,
    df2_garments,
)
from clothwild.data.densepose import DensePoseConvention
from clothwild.data.files import require_dir
from clothwild.data.pw3d import EvalSample, PW3DDataset, PW3DLayout, collate_eval
from clothwild.data.sample import DP_POINTS, DataError, DataFileNotFoundError, Sample, collate

__all__ = [
    "DATASETS",
    "DF2_TO_GARMENT",
    "DP_POINTS",
    "SYNTHETIC_LAYOUT",
    "AugmentConfig",
    "AugmentParams",
    "CocoDataset",
    "CocoFilter",
    "CocoLayout",
    "DataError",
    "DataFileNotFoundError",
    "DeepFashion2Dataset",
    "DeepFashion2Layout",
    "DensePoseConvention",
    "EvalSample",
    "PW3DDataset",
    "PW3DLayout",
    "Sample",
    "collate",
    "collate_eval",
    "crop_person",
    "df2_garments",
    "load_dataset",
    "process_box",
]

#: The names :func:`load_dataset` knows.
DATASETS: tuple[str, ...] = ("coco", "deepfashion2", "synthetic", "pw3d")

#: Short split names mapped to each data set's own (others are used verbatim).
_SPLIT_ALIASES: dict[str, dict[str, str]] = {
    "coco": {"train": "train2017", "val": "val2017"},
    "deepfashion2": {"val": "validation"},
    "synthetic": {},
    "pw3d": {"val": "validation"},
}


def _augment_config(augment: AugmentConfig | bool | None, split: str) -> AugmentConfig:
    """``None``: train augmentation for training splits; a bool: ``AugmentConfig(bool)``."""
    if isinstance(augment, AugmentConfig):
        return augment
    if augment is None:
        return AugmentConfig(train=split.startswith("train"))
    if isinstance(augment, bool):
        return AugmentConfig(train=augment)
    raise TypeError(f"augment={augment!r}; expected an AugmentConfig, a bool or None")


def load_dataset(
    name: str,
    root: str | os.PathLike[str],
    split: str | None = None,
    augment: AugmentConfig | bool | None = None,
    **options: Any,
) -> torch.utils.data.Dataset:
    """Open a data set by name.

    Args:
        name: One of :data:`DATASETS`.
        root: The data set folder.
        split: ``train`` / ``val`` / ``test`` (``train`` -> ``train2017``, ``val`` ->
            ``val2017`` for COCO, ``val`` -> ``validation`` for DeepFashion2 and 3DPW) or
            the data set's own split name; ``None``: ``test`` for ``pw3d`` (evaluation
            only), ``train`` for the others.
        augment: Augmentation; ``None`` trains on ``train*`` splits only. Must not
            train for ``pw3d`` (evaluation only).
        **options: Passed to the loader class (``layout``, ``stride``, ``seed``,
            ``frame_stride``, ...).

    Returns:
        The ``Dataset``.

    Raises:
        ValueError: For an unknown name or training augmentation on ``pw3d``.
        DataFileNotFoundError: If ``root`` or a required file is missing.
        DataError: For malformed files.
    """
    if name not in DATASETS:
        raise ValueError(f"unknown data set {name!r}; expected one of {', '.join(DATASETS)}")
    root_path = require_dir(Path(root), f"{name} data set folder")
    if split is None:
        split = "test" if name == "pw3d" else "train"
    split_name = _SPLIT_ALIASES[name].get(split, split)
    if name == "pw3d":
        if augment not in (None, False) and not (
            isinstance(augment, AugmentConfig) and not augment.train
        ):
            raise ValueError("pw3d is evaluation-only; expected augment None or False")
        return PW3DDataset(root_path, split_name, **options)
    config = _augment_config(augment, split_name)
    if name == "deepfashion2":
        return DeepFashion2Dataset(root_path, split_name, augment=config, **options)
    if name == "synthetic":
        options.setdefault("layout", SYNTHETIC_LAYOUT)
        options.setdefault("body_model", "anny")
        options.setdefault("num_vertices", None)
        return CocoDataset(root_path, split_name, augment=config, name="synthetic", **options)
    return CocoDataset(root_path, split_name, augment=config, **options)
