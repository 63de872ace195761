"""scripts/make_dataset: image/mask pairs in the training tools' folder format, the mask the
segmentation pass's footpath, deterministic by seed, and the scenario filter of the test sets."""
import math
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
    # Generated evaluation worlds (evaluate_navigation --random-worlds) by name, for test sets of
    # the places the navigation is measured in.
    assert md.select_scenarios(known, "random_outdoor_938,indoor_glass") == ["random_outdoor_938", "indoor_glass"]
    with pytest.raises(SystemExit, match="unknown scenario.*random_street_3"):
        md.select_scenarios(known, "random_street_3")


def run(out, *args):
    subprocess.run([sys.executable, SCRIPT, "--out", str(out), "--width", "160", "--height", "96", *args],
                   check=True, capture_output=True)


def test_pairs_masks_splits_and_determinism(tmp_path):
    run(tmp_path / "a", "--kind", "scenarios", "--scenarios", "outdoor_grass", "--count", "4", "--seed", "3")
    run(tmp_path / "b", "--kind", "scenarios", "--scenarios", "outdoor_grass", "--count", "4", "--seed", "3")
    names = sorted(os.listdir(tmp_path / "a" / "images"))
    assert len(names) == 4 and names == sorted(os.listdir(tmp_path / "a" / "masks"))
    lines = (tmp_path / "a" / "splits.txt").read_text().split("\n")[:-1]
    assert (sorted(line.split()[1] + ".png" for line in lines) == names and
            all(line.split()[0] in ("train", "val") for line in lines))
    sources = (tmp_path / "a" / "sources.txt").read_text().split("\n")[:-1]
    assert sorted(line.split()[0] + ".png" for line in sources) == names
    assert {line.split()[1] for line in sources} == {"outdoor_grass"}
    for n in names:
        img = cv2.imread(str(tmp_path / "a" / "images" / n))
        mask = cv2.imread(str(tmp_path / "a" / "masks" / n), cv2.IMREAD_UNCHANGED)
        assert img.shape == (96, 160, 3) and mask.shape == (96, 160)
        assert set(np.unique(mask)) <= {0, 255} and (mask == 255).any()  # the robot stands on the path
        assert (cv2.imread(str(tmp_path / "b" / "images" / n)) == img).all()
        assert (cv2.imread(str(tmp_path / "b" / "masks" / n), cv2.IMREAD_UNCHANGED) == mask).all()


def test_grounds_keep_only_worlds_of_those_grounds(tmp_path):
    """--grounds soil,mulch: every image comes from a random outdoor world of that ground (the
    seeds of the others skipped, so the worlds kept are those of the same seeds without the
    option); an unknown material or --kind scenarios is refused with the known names."""
    run(tmp_path / "a", "--kind", "outdoor", "--grounds", "soil,mulch", "--count", "6", "--per-world", "1",
        "--seed", "9")
    from footpath_nav.sim.world import random_world
    worlds = [line.split()[1] for line in (tmp_path / "a" / "sources.txt").read_text().split("\n")[:-1]]
    assert len(worlds) == 6 and len(set(worlds)) == 6
    grounds = [random_world("outdoor", int(w.rsplit("_", 1)[1]))["ground"] for w in worlds]
    assert set(grounds) <= {"soil", "mulch"}
    skipped = [s for s in range(9 * 100003, max(int(w.rsplit("_", 1)[1]) for w in worlds))
               if "random_outdoor_%d" % s not in worlds]
    assert skipped and all(random_world("outdoor", s)["ground"] not in ("soil", "mulch") for s in skipped)
    for bad, msg in ((("--grounds", "sand"), "--grounds: unknown material(s) sand; known: asphalt"),
                     (("--grounds", "soil", "--kind", "scenarios"), "does not apply to --kind scenarios")):
        r = subprocess.run([sys.executable, SCRIPT, "--out", str(tmp_path / "c"), *bad], capture_output=True, text=True)
        assert r.returncode == 2 and msg in r.stderr, r.stderr


