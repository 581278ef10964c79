"""Small fake stand-ins for the licensed model files users bring, in the official layout.

Nothing here comes from a licensed file: the arrays are random but plausible (a 24-joint
skeleton with SMPL's kinematic tree, vertices scattered around the joints), written with
the official key names and the same pickle structure as the originals, so loaders can be
tested without the real assets.

* :func:`write_fake_smpl_pkl` -- an ``SMPL_*.pkl`` as the classic files are: a
  protocol-2 pickle of a dict whose values are chumpy ``Ch`` objects (the stream names
  ``chumpy.ch.Ch``), a ``scipy.sparse.csc.csc_matrix`` and numpy arrays whose raw data are
  strings (as Python 2 wrote them). ``chumpy=False`` writes a plain-numpy file instead.
* :func:`write_pickle_with_code` -- an SMPL-like pickle that carries a code-running
  global, for testing that loaders refuse it.
* :func:`rig_gender_head` -- a ClothNet whose gender on one crop and averaged over
  several views disagree (the test of :mod:`clothwild.net.tta`).
"""

from __future__ import annotations

import contextlib
import os
import pickle
import subprocess
import sys
import types
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp

try:  # numpy >= 2
    from numpy._core.multiarray import _reconstruct
except ImportError:  # pragma: no cover - numpy 1.x
    from numpy.core.multiarray import _reconstruct  # type: ignore[no-redef]

__all__ = [
    "FAKE_SMPL_JOINTS",
    "SMPL_KINTREE_PARENTS",
    "fake_ch",
    "fake_csc",
    "fake_reshape",
    "fake_smpl_arrays",
    "write_fake_smpl_pkl",
    "write_pickle_with_code",
]

#: SMPL's kinematic tree (parent per joint, -1 for the pelvis).
SMPL_KINTREE_PARENTS: tuple[int, ...] = (
    -1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21,
)

#: Rough rest joint positions of an adult in SMPL's frame (metres, +x left, +y up).
FAKE_SMPL_JOINTS: np.ndarray = np.array([
    [0.00, -0.22, 0.03],   # pelvis
    [0.07, -0.31, 0.02],   # left_hip
    [-0.07, -0.31, 0.02],  # right_hip
    [0.00, -0.10, 0.01],   # spine1
    [0.10, -0.67, 0.01],   # left_knee
    [-0.10, -0.67, 0.01],  # right_knee
    [0.00, 0.03, 0.03],    # spine2
    [0.09, -1.09, -0.03],  # left_ankle
    [-0.09, -1.09, -0.03],  # right_ankle
    [0.00, 0.09, 0.02],    # spine3
    [0.12, -1.15, 0.09],   # left_foot
    [-0.12, -1.15, 0.09],  # right_foot
    [-0.01, 0.29, -0.01],  # neck
    [0.08, 0.20, 0.00],    # left_collar
    [-0.08, 0.20, 0.00],   # right_collar
    [0.00, 0.38, 0.03],    # head
    [0.17, 0.22, -0.02],   # left_shoulder
    [-0.17, 0.22, -0.02],  # right_shoulder
    [0.43, 0.21, -0.04],   # left_elbow
    [-0.43, 0.21, -0.04],  # right_elbow
    [0.68, 0.22, -0.04],   # left_wrist
    [-0.68, 0.22, -0.04],  # right_wrist
    [0.77, 0.21, -0.06],   # left_hand
    [-0.77, 0.21, -0.06],  # right_hand
])

_REGRESSOR_VERTS_PER_JOINT = 4
_ROOT_ID = 4294967295  # the official files store the root's parent as uint32(-1)


# ---------------------------------------------------------------------------- stand-ins


class _StateMixin:
    """Pickles like chumpy's ``Ch``: default ``__reduce_ex__`` plus a state dict."""

    def __init__(self, **state: Any) -> None:
        self.__dict__.update(state)

    def __getstate__(self) -> dict[str, Any]:
        return dict(self.__dict__)


class _FakeCh(_StateMixin):
    pass


class _FakeReshape(_StateMixin):
    pass


class _FakeCscMatrix(_StateMixin):
    pass


def _rename(cls: type, module: str, name: str) -> None:
    cls.__module__ = module
    cls.__name__ = name
    cls.__qualname__ = name


_rename(_FakeCh, "chumpy.ch", "Ch")
_rename(_FakeReshape, "chumpy.reordering", "Reshape")
_rename(_FakeCscMatrix, "scipy.sparse.csc", "csc_matrix")


