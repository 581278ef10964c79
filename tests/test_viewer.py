"""viewer.html in headless Chromium (Debian ``chromium``): it loads and shows the model."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest

from clothwild.viewer import viewer_html

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium "
                                    "(make test installs it where apt-get is available)")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--window-size=640,480",
         "--virtual-time-budget=8000"]


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    import trimesh

    from clothwild.io.gltf import rigged_glb_bytes

    box = trimesh.creation.box((0.4, 1.6, 0.3))
    v, f = np.asarray(box.vertices), np.asarray(box.faces)
    world = np.eye(4)[None]
    glb = rigged_glb_bytes({"body": (v, f, np.ones((len(v), 1)))}, world, [-1], ["root"],
                           {"body": (40, 90, 200)})
    path = tmp_path_factory.mktemp("viewer") / "viewer.html"
    path.write_text(viewer_html(glb, "test <scene>"))
    return path


def test_viewer_is_self_contained(page):
    """Nothing the page loads comes from the network: no URL but the XHTML namespace,
    every src/href a data: URI or a fragment, no dynamic import."""
    import re

    text = page.read_text()
    urls = set(re.findall(r"https?://[^\s\"'<>)]*", text))
    assert urls <= {"http://www.w3.org/1999/xhtml"}, urls
    refs = re.findall(r"""\b(?:src|href)\s*=\s*["']([^"']*)""", text)
    assert all(r.startswith(("data:", "#", "blob:")) for r in refs), refs
    assert not re.search(r"""\bimport\s*\(\s*["'`]|\bfrom\s*["']https?:""", text)
    assert "test &lt;scene&gt;" in text


@needs_chromium
def test_viewer_loads_in_chromium(page, tmp_path):
    dom = subprocess.run([CHROMIUM, *FLAGS, "--dump-dom", page.as_uri()],
                         capture_output=True, text=True, timeout=120)
    assert 'data-loaded="true"' in dom.stdout, dom.stderr[-2000:]
    assert "clothwild viewer:" not in dom.stderr
    shot = tmp_path / "shot.png"
    subprocess.run([CHROMIUM, *FLAGS, f"--screenshot={shot}", page.as_uri()],
                   capture_output=True, timeout=120, check=True)
    from PIL import Image

    img = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    centre = img[120:360, 220:420]
    blue = (centre[..., 2] > centre[..., 0] + 40).mean()  # the blue box, shaded
    assert blue > 0.1, f"the model is not on screen ({blue:.3f} of the centre is blue)"
