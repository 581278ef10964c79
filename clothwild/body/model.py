"""The body-model protocol shared by the SMPL and Anny backends.

Both backends expose the same things (ClothWild Sec. 3.2-3.4): a shaped rest body, the
canonical poses the cloth decoders work in (a T-like pose for upper cloth, coat and
shoes; the legs-apart "A*" pose for pants and skirts, REFERENCE.md §3), faces, skinning
weights, named SMPL-equivalent joints, per-vertex body-part labels and linear blend
skinning to any pose. Everything is expressed in SMPL's frame: metres, ``+x`` the
subject's left, ``+y`` up, ``+z`` forward.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

import numpy as np
import torch
from torch import Tensor

from clothwild.body import lbs as _lbs
from clothwild.names import BODY_PARTS, Gender, check_gender

CanonicalPose = Literal["tpose", "astar"]

#: The 24 SMPL joints, in SMPL order (smplx spelling). The supplementary box formulas
#: use ``pelvis``, ``spine3`` (the paper's "chest"), the hands, knees, ankles and
#: ``left_foot``/``right_foot`` (the release's "L_Toe"/"R_Toe").
SMPL_JOINT_NAMES: tuple[str, ...] = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2",
    "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot", "neck",
    "left_collar", "right_collar", "head", "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hand", "right_hand",
)


@dataclass(frozen=True)
class BodyShape:
    """Body identity: gender and the backend's shape coefficients.

    Attributes:
        gender: ``male``, ``female`` or ``neutral``.
        betas: SMPL: the PCA shape coefficients (10). Anny: phenotype values in
            ``AnnyBody.shape_names`` order (missing trailing values take the defaults).
    """

    gender: Gender = "neutral"
    betas: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        check_gender(self.gender)
        object.__setattr__(self, "betas", tuple(float(b) for b in self.betas))


@dataclass
class RestBody:
    """A shaped body in the backend's rest pose.

    Attributes:
        verts: ``(V, 3)`` rest vertices.
        frames: ``(J, 4, 4)`` rest world frames of the joints.
        shape: the identity it was built from.
    """

    verts: Tensor
    frames: Tensor
    shape: BodyShape

    @property
    def joints(self) -> Tensor:
        """``(J, 3)`` rest joint positions."""
        return self.frames[:, :3, 3]


@dataclass
class BodyOutput:
    """A posed body (batched).

    Attributes:
        verts: ``(B, V, 3)`` posed vertices.
        joints: ``(B, J, 3)`` posed joint positions (bone heads).
        transforms: ``(B, J, 4, 4)`` joint skinning transforms (rest -> posed).
        vertex_transforms: ``(B, V, 4, 4)`` blended per-vertex transforms.
        pose_offsets: ``(B, V, 3)`` corrective offsets in rest space, or ``None``.
    """

    verts: Tensor
    joints: Tensor
    transforms: Tensor
    vertex_transforms: Tensor
    pose_offsets: Tensor | None = None


@dataclass
class CanonicalBody:
    """A shaped body in one of the decoders' canonical poses (batch of one, unbatched).

    Attributes:
        kind: ``tpose`` or ``astar``.
        verts: ``(V, 3)``.
        named_joints: SMPL-equivalent joints, name -> ``(3,)``.
        vertex_transforms: ``(V, 4, 4)`` rest -> canonical transforms.
        pose_offsets: ``(V, 3)`` or ``None``.
        surface_mask: ``(V,)`` vertices that belong to the outer skin.
    """

    kind: CanonicalPose
    verts: Tensor
    named_joints: dict[str, Tensor]
    vertex_transforms: Tensor
    pose_offsets: Tensor | None
    surface_mask: np.ndarray = field(repr=False)

    @cached_property
    def surface_index(self) -> np.ndarray:
        """``(S,)`` indices of the surface vertices."""
        return np.nonzero(self.surface_mask)[0]


class BodyModel(abc.ABC):
    """One body model (SMPL or Anny) behind the common protocol.

    Subclasses set, in ``__init__``: ``name``, ``faces`` ``(F, 3)`` int64, ``parents``
    ``(J,)``, ``joint_names`` (the model's own), ``weights`` ``(V, J)`` float32,
    ``part_labels`` ``(V,)`` indices into :data:`clothwild.names.BODY_PARTS`,
    ``surface_mask`` ``(V,)`` bool, and implement the abstract methods.
    """

    name: str
    faces: np.ndarray
    parents: np.ndarray
    joint_names: tuple[str, ...]
    weights: Tensor
    part_labels: np.ndarray
    surface_mask: np.ndarray

    # ------------------------------------------------------------------ abstract
    @abc.abstractmethod
    def rest(self, shape: BodyShape) -> RestBody:
        """The shaped body in the rest pose."""

    @abc.abstractmethod
    def canonical_rotations(self, kind: CanonicalPose, rest: RestBody) -> Tensor:
        """``(J, 3, 3)`` local rotations of a canonical pose for this shaped body."""

    @abc.abstractmethod
    def smpl_joints(self, joints: Tensor) -> Tensor:
        """Map model joints ``(..., J, 3)`` to the 24 SMPL joints ``(..., 24, 3)``."""

    @abc.abstractmethod
    def rotations_from_pose(self, pose: Tensor) -> Tensor:
        """Turn the backend's pose vector ``(B, P)`` into local rotations ``(B, J, 3, 3)``."""

    @property
    @abc.abstractmethod
    def pose_size(self) -> int:
        """Length ``P`` of the backend's pose vector (SMPL: 72)."""

    def pose_offsets(self, rotations: Tensor, rest: RestBody) -> Tensor | None:
        """Corrective pose offsets ``(B, V, 3)`` (SMPL pose blend shapes), if the model has any."""
        return None

    # ------------------------------------------------------------------ derived
    @property
    def num_verts(self) -> int:
        return int(self.weights.shape[0])

    @property
    def num_joints(self) -> int:
        return len(self.parents)

    @cached_property
    def _levels(self) -> list[np.ndarray]:
        return _lbs.kinematic_levels(self.parents)

    def forward(
        self,
        rest: RestBody,
        rotations: Tensor,
        translation: Tensor | None = None,
    ) -> BodyOutput:
        """Pose a shaped body by linear blend skinning.

        Args:
            rest: from :meth:`rest`.
            rotations: ``(B, J, 3, 3)`` local joint rotations (identity = rest pose).
            translation: optional ``(B, 3)`` global translation added at the end.

        Returns:
            :class:`BodyOutput`.
        """
        if rotations.ndim != 4 or rotations.shape[1:] != (self.num_joints, 3, 3):
            raise ValueError(
                f"rotations must be (B, {self.num_joints}, 3, 3), got {tuple(rotations.shape)}"
            )
        rotations = rotations.to(rest.frames.dtype)
        world = _lbs.forward_kinematics(rotations, rest.frames, self.parents, self._levels)
        T = _lbs.skinning_transforms(world, rest.frames)
        if translation is not None:
            T = T.clone()
            T[..., :3, 3] += translation.to(T.dtype)[:, None, :]
            world = world.clone()
            world[..., :3, 3] += translation.to(T.dtype)[:, None, :]
        offsets = self.pose_offsets(rotations, rest)
        VT = _lbs.blend_transforms(self.weights.to(T.dtype), T)
        v = rest.verts[None] if offsets is None else rest.verts[None] + offsets
        verts = _lbs.apply_transforms(VT, v.expand(T.shape[0], -1, -1))
        return BodyOutput(verts, world[..., :3, 3], T, VT, offsets)

    def pose(
        self, shape: BodyShape, pose: Tensor, translation: Tensor | None = None
    ) -> BodyOutput:
        """Convenience: shape, the backend's pose vector ``(B, P)`` and translation ``(B, 3)``."""
        return self.forward(self.rest(shape), self.rotations_from_pose(pose), translation)

    def canonical(self, shape: BodyShape, kind: CanonicalPose) -> CanonicalBody:
        """The shaped body in a decoder's canonical pose (``tpose`` or ``astar``)."""
        if kind not in ("tpose", "astar"):
            raise ValueError(f"canonical pose must be 'tpose' or 'astar', got {kind!r}")
        rest = self.rest(shape)
        out = self.forward(rest, self.canonical_rotations(kind, rest)[None])
        sj = self.box_joints(out)
        named = {n: sj[i] for i, n in enumerate(SMPL_JOINT_NAMES)}
        offs = None if out.pose_offsets is None else out.pose_offsets[0]
        return CanonicalBody(
            kind, out.verts[0], named, out.vertex_transforms[0], offs, self.surface_mask
        )

    def box_joints(self, out: BodyOutput) -> Tensor:
        """``(24, 3)`` SMPL joints of a posed body (batch item 0) as the canonical bodies
        name them for the garment boxes: the model's joints (forward kinematics) mapped
        to SMPL's."""
        return self.smpl_joints(out.joints[0])

    def for_shape(self, shape: BodyShape) -> BodyModel:
        """The model that shapes ``shape``: this one, unless the backend keeps one model
        per gender (SMPL: the file of ``shape.gender`` from the same folder)."""
        return self

    def identity_rotations(self, batch: int = 1, dtype: torch.dtype = torch.float32) -> Tensor:
        """``(B, J, 3, 3)`` identity rotations (the rest pose)."""
        eye = torch.eye(3, dtype=dtype)
        return eye.expand(batch, self.num_joints, 3, 3).clone()


def smooth_labels(labels: np.ndarray, faces: np.ndarray, iterations: int = 2) -> np.ndarray:
    """Majority-vote smoothing of per-vertex labels over the mesh's 1-ring.

    Args:
        labels: ``(V,)`` integer labels in ``[0, L)``.
        faces: ``(F, 3)``.
        iterations: how many passes.

    Returns:
        ``(V,)`` smoothed labels (each vertex takes its 1-ring's most frequent label,
        itself included).
    """
    import scipy.sparse as sp

    V = len(labels)
    L = len(BODY_PARTS)
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    e = np.concatenate([e, e[:, ::-1], np.stack([np.arange(V)] * 2, 1)])
    A = sp.csr_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(V, V))
    A.data[:] = 1.0
    out = labels.copy()
    for _ in range(iterations):
        onehot = sp.csr_matrix((np.ones(V), (np.arange(V), out)), shape=(V, L))
        votes = (A @ onehot).toarray()
        out = votes.argmax(1).astype(labels.dtype)
    return out
