"""``clothwild bench decode``: the mesh pipeline, ours against the release's algorithm.

Four garments (upper cloth, coat, pants, shoes) plus the body, every garment at the
same grid resolution (128 by default). The decoders (``--cloth-model``) are clothwild's
trained cloth model (the default: the SMPLicit architecture at the widths its model card
measured, mean garments, each garment in the model's own box; the shoes in their foot
region of it), or ``sheets``: decoders of the official widths fitted briefly to analytic
garment sheets around the Anny body (:mod:`clothwild.cloth.sheets`; fitted once and
cached), the stand-in used before the trained model existed. In the same run it times

* the reference: the release's dense algorithm as its code runs on this CPU (full grid,
  full ``3K``-wide offsets, 10k-point chunks, SMPLicit's kernel-1 ``Conv1d`` layers over
  channels-first tensors, scikit-image's marching cubes on the whole volume and trimesh's
  mesh processing and smoothing, the posing 1000 vertices a chunk in float32 torch with
  the whole body's skinning and a brute-force nearest-vertex search for every chunk;
  :mod:`clothwild.recon.reference`), once;
* ours: :func:`clothwild.recon.pipeline.reconstruct` (folded decoder, narrow band,
  KD-tree posing, one garment per torch thread at a time: ``ReconConfig.workers``), best
  of ``repeats`` runs, the body model's shape cache cleared each time so the body is
  rebuilt too (its stages' seconds are summed over the workers, so with two they add up
  to more than the wall-clock ``ours_s``); the same one garment at a time
  (``"one_worker"``: every stage on both threads, as before workers existed), whose
  meshes must be identical; the same with the decoder's products through BLAS
  (``ReconConfig.kernel="blas"``, ``"blas_kernel"``: what oneDNN's kernels gain, ``"kernel"``
  naming the one ours used); and ours in the bf16 fast mode, where the CPU has bfloat16
  matrix kernels (``"bf16_supported"`` in the JSON says);

checks that the narrow band gives the dense mesh (same faces, vertices within 1e-5 of
the grid spacing; the dense grid is the whole box, so a region must not lose any of the
surface), counts the closure band (the corners of every cell marching cubes cuts: the
points any exact method must evaluate, the floor under the narrow band's count) and prints a
per-stage table and a final JSON line. ``closure_band_bound`` in it is what an exact method
that evaluated the network on the closure band alone would take, every other stage as ours:
the timed decode stage less the network's share of it that the points outside the closure
band cost (shares measured on the check's own narrow-band runs, so a machine whose load
changes between the timed runs and the check still gives a bound between ours less its
decode stage and ours): the ratio no narrow band can pass on this machine without making
the other stages faster.
"""

from __future__ import annotations

import platform
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import torch

from clothwild.body.model import BodyModel, BodyShape
from clothwild.cloth.assets import SheetAssets
from clothwild.cloth.config import garment_config
from clothwild.names import Garment

BENCH_GARMENTS: tuple[Garment, ...] = ("uppercloth", "coat", "pants", "shoes")


@dataclass(frozen=True)
class DecodeBenchConfig:
    """Settings of the decode benchmark."""

    resolution: int = 128
    reference: bool = True
    repeats: int = 3
    fit_steps: int | None = None
    threads: int = 2
    #: ``clothwild`` (the shipped trained decoders, mean garments; their widths are in the
    #: model card) or ``sheets`` (the official widths, fitted to analytic sheets)
    cloth_model: str = "clothwild"

    def __post_init__(self) -> None:
        if self.fit_steps is not None and self.cloth_model != "sheets":
            raise ValueError(f"fit_steps (--fit-steps) fits the sheet decoders; the "
                             f"{self.cloth_model} cloth model's are trained (--cloth-model "
                             "sheets)")


