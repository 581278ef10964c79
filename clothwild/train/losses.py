"""ClothWild's training losses (ECCV 2022, Sec. 4; REFERENCE.md §4), release behaviour.

``L_total = w_dp L_dp + w_reg L_reg + w_exist L_exist + w_gender L_gender`` (Eq. 2),
weights 1, 0.1, 0.01, 0.01 (:class:`LossConfig`).

**DensePose-based loss** ``L_dp`` (Sec. 4.1, Eq. 3), for each garment ``i`` with a
decoder ``C``:

1. *Cloth-to-body mapping*: one cloth label per body vertex from the DensePose points
   (:mod:`clothwild.train.labels`).
2. *Query points*: a ``21^3`` grid ``b_min + k (b_max - b_min) / 21`` (``b_max``
   excluded, x-major) in a per-garment box around the canonical body, from its joints
   (:func:`query_box`, the supplementary's "query point selection" formulas). For upper
   cloth and coat the release drops three blocks of grid cells the garment never
   occupies, leaving 6601 points (:func:`upper_body_empty_cells`). Only the left shoe
   is decoded; the right shoe's query points are the left's mirrored in ``x`` and take
   the same decoder values (the release's ``get_right_shoe``), so shoes have
   ``2 x 21^3`` query points.
3. *Loss*: each query point takes the label of its nearest labelled body vertex,
   vertices closer than ``min_dist`` (coat 3 cm) counting as 9999 m away (the release's
   sentinel: such a vertex is never near, and a point whose every labelled vertex is
   that close takes the first one's label). With ``d`` that distance,
   ``S`` "the label is in the garment's target set" (upper cloth: upper cloth or coat),
   ``tau`` 3 cm (coat 10 cm) and ``d_max`` 0.1 (shoes 0.01)::

       L_i = exist_i / N_q * sum_j [d_j < tau] (S_j |C(x_j)| + (1 - S_j) |C(x_j) - d_max|)

   with ``N_q`` all query points of the garment and ``exist_i`` "some query point's
   nearest label is in the target set" (the release's ``cloth_exist``). ``L_dp`` is the
   batch mean of ``sum_i L_i``.

Differences from the paper, following the release: the sum over garments is not divided
by ``N_c``; the regulariser is a mean square, not an L2 norm; the skirt box is
``1.5 v_min - 0.5 v_max .. 1.5 v_max - 0.5 v_min`` deep (paper: 1.25 / 0.25); the right
shoe's points are the mirrored left box (paper: a box of its own from the right joints).

**Efficiency.** The decoder is the expensive part, and only query points within ``tau``
of a labelled vertex contribute. :func:`densepose_loss` therefore finds, around each of
the (at most ``N_p = 196``) labelled vertices of a sample, the grid cells of an index box
that can lie within ``tau`` and measures only those pairs (exactly: the same pair
distances as the all-pairs search), decodes only the near points of samples where the
garment exists, all samples in one call of
:func:`clothwild.cloth.train.batched_forward` (first layer collapsed, padded to the
largest count), and runs an all-pairs search only for the rare sample where a target
label occurs but no near point has it as its nearest label (``exist_i`` then depends on
far points). :func:`dense_reference_loss` is the release's computation as it is (every
grid point decoded, each sample's grid against all its labelled vertices): same value
and gradient, for tests and the benchmark.

*Upper-body "empty" cells* (our reading of the release's ``is_empty``, with ``R = 21``,
grid index ``(ix, iy, iz)``, ``x`` from the right hand to the left, ``y`` up, ``z`` back
to front; ``iy < R//2`` is below the chest joint): ``ix < R//4, iy < R//2`` (under the
right arm, beside the torso), ``ix >= 3 (R//4), iy < R//2`` (the same on the left) and
``R//4 <= ix < 3 (R//4), R//4 <= iy < R//2, iz < R//3`` (behind the lower back, from
about pelvis to chest height, the rear third of the box depth).
"Empty" is space that no upper garment reaches, so those cells are not query points at
all (they do not count in ``N_q`` either).

**Other terms** (Sec. 4.2): ``L_reg = 1/2 sum_i alpha_i (mean_b,d [exist_i] z_cut^2 +
mean_b,d [exist_i] z_style^2)`` with ``alpha`` 1 (shoes 0.1) and ``exist_i`` "some
vertex has a target label" (means over the whole batch); ``L_exist`` the BCE of the
existence scores, averaged over the (sample, garment) pairs whose DensePose body
region is visible; ``L_gender`` the cross-entropy over (male, female), neutral/unknown
samples ignored. Both classification terms are 0 when nothing is supervised (the release
returns NaN there).

**Silhouette loss** (the ablation, Table 4; release ``SdfParseLoss``): the decoded query
points are projected to the crop; per pixel, the smallest field value of the points that
fall in it should be 0 on the garment's parsing mask and the largest should be ``d_max``
off it; pixels no point hits cost nothing. Simplification: posing the canonical query
points and projecting them is left to the caller, who passes their crop pixel
coordinates (:class:`SilhouetteTarget`, :func:`project_points` for the crop camera);
pixels are found by truncation, as the release's ``.long()``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor

from clothwild.body.model import SMPL_JOINT_NAMES, BodyModel, BodyShape, CanonicalBody
from clothwild.cloth.config import garment_config
from clothwild.cloth.decoder import ClothDecoder, encode_offsets, release_network
from clothwild.cloth.train import batched_forward
from clothwild.names import GARMENTS, Garment, check_garment
from clothwild.net.clothnet import ClothNetOutput
from clothwild.train.labels import (
    TARGET_LABELS,
    VertexLabels,
    existence_targets,
    existence_valid,
    garment_present,
)

__all__ = [
    "CanonicalBatch",
    "GarmentLossConfig",
    "LossConfig",
    "LossTerms",
    "QueryPoints",
    "RELEASE_GARMENT_LOSS",
    "SilhouetteTarget",
    "canonical_batch",
    "clothwild_loss",
    "dense_reference_loss",
    "densepose_loss",
    "existence_loss",
    "garment_densepose_loss",
    "garment_query_points",
    "gender_loss",
    "grid_points",
    "nearest_labelled_vertex",
    "project_points",
    "query_box",
    "regulariser_loss",
    "silhouette_loss",
    "stack_canonical",
    "upper_body_empty_cells",
]

_J = {name: i for i, name in enumerate(SMPL_JOINT_NAMES)}

#: Query points per distance chunk (bounds the ``(B, chunk, L)`` distance tensor).
_CHUNK = 1024


# ----------------------------------------------------------------------------- configs


@dataclass(frozen=True)
class GarmentLossConfig:
    """DensePose-loss settings of one garment (release ``config.py``).

    Attributes:
        tau: Query points farther than this from their nearest labelled vertex are not
            supervised (``dist_thresh``), metres.
        min_dist: Labelled vertices closer than this to a query point are ignored when
            looking for its nearest one (``min_dist_thresh``), metres.
        d_max: The decoder's saturation distance, target off the garment (``sdf_thresh``).
        reg_weight: ``alpha_i`` of the regulariser (``cloth_reg_weight``).
        drop_empty: Drop the upper-body "empty" grid cells (upper cloth, coat).
        mirror_x: Also query the points mirrored in ``x`` with the same values (shoes).
    """

    tau: float = 0.03
    min_dist: float = 0.0
    d_max: float = 0.1
    reg_weight: float = 1.0
    drop_empty: bool = False
    mirror_x: bool = False

    def __post_init__(self) -> None:
        """Check the distances.

        Raises:
            ValueError: If ``tau`` or ``d_max`` is not positive or ``min_dist < 0``.
        """
        if not (self.tau > 0 and self.d_max > 0 and self.min_dist >= 0):
            raise ValueError(
                f"need tau > 0, d_max > 0, min_dist >= 0; got tau={self.tau}, "
                f"d_max={self.d_max}, min_dist={self.min_dist}"
            )


#: The release's settings per garment.
RELEASE_GARMENT_LOSS: dict[Garment, GarmentLossConfig] = {
    "uppercloth": GarmentLossConfig(0.03, 0.0, 0.1, 1.0, drop_empty=True),
    "coat": GarmentLossConfig(0.10, 0.03, 0.1, 1.0, drop_empty=True),
    "pants": GarmentLossConfig(0.03, 0.0, 0.1, 1.0),
    "skirts": GarmentLossConfig(0.03, 0.0, 0.1, 1.0),
    "shoes": GarmentLossConfig(0.03, 0.0, 0.01, 0.1, mirror_x=True),
}


@dataclass(frozen=True)
class LossConfig:
    """Settings of :func:`clothwild_loss` (defaults: the release's).

    Attributes:
        garments: Per-garment settings; all five garments.
        resolution: Query grid points per axis (21).
        weight_dp: ``lambda_dp`` (1).
        weight_reg: ``lambda_reg`` (0.1).
        weight_existence: ``lambda_exist`` (0.01).
        weight_gender: ``lambda_gender`` (0.01).
        weight_silhouette: Weight of the silhouette loss, used only when silhouette
            targets are passed (the ablation).
        relabel_coat: Relabel coat as upper cloth in samples without upper cloth.
        grid_jitter: Shift each sample's ``L_dp`` query grid by its own random
            sub-cell offset (``batch["grid_offset"]``, a fraction of a cell per axis;
            the box keeps its size and the grid its ``R^3`` points). **Not in the paper
            or the release** (default off). The fixed grid is coarse along the limbs
            (Anny's mean female: 7 cm between points along the arms in the upper-body
            box, 5-5.6 cm up the body in every box), so a sleeve end or a hem is only
            supervised where a grid plane crosses it, and one that ends anywhere
            between two planes costs the same; a fresh offset every step supervises
            every position over training. The silhouette ablation's query points stay
            on the fixed grid. Measured: 1500 steps from the stage-5 ClothNet, the same
            seed and data with and without it, gave test BCC 0.835 and 0.837 (1000
            people, SE 0.005), so the shipped weights do not use it.
    """

    garments: Mapping[Garment, GarmentLossConfig] = field(
        default_factory=lambda: dict(RELEASE_GARMENT_LOSS)
    )
    resolution: int = 21
    weight_dp: float = 1.0
    weight_reg: float = 0.1
    weight_existence: float = 0.01
    weight_gender: float = 0.01
    weight_silhouette: float = 1.0
    relabel_coat: bool = True
    grid_jitter: bool = False

    def __post_init__(self) -> None:
        """Check the garment table and the resolution.

        Raises:
            ValueError: If a garment is missing or unknown, or ``resolution < 2``.
        """
        if set(self.garments) != set(GARMENTS):
            raise ValueError(
                f"LossConfig.garments must have the five garments {GARMENTS}, got "
                f"{tuple(self.garments)}"
            )
        if self.resolution < 2:
            raise ValueError(f"resolution={self.resolution}; expected >= 2")


# ----------------------------------------------------------------------------- bodies


@dataclass
class CanonicalBatch:
    """The batch's bodies in one garment's canonical pose (Sec. 3.3).

    The release looks labels up on the neutral SMPL body and decodes (box, anchors) on
    the gendered one, both with the sample's shape; a caller that wants that passes
    neutral ``verts``/``joints`` and gendered ``anchors``.

    Attributes:
        verts: ``(B, V, 3)`` body vertices (label look-up, box depth).
        joints: ``(B, 24, 3)`` SMPL-equivalent joints in :data:`SMPL_JOINT_NAMES` order.
        anchors: ``(B, K, 3)`` the decoder's anchor vertices.
        surface_mask: ``(V,)`` bool, vertices of the outer skin (the box depth uses only
            those; ``None``: all).
    """

    verts: Tensor
    joints: Tensor
    anchors: Tensor
    surface_mask: Tensor | None = None

    def __post_init__(self) -> None:
        """Check the shapes.

        Raises:
            ValueError: On inconsistent shapes.
        """
        b = self.verts.shape[0]
        if self.verts.ndim != 3 or self.verts.shape[-1] != 3:
            raise ValueError(f"verts must be (B, V, 3), got {tuple(self.verts.shape)}")
        if tuple(self.joints.shape) != (b, len(SMPL_JOINT_NAMES), 3):
            raise ValueError(
                f"joints must be ({b}, {len(SMPL_JOINT_NAMES)}, 3), got "
                f"{tuple(self.joints.shape)}"
            )
        if self.anchors.ndim != 3 or self.anchors.shape[0] != b or self.anchors.shape[2] != 3:
            raise ValueError(f"anchors must be ({b}, K, 3), got {tuple(self.anchors.shape)}")
        if self.surface_mask is not None and tuple(self.surface_mask.shape) != (
            self.verts.shape[1],
        ):
            raise ValueError(
                f"surface_mask must be ({self.verts.shape[1]},), got "
                f"{tuple(self.surface_mask.shape)}"
            )

    @property
    def batch_size(self) -> int:
        """``B``."""
        return int(self.verts.shape[0])

    @property
    def num_verts(self) -> int:
        """``V``."""
        return int(self.verts.shape[1])


def stack_canonical(bodies: Sequence[CanonicalBody]) -> tuple[Tensor, Tensor]:
    """``(verts (B, V, 3), joints (B, 24, 3))`` float32 of ``B`` canonical bodies (joints in
    :data:`SMPL_JOINT_NAMES` order), what :class:`CanonicalBatch` is built from."""
    verts = torch.stack([b.verts.detach().float() for b in bodies])
    joints = torch.stack(
        [torch.stack([b.named_joints[n].detach().float() for n in SMPL_JOINT_NAMES])
         for b in bodies]
    )
    return verts, joints


def canonical_batch(
    model: BodyModel, shapes: Sequence[BodyShape], garment: str, anchor_index: np.ndarray
) -> CanonicalBatch:
    """Bodies of a batch in a garment's canonical pose, from the body model.

    Args:
        model: The body model the batch's DensePose vertex indices refer to.
        shapes: ``B`` body identities, each shaped by its gender's model
            (:meth:`~clothwild.body.model.BodyModel.for_shape`: SMPL's gender files, around
            which the release's SMPLicit layer decodes). Deviation: the release places
            the DensePose labels on the neutral SMPL body of the same betas, clothwild on
            this same gendered body (one body per sample for both; the two differ by the
            templates' few centimetres).
        garment: Garment type (its canonical pose: T-pose, or A* for pants and skirts).
        anchor_index: ``(K,)`` the decoder's anchor vertex indices.

    Returns:
        :class:`CanonicalBatch` in float32.
    """
    cfg = garment_config(garment)
    verts, joints = stack_canonical([model.for_shape(s).canonical(s, cfg.canonical_pose)
                                     for s in shapes])
    idx = torch.as_tensor(np.asarray(anchor_index), dtype=torch.long)
    mask = torch.as_tensor(np.asarray(model.surface_mask, dtype=bool))
    return CanonicalBatch(verts, joints, verts[:, idx], mask)


# ----------------------------------------------------------------------------- queries


def query_box(
    garment: str, joints: Tensor, verts: Tensor, surface_mask: Tensor | None = None
) -> tuple[Tensor, Tensor]:
    """Query box of a garment around canonical bodies (supplementary, "query point selection").

    With ``J`` the joints and ``v_min^z, v_max^z`` the body's depth extent (SMPL frame:
    ``+x`` the subject's left, ``+y`` up, ``+z`` forward; the paper's "chest" is
    ``spine3``, its "toe" ``left_foot``):

    * upper cloth, coat: ``[J_rhand^x, 2 J_pelvis^y - J_chest^y, 1.25 v_min^z -
      0.25 v_max^z]`` to ``[J_lhand^x, 3 J_chest^y - 2 J_pelvis^y, 1.25 v_max^z -
      0.25 v_min^z]``;
    * pants: ``[2.3 J_rankle^x - 1.3 J_pelvis^x, 1.1 J_rankle^y - 0.1 J_pelvis^y, same
      z]`` to ``[3.3 J_pelvis^x - 2.3 J_rankle^x, 1.1 J_pelvis^y - 0.1 J_rankle^y, ...]``;
    * skirts: ``x`` from ``3 J_rankle^x - 2 J_pelvis^x`` to ``4 J_pelvis^x -
      3 J_rankle^x``, ``y`` as pants, ``z`` from ``1.5 v_min^z - 0.5 v_max^z`` to
      ``1.5 v_max^z - 0.5 v_min^z`` (the release; the paper writes 1.25 / 0.25);
    * shoes (the left one): ``[J_lankle^x - 0.15, 1.75 J_lankle^y - 0.75 J_lknee^y,
      (J_lankle^z + J_ltoe^z) / 2 - 0.25]`` to ``[J_lankle^x + 0.15, 0.25 J_lankle^y +
      0.75 J_lknee^y, (J_lankle^z + J_ltoe^z) / 2 + 0.25]``.

    Args:
        garment: Garment type.
        joints: ``(B, 24, 3)`` in :data:`SMPL_JOINT_NAMES` order.
        verts: ``(B, V, 3)`` body vertices.
        surface_mask: ``(V,)`` bool: only these vertices give ``v_min^z, v_max^z``.

    Returns:
        ``(b_min, b_max)``, each ``(B, 3)``.
    """
    g = check_garment(garment)
    J = {name: joints[:, i] for name, i in _J.items()}
    surf = verts if surface_mask is None else verts[:, surface_mask.bool()]
    vmin, vmax = surf[..., 2].min(dim=1).values, surf[..., 2].max(dim=1).values
    if g in ("uppercloth", "coat"):
        pel, chest = J["pelvis"][:, 1], J["spine3"][:, 1]
        lo = [J["right_hand"][:, 0], 2 * pel - chest, 1.25 * vmin - 0.25 * vmax]
        hi = [J["left_hand"][:, 0], 3 * chest - 2 * pel, 1.25 * vmax - 0.25 * vmin]
    elif g in ("pants", "skirts"):
        pel, ank = J["pelvis"], J["right_ankle"]
        a, zf = (2.3, 0.25) if g == "pants" else (3.0, 0.5)
        lo = [a * ank[:, 0] - (a - 1) * pel[:, 0], 1.1 * ank[:, 1] - 0.1 * pel[:, 1],
              (1 + zf) * vmin - zf * vmax]
        hi = [(a + 1) * pel[:, 0] - a * ank[:, 0], 1.1 * pel[:, 1] - 0.1 * ank[:, 1],
              (1 + zf) * vmax - zf * vmin]
    else:
        ank, knee, toe = J["left_ankle"], J["left_knee"], J["left_foot"]
        zc = 0.5 * ank[:, 2] + 0.5 * toe[:, 2]
        lo = [ank[:, 0] - 0.15, 1.75 * ank[:, 1] - 0.75 * knee[:, 1], zc - 0.25]
        hi = [ank[:, 0] + 0.15, 0.25 * ank[:, 1] + 0.75 * knee[:, 1], zc + 0.25]
    return torch.stack(lo, dim=1), torch.stack(hi, dim=1)


def grid_points(b_min: Tensor, b_max: Tensor, resolution: int) -> Tensor:
    """Regular grids ``b_min + k (b_max - b_min) / R``, ``k = 0..R-1`` (``b_max`` excluded).

    Args:
        b_min: ``(B, 3)``.
        b_max: ``(B, 3)``.
        resolution: ``R``.

    Returns:
        ``(B, R^3, 3)``, x-major (point ``ix R^2 + iy R + iz``), as the release's
        ``create_grid``.
    """
    k = torch.arange(resolution, dtype=b_min.dtype, device=b_min.device)
    idx = torch.stack(torch.meshgrid(k, k, k, indexing="ij"), dim=-1).reshape(-1, 3)
    step = (b_max - b_min) / resolution
    return idx[None] * step[:, None, :] + b_min[:, None, :]


def upper_body_empty_cells(resolution: int) -> Tensor:
    """Grid cells the release drops for upper cloth and coat (module docstring).

    Args:
        resolution: ``R`` (21 gives 2660 empty cells, 6601 kept).

    Returns:
        ``(R^3,)`` bool, x-major as :func:`grid_points`.
    """
    r = resolution
    empty = torch.zeros(r, r, r, dtype=torch.bool)
    q, h, t = r // 4, r // 2, r // 3
    empty[:q, :h, :] = True  # right side, below the arms
    empty[q * 3:, :h, :] = True  # left side
    empty[q:q * 3, q:h, :t] = True  # behind the lower back
    return empty.reshape(-1)


@dataclass
class QueryPoints:
    """One garment's query points for a batch, with the grid they come from.

    Attributes:
        points: ``(B, N, 3)`` where labels are looked up (``N = N_q``): the kept grid
            points, followed by their mirror images for the right shoe.
        decode: ``(B, M, 3)`` where the decoder is evaluated (the kept grid points).
        source: ``(N,)`` int64: query point ``j`` takes the value at ``decode[:, source[j]]``.
        b_min: ``(B, 3)`` grid origin.
        step: ``(B, 3)`` grid spacing ``(b_max - b_min) / R``.
        kept: ``(R^3,)`` int64: full grid index -> index into ``decode``, ``-1`` if dropped.
        mirrored: Whether ``points`` holds the mirror copy (``N = 2 M``).
    """

    points: Tensor
    decode: Tensor
    source: Tensor
    b_min: Tensor
    step: Tensor
    kept: Tensor
    mirrored: bool = False

    @property
    def num_queries(self) -> int:
        """``N_q``."""
        return int(self.points.shape[1])

    @property
    def resolution(self) -> int:
        """``R``."""
        return round(int(self.kept.numel()) ** (1 / 3))


def garment_query_points(
    garment: str, bodies: CanonicalBatch, config: GarmentLossConfig, resolution: int = 21,
    offset: Tensor | None = None,
) -> QueryPoints:
    """Build a garment's query points (step 2 of Sec. 4.1).

    Args:
        garment: Garment type.
        bodies: The batch's canonical bodies for that garment.
        config: Its settings (``drop_empty``, ``mirror_x``).
        resolution: Grid points per axis.
        offset: Optional ``(B, 3)`` shift of each sample's grid, in cells (the box moves
            by ``offset * step``; :attr:`LossConfig.grid_jitter`). ``None``: the
            release's grid.

    Returns:
        :class:`QueryPoints` (no gradient).
    """
    with torch.no_grad():
        b_min, b_max = query_box(garment, bodies.joints, bodies.verts, bodies.surface_mask)
        if offset is not None:
            if tuple(offset.shape) != (b_min.shape[0], 3):
                raise ValueError(f"grid offset is {tuple(offset.shape)}, expected "
                                 f"({b_min.shape[0]}, 3)")
            shift = offset.to(b_min) * (b_max - b_min) / resolution
            b_min, b_max = b_min + shift, b_max + shift
        grid = grid_points(b_min, b_max, resolution)
        keep = torch.ones(resolution**3, dtype=torch.bool, device=grid.device)
        if config.drop_empty:
            keep = ~upper_body_empty_cells(resolution).to(grid.device)
            grid = grid[:, keep]
        kept = torch.full((resolution**3,), -1, dtype=torch.long, device=grid.device)
        kept[keep] = torch.arange(int(keep.sum()), device=grid.device)
        m = grid.shape[1]
        source = torch.arange(m, device=grid.device)
        points = grid
        if config.mirror_x:
            mirrored = torch.cat([-grid[..., :1], grid[..., 1:]], dim=-1)
            points = torch.cat([grid, mirrored], dim=1)
            source = torch.cat([source, source])
    return QueryPoints(points, grid, source, b_min, (b_max - b_min) / resolution, kept,
                       config.mirror_x)


# ----------------------------------------------------------------------------- nearest

#: Distance the release gives to vertices within ``min_dist`` (they never count as near,
#: but a point whose every labelled vertex is that close takes the first one's label).
_EXCLUDED = 9999.0


def _pair_dist(p: Tensor, v: Tensor) -> Tensor:
    """Euclidean distance of broadcast point pairs ``(..., 3)``, element by element.

    No reduction kernel and no ``|a|^2 + |b|^2 - 2ab`` shortcut: a pair's value is the
    same whatever else is computed with it, so the fast and the dense loss agree exactly.
    """
    d = p - v
    return torch.sqrt(d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2])


def _compact_labelled(verts: Tensor, labels: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """Labelled vertices first, in ascending index order, padded to the largest count.

    Returns:
        ``(verts (B, L, 3), labels (B, L), ok (B, L) bool)``.
    """
    labelled = labels >= 0
    count = int(labelled.sum(dim=1).max()) if labels.numel() else 0
    order = torch.argsort((~labelled).to(torch.uint8), dim=1, stable=True)[:, :count]
    lv = verts.gather(1, order[..., None].expand(-1, -1, 3))
    return lv, labels.gather(1, order), labelled.gather(1, order)


def _nearest_all_pairs(
    points: Tensor, lv: Tensor, ll: Tensor, ok: Tensor, min_dist: float
) -> tuple[Tensor, Tensor]:
    """Nearest of ``lv`` (compacted, ``ok`` marks real entries) for every point."""
    b, n = points.shape[:2]
    dist = points.new_full((b, n), float("inf"))
    label = torch.full((b, n), -1, dtype=torch.long, device=points.device)
    if lv.shape[1] == 0:
        return dist, label
    for start in range(0, n, _CHUNK):
        d = _pair_dist(points[:, start:start + _CHUNK, None, :], lv[:, None, :, :])
        d = torch.where(d < min_dist, torch.full_like(d, _EXCLUDED), d)
        d = d.masked_fill(~ok[:, None, :], float("inf"))
        best, j = d.min(dim=2)
        dist[:, start:start + _CHUNK] = best
        label[:, start:start + _CHUNK] = ll.gather(1, j)
    label = torch.where(torch.isfinite(dist), label, torch.full_like(label, -1))
    return dist, label


def nearest_labelled_vertex(
    points: Tensor, verts: Tensor, labels: Tensor, min_dist: float = 0.0
) -> tuple[Tensor, Tensor]:
    """Nearest labelled body vertex of every query point (all pairs, release semantics).

    Vertices closer than ``min_dist`` count at distance 9999 (so a point whose every
    labelled vertex is that close takes the first one's label, as in the release); among
    equally near vertices the one with the smallest index wins.

    Args:
        points: ``(B, N, 3)``.
        verts: ``(B, V, 3)``.
        labels: ``(B, V)`` per-vertex cloth labels (``-1``: not labelled).
        min_dist: See :attr:`GarmentLossConfig.min_dist`.

    Returns:
        ``(dist (B, N), label (B, N))``: ``inf`` and ``-1`` where the sample has no
        labelled vertex.
    """
    with torch.no_grad():
        lv, ll, ok = _compact_labelled(verts.to(points.dtype), labels)
        return _nearest_all_pairs(points, lv, ll, ok, min_dist)


def _near_labelled_vertex(
    queries: QueryPoints, lv: Tensor, ll: Tensor, ok: Tensor, tau: float, min_dist: float
) -> tuple[Tensor, Tensor]:
    """Nearest labelled vertex of the query points within ``tau`` of one (grid search).

    For each labelled vertex only the grid cells of an index box around it are tested
    (``floor(2 tau / step) + 3`` per axis, one cell of margin each side; for the mirrored
    copy with the vertex mirrored). The box is separable, so coordinates and squared
    offsets are computed per axis, exactly as :func:`grid_points` and :func:`_pair_dist`
    compute them (same operations, same order): every pair closer than ``tau`` is found
    with the all-pairs distance, bit for bit, and for those query points the result is
    :func:`nearest_labelled_vertex`'s.

    Returns:
        ``(dist (B, N), label (B, N))``, ``inf`` / ``-1`` for points farther than ``tau``
        from every labelled vertex (beyond ``min_dist``).
    """
    b, n = queries.points.shape[:2]
    m, r = queries.decode.shape[1], queries.resolution
    dist = queries.points.new_full((b, n), float("inf"))
    label = torch.full((b, n), -1, dtype=torch.long, device=dist.device)
    big = lv.shape[1]
    if big == 0:
        return dist, label
    step, origin = queries.step[:, None, :], queries.b_min[:, None, :]  # (B, 1, 3)
    counts = (torch.floor(2 * tau / queries.step).amax(dim=0) + 3).long().tolist()
    q_all, d_all, l_all = [], [], []
    lidx = torch.arange(big, device=dist.device)[None, :].expand(b, big)
    for copy in range(2 if queries.mirrored else 1):
        vc = lv if copy == 0 else torch.cat([-lv[..., :1], lv[..., 1:]], dim=-1)
        lo = torch.floor((vc - tau - origin) / step).long()  # (B, L, 3)
        idx, inside, sq = [], [], []
        for axis in range(3):
            i = lo[..., axis, None] + torch.arange(counts[axis], device=lo.device)  # (B, L, c)
            inside.append((i >= 0) & (i < r))
            i = i.clamp(0, r - 1)
            coord = i.to(step.dtype) * step[..., axis, None] + origin[..., axis, None]
            if copy and axis == 0:
                coord = -coord
            delta = coord - lv[..., axis, None]
            idx.append(i)
            sq.append(delta * delta)
        shape = (b, big, *counts)
        flat = (idx[0][..., :, None, None] * r + idx[1][..., None, :, None]) * r + idx[2][
            ..., None, None, :]
        d = torch.sqrt(sq[0][..., :, None, None] + sq[1][..., None, :, None]
                       + sq[2][..., None, None, :])
        valid = (inside[0][..., :, None, None] & inside[1][..., None, :, None]
                 & inside[2][..., None, None, :] & ok[..., None, None, None])
        pos = queries.kept[flat]
        valid &= (pos >= 0) & (d < tau) & (d >= min_dist)
        sel = valid.reshape(b, -1)
        q = (pos.clamp_min(0) + copy * m).reshape(b, -1)
        q_all.append(q)
        d_all.append(torch.where(sel, d.reshape(b, -1), torch.full_like(sel, 1, dtype=d.dtype)
                                 * float("inf")))
        li = lidx[:, :, None, None, None].expand(shape).reshape(b, -1)
        l_all.append(torch.where(sel, li, torch.full_like(li, big)))
    q, d, li = torch.cat(q_all, 1), torch.cat(d_all, 1), torch.cat(l_all, 1)
    dist = dist.scatter_reduce(1, q, d, "amin", include_self=True)
    best = torch.where(d == dist.gather(1, q), li, torch.full_like(li, big))
    first = torch.full((b, n), big, dtype=torch.long, device=dist.device)
    first = first.scatter_reduce(1, q, best, "amin", include_self=True)
    label = torch.where(first < big, ll.gather(1, first.clamp_max(big - 1)), label)
    return dist, label


def _nearest_dense(
    points: Tensor, verts: Tensor, labels: Tensor, min_dist: float
) -> tuple[Tensor, Tensor]:
    """:func:`nearest_labelled_vertex` the release's way: one sample at a time, all its
    labelled vertices (``v_template[mask]``) against all query points."""
    dists, labs = [], []
    for b in range(points.shape[0]):
        mask = labels[b] >= 0
        lv = verts[b][mask].to(points.dtype)[None]
        ll = labels[b][mask][None]
        d, lab = _nearest_all_pairs(points[b:b + 1], lv, ll, torch.ones_like(ll, dtype=torch.bool),
                                    min_dist)
        dists.append(d[0])
        labs.append(lab[0])
    return torch.stack(dists), torch.stack(labs)


# ----------------------------------------------------------------------------- DensePose


def _in_set(labels: Tensor, values: tuple[int, ...]) -> Tensor:
    out = torch.zeros_like(labels, dtype=torch.bool)
    for v in values:
        out |= labels == v
    return out


def _touch(*tensors: Tensor) -> Tensor:
    """A zero that depends on ``tensors`` (keeps the graph connected when nothing is decoded)."""
    return sum((t.sum() * 0.0 for t in tensors), start=torch.zeros(()))


def _decode_selected(
    decoder: ClothDecoder, queries: QueryPoints, selected: Tensor, anchors: Tensor,
    z_cut: Tensor, z_style: Tensor,
) -> Tensor:
    """Decoder values at the selected query points only, zeros elsewhere.

    Args:
        decoder: The garment's decoder.
        queries: Its query points.
        selected: ``(B, N)`` bool, query points whose value is needed.
        anchors: ``(B, K, 3)``.
        z_cut: ``(B, n_cut)``.
        z_style: ``(B, n_style)``.

    Returns:
        ``(B, N)`` values (differentiable in the codes where selected).
    """
    b, m = queries.decode.shape[:2]
    hits = selected.new_zeros(b, m, dtype=torch.float32)
    need = hits.index_add_(1, queries.source, selected.to(torch.float32)) > 0
    count = int(need.sum(dim=1).max())
    if count == 0:
        return queries.points.new_zeros(b, queries.num_queries) + _touch(z_cut, z_style)
    idx = torch.argsort((~need).to(torch.uint8), dim=1, stable=True)[:, :count]  # needed first
    pts = queries.decode.gather(1, idx[..., None].expand(-1, -1, 3))
    vals = batched_forward(decoder, pts.to(anchors.dtype), anchors, z_cut, z_style)  # (B, count)
    full = vals.new_zeros(b, m).scatter(1, idx, vals)  # idx is a permutation prefix: no clash
    return full[:, queries.source]


def _garment_terms(
    values: Tensor, dist: Tensor, label: Tensor, exist: Tensor, garment: Garment,
    config: GarmentLossConfig,
) -> Tensor:
    """Eq. 3 of one garment from the values at the query points (``(B, N)``) -> ``(B,)``."""
    target = _in_set(label, TARGET_LABELS[garment])
    near = dist < config.tau
    pos = (target & near).to(values.dtype)
    neg = (~target & near).to(values.dtype)
    per = pos * values.abs() + neg * (values - config.d_max).abs()
    return per.sum(dim=1) / values.shape[1] * exist.to(values.dtype)


def garment_densepose_loss(
    decoder: ClothDecoder, z_cut: Tensor, z_style: Tensor, queries: QueryPoints,
    verts: Tensor, labels: Tensor, anchors: Tensor, garment: str, config: GarmentLossConfig,
) -> Tensor:
    """One garment's DensePose-based loss ``L_i`` (Eq. 3), fast path.

    Nearest labelled vertices are searched only around each labelled vertex (within
    ``tau``); ``exist_i`` follows from those points in the usual case and from an
    all-pairs search for the rare samples where it does not (a target label occurs but no
    near point has it as nearest). Only the near points of samples where the garment
    exists are decoded, all samples in one :func:`batched_forward` call.

    Args:
        decoder: The garment's decoder (frozen or not; gradients reach the codes).
        z_cut: ``(B, n_cut)`` (shoes ``(B, 0)``).
        z_style: ``(B, n_style)``.
        queries: From :func:`garment_query_points`.
        verts: ``(B, V, 3)`` body vertices the labels refer to.
        labels: ``(B, V)`` per-vertex cloth labels.
        anchors: ``(B, K, 3)`` the decoder's anchors.
        garment: Garment type.
        config: Its settings.

    Returns:
        ``(B,)`` per-sample loss.
    """
    g = check_garment(garment)
    with torch.no_grad():
        lv, ll, ok = _compact_labelled(verts.to(queries.points.dtype), labels)
        if bool((queries.step > 0).all()):
            dist, label = _near_labelled_vertex(queries, lv, ll, ok, config.tau, config.min_dist)
        else:  # a degenerate box: no grid structure to exploit
            dist, label = _nearest_all_pairs(queries.points, lv, ll, ok, config.min_dist)
        target = _in_set(label, TARGET_LABELS[g])
        exist = target.any(dim=1)
        occurs = (_in_set(ll, TARGET_LABELS[g]) & ok).any(dim=1)
        for b in torch.nonzero(occurs & ~exist).flatten().tolist():
            _, lab_b = _nearest_all_pairs(queries.points[b:b + 1], lv[b:b + 1], ll[b:b + 1],
                                          ok[b:b + 1], config.min_dist)
            exist[b] = _in_set(lab_b, TARGET_LABELS[g]).any()
        selected = (dist < config.tau) & exist[:, None]
    values = _decode_selected(decoder, queries, selected, anchors, z_cut, z_style)
    return _garment_terms(values, dist, label, exist, g, config)


def _check_labels(labels: Tensor, bodies: CanonicalBatch, garment: str) -> None:
    """``labels`` must be ``(B, V)`` for the garment's bodies (``ValueError`` otherwise)."""
    if tuple(labels.shape) != (bodies.batch_size, bodies.num_verts):
        raise ValueError(
            f"{garment}: vertex labels are {tuple(labels.shape)}, expected "
            f"({bodies.batch_size}, {bodies.num_verts}) for its bodies"
        )


def densepose_loss(
    z_cut: Mapping[Garment, Tensor], z_style: Mapping[Garment, Tensor],
    decoders: Mapping[Garment, ClothDecoder], bodies: Mapping[Garment, CanonicalBatch],
    labels: Tensor, config: LossConfig = LossConfig(), offset: Tensor | None = None,
) -> dict[Garment, Tensor]:
    """The DensePose-based loss per garment (Sec. 4.1), fast path.

    Args:
        z_cut: Garment -> ``(B, n_cut)`` codes.
        z_style: Garment -> ``(B, n_style)``.
        decoders: Garment -> decoder; only these garments are supervised.
        bodies: Garment -> canonical bodies (for every garment in ``decoders``).
        labels: ``(B, V)`` per-vertex cloth labels.
        config: Settings.
        offset: Optional ``(B, 3)`` grid shift in cells, the same for every garment
            (:func:`garment_query_points`).

    Returns:
        Garment -> ``(B,)`` ``L_i``; ``L_dp = mean_b sum_i L_i``.

    Raises:
        ValueError: If a garment's bodies are missing or do not match ``labels``.
    """
    out: dict[Garment, Tensor] = {}
    for garment, decoder in decoders.items():
        g = check_garment(garment)
        if g not in bodies:
            raise ValueError(f"no canonical bodies for {g}; pass bodies[{g!r}]")
        body, gcfg = bodies[g], config.garments[g]
        _check_labels(labels, body, g)
        queries = garment_query_points(g, body, gcfg, config.resolution, offset)
        out[g] = garment_densepose_loss(decoder, z_cut[g], z_style[g], queries, body.verts,
                                        labels, body.anchors, g, gcfg)
    return out


def _decode_dense(
    decoder: ClothDecoder, points: Tensor, anchors: Tensor, z_cut: Tensor, z_style: Tensor,
    collapsed: bool, chunk: int = 2048,
) -> Tensor:
    """Decoder values at every point ``(B, M)``: the release's network on ``p - v_k``
    offsets in chunks, its layers as the release runs them (``collapsed=False``:
    :func:`~clothwild.cloth.decoder.release_network`), or :func:`batched_forward`."""
    if collapsed:
        return batched_forward(decoder, points, anchors, z_cut, z_style)
    parts = [release_network(decoder, z_cut, z_style,
                             encode_offsets(points[:, s:s + chunk], anchors))
             for s in range(0, points.shape[1], chunk)]
    return torch.cat(parts, dim=1)


def dense_reference_loss(
    z_cut: Mapping[Garment, Tensor], z_style: Mapping[Garment, Tensor],
    decoders: Mapping[Garment, ClothDecoder], bodies: Mapping[Garment, CanonicalBatch],
    labels: Tensor, config: LossConfig = LossConfig(), offset: Tensor | None = None,
    collapsed: bool = False,
) -> dict[Garment, Tensor]:
    """:func:`densepose_loss` computed as the release does, for tests and benchmarks.

    Every query point is decoded (the full network on the ``3K`` offsets, in chunks,
    unless ``collapsed``), and each sample's query points are compared with all its
    labelled vertices (release ``SdfDPLoss``).

    Args:
        z_cut, z_style, decoders, bodies, labels, config, offset: As
            :func:`densepose_loss`.
        collapsed: Decode with :func:`batched_forward` (exact first-layer collapse)
            instead of the release's network input.

    Returns:
        Garment -> ``(B,)``, equal to :func:`densepose_loss` up to float rounding.
    """
    out: dict[Garment, Tensor] = {}
    for garment, decoder in decoders.items():
        g = check_garment(garment)
        body, gcfg = bodies[g], config.garments[g]
        _check_labels(labels, body, g)
        queries = garment_query_points(g, body, gcfg, config.resolution, offset)
        with torch.no_grad():
            dist, label = _nearest_dense(queries.points, body.verts, labels, gcfg.min_dist)
        exist = _in_set(label, TARGET_LABELS[g]).any(dim=1)
        values = _decode_dense(decoder, queries.decode.to(body.anchors.dtype), body.anchors,
                               z_cut[g], z_style[g], collapsed)
        out[g] = _garment_terms(values[:, queries.source], dist, label, exist, g, gcfg)
    return out


# ----------------------------------------------------------------------------- other terms


def regulariser_loss(
    z_cut: Mapping[Garment, Tensor], z_style: Mapping[Garment, Tensor], labels: Tensor,
    config: LossConfig = LossConfig(),
) -> Tensor:
    """``L_reg`` (Sec. 4.2, release form): codes of present garments pulled to 0.

    ``1/2 sum_i alpha_i (mean_{b,d} [exist_{b,i}] z_cut_{b,d}^2 + mean_{b,d}
    [exist_{b,i}] z_style_{b,d}^2)``, means over the whole batch, shoes without the
    ``z_cut`` term.

    Args:
        z_cut: Garment -> ``(B, n_cut)``.
        z_style: Garment -> ``(B, n_style)``.
        labels: ``(B, V)`` per-vertex cloth labels.
        config: ``alpha_i`` per garment.

    Returns:
        Scalar (before ``lambda_reg``).
    """
    cut = style = torch.zeros((), dtype=z_style[GARMENTS[0]].dtype, device=labels.device)
    for g in GARMENTS:
        e = garment_present(labels, g).to(z_style[g].dtype)[:, None]
        w = config.garments[g].reg_weight
        if z_cut[g].shape[1]:
            cut = cut + w * (z_cut[g].pow(2) * e).mean()
        style = style + w * (z_style[g].pow(2) * e).mean()
    return (cut + style) / 2


def existence_loss(logits: Tensor, targets: Tensor, valid: Tensor,
                   denominator: float | Tensor | None = None) -> Tensor:
    """``L_exist`` (Sec. 4.2): BCE of ``sigmoid(logits)`` where the body region is visible.

    Args:
        logits: ``(B, 5)``.
        targets: ``(B, 5)`` in ``{0, 1}`` (:func:`~clothwild.train.labels.existence_targets`).
        valid: ``(B, 5)`` bool (:func:`~clothwild.train.labels.existence_valid`).
        denominator: Divide the sum of the valid entries by this instead of their count
            (data-parallel training passes the group's count over its size, so that
            the averaged gradients are those of one process with the whole batch).

    Returns:
        Scalar: mean over the valid entries (0 if none).
    """
    bce = F.binary_cross_entropy_with_logits(logits, targets.to(logits.dtype), reduction="none")
    if denominator is not None:
        return (bce * valid.to(bce.dtype)).sum() / max(float(denominator), 1e-12)
    if not bool(valid.any()):
        return logits.sum() * 0.0
    return bce[valid.bool()].mean()


def gender_loss(logits: Tensor, gender: Tensor,
                denominator: float | Tensor | None = None) -> Tensor:
    """``L_gender`` (Sec. 4.2): cross-entropy over (male, female), unknown ignored.

    Args:
        logits: ``(B, 2)``.
        gender: ``(B,)`` int64: ``0`` male, ``1`` female, ``-1`` unknown / neutral.
        denominator: Divide the sum over the known samples by this instead of their
            count (see :func:`existence_loss`).

    Returns:
        Scalar: mean over the known samples (0 if none).
    """
    valid = gender >= 0
    if denominator is not None:
        ce = F.cross_entropy(logits, gender.clamp_min(0).long(), reduction="none")
        return (ce * valid.to(ce.dtype)).sum() / max(float(denominator), 1e-12)
    if not bool(valid.any()):
        return logits.sum() * 0.0
    return F.cross_entropy(logits[valid], gender[valid].long())


@dataclass
class SilhouetteTarget:
    """One garment's silhouette supervision for a batch.

    Attributes:
        pixels: ``(B, N, 2)`` crop pixel ``(x, y)`` of the garment's ``N`` query points
            (:attr:`QueryPoints.points` order), posed and projected by the caller.
        mask: ``(B, H, W)`` int: ``1`` the garment's parsing, ``0`` not it, ``-1`` invalid.
    """

    pixels: Tensor
    mask: Tensor


def project_points(
    points: Tensor, focal: tuple[float, float] = (5000.0, 5000.0),
    princpt: tuple[float, float] = (96.0, 128.0),
) -> Tensor:
    """Pinhole projection to the crop (the release's crop camera by default).

    Args:
        points: ``(B, N, 3)`` camera-frame points (``z > 0``).
        focal: ``(fx, fy)``.
        princpt: ``(cx, cy)``.

    Returns:
        ``(B, N, 2)`` pixel coordinates.
    """
    z = points[..., 2:3]
    f = points.new_tensor(focal)
    c = points.new_tensor(princpt)
    return points[..., :2] / z * f + c


def silhouette_loss(values: Tensor, pixels: Tensor, mask: Tensor, d_max: float) -> Tensor:
    """Silhouette loss of one garment (the ablation; release ``SdfParseLoss``).

    Per pixel ``u`` hit by points: ``m_u = min C``, ``M_u = max C`` over the points in
    it (pixels hit by none: ``m_u = 0``, ``M_u = d_max``). Loss per sample:
    ``(sum_{mask=1} |m_u| + sum_{mask=0} |M_u - d_max|) / (H W)``, times "the mask has
    the garment".

    Args:
        values: ``(B, N)`` field values at the points.
        pixels: ``(B, N, 2)`` their crop pixel coordinates (truncated to integers).
        mask: ``(B, H, W)`` ``1`` garment, ``0`` not, ``-1`` invalid.
        d_max: The decoder's saturation distance.

    Returns:
        ``(B,)``.
    """
    b, h, w = mask.shape
    x, y = pixels[..., 0].long(), pixels[..., 1].long()  # truncation, as the release
    inside = (x >= 0) & (x < w) & (y >= 0) & (y < h)
    idx = torch.where(inside, y * w + x, torch.zeros_like(x))
    inf = torch.finfo(values.dtype).max
    lo = torch.where(inside, values, torch.full_like(values, inf))
    hi = torch.where(inside, values, torch.full_like(values, -inf))
    m = values.new_full((b, h * w), inf).scatter_reduce(1, idx, lo, "amin", include_self=True)
    big = values.new_full((b, h * w), -inf).scatter_reduce(1, idx, hi, "amax", include_self=True)
    m = torch.where(m == inf, torch.zeros_like(m), m)
    big = torch.where(big == -inf, torch.full_like(big, d_max), big)
    flat = mask.reshape(b, h * w)
    pos = (flat == 1).to(values.dtype) * m.abs()
    neg = (flat == 0).to(values.dtype) * (big - d_max).abs()
    exist = (flat == 1).any(dim=1).to(values.dtype)
    return (pos.sum(dim=1) + neg.sum(dim=1)) / (h * w) * exist


# ----------------------------------------------------------------------------- total


@dataclass
class LossTerms:
    """All terms of Eq. 2 for a batch (scalars, before weighting except ``total``).

    Attributes:
        total: ``w_dp L_dp + w_reg L_reg + w_exist L_exist + w_gender L_gender``
            (``+ w_sil L_sil`` when silhouette targets were given).
        dp: ``L_dp``.
        reg: ``L_reg``.
        existence: ``L_exist``.
        gender: ``L_gender``.
        silhouette: ``L_sil`` or ``None``.
        dp_per_garment: Garment -> ``(B,)`` ``L_i``.
    """

    total: Tensor
    dp: Tensor
    reg: Tensor
    existence: Tensor
    gender: Tensor
    silhouette: Tensor | None
    dp_per_garment: dict[Garment, Tensor]

    def as_floats(self) -> dict[str, float]:
        """Plain numbers for logging."""
        out = {"total": self.total, "dp": self.dp, "reg": self.reg,
               "existence": self.existence, "gender": self.gender}
        if self.silhouette is not None:
            out["silhouette"] = self.silhouette
        return {k: float(v.detach()) for k, v in out.items()}


def clothwild_loss(
    output: ClothNetOutput, batch: Mapping[str, Tensor], decoders: Mapping[Garment, ClothDecoder],
    bodies: Mapping[Garment, CanonicalBatch], config: LossConfig = LossConfig(),
    silhouette: Mapping[Garment, SilhouetteTarget] | None = None,
    num_verts: int | None = None,
    denominators: Mapping[str, float] | None = None,
    dense_reference: bool = False,
) -> LossTerms:
    """ClothWild's training loss (Eq. 2) for one batch.

    Args:
        output: :class:`clothwild.net.clothnet.ClothNetOutput` (``z_cut``, ``z_style``,
            ``existence_logits``, ``gender_logits``).
        batch: :func:`clothwild.data.sample.collate` output (``dp_vertex``,
            ``cloth_label``, ``dp_part``, ``dp_mask``, ``gender``).
        decoders: Garment -> frozen decoder (garments without one get no ``L_dp``).
        bodies: Garment -> the batch's canonical bodies.
        config: Weights and per-garment settings.
        silhouette: Optional garment -> :class:`SilhouetteTarget` (ablation).
        num_verts: ``V`` when ``bodies`` is empty.
        denominators: Optional ``existence`` / ``gender`` normalisers replacing the
            local counts (see :func:`existence_loss`; data-parallel training).
        dense_reference: Compute ``L_dp`` as the release does
            (:func:`dense_reference_loss`; same value, for benchmarks).

    Returns:
        :class:`LossTerms`.

    Raises:
        ValueError: If the bodies disagree on ``V`` or ``V`` cannot be known.
    """
    sizes = {b.num_verts for b in bodies.values()}
    if num_verts is not None:
        sizes.add(int(num_verts))
    if len(sizes) != 1:
        raise ValueError(
            f"the bodies and num_verts must agree on one vertex count, got {sorted(sizes)}"
        )
    labels = VertexLabels.from_batch(batch, sizes.pop(), config.relabel_coat)
    offset = None
    if config.grid_jitter:
        if "grid_offset" not in batch:
            raise ValueError("grid_jitter needs batch['grid_offset'] ((B, 3) cell fractions, "
                             "drawn by the training loop's collate)")
        offset = batch["grid_offset"]
    dp_fn = dense_reference_loss if dense_reference else densepose_loss
    per = dp_fn(output.z_cut, output.z_style, decoders, bodies, labels.cloth, config,
                offset)
    b = labels.cloth.shape[0]
    zero = output.existence_logits.sum() * 0.0
    dp = sum(per.values(), start=zero.expand(b)).mean() if per else zero
    reg = regulariser_loss(output.z_cut, output.z_style, labels.cloth, config)
    den = denominators or {}
    exist = existence_loss(output.existence_logits, existence_targets(labels.cloth),
                           existence_valid(labels.part), den.get("existence"))
    gend = gender_loss(output.gender_logits, batch["gender"], den.get("gender"))
    total = (config.weight_dp * dp + config.weight_reg * reg
             + config.weight_existence * exist + config.weight_gender * gend)
    sil = None
    if silhouette:
        sil_per = zero.expand(b)
        for garment, target in silhouette.items():
            g = check_garment(garment)
            # the loss is zero for a sample whose parsing lacks the garment: decode only
            # the samples that show it (the same loss and gradients, a fraction of the cost)
            rows = (target.mask == 1).flatten(1).any(dim=1).nonzero().squeeze(1)
            if rows.numel() == 0:
                continue
            body, gcfg = bodies[g], config.garments[g]
            queries = garment_query_points(g, body, gcfg, config.resolution)
            values = batched_forward(decoders[g], queries.decode[rows].to(body.anchors.dtype),
                                     body.anchors[rows], output.z_cut[g][rows],
                                     output.z_style[g][rows])
            sil_per = sil_per.index_add(0, rows, silhouette_loss(
                values[:, queries.source], target.pixels[rows], target.mask[rows],
                gcfg.d_max))
        sil = sil_per.mean()
        total = total + config.weight_silhouette * sil
    return LossTerms(total, dp, reg, exist, gend, sil, per)
