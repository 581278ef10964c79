"""Write rendered samples in the synthetic data set's file formats, plus their 3D truth.

The 2D files are exactly what ``clothwild.data.load_dataset("synthetic", root, split)``
reads (:data:`clothwild.data.coco.SYNTHETIC_LAYOUT`); every file is written atomically
(:mod:`clothwild.io.atomic`). Per sample ``index`` (``stem = f"{index:08d}"``,
``image_id = index + 1``, ``ann_id = 10 * image_id + k`` for person ``k``, 0 the main
person):

* ``images/{split}/{stem}.jpg`` (or ``.png``): the RGB picture;
* ``parsing/{split}/{image_id}_{ann_id}.png``: full-image LIP ids (8-bit grey), the
  person's own pixels labelled, everything else 0;
* ``densepose/{split}/{ann_id}.npz``: DensePose points of the person, in COCO-DensePose's
  box convention (``dp_x = (x - box_x) / box_w * 255``, likewise ``dp_y``; ``x, y`` pixel
  indices, the loaders' convention), ``dp_I`` (1..24, float32 as in COCO), ``dp_U``,
  ``dp_V``, ``smpl_v_idx`` (**Anny** vertex indices, int32) and ``dp_fg`` (the person's
  silhouette inside the box, uint8). Points are a random subset (fixed per sample) of
  the person's visible pixels (:attr:`WriterConfig.dp_points`);
* ``gt/{split}/{stem}.json``: the 3D ground truth (format ``clothwild.synth/1``):
  camera (intrinsics, ``R``, ``t``), light, and per person the Anny phenotype (gender,
  ``betas`` by name), the pose (Anny local axis-angle per bone, the pose-prior names),
  the translation, the garments (type, parameters by name, latent code, LIP id), hair,
  and the 3D and 2D keypoints; plus the scene description;
* ``gt/{split}/{stem}_meshes.npz``: posed garment meshes, keys ``p{k}_{name}_verts``
  (float32, metres, world frame) and ``p{k}_{name}_faces`` (int32);
* ``fragments/{split}/{stem}.json``: the sample's COCO image entry, annotations and
  genders, and the list of its files. It is written last, so a sample is finished
  exactly when its fragment and the files it lists exist;
  :func:`assemble_annotations` joins the fragments into
  ``annotations/person_keypoints_{split}.json`` and ``gender/{split}.json``.

COCO annotations carry ``bbox`` (the visible silhouette's box, ``[x, y, w, h]``),
``area`` (visible pixels), ``keypoints`` (COCO-17 ``x, y, v``: ``v = 2`` visible,
``1`` inside the image but hidden, ``0`` outside, with ``x = y = 0``) and
``num_keypoints``. A person with fewer than :attr:`WriterConfig.min_area` visible
pixels (a bystander behind the main person) is not annotated.

**Latent codes**: a garment's code is that of clothwild's own cloth model for its
parameters, through the model's semantic controls
(``TrainedClothAssets().controls(g).code(params)``, :mod:`clothwild.cloth.controls`);
with :attr:`WriterConfig.codes` ``None`` they are stored when the shipped model files
are present (``null`` otherwise).
"""

from __future__ import annotations

import io
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from clothwild.io.atomic import atomic_write_bytes, atomic_write_text
from clothwild.synth.charts import LIP
from clothwild.synth.render import COCO_KEYPOINTS, RenderedPerson, RenderedSample
from clothwild.synth.scene import Scene, scene_rng

__all__ = [
    "FORMAT",
    "CodeProvider",
    "WriterConfig",
    "annotation_id",
    "assemble_annotations",
    "fragment_path",
    "image_id",
    "read_fragment",
    "sample_stem",
    "write_sample",
]

FORMAT = "clothwild.synth/1"

#: COCO's person skeleton (1-based keypoint pairs).
COCO_SKELETON = [[16, 14], [14, 12], [17, 15], [15, 13], [12, 13], [6, 12], [7, 13], [6, 7],
                 [6, 8], [7, 9], [8, 10], [9, 11], [2, 3], [1, 2], [1, 3], [2, 4], [3, 5],
                 [4, 6], [5, 7]]


