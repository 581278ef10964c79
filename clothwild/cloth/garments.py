"""Procedural garments on the canonical body: clothwild's own cloth training data.

The cloth generative model of the paper (Sec. 3) is SMPLicit, trained on registered 3D
garments we may not redistribute. clothwild trains its own decoders (the cloth-model
issue) on garments built here around the canonical body of any phenotype, so that
garments follow body shape and gender. Every garment is a clean open surface mesh
(:class:`GarmentMesh`) together with its parameter vector; its exact truncated unsigned
distance (:meth:`GarmentMesh.distance`) is what a decoder learns.

Two constructions, both in the garment's canonical pose (arms along ``+-x``):

* **body offsets** (upper cloth, the coat's top, pants, shoes): the body's surface
  triangles pushed out along the vertex normals, and clipped exactly along a coverage
  function ``s(v)`` (metres; covered where ``s >= 0``) so that hems, sleeve ends and
  necklines fall where the parameters say, not on the body mesh's edges;
* **hanging tubes** (skirts, the coat's lower part): a surface of revolution-like tube
  hanging from the waist, at each height as wide as the widest body section above it
  (cloth does not go back in between the legs) plus ease and flare. A skirt is thus a
  surface hanging from the waist, not an offset of the legs, and can be volumed.

Every parameter is in ``[0, 1]`` (:data:`GARMENT_PARAMETERS` says what each means); the
lengths are fractions of a body segment so that the semantic controls of the cloth
model can be checked in body units (:func:`garment_extent`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from clothwild.body.model import BodyModel, CanonicalBody
from clothwild.names import BODY_PARTS, Garment, check_garment

__all__ = [
    "GARMENT_PARAMETERS",
    "GarmentMesh",
    "Landmarks",
    "clip_mesh",
    "default_params",
    "garment_extent",
    "garment_library_box",
    "make_garment",
    "param_vector",
    "sample_params",
]

#: Parameters of each garment type, all in [0, 1], with what 0 and 1 mean.
GARMENT_PARAMETERS: dict[Garment, dict[str, str]] = {
    "uppercloth": {
        "sleeve_length": "0 sleeveless (cut at the shoulder joint) .. 1 to the wrist",
        "hem": "0 above the navel .. 1 at the hips",
        "neckline": "0 crew neck .. 1 deep V",
        "looseness": "0 tight (8 mm off the skin) .. 1 loose (30 mm)",
    },
    "coat": {
        "sleeve_length": "0 sleeveless .. 1 to the wrist",
        "length": "0 at the hips .. 1 at the knees",
        "looseness": "0 fitted (15 mm off the skin) .. 1 loose (40 mm)",
        "opening": "0 closed front .. 1 open front (14 cm gap)",
    },
    "pants": {
        "length": "0 short shorts (20% of hip-to-ankle) .. 1 at the ankle (95%)",
        "looseness": "0 tight (6 mm off the skin) .. 1 loose (26 mm)",
        "flare": "0 straight .. 1 flared (8 cm extra at the ankle)",
    },
    "skirts": {
        "length": "0 mini (20% of hip-to-ankle) .. 1 at the ankle (95%)",
        "flare": "0 tight .. 1 volumed (50 cm wider per metre of drop)",
    },
    "shoes": {
        "height": "0 low shoe (below the ankle) .. 1 ankle boot (12 cm above it)",
        "toe_volume": "0 slim toe .. 1 bulky toe (12 mm extra)",
    },
}

#: Ranges sampled by :func:`sample_params` (the training distribution); coats have
#: long sleeves more often than not.
_SAMPLE_RANGES: dict[Garment, dict[str, tuple[float, float]]] = {
    "uppercloth": {"sleeve_length": (0, 1), "hem": (0, 1), "neckline": (0, 1),
                   "looseness": (0, 1)},
    "coat": {"sleeve_length": (0.4, 1), "length": (0, 1), "looseness": (0, 1),
             "opening": (0, 1)},
    "pants": {"length": (0, 1), "looseness": (0, 1), "flare": (0, 1)},
    "skirts": {"length": (0, 1), "flare": (0, 1)},
    "shoes": {"height": (0, 1), "toe_volume": (0, 1)},
}

#: Hem of pants and skirts as a fraction of the hip-to-ankle drop: ``lo + (hi-lo)*length``.
LEG_LENGTH_RANGE = (0.2, 0.95)


def param_vector(garment: str, values: Mapping[str, float] | None = None) -> np.ndarray:
    """``(P,)`` float64 parameter vector of a garment, defaults for the missing names.

    Raises:
        ValueError: on an unknown name or a value outside ``[0, 1]``.
    """
    g = check_garment(garment)
    names = tuple(GARMENT_PARAMETERS[g])
    values = dict(values or {})
    unknown = sorted(set(values) - set(names))
    if unknown:
        raise ValueError(f"unknown {g} parameter(s) {unknown}; expected {list(names)}")
    out = default_params(g)
    for i, n in enumerate(names):
        if n in values:
            v = float(values[n])
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{g} parameter {n}={v} is outside [0, 1]")
            out[i] = v
    return out


def default_params(garment: str) -> np.ndarray:
    """The middle of every parameter's range (``(P,)`` float64)."""
    g = check_garment(garment)
    return np.array([(lo + hi) / 2 for lo, hi in _SAMPLE_RANGES[g].values()])


