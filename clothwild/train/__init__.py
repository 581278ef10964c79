"""Training ClothNet (ClothWild, ECCV 2022, Sec. 4): targets and losses.

* :mod:`.labels`: the cloth-to-body mapping (Sec. 4.1, step 1): per body vertex cloth
  and DensePose part labels from a batch's DensePose points.
* :mod:`.losses`: the DensePose-based loss, the regulariser, the existence and gender
  terms (Sec. 4) and the silhouette loss of the ablation (Sec. 6.4).
"""
