"""Garment fidelity: ClothNet's codes against the true garments' (synthetic data only).

A diagnostic, not in the paper. BCC and the aligned CD both see the garments through a
body: BCC counts the DensePose points a garment covers within 3 cm, the CD compares whole
clothed people after the body fit. On clothwild's synthetic data each garment's code is
known (the code clothwild's cloth model gives, through its semantic controls, for the
parameters the garment was made from; :mod:`clothwild.synth.writer`), so the network's
codes can be compared with it directly:

* per person and garment the person truly wears (whatever the existence head says:
  existence is scored elsewhere; shoes aside, as for BCC), the true code, ClothNet's code
  and the mean garment's (``z = 0``) are decoded around the person's true canonical body
  (:func:`clothwild.recon.pipeline.decode_garment`);
* the symmetric surface Chamfer distance (:func:`clothwild.eval.chamfer.surface_chamfer_mm`)
  of ClothNet's and of the mean garment to the true code's garment, mm.

The mean garment is the reference: codes that do not come closer than it carry no shape
information about that garment type. Beside the distances, how the codes themselves
follow the true ones over the people: per code dimension the spread of ClothNet's codes
relative to the true codes' (standard deviations; near 0: the network gives every person
the same value) and their correlation, each averaged over the dimensions.

The true code's garment is the cloth model's rendering of the parameters (about 6 mm
from the procedural garment itself, README *Cloth model*), so distances of a few
millimetres are the representation's, not the network's.

With a ``baseline`` network (another ClothNet, e.g. an ablation variant) its codes are
decoded on the same people beside them, the true and mean garments decoded once for both,
and each garment's distance is compared person by person: the paired difference and its
bootstrap error over the people, what tells two networks' 3D garments apart where their
BCC cannot (the regulariser's ablation, ``docs/EVALUATION.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from clothwild.body.model import BodyModel, BodyShape
from clothwild.cloth.assets import ClothAssets
from clothwild.cloth.config import garment_config
from clothwild.data.sample import Sample, collate
from clothwild.eval.chamfer import mean_difference_stderr, surface_chamfer_mm
from clothwild.eval.clothnet import _chosen, true_person
from clothwild.net.clothnet import ClothNet
from clothwild.recon.pipeline import ReconConfig, decode_garment

__all__ = ["FIDELITY_GARMENTS", "code_agreement", "garment_fidelity", "has_true_codes"]

#: The garments scored (shoes aside, as for BCC).
FIDELITY_GARMENTS = ("uppercloth", "coat", "pants", "skirts")


def has_true_codes(dataset: Sequence[Sample]) -> bool:
    """Whether a synthetic data set was written with its garments' codes (judged on its
    first sample; :attr:`clothwild.synth.writer.WriterConfig.codes`)."""
    if len(dataset) == 0:
        return False
    _, person = true_person(Path(dataset.root), dataset.split, dataset[0])  # type: ignore[attr-defined]
    return all(g.get("code") is not None for g in person["garments"])


def code_agreement(predicted: np.ndarray, true: np.ndarray) -> dict[str, float | None]:
    """How predicted codes follow the true ones over people.

    Args:
        predicted, true: ``(N, D)`` codes of the same ``N`` people.

    Returns:
        ``code_spread``: the mean over the dimensions of ``std(predicted) / std(true)``;
        ``code_correlation``: the mean over the dimensions of their Pearson correlation
        (0 for a dimension either side holds constant). ``None`` for fewer than 2 people.
    """
    predicted, true = np.asarray(predicted, np.float64), np.asarray(true, np.float64)
    if predicted.shape != true.shape or predicted.ndim != 2:
        raise ValueError(f"expected two (N, D) arrays of one shape, got {predicted.shape} "
                         f"and {true.shape}")
    if len(true) < 2:
        return {"code_spread": None, "code_correlation": None}
    sp, st = predicted.std(0), true.std(0)
    live = (sp > 1e-12) & (st > 1e-12)
    pc, tc = predicted - predicted.mean(0), true - true.mean(0)
    corr = np.zeros(true.shape[1])
    corr[live] = (pc[:, live] * tc[:, live]).mean(0) / (sp[live] * st[live])
    spread = np.where(st > 1e-12, sp / np.where(st > 1e-12, st, 1.0), 0.0)
    return {"code_spread": float(spread.mean()), "code_correlation": float(corr.mean())}


def garment_fidelity(net: ClothNet, dataset: Sequence[Sample], body: BodyModel,
                     assets: ClothAssets, *, limit: int | None = None,
                     one_per_person: bool = True, resolution: int = 64,
                     samples: int = 10_000, progress: bool = False,
                     baseline: ClothNet | None = None) -> dict[str, Any]:
    """ClothNet's garment codes against the true ones (module docstring).

    Args:
        net: ClothNet, in eval mode.
        dataset: A synthetic data set (``load_dataset("synthetic", ...)``, no augmentation).
        body: The Anny model the data set was made with.
        assets: The cloth model the codes belong to.
        limit: The first ``limit`` people (or samples without ``one_per_person``).
        one_per_person: Each person's first sample only, so the people are independent.
        resolution: Decoding grid resolution.
        samples: Surface samples per mesh for the Chamfer distance.
        progress: Show a progress bar.
        baseline: Another ClothNet (eval mode) whose codes are decoded on the same people
            and compared (module docstring); its figures do not change the others'.

    Returns:
        ``{"people", "resolution", "garments": {garment: {"people", "clothnet_mm",
        "mean_garment_mm", "difference_mm" (ClothNet's minus the mean garment's),
        "stderr" (its paired bootstrap error over the people), "closer_share" (the share
        of people whose ClothNet garment is the closer), "code_spread", "code_correlation"
        (:func:`code_agreement`)}}}``; distances are means over the people wearing the
        garment, for whom every decode gave a surface. With ``baseline`` each garment
        also holds ``"baseline": {"people", "clothnet_mm", "baseline_mm",
        "difference_mm" (ClothNet's minus the baseline's), "stderr" (paired, over the
        people), "closer_share" (of people whose ClothNet garment is the closer),
        "baseline_code_spread", "baseline_code_correlation"}``, over the people for whom
        the baseline's decode gave a surface too.

    Raises:
        ValueError: A sample's ground truth names no such person, or holds no code.
    """
    root, split = Path(dataset.root), dataset.split  # type: ignore[attr-defined]
    recon = ReconConfig(resolution=resolution)
    chosen = _chosen(dataset, limit, one_per_person)
    rows: dict[str, list[tuple[float, float, str]]] = {g: [] for g in FIDELITY_GARMENTS}
    codes: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {g: [] for g in FIDELITY_GARMENTS}
    # the baseline's: (ClothNet mm, baseline mm, person) and (baseline code, true code)
    base_rows: dict[str, list[tuple[float, float, str]]] = {g: [] for g in FIDELITY_GARMENTS}
    base_codes: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {
        g: [] for g in FIDELITY_GARMENTS}
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(chosen), unit="person", desc="garment fidelity")
    for i in chosen:
        s = dataset[i]
        _, person = true_person(root, split, s)
        worn = [g for g in person["garments"] if g["type"] in FIDELITY_GARMENTS]
        if worn:
            with torch.no_grad():
                image = collate([s], num_points=max(1, s.num_points))["image"]
                out = net(image)
                base_out = None if baseline is None else baseline(image)
            betas = tuple(float(person["betas"][k]) for k in body.shape_names)
            shape = BodyShape(person["gender"], betas)
        for g in worn:
            name = g["type"]
            if g.get("code") is None:
                raise ValueError(f"{root}: sample {s.meta['ann_id']}: its {name} has no code "
                                 "(data written without the cloth model's files)")
            code = torch.tensor(g["code"], dtype=torch.float32)
            n_cut = out.z_cut[name].shape[1]
            codes[name].append((torch.cat([out.z_cut[name][0], out.z_style[name][0]]).numpy(),
                                code.numpy()))
            can = body.canonical(shape, garment_config(name).canonical_pose)
            truth, ours, mean = (
                decode_garment(assets, name, can, z_cut, z_style, recon)[0]
                for z_cut, z_style in ((code[:n_cut], code[n_cut:]),
                                       (out.z_cut[name][0], out.z_style[name][0]),
                                       (torch.zeros(n_cut), torch.zeros(len(code) - n_cut))))
            if min(len(truth[1]), len(ours[1]), len(mean[1])) == 0:
                continue
            who = str(s.meta.get("person", i))
            ours_mm = surface_chamfer_mm(ours, truth, samples)
            rows[name].append((ours_mm, surface_chamfer_mm(mean, truth, samples), who))
            if base_out is not None:
                z_cut, z_style = base_out.z_cut[name][0], base_out.z_style[name][0]
                base_codes[name].append((torch.cat([z_cut, z_style]).numpy(), code.numpy()))
                theirs = decode_garment(assets, name, can, z_cut, z_style, recon)[0]
                if len(theirs[1]):
                    base_rows[name].append((ours_mm, surface_chamfer_mm(theirs, truth, samples),
                                            who))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    garments = {}
    for g, r in rows.items():
        if not r:
            continue
        ours_mm = np.array([x[0] for x in r])
        mean_mm = np.array([x[1] for x in r])
        garments[g] = {"people": len(r), "clothnet_mm": float(ours_mm.mean()),
                       "mean_garment_mm": float(mean_mm.mean()),
                       "difference_mm": float((ours_mm - mean_mm).mean()),
                       "stderr": mean_difference_stderr(ours_mm, mean_mm,
                                                        keys=[x[2] for x in r]),
                       "closer_share": float((ours_mm < mean_mm).mean()),
                       **code_agreement(np.array([c[0] for c in codes[g]]),
                                        np.array([c[1] for c in codes[g]]))}
        if baseline is not None:
            garments[g]["baseline"] = _against_baseline(base_rows[g], base_codes[g])
    return {"people": len(chosen), "resolution": resolution, "garments": garments}


def _against_baseline(rows: list[tuple[float, float, str]],
                      codes: list[tuple[np.ndarray, np.ndarray]]) -> dict[str, Any]:
    """One garment's comparison with the baseline network (:func:`garment_fidelity`'s
    ``"baseline"`` entry) from its ``(ClothNet mm, baseline mm, person)`` rows and the
    baseline's ``(code, true code)`` pairs."""
    agreement = code_agreement(np.array([c[0] for c in codes]),
                               np.array([c[1] for c in codes])) if codes else {
        "code_spread": None, "code_correlation": None}
    out: dict[str, Any] = {"people": len(rows), "clothnet_mm": None, "baseline_mm": None,
                           "difference_mm": None, "stderr": None, "closer_share": None,
                           "baseline_code_spread": agreement["code_spread"],
                           "baseline_code_correlation": agreement["code_correlation"]}
    if rows:
        ours = np.array([r[0] for r in rows])
        theirs = np.array([r[1] for r in rows])
        out.update(clothnet_mm=float(ours.mean()), baseline_mm=float(theirs.mean()),
                   difference_mm=float((ours - theirs).mean()),
                   stderr=mean_difference_stderr(ours, theirs, keys=[r[2] for r in rows]),
                   closer_share=float((ours < theirs).mean()))
    return out
