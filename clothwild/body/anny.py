"""The Anny body backend: the free, embedded default body model (``anny`` on PyPI).

Anny (NAVER, Apache-2.0, MakeHuman CC0 assets) is built once per machine into
clothwild's cache (:func:`clothwild.paths.configure_anny_cache`); after that a model
loads in ~0.3 s. We use Anny's shape space (phenotype blend shapes and rest skeleton)
and pose it with our own LBS core (:mod:`clothwild.body.lbs`), in SMPL's frame
(``(x, y, z)_anny -> (x, z, -y)``: +x left, +y up, +z forward; ANNY.md).

Deviations from the SMPL world (documented, deliberate):

* Anny's rest pose is an A-pose; identity local rotations mean *that* pose.
* The canonical "tpose" rotates upper arm, forearm and hand of each side to point
  along ``+-x`` (minimal rotations, so palms face down); the legs keep Anny's rest
  abduction (~5.4 deg each), already wider than SMPLicit's A* (~2.3 deg), so Anny's
  "astar" is the same pose (ANNY.md, "Posing").
* Vertices of the tongue, the eyeballs and the mouth and eye cavities stay in the mesh
  (for rendering) but are excluded from :attr:`surface_mask`, which garments,
  correspondences and metrics use.
"""

from __future__ import annotations

import logging
from collections import OrderedDict
from typing import Any

import numpy as np
import torch
from torch import Tensor

from clothwild.body import lbs as _lbs
from clothwild.body.model import (
    SMPL_JOINT_NAMES,
    BodyModel,
    BodyShape,
    CanonicalPose,
    RestBody,
    smooth_labels,
)
from clothwild.names import BODY_PARTS
from clothwild.threads import torch_threads

logger = logging.getLogger(__name__)

#: Shape coefficients of the Anny backend, the order of ``BodyShape.betas``.
ANNY_SHAPE_NAMES: tuple[str, ...] = ("age", "muscle", "weight", "height", "proportions")
#: Defaults: an adult (age 0.8 is about 25 years; 0.5 would be about 13) of realistic
#: stature (height 0.4: ~1.79 m male, ~1.65 m female; ANNY.md "Shape and gender").
ANNY_SHAPE_DEFAULTS: tuple[float, ...] = (0.8, 0.5, 0.5, 0.4, 0.5)
#: Anny's gender phenotype: 0 male, 1 female, 0.5 the only "neutral".
ANNY_GENDER_VALUE = {"male": 0.0, "female": 1.0, "neutral": 0.5}

# SMPL joint -> Anny bone(s) whose heads give it (ANNY.md, "Joints matching SMPL's").
_SMPL_TO_ANNY: dict[str, tuple[str, ...]] = {
    "pelvis": ("spine04",), "spine1": ("spine03",), "spine2": ("spine02",),
    "spine3": ("spine01",), "neck": ("neck01",), "head": ("head",),
    **{f"{side}_{j}": (f"{b}.{s}",) for side, s in (("left", "L"), ("right", "R"))
       for j, b in (("hip", "upperleg01"), ("knee", "lowerleg01"), ("ankle", "foot"),
                    ("collar", "clavicle"), ("shoulder", "upperarm01"),
                    ("elbow", "lowerarm01"), ("wrist", "wrist"), ("hand", "finger3-1"))},
    "left_foot": ("toe2-1.L", "toe3-1.L"), "right_foot": ("toe2-1.R", "toe3-1.R"),
}


def _bone_part(label: str) -> str:
    """Body part of an Anny bone (ANNY.md, "Body-part labels")."""
    base = label.split(".")[0]
    if base in ("head", "eye", "neck02", "neck03"):
        return "head"
    if base.startswith(("upperarm", "shoulder")):
        return "upper_arm"
    if base.startswith("lowerarm"):
        return "lower_arm"
    if base.startswith(("wrist", "metacarpal", "finger")):
        return "hand"
    if base.startswith("upperleg"):
        return "upper_leg"
    if base.startswith("lowerleg"):
        return "lower_leg"
    if base.startswith(("foot", "toe")):
        return "foot"
    return "torso"  # root, spine*, clavicle, pelvis, neck01


_TO_SMPL_FRAME = torch.tensor([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]], dtype=torch.float64)


