"""End to end from parameters, on a fake SMPL body and fake SMPLicit files of the official
layout (hand-built slab decoders), against the release's dense algorithm."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import trimesh

import clothwild
from clothwild.body.smpl import SMPLBody
from clothwild.cloth.assets import SMPLicitAssets
from clothwild.recon.pipeline import ReconConfig, decode_garment
from clothwild.recon.reference import ReleaseRig, reference_garment
from clothwild.threads import torch_threads


@pytest.fixture(scope="module")
def assets_dirs(release_dirs):
    return release_dirs / "smpl", release_dirs / "smplicit"


def _pose2pose(path, rng):
    pose = (rng.normal(size=72) * 0.2).tolist()
    doc = {"smpl_param": {"pose": pose, "shape": [0.0] * 10, "trans": [0.0, 0.1, 2.0]},
           "cam_param": {"focal": [5000.0, 5000.0], "princpt": [96.0, 128.0]}}
    path.write_text(json.dumps(doc))
    return path


def test_reconstruct_from_params_writes_every_mesh(assets_dirs, tmp_path):
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(0))
    out = tmp_path / "out"
    recon = clothwild.reconstruct_from_params(
        params, out, garments=["uppercloth", "pants", "shoes"], smpl_dir=smpl_dir,
        smplicit_dir=smplicit_dir, config=ReconConfig(resolution=24, lipschitz=1.0),
    )
    assert set(recon.garments) == {"uppercloth", "pants", "shoes"}
    for g, r in recon.garments.items():
        assert len(r.posed[1]) > 0, g
        assert np.isfinite(r.posed[0]).all()
    names = sorted(p.name for p in out.iterdir())
    assert names == ["body.obj", "pants.obj", "params.json", "scene.glb", "shoes.obj",
                     "uppercloth.obj"]
    scene = trimesh.load(out / "scene.glb")
    assert set(scene.geometry) == {"body", "uppercloth", "pants", "shoes"}
    body = trimesh.load(out / "body.obj", process=False)
    assert np.allclose(body.vertices, recon.body[0], atol=1e-5)
    # the shoes are a left shoe and its mirror
    sv = recon.garments["shoes"].canonical[0]
    assert np.allclose(np.sort(sv[:, 0]), np.sort(-sv[:, 0]), atol=1e-9)
    assert set(recon.timings) >= {"body", "decode", "marching_cubes", "posing", "total"}


@pytest.mark.parametrize("garment", ["uppercloth", "pants", "shoes"])
def test_narrow_band_pipeline_equals_release_algorithm(assets_dirs, garment):
    smpl_dir, smplicit_dir = assets_dirs
    body = SMPLBody.from_folder(smpl_dir)
    assets = SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    from clothwild.body.model import BodyShape
    from clothwild.cloth.config import garment_config

    cfg = garment_config(garment)
    s = BodyShape("neutral")
    canon = body.canonical(s, cfg.canonical_pose)
    target = body.forward(body.rest(s), body.identity_rotations())
    z_cut, z_style = torch.zeros(cfg.n_z_cut), torch.randn(cfg.n_z_style)
    (v, f), evaluated, total = decode_garment(
        assets, garment, canon, z_cut, z_style,
        ReconConfig(resolution=24, smooth=False, lipschitz=1.0),
    )
    ref = reference_garment(assets.decoder(garment), garment, assets.anchor_index(garment),
                            canon, target, z_cut, z_style, resolution=24,
                            crotch_gap=True, rig=ReleaseRig.of(body, s, cfg.canonical_pose))
    rv, rf = ref["canonical"]
    if garment == "shoes":  # decode_garment appends the mirrored right shoe
        v, f = v[: len(rv)], f[: len(rf)]
    assert len(rf) > 0
    assert np.array_equal(f, rf)
    spacing = np.asarray(ref["grid"].spacing)
    assert (np.abs(v - rv) / spacing).max() < 1e-5
    assert evaluated < total
    if garment == "pants":  # the release's forced gap between the legs is there
        vol = ref["volume"]
        R = vol.shape[0]
        assert (vol[R * 63 // 128 : R * 66 // 128, : R * 47 // 64] > cfg.iso).all()


@pytest.mark.parametrize("kind", ["tpose", "astar"])
def test_release_posing_per_chunk_equals_the_one_step_posing(assets_dirs, kind):
    """The reference's posing as the release runs it (the whole body's skinning rebuilt and
    the nearest vertex searched for every chunk of vertices, float32) moves the vertices
    where the pipeline's one-step float64 posing does, to float32 rounding."""
    from clothwild.body.model import BodyShape
    from clothwild.recon.pose import nearest_body_vertices_release, pose_garment
    from clothwild.recon.reference import ReleaseRig, release_pose

    body = SMPLBody.from_folder(assets_dirs[0])
    s = BodyShape("neutral")
    canon = body.canonical(s, kind)
    rng = np.random.default_rng(4)
    aa = torch.tensor(rng.normal(size=(body.num_joints, 3)) * 0.3, dtype=torch.float32)
    from clothwild.body.lbs import axis_angle_to_matrix

    target = body.forward(body.rest(s), axis_angle_to_matrix(aa)[None])
    verts = canon.verts.double().numpy()[rng.integers(0, body.num_verts, 2500)]
    verts = verts + rng.normal(scale=0.01, size=verts.shape)
    rig = ReleaseRig.of(body, s, kind)
    assert rig.canonical_is_rest is (kind == "tpose")  # SMPL's T-pose is its rest pose
    mesh = trimesh.Trimesh(verts.copy(), np.zeros((0, 3), dtype=np.int64), process=False)
    corr = release_pose(mesh, canon, target, rig, chunk=1000)  # three chunks, the last short
    np.testing.assert_allclose(np.asarray(mesh.vertices),
                               pose_garment(verts, canon, target, corr), rtol=0, atol=1e-5)
    # the body it searches is posed in float32 for every chunk, with the canonical pose's
    # blendshapes as the release's: the canonical body's own nearest vertices (a near tie
    # may go the other way; without the blendshapes, 0.2% of the A* vertices did)
    agree = np.mean(corr == nearest_body_vertices_release(verts, canon))
    assert agree >= 0.999, agree


