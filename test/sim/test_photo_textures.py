"""Textures cut from labelled real photographs (footpath_nav.sim.photo_textures,
scripts/make_photo_textures, make_dataset --photo-textures): squares wholly inside a class, ground
from the lower half, held-out frames kept out, tiles rendered on the world's materials without
changing any label."""
import os
import random
import subprocess
import sys

import cv2
import numpy as np
import pytest

from footpath_nav.sim.photo_textures import (PhotoTextureError, PhotoTextures, apply_photo_textures, cut_frame,
                                             parse_classes, square_patches)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# BGR colours of a fake labelled frame's classes.
COLOURS = {1: (40, 60, 200), 3: (90, 90, 90), 4: (200, 160, 30), 5: (20, 160, 20)}


def fake_frame(h=120, w=160):
    """Building (1) top left, vegetation (5) top right, road (3) bottom left, pavement (4) bottom
    right, a thin pavement strip in the top row band; each class its own colour."""
    labels = np.full((h, w), 11, np.uint8)
    labels[0:55, 0:70] = 1
    labels[0:55, 90:160] = 5
    labels[70:120, 0:70] = 3
    labels[65:120, 90:160] = 4
    labels[0:6, 70:90] = 4  # a strip in the upper half: no pavement tile from it
    img = np.zeros((h, w, 3), np.uint8)
    for value, colour in COLOURS.items():
        img[labels == value] = colour
    return img, labels


def test_square_patches_lie_wholly_inside_and_largest_first():
    mask = np.zeros((100, 100), bool)
    mask[10:40, 10:40] = True   # a 30 px square
    mask[60:70, 0:100] = True   # a 10 px bar
    mask[75:95, 50:70] = True   # a 20 px square
    patches = square_patches(mask, min_side=15, max_patches=5)
    assert [p[2] for p in patches] == [29, 19]  # odd sides about a centre pixel; the bar is too thin
    for x0, y0, side in patches:
        assert mask[y0:y0 + side, x0:x0 + side].all()
    assert square_patches(mask, min_side=15, max_patches=5, rows=(50, 100))[0][2] == 19


def test_cut_frame_takes_ground_from_the_lower_half_and_each_class_pure():
    img, labels = fake_frame()
    tiles = cut_frame(img, labels, parse_classes("pavement=4,road=3,vegetation=5,building=1"), min_side=20,
                      max_patches=1, size=32)
    groups = {"pavement": 4, "road": 3, "vegetation": 5, "building": 1}
    assert set(tiles) == set(groups)
    for group, value in groups.items():
        (t,) = tiles[group]
        assert t.shape == (32, 32, 3)
        assert (np.abs(t.astype(int) - COLOURS[value]).max()) == 0, group
    # Pavement only in the upper half: none.
    labels2 = labels.copy()
    labels2[60:] = 11
    assert "pavement" not in cut_frame(img, labels2, parse_classes("pavement=4"), min_side=5)
    with pytest.raises(PhotoTextureError, match="differ in size"):
        cut_frame(img[:50], labels, parse_classes("road=3"))
    with pytest.raises(PhotoTextureError, match="GROUP=VALUE"):
        parse_classes("grass=7")


def write_tiles(root, colours):
    for group, colour in colours.items():
        os.makedirs(os.path.join(root, group), exist_ok=True)
        cv2.imwrite(os.path.join(root, group, "a_0.png"), np.full((16, 16, 3), colour, np.uint8))


def test_library_and_which_materials_wear_photos(tmp_path):
    with pytest.raises(PhotoTextureError, match="make_photo_textures"):
        PhotoTextures(str(tmp_path))
    write_tiles(str(tmp_path), {"pavement": (0, 0, 255), "building": (255, 0, 0)})
    lib = PhotoTextures(str(tmp_path))
    assert lib.count() == {"pavement": 1, "building": 1}
    from footpath_nav.sim.world import random_world
    w = random_world("outdoor", 3)
    changed = apply_photo_textures(w, lib, random.Random(0), p=1.0)
    assert changed == ["brick", "building", "concrete", "gravel", "paving"]  # no road or plant tiles here
    assert all(w["materials"][m]["texture_file"].startswith(str(tmp_path)) for m in changed)
    assert "texture_file" not in w["materials"]["lawn"]
    assert apply_photo_textures(random_world("outdoor", 3), lib, random.Random(0), p=0.0) == []
    assert apply_photo_textures(random_world("indoor", 3), lib, random.Random(0), p=1.0) == []


def test_rendered_path_wears_the_tile_and_labels_do_not_change(tmp_path):
    from footpath_nav.sim import load_world
    from footpath_nav.sim.core import LABEL_FOOTPATH, Simulator
    write_tiles(str(tmp_path), {"pavement": (0, 0, 255)})  # pure red (BGR)
    frames = []
    for photos in (False, True):
        w = load_world("outdoor_grass", pedestrians=False)
        if photos:
            assert "concrete" in apply_photo_textures(w, PhotoTextures(str(tmp_path)), random.Random(0), p=1.0)
        sim = Simulator(w, 160, 96, noise=False, lidar=False, seed=1)
        sim.set_robot_pose(3.0, 0.0, 0.0)
        frames.append(sim.camera_frame())
        sim.close()
    plain, photo = frames
    assert (plain["label"] == photo["label"]).all()
    path = photo["label"] == LABEL_FOOTPATH
    assert path.mean() > 0.2
    rgb = photo["rgb"][path].astype(float)
    assert (rgb[:, 0] > rgb[:, 1] + 40).mean() > 0.9  # red, lit
    grey = plain["rgb"][path].astype(float)
    assert (grey[:, 0] > grey[:, 1] + 40).mean() < 0.05


def test_make_photo_textures_keeps_held_out_frames_out(tmp_path):
    data = tmp_path / "cam"
    for sub in ("images", "masks"):
        os.makedirs(data / sub)
    img, labels = fake_frame()
    for stem in ("0001TP_000010", "0006R0_000020"):
        cv2.imwrite(str(data / "images" / (stem + ".jpg")), img)
        cv2.imwrite(str(data / "masks" / (stem + ".png")), labels)
    (data / "splits.txt").write_text("train 0001TP_000010\ntrain 0006R0_000020\n")
    out = tmp_path / "tiles"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "make_photo_textures"),
                        "--data", f"{data};split=train;exclude=0006R0", "--out", str(out), "--min-side", "20",
                        "--per-frame", "1"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "1 frames" in r.stdout
    files = sorted(os.path.relpath(os.path.join(d, f), out) for d, _, fs in os.walk(out) for f in fs)
    assert files == ["building/0001TP_000010_0.png", "pavement/0001TP_000010_0.png", "road/0001TP_000010_0.png",
                     "vegetation/0001TP_000010_0.png"]
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "make_photo_textures"),
                        "--data", f"{data};split=train", "--out", str(out), "--classes", "grass=3"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "grass=3" in r.stderr
