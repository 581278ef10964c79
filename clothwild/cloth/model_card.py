"""The model card of a cloth model folder (``MODEL_CARD.md``), written from its files.

``clothwild bench cloth-model --write-card`` fills in the held-out figures; the training
figures come from each garment file's ``metrics`` and ``train_config``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from clothwild.cloth.garments import GARMENT_PARAMETERS
from clothwild.cloth.trained import TrainedClothAssets


def _figure(value: Any, digits: int) -> str:
    """A saved figure: ``n/a`` where there is none or it was not finite (saved as null)."""
    ok = isinstance(value, int | float) and math.isfinite(value)
    return f"{value:.{digits}f}" if ok else "n/a"


def model_card(folder: str | Path | None = None, bench: dict | None = None,
               widths_measurement: dict | None = None) -> str:
    """The card's Markdown text."""
    assets = TrainedClothAssets(folder)
    saved = Path(assets.folder) / "widths_measurement.json"
    if widths_measurement is None and saved.exists():
        widths_measurement = json.loads(saved.read_text())
    from clothwild.cloth.train import extension_share

    rows, params_rows, stage_notes, heldout_notes = [], [], [], []
    cfg0 = None
    for g in assets.available():
        m = assets.metrics(g)
        c = assets.train_config(g)
        cfg0 = cfg0 or c
        ext = c.get("extension")
        steps = f"{c['steps']} + {ext['steps']}" if ext else f"{c['steps']}"
        train_s = f"{m['train_seconds']:.0f}"
        if ext:
            stage_notes.append(_extension_note(g, c, m))
            if "optimise_s" in m and "extension_optimise_s" in m:
                train_s = f"{m['optimise_s']:.0f} + {m['extension_optimise_s']:.0f}"
        if bench and bench.get("heldout_per_type"):
            n_ext = extension_share(int(bench["heldout_per_type"]), c)
            if n_ext:
                heldout_notes.append(f"{g}: {n_ext} of the {bench['heldout_per_type']} "
                                     "from the extension's ranges")
        cd = "" if not bench else _figure(bench["median_cd_mm"].get(g), 2)
        spread = (bench or {}).get("cd_spread_mm", {}).get(g)
        if spread:
            se = spread.get("se")
            cd += (f" ± {se:.2f}" if isinstance(se, int | float) and math.isfinite(se) else "")
            cd += f" ({spread['n']})"
        ce = "" if not bench else _figure(bench["control_error"].get(g), 3)
        rows.append(f"| {g} | {m['parameters']:,} | {steps} | {train_s} | "
                    f"{m['train_l1_mm']:.2f} | {m['lipschitz']:.2f} | {cd} | {ce} |")
        params_rows.append(f"| {g} | " + "; ".join(
            f"`{k}`: {v}" for k, v in GARMENT_PARAMETERS[g].items()) + " |")
    w = (cfg0 or {}).get("widths", {})
    lines = [
        "# clothwild cloth model (Anny), model card",
        "",
        "Decoders of the SMPLicit architecture and latent layout (`z_cut` 6 + `z_style` 12;",
        "shoes `z_style` 4), trained by clothwild on procedural garments around the free Anny",
        "body. Licence: Apache-2.0, like the code; no SMPL/SMPLicit data was used.",
        "",
        "## Data",
        "",
        f"* Per garment type {cfg0['n_garments'] if cfg0 else '?'} garments, each on its own "
        "random adult Anny body (male or female; age, muscle, weight, height, proportions "
        "drawn in the middle of their ranges) with random parameters "
        "(`clothwild/cloth/garments.py`):",
        "",
        "| type | parameters (all in [0, 1]) |",
        "|---|---|",
        *params_rows,
        "",
        f"* {cfg0['samples_per_garment'] if cfg0 else '?'} distance samples per garment: half "
        "near the garment surface, a quarter near the skin inside the garment box, a quarter "
        "uniform in the box: the release's reconstruction box, grown for skirts to 0.65 m "
        "either side of the pelvis (`garment_library_box`; decoding uses 0.72 m), and for "
        "coats down to below the knee.",
        "* Target: the exact unsigned distance to the garment mesh, shifted so that the "
        "release's iso level lies 6 mm from the surface (shoes 2.5 mm) and clamped at "
        "`d_max` 0.1 m (shoes 0.01 m): `clamp(udf - t + iso, iso - t, d_max)` "
        "(`clothwild/cloth/train.py`).",
        "",
        "## Training",
        "",
        f"* Widths: style {w.get('cloth')}, query {w.get('query')}, trunk {w.get('trunk')} "
        "(the official network is 128 / (128, 256) / (312, 312, 256, 128)).",
        f"* Auto-decoder: Adam, {cfg0['steps'] if cfg0 else '?'} steps of "
        f"{cfg0['garments_per_step'] if cfg0 else '?'} garments x "
        f"{cfg0['points_per_garment'] if cfg0 else '?'} points, lr {cfg0['lr'] if cfg0 else '?'}"
        f" (codes {cfg0['lr_latent'] if cfg0 else '?'}), cosine decay, L1 loss, Gaussian "
        f"prior weight {cfg0['lambda_z'] if cfg0 else '?'}, parameter-consistency weight "
        f"{cfg0['lambda_param'] if cfg0 else '?'}, seed {cfg0['seed'] if cfg0 else '?'}.",
        *stage_notes,
        "* Codes whitened after training (zero mean, unit variance per dimension; folded "
        "exactly into the first layers): `z = 0` is the mean garment and N(0, I) the prior.",
        "* Anchors: each file stores the body vertices its decoder reads offsets to. A run "
        "takes them from its cached data file when there is one, else from the shipped "
        "decoder of that type (`default_anchor_index`), so a fresh run uses the shipped "
        "anchors. The shipped upper cloth and coat were trained with anchors an earlier "
        "version of `anny_anchor_indices` picked: 233 of their 500 are other vertices than "
        "it picks now (not traced further).",
        "* Reproduce: `clothwild train cloth-model -o DIR` (resumable), then copy "
        "`DIR/{garment}.pt` here and rewrite `checksums.json` "
        "(`clothwild.cloth.trained.write_checksums`). The 2-core CPU of the project's "
        "machine took the times below.",
        "",
        "## Figures",
        "",
        "| type | parameters | steps | train s | train L1 mm | Lipschitz | held-out median "
        "CD mm ± SE (garments) | control error |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
        *rows,
        "",
        "Held-out: `clothwild bench cloth-model` (garments and bodies from seeds the training "
        "never drew, in the training's proportions"
        + (f" ({'; '.join(heldout_notes)})" if heldout_notes else "")
        + "; a code fitted to each garment's samples"
        + (f" (prior weight {bench['fit_prior']:g})" if bench and "fit_prior" in bench else "")
        + ", decoded at the garment's grid "
        "resolution; Chamfer distance = mean of both directed surface distances; the learnt "
        "shell lies 6 mm from the true surface, so about 4-6 mm is the representation's own "
        "floor; SE: bootstrap standard error of the median). Control error: largest "
        "|requested - obtained| length of five requests, as a "
        "fraction of the body segment (sleeves: shoulder-wrist; pants and skirts: hip-ankle; "
        "shoes: height / 0.14 m).",
    ]
    if widths_measurement:
        lines += ["", "## Width choice (measured)", "",
                  "`clothwild bench cloth-model --compare-widths` (same garments, same steps; "
                  "held-out L1 of the field after a code fit, mm). The narrow network is "
                  "within a few percent of the official one and several times cheaper per "
                  "point, which matters most inside ClothNet's loss:", "", "```",
                  json.dumps(widths_measurement, indent=1), "```"]
    lines += [
        "",
        "## Decoding",
        "",
        "* The release's grids (128^3, `garment_box`), except: coats and skirts in the grown "
        "boxes above; shoes at 128^3 rather than the release's 64^3 (at 64^3 even the exact "
        "field meshes with holes), restricted to the grid points within 3 cm of the left "
        "foot and ankle (`TrainedClothAssets.grid_region`, their box, and `grid_mask`, the "
        "points themselves): the same mesh as the whole shoe box, with about 12x fewer "
        "network evaluations (6x for the box alone).",
        "",
        "## Limitations",
        "",
        "* Garments are procedural (body offsets and hanging tubes), without wrinkles, "
        "pockets or collars; the model knows only what the library can make.",
        "* Trained on the Anny body only; with SMPL use the SMPLicit files.",
        *_bench_limitations(bench),
        "* The learnt field is a 12 mm thick shell (shoes 5 mm), meshed as a double surface "
        "like SMPLicit's.",
        "",
    ]
    return "\n".join(lines)


