"""The synthetic data engine: sample, render and write a data set, in parallel, resumably.

:func:`generate` writes samples ``0 .. n-1`` of one split into a folder
(:mod:`clothwild.synth.writer` formats), then assembles the COCO and gender JSONs.

* **Deterministic**: a sample's files depend only on the seed, the split, its index
  and the :class:`SynthConfig`, not on the worker count or the order of work (every
  random draw comes from a stream named by those, :func:`clothwild.synth.scene.scene_rng`,
  and every worker computes with one torch thread).
* **Parallel**: worker processes of the ``spawn`` start method, each with its own body
  model and caches; work is handed out by pairs of person groups
  (``SceneConfig.group_size`` samples sharing a person; the pair's two people are each
  other's bystanders), so each worker reuses a person's canonical body and garments
  across the group.
* **Resumable**: a sample whose fragment (written last) and files exist is skipped; a
  manifest (``synth_{split}.json``) records the seed and settings, and a folder made
  with other ones is refused rather than mixed.
"""

from __future__ import annotations

import json
import logging
import multiprocessing as mp
import os
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from clothwild.errors import ClothwildError
from clothwild.io.atomic import atomic_write_text, signals_blocked
from clothwild.synth.render import RenderConfig, StageTimer, SynthRenderer
from clothwild.synth.scene import SceneConfig, check_split, sample_scene
from clothwild.synth.writer import (
    FORMAT,
    CodeProvider,
    WriterConfig,
    assemble_annotations,
    read_fragment,
    write_sample,
)
from clothwild.threads import torch_threads

__all__ = ["SynthConfig", "SynthSummary", "SampleGenerator", "generate", "manifest_path"]

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class SynthConfig:
    """All settings of the synthetic data (nested per component).

    Attributes:
        scene: what is sampled.
        render: image size and renderer settings.
        writer: file formats.
    """

    scene: SceneConfig = SceneConfig()
    render: RenderConfig = RenderConfig()
    writer: WriterConfig = WriterConfig()


@dataclass
class SynthSummary:
    """What :func:`generate` did.

    Attributes:
        root: the data set folder.
        split: the split.
        n: samples in the split.
        generated: samples written by this run.
        skipped: samples already finished.
        seconds: wall time of the run.
        stage_seconds: summed worker time per stage (``scene``, ``person``, ``pose``,
            ``assemble``, ``raster``, ``shade``, ``background``, ``annotate``, ``write``;
            ``cpu``: the processes' CPU time).
        annotations: the COCO JSON.
        codes: garment types that got latent codes.
    """

    root: Path
    split: str
    n: int
    generated: int
    skipped: int
    seconds: float
    stage_seconds: dict[str, float] = field(default_factory=dict)
    annotations: Path | None = None
    codes: tuple[str, ...] = ()


def manifest_path(root: str | os.PathLike[str], split: str) -> Path:
    return Path(root) / f"synth_{split}.json"


class SampleGenerator:
    """Renders and writes samples in one process (what each worker holds).

    Args:
        root: the data set folder.
        seed: the data set seed.
        split: the split.
        config: settings.
        model: a body model to use (default: Anny, loaded here).
    """

    def __init__(self, root: str | os.PathLike[str], seed: int, split: str,
                 config: SynthConfig = SynthConfig(), model: Any = None) -> None:
        if model is None:
            from clothwild.api import load_body_model

            model = load_body_model("anny")
        self.root = Path(root)
        self.seed = seed
        self.split = check_split(split)
        self.config = config
        self.renderer = SynthRenderer(model, config.render)
        self.codes = CodeProvider(config.writer.codes)

    def render(self, index: int, timer: StageTimer | None = None):
        """Render sample ``index`` (no files)."""
        timer = StageTimer() if timer is None else timer
        with timer.stage("scene"):
            scene = sample_scene(self.seed, self.split, index, self.config.scene)
        return self.renderer.render(scene, timer)

    def run(self, index: int) -> dict[str, float]:
        """Render and write sample ``index``; returns its stage times (seconds)."""
        return self.run_many([index])[0][1]

    def run_many(self, indices: Sequence[int]) -> list[tuple[int, dict[str, float]]]:
        """Render and write samples; sample ``i``'s files are written by a helper thread
        while sample ``i + 1`` renders (file encoding and ``fsync`` overlap rendering).

        Returns:
            ``(index, stage seconds)`` per sample, in order; ``write`` is the helper
            thread's time, ``cpu`` the process's CPU time (both threads) spread evenly
            over the samples.
        """
        from concurrent.futures import Future, ThreadPoolExecutor

        out: list[tuple[int, dict[str, float]]] = []
        pending: tuple[int, StageTimer, Future] | None = None

        def write(rendered: Any) -> float:
            t0 = time.perf_counter()
            write_sample(self.root, rendered, self.codes, self.config.writer)
            return time.perf_counter() - t0

        def finish(job: tuple[int, StageTimer, Future]) -> None:
            i, timer, fut = job
            timer.add("write", fut.result())
            out.append((i, timer.seconds))

        cpu0 = time.process_time()
        with ThreadPoolExecutor(max_workers=1) as pool:
            for i in indices:
                timer = StageTimer()
                rendered = self.render(i, timer)
                if pending is not None:
                    finish(pending)
                pending = (i, timer, pool.submit(write, rendered))
            if pending is not None:
                finish(pending)
        cpu = (time.process_time() - cpu0) / max(len(out), 1)
        for _, times in out:
            times["cpu"] = cpu
        return out