def bench_pose(model: BodyModel) -> torch.Tensor:
    """A fixed everyday pose (arms lowered, a step forward, elbows and a knee bent)."""
    aa = torch.zeros(model.num_joints, 3)
    names = model.joint_names

    def rot(name: str, axis: tuple[float, float, float], deg: float) -> None:
        if name in names:
            aa[names.index(name)] = torch.tensor(axis) * np.deg2rad(deg)

    if model.name == "smpl":
        rot("left_shoulder", (0, 0, 1), -55)
        rot("right_shoulder", (0, 0, 1), 55)
        rot("left_elbow", (0, 1, 0), 30)
        rot("right_elbow", (0, 1, 0), -30)
        rot("left_hip", (1, 0, 0), -20)
        rot("right_knee", (1, 0, 0), 25)
    else:  # Anny bones: local frames, angles chosen for a similar look
        rot("upperarm01.L", (0, 0, 1), 20)
        rot("upperarm01.R", (0, 0, 1), -20)
        rot("lowerarm01.L", (1, 0, 0), 20)
        rot("upperleg01.L", (1, 0, 0), 20)
        rot("lowerleg01.R", (1, 0, 0), -25)
    from clothwild.body.lbs import axis_angle_to_matrix

    return axis_angle_to_matrix(aa)[None]


def _mesh_match(a: tuple[np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray],
                spacing: np.ndarray) -> tuple[bool, float]:
    """Same faces, and the largest vertex difference in units of the grid spacing."""
    if a[1].shape != b[1].shape or not np.array_equal(a[1], b[1]):
        return False, float("inf")
    if len(a[0]) == 0:
        return True, 0.0
    return True, float((np.abs(a[0] - b[0]) / spacing).max())


def run_decode_bench(config: DecodeBenchConfig = DecodeBenchConfig(),
                     report: Callable[[str], None] = print) -> dict[str, object]:
    """Run the benchmark on ``config.threads`` torch threads (the caller's count restored
    after it); returns the JSON-serialisable result."""
    from clothwild.threads import torch_threads

    with torch_threads(config.threads):
        return _run_decode_bench(config, report)


