"""Refitting ClothNet's linear heads on frozen backbone features (clothwild stages).

Neither is in the paper; both keep the backbone as it is and solve for some of the linear
heads in closed form (or by a convex fit) on the pooled features of a training split,
without augmentation. The standardisation of the features is folded back into each
layer's weight and bias exactly.

**Gender head** (:func:`refit_gender_head`). The release learns ``gender_cls_layer``
jointly with everything else, at the loss weight 0.01 (REFERENCE.md §4), and so does
clothwild's training (:mod:`clothwild.train.loop`). After that training the head is a
linear map of the backbone's pooled feature that SGD has not converged (on clothwild's
synthetic data the shipped network's gender loss was still about 0.4 at the end). The
refit solves a two-class logistic regression with an L2 penalty by L-BFGS in
standardised feature coordinates. Codes, existence and the ClothWild loss are untouched.
``clothwild train gender-head --init W --data synthetic:DIR:train -o OUT`` runs it.

**Code heads** (:func:`refit_code_heads`). A deviation from the paper, possible only on
synthetic data: the paper's ClothNet learns its codes from 2D labels alone (the
DensePose-based loss, Eq. 2, and the regulariser), because the real training sets have
no 3D garments. On clothwild's synthetic data every garment's true code is known
(:mod:`clothwild.synth.writer`), and the network trained with the paper's loss gives
codes that barely follow it (:mod:`clothwild.eval.garment_fidelity`: correlation
0.08-0.31): the loss teaches coverage, not shape. This stage replaces each garment's
``z_cut_*`` / ``z_style_*`` layers by the ridge regression of the true codes on the
features of the people wearing that garment, ``min |X W - Z|^2 / N + l2 |W|^2`` in
standardised coordinates, with ``l2`` chosen per garment among
:attr:`CodeHeadConfig.l2` by the code error on held-out people. ``blend`` < 1 keeps part
of the trained head (``blend * ridge + (1 - blend) * trained``, again a linear layer).
Existence and gender are untouched. ``clothwild train code-heads --init W --data
synthetic:DIR:train --val DIR:val -o OUT`` runs it.

:func:`gender_head_run` and :func:`code_heads_run` are the two commands without the CLI:
the weights, the people, the refit, and the weights and record written together.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from clothwild.data.sample import Sample
from clothwild.names import GARMENTS, check_garment
from clothwild.net.clothnet import ClothNet

__all__ = ["CodeHeadConfig", "GenderHeadConfig", "backbone_features", "code_heads_run",
           "fit_code_head", "fit_gender_head", "gender_head_run", "refit_code_heads",
           "refit_gender_head", "true_codes"]

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class GenderHeadConfig:
    """Settings of the gender head refit.

    Attributes:
        l2: Penalty ``l2 * |W|^2`` on the weights in standardised feature coordinates
            (the bias is free), added to the mean cross-entropy.
        max_iter: L-BFGS iterations.
        batch_size: People per backbone call while extracting features.
        workers: Data-loader processes for the extraction.
        limit: Use only the first ``limit`` people of the data set.
    """

    l2: float = 1e-3
    max_iter: int = 300
    batch_size: int = 32
    workers: int = 1
    limit: int | None = None

    def __post_init__(self) -> None:
        if not (self.l2 >= 0 and np.isfinite(self.l2)):
            raise ValueError(f"l2: expected a finite value >= 0, got {self.l2!r}")
        for name in ("max_iter", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected >= 1, got {getattr(self, name)!r}")
        if self.workers < 0:
            raise ValueError(f"workers: expected >= 0, got {self.workers!r}")


class _Images(torch.utils.data.Dataset):
    """``(image (3, H, W), gender)`` of a data set's people."""

    def __init__(self, dataset: Sequence[Sample], n: int) -> None:
        self.dataset, self.n = dataset, n

    def __len__(self) -> int:
        return self.n

    def __getitem__(self, i: int) -> tuple[torch.Tensor, int]:
        s = self.dataset[i]
        return torch.from_numpy(np.ascontiguousarray(s.image)).permute(2, 0, 1), int(s.gender)


