"""Procedural appearance of the synthetic images: solid textures, backgrounds, sensor effects.

* :func:`pattern_weight`: a solid (3D) texture evaluated at canonical-space surface
  points, so a garment's stripes or checks move with the garment when the body is
  posed: ``plain`` (0), ``stripes`` (``sin(2 pi p.a / s + phi) > 0``), ``checks``
  (parity of ``floor`` along two orthogonal axes), ``noise`` (a sum of three
  sinusoids: smooth blotches). The albedo is ``(1 - m) c1 + m c2``.
* :func:`background_image`: procedural non-plain backgrounds: linear gradients, value
  noise (random grids upsampled bilinearly, two octaves), clutter (random rectangles,
  ellipses and lines over a gradient, drawn with Pillow), stripes; drawn at half
  resolution and upsampled (slightly out of focus, as backgrounds are), plus fine
  full-resolution noise.
* :func:`finish_image`: a 3x3 binomial blur (cheap anti-aliasing of the z-buffer's hard
  edges; the label maps stay exact) and Gaussian sensor noise.

All randomness comes from explicit generators or seeds; the results are deterministic.
"""

from __future__ import annotations

import numpy as np

from clothwild.synth.scene import BackgroundSpec

__all__ = ["background_image", "finish_image", "pattern_weight", "value_noise"]


def _orthonormal(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    a = axis / np.linalg.norm(axis)
    helper = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 0, 1.0])
    b = np.cross(a, helper)
    b /= np.linalg.norm(b)
    return a, b, np.cross(a, b)


def pattern_weight(kind: str, points: np.ndarray, scale: float,
                   axis: tuple[float, float, float], phase: tuple[float, float, float]
                   ) -> np.ndarray:
    """The second colour's weight ``m`` of a solid texture at surface points.

    Args:
        kind: ``plain``, ``stripes``, ``checks`` or ``noise``.
        points: ``(N, 3)`` canonical-space points (metres).
        scale: pattern period (metres).
        axis: main direction of the pattern.
        phase: three phase offsets (radians).

    Returns:
        ``(N,)`` float32 in ``[0, 1]``.
    """
    n = len(points)
    if kind == "plain" or n == 0:
        return np.zeros(n, dtype=np.float32)
    a, b, c = _orthonormal(np.asarray(axis, dtype=np.float64))
    p = np.asarray(points, dtype=np.float64)
    k = 2 * np.pi / scale
    if kind == "stripes":
        return (np.sin(k * (p @ a) + phase[0]) > 0).astype(np.float32)
    if kind == "checks":
        i = np.floor(p @ a / scale + phase[0] / (2 * np.pi))
        j = np.floor(p @ b / scale + phase[1] / (2 * np.pi))
        return ((i + j) % 2).astype(np.float32)
    if kind == "noise":
        s = (np.sin(k * (p @ a) + phase[0]) + np.sin(0.7 * k * (p @ b) + phase[1])
             + np.sin(1.3 * k * (p @ (a + c) / np.sqrt(2)) + phase[2]))
        return np.clip(0.5 + s / 4, 0, 1).astype(np.float32)
    raise ValueError(f"unknown pattern {kind!r}; expected plain, stripes, checks or noise")


def value_noise(rng: np.random.Generator, height: int, width: int, cells: int) -> np.ndarray:
    """Smooth noise in ``[0, 1]``: a random ``cells``-wide grid upsampled bilinearly.

    Returns:
        ``(height, width)`` float32.
    """
    from PIL import Image

    gh = max(2, int(round(cells * height / max(width, 1))))
    gw = max(2, cells)
    grid = rng.random((gh, gw)).astype(np.float32)
    img = Image.fromarray(grid, mode="F").resize((width, height), Image.BILINEAR)
    return np.asarray(img, dtype=np.float32)


