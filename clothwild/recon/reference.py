"""The release's reconstruction algorithm, kept as the slow reference.

What ClothWild's released code does per garment (REFERENCE.md §3): evaluate the decoder
on the full dense grid in chunks of 10,000 points, building the full ``3K``-wide offset
tensor for every chunk and running SMPLicit's layers as it runs them
(:func:`~clothwild.cloth.decoder.release_network`); marching cubes; trimesh's Laplacian
smoothing; brute-force nearest-vertex search over all body vertices in chunks of 1000 for
the posing (in float32 torch, as the release:
:func:`~clothwild.recon.pose.nearest_body_vertices_release`); smoothing again. Used by
``clothwild bench decode`` and by tests to check the fast path.
"""

from __future__ import annotations

import numpy as np
import torch

from clothwild.body.model import BodyOutput, CanonicalBody
from clothwild.cloth.config import anchor_points, garment_box, garment_config
from clothwild.cloth.decoder import ClothDecoder, encode_offsets, release_network
from clothwild.recon.grid import GridSpec
from clothwild.recon.mesh import extract_mesh, with_mirror_x
from clothwild.recon.pose import nearest_body_vertices_release, pose_garment

#: How this module runs the release's code, reported by ``clothwild bench decode``
#: (``reference_code``) so that runs against an earlier reference can be told apart
#: (before 2026-12-24: the network channels-last, the search in float64 numpy).
REFERENCE_CODE = {"network": "conv1d-channels-first", "nearest_vertex": "torch-float32"}


def dense_reference_field(
    decoder: ClothDecoder,
    z_cut: torch.Tensor,
    z_style: torch.Tensor,
    anchors: torch.Tensor,
    grid: GridSpec,
    chunk: int = 10_000,
) -> np.ndarray:
    """The network on every grid point, the release's way (``(R, R, R)`` float32 distances):
    chunks of ``chunk`` points, the full ``3K``-wide offsets built for each, the release's
    layers (:func:`~clothwild.cloth.decoder.release_network`)."""
    pts = torch.from_numpy(grid.points())
    out = torch.empty(len(pts))
    with torch.inference_mode():
        for s in range(0, len(pts), chunk):
            q = pts[s:s + chunk][None]
            off = encode_offsets(q, anchors[None])
            out[s:s + chunk] = release_network(decoder, z_cut[None], z_style[None], off)[0]
    R = grid.resolution
    return out.numpy().reshape(R, R, R)


def trimesh_smooth(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """``trimesh.smoothing.filter_laplacian(mesh, lamb=0.5)`` as the release calls it."""
    import trimesh

    m = trimesh.Trimesh(verts.copy(), faces, process=False)
    return np.asarray(trimesh.smoothing.filter_laplacian(m, lamb=0.5).vertices)


def reference_garment(
    decoder: ClothDecoder,
    garment: str,
    anchor_index: np.ndarray,
    canonical: CanonicalBody,
    target: BodyOutput,
    z_cut: torch.Tensor,
    z_style: torch.Tensor,
    resolution: int | None = None,
    timings: dict[str, float] | None = None,
    crotch_gap: bool = False,
    box: tuple[np.ndarray, np.ndarray] | None = None,
) -> dict[str, object]:
    """One garment through the release's algorithm.

    Args:
        crotch_gap: apply the release's pants heuristic (SMPLicit decoders).
        box: the grid box (default: the release's, :func:`garment_box`); a cloth model
            with its own boxes passes them, so both algorithms scan the same grid.

    Returns:
        dict with ``volume``, ``grid``, ``canonical`` ``(verts, faces)`` before smoothing,
        ``posed`` ``(verts, faces)``.
    """
    import time

    t = timings if timings is not None else {}
    cfg = garment_config(garment)
    res = resolution or cfg.resolution
    b_min, b_max = box if box is not None else garment_box(garment, canonical)
    grid = GridSpec(tuple(b_min), tuple(b_max), res)
    s = time.perf_counter()
    vol = dense_reference_field(decoder, z_cut, z_style, anchor_points(canonical, anchor_index),
                                grid)
    if garment == "pants" and crotch_gap:
        from clothwild.recon.pipeline import apply_crotch_gap

        apply_crotch_gap(vol, cfg.iso)
    t["decode"] = t.get("decode", 0.0) + time.perf_counter() - s
    s = time.perf_counter()
    verts, faces = extract_mesh(vol, grid, cfg.iso)
    t["marching_cubes"] = t.get("marching_cubes", 0.0) + time.perf_counter() - s
    raw = (verts.copy(), faces.copy())
    s = time.perf_counter()
    if len(faces):
        verts = trimesh_smooth(verts, faces)
    t["smoothing"] = t.get("smoothing", 0.0) + time.perf_counter() - s
    if garment == "shoes" and len(faces):
        verts, faces = with_mirror_x(verts, faces)
    s = time.perf_counter()
    corr = nearest_body_vertices_release(verts, canonical)
    posed = pose_garment(verts, canonical, target, corr)
    t["posing"] = t.get("posing", 0.0) + time.perf_counter() - s
    s = time.perf_counter()
    if len(faces):
        posed = trimesh_smooth(posed, faces)
    t["smoothing"] += time.perf_counter() - s
    return {"volume": vol, "grid": grid, "canonical": raw, "posed": (posed, faces)}