def _extension_note(garment: str, config: dict, metrics: dict) -> str:
    """The card's line on a garment's extension stage (:class:`~clothwild.cloth.train.
    ExtensionConfig`)."""
    ext = config["extension"]
    ranges = ", ".join(f"`{n}` in [{lo:g}, {hi:g}]" for n, lo, hi in ext["ranges"])
    line = (f"* {garment}: a second stage (extension) adds {ext['n_garments']} garments with "
            f"{ranges}, {ext['steps']} steps at lr {ext['lr']:g} (new codes "
            f"{ext['lr_latent']:g}), the first stage's codes frozen and its whitening kept, "
            "so codes of the first stage's latent space (ClothNet's) decode as before.")
    first, second = metrics.get("optimise_s"), metrics.get("extension_optimise_s")
    if first is not None and second is not None:
        line += (f" Its train s in the table is the two stages' optimisation, {first:.0f} s "
                 f"+ {second:.0f} s (data generation not counted).")
    return line


def _bench_limitations(bench: dict | None) -> list[str]:
    """Limitation lines that the held-out figures show (targets: CD <= 10 mm, shoes 5;
    length controls monotonic and within 0.1 of the segment)."""
    out = ["* Coat: the open front is not reproduced by fitted codes."]
    if not bench:
        return out
    for g, cd in bench.get("median_cd_mm", {}).items():
        target = 5.0 if g == "shoes" else 10.0
        if cd > target:
            out.append(f"* {g}: the held-out median Chamfer distance, {cd:.2f} mm, is above "
                       f"the {target:.0f} mm target.")
    for g, ok in bench.get("control_monotonic", {}).items():
        d = bench.get("details", {}).get(g, {})
        empty = [a for a, v in zip(d.get("asked", []), d.get("got", []), strict=False)
                 if v != v]  # NaN: decoded to nothing
        if not ok:
            why = (f"requests of {', '.join(f'{a:g}' for a in empty)} decode to an empty mesh"
                   if empty else "a longer request can decode shorter")
            out.append(f"* {g}: the {d.get('control', 'length')} control is not monotonic "
                       f"({why}).")
        elif bench.get("control_error", {}).get(g, 0.0) > 0.1 and g != "shoes":
            out.append(f"* {g}: the {d.get('control', 'length')} control misses a request "
                       f"by {bench['control_error'][g]:.3f} of the segment (target 0.1).")
    return out