@dataclass(frozen=True)
class WriterConfig:
    """How samples are written.

    Attributes:
        image_format: ``jpg`` or ``png``.
        jpeg_quality: JPEG quality (1..95).
        png_compress_level: zlib level of the PNGs (0..9; 1 is fast and still small).
        dp_points: DensePose points per person (a fixed random subset of its visible
            pixels); ``0`` writes every visible pixel.
        min_area: fewest visible pixels for a person to be annotated.
        codes: store latent codes: ``True`` (the cloth model must be there), ``False``,
            or ``None`` (when available).
        dense_maps: also write the per-pixel maps (``gt/{split}/{stem}_maps.npz``:
            ``instance``, ``parsing``, ``dp_I``, ``dp_U``, ``dp_V``, ``vertex``).
    """

    image_format: Literal["jpg", "png"] = "jpg"
    jpeg_quality: int = 92
    png_compress_level: int = 1
    dp_points: int = 1000
    min_area: int = 64
    codes: bool | None = None
    dense_maps: bool = False

    def __post_init__(self) -> None:
        if self.image_format not in ("jpg", "png"):
            raise ValueError(f"image_format must be 'jpg' or 'png', got {self.image_format!r}")
        if not 1 <= self.jpeg_quality <= 95:
            raise ValueError(f"jpeg_quality must be in 1..95, got {self.jpeg_quality}")
        if not 0 <= self.png_compress_level <= 9:
            raise ValueError(f"png_compress_level must be in 0..9, got {self.png_compress_level}")
        if self.dp_points < 0 or self.min_area < 1:
            raise ValueError(f"dp_points must be >= 0 and min_area >= 1, got "
                             f"{self.dp_points}, {self.min_area}")


def sample_stem(index: int) -> str:
    return f"{index:08d}"


def image_id(index: int) -> int:
    return index + 1


def annotation_id(index: int, person: int) -> int:
    return 10 * image_id(index) + person


def fragment_path(root: Path, split: str, index: int) -> Path:
    return Path(root) / "fragments" / split / f"{sample_stem(index)}.json"


class CodeProvider:
    """Latent codes of garments from their parameters (clothwild's semantic controls).

    Args:
        mode: ``True`` (required), ``False`` (never) or ``None`` (when available).
        folder: a cloth model folder (default: the shipped one).
    """

    def __init__(self, mode: bool | None = None, folder: str | os.PathLike[str] | None = None
                 ) -> None:
        self._assets = None
        self._available: tuple[str, ...] = ()
        if mode is False:
            return
        from clothwild.cloth.trained import TrainedClothAssets

        assets = TrainedClothAssets(folder)
        self._available = assets.available()
        if mode is True and not self._available:
            raise FileNotFoundError(
                f"{assets.folder}: no trained cloth model files ({{garment}}.pt); they are "
                "needed for latent codes (train them with `clothwild train cloth-model`, or "
                "write samples without codes)")
        self._assets = assets

    @property
    def enabled(self) -> tuple[str, ...]:
        """Garment types that get codes."""
        return self._available

    def code(self, garment: str, params: dict[str, float]) -> list[float] | None:
        if self._assets is None or garment not in self._available:
            return None
        z = self._assets.controls(garment).code(params)  # type: ignore[arg-type]
        return [float(x) for x in z.numpy().astype(np.float64)]


# ----------------------------------------------------------------------------- encoding


def _png_bytes(ids: np.ndarray, level: int) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(ids, dtype=np.uint8), mode="L").save(
        buf, format="PNG", compress_level=level)
    return buf.getvalue()


def _image_bytes(rgb: np.ndarray, config: WriterConfig) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    img = Image.fromarray(np.ascontiguousarray(rgb), mode="RGB")
    if config.image_format == "jpg":
        img.save(buf, format="JPEG", quality=config.jpeg_quality)
    else:
        img.save(buf, format="PNG", compress_level=config.png_compress_level)
    return buf.getvalue()


