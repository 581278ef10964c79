"""Analytic garment sheets and decoders of the official architecture fitted to them.

Until clothwild's own trained cloth model ships (the cloth-model issue), the demo and
``clothwild bench decode`` need decoders whose fields look like garments: thin sheets
hugging the body. A *sheet* here is the set of points at a fixed offset from the
skin of a garment's body region (torso and upper arms for upper cloth, down to mid
thigh and the forearms for a coat, legs for pants, the left foot for shoes), thickened
into a slab of half-thickness ``t``, placed so that the release's iso level of the
garment falls on the slab's faces, and truncated at ``d_max``::

    f(p) = clamp(s * (max(|d(p) - offset|, d_R(p) - d(p)) - t) + iso, -s t, d_max)

with ``d(p)`` the distance to the nearest skin vertex, ``d_R(p)`` the distance to the
nearest skin vertex of the garment's region and slope ``s = 1``: the second term is 0
over the region and grows past the garment's edges (hem, sleeves, neckline), which
keeps the field continuous there instead of jumping to ``d_max``. Inside the slab the
target goes below zero so that the fitted network is clearly under the iso level there
and marching cubes yields a clean closed thin shell.

:func:`fit_sheet_decoder` fits a :class:`~clothwild.cloth.decoder.ClothDecoder` (z = 0)
to it with Adam, on near-sheet and uniform samples in the garment box, through the exact
folded first layer (so a step costs what the folded network costs);
:func:`measure_lipschitz` then measures the fitted field's Lipschitz bound, which travels
with the decoder. Fitted decoders are cached under ``$CLOTHWILD_HOME/sheets`` keyed by a
hash of everything that determines them.
"""

from __future__ import annotations

import hashlib
import json
import logging
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from scipy.spatial import cKDTree
from torch import Tensor

from clothwild.body.model import BodyModel, BodyShape, CanonicalBody
from clothwild.cloth.config import garment_box, garment_config
from clothwild.cloth.decoder import ClothDecoder
from clothwild.names import BODY_PARTS, Garment, check_garment

logger = logging.getLogger(__name__)

SHEETS_VERSION = 4


@dataclass(frozen=True)
class SheetSpec:
    """One analytic garment sheet.

    Attributes:
        offset: distance of the sheet from the skin (metres).
        half_thickness: half-thickness ``t`` of the slab.
    """

    offset: float
    half_thickness: float
    slope: float = 1.0


SHEETS: dict[Garment, SheetSpec] = {
    "uppercloth": SheetSpec(0.015, 0.006),
    "coat": SheetSpec(0.035, 0.006),
    "pants": SheetSpec(0.015, 0.006),
    "skirts": SheetSpec(0.03, 0.006),
    "shoes": SheetSpec(0.006, 0.0025),
}


def sheet_region(model: BodyModel, body: CanonicalBody, garment: str) -> np.ndarray:
    """``(V,)`` bool: body vertices a garment's sheet covers."""
    g = check_garment(garment)
    P = {p: model.part_labels == BODY_PARTS.index(p) for p in BODY_PARTS}
    v = body.verts.detach().cpu().numpy()
    y = v[:, 1]
    J = {k: t.detach().cpu().numpy() for k, t in body.named_joints.items()}
    if g == "uppercloth":
        m = (P["torso"] & (y < J["neck"][1] - 0.03) & (y > J["pelvis"][1] - 0.08)) | (
            P["upper_arm"] & (np.abs(v[:, 0]) < np.abs(J["left_shoulder"][0]) + 0.15)
        )
    elif g == "coat":
        knee = J["left_knee"][1]
        mid_thigh = 0.5 * (J["pelvis"][1] + knee)
        m = (P["torso"] & (y < J["neck"][1] - 0.02)) | P["upper_arm"] | P["lower_arm"] | (
            P["upper_leg"] & (y > mid_thigh)
        )
    elif g == "pants":
        m = (P["torso"] & (y < J["pelvis"][1] + 0.1)) | P["upper_leg"] | (
            P["lower_leg"] & (y > J["left_ankle"][1] + 0.06)
        )
    elif g == "skirts":
        knee = J["left_knee"][1]
        m = (P["torso"] & (y < J["pelvis"][1] + 0.1)) | (P["upper_leg"] & (y > knee + 0.05))
    else:
        m = (P["foot"] | (P["lower_leg"] & (y < J["left_ankle"][1] + 0.08))) & (v[:, 0] > 0)
    return m & model.surface_mask


