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
2. **Refinement**, ``s = S/2 .. 1``. Every active cell of stride ``2s`` is split into eight
   cells of stride ``s``. Its 19 new points are bounded in three batches -- the 12 edge
   midpoints, then the 6 face centres, then the centre -- each from every point of the cell
   already known (2, 8 and 26 providers), with the Lipschitz lower bound

   ``f(q) >= max_p (f(p) - L |q - p|)``      (Euclidean metres, anisotropic spacing),

   where ``f(p)`` is exact where ``p`` was evaluated and a certified lower bound otherwise.
   The points whose bound stays below the threshold are evaluated, one ``fn`` call per batch
   for all cells of the level (three batches rather than one: a face centre next to an
   evaluated edge midpoint gets the tighter bound; this saves 5-17% of the evaluations).
   A child cell is dropped -- all its points certified outside -- when every octant of it lies
   within the certified ball ``|q - p| <= (f(p) - thr) / L`` of one of its corners.
3. **Closure.** Every grid point in the 3x3x3 neighbourhood of an inside point is evaluated,
   repeated around newly found inside points until none appear. All eight corners of every
   cell that marching cubes triangulates then hold exact values, and every other point holds
   a value marching cubes classifies as outside, so both volumes give identical meshes as
   long as ``L`` bounds the field's variation (the certificates are rigorous for an
   ``L``-Lipschitz field). The closure also catches inside points next to known ones where
   ``L`` was too small; ``bound_violations`` counts the evaluated points that came out below
   their own bound (and closure points found inside), a sign to raise ``L``.

Bookkeeping is vectorised over cells (blocks of 3x3x3 float32 bounds, one column per cell);
bounds are rounded towards lower values and the certification threshold carries a margin
for float32 rounding. On analytic garment-like fields at 128^3 about 3-6% of the grid is
evaluated, within 10-20% of the closure band itself (the points that must be exact).

**Region.** A cloth model may know that its garment lives in part of the box (clothwild's
shoes: around the foot, a few percent of the release's shoe box, whose truncated field
saturates 1 cm from the shoe and so defeats the Lipschitz pruning). ``region`` restricts the
grid to an index sub-box: no point outside it is evaluated, and every point outside holds the
outside value, as if the field were saturated there. The grid itself -- its points and so the
mesh inside the region -- is unchanged; :func:`region_field` applies the same restriction to a
dense volume. A ``mask`` (any ``(R, R, R)`` bool array, e.g. the points near the foot) restricts
it the same way, cells without a mask point pruned through a summed-volume table.

"Inside" is decided exactly as scikit-image's marching cubes decides it:
``float64(float32(-100 * f)) > -100 * iso`` (:func:`mc_inside`).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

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
    if not (math.isfinite(iso) and abs(iso) < 1e30):
        raise ValueError(f"iso: expected a finite float within +-1e30, got {iso!r}")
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


GridRegion = tuple[tuple[int, int, int], tuple[int, int, int]]
"""An index sub-box of a grid: ``(lo, hi)`` per axis, ``lo`` included, ``hi`` excluded."""


def check_region(region: object, grid: GridSpec) -> GridRegion:
    """Validate a :data:`GridRegion` of ``grid``: integers with ``0 <= lo < hi <= R``."""
    r = grid.resolution
    try:
        lo, hi = (tuple(int(v) for v in part) for part in region)  # type: ignore[union-attr]
        ok = len(lo) == 3 and len(hi) == 3 and all(
            0 <= a < b <= r for a, b in zip(lo, hi, strict=True))
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"region: expected ((i0, j0, k0), (i1, j1, k1)) with 0 <= lo < hi <= "
                         f"{r} on every axis, got {region!r}")
    return lo, hi  # type: ignore[return-value]


def region_for_box(grid: GridSpec, b_min: np.ndarray, b_max: np.ndarray) -> GridRegion:
    """The smallest :data:`GridRegion` of ``grid`` that covers the world box
    ``[b_min, b_max]``: every grid point inside it and the nearest grid point past each of
    its faces (clipped to the grid; at least one point per axis)."""
    h = grid.spacing
    o = np.asarray(grid.b_min)
    r = grid.resolution
    lo = np.clip(np.floor((np.asarray(b_min, np.float64) - o) / h), 0, r - 1).astype(int)
    hi = np.clip(np.ceil((np.asarray(b_max, np.float64) - o) / h) + 1, 1, r).astype(int)
    hi = np.maximum(hi, lo + 1)
    return (tuple(int(v) for v in lo), tuple(int(v) for v in hi))  # type: ignore[return-value]


def region_mask(grid: GridSpec, region: GridRegion) -> np.ndarray:
    """``(R, R, R)`` bool, True inside ``region``."""
    (i0, j0, k0), (i1, j1, k1) = check_region(region, grid)
    mask = np.zeros(grid.shape, dtype=bool)
    mask[i0:i1, j0:j1, k0:k1] = True
    return mask