def _npz_bytes(**arrays: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


def _densepose(rendered: RenderedSample, k: int, box: np.ndarray, config: WriterConfig
               ) -> dict[str, np.ndarray]:
    """The DensePose arrays of person ``k`` (see the module docstring)."""
    scene = rendered.scene
    rows, cols = np.nonzero(rendered.instance == k)
    if config.dp_points and len(rows) > config.dp_points:
        rng = scene_rng(scene.seed, scene.split, 4, scene.index * 10 + k)
        pick = np.sort(rng.choice(len(rows), config.dp_points, replace=False))
        rows, cols = rows[pick], cols[pick]
    bx, by, bw, bh = box
    x0, y0, w, h = int(bx), int(by), int(bw), int(bh)
    fg = (rendered.instance[y0:y0 + h, x0:x0 + w] == k).astype(np.uint8)
    return {
        "dp_x": ((cols - bx) / bw * 255.0).astype(np.float32),
        "dp_y": ((rows - by) / bh * 255.0).astype(np.float32),
        "dp_I": rendered.dp_part[rows, cols].astype(np.float32),
        "dp_U": rendered.dp_u[rows, cols].astype(np.float32),
        "dp_V": rendered.dp_v[rows, cols].astype(np.float32),
        "smpl_v_idx": rendered.vertex[rows, cols].astype(np.int32),
        "dp_fg": fg,
    }


def _camera_doc(rendered: RenderedSample) -> dict[str, Any]:
    c = rendered.camera
    return {"kind": c.kind, "width": c.width, "height": c.height, "focal": float(c.focal),
            "principal": [float(x) - 0.5 for x in c.principal],
            "R": c.R.tolist(), "t": c.t.tolist(), "near": float(c.near),
            "pixel_convention": "pixel [i, j] centre at (x, y) = (j, i); a world point p "
                                "maps to x = focal * X / Z + principal[0] with "
                                "(X, Y, Z) = R p + t"}


def _person_doc(p: RenderedPerson, ann_id: int | None, codes: CodeProvider,
                mesh_keys: dict[str, str]) -> dict[str, Any]:
    from clothwild.body.anny import ANNY_SHAPE_NAMES

    spec = p.spec
    garments = []
    for g in spec.garments:
        params = g.param_dict
        names = ["shoes_left", "shoes_right"] if g.garment == "shoes" else [g.garment]
        garments.append({
            "type": g.garment, "params": params, "code": codes.code(g.garment, params),
            "lip": [LIP["left_shoe"], LIP["right_shoe"]] if g.garment == "shoes"
            else LIP[g.garment],
            "meshes": [mesh_keys[n] for n in names if n in mesh_keys],
            "appearance": {"color": list(g.color), "color2": list(g.color2),
                           "pattern": g.pattern, "pattern_scale": g.pattern_scale},
        })
    return {
        "ann_id": ann_id,
        "person_key": spec.key,
        "body_model": "anny",
        "gender": spec.gender,
        "betas": dict(zip(ANNY_SHAPE_NAMES, spec.betas, strict=True)),
        "pose": {"axis_angle": p.rotations.astype(np.float64).round(8).tolist(),
                 "prior": p.pose.name, "yaw": p.yaw},
        "translation": p.translation.tolist(),
        "garments": garments,
        "hair": {"style": spec.hair, "color": list(spec.hair_color),
                 "mesh": mesh_keys.get("hair")},
        "skin": list(spec.skin),
        "keypoints": p.keypoints.round(3).tolist(),
        "keypoints_3d": p.keypoints_3d.round(6).tolist(),
        "box": None if p.box is None else p.box.tolist(),
        "area": p.area,
    }


def _scene_doc(scene: Scene) -> dict[str, Any]:
    return {
        "camera": asdict(scene.camera), "light": asdict(scene.light),
        "background": asdict(scene.background),
        "occluders": [asdict(o) for o in scene.occluders],
        "noise": scene.noise, "truncated": scene.truncated,
        "bystander": None if scene.bystander is None else {
            "offset": list(scene.bystander.offset), "yaw": scene.bystander.yaw},
    }


# ----------------------------------------------------------------------------- writing


def write_sample(root: str | os.PathLike[str], rendered: RenderedSample, codes: CodeProvider,
                 config: WriterConfig = WriterConfig()) -> dict[str, Any]:
    """Write one sample's files (the fragment last) and return the fragment.

    Args:
        root: the data set folder.
        rendered: the rendered sample.
        codes: latent-code provider.
        config: writer settings.

    Returns:
        The fragment (``index``, ``image``, ``annotations``, ``genders``, ``files``).
    """
    root = Path(root)
    scene = rendered.scene
    split, index = scene.split, scene.index
    stem = sample_stem(index)
    iid = image_id(index)
    H, W = rendered.rgb.shape[:2]
    files: list[str] = []

    def put(rel: str, data: bytes) -> None:
        atomic_write_bytes(root / rel, data)
        files.append(rel)

    file_name = f"{stem}.{config.image_format}"
    put(f"images/{split}/{file_name}", _image_bytes(rendered.rgb, config))
    annotations, genders, people_docs = [], {}, []
    meshes: dict[str, np.ndarray] = {}
    for k, person in enumerate(rendered.people):
        mesh_keys = {}
        for name, (v, f) in person.meshes.items():
            key = f"p{k}_{name}"
            meshes[f"{key}_verts"] = v
            meshes[f"{key}_faces"] = f
            mesh_keys[name] = key
        annotated = person.box is not None and person.area >= config.min_area
        aid = annotation_id(index, k) if annotated else None
        people_docs.append(_person_doc(person, aid, codes, mesh_keys))
        if not annotated:
            continue
        box = person.box
        ids = np.where(rendered.instance == k, rendered.parsing, 0).astype(np.uint8)
        put(f"parsing/{split}/{iid}_{aid}.png", _png_bytes(ids, config.png_compress_level))
        put(f"densepose/{split}/{aid}.npz", _npz_bytes(**_densepose(rendered, k, box, config)))
        kp = person.keypoints
        annotations.append({
            "id": aid, "image_id": iid, "category_id": 1, "iscrowd": 0,
            "bbox": [float(x) for x in box], "area": int(person.area),
            "keypoints": [float(x) for x in kp.round(2).reshape(-1)],
            "num_keypoints": int((kp[:, 2] > 0).sum()),
        })
        genders[str(aid)] = person.spec.gender
    if config.dense_maps:
        put(f"gt/{split}/{stem}_maps.npz", _npz_bytes(
            instance=rendered.instance, parsing=rendered.parsing, dp_I=rendered.dp_part,
            dp_U=rendered.dp_u, dp_V=rendered.dp_v, vertex=rendered.vertex))
    put(f"gt/{split}/{stem}_meshes.npz", _npz_bytes(**meshes))
    gt = {"format": FORMAT, "split": split, "index": index, "seed": scene.seed,
          "image": f"images/{split}/{file_name}", "camera": _camera_doc(rendered),
          "meshes": f"gt/{split}/{stem}_meshes.npz", "people": people_docs,
          "scene": _scene_doc(scene)}
    put(f"gt/{split}/{stem}.json", json.dumps(gt, sort_keys=True).encode())
    fragment = {"index": index,
                "image": {"id": iid, "file_name": file_name, "width": W, "height": H},
                "annotations": annotations, "genders": genders, "files": files}
    atomic_write_text(fragment_path(root, split, index), json.dumps(fragment, sort_keys=True))
    return fragment


def read_fragment(root: str | os.PathLike[str], split: str, index: int) -> dict[str, Any] | None:
    """A finished sample's fragment, or ``None`` if the sample is missing or incomplete."""
    root = Path(root)
    path = fragment_path(root, split, index)
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(doc, dict) or doc.get("index") != index:
        return None
    if not all((root / rel).is_file() for rel in doc.get("files", [])):
        return None
    return doc


def assemble_annotations(root: str | os.PathLike[str], split: str, n: int,
                         info: dict[str, Any] | None = None) -> Path:
    """Join the fragments of samples ``0 .. n-1`` into the COCO and gender JSONs.

    Raises:
        ValueError: if a sample is not finished.

    Returns:
        The COCO JSON's path.
    """
    root = Path(root)
    images, annotations, genders = [], [], {}
    for i in range(n):
        frag = read_fragment(root, split, i)
        if frag is None:
            raise ValueError(f"{fragment_path(root, split, i)}: sample {i} is not finished; "
                             "run the generator again to complete it")
        images.append(frag["image"])
        annotations.extend(frag["annotations"])
        genders.update(frag["genders"])
    doc = {"info": {"description": "clothwild synthetic data", "format": FORMAT,
                    **(info or {})},
           "images": images, "annotations": annotations,
           "categories": [{"id": 1, "name": "person", "supercategory": "person",
                           "keypoints": list(COCO_KEYPOINTS), "skeleton": COCO_SKELETON}]}
    out = root / "annotations" / f"person_keypoints_{split}.json"
    atomic_write_text(out, json.dumps(doc, sort_keys=True))
    atomic_write_text(root / "gender" / f"{split}.json", json.dumps(genders, sort_keys=True))
    return out
