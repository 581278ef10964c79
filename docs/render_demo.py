"""Render ``docs/demo.png`` from a reconstruction folder (front and side views).

A documentation helper built on clothwild's own rasterizer (``clothwild.render``), so it
needs nothing beyond the package. Usage::

    python docs/render_demo.py out/demo docs/demo.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import trimesh

from clothwild.cloth.preview import PREVIEW_COLORS
from clothwild.render.raster import Camera, image_grid, render_meshes, save_png


def render(folder: Path, out: Path, size: tuple[int, int] = (420, 300)) -> None:
    meshes = []
    for name, color in PREVIEW_COLORS.items():
        path = folder / f"{name}.obj"
        if path.exists():
            m = trimesh.load(path, process=False)
            meshes.append((np.asarray(m.vertices), np.asarray(m.faces), color))
    allv = np.concatenate([v for v, _, _ in meshes])
    lo, hi = allv.min(0), allv.max(0)
    tiles = [render_meshes(meshes, Camera.ortho_view(lo, hi, size[1], size[0],
                                                     azimuth_deg=az, elevation_deg=5))
             for az in (0, 35, 90)]
    save_png(out, image_grid(tiles, cols=3, labels=["front", "three-quarter", "side"]))


if __name__ == "__main__":
    render(Path(sys.argv[1]), Path(sys.argv[2]))