def test_dense_and_narrow_band_configs_agree(assets_dirs, tmp_path):
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(1))
    kw = dict(garments=["uppercloth"], smpl_dir=smpl_dir, smplicit_dir=smplicit_dir)
    a = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=20, lipschitz=1.0), **kw)
    b = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=20, field="dense"), **kw)
    (av, af), (bv, bf) = a.garments["uppercloth"].posed, b.garments["uppercloth"].posed
    assert np.array_equal(af, bf)
    assert np.allclose(av, bv, atol=1e-6)


def test_bf16_fast_mode_stays_close(assets_dirs, tmp_path, monkeypatch):
    from scipy.spatial import cKDTree

    import clothwild.recon.pipeline as P

    # the bf16 path itself, also on a CPU that would only emulate it
    monkeypatch.setattr(P, "bf16_matmul_supported", lambda: True)
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(2))
    kw = dict(garments=["pants"], smpl_dir=smpl_dir, smplicit_dir=smplicit_dir)
    a = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=24, lipschitz=1.0), **kw)
    b = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=24, lipschitz=1.0, precision="bf16"), **kw)
    (va, fa), (vb, fb) = a.garments["pants"].posed, b.garments["pants"].posed
    assert len(vb) > 0
    # within 5 mm of the exact mesh both ways (not a fragment of it), about as many faces
    assert cKDTree(va).query(vb)[0].max() < 0.005
    assert cKDTree(vb).query(va)[0].max() < 0.005
    assert abs(len(fb) - len(fa)) <= 0.1 * len(fa)


