"""A preview sheet of synthetic samples: image, parsing, DensePose parts, boxes, keypoints.

Each sample is re-rendered (rendering is deterministic, so it is the written sample) and
shown as three tiles: the RGB picture with every annotated person's box and visible
keypoints (red: visible, yellow: hidden), the picture blended with the LIP parsing
colours, and blended with the DensePose part colours.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from clothwild.render.raster import image_grid, save_png
from clothwild.synth.render import RenderedSample

__all__ = ["preview_tiles", "render_preview", "write_preview"]


def _part_colors() -> np.ndarray:
    """25 distinct colours (index 0 black) for DensePose parts."""
    rng = np.random.default_rng(7)
    c = (rng.random((25, 3)) * 200 + 55).astype(np.uint8)
    c[0] = 0
    return c


def _blend(rgb: np.ndarray, colors: np.ndarray, mask: np.ndarray) -> np.ndarray:
    out = rgb.astype(np.float32)
    out[mask] = 0.35 * out[mask] + 0.65 * colors[mask]
    return out.astype(np.uint8)


def preview_tiles(rendered: RenderedSample, min_area: int = 64) -> list[np.ndarray]:
    """The three tiles of one sample (see the module docstring)."""
    from PIL import Image, ImageDraw

    from clothwild.data.parsing import lip_palette

    rgb = rendered.rgb
    img = Image.fromarray(rgb.copy())
    draw = ImageDraw.Draw(img)
    for p in rendered.people:
        if p.box is None or p.area < min_area:
            continue
        x, y, w, h = p.box
        draw.rectangle([x, y, x + w - 1, y + h - 1], outline=(0, 255, 0))
        for kx, ky, v in p.keypoints:
            if v > 0:
                draw.ellipse([kx - 1.5, ky - 1.5, kx + 1.5, ky + 1.5],
                             fill=(255, 0, 0) if v == 2 else (255, 220, 0))
    person = rendered.instance >= 0
    parsing = _blend(rgb, lip_palette(256)[rendered.parsing], person)
    parts = _blend(rgb, _part_colors()[rendered.dp_part], person)
    return [np.asarray(img), parsing, parts]


def write_preview(path: str | os.PathLike[str], samples: Sequence[RenderedSample],
                  min_area: int = 64) -> Path:
    """Write a PNG grid (one row of three tiles per sample, two samples a row).

    Args:
        path: the PNG file.
        samples: rendered samples (at least one).
        min_area: persons smaller than this get no box (as in the annotations).

    Returns:
        The path written.
    """
    if not samples:
        raise ValueError("preview needs at least one sample")
    tiles: list[np.ndarray] = []
    labels: list[str] = []
    for s in samples:
        tiles += preview_tiles(s, min_area)
        labels += [f"#{s.scene.index} {s.scene.pose.name[:18]}", "parsing", "parts"]
    return save_png(path, image_grid(tiles, cols=6, labels=labels))


def render_preview(path: str | os.PathLike[str], seed: int, split: str, config=None,
                   count: int = 8, model=None) -> Path:
    """Re-render samples ``0 .. count-1`` of a split (in this process) and write the sheet.

    Args:
        path: the PNG file.
        seed: the data set seed.
        split: the split.
        config: the :class:`~clothwild.synth.engine.SynthConfig` the data were made with.
        count: how many samples (>= 1).
        model: a body model (default: Anny).

    Returns:
        The path written.

    Raises:
        ValueError: If ``count`` is no integer from 1, ``seed`` no integer from 0,
            ``config`` no :class:`~clothwild.synth.engine.SynthConfig`, or ``path`` cannot
            be written as a PNG (all checked before any rendering).
    """
    from clothwild.io.atomic import check_writable_file
    from clothwild.synth.engine import SampleGenerator, SynthConfig
    from clothwild.threads import torch_threads

    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise ValueError(f"preview count must be an integer >= 1, got {count!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if config is not None and not isinstance(config, SynthConfig):
        raise ValueError(f"config: expected a SynthConfig, got {config!r:.60}")
    check_writable_file(path, ".png")
    config = SynthConfig() if config is None else config
    with torch_threads(1):
        gen = SampleGenerator(Path(path).parent, seed, split, config, model)
        samples = [gen.render(i) for i in range(count)]
    return write_preview(path, samples, config.writer.min_area)
