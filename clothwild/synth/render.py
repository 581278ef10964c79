"""Render a synthetic scene: RGB plus every per-pixel target in one z-buffer pass.

For each person of a :class:`~clothwild.synth.scene.Scene`:

1. **person** (cached per :class:`~clothwild.synth.scene.PersonSpec`): the shaped rest
   body, its canonical pose, and the canonical garment meshes
   (:func:`clothwild.cloth.garments.make_garment`; the right shoe is the left one
   mirrored, REFERENCE.md §3) plus hair (a body offset clipped along a hairline);
2. **pose**: the pose prior's bone rotations (:func:`clothwild.synth.poses.resolve_pose`)
   become Anny local rotations ``L_j = R_j^T W_j R_j`` (:func:`local_rotations`); the
   body is posed by linear blend skinning, every garment vertex with the skinning of its
   own body vertex (:func:`clothwild.recon.pose.pose_garment` with
   ``corr = body_vertex``, ClothWild Sec. 3.4).

Then the camera is resolved from the framing and the posed main person, occluders are
placed between it and the camera, and bodies, garments, hair and occluders are
rasterised together once (:func:`clothwild.render.raster.rasterize`; back faces of the
closed meshes, bodies and occluders, are culled first). Every target is a per-pixel
lookup from the visible face and its barycentrics:

* **vertex** (our DensePose): the visible face's vertex with the largest barycentric
  weight; for a body face that body vertex, for a garment or hair face that vertex's
  ``body_vertex``; non-surface body vertices (eyeballs, mouth) map to the nearest
  outer-skin vertex (:class:`~clothwild.synth.charts.BodyCharts`);
* **part** ``I`` and **U, V**: the body vertex's chart (:mod:`clothwild.synth.charts`),
  with ``U, V`` interpolated barycentrically inside body faces whose three vertices
  share a chart;
* **parsing** (LIP ids): the garment's (upper 5, coat 7, pants 9, skirt 12, left shoe
  18, right shoe 19, hair 2), or for skin the body vertex's (face 13, arms 14/15, legs
  16/17); background and occluders 0;
* **instance**: which person (``-1`` background, ``-2`` occluder);
* **RGB**: solid-texture albedo (:func:`clothwild.synth.appearance.pattern_weight`) lit
  by one directional light plus ambient (smooth normals, two-sided), over a procedural
  background, blurred 3x3 and noised (:func:`clothwild.synth.appearance.finish_image`).

Image coordinates of keypoints and boxes follow the data loaders (pixel ``[i, j]``'s
centre is ``(x, y) = (j, i)``), i.e. the rasterizer's ``(u, v)`` minus one half.
"""

from __future__ import annotations

import logging
import time
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import torch

from clothwild.body.model import BodyModel, BodyShape, CanonicalBody, RestBody
from clothwild.cloth.garments import GarmentMesh, clip_mesh, make_garment
from clothwild.names import BODY_PARTS
from clothwild.recon.pose import nearest_body_vertices, pose_garment
from clothwild.render.raster import Camera, Fragments, rasterize, view_rotation
from clothwild.synth.appearance import background_image, finish_image, pattern_weight
from clothwild.synth.charts import LIP, BodyCharts, build_body_charts
from clothwild.synth.poses import LimbPose, resolve_pose, rotvec_to_matrix
from clothwild.synth.scene import (
    CameraSpec,
    GarmentSpec,
    OccluderSpec,
    PersonSpec,
    Scene,
    scene_rng,
)

__all__ = [
    "COCO_KEYPOINTS",
    "PersonAssets",
    "RenderConfig",
    "RenderedPerson",
    "RenderedSample",
    "SynthRenderer",
    "StageTimer",
    "coco_keypoints_3d",
    "local_rotations",
]

logger = logging.getLogger(__name__)

#: COCO-17 keypoint names (REFERENCE.md §8).
COCO_KEYPOINTS: tuple[str, ...] = (
    "nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder",
    "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip",
    "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle",
)
#: Anny bones whose heads are COCO keypoints 1, 2, 5..16 (0, 3, 4 are head vertices).
_KEYPOINT_BONES: dict[int, str] = {
    1: "eye.L", 2: "eye.R", 5: "upperarm01.L", 6: "upperarm01.R", 7: "lowerarm01.L",
    8: "lowerarm01.R", 9: "wrist.L", 10: "wrist.R", 11: "upperleg01.L", 12: "upperleg01.R",
    13: "lowerleg01.L", 14: "lowerleg01.R", 15: "foot.L", 16: "foot.R",
}


def coco_keypoints_3d(verts: np.ndarray, joints: np.ndarray, charts: BodyCharts,
                      joint_names: Sequence[str]) -> np.ndarray:
    """The COCO-17 keypoints of a posed Anny body, as the synthetic data define them.

    Nose and ears are the charts' keypoint vertices; the other fourteen are bone heads
    (:data:`_KEYPOINT_BONES`).

    Args:
        verts: ``(V, 3)`` posed vertices.
        joints: ``(J, 3)`` posed bone heads, in ``joint_names`` order.
        charts: The body's :class:`~clothwild.synth.charts.BodyCharts`.
        joint_names: The model's joint names.

    Returns:
        ``(17, 3)`` float64, :data:`COCO_KEYPOINTS` order.
    """
    index = {n: i for i, n in enumerate(joint_names)}
    kp3 = np.zeros((17, 3))
    kp3[0] = verts[charts.nose]
    kp3[3] = verts[charts.ears[0]]
    kp3[4] = verts[charts.ears[1]]
    for i, bone in _KEYPOINT_BONES.items():
        kp3[i] = joints[index[bone]]
    return kp3


