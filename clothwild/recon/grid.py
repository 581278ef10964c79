"""Query grids and the distance field on them: the release's dense scan and an exact narrow band.

A garment is an unsigned distance field ``f: (N, 3) -> (N,)`` (metres). The release samples it
on a dense ``R^3`` grid (REFERENCE.md §3): points ``b_min + i * (b_max - b_min) / R`` for
``i = 0 .. R-1`` per axis (``b_max`` excluded, voxels anisotropic), evaluated in chunks of
10,000, then marching cubes at level ``-100 * iso`` on ``-100 * f``.

:func:`dense_field` is that algorithm, kept as the slow reference. :func:`narrow_band_field`
gives a volume that marching cubes turns into *the same mesh* while evaluating ``f`` on a few
percent of the grid (DESIGN.md, "Performance: where the time goes"):

1. **Coarse lattice.** ``f`` on every point of a stride-``S`` lattice (``S = 16`` by default)
   that covers the grid, its last index included (the lattice may overhang the grid by less
   than ``S`` indices; those few points lie just past ``b_max`` and only serve as bounds).
2. **Refinement.** Every active cell of stride ``2s`` is split into eight cells of stride ``s``.
   Its 19 new points are bounded in three batches -- the 12 edge midpoints, then the 6 face
   centres, then the centre -- each from every point of the cell already known, with the
   Lipschitz lower bound

   ``f(q) >= max_p (f(p) - L |q - p|)``      (Euclidean metres, anisotropic spacing),

   where ``f(p)`` is exact where ``p`` was evaluated and a certified lower bound otherwise.
   A point whose bound is below the threshold is evaluated (one ``fn`` call per batch, all
   cells of the level together). A child cell is dropped (all its points certified outside)
   when ``max(corners) - L * diag >= thr`` or ``min(corners) - L * diag / 2 >= thr``.
3. **Closure.** Every grid point in the 3x3x3 neighbourhood of an inside point is evaluated,
   repeated around newly found inside points until none appear. All eight corners of every
   cell that marching cubes triangulates then hold exact values, and every other point holds
   a value marching cubes classifies as outside, so both volumes give identical meshes as
   long as ``L`` bounds the field's variation between grid points. The closure also catches
   inside points next to known ones where ``L`` was too small; ``bound_violations`` counts the
   evaluated points that came out below their own bound, a sign to raise ``L``.

"Inside" is decided exactly as scikit-image's marching cubes decides it:
``float64(float32(-100 * f)) > -100 * iso`` (:func:`mc_inside`).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import torch

logger = logging.getLogger(__name__)

FieldFn = Callable[[torch.Tensor], torch.Tensor]
"""A distance field: ``(N, 3)`` float32 points -> ``(N,)`` float32 distances."""

_FN_CHUNK = 65_536


# --------------------------------------------------------------------------------------------
# Grid
# --------------------------------------------------------------------------------------------


def _triple(name: str, value: object) -> tuple[float, float, float]:
    try:
        arr = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: expected 3 floats, got {value!r}") from exc
    if arr.shape != (3,):
        raise ValueError(f"{name}: expected 3 floats, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name}: expected finite values, got {arr.tolist()}")
    return (float(arr[0]), float(arr[1]), float(arr[2]))


@dataclass(frozen=True)
class GridSpec:
    """An axis-aligned ``R^3`` grid, the release's convention (``b_max`` excluded).

    Point ``(i, j, k)`` lies at ``b_min + (i, j, k) * spacing`` with
    ``spacing = (b_max - b_min) / R`` (per axis, so voxels may be anisotropic), all in float64;
    the points handed to a field are that value rounded to float32.

    Attributes:
        b_min: ``(3,)`` lower corner (metres), included.
        b_max: ``(3,)`` upper corner (metres), excluded; ``b_max > b_min`` on every axis.
        resolution: ``R >= 2`` points per axis.
    """

    b_min: tuple[float, float, float]
    b_max: tuple[float, float, float]
    resolution: int

    def __post_init__(self) -> None:
        lo = _triple("b_min", self.b_min)
        hi = _triple("b_max", self.b_max)
        if not all(h > lo_ for lo_, h in zip(lo, hi, strict=True)):
            raise ValueError(f"b_max must exceed b_min on every axis, got b_min={lo}, b_max={hi}")
        res = self.resolution
        if isinstance(res, bool) or not isinstance(res, int | np.integer) or int(res) < 2:
            raise ValueError(f"resolution: expected an int >= 2, got {res!r}")
        object.__setattr__(self, "b_min", lo)
        object.__setattr__(self, "b_max", hi)
        object.__setattr__(self, "resolution", int(res))

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(R, R, R)``."""
        r = self.resolution
        return (r, r, r)

    @property
    def num_points(self) -> int:
        """``R^3``."""
        return self.resolution**3

    @property
    def spacing(self) -> np.ndarray:
        """``(3,)`` float64 distance between neighbouring points along each axis (metres)."""
        return (np.asarray(self.b_max) - np.asarray(self.b_min)) / self.resolution

    def axis_coords(self, axis: int) -> np.ndarray:
        """``(R,)`` float64 world coordinates of the grid along ``axis`` (0, 1 or 2)."""
        if axis not in (0, 1, 2):
            raise ValueError(f"axis: expected 0, 1 or 2, got {axis!r}")
        return self.b_min[axis] + np.arange(self.resolution, dtype=np.float64) * self.spacing[axis]

    def points(self) -> np.ndarray:
        """All grid points, ``(R^3, 3)`` float32, C order over ``(i, j, k) = (x, y, z)`` index.

        Row ``i * R^2 + j * R + k`` holds point ``(i, j, k)``, so a field evaluated on these
        rows reshapes to an ``(R, R, R)`` volume indexed ``[i, j, k]``.
        """
        r = self.resolution
        out = np.empty((r, r, r, 3), dtype=np.float32)
        out[..., 0] = self.axis_coords(0).astype(np.float32)[:, None, None]
        out[..., 1] = self.axis_coords(1).astype(np.float32)[None, :, None]
        out[..., 2] = self.axis_coords(2).astype(np.float32)[None, None, :]
        return out.reshape(-1, 3)

    def index_to_world(self, ijk: np.ndarray) -> np.ndarray:
        """Map (fractional) grid indices to world coordinates.

        Args:
            ijk: ``(..., 3)`` indices, any real dtype.

        Returns:
            ``(..., 3)`` float64 ``b_min + ijk * spacing``.
        """
        arr = np.asarray(ijk, dtype=np.float64)
        if arr.ndim == 0 or arr.shape[-1] != 3:
            raise ValueError(f"ijk: expected shape (..., 3), got {arr.shape}")
        return np.asarray(self.b_min) + arr * self.spacing


