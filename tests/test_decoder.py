"""Tests for the SMPLicit decoder, its folding, and loading the official files."""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest
import torch
from torch import nn

from clothwild.cloth.decoder import (
    ClothDecoder,
    DecoderWidths,
    encode_offsets,
    flush_denormals,
    fold_decoder,
    infer_decoder_sizes,
    onednn_linear_supported,
    release_network,
)
from clothwild.cloth.smplicit import (
    SMPLICIT_FILES,
    load_smplicit_anchors,
    load_smplicit_decoder,
)
from clothwild.errors import AssetError, UnsafePickleError


# (name, kind, in, out) of the official network, for n_cut=6, n_style=12, K=500.
def official_layers(n_cut: int, n_style: int, k: int) -> list[tuple[str, str, int, int]]:
    """Return the official layer table (written out independently of the module)."""
    return [
        ("fc0_cloth", "linear", n_style, 128),
        ("fc1_cloth", "linear", 128, 128),
        ("fc0_query", "conv", 3 * k, 128),
        ("fc1_query", "conv", 128, 256),
        ("fc0", "conv", 128 + 256 + n_cut, 312),
        ("fc1", "conv", 312, 312),
        ("fc2", "conv", 312, 256),
        ("fc3", "conv", 256, 128),
        ("fc4", "conv", 128, 1),
    ]


def official_state_dict(
    n_cut: int = 6, n_style: int = 12, k: int = 500, seed: int = 0
) -> dict[str, torch.Tensor]:
    """Random tensors with the official key names and shapes (27 keys)."""
    gen = torch.Generator().manual_seed(seed)
    sd: dict[str, torch.Tensor] = {}
    for name, kind, n_in, n_out in official_layers(n_cut, n_style, k):
        tail = (1,) if kind == "conv" else ()
        bound = 1.0 / n_in**0.5
        v = (torch.rand(n_out, n_in, *tail, generator=gen) * 2 - 1) * bound
        sd[f"{name}.weight_g"] = (
            torch.linalg.vector_norm(v.reshape(n_out, -1), dim=1)
            * (0.8 + 0.4 * torch.rand(n_out, generator=gen))
        ).reshape(n_out, 1, *tail)
        sd[f"{name}.weight_v"] = v
        sd[f"{name}.bias"] = (torch.rand(n_out, generator=gen) * 2 - 1) * bound
    return sd


class TorchReference(nn.Module):
    """The network built from torch's own weight-normalised Linear/Conv1d, channel-first."""

    def __init__(self, n_cut: int, n_style: int, k: int) -> None:
        super().__init__()
        wn = nn.utils.parametrizations.weight_norm
        self.layers = nn.ModuleDict()
        for name, kind, n_in, n_out in official_layers(n_cut, n_style, k):
            base = nn.Linear(n_in, n_out) if kind == "linear" else nn.Conv1d(n_in, n_out, 1)
            self.layers[name] = wn(base, dim=0)

    def load_official(self, sd: dict[str, torch.Tensor]) -> None:
        with torch.no_grad():
            for name, layer in self.layers.items():
                layer.parametrizations.weight.original0.copy_(sd[f"{name}.weight_g"])
                layer.parametrizations.weight.original1.copy_(sd[f"{name}.weight_v"])
                layer.bias.copy_(sd[f"{name}.bias"])

    def forward(self, z_cut: torch.Tensor, z_style: torch.Tensor, offsets: torch.Tensor):
        f = self.layers
        relu = torch.relu
        style = relu(f["fc1_cloth"](relu(f["fc0_cloth"](z_style))))  # (B, 128)
        q = offsets.transpose(1, 2)  # (B, 3K, N)
        point = relu(f["fc1_query"](relu(f["fc0_query"](q))))  # (B, 256, N)
        n = q.shape[2]
        x = torch.cat(
            [style[:, :, None].expand(-1, -1, n), point, z_cut[:, :, None].expand(-1, -1, n)],
            dim=1,
        )
        for name in ("fc0", "fc1", "fc2", "fc3"):
            x = relu(f[name](x))
        return f["fc4"](x)[:, 0, :]


