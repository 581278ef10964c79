"""The benchmarks' last line is strict JSON (clothwild.bench.json_line)."""

from __future__ import annotations

import json

from clothwild.bench import json_line


def test_non_finite_figures_are_written_as_null():
    """An untrained cloth model's empty meshes gave 'median CD inf' and a line with
    Infinity / NaN, which strict JSON readers refuse."""
    line = json_line({"median_cd_mm": {"pants": float("inf")}, "spread": [float("nan"), 1.5],
                      "n": 2, "name": "x"}, sort_keys=True)
    assert "\n" not in line and "Infinity" not in line and "NaN" not in line
    assert json.loads(line) == {"median_cd_mm": {"pants": None}, "n": 2, "name": "x",
                                "spread": [None, 1.5]}
    assert list(json.loads(json_line({"b": 1, "a": 2}, sort_keys=True))) == ["a", "b"]
