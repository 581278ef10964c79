"""The release's reconstruction algorithm, kept as the slow reference.

What ClothWild's released code does per garment (REFERENCE.md §3): evaluate the decoder
on the full dense grid in chunks of 10,000 points, building the full ``3K``-wide offset
tensor for every chunk and running SMPLicit's layers as it runs them
(:func:`release_network`); marching cubes; trimesh's Laplacian smoothing; brute-force
nearest-vertex search over all body vertices in chunks of 1000 for the posing (in float32
torch, as the release; :func:`~clothwild.recon.pose.nearest_body_vertices_release`);
smoothing again. Used by ``clothwild bench decode`` and by tests to check the fast path.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from clothwild.body.model import BodyOutput, CanonicalBody
from clothwild.cloth.config import anchor_points, garment_box, garment_config
from clothwild.cloth.decoder import ClothDecoder, encode_offsets
from clothwild.recon.grid import GridSpec
from clothwild.recon.mesh import extract_mesh, with_mirror_x
from clothwild.recon.pose import nearest_body_vertices_release, pose_garment

#: How this module runs the release's code, reported by ``clothwild bench decode``
#: (``reference_code``) so that runs against an earlier reference can be told apart
#: (before 2026-12-24: the network channels-last, the search in float64 numpy).
REFERENCE_CODE = {"network": "conv1d-channels-first", "nearest_vertex": "torch-float32"}


def _release_weight(layer: torch.nn.Module) -> torch.Tensor:
    """``g * v / ||v||`` in the checkpoint's shape, as ``torch.nn.utils.weight_norm``'s
    hook recomputes it before every call (the norm over every dim but the first)."""
    v, g = layer.weight_v, layer.weight_g
    norm = torch.linalg.vector_norm(v.reshape(len(v), -1), dim=1)
    return v * (g / norm.reshape(g.shape))


def release_network(decoder: ClothDecoder, z_cut: torch.Tensor, z_style: torch.Tensor,
                    offsets: torch.Tensor) -> torch.Tensor:
    """:class:`~clothwild.cloth.decoder.ClothDecoder`'s function computed as SMPLicit's
    ``Network.forward`` computes it: the query and trunk layers as kernel-1 ``Conv1d`` over
    channels-first ``(B, C, N)`` tensors, the style vector and ``z_cut`` repeated over the
    points and concatenated along the channels, every weight norm recomputed per call.

    The same values as ``decoder(z_cut, z_style, offsets)`` up to float32 rounding (the
    decoder applies those layers channels-last as linear maps). On the project's 2-core AMD
    EPYC with torch 2.13 a 10,000-point chunk takes 189 ms this way against 72 ms
    channels-last at clothwild's trained widths, 282 against 154 ms at the official widths:
    that is the release's cost on this CPU, so the reference pays it.

    Args:
        decoder: the network's parameters.
        z_cut: ``(B, n_z_cut)``; z_style: ``(B, n_z_style)``.
        offsets: ``(B, N, 3K)`` (:func:`~clothwild.cloth.decoder.encode_offsets`).

    Returns:
        ``(B, N)`` distances.
    """
    b, n, _ = offsets.shape
    x_cloth = torch.relu(F.linear(z_style, _release_weight(decoder.fc0_cloth),
                                  decoder.fc0_cloth.bias))
    x_cloth = torch.relu(F.linear(x_cloth, _release_weight(decoder.fc1_cloth),
                                  decoder.fc1_cloth.bias))
    x = offsets.permute(0, 2, 1)
    for layer in (decoder.fc0_query, decoder.fc1_query):
        x = torch.relu(F.conv1d(x, _release_weight(layer), layer.bias))
    x = torch.cat((x_cloth.unsqueeze(-1).repeat(1, 1, n), x,
                   z_cut.to(x.dtype).unsqueeze(-1).repeat(1, 1, n)), 1)
    for layer in (decoder.fc0, decoder.fc1, decoder.fc2, decoder.fc3):
        x = torch.relu(F.conv1d(x, _release_weight(layer), layer.bias))
    return F.conv1d(x, _release_weight(decoder.fc4), decoder.fc4.bias)[:, 0]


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
    layers (:func:`release_network`)."""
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