# --------------------------------------------------------------------------------------------
# Marching cubes' classification
# --------------------------------------------------------------------------------------------


def mc_level(iso: float) -> float:
    """The marching-cubes level for distance threshold ``iso``: ``-100 * iso``.

    For the release's levels this round-trips exactly (``mc_level(0.0003) == -0.03``).
    """
    return -100.0 * float(iso)


def mc_inside(values: np.ndarray, iso: float) -> np.ndarray:
    """Which distances marching cubes puts inside the surface ``f = iso``.

    scikit-image compares the float32 volume, promoted to float64, strictly above the float64
    level; the volume is ``-100 * f`` computed in float32 as the release does.

    Args:
        values: ``(...)`` distances (cast to float32 first).
        iso: distance threshold (metres).

    Returns:
        ``(...)`` bool.
    """
    v = np.asarray(values, dtype=np.float32)
    return (np.float32(-100.0) * v).astype(np.float64) > mc_level(iso)


def outside_value(iso: float) -> float:
    """The smallest float32 distance that :func:`mc_inside` classifies as outside (about iso).

    :func:`mc_inside` is monotone in the value, so every float32 ``>=`` this is outside.
    """
    iso = float(iso)
    if not math.isfinite(iso):
        raise ValueError(f"iso: expected a finite float, got {iso!r}")
    v = np.float32(iso)
    up, down = np.float32(np.inf), np.float32(-np.inf)
    if mc_inside(v, iso):
        while mc_inside(v, iso):
            v = np.nextafter(v, up)
    else:
        while True:
            prev = np.nextafter(v, down)
            if mc_inside(prev, iso):
                break
            v = prev
    return float(v)


# --------------------------------------------------------------------------------------------
# Field evaluation
# --------------------------------------------------------------------------------------------