def _chumpy_state(**terms: Any) -> dict[str, Any]:
    """The ``__getstate__`` dict of a fresh chumpy object (``_parents``/``_cache`` dropped)."""
    return {
        "_dirty_vars": set(terms), "_itr": None, "_make_dense": False, "_make_sparse": False,
        "_depends_on_deps": {}, **terms,
    }


def fake_ch(x: Any) -> _FakeCh:
    """A stand-in for ``chumpy.Ch(x)`` that pickles as ``chumpy.ch.Ch`` with state ``x``."""
    return _FakeCh(**_chumpy_state(x=np.asarray(x, dtype=np.float64)))


def fake_reshape(a: Any, newshape: tuple[int, ...]) -> _FakeReshape:
    """A stand-in for ``chumpy.reordering.Reshape(a=a, newshape=newshape)``."""
    return _FakeReshape(**_chumpy_state(a=a, newshape=tuple(newshape)))


def fake_csc(
    shape: tuple[int, int], data: Any, indices: Any, indptr: Any
) -> _FakeCscMatrix:
    """A stand-in pickling as the old ``scipy.sparse.csc.csc_matrix`` with its ``__dict__``
    (``_shape``, ``maxprint``, ``indices``, ``indptr``, ``data``); nothing is validated."""
    return _FakeCscMatrix(
        _shape=tuple(int(s) for s in shape), maxprint=50,
        indices=np.asarray(indices, dtype=np.int32), indptr=np.asarray(indptr, dtype=np.int32),
        data=np.asarray(data, dtype=np.float64),
    )


def _fake_csc(m: sp.spmatrix) -> _FakeCscMatrix:
    m = sp.csc_matrix(m)
    return fake_csc(m.shape, m.data, m.indices, m.indptr)


@contextlib.contextmanager
def _fake_modules() -> Iterator[None]:
    """Temporarily register modules holding the stand-ins so ``pickle`` can name them."""
    mods: dict[str, dict[str, Any]] = {
        "chumpy": {},
        "chumpy.ch": {"Ch": _FakeCh},
        "chumpy.reordering": {"Reshape": _FakeReshape},
        "scipy.sparse.csc": {"csc_matrix": _FakeCscMatrix},
    }
    saved = {name: sys.modules.get(name) for name in mods}
    try:
        for name, attrs in mods.items():
            m = types.ModuleType(name)
            m.__dict__.update(attrs)
            if name == "chumpy":
                m.__path__ = []  # a package
            sys.modules[name] = m
        yield
    finally:
        for name, old in saved.items():
            if old is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = old


class _Py2StylePickler(pickle.Pickler):
    """Writes numpy arrays as Python 2 did: ``_reconstruct`` + state with a ``str`` buffer.

    (Python 3 would otherwise write ``bytes`` as ``_codecs.encode(...)`` in protocol 2.)
    """

    def reducer_override(self, obj: Any) -> Any:
        if type(obj) is np.ndarray and not obj.dtype.hasobject:
            data = np.ascontiguousarray(obj).tobytes().decode("latin1")
            return _reconstruct, (np.ndarray, (0,), "b"), (1, obj.shape, obj.dtype, False, data)
        return NotImplemented


# ---------------------------------------------------------------------------- arrays


