"""SMPLicit's own fitting framework: its pixel samples, its loss and its fit, against slow
per-pixel loops written the release's way."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from clothwild.eval.release_fits import (
    RELEASE_GARMENTS,
    ReleaseFitsConfig,
    clean_parsing,
    fit_release_codes,
    pixel_samples,
    release_fit_loss,
    released_garments,
)
from clothwild.names import GARMENTS


def test_every_garment_has_the_releases_settings():
    assert set(RELEASE_GARMENTS) == set(GARMENTS)
    # image_fitting_options.py: the LIP ids, the occluders, w_pos
    assert {g: (s.lip, set(s.occluders), s.weight_positives)
            for g, s in RELEASE_GARMENTS.items()} == {
        "uppercloth": (5, {9, 11, 7, 2}, 3.0), "coat": (7, {11, 2}, 10.0),
        "pants": (9, {5, 7}, 10.0), "skirts": (12, {5, 7}, 600.0), "shoes": (18, set(), 5.0)}
    c = ReleaseFitsConfig()
    assert (c.iterations, c.lr, c.lr_decayed, c.pixels_per_step, c.resolution,
            c.near_body, c.min_pixels, c.weight_reg, c.weight_negatives) == (
        200, 0.01, 0.0003, 100, 64, 0.01, 200, 6.0, 3.0)
    with pytest.raises(ValueError, match="iterations"):
        ReleaseFitsConfig(iterations=0)
    with pytest.raises(ValueError, match="lr"):
        ReleaseFitsConfig(lr=-1.0)
    with pytest.raises(ValueError, match="seed"):
        ReleaseFitsConfig(seed=-1)


def test_cleaning_turns_small_labels_into_something_else():
    p = np.zeros((20, 20), np.int64)
    p[:3] = 5           # 60 upper-cloth pixels: kept
    p[3, :10] = 7       # 10 coat pixels: cleaned
    p[4:8] = 2          # 80 hair pixels: under the hair's 100, cleaned
    p[8, :5] = 14       # an arm: never cleaned
    p[9, :3] = 19       # the right shoe: never cleaned (and never fitted)
    out = clean_parsing(p)
    assert (out[:3] == 5).all() and (out[3, :10] == 25).all() and (out[4:8] == 25).all()
    assert (out[8, :5] == 14).all() and (out[9, :3] == 19).all() and p[3, 0] == 7
    assert released_garments(out) == ["uppercloth"]
    p[10:15] = 18
    p[15:20] = 9
    assert released_garments(clean_parsing(p)) == ["uppercloth", "pants", "shoes"]


def _slow_samples(pixels, depth, parsing, body_depth, garment, d_max):
    """The release's loop: every pixel, row by row, its points kept by the same rules."""
    spec = RELEASE_GARMENTS[garment]
    h, w = parsing.shape
    inside = (pixels[:, 0] > 0) & (pixels[:, 1] > 0) & (pixels[:, 0] < w) & \
        (pixels[:, 1] < h)
    ij = pixels.astype(np.int64)
    groups, targets = [], []
    for y in range(h):
        for x in range(w):
            here = np.flatnonzero(inside & (ij[:, 0] == x) & (ij[:, 1] == y))
            if len(here) == 0 or parsing[y, x] == 0:
                continue
            here = here[depth[here] < body_depth[y, x]]
            if len(here) == 0 or parsing[y, x] in spec.occluders:
                continue
            groups.append(here)
            targets.append(d_max - (parsing[y, x] == spec.lip) * d_max)
    return groups, targets


def test_pixel_samples_are_the_releases_loop():
    rng = np.random.default_rng(3)
    h, w = 12, 15
    parsing = rng.choice([0, 5, 9, 7, 14, 25], size=(h, w))
    body_depth = np.where(rng.random((h, w)) < 0.3, np.inf, rng.uniform(2, 3, (h, w)))
    pixels = rng.uniform(-2, 17, (400, 2))
    pixels[:5] = [[0.0, 3.0], [3.0, 0.0], [15.0, 3.0], [3.0, 12.0], [0.5, 0.5]]  # edges
    depth = rng.uniform(1.8, 3.2, 400)
    for garment in ("uppercloth", "pants", "shoes"):
        points, starts, target = pixel_samples(pixels, depth, parsing, body_depth, garment, 0.1)
        groups, targets = _slow_samples(pixels, depth, parsing, body_depth, garment, 0.1)
        assert len(starts) == len(groups) + 1 and starts[-1] == len(points)
        got = [points[a:b].tolist() for a, b in zip(starts[:-1], starts[1:], strict=True)]
        assert got == [g.tolist() for g in groups], garment
        np.testing.assert_array_equal(target, targets)
    # the pixel (0, 0) is reached by 0.5 only: 0.0 lies on the image's edge, outside
    assert 4 in points and 0 not in points and 1 not in points