@torch.no_grad()
def backbone_features(net: ClothNet, dataset: Sequence[Sample], batch_size: int = 32,
                      workers: int = 1, limit: int | None = None, progress: bool = False
                      ) -> tuple[np.ndarray, np.ndarray]:
    """The backbone's pooled feature of every person (network in eval mode).

    Returns:
        ``(features (N, F) float32, gender (N,) int64)`` (gender ``-1`` unknown, ``0``
        male, ``1`` female).
    """
    net.eval()
    n = len(dataset) if limit is None else min(int(limit), len(dataset))
    from clothwild.train.loop import loader_worker_init

    loader = torch.utils.data.DataLoader(_Images(dataset, n), batch_size=batch_size,
                                         num_workers=workers,
                                         worker_init_fn=loader_worker_init if workers else None)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n, unit="person", desc="features", dynamic_ncols=True)
    feats, genders = [], []
    for image, gender in loader:
        feats.append(net.backbone(image).float().numpy())
        genders.append(gender.numpy().astype(np.int64))
        if bar is not None:
            bar.update(len(gender))
    if bar is not None:
        bar.close()
    if not feats:
        raise ValueError("no people to extract features from")
    return np.concatenate(feats), np.concatenate(genders)


def fit_gender_head(features: np.ndarray, gender: np.ndarray, l2: float = 1e-3,
                    max_iter: int = 300) -> tuple[torch.Tensor, torch.Tensor]:
    """Two-class logistic regression (male, female) on features (see the module docstring).

    Args:
        features: ``(N, F)`` features.
        gender: ``(N,)`` ``0`` male, ``1`` female; ``-1`` (unknown) rows are left out.
        l2: Weight penalty in standardised coordinates.
        max_iter: L-BFGS iterations.

    Returns:
        ``(weight (2, F), bias (2,))`` float32 for ``nn.Linear(F, 2)``: logits
        ``features @ weight.T + bias``.

    Raises:
        ValueError: On mismatched shapes or without people of both genders.
    """
    x = np.asarray(features, dtype=np.float64)
    y = np.asarray(gender).reshape(-1)
    if x.ndim != 2 or len(x) != len(y):
        raise ValueError(f"features (N, F) and gender (N,) expected, got {x.shape} and "
                         f"{y.shape}")
    keep = y >= 0
    x, y = x[keep], y[keep]
    if not ((y == 0).any() and (y == 1).any()):
        raise ValueError("the gender head needs people of both genders")
    mu, sd = x.mean(0), x.std(0)
    sd[sd < 1e-12] = 1.0  # constant features carry nothing
    xs = torch.from_numpy((x - mu) / sd)
    target = torch.from_numpy(y.astype(np.float64))
    # one logit difference d = f . w + c; the two-class head holds (-d/2, +d/2)
    w = torch.zeros(x.shape[1], dtype=torch.float64, requires_grad=True)
    c = torch.zeros(1, dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([w, c], max_iter=max_iter, tolerance_grad=1e-9,
                            tolerance_change=1e-12, history_size=20,
                            line_search_fn="strong_wolfe")

    def closure() -> torch.Tensor:
        opt.zero_grad()
        loss = torch.nn.functional.binary_cross_entropy_with_logits(xs @ w + c, target)
        loss = loss + l2 * (w * w).sum()
        loss.backward()
        return loss

    opt.step(closure)
    w_raw = w.detach().numpy() / sd
    c_raw = float(c.detach()) - float(w_raw @ mu)
    weight = torch.from_numpy(np.stack([-w_raw / 2, w_raw / 2])).float()
    bias = torch.tensor([-c_raw / 2, c_raw / 2], dtype=torch.float32)
    return weight, bias


def _accuracy(features: np.ndarray, gender: np.ndarray, weight: torch.Tensor,
              bias: torch.Tensor) -> float | None:
    known = gender >= 0
    if not known.any():
        return None
    logits = torch.from_numpy(features[known]).float() @ weight.T + bias
    return float((logits.argmax(1).numpy() == gender[known]).mean())


def refit_gender_head(net: ClothNet, train: Sequence[Sample],
                      config: GenderHeadConfig = GenderHeadConfig(),
                      val: Sequence[Sample] | None = None, progress: bool = False
                      ) -> dict[str, float | int | None]:
    """Replace ``net``'s gender head (in place) by the refit one.

    Args:
        net: The trained network.
        train: People to fit on (without augmentation).
        config: Settings.
        val: Optional held-out people, for the accuracies before and after.
        progress: Progress bars.

    Returns:
        ``{"people", "train_acc_before", "train_acc_after", "val_people",
        "val_acc_before", "val_acc_after"}``.
    """
    layer = net.cloth_net.gender_cls_layer[0]
    old_w, old_b = layer.weight.detach().clone(), layer.bias.detach().clone()
    f, g = backbone_features(net, train, config.batch_size, config.workers, config.limit,
                             progress)
    weight, bias = fit_gender_head(f, g, config.l2, config.max_iter)
    out: dict[str, float | int | None] = {
        "people": int((g >= 0).sum()), "train_acc_before": _accuracy(f, g, old_w, old_b),
        "train_acc_after": _accuracy(f, g, weight, bias)}
    if val is not None:
        fv, gv = backbone_features(net, val, config.batch_size, config.workers, None,
                                   progress)
        out.update(val_people=int((gv >= 0).sum()),
                   val_acc_before=_accuracy(fv, gv, old_w, old_b),
                   val_acc_after=_accuracy(fv, gv, weight, bias))
    with torch.no_grad():
        layer.weight.copy_(weight)
        layer.bias.copy_(bias)
    logger.info("gender head refit: %s", out)
    return out


@dataclass(frozen=True)
class CodeHeadConfig:
    """Settings of the code heads' refit (module docstring).

    Attributes:
        l2: Candidate penalties ``l2 * |W|^2`` in standardised feature coordinates, added
            to the mean squared code error; with several, each garment takes the one whose
            code error on the held-out people is lowest.
        blend: The new head is ``blend * ridge + (1 - blend) * trained`` (1: the ridge
            regression alone).
        garments: Garment types whose heads are refit (the others stay).
        min_people: A garment worn by fewer training people keeps its trained head.
        batch_size: People per backbone call while extracting features.
        workers: Data-loader processes for the extraction.
        limit: Use only the first ``limit`` samples of the training set.
    """

    l2: tuple[float, ...] = (1e-3, 1e-2, 1e-1, 1.0, 10.0)
    blend: float = 1.0
    garments: tuple[str, ...] = GARMENTS
    min_people: int = 2
    batch_size: int = 32
    workers: int = 1
    limit: int | None = None

    def __post_init__(self) -> None:
        if not self.l2:
            raise ValueError("l2: expected one or more strengths to choose from, got none")
        if not all(x >= 0 and np.isfinite(x) for x in self.l2):
            raise ValueError(f"l2: expected finite values >= 0, got {self.l2!r}")
        if not 0.0 <= self.blend <= 1.0:
            raise ValueError(f"blend: expected a value in [0, 1], got {self.blend!r}")
        for g in self.garments:
            check_garment(g)
        for name in ("batch_size", "min_people"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: expected >= 1, got {getattr(self, name)!r}")
        if self.workers < 0:
            raise ValueError(f"workers: expected >= 0, got {self.workers!r}")


@dataclass(frozen=True)
class _Meta:
    """A sample's ``meta`` alone (what :func:`clothwild.eval.clothnet.true_person` reads)."""

    meta: dict


def true_codes(dataset: Sequence[Sample], limit: int | None = None
               ) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The true codes of a synthetic data set's garments, by garment type.

    Args:
        dataset: A synthetic data set written with its garments' codes.
        limit: Only the first ``limit`` samples.

    Returns:
        Garment -> ``(rows (M,) int64, codes (M, D) float32)``: the samples (positions in
        the data set) whose person wears the garment and their codes ``[z_cut, z_style]``.

    Raises:
        ValueError: A garment without its code (data written without the cloth model's
            files), naming the ground-truth file.
    """
    from pathlib import Path

    from clothwild.eval.clothnet import true_person

    root, split = Path(dataset.root), dataset.split  # type: ignore[attr-defined]
    n = len(dataset) if limit is None else min(int(limit), len(dataset))
    rows: dict[str, list[int]] = {}
    codes: dict[str, list[list[float]]] = {}
    records = getattr(dataset, "records", None)  # their meta, without reading pixels
    for i in range(n):
        s = dataset[i] if records is None else _Meta(records[i].meta)
        _, person = true_person(root, split, s)  # type: ignore[arg-type]
        for g in person["garments"]:
            if g.get("code") is None:
                raise ValueError(f"{root / 'gt' / split}: sample {s.meta['ann_id']}: its "
                                 f"{g['type']} has no code (data written without the cloth "
                                 "model's files)")
            rows.setdefault(g["type"], []).append(i)
            codes.setdefault(g["type"], []).append(g["code"])
    return {g: (np.asarray(rows[g], np.int64), np.asarray(codes[g], np.float32))
            for g in rows}


def fit_code_head(features: np.ndarray, codes: np.ndarray, l2: Sequence[float]
                  ) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """Ridge regression of codes on features, for each penalty in ``l2``.

    Solves ``min_W,b |X_s W + b - Z|^2 / N + l2 |W|^2`` with ``X_s`` the standardised
    features (the bias free), through one eigendecomposition of ``X_s^T X_s / N``.

    Args:
        features: ``(N, F)``.
        codes: ``(N, D)`` target codes.
        l2: Penalties.

    Returns:
        One ``(weight (D, F), bias (D,))`` float32 per penalty, for ``nn.Linear(F, D)`` on
        the raw features.

    Raises:
        ValueError: On mismatched shapes or fewer than 2 rows.
    """
    x = np.asarray(features, dtype=np.float64)
    z = np.asarray(codes, dtype=np.float64)
    if x.ndim != 2 or z.ndim != 2 or len(x) != len(z):
        raise ValueError(f"features (N, F) and codes (N, D) expected, got {x.shape} and "
                         f"{z.shape}")
    if len(x) < 2:
        raise ValueError(f"the ridge regression needs at least 2 rows, got {len(x)}")
    mu, sd = x.mean(0), x.std(0)
    sd[sd < 1e-12] = 1.0  # constant features carry nothing
    xs = (x - mu) / sd
    z_mean = z.mean(0)
    evals, evecs = np.linalg.eigh(xs.T @ xs / len(x))
    proj = evecs.T @ (xs.T @ (z - z_mean) / len(x))  # (F, D) in the eigenbasis
    out = []
    for lam in l2:
        w_s = evecs @ (proj / (np.clip(evals, 0.0, None) + float(lam))[:, None])  # (F, D)
        weight = (w_s / sd[:, None]).T  # (D, F) on the raw features
        bias = z_mean - weight @ mu
        out.append((torch.from_numpy(weight).float(), torch.from_numpy(bias).float()))
    return out


def _code_layers(net: ClothNet, garment: str) -> list[torch.nn.Linear]:
    """The linear layers of a garment's code, in ``[z_cut, z_style]`` order."""
    heads = net.cloth_net
    names = [f"z_cut_{garment}", f"z_style_{garment}"]
    return [getattr(heads, n)[0] for n in names if hasattr(heads, n)]


def _head(net: ClothNet, garment: str) -> tuple[torch.Tensor, torch.Tensor]:
    layers = _code_layers(net, garment)
    return (torch.cat([la.weight.detach() for la in layers]).clone(),
            torch.cat([la.bias.detach() for la in layers]).clone())


def _predict(features: np.ndarray, weight: torch.Tensor, bias: torch.Tensor) -> np.ndarray:
    return (torch.from_numpy(features).float() @ weight.T + bias).numpy()


def _code_scores(predicted: np.ndarray, true: np.ndarray) -> dict[str, float | None]:
    from clothwild.eval.garment_fidelity import code_agreement

    agree = code_agreement(predicted, true)
    return {"mse": float(((predicted - true) ** 2).mean()),
            "correlation": agree["code_correlation"], "spread": agree["code_spread"]}


def refit_code_heads(net: ClothNet, train: Sequence[Sample],
                     config: CodeHeadConfig = CodeHeadConfig(),
                     val: Sequence[Sample] | None = None, progress: bool = False,
                     features: tuple[np.ndarray, np.ndarray | None] | None = None
                     ) -> dict[str, object]:
    """Replace ``net``'s code heads (in place) by the ridge regressions (module docstring).

    Args:
        net: The trained network.
        train: Synthetic people with their garments' codes, to fit on (no augmentation).
        config: Settings.
        val: Held-out synthetic people with codes: choose ``l2`` and score the codes
            before and after. Required when ``config.l2`` holds several candidates.
        progress: Progress bars.
        features: The backbone features of ``train`` (its first ``config.limit``
            samples) and of ``val`` (:func:`backbone_features`), when already extracted:
            several settings can then be tried without extracting them again.

    Returns:
        ``{"people", "val_people", "garments": {garment: {"train_people", "l2",
        "val_people", "val_mse_by_l2", "before": {"mse", "correlation", "spread"},
        "after": {...}}}, "kept": [garment, ...]}``
        (``before`` / ``after`` on the held-out people, ``None`` without ``val``); a
        garment fewer than ``config.min_people`` in ``train`` wear keeps its head and is
        listed under ``"kept"`` instead; one nobody in ``val`` wears takes the first
        ``l2``.

    Raises:
        ValueError: Several ``l2`` without ``val``, or data without codes.
    """
    if val is None and len(config.l2) > 1:
        raise ValueError(f"choosing l2 among {list(config.l2)} needs held-out people (val)")
    codes = true_codes(train, config.limit)
    n = len(train) if config.limit is None else min(int(config.limit), len(train))
    if features is None:
        f, _ = backbone_features(net, train, config.batch_size, config.workers, n, progress)
        fv = None if val is None else backbone_features(
            net, val, config.batch_size, config.workers, None, progress)[0]
    else:
        f, fv = features
        if len(f) != n or (val is not None and (fv is None or len(fv) != len(val))):
            raise ValueError(f"features: expected {n} training rows and "
                             f"{None if val is None else len(val)} held-out rows")
    codes_v = None if val is None else true_codes(val)
    out: dict[str, object] = {"people": n, "val_people": None if val is None else len(val),
                              "garments": {}, "kept": []}
    for g in config.garments:
        if g not in codes or len(codes[g][0]) < config.min_people:
            out["kept"].append(g)  # type: ignore[attr-defined]
            continue
        rows, z = codes[g]
        old_w, old_b = _head(net, g)
        fits = fit_code_head(f[rows], z, config.l2)
        fits = [(config.blend * w + (1 - config.blend) * old_w,
                 config.blend * b + (1 - config.blend) * old_b) for w, b in fits]
        entry: dict[str, object] = {"train_people": len(rows), "l2": config.l2[0],
                                    "val_people": None, "before": None, "after": None}
        choice = 0
        if fv is not None and codes_v is not None and g in codes_v:
            rows_v, z_v = codes_v[g]
            errors = [float(((_predict(fv[rows_v], w, b) - z_v) ** 2).mean())
                      for w, b in fits]
            choice = int(np.argmin(errors))
            entry.update(l2=config.l2[choice], val_people=len(rows_v),
                         val_mse_by_l2=dict(zip(map(str, config.l2), errors, strict=True)),
                         before=_code_scores(_predict(fv[rows_v], old_w, old_b), z_v),
                         after=_code_scores(_predict(fv[rows_v], *fits[choice]), z_v))
        weight, bias = fits[choice]
        with torch.no_grad():
            start = 0
            for layer in _code_layers(net, g):
                size = layer.out_features
                layer.weight.copy_(weight[start:start + size])
                layer.bias.copy_(bias[start:start + size])
                start += size
        out["garments"][g] = entry  # type: ignore[index]
    logger.info("code heads refit: %s", out)
    return out


# ----------------------------------------------------------------------------- runs


def _refit_inputs(init: str | os.PathLike[str], data: Any, val: str | None
                  ) -> tuple[ClothNet, Any, Any]:
    """``(net, train people, held-out people or None)`` of a head refit: the ``init``
    weights, ``data`` (a :class:`~clothwild.train.loop.DataSource` or
    ``NAME:DIR[:SPLIT]``, split default train) and ``val`` (``[NAME:]DIR[:SPLIT]``, split
    default val: held-out people that choose settings, never the test split's), all
    without augmentation."""
    from clothwild.data import load_dataset
    from clothwild.train.loop import load_clothnet_weights

    data = _source(data)
    if not isinstance(init, str | os.PathLike) or not os.fspath(init):
        raise ValueError(f"init: expected the trained ClothNet weights' path, got {init!r}")
    net = load_clothnet_weights(init)
    train = load_dataset(data.name, data.root, data.split or "train", augment=False,
                         **data.options)
    held = None
    if val:
        from clothwild.eval.runs import parse_data_source

        name, root, split = parse_data_source(val, "val", "--val")
        held = load_dataset(name, root, split, augment=False)
    return net, train, held


def _check_out(out: str | os.PathLike[str], name: str) -> None:
    """``ValueError`` unless a refit can write ``clothnet.pt`` and ``name`` into ``out``
    (checked before the weights and the data are read)."""
    from clothwild.io.atomic import check_writable_folder

    folder = check_writable_folder(out)
    for f in ("clothnet.pt", name):
        if (folder / f).is_dir():
            raise ValueError(f"{folder / f}: a folder; expected the refit's file there")


def _write_refit(out: str | os.PathLike[str], net: ClothNet, name: str,
                 doc: dict[str, Any]) -> Path:
    """Write a head refit's ``clothnet.pt`` and its ``name`` record into ``out``, both or
    neither; returns the weights' path."""
    import json

    from clothwild.io.atomic import atomic_write_files
    from clothwild.train.loop import clothnet_weights_bytes

    paths = atomic_write_files(out, {"clothnet.pt": clothnet_weights_bytes(net),
                                     name: (json.dumps(doc, indent=2) + "\n").encode()})
    return paths[0]


def _source(data: Any) -> Any:
    """``data`` as a :class:`~clothwild.train.loop.DataSource` (``NAME:DIR[:SPLIT]``
    parsed), or ``ValueError``."""
    from clothwild.train.loop import DataSource

    if isinstance(data, str):
        return DataSource.parse(data)
    if not isinstance(data, DataSource) or not all(
            isinstance(v, str) and v for v in (data.name, data.root, data.split)):
        raise ValueError(f"data: expected a DataSource or NAME:DIR[:SPLIT], got {data!r:.60}")
    return data


def _source_text(data: Any) -> str:
    """``data`` as given (a string), or its ``NAME:DIR:SPLIT``."""
    d = _source(data)
    return data if isinstance(data, str) else ":".join((d.name, d.root, d.split))


def gender_head_run(init: str | os.PathLike[str], data: Any, out: str | os.PathLike[str],
                    config: GenderHeadConfig = GenderHeadConfig(), val: str | None = None,
                    threads: int | None = None, progress: bool = True) -> dict[str, Any]:
    """``clothwild train gender-head``: :func:`refit_gender_head` of the ``init`` weights
    on ``data``'s people (scored on ``val``'s before and after), written into ``out`` as
    ``clothnet.pt`` and ``gender_head.json``.

    Args:
        init: The trained ClothNet weights.
        data: The people to fit on: a :class:`~clothwild.train.loop.DataSource` or
            ``NAME:DIR[:SPLIT]``.
        out: The output folder.
        config: The refit's settings.
        val: Held-out people, ``[NAME:]DIR[:SPLIT]`` (split default val).
        threads: CPU threads.
        progress: A progress bar.

    Returns:
        The record written (``gender_head.json``) with ``weights``, the weights' path.

    Raises:
        ValueError: For a ``data`` or ``init`` that is no source or path, a config of
            another kind, a thread count below 1, or an output folder that cannot be
            written (a file, under one; its ``clothnet.pt`` or record a folder), all before
            the weights and the data are read.
    """
    source = _source_text(data)
    if not isinstance(config, GenderHeadConfig):
        raise ValueError(f"config: expected a GenderHeadConfig, got {config!r:.60}")
    _check_out(out, "gender_head.json")
    from clothwild.threads import torch_threads

    with torch_threads(threads):  # for the run; the caller's count comes back after it
        net, train, held = _refit_inputs(init, data, val)
        summary = refit_gender_head(net, train, config, val=held, progress=progress)
    doc = {"init": str(init), "data": source, "val": val,
           "config": {"l2": config.l2, "max_iter": config.max_iter, "limit": config.limit},
           **summary}
    return {**doc, "weights": str(_write_refit(out, net, "gender_head.json", doc))}


def code_heads_run(init: str | os.PathLike[str], data: Any, out: str | os.PathLike[str],
                   config: CodeHeadConfig = CodeHeadConfig(), val: str | None = None,
                   threads: int | None = None, progress: bool = True) -> dict[str, Any]:
    """``clothwild train code-heads``: :func:`refit_code_heads` of the ``init`` weights on
    the true codes of ``data``'s synthetic people (``l2`` chosen and the codes scored on
    ``val``'s), written into ``out`` as ``clothnet.pt`` and ``code_heads.json``.

    Args:
        init, out, threads, progress: As :func:`gender_head_run`.
        data: Synthetic people written with their garments' codes: a
            :class:`~clothwild.train.loop.DataSource` or ``synthetic:DIR[:SPLIT]``.
        config: The refit's settings.
        val: Held-out synthetic people, ``[synthetic:]DIR[:SPLIT]`` (split default val);
            needed to choose among several ``config.l2``.

    Returns:
        The record written (``code_heads.json``) with ``weights``, the weights' path.

    Raises:
        ValueError: For data other than synthetic, several penalties without ``val``, or
            what :func:`gender_head_run` refuses, all before the weights and the data are
            read.
    """
    source = _source_text(data)
    if not source.startswith("synthetic:"):
        raise ValueError(f"train code-heads: --data {source}: the true codes exist only in "
                         "clothwild's synthetic data (synthetic:DIR[:SPLIT])")
    if not isinstance(config, CodeHeadConfig):
        raise ValueError(f"config: expected a CodeHeadConfig, got {config!r:.60}")
    if val is None and len(config.l2) > 1:
        raise ValueError("train code-heads needs --val DIR[:SPLIT] (held-out synthetic "
                         "people) to choose among several --l2, or exactly one --l2")
    _check_out(out, "code_heads.json")
    from clothwild.threads import torch_threads

    with torch_threads(threads):  # for the run; the caller's count comes back after it
        net, train, held = _refit_inputs(init, data, val)
        summary = refit_code_heads(net, train, config, val=held, progress=progress)
    doc = {"init": str(init), "data": source, "val": val,
           "config": {"l2": list(config.l2), "blend": config.blend,
                      "garments": list(config.garments), "limit": config.limit},
           **summary}
    return {**doc, "weights": str(_write_refit(out, net, "code_heads.json", doc))}