def body_like_cloud(n: int = 6890, seed: int = 0) -> torch.Tensor:
    """A crude body-shaped point cloud (metres): torso, head, arms, legs as ellipsoids."""
    gen = torch.Generator().manual_seed(seed)
    parts = [  # centre (x, y, z), radii
        ((0.0, 0.25, 0.0), (0.17, 0.28, 0.11)),
        ((0.0, 0.68, 0.0), (0.09, 0.12, 0.10)),
        ((-0.42, 0.42, 0.0), (0.25, 0.05, 0.05)),
        ((0.42, 0.42, 0.0), (0.25, 0.05, 0.05)),
        ((-0.10, -0.45, 0.0), (0.07, 0.42, 0.07)),
        ((0.10, -0.45, 0.0), (0.07, 0.42, 0.07)),
    ]
    idx = torch.randint(len(parts), (n,), generator=gen)
    d = torch.randn(n, 3, generator=gen)
    d = d / d.norm(dim=1, keepdim=True)
    centres = torch.tensor([p[0] for p in parts])[idx]
    radii = torch.tensor([p[1] for p in parts])[idx]
    return centres + d * radii


def test_parameter_counts() -> None:
    count = lambda m: sum(p.numel() for p in m.parameters())  # noqa: E731
    assert count(ClothDecoder(6, 12, 500)) == 577_778
    assert count(ClothDecoder(0, 4, 100)) == 421_282


def test_state_dict_keys_and_shapes_are_official() -> None:
    for n_cut, n_style, k in ((6, 12, 500), (0, 4, 100)):
        sd = ClothDecoder(n_cut, n_style, k).state_dict()
        ref = official_state_dict(n_cut, n_style, k)
        assert len(sd) == 27
        assert {key: tuple(v.shape) for key, v in sd.items()} == {
            key: tuple(v.shape) for key, v in ref.items()
        }
    sd = ClothDecoder(6, 12, 500).state_dict()
    assert tuple(sd["fc0_cloth.weight_g"].shape) == (128, 1)
    assert tuple(sd["fc0_query.weight_g"].shape) == (128, 1, 1)
    assert tuple(sd["fc0_query.weight_v"].shape) == (128, 1500, 1)


def test_widths_validation_and_narrow_variant() -> None:
    with pytest.raises(ValueError, match=r"4 trunk widths, .*trunk=\(64, 64, 64\)"):
        DecoderWidths(trunk=(64, 64, 64))  # type: ignore[arg-type]
    narrow = DecoderWidths(cloth=32, query=(32, 64), trunk=(96, 96, 64, 32))
    dec = ClothDecoder(6, 12, 500, narrow)
    n_cut, n_style, k, widths = infer_decoder_sizes(dec.state_dict())
    assert (n_cut, n_style, k, widths) == (6, 12, 500, narrow)
    again = ClothDecoder.from_state_dict(dec.state_dict())
    assert again.widths == narrow


def test_encode_offsets_layout() -> None:
    pts = torch.randn(2, 5, 3)
    anchors = torch.randn(2, 4, 3)
    off = encode_offsets(pts, anchors)
    assert off.shape == (2, 5, 12)
    for k in range(4):
        for c in range(3):
            torch.testing.assert_close(off[:, :, 3 * k + c], pts[:, :, c] - anchors[:, k, None, c])


@pytest.mark.parametrize(("n_cut", "n_style", "k"), [(6, 12, 500), (0, 4, 100)])
def test_forward_matches_torch_weight_norm_reference(n_cut: int, n_style: int, k: int) -> None:
    sd = official_state_dict(n_cut, n_style, k, seed=1)
    dec = ClothDecoder(n_cut, n_style, k)
    dec.load_state_dict_checked(sd)
    ref = TorchReference(n_cut, n_style, k)
    ref.load_official(sd)
    gen = torch.Generator().manual_seed(2)
    z_cut = torch.randn(2, n_cut, generator=gen)
    z_style = torch.randn(2, n_style, generator=gen)
    offsets = torch.randn(2, 50, 3 * k, generator=gen) * 0.3
    with torch.no_grad():
        out = dec(z_cut, z_style, offsets)
        expected = ref(z_cut, z_style, offsets)
        # the benchmark's reference: the same layers channels-first, as SMPLicit runs them
        release = release_network(dec, z_cut, z_style, offsets)
    assert out.shape == release.shape == (2, 50)
    torch.testing.assert_close(out, expected, atol=1e-6, rtol=1e-5)
    torch.testing.assert_close(release, expected, atol=1e-6, rtol=1e-5)


