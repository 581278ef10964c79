"""The shipped cloth model (clothwild/assets/cloth_anny): integrity and plausibility."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import torch

from clothwild.body.model import BodyShape
from clothwild.cloth.config import garment_config
from clothwild.cloth.garments import garment_extent
from clothwild.cloth.trained import (
    CLOTH_MODEL_DIR,
    TrainedClothAssets,
    read_checksums,
    sha256_file,
)
from clothwild.errors import AssetError
from clothwild.names import BODY_PARTS, GARMENTS
from clothwild.recon.pipeline import ReconConfig, decode_garment
from clothwild.recon.pose import nearest_body_vertices

#: Body parts the mean garment must lie over, and one that it must cover.
REGION = {
    "uppercloth": ({"torso", "upper_arm", "lower_arm", "hand", "upper_leg"}, "spine2"),
    "coat": ({"torso", "upper_arm", "lower_arm", "hand", "upper_leg", "lower_leg"}, "spine2"),
    "pants": ({"torso", "upper_leg", "lower_leg", "foot"}, "left_knee"),
    "skirts": ({"torso", "upper_leg", "lower_leg", "foot"}, "left_hip"),
    "shoes": ({"foot", "lower_leg"}, "left_foot"),
}


@pytest.fixture(scope="module")
def shipped() -> TrainedClothAssets:
    return TrainedClothAssets()


def test_every_garment_ships_with_a_matching_checksum(shipped):
    assert shipped.available() == GARMENTS
    sums = read_checksums(CLOTH_MODEL_DIR)
    for g in GARMENTS:
        path = CLOTH_MODEL_DIR / f"{g}.pt"
        assert sha256_file(path) == sums[path.name]
        assert path.stat().st_size < 25 * 2**20
        assert shipped.lipschitz(g) > 0
        assert shipped.anchor_index(g).shape == (garment_config(g).num_anchors,)
    assert (CLOTH_MODEL_DIR / "MODEL_CARD.md").exists()


def test_a_tampered_copy_is_refused(tmp_path):
    folder = tmp_path / "model"
    shutil.copytree(CLOTH_MODEL_DIR, folder)
    data = bytearray((folder / "pants.pt").read_bytes())
    data[len(data) // 2] ^= 0x01
    (folder / "pants.pt").write_bytes(bytes(data))
    with pytest.raises(AssetError, match="pants.pt: checksum mismatch"):
        TrainedClothAssets(folder).decoder("pants")
    shoes = TrainedClothAssets(folder).decoder("shoes")  # the others still load
    assert shoes.num_anchors == 100


def test_a_missing_folder_is_named_as_one(tmp_path):
    """A folder that is not there read as "no uppercloth decoder in the cloth model
    folder" (or, in the cloth model's benchmark, "no trained decoders")."""
    with pytest.raises(AssetError, match="nope: no such folder; expected a cloth model"):
        TrainedClothAssets(tmp_path / "nope")
    (tmp_path / "f.pt").write_bytes(b"x")
    with pytest.raises(AssetError, match="f.pt: a file; expected a cloth model folder"):
        TrainedClothAssets(tmp_path / "f.pt")
    with pytest.raises(ValueError, match="folder: expected a cloth model folder or None"):
        TrainedClothAssets(3)
    from clothwild.bench.cloth_model import run_cloth_model_bench

    with pytest.raises(AssetError, match="no such folder"):
        run_cloth_model_bench(folder=tmp_path / "nope")


@pytest.mark.parametrize("garment", GARMENTS)
def test_mean_code_decodes_a_plausible_garment(anny_body, shipped, garment):
    cfg = garment_config(garment)
    body = anny_body.canonical(BodyShape("female"), cfg.canonical_pose)
    dec = shipped.decoder(garment)
    (verts, faces), _, _ = decode_garment(
        shipped, garment, body, torch.zeros(dec.n_z_cut), torch.zeros(dec.n_z_style),
        ReconConfig(resolution=64))
    assert len(faces) > 200
    parts = anny_body.part_labels[nearest_body_vertices(verts, body)]
    allowed, joint = REGION[garment]
    inside = np.isin(parts, [BODY_PARTS.index(p) for p in allowed]).mean()
    assert inside > 0.97
    j = body.named_joints[joint].double().numpy()
    # the garment passes close around the joint the region is centred on (a skirt hangs
    # from the waist, wider than the hips)
    assert np.linalg.norm(verts - j, axis=1).min() < (0.2 if garment == "skirts" else 0.12)


