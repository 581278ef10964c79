"""Parameter, edit and motion inputs that lost data, wrote NaN meshes or crashed, and the
folders a rebuild or an animation leaves."""

from __future__ import annotations

import json
import re
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from clothwild.cli import main
from clothwild.edit import Edit, Motion, animate, edit_params, load_motion
from clothwild.errors import ParamsError
from clothwild.io.params import MeshSettings, load_params, parse_params
from clothwild.recon.pipeline import ReconConfig

DEMO = Path(__file__).parent.parent / "examples" / "demo_params.json"
FAST = ReconConfig(resolution=32)


def _demo() -> dict:
    return json.loads(DEMO.read_text())


def test_rebuilding_a_folder_in_place_keeps_its_parameter_file(tmp_path):
    """``reconstruct-params folder/params.json -o folder`` deleted the file it had read
    (params.json is one of a reconstruction's files, and the rebuild did not write one)."""
    folder = tmp_path / "photo"
    folder.mkdir()
    shutil.copy(DEMO, folder / "params.json")
    (folder / "coat.obj").write_text("stale")  # a garment of an earlier reconstruction
    assert main(["reconstruct-params", str(folder / "params.json"), "-o", str(folder),
                 "--resolution", "32"]) == 0
    assert not (folder / "coat.obj").exists()
    again = load_params(folder / "params.json")
    # the same parameters, and the resolution it was rebuilt at
    assert again == replace(load_params(DEMO), mesh=MeshSettings(resolution=32))
    # the Python API writes it too, with the garments it added and the gender it was given
    from clothwild.api import reconstruct_from_params

    reconstruct_from_params(DEMO, tmp_path / "api", garments=["coat"], gender="male",
                            config=FAST)
    written = load_params(tmp_path / "api" / "params.json")
    assert written.body.gender == "male" and written.garments["coat"].exists
    with pytest.raises(ValueError, match="expected a list of garment names"):
        reconstruct_from_params(DEMO, garments="coat", config=FAST)


@pytest.mark.parametrize("edit, needle", [
    (lambda d: d["body"].update(pose=[1e30] * len(d["body"]["pose"])), "body.pose[0]"),
    (lambda d: d["body"].update(translation=[1e300, 0, 0]), "body.translation[0]"),
    (lambda d: d["garments"]["pants"].update(z_cut=[1e30] * 6), "garments.pants.z_cut[0]"),
    (lambda d: d["body"].update(betas=[10 ** 400] * len(d["body"]["betas"])), "body.betas[0]"),
])
def test_numbers_beyond_what_the_models_work_in_are_refused(edit, needle):
    """Finite but huge values wrote NaN vertices (and glTF with NaN, which is not JSON) and
    exited 0; a 400-digit integer was an OverflowError traceback."""
    doc = _demo()
    edit(doc)
    with pytest.raises(ParamsError, match=re.escape(f"p.json: field '{needle}': expected a ")):
        parse_params(doc, "p.json")


def test_json_beyond_pythons_integer_limit_names_the_file(tmp_path):
    path = tmp_path / "p.json"
    path.write_text('{"body": {"betas": [' + "9" * 5001 + "]}}")
    with pytest.raises(ParamsError, match=f"{path}: not a valid JSON file"):
        load_params(path)


def test_a_pose2pose_key_in_a_clothwild_file_is_refused():
    """A stray ``smpl_param`` read the file as Pose2Pose and dropped its garments."""
    doc = {**_demo(), "smpl_param": {"pose": [0.0] * 72, "shape": [0.0] * 10,
                                     "trans": [0.0] * 3}}
    with pytest.raises(ParamsError, match="both a Pose2Pose result .*body, format, garments"):
        parse_params(doc, "p.json")


def test_non_finite_meshes_and_gltf_are_refused(anny_body):
    """The posing's own guard, and glTF's: NaN never reaches a file."""
    import torch

    from clothwild.body.model import BodyShape
    from clothwild.io.gltf import rigged_glb_bytes, skinned_meshes
    from clothwild.recon.pipeline import reconstruct

    shape = BodyShape("female")
    with pytest.raises(ValueError, match="the posed body hold non-finite coordinates"):
        reconstruct(anny_body, shape, anny_body.identity_rotations(), {}, None,
                    torch.tensor([[float("nan"), 0.0, 0.0]]))
    with pytest.raises(ValueError, match=r"Motion.frames\[1\]: expected finite angles"):
        Motion(30.0, [[0.0] * anny_body.pose_size, [1e30] * anny_body.pose_size])
    recon = reconstruct(anny_body, shape, anny_body.identity_rotations(), {}, None)
    meshes = skinned_meshes(recon.body, {}, recon.rig.weights)
    world = recon.rig.world.copy()
    world[0, 0, 3] = np.nan
    with pytest.raises(ValueError, match="glTF: non-finite values"):
        rigged_glb_bytes(meshes, world, recon.rig.parents, recon.rig.joint_names, {})