def check_mask(mask: object, grid: GridSpec) -> np.ndarray:
    """Validate a grid mask: an ``(R, R, R)`` bool array (returned C-contiguous)."""
    arr = np.asarray(mask)
    if arr.dtype != np.bool_ or arr.shape != grid.shape:
        raise ValueError(f"mask: expected an {grid.shape} bool array, got "
                         f"{arr.shape} {arr.dtype}")
    return np.ascontiguousarray(arr)


def region_field(volume: np.ndarray, grid: GridSpec, region: GridRegion | None,
                 iso: float, mask: np.ndarray | None = None) -> np.ndarray:
    """A dense ``(R, R, R)`` volume restricted to ``region`` and ``mask`` the way
    :func:`narrow_band_field` restricts it: every point outside holds :func:`outside_value`
    of ``iso`` (a copy; the volume itself when both are None)."""
    if region is None and mask is None:
        return volume
    keep = np.ones(grid.shape, dtype=bool) if region is None else region_mask(grid, region)
    if mask is not None:
        keep &= check_mask(mask, grid)
    out = np.array(volume, dtype=np.float32, copy=True)
    out[~keep] = np.float32(outside_value(iso))
    return out


class _MaskCounts:
    """Counts of a grid mask's points in index boxes, from a summed-volume table over the
    mask's bounding box (so a small mask costs little)."""

    def __init__(self, mask: np.ndarray) -> None:
        nz = [np.flatnonzero(mask.any(axis=tuple(b for b in range(3) if b != a)))
              for a in range(3)]
        self.empty = any(len(n) == 0 for n in nz)
        self.lo = np.array([int(n[0]) if len(n) else 0 for n in nz])
        self.hi = np.array([int(n[-1]) + 1 if len(n) else 1 for n in nz])
        sub = mask[tuple(slice(a, b) for a, b in zip(self.lo, self.hi, strict=True))]
        sat = np.zeros(tuple(int(v) + 1 for v in sub.shape), dtype=np.int32)
        sat[1:, 1:, 1:] = sub.astype(np.int32).cumsum(0).cumsum(1).cumsum(2)
        self.sat = sat

    def meets(self, org: np.ndarray, size: int) -> np.ndarray:
        """``(n,)`` bool: which index boxes ``[org, org + size]`` (inclusive, ``(3, n)``
        origins) hold a mask point."""
        if self.empty:
            return np.zeros(org.shape[1], dtype=bool)
        top = (self.hi - self.lo)[:, None]
        a0 = np.clip(org - self.lo[:, None], 0, top)
        a1 = np.clip(org + size + 1 - self.lo[:, None], 0, top)
        ok = (a1 > a0).all(axis=0)
        a0 = np.minimum(a0, a1)
        t = self.sat
        n = (t[a1[0], a1[1], a1[2]] - t[a0[0], a1[1], a1[2]] - t[a1[0], a0[1], a1[2]]
             - t[a1[0], a1[1], a0[2]] + t[a0[0], a0[1], a1[2]] + t[a0[0], a1[1], a0[2]]
             + t[a1[0], a0[1], a0[2]] - t[a0[0], a0[1], a0[2]])
        return ok & (n > 0)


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
    bad = int(n - np.count_nonzero(np.isfinite(out)))
    if bad:  # dense or narrow band: a volume holding them would be meshed around them
        raise ValueError(f"field output: expected finite values, got {bad} NaN/inf")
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
        active_cells: cells of stride ``2 * stride`` refined at this level (the coarse
            lattice: its points; the closure: its rounds).
        evaluated: distinct points ``fn`` was called on at this level.
        fn_calls: batches handed to ``fn`` at this level (at most 3; each chunked).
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
        fn_calls: batches handed to ``fn`` in all (each chunked at ``chunk`` points).
        region: the index sub-box the grid was restricted to, or None.
        lipschitz: the bound this result was computed with (larger than the one asked for
            when bound violations made :func:`narrow_band_field` start again).
        attempts: passes over the grid (1 unless it started again); ``seconds_total``
            and ``seconds_fn`` cover all of them, the other fields the last one.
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
    fn_calls: int = 0
    region: GridRegion | None = None
    lipschitz: float = 1.0
    attempts: int = 1

    @property
    def seconds_bookkeeping(self) -> float:
        """Wall time outside ``fn`` (bounds, pruning, closure, allocation)."""
        return self.seconds_total - self.seconds_fn


@dataclass(frozen=True)
class _Batch:
    """One batch of a 3x3x3 cell block: targets and their provider groups (unit stride).

    ``groups[g] = (providers (k, T), distances (T,))``: target ``t`` is bounded by
    ``max_p block[p] - L * s * distances[t]`` over the ``k`` providers of each group.
    """

    targets: np.ndarray
    groups: tuple[tuple[np.ndarray, np.ndarray], ...]


