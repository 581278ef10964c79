"""``clothwild bench cloth-model``: how well clothwild's own cloth model represents garments.

On held-out garments (parameters and bodies drawn with seeds the training never used)
it fits a latent code to each garment's distance samples by optimisation (decoder
frozen, the SMPLicit test-time fit), decodes it with the reconstruction pipeline at the
garment's grid resolution, and reports the Chamfer distance between the decoded and the
true garment: the mean of both directed point-to-surface distances over area-uniform
surface samples, in millimetres (the decoded surface is the learnt shell, ``t`` from the
true surface on each side, so a perfect model scores about ``t``: 6 mm, shoes 2.5 mm).

Each fit starts from the best of the semantic controls' codes on a coarse grid of
garment parameters (and from ``z = 0``), then is refined once on samples of the true
field around the surface the code decodes to (:func:`fit_garment_code`): fixed samples
rarely fall on a surface a code wrongly adds, such as a hem too low.

Each type's figure is the median over ``n_heldout`` garments (24 by default; the 6 of
earlier versions were too few to tell a median from a 10 mm target), with its quartiles
and a bootstrap standard error (:func:`median_summary`).

It then checks the semantic controls: codes for requested lengths (sleeve length for
upper cloth and coat, length for pants and skirts, height for shoes), decoded on a
held-out body, and the length they realise (:func:`clothwild.cloth.garments.garment_extent`),
as a fraction of the body segment (shoulder-wrist, hip-ankle; shoes: metres / 0.14 m).
The last line is one JSON object.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from clothwild.bench import json_line
from clothwild.body.model import BodyShape
from clothwild.errors import AssetError
from clothwild.eval.chamfer import surface_chamfer_mm as chamfer_mm
from clothwild.names import GARMENTS, Garment

#: The parameter a garment's length control is checked on, and the body-segment
#: fraction one unit of it spans (:mod:`clothwild.cloth.garments`).
CONTROL_PARAM: dict[Garment, tuple[str, float]] = {
    "uppercloth": ("sleeve_length", 1.0),
    "coat": ("sleeve_length", 1.0),
    "pants": ("length", 0.75),
    "skirts": ("length", 0.75),
    "shoes": ("height", 1.0),
}


def median_summary(values: list[float], resamples: int = 2000,
                   seed: int = 0) -> dict[str, float | int]:
    """Median of per-garment figures with its spread.

    Args:
        values: One figure per garment (``inf`` for a garment that decoded to nothing:
            it counts as the worst).
        resamples: Bootstrap draws for the standard error.
        seed: Seed of the draws (the result is deterministic).

    Returns:
        ``median``, ``q25``, ``q75``, ``se`` (the standard deviation of the medians of
        resampled sets; ``nan`` for fewer than two values or when a resample's median is
        infinite) and ``n``.
    """
    v = np.asarray(values, dtype=np.float64)
    if v.ndim != 1 or len(v) == 0:
        raise ValueError(f"expected a non-empty list of figures, got shape {v.shape}")
    if np.isnan(v).any():
        raise ValueError("figures must not be NaN")
    with np.errstate(invalid="ignore"):
        # interpolating towards an infinite figure gives NaN (inf * 0): that quantile is inf
        q25, q75 = np.nan_to_num(np.percentile(v, [25, 75]), nan=np.inf)
    med = np.median(v)
    se = float("nan")
    if len(v) > 1:
        rng = np.random.default_rng(seed)
        meds = np.median(v[rng.integers(0, len(v), (resamples, len(v)))], axis=1)
        if np.isfinite(meds).all():
            se = float(meds.std())
    return {"median": float(med), "q25": float(q25), "q75": float(q75), "se": se,
            "n": int(len(v))}


def _left_half(mesh: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Faces of a shoe pair on the left (``x > 0``) side: the generated shoe."""
    v, f = mesh
    return v, f[v[f].mean(1)[:, 0] > 0]


#: Weight of the code prior in the benchmark's fits. The fit asks what the decoder can
#: represent, so the prior only breaks ties: at 1e-3 (``fit_code``'s default, made for
#: codes near the mean) it outweighed the L1 about tenfold for a typical code (``|z|^2``
#: about 18) and pulled the fits of the coat's short sleeves (codes with ``|z|^2`` about
#: 43) to the mean coat's long sleeves (Chamfer 20-24 mm; at 1e-5, 7 mm).
FIT_PRIOR = 1e-5


