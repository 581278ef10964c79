"""Tests for the restricted unpickler and the safe object-``.npy`` reader."""

from __future__ import annotations

import io
import os
import pickle
from pathlib import Path

import numpy as np
import pytest

from clothwild.errors import AssetError, UnsafePickleError
from clothwild.io.safe_pickle import (
    NUMPY_ARRAY_GLOBALS,
    load_npy_object_array,
    restricted_load,
)


class _Evil:
    """Unpickling this would run a shell command writing ``marker``."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (os.system, (f"echo pwned > {self.marker}",))


@pytest.mark.parametrize("protocol", [2, 3, 4, 5])
def test_numpy_data_round_trip(protocol: int) -> None:
    data = {
        "f32": np.arange(12, dtype=np.float32).reshape(3, 4),
        "fortran": np.asfortranarray(np.arange(6.0).reshape(2, 3)),
        "i64": np.array([1, -2, 3], dtype=np.int64),
        "u8": np.zeros((2, 2), dtype=np.uint8),
        "scalar": np.float64(2.5),
        "nested": [np.arange(3), (1, "two", None), {"x": 1.5}],
        "bytes": b"\x00\x01",
        "ragged": np.array([np.arange(2), np.arange(3)], dtype=object),
    }
    loaded = restricted_load(
        pickle.dumps(data, protocol=protocol), NUMPY_ARRAY_GLOBALS, source="mem"
    )
    assert isinstance(loaded, dict) and loaded.keys() == data.keys()
    for key in ("f32", "fortran", "i64", "u8"):
        np.testing.assert_array_equal(loaded[key], data[key])
        assert loaded[key].dtype == data[key].dtype
    assert loaded["scalar"] == 2.5 and isinstance(loaded["scalar"], np.float64)
    np.testing.assert_array_equal(loaded["nested"][0], np.arange(3))
    assert loaded["nested"][1:] == [(1, "two", None), {"x": 1.5}]
    assert loaded["bytes"] == b"\x00\x01"
    np.testing.assert_array_equal(loaded["ragged"][1], np.arange(3))


def test_file_object_input_and_old_numpy_module_names() -> None:
    raw = pickle.dumps(np.arange(5, dtype=np.int32), protocol=2)
    # A numpy 1.x pickle names numpy.core.multiarray; protocol 2 spells it out as text.
    old = raw.replace(b"numpy._core.multiarray", b"numpy.core.multiarray")
    assert b"numpy.core.multiarray" in old
    for blob in (raw, old):
        arr = restricted_load(io.BytesIO(blob), NUMPY_ARRAY_GLOBALS, source="f")
        np.testing.assert_array_equal(arr, np.arange(5))


def test_custom_allow_list_maps_names_to_objects() -> None:
    blob = b"cmymod\nPoint\n(I3\ntR."  # protocol 0: mymod.Point(3)

    def build(x: int) -> tuple[str, int]:
        return ("built", x)

    assert restricted_load(blob, {("mymod", "Point"): build}, source="p") == ("built", 3)
    with pytest.raises(UnsafePickleError, match=r"mymod\.Point"):
        restricted_load(blob, NUMPY_ARRAY_GLOBALS, source="p")


def test_codecs_encode_only_latin1() -> None:
    blob = pickle.dumps(b"\x00\xffab", protocol=2)
    assert b"_codecs" in blob
    assert restricted_load(blob, NUMPY_ARRAY_GLOBALS, source="c") == b"\x00\xffab"
    bad = b"c_codecs\nencode\n(Vabc\nVzlib_codec\ntR."
    with pytest.raises(UnsafePickleError, match="^c: .*zlib_codec"):
        restricted_load(bad, NUMPY_ARRAY_GLOBALS, source="c")


def test_malicious_reduce_is_refused(tmp_path: Path) -> None:
    marker = tmp_path / "marker"
    blob = pickle.dumps(_Evil(marker))
    with pytest.raises(UnsafePickleError, match=r"refusing to unpickle global \w+\.system") as info:
        restricted_load(blob, NUMPY_ARRAY_GLOBALS, source="evil.pkl")
    assert "evil.pkl" in str(info.value) and "system" in str(info.value)
    # The classic hand-written form names os.system explicitly.
    classic = f"cos\nsystem\n(S'echo pwned > {marker}'\ntR.".encode()
    with pytest.raises(UnsafePickleError, match=r"os\.system") as info:
        restricted_load(classic, NUMPY_ARRAY_GLOBALS, source="classic.pkl")
    assert "classic.pkl" in str(info.value)
    # Hidden inside an otherwise harmless structure.
    nested = pickle.dumps({"ok": np.arange(3), "bad": [_Evil(marker)]}, protocol=4)
    with pytest.raises(UnsafePickleError, match=r"^nested\.pkl: refusing .* \w+\.system"):
        restricted_load(nested, NUMPY_ARRAY_GLOBALS, source="nested.pkl")
    assert not marker.exists()
    assert isinstance(UnsafePickleError("x"), AssetError)


def test_other_builtins_refused() -> None:
    for obj in (eval, getattr, __import__, set):
        blob = pickle.dumps(obj, protocol=2)
        with pytest.raises(UnsafePickleError, match=rf"unpickle global \w+\.{obj.__name__};"):
            restricted_load(blob, NUMPY_ARRAY_GLOBALS, source="b.pkl")


def test_persistent_id_refused() -> None:
    class P(pickle.Pickler):
        def persistent_id(self, obj):  # type: ignore[no-untyped-def]
            return "ext" if obj == "secret" else None

    buf = io.BytesIO()
    P(buf, protocol=2).dump(["secret"])
    with pytest.raises(UnsafePickleError, match="persistent"):
        restricted_load(buf.getvalue(), NUMPY_ARRAY_GLOBALS, source="p.pkl")


def test_corrupt_pickle_is_asset_error() -> None:
    blob = pickle.dumps(np.arange(100), protocol=2)
    with pytest.raises(AssetError, match="trunc.pkl"):
        restricted_load(blob[: len(blob) // 2], NUMPY_ARRAY_GLOBALS, source="trunc.pkl")
    with pytest.raises(AssetError, match="rand.pkl"):
        restricted_load(b"\x80\x02garbage\xff", NUMPY_ARRAY_GLOBALS, source="rand.pkl")


def test_object_npy_round_trip(tmp_path: Path) -> None:
    path = tmp_path / "clusters.npy"
    clusters = np.empty(6, dtype=object)
    for k in range(6):
        clusters[k] = np.arange(k, dtype=np.int64) * 7
    np.save(path, clusters, allow_pickle=True)
    loaded = load_npy_object_array(path)
    assert loaded.dtype == object and loaded.shape == (6,)
    for k in range(6):
        np.testing.assert_array_equal(loaded[k], clusters[k])
    # str paths and numeric arrays work too (numeric ones never touch pickle).
    np.save(tmp_path / "plain.npy", np.eye(3, dtype=np.float32))
    plain = load_npy_object_array(str(tmp_path / "plain.npy"))
    np.testing.assert_array_equal(plain, np.eye(3))


def test_object_npy_with_version_2_header(tmp_path: Path) -> None:
    path = tmp_path / "v2.npy"
    arr = np.empty(2, dtype=object)
    arr[:] = [np.arange(3), np.arange(4)]
    with open(path, "wb") as f:
        np.lib.format.write_array(f, arr, version=(2, 0), allow_pickle=True)
    loaded = load_npy_object_array(path)
    np.testing.assert_array_equal(loaded[1], np.arange(4))


def test_malicious_object_npy_is_refused(tmp_path: Path) -> None:
    marker = tmp_path / "marker"
    path = tmp_path / "evil.npy"
    arr = np.empty(2, dtype=object)
    arr[:] = [np.arange(3), _Evil(marker)]
    np.save(path, arr, allow_pickle=True)
    with pytest.raises(UnsafePickleError, match=r"refusing to unpickle global \w+\.system") as info:
        load_npy_object_array(path)
    assert str(path) in str(info.value) and "system" in str(info.value)
    assert not marker.exists()


def test_bad_npy_files(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="missing.npy"):
        load_npy_object_array(tmp_path / "missing.npy")
    rand = tmp_path / "rand.npy"
    rand.write_bytes(np.random.default_rng(0).bytes(500))
    with pytest.raises(AssetError, match="rand.npy"):
        load_npy_object_array(rand)
    # A header that promises (3,) objects but a payload holding something else.
    lie = tmp_path / "lie.npy"
    with open(lie, "wb") as f:
        np.lib.format.write_array_header_1_0(
            f, {"descr": "|O", "fortran_order": False, "shape": (3,)}
        )
        pickle.dump({"not": "an array"}, f, protocol=3)
    with pytest.raises(AssetError, match="lie.npy"):
        load_npy_object_array(lie)
    short = tmp_path / "short.npy"
    with open(short, "wb") as f:
        np.lib.format.write_array_header_1_0(
            f, {"descr": "|O", "fortran_order": False, "shape": (3,)}
        )
        pickle.dump(np.empty(2, dtype=object), f, protocol=3)
    with pytest.raises(AssetError, match=r"\(2,\)"):
        load_npy_object_array(short)


def test_bytes_of_another_kind_are_said_to_be_no_torch_file(tmp_path: Path) -> None:
    """torch's legacy reader on a junk file raised KeyError('174812789') (the number it
    read for its magic number), which the messages showed as '(174812789)'."""
    import torch

    from clothwild.io.safe_torch import load_error_reason
    from clothwild.train.loop import load_clothnet_weights

    junk = tmp_path / "fake.pth.tar"
    junk.write_bytes(b"junk\n")
    with pytest.raises(KeyError) as info:
        torch.load(junk, weights_only=True)
    assert load_error_reason(info.value).startswith("not a torch file")
    with pytest.raises(Exception, match=r"fake\.pth\.tar: .*not a torch file") as info:
        load_clothnet_weights(junk)
    assert isinstance(info.value, ValueError | OSError)


def test_a_folder_where_a_file_goes_is_named_a_folder(tmp_path):
    """A folder given for a weights, array or release file read "no such file" / "missing",
    and a file given for a data folder "no such folder"."""
    from clothwild.cloth.smplicit import _release_file
    from clothwild.data.files import require_dir
    from clothwild.io.safe_pickle import load_npy_object_array
    from clothwild.io.safe_torch import load_tensor_file

    (tmp_path / "w.pt").mkdir()
    with pytest.raises(FileNotFoundError, match=r"w\.pt: a folder, not a file; expected the "
                                                "ClothNet weights file"):
        load_tensor_file(tmp_path / "w.pt", "ClothNet weights file")
    with pytest.raises(FileNotFoundError, match=r"nope\.pt: no such file; expected the"):
        load_tensor_file(tmp_path / "nope.pt", "ClothNet weights file")
    (tmp_path / "a.npy").mkdir()
    with pytest.raises(FileNotFoundError, match=r"a\.npy: a folder, not a file"):
        load_npy_object_array(tmp_path / "a.npy")
    (tmp_path / "upperclothes.pth").mkdir()
    with pytest.raises(FileNotFoundError, match=r"upperclothes\.pth: a folder, not the "
                                                "release's file"):
        _release_file(tmp_path, "upperclothes.pth")
    (tmp_path / "data").write_text("")
    with pytest.raises(FileNotFoundError, match=r"data: a file, not a folder; expected the"):
        require_dir(tmp_path / "data", "synthetic data set")
