"""Cloth-to-body mapping (ClothWild, ECCV 2022, Sec. 4.1, first step; REFERENCE.md §4).

Each DensePose point of a sample carries a body vertex index and the cloth label read
from the parsing at its pixel (``-1`` unknown, ``0`` non-cloth, ``1..5`` garment,
:mod:`clothwild.data.sample`). The release turns them into one label per body vertex,
``smpl_cloth_idx[dp_vertex] = dp_cloth_idx``: unlabelled vertices stay ``-1`` and, where
several points hit the same vertex, the *last* one wins (numpy's assignment order);
:func:`vertex_cloth_labels` does the same, deterministically, over the points that are
not padding (``dp_mask``). Likewise :func:`vertex_part_labels` for the DensePose part
(0-based, as the release's ``smpl_patch_idx``).

After that mapping the release relabels coat as upper cloth when no vertex is upper
cloth ("coat ambiguity"). The loaders already did it per annotation
(:func:`clothwild.data.labels.relabel_coat_without_upper`); it is repeated here on the
drawn points (:func:`relabel_coat_without_upper`, the release's order), which only
differs when the annotation's upper-cloth points were not drawn.

The targets of the other terms follow: a garment is present when some vertex carries a
label of its target set (:data:`TARGET_LABELS`: upper cloth accepts upper cloth and
coat), existence targets use the garment's own label, and existence is supervised only
where the garment's DensePose part group is visible (:data:`PART_GROUPS`, supplementary
"Supervision on cloth existence").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import torch
from torch import Tensor

from clothwild.names import GARMENTS, Garment, check_garment

__all__ = [
    "GARMENT_PART_GROUP",
    "LABEL_UNKNOWN",
    "PART_GROUPS",
    "TARGET_LABELS",
    "VertexLabels",
    "existence_targets",
    "existence_valid",
    "garment_label",
    "garment_present",
    "relabel_coat_without_upper",
    "scatter_last",
    "vertex_cloth_labels",
    "vertex_part_labels",
]

LABEL_UNKNOWN = -1

#: Labels a garment's DensePose loss counts as "this cloth" (the release's
#: ``target_cloth_idx``): upper cloth also accepts coat.
TARGET_LABELS: dict[Garment, tuple[int, ...]] = {
    "uppercloth": (1, 2),
    "coat": (2,),
    "pants": (3,),
    "skirts": (4,),
    "shoes": (5,),
}

#: 0-based DensePose parts (``I - 1``) of the body regions (release ``ClothClsLoss``).
PART_GROUPS: dict[str, tuple[int, ...]] = {
    "upper": (0, 1, *range(14, 22)),
    "lower": tuple(range(6, 14)),
    "feet": (4, 5),
}

#: Region whose visibility decides whether a garment's existence is supervised.
GARMENT_PART_GROUP: dict[Garment, str] = {
    "uppercloth": "upper",
    "coat": "upper",
    "pants": "lower",
    "skirts": "lower",
    "shoes": "feet",
}


def garment_label(garment: str) -> int:
    """The 1-based label of a garment (``uppercloth -> 1`` ... ``shoes -> 5``)."""
    return GARMENTS.index(check_garment(garment)) + 1


def scatter_last(
    index: Tensor, values: Tensor, valid: Tensor, num_verts: int, fill: int = LABEL_UNKNOWN
) -> Tensor:
    """Per-vertex value of the last valid point that hits each vertex.

    Args:
        index: ``(B, P)`` int64 vertex index per point.
        values: ``(B, P)`` int64 value per point.
        valid: ``(B, P)`` bool, points to use (False: padding).
        num_verts: ``V``.
        fill: Value of vertices no valid point hits.

    Returns:
        ``(B, V)`` int64: ``values[b, p*]`` with ``p*`` the largest valid ``p`` whose
        ``index[b, p] == v``, else ``fill``.

    Raises:
        ValueError: On mismatched shapes or a valid index outside ``[0, V)``.
    """
    if index.ndim != 2 or values.shape != index.shape or valid.shape != index.shape:
        raise ValueError(
            f"index, values and valid must all be (B, P); got {tuple(index.shape)}, "
            f"{tuple(values.shape)}, {tuple(valid.shape)}"
        )
    valid = valid.bool()
    index = index.long()
    if bool(valid.any()):
        used = index[valid]
        if int(used.min()) < 0 or int(used.max()) >= num_verts:
            raise ValueError(
                f"vertex indices range over [{int(used.min())}, {int(used.max())}]; expected "
                f"[0, {num_verts}) (the body model's vertex count)"
            )
    b, p = index.shape
    order = torch.arange(p, device=index.device).expand(b, p)
    order = torch.where(valid, order, torch.full_like(order, -1))
    safe = torch.where(valid, index, torch.zeros_like(index))
    last = torch.full((b, num_verts), -1, dtype=torch.long, device=index.device)
    last = last.scatter_reduce(1, safe, order, reduce="amax", include_self=True)
    picked = values.long().gather(1, last.clamp_min(0))
    return torch.where(last >= 0, picked, torch.full_like(picked, fill))


def relabel_coat_without_upper(labels: Tensor) -> Tensor:
    """Relabel coat vertices as upper cloth in samples without any upper-cloth vertex.

    Args:
        labels: ``(B, V)`` per-vertex cloth labels.

    Returns:
        ``(B, V)`` new tensor.
    """
    upper, coat = garment_label("uppercloth"), garment_label("coat")
    no_upper = ~(labels == upper).any(dim=1, keepdim=True)
    return torch.where(no_upper & (labels == coat), torch.full_like(labels, upper), labels)


def vertex_cloth_labels(
    dp_vertex: Tensor, cloth_label: Tensor, dp_mask: Tensor, num_verts: int,
    relabel_coat: bool = True,
) -> Tensor:
    """Cloth label per body vertex from DensePose points (Sec. 4.1, cloth-to-body mapping).

    Args:
        dp_vertex: ``(B, P)`` body vertex per point.
        cloth_label: ``(B, P)`` label per point (``-1..5``).
        dp_mask: ``(B, P)`` bool, False for padding.
        num_verts: ``V``.
        relabel_coat: Apply :func:`relabel_coat_without_upper` afterwards (release).

    Returns:
        ``(B, V)`` int64 labels, ``-1`` where no point says anything.
    """
    labels = scatter_last(dp_vertex, cloth_label, dp_mask, num_verts)
    return relabel_coat_without_upper(labels) if relabel_coat else labels


def vertex_part_labels(
    dp_vertex: Tensor, dp_part: Tensor, dp_mask: Tensor, num_verts: int
) -> Tensor:
    """0-based DensePose part per body vertex (``-1`` where no point hits it).

    Args:
        dp_vertex: ``(B, P)``.
        dp_part: ``(B, P)`` DensePose ``I``, 1-based.
        dp_mask: ``(B, P)`` bool.
        num_verts: ``V``.

    Returns:
        ``(B, V)`` int64.
    """
    return scatter_last(dp_vertex, dp_part.long() - 1, dp_mask, num_verts)


def _in_set(labels: Tensor, values: tuple[int, ...]) -> Tensor:
    """``labels`` (any shape) is one of ``values`` (bool, same shape)."""
    out = torch.zeros_like(labels, dtype=torch.bool)
    for v in values:
        out |= labels == v
    return out


def garment_present(labels: Tensor, garment: str) -> Tensor:
    """Samples where some vertex carries one of the garment's :data:`TARGET_LABELS`.

    This gates the regulariser (the release's ``cloth_exist``).

    Args:
        labels: ``(B, V)`` per-vertex cloth labels.
        garment: Garment type.

    Returns:
        ``(B,)`` bool.
    """
    return _in_set(labels, TARGET_LABELS[check_garment(garment)]).any(dim=1)


def existence_targets(labels: Tensor) -> Tensor:
    """Existence targets ``c*`` (Sec. 4.2): some vertex carries the garment's own label.

    Args:
        labels: ``(B, V)`` per-vertex cloth labels.

    Returns:
        ``(B, 5)`` float in garment order.
    """
    return torch.stack([(labels == garment_label(g)).any(dim=1) for g in GARMENTS], 1).float()


def existence_valid(part_labels: Tensor) -> Tensor:
    """Where existence is supervised: the garment's body region is visible in DensePose.

    Args:
        part_labels: ``(B, V)`` 0-based parts per vertex (``-1`` none).

    Returns:
        ``(B, 5)`` bool in garment order.
    """
    seen = {name: _in_set(part_labels, parts).any(dim=1) for name, parts in PART_GROUPS.items()}
    return torch.stack([seen[GARMENT_PART_GROUP[g]] for g in GARMENTS], 1)


@dataclass
class VertexLabels:
    """Per-vertex targets of a batch.

    Attributes:
        cloth: ``(B, V)`` cloth labels ``-1..5``.
        part: ``(B, V)`` 0-based DensePose parts, ``-1`` none.
    """

    cloth: Tensor
    part: Tensor

    @classmethod
    def from_batch(
        cls, batch: Mapping[str, Tensor], num_verts: int, relabel_coat: bool = True
    ) -> VertexLabels:
        """Build from :func:`clothwild.data.sample.collate` output.

        Args:
            batch: With ``dp_vertex``, ``cloth_label``, ``dp_part``, ``dp_mask`` ``(B, P)``.
            num_verts: ``V`` of the body model the vertex indices refer to.
            relabel_coat: See :func:`vertex_cloth_labels`.

        Returns:
            The labels.

        Raises:
            KeyError: If a key is missing.
            ValueError: On wrong shapes or vertex indices out of range.
        """
        mask = batch["dp_mask"].bool()
        cloth = vertex_cloth_labels(batch["dp_vertex"], batch["cloth_label"], mask, num_verts,
                                    relabel_coat)
        part = vertex_part_labels(batch["dp_vertex"], batch["dp_part"], mask, num_verts)
        return cls(cloth, part)
