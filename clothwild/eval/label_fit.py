"""Codes fitted to a person's own labels: how far the training loss can take BCC.

ClothNet regresses latent codes from the image and is trained with the DensePose-based
loss (ClothWild, ECCV 2022, Sec. 4.1, Eq. 3), which scores codes against the person's
cloth labels on the body. Fitting each test person's codes directly to that person's own
labels with the same loss gives the BCC that a regressor could reach if it found the
loss's optimum for every image, with this cloth model, this query grid and these labels.
The gap between the network's BCC and this one is what the regressor misses; the gap
between this one and 1 is what the loss, the cloth model and the labels allow.

The fit (:func:`fit_codes_to_labels`): for the garments the labels show (the existence
targets of the loss), Adam on ``sum_b sum_i L_i(b)`` over every DensePose point of the
person, plus ``weight_reg`` times the mean square of each present garment's code, from
given starting codes (the network's, or the mean garment ``z = 0``). The loss is a sum
over people and Adam works per element, so a batch fits each person exactly as alone
(hence a per-person code term rather than :func:`clothwild.train.losses.regulariser_loss`,
whose means over the batch would tie each person's weight to the batch size).

Not in the paper: a diagnostic of the training setup (``clothwild eval clothnet
--label-fit STEPS``). It reads the test labels, so its BCC is a ceiling, not a method.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import torch
from torch import Tensor

from clothwild.cloth.decoder import ClothDecoder
from clothwild.cloth.train import frozen_weights
from clothwild.names import GARMENTS, Garment
from clothwild.train.losses import CanonicalBatch, LossConfig, densepose_loss

__all__ = ["LabelFitConfig", "fit_codes_to_labels"]


@dataclass(frozen=True)
class LabelFitConfig:
    """Settings of :func:`fit_codes_to_labels`.

    Attributes:
        steps: Adam steps.
        lr: Adam learning rate (the codes are whitened: unit scale per dimension).
        weight_reg: Weight of each present garment's mean square code (the shipped
            training's ``weight_reg``).
    """

    steps: int = 60
    lr: float = 0.03
    weight_reg: float = 1e-4

    def __post_init__(self) -> None:
        """Check the values.

        Raises:
            ValueError: For ``steps < 0``, ``lr <= 0`` or ``weight_reg < 0``.
        """
        if self.steps < 0 or not self.lr > 0 or self.weight_reg < 0:
            raise ValueError(f"LabelFitConfig: steps={self.steps} (>= 0), lr={self.lr} "
                             f"(> 0), weight_reg={self.weight_reg} (>= 0) expected")


def fit_codes_to_labels(
    z_cut: Mapping[Garment, Tensor], z_style: Mapping[Garment, Tensor], present: Tensor,
    labels: Tensor, decoders: Mapping[Garment, ClothDecoder],
    bodies: Mapping[Garment, CanonicalBatch], loss: LossConfig = LossConfig(),
    config: LabelFitConfig = LabelFitConfig(),
) -> tuple[dict[Garment, Tensor], dict[Garment, Tensor]]:
    """Fit the codes of the present garments to the per-vertex labels (module docstring).

    Args:
        z_cut: Garment -> ``(B, n_cut)`` starting codes (shoes ``(B, 0)``).
        z_style: Garment -> ``(B, n_style)``.
        present: ``(B, 5)`` bool, the garments to fit per person (order of
            :data:`clothwild.names.GARMENTS`).
        labels: ``(B, V)`` per-vertex cloth labels
            (:class:`clothwild.train.labels.VertexLabels` ``.cloth``).
        decoders: Garment -> decoder; only these garments are fitted (their parameters
            are left untouched).
        bodies: Garment -> the people's canonical bodies (every garment of ``decoders``).
        loss: The loss settings (per-garment ``tau``, ``d_max``; the query grid).
        config: Fit settings.

    Returns:
        ``(z_cut, z_style)``: new tensors for every garment of the inputs; garments not in
        ``decoders`` and absent people keep their starting codes.

    Raises:
        ValueError: If ``present`` is not ``(B, 5)``.
    """
    b = labels.shape[0]
    if tuple(present.shape) != (b, len(GARMENTS)):
        raise ValueError(f"present must be ({b}, {len(GARMENTS)}), got {tuple(present.shape)}")
    out_cut = {g: z.detach().clone() for g, z in z_cut.items()}
    out_style = {g: z.detach().clone() for g, z in z_style.items()}
    fitted = [g for g in decoders if bool(present[:, GARMENTS.index(g)].any())]
    if not fitted or config.steps == 0:
        return out_cut, out_style
    cut = {g: out_cut[g].float().clone().requires_grad_(True) for g in fitted}
    style = {g: out_style[g].float().clone().requires_grad_(True) for g in fitted}
    mask = {g: present[:, GARMENTS.index(g)].float() for g in fitted}
    params = [cut[g] for g in fitted if cut[g].shape[1]] + [style[g] for g in fitted]
    optimizer = torch.optim.Adam(params, lr=config.lr)
    decs = {g: decoders[g] for g in fitted}
    with frozen_weights(*decs.values()):
        for _ in range(config.steps):
            per = densepose_loss(cut, style, decs, bodies, labels, loss)
            total = sum(v.sum() for v in per.values())
            for g in fitted:
                z = torch.cat([cut[g], style[g]], dim=1)
                total = total + config.weight_reg * (mask[g] * z.square().mean(1)).sum()
            optimizer.zero_grad(set_to_none=True)
            total.backward()
            optimizer.step()
    for g in fitted:
        keep = mask[g].bool()[:, None]
        out_cut[g] = torch.where(keep, cut[g].detach(), out_cut[g].float()).to(out_cut[g].dtype)
        out_style[g] = torch.where(keep, style[g].detach(),
                                   out_style[g].float()).to(out_style[g].dtype)
    return out_cut, out_style
