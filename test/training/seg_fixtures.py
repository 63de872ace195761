"""Helpers of the segmentation tool tests: tiny hand-made dataset folders (imported by
conftest.py and the tests; not named conftest so that it never clashes with test/sim's)."""

import os

import cv2
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(REPO, "scripts")


def scene(seed, w=96, h=72):
    """A grey path on green grass; mask 255 on the path."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w, 3), np.uint8)
    img[:] = (40 + rng.integers(0, 30), 120 + rng.integers(0, 40), 30)      # RGB grass
    mask = np.zeros((h, w), np.uint8)
    x0 = int(rng.integers(w // 4, w // 2))
    pts = np.array([[x0, h - 1], [x0 + w // 3, h - 1], [w // 2 + 4, h // 3], [w // 2 - 4, h // 3]], np.int32)
    cv2.fillPoly(mask, [pts], 255)
    grey = 110 + int(rng.integers(0, 40))
    img[mask > 0] = (grey, grey, grey)
    img = np.clip(img.astype(np.int16) + rng.integers(-8, 9, img.shape), 0, 255).astype(np.uint8)
    return img, mask


def write_dataset(root, n=6, w=96, h=72, jpg_every=3, splits=True):
    os.makedirs(os.path.join(root, "images"), exist_ok=True)
    os.makedirs(os.path.join(root, "masks"), exist_ok=True)
    lines = []
    for i in range(n):
        img, mask = scene(i, w, h)
        stem = "frame_%03d" % i
        ext = ".jpg" if jpg_every and i % jpg_every == jpg_every - 1 else ".png"
        cv2.imwrite(os.path.join(root, "images", stem + ext), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        cv2.imwrite(os.path.join(root, "masks", stem + ".png"), mask)
        lines.append("%s %s" % ("val" if i % 3 == 2 else "train", stem))
    if splits:
        with open(os.path.join(root, "splits.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
    return root