def test_bf16_runs_fp32_where_the_cpu_has_no_bf16_kernels(assets_dirs, tmp_path, monkeypatch,
                                                          caplog):
    """Emulated bf16 is several times slower than fp32: the fast mode must not be slower."""
    import logging

    import clothwild.recon.pipeline as P

    monkeypatch.setattr(P, "bf16_matmul_supported", lambda: False)
    monkeypatch.setattr(P, "_warned_bf16", False)
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(2))
    kw = dict(garments=["pants"], smpl_dir=smpl_dir, smplicit_dir=smplicit_dir)
    a = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=20, lipschitz=1.0), **kw)
    with caplog.at_level(logging.WARNING, logger=P.__name__):
        b = clothwild.reconstruct_from_params(
            params, config=ReconConfig(resolution=20, lipschitz=1.0, precision="bf16"), **kw)
        clothwild.reconstruct_from_params(
            params, config=ReconConfig(resolution=20, lipschitz=1.0, precision="bf16"), **kw)
    (av, af), (bv, bf) = a.garments["pants"].posed, b.garments["pants"].posed
    assert len(af) and np.array_equal(af, bf) and np.array_equal(av, bv)
    warned = [r for r in caplog.records if "bfloat16" in r.getMessage()]
    assert len(warned) == 1  # once per process
    # a GPU decoder keeps bf16; fp32 stays fp32
    assert P.decode_precision("bf16", "cuda") == "bf16"
    assert P.decode_precision("fp32", "cpu") == "fp32"


def test_each_garment_builds_its_smoothing_operator_once(assets_dirs, tmp_path, monkeypatch):
    """Smoothing after posing reuses the operator the smoothing after meshing built, for
    every garment (all are meshed before any is posed; two kept operators gave 8 builds
    here)."""
    import clothwild.recon.mesh as M

    built = []
    real = M.umbrella_operator

    def counting(n_verts, faces, lamb, *args, **kwargs):
        built.append(n_verts)
        return real(n_verts, faces, lamb, *args, **kwargs)

    monkeypatch.setattr(M, "umbrella_operator", counting)
    M._OPERATORS.clear()
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(2))
    out = clothwild.reconstruct_from_params(
        params, config=ReconConfig(resolution=20, lipschitz=1.0),
        garments=["uppercloth", "coat", "pants", "shoes"], smpl_dir=smpl_dir,
        smplicit_dir=smplicit_dir)
    meshed = [g for g, r in out.garments.items() if len(r.canonical[1])]
    assert len(meshed) >= 3
    # the shoes are smoothed as the left shoe, then posed as the pair (other faces)
    assert len(built) == len(meshed) + ("shoes" in meshed)


def test_bf16_matmul_supported_needs_native_bf16_instructions():
    """On x86 only ``avx512_bf16`` or AMX make bf16 products faster than float32: a CPU
    without them (AMD Zen 3; an AVX-512 Xeon of the Ice Lake class, where oneDNN still
    reports bf16 support and runs 3.7x slower) must answer False."""
    import platform
    from pathlib import Path

    from clothwild.cloth.decoder import bf16_matmul_supported

    info = Path("/proc/cpuinfo")
    if platform.machine() != "x86_64" or not info.exists():
        pytest.skip("reads the CPU flags of an x86-64 Linux machine")
    import torch

    flags = set(info.read_text().split())
    native = bool(flags & {"avx512_bf16", "amx_bf16", "amx_tile"})
    # with the instructions, oneDNN's own answer decides (both ways on such a machine)
    assert bf16_matmul_supported() is (
        native and bool(torch.ops.mkldnn._is_mkldnn_bf16_supported()))


def test_bf16_matmul_supported_on_x86_follows_the_native_instructions(monkeypatch):
    """The x86 answer reads torch's CPU queries, and oneDNN's only after them (the
    uncached function: the cached answer stays the machine's)."""
    import torch

    import clothwild.cloth.decoder as D

    supported = D.bf16_matmul_supported.__wrapped__

    monkeypatch.setattr(D.platform, "machine", lambda: "x86_64")
    monkeypatch.setattr(torch.ops.mkldnn, "_is_mkldnn_bf16_supported", lambda: True,
                        raising=False)
    for avx512_bf16, amx, expected in [(False, False, False), (True, False, True),
                                       (False, True, True)]:
        monkeypatch.setattr(torch.cpu, "_is_avx512_bf16_supported", lambda v=avx512_bf16: v,
                            raising=False)
        monkeypatch.setattr(torch.cpu, "_is_amx_tile_supported", lambda v=amx: v,
                            raising=False)
        assert supported() is expected
    monkeypatch.setattr(torch.ops.mkldnn, "_is_mkldnn_bf16_supported", lambda: False,
                        raising=False)
    assert supported() is False