def _block_batches(h: np.ndarray) -> tuple[_Batch, ...]:
    """Provider tables of the three batches (edges, faces, centre) of a cell block.

    Local point ``(a, b, c)``, ``a, b, c`` in 0..2, sits at slot ``9a + 3b + c``; corners have no
    coordinate equal to 1. A target with odd (== 1) axis set ``O`` is bounded from every block
    point that agrees with it off ``O`` and sits on a side (0 or 2) on a non-empty subset ``D``
    of ``O`` and at 1 on ``O \\ D``. Those points have fewer odd coordinates, so an earlier batch
    (or the corners) already holds them, and they lie at distance ``sqrt(sum_D h_a^2)``.
    """
    batches = []
    for m in (1, 2, 3):
        locs = [
            (a, b, c) for a in range(3) for b in range(3) for c in range(3)
            if (a == 1) + (b == 1) + (c == 1) == m
        ]
        groups = []
        for mask in range(1, 1 << m):
            provs, dists = [], []
            for t in locs:
                odd = [ax for ax in range(3) if t[ax] == 1]
                dset = [odd[i] for i in range(m) if mask >> i & 1]
                dists.append(math.sqrt(sum(float(h[ax]) ** 2 for ax in dset)))
                plist = []
                for sides in range(1 << len(dset)):
                    p = list(t)
                    for i, ax in enumerate(dset):
                        p[ax] = 2 if sides >> i & 1 else 0
                    plist.append(9 * p[0] + 3 * p[1] + p[2])
                provs.append(plist)
            groups.append((np.array(provs, np.intp).T.copy(), np.array(dists, np.float64)))
        targets = np.array([9 * a + 3 * b + c for a, b, c in locs], np.intp)
        batches.append(_Batch(targets, tuple(groups)))
    return tuple(batches)


# slot -> local (a, b, c), as (3, 27)
_LOCAL = np.array(
    [(a, b, c) for a in range(3) for b in range(3) for c in range(3)], np.int64
).T.copy()
# the block's corners, corner index 4a' + 2b' + c' for (2a', 2b', 2c')
_CORNER_SLOTS = np.array([9 * a + 3 * b + c for a in (0, 2) for b in (0, 2) for c in (0, 2)])
# child 4a + 2b + c of a block: local offset of its origin, as (3, 8)
_CHILD_LOCAL = np.array(
    [(a, b, c) for a in (0, 1) for b in (0, 1) for c in (0, 1)], np.int64
).T.copy()


def _f32_up(x: float) -> np.float32:
    """The smallest float32 ``>= x``."""
    v = np.float32(x)
    return np.nextafter(v, np.float32(np.inf)) if float(v) < x else v


def _far_table(size: int, h: np.ndarray, lip: float) -> np.ndarray:
    """``(8,)`` float32 (rounded up): ``L *`` farthest distance from a corner of a cell of
    ``size`` indices to an octant, by xor pattern ``4a + 2b + c`` of corner and octant."""
    far = np.empty(8, dtype=np.float32)
    for p in range(8):
        bits = ((p >> 2) & 1, (p >> 1) & 1, p & 1)
        d = size * math.sqrt(sum(float(h[a]) ** 2 * (1.0 if bits[a] else 0.25) for a in range(3)))
        far[p] = _f32_up(lip * d)
    return far


def _octant_keep(corners: np.ndarray, far: np.ndarray, thr: np.float32) -> np.ndarray:
    """Which cells may hold a point below ``thr``, given lower bounds at their corners.

    Octant test: the cell splits into eight octants; octant ``o`` is certified when some corner
    ``k`` has ``value_k - L * far(k, o) >= thr``, ``far`` being the farthest distance from
    corner ``k`` to octant ``o`` (half the cell or the whole cell per axis, as ``k`` and ``o``
    share that side or not). A cell is dropped when all eight octants are certified.

    Args:
        corners: ``(8, n)`` float32 lower bounds (exact where evaluated), corner
            ``4a + 2b + c``.
        far: :func:`_far_table` of the cell size.
        thr: float32 threshold.

    Returns:
        ``(n,)`` bool, True for cells to refine.
    """
    lo = corners.min(axis=0)
    hi = corners.max(axis=0)
    keep = lo - far[0] < thr  # else every octant is certified by its own corner
    # an octant needs some corner >= thr + far[0]; without one the cell stays
    idx = np.flatnonzero(keep & (hi - far[0] >= thr))
    if len(idx):
        v = np.take(corners, idx, axis=1)
        certified = np.ones(len(idx), dtype=bool)
        ks = np.arange(8)
        for o in range(8):
            bound = (v - far[ks ^ o][:, None]).max(axis=0)
            certified &= bound >= thr
        keep[idx[certified]] = False
    return keep


