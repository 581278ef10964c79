"""Mesh export (OBJ, GLB) and atomic writes."""

from __future__ import annotations

import io
import os
import stat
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


def _percent_obj(v: np.ndarray, f: np.ndarray) -> bytes:
    """The OBJ text by Python's %-formatting (the slow reference)."""
    text = "# clothwild\n" + "".join(f"v {a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v.tolist())
    return (text + "".join(f"f {a} {b} {c}\n" for a, b, c in (f + 1).tolist())).encode()


def test_obj_text_equals_percent_formatting() -> None:
    rng = np.random.default_rng(4)
    for scale in (1e-7, 1e-3, 1.0, 1e3, 1e9, 1e15):
        v = rng.normal(0, scale, (300, 3))
        v[::5] = np.round(v[::5] * 2e6) / 2e6  # exact and near half-way points
        f = rng.integers(0, 10 ** rng.integers(1, 8), (200, 3))
        assert obj_bytes(v, f) == _percent_obj(v, f), scale
    special = np.array([[0.0, -0.0, 1e-9], [-1e-9, 5e-7, -5e-7], [2.5e-6, -2.5e-6, 1.0000005],
                        [9.9999995, -9.9999995, 999.9999996], [np.nan, np.inf, -np.inf],
                        [1e20, -1e20, 4503599627.370496], [0.1234565, 123456.1234565, 7.0]])
    faces = np.array([[0, 9, 99], [999, 1000, 2 ** 40]])
    assert obj_bytes(special, faces) == _percent_obj(special, faces)


def test_format_ints_and_fixed_edge_cases() -> None:
    from clothwild.io.export import format_fixed, format_ints

    ints = np.array([0, 1, -1, 9, -10, 999, 1000, 2 ** 62, -(2 ** 62), 10 ** 18, 2 ** 63 - 1,
                     -(2 ** 63)])
    rows = format_ints(ints)
    assert [bytes(r[r != 0]) for r in rows] == [b"%d" % x for x in ints.tolist()]
    assert format_fixed(np.zeros(0)).shape[0] == 0 and format_ints(np.zeros(0)).shape[0] == 0
    x = np.array([0.125, -0.5, 2.675])
    assert [bytes(r[r != 0]) for r in format_fixed(x, 2)] == [b"%.2f" % y for y in x]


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


def test_write_outputs_removes_what_an_earlier_reconstruction_left(tmp_path: Path) -> None:
    from clothwild.io.export import RECONSTRUCTION_FILES

    out = tmp_path / "out"
    write_outputs(out, {"body.obj": b"1", "pants.obj": b"2", "preview.png": b"3"})
    (out / "notes.txt").write_text("mine")
    # the new reconstruction wears a skirt and has no preview (an edit)
    write_outputs(out, {"body.obj": b"4", "skirts.obj": b"5"}, replaces=RECONSTRUCTION_FILES)
    assert sorted(os.listdir(out)) == ["body.obj", "notes.txt", "skirts.obj"]
    assert {"body.obj", "pants.obj", "scene.glb", "params.json", "preview.png",
            "viewer.html"} <= set(RECONSTRUCTION_FILES)
    write_outputs(out, {"motion.glb": b"6"})  # another kind of output replaces nothing
    assert sorted(os.listdir(out)) == ["body.obj", "motion.glb", "notes.txt", "skirts.obj"]


def test_a_signal_during_the_renames_waits_for_the_last_one(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import signal

    from clothwild.io.atomic import atomic_write_files

    real = os.replace
    calls: list[str] = []
    seen: list[object] = []

    def replace_then_interrupt(src: str, dst: object) -> None:
        calls.append(src)
        if len(calls) == 1:
            seen.append(signal.getsignal(signal.SIGINT))  # the block's handler
            # Ctrl-C after the first file, raised in this (the main) thread: its handler
            # runs before raise_signal returns
            signal.raise_signal(signal.SIGINT)
        real(src, dst)

    (tmp_path / "old.obj").write_bytes(b"0")  # an earlier write's, replaced by this one
    (tmp_path / "frames" / "0000").mkdir(parents=True)
    (tmp_path / "frames" / "0000" / "x.obj").write_bytes(b"0")
    monkeypatch.setattr(os, "replace", replace_then_interrupt)
    # under Python's own Ctrl-C handler, whatever an earlier test or library left: two
    # full clean-clone runs saw the block end without the interrupt here, which no run
    # of the tests before it alone reproduced
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            atomic_write_files(tmp_path, {"a.obj": b"1", "b.obj": b"2", "c.obj": b"3"},
                               remove=["old.obj", "frames/0000/x.obj"])
    except pytest.fail.Exception:
        pytest.fail(f"no KeyboardInterrupt: SIGINT's handler was {before!r} before the "
                    f"test, {seen!r} in the block")
    finally:
        if before is not None:
            signal.signal(signal.SIGINT, before)
    # all, the earlier files removed (and the folders they leave empty), then stop: the
    # removal ran after the interrupt's re-raise before, leaving old files beside new
    assert sorted(os.listdir(tmp_path)) == ["a.obj", "b.obj", "c.obj"]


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
        raise KeyboardInterrupt("in os.replace")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(KeyboardInterrupt, match=r"in os\.replace"):
        atomic_write_bytes(target, b"new")
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["mesh.obj"]


@pytest.mark.skipif(os.name != "posix", reason="POSIX permission bits")
@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_atomic_write_gives_a_new_file_the_umask_mode(tmp_path: Path, umask: int) -> None:
    """Not mkstemp's owner-only 0o600: what ``open(path, "wb")`` gives a new file."""
    old = os.umask(umask)
    try:
        atomic_write_bytes(tmp_path / "new.obj", b"x")
        with open(tmp_path / "plain.obj", "wb") as f:
            f.write(b"x")
    finally:
        os.umask(old)
    got = stat.S_IMODE(os.stat(tmp_path / "new.obj").st_mode)
    assert got == 0o666 & ~umask
    assert got == stat.S_IMODE(os.stat(tmp_path / "plain.obj").st_mode)


@pytest.mark.skipif(os.name != "posix", reason="POSIX permission bits")
def test_atomic_write_keeps_the_replaced_file_mode(tmp_path: Path) -> None:
    target = tmp_path / "scene.glb"
    target.write_bytes(b"old")
    os.chmod(target, 0o640)
    atomic_write_bytes(target, b"new")
    assert target.read_bytes() == b"new"
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o640


@pytest.mark.skipif(os.name != "posix", reason="POSIX permission bits")
def test_umask_read_without_proc_leaves_it_unchanged(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where ``/proc/self/status`` cannot be read, the umask is read by setting it back."""
    import builtins

    from clothwild.io import atomic

    real_open = builtins.open

    def no_proc(file: object, *args: object, **kwargs: object) -> object:
        if str(file).startswith("/proc/"):
            raise FileNotFoundError(file)
        return real_open(file, *args, **kwargs)

    old = os.umask(0o027)
    try:
        direct = atomic._umask()
        monkeypatch.setattr(builtins, "open", no_proc)
        fallback = atomic._umask()
        after = os.umask(0o027)
    finally:
        os.umask(old)
    assert direct == fallback == after == 0o027


def test_a_set_of_files_is_written_all_or_none(tmp_path, monkeypatch):
    """``atomic_write_files``: a folder where one of the files should go fails before any
    is written (``reconstruct-params`` left body.obj and uppercloth.obj behind when
    skirts.obj was a folder); a failure while writing leaves no file and no temporary."""
    from clothwild.io import atomic
    from clothwild.io.atomic import atomic_write_files

    out = tmp_path / "out"
    files = {"a.obj": b"a", "frames/0000.png": b"p", "b.glb": b"b"}
    assert [p.name for p in atomic_write_files(out, files)] == ["a.obj", "0000.png", "b.glb"]
    assert (out / "frames" / "0000.png").read_bytes() == b"p"

    blocked = tmp_path / "blocked"
    (blocked / "b.glb").mkdir(parents=True)
    with pytest.raises(IsADirectoryError, match=r"Is a directory: .*b\.glb") as err:
        atomic_write_files(blocked, files)
    assert err.value.filename == str(blocked / "b.glb")
    assert [p.name for p in blocked.rglob("*")] == ["b.glb"]  # nothing new, not even frames/

    real = atomic._write_temp
    calls = []

    def failing(path, data):
        calls.append(path.name)
        if len(calls) == 3:
            raise OSError(28, "No space left on device", str(path))
        return real(path, data)

    monkeypatch.setattr(atomic, "_write_temp", failing)
    fresh = tmp_path / "fresh"
    with pytest.raises(OSError, match="No space"):
        atomic_write_files(fresh, files)
    assert [p for p in fresh.rglob("*") if p.is_file()] == []  # no file, no .tmp


def test_writable_checks_refuse_what_cannot_be_written(tmp_path: Path) -> None:
    """The checks a long job makes before its work (``check_writable_folder`` / ``_file``):
    each refusal names the path; a NUL in a path was accepted (the write failed later)."""
    from clothwild.io.atomic import check_writable_file, check_writable_folder

    assert check_writable_folder(tmp_path / "new" / "deeper") == tmp_path / "new" / "deeper"
    assert check_writable_file(tmp_path / "a" / "g.PNG", ".png") == tmp_path / "a" / "g.PNG"
    (tmp_path / "f").write_text("x")
    with pytest.raises(ValueError, match="-o .*f: a file; expected a folder"):
        check_writable_folder(tmp_path / "f", "-o")
    with pytest.raises(ValueError, match="not a writable folder"):
        check_writable_folder(tmp_path / "f" / "under")
    with pytest.raises(ValueError, match="--preview .*x.jpg: expected the path of a .png"):
        check_writable_file(tmp_path / "x.jpg", ".png", "--preview")
    with pytest.raises(ValueError, match="expected the path of a .png file to write"):
        (tmp_path / "d.png").mkdir()
        check_writable_file(tmp_path / "d.png", ".png")
    for bad in ("", None, f"{tmp_path}/a\0b", 3):
        with pytest.raises(ValueError, match="expected a folder's path"):
            check_writable_folder(bad)
        with pytest.raises(ValueError, match="expected the path of a .png file"):
            check_writable_file(bad if bad != f"{tmp_path}/a\0b" else bad + ".png", ".png")


def test_a_failed_write_removes_the_folders_it_made(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    """An interrupted animate left 26 empty frame folders; a full disk an empty out/."""
    from clothwild.io.atomic import atomic_write_files

    def full(fd: int) -> None:
        raise OSError(28, "No space left on device")  # as the OS says it: no file named

    monkeypatch.setattr(os, "fsync", full)
    (tmp_path / "kept").mkdir()
    with pytest.raises(OSError, match=r"No space left on device: '.*out.*a\.obj'"):
        atomic_write_files(tmp_path / "out", {"frames/0000/a.obj": b"1", "b.obj": b"2"})
    with pytest.raises(OSError, match=r"\[Errno 28\] No space left on device: .*c\.obj"):
        atomic_write_bytes(tmp_path / "kept" / "new" / "c.obj", b"3")
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["kept"]


def test_stale_temporary_files_are_swept(tmp_path: Path) -> None:
    """A worker the system killed between writing and renaming left ``.NAME.XXXXXXXX.tmp``
    files that a resumed run never removed."""
    from clothwild.io.atomic import remove_stale_temps

    (tmp_path / "images").mkdir()
    stale = [tmp_path / "images" / ".00000006.jpg.41ok3j__.tmp",
             tmp_path / ".00000017.json.eato_fk9.tmp"]
    keep = [tmp_path / "images" / "00000006.jpg", tmp_path / "notes.tmp",
            tmp_path / ".hidden.tmp", tmp_path / ".a.b.toolong123.tmp"]
    for p in stale + keep:
        p.write_bytes(b"x")
    assert remove_stale_temps(tmp_path) == 2
    assert not any(p.exists() for p in stale) and all(p.exists() for p in keep)
