"""Shared fixtures: one Anny model, one fake SMPL model and one folder of fake release
files (SMPL + SMPLicit, official layouts) per test session."""

from __future__ import annotations

import json

import pytest
from fakes import POSE2POSE_DOC, write_fake_smpl_pkl, write_fake_smplicit_folder

from clothwild.body.anny import AnnyBody
from clothwild.body.smpl import SMPLBody


@pytest.fixture(scope="session")
def anny_body() -> AnnyBody:
    """The Anny model, built once (about 2 s from the machine's cache)."""
    return AnnyBody()


@pytest.fixture(scope="session")
def smpl_body(tmp_path_factory: pytest.TempPathFactory) -> SMPLBody:
    """A neutral SMPL model loaded from a fake pickle of the official layout."""
    path = tmp_path_factory.mktemp("smpl_fixture") / "SMPL_NEUTRAL.pkl"
    write_fake_smpl_pkl(path, gender="neutral", num_verts=300, seed=0)
    return SMPLBody.from_file(path, "neutral")


@pytest.fixture(scope="session")
def release_dirs(tmp_path_factory: pytest.TempPathFactory):
    """``root`` with ``root/smpl/SMPL_NEUTRAL.pkl`` (600 vertices), ``root/smplicit/``
    (hand-built slab decoders and cluster files in the official layout) and
    ``root/p2p.json`` (:data:`fakes.POSE2POSE_DOC`)."""
    root = tmp_path_factory.mktemp("release")
    write_fake_smpl_pkl(root / "smpl" / "SMPL_NEUTRAL.pkl", num_verts=600, seed=1)
    write_fake_smplicit_folder(root / "smplicit", num_vertices=600)
    (root / "p2p.json").write_text(json.dumps(POSE2POSE_DOC))
    return root


@pytest.fixture(scope="session")
def make_synth(anny_body, tmp_path_factory):
    """A function that writes a small synthetic data set folder and returns it:
    ``make_synth(name, n, seed=, split=, group_size=, size=(H, W) or None for the
    benchmark's 256x192, codes=False)``, no bystanders, one worker."""
    from dataclasses import replace

    from clothwild.synth.engine import SynthConfig, generate
    from clothwild.synth.render import RenderConfig
    from clothwild.synth.scene import SceneConfig
    from clothwild.synth.writer import WriterConfig

    def make(name: str, n: int, *, seed: int, split: str, group_size: int,
             size: tuple[int, int] | None = None, codes: bool = False):
        render = RenderConfig() if size is None else RenderConfig(height=size[0],
                                                                  width=size[1])
        config = SynthConfig(scene=replace(SceneConfig(group_size=group_size),
                                           p_bystander=0.0),
                             render=render, writer=WriterConfig(codes=codes))
        root = tmp_path_factory.mktemp(name)
        generate(root, n, seed=seed, split=split, workers=1, config=config, model=anny_body)
        return root

    return make


@pytest.fixture(scope="session")
def tiny_synth(make_synth):
    """A synthetic data set folder with 8 ``val`` samples rendered at 64x48 (no codes)."""
    return make_synth("tiny_synth", 8, seed=5, split="val", group_size=2, size=(64, 48))


@pytest.fixture(scope="session")
def photo_synth(make_synth):
    """Three synthetic test photos at the benchmark's 256x192, one person each."""
    return make_synth("photo_synth", 3, seed=11, split="test", group_size=1)


@pytest.fixture(scope="session")
def coded_synth(make_synth):
    """Four synthetic people at 64x48 whose garments carry their cloth-model codes."""
    return make_synth("coded_synth", 4, seed=21, split="val", group_size=1, size=(64, 48),
                      codes=True)