def _meets_region(org: np.ndarray, size: int, region: GridRegion | None,
                  counts: _MaskCounts | None = None) -> np.ndarray:
    """``(n,)`` bool: which cells ``[org, org + size]`` (``(3, n)`` origins) hold a point of
    ``region`` and of the mask ``counts`` counts (all of them without either)."""
    ok = np.ones(org.shape[1], dtype=bool)
    if region is not None:
        lo, hi = region
        for a in range(3):
            ok &= (org[a] < hi[a]) & (org[a] + size >= lo[a])
    if counts is not None:
        ok &= counts.meets(org, size)
    return ok


def _children(
    block: np.ndarray, org: np.ndarray, s: int, h: np.ndarray, lip: float, thr: np.float32,
    r: int, region: GridRegion | None = None, counts: _MaskCounts | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Split every ``(27, nc)`` block into its eight cells of stride ``s``; keep the active ones.

    Args:
        block: ``(27, nc)`` float32 lower bounds (exact where evaluated) of the blocks' points.
        org: ``(3, nc)`` lattice index of each block's origin.

    Returns:
        ``corners (8, m)`` float32 and ``origins (3, m)`` of the cells still to refine (those
        :func:`_octant_keep` cannot certify and that reach inside the grid).
    """
    nc = block.shape[1]
    blk = block.reshape(3, 3, 3, nc)
    cc = np.empty((2, 2, 2, 2, 2, 2, nc), dtype=np.float32)  # [corner abc, child abc, cell]
    for da in (0, 1):
        for db in (0, 1):
            for dc in (0, 1):
                cc[da, db, dc] = blk[da:da + 2, db:db + 2, dc:dc + 2]
    corners = cc.reshape(8, 8 * nc)
    child_org = (org[:, None, :] + s * _CHILD_LOCAL[:, :, None]).reshape(3, 8 * nc)
    keep = _octant_keep(corners, _far_table(s, h, lip), thr) & (child_org < r - 1).all(axis=0)
    keep &= _meets_region(child_org, s, region, counts)
    return np.compress(keep, corners, axis=1), np.compress(keep, child_org, axis=1)


def _fast_batches(
    blk: np.ndarray, h: np.ndarray, lip: float, s: int
) -> list[tuple[np.ndarray, Callable[[], np.ndarray]]]:
    """The three batches of :func:`_block_batches` on a ``(3, 3, 3, nc)`` float32 block view.

    Same providers and distances, written as slices (no gathers); ``L * distance`` is rounded
    up to float32 so every bound stays a lower bound up to the subtraction's own rounding.

    Returns:
        ``[(target slots (T,), compute)]``; ``compute()`` writes the batch's bounds into
        ``blk`` and returns them as ``(T, nc)``, rows in target order. Call them in order,
        after the previous batch's exact values are in ``blk``.
    """
    nc = blk.shape[-1]
    hx, hy, hz = (float(v) for v in h)

    def c(*ds: float) -> np.float32:
        return _f32_up(lip * s * math.sqrt(sum(d * d for d in ds)))

    cx, cy, cz = c(hx), c(hy), c(hz)
    cxy, cxz, cyz, cxyz = c(hx, hy), c(hx, hz), c(hy, hz), c(hx, hy, hz)
    mx = np.maximum
    b = blk

    def edges() -> np.ndarray:
        ex = mx(b[0, ::2, ::2], b[2, ::2, ::2]) - cx
        ey = mx(b[::2, 0, ::2], b[::2, 2, ::2]) - cy
        ez = mx(b[::2, ::2, 0], b[::2, ::2, 2]) - cz
        b[1, ::2, ::2] = ex
        b[::2, 1, ::2] = ey
        b[::2, ::2, 1] = ez
        return np.concatenate([ex.reshape(4, nc), ey.reshape(4, nc), ez.reshape(4, nc)])

    def faces() -> np.ndarray:
        fz = mx(mx(mx(b[0, 0, ::2], b[0, 2, ::2]), mx(b[2, 0, ::2], b[2, 2, ::2])) - cxy,
                mx(mx(b[1, 0, ::2], b[1, 2, ::2]) - cy, mx(b[0, 1, ::2], b[2, 1, ::2]) - cx))
        fy = mx(mx(mx(b[0, ::2, 0], b[0, ::2, 2]), mx(b[2, ::2, 0], b[2, ::2, 2])) - cxz,
                mx(mx(b[1, ::2, 0], b[1, ::2, 2]) - cz, mx(b[0, ::2, 1], b[2, ::2, 1]) - cx))
        fx = mx(mx(mx(b[::2, 0, 0], b[::2, 0, 2]), mx(b[::2, 2, 0], b[::2, 2, 2])) - cyz,
                mx(mx(b[::2, 1, 0], b[::2, 1, 2]) - cz, mx(b[::2, 0, 1], b[::2, 2, 1]) - cy))
        b[1, 1, ::2] = fz
        b[1, ::2, 1] = fy
        b[::2, 1, 1] = fx
        return np.concatenate([fz, fy, fx])

    def centre() -> np.ndarray:
        out = mx(b[1, 1, 0], b[1, 1, 2]) - cz
        mx(out, mx(b[1, 0, 1], b[1, 2, 1]) - cy, out=out)
        mx(out, mx(b[0, 1, 1], b[2, 1, 1]) - cx, out=out)
        mx(out, mx(mx(b[1, 0, 0], b[1, 0, 2]), mx(b[1, 2, 0], b[1, 2, 2])) - cyz, out=out)
        mx(out, mx(mx(b[0, 1, 0], b[0, 1, 2]), mx(b[2, 1, 0], b[2, 1, 2])) - cxz, out=out)
        mx(out, mx(mx(b[0, 0, 1], b[0, 2, 1]), mx(b[2, 0, 1], b[2, 2, 1])) - cxy, out=out)
        corner = mx(mx(mx(b[0, 0, 0], b[0, 0, 2]), mx(b[0, 2, 0], b[0, 2, 2])),
                    mx(mx(b[2, 0, 0], b[2, 0, 2]), mx(b[2, 2, 0], b[2, 2, 2])))
        mx(out, corner - cxyz, out=out)
        b[1, 1, 1] = out
        return out[None]

    return [(_EDGE_SLOTS, edges), (_FACE_SLOTS, faces), (_CENTRE_SLOTS, centre)]


_EDGE_SLOTS = np.array([9, 11, 15, 17, 3, 5, 21, 23, 1, 7, 19, 25], np.intp)
_FACE_SLOTS = np.array([12, 14, 10, 16, 4, 22], np.intp)
_CENTRE_SLOTS = np.array([13], np.intp)


class _Evaluator:
    """Deduplicates, evaluates and records lattice points for :func:`narrow_band_field`.

    Lattice points are keyed ``(i * n + j) * n + k`` with ``n = extent + 1``. One scratch array
    over the lattice serves first as tags (to find distinct keys) and then, viewed as floats, as
    the store the copies read their values back from.
    """

    def __init__(self, fn: FieldFn, grid: GridSpec, n_lattice: int, fill: float, chunk: int,
                 region: GridRegion | None = None, mask: np.ndarray | None = None):
        self.fn = fn
        self.region = region
        self.mask = None if mask is None else mask.reshape(-1)
        self.chunk = chunk
        r = grid.resolution
        self.r = r
        self.n_lat = n_lattice
        big = n_lattice**3 >= 2**31
        self.key_dtype = np.int64 if big else np.int32
        self.tag = np.empty(n_lattice**3, dtype=self.key_dtype)
        self.store = self.tag.view(np.float64 if big else np.float32)
        # float32 world coordinate of every lattice index per axis, as GridSpec.points() has it
        idx = np.arange(n_lattice, dtype=np.float64)
        self.coords = [
            (grid.b_min[a] + idx * grid.spacing[a]).astype(np.float32) for a in range(3)
        ]
        self.fill = np.float32(fill)
        self.volume = np.full(r**3, self.fill, dtype=np.float32)
        self.evaluated = np.zeros(r**3, dtype=bool)
        self.inside = np.zeros(r**3, dtype=bool)
        self.vmax = 0.0
        self.count = 0
        self.calls = 0
        self.seconds_fn = 0.0

    def key(self, ijk: np.ndarray) -> np.ndarray:
        """``(3, n)`` lattice indices -> ``(n,)`` keys."""
        n = self.n_lat
        return ((ijk[0] * n + ijk[1]) * n + ijk[2]).astype(self.key_dtype)

    def first(self, key: np.ndarray) -> np.ndarray:
        """``(n,)`` bool: one True per distinct key."""
        ar = np.arange(len(key), dtype=self.key_dtype)
        self.tag[key] = ar
        return self.tag[key] == ar

    def evaluate(self, key: np.ndarray, grid_only: bool = False) -> np.ndarray:
        """``fn`` on distinct lattice points; records those on the grid.

        Args:
            key: ``(n,)`` distinct lattice keys.
            grid_only: skip (return NaN for) points past the grid. With a region or a
                mask, points outside them are always skipped.

        Returns:
            ``(n,)`` float32 values.
        """
        n_lat, r = self.n_lat, self.r
        ijk = np.stack((key // (n_lat * n_lat), key // n_lat % n_lat, key % n_lat))
        ing = (ijk < r).all(axis=0)
        if self.region is not None:
            lo, hi = self.region
            for a in range(3):
                ing &= (ijk[a] >= lo[a]) & (ijk[a] < hi[a])
            grid_only = True
        if self.mask is not None:
            at = np.flatnonzero(ing)
            ing[at] = self.mask[(ijk[0, at] * r + ijk[1, at]) * r + ijk[2, at]]
            grid_only = True
        all_in = bool(ing.all())
        if grid_only and not all_in:
            out = np.full(len(key), np.nan, dtype=np.float32)
            out[ing] = self.evaluate(key[ing])
            return out
        if len(key) == 0:
            return np.empty(0, dtype=np.float32)
        cx, cy, cz = self.coords
        pts = np.stack((cx[ijk[0]], cy[ijk[1]], cz[ijk[2]]), axis=1)
        t0 = time.perf_counter()
        vals = _call_field(self.fn, pts, self.chunk)
        self.seconds_fn += time.perf_counter() - t0
        self.count += len(key)
        self.calls += 1
        self.vmax = max(self.vmax, float(np.abs(vals).max()))  # finite (_call_field)
        if not all_in:
            ijk, gv = np.compress(ing, ijk, axis=1), vals[ing]
        else:
            gv = vals
        g = (ijk[0] * r + ijk[1]) * r + ijk[2]
        self.volume[g] = gv
        self.evaluated[g] = True
        # mc_inside(v) == (v < fill) for float32 v: the classification is monotone in v
        self.inside[g[gv < self.fill]] = True
        return vals


def _dilate26(mask: np.ndarray) -> np.ndarray:
    """3x3x3 binary dilation of an ``(X, Y, Z)`` bool array (separable, no wrap-around).

    The slow reference of :func:`_closure_targets`' bit-packed dilation.
    """
    out = mask
    for ax in range(3):
        src = out
        out = src.copy()
        lo = [slice(None)] * 3
        hi = [slice(None)] * 3
        lo[ax] = slice(None, -1)
        hi[ax] = slice(1, None)
        out[tuple(hi)] |= src[tuple(lo)]
        out[tuple(lo)] |= src[tuple(hi)]
    return out


def closure_band(volume: np.ndarray, iso: float) -> np.ndarray:
    """``(R, R, R)`` bool: every corner of every cell marching cubes at ``iso`` cuts -- the
    3x3x3 neighbourhood of each inside point, the points any exact method must evaluate
    (and :func:`narrow_band_field`'s closure guarantees it has)."""
    return _dilate26(mc_inside(volume, iso))


def _pack(mask: np.ndarray) -> np.ndarray:
    """``(R, R, R)`` bool -> ``(R, R, W)`` uint8, bits big-endian along the last axis."""
    r = mask.shape[2]
    if r % 8 == 0:
        return np.packbits(mask.reshape(-1)).reshape(mask.shape[0], mask.shape[1], r // 8)
    return np.packbits(mask, axis=2)


def _closure_targets(frontier: np.ndarray, evaluated: np.ndarray) -> np.ndarray:
    """Flat indices of not-yet-evaluated points in the 3x3x3 neighbourhood of ``frontier``.

    Both ``(R, R, R)`` bool. The dilation runs on bit-packed rows (8 points a byte).
    """
    shape = frontier.shape
    x = _pack(frontier)
    # along the packed axis: neighbours within a byte and across byte boundaries
    y = x | (x << 1) | (x >> 1)
    y[..., :-1] |= x[..., 1:] >> 7
    y[..., 1:] |= x[..., :-1] << 7
    for ax in (0, 1):
        lo = [slice(None)] * 3
        hi = [slice(None)] * 3
        lo[ax] = slice(None, -1)
        hi[ax] = slice(1, None)
        z = y.copy()
        z[tuple(hi)] |= y[tuple(lo)]
        z[tuple(lo)] |= y[tuple(hi)]
        y = z
    y &= ~_pack(evaluated)
    tail = shape[2] % 8
    if tail:  # padding bits past the last point
        y[..., -1] &= np.uint8((0xFF << (8 - tail)) & 0xFF)
    nzb = np.flatnonzero(y)
    if len(nzb) == 0:
        return np.empty(0, dtype=np.int64)
    bits = np.unpackbits(y.reshape(-1)[nzb][:, None], axis=1)
    b_idx, bit = np.nonzero(bits)
    byte = nzb[b_idx]
    w = y.shape[2]
    row, col = byte // w, byte % w
    return row * shape[2] + col * 8 + bit


def narrow_band_field(
    fn: FieldFn,
    grid: GridSpec,
    iso: float,
    lipschitz: float = 1.0,
    coarse_stride: int = 16,
    margin: float = 1e-6,
    chunk: int = _FN_CHUNK,
    region: GridRegion | None = None,
    retries: int = 0,
    mask: np.ndarray | None = None,
) -> NarrowBandResult:
    """``fn`` on the grid, exact wherever marching cubes at ``iso`` looks (module docstring).

    Args:
        fn: distance field, ``(N, 3)`` float32 tensor -> ``(N,)`` float32 tensor.
        grid: the grid (the same one :func:`dense_field` would scan).
        iso: distance threshold (metres); inside is ``f < iso`` (:func:`mc_inside`).
        lipschitz: ``L`` in ``f(q) >= f(p) - L |q - p|``. Exact analytic distance fields have
            ``L = 1``; the learned garment fields need about 0.5 on their grids (DESIGN.md).
            Smaller prunes more; too small can miss thin features the closure cannot reach.
        coarse_stride: stride ``S`` of the first lattice, a power of two (reduced to fit small
            grids).
        margin: extra distance a bound must clear above the threshold (guards the float32
            rounding of ``fn``), metres. Bounds are kept in float32; a further
            ``1e-6 * max|f|`` covers their rounding.
        chunk: most points per ``fn`` call.
        region: evaluate only this index sub-box of the grid (a :data:`GridRegion`); every
            point outside it holds the outside value.
        retries: when a pass finds bound violations (``lipschitz`` does not bound ``fn``:
            a point certified outside may be inside), start again with ``lipschitz``
            doubled, at most this many times. The last pass is returned; it warns only if
            it still violates. A learned field's bound is measured, not proven, so the
            photo pipeline passes 2: a rare excess costs a second pass instead of
            possibly a different mesh.
        mask: ``(R, R, R)`` bool, the grid points where the garment can be (a cloth
            model's knowledge, like ``region`` but of any shape); no point outside it is
            evaluated, and every one holds the outside value. Combined with ``region``.

    Returns:
        :class:`NarrowBandResult`; marching cubes on ``.volume`` equals marching cubes on
        :func:`dense_field`'s volume (restricted by :func:`region_field` when a region or
        a mask is given).
    """
    t_start = time.perf_counter()
    if isinstance(retries, bool) or not isinstance(retries, int | np.integer) or retries < 0:
        raise ValueError(f"retries: expected an int >= 0, got {retries!r}")
    if not isinstance(grid, GridSpec):
        raise ValueError(f"grid: expected a GridSpec, got {type(grid).__name__}")
    iso = float(iso)
    if not math.isfinite(iso):
        raise ValueError(f"iso: expected a finite float, got {iso!r}")
    lip = float(lipschitz)
    if not (math.isfinite(lip) and lip > 0):
        raise ValueError(f"lipschitz: expected a finite float > 0, got {lipschitz!r}")
    margin = float(margin)
    if not (math.isfinite(margin) and margin >= 0):
        raise ValueError(f"margin: expected a finite float >= 0, got {margin!r}")
    cs = coarse_stride
    if isinstance(cs, bool) or not isinstance(cs, int | np.integer) or cs < 1 or cs & (cs - 1):
        raise ValueError(f"coarse_stride: expected a power of two >= 1, got {coarse_stride!r}")
    chunk = _check_chunk(chunk)
    if region is not None:
        region = check_region(region, grid)
    counts = None
    if mask is not None:
        mask = check_mask(mask, grid)
        counts = _MaskCounts(mask)
    seconds_fn = 0.0
    for attempt in range(1, int(retries) + 2):
        last = attempt == retries + 1
        nb = _narrow_band_pass(fn, grid, iso, lip, int(cs), margin, chunk, region, mask,
                               counts, warn=last)
        seconds_fn += nb.seconds_fn
        if nb.bound_violations == 0 or last:
            break
        logger.info("narrow band: %d bound violations at lipschitz=%.3g; starting again "
                    "with %.3g", nb.bound_violations, nb.lipschitz, 2 * nb.lipschitz)
        lip = 2 * nb.lipschitz
    return replace(nb, seconds_total=time.perf_counter() - t_start, seconds_fn=seconds_fn,
                   attempts=attempt)


def _narrow_band_pass(
    fn: FieldFn,
    grid: GridSpec,
    iso: float,
    lipschitz: float,
    coarse_stride: int,
    margin: float,
    chunk: int,
    region: GridRegion | None,
    mask: np.ndarray | None,
    counts: _MaskCounts | None,
    warn: bool,
) -> NarrowBandResult:
    """One pass of :func:`narrow_band_field` at one Lipschitz bound (arguments checked by
    it; ``counts`` counts ``mask``)."""
    t_start = time.perf_counter()
    lip = lipschitz
    restricted = region is not None or mask is not None

    r = grid.resolution
    h = grid.spacing
    stride = 1
    while stride * 2 <= min(coarse_stride, r - 1):
        stride *= 2
    extent = stride * -(-(r - 1) // stride)  # the lattice spans indices 0..extent >= r - 1
    n_lat = extent + 1
    fill = outside_value(iso)
    ev = _Evaluator(fn, grid, n_lat, fill, chunk, region, mask)
    levels: list[LevelStats] = []
    violations = 0

    def threshold() -> np.float32:
        # certified outside iff float32 lower bound >= this (covers rounding of the bounds)
        return _f32_up(fill + margin + 1e-6 * ev.vmax)

    # ---- coarse lattice: every point
    ax = np.arange(0, extent + 1, stride, dtype=np.int64)
    n_ax = len(ax)
    lat = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), axis=0).reshape(3, -1)
    lat_vals = ev.evaluate(ev.key(lat)).reshape(n_ax, n_ax, n_ax)
    if restricted:  # lattice points outside the region or mask: no bound at all
        lat_vals[np.isnan(lat_vals)] = -np.inf
    levels.append(LevelStats(stride, lat.shape[1], lat.shape[1], 1))
    c = np.arange(n_ax - 1)
    org = np.stack(np.meshgrid(c, c, c, indexing="ij"), axis=0).reshape(3, -1)
    corners = np.stack(
        [lat_vals[org[0] + a, org[1] + b, org[2] + cc]
         for a in (0, 1) for b in (0, 1) for cc in (0, 1)]
    )
    org = org * stride
    if stride > 1:
        keep = _octant_keep(corners, _far_table(stride, h, lip), threshold())
        keep &= (org < r - 1).all(axis=0) & _meets_region(org, stride, region, counts)
        org, corners = np.compress(keep, org, axis=1), np.compress(keep, corners, axis=1)

    # ---- refinement, stride s = S/2 .. 1
    n2 = n_lat * n_lat
    slot_key = ((_LOCAL[0] * n_lat + _LOCAL[1]) * n_lat + _LOCAL[2]).astype(ev.key_dtype)
    s = stride // 2
    while s >= 1:
        nc = org.shape[1]
        calls0, count0 = ev.calls, ev.count
        if nc:
            block = np.empty((27, nc), dtype=np.float32)
            block[_CORNER_SLOTS] = corners
            okey = (org[0] * n2 + org[1] * n_lat + org[2]).astype(ev.key_dtype)
            batches = _fast_batches(block.reshape(3, 3, 3, nc), h, lip, s)
            for targets, compute in batches:
                bound = compute()
                thr = threshold()
                flat = np.flatnonzero(bound < thr)
                if len(flat) == 0:
                    continue
                tcol, cells = np.divmod(flat, nc)
                key = okey[cells] + (s * slot_key[targets])[tcol]
                if len(targets) == 1:  # the centre: one per block, no duplicates
                    v = ev.evaluate(key, grid_only=s == 1)
                else:
                    ukey = key[ev.first(key)]
                    ev.store[ukey] = ev.evaluate(ukey, grid_only=s == 1)
                    v = ev.store[key]
                b = bound.reshape(-1)[flat]
                pos = flat + ((targets - np.arange(len(targets))) * nc)[tcol]
                if s == 1 or restricted:  # skipped points keep their bound
                    got = ~np.isnan(v)
                    if not got.all():
                        pos, b, v = pos[got], b[got], v[got]
                violations += int(np.count_nonzero(v < b - (2e-6 * ev.vmax + 1e-9)))
                block.reshape(-1)[pos] = v
        levels.append(LevelStats(s, nc, ev.count - count0, ev.calls - calls0))
        if s > 1 and nc:
            corners, org = _children(block, org, s, h, lip, threshold(), r, region, counts)
        s //= 2

    # ---- closure: 3x3x3 neighbourhood of every inside point, until no new inside points
    rounds = 0
    count0, calls0 = ev.count, ev.calls
    frontier = ev.inside.reshape(grid.shape)
    evaluated = ev.evaluated.reshape(grid.shape)
    outside = None if region is None else ~region_mask(grid, region)
    if mask is not None:
        outside = ~mask if outside is None else outside | ~mask
    while True:
        idx = _closure_targets(frontier, evaluated if outside is None else evaluated | outside)
        if len(idx) == 0:
            break
        rounds += 1
        ijk = np.stack(np.unravel_index(idx, grid.shape)).astype(np.int64)
        vals = ev.evaluate(ev.key(ijk))
        new_in = vals < np.float32(fill)
        if not new_in.any():
            break
        logger.debug("narrow band: closure round %d found %d more inside points", rounds,
                     int(new_in.sum()))
        violations += int(new_in.sum())
        frontier = np.zeros(grid.shape, dtype=bool)
        frontier.reshape(-1)[idx[new_in]] = True
    levels.append(LevelStats(0, rounds, ev.count - count0, ev.calls - calls0))
    if violations and warn:
        logger.warning(
            "narrow band: %d points fell below their Lipschitz bound (lipschitz=%.3g is too "
            "small for this field; the closure ran %d rounds); raise it for an exact result",
            violations, lip, rounds,
        )
    total = time.perf_counter() - t_start
    return NarrowBandResult(
        volume=ev.volume.reshape(grid.shape),
        evaluated_mask=evaluated,
        evaluated=ev.count,
        fraction=ev.count / grid.num_points,
        outside_value=fill,
        levels=tuple(levels),
        closure_rounds=rounds,
        bound_violations=violations,
        seconds_total=total,
        seconds_fn=ev.seconds_fn,
        fn_calls=ev.calls,
        region=region,
        lipschitz=lip,
    )
