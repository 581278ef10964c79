"""The release's reconstruction algorithm, kept as the slow reference.

What ClothWild's released code does per garment (REFERENCE.md §3), with the release's own
calls where they are library calls: evaluate the decoder on the full dense grid in chunks of
10,000 points, building the full ``3K``-wide offset tensor for every chunk and running
SMPLicit's layers as it runs them (:func:`~clothwild.cloth.decoder.release_network`);
scikit-image's marching cubes on the whole ``-100 * d`` volume, a ``trimesh.Trimesh`` of it
(which merges coincident vertices), the vertices mapped into the box in place; trimesh's
Laplacian smoothing; the right shoe as a second ``Trimesh``; the posing 1000 garment
vertices at a time in float32 torch, each chunk recomputing the whole body's skinning and
searching every body vertex for the nearest (:func:`release_pose`); smoothing again. Used by
``clothwild bench decode`` and by tests to check the fast path.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from clothwild.body.lbs import blend_transforms
from clothwild.body.model import BodyModel, BodyOutput, BodyShape, CanonicalBody
from clothwild.cloth.config import anchor_points, garment_box, garment_config
from clothwild.cloth.decoder import ClothDecoder, encode_offsets, release_network
from clothwild.recon.grid import GridSpec, mc_level
from clothwild.recon.pose import release_nearest

#: How this module runs the release's code, reported by ``clothwild bench decode``
#: (``reference_code``) so that runs against an earlier reference can be told apart
#: (before 2026-12-24: the network channels-last, the search in float64 numpy).
REFERENCE_CODE = {"network": "conv1d-channels-first", "nearest_vertex": "torch-float32",
                  "meshing": "skimage-full-volume+trimesh", "posing": "per-chunk-skinning"}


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


@dataclass(frozen=True)
class ReleaseRig:
    """What the release's posing recomputes for every chunk of garment vertices.

    SMPLicit's ``deform_clothed_smpl`` (garments decoded around the rest pose) and
    ``unpose_and_deform_cloth`` (around another canonical pose, the A* pose for pants and
    skirts) rebuild the whole body's per-vertex skinning transforms ``W A`` for every 1000
    garment vertices, and pose every body vertex with them. :func:`release_pose` does the
    same with these tensors (any body model: for Anny the T-like canonical pose is not its
    rest pose, so every garment takes the un-posing path).

    Attributes:
        weights: ``(V, J)`` skinning weights.
        rest_verts: ``(V, 3)`` the shaped body in the rest pose.
        canonical_joints: ``(J, 4, 4)`` joint transforms rest -> the garment's canonical pose.
        canonical_is_rest: the canonical pose is the rest pose (``deform_clothed_smpl``).
    """

    weights: Tensor
    rest_verts: Tensor
    canonical_joints: Tensor
    canonical_is_rest: bool

    @classmethod
    def of(cls, model: BodyModel, shape: BodyShape, kind: str) -> ReleaseRig:
        """The rig of ``model``'s body ``shape`` in the canonical pose ``kind``."""
        rest = model.rest(shape)
        rot = model.canonical_rotations(kind, rest)
        joints = model.forward(rest, rot[None]).transforms[0]
        eye = torch.eye(3, dtype=rot.dtype)
        return cls(model.weights, rest.verts, joints, bool(torch.equal(rot, eye.expand_as(rot))))


def _homogeneous(v: Tensor) -> Tensor:
    """``(N, 3)`` -> ``(N, 4, 1)`` with a row of ones, as the release builds it."""
    return torch.cat([v, torch.ones(len(v), 1, dtype=v.dtype)], 1)[..., None]