def test_edits_that_did_nothing(tmp_path, anny_body, capsys):
    p = load_params(DEMO)
    # --add of a garment the file has switched off kept it off
    doc = _demo()
    doc["garments"]["pants"]["exists"] = False
    off = parse_params(doc, "off.json")
    assert edit_params(off, Edit(add=("pants",))).garments["pants"].exists
    with pytest.raises(ValueError, match="the other reconstruction has no pants"):
        edit_params(p, Edit(swap={"pants": off}))
    # --pose-from a file in the rest pose left the old pose
    tpose = tmp_path / "tpose.json"
    rest = _demo()
    rest["body"]["pose"] = None
    tpose.write_text(json.dumps(rest))
    out = tmp_path / "edited"
    assert main(["edit", str(DEMO), "-o", str(out), "--pose-from", str(tpose),
                 "--resolution", "32"]) == 0
    assert set(load_params(out / "params.json").body.pose) == {0.0}
    # errors of --pose-from and --swap name their file
    smpl = tmp_path / "p2p.json"
    smpl.write_text(json.dumps({"smpl_param": {"pose": [0.0] * 72, "shape": [0.0] * 10,
                                               "trans": [0.0] * 3}}))
    for flags, needle in ((["--pose-from", str(smpl)], f"{smpl}: a pose of the smpl body; "
                           "the edited reconstruction's body is anny's"),
                          (["--swap", f"pants={tpose.parent / 'off.json'}"], "off.json"),
                          (["--swap", f"coat={tpose}"], f"--swap coat={tpose}: that "
                           "reconstruction has no coat")):
        (tmp_path / "off.json").write_text(json.dumps(doc))
        assert main(["edit", str(DEMO), "-o", str(tmp_path / "e2"), *flags]) == 2
        assert needle in capsys.readouterr().err
    assert not (tmp_path / "e2").exists()


def test_motion_values_are_checked_and_an_earlier_motion_goes(tmp_path, anny_body, capsys):
    p = load_params(DEMO)
    path = tmp_path / "m.json"
    n = anny_body.pose_size
    for frames, needle in (([[None] * n], r"frames\[0\]\[0\]': expected a number"),
                           ([{"bones": {"upperarm01.L": [10 ** 400, 0, 0]}}],
                            r"frames\[0\]\.bones\.upperarm01\.L\[0\]': expected a finite"),
                           ([{"bones": {"upperarm01.L": ["1", 0, 0]}}], "expected a number"),
                           ([{"bones": {"upperarm01.L": [True, 0, 0]}}], "expected a number")):
        path.write_text(json.dumps({"fps": 30, "frames": frames}))
        with pytest.raises(ValueError, match=str(path) + ".*" + needle):
            load_motion(path, p, anny_body)
    path.write_text(json.dumps({"fps": 30, "loop": True, "frames": [[0.0] * n]}))
    with pytest.raises(ValueError, match=r"unknown keys \['loop'\]"):
        load_motion(path, p, anny_body)
    out = tmp_path / "anim"
    animate(p, Motion(10.0, [[0.0] * n] * 3), out, frames_obj=True, config=FAST)
    assert sorted(d.name for d in (out / "frames").iterdir()) == ["0000", "0001", "0002"]
    animate(p, Motion(10.0, [[0.0] * n]), out, frames_obj=True, config=FAST)
    assert sorted(d.name for d in (out / "frames").iterdir()) == ["0000"]
    assert json.loads((out / "motion.json").read_text())["frames"] == 1
    animate(p, Motion(10.0, [[0.0] * n]), out, config=FAST)  # no frames asked: none left
    assert not (out / "frames").exists() and (out / "motion.glb").exists()


def test_codes_far_from_any_garment_are_reported_as_empty(tmp_path, capsys, caplog):
    """Codes far out (here 1e5) decoded to no surface and the garment was listed as
    written like the others."""
    doc = _demo()
    doc["garments"]["pants"]["z_cut"] = [1e5] * 6
    path = tmp_path / "far.json"
    path.write_text(json.dumps(doc))
    with caplog.at_level("WARNING", logger="clothwild.api"):
        assert main(["reconstruct-params", str(path), "-o", str(tmp_path / "o"),
                     "--resolution", "32"]) == 0
    out = capsys.readouterr().out
    assert "body + uppercloth, pants (empty), shoes" in out
    assert "pants: the codes decode to no surface" in caplog.text


