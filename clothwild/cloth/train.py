"""Auto-decoder training of clothwild's own cloth decoders (the SMPLicit role, paper Sec. 3).

SMPLicit learns one decoder per garment type from registered 3D garments, with a latent
code per training garment optimised jointly with the network (an *auto-decoder*, as in
DeepSDF). We do the same on the procedural garments of :mod:`clothwild.cloth.garments`,
around Anny bodies of random phenotype and gender, so that:

* the decoder sees a point through its offsets to K body vertices of the garment's
  region (K=500, shoes 100; :mod:`clothwild.cloth.anchors`), taken on *that sample's*
  body, so the field follows body shape as SMPLicit's does;
* the code has SMPLicit's layout (``z_cut`` 6 + ``z_style`` 12; shoes ``z_style`` 4)
  and a Gaussian prior: a ``lambda_z * |z|^2`` term during training, then an exact
  re-parameterisation (:func:`whiten_codes`) folds the codes' mean and spread into the
  first layers so that the training codes have zero mean and unit variance per
  dimension. ``z = 0`` is then the mean garment, and the ClothWild regulariser (codes
  pulled to 0) has its intended meaning.

Target field (a documented deviation from a raw unsigned distance). The release meshes
SMPLicit's fields at iso levels of 0.2-3.6 mm on grids of 8-12 mm: a raw unsigned
distance is almost never that small at a grid point and would mesh with holes. We learn

    f(p) = clamp(udf(p) - t + iso, iso - t, d_max)

(``t`` the shell half-thickness of :data:`SHELL_HALF_THICKNESS`), which is the garment's
exact unsigned distance shifted so that the release's iso level falls at ``t`` from the
surface: the reconstruction pipeline's iso levels and ``d_max`` stay the release's, and
marching cubes sees a closed shell ``2t`` thick around the garment, as with SMPLicit.

Training runs on the CPU through the exact collapse of the first layer
(``fc0_query`` on ``p - v_k`` is affine in ``p``), batched over garments.
"""

from __future__ import annotations

import copy
import io
import json
import logging
import math
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import Tensor

from clothwild.body.model import BodyModel, BodyShape
from clothwild.cloth.config import garment_config
from clothwild.cloth.decoder import ClothDecoder, DecoderWidths
from clothwild.cloth.garments import (
    GARMENT_PARAMETERS,
    GarmentMesh,
    garment_library_box,
    make_garment,
    sample_params,
)
from clothwild.errors import AssetError
from clothwild.names import Garment, check_garment

logger = logging.getLogger(__name__)

#: Half-thickness ``t`` of the shell the decoders learn (metres), see the module docstring.
SHELL_HALF_THICKNESS: dict[Garment, float] = {
    "uppercloth": 0.006, "coat": 0.006, "pants": 0.006, "skirts": 0.006, "shoes": 0.0025,
}

#: Narrow widths, chosen by measurement (``clothwild bench cloth-model --compare-widths``
#: and the model card): about 5x cheaper per point than the official network.
NARROW_WIDTHS = DecoderWidths(cloth=64, query=(64, 128), trunk=(128, 128, 128, 64))


def shell_target(udf: np.ndarray, garment: str) -> np.ndarray:
    """The decoders' target field from an exact unsigned distance (module docstring)."""
    cfg = garment_config(garment)
    t = SHELL_HALF_THICKNESS[check_garment(garment)]
    return np.clip(udf - t + cfg.iso, cfg.iso - t, cfg.d_max)


def sample_body_shape(rng: np.random.Generator) -> BodyShape:
    """A random adult Anny phenotype: male or female, age 0.6-1, muscle, weight, height
    and proportions drawn in the middle 60-70% of their ranges."""
    gender = "male" if rng.random() < 0.5 else "female"
    lo = np.array([0.6, 0.2, 0.15, 0.15, 0.3])
    hi = np.array([1.0, 0.8, 0.85, 0.75, 0.7])
    betas = lo + rng.random(5) * (hi - lo)
    return BodyShape(gender, tuple(float(round(b, 4)) for b in betas))


# ----------------------------------------------------------------------------- data


