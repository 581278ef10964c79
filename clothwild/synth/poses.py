"""Our pose prior for the synthetic data: a small library of everyday poses on Anny bones.

Random joint angles give implausible people; ClothWild's training images are MSCOCO
photos of people standing, walking, sitting, reaching. So the synthetic data draws poses
from a hand-built library (:data:`POSE_LIBRARY`: standing, walking, running, sitting,
crouching, kneeling, arms crossed, hands on hips, reaching up / forward, waving, phone
call, hands behind the back, leaning on one leg, arms out), then

1. **mixes** two library poses (:func:`mix_poses`: limb directions interpolated on the
   sphere, trunk rotations linearly) or takes the arms of one and the legs of another;
2. **mirrors** it left/right half the time (:func:`mirror_pose`);
3. **perturbs** every limb direction by a random rotation (about 9 degrees for arms,
   5 for legs) and the spine, neck and head by small random rotations
   (:func:`perturb_pose`).

A pose (:class:`LimbPose`) is written the way one describes a pose, not in Anny's local
bone frames: the *direction* each limb segment points to (upper arm, forearm, thigh,
shin), arms in the chest's frame and legs in the pelvis's, plus rotation vectors for the
spine and the neck (spread over their bones), all in the body frame of
:mod:`clothwild.body.model` (``+x`` the subject's left, ``+y`` up, ``+z`` forward).
:func:`resolve_pose` turns it into one rotation per bone (a rotation vector in the body
frame, applied about the bone's head relative to its parent's rest orientation;
``W_j`` below), using the nominal rest directions of Anny's limbs
(:data:`REST_DIRECTIONS`, measured on the default phenotype's rest A-pose: they only
serve to build rotation axes, so per-phenotype differences of a few degrees do not
matter). :func:`clothwild.synth.render.local_rotations` converts them to Anny's local
rotations with a person's own rest frames: ``L_j = R_j^T W_j R_j``.

Everything here is numpy and pure; the body model is not needed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "POSE_LIBRARY",
    "REST_DIRECTIONS",
    "LimbPose",
    "minimal_rotation",
    "mirror_pose",
    "mix_poses",
    "perturb_pose",
    "resolve_pose",
    "rotvec_to_matrix",
    "matrix_to_rotvec",
    "sample_pose",
]

Vec = tuple[float, float, float]

#: Limb segments a :class:`LimbPose` gives directions for: bone -> (segment bone chain).
#: Each entry's direction is where the segment from this bone's head to the next joint
#: points (upper arm: shoulder -> elbow, forearm: elbow -> wrist, thigh: hip -> knee,
#: shin: knee -> ankle).
LIMB_BONES: tuple[str, ...] = (
    "upperarm01.L", "lowerarm01.L", "upperarm01.R", "lowerarm01.R",
    "upperleg01.L", "lowerleg01.L", "upperleg01.R", "lowerleg01.R",
)
ARM_BONES = LIMB_BONES[:4]
LEG_BONES = LIMB_BONES[4:]
#: The parent limb of a segment (``None``: attached to the chest or the pelvis).
_LIMB_PARENT: dict[str, str | None] = {
    "upperarm01.L": None, "lowerarm01.L": "upperarm01.L",
    "upperarm01.R": None, "lowerarm01.R": "upperarm01.R",
    "upperleg01.L": None, "lowerleg01.L": "upperleg01.L",
    "upperleg01.R": None, "lowerleg01.R": "upperleg01.R",
}
#: Bones the spine rotation is spread over (equal shares), and the neck's.
SPINE_BONES: tuple[str, ...] = ("spine04", "spine03", "spine02", "spine01")
NECK_BONES: tuple[str, ...] = ("neck01", "neck02", "head")

#: Nominal rest directions of the limb segments (Anny default phenotype, rest A-pose,
#: body frame; right side = left mirrored in x).
REST_DIRECTIONS: dict[str, Vec] = {
    "upperarm01.L": (0.680, -0.731, 0.057),
    "lowerarm01.L": (0.526, -0.548, 0.650),
    "upperleg01.L": (0.087, -0.993, 0.079),
    "lowerleg01.L": (0.104, -0.990, -0.091),
}
for _b, _d in list(REST_DIRECTIONS.items()):
    REST_DIRECTIONS[_b.replace(".L", ".R")] = (-_d[0], _d[1], _d[2])


# ----------------------------------------------------------------------------- rotations


def rotvec_to_matrix(w: np.ndarray) -> np.ndarray:
    """Rodrigues' formula: rotation vectors ``(..., 3)`` to matrices ``(..., 3, 3)``."""
    w = np.asarray(w, dtype=np.float64)
    theta = np.linalg.norm(w, axis=-1, keepdims=True)
    safe = np.where(theta < 1e-12, 1.0, theta)
    k = w / safe
    x, y, z = k[..., 0], k[..., 1], k[..., 2]
    zero = np.zeros_like(x)
    K = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], -1).reshape(w.shape[:-1] + (3, 3))
    s = np.sin(theta)[..., None]
    c = np.cos(theta)[..., None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def matrix_to_rotvec(R: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rotvec_to_matrix` for one ``(3, 3)`` rotation (angle in [0, pi])."""
    R = np.asarray(R, dtype=np.float64)
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = float(np.arccos(c))
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if theta < 1e-9:
        return v / 2
    if np.pi - theta < 1e-6:  # near pi: axis from the symmetric part
        M = (R + np.eye(3)) / 2
        axis = M[int(np.argmax(np.diag(M)))]
        axis = axis / np.linalg.norm(axis)
        return axis * theta
    return v / (2 * np.sin(theta)) * theta


def minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation vector ``(3,)`` of the smallest rotation taking direction ``a`` to ``b``."""
    a = np.asarray(a, dtype=np.float64) / np.linalg.norm(a)
    b = np.asarray(b, dtype=np.float64) / np.linalg.norm(b)
    axis = np.cross(a, b)
    s = float(np.linalg.norm(axis))
    c = float(np.dot(a, b))
    if s < 1e-9:
        if c > 0:
            return np.zeros(3)
        perp = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
        return perp / np.linalg.norm(perp) * np.pi
    return axis / s * np.arctan2(s, c)


def _unit(v: Vec | np.ndarray) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    return a / np.linalg.norm(a)


# ----------------------------------------------------------------------------- poses


@dataclass(frozen=True)
class LimbPose:
    """A pose as limb directions and trunk rotations (body frame, see the module doc).

    Attributes:
        name: library name(s) it came from (``"walking+sitting"`` after mixing).
        limbs: bone in :data:`LIMB_BONES` -> unit direction of its segment; upper arms in
            the chest's frame, thighs in the pelvis's, forearms and shins in the same
            frames (their parent's rotation is undone by :func:`resolve_pose`). Missing
            bones keep their rest direction.
        spine: rotation vector (radians, body frame) of the chest relative to the pelvis,
            spread equally over :data:`SPINE_BONES`.
        neck: rotation vector of the head relative to the chest, spread over
            :data:`NECK_BONES`.
        pelvis: rotation vector of the whole body about the root (small tilts; the
            body's heading is the scene's ``yaw``).
    """

    name: str
    limbs: Mapping[str, Vec] = field(default_factory=dict)
    spine: Vec = (0.0, 0.0, 0.0)
    neck: Vec = (0.0, 0.0, 0.0)
    pelvis: Vec = (0.0, 0.0, 0.0)


def _sym(name: str, arm: tuple[Vec, Vec] | None = None, leg: tuple[Vec, Vec] | None = None,
         **kwargs: Vec) -> LimbPose:
    """A left/right symmetric pose from the left side's directions."""
    limbs: dict[str, Vec] = {}
    if arm is not None:
        limbs.update(_side("arm", "L", arm))
        limbs.update(_side("arm", "R", _mirror_pair(arm)))
    if leg is not None:
        limbs.update(_side("leg", "L", leg))
        limbs.update(_side("leg", "R", _mirror_pair(leg)))
    return LimbPose(name, limbs, **kwargs)


def _mirror_pair(pair: tuple[Vec, Vec]) -> tuple[Vec, Vec]:
    return tuple((-d[0], d[1], d[2]) for d in pair)  # type: ignore[return-value]


def _side(kind: str, side: str, pair: tuple[Vec, Vec]) -> dict[str, Vec]:
    up, low = ("upperarm01", "lowerarm01") if kind == "arm" else ("upperleg01", "lowerleg01")
    return {f"{up}.{side}": pair[0], f"{low}.{side}": pair[1]}


def _pose(name: str, left_arm: tuple[Vec, Vec] | None = None,
          right_arm: tuple[Vec, Vec] | None = None, left_leg: tuple[Vec, Vec] | None = None,
          right_leg: tuple[Vec, Vec] | None = None, **kwargs: Vec) -> LimbPose:
    """An asymmetric pose; right-side directions are given in the body frame too."""
    limbs: dict[str, Vec] = {}
    for kind, side, pair in (("arm", "L", left_arm), ("arm", "R", right_arm),
                             ("leg", "L", left_leg), ("leg", "R", right_leg)):
        if pair is not None:
            limbs.update(_side(kind, side, pair))
    return LimbPose(name, limbs, **kwargs)


_ARM_DOWN = ((0.17, -0.98, 0.02), (0.12, -0.96, 0.22))
_LEG_STAND = ((0.06, -1.0, 0.0), (0.05, -1.0, 0.0))

#: The hand-built everyday poses (left side; asymmetric ones give both sides).
POSE_LIBRARY: dict[str, LimbPose] = {p.name: p for p in (
    _sym("standing", _ARM_DOWN, _LEG_STAND),
    _sym("a_pose", ((0.55, -0.83, 0.05), (0.45, -0.8, 0.4)), _LEG_STAND),
    _sym("arms_out", ((1.0, 0.05, 0.05), (1.0, 0.0, 0.12)), ((0.12, -0.99, 0.0), _LEG_STAND[1])),
    _pose("walking",
          left_arm=((0.12, -0.96, -0.25), (0.1, -0.95, 0.25)),
          right_arm=((-0.12, -0.94, 0.3), (-0.1, -0.72, 0.68)),
          left_leg=((0.05, -0.95, 0.3), (0.05, -1.0, 0.05)),
          right_leg=((-0.05, -0.96, -0.25), (-0.05, -0.88, -0.47)),
          spine=(0.0, 0.08, 0.0)),
    _pose("running",
          left_arm=((0.15, -0.85, -0.5), (0.1, 0.2, 0.97)),
          right_arm=((-0.15, -0.8, 0.55), (-0.15, 0.55, 0.82)),
          left_leg=((0.05, -0.6, 0.8), (0.05, -0.95, -0.3)),
          right_leg=((-0.05, -0.9, -0.42), (-0.05, -0.35, -0.94)),
          spine=(0.2, 0.12, 0.0)),
    _sym("sitting", ((0.15, -0.95, 0.25), (0.1, -0.3, 0.95)),
         ((0.12, -0.15, 0.98), (0.08, -0.98, 0.15)), spine=(0.12, 0.0, 0.0)),
    _sym("sitting_cross", ((0.2, -0.93, 0.3), (-0.35, -0.35, 0.87)),
         ((0.35, -0.1, 0.93), (-0.4, -0.88, 0.25)), spine=(0.2, 0.0, 0.0)),
    _sym("crouching", ((0.15, -0.6, 0.78), (0.1, -0.4, 0.9)),
         ((0.25, -0.2, 0.95), (0.05, -0.86, -0.5)), spine=(0.55, 0.0, 0.0),
         neck=(-0.3, 0.0, 0.0)),
    _pose("kneeling",
          left_arm=_ARM_DOWN, right_arm=_mirror_pair(_ARM_DOWN),
          left_leg=((0.1, -0.1, 1.0), (0.02, -1.0, 0.0)),
          right_leg=((-0.06, -1.0, 0.02), (-0.02, -0.1, -1.0))),
    _sym("arms_crossed", ((0.25, -0.95, 0.2), (-0.9, 0.1, 0.42)), _LEG_STAND),
    _sym("hands_on_hips", ((0.75, -0.65, -0.1), (-0.67, -0.74, 0.05)), _LEG_STAND),
    _sym("hands_behind_back", ((0.12, -0.95, -0.28), (-0.45, -0.55, -0.7)), _LEG_STAND),
    _sym("reaching_forward", ((0.15, -0.1, 0.98), (0.05, -0.05, 1.0)), _LEG_STAND,
         spine=(0.15, 0.0, 0.0)),
    _pose("reaching_up",
          left_arm=((0.2, 0.97, 0.1), (0.1, 0.99, 0.1)),
          right_arm=_mirror_pair(_ARM_DOWN),
          left_leg=_LEG_STAND, right_leg=_mirror_pair(_LEG_STAND),
          spine=(0.0, 0.0, -0.08)),
    _pose("waving",
          left_arm=((0.9, 0.3, 0.15), (0.2, 0.98, 0.05)),
          right_arm=_mirror_pair(_ARM_DOWN),
          left_leg=_LEG_STAND, right_leg=_mirror_pair(_LEG_STAND), neck=(0.0, 0.25, 0.0)),
    _pose("phone_call",
          left_arm=_ARM_DOWN,
          right_arm=((-0.2, -0.88, 0.42), (0.4, 0.8, 0.45)),
          left_leg=_LEG_STAND, right_leg=_mirror_pair(_LEG_STAND), neck=(0.1, 0.0, -0.15)),
    _pose("leaning",
          left_arm=_ARM_DOWN, right_arm=((-0.3, -0.9, 0.1), (-0.25, -0.85, 0.45)),
          left_leg=((0.14, -0.99, 0.0), (0.1, -1.0, 0.0)),
          right_leg=((-0.02, -0.99, 0.12), (-0.05, -0.97, -0.2)),
          spine=(0.0, 0.0, 0.1), pelvis=(0.0, 0.0, -0.06)),
    _pose("pointing",
          left_arm=_ARM_DOWN, right_arm=((-0.45, 0.1, 0.9), (-0.4, 0.15, 0.9)),
          left_leg=_LEG_STAND, right_leg=_mirror_pair(_LEG_STAND), spine=(0.0, -0.2, 0.0)),
)}


def mirror_pose(pose: LimbPose) -> LimbPose:
    """The left/right mirror image (``x -> -x``; rotation vectors ``(x, -y, -z)``)."""
    def mrot(w: Vec) -> Vec:
        return (w[0], -w[1], -w[2])

    limbs: dict[str, Vec] = {}
    for bone, d in pose.limbs.items():
        other = bone[:-1] + ("R" if bone.endswith("L") else "L")
        limbs[other] = (-d[0], d[1], d[2])
    return LimbPose(pose.name + "~", limbs, mrot(pose.spine), mrot(pose.neck), mrot(pose.pelvis))


def _slerp_dir(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    """Spherical interpolation of unit directions (rotation of ``a`` towards ``b``)."""
    w = minimal_rotation(a, b)
    return rotvec_to_matrix(w * t) @ a


def mix_poses(a: LimbPose, b: LimbPose, t: float,
              bones: tuple[str, ...] = LIMB_BONES) -> LimbPose:
    """Blend pose ``b`` into ``a`` by ``t`` (0: ``a``, 1: ``b``) for the given limb bones;
    trunk rotations blend linearly (only when all limbs blend)."""
    limbs = dict(a.limbs)
    for bone in bones:
        da = _unit(a.limbs.get(bone, REST_DIRECTIONS[bone]))
        db = _unit(b.limbs.get(bone, REST_DIRECTIONS[bone]))
        limbs[bone] = tuple(float(x) for x in _slerp_dir(da, db, t))  # type: ignore[assignment]
    if bones == LIMB_BONES:
        lerp = lambda p, q: tuple(float((1 - t) * x + t * y) for x, y in zip(p, q, strict=True))
        spine, neck, pelvis = lerp(a.spine, b.spine), lerp(a.neck, b.neck), lerp(a.pelvis,
                                                                               b.pelvis)
    else:
        spine, neck, pelvis = a.spine, a.neck, a.pelvis
    return LimbPose(f"{a.name}+{b.name}", limbs, spine, neck, pelvis)  # type: ignore[arg-type]


def _random_rotation(rng: np.random.Generator, sigma: float) -> np.ndarray:
    """A rotation vector with a uniform random axis and a N(0, sigma) angle (radians)."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    return axis * rng.normal(0.0, sigma)


def perturb_pose(pose: LimbPose, rng: np.random.Generator, arm_deg: float = 9.0,
                 leg_deg: float = 5.0, trunk_rad: float = 0.06, neck_rad: float = 0.18
                 ) -> LimbPose:
    """Random perturbation of every limb direction and of the trunk and neck rotations."""
    limbs: dict[str, Vec] = {}
    for bone in LIMB_BONES:
        d = _unit(pose.limbs.get(bone, REST_DIRECTIONS[bone]))
        sigma = np.deg2rad(arm_deg if bone in ARM_BONES else leg_deg)
        limbs[bone] = tuple(float(x) for x in rotvec_to_matrix(_random_rotation(rng, sigma))
                            @ d)  # type: ignore[assignment]
    def jitter(w: Vec, s: float) -> Vec:
        return tuple(float(x) for x in np.asarray(w) + rng.normal(0.0, s, 3))  # type: ignore

    neck = np.asarray(jitter(pose.neck, neck_rad))
    neck[1] += rng.normal(0.0, 0.25)  # people look around: more yaw
    return LimbPose(pose.name, limbs, jitter(pose.spine, trunk_rad),
                    tuple(float(x) for x in neck), jitter(pose.pelvis, 0.02))  # type: ignore


def sample_pose(rng: np.random.Generator, names: tuple[str, ...] | None = None,
                p_mix: float = 0.3, p_swap: float = 0.25) -> LimbPose:
    """One draw of the pose prior (library pose, mixing, mirroring, perturbation).

    Args:
        rng: the random generator.
        names: library poses to draw from (default: all, uniformly).
        p_mix: probability of blending in a second pose by ``t ~ U(0.2, 0.5)``.
        p_swap: probability of taking the arms of a second pose.

    Returns:
        The :class:`LimbPose`.
    """
    names = tuple(POSE_LIBRARY) if names is None else names
    pose = POSE_LIBRARY[names[int(rng.integers(len(names)))]]
    u = rng.random(3)
    if u[0] < p_mix:
        other = POSE_LIBRARY[names[int(rng.integers(len(names)))]]
        pose = mix_poses(pose, other, float(rng.uniform(0.2, 0.5)))
    elif u[0] < p_mix + p_swap:
        other = POSE_LIBRARY[names[int(rng.integers(len(names)))]]
        pose = mix_poses(pose, other, 1.0, ARM_BONES)
    if u[1] < 0.5:
        pose = mirror_pose(pose)
    return perturb_pose(pose, rng)


def resolve_pose(pose: LimbPose, yaw: float = 0.0) -> dict[str, np.ndarray]:
    """Per-bone rotations ``W_j`` (body-frame rotation vectors, see the module doc).

    ``W_j`` rotates bone ``j``'s subtree about its head, relative to its parent's rest
    orientation; the world rotation of a bone is the product of the ``W`` along its
    chain. A forearm's target direction is reached by undoing its upper arm's rotation
    first: ``W_fore = minimal(d_rest, W_upper^T d_target)``.

    Args:
        pose: the pose.
        yaw: heading of the whole body about ``+y`` (radians).

    Returns:
        ``{bone: (3,) rotation vector}`` for the bones that move.
    """
    out: dict[str, np.ndarray] = {}
    root = rotvec_to_matrix(np.array([0.0, yaw, 0.0])) @ rotvec_to_matrix(np.asarray(pose.pelvis))
    out["root"] = matrix_to_rotvec(root)
    spine = np.asarray(pose.spine, dtype=np.float64)
    for b in SPINE_BONES:
        out[b] = spine / len(SPINE_BONES)
    neck = np.asarray(pose.neck, dtype=np.float64)
    for b in NECK_BONES:
        out[b] = neck / len(NECK_BONES)
    mats: dict[str, np.ndarray] = {}
    for bone in LIMB_BONES:
        target = _unit(pose.limbs.get(bone, REST_DIRECTIONS[bone]))
        parent = _LIMB_PARENT[bone]
        if parent is not None:
            target = mats[parent].T @ target
        w = minimal_rotation(_unit(REST_DIRECTIONS[bone]), target)
        mats[bone] = rotvec_to_matrix(w) if parent is None else mats[parent] @ rotvec_to_matrix(w)
        out[bone] = w
    return out
