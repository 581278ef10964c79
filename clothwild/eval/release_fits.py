"""SMPLicit's own fitting framework (the release's ``fit_SMPLicit.py``), on clothwild's models.

The paper's "SMPLicit fits" (Sec. 6.3) are the results of SMPLicit's fitting framework:
per garment, latent codes optimised for 200 steps against the person's cloth
segmentation. :mod:`clothwild.eval.fits` fits the codes with ClothWild's silhouette loss
(every mask pixel, every step); this module follows the release's framework instead, with
its settings (``fit_SMPLicit/options/image_fitting_options.py``):

1. **Segmentation.** A label with fewer than 50 pixels (hair: 100) becomes the label 25,
   "something else" (the release's noise cleaning); the garments fitted are the LIP ids
   5 upper-clothes, 7 coat, 9 pants, 12 skirt and 18 *left* shoe that remain.
2. **Points.** A ``64^3`` grid over the garment's box, kept where it lies within 1 cm of the
   canonical body surface (unsigned distance), posed with the fitted body and projected
   into the photo (points outside it dropped).
3. **Pixels.** Every pixel that points fall in becomes a sample, unless it is off the person
   (the release's instance mask: here the person's parsing is not 0), or labelled one of
   the garment's occluders (upper cloth: pants, scarf, coat, hair; coat: scarf, hair;
   pants and skirt: upper clothes, coat; shoe: none); its points are those in front of the
   posed body's visible surface there, its target 0 on the garment's label and ``d_max``
   (the release's ``clamp_value``: 0.1, shoes 0.01) elsewhere. A garment with fewer than
   200 such pixels is not fitted (so not reconstructed), as in the release.
4. **Loss**, each of the 200 Adam steps (lr 0.01, decaying linearly towards 0.0003) on 100
   pixels drawn at random: ``w_pos min C`` over the points of a garment pixel, ``w_neg max
   |C - d_max|`` over those of another pixel (``w_neg = 3``; ``w_pos``: upper cloth 3,
   coat 10, pants 10, skirt 600, shoe 5), summed, plus ``6 (|z_style|_1 + |z_cut|_1)``
   as means (upper cloth: the style term times 10; coat: both times 4).

Deviations, each because the release's form has no counterpart here:

* The box is the garment's reconstruction box around the fitted canonical body
  (:func:`clothwild.recon.pipeline.garment_grid`; the release's are fixed SMPL boxes).
* Points follow their nearest body vertex (:func:`clothwild.recon.pose.pose_garment`, the
  posing clothwild reconstructs with), where the release blends ten for upper garments.
* The release keeps a pixel's points whose *canonical* ``z`` lies below the posed body's
  rendered depth (comment: "remove sampling vertices that are further than body"); here
  the posed points' camera depth is compared with the body's depth buffer
  (:func:`clothwild.render.raster.rasterize`), which is what that comment asks for.
* Codes start uniform in ``[-0.05, 0.05)`` as in the release, drawn from a seeded
  generator; the coat's start at, and pull towards, one SMPLicit code of an open jacket
  becomes the mean garment (``0``): clothwild's cloth model has its own latent space.
  Shoes have no ``z_cut`` here, so their regulariser is the style term alone (the
  release's unused shoe shape parameters change nothing).
* The 100 pixels of a step are decoded in one batch (the release runs one forward pass per
  pixel); the values are the same up to float rounding.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from clothwild.cloth.config import anchor_points, garment_config
from clothwild.cloth.train import code_forward, frozen_weights, query_features

__all__ = ["RELEASE_GARMENTS", "ReleaseFitsConfig", "ReleaseGarment", "clean_parsing",
           "fit_release_codes", "pixel_samples", "release_fit_loss", "released_garments"]


@dataclass(frozen=True)
class ReleaseFitsConfig:
    """The release's fitting settings (``image_fitting_options.py`` and the fit loop).

    Attributes:
        iterations: Adam steps per garment.
        lr: Learning rate of the first step.
        lr_decayed: Where the linear decay heads (reached after ``iterations`` steps).
        pixels_per_step: Pixels drawn each step (``index_samples``).
        resolution: Grid points per axis of the garment's box.
        near_body: Points farther than this from the canonical body are dropped (metres).
        min_pixels: A garment with fewer sample pixels is not fitted.
        weight_reg: Weight of the codes' L1 regulariser.
        weight_negatives: ``w_neg``.
        seed: Seeds the codes' start and the pixels drawn (per garment).
    """

    iterations: int = 200
    lr: float = 0.01
    lr_decayed: float = 0.0003
    pixels_per_step: int = 100
    resolution: int = 64
    near_body: float = 0.01
    min_pixels: int = 200
    weight_reg: float = 6.0
    weight_negatives: float = 3.0
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("iterations", "pixels_per_step", "resolution", "min_pixels"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"ReleaseFitsConfig.{name}: expected an int >= 1, got {v!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"ReleaseFitsConfig.seed: expected an int >= 0, got "
                             f"{self.seed!r}")
        for name in ("lr", "lr_decayed", "near_body", "weight_reg", "weight_negatives"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not v >= 0:
                raise ValueError(f"ReleaseFitsConfig.{name}: expected a number >= 0, "
                                 f"got {v!r}")


@dataclass(frozen=True)
class ReleaseGarment:
    """One garment's entry of the release's ``update_optimized_cloth``.

    Attributes:
        lip: The LIP id it is fitted to.
        occluders: LIP ids whose pixels it ignores (``other_labels``).
        weight_positives: ``w_pos``.
        style_factor: The style term's factor in the regulariser (upper cloth 10).
        reg_factor: Both terms' factor (coat 4).
    """

    lip: int
    occluders: tuple[int, ...]
    weight_positives: float
    style_factor: float = 1.0
    reg_factor: float = 1.0


#: The release's settings per garment (LIP ids: 2 hair, 5 upper clothes, 7 coat, 9 pants,
#: 11 scarf, 12 skirt, 18 left shoe).
RELEASE_GARMENTS: dict[str, ReleaseGarment] = {
    "uppercloth": ReleaseGarment(5, (9, 11, 7, 2), 3.0, style_factor=10.0),
    "coat": ReleaseGarment(7, (11, 2), 10.0, reg_factor=4.0),
    "pants": ReleaseGarment(9, (5, 7), 10.0),
    "skirts": ReleaseGarment(12, (5, 7), 600.0),
    "shoes": ReleaseGarment(18, (), 5.0),
}
#: The release's noise cleaning: LIP id -> fewest pixels it keeps its label with.
_CLEAN_BELOW = {2: 100, 5: 50, 7: 50, 9: 50, 12: 50, 18: 50}
#: The label a cleaned pixel takes (no garment's, no occluder's).
_CLEANED = 25


def clean_parsing(parsing: np.ndarray) -> np.ndarray:
    """The release's noise cleaning of a LIP parsing (module docstring, step 1): a copy."""
    out = np.array(parsing, dtype=np.int64, copy=True)
    for lip, fewest in _CLEAN_BELOW.items():
        m = out == lip
        if int(m.sum()) < fewest:
            out[m] = _CLEANED
    return out