def _call_field(fn: FieldFn, pts: np.ndarray, chunk: int) -> np.ndarray:
    """``fn`` on ``(N, 3)`` float32 points in chunks; ``(N,)`` float32 numpy."""
    n = len(pts)
    out = np.empty(n, dtype=np.float32)
    with torch.inference_mode():
        for s in range(0, n, chunk):
            q = torch.from_numpy(np.ascontiguousarray(pts[s:s + chunk]))
            d = fn(q)
            if not isinstance(d, torch.Tensor):
                d = torch.as_tensor(np.asarray(d))
            if tuple(d.shape) != (len(q),):
                raise ValueError(
                    f"field output: expected shape ({len(q)},), got {tuple(d.shape)}"
                )
            out[s:s + len(q)] = d.detach().to(device="cpu", dtype=torch.float32).numpy()
    return out


def _check_chunk(chunk: int) -> int:
    if isinstance(chunk, bool) or not isinstance(chunk, int | np.integer) or chunk < 1:
        raise ValueError(f"chunk: expected an int >= 1, got {chunk!r}")
    return int(chunk)


def dense_field(fn: FieldFn, grid: GridSpec, chunk: int = 10_000) -> np.ndarray:
    """The release's algorithm: ``fn`` on every grid point, ``chunk`` points per call.

    Args:
        fn: distance field, ``(N, 3)`` float32 tensor -> ``(N,)`` float32 tensor.
        grid: the grid.
        chunk: points per ``fn`` call (the release uses 10,000).

    Returns:
        ``(R, R, R)`` float32 distances indexed ``[i, j, k]``.
    """
    if not isinstance(grid, GridSpec):
        raise ValueError(f"grid: expected a GridSpec, got {type(grid).__name__}")
    chunk = _check_chunk(chunk)
    return _call_field(fn, grid.points(), chunk).reshape(grid.shape)


# --------------------------------------------------------------------------------------------
# Narrow band
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LevelStats:
    """One refinement level of :func:`narrow_band_field`.

    Attributes:
        stride: lattice stride of the points this level bounds (``S`` for the coarse lattice,
            0 for the closure).
        active_cells: cells of stride ``2 * stride`` refined (lattice points, closure: rounds).
        evaluated: distinct points ``fn`` was called on at this level.
        fn_calls: batches handed to ``fn`` (each chunked at 65,536 points).
    """

    stride: int
    active_cells: int
    evaluated: int
    fn_calls: int


@dataclass(frozen=True)
class NarrowBandResult:
    """Output of :func:`narrow_band_field`.

    Attributes:
        volume: ``(R, R, R)`` float32. Exactly ``fn``'s value wherever ``evaluated_mask`` is
            set (every point marching cubes needs); elsewhere ``outside_value``, a value
            marching cubes classifies as outside and a lower bound of ``f`` there (up to
            float32 rounding of ``iso``).
        evaluated_mask: ``(R, R, R)`` bool, grid points ``fn`` was evaluated on.
        evaluated: number of points ``fn`` was evaluated on (including the few lattice points
            just past ``b_max``).
        fraction: ``evaluated / R^3``.
        outside_value: the fill value (:func:`outside_value` of ``iso``).
        levels: per-level statistics, coarse lattice first, closure last.
        closure_rounds: rounds of the closure pass that evaluated something.
        bound_violations: evaluated points whose value fell below their Lipschitz bound by more
            than rounding (0 if ``lipschitz`` really bounds the field).
        seconds_total: wall time of the call.
        seconds_fn: time spent inside ``fn``.
    """

    volume: np.ndarray
    evaluated_mask: np.ndarray
    evaluated: int
    fraction: float
    outside_value: float
    levels: tuple[LevelStats, ...]
    closure_rounds: int
    bound_violations: int
    seconds_total: float
    seconds_fn: float
    fn_calls: int = field(default=0)

    @property
    def seconds_bookkeeping(self) -> float:
        """Wall time outside ``fn`` (bounds, pruning, closure, allocation)."""
        return self.seconds_total - self.seconds_fn