def test_near_obstacle_views_of_furniture_and_panes(tmp_path):
    """--furniture/--walkers/--near-obstacles: views set close to a piece or a pane across the
    corridor look at it (more of the picture is background than in views from along the route, in
    the same worlds); targets are the furniture and the panes across, not the glass side walls;
    the same seed gives the same files; a fraction outside [0, 1] is refused."""
    args = ("--kind", "indoor", "--count", "6", "--per-world", "3", "--seed", "4", "--glass-doors", "2",
            "--furniture", "8", "--walkers", "1")
    run(tmp_path / "a", *args, "--near-obstacles", "1")
    run(tmp_path / "b", *args, "--near-obstacles", "1")
    run(tmp_path / "route", *args)

    def background(d):
        return [(cv2.imread(str(d / "masks" / n), cv2.IMREAD_UNCHANGED) == 0).mean()
                for n in sorted(os.listdir(d / "masks"))]
    near, along = background(tmp_path / "a"), background(tmp_path / "route")
    assert len(near) == len(along) == 6
    assert np.mean(near) > np.mean(along) + 0.1
    for n in sorted(os.listdir(tmp_path / "a" / "masks")):
        for sub in ("images", "masks"):
            assert (cv2.imread(str(tmp_path / "a" / sub / n)) == cv2.imread(str(tmp_path / "b" / sub / n))).all()
    md = load()
    from footpath_nav.sim.world import random_world
    from footpath_nav.sim.groundtruth import Route
    w = random_world("indoor", 7, glass_doors=2, furniture=4)
    route = Route(w["route"])
    targets = md.obstacle_targets(w, route)
    assert sum(k == "pane" for k, _ in targets) == 2  # the leaves across, not the glass side walls
    assert sum(k == "solid" for k, _ in targets) >= 4
    import random
    rng = random.Random(0)
    for t in targets:
        x, y, yaw = md.near_pose(rng, t, route)
        tx, ty = t[1]["pos"] if t[0] == "solid" else np.add(t[1]["p0"], t[1]["p1"]) / 2
        assert math.hypot(tx - x, ty - y) < 2.5 + (math.dist(t[1]["p0"], t[1]["p1"]) / 2 if t[0] == "pane" else 0)
    r = subprocess.run([sys.executable, SCRIPT, "--out", str(tmp_path / "c"), "--near-obstacles", "1.5"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "--near-obstacles must be a fraction in [0, 1]" in r.stderr


def test_photo_textures_change_the_images_not_the_masks(tmp_path):
    """--photo-textures: the outdoor paths wear the tiles (other pixels than without), the masks and
    the worlds' layouts stay those of the same seed without them; a folder without tiles is refused."""
    tiles = tmp_path / "tiles" / "pavement"
    os.makedirs(tiles)
    cv2.imwrite(str(tiles / "a_0.png"), np.full((16, 16, 3), (0, 0, 255), np.uint8))
    args = ("--kind", "outdoor", "--count", "2", "--per-world", "2", "--seed", "6")
    run(tmp_path / "plain", *args)
    run(tmp_path / "photo", *args, "--photo-textures", str(tmp_path / "tiles"), "--photo-p", "1")
    names = sorted(os.listdir(tmp_path / "plain" / "masks"))
    changed = 0
    for n in names:
        m0 = cv2.imread(str(tmp_path / "plain" / "masks" / n), cv2.IMREAD_UNCHANGED)
        m1 = cv2.imread(str(tmp_path / "photo" / "masks" / n), cv2.IMREAD_UNCHANGED)
        assert (m0 == m1).all()
        i0 = cv2.imread(str(tmp_path / "plain" / "images" / n)).astype(int)
        i1 = cv2.imread(str(tmp_path / "photo" / "images" / n)).astype(int)
        changed += int((np.abs(i0 - i1).sum(axis=2)[m0 == 255] > 30).mean() > 0.5)
    assert changed == len(names)
    r = subprocess.run([sys.executable, SCRIPT, "--out", str(tmp_path / "x"), "--photo-textures", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "make_photo_textures" in r.stderr