def release_pose(mesh: object, canonical: CanonicalBody, target: BodyOutput, rig: ReleaseRig,
                 chunk: int = 1000) -> np.ndarray:
    """SMPLicit's ``pose_mesh`` / ``pose_mesh_lower_body`` on a ``trimesh.Trimesh``, in place.

    For every ``chunk`` garment vertices, in float32 torch as the release: the vertices
    (``mesh.vertices[chunk]``) as a tensor; the whole body's skinning transforms
    ``T = W A`` of the canonical pose and every body vertex, with the canonical pose's
    blendshapes, posed with them (or, when the canonical pose is the rest pose, the rest
    body itself); the nearest body vertex of every
    garment vertex by brute force (squared distances to every surface vertex, ``torch.min``);
    unless the canonical pose is the rest pose, the garment vertices un-posed with the
    inverse of their vertex's transform and its pose blendshape removed; the target pose's
    ``T = W A`` for the whole body, the body posed with it (``deform_clothed_smpl`` poses
    the body too and drops it), and the garment vertices moved with their vertex's
    transform and pose blendshape; the result written back into ``mesh.vertices``.
    Deviation: the release also recomputes SMPL's shape blend, joint regression and pose
    blendshapes for every chunk; here those come precomputed (``rig.rest_verts``, the
    bodies' ``pose_offsets``): SMPL-specific and cheap there (a few million multiply-adds
    a chunk), a body model's forward pass here.

    Returns:
        ``(N,)`` int64 the body vertex each garment vertex took its skinning from.
    """
    W = rig.weights.detach().float().cpu()
    a_from = rig.canonical_joints.detach().float().cpu()[None]
    a_to = target.transforms[:1].detach().float().cpu()
    rest_h = _homogeneous(rig.rest_verts.detach().float().cpu())
    surface = torch.from_numpy(canonical.surface_index)
    o_from = None if canonical.pose_offsets is None else canonical.pose_offsets.float()
    o_to = None if target.pose_offsets is None else target.pose_offsets[0].float()
    posed_h = rest_h if o_from is None else _homogeneous(
        rig.rest_verts.detach().float().cpu() + o_from)
    verts = mesh.vertices
    found = np.empty(len(verts), dtype=np.int64)
    with torch.inference_mode():
        for s in range(0, len(verts), chunk):
            v_cloth = torch.tensor(np.asarray(verts[s:s + chunk]), dtype=torch.float32)
            if rig.canonical_is_rest:
                v_body = rest_h[:, :3, 0]
            else:  # the body as the release poses it: shaped, plus the pose blendshapes
                t_from = blend_transforms(W, a_from)[0]
                v_body = torch.matmul(t_from, posed_h)[:, :3, 0]
            corr = surface[release_nearest(v_body[surface], v_cloth)]
            found[s:s + chunk] = corr.numpy()
            if not rig.canonical_is_rest:
                v_cloth = torch.matmul(torch.inverse(t_from[corr]), _homogeneous(v_cloth))
                v_cloth = v_cloth[:, :3, 0]
                if o_from is not None:
                    v_cloth = v_cloth - o_from[corr]
            if o_to is not None:
                v_cloth = v_cloth + o_to[corr]
            t_to = blend_transforms(W, a_to)[0]
            torch.matmul(t_to, rest_h)  # the posed body, computed and dropped as the release
            out = torch.matmul(t_to[corr], _homogeneous(v_cloth))[:, :3, 0]
            verts[s:s + chunk] = out.numpy()
    return found


