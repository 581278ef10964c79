"""The release's person box processing, the 256x192 crop and the training augmentation.

Geometry (REFERENCE.md §1, the release's ``process_bbox`` / ``generate_patch_image``):

1. :func:`sanitize_box` clips an ``xywh`` box to the image (``x1 = max(0, x)``,
   ``x2 = min(W - 1, x1 + max(0, w - 1))``, likewise for ``y``) and refuses empty ones.
2. :func:`pad_box` grows the shorter side about the centre to aspect ratio
   ``w / h = 0.75`` (192 / 256), then scales both sides by 1.25.
3. :func:`box_to_crop_affine` maps the (augmented) box onto the ``(256, 192)`` crop: the
   box centre goes to the crop centre ``(W / 2, H / 2) = (96, 128)``, the box is scaled
   by ``1 / s`` (augmentation scale ``s``) and rotated by ``rot`` degrees about its
   centre. Pixel centres sit at integer coordinates (the OpenCV convention), so crop
   pixel ``(i, j)`` samples the image at ``crop_to_image @ [j, i, 1]``.

:func:`warp_affine` is a bilinear warp in numpy (no OpenCV); samples outside the image
read 0 (black), like ``cv2.warpAffine``'s constant border.

Augmentation (:class:`AugmentConfig`, :func:`sample_augment`; REFERENCE.md §4, the
release's ``get_aug_config``): scale ``1 + 0.25 * clip(n, -1, 1)``, rotation
``30 * clip(n, -2, 2)`` degrees (so within +-60) with probability 0.6, else 0, and a
per-channel colour factor uniform in ``[0.8, 1.2]``, with ``n`` standard normal, all drawn
from a ``numpy.random.Generator``. **No horizontal flip**: the paper lists one but the
release sets ``do_flip = False``, and flipping the DensePose targets correctly needs a
left/right vertex correspondence of the body model that made them (not available for
SMPL without its licensed files), so none is offered. In evaluation mode the parameters
are the identity and the generator is not touched.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "BOX_ASPECT",
    "BOX_SCALE",
    "CROP_HW",
    "AugmentConfig",
    "AugmentParams",
    "Crop",
    "apply_affine",
    "box_to_crop_affine",
    "check_box_in_image",
    "crop_person",
    "crop_with_affine",
    "invert_affine",
    "pad_box",
    "points_in_crop",
    "process_box",
    "sample_augment",
    "sanitize_box",
    "warp_affine",
]

#: The network input, ``(height, width)``.
CROP_HW: tuple[int, int] = (256, 192)
#: Box aspect ratio ``w / h`` after padding (192 / 256).
BOX_ASPECT = CROP_HW[1] / CROP_HW[0]
#: Context factor applied to the padded box.
BOX_SCALE = 1.25


# ----------------------------------------------------------------------------- boxes


def sanitize_box(box: np.ndarray, image_wh: tuple[int, int]) -> np.ndarray | None:
    """Clip an ``xywh`` box to the image as the release does; ``None`` if it is empty.

    Args:
        box: ``(4,)`` ``x, y, w, h``.
        image_wh: ``(width, height)`` of the image.

    Returns:
        ``(4,)`` float64 ``xywh`` (note the release's ``w - 1`` / ``h - 1``), or ``None``
        when ``w * h <= 0`` or the clipped box has no extent.
    """
    x, y, w, h = (float(v) for v in np.asarray(box, dtype=np.float64).reshape(4))
    width, height = image_wh
    x1, y1 = max(0.0, x), max(0.0, y)
    x2 = min(width - 1.0, x1 + max(0.0, w - 1.0))
    y2 = min(height - 1.0, y1 + max(0.0, h - 1.0))
    if not (w * h > 0 and x2 > x1 and y2 > y1):
        return None
    return np.array([x1, y1, x2 - x1, y2 - y1], dtype=np.float64)


def pad_box(box: np.ndarray, aspect: float = BOX_ASPECT, scale: float = BOX_SCALE) -> np.ndarray:
    """Pad ``box`` about its centre to ``w / h = aspect``, then scale it by ``scale``.

    Args:
        box: ``(4,)`` ``xywh`` with ``w, h > 0``.
        aspect: Target ``w / h`` (0.75).
        scale: Context factor (1.25).

    Returns:
        ``(4,)`` float64 ``xywh`` with the same centre.
    """
    x, y, w, h = (float(v) for v in np.asarray(box, dtype=np.float64).reshape(4))
    cx, cy = x + w / 2.0, y + h / 2.0
    if w > aspect * h:
        h = w / aspect
    elif w < aspect * h:
        w = h * aspect
    w, h = w * scale, h * scale
    return np.array([cx - w / 2.0, cy - h / 2.0, w, h], dtype=np.float64)


def check_box_in_image(box: np.ndarray, image_wh: tuple[int, int], where: str,
                       tolerance: float = 0.02) -> None:
    """Raise ``DataError`` (``where`` names the file and entry) unless the ``xywh`` box
    lies in the image, give or take ``tolerance`` of its size plus 2 pixels: a box of
    another convention (``[x1, y1, x2, y2]``) or of another image would crop the wrong
    pixels and map the parsing and DensePose points wrongly without a word."""
    from clothwild.data.sample import DataError

    x, y, w, h = (float(v) for v in np.asarray(box, np.float64).reshape(4))
    W, H = image_wh
    mx, my = tolerance * W + 2.0, tolerance * H + 2.0
    if x < -mx or y < -my or x + w > W + mx or y + h > H + my:
        raise DataError(f"{where}: box [x, y, w, h] = {[x, y, w, h]} reaches beyond the "
                        f"{W}x{H} image; expected a box inside it (is it [x1, y1, x2, y2]?)")


def process_box(box: np.ndarray, image_wh: tuple[int, int]) -> np.ndarray | None:
    """The release's ``process_bbox``: :func:`sanitize_box` then :func:`pad_box`.

    Args:
        box: ``(4,)`` raw ``xywh`` annotation box.
        image_wh: ``(width, height)`` of the image.

    Returns:
        ``(4,)`` float64 ``xywh``, or ``None`` for an empty box.
    """
    clean = sanitize_box(box, image_wh)
    return None if clean is None else pad_box(clean)


# ----------------------------------------------------------------------------- affines


def box_to_crop_affine(
    box: np.ndarray,
    out_hw: tuple[int, int] = CROP_HW,
    scale: float = 1.0,
    rot_deg: float = 0.0,
) -> np.ndarray:
    """The image-to-crop affine of the release's ``gen_trans_from_patch_cv``.

    With box centre ``c``, size ``(w, h) * scale`` and crop size ``(W, H)``:
    ``x_crop = D R(-rot) (x - c) + (W / 2, H / 2)`` with ``D = diag(W / (w s), H / (h s))``
    and ``R`` the image-plane rotation ``[[cos, -sin], [sin, cos]]``.

    Args:
        box: ``(4,)`` ``xywh`` (normally the output of :func:`process_box`).
        out_hw: Crop ``(H, W)``.
        scale: Augmentation scale (``> 1`` shows more context).
        rot_deg: Augmentation rotation in degrees.

    Returns:
        ``(2, 3)`` float64 affine, image pixels to crop pixels.
    """
    x, y, w, h = (float(v) for v in np.asarray(box, dtype=np.float64).reshape(4))
    out_h, out_w = out_hw
    c = np.array([x + w / 2.0, y + h / 2.0])
    t = np.deg2rad(rot_deg)
    rot_inv = np.array([[np.cos(t), np.sin(t)], [-np.sin(t), np.cos(t)]])
    linear = np.diag([out_w / (w * scale), out_h / (h * scale)]) @ rot_inv
    offset = np.array([out_w / 2.0, out_h / 2.0]) - linear @ c
    return np.concatenate([linear, offset[:, None]], axis=1)


def invert_affine(affine: np.ndarray) -> np.ndarray:
    """Invert a ``(2, 3)`` affine.

    Args:
        affine: ``(2, 3)`` ``[L | t]`` with invertible ``L``.

    Returns:
        ``(2, 3)`` float64 ``[L^-1 | -L^-1 t]``.
    """
    affine = np.asarray(affine, dtype=np.float64)
    inv = np.linalg.inv(affine[:, :2])
    return np.concatenate([inv, (-inv @ affine[:, 2])[:, None]], axis=1)


def apply_affine(affine: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Map points through a ``(2, 3)`` affine.

    Args:
        affine: ``(2, 3)``.
        points: ``(N, 2)`` ``x, y``.

    Returns:
        ``(N, 2)`` float64.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    affine = np.asarray(affine, dtype=np.float64)
    return pts @ affine[:, :2].T + affine[:, 2]


def points_in_crop(points: np.ndarray, out_hw: tuple[int, int] = CROP_HW) -> np.ndarray:
    """Which points lie inside the crop, ``0 <= x < W`` and ``0 <= y < H``.

    Args:
        points: ``(N, 2)`` crop pixel coordinates.
        out_hw: Crop ``(H, W)``.

    Returns:
        ``(N,)`` bool.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    out_h, out_w = out_hw
    return (pts[:, 0] >= 0) & (pts[:, 0] < out_w) & (pts[:, 1] >= 0) & (pts[:, 1] < out_h)


# ----------------------------------------------------------------------------- warping


def warp_affine(
    image: np.ndarray, image_to_crop: np.ndarray, out_hw: tuple[int, int] = CROP_HW
) -> np.ndarray:
    """Bilinear warp: output pixel ``(i, j)`` samples ``image`` at ``A^-1 [j, i, 1]``.

    Neighbours outside the image count as 0 (a constant black border).

    Args:
        image: ``(h, w, C)`` or ``(h, w)`` array (any real dtype).
        image_to_crop: ``(2, 3)`` affine, image pixels to output pixels.
        out_hw: Output ``(H, W)``.

    Returns:
        ``(H, W, C)`` (or ``(H, W)``) float32.
    """
    src = np.asarray(image)
    squeeze = src.ndim == 2
    if squeeze:
        src = src[:, :, None]
    src = src.astype(np.float32, copy=False)
    out_h, out_w = out_hw
    jj, ii = np.meshgrid(np.arange(out_w, dtype=np.float64), np.arange(out_h, dtype=np.float64))
    grid = np.stack([jj.ravel(), ii.ravel()], axis=1)
    xy = apply_affine(invert_affine(image_to_crop), grid)
    out = _bilinear(src, xy[:, 0], xy[:, 1]).reshape(out_h, out_w, src.shape[2])
    return out[:, :, 0] if squeeze else out


def _bilinear(src: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Sample ``src (h, w, C)`` at ``(x, y)`` ``(M,)`` bilinearly, zero outside.

    Returns:
        ``(M, C)`` float32.
    """
    h, w = src.shape[:2]
    x0, y0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    fx, fy = (x - x0).astype(np.float32), (y - y0).astype(np.float32)
    out = np.zeros((x.shape[0], src.shape[2]), dtype=np.float32)
    for dx, dy, wgt in (
        (0, 0, (1 - fx) * (1 - fy)),
        (1, 0, fx * (1 - fy)),
        (0, 1, (1 - fx) * fy),
        (1, 1, fx * fy),
    ):
        xs, ys = x0 + dx, y0 + dy
        inside = (xs >= 0) & (xs < w) & (ys >= 0) & (ys < h)
        out[inside] += wgt[inside, None] * src[ys[inside], xs[inside]]
    return out


# ----------------------------------------------------------------------------- augmentation


@dataclass(frozen=True)
class AugmentConfig:
    """Training augmentation of REFERENCE.md §4 (the release's ``get_aug_config``).

    Attributes:
        train: Draw random parameters; ``False`` gives the identity (no randomness).
        scale_factor: Scale is ``1 + scale_factor * clip(n, -1, 1)``.
        rot_factor: Rotation is ``rot_factor * clip(n, -2, 2)`` degrees ...
        rot_prob: ... with this probability, else 0.
        color_factor: Per-channel colour factor uniform in ``1 -+ color_factor``.
    """

    train: bool = False
    scale_factor: float = 0.25
    rot_factor: float = 30.0
    rot_prob: float = 0.6
    color_factor: float = 0.2


@dataclass(frozen=True)
class AugmentParams:
    """One draw of the augmentation.

    Attributes:
        scale: Box scale (``1.0`` = none).
        rot_deg: Rotation in degrees.
        color: Per-channel RGB factors.
    """

    scale: float = 1.0
    rot_deg: float = 0.0
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)


def sample_augment(config: AugmentConfig, rng: np.random.Generator | None) -> AugmentParams:
    """Draw augmentation parameters (identity, without touching ``rng``, if not training).

    Draw order: scale normal, rotation coin, rotation normal (only if the coin says
    rotate), three colour uniforms.

    Args:
        config: The augmentation settings.
        rng: Random source; may be ``None`` when ``config.train`` is False.

    Returns:
        The parameters.

    Raises:
        ValueError: If ``config.train`` and ``rng`` is ``None``.
    """
    if not config.train:
        return AugmentParams()
    if rng is None:
        raise ValueError("sample_augment: train augmentation needs a numpy Generator")
    scale = 1.0 + config.scale_factor * float(np.clip(rng.standard_normal(), -1.0, 1.0))
    rot = 0.0
    if rng.random() <= config.rot_prob:
        rot = config.rot_factor * float(np.clip(rng.standard_normal(), -2.0, 2.0))
    lo, hi = 1.0 - config.color_factor, 1.0 + config.color_factor
    color = tuple(float(c) for c in rng.uniform(lo, hi, size=3))
    return AugmentParams(scale=scale, rot_deg=rot, color=color)  # type: ignore[arg-type]


@dataclass
class Crop:
    """A person crop and its geometry.

    Attributes:
        image: ``(H, W, 3)`` float32 in ``[0, 1]``.
        image_to_crop: ``(2, 3)`` float64 affine.
        crop_to_image: ``(2, 3)`` float64 affine.
        params: The augmentation applied.
    """

    image: np.ndarray
    image_to_crop: np.ndarray
    crop_to_image: np.ndarray
    params: AugmentParams


def crop_person(
    image: np.ndarray,
    box: np.ndarray,
    params: AugmentParams = AugmentParams(),
    out_hw: tuple[int, int] = CROP_HW,
) -> Crop:
    """Crop ``box`` (already processed) from an RGB ``uint8`` image with augmentation.

    Args:
        image: ``(h, w, 3)`` uint8 (``0..255``).
        box: ``(4,)`` ``xywh`` from :func:`process_box`.
        params: Augmentation parameters (identity by default).
        out_hw: Crop ``(H, W)``.

    Returns:
        The :class:`Crop`; its image is ``clip(warp(image) / 255 * color, 0, 1)``.
    """
    affine = box_to_crop_affine(box, out_hw, params.scale, params.rot_deg)
    return Crop(crop_with_affine(image, affine, params.color, out_hw), affine,
                invert_affine(affine), params)


def crop_with_affine(
    image: np.ndarray,
    image_to_crop: np.ndarray,
    color: tuple[float, float, float] = (1.0, 1.0, 1.0),
    out_hw: tuple[int, int] = CROP_HW,
) -> np.ndarray:
    """The network input of a crop given by its affine: ``clip(warp(image) / 255 * color,
    0, 1)``.

    Args:
        image: ``(h, w, 3)`` uint8 (``0..255``).
        image_to_crop: ``(2, 3)`` affine, image pixels to crop pixels.
        color: Per-channel RGB factors.
        out_hw: Crop ``(H, W)``.

    Returns:
        ``(H, W, 3)`` float32 in ``[0, 1]``.
    """
    warped = warp_affine(image, image_to_crop, out_hw) / np.float32(255.0)
    return np.clip(warped * np.asarray(color, dtype=np.float32), 0.0, 1.0).astype(np.float32)
