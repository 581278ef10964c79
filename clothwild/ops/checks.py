"""The one check of a triangle mesh's arrays that the mesh operations share.

Meshing, smoothing, posing helpers, rasterisation and the distance queries all take a mesh
as ``(verts (V, 3), faces (F, 3))`` numpy-like arrays; :func:`check_mesh` refuses what none
of them can use (a wrong shape, non-integer or out-of-range face indices, vertices that are
not finite real numbers) with a message that names the array and what was expected, and
returns the arrays as float64 / int64 without a copy where they are already so.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["check_mesh"]


def check_mesh(verts: ArrayLike, faces: ArrayLike, *, min_faces: int = 0
               ) -> tuple[np.ndarray, np.ndarray]:
    """``(verts, faces)`` checked, as ``(V, 3)`` float64 and ``(F, 3)`` int64.

    Args:
        verts: ``(V, 3)`` vertex positions (an empty 0-d or 1-d array such as ``[]`` is
            ``(0, 3)``).
        faces: ``(F, 3)`` vertex indices (likewise).
        min_faces: The fewest faces the caller can use (a distance query needs one).

    Raises:
        ValueError: On a wrong shape, fewer than ``min_faces`` faces, non-integer or
            out-of-range indices, or vertices that are not finite real numbers.
    """
    arrays = []
    for name, a in (("verts", verts), ("faces", faces)):
        if hasattr(a, "detach"):  # a torch tensor, perhaps one that needs a gradient
            a = a.detach().cpu().numpy()
        try:
            arrays.append(np.asarray(a))
        except (ValueError, TypeError):  # ragged lists
            raise ValueError(f"{name}: expected an array ({'V' if name == 'verts' else 'F'}, "
                             f"3), got rows of different lengths") from None
    v, f = arrays
    if v.size == 0 and v.ndim < 2:
        v = v.reshape(0, 3)
    if f.size == 0 and f.ndim < 2:
        f = f.reshape(0, 3)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"verts: expected shape (V, 3), got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces: expected shape (F, 3), got {f.shape}")
    if len(f) < min_faces:
        need = "one face" if min_faces == 1 else f"{min_faces} faces"
        raise ValueError(f"faces: expected at least {need}, got {len(f) or 'none'}")
    if f.size and not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces: expected integer indices, got dtype {f.dtype}")
    if f.size and (f.min() < 0 or f.max() >= len(v)):
        raise ValueError(f"faces: expected indices in [0, {len(v)}), got [{f.min()}, {f.max()}]")
    if v.size and (not np.issubdtype(v.dtype, np.number) or np.iscomplexobj(v)):
        raise ValueError(f"verts: expected real numbers, got dtype {v.dtype}")
    v = v.astype(np.float64, copy=False)
    if not np.isfinite(v).all():
        raise ValueError("verts: expected finite coordinates, got NaN or inf")
    return v, f.astype(np.int64, copy=False)