def fake_smpl_arrays(
    num_verts: int = 300, seed: int = 0, num_betas: int = 10, posedirs_scale: float = 0.01
) -> dict[str, Any]:
    """Plain arrays of a small fake SMPL model.

    The first ``4 * 24`` vertices come in groups of four around each joint, symmetric so
    that their mean is the joint, with weight exactly 1 on it; ``J_regressor`` averages
    them, so ``J_regressor @ v_template == J``. The other vertices lie along the bones, with
    weights split between their joint and its parent. ``posedirs`` is non-zero only where
    the vertex has weight on the joint of that pose feature.

    Returns:
        Official keys: ``v_template`` (V, 3), ``shapedirs`` (V, 3, num_betas), ``posedirs``
        (V, 3, 207), ``J_regressor`` (24, V) scipy csc, ``J`` (24, 3), ``weights`` (V, 24),
        ``kintree_table`` (2, 24) uint32, ``f`` (F, 3) uint32, ``bs_type``, ``bs_style``.
    """
    J = len(SMPL_KINTREE_PARENTS)
    nreg = J * _REGRESSOR_VERTS_PER_JOINT
    if num_verts < nreg + J:
        raise ValueError(f"num_verts must be at least {nreg + J}")
    rng = np.random.default_rng(seed)
    parents = np.array(SMPL_KINTREE_PARENTS)
    joints = FAKE_SMPL_JOINTS.copy()
    children = {j: [c for c in range(J) if parents[c] == j] for j in range(J)}

    verts = np.zeros((num_verts, 3))
    weights = np.zeros((num_verts, J))
    owner = np.zeros(num_verts, dtype=np.int64)
    for j in range(J):
        d1, d2 = rng.uniform(-0.04, 0.04, (2, 3))
        base = j * _REGRESSOR_VERTS_PER_JOINT
        verts[base:base + 4] = joints[j] + np.stack([d1, -d1, d2, -d2])
        weights[base:base + 4, j] = 1.0
        owner[base:base + 4] = j
    rest_owner = np.concatenate([np.arange(J), rng.integers(0, J, num_verts - nreg - J)])
    for i, j in enumerate(rest_owner, start=nreg):
        kids = children[j]
        end = joints[kids[0]] if kids else joints[j] + (joints[j] - joints[parents[j]]) * 0.3
        verts[i] = joints[j] + rng.uniform(0.1, 0.9) * (end - joints[j])
        verts[i] += rng.normal(0, 0.03, 3)
        owner[i] = j
        if parents[j] < 0:
            weights[i, j] = 1.0
        else:
            w = rng.uniform(0.55, 0.95)
            weights[i, j] = w
            weights[i, parents[j]] = 1.0 - w

    rows = np.repeat(np.arange(J), _REGRESSOR_VERTS_PER_JOINT)
    cols = np.arange(nreg)
    j_regressor = sp.csc_matrix(
        (np.full(nreg, 1.0 / _REGRESSOR_VERTS_PER_JOINT), (rows, cols)), shape=(J, num_verts)
    )

    shapedirs = rng.normal(0, 0.01, (num_verts, 3, num_betas))
    posedirs = np.zeros((num_verts, 3, 9 * (J - 1)))
    for j in range(1, J):
        on = weights[:, j] > 0
        posedirs[on, :, 9 * (j - 1):9 * j] = rng.normal(0, posedirs_scale, (int(on.sum()), 3, 9))

    faces = []
    for j in range(J):
        c = np.nonzero(owner == j)[0]
        faces += [(c[i], c[i + 1], c[i + 2]) for i in range(len(c) - 2)]
        if parents[j] >= 0:
            p = np.nonzero(owner == parents[j])[0]
            faces.append((c[0], c[1], p[0]))
    kintree = np.stack([np.where(parents < 0, _ROOT_ID, parents), np.arange(J)])
    return {
        "v_template": verts,
        "shapedirs": shapedirs,
        "posedirs": posedirs,
        "J_regressor": j_regressor,
        "J": j_regressor @ verts,
        "weights": weights,
        "kintree_table": kintree.astype(np.uint32),
        "f": np.array(faces, dtype=np.uint32),
        "bs_type": "lrotmin",
        "bs_style": "lbs",
    }