# ----------------------------------------------------------------------------- workers

_WORKER: SampleGenerator | None = None


def _init_worker(root: str, seed: int, split: str, config: SynthConfig) -> None:
    import threading

    import torch

    from clothwild.io.atomic import leave_interrupts_to_parent

    leave_interrupts_to_parent()  # the parent stops the workers itself
    threading.Thread(target=_exit_with_parent, name="parent-watchdog", daemon=True).start()
    torch.set_num_threads(1)
    global _WORKER
    _WORKER = SampleGenerator(root, seed, split, config)


def _sweep_split(root: Path, split: str) -> None:
    """Remove the temporary files a killed run of ``split`` left (its folders, its
    annotation and manifest files), not another split's, which may be writing beside."""
    from clothwild.io.atomic import remove_stale_temps

    for folder in root.glob(f"*/{split}"):
        if folder.is_dir():
            remove_stale_temps(folder)
    for folder in (root, root / "annotations", root / "gender"):
        if folder.is_dir():
            remove_stale_temps(folder, f"*{split}*", recursive=False)


def _exit_with_parent() -> None:
    """A worker's watchdog: end the worker when its parent is gone. The workers ignore
    SIGINT and SIGTERM (the parent stops them), so a parent killed outright would leave
    them waiting on the task queue for ever."""
    parent = os.getppid()
    while True:
        time.sleep(1.0)
        if os.getppid() != parent:
            os._exit(1)


def _run_group(indices: Sequence[int]) -> list[tuple[int, dict[str, float]]]:
    assert _WORKER is not None, "worker not initialised"
    return _WORKER.run_many(indices)


# ----------------------------------------------------------------------------- driver


def _first_difference(have: Any, want: Any, where: str = "") -> str:
    """``"config.render.height: 64 there, 48 now"``: the first setting (in key order) in
    which a manifest differs from this run's (the message quoted the seed, whatever
    differed)."""
    if isinstance(have, dict) and isinstance(want, dict):
        for key in sorted(set(have) | set(want)):
            if have.get(key) != want.get(key):
                return _first_difference(have.get(key), want.get(key), f"{where}{key}.")
    return f"{where.rstrip('.')}: {have!r} there, {want!r} now"


def _check_manifest(root: Path, split: str, seed: int, config: SynthConfig,
                    codes: tuple[str, ...]) -> None:
    """Write the manifest, or refuse a folder generated with other settings (the garment
    types with latent codes included, so that codes never appear half-way)."""
    path = manifest_path(root, split)
    want = {"format": FORMAT, "seed": seed, "split": split, "config": asdict(config),
            "codes": list(codes)}
    want = json.loads(json.dumps(want))  # tuples -> lists, as read back
    if path.exists():
        try:
            have = json.loads(path.read_text())
        except ValueError as err:
            raise ValueError(f"{path}: unreadable synthetic data manifest ({err})") from err
        if have != want:
            raise ValueError(
                f"{path}: this folder's {split} split was generated with other settings "
                f"({_first_difference(have, want)}); use another folder or the same "
                "settings to resume")
        return
    atomic_write_text(path, json.dumps(want, sort_keys=True, indent=1))