class AnnyBody(BodyModel):
    """Anny behind the :class:`~clothwild.body.model.BodyModel` protocol.

    Args:
        cache_size: how many shaped rest bodies (and canonical poses) to keep.
    """

    name = "anny"
    shape_names = ANNY_SHAPE_NAMES

    def __init__(self, cache_size: int = 8) -> None:
        from clothwild.paths import configure_anny_cache

        configure_anny_cache()  # starts Warp quietly before ``import anny`` would
        import anny

        model = anny.Anny().to(torch.float32)
        self._anny = model
        self.joint_names = tuple(model.bone_labels)
        self.parents = np.asarray(
            [int(p) for p in model.bone_parents], dtype=np.int64
        )
        self.faces = model.faces.detach().cpu().numpy().astype(np.int64)
        V = int(model.template_vertices.shape[0])
        J = len(self.joint_names)
        idx = model.vertex_bone_indices.long()
        w = model.vertex_bone_weights.float()
        W = torch.zeros(V, J, dtype=torch.float32)
        W.scatter_add_(1, idx, w)
        W = W / W.sum(1, keepdim=True).clamp_min(1e-12)
        self.weights = W
        self.surface_mask = self._surface_mask(V)
        parts = np.asarray([BODY_PARTS.index(_bone_part(b)) for b in self.joint_names])
        part_w = np.zeros((V, len(BODY_PARTS)))
        np.add.at(part_w.T, parts, W.numpy().T)
        self.part_labels = smooth_labels(part_w.argmax(1).astype(np.int64), self.faces)
        S = torch.zeros(len(SMPL_JOINT_NAMES), J, dtype=torch.float32)
        for i, name in enumerate(SMPL_JOINT_NAMES):
            bones = _SMPL_TO_ANNY[name]
            for b in bones:
                S[i, self.joint_names.index(b)] = 1.0 / len(bones)
        self._smpl_map = S
        self._cache: OrderedDict[tuple[Any, ...], Any] = OrderedDict()
        self._cache_size = cache_size

    # ------------------------------------------------------------------ helpers
    def _surface_mask(self, V: int) -> np.ndarray:
        import scipy.sparse as sp
        from scipy.sparse.csgraph import connected_components

        f = self.faces
        e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        A = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(V, V))
        _, comp = connected_components(A, directed=False)
        main = np.bincount(comp).argmax()
        mask = comp == main
        from anny.paths import get_anny_root_dir

        cav_path = get_anny_root_dir() / "data" / "template_mesh_internal_cavities.pth"
        if cav_path.exists():
            cav = torch.load(cav_path, map_location="cpu", weights_only=True)
            mask[np.asarray(cav["vertex_indices"], dtype=np.int64)] = False
        else:  # pragma: no cover - depends on the anny wheel
            logger.warning("Anny cavity list missing (%s); cavities stay in the surface", cav_path)
        return mask

    def _cached(self, key: tuple[Any, ...], build: Any) -> Any:
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        with torch_threads(1):  # cached values must not depend on the caller's thread count
            value = build()
        self._cache[key] = value
        if len(self._cache) > self._cache_size:
            self._cache.popitem(last=False)
        return value

    def phenotype(self, shape: BodyShape) -> dict[str, float]:
        """Anny phenotype values for a :class:`BodyShape`."""
        if len(shape.betas) > len(ANNY_SHAPE_NAMES):
            raise ValueError(
                f"Anny takes at most {len(ANNY_SHAPE_NAMES)} shape values "
                f"{ANNY_SHAPE_NAMES}, got {len(shape.betas)}"
            )
        values = list(shape.betas) + list(ANNY_SHAPE_DEFAULTS[len(shape.betas):])
        for n, v in zip(ANNY_SHAPE_NAMES, values, strict=True):
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"Anny phenotype {n} must lie in [0, 1], got {v}")
        out = {"gender": ANNY_GENDER_VALUE[shape.gender]}
        out.update(zip(ANNY_SHAPE_NAMES, values, strict=True))
        return out

    # ------------------------------------------------------------------ protocol
    def rest(self, shape: BodyShape) -> RestBody:
        return self._cached(("rest", shape), lambda: self._build_rest(shape))

    def _build_rest(self, shape: BodyShape) -> RestBody:
        m = self._anny
        pheno = {k: torch.tensor([v]) for k, v in self.phenotype(shape).items()}
        with torch.no_grad():
            _, ph, lc, fa = m.get_tensor_inputs(None, pheno, None, None)
            coeffs = m._get_phenotype_blendshape_coefficients(ph, lc, fa)
            r = m.get_rest_model(coeffs)
        C = _TO_SMPL_FRAME
        verts = (r["rest_vertices"][0].double() @ C.T).float()
        frames = r["rest_bone_poses"][0].double().clone()
        frames[:, :3, :3] = C @ frames[:, :3, :3]
        frames[:, :3, 3] = frames[:, :3, 3] @ C.T
        return RestBody(verts, frames.float(), shape)

    @property
    def pose_size(self) -> int:
        return 3 * self.num_joints

    def rotations_from_pose(self, pose: Tensor) -> Tensor:
        """Anny pose vector ``(B, 3J)``: axis-angle local rotations relative to the rest pose."""
        if pose.ndim != 2 or pose.shape[1] != self.pose_size:
            raise ValueError(
                f"Anny pose must be (B, {self.pose_size}), got {tuple(pose.shape)}"
            )
        return _lbs.axis_angle_to_matrix(pose.reshape(pose.shape[0], -1, 3).float())

    def smpl_joints(self, joints: Tensor) -> Tensor:
        return self._smpl_map.to(joints.dtype) @ joints

    def canonical_rotations(self, kind: CanonicalPose, rest: RestBody) -> Tensor:
        # "astar" is the same pose for Anny: its rest legs are already apart (see module doc)
        return self._cached(("tpose", rest.shape), lambda: self._tpose(rest))

    def _tpose(self, rest: RestBody) -> Tensor:
        rot = self.identity_rotations(1, torch.float64)
        frames = rest.frames.double()
        names = self.joint_names
        for side, sign in (("L", 1.0), ("R", -1.0)):
            chain = [("upperarm01", "lowerarm01"), ("lowerarm01", "wrist"),
                     ("wrist", "finger3-1")]
            for bone, child in chain:
                j, c = names.index(f"{bone}.{side}"), names.index(f"{child}.{side}")
                world = _lbs.forward_kinematics(rot, frames, self.parents, self._levels)[0]
                d = world[c, :3, 3] - world[j, :3, 3]
                d = d / d.norm()
                t = torch.tensor([sign, 0.0, 0.0], dtype=torch.float64)
                W = _minimal_rotation(d, t)
                G = world[j, :3, :3]
                rot[0, j] = rot[0, j] @ (G.T @ W @ G)
        return rot[0].float()


def _minimal_rotation(a: Tensor, b: Tensor) -> Tensor:
    """The smallest rotation taking unit vector ``a`` to unit vector ``b`` (``(3, 3)``)."""
    axis = torch.linalg.cross(a, b)
    s = axis.norm()
    c = torch.dot(a, b)
    if s < 1e-12:
        return torch.eye(3, dtype=a.dtype)
    return _lbs.axis_angle_to_matrix(axis / s * torch.atan2(s, c))