def write_fake_smpl_pkl(
    path: str | os.PathLike[str],
    gender: str = "neutral",
    num_verts: int = 300,
    seed: int = 0,
    *,
    chumpy: bool = True,
    protocol: int = 2,
    num_betas: int = 10,
    posedirs_scale: float = 0.01,
    overrides: Mapping[str, Any] | None = None,
    drop: tuple[str, ...] = (),
) -> dict[str, np.ndarray]:
    """Write a fake ``SMPL_*.pkl`` with the official keys and pickle layout.

    Args:
        path: the file to write (parents are created).
        gender: only recorded in the returned dict (the official files do not store it).
        num_verts: ``V`` (at least 120).
        seed: random seed of the arrays.
        chumpy: ``True``: the classic layout (``v_template``, ``shapedirs``, ``posedirs``
            and ``J`` as ``chumpy.ch.Ch``, ``J_regressor`` as ``scipy.sparse.csc.csc_matrix``,
            Python-2-style arrays). ``False``: plain numpy values and a real scipy
            ``csc_matrix``, pickled by this Python (as re-saved "cleaned" files are).
        protocol: the pickle protocol (the classic files use 2).
        num_betas: shape directions stored (SMPL 1.0: 10, SMPL 1.1: 300).
        posedirs_scale: standard deviation of the non-zero pose blend shapes.
        overrides: values to store instead of the generated ones (stored as given).
        drop: keys to leave out.

    Returns:
        The generated plain arrays (``J_regressor`` dense, ``kintree_table`` and ``f``
        int64) plus ``gender``, before any override.
    """
    arrays = fake_smpl_arrays(num_verts, seed, num_betas, posedirs_scale)
    if chumpy:
        model: dict[str, Any] = {
            k: (fake_ch(v) if k in ("v_template", "shapedirs", "posedirs", "J") else v)
            for k, v in arrays.items()
        }
        model["J_regressor"] = _fake_csc(arrays["J_regressor"])
    else:
        model = dict(arrays)
    model.update(overrides or {})
    for k in drop:
        model.pop(k, None)

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as fh:
        if chumpy:
            with _fake_modules():
                _Py2StylePickler(fh, protocol=protocol).dump(model)
        else:
            pickle.dump(model, fh, protocol=protocol)

    out: dict[str, Any] = {k: v for k, v in arrays.items() if isinstance(v, np.ndarray)}
    out["J_regressor"] = arrays["J_regressor"].toarray()
    out["kintree_table"] = arrays["kintree_table"].astype(np.int64)
    out["f"] = arrays["f"].astype(np.int64)
    out["gender"] = gender
    return out


# ---------------------------------------------------------------------------- hostile


class _RunsCode:
    """Unpickling this calls ``func(*args)``."""

    def __init__(self, func: Any, args: tuple[Any, ...]) -> None:
        self.func, self.args = func, args

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return self.func, self.args


def write_pickle_with_code(
    path: str | os.PathLike[str], marker: str | os.PathLike[str], kind: str = "os.system"
) -> None:
    """Write an SMPL-like pickle that would create the file ``marker`` when unpickled.

    Args:
        path: the pickle to write.
        marker: the file the payload would create (``touch``).
        kind: ``os.system``, ``builtins.eval`` or ``subprocess.call`` as the global.
    """
    cmd = f"touch {os.fspath(marker)}"
    payloads = {
        "os.system": _RunsCode(os.system, (cmd,)),
        "builtins.eval": _RunsCode(eval, (f"__import__('os').system({cmd!r})",)),
        "subprocess.call": _RunsCode(subprocess.call, (["touch", os.fspath(marker)],)),
    }
    if kind not in payloads:
        raise ValueError(f"unknown kind {kind!r}")
    arrays = fake_smpl_arrays(num_verts=120)
    model = {"bs_type": "lrotmin", "v_template": arrays["v_template"], "evil": payloads[kind],
             "f": arrays["f"]}
    with open(path, "wb") as fh:
        pickle.dump(model, fh, protocol=2)


# --------------------------------------------------------------------------- SMPLicit
def slab_decoder_state_dict(
    n_z_cut: int, n_z_style: int, num_anchors: int, axis: int, level: float, half: float,
    seed: int = 0,
) -> dict[str, Any]:
    """Official-layout SMPLicit weights whose field is a slab ``|p[axis] - level| - half``.

    Hand-built (no training): the collapsed first layer computes ``relu(p_a - level)`` and
    ``relu(level - p_a)`` in two units (each anchor's weight is ``1/K`` of the axis
    direction, the bias cancels the anchors' mean), every later layer passes those two
    units through, and ``fc4`` adds them and subtracts ``half``. Other units have zero
    effective weight (``weight_g = 0``).
    """
    import torch

    from clothwild.cloth.decoder import ClothDecoder

    torch.manual_seed(seed)
    dec = ClothDecoder(n_z_cut, n_z_style, num_anchors)
    sd = {k: v.detach().clone() for k, v in dec.state_dict().items()}
    for k in sd:
        if k.endswith("weight_g") or k.endswith("bias"):
            sd[k].zero_()

    def route(layer: str, pairs: list[tuple[int, int, float]]) -> None:
        v = sd[f"{layer}.weight_v"]
        flat = v.reshape(v.shape[0], -1)
        for out_i, _, _ in pairs:
            flat[out_i].zero_()
        for out_i, in_i, w in pairs:
            flat[out_i, in_i] = w
        for out_i, _, _ in pairs:
            sd[f"{layer}.weight_g"].reshape(-1)[out_i] = flat[out_i].norm()

    K = num_anchors
    # fc0_query input is [v0x, v0y, v0z, v1x, ...] = p - v_k; unit 0: +axis, unit 1: -axis
    v = sd["fc0_query.weight_v"].reshape(128, K * 3)
    v[0].zero_()
    v[1].zero_()
    v[0, axis::3] = 1.0 / K
    v[1, axis::3] = -1.0 / K
    for i in (0, 1):
        sd["fc0_query.weight_g"].reshape(-1)[i] = v[i].norm()
    sd["fc0_query.bias"][0] = -level
    sd["fc0_query.bias"][1] = level
    route("fc1_query", [(0, 0, 1.0), (1, 1, 1.0)])
    style_w = sd["fc0.weight_v"].shape[1] - 256 - n_z_cut  # = 128
    route("fc0", [(0, style_w + 0, 1.0), (1, style_w + 1, 1.0)])
    for layer in ("fc1", "fc2", "fc3"):
        route(layer, [(0, 0, 1.0), (1, 1, 1.0)])
    route("fc4", [(0, 0, 1.0)])
    sd["fc4.weight_v"].reshape(1, -1)[0, 1] = 1.0
    sd["fc4.weight_g"].reshape(-1)[0] = sd["fc4.weight_v"].reshape(1, -1)[0].norm()
    sd["fc4.bias"][0] = -half
    return sd