#: Pieces made as body offsets, under which body faces can be culled.
_OFFSET_PIECES = ("uppercloth", "pants", "shoes_left", "hair")
_GARMENT_LIP = {"uppercloth": LIP["uppercloth"], "coat": LIP["coat"], "pants": LIP["pants"],
                "skirts": LIP["skirts"], "shoes_left": LIP["left_shoe"],
                "shoes_right": LIP["right_shoe"], "hair": LIP["hair"]}
INSTANCE_BACKGROUND = -1
INSTANCE_OCCLUDER = -2


#: The largest image side the renderer draws (the release's crops are 256x192).
MAX_IMAGE_SIDE = 4096


@dataclass(frozen=True)
class RenderConfig:
    """Renderer settings.

    Attributes:
        height: image height (pixels).
        width: image width (pixels).
        cull_backfaces: drop back faces of closed meshes (bodies, occluders) before
            rasterising (same picture, about half the body's triangles).
        cull_covered: also drop body faces hidden under an offset garment (upper cloth,
            pants, the left shoe, hair): faces whose vertices all lie inside the
            garment's coverage, more than ``cover_margin`` rings of body vertices away
            from its border. Such a face has the garment's own copy of it in front, a few
            millimetres out, before and after posing (both move with the same body
            vertices' skinning), so it can only be seen where skinning pushes skin
            through cloth, which real photos do not show either.
        cover_margin: the border band (rings of body vertices) that is kept.
        smooth_shading: interpolate vertex normals (else flat face normals).
        person_cache: people kept (canonical body, garments) for reuse across samples.
        keypoint_tolerance: a keypoint is visible (COCO ``v = 2``) when its person's
            surface at its pixel is at most this much nearer than the keypoint (metres);
            inside the image but hidden: ``v = 1``; outside: ``v = 0``.
        near: near-plane depth of the camera (metres).
    """

    height: int = 256
    width: int = 192
    cull_backfaces: bool = True
    cull_covered: bool = True
    cover_margin: int = 2
    smooth_shading: bool = True
    person_cache: int = 24
    keypoint_tolerance: float = 0.12
    near: float = 0.05

    def __post_init__(self) -> None:
        if not (8 <= self.height <= MAX_IMAGE_SIDE and 8 <= self.width <= MAX_IMAGE_SIDE):
            # an image of 100000 rows failed in the PNG writer, one of 20000^2 ran out of
            # memory, each after the data set's manifest was written
            raise ValueError(f"image size must be from 8x8 to {MAX_IMAGE_SIDE}x"
                             f"{MAX_IMAGE_SIDE}, got {self.height}x{self.width}")
        if self.person_cache < 1:
            raise ValueError(f"person_cache must be >= 1, got {self.person_cache}")


