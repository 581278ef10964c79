"""Refitting ClothNet's gender head on frozen backbone features (a clothwild stage).

Not in the paper: the release learns ``gender_cls_layer`` jointly with everything else,
at the loss weight 0.01 (REFERENCE.md §4), and so does clothwild's training
(:mod:`clothwild.train.loop`). After that training the head is a linear map of the
backbone's pooled feature that SGD has not converged (on clothwild's synthetic data the
shipped network's gender loss was still about 0.4 at the end). This stage keeps the
backbone and every other head as they are and solves for the gender head alone: a
two-class logistic regression on the features of the training split (no augmentation),
with an L2 penalty, by L-BFGS in standardised feature coordinates; the standardisation
is folded back into the layer's weight and bias exactly. Codes, existence and the
ClothWild loss are untouched, so every other figure of the network stays the same.

``clothwild train gender-head --init W --data synthetic:DIR:train -o OUT`` runs it
(:func:`refit_gender_head`).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from clothwild.data.sample import Sample
from clothwild.net.clothnet import ClothNet

__all__ = ["GenderHeadConfig", "backbone_features", "fit_gender_head", "refit_gender_head"]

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
    loader = torch.utils.data.DataLoader(_Images(dataset, n), batch_size=batch_size,
                                         num_workers=workers)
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
