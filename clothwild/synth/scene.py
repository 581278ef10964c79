"""Deterministic scene sampling for the synthetic in-the-wild data (pure numpy, no I/O).

A :class:`Scene` is everything one synthetic image depends on, as plain numbers: the
people (phenotype, garments and their parameters, appearance, pose), the camera
framing, the lighting, the background, occluders and sensor noise. Rendering it
(:mod:`clothwild.synth.render`) is a deterministic function of the scene, and the scene
a deterministic function of ``(seed, split, index)`` and the :class:`SceneConfig`
(:func:`sample_scene`), whatever process or order computes it.

Random streams (``numpy.random.default_rng`` on a ``SeedSequence`` of
``(seed, split id, stream, number)``), so the three splits never share a stream:

* stream 0, number ``index // group_size``: the **person** (:class:`PersonSpec`). Samples
  of one group show the same person (body and clothes) in different poses, views,
  lights and backgrounds, as photo collections do; it also lets the renderer reuse the
  person's canonical body and garment meshes (``group_size`` 1 turns this off);
* stream 1, number ``index``: everything else of the sample.

A bystander (second person) in a sample of group ``g`` is the person of the partner
group ``g XOR 1``: someone else of the same split, whom the engine, which hands out
groups in partner pairs, has built anyway.

Garment parameters and bodies are continuous draws from split-specific streams, so the
splits share none. Sampling choices (documented defaults in :class:`SceneConfig`):

* **body**: gender male/female 1:1; Anny phenotype (``ANNY_SHAPE_NAMES`` order) with
  ages mostly adult (``0.62..1``; 10% teenagers ``0.5..0.62``; Anny's age 0.5 is about
  13 years), muscle, weight, height and proportions spread around realistic adults;
* **pose**: our pose prior (:func:`clothwild.synth.poses.sample_pose`), heading mostly
  towards the camera (60% within about 30 degrees), some side views, 15% from the back;
* **garments**: a top (upper cloth and/or coat; a coat without an upper cloth happens,
  the loader's coat rule handles it), a bottom (pants or a skirt; skirts mostly on
  women), shoes mostly; parameters from
  :func:`clothwild.cloth.garments.sample_params`, adjusted so that layers nest (a coat
  looser than the shirt under it, a shirt over the pants' waist);
* **appearance**: garment colours (neutral-heavy) and procedural textures (plain,
  stripes, checks, noise), skin tones, hair (none, short, long);
* **camera**: pinhole, vertical field of view 25..60 degrees, the person filling
  55..95% of the frame, small elevation and roll; sometimes truncated by the frame;
* **light**: one directional light from the viewer's side plus ambient;
* **background**: procedural (gradients, value noise, random-shape clutter, stripes);
* **occluders**: sometimes one or two boxes or blobs in front of the person, sometimes
  a second person (annotated like the first).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from clothwild.cloth.garments import GARMENT_PARAMETERS, sample_params
from clothwild.names import Garment
from clothwild.synth.poses import LimbPose, sample_pose

__all__ = [
    "SPLITS",
    "BackgroundSpec",
    "BystanderSpec",
    "CameraSpec",
    "GarmentSpec",
    "LightSpec",
    "OccluderSpec",
    "PersonSpec",
    "Scene",
    "SceneConfig",
    "Split",
    "check_split",
    "sample_person",
    "sample_scene",
    "scene_rng",
]

Split = Literal["train", "val", "test"]
SPLITS: tuple[Split, ...] = ("train", "val", "test")
_SPLIT_ID = {"train": 0, "val": 1, "test": 2}
Pattern = Literal["plain", "stripes", "checks", "noise"]
HairStyle = Literal["none", "short", "long"]
RGB = tuple[float, float, float]


def check_split(split: str) -> Split:
    """``split`` as a :data:`Split`, or ``ValueError`` naming the valid ones."""
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; expected one of {', '.join(SPLITS)}")
    return split  # type: ignore[return-value]


@dataclass(frozen=True)
class SceneConfig:
    """What the scene sampler draws (probabilities and ranges).

    Attributes:
        group_size: samples sharing one person (body + clothes); 1: a new person each.
        p_coat: probability of a coat.
        p_upper_with_coat: probability of an upper cloth under a coat.
        p_skirt_female: probability of a skirt (instead of pants) for women.
        p_skirt_male: the same for men.
        p_shoes: probability of shoes.
        p_truncated: probability that the frame cuts the person.
        p_occluder: probability of one or two box/blob occluders.
        p_bystander: probability of a second person.
        fov_deg: range of the vertical field of view.
        fill: range of the person's size as a fraction of the frame (untruncated).
        elevation_deg: range of the camera elevation (positive looks down).
        roll_deg: standard deviation of the camera roll.
        pose_names: library poses to draw (default: all).
    """

    group_size: int = 4
    p_coat: float = 0.3
    p_upper_with_coat: float = 0.7
    p_skirt_female: float = 0.4
    p_skirt_male: float = 0.05
    p_shoes: float = 0.9
    p_truncated: float = 0.15
    p_occluder: float = 0.25
    p_bystander: float = 0.15
    fov_deg: tuple[float, float] = (25.0, 60.0)
    fill: tuple[float, float] = (0.55, 0.95)
    elevation_deg: tuple[float, float] = (-8.0, 20.0)
    roll_deg: float = 3.0
    pose_names: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        if self.group_size < 1:
            raise ValueError(f"group_size must be >= 1, got {self.group_size}")
        for name in ("p_coat", "p_upper_with_coat", "p_skirt_female", "p_skirt_male",
                     "p_shoes", "p_truncated", "p_occluder", "p_bystander"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{name} must be a probability in [0, 1], got {v}")


@dataclass(frozen=True)
class GarmentSpec:
    """One garment of a person.

    Attributes:
        garment: garment type.
        params: parameters in ``GARMENT_PARAMETERS[garment]`` order, each in ``[0, 1]``.
        color: base RGB in ``[0, 1]``.
        color2: second RGB of the pattern.
        pattern: texture kind.
        pattern_scale: period of the pattern (metres, canonical body space).
        pattern_axis: unit direction of stripes / checks (canonical space).
        pattern_phase: phase offsets (3 numbers).
    """

    garment: Garment
    params: tuple[float, ...]
    color: RGB
    color2: RGB
    pattern: Pattern
    pattern_scale: float
    pattern_axis: tuple[float, float, float]
    pattern_phase: tuple[float, float, float]

    @property
    def param_dict(self) -> dict[str, float]:
        return dict(zip(GARMENT_PARAMETERS[self.garment], self.params, strict=True))


@dataclass(frozen=True)
class PersonSpec:
    """A person: identity, clothes and appearance (hashable: the renderer's cache key).

    Attributes:
        key: where it was drawn (``"train/p/12"``: split, stream, number).
        gender: ``male`` or ``female``.
        betas: Anny phenotype values in ``ANNY_SHAPE_NAMES`` order.
        garments: the garments, outermost last is not implied (layering is geometric).
        skin: skin RGB.
        hair: hair style.
        hair_color: hair RGB.
        hair_offset: hair thickness off the scalp (metres).
    """

    key: str
    gender: Literal["male", "female"]
    betas: tuple[float, ...]
    garments: tuple[GarmentSpec, ...]
    skin: RGB
    hair: HairStyle
    hair_color: RGB
    hair_offset: float

    def garment(self, name: str) -> GarmentSpec | None:
        for g in self.garments:
            if g.garment == name:
                return g
        return None


@dataclass(frozen=True)
class CameraSpec:
    """Relative camera framing (resolved against the posed body by the renderer).

    Attributes:
        fov_deg: vertical field of view.
        fill: person height (or width, whichever binds) over the frame's.
        offset: person centre offset from the image centre, fractions of ``(W, H)``.
        elevation_deg: camera elevation (positive looks down on the person).
        roll_deg: camera roll.
    """

    fov_deg: float
    fill: float
    offset: tuple[float, float]
    elevation_deg: float
    roll_deg: float


@dataclass(frozen=True)
class LightSpec:
    """Directional light plus ambient.

    Attributes:
        direction: towards the light, in the viewer's frame (``+x`` right, ``+y`` up,
            ``+z`` towards the viewer).
        ambient: share of light that ignores orientation.
        intensity: overall brightness factor.
        tint: RGB colour of the light.
    """

    direction: tuple[float, float, float]
    ambient: float
    intensity: float
    tint: RGB


@dataclass(frozen=True)
class BackgroundSpec:
    """A procedural background.

    Attributes:
        kind: ``gradient``, ``noise``, ``clutter`` or ``stripes`` (every kind also
            gets low-amplitude noise).
        colors: three RGB colours.
        angle: gradient / stripe direction (radians).
        scale: noise or stripe scale (fraction of the image).
        seed: seed of the pixel-level randomness (noise, clutter shapes).
        n_shapes: clutter shapes.
    """

    kind: Literal["gradient", "noise", "clutter", "stripes"]
    colors: tuple[RGB, RGB, RGB]
    angle: float
    scale: float
    seed: int
    n_shapes: int


@dataclass(frozen=True)
class OccluderSpec:
    """A box or blob between the camera and the person.

    Attributes:
        kind: ``box`` or ``blob`` (an ellipsoid).
        center: position in the person's image box, fractions (``(0.5, 0.8)``: lower
            middle).
        size: ``(width, height, depth)`` as fractions of the person's height.
        depth: where between the camera (0) and the person (1) it stands.
        angle: rotation about the vertical (radians).
        color: RGB.
        pattern: texture kind.
    """

    kind: Literal["box", "blob"]
    center: tuple[float, float]
    size: tuple[float, float, float]
    depth: float
    angle: float
    color: RGB
    pattern: Pattern


@dataclass(frozen=True)
class BystanderSpec:
    """A second person.

    Attributes:
        person: who.
        pose: pose.
        yaw: heading (radians).
        offset: ``(x, z)`` placement relative to the main person, in units of the main
            person's height (``x`` along the camera's right, ``z`` away from the camera).
    """

    person: PersonSpec
    pose: LimbPose
    yaw: float
    offset: tuple[float, float]


@dataclass(frozen=True)
class Scene:
    """Everything one synthetic sample depends on.

    Attributes:
        split: split name.
        index: sample index in the split.
        seed: the data set seed.
        person: the main person.
        pose: the main person's pose.
        yaw: the main person's heading (radians; 0 faces the camera).
        camera: framing.
        light: lighting.
        background: background.
        occluders: zero to two occluders.
        bystander: a second person or ``None``.
        noise: sensor noise standard deviation (0..255 units).
        truncated: whether the framing was drawn to cut the person.
    """

    split: Split
    index: int
    seed: int
    person: PersonSpec
    pose: LimbPose
    yaw: float
    camera: CameraSpec
    light: LightSpec
    background: BackgroundSpec
    occluders: tuple[OccluderSpec, ...] = field(default=())
    bystander: BystanderSpec | None = None
    noise: float = 2.0
    truncated: bool = False


# ----------------------------------------------------------------------------- randomness


def scene_rng(seed: int, split: str, stream: int, number: int) -> np.random.Generator:
    """The generator of one ``(seed, split, stream, number)`` (see the module doc)."""
    if seed < 0 or number < 0:
        raise ValueError(f"seed and number must be >= 0, got seed={seed}, number={number}")
    return np.random.default_rng([int(seed), _SPLIT_ID[check_split(split)], stream, number])


def _hsv_to_rgb(h: float, s: float, v: float) -> RGB:
    i = int(h * 6) % 6
    f = h * 6 - int(h * 6)
    p, q, t = v * (1 - s), v * (1 - f * s), v * (1 - (1 - f) * s)
    rgb = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]
    return tuple(float(np.clip(c, 0, 1)) for c in rgb)  # type: ignore[return-value]


_NEUTRALS: tuple[RGB, ...] = (
    (0.08, 0.08, 0.09), (0.25, 0.25, 0.27), (0.55, 0.55, 0.56), (0.9, 0.9, 0.88),
    (0.12, 0.15, 0.3), (0.78, 0.7, 0.55), (0.35, 0.27, 0.2), (0.2, 0.3, 0.45),
)
_SKIN: tuple[RGB, ...] = (
    (0.96, 0.82, 0.72), (0.92, 0.74, 0.62), (0.84, 0.64, 0.5), (0.72, 0.52, 0.38),
    (0.56, 0.38, 0.26), (0.4, 0.26, 0.18), (0.28, 0.18, 0.12),
)
_HAIR: tuple[RGB, ...] = (
    (0.05, 0.04, 0.04), (0.15, 0.1, 0.07), (0.3, 0.2, 0.12), (0.55, 0.4, 0.22),
    (0.8, 0.68, 0.45), (0.5, 0.22, 0.1), (0.6, 0.6, 0.6),
)


def _jitter(rng: np.random.Generator, c: RGB, s: float) -> RGB:
    return tuple(float(np.clip(x + rng.normal(0, s), 0, 1)) for x in c)  # type: ignore


def _cloth_color(rng: np.random.Generator) -> RGB:
    if rng.random() < 0.45:
        return _jitter(rng, _NEUTRALS[int(rng.integers(len(_NEUTRALS)))], 0.04)
    return _hsv_to_rgb(float(rng.random()), float(rng.uniform(0.2, 0.85)),
                       float(rng.uniform(0.2, 0.9)))


def _unit3(rng: np.random.Generator) -> tuple[float, float, float]:
    a = rng.normal(size=3)
    a /= np.linalg.norm(a)
    return tuple(float(x) for x in a)  # type: ignore[return-value]


def _garment_spec(rng: np.random.Generator, g: Garment, params: np.ndarray) -> GarmentSpec:
    c1 = _cloth_color(rng)
    pattern: Pattern = ("plain", "stripes", "checks", "noise")[
        int(rng.choice(4, p=[0.5, 0.2, 0.12, 0.18]))]
    if g == "shoes":
        pattern = "plain"
    c2 = _cloth_color(rng) if rng.random() < 0.6 else _jitter(rng, c1, 0.15)
    axis = (0.0, 1.0, 0.0) if rng.random() < 0.5 else _unit3(rng)
    return GarmentSpec(
        g, tuple(float(x) for x in params), c1, c2, pattern,
        float(rng.uniform(0.015, 0.08)), axis,
        tuple(float(x) for x in rng.uniform(0, 2 * np.pi, 3)),  # type: ignore[arg-type]
    )


def _nest_layers(params: dict[Garment, np.ndarray]) -> None:
    """Adjust parameters in place so that layers nest (see the module docstring).

    Offsets off the skin (``clothwild.cloth.garments``): upper cloth ``8 + 22 l`` mm,
    coat ``15 + 25 l`` mm, pants ``6 + 20 l`` mm. A coat is kept >= 6 mm outside the
    upper cloth, and the upper cloth >= 3 mm outside the pants' waist.
    """
    if "uppercloth" in params:
        lu = params["uppercloth"][3]
        off_u = 0.008 + 0.022 * lu
        if "coat" in params:
            need = (off_u + 0.006 - 0.015) / 0.025
            params["coat"][2] = min(1.0, max(params["coat"][2], need))
        if "pants" in params:
            cap = (off_u - 0.003 - 0.006) / 0.02
            params["pants"][1] = float(np.clip(min(params["pants"][1], cap), 0.0, 1.0))


def sample_person(seed: int, split: str, stream: int, number: int,
                  config: SceneConfig = SceneConfig()) -> PersonSpec:
    """The person of ``(seed, split, stream, number)`` (body, clothes, appearance)."""
    rng = scene_rng(seed, split, stream, number)
    gender = "male" if rng.random() < 0.5 else "female"
    age = rng.uniform(0.5, 0.62) if rng.random() < 0.1 else rng.uniform(0.62, 1.0)
    betas = (
        float(age),
        float(np.clip(rng.normal(0.5, 0.15), 0.1, 0.9)),  # muscle
        float(np.clip(rng.beta(2.2, 2.6), 0.08, 0.92)),  # weight
        float(np.clip(rng.normal(0.38, 0.09), 0.15, 0.65)),  # height
        float(np.clip(rng.normal(0.5, 0.12), 0.2, 0.8)),  # proportions
    )
    chosen: dict[Garment, np.ndarray] = {}
    coat = rng.random() < config.p_coat
    upper = (not coat) or rng.random() < config.p_upper_with_coat
    if upper:
        chosen["uppercloth"] = sample_params("uppercloth", rng)
    if coat:
        chosen["coat"] = sample_params("coat", rng)
    p_skirt = config.p_skirt_female if gender == "female" else config.p_skirt_male
    bottom: Garment = "skirts" if rng.random() < p_skirt else "pants"
    chosen[bottom] = sample_params(bottom, rng)
    if rng.random() < config.p_shoes:
        chosen["shoes"] = sample_params("shoes", rng)
    _nest_layers(chosen)
    order: tuple[Garment, ...] = ("uppercloth", "coat", "pants", "skirts", "shoes")
    garments = tuple(_garment_spec(rng, g, chosen[g]) for g in order if g in chosen)
    skin = _jitter(rng, _SKIN[int(rng.integers(len(_SKIN)))], 0.03)
    p_none = 0.12 if gender == "male" else 0.03
    u = rng.random()
    hair: HairStyle = "none" if u < p_none else (
        "long" if rng.random() < (0.6 if gender == "female" else 0.08) else "short")
    hair_color = _jitter(rng, _HAIR[int(rng.integers(len(_HAIR)))], 0.03)
    return PersonSpec(f"{split}/{stream}/{number}", gender, betas, garments, skin, hair,
                      hair_color, float(rng.uniform(0.006, 0.02)))


def _yaw(rng: np.random.Generator) -> float:
    u = rng.random()
    if u < 0.6:
        return float(rng.normal(0.0, np.deg2rad(30)))
    if u < 0.85:
        return float(rng.uniform(-np.pi, np.pi))
    return float(np.pi + rng.normal(0.0, np.deg2rad(30)))


def _camera(rng: np.random.Generator, config: SceneConfig, truncated: bool) -> CameraSpec:
    fov = float(rng.uniform(*config.fov_deg))
    if truncated:
        fill = float(rng.uniform(0.9, 1.6))
        side = rng.integers(4)
        shift = float(rng.uniform(0.15, 0.35))
        offset = [(0, shift), (0, -shift), (shift, 0), (-shift, 0)][int(side)]
        offset = (offset[0] + rng.normal(0, 0.03), offset[1] + rng.normal(0, 0.03))
    else:
        fill = float(rng.uniform(*config.fill))
        room = (1 - fill) / 2
        offset = (float(rng.uniform(-room, room)), float(rng.uniform(-room, room)))
    return CameraSpec(fov, fill, (float(offset[0]), float(offset[1])),
                      float(rng.uniform(*config.elevation_deg)),
                      float(rng.normal(0.0, config.roll_deg)))


def _light(rng: np.random.Generator) -> LightSpec:
    d = np.array([rng.uniform(-1, 1), rng.uniform(-0.2, 1.0), rng.uniform(0.3, 1.0)])
    d /= np.linalg.norm(d)
    tint = _jitter(rng, (1.0, 0.97, 0.92), 0.04)
    return LightSpec(tuple(float(x) for x in d), float(rng.uniform(0.25, 0.6)),  # type: ignore
                     float(rng.uniform(0.8, 1.2)), tint)


def _background(rng: np.random.Generator) -> BackgroundSpec:
    kind = ("gradient", "noise", "clutter", "stripes")[int(rng.choice(4, p=[0.2, 0.3, 0.4,
                                                                           0.1]))]
    colors = tuple(_cloth_color(rng) for _ in range(3))
    return BackgroundSpec(kind, colors, float(rng.uniform(0, 2 * np.pi)),  # type: ignore
                          float(rng.uniform(0.05, 0.4)), int(rng.integers(2**31)),
                          int(rng.integers(5, 40)))


def _occluder(rng: np.random.Generator) -> OccluderSpec:
    kind = "box" if rng.random() < 0.6 else "blob"
    center = (float(rng.uniform(0.0, 1.0)), float(rng.uniform(0.35, 1.0)))
    size = (float(rng.uniform(0.15, 0.5)), float(rng.uniform(0.12, 0.45)),
            float(rng.uniform(0.1, 0.4)))
    pattern: Pattern = ("plain", "stripes", "checks", "noise")[int(rng.integers(4))]
    return OccluderSpec(kind, center, size, float(rng.uniform(0.45, 0.85)),  # type: ignore
                        float(rng.uniform(-0.6, 0.6)), _cloth_color(rng), pattern)


def sample_scene(seed: int, split: str, index: int, config: SceneConfig = SceneConfig()
                 ) -> Scene:
    """The scene of sample ``index`` of ``split`` for data set seed ``seed``.

    Args:
        seed: non-negative data set seed.
        split: ``train``, ``val`` or ``test``.
        index: non-negative sample index.
        config: sampling settings.

    Returns:
        The :class:`Scene` (a pure function of the arguments).
    """
    split = check_split(split)
    if index < 0:
        raise ValueError(f"sample index must be >= 0, got {index}")
    person = sample_person(seed, split, 0, index // config.group_size, config)
    rng = scene_rng(seed, split, 1, index)
    pose = sample_pose(rng, config.pose_names)
    yaw = _yaw(rng)
    truncated = bool(rng.random() < config.p_truncated)
    camera = _camera(rng, config, truncated)
    light = _light(rng)
    background = _background(rng)
    occluders: tuple[OccluderSpec, ...] = ()
    if rng.random() < config.p_occluder:
        occluders = tuple(_occluder(rng) for _ in range(1 + int(rng.random() < 0.3)))
    bystander = None
    if rng.random() < config.p_bystander:
        other = sample_person(seed, split, 0, (index // config.group_size) ^ 1, config)
        side = 1.0 if rng.random() < 0.5 else -1.0
        offset = (side * float(rng.uniform(0.25, 0.7)), float(rng.uniform(-0.3, 1.5)))
        bystander = BystanderSpec(other, sample_pose(rng, config.pose_names), _yaw(rng),
                                  offset)
    noise = float(rng.uniform(0.5, 4.0))
    return Scene(split, index, seed, person, pose, yaw, camera, light, background,
                 occluders, bystander, noise, truncated)
