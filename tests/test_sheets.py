"""Analytic garment sheets and the decoders fitted to them."""

from __future__ import annotations

import numpy as np
import torch

from clothwild.body.model import BodyShape
from clothwild.cloth.anchors import anny_anchor_indices
from clothwild.cloth.config import garment_box, garment_config
from clothwild.cloth.decoder import ClothDecoder, encode_offsets
from clothwild.cloth.sheets import (
    SHEETS,
    FitConfig,
    SheetField,
    cached_sheet_decoder,
    fit_sheet_decoder,
    folded_forward,
    sheet_region,
)


def test_sheet_field_values(anny_body):
    body = anny_body.canonical(BodyShape("neutral"), "tpose")
    f = SheetField(anny_body, body, "uppercloth")
    spec, cfg = SHEETS["uppercloth"], garment_config("uppercloth")
    region = np.nonzero(sheet_region(anny_body, body, "uppercloth"))[0]
    verts = body.verts.double().numpy()
    # the chest: a region vertex on the front of the torso, pushed out along +z
    front = region[np.argmax(verts[region, 2] - 10 * np.abs(verts[region, 0]))]
    on_sheet = verts[front] + np.array([0.0, 0.0, spec.offset])
    assert f(on_sheet[None])[0] < cfg.iso  # inside the slab
    assert np.isclose(f(on_sheet[None])[0], -spec.half_thickness, atol=2e-3)
    far = verts[front] + np.array([0.0, 0.0, 0.5])
    assert f(far[None])[0] == cfg.d_max
    # the head is outside the upper cloth's region: well outside the slab
    head = verts[np.argmax(verts[:, 1])] + np.array([0.0, 0.02, 0.0])
    assert f(head[None])[0] > cfg.iso + 0.01


def test_folded_forward_equals_network():
    torch.manual_seed(0)
    dec = ClothDecoder(6, 12, 50)
    anchors, pts = torch.randn(50, 3) * 0.3, torch.randn(200, 3) * 0.3
    zc, zs = torch.randn(6), torch.randn(12)
    ref = dec(zc[None], zs[None], encode_offsets(pts[None], anchors[None]))[0]
    assert torch.allclose(folded_forward(dec, pts, anchors, zc, zs), ref, atol=1e-5)


def test_fit_reduces_error_and_caches(anny_body, tmp_path):
    idx = anny_anchor_indices(anny_body, "shoes")
    body = anny_body.canonical(BodyShape("neutral"), "tpose")
    field = SheetField(anny_body, body, "shoes")
    lo, hi = garment_box("shoes", body)
    pts = (lo + np.random.default_rng(5).random((2000, 3)) * (hi - lo)).astype(np.float32)
    target = torch.from_numpy(field(pts.astype(np.float64)).astype(np.float32))
    anchors = body.verts[torch.as_tensor(idx)].float()

    def err(dec: ClothDecoder) -> float:
        with torch.no_grad():
            pred = folded_forward(dec, torch.from_numpy(pts), anchors, torch.zeros(0),
                                  torch.zeros(4))
        return float((pred - target).abs().mean())

    torch.manual_seed(0)
    untrained = ClothDecoder(0, 4, 100)
    cfg = FitConfig(steps=30, batch=1024, lr=1e-3, seed=0)
    fitted = fit_sheet_decoder(anny_body, "shoes", idx, cfg)
    assert err(fitted) < 0.5 * err(untrained)
    cfg = FitConfig(steps=2, batch=256, seed=1)
    a, lip_a, cached_a = cached_sheet_decoder(anny_body, "shoes", idx, cfg, cache_dir=tmp_path)
    b, lip_b, cached_b = cached_sheet_decoder(anny_body, "shoes", idx, cfg, cache_dir=tmp_path)
    assert (cached_a, cached_b) == (False, True)
    assert lip_a == lip_b and lip_a > 0
    for k, v in a.state_dict().items():
        assert torch.equal(v, b.state_dict()[k]), k
    # a damaged cache file is refitted, not fatal
    (path,) = tmp_path.glob("*.pt")
    path.write_bytes(b"broken")
    _, _, cached_c = cached_sheet_decoder(anny_body, "shoes", idx, cfg, cache_dir=tmp_path)
    assert cached_c is False