def prior_candidates(controls, levels: tuple[float, ...] = (0.15, 0.5, 0.85)) -> torch.Tensor:
    """``(L^P, D)`` codes of the semantic controls on a grid of garment parameters: the
    starting points a code fit chooses from (:func:`clothwild.cloth.train.fit_code`)."""
    import itertools

    grid = itertools.product(levels, repeat=len(controls.names))
    return torch.stack([controls.code(dict(zip(controls.names, p, strict=True)))
                        for p in grid])


def fit_garment_code(assets, garment: str, body, truth, points: torch.Tensor,
                     targets: torch.Tensor, anchors: torch.Tensor, steps: int,
                     candidates: torch.Tensor, rounds: int = 1, n_hard: int = 4096,
                     seed: int = 0, prior: float = FIT_PRIOR) -> torch.Tensor:
    """Fit a code to a garment's distance samples, then refine it on hard samples.

    The first fit (:func:`clothwild.cloth.train.fit_code`) sees fixed samples, which
    rarely fall on a surface the code wrongly adds (a hem too low, a ghost sleeve):
    such a surface costs almost nothing in the loss. Each refinement round decodes the
    current code on a coarse grid, adds ``n_hard`` samples of the garment's true field
    around the decoded surface, and refits from the current code for ``steps // 2``.
    ``prior`` weighs the Gaussian prior ``|z|^2`` against the L1 (metres) of the fit
    (:data:`FIT_PRIOR`).
    """
    from clothwild.cloth.train import fit_code, shell_target
    from clothwild.ops.mesh_distance import sample_surface
    from clothwild.recon.pipeline import ReconConfig, decode_garment

    dec = assets.decoder(garment)
    n_cut = dec.n_z_cut
    z = fit_code(dec, points, targets, anchors, steps=steps, candidates=candidates,
                 lambda_z=prior)
    rng = np.random.default_rng(seed)
    for _ in range(rounds):
        (v, f), _, _ = decode_garment(assets, garment, body, z[:n_cut], z[n_cut:],
                                      ReconConfig(resolution=64, smooth=False))
        if len(f) == 0:
            break
        hard, _ = sample_surface(v, f, n_hard, rng)
        hard = hard + rng.normal(size=hard.shape) * 0.004
        t = shell_target(truth.distance(hard), garment)
        points = torch.cat([points, torch.from_numpy(hard).float()])
        targets = torch.cat([targets, torch.from_numpy(t).float()])
        z = fit_code(dec, points, targets, anchors, steps=max(1, steps // 2),
                     candidates=z[None], lambda_z=prior)
    return z


def heldout_set(model, garment: str, n: int, n_points: int, seed: int, anchors: np.ndarray,
                train_config: dict):
    """``n`` held-out garments drawn like the decoder's training garments: a model trained
    with an extension stage (:class:`clothwild.cloth.train.ExtensionConfig`, the coat's
    short sleeves) gets the same share of them from the extension's ranges (seeds the
    training never drew). Returns ``(GarmentSet, number from the extension)``."""
    from clothwild.cloth.train import GarmentSet, build_garment_set, extension_share

    ext = train_config.get("extension")
    n_ext = extension_share(n, train_config)
    held = build_garment_set(model, garment, n - n_ext, n_points, seed, anchors)
    if n_ext:
        ranges = {name: (lo, hi) for name, lo, hi in ext["ranges"]}
        extra = build_garment_set(model, garment, n_ext, n_points,
                                  seed + int(ext["seed_offset"]), anchors, ranges=ranges)
        held = GarmentSet.concat(held, extra)
    return held, n_ext


def _printed(line: str) -> None:
    print(line, flush=True)


def run_cloth_model_bench(
    folder: str | None = None, n_heldout: int = 24, fit_steps: int = 200,
    fit_prior: float = FIT_PRIOR,
    fit_points: int = 8192, seed: int = 10_000, garments: tuple[str, ...] | None = None,
    write_card: bool = False, report: Callable[[str], None] | None = None,
) -> dict:
    """Run the benchmark and return its summary (also reported, a line a garment and the
    JSON line last, through ``report``).

    ``write_card``: also write the figures into the model folder's ``bench.json`` and
    ``MODEL_CARD.md`` (:func:`clothwild.cloth.model_card.write_model_card`; the result's
    ``model_card`` names the card), both files checked before the benchmark's hour.
    ``report``: where the lines go (default: printed, flushed, so that the hour shows its
    progress).
    """
    report = report or _printed
    from clothwild.api import load_body_model
    from clothwild.cloth.config import garment_config
    from clothwild.cloth.garments import garment_extent, make_garment
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.recon.pipeline import ReconConfig, decode_garment

    for name, value in (("n_heldout", n_heldout), ("fit_steps", fit_steps),
                        ("fit_points", fit_points)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    if folder is not None and not isinstance(folder, str | os.PathLike):
        raise ValueError(f"folder: expected a cloth model folder or None, got {folder!r}")
    if write_card and folder is None:  # an installed package's own files stay as shipped
        raise ValueError("write_card: name the model folder to write the card into (folder=, "
                         "--model DIR; in a source checkout the shipped one is "
                         "clothwild/assets/cloth_anny)")
    assets = TrainedClothAssets(folder)
    if write_card:  # before the benchmark's hour, not after it
        from clothwild.cloth.model_card import read_saved_bench
        from clothwild.io.atomic import check_writable_file

        for name in ("bench.json", "MODEL_CARD.md"):
            path = Path(assets.folder) / name
            if path.is_dir():
                raise ValueError(f"{path} is a folder; expected the model card's file there")
            check_writable_file(path, path.suffix)
            if path.exists() and not os.access(path, os.W_OK):
                raise ValueError(f"{path}: cannot be written (read-only)")
        read_saved_bench(folder)  # the earlier figures the new ones are merged into
    model = load_body_model("anny")
    todo = tuple(garments) if garments else assets.available()
    if not todo:
        raise AssetError(f"{assets.folder}: no trained decoders (expected {{garment}}.pt "
                         "files and checksums.json from `clothwild train cloth-model`)")
    median_cd: dict[str, float] = {}
    cd_spread: dict[str, dict] = {}
    control_error: dict[str, float] = {}
    monotonic: dict[str, bool] = {}
    details: dict[str, dict] = {}
    t_start = time.perf_counter()
    for g in todo:
        cfg = garment_config(g)
        dec = assets.decoder(g)
        anchors = assets.anchor_index(g)
        # one seed per garment type, whichever types run
        held, n_ext = heldout_set(model, g, n_heldout, fit_points + 4096,
                                  seed + GARMENTS.index(g), anchors, assets.train_config(g))
        controls = assets.controls(g)
        cds = []
        for i in range(len(held)):
            body = model.canonical(held.shapes[i], cfg.canonical_pose)
            truth = make_garment(model, body, g, held.params[i])
            z = fit_garment_code(assets, g, body, truth, held.points[i, :fit_points],
                                 held.targets[i, :fit_points], held.anchors[i], fit_steps,
                                 prior_candidates(controls), prior=fit_prior)
            mesh, _, _ = decode_garment(assets, g, body, z[:dec.n_z_cut], z[dec.n_z_cut:],
                                        ReconConfig())
            if g == "shoes":
                mesh = _left_half(mesh)
            cds.append(chamfer_mm(mesh, (truth.verts, truth.faces)) if len(mesh[1])
                       else float("inf"))
        cd_spread[g] = median_summary(cds)
        median_cd[g] = cd_spread[g]["median"]
        # Semantic controls on a held-out body (not a training draw).
        gi = GARMENTS.index(g)
        shape = BodyShape("female" if gi % 2 else "male", (0.85, 0.45, 0.6, 0.55, 0.45))
        body = model.canonical(shape, cfg.canonical_pose)
        name, seg = CONTROL_PARAM[g]
        asked = np.linspace(0.1, 0.9, 5)
        got = []
        for v in asked:
            code = controls.code({name: float(v)})
            zc, zs = controls.split(code)
            mesh, _, _ = decode_garment(assets, g, body, zc, zs, ReconConfig())
            got.append(garment_extent(g, mesh[0], body) if len(mesh[1]) else float("nan"))
        got_a = np.asarray(got)
        err = np.abs(got_a - asked) * seg  # NaN where a control value decoded nothing
        control_error[g] = float(np.nanmax(err)) if np.isfinite(err).any() else float("inf")
        monotonic[g] = bool(np.all(np.diff(got_a) > 0))
        details[g] = {"cd_mm": [round(c, 2) for c in cds], "from_extension": n_ext,
                      "control": name,
                      "asked": asked.round(2).tolist(), "got": got_a.round(3).tolist()}
        sp = cd_spread[g]
        report(f"{g:11s} median CD {median_cd[g]:6.2f} mm +- {sp['se']:.2f} (quartiles "
               f"{sp['q25']:.2f}-{sp['q75']:.2f}; held-out: "
               f"{', '.join(f'{c:.1f}' for c in cds)})"
               + (f"; the last {n_ext} from the extension ranges" if n_ext else ""))
        report(f"{'':11s} {name}: asked {asked.round(2).tolist()} got "
               f"{got_a.round(2).tolist()}  max error {control_error[g]:.3f} of the segment"
               f"{'' if monotonic[g] else '  NOT monotonic'}")
    result = {"median_cd_mm": median_cd,
              "cd_spread_mm": {g: {k: (round(v, 3) if isinstance(v, float) else v)
                                   for k, v in sp.items()} for g, sp in cd_spread.items()},
              "control_error": control_error,
              "control_monotonic": monotonic, "heldout_per_type": n_heldout,
              "fit_steps": fit_steps, "fit_prior": fit_prior,
              "model": str(Path(assets.folder)),
              "seconds": round(time.perf_counter() - t_start, 1)}
    report(json_line(result))
    out = {**result, "details": details}
    if write_card:
        from clothwild.cloth.model_card import write_model_card

        out["model_card"] = str(write_model_card(folder, out))
    return out


def run_width_comparison(garment: str = "uppercloth", n_garments: int = 64, steps: int = 600,
                         seed: int = 0, report: Callable[[str], None] | None = None) -> dict:
    """The measurement behind the shipped decoders' widths: train the narrow and the
    official network on the same garments for the same steps and compare seconds per
    step and the held-out error (L1 of the field after fitting a code, over all samples
    and near the surface, mm). Reports a line per variant and a final JSON line
    (``report``, default printed)."""
    report = report or _printed
    from clothwild.api import load_body_model
    from clothwild.cloth.anchors import anny_anchor_indices
    from clothwild.cloth.decoder import DecoderWidths
    from clothwild.cloth.train import (
        NARROW_WIDTHS,
        TrainConfig,
        batched_forward,
        build_garment_set,
        fit_code,
        train_decoder,
    )

    model = load_body_model("anny")
    anchors = anny_anchor_indices(model, garment)
    data = build_garment_set(model, garment, n_garments, 8192, seed, anchors)
    held = build_garment_set(model, garment, 6, 8192, seed + 999, anchors)
    out: dict[str, dict] = {}
    for name, widths in (("narrow", NARROW_WIDTHS), ("official", DecoderWidths())):
        cfg = TrainConfig(garment=garment, widths=widths, n_garments=n_garments,
                          samples_per_garment=8192, steps=steps, seed=seed)
        t0 = time.perf_counter()
        st = train_decoder(data, cfg)
        secs = time.perf_counter() - t0
        dec, n_cut = st.decoder, st.decoder.n_z_cut
        errs, near = [], []
        for i in range(len(held)):
            z = fit_code(dec, held.points[i, :4096], held.targets[i, :4096], held.anchors[i],
                         steps=150)
            with torch.no_grad():
                pred = batched_forward(dec, held.points[i:i + 1, 4096:], held.anchors[i:i + 1],
                                       z[None, :n_cut], z[None, n_cut:])[0]
            tgt = held.targets[i, 4096:]
            e = (pred - tgt).abs()
            errs.append(1000 * float(e.mean()))
            near.append(1000 * float(e[tgt < 0.01].mean()))
        out[name] = {"seconds_per_step": round(secs / steps, 4),
                     "parameters": sum(p.numel() for p in dec.parameters()),
                     "heldout_l1_mm": round(float(np.mean(errs)), 3),
                     "heldout_near_l1_mm": round(float(np.mean(near)), 3)}
        report(f"{name:8s} {out[name]}")
    report(json_line({"garment": garment, "steps": steps, "n_garments": n_garments, **out}))
    return out
