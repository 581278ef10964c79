"""``clothwild bench decode`` on a small grid: ours against the release's algorithm."""

from __future__ import annotations

import json

import pytest
import torch

from clothwild.bench.decode import BENCH_GARMENTS, DecodeBenchConfig, run_decode_bench


def test_decode_bench_compares_ours_with_the_reference_on_the_same_grids():
    lines: list[str] = []
    before = torch.get_num_threads()
    torch.set_num_threads(1)  # the bench runs on its own count and gives the caller's back
    try:
        r = run_decode_bench(DecodeBenchConfig(resolution=32, repeats=1,
                                               cloth_model="clothwild"), report=lines.append)
        assert torch.get_num_threads() == 1
    finally:
        torch.set_num_threads(before)
    assert r["threads"] == DecodeBenchConfig().threads == 2
    json.dumps(r)  # the final line is JSON
    assert r["decoders"].startswith("clothwild trained")
    assert set(r["stages"]) >= {"decode", "marching_cubes", "smoothing", "posing"}
    # the figures are measured, not asserted (speed lives in the benchmark's output)
    assert r["ours_s"] > 0 and r["reference_s"] > 0
    assert r["ratio"] == pytest.approx(r["reference_s"] / r["ours_s"], rel=0.01)
    assert r["reference_code"] == {"network": "conv1d-channels-first",
                                   "nearest_vertex": "torch-float32",
                                   "meshing": "skimage-full-volume+trimesh",
                                   "posing": "per-chunk-skinning"}
    assert r["reference_stages"]["marching_cubes"] > 0 and r["reference_stages"]["posing"] > 0
    bound = r["closure_band_bound"]
    assert 0 < bound["s"] <= r["ours_s"] and bound["ratio"] >= r["ratio"]
    # only the network's share of the decode stage is saved, whatever the machine's load
    assert bound["s"] >= r["ours_s"] - r["stages"]["decode"] - 1e-4
    # garments side by side (one per thread) give the meshes of one garment at a time
    assert r["workers"] == min(r["threads"], len(BENCH_GARMENTS))
    assert r["one_worker"]["same_meshes"] is True and r["one_worker"]["s"] > 0
    assert set(r["one_worker"]["stages"]) == set(r["stages"])
    # the decoder's kernel named; against BLAS the meshes keep their faces and the vertices
    # stay within 1e-5 m (the kernels part at most in a distance's last bits)
    from clothwild.cloth.decoder import resolve_kernel

    assert r["kernel"] == resolve_kernel("auto")
    if r["kernel"] == "onednn":
        assert r["blas_kernel"]["s"] > 0 and r["blas_kernel"]["same_faces"] is True
        assert r["blas_kernel"]["max_vertex_diff_m"] < 1e-5
        assert any("through BLAS" in line for line in lines)
    else:
        assert r["blas_kernel"] is None
    for g in BENCH_GARMENTS:
        m = r["narrow_band_equals_dense"][g]
        # the shoes' region loses none of the surface the whole box holds
        assert m["same_faces"] and m["max_vertex_dev_spacing"] <= 1e-5, (g, m)
        assert m["folded_vs_release_same_faces"], (g, m)
        assert 0 < r["evaluated_fraction"][g] < 1
        # the narrow band evaluates at least the closure band (the corners marching cubes
        # reads), which is not empty
        assert 0 < m["closure_band_points"] <= m["evaluated_points"], (g, m)
    assert any("narrow band == dense" in line for line in lines)
    # the bf16 fast mode is timed only where the CPU has bf16 kernels (else it runs fp32)
    from clothwild.cloth.decoder import bf16_matmul_supported

    assert r["bf16_supported"] is bf16_matmul_supported()
    assert (r["ours_bf16_s"] is None) is (not r["bf16_supported"])
    assert any("bf16 fast mode" in line for line in lines)
    # the machine's float32 throughput, to compare runs on different machines by
    assert r["matmul_gflops"] > 0 and any("GFLOP/s" in line for line in lines)
    assert r["onednn_matmul_gflops"] is None or r["onednn_matmul_gflops"] > 0


def test_matmul_gflops_measures_and_restores_the_threads():
    import pytest
    import torch

    from clothwild.bench.machine import matmul_gflops

    before = torch.get_num_threads()
    assert matmul_gflops(threads=1, rows=4096, repeats=2) > 0
    from clothwild.bench.machine import onednn_matmul_gflops
    from clothwild.cloth.decoder import onednn_linear_supported

    dnn = onednn_matmul_gflops(threads=1, rows=4096, repeats=2)
    assert (dnn is None) is (not onednn_linear_supported()) and (dnn is None or dnn > 0)
    assert torch.get_num_threads() == before
    with pytest.raises(ValueError, match="positive"):
        matmul_gflops(rows=0)
    with pytest.raises(ValueError, match="positive"):
        matmul_gflops(rows=-5)
    with pytest.raises(ValueError, match="positive"):
        onednn_matmul_gflops(width=0)


def test_fit_steps_apply_to_the_sheet_decoders_only():
    """``--fit-steps`` with the default trained decoders did nothing without a word."""
    with pytest.raises(ValueError, match=r"fit_steps \(--fit-steps\) fits the sheet "
                                         r"decoders.*--cloth-model sheets"):
        DecodeBenchConfig(fit_steps=10)
    assert DecodeBenchConfig(fit_steps=10, cloth_model="sheets").fit_steps == 10