def test_forward_rejects_wrong_shapes() -> None:
    dec = ClothDecoder(6, 12, 10)
    with pytest.raises(ValueError, match="3K"):
        dec(torch.zeros(1, 6), torch.zeros(1, 12), torch.zeros(1, 4, 29))
    with pytest.raises(ValueError, match="z_style"):
        dec(torch.zeros(1, 6), torch.zeros(1, 11), torch.zeros(1, 4, 30))


def test_checked_load_wrong_shape_names_key_and_both_shapes() -> None:
    sd = official_state_dict()
    sd["fc1.weight_v"] = torch.zeros(312, 300, 1)
    with pytest.raises(AssetError, match=r"key 'fc1\.weight_v' has shape \(312, 300, 1\)") as info:
        ClothDecoder(6, 12, 500).load_state_dict_checked(sd, source="my.pth")
    msg = str(info.value)
    assert "fc1.weight_v" in msg and "(312, 300, 1)" in msg and "(312, 312, 1)" in msg
    assert "my.pth" in msg


def test_checked_load_missing_and_unexpected_keys() -> None:
    sd = official_state_dict()
    del sd["fc2.bias"]
    with pytest.raises(AssetError, match=r"missing keys: \['fc2.bias'\]"):
        ClothDecoder(6, 12, 500).load_state_dict_checked(sd)
    sd = official_state_dict()
    sd["fc5.weight"] = torch.zeros(1)
    with pytest.raises(AssetError, match=r"unexpected keys: \['fc5.weight'\]"):
        ClothDecoder(6, 12, 500).load_state_dict_checked(sd)
    sd = official_state_dict()
    sd["fc2.bias"] = torch.zeros(256, dtype=torch.int64)
    with pytest.raises(AssetError, match="fc2.bias"):
        ClothDecoder(6, 12, 500).load_state_dict_checked(sd)
    sd = official_state_dict()
    sd["fc3.weight_g"][0] = float("nan")
    with pytest.raises(AssetError, match="fc3.weight_g"):
        ClothDecoder(6, 12, 500).load_state_dict_checked(sd)
    with pytest.raises(AssetError, match="mapping"):
        ClothDecoder(6, 12, 500).load_state_dict_checked([1, 2])  # type: ignore[arg-type]


def test_checked_load_accepts_dataparallel_and_parametrized_names() -> None:
    sd = official_state_dict(seed=3)
    renamed = {}
    for key, value in sd.items():
        key = key.replace(".weight_g", ".parametrizations.weight.original0")
        key = key.replace(".weight_v", ".parametrizations.weight.original1")
        renamed[f"module.{key}"] = value
    dec = ClothDecoder(6, 12, 500)
    dec.load_state_dict_checked(renamed)
    for key, value in dec.state_dict().items():
        assert torch.equal(value, sd[key])


def test_denormal_flush_keeps_outputs_identical() -> None:
    sd = official_state_dict(seed=4)
    gen = torch.Generator().manual_seed(5)
    for key in ("fc0_query.weight_v", "fc1.weight_v", "fc3.weight_v", "fc2.bias"):
        t = sd[key].clone()
        mask = torch.rand(t.shape, generator=gen) < 0.1
        t[mask] = torch.sign(t[mask]) * 3e-40
        sd[key] = t
    raw = ClothDecoder(6, 12, 500)
    raw.load_state_dict(sd, strict=True)
    flushed = ClothDecoder(6, 12, 500)
    count = flushed.load_state_dict_checked(sd)
    assert count > 1000
    for value in flushed.state_dict().values():
        assert not ((value != 0) & (value.abs() < torch.finfo(torch.float32).tiny)).any()
    z_cut, z_style = torch.randn(1, 6, generator=gen), torch.randn(1, 12, generator=gen)
    offsets = torch.randn(1, 300, 1500, generator=gen) * 0.3
    with torch.no_grad():
        assert torch.equal(raw(z_cut, z_style, offsets), flushed(z_cut, z_style, offsets))
    _, n = flush_denormals({"a": torch.tensor([1e-45, 1.0, 0.0, -1e-39]), "b": torch.arange(3)})
    assert n == 2


