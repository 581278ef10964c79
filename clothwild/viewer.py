"""A self-contained, offline HTML viewer of a reconstruction (``viewer.html``).

:func:`viewer_html` writes one page holding the scene (the ``scene.glb`` bytes, base64)
and three.js with its glTF loader and orbit controls, bundled at build time from npm
(``viewer/build.sh`` -> ``clothwild/assets/viewer/viewer.js``, three.js MIT licence in
``THREE_LICENSE``): no CDN, no network, opens from disk. Drag to orbit, scroll to zoom,
tick boxes to hide garments.
"""

from __future__ import annotations

import base64
import html
from pathlib import Path

__all__ = ["VIEWER_JS", "viewer_html"]

#: The bundled viewer script.
VIEWER_JS = Path(__file__).resolve().parent / "assets" / "viewer" / "viewer.js"

_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; font-family: sans-serif; background: #f4f4f4; }}
#view {{ position: absolute; inset: 0; }}
#panel {{ position: absolute; top: 8px; left: 8px; background: rgba(255,255,255,0.85);
          padding: 6px 10px; border-radius: 6px; font-size: 13px; }}
#parts label {{ display: block; }}
</style>
</head>
<body>
<div id="view"></div>
<div id="panel"><b>{title}</b><div id="parts"></div>
<small>drag: orbit &middot; scroll: zoom &middot; right drag: pan</small></div>
<script id="clothwild-glb" type="application/octet-stream">{glb}</script>
<script>{script}</script>
</body>
</html>
"""


def viewer_html(glb: bytes, title: str = "clothwild") -> str:
    """The viewer page for a ``.glb`` (see the module docstring).

    Raises:
        FileNotFoundError: If the bundled script is missing from the installation.
    """
    if not VIEWER_JS.is_file():
        raise FileNotFoundError(f"{VIEWER_JS}: the viewer bundle is missing (run "
                                "viewer/build.sh)")
    script = VIEWER_JS.read_text(encoding="utf-8").replace("</script", "<\\/script")
    return _PAGE.format(title=html.escape(title), glb=base64.b64encode(glb).decode("ascii"),
                        script=script)