def sample_params(garment: str, rng: np.random.Generator,
                  ranges: Mapping[str, tuple[float, float]] | None = None) -> np.ndarray:
    """Parameters drawn uniformly from the training ranges (``(P,)`` float64).

    ``ranges`` overrides the range of some parameters (``name -> (lo, hi)`` within
    ``[0, 1]``), e.g. the short sleeves of the coat decoder's extension stage
    (:class:`clothwild.cloth.train.ExtensionConfig`); ``ValueError`` on an unknown name
    or a range outside ``[0, 1]``.
    """
    g = check_garment(garment)
    table = dict(_SAMPLE_RANGES[g])
    for name, (lo, hi) in (ranges or {}).items():
        if name not in table:
            raise ValueError(f"unknown {g} parameter {name!r}; expected one of {list(table)}")
        if not 0.0 <= lo <= hi <= 1.0:
            raise ValueError(f"{g} range {name}=({lo}, {hi}) is not within [0, 1]")
        table[name] = (float(lo), float(hi))
    lo, hi = np.array(list(table.values()), dtype=np.float64).T
    return lo + rng.random(len(lo)) * (hi - lo)


@dataclass(frozen=True)
class Landmarks:
    """Body heights and widths the garments are laid out by (canonical pose, metres)."""

    joints: dict[str, np.ndarray]

    @classmethod
    def of(cls, body: CanonicalBody) -> Landmarks:
        return cls({k: v.detach().double().cpu().numpy() for k, v in body.named_joints.items()})

    def __getitem__(self, name: str) -> np.ndarray:
        return self.joints[name]

    @property
    def shoulder_x(self) -> float:
        return float(abs(self.joints["left_shoulder"][0]))

    @property
    def wrist_x(self) -> float:
        return float(abs(self.joints["left_wrist"][0]))

    @property
    def hip_y(self) -> float:
        return float(self.joints["left_hip"][1])

    @property
    def ankle_y(self) -> float:
        return float(self.joints["left_ankle"][1])

    def leg_hem_y(self, length: float) -> float:
        """Height of a pants/skirt hem for a ``length`` parameter."""
        lo, hi = LEG_LENGTH_RANGE
        return self.hip_y - (lo + (hi - lo) * length) * (self.hip_y - self.ankle_y)

    def sleeve_x(self, sleeve_length: float) -> float:
        """``|x|`` of a sleeve end for a ``sleeve_length`` parameter."""
        return self.shoulder_x + sleeve_length * (self.wrist_x - self.shoulder_x)


