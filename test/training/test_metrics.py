"""Metrics on hand-made masks with answers worked out by hand."""

import json

import cv2
import numpy as np
import pytest

from footpath_nav.segmentation_tools import IGNORE
from footpath_nav.segmentation_tools import evaluate as E
from footpath_nav.segmentation_tools.metrics import Accumulator, counts, scores

# 4x4 target (1 footpath, 0 background, 255 ignore) and prediction; worked out by hand:
#   target       pred
#   1 1 0 0      1 0 0 1
#   1 1 0 0      1 1 0 0
#   0 0 0 0      1 0 0 0
#   x x 0 0      1 1 0 0      (x = ignore: left out whatever is predicted there)
TARGET = np.array([[1, 1, 0, 0], [1, 1, 0, 0], [0, 0, 0, 0], [IGNORE, IGNORE, 0, 0]], np.uint8)
PRED = np.array([[1, 0, 0, 1], [1, 1, 0, 0], [1, 0, 0, 0], [1, 1, 0, 0]], bool)
# TP = 3 (0,0),(1,0),(1,1); FN = 1 (0,1); FP = 2 (0,3),(2,0); TN = 14 - 6 = 8
EXPECTED = {"tp": 3, "fp": 2, "fn": 1, "tn": 8, "ignored": 2}


def test_counts_and_scores_by_hand():
    c = counts(PRED, TARGET)
    assert c == EXPECTED
    s = scores(c)
    assert s["pixel_accuracy"] == pytest.approx(11 / 14)
    assert s["iou"] == pytest.approx(3 / 6)
    assert s["precision"] == pytest.approx(3 / 5)
    assert s["recall"] == pytest.approx(3 / 4)


def test_undefined_scores_are_none():
    empty_target = np.zeros((3, 3), np.uint8)
    s = scores(counts(np.zeros((3, 3), bool), empty_target))       # nothing to find, nothing found
    assert s["pixel_accuracy"] == 1.0
    assert s["iou"] is None and s["precision"] is None and s["recall"] is None
    s = scores(counts(np.ones((3, 3), bool), empty_target))        # all false positives
    assert s["pixel_accuracy"] == 0.0 and s["iou"] == 0.0 and s["precision"] == 0.0 and s["recall"] is None
    all_ignored = np.full((2, 2), IGNORE, np.uint8)
    assert scores(counts(np.ones((2, 2), bool), all_ignored))["pixel_accuracy"] is None


def test_size_mismatch_raises():
    with pytest.raises(ValueError, match="differ in size"):
        counts(np.zeros((2, 3), bool), np.zeros((3, 2), np.uint8))


def test_pooled_and_mean_per_image():
    acc = Accumulator()
    acc.add("a", PRED, TARGET)                                   # IoU 0.5, acc 11/14
    perfect = np.zeros((4, 4), np.uint8)
    perfect[:2, :] = 1
    acc.add("b", perfect.astype(bool), perfect)                  # IoU 1, acc 1
    sm = acc.summary()
    assert sm["counts"] == {"tp": 3 + 8, "fp": 2, "fn": 1, "tn": 8 + 8, "ignored": 2}
    assert sm["pooled"]["iou"] == pytest.approx(11 / 14)
    assert sm["pooled"]["pixel_accuracy"] == pytest.approx(27 / 30)
    assert sm["pooled"]["precision"] == pytest.approx(11 / 13)
    assert sm["pooled"]["recall"] == pytest.approx(11 / 12)
    assert sm["mean_per_image"]["iou"] == pytest.approx(0.75)
    assert sm["mean_per_image"]["pixel_accuracy"] == pytest.approx((11 / 14 + 1) / 2)


def test_evaluate_cli_on_prediction_folder(tmp_path, capsys):
    """The CLI end to end: CamVid-style class masks with a label map, predictions as PNGs."""
    root = tmp_path / "gt"
    (root / "images").mkdir(parents=True)
    (root / "masks").mkdir()
    pred_dir = tmp_path / "pred"
    pred_dir.mkdir()
    # CamVid classes: 4 = pavement (footpath), 11 = unlabelled (ignore), others background.
    camvid = np.where(TARGET == 1, 4, np.where(TARGET == IGNORE, 11, 3)).astype(np.uint8)
    for stem, gt, pred in (("a", camvid, PRED), ("b", np.full((4, 4), 3, np.uint8), np.zeros((4, 4), bool))):
        cv2.imwrite(str(root / "images" / (stem + ".png")), np.zeros((4, 4, 3), np.uint8))
        cv2.imwrite(str(root / "masks" / (stem + ".png")), gt)
        cv2.imwrite(str(pred_dir / (stem + ".png")), pred.astype(np.uint8) * 255)
    out = tmp_path / "eval.json"
    csv_path = tmp_path / "per_image.csv"
    rc = E.main(["--predictions", str(pred_dir), "--data", "%s;labels=4:1,11:ignore,*:0" % root,
                 "--json", str(out), "--per-image", str(csv_path)])
    assert rc == 0
    res = json.loads(out.read_text())
    per = {r["image"]: r for r in res["per_image"]}
    assert per["a"]["iou"] == pytest.approx(0.5) and per["a"]["recall"] == pytest.approx(0.75)
    assert per["b"]["iou"] is None and per["b"]["pixel_accuracy"] == 1.0
    assert res["overall"]["pooled"]["pixel_accuracy"] == pytest.approx((11 + 16) / 30)
    assert res["overall"]["pooled"]["iou"] == pytest.approx(0.5)
    assert res["overall"]["mean_per_image"]["iou_images"] == 1
    assert "a," in csv_path.read_text()
    assert "overall (2 images)" in capsys.readouterr().out
    # --by-source pools per world (make_dataset's sources.txt); without the file it says how to get one.
    assert E.main(["--predictions", str(pred_dir), "--data", "%s;labels=4:1,11:ignore,*:0" % root,
                   "--by-source", "--quiet"]) == 2
    assert "sources.txt" in capsys.readouterr().err
    (root / "sources.txt").write_text("a garden\nb hall\n")
    rc = E.main(["--predictions", str(pred_dir), "--data", "%s;labels=4:1,11:ignore,*:0" % root,
                 "--by-source", "--quiet", "--json", str(out)])
    assert rc == 0
    res = json.loads(out.read_text())
    assert res["sources"]["garden"]["pooled"]["iou"] == pytest.approx(0.5)
    assert res["sources"]["garden"]["pooled"]["pixel_accuracy"] == pytest.approx(11 / 14)
    assert res["sources"]["hall"]["pooled"]["pixel_accuracy"] == 1.0
    assert "source garden (1 images)" in capsys.readouterr().out
    (root / "sources.txt").write_text("a garden\n")
    assert E.main(["--predictions", str(pred_dir), "--data", "%s;labels=4:1,11:ignore,*:0" % root,
                   "--by-source", "--quiet"]) == 2
    assert "does not name the world of 1 images (b)" in capsys.readouterr().err


def test_evaluate_cli_names_missing_prediction(tmp_path, capsys, tiny_dataset):
    rc = E.main(["--predictions", str(tmp_path), "--data", tiny_dataset, "--quiet"])
    assert rc == 2
    assert "frame_000.png" in capsys.readouterr().err
