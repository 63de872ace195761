"""Pixel accuracy, footpath IoU, precision and recall, per image and overall.

Per image, over the pixels whose target is not ignore: TP, FP, FN, TN with footpath positive.
  pixel_accuracy = (TP + TN) / (TP + FP + FN + TN)
  iou            = TP / (TP + FP + FN)       undefined (None) when the image has no footpath
  precision      = TP / (TP + FP)            in target or prediction (or no prediction)
  recall         = TP / (TP + FN)
Overall: the same formulas on the counts summed over all images ("pooled"), and the mean of the
per-image values over the images where each is defined ("mean_per_image").
"""

import numpy as np

from . import IGNORE

NAMES = ("pixel_accuracy", "iou", "precision", "recall")


def counts(pred, target):
    """pred: bool (or 0/nonzero) HxW; target: uint8 HxW of 0, 1, IGNORE -> dict of counts."""
    pred = np.asarray(pred).astype(bool)
    target = np.asarray(target)
    if pred.shape != target.shape:
        raise ValueError("prediction %s and target %s differ in size" % (pred.shape, target.shape))
    valid = target != IGNORE
    pos = target == 1
    tp = int(np.count_nonzero(pred & pos))
    fp = int(np.count_nonzero(pred & valid & ~pos))
    fn = int(np.count_nonzero(~pred & pos))
    tn = int(np.count_nonzero(~pred & valid & ~pos))
    return {"tp": tp, "fp": fp, "fn": fn, "tn": tn, "ignored": int(target.size - valid.sum())}


def _ratio(num, den):
    return None if den == 0 else num / den


def scores(c):
    n = c["tp"] + c["fp"] + c["fn"] + c["tn"]
    return {
        "pixel_accuracy": _ratio(c["tp"] + c["tn"], n),
        "iou": _ratio(c["tp"], c["tp"] + c["fp"] + c["fn"]),
        "precision": _ratio(c["tp"], c["tp"] + c["fp"]),
        "recall": _ratio(c["tp"], c["tp"] + c["fn"]),
    }


class Accumulator:
    def __init__(self):
        self.per_image = []   # (name, counts, scores)
        self.total = {"tp": 0, "fp": 0, "fn": 0, "tn": 0, "ignored": 0}

    def add(self, name, pred, target):
        return self.add_counts(name, counts(pred, target))

    def add_counts(self, name, c):
        """One image's counts (metrics.counts), for adding one image to several accumulators."""
        s = scores(c)
        self.per_image.append((name, c, s))
        for k in self.total:
            self.total[k] += c[k]
        return s

    def summary(self):
        means = {}
        for k in NAMES:
            vals = [s[k] for _, _, s in self.per_image if s[k] is not None]
            means[k] = float(np.mean(vals)) if vals else None
            means[k + "_images"] = len(vals)
        return {"images": len(self.per_image), "counts": dict(self.total),
                "pooled": scores(self.total), "mean_per_image": means}