#: Keys of a ``bench cloth-model`` result that hold one entry per garment type.
PER_GARMENT_KEYS = ("median_cd_mm", "cd_spread_mm", "control_error", "control_monotonic",
                    "details")


def merge_bench(old: dict | None, new: dict) -> dict:
    """A benchmark result of some garment types laid over an earlier one: the types the
    new run measured replace theirs, the others keep the earlier figures."""
    out = {k: v for k, v in (old or {}).items() if k not in PER_GARMENT_KEYS}
    out.update({k: v for k, v in new.items() if k not in PER_GARMENT_KEYS})
    for key in PER_GARMENT_KEYS:
        merged = dict((old or {}).get(key, {}))
        merged.update(new.get(key, {}))
        out[key] = merged
    return out


def read_saved_bench(folder: str | Path | None = None) -> dict | None:
    """A model folder's ``bench.json`` (``None`` without one), checked: a JSON object whose
    per-garment entries are objects (``ValueError`` naming the file otherwise)."""
    saved = Path(TrainedClothAssets(folder).folder) / "bench.json"
    if not saved.exists():
        return None
    from clothwild.data.files import read_json

    doc = read_json(saved, "cloth model benchmark result")
    bad = [k for k in PER_GARMENT_KEYS if not isinstance(doc, dict)
           or not isinstance(doc.get(k, {}), dict)]
    if bad:
        raise ValueError(f"{saved}: expected a bench cloth-model result (a JSON object, "
                         f"its {', '.join(bad)} objects by garment)")
    return doc


def write_model_card(folder: str | Path | None = None, bench: dict | None = None,
                     widths_measurement: dict | None = None) -> Path:
    """Write ``MODEL_CARD.md`` into the model folder (atomically) and return its path.

    ``bench`` (a ``bench cloth-model`` result) is merged into the folder's ``bench.json``
    (:func:`merge_bench`, so a run on some garment types keeps the others' figures), which
    is rewritten; without it the card uses the saved ``bench.json``.
    """
    from clothwild.io.atomic import atomic_write_files

    assets = TrainedClothAssets(folder)
    old = read_saved_bench(folder)
    files = {}
    if bench is not None:
        bench = merge_bench(old, bench)
        # Python's JSON, Infinity and NaN included: a garment that decodes to nothing has
        # an infinite median, which the card reads back as such
        files["bench.json"] = (json.dumps(bench, indent=1) + "\n").encode()
    else:
        bench = old
    files["MODEL_CARD.md"] = model_card(folder, bench, widths_measurement).encode()
    # both or neither (bench.json was rewritten before a card that could not be written)
    atomic_write_files(assets.folder, files)
    return Path(assets.folder) / "MODEL_CARD.md"