@dataclass
class GarmentSet:
    """Distance samples of many garments of one type, ready for training.

    Attributes:
        garment: garment type.
        points: ``(G, S, 3)`` float32 sample points (canonical frame).
        targets: ``(G, S)`` float32 :func:`shell_target` values.
        anchors: ``(G, K, 3)`` float32 anchor positions on each garment's body.
        params: ``(G, P)`` float64 garment parameters.
        shapes: the ``G`` bodies.
        anchor_index: ``(K,)`` the body vertices ``anchors`` are taken at (``None`` in
            data files written before it was stored). A decoder must be decoded with the
            index its training data used, so :func:`train_cloth_model` takes it from here.
    """

    garment: Garment
    points: Tensor
    targets: Tensor
    anchors: Tensor
    params: np.ndarray
    shapes: list[BodyShape]
    anchor_index: np.ndarray | None = None
    settings: dict[str, Any] | None = None

    def __len__(self) -> int:
        return self.points.shape[0]

    def save(self, path: Path) -> None:
        from clothwild.io.atomic import atomic_write_bytes

        buf = io.BytesIO()
        doc = {"garment": self.garment, "points": self.points, "targets": self.targets,
               "anchors": self.anchors, "params": torch.from_numpy(self.params),
               "shapes": [[s.gender, list(s.betas)] for s in self.shapes]}
        if self.anchor_index is not None:
            doc["anchor_index"] = torch.from_numpy(np.asarray(self.anchor_index, np.int64))
        if self.settings is not None:
            doc["settings"] = json.dumps(self.settings, sort_keys=True)
        torch.save(doc, buf)
        atomic_write_bytes(path, buf.getvalue())

    @classmethod
    def concat(cls, first: GarmentSet, second: GarmentSet) -> GarmentSet:
        """The garments of ``first`` then ``second`` (same type and sample count)."""
        if first.garment != second.garment or first.points.shape[1:] != second.points.shape[1:]:
            raise ValueError(f"cannot join a {first.garment} set of {tuple(first.points.shape)}"
                             f" with a {second.garment} set of {tuple(second.points.shape)}")
        a, b = first.anchor_index, second.anchor_index
        if a is not None and b is not None and not np.array_equal(a, b):
            raise ValueError("cannot join garment sets whose anchors are different vertices")
        return cls(first.garment, torch.cat([first.points, second.points]),
                   torch.cat([first.targets, second.targets]),
                   torch.cat([first.anchors, second.anchors]),
                   np.concatenate([first.params, second.params]),
                   [*first.shapes, *second.shapes], a if a is not None else b)

    def check_made_with(self, path: Path, garment: str, n_garments: int,
                        samples_per_garment: int, seed: int,
                        ranges: Mapping[str, tuple[float, float]] | None = None) -> None:
        """Raise ``ValueError`` naming ``path`` unless this set is what
        :func:`build_garment_set` makes of these settings (a file written before the
        settings were stored: its garment type, count and samples per garment)."""
        want = data_settings(n_garments, samples_per_garment, seed, ranges)
        have = self.settings
        if have is None:  # older files: what their arrays show
            have = {**want, "n_garments": len(self),
                    "samples_per_garment": int(self.points.shape[1])}
        diff = [f"{k} {have.get(k)!r} (asked for {want[k]!r})" for k in want
                if have.get(k) != want[k]]
        if self.garment != garment:
            diff.insert(0, f"garment {self.garment!r} (asked for {garment!r})")
        if diff:
            raise ValueError(f"{path}: training data made with other settings: "
                             f"{'; '.join(diff)}; remove it to make it again")

    @classmethod
    def load(cls, path: Path) -> GarmentSet:
        """A set :meth:`save` wrote (``AssetError`` naming the file if it is not one)."""
        from clothwild.io.safe_torch import load_tensor_file

        doc = load_tensor_file(path, "garment data file (clothwild train cloth-model)")
        try:
            index, settings = doc.get("anchor_index"), doc.get("settings")
            return cls(doc["garment"], doc["points"], doc["targets"], doc["anchors"],
                       doc["params"].numpy(),
                       [BodyShape(g, tuple(b)) for g, b in doc["shapes"]],
                       None if index is None else index.numpy(),
                       None if settings is None else dict(json.loads(settings)))
        except (AttributeError, KeyError, TypeError, ValueError) as err:
            raise AssetError(f"{path}: not a garment data file of clothwild train "
                             f"cloth-model ({type(err).__name__}: {err}); remove it to "
                             "make it again") from err


def garment_samples(
    garment_mesh: GarmentMesh, body_points: np.ndarray, b_min: np.ndarray, b_max: np.ndarray,
    n: int, rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray]:
    """Sample points and targets of one garment.

    Half near the garment (surface points plus Gaussian noise of 2, 6 and 25 mm; shoes 1,
    2 and 5 mm), a quarter near the body's skin in the garment box (noise 1 and 3 cm;
    shoes 3 and 10 mm: this is where a decoder must learn *not* to put cloth, e.g. no
    sleeve on a sleeveless top) and a quarter uniform in the box.

    Args:
        garment_mesh: the garment.
        body_points: ``(M, 3)`` the canonical body's surface vertices.
        b_min, b_max: the garment's box.
        n: number of samples.

    Returns:
        ``(points (n, 3) float32, targets (n,) float32)``.
    """
    from clothwild.ops.mesh_distance import sample_surface

    g = garment_mesh.garment
    n_near, n_body = n // 2, n // 4
    surf, _ = sample_surface(garment_mesh.verts, garment_mesh.faces, n_near, rng)
    scales = np.array([0.001, 0.002, 0.005] if g == "shoes" else [0.002, 0.006, 0.025])
    near = surf + rng.normal(size=(n_near, 3)) * rng.choice(scales, size=(n_near, 1))
    in_box = body_points[np.all((body_points >= b_min) & (body_points <= b_max), axis=1)]
    if len(in_box) == 0:
        in_box = body_points
    b_scales = np.array([0.003, 0.01] if g == "shoes" else [0.01, 0.03])
    skin = in_box[rng.integers(0, len(in_box), n_body)]
    skin = skin + rng.normal(size=(n_body, 3)) * rng.choice(b_scales, size=(n_body, 1))
    uni = b_min + rng.random((n - n_near - n_body, 3)) * (b_max - b_min)
    pts = np.concatenate([near, skin, uni])[rng.permutation(n)]  # any prefix is a fair subset
    target = shell_target(garment_mesh.distance(pts), g)
    return pts.astype(np.float32), target.astype(np.float32)


def build_garment_set(
    model: BodyModel, garment: str, n_garments: int, samples_per_garment: int, seed: int,
    anchor_index: np.ndarray, progress: Callable[[int], None] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
) -> GarmentSet:
    """Generate ``n_garments`` random garments (random body, random parameters) with
    their distance samples. Deterministic for a ``seed``; different seeds give disjoint
    draws of bodies and parameters (the held-out sets use their own seeds). ``ranges``
    overrides parameter ranges (:func:`clothwild.cloth.garments.sample_params`)."""
    g = check_garment(garment)
    cfg = garment_config(g)
    rng = np.random.default_rng(seed)
    idx = torch.as_tensor(anchor_index, dtype=torch.long)
    pts, tgt, anc, params, shapes = [], [], [], [], []
    for i in range(n_garments):
        shape = sample_body_shape(rng)
        body = model.canonical(shape, cfg.canonical_pose)
        p = sample_params(g, rng, ranges)
        gm = make_garment(model, body, g, p)
        b_min, b_max = garment_library_box(g, body)
        skin = body.verts.detach().double().numpy()[body.surface_index]
        x, y = garment_samples(gm, skin, b_min, b_max, samples_per_garment, rng)
        pts.append(torch.from_numpy(x))
        tgt.append(torch.from_numpy(y))
        anc.append(body.verts[idx].float())
        params.append(p)
        shapes.append(shape)
        if progress is not None:
            progress(i + 1)
    return GarmentSet(g, torch.stack(pts), torch.stack(tgt), torch.stack(anc),
                      np.stack(params), shapes, np.asarray(anchor_index, np.int64).copy(),
                      data_settings(n_garments, samples_per_garment, seed, ranges))


