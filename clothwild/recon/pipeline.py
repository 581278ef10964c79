"""From parameters to posed meshes (ClothWild Sec. 3.4, "Integration of clothes and body").

For every present garment: the shaped body in the garment's canonical pose, the decoder
folded for that body and the garment's codes, the distance field on the garment's grid
(narrow band by default, the release's dense algorithm on request), marching cubes,
Laplacian smoothing, the mirrored right shoe, pose deformation by nearest canonical body
vertex, and smoothing again. The body is posed by linear blend skinning.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_EXCEPTION, Future, ThreadPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import torch

from clothwild.body.model import BodyModel, BodyOutput, BodyShape, CanonicalBody
from clothwild.cloth.assets import ClothAssets
from clothwild.cloth.config import anchor_points, garment_box, garment_config
from clothwild.cloth.decoder import KERNELS, ROW_BLOCK, bf16_matmul_supported, fold_decoder
from clothwild.names import GARMENTS, MAX_RESOLUTION, MIN_RESOLUTION, Garment
from clothwild.recon.grid import (
    FieldFn,
    GridRegion,
    GridSpec,
    dense_field,
    narrow_band_field,
    region_field,
)
from clothwild.recon.mesh import extract_mesh, laplacian_smooth, with_mirror_x
from clothwild.recon.pose import nearest_body_vertices, pose_garment
from clothwild.threads import torch_threads

logger = logging.getLogger(__name__)

Mesh = tuple[np.ndarray, np.ndarray]


@dataclass(frozen=True)
class ReconConfig:
    """Settings of the mesh pipeline.

    Attributes:
        field: ``narrow_band`` (exact, fast) or ``dense`` (the release's algorithm).
        lipschitz: Lipschitz bound the narrow band prunes with; ``None`` takes the cloth
            model's per-garment bound (SMPLicit: 0.6; sheet decoders: measured at fit time).
        resolution: grid resolution for every garment, or ``None`` for each garment's own
            (the release's 128, shoes 64, unless the cloth model sets its own; clothwild's
            model decodes shoes at 128).
        smooth: Laplacian smoothing after meshing and after posing (release: on). Its
            volume constraint (the release's: the mesh rescaled about its centre to keep the
            open surface's volume) inflates thin garments on grids coarser than 128^3: the
            mean coat spans 1.13 m at 64^3 and 2.86 m at 32^3 against 1.02 m at 128^3.
        smooth_volume: keep that volume constraint (the release's, default). ``False``
            smooths without it, a deviation from the release for coarse grids, where the
            constraint inflates thin garments (see ``smooth``).
        precision: ``fp32`` (exact, default) or ``bf16``, an opt-in fast mode for the
            decoder's hidden layers (its network about 1.7x faster than fp32's oneDNN
            products, 2.8x BLAS's, on CPUs with bfloat16 matrix kernels; the benchmark's
            four garments 0.41 s against 0.47 s end to end; vertices move by up to a few
            millimetres at the default 128^3 grid, so the meshes are no longer the
            release's; on coarse grids much further: 53 mm at most at 64^3, tens of
            centimetres at 32^3). On a CPU without them
            (:func:`~clothwild.cloth.decoder.bf16_matmul_supported` is False) bf16 would be
            several times slower, so the pipeline warns once and decodes in fp32.
        lipschitz_retries: when the narrow band finds the bound too small for a field, it
            starts again with the bound doubled, at most this many times
            (:func:`clothwild.recon.grid.narrow_band_field`'s ``retries``).
        workers: garments decoded (and posed) at the same time, each on its own share of
            torch's threads; ``None`` takes one per torch thread
            (:func:`garment_workers`). The narrow band's bookkeeping and marching cubes
            run on one core (about a third of a one-garment-at-a-time run on the 2-core
            CPU, the other core idle meanwhile); side by side, both cores stay busy
            (``bench decode``: 16% less time). The meshes are the same either way
            (tested). ``1``: one garment after the other, each on all of the caller's
            threads.
        kernel: the folded decoder's matrix products on the CPU
            (:class:`~clothwild.cloth.decoder.FoldedDecoder`): ``auto`` (default: oneDNN's
            fused linear + ReLU on x86-64 where this torch has it, about twice as fast as
            BLAS on the project's 2-core CPU), ``onednn`` or ``blas`` (``torch.addmm``).
            Either gives the narrow band's exact dense-grid mesh; the two may part in a
            distance's last bit.
    """

    field: Literal["narrow_band", "dense"] = "narrow_band"
    lipschitz: float | None = None
    resolution: int | None = None
    smooth: bool = True
    smooth_volume: bool = True
    precision: Literal["fp32", "bf16"] = "fp32"
    lipschitz_retries: int = 2
    workers: int | None = None
    kernel: Literal["auto", "onednn", "blas"] = "auto"

    def __post_init__(self) -> None:
        def bad(name: str, expected: str) -> ValueError:
            return ValueError(f"ReconConfig.{name}: expected {expected}, got "
                              f"{getattr(self, name)!r}")

        def integer(value: object) -> bool:
            return isinstance(value, int | np.integer) and not isinstance(value, bool)

        if self.field not in ("narrow_band", "dense"):
            raise bad("field", "'narrow_band' or 'dense'")
        if self.precision not in ("fp32", "bf16"):
            raise bad("precision", "'fp32' or 'bf16'")
        if self.kernel not in KERNELS:
            raise bad("kernel", "'auto', 'onednn' or 'blas'")
        if self.resolution is not None and not (
                integer(self.resolution)
                and MIN_RESOLUTION <= self.resolution <= MAX_RESOLUTION):
            raise bad("resolution", f"an integer from {MIN_RESOLUTION} to {MAX_RESOLUTION} "
                                    "or None")
        if self.lipschitz is not None and not (
                isinstance(self.lipschitz, int | float | np.floating)
                and not isinstance(self.lipschitz, bool)
                and math.isfinite(self.lipschitz) and self.lipschitz > 0):
            raise bad("lipschitz", "a finite number > 0 or None")
        if not (integer(self.lipschitz_retries) and self.lipschitz_retries >= 0):
            raise bad("lipschitz_retries", "an integer >= 0")
        if self.workers is not None and not (integer(self.workers) and self.workers >= 1):
            raise bad("workers", "an integer >= 1 or None")
        for name in ("smooth", "smooth_volume"):
            if not isinstance(getattr(self, name), bool | np.bool_):
                raise bad(name, "True or False")


#: The release's Laplacian smoothing step (``trimesh.smoothing.filter_laplacian``'s
#: ``lamb``), once after meshing and once after posing (REFERENCE.md §3).
SMOOTH_LAMBDA = 0.5


def garment_workers(config: ReconConfig, n_garments: int) -> tuple[int, int]:
    """How many garments run at once and with how many torch threads each.

    ``config.workers`` (``None``: torch's thread count), at most one per garment; the
    torch threads are shared out among them (at least one each). One worker means the
    caller's thread with the caller's thread count: the pipeline as it ran before workers.

    Returns:
        ``(workers, torch threads per worker)``.
    """
    threads = torch.get_num_threads()
    wanted = config.workers if config.workers is not None else threads
    if isinstance(wanted, bool) or not isinstance(wanted, int) or wanted < 1:
        raise ValueError(f"ReconConfig.workers: expected a positive integer or None, "
                         f"got {config.workers!r}")
    workers = max(1, min(wanted, n_garments))
    return workers, (threads if workers == 1 else max(1, threads // workers))


#: The order garments are handed to the workers: the costliest first (longest-processing-
#: time scheduling; measured on ``bench decode``: pants and skirts evaluate the most grid
#: points, then the coat), so the last garment to start is a short one.
_COST_ORDER: tuple[Garment, ...] = ("pants", "skirts", "coat", "shoes", "uppercloth")


class _Stopped(Exception):
    """Raised on a garment worker once :meth:`SpareCores.stop` was called."""


class SpareCores:
    """Lends the cores of idle garment workers to the network of the garments still running.

    Two workers and four garments of unequal cost: the last garment ran alone for about a
    tenth of the reconstruction while the other core waited. Once no garment is left to
    start, a field call (:data:`~clothwild.recon.grid.FieldFn`, a batch of points) of a
    garment still running is split between its worker and the idle ones, at multiples of
    the folded decoder's row block (:data:`clothwild.cloth.decoder.ROW_BLOCK`), so every
    point gets the value it gets in the whole batch. Used by :func:`_map_garments`.
    """

    #: the smallest batch worth splitting (a thread hand-over costs tens of microseconds)
    MIN_SPLIT = 4096

    def __init__(self, workers: int, tasks: int, pool: ThreadPoolExecutor) -> None:
        self.workers = workers
        self._waiting = tasks
        self._busy = 0
        self._lock = threading.Lock()
        self._pool = pool
        self._stopped = threading.Event()

    def stop(self) -> None:
        """Make every later field call (and garment start) raise :class:`_Stopped`: the
        caller has failed or was interrupted, and the workers' results will not be used."""
        self._stopped.set()

    def _check(self) -> None:
        if self._stopped.is_set():
            raise _Stopped

    @contextmanager
    def task(self) -> Iterator[None]:
        """A garment running on a worker."""
        self._check()
        with self._lock:
            self._waiting -= 1
            self._busy += 1
        try:
            yield
        finally:
            with self._lock:
                self._busy -= 1

    def idle(self) -> int:
        """Workers with nothing left to do (0 while a garment waits for a worker)."""
        with self._lock:
            return 0 if self._waiting > 0 else self.workers - self._busy

    def spread(self, fn: FieldFn) -> FieldFn:
        """``fn``, its calls split across the idle workers' cores when there are any."""

        def shared(points: torch.Tensor) -> torch.Tensor:
            self._check()
            idle = self.idle()
            n = points.shape[0]
            if idle == 0 or n < self.MIN_SPLIT:
                return fn(points)
            step = -(-n // (idle + 1) // ROW_BLOCK) * ROW_BLOCK
            parts = list(torch.split(points, step))
            pending = [self._pool.submit(fn, part) for part in parts[1:]]
            first = fn(parts[0])
            return torch.cat([first, *(f.result() for f in pending)])

        return shared


def _cost_sorted(items: Iterable[Garment]) -> list[Garment]:
    """``items`` in the order the workers take them: the costliest first (:data:`_COST_ORDER`)."""
    return sorted(items, key=lambda g: _COST_ORDER.index(g) if g in _COST_ORDER else -1)


def _map_garments(items: list[Garment], work: Callable[..., Any], config: ReconConfig,
                  alongside: Callable[[], None] | None = None,
                  caller: Callable[[], None] | None = None) -> dict[Garment, Any]:
    """``{g: work(g, spread)}`` for every garment, on :func:`garment_workers`' workers
    (costliest first), the results in the order of ``items``; ``spread`` is
    :meth:`SpareCores.spread` (``None`` with one worker).

    ``caller()`` runs on the caller's thread once the garments are handed to the workers
    (the canonical bodies, :meth:`_Garments.build_bodies`: each garment waits for its own,
    so the first starts while the next body is built). ``alongside()`` is one more job, on
    a worker of its own, started after ``caller`` returns (the photo pipeline's body fit:
    both use the body model, which one thread at a time uses); if ``caller`` raises it does
    not run. With one worker: ``caller``, ``alongside``, then the garments, in turn.
    Exceptions propagate (``caller``'s first, then ``alongside``'s, after every worker has
    stopped); on one (a Ctrl-C included) the garments still running stop at their next
    field call (:meth:`SpareCores.stop`), so it propagates within a field call's time, not
    a whole garment's."""
    jobs = len(items) + (alongside is not None)
    workers, threads = garment_workers(config, jobs)
    if workers == 1:
        if caller is not None:
            caller()
        if alongside is not None:
            alongside()
        return {g: work(g, None) for g in items}
    order = _cost_sorted(items)
    ready = threading.Event()
    failed = False
    with torch_threads(threads), \
            ThreadPoolExecutor(workers, thread_name_prefix="garment") as pool, \
            ThreadPoolExecutor(workers - 1, thread_name_prefix="garment-spare") as spare:
        cores = SpareCores(workers, jobs, spare)

        def run(g: Garment | None) -> Any:
            with cores.task():
                if g is not None:
                    return work(g, cores.spread)
                ready.wait()
                return None if failed else alongside()  # type: ignore[misc]

        first = None if alongside is None else pool.submit(run, None)
        pending = [pool.submit(run, g) for g in order]
        try:
            try:
                if caller is not None:
                    caller()
            except BaseException:
                failed = True
                raise
            finally:
                ready.set()
            futures = pending if first is None else [first, *pending]
            wait(futures, return_when=FIRST_EXCEPTION)
            if any(f.done() and f.exception() is not None for f in futures):
                cores.stop()
                wait(futures)
                for f in futures:  # the first in order that failed of itself
                    if not isinstance(f.exception(), _Stopped | None):
                        f.result()
            done = {g: f.result() for g, f in zip(order, pending, strict=True)}
        except BaseException:
            # a failure or Ctrl-C: the running garments stop at their next field call
            # instead of decoding to the end before the pools' exits let this propagate
            cores.stop()
            raise
    return {g: done[g] for g in items}


@dataclass
class GarmentResult:
    """One reconstructed garment.

    Attributes:
        canonical: Mesh on the canonical body.
        posed: Mesh posed with the body.
        evaluated: Grid points that reached the network.
        grid_points: Points of the full grid.
        body_vertex: ``(V_g,)`` the canonical body vertex each garment vertex follows
            (its skinning weights are that vertex's), or ``None``.
    """

    canonical: Mesh
    posed: Mesh
    evaluated: int
    grid_points: int
    body_vertex: np.ndarray | None = None


@dataclass
class Rig:
    """The skeleton of a posed reconstruction, for a rigged export.

    Attributes:
        joint_names: ``J`` names.
        parents: ``(J,)`` parent indices (``-1`` for the root).
        world: ``(J, 4, 4)`` posed joint frames (the bind pose of the export).
        weights: ``(V, J)`` skinning weights of the body vertices.
    """

    joint_names: tuple[str, ...]
    parents: np.ndarray
    world: np.ndarray
    weights: np.ndarray


@dataclass
class Reconstruction:
    """A posed clothed body.

    Attributes:
        body: posed body mesh ``(verts (V, 3), faces (F, 3))``.
        garments: garment type -> :class:`GarmentResult`.
        timings: seconds per stage (``body``, ``decode``, ``marching_cubes``,
            ``smoothing``, ``posing``), summed over the garments (with several workers,
            :attr:`ReconConfig.workers`, the garments' stages overlap), and ``total``:
            the wall-clock seconds of the whole reconstruction.
    """

    body: Mesh
    garments: dict[Garment, GarmentResult]
    timings: dict[str, float] = field(default_factory=dict)
    rig: Rig | None = None
    #: the meshes' frame: ``y-up`` (the body model's) or ``y-down`` (a camera's, as
    #: Pose2Pose and photo parameters are); ``scene.glb`` is always written y up
    frame: Literal["y-up", "y-down"] = "y-up"
    #: RGBA per mesh name in ``scene.glb``, over :data:`clothwild.io.export.MESH_COLORS`
    colors: dict[str, tuple[int, int, int, int]] = field(default_factory=dict)

    def files(self) -> dict[str, bytes]:
        """``body.obj``, one OBJ per garment (the meshes' frame) and ``scene.glb`` (rigged
        when the skeleton is known: body and garments skinned to it), as bytes."""
        from clothwild.io.export import MESH_COLORS, glb_bytes, obj_bytes

        out = {"body.obj": obj_bytes(*self.body)}
        for g, r in self.garments.items():
            out[f"{g}.obj"] = obj_bytes(*r.posed)
        if self.rig is not None and all(r.body_vertex is not None
                                        for r in self.garments.values()):
            from clothwild.io.gltf import rigged_glb_bytes, skinned_meshes

            skinned = skinned_meshes(self.body, {g: (*r.posed, r.body_vertex)
                                                 for g, r in self.garments.items()},
                                     self.rig.weights)
            out["scene.glb"] = rigged_glb_bytes(skinned, self.rig.world, self.rig.parents,
                                                self.rig.joint_names,
                                                {**MESH_COLORS, **self.colors}, self.frame)
        else:
            meshes = {"body": self.body}
            meshes.update({g: r.posed for g, r in self.garments.items()})
            out["scene.glb"] = glb_bytes(meshes, self.colors or None)
        return out

    def save(self, folder: str, extra: dict[str, bytes] | None = None) -> list[str]:
        """Write :meth:`files` (and ``extra`` files, e.g. ``params.json``) into ``folder``
        (all or none), removing the files of an earlier reconstruction there that these do
        not replace (:data:`clothwild.io.export.RECONSTRUCTION_FILES`)."""
        from clothwild.io.export import RECONSTRUCTION_FILES, write_outputs

        return [str(p) for p in write_outputs(folder, {**self.files(), **(extra or {})},
                                              replaces=RECONSTRUCTION_FILES)]


class _Timer:
    """Accumulates wall-clock seconds per stage: ``with timer("decode"): ...``."""

    def __init__(self) -> None:
        self.t: dict[str, float] = defaultdict(float)

    @contextmanager
    def __call__(self, stage: str) -> Iterator[None]:
        start = time.perf_counter()
        try:
            yield
        finally:
            self.t[stage] += time.perf_counter() - start


def apply_crotch_gap(volume: np.ndarray, iso: float) -> None:
    """The release's pants heuristic: force "outside" in a slab between the legs.

    SMPLicit's pants decoder tends to join the legs; the release overwrites two slabs of
    the ``-100 d`` volume (x index ``[63, 66) / 128`` up to ``47/64`` of the height, and
    ``[62, 67) / 128`` up to ``45/64``) with ``threshold - 0.001``, i.e. just outside.
    In place, on a distance volume indexed ``[x, y, z]``.
    """
    R = volume.shape[0]
    outside = iso + 1e-5
    volume[R * 63 // 128 : R * 66 // 128, : R * 47 // 64, :] = outside
    volume[R * 62 // 128 : R * 67 // 128, : R * 45 // 64, :] = outside


def garment_grid(assets: ClothAssets, garment: Garment, body: CanonicalBody, resolution: int
                 ) -> tuple[GridSpec, GridRegion | None, np.ndarray | None]:
    """The grid a garment is decoded on, and the part of it its cloth model allows.

    A cloth model may grow the release's box (``grid_box``; clothwild's: knee-length coats,
    volumed skirts; SMPLicit and the sheet decoders use the release's) and restrict the
    grid to where its garment can be (``grid_region``, ``grid_mask``: clothwild's shoes).

    Returns:
        ``(grid, region or None, mask or None)``, for :func:`narrow_band_field`.
    """
    own_box = getattr(assets, "grid_box", None)
    b_min, b_max = (own_box if own_box is not None else garment_box)(garment, body)
    grid = GridSpec(tuple(b_min), tuple(b_max), resolution)
    own_region = getattr(assets, "grid_region", None)
    region = own_region(garment, body, grid) if own_region is not None else None
    own_mask = getattr(assets, "grid_mask", None)
    mask = own_mask(garment, body, grid) if own_mask is not None else None
    return grid, region, mask


_warned_bf16 = False


def decode_precision(precision: str, device: torch.device | str = "cpu") -> str:
    """The precision a decoder on ``device`` runs in for ``ReconConfig.precision``: ``bf16``
    on a GPU or a CPU with bfloat16 matrix kernels; elsewhere ``fp32``, with one warning per
    process (emulated bf16 is several times slower than fp32, the opposite of a fast mode)."""
    global _warned_bf16
    if precision != "bf16" or torch.device(device).type != "cpu" or bf16_matmul_supported():
        return precision
    if not _warned_bf16:
        logger.warning("bf16 fast mode: this CPU has no bfloat16 matrix kernels (torch would "
                       "emulate them, several times slower than fp32); decoding in fp32")
        _warned_bf16 = True
    return "fp32"


def decode_garment(
    assets: ClothAssets,
    garment: Garment,
    body: CanonicalBody,
    z_cut: torch.Tensor,
    z_style: torch.Tensor,
    config: ReconConfig = ReconConfig(),
    timer: _Timer | None = None,
    spread: Callable[[FieldFn], FieldFn] | None = None,
) -> tuple[Mesh, int, int]:
    """Decode one garment to a canonical mesh.

    ``spread`` wraps the folded decoder (the pipeline's workers lend it idle cores:
    :meth:`SpareCores.spread`); it must not change a value.

    Returns:
        ``((verts, faces), evaluated points, grid points)``; an empty mesh if the field
        never goes below the iso level.
    """
    timer = timer or _Timer()
    cfg = garment_config(garment)
    own = getattr(assets, "grid_resolution", None)
    res = config.resolution or (own(garment) if own is not None else None) or cfg.resolution
    with timer("decode"):
        anchors = anchor_points(body, assets.anchor_index(garment))
        decoder = assets.decoder(garment)
        folded = fold_decoder(decoder, z_cut.float(), z_style.float(), anchors,
                              precision=decode_precision(config.precision,
                                                         decoder.fc0.bias.device),
                              kernel=config.kernel)
        grid, region, mask = garment_grid(assets, garment, body, res)
        field = folded if spread is None else spread(folded)
        logger.info("decoding %s on its %d^3 grid (%s)", garment, res,
                    "dense" if config.field == "dense" else "narrow band")
        if config.field == "dense":
            volume = region_field(dense_field(field, grid), grid, region, cfg.iso, mask)
            evaluated = res**3
        else:
            lip = config.lipschitz if config.lipschitz is not None else assets.lipschitz(garment)
            nb = narrow_band_field(field, grid, cfg.iso, lipschitz=lip, region=region,
                                   retries=config.lipschitz_retries, mask=mask)
            volume, evaluated = nb.volume, nb.evaluated
        if garment == "pants" and assets.crotch_gap:
            apply_crotch_gap(volume, cfg.iso)
    with timer("marching_cubes"):
        verts, faces = extract_mesh(volume, grid, cfg.iso)
    if config.smooth and len(faces):
        with timer("smoothing"):
            verts = laplacian_smooth(verts, faces, lamb=SMOOTH_LAMBDA, nan_fallback=True,
                                     volume_constraint=config.smooth_volume)
    if garment == "shoes" and len(faces):
        verts, faces = with_mirror_x(verts, faces)
    return (verts, faces), evaluated, res**3


@dataclass
class CanonicalGarments:
    """The garments decoded on the canonical bodies of one identity (no pose yet).

    The first half of :func:`reconstruct`: everything here depends on the body's shape
    and the garments' codes, not on the pose, so it can run while the pose is still being
    fitted (the photo pipeline does).

    Attributes:
        shape: the identity.
        canon: canonical pose kind -> the shaped body in it.
        meshes: garment -> ``((verts, faces) canonical mesh, evaluated points, grid points)``.
        timings: seconds per stage so far, summed over the garments (with several
            workers the garments' stages overlap, so they add up to more than ``wall``).
        wall: seconds :func:`decode_canonical` took.
        nearest: garment -> ``(V_g,)`` the canonical body vertex nearest to each garment
            vertex (the skinning it takes when posed), or absent (then
            :func:`pose_garments` searches).
    """

    shape: BodyShape
    canon: dict[str, CanonicalBody]
    meshes: dict[Garment, tuple[Mesh, int, int]]
    timings: dict[str, float] = field(default_factory=dict)
    wall: float = 0.0
    nearest: dict[Garment, np.ndarray] = field(default_factory=dict)


class _Garments:
    """One reconstruction's garments: the cloth model loaded on the caller's thread, the
    canonical bodies built there too (:meth:`build_bodies`, while the first garments are
    already decoding), then each garment decoded and matched to its body (:meth:`decode`)
    on the workers of :func:`_map_garments`, each garment with its own timer."""

    def __init__(self, body_model: BodyModel, shape: BodyShape,
                 garments: dict[Garment, tuple[torch.Tensor, torch.Tensor]],
                 assets: ClothAssets, config: ReconConfig) -> None:
        self.start = time.perf_counter()
        self.timer = _Timer()
        self.present = [g for g in GARMENTS if g in garments]
        self.garments, self.assets, self.config = garments, assets, config
        self.body_model, self.shape = body_model, shape
        # the canonical poses in the order the workers need them (costliest garment first)
        kinds = dict.fromkeys(garment_config(g).canonical_pose
                              for g in _cost_sorted(self.present))
        self._bodies: dict[str, Future[CanonicalBody]] = {k: Future() for k in kinds}
        for g in self.present:  # loaded (or fitted) here: the workers only read the model
            assets.decoder(g)
        self.timers = {g: _Timer() for g in self.present}

    def build_bodies(self) -> None:
        """Build the canonical bodies, the first-needed first (each garment waits for its
        own); on an error every body not built yet carries it."""
        try:
            for kind, body in self._bodies.items():
                with self.timer("body"):
                    body.set_result(self.body_model.canonical(self.shape, kind))
        except BaseException as err:
            for body in self._bodies.values():
                if not body.done():
                    body.set_exception(err)
            raise

    @property
    def canon(self) -> dict[str, CanonicalBody]:
        """The canonical bodies (once :meth:`build_bodies` has run)."""
        return {k: f.result() for k, f in self._bodies.items()}

    def body(self, g: Garment) -> CanonicalBody:
        return self._bodies[garment_config(g).canonical_pose].result()

    def decode(self, g: Garment, spread: Callable[[FieldFn], FieldFn] | None = None
               ) -> tuple[tuple[Mesh, int, int], np.ndarray]:
        """The canonical mesh (:func:`decode_garment`) and its nearest body vertices."""
        body = self.body(g)
        decoded = decode_garment(self.assets, g, body, *self.garments[g],
                                 self.config, self.timers[g], spread)
        with self.timers[g]("posing"):
            nearest = nearest_body_vertices(decoded[0][0], body)
        return decoded, nearest

    def timings(self) -> dict[str, float]:
        _merge(self.timer, self.timers.values())
        return dict(self.timer.t)


def _pose_one(g: Garment, decoded: tuple[Mesh, int, int], nearest: np.ndarray,
              body: CanonicalBody, target: BodyOutput, config: ReconConfig, timer: _Timer
              ) -> GarmentResult:
    """One canonical garment posed with the body (:func:`pose_garment`), then smoothed."""
    (cv, cf), evaluated, total = decoded
    with timer("posing"):
        pv = pose_garment(cv, body, target, nearest)
    if config.smooth and len(cf):
        with timer("smoothing"):
            pv = laplacian_smooth(pv, cf, lamb=SMOOTH_LAMBDA, nan_fallback=True,
                                  volume_constraint=config.smooth_volume)
    return GarmentResult((cv, cf), (pv, cf), evaluated, total, nearest)


def decode_canonical(
    body_model: BodyModel,
    shape: BodyShape,
    garments: dict[Garment, tuple[torch.Tensor, torch.Tensor]],
    assets: ClothAssets,
    config: ReconConfig = ReconConfig(),
    alongside: Callable[[], None] | None = None,
) -> CanonicalGarments:
    """Decode every present garment on its canonical body (:func:`decode_garment`) and
    find the body vertex each garment vertex follows.

    Args: as :func:`reconstruct`, and
        alongside: a job run on one of the workers while the garments are decoded on the
            others (the photo pipeline fits the body pose; it keeps its own result). Once
            it is done its worker decodes garments too, or lends its core to the running
            ones (:class:`SpareCores`). It starts once the canonical bodies are built
            (the fit and they use the body model). With one worker it runs first.

    Returns:
        :class:`CanonicalGarments`, for :func:`pose_garments`.
    """
    job = _Garments(body_model, shape, garments, assets, config)
    done = _map_garments(job.present, job.decode, config, alongside=alongside,
                         caller=job.build_bodies)
    return CanonicalGarments(shape, job.canon, {g: d[0] for g, d in done.items()},
                             job.timings(), time.perf_counter() - job.start,
                             {g: d[1] for g, d in done.items()})


def _merge(timer: _Timer, others: Iterable[_Timer]) -> None:
    """Add the stages' seconds of ``others`` (the workers') to ``timer``."""
    for t in others:
        for k, v in t.t.items():
            timer.t[k] += v


def _nearest_by_canonical_pose(decoded: CanonicalGarments) -> dict[Garment, np.ndarray]:
    """Every garment's nearest body vertices, one KD-tree query per canonical body (the
    garments that share a canonical pose are searched together: the same answers as one
    query each, with fewer thread starts)."""
    groups: dict[str, list[Garment]] = {}
    for g in decoded.meshes:
        groups.setdefault(garment_config(g).canonical_pose, []).append(g)
    out: dict[Garment, np.ndarray] = {}
    for kind, names in groups.items():
        verts = [np.asarray(decoded.meshes[g][0][0], dtype=np.float64) for g in names]
        corr = nearest_body_vertices(np.concatenate(verts), decoded.canon[kind])
        ends = np.cumsum([len(v) for v in verts])
        for g, part in zip(names, np.split(corr, ends[:-1]), strict=True):
            out[g] = part
    return out


def _target_body(body_model: BodyModel, shape: BodyShape, rotations: torch.Tensor,
                 translation: torch.Tensor | None) -> tuple[Any, BodyOutput]:
    """The rest body of ``shape`` and the body posed with ``rotations``."""
    rest = body_model.rest(shape)
    return rest, body_model.forward(rest, rotations, translation)


def _assemble(body_model: BodyModel, rest: Any, target: BodyOutput,
              results: dict[Garment, GarmentResult], timings: dict[str, float],
              wall: float) -> Reconstruction:
    """The :class:`Reconstruction` of posed garments and body (``total``: ``wall``)."""
    body_mesh = (target.verts[0].detach().double().numpy(), body_model.faces)
    bad = [name for name, verts in (("body", body_mesh[0]),
                                    *((g, r.posed[0]) for g, r in results.items()))
           if not np.isfinite(verts).all()]
    if bad:  # no file of NaN vertices (and no glTF that strict JSON readers refuse)
        raise ValueError(f"the posed {', '.join(bad)} hold non-finite coordinates: the "
                         "pose, translation, shape or codes are out of the range the body "
                         "and cloth models work in")
    timings = dict(timings)
    timings["total"] = wall
    world = (target.transforms[0].double() @ rest.frames.double()).detach().numpy()
    rig = Rig(tuple(body_model.joint_names), np.asarray(body_model.parents), world,
              body_model.weights.detach().double().numpy())
    return Reconstruction(body_mesh, results, timings, rig)


def pose_garments(
    body_model: BodyModel,
    decoded: CanonicalGarments,
    rotations: torch.Tensor,
    translation: torch.Tensor | None = None,
    config: ReconConfig = ReconConfig(),
) -> Reconstruction:
    """Pose the body and the garments of :func:`decode_canonical` (the second half of
    :func:`reconstruct`).

    Args:
        body_model: the backend that decoded them.
        decoded: :class:`CanonicalGarments`.
        rotations: ``(1, J, 3, 3)`` local joint rotations of the target pose.
        translation: optional ``(1, 3)``.
        config: mesh pipeline settings.

    Returns:
        :class:`Reconstruction` (timings of both halves).
    """
    start = time.perf_counter()
    timer = _Timer()
    timer.t.update(decoded.timings)
    with timer("body"):
        rest, target = _target_body(body_model, decoded.shape, rotations, translation)
    nearest = decoded.nearest
    if set(nearest) != set(decoded.meshes):
        with timer("posing"):
            nearest = _nearest_by_canonical_pose(decoded)
    timers = {g: _Timer() for g in decoded.meshes}

    def work(g: Garment, _: object) -> GarmentResult:
        body = decoded.canon[garment_config(g).canonical_pose]
        return _pose_one(g, decoded.meshes[g], nearest[g], body, target, config, timers[g])

    results = _map_garments(list(decoded.meshes), work, config)
    _merge(timer, timers.values())
    return _assemble(body_model, rest, target, results, dict(timer.t),
                     decoded.wall + time.perf_counter() - start)


def reconstruct(
    body_model: BodyModel,
    shape: BodyShape,
    rotations: torch.Tensor,
    garments: dict[Garment, tuple[torch.Tensor, torch.Tensor]],
    assets: ClothAssets,
    translation: torch.Tensor | None = None,
    config: ReconConfig = ReconConfig(),
) -> Reconstruction:
    """Reconstruct a posed clothed body: what :func:`decode_canonical` then
    :func:`pose_garments` give, each garment posed as soon as it is decoded (with
    several workers, a worker that has finished its garments does not wait for the
    others' before posing).

    Args:
        body_model: SMPL or Anny backend.
        shape: body identity.
        rotations: ``(1, J, 3, 3)`` local joint rotations of the target pose.
        garments: garment -> ``(z_cut, z_style)`` for every present garment.
        assets: the cloth model.
        translation: optional ``(1, 3)``.
        config: mesh pipeline settings.

    Returns:
        :class:`Reconstruction`.
    """
    job = _Garments(body_model, shape, garments, assets, config)
    posed: Future[tuple[Any, BodyOutput]] = Future()

    def work(g: Garment, spread: Callable[[FieldFn], FieldFn] | None) -> GarmentResult:
        decoded, nearest = job.decode(g, spread)
        _, target = posed.result()
        return _pose_one(g, decoded, nearest, job.body(g), target, config, job.timers[g])

    def bodies() -> None:  # on the caller's thread while the garments decode
        try:
            job.build_bodies()
            with job.timer("body"):
                posed.set_result(_target_body(body_model, shape, rotations, translation))
        except BaseException as err:  # the workers waiting for it raise it too
            posed.set_exception(err)
            raise

    results = _map_garments(job.present, work, config, caller=bodies)
    rest, target = posed.result()
    return _assemble(body_model, rest, target, results, job.timings(),
                     time.perf_counter() - job.start)
