"""Dataset folders: the format, label maps, bad input named by file, augmentation."""

import os

import cv2
import numpy as np
import pytest

from seg_fixtures import write_dataset
from segmentation_tools import IGNORE
from segmentation_tools import data as D
from segmentation_tools import train as T


def test_scan_and_splits(tiny_dataset):
    all_ = D.scan(tiny_dataset)
    assert [s.stem for s in all_] == ["frame_%03d" % i for i in range(6)]
    assert all_[2].image.endswith(".jpg")
    train = D.scan(tiny_dataset, "train")
    val = D.scan(tiny_dataset, "val")
    assert [s.stem for s in val] == ["frame_002", "frame_005"]
    assert len(train) == 4


def test_label_maps():
    m = D.LabelMap()                       # default 0:0,1:1,255:1
    mask = np.array([[0, 1, 255]], np.uint8)
    assert m.apply(mask).tolist() == [[0, 1, 1]]
    with pytest.raises(D.DatasetError, match=r"\[7\]"):
        m.apply(np.array([[0, 7]], np.uint8))
    cam = D.LabelMap("4:1,11:ignore,*:0")
    assert cam.apply(np.array([[4, 11, 3, 0]], np.uint8)).tolist() == [[1, IGNORE, 0, 0]]
    for bad in ("4:2", "4", "300:1", "x:1"):
        with pytest.raises(ValueError):
            D.LabelMap(bad)
    root, split, lmap = D.parse_spec("/d;split=val;labels=4:1,*:0")
    assert (root, split, lmap.text) == ("/d", "val", "4:1,*:0")
    with pytest.raises(ValueError, match="unknown option"):
        D.parse_spec("/d;splt=val")


def test_missing_masks_named(tiny_dataset):
    os.remove(os.path.join(tiny_dataset, "masks", "frame_001.png"))
    os.remove(os.path.join(tiny_dataset, "masks", "frame_004.png"))
    with pytest.raises(D.DatasetError) as e:
        D.scan(tiny_dataset)
    msg = str(e.value)
    assert "images without a mask" in msg and "(2)" in msg
    assert "frame_001.png" in msg and "frame_004.png" in msg


def test_orphan_masks_named(tiny_dataset):
    cv2.imwrite(os.path.join(tiny_dataset, "masks", "stray.png"), np.zeros((4, 4), np.uint8))
    with pytest.raises(D.DatasetError, match="masks without an image.*stray.png"):
        D.scan(tiny_dataset)


def test_size_mismatch_named(tiny_dataset):
    cv2.imwrite(os.path.join(tiny_dataset, "masks", "frame_003.png"), np.zeros((10, 20), np.uint8))
    with pytest.raises(D.DatasetError) as e:
        D.scan(tiny_dataset)
    assert "size mismatch" in str(e.value)
    assert "frame_003.png (image 96x72, mask 20x10)" in str(e.value)


def test_unknown_label_values_named(tiny_dataset):
    m = cv2.imread(os.path.join(tiny_dataset, "masks", "frame_000.png"), cv2.IMREAD_GRAYSCALE)
    m[0, :3] = (7, 9, 128)
    cv2.imwrite(os.path.join(tiny_dataset, "masks", "frame_000.png"), m)
    with pytest.raises(D.DatasetError) as e:
        D.scan(tiny_dataset)
    assert "frame_000.png (values 7,9,128)" in str(e.value)
    assert "not in the label map" in str(e.value)
    D.scan(tiny_dataset, label_map=D.LabelMap("255:1,*:0"))      # a '*' accepts them


def test_colour_mask_named(tiny_dataset):
    cv2.imwrite(os.path.join(tiny_dataset, "masks", "frame_001.png"), np.zeros((72, 96, 3), np.uint8))
    with pytest.raises(D.DatasetError, match="not one 8-bit channel.*frame_001.png"):
        D.scan(tiny_dataset)


def test_split_without_file(tmp_path):
    root = write_dataset(str(tmp_path / "d"), n=2, splits=False)
    with pytest.raises(D.DatasetError, match="no splits.txt"):
        D.scan(root, "train")


def test_train_cli_reports_bad_dataset(tiny_dataset, tmp_path, capsys):
    os.remove(os.path.join(tiny_dataset, "masks", "frame_001.png"))
    rc = T.main(["--data", tiny_dataset, "--output", str(tmp_path / "out"), "--height", "64", "--width", "96",
                 "--no-progress"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "frame_001.png" in err
    assert "frame_001.png" in (tmp_path / "out" / "train.log").read_text()


def test_augmentation_deterministic_and_aligned():
    img = np.zeros((64, 96, 3), np.uint8)
    img[:, :30] = 200                    # bright left band ...
    target = np.zeros((64, 96), np.uint8)
    target[:, :30] = 1                   # ... is the footpath
    aug = D.Augmenter()
    a1 = aug(img, target, D.sample_rng(3, 1, 5))
    a2 = aug(img, target, D.sample_rng(3, 1, 5))
    assert np.array_equal(a1[0], a2[0]) and np.array_equal(a1[1], a2[1])
    b = aug(img, target, D.sample_rng(4, 1, 5))
    assert not np.array_equal(a1[0], b[0])
    # flips only (no crop, shadow, photometric): exactly mirrored, image and mask together
    flip = D.Augmenter(flip_p=1.0, photometric_p=0.0, shadow_p=0.0, crop_min_scale=1.0)
    fi, ft = flip(img, target, D.sample_rng(0, 0, 0))
    assert np.array_equal(fi, img[:, ::-1]) and np.array_equal(ft, target[:, ::-1])
    # about half the samples flipped with the default 0.5
    half = D.Augmenter(photometric_p=0.0, shadow_p=0.0, crop_min_scale=1.0)
    flipped = sum(half(img, target, D.sample_rng(0, 0, i))[1][0, -1] == 1 for i in range(400))
    assert 160 < flipped < 240
    # crops keep the mask aligned with the image; shadows only darken
    crop = D.Augmenter(flip_p=0.0, photometric_p=0.0, shadow_p=0.0, crop_min_scale=0.6)
    for i in range(20):
        ci, ct = crop(img, target, D.sample_rng(1, 0, i))
        # (bilinear image vs nearest mask may differ by one column at the band's edge)
        assert np.count_nonzero((ct == 1) != (ci[..., 0] > 100)) <= ct.shape[0]
    sh = D.shadow(np.full((64, 96, 3), 200, np.uint8), np.random.default_rng(2))
    assert sh.max() <= 200 and sh.min() < 160
