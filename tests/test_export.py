"""Mesh export (OBJ, GLB) and atomic writes."""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np
import pytest
import trimesh

from clothwild.io.atomic import atomic_write_bytes, atomic_write_text
from clothwild.io.export import MESH_COLORS, glb_bytes, obj_bytes, write_outputs


def tiny_mesh(seed: int, n: int = 8) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    v = rng.uniform(-1, 1, (n, 3))
    f = np.array([[i, (i + 1) % n, (i + 3) % n] for i in range(n)], dtype=np.int64)
    return v, f


def test_obj_parses_back_to_the_same_mesh() -> None:
    v, f = tiny_mesh(0)
    data = obj_bytes(v, f)
    assert data.startswith(b"# clothwild\n")
    text = data.decode("ascii")
    assert text.count("\nv ") == len(v) and text.count("\nf ") == len(f)
    assert f"f {f[0, 0] + 1} {f[0, 1] + 1} {f[0, 2] + 1}" in text  # 1-based
    m = trimesh.load(io.BytesIO(data), file_type="obj", process=False)
    assert isinstance(m, trimesh.Trimesh)
    np.testing.assert_allclose(m.vertices, v, atol=1e-6)
    np.testing.assert_array_equal(m.faces, f)


def test_obj_of_an_empty_mesh() -> None:
    assert obj_bytes(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)) == b"# clothwild\n"


def test_glb_scene_has_one_coloured_geometry_per_mesh() -> None:
    meshes = {
        "body": tiny_mesh(1, 10),
        "uppercloth": tiny_mesh(2, 6),
        "pants": tiny_mesh(3, 7),
        "shoes": tiny_mesh(4, 5),
        "skirts": (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)),  # skipped
    }
    data = glb_bytes(meshes)
    assert data[:4] == b"glTF"
    scene = trimesh.load(io.BytesIO(data), file_type="glb", process=False)
    assert isinstance(scene, trimesh.Scene)
    assert set(scene.geometry) == {"body", "uppercloth", "pants", "shoes"}
    assert len(scene.graph.nodes_geometry) == 4
    for name, g in scene.geometry.items():
        v, f = meshes[name]
        np.testing.assert_allclose(g.vertices, v, atol=1e-6)
        np.testing.assert_array_equal(g.faces, f)
        assert g.visual.kind == "vertex"
        colors = np.asarray(g.visual.vertex_colors)
        assert colors.shape == (len(v), 4)
        np.testing.assert_array_equal(colors, np.tile(MESH_COLORS[name], (len(v), 1)))
    # garments are told apart by colour
    assert len({MESH_COLORS[n] for n in scene.geometry}) == 4


def test_write_outputs(tmp_path: Path) -> None:
    paths = write_outputs(tmp_path / "out", {"a.obj": b"x", "b.glb": b"yz"})
    assert [p.name for p in paths] == ["a.obj", "b.glb"]
    assert (tmp_path / "out" / "a.obj").read_bytes() == b"x"
    assert sorted(os.listdir(tmp_path / "out")) == ["a.obj", "b.glb"]


def test_atomic_write_leaves_no_temp_file(tmp_path: Path) -> None:
    target = tmp_path / "sub" / "mesh.obj"
    assert atomic_write_bytes(target, b"hello") == target
    assert target.read_bytes() == b"hello"
    atomic_write_text(target, "naïve")
    assert target.read_text(encoding="utf-8") == "naïve"
    assert os.listdir(target.parent) == ["mesh.obj"]


def test_atomic_write_failure_leaves_nothing(tmp_path: Path,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[str] = []

    def broken_replace(src: str, dst: object) -> None:
        seen.append(src)
        assert Path(src).read_bytes() == b"data"  # the temp file was fully written
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    target = tmp_path / "mesh.glb"
    with pytest.raises(OSError, match="disk full"):
        atomic_write_bytes(target, b"data")
    assert seen and not target.exists()
    assert os.listdir(tmp_path) == []


def test_atomic_write_failure_keeps_the_old_file(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "mesh.obj"
    target.write_bytes(b"old")

    def broken_replace(src: str, dst: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(KeyboardInterrupt):
        atomic_write_bytes(target, b"new")
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["mesh.obj"]
