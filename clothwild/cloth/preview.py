"""A picture of the cloth model: decoded garments on the body, per type, across latent
samples and a sweep of each type's main control (``clothwild render garments``)."""

from __future__ import annotations

import os

import numpy as np
import torch

from clothwild.body.model import BodyShape

#: Garment colours of the previews (also the GLB export's palette family).
PREVIEW_COLORS = {"body": (0.87, 0.72, 0.62), "uppercloth": (0.24, 0.43, 0.75),
                  "coat": (0.55, 0.36, 0.22), "pants": (0.25, 0.27, 0.40),
                  "skirts": (0.65, 0.22, 0.42), "shoes": (0.18, 0.18, 0.18)}


def render_garment_grid(
    out: str | os.PathLike[str], folder: str | None = None, resolution: int = 96,
    samples: int = 3, seed: int = 0, tile: tuple[int, int] = (200, 150),
) -> np.ndarray:
    """Render a grid PNG: one row per garment type; columns: the mean garment (z = 0),
    ``samples`` random codes from the prior N(0, I), and three values of the type's
    control (sleeve length, length, height). Returns the image ``(H, W, 3)`` uint8.

    Raises:
        ValueError: If ``out`` cannot be written as a PNG (checked before any rendering).
        AssetError: Without garment decoders in ``folder``.
    """
    from clothwild.io.atomic import check_writable_file

    check_writable_file(out, ".png")
    from clothwild.api import load_body_model
    from clothwild.bench.cloth_model import CONTROL_PARAM
    from clothwild.cloth.config import garment_config
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.recon.pipeline import ReconConfig, decode_garment
    from clothwild.render.raster import Camera, image_grid, render_meshes, save_png

    model = load_body_model("anny")
    assets = TrainedClothAssets(folder)
    if not assets.available():
        from clothwild.errors import AssetError

        raise AssetError(f"{assets.folder}: no garment decoders (expected a cloth model "
                         "folder with uppercloth.pt, pants.pt, ...: `clothwild train "
                         "cloth-model`)")
    gen = torch.Generator().manual_seed(seed)
    shape = BodyShape("female", (0.8, 0.5, 0.5, 0.4, 0.5))
    h, w = tile
    tiles, labels = [], []
    config = ReconConfig(resolution=resolution)
    for g in assets.available():
        body = model.canonical(shape, garment_config(g).canonical_pose)
        bv = body.verts.detach().double().numpy()
        faces = np.asarray(model.faces)
        faces = faces[np.asarray(body.surface_mask)[faces].all(1)]
        dec = assets.decoder(g)
        controls = assets.controls(g)
        name, _ = CONTROL_PARAM[g]
        dim = dec.n_z_cut + dec.n_z_style
        codes = [("mean", torch.zeros(dim))]
        codes += [(f"sample {i + 1}", torch.randn(dim, generator=gen) * 0.8)
                  for i in range(samples)]
        codes += [(f"{name}={v}", controls.code({name: v})) for v in (0.1, 0.5, 0.9)]
        sel = bv[np.asarray(body.surface_mask)]
        if g in ("pants", "skirts", "shoes"):  # frame the lower body
            lo, hi = sel.min(0), sel.max(0)
            lo[1] = sel[:, 1].min()
            hi[1] = float(body.named_joints["spine2"][1])
            if g == "shoes":
                hi[1] = float(body.named_joints["left_knee"][1])
                lo[0], hi[0] = -0.3, 0.3
        else:
            lo, hi = sel.min(0), sel.max(0)
            lo[1] = float(body.named_joints["left_knee"][1])
        cam = Camera.ortho_view(lo, hi, w, h, azimuth_deg=25, elevation_deg=10)
        for label, code in codes:
            mesh, _, _ = decode_garment(assets, g, body, code[:dec.n_z_cut],
                                        code[dec.n_z_cut:], config)
            scene = [(bv, faces, PREVIEW_COLORS["body"])]
            if len(mesh[1]):
                scene.append((mesh[0], mesh[1], PREVIEW_COLORS[g]))
            tiles.append(render_meshes(scene, cam))
            labels.append(f"{g}: {label}")
    cols = 1 + samples + 3
    img = image_grid(tiles, cols=cols, labels=labels)
    save_png(out, img)
    return img
