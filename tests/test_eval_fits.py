"""The SMPLicit-fits baseline: fitting a code to a garment mask moves it toward the mask."""

from __future__ import annotations

import numpy as np
import torch

from clothwild.body.model import BodyShape
from clothwild.bodynet.fit import FACING_CAMERA, BodyFit
from clothwild.cloth.trained import TrainedClothAssets
from clothwild.eval.fits import FitsConfig, fit_garment_codes, garments_in_parsing
from clothwild.recon.pipeline import ReconConfig, reconstruct
from clothwild.render.raster import Camera, rasterize


def _mask(model, fit, codes, assets, size):
    r = reconstruct(model, fit.shape, fit.rotations, codes, assets, fit.translation,
                    ReconConfig(resolution=40))
    v, f = r.garments["uppercloth"].posed
    cam = Camera("pinhole", size[0], size[1], focal=fit.focal[0],
                 principal=(fit.principal[0] + 0.5, fit.principal[1] + 0.5))
    return rasterize(v, f, cam).face >= 0


def test_fitting_a_code_to_a_sleeve_mask(anny_body):
    assets = TrainedClothAssets()
    shape = BodyShape("female", (0.8, 0.5, 0.5, 0.4, 0.5))
    rot = anny_body.identity_rotations(1)
    rot[0, 0] = FACING_CAMERA @ rot[0, 0]
    fit = BodyFit(shape, rot, torch.tensor([[0.0, 0.1, 2.6]]), (300.0, 300.0),
                  (95.5, 127.5), np.full((33, 2), np.nan), 0.0, 0.0)
    size = (192, 256)
    ctl = assets.controls("uppercloth")
    code = ctl.code(sleeve_length=1.0, hem=0.9)
    target = _mask(anny_body, fit, {"uppercloth": ctl.split(code)}, assets, size)
    zero = {"uppercloth": (torch.zeros(6), torch.zeros(12))}
    start = _mask(anny_body, fit, zero, assets, size)
    posed = anny_body.forward(anny_body.rest(shape), fit.rotations, fit.translation)
    codes, seconds = fit_garment_codes(anny_body, assets, fit, posed,
                                       {"uppercloth": target}, FitsConfig(iterations=60))
    got = _mask(anny_body, fit, codes, assets, size)

    def iou(a, b):
        return (a & b).sum() / (a | b).sum()

    assert iou(got, target) > iou(start, target) + 0.02, (iou(start, target), iou(got, target))
    assert seconds > 0
    # the fit froze the decoder only while it ran: its weights train again, no gradient left
    params = list(assets.decoder("uppercloth").parameters())
    assert all(p.requires_grad for p in params) and all(p.grad is None for p in params)


def test_garments_in_parsing():
    parsing = np.zeros((10, 10), np.uint8)
    parsing[:5] = 5    # upper clothes
    parsing[5:, :5] = 9  # pants
    parsing[9, 9] = 18   # one shoe pixel: too few
    found = garments_in_parsing(parsing)
    assert set(found) == {"uppercloth", "pants"} and found["uppercloth"].sum() == 50
