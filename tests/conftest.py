"""Shared fixtures: one Anny model and one fake SMPL model per test session."""

from __future__ import annotations

import pytest
from fakes import write_fake_smpl_pkl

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