@pytest.mark.parametrize(("n_cut", "n_style", "k"), [(6, 12, 500), (0, 4, 100)])
def test_fold_equals_plain_network(n_cut: int, n_style: int, k: int) -> None:
    sd = official_state_dict(n_cut, n_style, k, seed=6)
    dec = ClothDecoder(n_cut, n_style, k)
    dec.load_state_dict_checked(sd)
    gen = torch.Generator().manual_seed(7)
    body = body_like_cloud(seed=8)
    anchors = body[torch.randperm(body.shape[0], generator=gen)[:k]]
    z_cut = torch.randn(n_cut, generator=gen)
    z_style = torch.randn(n_style, generator=gen)
    pts = body[torch.randint(body.shape[0], (3000,), generator=gen)]
    pts = pts + 0.05 * torch.randn(pts.shape, generator=gen)
    folded = fold_decoder(dec, z_cut, z_style, anchors, chunk_size=1024)
    with torch.no_grad():
        plain = dec(z_cut[None], z_style[None], encode_offsets(pts[None], anchors[None]))[0]
    out = folded(pts)
    assert out.shape == (3000,) and out.dtype == torch.float32
    assert plain.abs().max() > 1e-3  # a non-trivial field
    assert (out - plain).abs().max() <= 1e-5
    # chunking does not change values (beyond BLAS blocking)
    torch.testing.assert_close(folded(pts[:10]), out[:10], atol=1e-7, rtol=0)
    assert folded(torch.zeros(0, 3)).shape == (0,)


def test_fold_narrow_variant_and_shape_errors() -> None:
    widths = DecoderWidths(cloth=16, query=(24, 40), trunk=(48, 40, 32, 16))
    dec = ClothDecoder(3, 5, 20, widths)
    anchors = torch.randn(20, 3) * 0.3
    z_cut, z_style = torch.randn(3), torch.randn(5)
    pts = torch.randn(100, 3) * 0.3
    with torch.no_grad():
        plain = dec(z_cut[None], z_style[None], encode_offsets(pts[None], anchors[None]))[0]
    assert (fold_decoder(dec, z_cut, z_style, anchors)(pts) - plain).abs().max() <= 1e-5
    with pytest.raises(ValueError, match="anchors"):
        fold_decoder(dec, z_cut, z_style, anchors[:5])
    with pytest.raises(ValueError, match="z_cut"):
        fold_decoder(dec, torch.zeros(2), z_style, anchors)


# --- official SMPLicit files -------------------------------------------------------


def write_checkpoint(path: Path, sd: dict[str, torch.Tensor]) -> None:
    """Save like the release: a legacy (non-zip) torch.save OrderedDict."""
    from collections import OrderedDict

    torch.save(OrderedDict(sd), path, _use_new_zipfile_serialization=False)


@pytest.mark.parametrize("garment", ["uppercloth", "shoes"])
def test_load_smplicit_decoder_legacy_roundtrip(tmp_path: Path, garment: str) -> None:
    sizes = (0, 4, 100) if garment == "shoes" else (6, 12, 500)
    sd = official_state_dict(*sizes, seed=9)
    write_checkpoint(tmp_path / SMPLICIT_FILES[garment][0], sd)
    dec = load_smplicit_decoder(tmp_path, garment)
    assert (dec.n_z_cut, dec.n_z_style, dec.num_anchors) == sizes
    assert not dec.training and not any(p.requires_grad for p in dec.parameters())
    loaded = dec.state_dict()
    assert loaded.keys() == sd.keys()
    for key, value in sd.items():
        assert torch.equal(loaded[key], value), key


def test_coat_uses_upperclothes_checkpoint(tmp_path: Path) -> None:
    assert SMPLICIT_FILES["coat"] == SMPLICIT_FILES["uppercloth"]
    write_checkpoint(tmp_path / "upperclothes.pth", official_state_dict())
    assert load_smplicit_decoder(tmp_path, "coat").num_anchors == 500


