"""Synthetic in-the-wild training data: scenes, renderer, writer and the data engine.

* :mod:`.scene`: deterministic scene sampling (people, garments, appearance, pose prior
  from :mod:`.poses`, camera, light, background, occluders);
* :mod:`.render`: one z-buffer pass giving RGB, DensePose (part, U, V, body vertex),
  LIP parsing and instance maps (:mod:`.charts` holds the per-vertex tables);
* :mod:`.writer`: the COCO-style files the ``synthetic`` loader reads, plus 3D truth;
* :mod:`.engine`: parallel, resumable, deterministic generation (``clothwild synth``);
* :mod:`.bench`: ``clothwild bench synth``.
"""

from __future__ import annotations

from clothwild.synth.engine import SampleGenerator, SynthConfig, SynthSummary, generate
from clothwild.synth.render import RenderConfig, RenderedSample, SynthRenderer
from clothwild.synth.scene import SPLITS, Scene, SceneConfig, sample_scene
from clothwild.synth.writer import WriterConfig

__all__ = [
    "SPLITS",
    "RenderConfig",
    "RenderedSample",
    "SampleGenerator",
    "Scene",
    "SceneConfig",
    "SynthConfig",
    "SynthRenderer",
    "SynthSummary",
    "WriterConfig",
    "generate",
    "sample_scene",
]