def _block_tables(h: np.ndarray) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Provider tables for the three batches of a 3x3x3 cell block (unit stride).

    Local point ``(a, b, c)``, ``a, b, c`` in 0..2, sits at slot ``9a + 3b + c``; corners have
    no coordinate equal to 1. A target with odd (== 1) axis set ``O`` is bounded from every
    block point that agrees with it off ``O`` and differs on a non-empty ``D`` subset of ``O``
    (those are known: they have fewer odd coordinates), at distance ``sqrt(sum_D h_a^2)``.

    Returns:
        For batches 1 (edges), 2 (faces), 3 (centre): ``(targets (T,), providers (T, K),
        distances (T, K))``; short provider lists are padded by repeating the first entry.
    """
    tables = []
    for m in (1, 2, 3):
        targets, provs, dists = [], [], []
        for a in range(3):
            for b in range(3):
                for c in range(3):
                    t = (a, b, c)
                    odd = [ax for ax in range(3) if t[ax] == 1]
                    if len(odd) != m:
                        continue
                    plist, dlist = [], []
                    for mask in range(1, 1 << m):
                        dset = [odd[i] for i in range(m) if mask >> i & 1]
                        dist = math.sqrt(sum(float(h[ax]) ** 2 for ax in dset))
                        for sides in range(1 << len(dset)):
                            p = list(t)
                            for i, ax in enumerate(dset):
                                p[ax] = 2 if sides >> i & 1 else 0
                            plist.append(9 * p[0] + 3 * p[1] + p[2])
                            dlist.append(dist)
                    targets.append(9 * a + 3 * b + c)
                    provs.append(plist)
                    dists.append(dlist)
        k = max(len(p) for p in provs)
        provs = [p + [p[0]] * (k - len(p)) for p in provs]
        dists = [d + [d[0]] * (k - len(d)) for d in dists]
        tables.append(
            (np.array(targets, np.intp), np.array(provs, np.intp), np.array(dists, np.float64))
        )
    return tables


_LOCAL = np.array([(a, b, c) for a in range(3) for b in range(3) for c in range(3)], np.int64)
_CORNER_SLOTS = np.array([9 * a + 3 * b + c for a in (0, 2) for b in (0, 2) for c in (0, 2)])
# child (a, b, c) in {0,1}^3 of a block: its corners' slots in the parent block
_CHILD_BASE = np.array([9 * a + 3 * b + c for a in (0, 1) for b in (0, 1) for c in (0, 1)])
_CHILD_CORNER_OFF = np.array([9 * a + 3 * b + c for a in (0, 1) for b in (0, 1) for c in (0, 1)])


class _Evaluator:
    """Deduplicates, evaluates and records points for :func:`narrow_band_field`."""

    def __init__(self, fn: FieldFn, grid: GridSpec, n_lattice: int, iso: float, chunk: int):
        self.fn = fn
        self.grid = grid
        self.chunk = chunk
        self.iso = iso
        r = grid.resolution
        self.r = r
        self.lat_strides = np.array([n_lattice * n_lattice, n_lattice, 1], np.int64)
        self.grid_strides = np.array([r * r, r, 1], np.int64)
        self.tag = np.empty(n_lattice**3, dtype=np.int32)
        self.b_min = np.asarray(grid.b_min)
        self.h = grid.spacing
        self.volume = np.full(r**3, outside_value(iso), dtype=np.float32)
        self.evaluated = np.zeros(r**3, dtype=bool)
        self.inside = np.zeros(r**3, dtype=bool)
        self.count = 0
        self.calls = 0
        self.seconds_fn = 0.0

    def unique(self, ijk: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distinct rows of ``(n, 3)`` lattice indices: ``(unique (u, 3), copy -> unique (n,))``."""
        n = len(ijk)
        key = ijk @ self.lat_strides
        ar = np.arange(n, dtype=np.int32)
        self.tag[key] = ar
        t = self.tag[key]
        first = t == ar
        rank = np.cumsum(first, dtype=np.int64) - 1
        return ijk[first], rank[t]

    def evaluate(self, ijk: np.ndarray) -> np.ndarray:
        """``fn`` on distinct lattice points ``(n, 3)``; records grid points; ``(n,)`` float32."""
        if len(ijk) == 0:
            return np.empty(0, dtype=np.float32)
        pts = (self.b_min + ijk * self.h).astype(np.float32)
        t0 = time.perf_counter()
        vals = _call_field(self.fn, pts, self.chunk)
        self.seconds_fn += time.perf_counter() - t0
        self.count += len(ijk)
        self.calls += 1
        ing = (ijk < self.r).all(axis=1)
        g = ijk[ing] @ self.grid_strides
        gv = vals[ing]
        self.volume[g] = gv
        self.evaluated[g] = True
        ins = mc_inside(gv, self.iso)
        if ins.any():
            self.inside[g[ins]] = True
        return vals