def test_the_pipeline_starts_the_narrow_band_again_on_violations(assets_dirs, monkeypatch):
    """``ReconConfig.lipschitz_retries`` reaches the narrow band (the retries themselves
    are tested in test_grid.py)."""
    import clothwild.recon.pipeline as P
    from clothwild.body.model import BodyShape
    from clothwild.cloth.config import garment_config

    smpl_dir, smplicit_dir = assets_dirs
    body = SMPLBody.from_folder(smpl_dir)
    assets = SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    seen = []

    def spy(*args, **kwargs):
        nb = narrow_band(*args, **kwargs)
        seen.append((kwargs["retries"], nb.attempts, nb.lipschitz, nb.bound_violations))
        return nb

    narrow_band = P.narrow_band_field
    monkeypatch.setattr(P, "narrow_band_field", spy)
    cfg = garment_config("uppercloth")
    canon = body.canonical(BodyShape("neutral"), cfg.canonical_pose)
    z = (torch.zeros(cfg.n_z_cut), torch.zeros(cfg.n_z_style))
    for retries in (0, 3):
        decode_garment(assets, "uppercloth", canon, *z,
                       ReconConfig(resolution=24, lipschitz=0.5, lipschitz_retries=retries))
    # a bound of 0.5 is violated; without retries the band keeps it, with three it
    # doubles the bound until none is left
    assert seen[0][:3] == (0, 1, 0.5) and seen[0][3] > 0
    assert seen[1][0] == 3 and 2 <= seen[1][1] <= 4 and seen[1][3] == 0
    assert seen[1][2] == 0.5 * 2 ** (seen[1][1] - 1)
    assert ReconConfig().lipschitz_retries == 2


def test_garments_side_by_side_give_the_meshes_of_one_at_a_time(assets_dirs, tmp_path,
                                                                monkeypatch):
    """``ReconConfig.workers``: four garments decoded and posed two at a time, each on one
    torch thread, their field calls split with an idle worker (here all but the smallest),
    give bit for bit the meshes, correspondences and counts of one garment after
    the other on both threads, in the same order."""
    import clothwild.recon.pipeline as P

    # every field call of 128 points or more split with a (pretended) idle worker
    split = []
    real_fn = P.SpareCores.spread

    def spread(self, fn):
        shared = real_fn(self, fn)

        def counted(points):
            split.append(points.shape[0] >= self.MIN_SPLIT)
            return shared(points)

        return counted

    monkeypatch.setattr(P.SpareCores, "MIN_SPLIT", 128)
    monkeypatch.setattr(P.SpareCores, "idle", lambda self: 1)
    monkeypatch.setattr(P.SpareCores, "spread", spread)
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(3))
    kw = dict(garments=["uppercloth", "coat", "pants", "shoes"], smpl_dir=smpl_dir,
              smplicit_dir=smplicit_dir)
    with torch_threads(2):
        one = clothwild.reconstruct_from_params(
            params, config=ReconConfig(resolution=24, lipschitz=1.0, workers=1), **kw)
        two = clothwild.reconstruct_from_params(
            params, config=ReconConfig(resolution=24, lipschitz=1.0, workers=2), **kw)
        assert torch.get_num_threads() == 2  # the workers' thread count is restored
    assert list(one.garments) == list(two.garments) == ["uppercloth", "coat", "pants", "shoes"]
    assert sum(len(r.posed[1]) > 0 for r in one.garments.values()) >= 3
    for g, a in one.garments.items():
        b = two.garments[g]
        for x, y in zip((*a.canonical, *a.posed, a.body_vertex),
                        (*b.canonical, *b.posed, b.body_vertex), strict=True):
            assert np.array_equal(x, y), g
        assert (a.evaluated, a.grid_points) == (b.evaluated, b.grid_points)
    assert np.array_equal(one.body[0], two.body[0])
    assert any(split) and not all(split)  # some calls were split, not all
    # every stage is timed; ``total`` is the wall clock, the stages are summed over workers
    assert set(two.timings) >= {"body", "decode", "marching_cubes", "smoothing", "posing"}
    assert 0 < two.timings["total"]