def released_garments(parsing: np.ndarray) -> list[str]:
    """The garments the release fits for a *cleaned* parsing, in its order (by LIP id)."""
    present = set(np.unique(parsing).tolist())
    return [g for g in sorted(RELEASE_GARMENTS, key=lambda g: RELEASE_GARMENTS[g].lip)
            if RELEASE_GARMENTS[g].lip in present]


def pixel_samples(pixels: np.ndarray, depth: np.ndarray, parsing: np.ndarray,
                  body_depth: np.ndarray, garment: str, d_max: float
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The release's per-pixel samples of one garment (module docstring, step 3).

    Args:
        pixels: ``(N, 2)`` float photo coordinates ``(x, y)`` of the posed points, pixel
            ``(i, j)`` covering ``[i, i + 1) x [j, j + 1)``.
        depth: ``(N,)`` their camera depth.
        parsing: ``(H, W)`` cleaned LIP ids of the person (0 off the person).
        body_depth: ``(H, W)`` the posed body's depth buffer (``inf`` off the body).
        garment: Which garment.
        d_max: The target off the garment.

    Returns:
        ``(points, starts, target)``: ``(M,)`` point indices grouped by pixel (row-major
        pixel order, each pixel's points in index order), ``(P + 1,)`` where each of the
        ``P`` pixels' group starts (``starts[-1] = M``), and ``(P,)`` float targets.
    """
    spec = RELEASE_GARMENTS[garment]
    h, w = parsing.shape
    x, y = pixels[:, 0], pixels[:, 1]
    inside = (x > 0) & (y > 0) & (x < w) & (y < h)  # the release's remove_outside_vertices
    idx = np.flatnonzero(inside)
    pix = y[idx].astype(np.int64) * w + x[idx].astype(np.int64)  # truncation, as the release
    label = parsing.reshape(-1)[pix]
    keep = (label != 0) & ~np.isin(label, spec.occluders)
    keep &= depth[idx] < body_depth.reshape(-1)[pix]
    idx, pix, label = idx[keep], pix[keep], label[keep]
    order = np.lexsort((idx, pix))
    idx, pix, label = idx[order], pix[order], label[order]
    first = np.flatnonzero(np.r_[True, pix[1:] != pix[:-1]]) if len(pix) else np.zeros(0, int)
    starts = np.r_[first, len(pix)].astype(np.int64)
    target = np.where(label[first] == spec.lip, 0.0, float(d_max))
    return idx.astype(np.int64), starts, target


def release_fit_loss(values: torch.Tensor, segment: torch.Tensor, target: torch.Tensor,
                     d_max: float, weight_positives: float, weight_negatives: float
                     ) -> torch.Tensor:
    """The release's data term for a step's pixels (module docstring, step 4).

    Args:
        values: ``(M,)`` field values of the drawn pixels' points.
        segment: ``(M,)`` int64 which drawn pixel each value belongs to (``0 .. S-1``,
            every pixel holding at least one).
        target: ``(S,)`` the pixels' targets (0 or ``d_max``).

    Returns:
        A scalar: ``sum over garment pixels of w_pos min C + sum over the others of
        w_neg max |C - d_max|``.
    """
    s = len(target)
    lo = values.new_full((s,), torch.finfo(values.dtype).max).scatter_reduce(
        0, segment, values, "amin", include_self=False)
    off = (values - d_max).abs()
    hi = values.new_zeros(s).scatter_reduce(0, segment, off, "amax", include_self=False)
    positive = target == 0
    return (weight_positives * lo[positive].sum()
            + weight_negatives * hi[~positive].sum())


def _near_body_points(garment: str, assets: Any, canon: Any, faces: np.ndarray,
                      config: ReleaseFitsConfig) -> np.ndarray:
    """The grid points of the garment's box within ``near_body`` of the canonical body."""
    from clothwild.ops.mesh_distance import MeshDistance
    from clothwild.recon.pipeline import garment_grid

    grid, _, _ = garment_grid(assets, garment, canon, config.resolution)
    pts = grid.points()
    verts = canon.verts.detach().cpu().numpy().astype(np.float64)
    dist = MeshDistance(verts, faces)(pts.astype(np.float64), max_distance=config.near_body)
    return pts[dist < config.near_body]


def _body_faces(body_model: Any) -> np.ndarray:
    """The body's faces, those of its outer skin where it marks one."""
    faces = np.asarray(body_model.faces)
    mask = getattr(body_model, "surface_mask", None)
    if mask is None:
        return faces
    return faces[np.asarray(mask, dtype=bool)[faces].all(axis=1)]


def fit_release_codes(body_model: Any, assets: Any, fit: Any, target: Any,
                      parsing: np.ndarray, config: ReleaseFitsConfig = ReleaseFitsConfig()
                      ) -> tuple[dict[str, tuple[torch.Tensor, torch.Tensor]], float]:
    """Fit the codes of the garments a parsing shows, as the release's framework does.

    Args:
        body_model: The body model (shaped: ``body_model.for_shape(fit.shape)``).
        assets: The cloth model (decoders, anchors, boxes).
        fit: The body fit (:class:`clothwild.bodynet.fit.BodyFit`: shape, camera).
        target: The posed body (:class:`clothwild.body.model.BodyOutput` of the fit).
        parsing: ``(H, W)`` LIP ids of the person in the photo (0 off the person).
        config: Settings.

    Returns:
        ``(garment -> (z_cut, z_style), seconds)``: the garments fitted (those with at
        least ``min_pixels`` sample pixels).
    """
    from clothwild.photo import fit_raster_camera
    from clothwild.recon.pose import pose_garment
    from clothwild.render.raster import rasterize

    t0 = time.perf_counter()
    cleaned = clean_parsing(parsing)
    h, w = cleaned.shape
    faces = _body_faces(body_model)
    posed_body = target.verts[0].detach().cpu().numpy().astype(np.float64)
    body_depth = rasterize(posed_body, faces, fit_raster_camera(fit, w, h)).depth
    f = np.asarray(fit.focal, dtype=np.float64)
    c = np.asarray(fit.principal, dtype=np.float64)
    out: dict[str, tuple[torch.Tensor, torch.Tensor]] = {}
    for g in released_garments(cleaned):
        spec, cfg = RELEASE_GARMENTS[g], garment_config(g)
        canon = body_model.canonical(fit.shape, cfg.canonical_pose)
        pts = _near_body_points(g, assets, canon, faces, config)
        if len(pts) == 0:
            continue
        posed = pose_garment(pts.astype(np.float64), canon, target)
        z = np.maximum(posed[:, 2], 1e-3)
        # +0.5: the fit's pixel centres are at integers, a pixel covers [i, i + 1)
        pixels = posed[:, :2] / z[:, None] * f + c + 0.5
        members, starts, goal = pixel_samples(pixels, posed[:, 2], cleaned, body_depth, g,
                                              cfg.d_max)
        if len(goal) < config.min_pixels:
            continue
        rng = np.random.default_rng([config.seed, spec.lip])
        decoder = assets.decoder(g)
        z_cut = torch.tensor((rng.random((1, cfg.n_z_cut)) - 0.5) / 10,
                             dtype=torch.float32, requires_grad=True)
        z_style = torch.tensor((rng.random((1, cfg.n_z_style)) - 0.5) / 10,
                               dtype=torch.float32, requires_grad=True)
        opt = torch.optim.Adam([z_cut, z_style], lr=config.lr)
        decay = (config.lr - config.lr_decayed) / config.iterations
        sizes = np.diff(starts)
        goal_t = torch.as_tensor(goal, dtype=torch.float32)
        with frozen_weights(decoder):
            with torch.no_grad():
                anchors = anchor_points(canon, assets.anchor_index(g)).float()[None]
                features = query_features(decoder, torch.as_tensor(pts)[None], anchors)
            for i in range(config.iterations):
                drawn = rng.permutation(len(goal))[:config.pixels_per_step]
                take = np.concatenate([members[starts[p]:starts[p + 1]] for p in drawn])
                segment = torch.as_tensor(np.repeat(np.arange(len(drawn)), sizes[drawn]))
                values = code_forward(decoder, features[:, torch.as_tensor(take)],
                                      z_cut, z_style)[0]
                loss = release_fit_loss(values, segment, goal_t[torch.as_tensor(drawn)],
                                        cfg.d_max, spec.weight_positives,
                                        config.weight_negatives)
                reg = spec.style_factor * z_style.abs().mean()
                if z_cut.numel():
                    reg = reg + z_cut.abs().mean()
                loss = loss + config.weight_reg * spec.reg_factor * reg
                opt.zero_grad()
                loss.backward()
                opt.step()
                for group in opt.param_groups:  # the release's linear decay
                    group["lr"] = config.lr - decay * i
        out[g] = (z_cut.detach()[0], z_style.detach()[0])
    return out, time.perf_counter() - t0