def _dilate26(mask: np.ndarray) -> np.ndarray:
    """3x3x3 binary dilation of an ``(R, R, R)`` bool array (separable, no wrap-around)."""
    out = mask.copy()
    for ax in range(3):
        src = out.copy()
        lo = [slice(None)] * 3
        hi = [slice(None)] * 3
        lo[ax] = slice(None, -1)
        hi[ax] = slice(1, None)
        out[tuple(hi)] |= src[tuple(lo)]
        out[tuple(lo)] |= src[tuple(hi)]
    return out


def narrow_band_field(
    fn: FieldFn,
    grid: GridSpec,
    iso: float,
    lipschitz: float = 1.0,
    coarse_stride: int = 16,
    margin: float = 1e-6,
    chunk: int = _FN_CHUNK,
) -> NarrowBandResult:
    """``fn`` on the grid, exact wherever marching cubes at ``iso`` looks (module docstring).

    Args:
        fn: distance field, ``(N, 3)`` float32 tensor -> ``(N,)`` float32 tensor.
        grid: the grid (the same one :func:`dense_field` would scan).
        iso: distance threshold (metres); inside is ``f < iso`` (:func:`mc_inside`).
        lipschitz: ``L`` in ``f(q) >= f(p) - L |q - p|``. Exact analytic distance fields have
            ``L = 1``; the learned garment fields need about 0.5 on their grids (DESIGN.md).
            Smaller prunes more; too small misses thin features the closure cannot reach.
        coarse_stride: stride ``S`` of the first lattice, a power of two (reduced to fit small
            grids).
        margin: extra distance a bound must clear above the threshold (guards float32
            rounding of ``fn``), metres.
        chunk: most points per ``fn`` call.

    Returns:
        :class:`NarrowBandResult`; marching cubes on ``.volume`` equals marching cubes on
        :func:`dense_field`'s volume.
    """
    t_start = time.perf_counter()
    if not isinstance(grid, GridSpec):
        raise ValueError(f"grid: expected a GridSpec, got {type(grid).__name__}")
    iso = float(iso)
    if not math.isfinite(iso):
        raise ValueError(f"iso: expected a finite float, got {iso!r}")
    lip = float(lipschitz)
    if not (math.isfinite(lip) and lip > 0):
        raise ValueError(f"lipschitz: expected a finite float > 0, got {lipschitz!r}")
    if not (math.isfinite(float(margin)) and margin >= 0):
        raise ValueError(f"margin: expected a finite float >= 0, got {margin!r}")
    cs = coarse_stride
    if isinstance(cs, bool) or not isinstance(cs, int | np.integer) or cs < 1 or cs & (cs - 1):
        raise ValueError(f"coarse_stride: expected a power of two >= 1, got {coarse_stride!r}")
    chunk = _check_chunk(chunk)

    r = grid.resolution
    h = grid.spacing
    stride = 1
    while stride * 2 <= min(int(cs), r - 1):
        stride *= 2
    extent = stride * -(-(r - 1) // stride)  # lattice spans indices 0..extent >= r - 1
    n_lat = extent + 1
    thr = outside_value(iso) + float(margin)  # certified outside iff lower bound >= thr
    ev = _Evaluator(fn, grid, n_lat, iso, chunk)
    tables = _block_tables(h)
    levels: list[LevelStats] = []
    violations = 0

    # ---- coarse lattice: every point
    ax = np.arange(0, extent + 1, stride, dtype=np.int64)
    n_ax = len(ax)
    lat = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), axis=-1).reshape(-1, 3)
    lat_vals = ev.evaluate(lat).astype(np.float64).reshape(n_ax, n_ax, n_ax)
    levels.append(LevelStats(stride, len(lat), len(lat), 1))

    # cells of the coarse lattice: origins and corner values (n, 8)
    c = np.arange(n_ax - 1)
    ci = np.stack(np.meshgrid(c, c, c, indexing="ij"), axis=-1).reshape(-1, 3)
    corners = np.stack(
        [lat_vals[ci[:, 0] + a, ci[:, 1] + b, ci[:, 2] + cc]
         for a in (0, 1) for b in (0, 1) for cc in (0, 1)],
        axis=1,
    )
    origins = ci * stride
    if stride > 1:
        diag = stride * float(np.linalg.norm(h))
        keep = (corners.max(axis=1) - lip * diag < thr) & (corners.min(axis=1) - lip * diag / 2
                                                          < thr)
        keep &= (origins < r - 1).all(axis=1)
        origins, corners = origins[keep], corners[keep]

    s = stride // 2
    while s >= 1:
        nc = len(origins)
        calls_before, count_before = ev.calls, ev.count
        block = np.empty((nc, 27), dtype=np.float64)
        block[:, _CORNER_SLOTS] = corners
        for targets, provs, dists in tables:
            if nc == 0:
                break
            k = provs.shape[1]
            pv = np.take(block, provs.ravel(), axis=1).reshape(nc, len(targets), k)
            pv -= (lip * s) * dists
            bound = pv.max(axis=2)
            block[:, targets] = bound
            rows, cols = np.nonzero(bound < thr)
            if len(rows) == 0:
                continue
            ijk = origins[rows] + s * _LOCAL[targets[cols]]
            uniq, back = ev.unique(ijk)
            if s == 1:
                # final level: points past the grid are never needed
                need = (uniq < r).all(axis=1)
                vals = np.full(len(uniq), np.nan)
                vals[need] = ev.evaluate(uniq[need])
            else:
                vals = ev.evaluate(uniq).astype(np.float64)
            v = vals[back]
            got = ~np.isnan(v)
            b = bound[rows, cols]
            violations += int(np.count_nonzero(v[got] < b[got] - 1e-7 * (1.0 + np.abs(b[got]))))
            block[rows[got], targets[cols[got]]] = v[got]
        levels.append(LevelStats(s, nc, ev.count - count_before, ev.calls - calls_before))
        if s > 1 and nc:
            # children: cells of stride s, corners from the block
            blk = block.reshape(nc, 3, 3, 3)
            mx = np.maximum(blk[:, :-1], blk[:, 1:])
            mx = np.maximum(mx[:, :, :-1], mx[:, :, 1:])
            mx = np.maximum(mx[:, :, :, :-1], mx[:, :, :, 1:]).reshape(nc, 8)
            mn = np.minimum(blk[:, :-1], blk[:, 1:])
            mn = np.minimum(mn[:, :, :-1], mn[:, :, 1:])
            mn = np.minimum(mn[:, :, :, :-1], mn[:, :, :, 1:]).reshape(nc, 8)
            diag = s * float(np.linalg.norm(h))
            active = (mx - lip * diag < thr) & (mn - lip * diag / 2 < thr)
            rows, ch = np.nonzero(active)
            child_org = origins[rows] + s * _LOCAL[_CHILD_BASE[ch]]
            inside_grid = (child_org < r - 1).all(axis=1)
            rows, ch, child_org = rows[inside_grid], ch[inside_grid], child_org[inside_grid]
            slots = _CHILD_BASE[ch][:, None] + _CHILD_CORNER_OFF[None, :]
            corners = block[rows[:, None], slots]
            origins = child_org
        s //= 2

    # ---- closure: 3x3x3 neighbourhood of every inside point, until no new inside points
    rounds = 0
    closure_count, closure_calls = ev.count, ev.calls
    frontier = ev.inside.reshape(grid.shape)
    evaluated = ev.evaluated.reshape(grid.shape)
    while frontier.any():
        need = _dilate26(frontier) & ~evaluated
        idx = np.flatnonzero(need)
        if len(idx) == 0:
            break
        rounds += 1
        ijk = np.stack(np.unravel_index(idx, grid.shape), axis=1).astype(np.int64)
        vals = ev.evaluate(ijk)
        new_in = mc_inside(vals, iso)
        if new_in.any():
            logger.warning(
                "narrow band: %d closure points came out inside; the Lipschitz bound %.3g is "
                "too small for this field", int(new_in.sum()), lip,
            )
            violations += int(new_in.sum())
        frontier = np.zeros(grid.shape, dtype=bool)
        frontier.reshape(-1)[idx[new_in]] = True
    levels.append(LevelStats(0, rounds, ev.count - closure_count, ev.calls - closure_calls))
    if violations:
        logger.warning("narrow band: %d points fell below their Lipschitz bound (L=%.3g)",
                       violations, lip)
    total = time.perf_counter() - t_start
    return NarrowBandResult(
        volume=ev.volume.reshape(grid.shape),
        evaluated_mask=evaluated,
        evaluated=ev.count,
        fraction=ev.count / grid.num_points,
        outside_value=outside_value(iso),
        levels=tuple(levels),
        closure_rounds=rounds,
        bound_violations=violations,
        seconds_total=total,
        seconds_fn=ev.seconds_fn,
        fn_calls=ev.calls,
    )
