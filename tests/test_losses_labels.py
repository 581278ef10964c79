"""Cloth-to-body mapping (Sec. 4.1) and the existence / presence targets, against loops."""

from __future__ import annotations

import pytest
import torch

from clothwild.names import GARMENTS
from clothwild.train.labels import (
    PART_GROUPS,
    TARGET_LABELS,
    VertexLabels,
    existence_targets,
    existence_valid,
    garment_label,
    garment_present,
    relabel_coat_without_upper,
    scatter_last,
    vertex_cloth_labels,
)


def _loop_scatter_last(index, values, valid, num_verts, fill=-1):
    out = [[fill] * num_verts for _ in range(index.shape[0])]
    for b in range(index.shape[0]):
        for p in range(index.shape[1]):  # later points overwrite, like numpy's assignment
            if valid[b, p]:
                out[b][int(index[b, p])] = int(values[b, p])
    return torch.tensor(out)


def test_scatter_last_keeps_the_last_valid_point_per_vertex():
    gen = torch.Generator().manual_seed(0)
    index = torch.randint(0, 15, (4, 40), generator=gen)  # many repeats
    values = torch.randint(-1, 6, (4, 40), generator=gen)
    valid = torch.rand(4, 40, generator=gen) < 0.8
    got = scatter_last(index, values, valid, 15)
    assert torch.equal(got, _loop_scatter_last(index, values, valid, 15))
    assert torch.equal(scatter_last(index, values, torch.zeros_like(valid), 15),
                       torch.full((4, 15), -1))


def test_scatter_last_validates():
    with pytest.raises(ValueError, match=r"\[0, 10\)"):
        scatter_last(torch.tensor([[3, 10]]), torch.tensor([[1, 1]]),
                     torch.tensor([[True, True]]), 10)
    # an out-of-range index on a padding point is fine
    out = scatter_last(torch.tensor([[3, 99]]), torch.tensor([[1, 2]]),
                       torch.tensor([[True, False]]), 10)
    assert out[0, 3] == 1
    with pytest.raises(ValueError, match=r"\(B, P\)"):
        scatter_last(torch.zeros(3, dtype=torch.long), torch.zeros(3), torch.ones(3), 4)


def test_coat_without_upper_becomes_upper():
    labels = torch.tensor([[2, 2, 0, -1], [1, 2, 3, 0], [0, 3, -1, 5]])
    out = relabel_coat_without_upper(labels)
    assert out.tolist() == [[1, 1, 0, -1], [1, 2, 3, 0], [0, 3, -1, 5]]
    off = vertex_cloth_labels(torch.tensor([[0, 1]]), torch.tensor([[2, 2]]),
                              torch.tensor([[True, True]]), 3, relabel_coat=False)
    assert off.tolist() == [[2, 2, -1]]


def test_targets_against_loops():
    gen = torch.Generator().manual_seed(1)
    labels = torch.randint(-1, 6, (6, 30), generator=gen)
    labels[0] = torch.where(labels[0] == 1, 2, labels[0])  # coat without upper
    labels[1] = torch.where(labels[1] >= 1, 0, labels[1])  # nothing worn
    parts = torch.randint(-1, 24, (6, 30), generator=gen)
    parts[2] = -1  # nothing visible
    targets, valid = existence_targets(labels), existence_valid(parts)
    groups = {"uppercloth": "upper", "coat": "upper", "pants": "lower", "skirts": "lower",
              "shoes": "feet"}
    for b in range(6):
        row, prow = labels[b].tolist(), parts[b].tolist()
        for i, g in enumerate(GARMENTS):
            assert targets[b, i] == float(garment_label(g) in row)
            assert bool(valid[b, i]) == any(p in PART_GROUPS[groups[g]] for p in prow)
            assert bool(garment_present(labels, g)[b]) == any(
                lab in TARGET_LABELS[g] for lab in row)
    assert bool(garment_present(labels, "uppercloth")[0])  # coat counts for upper cloth
    assert not valid[2].any()


def test_vertex_labels_from_a_collated_batch():
    batch = {
        "dp_vertex": torch.tensor([[0, 1, 1, 4], [2, 2, 3, 0]]),
        "cloth_label": torch.tensor([[3, 1, 0, 5], [1, 2, -1, 4]]),
        "dp_part": torch.tensor([[9, 2, 2, 5], [16, 16, 1, 8]]),  # 1-based DensePose I
        "dp_mask": torch.tensor([[True, True, True, True], [True, True, True, False]]),
    }
    plain = VertexLabels.from_batch(batch, 5, relabel_coat=False)
    assert plain.cloth.tolist() == [[3, 0, -1, -1, 5], [-1, -1, 2, -1, -1]]
    # sample 1: vertex 2's upper-cloth point was overwritten by a coat point (last wins),
    # so no vertex is upper cloth and the release's relabelling turns the coat into it
    labels = VertexLabels.from_batch(batch, 5)
    assert labels.cloth.tolist() == [[3, 0, -1, -1, 5], [-1, -1, 1, -1, -1]]
    assert labels.part.tolist() == [[8, 1, -1, -1, 4], [-1, -1, 15, 0, -1]]
