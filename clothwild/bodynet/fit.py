"""BodyNet by fitting: the body model's pose, size and camera from 33 landmarks.

The paper's BodyNet (Sec. 3.2) is Pose2Pose, a regressor of SMPL pose and shape. Its
weights are licensed, so clothwild's default BodyNet fits the body model in use (Anny or
SMPL) to mediapipe Pose's landmarks (:mod:`clothwild.bodynet.landmarks`) instead:

* **keypoints** of the body model matching mediapipe's (REFERENCE.md §8, ANNY.md
  "Keypoints"): Anny's own COCO keypoint regressor (a fixed blend of vertices: nose,
  eyes, ears, shoulders, elbows, wrists, hips, knees, ankles, big toes, heels); for SMPL
  its joints, plus the usual face and foot vertices when the mesh is SMPL's 6890;
* **energy** (minimised with Adam over the root orientation, the local rotations of the
  main bones and the translation; everything else stays at the rest pose):

  - 2D: ``sum_k c_k |pi(K_k) - u_k|^2 / s^2``, the perspective projection of the
    keypoints against the image landmarks, ``s`` the person's size in pixels;
  - 3D: ``sum_(a,b) c_ab (1 - <d_ab, w_ab>)`` over limbs: the direction of each limb of
    the body against that of mediapipe's metric "world" landmarks, which fixes depth
    (scale-free, so a wrong stature estimate does not bend the body);
  - prior: ``sum_j lambda_j |theta_j|^2`` on the axis-angle of each bone relative to the
    model's rest pose (a relaxed standing pose), stronger on the spine and neck;

  ``c_k`` is mediapipe's visibility where it passes :attr:`FitConfig.min_visibility`,
  else 0, so truncated and occluded limbs are left to the prior and stay plausible;
* **size**: Anny's ``height`` phenotype from the stature measured on the world landmarks
  (ANNY.md: stature is linear in ``height`` at adult age); SMPL keeps its mean shape;
* **camera**: a pinhole with focal :attr:`FitConfig.focal_factor` times the image's
  longer side and the principal point at the centre (a photo's intrinsics are unknown);
  the body is expressed in that camera's frame (``x`` right, ``y`` down, ``z`` forward),
  as the release's Pose2Pose output is.

Two starts (facing the camera, and facing away) are optimised for a fifth of the steps
and the one with the lower energy is carried on. Tested on bodies posed and projected
with known parameters.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from clothwild.body import lbs as _lbs
from clothwild.body.model import BodyModel, BodyShape
from clothwild.bodynet.landmarks import PoseLandmarks
from clothwild.threads import torch_threads

__all__ = ["BodyFit", "FitConfig", "KeypointModel", "PosedKeypoints", "fit_body", "fitted_shape",
           "keypoint_model", "project", "stature_to_anny_height"]

#: mediapipe index -> keypoint name (``left`` = the subject's left).
MP_KEYPOINTS: dict[int, str] = {
    0: "nose", 2: "left_eye", 5: "right_eye", 7: "left_ear", 8: "right_ear",
    11: "left_shoulder", 12: "right_shoulder", 13: "left_elbow", 14: "right_elbow",
    15: "left_wrist", 16: "right_wrist", 23: "left_hip", 24: "right_hip",
    25: "left_knee", 26: "right_knee", 27: "left_ankle", 28: "right_ankle",
    29: "left_heel", 30: "right_heel", 31: "left_big_toe", 32: "right_big_toe",
}

#: Limbs of the 3D direction term (mediapipe indices).
LIMBS: tuple[tuple[int, int], ...] = (
    (11, 13), (13, 15), (12, 14), (14, 16),  # arms
    (23, 25), (25, 27), (24, 26), (26, 28),  # legs
    (11, 12), (23, 24), (23, 11), (24, 12),  # shoulders, hips, flanks
    (27, 31), (28, 32), (29, 31), (30, 32),  # feet
    (11, 0), (12, 0), (7, 8),                # head
)

#: Anny bones whose rotation is fitted, with their prior weight.
ANNY_FIT_BONES: dict[str, float] = {
    "spine04": 4.0, "spine02": 4.0, "neck01": 4.0, "head": 2.0,
    "clavicle.L": 4.0, "clavicle.R": 4.0,
    "upperarm01.L": 0.3, "upperarm01.R": 0.3, "lowerarm01.L": 0.3, "lowerarm01.R": 0.3,
    "upperleg01.L": 0.3, "upperleg01.R": 0.3, "lowerleg01.L": 0.3, "lowerleg01.R": 0.3,
    "foot.L": 1.0, "foot.R": 1.0,
}
#: SMPL joints fitted (the same role as :data:`ANNY_FIT_BONES`).
SMPL_FIT_BONES: dict[str, float] = {
    "spine1": 4.0, "spine2": 4.0, "spine3": 4.0, "neck": 4.0, "head": 2.0,
    "left_collar": 4.0, "right_collar": 4.0,
    "left_shoulder": 0.3, "right_shoulder": 0.3, "left_elbow": 0.3, "right_elbow": 0.3,
    "left_hip": 0.3, "right_hip": 0.3, "left_knee": 0.3, "right_knee": 0.3,
    "left_ankle": 1.0, "right_ankle": 1.0,
}
#: SMPL joints of the body keypoints and SMPL (6890) vertices of the others.
_SMPL_KEY_JOINTS = {"left_shoulder": "left_shoulder", "right_shoulder": "right_shoulder",
                    "left_elbow": "left_elbow", "right_elbow": "right_elbow",
                    "left_wrist": "left_wrist", "right_wrist": "right_wrist",
                    "left_hip": "left_hip", "right_hip": "right_hip",
                    "left_knee": "left_knee", "right_knee": "right_knee",
                    "left_ankle": "left_ankle", "right_ankle": "right_ankle"}
_SMPL_KEY_VERTS = {"nose": 332, "left_eye": 2800, "right_eye": 6260, "left_ear": 583,
                   "right_ear": 4071, "left_big_toe": 3216, "right_big_toe": 6617,
                   "left_heel": 3387, "right_heel": 6787}

#: Vertices per Anny keypoint kept for fitting.
_TOP_VERTICES = 48

#: Rotating the model's frame (``x`` left, ``y`` up, ``z`` forward) into a camera's
#: (``x`` right, ``y`` down, ``z`` forward) for a body facing the camera.
FACING_CAMERA = torch.tensor([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]])


@dataclass(frozen=True)
class FitConfig:
    """Settings of :func:`fit_body`.

    Attributes:
        iterations: Adam steps per start.
        lr: Adam learning rate (radians, metres).
        weight_2d: Weight of the reprojection term.
        weight_3d: Weight of the limb-direction term.
        weight_prior: Scale of the pose prior.
        min_visibility: Landmarks below this visibility do not count.
        focal_factor: Focal length over the image's longer side.
        fit_height: Set Anny's ``height`` from the measured stature.

    ``lr`` and ``weight_prior`` were chosen on the synthetic validation split (the first
    photo of each of its first 200 people, 199 fitted, with mediapipe's landmarks and the
    true gender; COCO-17 keypoints as ``clothwild eval reconstruct`` scores them): the
    earlier ``lr=0.04, weight_prior=0.002`` left the fit short of convergence in its 120
    steps and let unseen or misplaced limbs bend freely, PA-MPJPE 94.6 mm (median 82.9;
    2D 5.24 px); these give 82.7 mm (median 68.7; 4.68 px), the photos cut by the frame
    gaining most (132 -> 111 mm). A stronger limb-direction term (``weight_3d``) did not
    help at either setting. Read once on the test split afterwards (``clothwild eval bodynet
    --data DIR:test --limit 300``, 297 fitted): 97.2 -> 86.8 mm (median 86.5 -> 74.6; share
    at 100 mm or more 39% -> 31%; 2D 5.72 -> 5.15 px; cut by the frame 137.9 -> 119.8 mm).
    """

    iterations: int = 120
    lr: float = 0.12
    weight_2d: float = 1.0
    weight_3d: float = 0.05
    weight_prior: float = 0.025
    min_visibility: float = 0.5
    focal_factor: float = 1.2
    fit_height: bool = True

    def __post_init__(self) -> None:
        if isinstance(self.iterations, bool) or not isinstance(self.iterations, int) or \
                self.iterations < 2:
            raise ValueError(f"FitConfig.iterations: expected an integer >= 2 (a probe step "
                             f"per start, then the rest), got {self.iterations!r}")
        # the fit runs in float32: inf passed these checks, 1e300 overflowed in torch
        for name in ("lr", "focal_factor"):
            if not 0 < getattr(self, name) <= 1e30:
                raise ValueError(f"FitConfig.{name}: expected a number > 0 and <= 1e30, got "
                                 f"{getattr(self, name)!r}")
        for name in ("weight_2d", "weight_3d", "weight_prior"):
            if not 0 <= getattr(self, name) <= 1e30:
                raise ValueError(f"FitConfig.{name}: expected a number >= 0 and <= 1e30, got "
                                 f"{getattr(self, name)!r}")
        if not 0.0 <= self.min_visibility <= 1.0:
            raise ValueError(f"FitConfig.min_visibility: expected a number in [0, 1], got "
                             f"{self.min_visibility!r}")


@dataclass
class KeypointModel:
    """Where a body model's keypoints are: ``K = W @ verts[vertex_index] + A @ joints``.

    Attributes:
        mp_index: ``(K,)`` mediapipe index of each keypoint.
        vertex_index: ``(S,)`` vertices used.
        vertex_weights: ``(K, S)`` blend weights.
        joint_weights: ``(K, J)`` weights of the posed joint positions.
    """

    mp_index: np.ndarray
    vertex_index: np.ndarray
    vertex_weights: Tensor
    joint_weights: Tensor

    def __call__(self, verts_s: Tensor, joints: Tensor) -> Tensor:
        """``(B, S, 3)`` posed used vertices, ``(B, J, 3)`` joints -> ``(B, K, 3)``."""
        return (torch.einsum("ks,bsd->bkd", self.vertex_weights, verts_s)
                + torch.einsum("kj,bjd->bkd", self.joint_weights, joints))


class PosedKeypoints:
    """The keypoints of one shaped body as a function of its fitted rotations, fast.

    The same linear blend skinning as :meth:`BodyModel.forward` followed by the
    :class:`KeypointModel`, written for the fitting loop, where the per-step cost is the
    number of small autograd operations rather than arithmetic: only the joints the
    keypoints depend on (the fitted bones, the bones skinning the keypoint vertices, and
    their ancestors; 54 of Anny's 104) are posed; frames are rotation plus translation
    instead of 4x4 matrices; and since only the fitted bones (and the root) rotate, every
    chain of joints between two of them is one constant transform, composed once here: the
    kinematic chain runs over the tree of the fitted bones (6 levels for Anny's 16, where
    the posed joints have 15), and every other joint is its nearest fitted ancestor's frame
    times its constant chain, all in one product. Equal to the general path up to float32
    rounding (tested); about 2x faster, forward and backward, than posing each level of
    the joints' own tree.
    """

    def __init__(self, model: BodyModel, rest_frames: Tensor, keys: KeypointModel,
                 bones: Tensor) -> None:
        """Args:
            model: The backend (parents, skinning weights).
            rest_frames: ``(J, 4, 4)`` rest world frames of the shaped body.
            keys: The keypoint model.
            bones: ``(Q,)`` joint index of each fitted bone (``theta`` rows).
        """
        parents = np.asarray(model.parents, np.int64)
        vi = torch.as_tensor(keys.vertex_index, dtype=torch.long)
        w = model.weights[vi].float()
        needed = set(np.nonzero((w > 0).any(0).numpy())[0].tolist())
        needed |= set(np.nonzero((keys.joint_weights != 0).any(0).numpy())[0].tolist())
        needed |= {int(b) for b in bones} | {int(np.flatnonzero(parents < 0)[0])}
        sub: set[int] = set()
        for j in needed:
            while j >= 0 and j not in sub:
                sub.add(j)
                j = int(parents[j])
        order = sorted(sub)  # parents precede children in the model, so also here
        pos = {j: i for i, j in enumerate(order)}
        sp = np.array([pos[int(parents[j])] if parents[j] >= 0 else -1 for j in order])
        frames = rest_frames.double()[torch.as_tensor(order)]
        rel = frames.clone()  # parent-to-child rest transforms (the root's: its frame)
        child = torch.as_tensor(np.flatnonzero(sp >= 0))
        rel[child] = torch.linalg.inv(frames[torch.as_tensor(sp[child.numpy()])]) @ frames[child]
        inv = torch.linalg.inv(frames)
        self.inv_R, self.inv_t = inv[:, :3, :3].float(), inv[:, :3, 3].float()
        self.weights = w[:, torch.as_tensor(order)]
        self.vertex_weights = keys.vertex_weights.float()
        self.joint_weights = keys.joint_weights.float()[:, torch.as_tensor(order)]
        self.n = n = len(order)
        self.root = int(np.flatnonzero(sp < 0)[0])
        slot = {pos[int(b)]: q for q, b in enumerate(bones.tolist())}  # posed joint -> row
        moving = set(slot) | {self.root}
        # each joint's anchor (its nearest moving ancestor) and the constant transform of
        # the chain from the anchor to it (float64, composed once)
        relR, relt = rel[:, :3, :3], rel[:, :3, 3]
        anchor = np.full(n, -1)
        CR = relR.clone()
        Ct = relt.clone()
        for j in range(n):  # parents first
            p = int(sp[j])
            if p < 0:
                continue
            if p in moving:
                anchor[j] = p
            else:
                anchor[j] = anchor[p]
                CR[j] = CR[p] @ relR[j]
                Ct[j] = CR[p] @ relt[j] + Ct[p]
        depth: dict[int, int] = {}
        for j in range(n):
            if j in moving:
                depth[j] = 0 if anchor[j] < 0 else depth[int(anchor[j])] + 1
        levels = [[j for j in range(n) if j in moving and depth[j] == d]
                  for d in range(max(depth.values()) + 1)]
        tree = [j for lv in levels for j in lv]  # the moving joints, level by level
        at = {j: i for i, j in enumerate(tree)}
        self.levels: list[tuple[int, int, Tensor | None]] = []  # (start, size, anchors' rows)
        start = 0
        for d, lv in enumerate(levels):
            par = None if d == 0 else torch.as_tensor([at[int(anchor[j])] for j in lv])
            self.levels.append((start, len(lv), par))
            start += len(lv)
        self.tree_slot = torch.as_tensor([slot.get(j, -1) for j in tree])  # -1: identity
        self.tree_root = at[self.root]
        rows = torch.as_tensor(tree)
        self.chain_R, self.chain_t = CR[rows].float(), Ct[rows].float()
        # every posed joint from its anchor's world frame (a moving joint: its own, by I)
        self.anchor_row = torch.as_tensor([at[j] if j in moving else at[int(anchor[j])]
                                           for j in range(n)])
        is_moving = torch.as_tensor([j in moving for j in range(n)])
        self.rest_R = torch.where(is_moving[:, None, None], torch.eye(3, dtype=CR.dtype),
                                  CR).float()
        self.rest_t = torch.where(is_moving[:, None], torch.zeros(3, dtype=Ct.dtype),
                                  Ct).float()

    def __call__(self, rest_v: Tensor, root: Tensor, rot: Tensor) -> Tensor:
        """Keypoints ``(K, 3)`` (no translation), or ``(B, K, 3)`` for a batch of poses.

        Args:
            rest_v: ``(S, 3)`` rest positions of the keypoint vertices.
            root: ``(3, 3)`` or ``(B, 3, 3)`` the root joint's local rotation.
            rot: ``(Q, 3, 3)`` or ``(B, Q, 3, 3)`` the fitted bones' local rotations.
        """
        lead = rot.shape[:-3]
        eye = torch.eye(3).expand(*lead, 1, 3, 3)
        R = torch.cat([rot, eye], dim=-3)[..., self.tree_slot, :, :]  # row -1: identity
        r = self.tree_root
        R = torch.cat([R[..., :r, :, :], (root @ R[..., r, :, :])[..., None, :, :],
                       R[..., r + 1:, :, :]], dim=-3)
        Rl = self.chain_R @ R  # the constant chain from the anchor, then the rotation
        Rw: list[Tensor] = []
        tw: list[Tensor] = []
        for start, size, par in self.levels:
            here = slice(start, start + size)
            if par is None:
                Rw.append(Rl[..., here, :, :])
                tw.append(self.chain_t[here].expand(*lead, size, 3))
                continue
            Rp = torch.cat(Rw, dim=-3)[..., par, :, :]
            tp = torch.cat(tw, dim=-2)[..., par, :]
            Rw.append(Rp @ Rl[..., here, :, :])
            tw.append((Rp @ self.chain_t[here][..., None])[..., 0] + tp)
        Ra = torch.cat(Rw, dim=-3)[..., self.anchor_row, :, :]
        ta = torch.cat(tw, dim=-2)[..., self.anchor_row, :]
        Rw_all = Ra @ self.rest_R  # every posed joint's world frame
        tw_all = (Ra @ self.rest_t[..., None])[..., 0] + ta
        RT = Rw_all @ self.inv_R  # skinning transforms, rest -> posed
        tT = (Rw_all @ self.inv_t[..., None])[..., 0] + tw_all
        n = self.n
        blend = self.weights @ torch.cat([RT.reshape(*lead, n, 9), tT], dim=-1)  # (.., S, 12)
        v = (blend[..., :9].reshape(*lead, -1, 3, 3) @ rest_v[..., None])[..., 0] \
            + blend[..., 9:]
        return self.vertex_weights @ v + self.joint_weights @ tw_all


def keypoint_model(model: BodyModel) -> KeypointModel:
    """The keypoints of ``model`` matching mediapipe's (see the module docstring)."""
    names = list(MP_KEYPOINTS.values())
    J = model.num_joints
    if model.name == "anny":
        import anny

        reg = anny.KeypointsRegressor.coco(model._anny)  # type: ignore[attr-defined]
        W = reg.regression_weights.detach().float()
        rows = [reg.labels.index(n) for n in names]
        W = W[rows]
        # keep each keypoint's strongest vertices (the ears blend ~4000): fitting needs
        # the keypoints only to ~1 mm, and skinning fewer vertices is what makes it fast
        keep = torch.zeros_like(W, dtype=torch.bool)
        top = W.abs().topk(min(_TOP_VERTICES, W.shape[1]), dim=1).indices
        keep.scatter_(1, top, True)
        W = torch.where(keep, W, torch.zeros_like(W))
        W = W / W.sum(1, keepdim=True)
        used = np.nonzero((W.abs() > 0).any(0).numpy())[0]
        return KeypointModel(np.array(list(MP_KEYPOINTS)), used, W[:, used],
                             torch.zeros(len(names), J))
    from clothwild.body.model import SMPL_JOINT_NAMES

    mp, verts, jw = [], [], []
    for i, n in MP_KEYPOINTS.items():
        if n in _SMPL_KEY_JOINTS:
            row = torch.zeros(J)
            row[SMPL_JOINT_NAMES.index(_SMPL_KEY_JOINTS[n])] = 1.0
            mp.append(i)
            jw.append(row)
            verts.append(None)
        elif n in _SMPL_KEY_VERTS and model.num_verts == 6890:
            mp.append(i)
            jw.append(torch.zeros(J))
            verts.append(_SMPL_KEY_VERTS[n])
    used = np.array(sorted({v for v in verts if v is not None}), dtype=np.int64)
    W = torch.zeros(len(mp), max(len(used), 1))
    for k, v in enumerate(verts):
        if v is not None:
            W[k, int(np.searchsorted(used, v))] = 1.0
    if not len(used):
        used = np.zeros(1, dtype=np.int64)
    return KeypointModel(np.array(mp), used, W, torch.stack(jw))


def stature_to_anny_height(stature: float, gender: str) -> float:
    """Anny's ``height`` phenotype for a standing height in metres (adult, ANNY.md)."""
    base = {"male": 1.352, "female": 1.219}.get(gender, 1.2855)
    return float(np.clip((stature - base) / 1.089, 0.05, 0.95))


def _stature(lm: PoseLandmarks, min_vis: float) -> float | None:
    """Standing height from the world landmarks: heel to nose, plus the head above it."""
    w, v = lm.world, lm.visibility
    need = [0, 11, 12, 23, 24, 25, 26, 27, 28]
    if (v[need] < min_vis).any():
        return None

    def seg(a: int, b: int) -> float:
        return float(np.linalg.norm(w[a] - w[b]))

    leg = 0.5 * (seg(23, 25) + seg(25, 27) + seg(24, 26) + seg(26, 28))
    hips = 0.5 * (w[23] + w[24])
    shoulders = 0.5 * (w[11] + w[12])
    trunk = float(np.linalg.norm(shoulders - hips))
    neck_nose = float(np.linalg.norm(w[0] - shoulders))
    # ankle height above the floor ~0.07 m, crown above the nose ~0.11 m
    return leg + trunk + neck_nose + 0.07 + 0.11


@dataclass
class BodyFit:
    """A fitted body in the camera frame.

    Attributes:
        shape: The identity used.
        rotations: ``(1, J, 3, 3)`` local rotations (the root's includes the camera
            orientation).
        translation: ``(1, 3)`` metres, camera frame.
        focal: ``(fx, fy)`` pixels.
        principal: ``(cx, cy)`` pixels.
        keypoints_2d: ``(33, 2)`` projected model keypoints (NaN where the model has
            none).
        reprojection_px: Mean visible-keypoint reprojection error, pixels.
        seconds: Fitting time.
    """

    shape: BodyShape
    rotations: Tensor
    translation: Tensor
    focal: tuple[float, float]
    principal: tuple[float, float]
    keypoints_2d: np.ndarray
    reprojection_px: float
    seconds: float

    def pose_vector(self) -> list[float]:
        """The rotations as the backend's axis-angle pose vector (``3 J`` values)."""
        return _lbs.matrix_to_axis_angle(self.rotations[0].double()).reshape(-1).tolist()


def project(points: Tensor, focal: tuple[float, float], principal: tuple[float, float]
            ) -> Tensor:
    """Pinhole projection of ``(..., 3)`` camera-frame points to pixels ``(..., 2)``."""
    z = points[..., 2:3].clamp_min(1e-3)
    f = points.new_tensor(focal)
    c = points.new_tensor(principal)
    return points[..., :2] / z * f + c


def _yaw(angle: float) -> Tensor:
    c, s = float(np.cos(angle)), float(np.sin(angle))
    return torch.tensor([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def fitted_shape(model: BodyModel, landmarks: PoseLandmarks, shape: BodyShape,
                 config: FitConfig = FitConfig()) -> BodyShape:
    """The identity :func:`fit_body` fits with: ``shape``, its Anny ``height`` replaced by
    the stature measured on the world landmarks (when :attr:`FitConfig.fit_height` and the
    legs, hips, shoulders and nose are visible). Known before any pose is fitted, so the
    garments can be decoded on it meanwhile."""
    if model.name != "anny" or not config.fit_height:
        return shape
    stature = _stature(landmarks, config.min_visibility)
    if stature is None:
        return shape
    from clothwild.body.anny import ANNY_SHAPE_DEFAULTS, ANNY_SHAPE_NAMES

    betas = list(shape.betas) + list(ANNY_SHAPE_DEFAULTS[len(shape.betas):])
    betas[ANNY_SHAPE_NAMES.index("height")] = stature_to_anny_height(stature, shape.gender)
    return BodyShape(shape.gender, tuple(betas))


def fit_body(model: BodyModel, landmarks: PoseLandmarks, shape: BodyShape,
             config: FitConfig = FitConfig()) -> BodyFit:
    """Fit pose, size and camera of ``model`` to a person's landmarks.

    Args:
        model: Anny or SMPL.
        landmarks: The person's landmarks.
        shape: Identity to start from (gender; Anny's ``height`` is replaced by the
            measured stature when :attr:`FitConfig.fit_height`).
        config: Settings.

    Returns:
        :class:`BodyFit`.

    Raises:
        ValueError: If fewer than 4 landmarks are visible enough to fit.
    """
    # small tensors: one thread is as fast, and the fit then does not depend on the
    # caller's thread count (the photo pipeline runs it beside the decoding)
    with torch_threads(1):
        return _fit_body(model, landmarks, shape, config)


def _fit_body(model: BodyModel, landmarks: PoseLandmarks, shape: BodyShape,
              config: FitConfig) -> BodyFit:
    t0 = time.perf_counter()
    vis = np.asarray(landmarks.visibility, np.float64)
    if int((vis >= config.min_visibility).sum()) < 4:
        raise ValueError(f"only {int((vis >= config.min_visibility).sum())} landmarks are "
                         f"visible (>= {config.min_visibility}); need 4 to fit a body")
    shape = fitted_shape(model, landmarks, shape, config)
    rest = model.rest(shape)
    keys = keypoint_model(model)
    rest_v = rest.verts[torch.as_tensor(keys.vertex_index)].float()
    frames = rest.frames.float()

    w, h = landmarks.image_size
    f = config.focal_factor * max(w, h)
    focal, principal = (f, f), ((w - 1) / 2.0, (h - 1) / 2.0)
    mp = keys.mp_index
    uv = torch.as_tensor(landmarks.xy[mp], dtype=torch.float32)
    c = torch.as_tensor(np.where(vis[mp] >= config.min_visibility, vis[mp], 0.0),
                        dtype=torch.float32)
    vis_pts = landmarks.xy[vis >= config.min_visibility]
    scale = float(max(np.ptp(vis_pts[:, 1]), np.ptp(vis_pts[:, 0]), 16.0))
    limb = [(a, b) for a, b in LIMBS if a in mp and b in mp]
    pos = {int(i): k for k, i in enumerate(mp)}
    la = torch.as_tensor([pos[a] for a, _ in limb])
    lb = torch.as_tensor([pos[b] for _, b in limb])
    world = torch.as_tensor(landmarks.world, dtype=torch.float32)
    wd = world[[b for _, b in limb]] - world[[a for a, _ in limb]]
    wd = wd / wd.norm(dim=-1, keepdim=True).clamp_min(1e-6)
    lc = torch.as_tensor([min(vis[a], vis[b]) if min(vis[a], vis[b]) >= config.min_visibility
                          else 0.0 for a, b in limb], dtype=torch.float32)

    bones = ANNY_FIT_BONES if model.name == "anny" else SMPL_FIT_BONES
    names = list(model.joint_names) if model.name == "anny" else None
    if names is None:
        from clothwild.body.model import SMPL_JOINT_NAMES

        names = list(SMPL_JOINT_NAMES)
    idx = torch.as_tensor([names.index(b) for b in bones])
    lam = torch.as_tensor(list(bones.values()), dtype=torch.float32)
    J = model.num_joints

    def rotations(root: Tensor, theta: Tensor) -> Tensor:
        rot = torch.eye(3).expand(J, 3, 3).index_put((idx,), _lbs.axis_angle_to_matrix(theta))
        return torch.cat([(root @ rot[0])[None], rot[1:]])[None]

    posed = PosedKeypoints(model, frames, keys, idx)

    def keypoints(root: Tensor, theta: Tensor, trans: Tensor) -> Tensor:
        return posed(rest_v, root, _lbs.axis_angle_to_matrix(theta)) + trans

    # translation start: depth from the person's size, x/y from the landmark centre
    rest_k = keypoints(torch.eye(3), torch.zeros(len(bones), 3), torch.zeros(3)).detach()
    # depth from the visible keypoints only (a half-body photo must not fit a whole body
    # into the frame): their extent at rest over their extent in the image
    seen = torch.as_tensor(vis[mp] >= config.min_visibility)
    rk = rest_k[seen]
    span = float((rk.max(0).values - rk.min(0).values)[:2].max())
    seen_xy = landmarks.xy[mp][seen.numpy()]
    depth = f * max(span, 0.05) / max(float(np.ptp(seen_xy, axis=0).max()), 16.0)
    centre = torch.as_tensor(vis_pts.mean(0), dtype=torch.float32)
    def energy_of(root: Tensor, rot: Tensor, theta: Tensor, trans: Tensor) -> Tensor:
        """The energy of one pose (scalar) or of a batch of poses (``(B,)``): the root's
        rotation, the bones' (``rot``, the matrices of their axis-angles ``theta``), the
        translation."""
        k = posed(rest_v, root, rot) + trans[..., None, :]
        e2 = (c * ((project(k, focal, principal) - uv) / scale).square().sum(-1)).sum(-1)
        d = k[..., lb, :] - k[..., la, :]
        d = d / d.norm(dim=-1, keepdim=True).clamp_min(1e-6)
        e3 = (lc * (1.0 - (d * wd).sum(-1))).sum(-1)
        ep = (lam[:, None] * theta.square()).sum((-2, -1))
        return config.weight_2d * e2 + config.weight_3d * e3 + config.weight_prior * ep

    Q = len(bones)

    def unpack(x: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        # one parameter vector per start (root axis-angle, bone axis-angles, translation):
        # Adam is elementwise, so this is the same optimisation in a third of the update
        # kernels; ``x`` is ``(P,)`` or ``(B, P)`` (both starts at once)
        return x[..., :3], x[..., 3:3 + 3 * Q].unflatten(-1, (Q, 3)), x[..., 3 + 3 * Q:]

    def run(state: dict, first: int, last: int) -> Tensor:
        for it in range(first, last):
            for g in state["opt"].param_groups:
                g["lr"] = config.lr * (0.1 ** (it / config.iterations))
            state["opt"].zero_grad()
            r, theta, trans = unpack(state["x"])
            # the root's and the bones' rotations in one call (the same values as two)
            mats = _lbs.axis_angle_to_matrix(torch.cat([r[..., None, :], theta], dim=-2))
            root = mats[..., 0, :, :] @ state["base"]
            energy = energy_of(root, mats[..., 1:, :, :], theta, trans)
            energy.sum().backward()  # a batch: each start's gradient is its own energy's
            state["opt"].step()
        return energy.detach()

    # both starts for a few steps (as one batch: each row is the optimisation it would be
    # alone), then the better one to the end, its Adam state carried over
    x0 = []
    bases = []
    for yaw in (0.0, np.pi):
        base = _yaw(yaw) @ FACING_CAMERA
        k0 = (base @ rest_k.T).T
        xy0 = (centre - torch.tensor(principal)) * depth / f - k0[:, :2].mean(0)
        x = torch.zeros(3 + 3 * Q + 3)
        x[-3:] = torch.tensor([float(xy0[0]), float(xy0[1]), depth])
        x0.append(x)
        bases.append(base)
    both = {"base": torch.stack(bases), "x": torch.stack(x0).requires_grad_(True)}
    both["opt"] = torch.optim.Adam([both["x"]], lr=config.lr)
    probe = max(1, config.iterations // 5)
    probed = run(both, 0, probe)
    b = 1 if bool(probed[1] < probed[0]) else 0  # the first start unless the second is lower
    x = both["x"].detach()[b].clone().requires_grad_(True)
    opt = torch.optim.Adam([x], lr=config.lr)
    opt.state[x] = {k: (v[b].clone() if v.ndim else v.clone())
                    for k, v in both["opt"].state[both["x"]].items()}
    state = {"base": bases[b], "x": x, "opt": opt}
    e = float(run(state, probe, config.iterations))
    r, theta, trans = (t.detach().clone() for t in unpack(state["x"]))
    root = _lbs.axis_angle_to_matrix(r[None])[0] @ state["base"]
    best = (e, root, theta, trans)
    _, root, theta, trans = best
    with torch.no_grad():
        rot = rotations(root, theta)
        k2 = project(keypoints(root, theta, trans), focal, principal).numpy()
    full = np.full((33, 2), np.nan)
    full[mp] = k2
    seen = vis[mp] >= config.min_visibility
    err = float(np.linalg.norm(k2[seen] - landmarks.xy[mp][seen], axis=1).mean())
    return BodyFit(shape, rot, trans[None], focal, principal, full, err,
                   time.perf_counter() - t0)