class SheetField:
    """The analytic sheet field of one garment on one canonical body (numpy, exact).

    Args:
        model: body model (for part labels).
        body: canonical body in the garment's pose.
        garment: garment type.
    """

    def __init__(self, model: BodyModel, body: CanonicalBody, garment: str) -> None:
        self.garment = check_garment(garment)
        self.spec = SHEETS[self.garment]
        self.d_max = garment_config(garment).d_max
        self.iso = garment_config(garment).iso
        verts = body.verts.detach().double().cpu().numpy()
        idx = body.surface_index
        region = sheet_region(model, body, garment)
        self._tree = cKDTree(verts[idx])
        self.region_points = verts[region]
        self.region_normals = _vertex_normals(verts, model.faces)[region]
        self._region_tree = cKDTree(self.region_points)

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """Field values ``(N,)`` at ``(N, 3)`` points."""
        d, _ = self._tree.query(points, k=1, workers=-1)
        d_r, _ = self._region_tree.query(points, k=1, workers=-1)
        sp = self.spec
        f = sp.slope * (np.maximum(np.abs(d - sp.offset), d_r - d) - sp.half_thickness)
        return np.clip(f + self.iso, -sp.slope * sp.half_thickness, self.d_max)


def _vertex_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals ``(V, 3)``."""
    tri = verts[faces]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    vn = np.zeros_like(verts)
    for k in range(3):
        np.add.at(vn, faces[:, k], fn)
    return vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-12)


def sample_training_points(
    field: SheetField, b_min: np.ndarray, b_max: np.ndarray, n: int, rng: np.random.Generator
) -> np.ndarray:
    """Half near the sheet (skin points pushed out along the normal by the offset, plus
    noise at three scales), half uniform in the box."""
    n_near = n // 2
    pick = rng.integers(0, len(field.region_points), n_near)
    src = field.region_points[pick] + field.spec.offset * field.region_normals[pick]
    scale = rng.choice([0.5, 1.5, 4.0], size=(n_near, 1)) * field.spec.half_thickness
    near = src + rng.normal(size=(n_near, 3)) * scale
    uni = b_min + rng.random((n - n_near, 3)) * (b_max - b_min)
    return np.concatenate([near, uni]).astype(np.float32)


def folded_forward(
    decoder: ClothDecoder, points: Tensor, anchors: Tensor, z_cut: Tensor, z_style: Tensor
) -> Tensor:
    """Differentiable decoder forward with the first layer collapsed (training path).

    Equal to ``decoder(z_cut[None], z_style[None], encode_offsets(points[None],
    anchors[None]))[0]``: the one-garment case of
    :func:`clothwild.cloth.train.batched_forward`.

    Args:
        points: ``(N, 3)``; anchors ``(K, 3)``; z_cut ``(n_cut,)``; z_style ``(n_style,)``.

    Returns:
        ``(N,)``.
    """
    from clothwild.cloth.train import batched_forward

    return batched_forward(decoder, points[None], anchors[None], z_cut[None],
                           z_style[None])[0]


@dataclass(frozen=True)
class FitConfig:
    """Settings of :func:`fit_sheet_decoder`."""

    steps: int = 300
    batch: int = 8192
    lr: float = 1e-3
    seed: int = 0


def fit_sheet_decoder(
    model: BodyModel,
    garment: str,
    anchor_index: np.ndarray,
    config: FitConfig = FitConfig(),
    shape: BodyShape = BodyShape("neutral"),
) -> ClothDecoder:
    """Fit a decoder of the official architecture to a garment's analytic sheet (z = 0).

    Args:
        model: body model.
        garment: garment type.
        anchor_index: ``(K,)`` anchor vertices.
        config: optimisation settings.
        shape: body the sheet is built on.

    Returns:
        The fitted :class:`ClothDecoder` (eval mode).
    """
    cfg = garment_config(garment)
    torch.manual_seed(config.seed)
    rng = np.random.default_rng(config.seed)
    body = model.canonical(shape, cfg.canonical_pose)
    field = SheetField(model, body, garment)
    b_min, b_max = garment_box(garment, body)
    anchors = body.verts[torch.as_tensor(anchor_index)].float()
    dec = ClothDecoder(cfg.n_z_cut, cfg.n_z_style, cfg.num_anchors)
    z_cut, z_style = torch.zeros(cfg.n_z_cut), torch.zeros(cfg.n_z_style)
    opt = torch.optim.Adam(dec.parameters(), lr=config.lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, config.steps)
    for step in range(config.steps):
        pts = sample_training_points(field, b_min, b_max, config.batch, rng)
        target = torch.from_numpy(field(pts.astype(np.float64)).astype(np.float32))
        pred = folded_forward(dec, torch.from_numpy(pts), anchors, z_cut, z_style)
        loss = (pred - target).abs().mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        if step % 50 == 0 or step == config.steps - 1:
            logger.info("fit %s step %d/%d L1 %.5f", garment, step, config.steps, loss.item())
    return dec.eval()


def measure_lipschitz(
    model: BodyModel,
    garment: str,
    decoder: ClothDecoder,
    anchor_index: np.ndarray,
    shape: BodyShape = BodyShape("neutral"),
    n: int = 65_536,
    headroom: float = 1.25,
    quantile: float = 0.999,
    seed: int = 1,
) -> float:
    """An empirical Lipschitz bound of a fitted decoder's field (z = 0), with headroom.

    The ``quantile`` of the gradient norm over ``n`` points (half near the sheet, half
    uniform in the garment box), times ``headroom``. The narrow band prunes with it; its
    closure pass repairs the rare point where the bound is exceeded, and ``clothwild bench
    decode`` checks the result against the dense grid.
    """
    cfg = garment_config(garment)
    body = model.canonical(shape, cfg.canonical_pose)
    field = SheetField(model, body, garment)
    b_min, b_max = garment_box(garment, body)
    pts = torch.from_numpy(
        sample_training_points(field, b_min, b_max, n, np.random.default_rng(seed))
    ).requires_grad_(True)
    anchors = body.verts[torch.as_tensor(anchor_index)].float()
    out = folded_forward(decoder, pts, anchors, torch.zeros(cfg.n_z_cut),
                         torch.zeros(cfg.n_z_style))
    (grad,) = torch.autograd.grad(out.sum(), pts)
    return float(torch.quantile(grad.norm(dim=1), quantile)) * headroom


def _cache_key(model: BodyModel, garment: str, anchor_index: np.ndarray, config: FitConfig,
               shape: BodyShape) -> str:
    h = hashlib.sha256()
    h.update(json.dumps([SHEETS_VERSION, model.name, garment, asdict(config), asdict(shape),
                         asdict(SHEETS[check_garment(garment)])]).encode())
    h.update(np.ascontiguousarray(anchor_index, dtype=np.int64).tobytes())
    return h.hexdigest()[:16]


def cached_sheet_decoder(
    model: BodyModel,
    garment: str,
    anchor_index: np.ndarray,
    config: FitConfig = FitConfig(),
    shape: BodyShape = BodyShape("neutral"),
    cache_dir: Path | None = None,
) -> tuple[ClothDecoder, float, bool]:
    """:func:`fit_sheet_decoder` and :func:`measure_lipschitz`, cached on disk.

    Returns:
        ``(decoder, lipschitz bound, was_cached)``.
    """
    from clothwild.io.atomic import atomic_write_bytes
    from clothwild.paths import clothwild_home

    folder = (cache_dir or clothwild_home() / "sheets")
    key = _cache_key(model, garment, anchor_index, config, shape)
    path = folder / f"{model.name}-{garment}-{key}.pt"
    cfg = garment_config(garment)
    if path.exists():
        try:
            doc = torch.load(path, map_location="cpu", weights_only=True)
            dec = ClothDecoder(cfg.n_z_cut, cfg.n_z_style, cfg.num_anchors)
            dec.load_state_dict_checked(doc["state_dict"], source=str(path))
            return dec.eval(), float(doc["lipschitz"]), True
        except Exception as err:  # a damaged cache entry is refitted, not fatal
            logger.warning("ignoring damaged cache file %s: %s", path, err)
    dec = fit_sheet_decoder(model, garment, anchor_index, config, shape)
    lip = measure_lipschitz(model, garment, dec, anchor_index, shape)
    logger.info("%s sheet decoder: Lipschitz bound %.3f (with headroom)", garment, lip)
    import io

    buf = io.BytesIO()
    torch.save({"state_dict": dec.state_dict(), "lipschitz": lip}, buf)
    atomic_write_bytes(path, buf.getvalue())
    return dec, lip, False