def test_garment_workers_shares_out_the_torch_threads():
    from clothwild.recon.pipeline import garment_workers

    with torch_threads(2):
        assert garment_workers(ReconConfig(), 4) == (2, 1)
        assert garment_workers(ReconConfig(), 1) == (1, 2)  # one garment: both threads
        assert garment_workers(ReconConfig(workers=1), 4) == (1, 2)
        assert garment_workers(ReconConfig(workers=8), 3) == (3, 1)
    with torch_threads(1):
        assert garment_workers(ReconConfig(), 4) == (1, 1)  # the caller's one thread
    with torch_threads(4):
        assert garment_workers(ReconConfig(workers=2), 5) == (2, 2)
    for bad in (0, -1, 1.5, True):
        with pytest.raises(ValueError, match="workers"):
            garment_workers(ReconConfig(workers=bad), 4)  # type: ignore[arg-type]


def test_a_failing_garment_stops_the_reconstruction_with_its_error(assets_dirs, tmp_path,
                                                                   monkeypatch):
    import clothwild.recon.pipeline as P

    real = P.decode_garment

    def failing(assets, garment, *args, **kwargs):
        if garment == "pants":
            raise RuntimeError("pants decoder broke")
        return real(assets, garment, *args, **kwargs)

    monkeypatch.setattr(P, "decode_garment", failing)
    smpl_dir, smplicit_dir = assets_dirs
    params = _pose2pose(tmp_path / "p2p.json", np.random.default_rng(4))
    out = tmp_path / "out"
    with torch_threads(2), pytest.raises(RuntimeError, match="pants decoder broke"):
        clothwild.reconstruct_from_params(
            params, out, garments=["uppercloth", "pants", "shoes"], smpl_dir=smpl_dir,
            smplicit_dir=smplicit_dir, config=ReconConfig(resolution=20, lipschitz=1.0,
                                                          workers=2))
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("failing", ["caller", "garment"])
def test_a_failure_or_interrupt_stops_the_garments_still_running(failing):
    """``_map_garments``: once the caller is interrupted (Ctrl-C while the canonical bodies
    are built) or a garment fails, the garments still running stop at their next field
    call instead of decoding to the end before the error reaches the user."""
    import threading

    from clothwild.recon.pipeline import _map_garments

    calls = {"pants": 0, "coat": 0}
    started = threading.Barrier(3 if failing == "caller" else 2, timeout=30)
    limit = 3000  # field calls a garment makes when nothing stops it (~1 ms each)

    def work(g, spread):
        field = spread(lambda p: p[:, 0])
        for i in range(limit):
            field(torch.zeros(8, 3))
            calls[g] += 1
            if i == 0:
                started.wait()  # both running before the failure
            if failing == "garment" and g == "coat" and i == 5:
                raise RuntimeError("coat decoder broke")
            threading.Event().wait(0.001)
        return g

    def caller():
        if failing == "caller":
            started.wait()
            raise KeyboardInterrupt("caller interrupted")

    expected, match = ((KeyboardInterrupt, "caller interrupted") if failing == "caller"
                       else (RuntimeError, "coat decoder broke"))
    with torch_threads(2), pytest.raises(expected, match=match):
        _map_garments(["pants", "coat"], work, ReconConfig(workers=2), caller=caller)
    # every worker has stopped when it returns, long before its last call
    assert 0 < calls["pants"] < limit // 2 and 0 < calls["coat"] < limit // 2, calls


