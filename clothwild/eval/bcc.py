"""Body-cloth correspondence, BCC (ClothWild, Sec. 5.1 "Evaluation metrics"; REFERENCE.md §5).

The ground truth is the cloth-to-body mapping of Sec. 4.1: each DensePose point of a
person puts its parsing label on a vertex of the canonical (T-posed) body. A point
counts as *covered* by a reconstructed garment when some vertex of that garment's
canonical mesh lies within 3 cm of it (the point placed on the body in that garment's
canonical pose: T-pose, or the A* pose pants and skirts are decoded in). Labels are
grouped as in the paper's comparison with BCNet (Table 2): **upper** (upper cloth,
coat), **lower** (pants, skirt) and **non-cloth**; shoes are left out. A point is correct when

* upper: an upper garment (upper cloth or coat) covers it;
* lower: a lower garment (pants or skirt) covers it;
* non-cloth: neither an upper nor a lower garment covers it.

Accuracy is the fraction of correct points per category, pooled over the data set, and
BCC is the mean of the three (paper, ClothWild on MSCOCO: upper 0.830, lower 0.820,
non-cloth 0.887, BCC 0.846). :class:`BCCCounts` accumulates the counts;
:func:`bcc_counts_reference` is a brute-force twin for tests.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from clothwild.eval.bootstrap import bootstrap_draws, unit_index

__all__ = ["BCC_CATEGORIES", "BCC_THRESHOLD", "BCCCounts", "accuracy_difference_stderr",
           "accuracy_stderr", "bcc_counts", "bcc_counts_reference", "bcc_difference_stderr",
           "bcc_stderr", "pool_by_person"]

#: Category -> the cloth labels (``clothwild.data.sample``: 1 upper cloth, 2 coat,
#: 3 pants, 4 skirt; 0 non-cloth) it gathers.
BCC_CATEGORIES: dict[str, tuple[int, ...]] = {"upper": (1, 2), "lower": (3, 4),
                                              "non_cloth": (0,)}
#: Garments of each covering group.
_GROUPS: dict[str, tuple[str, ...]] = {"upper": ("uppercloth", "coat"),
                                       "lower": ("pants", "skirts")}
#: Coverage distance, metres.
BCC_THRESHOLD = 0.03


@dataclass
class BCCCounts:
    """Correct and total points per category (add with ``+=``)."""

    correct: dict[str, int] = field(default_factory=lambda: dict.fromkeys(BCC_CATEGORIES, 0))
    total: dict[str, int] = field(default_factory=lambda: dict.fromkeys(BCC_CATEGORIES, 0))

    def __iadd__(self, other: BCCCounts) -> BCCCounts:
        for k in BCC_CATEGORIES:
            self.correct[k] += other.correct[k]
            self.total[k] += other.total[k]
        return self

    def accuracy(self) -> dict[str, float | None]:
        """Per-category accuracy (``None`` for a category without points)."""
        return {k: (self.correct[k] / self.total[k] if self.total[k] else None)
                for k in BCC_CATEGORIES}

    def bcc(self) -> float | None:
        """Mean accuracy over the categories that have points."""
        acc = [a for a in self.accuracy().values() if a is not None]
        return float(np.mean(acc)) if acc else None

    def to_doc(self) -> dict[str, dict[str, int]]:
        """JSON-serialisable ``{"correct": {...}, "total": {...}}`` (:meth:`from_doc`)."""
        return {"correct": {k: int(v) for k, v in self.correct.items()},
                "total": {k: int(v) for k, v in self.total.items()}}

    @classmethod
    def from_doc(cls, doc: dict[str, dict[str, int]]) -> BCCCounts:
        """The counts :meth:`to_doc` wrote."""
        return cls({k: int(v) for k, v in doc["correct"].items()},
                   {k: int(v) for k, v in doc["total"].items()})


def bcc_stderr(people: Sequence[BCCCounts], keys: Sequence[Hashable] | None = None,
               resamples: int = 1000, seed: int = 0) -> float | None:
    """Bootstrap standard error of BCC over people (resampled with replacement).

    Args:
        people: Each sample's counts (their sum is the scored set).
        keys: Each sample's person identity; the samples of one person are resampled
            together (:func:`pool_by_person`). ``None``: every entry is its own person.
        resamples: Bootstrap draws.
        seed: Seed of the draws (the result is deterministic).

    Returns:
        The standard deviation of the resampled BCCs, or ``None`` for fewer than two
        people.

    Raises:
        ValueError: If ``keys`` and ``people`` differ in length.
    """
    if keys is not None:
        people = pool_by_person(people, keys)
    if len(people) < 2:
        return None
    return float(np.nanstd(_bootstrap_bcc(people, bootstrap_draws(len(people), resamples,
                                                                   seed))))


def pool_by_person(people: Sequence[BCCCounts], keys: Sequence[Hashable]) -> list[BCCCounts]:
    """Sum the counts of the samples that show the same person, in first-seen order.

    The bootstrap errors resample independent units. When one person appears in several
    samples (clothwild's synthetic splits show each person, body and clothes, in
    ``group_size`` = 4 samples), those samples are not independent: resampling them one
    by one understates the error. Pool them first, then bootstrap the pooled list.

    Args:
        people: Each sample's counts.
        keys: Each sample's person identity (same length).

    Returns:
        One :class:`BCCCounts` per distinct key.

    Raises:
        ValueError: If the lengths differ.
    """
    if len(people) != len(keys):
        raise ValueError(f"{len(people)} counts but {len(keys)} person keys")
    pooled: dict[Hashable, BCCCounts] = {}
    for c, k in zip(people, keys, strict=True):
        pooled.setdefault(k, BCCCounts())
        pooled[k] += c
    return list(pooled.values())


def _answer_units(keys: Sequence[Hashable] | None, *columns: np.ndarray
                  ) -> tuple[np.ndarray, ...]:
    """Per-sample answer counts summed per person (``keys``; ``None``: each sample is its
    own unit), units without answers (the last column, the totals, is 0) dropped."""
    if keys is not None:
        unit, units = unit_index(keys)
        columns = tuple(np.bincount(unit, c, units) for c in columns)
    keep = columns[-1] > 0
    return tuple(c[keep] for c in columns)


def accuracy_stderr(right: Sequence[int], total: Sequence[int],
                    keys: Sequence[Hashable] | None = None, resamples: int = 1000,
                    seed: int = 0) -> float | None:
    """Bootstrap standard error of a pooled accuracy ``sum(right) / sum(total)``.

    Args:
        right: Correct answers per sample.
        total: Answers per sample (0 for a sample without any).
        keys: Each sample's person identity; the samples of one person are resampled
            together (:func:`pool_by_person` says why). ``None``: every sample is its own.
        resamples: Bootstrap draws.
        seed: Seed of the draws.

    Returns:
        The standard deviation of the resampled accuracies, or ``None`` for fewer than
        two units with answers.
    """
    r = np.asarray(right, dtype=np.float64)
    t = np.asarray(total, dtype=np.float64)
    if r.shape != t.shape or (keys is not None and len(keys) != len(r)):
        raise ValueError(f"right {r.shape}, total {t.shape} and keys differ in length")
    r, t = _answer_units(keys, r, t)
    if len(t) < 2:
        return None
    draws = bootstrap_draws(len(t), resamples, seed)
    return float(np.std(r[draws].sum(axis=1) / t[draws].sum(axis=1)))


def accuracy_difference_stderr(right_a: Sequence[int], right_b: Sequence[int],
                               total: Sequence[int], keys: Sequence[Hashable] | None = None,
                               resamples: int = 1000, seed: int = 0) -> float | None:
    """Paired bootstrap standard error of ``acc(a) - acc(b)``, two methods answering the
    same questions (``right_a[i]`` and ``right_b[i]`` are correct answers of sample ``i``
    out of ``total[i]``): each draw resamples people, so what they share cancels, as in
    :func:`bcc_difference_stderr`.

    Args:
        right_a: Correct answers per sample of the first method.
        right_b: The same samples' correct answers of the second.
        total: Answers per sample (0 for a sample without any).
        keys: Each sample's person identity, as in :func:`accuracy_stderr`.
        resamples: Bootstrap draws.
        seed: Seed of the draws.

    Returns:
        The standard deviation of the resampled differences, or ``None`` for fewer than
        two units with answers.

    Raises:
        ValueError: If the sequences differ in length.
    """
    ra = np.asarray(right_a, dtype=np.float64)
    rb = np.asarray(right_b, dtype=np.float64)
    t = np.asarray(total, dtype=np.float64)
    if ra.shape != t.shape or rb.shape != t.shape or (keys is not None and len(keys) != len(t)):
        raise ValueError(f"paired accuracy needs the same people: right {ra.shape} and "
                         f"{rb.shape}, total {t.shape}"
                         + ("" if keys is None else f", {len(keys)} keys"))
    ra, rb, t = _answer_units(keys, ra, rb, t)
    if len(t) < 2:
        return None
    draws = bootstrap_draws(len(t), resamples, seed)
    n = t[draws].sum(axis=1)
    return float(np.std((ra[draws].sum(axis=1) - rb[draws].sum(axis=1)) / n))


def _bootstrap_bcc(people: Sequence[BCCCounts], draws: np.ndarray) -> np.ndarray:
    """``(R,)`` BCC of each bootstrap draw (``draws``: ``(R, N)`` person indices)."""
    cats = list(BCC_CATEGORIES)
    correct = np.array([[p.correct[k] for k in cats] for p in people], dtype=np.float64)
    total = np.array([[p.total[k] for k in cats] for p in people], dtype=np.float64)
    c, t = correct[draws].sum(axis=1), total[draws].sum(axis=1)  # (R, 3)
    with np.errstate(invalid="ignore", divide="ignore"):
        acc = np.where(t > 0, c / t, np.nan)
    return np.nanmean(acc, axis=1)  # BCC: the mean over the categories with points


def bcc_difference_stderr(a: Sequence[BCCCounts], b: Sequence[BCCCounts],
                          keys: Sequence[Hashable] | None = None, resamples: int = 1000,
                          seed: int = 0) -> float | None:
    """Paired bootstrap standard error of ``BCC(a) - BCC(b)`` for two methods scored on
    the same samples (``a[i]`` and ``b[i]`` are one sample): each draw resamples people,
    not methods, so what the people share (an easy photo is easy for both) cancels.
    Smaller than the two separate errors combined when the methods agree per person.

    Args:
        a: Each sample's counts under the first method.
        b: The same samples' counts under the second.
        keys: Each sample's person identity, as in :func:`bcc_stderr`.
        resamples: Bootstrap draws.
        seed: Seed of the draws.

    Returns:
        The standard deviation of the resampled differences, or ``None`` for fewer than
        two people.

    Raises:
        ValueError: if ``a``, ``b`` (and ``keys``) have different lengths.
    """
    if len(a) != len(b):
        raise ValueError(f"paired BCC needs the same people: {len(a)} vs {len(b)}")
    if keys is not None:
        a, b = pool_by_person(a, keys), pool_by_person(b, keys)
    if len(a) < 2:
        return None
    draws = bootstrap_draws(len(a), resamples, seed)
    return float(np.nanstd(_bootstrap_bcc(a, draws) - _bootstrap_bcc(b, draws)))


def _check(vertex: np.ndarray, label: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    vertex, label = np.asarray(vertex).reshape(-1), np.asarray(label).reshape(-1)
    if vertex.shape != label.shape:
        raise ValueError(f"point vertices {vertex.shape} and labels {label.shape} differ")
    keep = np.isin(label, [c for cats in BCC_CATEGORIES.values() for c in cats])
    return vertex[keep], label[keep]


def _score(points_label: np.ndarray, covered: Mapping[str, np.ndarray]) -> BCCCounts:
    out = BCCCounts()
    up, low = covered["upper"], covered["lower"]
    right = {"upper": up, "lower": low, "non_cloth": ~up & ~low}
    for k, labels in BCC_CATEGORIES.items():
        mine = np.isin(points_label, labels)
        out.total[k] = int(mine.sum())
        out.correct[k] = int((mine & right[k]).sum())
    return out


def bcc_counts(vertex: np.ndarray, label: np.ndarray,
               garments: Mapping[str, tuple[np.ndarray, np.ndarray]],
               threshold: float = BCC_THRESHOLD) -> BCCCounts:
    """BCC counts of one person.

    Args:
        vertex: ``(N,)`` body vertex index of each DensePose point.
        label: ``(N,)`` its cloth label (``-1`` unknown and ``5`` shoes are left out).
        garments: Garment -> ``(body_verts (V, 3), mesh_verts (M, 3))``: the person's
            body in the garment's canonical pose and the garment's canonical mesh,
            metres (predicted present garments only).
        threshold: Coverage distance (3 cm).

    Returns:
        :class:`BCCCounts`.
    """
    vertex, lab = _check(vertex, label)
    covered = {}
    for group, names in _GROUPS.items():
        hit = np.zeros(len(vertex), dtype=bool)
        for name in names:
            if name not in garments or len(vertex) == 0:
                continue
            body, mesh = garments[name]
            if len(mesh) == 0:
                continue
            pts = np.asarray(body, np.float64)[vertex]
            d, _ = cKDTree(np.asarray(mesh, np.float64)).query(
                pts, k=1, distance_upper_bound=threshold)
            hit |= d < threshold
        covered[group] = hit
    return _score(lab, covered)


def bcc_counts_reference(vertex: np.ndarray, label: np.ndarray,
                         garments: Mapping[str, tuple[np.ndarray, np.ndarray]],
                         threshold: float = BCC_THRESHOLD) -> BCCCounts:
    """Brute-force twin of :func:`bcc_counts` (all point-vertex distances)."""
    vertex, lab = _check(vertex, label)
    covered = {}
    for group, names in _GROUPS.items():
        hit = np.zeros(len(vertex), dtype=bool)
        for name in names:
            if name not in garments:
                continue
            body, mesh = (np.asarray(a, np.float64) for a in garments[name])
            for i, v in enumerate(vertex):
                if len(mesh) and np.sqrt(((mesh - body[v]) ** 2).sum(1)).min() < threshold:
                    hit[i] = True
        covered[group] = hit
    return _score(lab, covered)