def release_mesh(volume: np.ndarray, grid: GridSpec, iso: float, crotch_slab: bool = False
                 ) -> object | None:
    """The release's meshing: a ``trimesh.Trimesh`` of the distance volume, or None.

    ``measure.marching_cubes(-100 d, -100 iso, method="lewiner")`` on the whole volume
    (after the pants' slab between the legs, :func:`~clothwild.recon.pipeline.
    apply_crotch_gap`'s, written into the ``-100 d`` volume as the release writes it),
    ``trimesh.Trimesh(np.float64(verts), faces[:, ::-1])`` (processed: coincident vertices
    merged), the vertices divided by ``R``, scaled by the box and offset by its corner in
    place. None where the volume never crosses the level.
    """
    import trimesh
    from skimage import measure

    sdf = np.float32(-100.0) * np.asarray(volume, dtype=np.float32)
    thresh = mc_level(iso)
    if crotch_slab:
        r = grid.resolution
        sdf[r * 63 // 128:r * 66 // 128, :r * 47 // 64, :] = thresh - 0.001
        sdf[r * 62 // 128:r * 67 // 128, :r * 45 // 64, :] = thresh - 0.001
    try:
        verts, faces, _, _ = measure.marching_cubes(sdf, thresh, method="lewiner")
    except (ValueError, RuntimeError):  # the level outside the volume's range; no surface
        return None
    mesh = trimesh.Trimesh(np.float64(verts), faces[:, ::-1])
    lo = np.asarray(grid.b_min, dtype=np.float64)
    mesh.vertices /= grid.resolution
    mesh.vertices *= np.asarray(grid.b_max, dtype=np.float64) - lo
    mesh.vertices += lo
    return mesh


def release_smooth(mesh: object, keep_if_nan: bool = False) -> object:
    """``trimesh.smoothing.filter_laplacian(mesh, lamb=0.5)``: the mesh smoothed in place.

    ``keep_if_nan``: the release's check after meshing (``if not np.isnan(smooth.vertices)
    .any(): cloth_mesh = smooth_mesh``), as it is meant: a mesh the smoothing turns into NaN
    (an open mesh's volume ratio) keeps its vertices. In the release ``filter_laplacian``
    has already written the NaN into the very mesh it keeps, so the check does nothing
    there; the pipeline (``laplacian_smooth(nan_fallback=True)``) and this reference keep
    the unsmoothed vertices (a copy of them, which costs nothing measurable).
    """
    import trimesh

    saved = np.array(mesh.vertices) if keep_if_nan else None
    with np.errstate(divide="ignore", invalid="ignore"):  # an open mesh's volume: NaN
        smooth = trimesh.smoothing.filter_laplacian(mesh, lamb=0.5)
    if saved is not None and np.isnan(smooth.vertices).any():
        smooth.vertices = saved
    return smooth


def release_right_shoe(mesh: object) -> object:
    """The release's ``get_right_shoe``: the left shoe and its mirror in ``x`` as one
    (processed) ``trimesh.Trimesh``."""
    import trimesh

    v = np.asarray(mesh.vertices)
    rshoe = np.stack((-v[:, 0], v[:, 1], v[:, 2]), 1)
    faces = np.asarray(mesh.faces)
    return trimesh.Trimesh(np.concatenate((v, rshoe)),
                           np.concatenate((faces, faces[:, ::-1] + len(rshoe))))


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
    *,
    rig: ReleaseRig,
) -> dict[str, object]:
    """One garment through the release's algorithm.

    Args:
        crotch_gap: apply the release's pants heuristic (SMPLicit decoders).
        box: the grid box (default: the release's, :func:`garment_box`); a cloth model
            with its own boxes passes them, so both algorithms scan the same grid.
        rig: the body's :class:`ReleaseRig` for this garment's canonical pose, for the
            release's posing (:func:`release_pose`).

    Returns:
        dict with ``volume`` (distances, the pants' slab in it when ``crotch_gap``),
        ``grid``, ``canonical`` ``(verts, faces)`` before smoothing, ``posed``
        ``(verts, faces)`` (both empty where the volume has no surface).
    """
    t = timings if timings is not None else {}
    for k in ("decode", "marching_cubes", "smoothing", "posing"):
        t.setdefault(k, 0.0)
    cfg = garment_config(garment)
    res = resolution or cfg.resolution
    b_min, b_max = box if box is not None else garment_box(garment, canonical)
    grid = GridSpec(tuple(b_min), tuple(b_max), res)
    s = time.perf_counter()
    vol = dense_reference_field(decoder, z_cut, z_style, anchor_points(canonical, anchor_index),
                                grid)
    slab = garment == "pants" and crotch_gap
    if slab:
        from clothwild.recon.pipeline import apply_crotch_gap

        apply_crotch_gap(vol, cfg.iso)
    t["decode"] += time.perf_counter() - s
    s = time.perf_counter()
    mesh = release_mesh(vol, grid, cfg.iso, crotch_slab=slab)
    t["marching_cubes"] += time.perf_counter() - s
    empty = (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    if mesh is None:
        return {"volume": vol, "grid": grid, "canonical": empty, "posed": empty}
    raw = (np.array(mesh.vertices, dtype=np.float64), np.array(mesh.faces, dtype=np.int64))
    s = time.perf_counter()
    mesh = release_smooth(mesh, keep_if_nan=True)
    t["smoothing"] += time.perf_counter() - s
    if garment == "shoes":
        s = time.perf_counter()
        mesh = release_right_shoe(mesh)
        t["marching_cubes"] += time.perf_counter() - s
    s = time.perf_counter()
    release_pose(mesh, canonical, target, rig)
    t["posing"] += time.perf_counter() - s
    s = time.perf_counter()
    mesh = release_smooth(mesh)
    t["smoothing"] += time.perf_counter() - s
    posed = (np.array(mesh.vertices, dtype=np.float64), np.array(mesh.faces, dtype=np.int64))
    return {"volume": vol, "grid": grid, "canonical": raw, "posed": posed}
