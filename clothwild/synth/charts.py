"""Per-vertex annotation tables of the body model: DensePose charts, LIP skin ids, keypoints.

Like DensePose's fixed ``(I, U, V)`` per SMPL vertex, every body vertex gets, once per
model (on the default phenotype's canonical T-pose, :func:`build_body_charts`):

* **DensePose part** ``I`` (1..24, REFERENCE.md §7) from our 8 parts
  (:data:`clothwild.names.BODY_PARTS`, the skinning-weight labels of the body model),
  the side (sign of ``x``: ``+x`` is the subject's left) and front/back:

  ======================  ==========================================
  our part                DensePose ``I``
  ======================  ==========================================
  torso                   1 back, 2 front
  hand                    3 right, 4 left
  foot                    5 left, 6 right
  upper_leg               7 right back, 8 left back, 9 right front, 10 left front
  lower_leg               11 right back, 12 left back, 13 right front, 14 left front
  upper_arm               15 left back, 16 right back, 17 left front, 18 right front
  lower_arm               19 left back, 20 right back, 21 left front, 22 right front
  head                    23 right, 24 left
  ======================  ==========================================

  "Front" is the half of the limb (or torso) facing ``+z`` around the segment's axis in
  the T-pose. DensePose splits the arms into two charts too; we use the same back/front
  rule as for the legs (a documented choice: DensePose's own arm charts are closer to
  inside/outside).
* **chart coordinates** ``U, V`` in ``[0, 1]``: cylindrical coordinates about the
  part's bone axis ``a -> b`` (torso pelvis -> neck, upper arm shoulder -> elbow, lower
  arm elbow -> wrist, hand wrist -> middle knuckle, upper leg hip -> knee, lower leg
  knee -> ankle, foot ankle -> toes, head neck -> head, continued upwards). ``V`` is the
  position along the axis, normalised to the chart's vertex extent; ``U`` the angle
  about the axis measured from the chart's side edge (a half turn for two-chart parts,
  a full turn for hands and feet), zero angle facing ``+z`` (``+y`` for the feet).
* **LIP skin id** (REFERENCE.md §7) of uncovered skin: head 13 (face); arms and hands
  14 left / 15 right; legs and bare feet 16 left / 17 right; torso skin (neck, midriff)
  also 13: LIP has no torso-skin class, and what matters for ClothWild's loss is that
  it is foreground that is not cloth.
* **surface vertex**: vertices of the tongue, eyeballs and mouth/eye cavities are
  mapped to their nearest outer-skin vertex, so every DensePose vertex index we write
  is on the surface garments and metrics use.
* **keypoint vertices** for the COCO face points Anny's rig has no joint for: the nose
  tip (the most forward head vertex within 1 cm of the mid-plane) and the ears (the most
  lateral head vertices within 3 cm of eye height and between 2 and 12 cm behind the
  eyes). The eyes are the ``eye.L`` / ``eye.R`` bone heads.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from clothwild.body.model import BodyModel, BodyShape
from clothwild.names import BODY_PARTS

__all__ = ["DP_PART_NAMES", "LIP", "BodyCharts", "build_body_charts", "dp_part_table"]

#: LIP parsing ids used by the synthetic data (REFERENCE.md §7).
LIP: dict[str, int] = {
    "background": 0, "hair": 2, "uppercloth": 5, "coat": 7, "pants": 9, "skirts": 12,
    "face": 13, "left_arm": 14, "right_arm": 15, "left_leg": 16, "right_leg": 17,
    "left_shoe": 18, "right_shoe": 19,
}

#: DensePose part names, index ``I - 1`` (REFERENCE.md §7; our back/front rule for arms).
DP_PART_NAMES: tuple[str, ...] = (
    "torso_back", "torso_front", "right_hand", "left_hand", "left_foot", "right_foot",
    "upper_leg_right_back", "upper_leg_left_back", "upper_leg_right_front",
    "upper_leg_left_front", "lower_leg_right_back", "lower_leg_left_back",
    "lower_leg_right_front", "lower_leg_left_front", "upper_arm_left_back",
    "upper_arm_right_back", "upper_arm_left_front", "upper_arm_right_front",
    "lower_arm_left_back", "lower_arm_right_back", "lower_arm_left_front",
    "lower_arm_right_front", "head_right", "head_left",
)


def dp_part_table() -> dict[tuple[str, str, str], int]:
    """``(our part, side "L"/"R"/"", half "front"/"back"/"") -> DensePose I``."""
    t: dict[tuple[str, str, str], int] = {("torso", "", "back"): 1, ("torso", "", "front"): 2,
                                          ("hand", "R", ""): 3, ("hand", "L", ""): 4,
                                          ("foot", "L", ""): 5, ("foot", "R", ""): 6,
                                          ("head", "R", ""): 23, ("head", "L", ""): 24}
    for name, idx in zip(DP_PART_NAMES, range(1, 25), strict=True):
        bits = name.split("_")
        if bits[0] in ("upper", "lower"):
            part = f"{bits[0]}_{bits[1]}"
            t[(part, "L" if bits[2] == "left" else "R", bits[3])] = idx
    return t


@dataclass(frozen=True, eq=False)
class BodyCharts:
    """Per-vertex tables of one body model (see the module docstring).

    Attributes:
        dp_part: ``(V,)`` int64 DensePose ``I`` (1..24).
        dp_u: ``(V,)`` float32 ``U`` in ``[0, 1]``.
        dp_v: ``(V,)`` float32 ``V`` in ``[0, 1]``.
        lip_skin: ``(V,)`` int64 LIP id of the uncovered skin.
        surface_vertex: ``(V,)`` int64 the outer-skin vertex each vertex stands for.
        part: ``(V,)`` int64 our 8-part label (index into ``BODY_PARTS``).
        nose: vertex index of the nose tip.
        ears: ``(left, right)`` vertex indices.
    """

    dp_part: np.ndarray
    dp_u: np.ndarray
    dp_v: np.ndarray
    lip_skin: np.ndarray
    surface_vertex: np.ndarray
    part: np.ndarray
    nose: int
    ears: tuple[int, int]


def _segment(part: str, side: str, J: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    s = "left" if side == "L" else "right"
    if part == "torso":
        return J["pelvis"], J["neck"]
    if part == "head":
        up = J["head"] - J["neck"]
        return J["neck"], J["head"] + 1.5 * up
    ends = {"upper_arm": ("shoulder", "elbow"), "lower_arm": ("elbow", "wrist"),
            "hand": ("wrist", "hand"), "upper_leg": ("hip", "knee"),
            "lower_leg": ("knee", "ankle"), "foot": ("ankle", "foot")}[part]
    return J[f"{s}_{ends[0]}"], J[f"{s}_{ends[1]}"]


def build_body_charts(model: BodyModel, shape: BodyShape | None = None) -> BodyCharts:
    """Compute the :class:`BodyCharts` of a body model (on ``shape``'s T-pose).

    Args:
        model: the body model (its ``part_labels``, ``surface_mask``, ``faces``).
        shape: the reference identity (default: the model's default female).

    Returns:
        The tables.
    """
    from scipy.spatial import cKDTree

    shape = BodyShape("female") if shape is None else shape
    body = model.canonical(shape, "tpose")
    v = body.verts.detach().double().cpu().numpy()
    J = {k: t.detach().double().cpu().numpy() for k, t in body.named_joints.items()}
    parts = np.asarray(model.part_labels, dtype=np.int64)
    surface = np.asarray(model.surface_mask, dtype=bool)
    V = len(v)
    side = np.where(v[:, 0] >= 0, "L", "R")
    table = dp_part_table()
    part_i = np.zeros(V, dtype=np.int64)
    U = np.zeros(V, dtype=np.float32)
    Vc = np.zeros(V, dtype=np.float32)
    for p_idx, part in enumerate(BODY_PARTS):
        for sd in (("",) if part == "torso" else ("L", "R")):
            sel = parts == p_idx
            if sd:
                sel &= side == sd
            if not sel.any():
                continue
            a, b = _segment(part, sd or "L", J)
            e = (b - a) / np.linalg.norm(b - a)
            ref = np.array([0.0, 1.0, 0.0]) if part == "foot" else np.array([0.0, 0.0, 1.0])
            fwd = ref - np.dot(ref, e) * e
            fwd /= np.linalg.norm(fwd)
            lat = np.cross(e, fwd)
            d = v[sel] - a
            s = d @ e
            theta = np.arctan2(d @ lat, d @ fwd)  # 0 facing fwd, (-pi, pi]
            if part in ("hand", "foot"):
                part_i[sel] = table[(part, sd, "")]
                u = (theta + np.pi) / (2 * np.pi)
                halves = [(np.ones(len(s), bool), u)]
            elif part == "head":
                part_i[sel] = table[(part, sd, "")]
                u = np.abs(theta) / np.pi  # each side's half turn from the face
                halves = [(np.ones(len(s), bool), u)]
            else:
                front = np.abs(theta) <= np.pi / 2
                key_side = "" if part == "torso" else sd
                idx = np.where(front, table[(part, key_side, "front")],
                               table[(part, key_side, "back")])
                part_i[sel] = idx
                back_theta = np.where(theta > 0, theta - np.pi, theta + np.pi)
                u = np.where(front, theta, back_theta) / np.pi + 0.5
                halves = [(front, u), (~front, u)]
            uu = np.zeros(len(s))
            vv = np.zeros(len(s))
            for m, uh in halves:
                if not m.any():
                    continue
                uu[m] = uh[m]
                lo, hi = s[m].min(), s[m].max()
                vv[m] = (s[m] - lo) / max(hi - lo, 1e-9)
            U[sel] = np.clip(uu, 0, 1)
            Vc[sel] = np.clip(vv, 0, 1)
    lip = np.full(V, LIP["face"], dtype=np.int64)
    arm = np.isin(parts, [BODY_PARTS.index(n) for n in ("upper_arm", "lower_arm", "hand")])
    leg = np.isin(parts, [BODY_PARTS.index(n) for n in ("upper_leg", "lower_leg", "foot")])
    left = v[:, 0] >= 0
    lip[arm] = np.where(left[arm], LIP["left_arm"], LIP["right_arm"])
    lip[leg] = np.where(left[leg], LIP["left_leg"], LIP["right_leg"])
    surf_idx = np.nonzero(surface)[0]
    _, j = cKDTree(v[surf_idx]).query(v)
    surface_vertex = np.where(surface, np.arange(V), surf_idx[j]).astype(np.int64)
    # keypoint vertices on the reference body
    head = surface & (parts == BODY_PARTS.index("head"))
    hi = np.nonzero(head)[0]
    mid = hi[np.abs(v[hi, 0]) < 0.01]
    nose = int(mid[np.argmax(v[mid, 2])])
    eye_y, eye_z = _eye_height(model, shape)
    band = hi[(np.abs(v[hi, 1] - eye_y) < 0.03) & (v[hi, 2] < eye_z - 0.02)
              & (v[hi, 2] > eye_z - 0.12)]
    ear_l = int(band[np.argmax(v[band, 0])])
    ear_r = int(band[np.argmin(v[band, 0])])
    return BodyCharts(part_i, U, Vc, lip, surface_vertex, parts, nose, (ear_l, ear_r))


def _eye_height(model: BodyModel, shape: BodyShape) -> tuple[float, float]:
    """Height and depth of the eyes in the T-pose (eye bone heads; head joint fallback)."""
    names = model.joint_names
    rest = model.rest(shape)
    out = model.forward(rest, model.canonical_rotations("tpose", rest)[None])
    joints = out.joints[0].detach().double().cpu().numpy()
    if "eye.L" in names:
        e = joints[names.index("eye.L")]
    else:  # pragma: no cover - a rig without eye bones
        e = joints[names.index("head")] + np.array([0.0, 0.05, 0.08])
    return float(e[1]), float(e[2])
