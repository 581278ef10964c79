"""Write ``examples/demo_params.json``: an adult Anny body in an everyday pose wearing an
upper cloth, pants and shoes with mean codes (z = 0).

The pose is given as world-space rotations of a few bones about their heads (SMPL frame:
+x left, +y up, +z forward), converted to the Anny backend's pose vector (axis-angle
local rotations relative to the rest pose). Run: ``python examples/make_demo_params.py``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch

from clothwild.body.anny import AnnyBody
from clothwild.body.lbs import axis_angle_to_matrix, forward_kinematics, matrix_to_axis_angle
from clothwild.body.model import BodyShape

SHAPE = BodyShape("female", (0.8, 0.5, 0.5, 0.4, 0.5))
#: bone -> world rotation (axis, degrees), applied parent-first
WORLD_ROTATIONS = [
    ("upperarm01.L", (0.0, 0.0, 1.0), -30.0),   # arms lower, towards the body
    ("upperarm01.R", (0.0, 0.0, 1.0), 30.0),
    ("lowerarm01.L", (0.0, 1.0, 0.0), 25.0),
    ("upperleg01.L", (1.0, 0.0, 0.0), -18.0),   # a step forward with the left leg
    ("lowerleg01.L", (1.0, 0.0, 0.0), 12.0),
    ("upperleg01.R", (1.0, 0.0, 0.0), 8.0),
]


def demo_pose(model: AnnyBody) -> np.ndarray:
    rest = model.rest(SHAPE)
    rot = model.identity_rotations(1, torch.float64)
    frames = rest.frames.double()
    for bone, axis, deg in WORLD_ROTATIONS:
        j = model.joint_names.index(bone)
        G = forward_kinematics(rot, frames, model.parents)[0, j, :3, :3]
        W = axis_angle_to_matrix(torch.tensor(axis, dtype=torch.float64) * np.deg2rad(deg))
        rot[0, j] = rot[0, j] @ (G.T @ W @ G)
    return matrix_to_axis_angle(rot[0]).reshape(-1).numpy()


def main() -> None:
    model = AnnyBody()
    pose = demo_pose(model)
    doc = {
        "format": "clothwild.params/1",
        "body": {"backend": "anny", "gender": SHAPE.gender, "betas": list(SHAPE.betas),
                 "pose": [round(float(v), 6) for v in pose], "translation": [0.0, 0.0, 0.0],
                 "camera": None},
        "garments": {
            "uppercloth": {"exists": True, "z_cut": [0.0] * 6, "z_style": [0.0] * 12},
            "pants": {"exists": True, "z_cut": [0.0] * 6, "z_style": [0.0] * 12},
            "shoes": {"exists": True, "z_cut": [], "z_style": [0.0] * 4},
        },
    }
    out = Path(__file__).with_name("demo_params.json")
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
