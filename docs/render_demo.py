"""Render ``docs/demo.png`` from a reconstruction folder (front and side views).

A documentation helper, not part of the package: needs matplotlib
(``pip install matplotlib``). Usage::

    python docs/render_demo.py out/demo docs/demo.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib
import numpy as np
import trimesh

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

COLORS = {"body": (0.88, 0.73, 0.63), "uppercloth": (0.24, 0.43, 0.75),
          "coat": (0.47, 0.31, 0.2), "pants": (0.25, 0.27, 0.36),
          "skirts": (0.6, 0.2, 0.4), "shoes": (0.15, 0.15, 0.15)}


def render(folder: Path, out: Path) -> None:
    meshes = {n: trimesh.load(folder / f"{n}.obj", process=False)
              for n in COLORS if (folder / f"{n}.obj").exists()}
    fig = plt.figure(figsize=(8, 6))
    for k, view in enumerate(("front", "side")):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        tris, cols, depth = [], [], []
        for name, m in meshes.items():
            tri = np.asarray(m.vertices)[m.faces]
            n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            n /= np.linalg.norm(n, axis=1, keepdims=True) + 1e-12
            axis = 2 if view == "front" else 0
            shade = 0.35 + 0.65 * np.abs(n[:, axis])
            tris.append(tri[:, :, [0, 2, 1]] if view == "front" else tri[:, :, [2, 0, 1]]
                        * np.array([-1, 1, 1]))
            cols.append(np.clip(np.array(COLORS[name])[None] * shade[:, None], 0, 1))
            depth.append(tri[:, :, axis].mean(1))
        tri = np.concatenate(tris)
        col = np.concatenate(cols)
        order = np.argsort(np.concatenate(depth))  # painter's algorithm, far to near
        ax.add_collection3d(Poly3DCollection(tri[order], facecolors=col[order],
                                             edgecolors="none", antialiased=False))
        ax.set_xlim(-0.6, 0.6)
        ax.set_ylim(-0.6, 0.6)
        ax.set_zlim(-0.9, 0.9)
        ax.set_box_aspect((1.2, 1.2, 1.8))
        ax.view_init(elev=0, azim=90 if view == "front" else -90)
        ax.set_axis_off()
        ax.set_title(view)
    plt.tight_layout()
    plt.savefig(out, dpi=90)


if __name__ == "__main__":
    render(Path(sys.argv[1]), Path(sys.argv[2]))