def test_load_smplicit_decoder_wrong_shape(tmp_path: Path) -> None:
    sd = official_state_dict(0, 4, 100)
    write_checkpoint(tmp_path / "pants.pth", sd)  # shoes-sized weights under pants' name
    with pytest.raises(AssetError, match=r"key 'fc0_cloth\.weight_v' has shape \(128, 4\)") as info:
        load_smplicit_decoder(tmp_path, "pants")
    assert "pants.pth" in str(info.value) and "(128, 4)" in str(info.value)


def test_load_smplicit_decoder_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"skirts\.pth: .* SMPLicit release") as info:
        load_smplicit_decoder(tmp_path, "skirts")
    msg = str(info.value)
    assert str(tmp_path / "skirts.pth") in msg and "download" in msg
    with pytest.raises(FileNotFoundError, match="nowhere"):
        load_smplicit_decoder(tmp_path / "nowhere", "skirts")
    with pytest.raises(ValueError, match="unknown garment"):
        load_smplicit_decoder(tmp_path, "hat")


def test_load_smplicit_decoder_corrupt_files(tmp_path: Path) -> None:
    path = tmp_path / "skirts.pth"
    path.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(AssetError, match="skirts.pth"):
        load_smplicit_decoder(tmp_path, "skirts")
    path.write_bytes(b"")
    with pytest.raises(AssetError, match="skirts.pth"):
        load_smplicit_decoder(tmp_path, "skirts")
    torch.save({"a": [1, 2, 3]}, path, _use_new_zipfile_serialization=False)
    with pytest.raises(AssetError, match="skirts.pth"):
        load_smplicit_decoder(tmp_path, "skirts")