def data_settings(n_garments: int, samples_per_garment: int, seed: int,
                  ranges: Mapping[str, tuple[float, float]] | None = None) -> dict[str, Any]:
    """The settings a :class:`GarmentSet` is made of (stored with it, JSON-ready)."""
    return {"n_garments": int(n_garments), "samples_per_garment": int(samples_per_garment),
            "seed": int(seed),
            "ranges": None if not ranges else [[k, float(lo), float(hi)]
                                               for k, (lo, hi) in sorted(ranges.items())]}


# ----------------------------------------------------------------------------- network


@contextmanager
def frozen_weights(*modules: torch.nn.Module) -> Iterator[None]:
    """Within the block no parameter of ``modules`` asks for gradients (a code fit moves
    only the codes); afterwards each asks for them as it did before, also on an error."""
    flags = [(p, p.requires_grad) for m in modules for p in m.parameters()]
    try:
        for p, _ in flags:
            p.requires_grad_(False)
        yield
    finally:
        for p, flag in flags:
            p.requires_grad_(flag)


def query_features(decoder: ClothDecoder, points: Tensor, anchors: Tensor) -> Tensor:
    """The query branch of the decoder (``fc0_query`` collapsed, then ``fc1_query``).

    It sees only the points and the anchors, not the codes: a code fit
    (:mod:`clothwild.eval.fits`) computes it once and runs :func:`code_forward` per step.

    Args:
        points: ``(G, N, 3)``; anchors ``(G, K, 3)``.

    Returns:
        ``(G, N, q1)`` point features.
    """
    K = decoder.num_anchors
    W = decoder.fc0_query.effective_weight().reshape(-1, K, 3)
    A = W.sum(1)  # (q0, 3)
    c = decoder.fc0_query.bias - torch.einsum("okc,gkc->go", W, anchors)  # (G, q0)
    x = torch.relu(points @ A.T + c[:, None])
    G, N = points.shape[:2]
    return torch.relu(decoder.fc1_query(x.reshape(-1, x.shape[-1]))).reshape(G, N, -1)


def code_forward(decoder: ClothDecoder, features: Tensor, z_cut: Tensor,
                 z_style: Tensor) -> Tensor:
    """The rest of the decoder on :func:`query_features`: the style branch and the ``z_cut``
    columns of ``fc0`` become a per-garment bias, then the trunk.

    Args:
        features: ``(G, N, q1)``; z_cut ``(G, n_cut)``; z_style ``(G, n_style)``.

    Returns:
        ``(G, N)`` field values.
    """
    style = torch.relu(decoder.fc1_cloth(torch.relu(decoder.fc0_cloth(z_style))))  # (G, C)
    w0 = decoder.fc0.effective_weight()
    cw, q1 = decoder.widths.cloth, decoder.widths.query[1]
    bias0 = decoder.fc0.bias + style @ w0[:, :cw].T + z_cut @ w0[:, cw + q1:].T  # (G, t0)
    G, N = features.shape[:2]
    x = features.reshape(G * N, -1) @ w0[:, cw:cw + q1].T
    x = torch.relu(x.reshape(G, N, -1) + bias0[:, None]).reshape(G * N, -1)
    for layer in (decoder.fc1, decoder.fc2, decoder.fc3):
        x = torch.relu(layer(x))
    return decoder.fc4(x)[:, 0].reshape(G, N)


def batched_forward(
    decoder: ClothDecoder, points: Tensor, anchors: Tensor, z_cut: Tensor, z_style: Tensor
) -> Tensor:
    """Differentiable decoder forward for ``G`` garments at once, first layer collapsed.

    Equal to ``decoder(z_cut, z_style, encode_offsets(points, anchors))`` up to rounding
    (tested), at the cost of the folded network: ``fc0_query`` on ``p - v_k`` becomes
    ``(sum_k W_k) p + (b - sum_k W_k v_k)`` per garment, and the style and ``z_cut``
    parts of ``fc0`` become a per-garment bias (:func:`query_features`, then
    :func:`code_forward`).

    Args:
        points: ``(G, N, 3)``; anchors ``(G, K, 3)``; z_cut ``(G, n_cut)``;
            z_style ``(G, n_style)``.

    Returns:
        ``(G, N)`` field values.
    """
    return code_forward(decoder, query_features(decoder, points, anchors), z_cut, z_style)


# ----------------------------------------------------------------------------- training


