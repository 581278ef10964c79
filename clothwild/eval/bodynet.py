"""``clothwild eval bodynet``: the body fit alone, on the synthetic benchmark.

Every reconstruction stands on BodyNet's body (Sec. 3.2; clothwild's default BodyNet fits
the body model to mediapipe's landmarks, :mod:`clothwild.bodynet.fit`), and on the
synthetic benchmark a failed body fit is what moves the aligned CD most. ``clothwild eval
reconstruct`` scores the fit beside the garments, at about 15 s a person (the fits'
optimisation); this runs the fit alone, about 0.8 s a person, so that its settings
(:class:`~clothwild.bodynet.fit.FitConfig`) can be chosen on the validation split and
checked on the test split:

* the person's landmarks from mediapipe, given the person's true box, as the photo
  pipeline finds them (:meth:`clothwild.photo.Pipeline.detect`);
* the fit with the person's **true gender** (the photo pipeline reads it from ClothNet,
  right for 95% of the people), so that the figures measure the fit and nothing else;
* its COCO-17 keypoints against the true ones (:func:`fit_keypoint_errors`): PA-MPJPE in
  mm, as its mean over the people (the usual summary of a joint error) and its median,
  and the 2D error in pixels; separately for the photos the frame cuts
  (``scene.truncated``), where mediapipe guesses the unseen limbs.

One photo per person (the first), as ``eval reconstruct`` takes them.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from clothwild.bodynet.fit import FitConfig

__all__ = ["evaluate_bodynet", "fit_config_overrides", "fit_with_gender"]


@dataclass
class _Photo:
    index: int
    truncated: bool
    pa_mpjpe_mm: float | None
    keypoint_px: float | None
    seconds: float


def fit_config_overrides(items: list[str], base: FitConfig = FitConfig()) -> FitConfig:
    """``base`` with ``KEY=VALUE`` settings (``FitConfig`` field names) applied.

    Raises:
        ValueError: For a malformed item, an unknown field or a value of the wrong type.
    """
    kinds = {f.name: type(getattr(base, f.name)) for f in fields(FitConfig)}
    changes: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not text.strip():
            raise ValueError(f"--fit {item!r}: expected KEY=VALUE")
        if key not in kinds:
            raise ValueError(f"--fit {item!r}: unknown setting {key!r}; expected one of "
                             f"{', '.join(kinds)}")
        kind, text = kinds[key], text.strip()
        try:
            if kind is bool:
                if text.lower() not in ("true", "false", "1", "0"):
                    raise ValueError(text)
                value: Any = text.lower() in ("true", "1")
            else:
                value = kind(text)
        except ValueError:
            what = {int: "an integer", float: "a number", bool: "true or false"}[kind]
            raise ValueError(f"--fit {item!r}: {key} needs {what}, got {text!r}") from None
        changes[key] = value
    return replace(base, **changes)


def _summary(photos: list[_Photo]) -> dict[str, Any]:
    mm = np.array([p.pa_mpjpe_mm for p in photos if p.pa_mpjpe_mm is not None])
    px = np.array([p.keypoint_px for p in photos if p.keypoint_px is not None])
    return {"people": len(mm),
            "pa_mpjpe_mm": float(mm.mean()) if len(mm) else None,
            "pa_mpjpe_median_mm": float(np.median(mm)) if len(mm) else None,
            "share_over_100mm": float((mm >= 100.0).mean()) if len(mm) else None,
            "keypoint_px": float(np.median(px)) if len(px) else None,
            "keypoint_mean_px": float(px.mean()) if len(px) else None}


def fit_with_gender(pipe: Any, image: Any, bbox: Any, gender: str, config: FitConfig
                    ) -> tuple[Any, float]:
    """The body fit the evaluations score: mediapipe's landmarks in ``bbox``
    (:meth:`clothwild.photo.Pipeline.detect`) and the pipeline's body model fitted to them
    with a given (the true) ``gender`` and ``config``.

    Returns:
        ``(BodyFit, seconds of the fit)``, or ``(None, ...)`` when the detector finds nobody
        in the box or too few landmarks for a fit.
    """
    from clothwild.body.model import BodyShape
    from clothwild.bodynet.fit import fit_body, fitted_shape

    lm = pipe.detect(image, bbox=bbox)
    if lm is None:
        return None, 0.0
    model = pipe.body_model
    t0 = time.perf_counter()
    try:
        shape = fitted_shape(model, lm, BodyShape(gender), config)
        fit = fit_body(model, lm, shape, config)
    except ValueError:  # too few landmarks
        fit = None
    return fit, time.perf_counter() - t0


def evaluate_bodynet(root: str | Path, split: str = "test", limit: int | None = None,
                     pipeline: Any = None, config: FitConfig = FitConfig(),
                     progress: bool = False) -> dict[str, Any]:
    """Score the body fit on the first photo of each of the first ``limit`` people.

    Args:
        root: A synthetic data folder (``clothwild synth``).
        split: Its split (default test, as ``eval bodynet``).
        limit: People (default: all).
        pipeline: The :class:`~clothwild.photo.Pipeline` whose detector and body model
            are used (default: a new one, closed afterwards).
        config: The fit's settings.
        progress: Show a progress bar.

    Returns:
        ``{"people", "failures" (no box, no person found, or too few landmarks),
        "pa_mpjpe_mm" (mean), "pa_mpjpe_median_mm", "share_over_100mm", "keypoint_px"
        (median), "keypoint_mean_px", "seconds_per_fit" (median), "truncated": {the same
        over the photos the frame cuts}, "not_truncated": {...}, "config": the settings}``.

    Raises:
        FileNotFoundError: If the folder or its split is missing or has no photos.
        ValueError: If the data are not Anny bodies (the true keypoints need its charts).
    """
    from clothwild.eval.keypoints import fit_keypoint_errors
    from clothwild.eval.reconstruct import first_photos
    from clothwild.photo import Pipeline
    from clothwild.synth.charts import build_body_charts

    if pipeline is None:
        from clothwild.data.files import split_photos

        split_photos(root, split)  # before the models load
        with Pipeline(fit=config) as own:
            return evaluate_bodynet(root, split, limit, own, config, progress)
    root = Path(root)
    pipe = pipeline
    model = pipe.body_model
    if model.name != "anny":
        raise ValueError("eval bodynet scores Anny fits against the synthetic data's Anny "
                         f"keypoints; the pipeline's body model is {model.name!r}")
    charts = build_body_charts(model)
    photos: list[_Photo] = []
    failures = 0
    todo, _ = first_photos(root, split, limit)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="person", desc="eval bodynet")
    for path, doc in todo:
        person = doc["people"][0]
        fit, seconds = (None, 0.0) if person["box"] is None else fit_with_gender(
            pipe, path, person["box"], person["gender"], config)
        if fit is None:
            failures += 1
        else:
            out = model.forward(model.rest(fit.shape), fit.rotations, fit.translation)
            px, mm = fit_keypoint_errors(out.verts[0].detach().numpy(),
                                         out.joints[0].detach().numpy(), charts,
                                         model.joint_names, fit.focal, fit.principal, person)
            photos.append(_Photo(int(path.stem), bool(doc["scene"].get("truncated", False)),
                                 mm, px, seconds))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    result = _summary(photos)
    result.update(
        failures=failures,
        seconds_per_fit=float(np.median([p.seconds for p in photos])) if photos else None,
        truncated=_summary([p for p in photos if p.truncated]),
        not_truncated=_summary([p for p in photos if not p.truncated]),
        config=json.loads(json.dumps(config.__dict__)))
    return result