class _Evil:
    """Unpickling this would run a shell command."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (os.system, (f"echo pwned > {self.marker}",))


def test_load_smplicit_decoder_refuses_code(tmp_path: Path) -> None:
    marker = tmp_path / "marker"
    (tmp_path / "shoes.pth").write_bytes(pickle.dumps(_Evil(marker), protocol=2))
    with pytest.raises(AssetError, match="shoes.pth"):
        load_smplicit_decoder(tmp_path, "shoes")
    torch.save({"w": _Evil(marker)}, tmp_path / "shoes.pth", _use_new_zipfile_serialization=False)
    with pytest.raises(AssetError, match="shoes.pth") as err:
        load_smplicit_decoder(tmp_path, "shoes")
    # the unpickler's reason, without torch's advice to load it with code execution
    assert "refused by the weights-only reader: Trying to load unsupported GLOBAL" in str(err.value)
    assert "weights_only" not in str(err.value) and "False" not in str(err.value)
    assert not marker.exists()


def write_clusters(path: Path, max_k: int, num_vertices: int = 6890, seed: int = 0) -> np.ndarray:
    """Write a cluster file like the release: entry [k] holds k vertex indices."""
    rng = np.random.default_rng(seed)
    clusters = np.empty(max_k + 1, dtype=object)
    for k in range(max_k + 1):
        clusters[k] = rng.choice(num_vertices, size=k, replace=False).astype(np.int64)
    np.save(path, clusters, allow_pickle=True)
    return clusters


@pytest.mark.parametrize(("garment", "k"), [("pants", 500), ("coat", 500), ("shoes", 100)])
def test_load_smplicit_anchors(tmp_path: Path, garment: str, k: int) -> None:
    clusters = write_clusters(tmp_path / SMPLICIT_FILES[garment][1], max_k=k + 3)
    anchors = load_smplicit_anchors(tmp_path, garment)
    assert anchors.dtype == np.int64 and anchors.shape == (k,)
    np.testing.assert_array_equal(anchors, clusters[k])


def test_load_smplicit_anchors_validation(tmp_path: Path) -> None:
    path = tmp_path / "clusters_shoes.npy"
    write_clusters(path, max_k=50)
    with pytest.raises(AssetError, match=r"entry \[100\]"):
        load_smplicit_anchors(tmp_path, "shoes")
    write_clusters(path, max_k=120, num_vertices=9000)
    with pytest.raises(AssetError, match="6890"):
        load_smplicit_anchors(tmp_path, "shoes")
    clusters = np.empty(101, dtype=object)
    clusters[:] = [np.arange(k, dtype=np.int64) for k in range(101)]
    clusters[100] = np.arange(99)
    np.save(path, clusters, allow_pickle=True)
    with pytest.raises(AssetError, match=r"\(100,\)"):
        load_smplicit_anchors(tmp_path, "shoes")
    clusters[100] = np.linspace(0.5, 9.5, 100)
    np.save(path, clusters, allow_pickle=True)
    with pytest.raises(AssetError, match="dtype"):
        load_smplicit_anchors(tmp_path, "shoes")
    with pytest.raises(FileNotFoundError, match="clusters_lowerbody.npy"):
        load_smplicit_anchors(tmp_path, "skirts")


def test_the_release_layout_of_checkpoints_and_clusters_subfolders_is_read(tmp_path: Path
                                                                           ) -> None:
    """ClothWild's data layout keeps the files in ``checkpoints/`` and ``clusters/``; that
    folder read "missing" for every file."""
    sd = official_state_dict(0, 4, 100)
    (tmp_path / "checkpoints").mkdir()
    (tmp_path / "clusters").mkdir()
    write_checkpoint(tmp_path / "checkpoints" / "shoes.pth", sd)
    clusters = write_clusters(tmp_path / "clusters" / "clusters_shoes.npy", max_k=101)
    dec = load_smplicit_decoder(tmp_path, "shoes")
    assert torch.equal(dec.state_dict()["fc4.bias"], sd["fc4.bias"].float())
    np.testing.assert_array_equal(load_smplicit_anchors(tmp_path, "shoes"), clusters[100])
    with pytest.raises(FileNotFoundError, match=r"pants\.pth: missing \(nor in .*checkpoints/"
                                                r"pants\.pth\)"):
        load_smplicit_decoder(tmp_path, "pants")


def test_clusters_beyond_a_small_body_name_smpl_as_the_cause(tmp_path: Path) -> None:
    """Indices past a body of other than SMPL's 6890 vertices blamed the cluster file alone;
    the body model file is the likelier culprit."""
    write_clusters(tmp_path / "clusters_shoes.npy", max_k=101)
    with pytest.raises(AssetError, match=r"for a body with 600 vertices \(SMPLicit's clusters "
                                         r"index SMPL's 6890-vertex mesh"):
        load_smplicit_anchors(tmp_path, "shoes", num_vertices=600)


def test_load_smplicit_anchors_refuses_code(tmp_path: Path) -> None:
    marker = tmp_path / "marker"
    clusters = np.empty(3, dtype=object)
    clusters[:] = [np.arange(2), _Evil(marker), np.arange(2)]
    np.save(tmp_path / "indexs_clusters_tshirt_smpl.npy", clusters, allow_pickle=True)
    with pytest.raises(UnsafePickleError, match="system"):
        load_smplicit_anchors(tmp_path, "uppercloth")
    assert not marker.exists()


KERNELS = ["blas", "onednn"] if onednn_linear_supported() else ["blas"]


@pytest.mark.parametrize("kernel", KERNELS)
def test_folded_values_do_not_depend_on_batching(kernel):
    """A point's value is bit-identical whatever batch it is evaluated in (the narrow band
    relies on it to reproduce the dense grid exactly), with either matrix kernel."""
    torch.manual_seed(3)
    dec = ClothDecoder(6, 12, 500)
    folded = fold_decoder(dec, torch.randn(6), torch.randn(12), torch.randn(500, 3) * 0.3,
                          kernel=kernel)
    assert folded.kernel == kernel
    pts = torch.randn(6000, 3) * 0.3
    full = folded(pts)
    for start, size in [(0, 1), (5, 7), (11, 67), (100, 101), (0, 4097), (1234, 4321)]:
        assert torch.equal(folded(pts[start : start + size]), full[start : start + size])
    perm = torch.randperm(6000)
    assert torch.equal(folded(pts[perm]), full[perm])
    # nor on the calling thread's torch threads (oneDNN's rows a call follow them)
    from clothwild.threads import torch_threads

    for n in (1, 2, 3):
        with torch_threads(n):
            assert torch.equal(folded(pts), full)


@pytest.mark.parametrize("precision", ["fp32", "bf16"])
@pytest.mark.parametrize("kernel", KERNELS)
def test_compiled_decoder_loop_equals_the_python_loop(monkeypatch, precision, kernel):
    """The folded decoder's layers run as a TorchScript function (it does not hold Python's
    lock between layers: see ``_compiled_layer_loop``); the Python loop it falls back to
    gives the same values bit for bit."""
    import clothwild.cloth.decoder as D

    compiled = D._compiled_layer_loop(kernel)
    assert isinstance(compiled, torch.jit.ScriptFunction)  # torch 2.13 compiles it
    torch.manual_seed(4)
    dec = ClothDecoder(6, 12, 500)
    folded = fold_decoder(dec, torch.randn(6), torch.randn(12), torch.randn(500, 3) * 0.3,
                          chunk_size=1024, precision=precision, kernel=kernel)
    pts = torch.randn(5000, 3) * 0.3  # five chunks, the last one short
    got = folded(pts)
    python = {"blas": D._layer_loop, "onednn": D._onednn_layer_loop}
    monkeypatch.setattr(D, "_compiled_layer_loop", lambda k="blas": python[k])
    assert torch.equal(got, folded(pts))


@pytest.mark.skipif(not onednn_linear_supported(), reason="this torch has no oneDNN linear")
def test_onednn_and_blas_kernels_agree_with_the_plain_network():
    """Both kernels compute the folded network; they may part in a value's last bits only."""
    sd = official_state_dict(6, 12, 500, seed=9)
    dec = ClothDecoder(6, 12, 500)
    dec.load_state_dict_checked(sd)
    gen = torch.Generator().manual_seed(10)
    anchors = body_like_cloud(seed=11)[:500]
    z_cut, z_style = torch.randn(6, generator=gen), torch.randn(12, generator=gen)
    pts = anchors[torch.randint(500, (3000,), generator=gen)]
    pts = pts + 0.05 * torch.randn(pts.shape, generator=gen)
    with torch.no_grad():
        plain = dec(z_cut[None], z_style[None], encode_offsets(pts[None], anchors[None]))[0]
    blas = fold_decoder(dec, z_cut, z_style, anchors, kernel="blas")(pts)
    onednn = fold_decoder(dec, z_cut, z_style, anchors, kernel="onednn")(pts)
    assert plain.abs().max() > 1e-3
    assert (onednn - plain).abs().max() <= 1e-5
    torch.testing.assert_close(onednn, blas, atol=1e-6, rtol=1e-6)
    import platform

    auto = fold_decoder(dec, z_cut, z_style, anchors).kernel
    assert auto == ("onednn" if platform.machine().lower() in ("x86_64", "amd64") else "blas")