@dataclass(frozen=True)
class ExtensionConfig:
    """A second training stage that widens a trained decoder's garment distribution.

    The first stage's garments and codes stay (codes frozen, still in the loss), so the
    decoder keeps what it represented and the whitening of its codes (which ClothNet's
    code heads are trained in) is unchanged; ``n_garments`` new garments, with the
    parameters in ``ranges`` drawn from those ranges (others from the usual ones), get
    codes of their own, initialised at the code of the nearest first-stage garment in
    parameter space. The decoder trains on all garments at ``lr``, the new codes at
    ``lr_latent``, the parameter map ``E`` on all of them (cosine decay, as in stage 1).

    Why: the coat's training distribution has sleeves of 0.4-1 (coats mostly have long
    sleeves), and the first stage's latent space has no short-sleeved coat at all, so the
    sleeve control could not give one. The extension adds vests and short-sleeved
    coats to the shipped decoder without retraining ClothNet against a new latent space.

    Attributes:
        ranges: ``((name, lo, hi), ...)`` parameter ranges of the new garments.
        n_garments: new garments (each on its own random body).
        steps: optimisation steps of the stage.
        lr, lr_latent: learning rates of the decoder (and ``E``) and of the new codes.
        seed_offset: the new garments are drawn with ``seed + seed_offset``.
    """

    ranges: tuple[tuple[str, float, float], ...]
    n_garments: int = 96
    steps: int = 2500
    lr: float = 3e-4
    lr_latent: float = 3e-3
    seed_offset: int = 104_729

    def range_map(self) -> dict[str, tuple[float, float]]:
        return {name: (float(lo), float(hi)) for name, lo, hi in self.ranges}


def extension_share(n: int, train_config: Mapping) -> int:
    """How many of ``n`` garments drawn like a decoder's training garments come from its
    extension's ranges (``train_config``: :meth:`TrainConfig.to_dict`): the extension's
    share of the training garments, 0 without one."""
    ext = train_config.get("extension")
    if not ext:
        return 0
    share = ext["n_garments"] / (ext["n_garments"] + train_config["n_garments"])
    return min(n - 1, round(n * share))


#: The extension stage of each garment type's default training (:func:`default_train_config`).
DEFAULT_EXTENSIONS: dict[Garment, ExtensionConfig] = {
    "coat": ExtensionConfig(ranges=(("sleeve_length", 0.0, 0.4),)),
}