def _groups(todo: Sequence[int], group_size: int) -> list[list[int]]:
    """Work units: partner pairs of person groups (``g`` and ``g XOR 1``, whose people
    appear as each other's bystanders), in index order."""
    out: dict[int, list[int]] = {}
    for i in todo:
        out.setdefault(i // (2 * group_size), []).append(i)
    return [out[g] for g in sorted(out)]


def generate(
    root: str | os.PathLike[str],
    n: int,
    seed: int = 0,
    split: str = "train",
    workers: int = 1,
    config: SynthConfig = SynthConfig(),
    progress: Callable[[int], None] | None = None,
    model: Any = None,
    preview: str | os.PathLike[str] | None = None,
) -> SynthSummary:
    """Generate (or complete) samples ``0 .. n-1`` of a split, then assemble the JSONs
    (and, given ``preview``, a PNG sheet of the first samples with their overlays).

    Args:
        root: the data set folder (created if needed).
        n: number of samples (>= 1).
        seed: data set seed (>= 0).
        split: ``train``, ``val`` or ``test``.
        workers: worker processes; ``<= 1`` runs in this process.
        config: settings.
        progress: called with the number of samples finished since the last call
            (skipped ones first, in one call).
        model: body model for the in-process mode (default: Anny, loaded once).
        preview: a PNG file for the sheet of the first ``min(n, 8)`` samples
            (:func:`clothwild.synth.preview.render_preview`), checked before any sample is
            made.

    Returns:
        The :class:`SynthSummary`.

    Raises:
        ValueError: for a bad argument (a preview path that cannot be written) or a folder
            made with other settings.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be a positive number of samples, got {n!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
        raise ValueError(f"workers must be a non-negative integer, got {workers!r}")
    split = check_split(split)
    if not isinstance(config, SynthConfig):
        raise ValueError(f"config: expected a SynthConfig, got {config!r:.60}")
    if progress is not None and not callable(progress):
        raise ValueError(f"progress: expected a callable or None, got {progress!r:.60}")
    from clothwild.io.atomic import check_writable_file, check_writable_folder

    if preview is not None:
        check_writable_file(preview, ".png", "preview")
    root = check_writable_folder(root, "root")
    root.mkdir(parents=True, exist_ok=True)
    codes = CodeProvider(config.writer.codes).enabled  # fails early if codes are required
    _check_manifest(root, split, seed, config, codes)
    _sweep_split(root, split)  # an earlier run's, killed mid-write (its samples are redone)
    t0 = time.perf_counter()
    todo = [i for i in range(n) if read_fragment(root, split, i) is None]
    skipped = n - len(todo)
    if progress is not None and skipped:
        progress(skipped)
    stages = StageTimer()
    for _, times in _produce(root, seed, split, workers, config, todo, model):
        stages.merge(times)
        if progress is not None:
            progress(1)
    info = {"seed": seed, "split": split, "n": n}
    ann = assemble_annotations(root, split, n, info)
    seconds = time.perf_counter() - t0
    logger.info("synthetic %s: %d generated, %d skipped in %.1f s", split, len(todo), skipped,
                seconds)
    if preview is not None:
        from clothwild.synth.preview import render_preview

        render_preview(preview, seed, split, config, count=min(n, 8), model=model)
    return SynthSummary(root, split, n, len(todo), skipped, seconds, stages.seconds, ann, codes)


def _produce(root: Path, seed: int, split: str, workers: int, config: SynthConfig,
             todo: Sequence[int], model: Any) -> Iterator[tuple[int, dict[str, float]]]:
    """Render and write the ``todo`` samples; yields ``(index, stage times)`` as they end."""
    groups = _groups(todo, config.scene.group_size)
    if not groups:
        return
    if workers <= 1:
        with torch_threads(1):
            gen = SampleGenerator(root, seed, split, config, model)
            for group in groups:
                yield from gen.run_many(group)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    # concurrent.futures rather than multiprocessing.Pool: Pool.terminate() waits on its
    # task queue's lock, which a worker that died inside a read never releases (a hang)
    pool = ProcessPoolExecutor(min(workers, len(groups)), mp_context=mp.get_context("spawn"),
                               initializer=_init_worker,
                               initargs=(str(root), seed, split, config))
    finished = False
    try:
        with signals_blocked():  # the workers start (in submit) with the signals blocked
            futures = [pool.submit(_run_group, g) for g in groups]
        for future in as_completed(futures):
            try:
                result = future.result()
            except BrokenProcessPool as err:  # its own error is in the log's line above
                raise ClothwildError("a synth worker process ended abruptly (its start failed "
                                     "or the system stopped it); `--workers 1` shows the "
                                     "error in this process") from err
            yield from result
        finished = True
    finally:
        if not finished:  # interrupted or failed: the workers ignore the signals; stop them
            procs = getattr(pool, "_processes", None) or {}
            for proc in list(procs.values()):
                proc.kill()
        pool.shutdown(wait=True, cancel_futures=True)
        if not finished:  # what the killed workers were writing
            _sweep_split(root, split)