def test_the_rebuilding_calls_name_a_wrong_argument(tmp_path, anny_body):
    """A number or None as the parameters, a string as the config, a dict as a motion, a
    gender that is none and a body model that is none gave pathlib's TypeError or an
    AttributeError from deep inside (or were taken silently); a parsed document now serves
    animate as it serves reconstruct_from_params."""
    from clothwild.api import load_body_model, load_cloth_assets, reconstruct_from_params

    for bad in (None, 123, []):
        with pytest.raises(ValueError, match="params: expected ReconParams, a parsed parameter "
                                             "document or the path"):
            reconstruct_from_params(bad)
    for bad in (None, 123, b"params.json", ""):
        with pytest.raises(ValueError, match="expected the path of a parameter file"):
            load_params(bad)
    with pytest.raises(ValueError, match="config: expected a ReconConfig, got 'fast'"):
        reconstruct_from_params(_demo(), config="fast")
    with pytest.raises(ValueError, match="motion: expected a Motion or the path"):
        animate(_demo(), {"fps": 30, "frames": [[0.0]]})
    with pytest.raises(ValueError, match="gender: expected 'neutral', 'male' or 'female', "
                                         "got 'bogus'"):
        load_body_model("anny", gender="bogus")
    for body in (None, "anny"):
        with pytest.raises(ValueError, match="body: expected a body model"):
            load_cloth_assets("sheets", body)
    files = animate(_demo(), Motion(10, [[0.0] * anny_body.pose_size] * 2), config=FAST)
    assert "motion.glb" in files


def test_a_reconstruction_is_rebuilt_edited_and_animated_with_the_mesh_settings_it_was_made_with(
        tmp_path):
    """params.json records the mesh settings that are not the defaults (resolution,
    precision, smoothing): an edit or animation without the options made the meshes at the
    default 128^3 grid, whatever the reconstruction had been made at."""
    made = tmp_path / "made"
    assert main(["reconstruct-params", str(DEMO), "-o", str(made), "--resolution", "24",
                 "--no-smooth-volume"]) == 0
    doc = json.loads((made / "params.json").read_text())
    assert doc["mesh"] == {"resolution": 24, "precision": "fp32", "smooth_volume": False}
    # default settings are not written: older readers take those files as they were
    assert "mesh" not in load_params(DEMO).to_json()
    first = (made / "uppercloth.obj").read_text()
    # rebuilt, and edited without touching the garments: the same meshes, the same record
    again = tmp_path / "again"
    assert main(["reconstruct-params", str(made / "params.json"), "-o", str(again)]) == 0
    assert (again / "uppercloth.obj").read_text() == first
    edited = tmp_path / "edited"
    assert main(["edit", str(made / "params.json"), "--remove", "shoes", "-o",
                 str(edited)]) == 0
    assert (edited / "uppercloth.obj").read_text() == first
    assert json.loads((edited / "params.json").read_text())["mesh"] == doc["mesh"]
    # edit (and animate) take the same switches: the fast mode recorded in the edit
    fast = tmp_path / "fast"
    assert main(["edit", str(made / "params.json"), "--fast", "-o", str(fast)]) == 0
    assert json.loads((fast / "params.json").read_text())["mesh"]["precision"] == "bf16"
    # an option given on the command line wins over the record
    finer = tmp_path / "finer"
    assert main(["reconstruct-params", str(made / "params.json"), "-o", str(finer),
                 "--resolution", "32"]) == 0
    assert json.loads((finer / "params.json").read_text())["mesh"]["resolution"] == 32
    # and a recorded setting can be switched back (--smooth-volume, --no-fast)
    back = tmp_path / "back"
    assert main(["reconstruct-params", str(made / "params.json"), "-o", str(back),
                 "--smooth-volume", "--no-fast"]) == 0
    assert json.loads((back / "params.json").read_text())["mesh"] == {
        "resolution": 24, "precision": "fp32", "smooth_volume": True}
    from clothwild import mesh_config

    assert mesh_config(load_params(made / "params.json")) == ReconConfig(
        resolution=24, smooth_volume=False)
    assert mesh_config(load_params(DEMO), fast=True).precision == "bf16"
    bf16 = replace(load_params(DEMO), mesh=MeshSettings(precision="bf16"))
    assert mesh_config(bf16).precision == "bf16"
    assert mesh_config(bf16, fast=False).precision == "fp32"
    # what reconstruct_from_params takes: the file's path, its parsed document; and dense
    assert mesh_config(made / "params.json") == mesh_config(
        json.loads((made / "params.json").read_text())) == ReconConfig(
        resolution=24, smooth_volume=False)
    assert mesh_config(made / "params.json", dense=True) == ReconConfig(
        field="dense", resolution=24, smooth_volume=False)
    for flag in ("fast", "smooth_volume", "dense"):  # "no" was read as on
        with pytest.raises(ValueError, match=f"{flag}: expected True, False or None"):
            mesh_config(made / "params.json", **{flag: "no"})


@pytest.mark.parametrize("mesh, message", [
    ({"resolution": 4}, "'mesh.resolution': expected null or an integer from 8 to 512"),
    ({"resolution": 64.0}, "'mesh.resolution': expected null or an integer"),
    ({"precision": "fp16"}, "'mesh.precision': expected 'fp32' or 'bf16'"),
    ({"smooth_volume": "no"}, "'mesh.smooth_volume': expected true or false"),
    ({"lipschitz": 0.5}, r"unknown field\(s\) \['lipschitz'\] in mesh"),
    ([64], "'mesh': expected an object"),
])
def test_a_parameter_files_mesh_settings_are_checked(mesh, message):
    with pytest.raises(ParamsError, match=message):
        parse_params({**_demo(), "mesh": mesh}, "p.json")