@dataclass(frozen=True)
class TrainConfig:
    """Settings of :func:`train_decoder` (defaults: what the shipped model used).

    Attributes:
        garment: garment type.
        widths: decoder widths (:data:`NARROW_WIDTHS` or the official ``DecoderWidths()``).
        n_garments: training garments (each on its own random body).
        samples_per_garment: distance samples stored per garment.
        steps: optimisation steps.
        garments_per_step: garments in a batch.
        points_per_garment: points per garment in a batch.
        lr: Adam learning rate of the decoder (latents: ``lr_latent``), cosine decay.
        lambda_z: weight of the Gaussian prior ``mean |z|^2``.
        lambda_param: weight of ``mean |z - E(params)|^2``, with ``E`` a small MLP from
            the garment's parameters to its code learnt jointly: it organises the latent
            space by the garment parameters, which the semantic controls need
            (:mod:`clothwild.cloth.controls`). 0 gives a plain auto-decoder.
        seed: seed of everything (data, init, batches).
        extension: an optional second stage (:class:`ExtensionConfig`).
    """

    garment: Garment = "uppercloth"
    widths: DecoderWidths = NARROW_WIDTHS
    n_garments: int = 256
    samples_per_garment: int = 12_288
    steps: int = 5000
    garments_per_step: int = 8
    points_per_garment: int = 2048
    lr: float = 1e-3
    lr_latent: float = 3e-3
    lambda_z: float = 1e-3
    lambda_param: float = 1e-2
    seed: int = 0
    extension: ExtensionConfig | None = None

    def __post_init__(self) -> None:
        check_garment(self.garment)
        for name in ("n_garments", "samples_per_garment", "steps", "garments_per_step",
                     "points_per_garment"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"TrainConfig.{name}: expected a positive integer, got {v!r}")
        if self.n_garments < 2:  # the codes' spread (normalise_codes) needs two
            raise ValueError(f"TrainConfig.n_garments: expected at least 2 garments, got "
                             f"{self.n_garments}")
        for name in ("lr", "lr_latent"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise ValueError(f"TrainConfig.{name}: expected a finite number > 0, got {v!r}")
        for name in ("lambda_z", "lambda_param"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v >= 0):
                raise ValueError(f"TrainConfig.{name}: expected a finite number >= 0, "
                                 f"got {v!r}")

    def to_dict(self) -> dict:
        """JSON-ready settings; ``extension`` only when there is one (so the files of
        single-stage runs read as before)."""
        d = asdict(self)
        d["widths"] = {"cloth": self.widths.cloth, "query": list(self.widths.query),
                       "trunk": list(self.widths.trunk)}
        if self.extension is None:
            del d["extension"]
        else:
            d["extension"]["ranges"] = [list(r) for r in self.extension.ranges]
        return d

    def with_budget(self, steps: int | None = None, n_garments: int | None = None
                    ) -> TrainConfig:
        """These settings with ``steps`` optimisation steps and ``n_garments`` training
        garments (``None``: unchanged); an extension stage is scaled in the same
        proportion (at least one step and one garment), so that a shorter or smaller run
        is so in both stages (``clothwild train cloth-model --steps / --n-garments``)."""
        steps, n = steps or self.steps, n_garments or self.n_garments
        ext = self.extension
        if ext is not None:
            ext = replace(ext, steps=max(1, round(ext.steps * steps / self.steps)),
                          n_garments=max(1, round(ext.n_garments * n / self.n_garments)))
        return replace(self, steps=steps, n_garments=n, extension=ext)

    def first_stage(self) -> TrainConfig:
        return replace(self, extension=None)

    def extension_stage(self) -> TrainConfig:
        """The settings :func:`train_decoder` runs the extension with."""
        ext = self.extension
        if ext is None:
            raise ValueError("this training config has no extension stage")
        return replace(self, extension=None, n_garments=self.n_garments + ext.n_garments,
                       steps=ext.steps, lr=ext.lr, lr_latent=ext.lr_latent,
                       seed=self.seed + ext.seed_offset)


def default_train_config(garment: str, **overrides) -> TrainConfig:
    """The settings the shipped decoder of ``garment`` was trained with (plus overrides)."""
    g = check_garment(garment)
    return replace(TrainConfig(garment=g, extension=DEFAULT_EXTENSIONS.get(g)), **overrides)


def cloth_train_config(garment: str, *, widths: str = "narrow", seed: int = 0,
                       steps: int | None = None, n_garments: int | None = None,
                       extension: bool = True, lambda_z: float | None = None) -> TrainConfig:
    """``clothwild train cloth-model``'s settings for one garment: the shipped decoder's
    (:func:`default_train_config`) at ``widths`` (``narrow``, the shipped ones, or
    ``official``, SMPLicit's), without the extension stage (the coat's short sleeves)
    unless ``extension``, with ``steps`` / ``n_garments`` overriding the budget (the
    extension stage's in proportion) and ``lambda_z`` the codes' prior weight."""
    if widths not in ("narrow", "official"):
        raise ValueError(f"widths: expected 'narrow' or 'official', got {widths!r}")
    c = default_train_config(garment, widths=NARROW_WIDTHS if widths == "narrow"
                             else DecoderWidths(), seed=seed)
    if not extension:
        c = c.first_stage()
    c = c.with_budget(steps, n_garments)
    return c if lambda_z is None else replace(c, lambda_z=lambda_z)


def widths_from_dict(d: dict) -> DecoderWidths:
    return DecoderWidths(int(d["cloth"]), tuple(d["query"]), tuple(d["trunk"]))


@dataclass
class TrainState:
    """What a training run produces (and what its checkpoint holds)."""

    decoder: ClothDecoder
    codes: Tensor
    encoder: torch.nn.Module
    step: int = 0
    history: list[dict] = field(default_factory=list)


def _new_state(config: TrainConfig, n: int) -> TrainState:
    cfg = garment_config(config.garment)
    torch.manual_seed(config.seed)
    dec = ClothDecoder(cfg.n_z_cut, cfg.n_z_style, cfg.num_anchors, config.widths)
    dim = cfg.n_z_cut + cfg.n_z_style
    codes = torch.randn(n, dim) * 0.01
    from clothwild.cloth.controls import param_encoder

    n_params = len(GARMENT_PARAMETERS[config.garment])
    return TrainState(dec, codes, param_encoder(n_params, dim))


def _extended_state(init: TrainState, data: GarmentSet) -> TrainState:
    """``init`` grown to ``data``'s garments: codes of the new ones copied from the
    nearest (Euclidean, in parameter space) of the first ``len(init.codes)``."""
    n_old = len(init.codes)
    if len(data) <= n_old:
        raise ValueError(f"an extension needs more garments than the {n_old} trained ones, "
                         f"got {len(data)}")
    old, new = data.params[:n_old], data.params[n_old:]
    nearest = ((new[:, None] - old[None]) ** 2).sum(-1).argmin(1)
    codes = torch.cat([init.codes, init.codes[torch.from_numpy(nearest)]])
    return TrainState(copy.deepcopy(init.decoder).train(), codes, copy.deepcopy(init.encoder))


def train_decoder(
    data: GarmentSet,
    config: TrainConfig,
    checkpoint: Path | None = None,
    checkpoint_every: int = 250,
    on_step: Callable[[int, float], None] | None = None,
    init: TrainState | None = None,
) -> TrainState:
    """Jointly optimise a decoder and one code per training garment (auto-decoder).

    Loss: L1 between the decoder and the target field on random points of random
    garments, plus ``lambda_z * mean |z|^2``. Resumable: with ``checkpoint``, the run
    continues from the file if it exists and writes it (atomically) every
    ``checkpoint_every`` steps and at the end. One stage: a config with an
    ``extension`` is refused (:func:`train_cloth_model` runs both).

    Args:
        init: continue from this state (the extension stage, :class:`ExtensionConfig`):
            its codes belong to the first ``len(init.codes)`` garments of ``data`` and
            stay frozen; each further garment starts from the code of the nearest of
            them in parameter space.

    Returns:
        The final :class:`TrainState` (decoder in eval mode).
    """
    if config.extension is not None:
        raise ValueError("train_decoder runs one stage; pass config.first_stage() or "
                         "config.extension_stage()")
    cfg = garment_config(data.garment)
    n_cut = cfg.n_z_cut
    state = _new_state(config, len(data)) if init is None else _extended_state(init, data)
    n_frozen = 0 if init is None else len(init.codes)
    opt_state = None
    earlier_s = 0.0  # the optimisation seconds of the runs this one resumes
    if checkpoint is not None and checkpoint.exists():
        from clothwild.io.safe_torch import load_tensor_file

        doc = load_tensor_file(checkpoint, "cloth-model training checkpoint")
        keys = ("config", "decoder", "codes", "encoder", "step", "history", "optimizer")
        if not isinstance(doc, dict) or any(k not in doc for k in keys):
            raise AssetError(f"{checkpoint}: not a cloth-model training checkpoint (expected "
                             f"the keys {', '.join(keys)}); remove it to start afresh")
        if doc["config"] != json.loads(json.dumps(config.to_dict())):
            raise ValueError(f"{checkpoint} was written by a different training config")
        state.decoder.load_state_dict_checked(doc["decoder"], source=str(checkpoint))
        state.codes = doc["codes"]
        state.encoder.load_state_dict(doc["encoder"])
        state.step, state.history = int(doc["step"]), list(doc["history"])
        # checkpoints before it was saved: the last history entry's (to 50 steps)
        earlier_s = float(doc.get("elapsed_s", state.history[-1]["elapsed_s"]
                                  if state.history else 0.0))
        opt_state = doc["optimizer"]
        logger.info("resuming %s from step %d", checkpoint, state.step)
    codes = torch.nn.Parameter(state.codes.clone())
    opt = torch.optim.Adam([
        {"params": list(state.decoder.parameters()), "lr": config.lr},
        {"params": [codes], "lr": config.lr_latent},
        {"params": list(state.encoder.parameters()), "lr": config.lr},
    ])
    base = [config.lr, config.lr_latent, config.lr]
    params_t = torch.from_numpy(data.params).float()
    if opt_state is not None:
        opt.load_state_dict(opt_state)
    G, S = data.points.shape[:2]
    B = min(config.garments_per_step, G)
    dec = state.decoder.train()

    def save() -> None:
        if checkpoint is None:
            return
        from clothwild.io.atomic import atomic_write_bytes

        buf = io.BytesIO()
        torch.save({"config": config.to_dict(), "decoder": dec.state_dict(),
                    "codes": codes.detach().clone(), "encoder": state.encoder.state_dict(),
                    "step": state.step, "elapsed_s": elapsed(),
                    "history": state.history, "optimizer": opt.state_dict()}, buf)
        atomic_write_bytes(checkpoint, buf.getvalue())

    t0 = time.perf_counter()

    def elapsed() -> float:  # over every run of this training, resumed ones included
        return round(earlier_s + time.perf_counter() - t0, 2)

    while state.step < config.steps:
        step = state.step
        # Batches depend only on (seed, step): a resumed run sees the same ones.
        gen = torch.Generator().manual_seed(config.seed * 1_000_003 + step)
        gi = torch.randperm(G, generator=gen)[:B]
        pi = torch.randint(0, S, (B, config.points_per_garment), generator=gen)
        pts = torch.gather(data.points[gi], 1, pi[..., None].expand(-1, -1, 3))
        tgt = torch.gather(data.targets[gi], 1, pi)
        z = codes[gi]
        pred = batched_forward(dec, pts, data.anchors[gi], z[:, :n_cut], z[:, n_cut:])
        l1 = (pred - tgt).abs().mean()
        loss = l1 + config.lambda_z * (z ** 2).sum(1).mean()
        if config.lambda_param > 0:
            enc = state.encoder(params_t[gi])
            loss = loss + config.lambda_param * ((z - enc) ** 2).sum(1).mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        if n_frozen:
            codes.grad[:n_frozen] = 0  # Adam then never moves them (zero moments)
        scale = 0.5 * (1 + math.cos(math.pi * step / config.steps))
        for group, lr in zip(opt.param_groups, base, strict=True):
            group["lr"] = lr * (0.02 + 0.98 * scale)
        opt.step()
        state.step = step + 1
        if step % 50 == 0 or state.step == config.steps:
            state.history.append({"step": state.step, "l1_mm": 1000 * l1.item(),
                                  "z_rms": float(codes.detach().pow(2).mean().sqrt()),
                                  "elapsed_s": elapsed()})
            logger.info("%s step %d/%d L1 %.3f mm", data.garment, state.step, config.steps,
                        1000 * l1.item())
        if on_step is not None:
            on_step(state.step, 1000 * l1.item())
        if state.step % checkpoint_every == 0:
            save()
    save()
    state.codes = codes.detach().clone()
    state.decoder = dec.eval()
    return state


# ----------------------------------------------------------------------------- latents


@torch.no_grad()
def whiten_codes(decoder: ClothDecoder, codes: Tensor, reference: Tensor | None = None,
                 ) -> tuple[ClothDecoder, Tensor, Tensor, Tensor]:
    """Re-parameterise a decoder so that ``codes`` (or, if given, ``reference``: the
    first stage's codes of an extended decoder) have zero mean and unit variance.

    With ``z = mu + sigma * u``, ``fc0_cloth(z_style) = (W diag sigma) u + (W mu + b)``
    and the ``z_cut`` columns of ``fc0`` likewise: the new decoder on ``u`` equals the old
    one on ``z`` exactly (up to rounding, tested). Weight norm is kept (``g = |v|`` per
    row).

    Returns:
        ``(decoder', u, mu, sigma)`` with ``u = (codes - mu) / sigma``.
    """
    cfg_cut = decoder.n_z_cut
    ref = codes if reference is None else reference
    mu = ref.mean(0)
    sigma = ref.std(0).clamp_min(1e-6)
    new = ClothDecoder(decoder.n_z_cut, decoder.n_z_style, decoder.num_anchors, decoder.widths)
    new.load_state_dict(decoder.state_dict())

    def set_layer(layer, weight: Tensor, bias: Tensor) -> None:
        shape = layer.weight_v.shape
        v = weight.reshape(shape)
        layer.weight_v.copy_(v)
        norm = v.flatten(1).norm(dim=1)
        layer.weight_g.copy_(norm.reshape(layer.weight_g.shape))
        layer.bias.copy_(bias)

    mu_c, mu_s = mu[:cfg_cut], mu[cfg_cut:]
    sg_c, sg_s = sigma[:cfg_cut], sigma[cfg_cut:]
    w = decoder.fc0_cloth.effective_weight()
    set_layer(new.fc0_cloth, w * sg_s[None], decoder.fc0_cloth.bias + w @ mu_s)
    if cfg_cut:
        w0 = decoder.fc0.effective_weight().clone()
        cw, q1 = decoder.widths.cloth, decoder.widths.query[1]
        b0 = decoder.fc0.bias + w0[:, cw + q1:] @ mu_c
        w0[:, cw + q1:] = w0[:, cw + q1:] * sg_c[None]
        set_layer(new.fc0, w0, b0)
    return new.eval(), (codes - mu) / sigma, mu, sigma


def fit_code(
    decoder: ClothDecoder, points: Tensor, targets: Tensor, anchors: Tensor, steps: int = 300,
    lr: float = 0.03, lambda_z: float = 1e-3, n_starts: int = 1, seed: int = 0,
    candidates: Tensor | None = None,
) -> Tensor:
    """Fit a latent code to one garment's distance samples with the decoder frozen.

    The SMPLicit-style test-time optimisation (L1 + Gaussian prior). Starts: ``z = 0``,
    ``n_starts - 1`` random codes, and, if given, the best of ``candidates`` (``(C, D)``
    codes, e.g. the semantic controls' codes on a grid of garment parameters: the fit is
    local, and a short skirt is not reached from the mean's knee length). The best final
    loss wins.

    Args:
        points: ``(N, 3)``; targets ``(N,)``; anchors ``(K, 3)``.

    Returns:
        ``(n_cut + n_style,)`` code.
    """
    for name, value in (("steps", steps), ("n_starts", n_starts)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    n_cut = decoder.n_z_cut
    dim = n_cut + decoder.n_z_style
    gen = torch.Generator().manual_seed(seed)
    starts = torch.cat([torch.zeros(1, dim), torch.randn(n_starts - 1, dim, generator=gen)])
    if candidates is not None and len(candidates):
        sub = min(len(points), 2048)
        with torch.no_grad():
            C = candidates.float()
            pred = batched_forward(decoder, points[None, :sub].expand(len(C), -1, -1),
                                   anchors[None].expand(len(C), -1, -1), C[:, :n_cut],
                                   C[:, n_cut:])
            err = (pred - targets[None, :sub]).abs().mean(1) + lambda_z * (C ** 2).sum(1)
        starts = torch.cat([starts, C[int(err.argmin())][None]])
    for p in decoder.parameters():
        p.requires_grad_(False)
    z = torch.nn.Parameter(starts.clone())
    opt = torch.optim.Adam([z], lr=lr)
    P = points[None].expand(len(starts), -1, -1)
    A = anchors[None].expand(len(starts), -1, -1)
    try:
        for i in range(steps):
            for group in opt.param_groups:
                group["lr"] = lr * (0.1 + 0.9 * 0.5 * (1 + math.cos(math.pi * i / steps)))
            pred = batched_forward(decoder, P, A, z[:, :n_cut], z[:, n_cut:])
            per = (pred - targets[None]).abs().mean(1) + lambda_z * (z ** 2).sum(1)
            opt.zero_grad(set_to_none=True)
            per.sum().backward()
            opt.step()
    finally:
        for p in decoder.parameters():
            p.requires_grad_(True)
    return z.detach()[int(per.detach().argmin())]


# ----------------------------------------------------------------------------- pipeline


def measure_trained_lipschitz(
    decoder: ClothDecoder, data: GarmentSet, codes: Tensor, n_garments: int = 8,
    n_points: int = 8192, headroom: float = 1.25, quantile: float = 0.999,
) -> float:
    """Empirical Lipschitz bound of a trained decoder: the ``quantile`` of the field's
    gradient norm at training samples of ``n_garments`` garments with their codes, times
    ``headroom`` (the narrow band prunes with it and repairs rare excesses)."""
    n_cut = decoder.n_z_cut
    G = min(n_garments, len(data))
    pts = data.points[:G, :n_points].clone().requires_grad_(True)
    out = batched_forward(decoder, pts, data.anchors[:G], codes[:G, :n_cut], codes[:G, n_cut:])
    (grad,) = torch.autograd.grad(out.sum(), pts)
    return float(torch.quantile(grad.norm(dim=-1).flatten(), quantile)) * headroom


def train_cloth_model(
    model: BodyModel,
    out_dir: Path,
    garments: tuple[str, ...],
    configs: dict[str, TrainConfig] | None = None,
    progress: bool = True,
) -> dict[str, dict]:
    """Train (or resume) the cloth model and write it as a model folder.

    For each garment: generate its training set (cached as ``data-{g}.pt``), train the
    decoder and codes (checkpoint ``ckpt-{g}.pt``, resumable), whiten the codes, fit the
    inverse controls, measure the Lipschitz bound, and write ``{g}.pt`` and
    ``checksums.json`` (:mod:`clothwild.cloth.trained`). A garment whose ``{g}.pt`` is
    already there is skipped. A log of every run goes to ``train.log`` (JSON lines).
    Cached data made with other settings than ``configs`` asks for is refused
    (``ValueError`` naming the file), as is a checkpoint of another config.

    Returns:
        garment -> summary (final L1, steps, seconds) of the garments trained (not of those
        skipped).
    """
    from clothwild.cloth.controls import SemanticControls, fit_inverse
    from clothwild.cloth.trained import garment_file_bytes, write_checksums
    from clothwild.io.atomic import atomic_write_bytes

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    log = out_dir / "train.log"
    summary: dict[str, dict] = {}
    for g in garments:
        g = check_garment(g)
        config = (configs or {}).get(g) or default_train_config(g)
        final = out_dir / f"{g}.pt"
        if final.exists():
            logger.info("%s: %s exists, skipping", g, final)
            continue
        t0 = time.perf_counter()
        data_path = out_dir / f"data-{g}.pt"
        if data_path.exists():
            data = GarmentSet.load(data_path)
            data.check_made_with(data_path, g, config.n_garments, config.samples_per_garment,
                                 config.seed)
            # the decoder is decoded with the anchors its data was made with
            anchors = (data.anchor_index if data.anchor_index is not None
                       else _check_anchors(model, data, default_anchor_index(model, g),
                                           data_path))
        else:
            anchors = default_anchor_index(model, g)
            data = _cached_garment_set(data_path, model, g, config.n_garments, config,
                                       config.seed, anchors, progress, f"{g} data")
        bar, on_step = _step_bar(config.steps, f"{g} train", progress)
        state = train_decoder(data, config.first_stage(), checkpoint=out_dir / f"ckpt-{g}.pt",
                              on_step=on_step)
        bar.close()
        history = {"history": state.history}
        n_first = len(data)
        if config.extension is not None:
            data, state = _run_extension(model, out_dir, config, anchors, data, state,
                                         progress)
            history["extension_history"] = state.history
        # Whitened by the first stage's codes: an extension keeps the latent space.
        dec, u, mu, sigma = whiten_codes(state.decoder, state.codes, state.codes[:n_first])
        lip = measure_trained_lipschitz(dec, data, u)
        inverse = fit_inverse(u, torch.from_numpy(data.params).float(), seed=config.seed)
        controls = SemanticControls(g, state.encoder, inverse, mu, sigma, dec.n_z_cut)
        seconds = time.perf_counter() - t0
        tail = state.history[-5:]
        metrics = {"train_l1_mm": float(np.mean([h["l1_mm"] for h in tail])),
                   "lipschitz": lip, "train_seconds": round(seconds, 1),
                   "parameters": sum(p.numel() for p in dec.parameters())}
        # optimisation time of each stage, as its history recorded it (a stage finished
        # by an earlier, resumed run keeps that run's figure; data generation excluded)
        for key, hist in history.items():
            if hist:
                metrics[key.replace("history", "optimise_s")] = hist[-1]["elapsed_s"]
        atomic_write_bytes(final, garment_file_bytes(
            g, dec, anchors, lip, SHELL_HALF_THICKNESS[g], controls, config.to_dict(), metrics))
        write_checksums(out_dir)
        with open(log, "a") as fh:
            fh.write(json.dumps({"garment": g, **metrics, **history}) + "\n")
        summary[g] = metrics
    return summary


def default_anchor_index(model: BodyModel, garment: str) -> np.ndarray:
    """The anchors a new training run of ``garment`` uses: those of the shipped decoder
    (a fixed, versioned part of the model, like SMPLicit's cluster files), so that
    ``clothwild train cloth-model`` reproduces the shipped recipe; the shipped upper
    cloth and coat were trained with anchors an earlier version of
    :func:`~clothwild.cloth.anchors.anny_anchor_indices` picked. Without a shipped
    decoder of that type: :func:`~clothwild.cloth.anchors.anny_anchor_indices`."""
    from clothwild.cloth.anchors import anny_anchor_indices
    from clothwild.cloth.trained import TrainedClothAssets

    g = check_garment(garment)
    shipped = TrainedClothAssets()
    if model.name == "anny" and g in shipped.available():
        return shipped.anchor_index(g).copy()
    return anny_anchor_indices(model, g)


def _check_anchors(model: BodyModel, data: GarmentSet, index: np.ndarray, path: Path,
                   ) -> np.ndarray:
    """``index`` if a data file without a stored anchor index was made with it (checked on
    its first garment's body); otherwise an error, since a decoder trained on that data
    and decoded with ``index`` would read the wrong body vertices."""
    body = model.canonical(data.shapes[0], garment_config(data.garment).canonical_pose)
    here = body.verts.detach()[torch.as_tensor(index, dtype=torch.long)].float()
    if not torch.allclose(here, data.anchors[0], atol=1e-5):
        raise ValueError(f"{path}: its anchors are not the default ones (default_anchor_index) "
                         "and the file does not store its own; store them as "
                         "'anchor_index' or delete the file to regenerate the data")
    return index


def _cached_garment_set(path: Path, model: BodyModel, garment: str, n: int,
                        config: TrainConfig, seed: int, anchors: np.ndarray, progress: bool,
                        desc: str, ranges: Mapping[str, tuple[float, float]] | None = None,
                        ) -> GarmentSet:
    """The garment set cached at ``path``, or :func:`build_garment_set` (with a progress
    bar) written there."""
    from tqdm import tqdm

    if path.exists():
        data = GarmentSet.load(path)
        data.check_made_with(path, garment, n, config.samples_per_garment, seed, ranges)
        return data
    bar = tqdm(total=n, desc=desc, disable=not progress)
    data = build_garment_set(model, garment, n, config.samples_per_garment, seed, anchors,
                             progress=lambda i: bar.update(1), ranges=ranges)
    bar.close()
    data.save(path)
    return data


def _step_bar(steps: int, desc: str, progress: bool):
    """A tqdm bar over training steps and the ``on_step`` hook that advances it."""
    from tqdm import tqdm

    bar = tqdm(total=steps, desc=desc, disable=not progress)
    last = [0]

    def on_step(step: int, l1_mm: float) -> None:
        bar.update(step - last[0])
        last[0] = step
        if step % 50 == 0:
            bar.set_postfix(l1_mm=f"{l1_mm:.2f}")

    return bar, on_step


def _run_extension(model: BodyModel, out_dir: Path, config: TrainConfig, anchors: np.ndarray,
                   data: GarmentSet, state: TrainState, progress: bool,
                   ) -> tuple[GarmentSet, TrainState]:
    """The extension stage of :func:`train_cloth_model` (data cached as
    ``data-{g}-extension.pt``, checkpoint ``ckpt-{g}-extension.pt``)."""
    ext = config.extension
    assert ext is not None
    g = data.garment
    extra = _cached_garment_set(out_dir / f"data-{g}-extension.pt", model, g, ext.n_garments,
                                config, config.seed + ext.seed_offset, anchors, progress,
                                f"{g} extension data", ext.range_map())
    joined = GarmentSet.concat(data, extra)
    bar, on_step = _step_bar(ext.steps, f"{g} extension", progress)
    out = train_decoder(joined, config.extension_stage(),
                        checkpoint=out_dir / f"ckpt-{g}-extension.pt", on_step=on_step,
                        init=state)
    bar.close()
    return joined, out
