"""Test-time augmentation of ClothNet's gender (a clothwild addition; not in the paper).

The paper's ClothNet (Sec. 3.1) reads the gender from one crop. A person's gender does not
change when the picture is mirrored or the person box is drawn a little tighter or looser,
so clothwild's pipeline asks the network on several such *views* of the same person and
averages its answers: the mean of the per-view log-probabilities (the geometric mean of the
softmax probabilities). The latent codes and the existence come from the plain crop alone
(view 0), exactly as without augmentation: a mirrored view shows a mirrored garment, whose
codes are not the garment's.

Views: every box scale of :attr:`GenderTTA.scales` (about the crop centre: ``0.9`` shows
the middle 90% of the plain crop enlarged, ``1.1`` some context around it), each also
mirrored left-right when :attr:`GenderTTA.flip`. The default, 3 scales x 2 = 6 views, was
chosen on the synthetic *validation* split (never trained on, disjoint from the test
split; the stage-9 weights): gender accuracy 0.947 with the plain crop, 0.952 with the
mirror only, 0.947 with the three scales only, 0.956 with all six (paired +0.009 +- 0.003
over the people). The figures on the test split are the model card's.

Cost: one network pass per view and a warp per extra scale; on 2 CPU threads the six
views take about 0.09 s against 0.02 s for the plain crop (the photo pipeline's ClothNet
stage: about 0.15 s against 0.06 s). Cheaper sets are a :class:`GenderTTA` away; one of
them, the scales 0.9 and 1.0 with their mirrors (4 views, one warp), scored the same as
the six on the validation split (0.9556 against 0.9560), and the six were kept as chosen.

Tensors of views are ``(B, V, 3, H, W)``; the views after view 0 go through the network
in chunks.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import torch
from torch import Tensor

from clothwild.data.crop import CROP_HW, crop_with_affine
from clothwild.net.clothnet import ClothNet, ClothNetOutput

__all__ = ["GenderTTA", "average_gender_logits", "gender_over_views", "predict_with_gender_tta",
           "scaled_affine", "tta_views"]


@dataclass(frozen=True)
class GenderTTA:
    """Which views the gender is averaged over.

    Attributes:
        scales: Box scales of the views (``1.0``, the plain crop, must be one of them; it is
            view 0).
        flip: Also a left-right mirror image of every scale.
    """

    scales: tuple[float, ...] = (0.9, 1.0, 1.1)
    flip: bool = True

    def __post_init__(self) -> None:
        scales = tuple(float(s) for s in self.scales)
        if not scales or any(not np.isfinite(s) or s <= 0 for s in scales):
            raise ValueError(f"GenderTTA scales must be positive numbers, got {self.scales!r}")
        if 1.0 not in scales:
            raise ValueError(f"GenderTTA scales must include 1.0 (the plain crop), got "
                             f"{self.scales!r}")
        if len(set(scales)) != len(scales):
            raise ValueError(f"GenderTTA scales repeat: {self.scales!r}")
        object.__setattr__(self, "scales", scales)

    @property
    def views(self) -> tuple[tuple[float, bool], ...]:
        """``(scale, mirrored)`` per view; view 0 is ``(1.0, False)``."""
        rest = [(s, False) for s in self.scales if s != 1.0]
        if self.flip:
            rest += [(s, True) for s in self.scales]
        return ((1.0, False), *rest)

    @property
    def num_views(self) -> int:
        return len(self.views)


def scaled_affine(image_to_crop: np.ndarray, scale: float,
                  out_hw: tuple[int, int] = CROP_HW) -> np.ndarray:
    """The image-to-crop affine of the same crop with its box scaled by ``scale`` about the
    crop centre ``(W / 2, H / 2)`` (as :func:`clothwild.data.crop.box_to_crop_affine`'s
    ``scale``): ``x' = (A x - m) / scale + m``.

    Args:
        image_to_crop: ``(2, 3)`` affine of the plain crop.
        scale: ``> 1`` shows more context, ``< 1`` less.
        out_hw: Crop ``(H, W)``.

    Returns:
        ``(2, 3)`` float64 affine.
    """
    a = np.asarray(image_to_crop, dtype=np.float64).reshape(2, 3)
    m = np.array([out_hw[1] / 2.0, out_hw[0] / 2.0])
    return np.concatenate([a[:, :2] / scale, ((a[:, 2] - m) / scale + m)[:, None]], axis=1)


def tta_views(image: np.ndarray, image_to_crop: np.ndarray, config: GenderTTA = GenderTTA(),
              plain: np.ndarray | None = None, out_hw: tuple[int, int] = CROP_HW) -> np.ndarray:
    """The views of one person as network input.

    Args:
        image: ``(h, w, 3)`` uint8 source image.
        image_to_crop: ``(2, 3)`` affine of the plain crop (no augmentation).
        config: The views.
        plain: The plain crop ``(H, W, 3)`` float32 in ``[0, 1]`` if already made (used
            as view 0 and for its mirror instead of warping again).
        out_hw: Crop ``(H, W)``.

    Returns:
        ``(V, H, W, 3)`` float32 in ``[0, 1]``, in :attr:`GenderTTA.views` order.
    """
    crops: dict[float, np.ndarray] = {}
    for s in config.scales:
        if s == 1.0 and plain is not None:
            crops[s] = np.asarray(plain, dtype=np.float32)
        else:
            crops[s] = crop_with_affine(image, scaled_affine(image_to_crop, s, out_hw),
                                        out_hw=out_hw)
    return np.stack([crops[s][:, ::-1] if mirrored else crops[s]
                     for s, mirrored in config.views])


def average_gender_logits(logits: Tensor) -> Tensor:
    """``(B, V, 2)`` per-view gender logits -> ``(B, 2)`` mean log-probabilities (the
    softmax of the result is the normalised geometric mean of the views' probabilities)."""
    if logits.ndim != 3 or logits.shape[-1] != 2:
        raise ValueError(f"expected (B, V, 2) gender logits, got {tuple(logits.shape)}")
    return torch.log_softmax(logits, dim=-1).mean(dim=1)


def gender_over_views(net: ClothNet, plain_logits: Tensor, others: Tensor,
                      chunk: int = 8) -> Tensor:
    """The gender averaged over view 0 (whose logits are known) and the other views.

    Args:
        net: The network.
        plain_logits: ``(B, 2)`` gender logits of view 0.
        others: ``(B, V - 1, 3, H, W)`` the other views.
        chunk: Crops per network call.

    Returns:
        ``(B, 2)`` mean log-probabilities (:func:`average_gender_logits`).
    """
    b, v = others.shape[:2]
    if v == 0:
        return average_gender_logits(plain_logits[:, None])
    flat = others.reshape(b * v, *others.shape[2:])
    rest = torch.cat([net(c).gender_logits for c in flat.split(chunk)]).reshape(b, v, 2)
    return average_gender_logits(torch.cat([plain_logits[:, None], rest], dim=1))


def predict_with_gender_tta(net: ClothNet, views: Tensor, chunk: int = 8) -> ClothNetOutput:
    """ClothNet on ``(B, V, 3, H, W)`` views: codes and existence of view 0, the gender
    averaged over all views (:func:`gender_over_views`).

    Args:
        net: The network (eval mode is the caller's choice).
        views: ``(B, V, 3, H, W)`` float32 (:func:`tta_views`, channels first).
        chunk: Crops per network call.

    Returns:
        :class:`~clothwild.net.clothnet.ClothNetOutput` for the ``B`` people, its
        ``gender_logits`` the averaged log-probabilities (plain logits when ``V == 1``).
    """
    if views.ndim != 5:
        raise ValueError(f"expected (B, V, 3, H, W) views, got {tuple(views.shape)}")
    plain = net(views[:, 0])
    if views.shape[1] == 1:
        return plain
    return replace(plain, gender_logits=gender_over_views(net, plain.gender_logits,
                                                          views[:, 1:], chunk))