@dataclass
class GarmentMesh:
    """One procedural garment around one canonical body.

    Attributes:
        garment: garment type.
        params: ``(P,)`` parameters in ``[0, 1]`` (order of :data:`GARMENT_PARAMETERS`).
        verts: ``(V, 3)`` float64 vertices in the canonical frame (metres).
        faces: ``(F, 3)`` int64 triangles.
        body_vertex: ``(V,)`` int64 body vertex each garment vertex belongs to.
    """

    garment: Garment
    params: np.ndarray
    verts: np.ndarray
    faces: np.ndarray
    body_vertex: np.ndarray

    @cached_property
    def _distance(self):
        from clothwild.ops.mesh_distance import MeshDistance

        return MeshDistance(self.verts, self.faces)

    def distance(self, points: np.ndarray, d_max: float | None = None) -> np.ndarray:
        """Exact unsigned distance ``(N,)`` to the surface, truncated at ``d_max``
        (default: the garment's saturation distance, 0.1 m; shoes 0.01 m)."""
        from clothwild.cloth.config import garment_config

        d_max = garment_config(self.garment).d_max if d_max is None else d_max
        return self._distance(np.asarray(points, dtype=np.float64), max_distance=d_max)

    @property
    def area(self) -> float:
        tri = self.verts[self.faces]
        return float(0.5 * np.linalg.norm(
            np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())

    def covered_body_vertices(self, num_body_verts: int) -> np.ndarray:
        """``(V_body,)`` bool: body vertices some garment vertex belongs to."""
        out = np.zeros(num_body_verts, dtype=bool)
        out[self.body_vertex] = True
        return out


# ----------------------------------------------------------------------------- geometry


def vertex_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals ``(V, 3)`` (zero for unused vertices)."""
    tri = verts[faces]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    vn = np.zeros_like(verts)
    for k in range(3):
        np.add.at(vn, faces[:, k], fn)
    n = np.linalg.norm(vn, axis=1, keepdims=True)
    return np.where(n > 1e-12, vn / np.maximum(n, 1e-12), 0.0)


def clip_mesh(
    verts: np.ndarray, faces: np.ndarray, s: np.ndarray, source: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Keep the part of a triangle mesh where a per-vertex scalar ``s >= 0``.

    ``s`` is interpolated linearly along edges; triangles that straddle ``s = 0`` are cut
    there (one or two new triangles each, cut vertices shared between neighbours), so
    the boundary follows the zero line of ``s`` exactly rather than the mesh's edges.

    Args:
        verts: ``(V, 3)``.
        faces: ``(F, 3)``.
        s: ``(V,)`` coverage values.
        source: ``(V,)`` int labels carried to the output (a cut vertex takes the label
            of the edge end with the larger ``s``); default ``arange(V)``.

    Returns:
        ``(verts (V', 3), faces (F', 3), source (V',))`` with unused vertices dropped.
    """
    verts = np.asarray(verts, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    s = np.asarray(s, dtype=np.float64)
    source = np.arange(len(verts)) if source is None else np.asarray(source)
    inside = s[faces] >= 0
    n_in = inside.sum(1)
    keep = faces[n_in == 3]
    cut = faces[(n_in == 1) | (n_in == 2)]
    cut_in = inside[(n_in == 1) | (n_in == 2)]
    # Edge cut points, one per undirected straddling edge.
    edge_ids: dict[tuple[int, int], int] = {}
    new_pts: list[np.ndarray] = []
    new_src: list[int] = []

    def edge_point(a: int, b: int) -> int:
        key = (a, b) if a < b else (b, a)
        if key not in edge_ids:
            t = s[a] / (s[a] - s[b])
            edge_ids[key] = len(verts) + len(new_pts)
            new_pts.append(verts[a] + t * (verts[b] - verts[a]))
            new_src.append(int(source[a] if s[a] >= s[b] else source[b]))
        return edge_ids[key]

    out = [keep]
    extra: list[tuple[int, int, int]] = []
    for f, m in zip(cut.tolist(), cut_in.tolist(), strict=True):
        # Rotate so the lone vertex (the inside one if one, the outside one if two) is first.
        lone = m.index(True) if sum(m) == 1 else m.index(False)
        a, b, c = f[lone], f[(lone + 1) % 3], f[(lone + 2) % 3]
        ab, ac = edge_point(a, b), edge_point(a, c)
        if sum(m) == 1:
            extra.append((a, ab, ac))
        else:
            extra.append((ab, b, c))
            extra.append((ab, c, ac))
    if extra:
        out.append(np.asarray(extra, dtype=np.int64))
    all_v = np.concatenate([verts, np.asarray(new_pts).reshape(-1, 3)])
    all_src = np.concatenate([source, np.asarray(new_src, dtype=source.dtype)])
    all_f = np.concatenate(out) if out else np.zeros((0, 3), np.int64)
    used = np.unique(all_f)
    remap = np.full(len(all_v), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return all_v[used], remap[all_f], all_src[used]


def _drop_small_components(verts: np.ndarray, faces: np.ndarray, src: np.ndarray,
                           min_fraction: float = 0.02):
    """Remove connected pieces with fewer than ``min_fraction`` of the faces."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    if len(faces) == 0:
        return verts, faces, src
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(len(verts),) * 2)
    _, lab = connected_components(g, directed=False)
    face_lab = lab[faces[:, 0]]
    counts = np.bincount(face_lab)
    keep = counts[face_lab] >= min_fraction * len(faces)
    faces = faces[keep]
    used = np.unique(faces)
    remap = np.full(len(verts), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return verts[used], remap[faces], src[used]


@dataclass
class _Body:
    """The canonical body's surface, precomputed once per garment."""

    verts: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    parts: np.ndarray
    surface: np.ndarray
    lm: Landmarks

    @classmethod
    def of(cls, model: BodyModel, body: CanonicalBody) -> _Body:
        v = body.verts.detach().double().cpu().numpy()
        surf = np.asarray(body.surface_mask, dtype=bool)
        faces = np.asarray(model.faces, dtype=np.int64)
        faces = faces[surf[faces].all(1)]
        return cls(v, faces, vertex_normals(v, faces), np.asarray(model.part_labels),
                   surf, Landmarks.of(body))

    def part(self, *names: str) -> np.ndarray:
        return np.isin(self.parts, [BODY_PARTS.index(n) for n in names]) & self.surface


def _offset_garment(body: _Body, s: np.ndarray, offset: np.ndarray):
    """Body triangles pushed out by ``offset`` (per vertex) and clipped at ``s >= 0``."""
    pushed = body.verts + body.normals * offset[:, None]
    # Clip only the triangles near the covered region (cheap on a 27k-face body).
    near = (s[body.faces] >= 0).any(1)
    v, f, src = clip_mesh(pushed, body.faces[near], s)
    return _drop_small_components(v, f, src)


_NEG = -1.0  # coverage of vertices a garment never covers


def _neckline_y(body: _Body, depth: float) -> np.ndarray:
    """Per vertex: the height above which the neckline leaves the body uncovered."""
    lm, v = body.lm, body.verts
    neck = lm["neck"]
    front = (v[:, 2] > lm["spine3"][2]) * np.clip(1 - np.abs(v[:, 0] - neck[0]) / 0.09, 0, 1)
    return neck[1] - 0.03 - depth * 0.14 * front


def _upper_coverage(body: _Body, sleeve: float, hem_y: float, neck_depth: float,
                    gap: float = 0.0) -> np.ndarray:
    """Coverage of a top from ``hem_y`` to the neckline, sleeves to ``sleeve``."""
    v, lm = body.verts, body.lm
    ax = np.abs(v[:, 0])
    arm = body.part("upper_arm", "lower_arm", "hand")
    trunk = body.part("torso", "upper_leg")
    s = np.full(len(v), _NEG)
    s[trunk] = (v[trunk, 1] - hem_y)
    s[arm] = lm.sleeve_x(sleeve) - ax[arm]
    s = np.minimum(s, _neckline_y(body, neck_depth) - v[:, 1])
    if gap > 0:  # an open front: a vertical strip at the front centre stays uncovered
        front = v[:, 2] > lm["spine3"][2]
        s = np.where(front & trunk, np.minimum(s, np.abs(v[:, 0]) - gap / 2), s)
    return s


def _hanging_tube(body: _Body, y_top: float, y_bot: float, ease: float, flare: float,
                  gap: float = 0.0, n_theta: int = 72, dy: float = 0.012):
    """A tube hanging from ``y_top`` to ``y_bot`` around the torso and legs.

    At each height its radius (about the pelvis axis, per angle) is the widest body
    section at or above that height plus ``ease``, plus ``flare`` metres per metre of
    drop. ``gap`` (metres of arc at the front) leaves the front open.
    """
    lm, v = body.lm, body.verts
    cx, cz = float(lm["pelvis"][0]), float(lm["pelvis"][2])
    pts = v[body.part("torso", "upper_leg", "lower_leg", "foot")]
    n_rows = max(2, int(np.ceil((y_top - y_bot) / dy)) + 1)
    ys = np.linspace(y_top, y_bot, n_rows)
    theta = (np.arange(n_theta) + 0.5) * (2 * np.pi / n_theta)
    ang = np.arctan2(pts[:, 2] - cz, pts[:, 0] - cx) % (2 * np.pi)
    rad = np.hypot(pts[:, 0] - cx, pts[:, 2] - cz)
    tbin = np.minimum((ang / (2 * np.pi) * n_theta).astype(int), n_theta - 1)
    r = np.zeros((n_rows, n_theta))
    for i, y in enumerate(ys):
        sel = np.abs(pts[:, 1] - y) < 0.02
        row = np.zeros(n_theta)
        np.maximum.at(row, tbin[sel], rad[sel])
        if (row > 0).any():  # fill empty angle bins from their neighbours (circularly)
            ok = np.nonzero(row > 0)[0]
            row = np.interp(np.arange(n_theta), ok, row[ok], period=n_theta)
        r[i] = row
    r = np.maximum.accumulate(r, axis=0)  # hanging: never narrower than above
    kernel = np.array([1, 2, 3, 2, 1], dtype=np.float64) / 9
    r = np.stack([np.convolve(np.r_[row[-2:], row, row[:2]], kernel, "valid") for row in r])
    r = r + ease + flare * (y_top - ys)[:, None]
    verts = np.stack([cx + r * np.cos(theta), np.broadcast_to(ys[:, None], r.shape),
                      cz + r * np.sin(theta)], -1).reshape(-1, 3)
    cols = np.arange(n_theta)
    if gap > 0:  # drop the columns whose quads fall in the front gap (+z is theta = pi/2)
        r_front = r[0, n_theta // 4]
        half = gap / 2 / max(r_front, 1e-3)
        mid = theta + np.pi / n_theta
        cols = cols[np.abs(((mid - np.pi / 2 + np.pi) % (2 * np.pi)) - np.pi) > half]
    i = np.arange(n_rows - 1)[:, None]
    j = cols[None, :]
    a = i * n_theta + j
    b = i * n_theta + (j + 1) % n_theta
    c, d = a + n_theta, b + n_theta
    faces = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3),
                            np.stack([b, c, d], -1).reshape(-1, 3)])
    used = np.unique(faces)
    remap = np.full(len(verts), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return verts[used], remap[faces]


def _nearest_body_vertex(body: _Body, pts: np.ndarray) -> np.ndarray:
    from scipy.spatial import cKDTree

    idx = np.nonzero(body.surface)[0]
    _, j = cKDTree(body.verts[idx]).query(pts, workers=-1)
    return idx[j]


def _merge(*pieces: tuple[np.ndarray, np.ndarray, np.ndarray]):
    vs, fs, ss, n = [], [], [], 0
    for v, f, s in pieces:
        vs.append(v)
        fs.append(f + n)
        ss.append(s)
        n += len(v)
    return np.concatenate(vs), np.concatenate(fs), np.concatenate(ss)


# ----------------------------------------------------------------------------- garments


def make_garment(
    model: BodyModel, body: CanonicalBody, garment: str,
    params: np.ndarray | Mapping[str, float] | None = None,
) -> GarmentMesh:
    """Build one garment on a canonical body.

    Args:
        model: the body model (faces, part labels, surface mask).
        body: the shaped body in the garment's canonical pose
            (:func:`clothwild.cloth.config.garment_config`'s ``canonical_pose``).
        garment: garment type.
        params: ``(P,)`` vector or a mapping by name (missing names: defaults).

    Returns:
        The :class:`GarmentMesh`.
    """
    g = check_garment(garment)
    if params is None or isinstance(params, Mapping):
        p = param_vector(g, params)
    else:
        p = np.asarray(params, dtype=np.float64).reshape(-1)
        if p.shape != (len(GARMENT_PARAMETERS[g]),) or not np.all((p >= 0) & (p <= 1)):
            raise ValueError(f"{g} parameters must be {len(GARMENT_PARAMETERS[g])} values "
                             f"in [0, 1] ({', '.join(GARMENT_PARAMETERS[g])}); got {p}")
    b = _Body.of(model, body)
    lm, v = b.lm, b.verts
    if g == "uppercloth":
        sleeve, hem, neckline, loose = p
        y_hi = lm["spine1"][1] + 0.5 * (lm["spine2"][1] - lm["spine1"][1])
        hem_y = y_hi + hem * (lm.hip_y - 0.01 - y_hi)
        s = _upper_coverage(b, sleeve, hem_y, neckline)
        off = np.full(len(v), 0.008 + 0.022 * loose)
        verts, faces, src = _offset_garment(b, s, off)
    elif g == "coat":
        sleeve, length, loose, opening = p
        gap = 0.14 * opening
        ease = 0.015 + 0.025 * loose
        join_y = float(lm["spine1"][1])
        hem_y = (lm.hip_y - 0.05) + length * ((lm["left_knee"][1] - 0.03) - (lm.hip_y - 0.05))
        s = _upper_coverage(b, sleeve, join_y, 0.35, gap)
        top = _offset_garment(b, s, np.full(len(v), ease))
        tv, tf = _hanging_tube(b, join_y, hem_y, ease, 0.12 * loose, gap)
        verts, faces, src = _merge(top, (tv, tf, _nearest_body_vertex(b, tv)))
    elif g == "pants":
        length, loose, flare = p
        waist_y = lm["pelvis"][1] + 0.06
        hem_y = lm.leg_hem_y(length)
        knee_y, ank_y = lm["left_knee"][1], lm.ankle_y
        part = b.part("torso", "upper_leg", "lower_leg", "foot")
        s = np.where(part, np.minimum(waist_y - v[:, 1], v[:, 1] - hem_y), _NEG)
        below_knee = np.clip((knee_y - v[:, 1]) / (knee_y - ank_y), 0, 1)
        off = 0.006 + 0.02 * loose + 0.08 * flare * below_knee
        verts, faces, src = _offset_garment(b, s, off)
    elif g == "skirts":
        length, flare = p
        waist_y = lm["pelvis"][1] + 0.05
        tv, tf = _hanging_tube(b, waist_y, lm.leg_hem_y(length), 0.008, 0.5 * flare)
        verts, faces, src = tv, tf, _nearest_body_vertex(b, tv)
    else:  # shoes: the left one; the right one is its mirror (REFERENCE.md §3)
        height, toe = p
        ank, tip = lm["left_ankle"], lm["left_foot"]
        top_y = ank[1] - 0.02 + 0.14 * height
        part = b.part("foot", "lower_leg") & (v[:, 0] > 0)
        s = np.where(part, top_y - v[:, 1], _NEG)
        fwd = np.clip((v[:, 2] - ank[2]) / max(tip[2] - ank[2], 1e-3), 0, 1.5)
        off = 0.003 + 0.012 * toe * fwd
        verts, faces, src = _offset_garment(b, s, off)
    if len(faces) == 0:
        raise ValueError(f"{g} with parameters {p} covers nothing on this body")
    return GarmentMesh(g, p, verts, faces, np.asarray(src, dtype=np.int64))


def garment_library_box(garment: str, body: CanonicalBody) -> tuple[np.ndarray, np.ndarray]:
    """The release's box (:func:`clothwild.cloth.config.garment_box`) grown to hold every
    garment this library can make (a deliberate deviation for clothwild's own model).

    The release's coat box ends at mid thigh and its skirt box is 1.06 m wide and 2 body
    depths deep; our coats reach the knee and our volumed skirts flare to a 0.6 m radius.
    Coats: the box's floor goes down to 10 cm below the knee and it reaches at least
    0.34 m in front of and behind the pelvis (the flared hem of a loose long coat); skirts:
    at least 0.72 m either side of the pelvis in x and z. Other types keep the release's.
    """
    from clothwild.cloth.config import garment_box

    g = check_garment(garment)
    lo, hi = garment_box(g, body)
    lm = Landmarks.of(body)
    c = lm["pelvis"]
    if g == "coat":
        lo[1] = min(lo[1], float(lm["left_knee"][1]) - 0.10)
        lo[2] = min(lo[2], float(c[2]) - 0.34)
        hi[2] = max(hi[2], float(c[2]) + 0.34)
    elif g == "skirts":
        for axis in (0, 2):
            lo[axis] = min(lo[axis], float(c[axis]) - 0.72)
            hi[axis] = max(hi[axis], float(c[axis]) + 0.72)
    return lo, hi


def garment_extent(garment: str, verts: np.ndarray, body: CanonicalBody) -> float:
    """The length parameter a garment mesh realises, measured in body units.

    Upper cloth and coat: the sleeve length (``|x|`` reach past the shoulder joint as a
    fraction of shoulder-to-wrist); pants and skirts: the hem's drop below the hip joint
    mapped back through :data:`LEG_LENGTH_RANGE`; shoes: the top's height parameter.
    Used to check the semantic controls against the requested value.

    Args:
        garment: garment type.
        verts: ``(V, 3)`` mesh vertices in the canonical frame (true or decoded mesh).
        body: the canonical body it was made on.
    """
    g = check_garment(garment)
    lm = Landmarks.of(body)
    verts = np.asarray(verts, dtype=np.float64)
    if len(verts) == 0:
        return float("nan")
    if g in ("uppercloth", "coat"):
        # Arm-height vertices only (the torso's sides do not count as sleeve).
        arm_y = float(lm["left_shoulder"][1])
        near_arm = np.abs(verts[:, 1] - arm_y) < 0.12
        reach = np.abs(verts[near_arm, 0]).max() if near_arm.any() else lm.shoulder_x
        return float((reach - lm.shoulder_x) / (lm.wrist_x - lm.shoulder_x))
    if g in ("pants", "skirts"):
        lo, hi = LEG_LENGTH_RANGE
        q = (lm.hip_y - verts[:, 1].min()) / (lm.hip_y - lm.ankle_y)
        return float((q - lo) / (hi - lo))
    top = verts[:, 1].max()
    return float((top - (lm.ankle_y - 0.02)) / 0.14)
