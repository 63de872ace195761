"""scripts/make_dataset: image/mask pairs in the training tools' folder format, the mask the
segmentation pass's footpath, deterministic by seed, and the scenario filter of the test sets."""
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest
from script_module import load_script

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "make_dataset")


def load():
    return load_script("make_dataset")


def test_scenario_filter_by_kind_and_name():
    md = load()
    known = ["indoor_glass", "outdoor_grass", "outdoor_shadows"]
    assert md.select_scenarios(known, "") == known
    assert md.select_scenarios(known, "outdoor") == ["outdoor_grass", "outdoor_shadows"]
    assert md.select_scenarios(known, "indoor_glass") == ["indoor_glass"]
    with pytest.raises(SystemExit, match="unknown scenario.*nope.*known: indoor_glass"):
        md.select_scenarios(known, "outdoor_grass,nope")


def run(out, *args):
    subprocess.run([sys.executable, SCRIPT, "--out", str(out), "--width", "160", "--height", "96", *args],
                   check=True, capture_output=True)


def test_pairs_masks_splits_and_determinism(tmp_path):
    run(tmp_path / "a", "--kind", "scenarios", "--scenarios", "outdoor_grass", "--count", "4", "--seed", "3")
    run(tmp_path / "b", "--kind", "scenarios", "--scenarios", "outdoor_grass", "--count", "4", "--seed", "3")
    names = sorted(os.listdir(tmp_path / "a" / "images"))
    assert len(names) == 4 and names == sorted(os.listdir(tmp_path / "a" / "masks"))
    lines = (tmp_path / "a" / "splits.txt").read_text().split("\n")[:-1]
    assert sorted(l.split()[1] + ".png" for l in lines) == names and all(l.split()[0] in ("train", "val") for l in lines)
    for n in names:
        img = cv2.imread(str(tmp_path / "a" / "images" / n))
        mask = cv2.imread(str(tmp_path / "a" / "masks" / n), cv2.IMREAD_UNCHANGED)
        assert img.shape == (96, 160, 3) and mask.shape == (96, 160)
        assert set(np.unique(mask)) <= {0, 255} and (mask == 255).any()  # the robot stands on the path
        assert (cv2.imread(str(tmp_path / "b" / "images" / n)) == img).all()
        assert (cv2.imread(str(tmp_path / "b" / "masks" / n), cv2.IMREAD_UNCHANGED) == mask).all()