def test_spare_cores_split_a_field_call_only_when_workers_are_idle():
    """:class:`SpareCores`: while a garment waits for a worker nothing is split; once every
    garment has started, the idle workers take whole row blocks of a batch and the values
    are the whole batch's, bit for bit."""
    from concurrent.futures import ThreadPoolExecutor

    from clothwild.cloth.decoder import ROW_BLOCK, ClothDecoder, fold_decoder
    from clothwild.recon.pipeline import SpareCores

    torch.manual_seed(5)
    folded = fold_decoder(ClothDecoder(6, 12, 500), torch.randn(6), torch.randn(12),
                          torch.randn(500, 3) * 0.3)
    pts = torch.randn(3 * SpareCores.MIN_SPLIT + 17, 3) * 0.3
    full = folded(pts)
    sizes: list[int] = []

    def counting(p: torch.Tensor) -> torch.Tensor:
        sizes.append(p.shape[0])
        return folded(p)

    with ThreadPoolExecutor(2) as pool:
        cores = SpareCores(workers=3, tasks=2, pool=pool)
        spread = cores.spread(counting)
        with cores.task():  # one garment running, one still waiting: no split
            assert cores.idle() == 0
            assert torch.equal(spread(pts), full) and sizes == [len(pts)]
            with cores.task():  # both running, one worker idle: two parts
                assert cores.idle() == 1
                sizes.clear()
                assert torch.equal(spread(pts), full)
                assert len(sizes) == 2 and sum(sizes) == len(pts)
                assert sum(n % ROW_BLOCK == 0 for n in sizes) >= 1  # all but the last part
                small = pts[: SpareCores.MIN_SPLIT - 1]  # too small to be worth a hand-over
                sizes.clear()
                assert torch.equal(spread(small), full[: len(small)]) and len(sizes) == 1
            assert cores.idle() == 2  # the other garment is done: three parts
            sizes.clear()
            assert torch.equal(spread(pts), full) and len(sizes) == 3


def test_a_job_alongside_the_garments_runs_on_a_worker_of_its_own(assets_dirs):
    """``decode_canonical(alongside=...)`` (the photo pipeline's body fit): run once on a
    garment worker while the garments decode, the meshes those of a run without it; its
    error propagates; with one worker it runs first, on the caller's thread."""
    import threading
    from dataclasses import replace

    from clothwild.body.model import BodyShape
    from clothwild.cloth.config import garment_config
    from clothwild.recon.pipeline import decode_canonical

    smpl_dir, smplicit_dir = assets_dirs
    body = SMPLBody.from_folder(smpl_dir)
    assets = SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    codes = {g: (torch.zeros(garment_config(g).n_z_cut), torch.zeros(garment_config(g).n_z_style))
             for g in ("uppercloth", "pants")}
    cfg = ReconConfig(resolution=20, lipschitz=1.0)
    shape = BodyShape("neutral")
    ran: list[str] = []

    def job() -> None:
        ran.append(threading.current_thread().name)

    with torch_threads(2):
        plain = decode_canonical(body, shape, codes, assets, cfg)
        beside = decode_canonical(body, shape, codes, assets, cfg, alongside=job)
        assert len(ran) == 1 and ran[0].startswith("garment")
        for g in codes:
            for a, b in zip(plain.meshes[g][0], beside.meshes[g][0], strict=True):
                assert np.array_equal(a, b)

        def broken() -> None:
            raise RuntimeError("the fit failed")

        with pytest.raises(RuntimeError, match="the fit failed"):
            decode_canonical(body, shape, codes, assets, cfg, alongside=broken)
    ran.clear()
    decode_canonical(body, shape, codes, assets, replace(cfg, workers=1), alongside=job)
    assert ran == [threading.current_thread().name]