class StageTimer:
    """Accumulated wall time per named stage (seconds)."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}

    def add(self, stage: str, seconds: float) -> None:
        self.seconds[stage] = self.seconds.get(stage, 0.0) + seconds

    def stage(self, name: str) -> _Stage:
        return _Stage(self, name)

    def merge(self, other: dict[str, float]) -> None:
        for k, v in other.items():
            self.add(k, v)


class _Stage:
    def __init__(self, timer: StageTimer, name: str) -> None:
        self.timer, self.name = timer, name

    def __enter__(self) -> None:
        self.t0 = time.perf_counter()

    def __exit__(self, *exc: object) -> None:
        self.timer.add(self.name, time.perf_counter() - self.t0)


@dataclass
class _Material:
    color: np.ndarray
    color2: np.ndarray
    pattern: str = "plain"
    scale: float = 0.05
    axis: tuple[float, float, float] = (0.0, 1.0, 0.0)
    phase: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass
class _Piece:
    """One mesh of a person in the canonical frame (garment, shoe or hair)."""

    name: str
    verts: np.ndarray
    faces: np.ndarray
    body_vertex: np.ndarray
    material: _Material
    incidence: object = None  # (V, F) sparse, for vertex normals

    def __post_init__(self) -> None:
        if self.incidence is None:
            self.incidence = _incidence(self.faces, len(self.verts))


@dataclass
class PersonAssets:
    """What is reused across samples of one person.

    Attributes:
        spec: the person.
        shape: the body identity.
        rest: the shaped rest body.
        canonical: the canonical (T-) pose body every garment is built around.
        garments: canonical garment meshes by garment type (shoes: the left one).
        pieces: garment, shoe and hair meshes to render.
        skin: ``(V, 3)`` float32 skin albedo per body vertex.
    """

    spec: PersonSpec
    shape: BodyShape
    rest: RestBody
    canonical: CanonicalBody
    garments: dict[str, GarmentMesh]
    pieces: list[_Piece]
    skin: np.ndarray
    canonical_np: np.ndarray = field(repr=False)
    body_faces: np.ndarray = field(repr=False)  # indices of the body faces to render
    cloth_verts: np.ndarray = field(repr=False)
    cloth_corr: np.ndarray = field(repr=False)
    cloth_offsets: np.ndarray = field(repr=False)


@dataclass
class RenderedPerson:
    """One posed person of a rendered sample (3D ground truth and 2D annotation).

    Attributes:
        spec: the person.
        pose: the pose.
        yaw: heading (radians).
        rotations: ``(J, 3)`` Anny local axis-angle rotations (the model's pose vector).
        translation: ``(3,)`` world translation.
        meshes: posed garment meshes ``name -> (verts (n, 3) float32, faces (m, 3) int32)``
            (``shoes_left``, ``shoes_right``, ``hair`` included).
        joints: ``(J, 3)`` posed joints (bone heads).
        keypoints: ``(17, 3)`` COCO keypoints ``(x, y, v)`` in image pixels.
        keypoints_3d: ``(17, 3)`` world positions of the keypoints.
        box: ``(4,)`` visible ``xywh`` box, or ``None`` if nothing is visible.
        area: visible pixels.
    """

    spec: PersonSpec
    pose: LimbPose
    yaw: float
    rotations: np.ndarray
    translation: np.ndarray
    meshes: dict[str, tuple[np.ndarray, np.ndarray]]
    joints: np.ndarray
    keypoints: np.ndarray
    keypoints_3d: np.ndarray
    box: np.ndarray | None
    area: int


@dataclass
class RenderedSample:
    """A rendered scene: the picture and its per-pixel targets.

    Attributes:
        scene: the scene.
        rgb: ``(H, W, 3)`` uint8.
        instance: ``(H, W)`` int16 person index, ``-1`` background, ``-2`` occluder.
        parsing: ``(H, W)`` uint8 LIP ids (all people).
        dp_part: ``(H, W)`` uint8 DensePose ``I`` (0 off the people).
        dp_u: ``(H, W)`` float32 ``U`` (0 off the people).
        dp_v: ``(H, W)`` float32 ``V``.
        vertex: ``(H, W)`` int32 body vertex (``-1`` off the people).
        depth: ``(H, W)`` float32 camera depth (``inf`` on the background).
        camera: the resolved camera.
        people: the people (index = instance id; 0 is the main person).
    """

    scene: Scene
    rgb: np.ndarray
    instance: np.ndarray
    parsing: np.ndarray
    dp_part: np.ndarray
    dp_u: np.ndarray
    dp_v: np.ndarray
    vertex: np.ndarray
    depth: np.ndarray
    camera: Camera
    people: list[RenderedPerson]


# ----------------------------------------------------------------------------- posing


def local_rotations(model: BodyModel, rest: RestBody, world: dict[str, np.ndarray]
                    ) -> np.ndarray:
    """Anny local rotations ``(J, 3, 3)`` from body-frame bone rotations.

    ``L_j = R_j^T exp(W_j) R_j`` with ``R_j`` the rotation of bone ``j``'s rest frame:
    bone ``j``'s subtree turns by ``W_j`` about its head, relative to its parent's rest
    orientation (:func:`clothwild.synth.poses.resolve_pose`).

    Args:
        model: the body model (joint names).
        rest: the shaped rest body (its frames).
        world: ``{bone: (3,) rotation vector}``; missing bones stay at rest.

    Returns:
        ``(J, 3, 3)`` float64.
    """
    J = model.num_joints
    out = np.broadcast_to(np.eye(3), (J, 3, 3)).copy()
    names = {n: i for i, n in enumerate(model.joint_names)}
    frames = rest.frames.detach().double().cpu().numpy()[:, :3, :3]
    bones = [b for b in world if b in names]
    if not bones:
        return out
    idx = np.array([names[b] for b in bones])
    W = rotvec_to_matrix(np.stack([np.asarray(world[b], dtype=np.float64) for b in bones]))
    R = frames[idx]
    out[idx] = np.transpose(R, (0, 2, 1)) @ W @ R
    return out


def _matrix_to_axis_angle(R: np.ndarray) -> np.ndarray:
    from clothwild.body.lbs import matrix_to_axis_angle

    return matrix_to_axis_angle(torch.from_numpy(R)).numpy()


# ----------------------------------------------------------------------------- geometry


def _incidence(faces: np.ndarray, n_verts: int):
    """``(V, F)`` sparse vertex-face incidence (sums face normals into vertex normals)."""
    import scipy.sparse as sp

    f = np.asarray(faces, dtype=np.int64)
    rows = f.reshape(-1)
    cols = np.repeat(np.arange(len(f)), 3)
    return sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_verts, len(f)))


def _drawable(verts: np.ndarray, faces: np.ndarray, camera: Camera) -> np.ndarray:
    """``(F,)`` bool: faces whose pixel box holds a pixel centre (else they draw nothing).

    The same test, on the same numbers, as :func:`clothwild.render.raster.rasterize`
    applies after projecting (so dropping the others first changes nothing, face order
    and ties included); faces reaching in front of the near plane are always kept.
    """
    cam = camera.to_camera(verts)
    f0, f1, f2 = np.ascontiguousarray(faces.T)
    W, H = camera.width, camera.height
    with np.errstate(all="ignore"):
        x, y = camera._image_xy(cam)
        xa, xb, xc = x[f0], x[f1], x[f2]
        ya, yb, yc = y[f0], y[f1], y[f2]
        x0 = np.clip(np.ceil(np.minimum(np.minimum(xa, xb), xc) - 0.5), 0, W)
        x1 = np.clip(np.floor(np.maximum(np.maximum(xa, xb), xc) - 0.5), -1, W - 1)
        y0 = np.clip(np.ceil(np.minimum(np.minimum(ya, yb), yc) - 0.5), 0, H)
        y1 = np.clip(np.floor(np.maximum(np.maximum(ya, yb), yc) - 0.5), -1, H - 1)
    z = cam[:, 2]
    near = camera.near
    clipped = (z[f0] < near) | (z[f1] < near) | (z[f2] < near)
    return clipped | ((x0 <= x1) & (y0 <= y1))


def _border_vertices(faces: np.ndarray, n_verts: int) -> np.ndarray:
    """Vertices on a mesh's open border (on an edge used by one face)."""
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), 1)
    key = e[:, 0] * n_verts + e[:, 1]
    uniq, counts = np.unique(key, return_counts=True)
    once = uniq[counts == 1]
    return np.unique(np.concatenate([once // n_verts, once % n_verts]))


def _face_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted (unnormalised) face normals ``(F, 3)`` (``(v1 - v0) x (v2 - v0)``)."""
    x, y, z = np.ascontiguousarray(verts.T)
    f0, f1, f2 = np.ascontiguousarray(faces.T)
    ax, ay, az = x[f1] - x[f0], y[f1] - y[f0], z[f1] - z[f0]
    bx, by, bz = x[f2] - x[f0], y[f2] - y[f0], z[f2] - z[f0]
    return np.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], 1)


def _unit_rows(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return np.where(n > 1e-12, v / np.maximum(n, 1e-12), 0.0)


def _hair_mesh(model: BodyModel, body: CanonicalBody, style: str, offset: float,
               verts: np.ndarray, faces: np.ndarray, normals: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Hair as a body offset clipped along a hairline (T-pose, SMPL frame).

    The hairline height depends on the angle ``theta`` about the vertical head axis
    (0 facing forward): from 62% of the way from the head joint to the crown at the
    forehead, 42% at the sides (above the ears), to 2 cm below the head joint at the
    nape; ``long`` hair also covers the back of the neck and the upper back down to
    10 cm below the shoulders. Hair vertices belong to the body vertex they were pushed
    out from.
    """
    if style == "none":
        return None
    parts = np.asarray(model.part_labels)
    surf = np.asarray(model.surface_mask, dtype=bool)
    J = {k: v.detach().double().cpu().numpy() for k, v in body.named_joints.items()}
    head = surf & (parts == BODY_PARTS.index("head"))
    hj = J["head"]
    crown = float(verts[head, 1].max())
    span = crown - hj[1]
    theta = np.abs(np.arctan2(verts[:, 0] - hj[0], verts[:, 2] - hj[2]))  # 0 front, pi back
    t = theta / np.pi
    front, side, back = 0.62, 0.42, -0.02 / max(span, 1e-3)
    if style == "long":
        side, back = 0.3, -1.0
    line = np.where(t < 0.5, front + (side - front) * (t / 0.5),
                    side + (back - side) * ((t - 0.5) / 0.5))
    s = np.where(head, verts[:, 1] - (hj[1] + line * span), -1.0)
    if style == "long":
        torso = surf & (parts == BODY_PARTS.index("torso"))
        drop = J["left_shoulder"][1] - 0.10
        back_z = J["neck"][2] - 0.01
        upper_back = torso & (verts[:, 2] < back_z) & (np.abs(verts[:, 0]) < 0.16)
        s_back = np.minimum(verts[:, 1] - drop, back_z - verts[:, 2])
        s = np.where(upper_back, np.maximum(s, s_back), s)
    pushed = verts + normals * offset
    near = (s[faces] >= 0).any(1)
    if not near.any():
        return None
    hv, hf, src = clip_mesh(pushed, faces[near], s)
    if len(hf) == 0:
        return None
    return hv, hf, np.asarray(src, dtype=np.int64)


def _mirror_shoe(mesh: GarmentMesh, body: CanonicalBody) -> tuple[np.ndarray, np.ndarray,
                                                                     np.ndarray]:
    """The right shoe: the left one mirrored in ``x`` (faces reversed to keep winding)."""
    v = mesh.verts * np.array([-1.0, 1.0, 1.0])
    f = mesh.faces[:, ::-1].copy()
    return v, f, nearest_body_vertices(v, body)


def _box_mesh() -> tuple[np.ndarray, np.ndarray]:
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def _sphere_mesh(n_lat: int = 8, n_lon: int = 14) -> tuple[np.ndarray, np.ndarray]:
    lat = np.linspace(0, np.pi, n_lat + 1)[1:-1]
    lon = np.linspace(0, 2 * np.pi, n_lon, endpoint=False)
    ring = np.stack([np.outer(np.sin(lat), np.cos(lon)), np.repeat(np.cos(lat)[:, None],
                     n_lon, 1), np.outer(np.sin(lat), np.sin(lon))], -1).reshape(-1, 3)
    v = np.concatenate([[[0, 1.0, 0]], ring, [[0, -1.0, 0]]]) * 0.5
    faces = []
    for j in range(n_lon):
        faces.append([0, 1 + (j + 1) % n_lon, 1 + j])
    for i in range(n_lat - 2):
        for j in range(n_lon):
            a, b = 1 + i * n_lon + j, 1 + i * n_lon + (j + 1) % n_lon
            c, d = a + n_lon, b + n_lon
            faces += [[a, b, d], [a, d, c]]
    last = len(v) - 1
    base = 1 + (n_lat - 2) * n_lon
    for j in range(n_lon):
        faces.append([last, base + j, base + (j + 1) % n_lon])
    return v, np.asarray(faces, dtype=np.int64)


_BOX = _box_mesh()
_SPHERE = _sphere_mesh()


# ----------------------------------------------------------------------------- renderer


@dataclass
class _Posed:
    assets: PersonAssets
    pose: LimbPose
    yaw: float
    rotations: np.ndarray  # (J, 3, 3)
    body: np.ndarray  # (V, 3)
    joints: np.ndarray  # (J, 3)
    cloth: np.ndarray  # (N, 3)


class SynthRenderer:
    """Renders :class:`~clothwild.synth.scene.Scene` s with one body model.

    Args:
        model: the body model (Anny).
        config: renderer settings.
        charts: precomputed :class:`~clothwild.synth.charts.BodyCharts` (built if
            ``None``).
    """

    def __init__(self, model: BodyModel, config: RenderConfig = RenderConfig(),
                 charts: BodyCharts | None = None) -> None:
        self.model = model
        self.config = config
        self.charts = build_body_charts(model) if charts is None else charts
        self.faces = np.asarray(model.faces, dtype=np.int64)
        self._cache: OrderedDict[PersonSpec, PersonAssets] = OrderedDict()
        self._nonsurface = ~np.asarray(model.surface_mask, dtype=bool)
        self._body_incidence = _incidence(self.faces, model.num_verts)
        # skin LIP id of the surface vertex each body vertex stands for (as the vertex map)
        self._body_lip = self.charts.lip_skin[self.charts.surface_vertex]
        surf = ~self._nonsurface
        self._surface_faces = self.faces[surf[self.faces].all(1)]
        self._surface_incidence = _incidence(self._surface_faces, model.num_verts)
        adj = self._body_incidence @ self._body_incidence.T  # vertices sharing a face
        self._adjacency = (adj > 0).astype(np.int8).tocsr()

    # -------------------------------------------------------------- people
    def person(self, spec: PersonSpec, timer: StageTimer | None = None) -> PersonAssets:
        """The person's reusable assets (LRU cache of ``config.person_cache``)."""
        hit = self._cache.get(spec)
        if hit is not None:
            self._cache.move_to_end(spec)
            return hit
        t0 = time.perf_counter()
        assets = self._build_person(spec)
        if timer is not None:
            timer.add("person", time.perf_counter() - t0)
        self._cache[spec] = assets
        if len(self._cache) > self.config.person_cache:
            self._cache.popitem(last=False)
        return assets

    def _build_person(self, spec: PersonSpec) -> PersonAssets:
        model = self.model
        shape = BodyShape(spec.gender, spec.betas)
        rest = model.rest(shape)
        canonical = model.canonical(shape, "tpose")  # Anny's "astar" is the same pose
        cv = canonical.verts.detach().double().cpu().numpy()
        garments: dict[str, GarmentMesh] = {}
        pieces: list[_Piece] = []
        for g in spec.garments:
            mesh = make_garment(model, canonical, g.garment, np.asarray(g.params))
            garments[g.garment] = mesh
            mat = _material(g)
            if g.garment == "shoes":
                pieces.append(_Piece("shoes_left", mesh.verts, mesh.faces, mesh.body_vertex, mat))
                rv, rf, rb = _mirror_shoe(mesh, canonical)
                pieces.append(_Piece("shoes_right", rv, rf, rb, mat))
            else:
                pieces.append(_Piece(g.garment, mesh.verts, mesh.faces, mesh.body_vertex, mat))
        sf = self._surface_faces
        sn = _unit_rows(self._surface_incidence @ _face_normals(cv, sf))
        hair = _hair_mesh(model, canonical, spec.hair, spec.hair_offset, cv, sf, sn)
        if hair is not None:
            c = np.asarray(spec.hair_color)
            pieces.append(_Piece("hair", hair[0], hair[1], hair[2],
                                 _Material(c, c * 0.75, "noise", 0.02, (0.0, 1.0, 0.0))))
        skin = np.broadcast_to(np.asarray(spec.skin, dtype=np.float32), cv.shape).copy()
        m = pattern_weight("noise", cv, 0.06, (0.3, 1.0, 0.2), (0.0, 1.0, 2.0))
        skin *= (0.95 + 0.08 * m)[:, None]
        skin[self._nonsurface] = (0.12, 0.1, 0.1)  # eyes, mouth
        sizes = [len(p.verts) for p in pieces]
        offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        cloth_v = (np.concatenate([p.verts for p in pieces]) if pieces
                   else np.zeros((0, 3)))
        cloth_c = (np.concatenate([p.body_vertex for p in pieces]) if pieces
                   else np.zeros(0, np.int64))
        return PersonAssets(spec, shape, rest, canonical, garments, pieces,
                            np.clip(skin, 0, 1), cv, self._visible_body_faces(pieces),
                            cloth_v, cloth_c, offsets)

    def _visible_body_faces(self, pieces: list[_Piece]) -> np.ndarray:
        """Body faces minus those covered by offset garments (``RenderConfig.cull_covered``)."""
        if not self.config.cull_covered:
            return np.arange(len(self.faces))
        V = self.model.num_verts
        hidden = np.zeros(len(self.faces), bool)
        for piece in pieces:
            if piece.name not in _OFFSET_PIECES:
                continue
            covered = np.zeros(V, bool)
            covered[piece.body_vertex] = True
            border = np.zeros(V, bool)
            border[piece.body_vertex[_border_vertices(piece.faces, len(piece.verts))]] = True
            for _ in range(self.config.cover_margin):
                border = (self._adjacency @ border.astype(np.int8)) > 0
            inner = covered & ~border
            hidden |= inner[self.faces].all(1)
        return np.nonzero(~hidden)[0]

    def _pose(self, assets: PersonAssets, pose: LimbPose, yaw: float) -> _Posed:
        world = resolve_pose(pose, yaw)
        rot = local_rotations(self.model, assets.rest, world)
        out = self.model.forward(assets.rest, torch.from_numpy(rot).float()[None])
        body = out.verts[0].detach().double().numpy()
        joints = out.joints[0].detach().double().numpy()
        if len(assets.cloth_verts):
            cloth = pose_garment(assets.cloth_verts, assets.canonical, out, assets.cloth_corr)
        else:
            cloth = np.zeros((0, 3))
        return _Posed(assets, pose, yaw, rot, body, joints, cloth)

    # -------------------------------------------------------------- camera
    def _camera(self, spec: CameraSpec, points: np.ndarray) -> tuple[Camera, float, float]:
        """Resolve the framing against the main person's posed points.

        Returns:
            ``(camera, distance to the person's centre, person height in metres)``.
        """
        H, W = self.config.height, self.config.width
        c, s = np.cos(np.deg2rad(spec.roll_deg)), np.sin(np.deg2rad(spec.roll_deg))
        roll = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        R = roll @ view_rotation(0.0, spec.elevation_deg)
        q = points @ R.T
        lo, hi = q.min(0), q.max(0)
        centre = (lo + hi) / 2
        w, h = hi[0] - lo[0], hi[1] - lo[1]
        f = H / 2 / np.tan(np.deg2rad(spec.fov_deg) / 2)
        d = max(f * h / (spec.fill * H), f * w / (spec.fill * W)) + (hi[2] - lo[2]) / 2
        cam_q = np.array([centre[0] - spec.offset[0] * W * d / f,
                          centre[1] - spec.offset[1] * H * d / f, centre[2] - d])
        camera = Camera("pinhole", W, H, R=R, focal=float(f), t=-cam_q, near=self.config.near)
        height = float(points[:, 1].max() - points[:, 1].min())
        return camera, float(d), height

    def _occluder(self, spec: OccluderSpec, camera: Camera, box: np.ndarray, d: float,
                  person_h: float) -> tuple[np.ndarray, np.ndarray]:
        """An occluder mesh in world coordinates (see :class:`OccluderSpec`)."""
        x0, y0, x1, y1 = box
        u = x0 + spec.center[0] * (x1 - x0)
        v = y0 + spec.center[1] * (y1 - y0)
        z = max(spec.depth * d, 2 * self.config.near + 0.1)
        f = camera.focal
        pc = np.array([(u - camera.principal[0]) * z / f, (v - camera.principal[1]) * z / f, z])
        size = np.asarray(spec.size) * person_h * z / d
        base_v, base_f = _BOX if spec.kind == "box" else _SPHERE
        ca, sa = np.cos(spec.angle), np.sin(spec.angle)
        rot = np.array([[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]])
        size[2] = min(size[2], z - self.config.near - 0.05)
        pts = (base_v * size) @ rot.T + pc
        world = (pts - camera.t) @ camera.R  # R^T (p - t)
        return world, base_f

    # -------------------------------------------------------------- render
    def render(self, scene: Scene, timer: StageTimer | None = None) -> RenderedSample:
        """Render a scene with all its targets (see the module docstring)."""
        timer = StageTimer() if timer is None else timer
        cfg = self.config
        H, W = cfg.height, cfg.width
        main = self.person(scene.person, timer)
        with timer.stage("pose"):
            posed = [self._pose(main, scene.pose, scene.yaw)]
        main_pts = np.concatenate([posed[0].body[::3], posed[0].cloth])
        camera, dist, person_h = self._camera(scene.camera, main_pts)
        translations = [np.zeros(3)]
        if scene.bystander is not None:
            other = self.person(scene.bystander.person, timer)
            with timer.stage("pose"):
                p2 = self._pose(other, scene.bystander.pose, scene.bystander.yaw)
            right = camera.R[0] * np.array([1.0, 0, 1.0])
            fwd = camera.R[2] * np.array([1.0, 0, 1.0])
            right /= max(np.linalg.norm(right), 1e-9)
            fwd /= max(np.linalg.norm(fwd), 1e-9)
            c_main = (main_pts.min(0) + main_pts.max(0)) / 2
            c_other = (p2.body.min(0) + p2.body.max(0)) / 2
            t = c_main - c_other
            t[1] = main_pts[:, 1].min() - p2.body[:, 1].min()
            t = t + person_h * (scene.bystander.offset[0] * right
                                + scene.bystander.offset[1] * fwd)
            p2.body = p2.body + t
            p2.joints = p2.joints + t
            p2.cloth = p2.cloth + t
            posed.append(p2)
            translations.append(t)
        with timer.stage("assemble"):
            mesh = self._assemble(posed, scene, camera, dist, person_h, main_pts)
        with timer.stage("raster"):
            faces = mesh.faces_all[mesh.keep]
            drawable = _drawable(mesh.verts, faces, camera)
            mesh.keep = mesh.keep[drawable]
            frags = rasterize(mesh.verts, faces[drawable], camera)
        with timer.stage("shade"):
            maps = self._targets(frags, mesh)
            albedo = self._albedo(frags, mesh, maps["sel"], maps["gv"])
            lit = self._light(frags, mesh, maps["sel"], albedo, scene, camera)
        with timer.stage("background"):
            img = background_image(scene.background, H, W)
            img[maps["sel"]] = lit
            rng = scene_rng(scene.seed, scene.split, 3, scene.index)
            rgb = finish_image(img, rng, scene.noise)
        with timer.stage("annotate"):
            people = [self._person_output(k, p, translations[k], maps, frags, camera)
                      for k, p in enumerate(posed)]
        depth = frags.depth.astype(np.float32)
        return RenderedSample(scene, rgb, maps["instance"], maps["parsing"], maps["part"],
                              maps["u"], maps["v"], maps["vertex"], depth, camera, people)

    # -------------------------------------------------------------- internals
    def _assemble(self, posed: list[_Posed], scene: Scene, camera: Camera, dist: float,
                  person_h: float, main_pts: np.ndarray) -> _SceneMesh:
        """Concatenate every mesh of the scene with per-face and per-vertex tables."""
        acc = _Accumulator()
        ch = self.charts
        for k, p in enumerate(posed):
            a = p.assets
            fn = _face_normals(p.body, self.faces)
            normals = self._body_incidence @ fn  # from every face, culled or not
            acc.add(p.body, self.faces[a.body_faces], fn[a.body_faces], normals,
                    owner=k, lip=-1,
                    material=_Material(np.zeros(3), np.zeros(3), "skin"), closed=True,
                    tex=a.canonical_np, body_vertex=ch.surface_vertex, lip_vertex=self._body_lip)
            acc.body_ranges.append((acc.n - len(p.body), acc.n))
            acc.skins.append(a.skin)
            for i, piece in enumerate(a.pieces):
                pv = p.cloth[a.cloth_offsets[i]:a.cloth_offsets[i + 1]]
                fn = _face_normals(pv, piece.faces)
                acc.add(pv, piece.faces, fn, piece.incidence @ fn, owner=k,
                        lip=_GARMENT_LIP[piece.name], material=piece.material, closed=False,
                        tex=piece.verts, body_vertex=piece.body_vertex,
                        lip_vertex=np.zeros(len(pv), np.int64))
        if scene.occluders:
            uv, _ = camera.project(main_pts)
            uv = uv[np.isfinite(uv).all(1)]
            box = np.array([uv[:, 0].min(), uv[:, 1].min(), uv[:, 0].max(), uv[:, 1].max()])
            for o in scene.occluders:
                ov, of = self._occluder(o, camera, box, dist, person_h)
                fn = _face_normals(ov, of)
                c = np.asarray(o.color)
                acc.add(ov, of, fn, _incidence(of, len(ov)) @ fn, owner=INSTANCE_OCCLUDER,
                        lip=0, material=_Material(c, np.clip(c * 0.6 + 0.2, 0, 1), o.pattern,
                                                  0.08),
                        closed=True, tex=ov, body_vertex=np.full(len(ov), -1, np.int64),
                        lip_vertex=np.zeros(len(ov), np.int64))
        eye = -camera.R.T @ camera.t
        return acc.build(eye if self.config.cull_backfaces else None)

    def _targets(self, frags: Fragments, mesh: _SceneMesh) -> dict[str, np.ndarray]:
        H, W = frags.face.shape
        ch = self.charts
        sel = frags.face >= 0
        fp = mesh.keep[frags.face[sel]]  # global face ids
        b = frags.bary[sel]
        corner = b.argmax(1)
        tri = mesh.faces_all[fp]
        gv = tri[np.arange(len(fp)), corner]
        owner = mesh.owner[fp]
        person = owner >= 0
        bv = mesh.body_vertex[gv]
        instance = np.full((H, W), INSTANCE_BACKGROUND, np.int16)
        instance[sel] = owner
        vertex = np.full((H, W), -1, np.int32)
        vertex[sel] = np.where(person, bv, -1)
        bvs = np.where(person, bv, 0)
        part_p = np.where(person, ch.dp_part[bvs], 0)
        u_p = np.where(person, ch.dp_u[bvs], 0).astype(np.float32)
        v_p = np.where(person, ch.dp_v[bvs], 0).astype(np.float32)
        # inside body faces whose corners share a chart, interpolate U, V
        is_body = person & (mesh.lip_face[fp] < 0)
        if is_body.any():
            corners = mesh.body_vertex[tri[is_body]]
            same = (ch.dp_part[corners] == ch.dp_part[corners[:, :1]]).all(1)
            bb = b[is_body][same]
            cc = corners[same]
            idx = np.nonzero(is_body)[0][same]
            u_p[idx] = (ch.dp_u[cc] * bb).sum(1)
            v_p[idx] = (ch.dp_v[cc] * bb).sum(1)
        lip = np.where(mesh.lip_face[fp] >= 0, mesh.lip_face[fp], mesh.lip_vertex[gv])
        lip = np.where(person, lip, 0)
        out = {"sel": sel, "fp": fp, "gv": gv, "instance": instance, "vertex": vertex}
        for name, vals, dtype in (("part", part_p, np.uint8), ("u", u_p, np.float32),
                                  ("v", v_p, np.float32), ("parsing", lip, np.uint8)):
            m = np.zeros((H, W), dtype)
            m[sel] = vals
            out[name] = m
        return out

    def _albedo(self, frags: Fragments, mesh: _SceneMesh, sel: np.ndarray, gv: np.ndarray
                ) -> np.ndarray:
        fp = mesh.keep[frags.face[sel]]
        b = frags.bary[sel]
        tri = mesh.faces_all[fp]
        tex = np.einsum("pk,pkc->pc", b, mesh.tex[tri])
        out = np.empty((len(fp), 3), np.float32)
        mids = mesh.material[fp]
        for m in np.unique(mids):
            rows = np.nonzero(mids == m)[0]
            mat = mesh.materials[int(m)]
            if mat.pattern == "skin":
                # body vertices: look the skin albedo up per person
                verts = gv[rows]
                col = np.empty((len(rows), 3), np.float32)
                for skin, (lo, hi) in zip(mesh.skins, mesh.body_ranges, strict=True):
                    inr = (verts >= lo) & (verts < hi)
                    col[inr] = skin[verts[inr] - lo]
                out[rows] = col
                continue
            w = pattern_weight(mat.pattern, tex[rows], mat.scale, mat.axis, mat.phase)[:, None]
            out[rows] = mat.color * (1 - w) + mat.color2 * w
        return out

    def _light(self, frags: Fragments, mesh: _SceneMesh, sel: np.ndarray, albedo: np.ndarray,
               scene: Scene, camera: Camera) -> np.ndarray:
        fp = mesh.keep[frags.face[sel]]
        tri = mesh.faces_all[fp]
        if self.config.smooth_shading:
            n = np.einsum("pk,pkc->pc", frags.bary[sel], mesh.normals[tri])
        else:
            t = mesh.verts[tri]
            n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        # two-sided: turn normals towards the camera
        eye = -camera.R.T @ camera.t
        pts = mesh.verts[tri[:, 0]]
        flip = np.einsum("pc,pc->p", n, pts - eye) > 0
        n[flip] *= -1
        ld = np.asarray(scene.light.direction) * np.array([1.0, -1.0, -1.0])
        light = camera.R.T @ ld  # viewer frame -> world (camera x right, y down, z fwd)
        light /= np.linalg.norm(light)
        lam = np.clip(n @ light, 0, 1)
        amb = scene.light.ambient
        shade = (amb + (1 - amb) * lam) * scene.light.intensity
        return albedo * shade[:, None].astype(np.float32) * np.asarray(scene.light.tint,
                                                                        np.float32)

    def _person_output(self, k: int, p: _Posed, translation: np.ndarray,
                       maps: dict[str, np.ndarray], frags: Fragments, camera: Camera
                       ) -> RenderedPerson:
        a = p.assets
        kp3 = coco_keypoints_3d(p.body, p.joints, self.charts, self.model.joint_names)
        uv, depth = camera.project(kp3)
        xy = uv - 0.5
        H, W = self.config.height, self.config.width
        kp = np.zeros((17, 3))
        ok = np.isfinite(xy).all(1)
        col = np.rint(np.where(ok, xy[:, 0], -1)).astype(np.int64)
        row = np.rint(np.where(ok, xy[:, 1], -1)).astype(np.int64)
        inside = ok & (col >= 0) & (col < W) & (row >= 0) & (row < H)
        for i in np.nonzero(inside)[0]:
            r, c = row[i], col[i]
            seen = (maps["instance"][r, c] == k
                    and frags.depth[r, c] >= depth[i] - self.config.keypoint_tolerance)
            kp[i] = (xy[i, 0], xy[i, 1], 2.0 if seen else 1.0)
        mask = maps["instance"] == k
        area = int(mask.sum())
        box = None
        if area:
            rows = np.nonzero(mask.any(1))[0]
            cols = np.nonzero(mask.any(0))[0]
            box = np.array([cols[0], rows[0], cols[-1] + 1 - cols[0], rows[-1] + 1 - rows[0]],
                           dtype=np.float64)
        meshes = {}
        for i, piece in enumerate(a.pieces):
            pv = p.cloth[a.cloth_offsets[i]:a.cloth_offsets[i + 1]]
            meshes[piece.name] = (pv.astype(np.float32), piece.faces.astype(np.int32))
        return RenderedPerson(a.spec, p.pose, p.yaw, _matrix_to_axis_angle(p.rotations),
                              np.asarray(translation, dtype=np.float64), meshes, p.joints,
                              kp, kp3, box, area)


@dataclass
class _SceneMesh:
    verts: np.ndarray
    faces_all: np.ndarray
    keep: np.ndarray
    normals: np.ndarray
    owner: np.ndarray
    lip_face: np.ndarray
    material: np.ndarray
    materials: list[_Material]
    tex: np.ndarray
    body_vertex: np.ndarray
    lip_vertex: np.ndarray
    skins: list[np.ndarray]
    body_ranges: list[tuple[int, int]]


class _Accumulator:
    """Collects the scene's meshes and their tables before concatenation."""

    def __init__(self) -> None:
        self.n = 0
        self.cols: dict[str, list[np.ndarray]] = {k: [] for k in (
            "verts", "faces", "fn", "normals", "owner", "lip", "material", "closed", "tex",
            "body_vertex", "lip_vertex")}
        self.materials: list[_Material] = []
        self.skins: list[np.ndarray] = []
        self.body_ranges: list[tuple[int, int]] = []

    def add(self, verts: np.ndarray, faces: np.ndarray, fn: np.ndarray, normals: np.ndarray,
            *, owner: int, lip: int, material: _Material, closed: bool, tex: np.ndarray,
            body_vertex: np.ndarray, lip_vertex: np.ndarray) -> None:
        nf = len(faces)
        self.materials.append(material)
        c = self.cols
        c["verts"].append(verts)
        c["faces"].append(faces + self.n)
        c["fn"].append(fn)
        c["normals"].append(normals)
        c["owner"].append(np.full(nf, owner, np.int16))
        c["lip"].append(np.full(nf, lip, np.int16))
        c["material"].append(np.full(nf, len(self.materials) - 1, np.int16))
        c["closed"].append(np.full(nf, closed, bool))
        c["tex"].append(tex)
        c["body_vertex"].append(body_vertex)
        c["lip_vertex"].append(lip_vertex)
        self.n += len(verts)

    def build(self, eye: np.ndarray | None) -> _SceneMesh:
        """Concatenate; with ``eye``, cull the back faces of closed meshes."""
        cat = {k: np.concatenate(v) for k, v in self.cols.items()}
        keep = np.ones(len(cat["faces"]), bool)
        if eye is not None:
            v0 = cat["verts"][cat["faces"][:, 0]]
            back = np.einsum("ij,ij->i", cat["fn"], v0 - eye) >= 0
            keep &= ~(back & cat["closed"])
        return _SceneMesh(cat["verts"], cat["faces"], np.nonzero(keep)[0], cat["normals"],
                          cat["owner"], cat["lip"], cat["material"], self.materials,
                          cat["tex"], cat["body_vertex"], cat["lip_vertex"], self.skins,
                          self.body_ranges)


def _material(g: GarmentSpec) -> _Material:
    return _Material(np.asarray(g.color, np.float32), np.asarray(g.color2, np.float32),
                     g.pattern, g.pattern_scale, g.pattern_axis, g.pattern_phase)

