"""Mesh export: OBJ per mesh and one merged GLB scene with a colour per garment type.

Functions return bytes; :func:`write_outputs` writes them atomically. Only this module
(and the rest of ``io/``) touches trimesh's exporters.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from clothwild.io.atomic import atomic_write_bytes

#: RGBA colour per mesh name in the GLB scene.
MESH_COLORS: dict[str, tuple[int, int, int, int]] = {
    "body": (224, 186, 160, 255),
    "uppercloth": (60, 110, 190, 255),
    "coat": (120, 80, 50, 255),
    "pants": (50, 55, 70, 255),
    "skirts": (160, 60, 110, 255),
    "shoes": (30, 30, 30, 255),
}


def obj_bytes(verts: np.ndarray, faces: np.ndarray) -> bytes:
    """Wavefront OBJ text of a triangle mesh (1-based faces, 6 decimals)."""
    v = np.asarray(verts, dtype=np.float64).reshape(-1, 3)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    # one %-format over the whole array: ~3x faster than np.savetxt, same text
    parts = ["# clothwild\n"]
    if len(v):
        parts.append(("v %.6f %.6f %.6f\n" * len(v)) % tuple(v.ravel().tolist()))
    if len(f):
        parts.append(("f %d %d %d\n" * len(f)) % tuple((f + 1).ravel().tolist()))
    return "".join(parts).encode("ascii")


def glb_bytes(meshes: dict[str, tuple[np.ndarray, np.ndarray]],
              colors: dict[str, tuple[int, int, int, int]] | None = None) -> bytes:
    """A binary glTF scene holding every non-empty mesh, one node per name.

    ``colors``: RGBA per name, replacing :data:`MESH_COLORS` (one colour per garment
    type by default).
    """
    import trimesh

    scene = trimesh.Scene()
    for name, (v, f) in meshes.items():
        if len(v) == 0 or len(f) == 0:
            continue
        m = trimesh.Trimesh(np.asarray(v, dtype=np.float64), np.asarray(f), process=False)
        color = (colors or {}).get(name) or MESH_COLORS.get(name, (200, 200, 200, 255))
        m.visual = trimesh.visual.ColorVisuals(
            m, vertex_colors=np.tile(np.asarray(color, dtype=np.uint8), (len(v), 1))
        )
        scene.add_geometry(m, node_name=name, geom_name=name)
    return scene.export(file_type="glb")


def write_outputs(folder: str | os.PathLike[str], files: dict[str, bytes]) -> list[Path]:
    """Write every ``name -> bytes`` into ``folder``, each file atomically."""
    out = Path(folder)
    return [atomic_write_bytes(out / name, data) for name, data in files.items()]