def _run_decode_bench(config: DecodeBenchConfig, report: Callable[[str], None]
                      ) -> dict[str, object]:
    from clothwild.api import load_body_model
    from clothwild.bench.machine import matmul_gflops, onednn_matmul_gflops
    from clothwild.cloth.sheets import FitConfig
    from clothwild.recon.grid import closure_band, mc_inside, narrow_band_field
    from clothwild.recon.mesh import extract_mesh
    from clothwild.recon.pipeline import (
        ReconConfig,
        Reconstruction,
        garment_grid,
        garment_workers,
        reconstruct,
    )
    from clothwild.recon.reference import REFERENCE_CODE, ReleaseRig, reference_garment

    gflops = matmul_gflops(config.threads)
    dnn_gflops = onednn_matmul_gflops(config.threads)
    report(f"machine: {platform.processor() or platform.machine()}, {config.threads} threads, "
           f"{gflops:.0f} GFLOP/s float32 (128-wide matmul, 65,536 rows; compare runs on "
           "this figure)"
           + ("" if dnn_gflops is None else f"; {dnn_gflops:.0f} GFLOP/s through oneDNN on "
              "the decoder's 4096-row products"))
    model = load_body_model("anny")
    shape = BodyShape("female")
    fit = FitConfig() if config.fit_steps is None else FitConfig(steps=config.fit_steps)
    if config.cloth_model == "sheets":
        assets = SheetAssets(model, fit)
    elif config.cloth_model == "clothwild":
        from clothwild.cloth.trained import TrainedClothAssets

        assets = TrainedClothAssets()
    else:
        raise ValueError(f"cloth model must be 'sheets' or 'clothwild', got "
                         f"{config.cloth_model!r}")
    t0 = time.perf_counter()
    for g in BENCH_GARMENTS:
        assets.decoder(g)
    fit_s = time.perf_counter() - t0
    if config.cloth_model == "sheets":
        decoders = "sheet-fitted (official architecture)"
        report(f"decoders: official SMPLicit architecture, fitted to analytic garment sheets "
               f"on Anny ({fit.steps} Adam steps; {fit_s:.1f} s to fit or load from cache)")
    else:
        w = assets.decoder("uppercloth").widths
        decoders = f"clothwild trained (widths query {w.query}, trunk {w.trunk})"
        report(f"decoders: {decoders}, mean garments")
    rotations = bench_pose(model)
    codes = {g: (torch.zeros(garment_config(g).n_z_cut), torch.zeros(garment_config(g).n_z_style))
             for g in BENCH_GARMENTS}

    Run = tuple[float, Reconstruction]

    def best_of(*rcs: ReconConfig) -> list[tuple[float, Reconstruction, list[Run]]]:
        """Best of N runs of each config, the configs taking turns (so a machine whose speed
        drifts slows them alike); the body's shape cache cleared so the body is rebuilt
        every run."""
        runs: list[list[Run]] = [[] for _ in rcs]
        for _ in range(max(1, config.repeats)):
            for rc, mine in zip(rcs, runs, strict=True):
                if hasattr(model, "_cache"):
                    model._cache.clear()
                s = time.perf_counter()
                out = reconstruct(model, shape, rotations, codes, assets, config=rc)
                mine.append((time.perf_counter() - s, out))
        return [(*min(mine, key=lambda r: r[0]), mine) for mine in runs]

    ours_cfg = ReconConfig(resolution=config.resolution)
    workers, _ = garment_workers(ours_cfg, len(BENCH_GARMENTS))
    # the same pipeline one garment after the other (every stage on the caller's threads):
    # the same meshes, and what running the garments side by side gains
    # and ours with the decoder's products through BLAS (torch.addmm) instead of oneDNN
    from clothwild.cloth.decoder import resolve_kernel

    kernel = resolve_kernel(ours_cfg.kernel)
    blas_cfg = replace(ours_cfg, kernel="blas") if kernel != "blas" else None
    one_cfg = replace(ours_cfg, workers=1) if workers > 1 else None
    timed = best_of(*(c for c in (ours_cfg, one_cfg, blas_cfg) if c is not None))
    (ours_s, recon, runs) = timed[0]
    (one_s, one, one_runs) = timed[1] if one_cfg is not None else timed[0]
    stages = {k: round(v, 4) for k, v in recon.timings.items() if k != "total"}
    evaluated = {g: r.evaluated for g, r in recon.garments.items()}
    grid_pts = {g: r.grid_points for g, r in recon.garments.items()}
    report(f"ours: {ours_s:.3f} s (best of {len(runs)}: "
           + ", ".join(f"{t:.3f}" for t, _ in runs) + f"), {workers} garments at a time; "
           + ("seconds per stage summed over the workers:" if workers > 1
              else "seconds per stage:"))
    for k, v in stages.items():
        report(f"  {k:15s} {v * 1000:8.1f} ms")
    one_stages = {k: round(v, 4) for k, v in one.timings.items() if k != "total"}
    same_as_one = all(
        np.array_equal(a, b) for g in BENCH_GARMENTS
        for a, b in zip((*recon.garments[g].canonical, *recon.garments[g].posed),
                        (*one.garments[g].canonical, *one.garments[g].posed), strict=True))
    if workers > 1:
        report(f"ours, one garment at a time: {one_s:.3f} s (best of {len(one_runs)}: "
               + ", ".join(f"{t:.3f}" for t, _ in one_runs) + "): "
               + ", ".join(f"{k} {v * 1000:.1f}" for k, v in one_stages.items())
               + f" ms; meshes {'identical' if same_as_one else 'DIFFER'}")
    blas: dict[str, object] | None = None
    if blas_cfg is not None:
        blas_s, blas_recon, blas_runs = timed[-1]
        # the kernels may part in a distance's last bit: the meshes' largest vertex offset
        same_faces, blas_dev = True, 0.0
        for g in BENCH_GARMENTS:
            (va, fa), (vb, fb) = recon.garments[g].posed, blas_recon.garments[g].posed
            same_faces &= np.array_equal(fa, fb)
            if va.shape != vb.shape:
                blas_dev = float("inf")
            elif len(va):
                blas_dev = max(blas_dev, float(np.abs(va - vb).max()))
        blas = {"s": round(blas_s, 4), "same_faces": same_faces,
                "max_vertex_diff_m": blas_dev}
        report(f"ours, the decoder's products through BLAS (torch.addmm) instead of "
               f"{kernel}: {blas_s:.3f} s (best of {len(blas_runs)}: "
               + ", ".join(f"{t:.3f}" for t, _ in blas_runs) + "); meshes "
               + (f"{'with the same faces' if same_faces else 'with OTHER faces'}, vertices "
                  f"within {blas_dev:.1e} m"))
    for g in BENCH_GARMENTS:
        report(f"  {g:11s} evaluated {evaluated[g]:8d} of {grid_pts[g]} grid points "
               f"({100 * evaluated[g] / grid_pts[g]:.2f}%), "
               f"{len(recon.garments[g].posed[0])} vertices")

    # the opt-in bf16 fast mode, reported separately, with its distance to the fp32 meshes;
    # only where the CPU has bfloat16 matrix kernels (elsewhere the pipeline runs it in fp32)
    from scipy.spatial import cKDTree

    from clothwild.cloth.decoder import bf16_matmul_supported

    bf16 = bf16_matmul_supported()
    fast_s: float | None = None
    dev_mm: dict[str, dict[str, float]] = {}
    if bf16:
        ((fast_s, fast, _),) = best_of(replace(ours_cfg, precision="bf16"))
        for g in BENCH_GARMENTS:
            a, b = recon.garments[g].posed[0], fast.garments[g].posed[0]
            if len(a) and len(b):
                d = np.concatenate([cKDTree(b).query(a)[0], cKDTree(a).query(b)[0]]) * 1000
                dev_mm[g] = {"mean": round(float(d.mean()), 3), "max": round(float(d.max()), 2)}
        report(f"ours, bf16 fast mode: {fast_s:.3f} s; distance to the fp32 meshes (mm): "
               + ", ".join(f"{g} mean {v['mean']} max {v['max']}" for g, v in dev_mm.items()))
    else:
        report("ours, bf16 fast mode: not timed; this CPU has no bfloat16 matrix kernels "
               "(emulated bf16 is several times slower than fp32, so the pipeline decodes "
               "in fp32 when asked for bf16)")

    result: dict[str, object] = {
        "bench": "decode", "resolution": config.resolution, "garments": list(BENCH_GARMENTS),
        "decoders": decoders, "ours_s": round(ours_s, 4),
        "stages": stages, "workers": workers, "kernel": kernel, "blas_kernel": blas,
        "one_worker": {"s": round(one_s, 4), "stages": one_stages,
                       "same_meshes": same_as_one},
        "evaluated_fraction": {
            g: round(evaluated[g] / grid_pts[g], 5) for g in BENCH_GARMENTS},
        "threads": config.threads, "machine": platform.processor() or platform.machine(),
        "matmul_gflops": round(gflops, 1),
        "onednn_matmul_gflops": None if dnn_gflops is None else round(dnn_gflops, 1),
        "bf16_supported": bf16, "ours_bf16_s": None if fast_s is None else round(fast_s, 4),
        "bf16_vs_fp32_mm": dev_mm,
    }
    if not config.reference:
        return result

    report("reference (the release's dense algorithm) ...")
    ref_t: dict[str, float] = {}
    s = time.perf_counter()
    rest = model.rest(shape)
    target = model.forward(rest, rotations)
    canon = {k: model.canonical(shape, k) for k in ("tpose", "astar")}
    rigs = {k: ReleaseRig.of(model, shape, k) for k in canon}
    ref_t["body"] = time.perf_counter() - s
    matches = {}
    # the check's narrow-band seconds: all of it, and the network's outside the closure band
    nb_total_s = nb_saving_s = 0.0
    for g in BENCH_GARMENTS:
        cfg = garment_config(g)
        body = canon[cfg.canonical_pose]
        grid, region, mask = garment_grid(assets, g, body, config.resolution)
        out = reference_garment(assets.decoder(g), g, assets.anchor_index(g), body, target,
                                *codes[g], resolution=config.resolution, timings=ref_t,
                                box=(np.asarray(grid.b_min), np.asarray(grid.b_max)),
                                rig=rigs[cfg.canonical_pose])
        # (1) the narrow band against the dense grid of the same (folded) network: the
        # narrow band must not change the answer; (2) the folded network's mesh against
        # the release's (plain network, 3K-wide offsets): float32 rounding only
        from clothwild.cloth.config import anchor_points
        from clothwild.cloth.decoder import fold_decoder
        from clothwild.recon.grid import dense_field

        anchors = anchor_points(body, assets.anchor_index(g))
        folded = fold_decoder(assets.decoder(g), *codes[g], anchors)
        spacing = np.asarray(grid.spacing)
        nb = narrow_band_field(folded, grid, cfg.iso, lipschitz=assets.lipschitz(g),
                               region=region, retries=ReconConfig().lipschitz_retries,
                               mask=mask)
        nb_mesh = extract_mesh(nb.volume, grid, cfg.iso)
        dense_vol = dense_field(folded, grid)
        dense_mesh = extract_mesh(dense_vol, grid, cfg.iso)
        ok, dev = _mesh_match(nb_mesh, dense_mesh, spacing)
        # the floor under the narrow band's count: the points any exact method evaluates
        band = int(closure_band(dense_vol, cfg.iso).sum())
        # the two networks differ by float32 rounding: compare marching cubes' own output
        # (the near-duplicate vertex merge after it may pick other, equivalent pairs when
        # vertices move by 1e-7), how many grid points cross the iso level, and by how much
        # the values differ
        ok_ref, dev_ref = _mesh_match(extract_mesh(dense_vol, grid, cfg.iso, merge=False),
                                      extract_mesh(out["volume"], grid, cfg.iso, merge=False),
                                      spacing)
        flips = int(np.count_nonzero(mc_inside(dense_vol, cfg.iso)
                                     != mc_inside(out["volume"], cfg.iso)))
        vdiff = float(np.abs(dense_vol.astype(np.float64) - out["volume"]).max())
        matches[g] = {"same_faces": ok, "max_vertex_dev_spacing": dev,
                      "folded_vs_release_same_faces": ok_ref,
                      "folded_vs_release_max_dev_spacing": dev_ref,
                      "folded_vs_release_inside_flips": flips,
                      "folded_vs_release_max_value_diff_m": vdiff,
                      "evaluated_points": int(nb.evaluated), "closure_band_points": band}
        nb_total_s += nb.seconds_total
        nb_saving_s += nb.seconds_fn * max(0.0, 1.0 - band / max(nb.evaluated, 1))
        report(f"  {g:11s} narrow band == dense: faces {'equal' if ok else 'DIFFER'}, "
               f"max vertex deviation {dev:.2e} x spacing; folded vs release network: "
               f"faces {'equal' if ok_ref else 'DIFFER'}, {dev_ref:.2e} x spacing, "
               f"{flips} grid points across the iso level, values within {vdiff:.1e} m; "
               f"evaluated {nb.evaluated} points, the closure band any exact method "
               f"evaluates {band}")
    reference_s = sum(ref_t.values())
    report(f"reference: {reference_s:.1f} s")
    for k, v in ref_t.items():
        report(f"  {k:15s} {v:8.2f} s")
    # the floor under any exact method on these grids: ours with the network run on the
    # closure band alone and every other stage as it is; the saving is the timed decode
    # stage times the share of the check's narrow-band time that the network spent outside
    # the closure band (a ratio of seconds of the same calls, so the load cancels)
    # (with several workers the stages' seconds are summed over them: a second saved in a
    # stage saves the run's wall-clock over its thread-seconds)
    overlap = max(1.0, sum(stages.values()) / ours_s)
    band_s = ours_s - stages["decode"] * nb_saving_s / max(nb_total_s, 1e-12) / overlap
    result.update({
        "reference_s": round(reference_s, 2),
        "reference_stages": {k: round(v, 3) for k, v in ref_t.items()},
        # how the reference runs the release's code (runs before 2026-12-24 have no such
        # field: theirs ran the network channels-last and the search in float64 numpy,
        # about 1.3x faster in all)
        "reference_code": dict(REFERENCE_CODE),
        "ratio": round(reference_s / ours_s, 1),
        "narrow_band_equals_dense": matches,
        "closure_band_bound": {"s": round(band_s, 4), "ratio": round(reference_s / band_s, 1)},
    })
    report(f"ratio: {reference_s / ours_s:.0f}x")
    report(f"bound: evaluating only the closure band (the rest as ours) would take about "
           f"{band_s:.3f} s, {reference_s / band_s:.0f}x")
    return result
