"""Dataset folders: the format, label maps, bad input named by file, augmentation."""

import os

import cv2
import numpy as np
import pytest

from seg_fixtures import write_dataset
from footpath_nav.segmentation_tools import IGNORE
from footpath_nav.segmentation_tools import data as D
from footpath_nav.segmentation_tools import train as T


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
    ds = D.parse_spec("/d;split=val;labels=4:1,*:0;prefix=0006R0|0001TP;horizon=0.45")
    assert (ds.root, ds.split, ds.label_map.text, ds.horizon) == ("/d", "val", "4:1,*:0", 0.45)
    assert ds.keep("0006R0_f1") and ds.keep("0001TP_2") and not ds.keep("0016E5_1")
    ex = D.parse_spec("/d;exclude=0006R0")
    assert not ex.keep("0006R0_f1") and ex.keep("0016E5_1") and ex.label_map.text == D.DEFAULT_LABEL_MAP
    for bad in ("/d;horizon=1.5", "/d;horizon=x"):
        with pytest.raises(ValueError, match="horizon"):
            D.parse_spec(bad)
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


def street(h=64, w=96, horizon=0.45):
    """A dashboard view: sky above the horizon row, road in the middle, pavement strips at both sides
    below it (footpath), as CamVid frames are."""
    img = np.zeros((h, w, 3), np.uint8)
    target = np.zeros((h, w), np.uint8)
    vh = int(horizon * h)
    img[:vh] = (150, 180, 230)
    for y in range(vh, h):
        half = (y - vh) / float(h - vh) * w / 2.0
        img[y] = (90, 90, 90)
        left, right = int(w / 2 - half), int(w / 2 + half)
        img[y, :left], img[y, right:] = (200, 170, 140), (200, 170, 140)
        target[y, :left], target[y, right:] = 1, 1
    return img, target, vh


def test_viewpoint_warp_looks_down_from_a_low_camera():
    img, target, vh = street()
    above = []
    for i in range(30):
        wi, wt = D.viewpoint(img, target, np.random.default_rng(i), 0.45)
        assert wi.shape == img.shape and wt.shape == target.shape
        assert set(np.unique(wt)) <= {0, 1, IGNORE}
        # the horizon comes up: at most 12 % of the height (scaled) of sky stays above it
        sky_rows = int(np.argmax((np.abs(wi.astype(int) - (150, 180, 230)).sum(2) > 30).any(1)))
        above.append(sky_rows)
        # the image and the target move together: pavement colour where the target says footpath
        fp = wt == 1
        assert fp.any() and (np.abs(wi[fp].astype(int) - (200, 170, 140)).sum(1) < 60).mean() > 0.9
    assert max(above) <= 0.12 * 64 / (1 - 0.45) + 2
    a = D.viewpoint(img, target, np.random.default_rng(5), 0.45)
    b = D.viewpoint(img, target, np.random.default_rng(5), 0.45)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    # only specs that say where their horizon is are warped
    aug = D.Augmenter(flip_p=0.0, photometric_p=0.0, shadow_p=0.0, crop_min_scale=1.0, viewpoint_p=1.0)
    same = aug(img, target, D.sample_rng(0, 0, 0))
    assert np.array_equal(same[0], img)
    assert not np.array_equal(aug(img, target, D.sample_rng(0, 0, 0), horizon=0.45)[0], img)


def test_aimed_viewpoint_puts_the_camera_on_the_pavement():
    # pavement at both sides of a road: a random sideways step leaves the road under the camera;
    # the aimed step brings pavement into the lower half's middle, as a robot on it sees it (the
    # nearest rows have no source in a dashboard frame: IGNORE)
    img, target, vh = street()

    def centre_bottom(wt):
        h, w = wt.shape
        mid = wt[h // 2:, int(0.4 * w):int(0.6 * w)]
        return mid[mid != IGNORE]
    aimed, random_step = [], []
    for i in range(30):
        wi, wt = D.viewpoint(img, target, np.random.default_rng(i), 0.45, aim=True)
        assert set(np.unique(wt)) <= {0, 1, IGNORE}
        fp = wt == 1
        assert fp.any() and (np.abs(wi[fp].astype(int) - (200, 170, 140)).sum(1) < 60).mean() > 0.9
        aimed.append((centre_bottom(wt) == 1).mean())
        random_step.append((centre_bottom(D.viewpoint(img, target, np.random.default_rng(i), 0.45)[1]) == 1).mean())
    assert np.median(aimed) > 0.5 and np.median(random_step) < 0.1
    # no footpath below the horizon: the random step
    road = np.zeros_like(target)
    a = D.viewpoint(img, road, np.random.default_rng(3), 0.45, aim=True)
    b = D.viewpoint(img, road, np.random.default_rng(3), 0.45)
    assert np.array_equal(a[0], b[0])
    # the Augmenter aims only when asked, and then draws the same as without for unaimed recipes
    plain = D.Augmenter(flip_p=0.0, photometric_p=0.0, shadow_p=0.0, crop_min_scale=1.0, viewpoint_p=1.0)
    assert plain.viewpoint_aim_p == 0.0
    aim = D.Augmenter(flip_p=0.0, photometric_p=0.0, shadow_p=0.0, crop_min_scale=1.0, viewpoint_p=1.0,
                      viewpoint_aim_p=1.0)
    pt = plain(img, target, D.sample_rng(0, 0, 1), horizon=0.45)[1]
    at = aim(img, target, D.sample_rng(0, 0, 1), horizon=0.45)[1]
    assert (centre_bottom(at) == 1).mean() > (centre_bottom(pt) == 1).mean()


def test_camera_effects_keep_the_frame():
    img, target, _ = street()
    outs = [D.camera_effects(img, np.random.default_rng(i)) for i in range(20)]
    assert all(o.shape == img.shape and o.dtype == np.uint8 for o in outs)
    assert sum(not np.array_equal(o, img) for o in outs) >= 15
    assert np.array_equal(D.camera_effects(img, np.random.default_rng(3)), outs[3])
    # the default Augmenter draws no camera effect, so earlier recipes are unchanged
    plain = D.Augmenter()
    assert plain.camera_p == 0.0 and plain.viewpoint_p == 0.0