@pytest.mark.skipif(not onednn_linear_supported(), reason="this torch has no oneDNN linear")
def test_onednn_weights_follow_changed_buffers():
    """The (out, in) copies oneDNN reads are remade when a buffer changes."""
    torch.manual_seed(5)
    dec = ClothDecoder(0, 4, 100)
    folded = fold_decoder(dec, torch.zeros(0), torch.randn(4), torch.randn(100, 3) * 0.3,
                          kernel="onednn")
    pts = torch.randn(300, 3) * 0.3
    before = folded(pts)
    with torch.no_grad():
        folded.w6.mul_(2.0)  # the output layer (not oneDNN's): every value doubles
        folded.w5.zero_()  # the last hidden layer (oneDNN's): the output is its bias
    want = fold_decoder(dec, torch.zeros(0), torch.randn(4), torch.randn(100, 3),
                        kernel="blas")
    for i in range(7):
        getattr(want, f"w{i}").copy_(getattr(folded, f"w{i}"))
        getattr(want, f"b{i}").copy_(getattr(folded, f"b{i}"))
    assert not torch.allclose(folded(pts), before)
    torch.testing.assert_close(folded(pts), want(pts), atol=1e-6, rtol=1e-6)


def test_kernel_choice_is_checked(monkeypatch):
    import clothwild.cloth.decoder as D

    dec = ClothDecoder(0, 4, 100)
    args = (torch.zeros(0), torch.zeros(4), torch.randn(100, 3))
    with pytest.raises(ValueError, match="kernel must be one of auto, onednn, blas"):
        fold_decoder(dec, *args, kernel="mkl")
    monkeypatch.setattr(D, "onednn_linear_supported", lambda: False)
    assert fold_decoder(dec, *args).kernel == "blas"  # auto without oneDNN
    with pytest.raises(ValueError, match="no oneDNN linear"):
        fold_decoder(dec, *args, kernel="onednn")