def test_garments_start_while_the_next_canonical_body_is_built(assets_dirs, monkeypatch):
    """The caller's thread builds the canonical bodies costliest garment first and hands
    each garment over as soon as its body is there: the pants (A* body) are decoding while
    the T-pose body is built (that build waits for them to start; before the overlap
    existed it would time out)."""
    import threading

    import clothwild.recon.pipeline as P
    from clothwild.body.model import BodyShape
    from clothwild.cloth.config import garment_config

    smpl_dir, smplicit_dir = assets_dirs
    body = SMPLBody.from_folder(smpl_dir)
    assets = SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    codes = {g: (torch.zeros(garment_config(g).n_z_cut), torch.zeros(garment_config(g).n_z_style))
             for g in ("uppercloth", "pants")}
    pants_started = threading.Event()
    built: list[tuple[str, bool]] = []
    real_canonical = body.canonical
    real_decode = P.decode_garment

    def canonical(shape, kind):
        if kind == "tpose":
            built.append((kind, pants_started.wait(timeout=10)))
        else:
            built.append((kind, pants_started.is_set()))
        return real_canonical(shape, kind)

    def decode(assets_, garment, *args, **kwargs):
        if garment == "pants":
            pants_started.set()
        return real_decode(assets_, garment, *args, **kwargs)

    monkeypatch.setattr(body, "canonical", canonical)
    monkeypatch.setattr(P, "decode_garment", decode)
    cfg = ReconConfig(resolution=20, lipschitz=1.0, workers=2)
    with torch_threads(2):
        out = P.reconstruct(body, BodyShape("neutral"), body.identity_rotations(), codes,
                            assets, config=cfg)
    assert built == [("astar", False), ("tpose", True)]
    assert set(out.garments) == {"uppercloth", "pants"}


def test_a_failing_canonical_body_stops_everything_with_its_error(assets_dirs, monkeypatch):
    """An error while the caller builds a body reaches the caller; the garments waiting
    for it and the job alongside do not hang, and the job alongside does not run."""
    from dataclasses import replace

    from clothwild.body.model import BodyShape
    from clothwild.cloth.config import garment_config
    from clothwild.recon.pipeline import decode_canonical, reconstruct

    smpl_dir, smplicit_dir = assets_dirs
    body = SMPLBody.from_folder(smpl_dir)
    assets = SMPLicitAssets(smplicit_dir, num_vertices=body.num_verts)
    codes = {g: (torch.zeros(garment_config(g).n_z_cut), torch.zeros(garment_config(g).n_z_style))
             for g in ("uppercloth", "coat", "pants")}
    real_canonical = body.canonical

    def canonical(shape, kind):
        if kind == "tpose":
            raise RuntimeError("no T pose today")
        return real_canonical(shape, kind)

    monkeypatch.setattr(body, "canonical", canonical)
    ran: list[int] = []
    cfg = ReconConfig(resolution=20, lipschitz=1.0, workers=2)
    shape = BodyShape("neutral")
    with torch_threads(2):
        with pytest.raises(RuntimeError, match="no T pose today"):
            reconstruct(body, shape, body.identity_rotations(), codes, assets, config=cfg)
        with pytest.raises(RuntimeError, match="no T pose today"):
            decode_canonical(body, shape, codes, assets, cfg, alongside=lambda: ran.append(1))
        with pytest.raises(RuntimeError, match="no T pose today"):
            decode_canonical(body, shape, codes, assets, replace(cfg, workers=1),
                             alongside=lambda: ran.append(1))
    assert ran == []


def test_smoothing_without_the_volume_constraint_keeps_coarse_garments_their_size(anny_body):
    """The release's smoothing keeps an open garment's "volume" by rescaling the mesh; on a
    coarse grid that volume shrinks much more under smoothing, and the mean coat came out
    2.8x its size at 32^3. ``smooth_volume=False`` smooths without the rescale."""
    from clothwild.body.model import BodyShape
    from clothwild.cloth.trained import TrainedClothAssets
    from clothwild.recon.pipeline import reconstruct

    assets = TrainedClothAssets()
    shape = BodyShape("female")
    rot = anny_body.identity_rotations()
    codes = {"coat": (torch.zeros(6), torch.zeros(12))}

    def extent(**kw) -> float:
        r = reconstruct(anny_body, shape, rot, codes, assets,
                        config=ReconConfig(resolution=32, **kw))
        return float(np.ptp(r.garments["coat"].canonical[0], axis=0).max())

    raw, release, plain = extent(smooth=False), extent(), extent(smooth_volume=False)
    assert release > 1.5 * raw  # the release's rescale, faithfully reproduced
    assert 0.9 * raw < plain <= raw  # smoothing alone only shrinks a little
    with pytest.raises(ValueError, match="ReconConfig.smooth_volume: expected True or False"):
        ReconConfig(smooth_volume="no")