def test_the_shoe_region_and_mask_lose_none_of_the_surface(anny_body, shipped):
    from clothwild.recon.grid import GridSpec, narrow_band_field
    from clothwild.recon.mesh import extract_mesh

    g = "shoes"
    cfg, ctl = garment_config(g), shipped.controls(g)
    body = anny_body.canonical(BodyShape("male", (0.3, 0.8, 0.7, 0.9)), cfg.canonical_pose)
    lo, hi = shipped.grid_box(g, body)
    grid = GridSpec(tuple(lo), tuple(hi), 128)
    region = shipped.grid_region(g, body, grid)
    assert shipped.grid_region("pants", body, grid) is None
    size = np.subtract(region[1], region[0])
    assert size.prod() < 0.2 * grid.num_points
    codes = [torch.zeros(4), torch.as_tensor(ctl.code(height=1.0, toe_volume=1.0)).float(),
             torch.as_tensor(ctl.code(height=0.0, toe_volume=0.0)).float()]
    anchors = body.verts[torch.as_tensor(shipped.anchor_index(g))].float()
    from clothwild.cloth.decoder import fold_decoder

    mask = shipped.grid_mask(g, body, grid)
    assert shipped.grid_mask("pants", body, grid) is None
    outside = np.ones(grid.shape, bool)
    outside[tuple(slice(a, b) for a, b in zip(*region, strict=True))] = False
    assert not mask[outside].any() and mask.sum() < 0.7 * size.prod()
    # every grid point within the margin of a foot or ankle vertex is in the mask
    from scipy.spatial import cKDTree

    idx = np.argwhere(~outside)
    d, _ = cKDTree(shipped._shoe_vertices(g, body)).query(grid.index_to_world(idx))
    within = np.zeros(grid.shape, bool)
    within[tuple(idx[d <= shipped.SHOE_REGION_MARGIN].T)] = True
    assert mask[within].all() and within.sum() > 0.5 * mask.sum()
    for z in codes:
        fn = fold_decoder(shipped.decoder(g), torch.zeros(0), z, anchors)
        full = narrow_band_field(fn, grid, cfg.iso, lipschitz=shipped.lipschitz(g))
        part = narrow_band_field(fn, grid, cfg.iso, lipschitz=shipped.lipschitz(g),
                                 region=region)
        masked = narrow_band_field(fn, grid, cfg.iso, lipschitz=shipped.lipschitz(g),
                                   region=region, mask=mask)
        a = extract_mesh(full.volume, grid, cfg.iso)
        assert len(a[1]) > 1000
        for nb in (part, masked):
            b = extract_mesh(nb.volume, grid, cfg.iso)
            assert np.array_equal(a[1], b[1]) and np.array_equal(a[0], b[0])
        assert part.evaluated < full.evaluated / 4
        assert masked.evaluated < 0.8 * part.evaluated


@pytest.mark.parametrize("garment", ["uppercloth", "coat"])
def test_controls_move_the_sleeve(anny_body, shipped, garment):
    """Short to long sleeves, the coat's included (its extension stage: without it a
    request of 0.1 decoded to an empty mesh)."""
    body = anny_body.canonical(BodyShape("male"), "tpose")
    ctl = shipped.controls(garment)
    got = []
    for v in (0.1, 0.5, 0.9):
        zc, zs = ctl.split(ctl.code(sleeve_length=v))
        (verts, faces), _, _ = decode_garment(shipped, garment, body, zc, zs,
                                              ReconConfig(resolution=64))
        assert len(faces) > 1000, v
        got.append(garment_extent(garment, verts, body))
    assert got[0] < 0.3 < got[1] < got[2] and got[2] > 0.7, got


def test_params_file_with_controls_reconstructs(tmp_path):
    from pathlib import Path

    import clothwild

    example = Path(__file__).resolve().parent.parent / "examples" / "controls_params.json"
    recon = clothwild.reconstruct_from_params(example, tmp_path / "out",
                                              config=ReconConfig(resolution=48))
    assert set(recon.garments) == {"uppercloth", "skirts", "shoes"}
    for name in ("body.obj", "uppercloth.obj", "skirts.obj", "shoes.obj", "scene.glb"):
        assert (tmp_path / "out" / name).stat().st_size > 0
    assert all(len(r.posed[1]) for r in recon.garments.values())


def test_an_unknown_cloth_model_names_every_choice(anny_body):
    from clothwild.api import load_cloth_assets

    with pytest.raises(ValueError, match="'bogus'; expected auto, clothwild, smplicit or sheets"):
        load_cloth_assets("bogus", anny_body)  # type: ignore[arg-type]