def _lerp3(c: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Colour ramp through three colours ``c (3, 3)`` at ``t (H, W)`` in ``[0, 1]``."""
    t = np.clip(t, 0, 1)[..., None]
    lo = c[0] + (c[1] - c[0]) * np.clip(2 * t, 0, 1)
    return lo + (c[2] - c[1]) * np.clip(2 * t - 1, 0, 1)


def background_image(spec: BackgroundSpec, height: int, width: int, scale: int = 2
                     ) -> np.ndarray:
    """A procedural background.

    The pattern is drawn at ``1 / scale`` of the size and upsampled bilinearly (a cheap
    out-of-focus look, and less work), then fine full-resolution noise is added.

    Args:
        spec: what to draw.
        height, width: image size in pixels.
        scale: the pattern's downsampling factor (>= 1).

    Returns:
        ``(height, width, 3)`` float32 RGB in ``[0, 1]``.
    """
    from PIL import Image

    rng = np.random.default_rng(spec.seed)
    h, w = -(-height // scale), -(-width // scale)
    img = _pattern(spec, rng, h, w)
    if (h, w) != (height, width):
        small = Image.fromarray((np.clip(img, 0, 1) * 255 + 0.5).astype(np.uint8), mode="RGB")
        img = np.asarray(small.resize((width, height), Image.BILINEAR), np.float32) / 255.0
    fine = value_noise(rng, height, width, max(2, width // 6)) - 0.5
    img = img * (1 + 0.12 * fine[..., None])
    return np.clip(img, 0, 1).astype(np.float32)


def _pattern(spec: BackgroundSpec, rng: np.random.Generator, height: int, width: int
             ) -> np.ndarray:
    """The background's pattern (``(height, width, 3)`` float in ``[0, 1]``)."""
    colors = np.asarray(spec.colors, dtype=np.float32)
    yy, xx = np.mgrid[0:height, 0:width].astype(np.float32)
    xn, yn = xx / max(width, 1), yy / max(height, 1)
    ramp = np.cos(spec.angle) * xn + np.sin(spec.angle) * yn
    ramp = (ramp - ramp.min()) / max(float(ramp.max() - ramp.min()), 1e-6)
    if spec.kind == "gradient":
        img = _lerp3(colors, ramp)
    elif spec.kind == "noise":
        cells = max(2, int(round(1 / max(spec.scale, 0.02))))
        t = 0.7 * value_noise(rng, height, width, cells) + 0.3 * value_noise(
            rng, height, width, 4 * cells)
        img = _lerp3(colors, t)
    elif spec.kind == "stripes":
        period = max(spec.scale, 0.03)
        t = 0.5 + 0.5 * np.sign(np.sin(2 * np.pi * ramp / period))
        img = colors[0] + (colors[1] - colors[0]) * t[..., None]
    elif spec.kind == "clutter":
        img = _clutter(rng, _lerp3(colors, ramp), spec.n_shapes, colors)
    else:
        raise ValueError(f"unknown background kind {spec.kind!r}")
    return img


def _clutter(rng: np.random.Generator, base: np.ndarray, n: int, colors: np.ndarray
             ) -> np.ndarray:
    """Random rectangles, ellipses and thick lines over ``base`` (Pillow drawing)."""
    from PIL import Image, ImageDraw

    h, w = base.shape[:2]
    img = Image.fromarray((np.clip(base, 0, 1) * 255).astype(np.uint8), mode="RGB")
    draw = ImageDraw.Draw(img)
    for _ in range(n):
        if rng.random() < 0.5:
            c = colors[int(rng.integers(3))] * rng.uniform(0.5, 1.3) + rng.normal(0, 0.08, 3)
        else:
            c = rng.random(3)
        fill = tuple(int(v) for v in np.clip(c, 0, 1) * 255)
        x0, y0 = rng.uniform(-0.1, 1.0) * w, rng.uniform(-0.1, 1.0) * h
        sw, sh = rng.uniform(0.03, 0.5) * w, rng.uniform(0.03, 0.5) * h
        kind = rng.integers(3)
        if kind == 0:
            draw.rectangle([x0, y0, x0 + sw, y0 + sh], fill=fill)
        elif kind == 1:
            draw.ellipse([x0, y0, x0 + sw, y0 + sh], fill=fill)
        else:
            draw.line([x0, y0, x0 + sw * rng.choice([-1, 1]), y0 + sh],
                      fill=fill, width=int(rng.integers(1, max(2, w // 25))))
    return np.asarray(img, dtype=np.float32) / 255.0


def finish_image(rgb: np.ndarray, rng: np.random.Generator, noise_sigma: float) -> np.ndarray:
    """Blur (3x3 binomial) and add Gaussian sensor noise; quantise to uint8.

    Args:
        rgb: ``(H, W, 3)`` float in ``[0, 1]``.
        rng: generator of the noise.
        noise_sigma: noise standard deviation in 0..255 units.

    Returns:
        ``(H, W, 3)`` uint8.
    """
    x = np.asarray(rgb, dtype=np.float32)
    p = np.pad(x, ((1, 1), (1, 1), (0, 0)), mode="edge")
    x = (p[:-2] + 2 * p[1:-1] + p[2:]) / 4
    x = (x[:, :-2] + 2 * x[:, 1:-1] + x[:, 2:]) / 4
    x = x * 255.0
    if noise_sigma > 0:
        x = x + rng.standard_normal(x.shape, dtype=np.float32) * np.float32(noise_sigma)
    return np.clip(np.rint(x), 0, 255).astype(np.uint8)
