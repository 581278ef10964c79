"""Label conventions: LIP parsing ids to ClothWild cloth labels, the coat rule, genders.

Cloth labels (REFERENCE.md §4, the release's ``parse_set``): LIP ids (REFERENCE.md §7)
``5 upper-clothes -> 1 uppercloth``, ``7 coat -> 2 coat``, ``9 pants -> 3 pants``,
``12 skirt -> 4 skirts``, ``18 / 19 shoes -> 5 shoes``; ``0`` background ``-> -1``
(unknown); every other LIP id (hair 2, dress 6, face, arms, legs, ...) ``-> 0``
(foreground, not one of the five garments); ids outside ``0..19`` ``-> -1``.

A coat seen without any upper cloth in the same annotation is relabelled as upper cloth
(:func:`relabel_coat_without_upper`; the release's "remove coat ambiguity").
"""

from __future__ import annotations

from typing import Any

import numpy as np

from clothwild.data.sample import (
    GENDER_FEMALE,
    GENDER_MALE,
    GENDER_UNKNOWN,
    LABEL_NON_CLOTH,
    LABEL_UNKNOWN,
    DataError,
)
from clothwild.names import GARMENTS

__all__ = [
    "LIP_NUM_CLASSES",
    "LIP_TO_GARMENT",
    "cloth_label",
    "cloth_labels_from_lip",
    "parse_gender",
    "relabel_coat_without_upper",
]

#: LIP has ids ``0..19``.
LIP_NUM_CLASSES = 20

#: LIP ids of each garment (the release's ``parse_set``, hair left out: not a garment).
LIP_TO_GARMENT: dict[int, str] = {
    5: "uppercloth",
    7: "coat",
    9: "pants",
    12: "skirts",
    18: "shoes",
    19: "shoes",
}


def cloth_label(garment: str) -> int:
    """The 1-based label of a garment name (``uppercloth -> 1`` ... ``shoes -> 5``)."""
    return GARMENTS.index(garment) + 1  # type: ignore[arg-type]


def _lip_lookup() -> np.ndarray:
    """``(256,)`` int64 table from LIP id to cloth label."""
    table = np.full(256, LABEL_UNKNOWN, dtype=np.int64)
    table[1:LIP_NUM_CLASSES] = LABEL_NON_CLOTH
    for lip_id, garment in LIP_TO_GARMENT.items():
        table[lip_id] = cloth_label(garment)
    return table


_LIP_TABLE = _lip_lookup()


def cloth_labels_from_lip(lip_ids: np.ndarray) -> np.ndarray:
    """Map LIP ids to cloth labels (see the module docstring).

    Args:
        lip_ids: ``(...)`` integer LIP ids; negative values mean "no parsing here".

    Returns:
        ``(...)`` int64 labels in ``-1..5``.
    """
    ids = np.asarray(lip_ids, dtype=np.int64)
    out = np.full(ids.shape, LABEL_UNKNOWN, dtype=np.int64)
    ok = (ids >= 0) & (ids < 256)
    out[ok] = _LIP_TABLE[ids[ok]]
    return out


def relabel_coat_without_upper(labels: np.ndarray) -> np.ndarray:
    """Relabel coat points as upper cloth when no point of the annotation is upper cloth.

    Args:
        labels: ``(N,)`` cloth labels of one annotation's DensePose points.

    Returns:
        ``(N,)`` int64, a new array.
    """
    out = np.array(labels, dtype=np.int64, copy=True)
    upper, coat = cloth_label("uppercloth"), cloth_label("coat")
    if not (out == upper).any():
        out[out == coat] = upper
    return out


_GENDER_VALUES: dict[str, int] = {
    "male": GENDER_MALE,
    "m": GENDER_MALE,
    "female": GENDER_FEMALE,
    "f": GENDER_FEMALE,
    "neutral": GENDER_UNKNOWN,
    "unknown": GENDER_UNKNOWN,
    "": GENDER_UNKNOWN,
}


def parse_gender(value: Any, source: str) -> int:
    """Turn a gender entry into ``-1`` unknown, ``0`` male, ``1`` female.

    Accepted (case-insensitive): ``male``/``m``, ``female``/``f``, ``neutral``,
    ``unknown``, ``""`` and ``None`` (unknown).

    Args:
        value: The entry.
        source: Where it came from (file and key), for the message.

    Raises:
        DataError: For anything else.
    """
    if value is None:
        return GENDER_UNKNOWN
    if isinstance(value, bytes):
        value = value.decode("latin-1")
    if isinstance(value, str) and value.strip().lower() in _GENDER_VALUES:
        return _GENDER_VALUES[value.strip().lower()]
    raise DataError(f"{source}: gender {value!r}; expected 'male', 'female' or 'neutral'")