def test_the_loss_is_the_releases_per_pixel_sum():
    rng = np.random.default_rng(0)
    values = torch.tensor(rng.uniform(-0.02, 0.15, 30), requires_grad=True)
    segment = torch.tensor(np.sort(rng.integers(0, 6, 30)))
    segment[:6] = torch.arange(6)  # every pixel holds a point
    segment, _ = segment.sort()
    target = torch.tensor([0.0, 0.1, 0.0, 0.1, 0.1, 0.0])
    loss = release_fit_loss(values, segment, target, 0.1, 10.0, 3.0)
    slow = 0.0
    for s in range(6):
        v = values[segment == s]
        slow = slow + (10.0 * torch.min(v) if target[s] == 0 else
                       3.0 * torch.abs(v - 0.1).max())
    assert float(loss.detach()) == pytest.approx(float(slow.detach()), rel=1e-12)
    (g,) = torch.autograd.grad(loss, values)
    (g_slow,) = torch.autograd.grad(slow, values)
    torch.testing.assert_close(g, g_slow)


def _scene(anny_body, assets, sleeve):
    """A person facing the camera, the LIP parsing of her body with one upper garment."""
    from clothwild.body.model import BodyShape
    from clothwild.bodynet.fit import FACING_CAMERA, BodyFit
    from clothwild.photo import fit_raster_camera
    from clothwild.recon.pipeline import ReconConfig, reconstruct
    from clothwild.render.raster import rasterize

    shape = BodyShape("female", (0.8, 0.5, 0.5, 0.4, 0.5))
    rot = anny_body.identity_rotations(1)
    rot[0, 0] = FACING_CAMERA @ rot[0, 0]
    fit = BodyFit(shape, rot, torch.tensor([[0.0, 0.1, 2.6]]), (300.0, 300.0),
                  (95.5, 127.5), np.full((33, 2), np.nan), 0.0, 0.0)
    ctl = assets.controls("uppercloth")
    codes = {"uppercloth": ctl.split(ctl.code(sleeve_length=sleeve, hem=0.9))}
    r = reconstruct(anny_body, shape, fit.rotations, codes, assets, fit.translation,
                    ReconConfig(resolution=40))
    cam = fit_raster_camera(fit, 192, 256)
    parsing = np.zeros((256, 192), np.int64)
    parsing[rasterize(*r.body, cam).face >= 0] = 14  # skin
    v, f = r.garments["uppercloth"].posed
    parsing[rasterize(v, f, cam).face >= 0] = 5
    posed = anny_body.forward(anny_body.rest(shape), fit.rotations, fit.translation)
    return fit, posed, parsing


def test_fitting_follows_the_parsing_and_repeats(anny_body):
    from clothwild.cloth.trained import TrainedClothAssets

    assets = TrainedClothAssets()
    fit, posed, parsing = _scene(anny_body, assets, sleeve=1.0)
    config = ReleaseFitsConfig(iterations=40)
    codes, seconds = fit_release_codes(anny_body, assets, fit, posed, parsing, config)
    assert set(codes) == {"uppercloth"} and seconds > 0
    z_cut, z_style = codes["uppercloth"]
    assert z_cut.shape == (6,) and z_style.shape == (12,)
    again, _ = fit_release_codes(anny_body, assets, fit, posed, parsing, config)
    torch.testing.assert_close(again["uppercloth"][0], z_cut, rtol=0, atol=0)
    # another seed starts elsewhere
    other, _ = fit_release_codes(anny_body, assets, fit, posed, parsing,
                                 ReleaseFitsConfig(iterations=40, seed=1))
    assert not torch.equal(other["uppercloth"][1], z_style)
    # the fit froze the decoder only while it ran
    params = list(assets.decoder("uppercloth").parameters())
    assert all(p.requires_grad for p in params) and all(p.grad is None for p in params)
    # without its regulariser, the data term alone moves the codes where the long sleeves
    # are (the sleeve control's direction), and a short-sleeved parsing the other way
    long_fit, _ = fit_release_codes(anny_body, assets, fit, posed, parsing,
                                    ReleaseFitsConfig(iterations=60, weight_reg=0.0))
    fit2, posed2, short = _scene(anny_body, assets, sleeve=0.0)
    short_fit, _ = fit_release_codes(anny_body, assets, fit2, posed2, short,
                                     ReleaseFitsConfig(iterations=60, weight_reg=0.0))
    ctl = assets.controls("uppercloth")

    def sleeve(c):
        return ctl.params(torch.cat(c))["sleeve_length"]

    assert sleeve(long_fit["uppercloth"]) > sleeve(short_fit["uppercloth"])


def test_a_garment_with_too_few_pixels_is_not_fitted(anny_body):
    from clothwild.cloth.trained import TrainedClothAssets

    assets = TrainedClothAssets()
    fit, posed, parsing = _scene(anny_body, assets, sleeve=1.0)
    n = int((parsing == 5).sum())
    codes, _ = fit_release_codes(anny_body, assets, fit, posed, parsing,
                                 ReleaseFitsConfig(iterations=2, min_pixels=10 * n))
    assert codes == {}
    parsing[parsing == 5] = 14  # no garment in the parsing at all
    assert fit_release_codes(anny_body, assets, fit, posed, parsing,
                             ReleaseFitsConfig(iterations=2))[0] == {}