def write_fake_smplicit_folder(
    folder: Path | str, num_vertices: int = 600, level: float = 0.0, half: float = 0.02,
    axis: int = 2,
) -> dict[str, np.ndarray]:
    """Write the SMPLicit checkpoints and cluster files in the official layout.

    Every garment's decoder is a hand-built slab ``|p[axis] - c - level| - half`` where
    ``c`` is the mean of its anchors' ``axis`` coordinate (the collapsed first layer
    subtracts it by construction). Cluster files are object arrays whose entry ``[k]``
    holds ``k`` vertex indices (the first ``k`` of a fixed permutation).

    Returns:
        checkpoint file name -> the anchor indices used (K,).
    """
    import torch

    from clothwild.cloth.smplicit import SMPLICIT_FILES, SMPLICIT_SIZES

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(0)
    perm = rng.permutation(num_vertices)
    used: dict[str, np.ndarray] = {}
    for g, (ckpt, clusters) in SMPLICIT_FILES.items():
        sz = SMPLICIT_SIZES[g]
        if ckpt not in used:
            sd = slab_decoder_state_dict(sz.n_z_cut, sz.n_z_style, sz.num_anchors, axis,
                                         level, half)
            torch.save(sd, folder / ckpt, _use_new_zipfile_serialization=False)
            used[ckpt] = perm[: sz.num_anchors]
        if not (folder / clusters).exists():
            arr = np.empty(sz.num_anchors + 1, dtype=object)
            for k in range(sz.num_anchors + 1):
                arr[k] = perm[:k].astype(np.int64)
            np.save(folder / clusters, arr, allow_pickle=True)
    return used


#: A Pose2Pose result document (the release's demo format) with a mild pose.
POSE2POSE_DOC: dict[str, Any] = {
    "smpl_param": {"pose": [0.1] * 72, "shape": [0.0] * 10, "trans": [0.0, 0.0, 2.0]},
    "cam_param": {"focal": [5000.0, 5000.0], "princpt": [96.0, 128.0]},
}


def rig_gender_head(net: Any, plain: Any, others: Any) -> None:
    """Set ``net``'s gender head (in place) so that the plain view ``(1, 3, H, W)`` reads
    male and the mean over it and ``others`` ``(V - 1, 3, H, W)`` reads female.

    For two classes the mean log-probability difference over the views is the mean logit
    difference, ``w . mean(f) + b``; with ``d = mean(f) - f_plain``, ``w = 10 d / |d|^2``
    and ``b`` half-way between the two, the plain view scores -5 and the mean +5.
    """
    import torch

    with torch.no_grad():
        f = net.backbone(torch.cat([plain, others]))
        f0, fm = f[0], f.mean(0)
        w = (fm - f0).double()
        w = w * 10 / (w @ w)
        layer = net.cloth_net.gender_cls_layer[0]
        layer.weight.zero_()
        layer.weight[1] = w.float()
        layer.bias.zero_()
        layer.bias[1] = -float(w @ (f0 + fm).double()) / 2
