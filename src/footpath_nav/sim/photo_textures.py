"""Textures cut from real photographs by class (pavement, road, vegetation, building), for the
simulator's outdoor materials: procedural textures alone do not look like real ground to a
network trained on them. Patches are the largest squares lying wholly inside one class's pixels
of a labelled frame (CamVid's masks); the repeats meet at a seam, as slabs and turf meet at joints
(mirrored tiles were kaleidoscopes).

  library = PhotoTextures("output/photo_textures")
  apply_photo_textures(world, library, random.Random(seed), p=0.5)
"""
import os

import cv2
import numpy as np

# The outdoor materials that may wear a group's photographs; the others keep their procedural
# texture (no labelled photograph of lawn, mulch, soil or bark is here: CamVid's vegetation is
# trees and hedges, which suit the plants beside a path).
MATERIAL_GROUPS = {
    "concrete": "pavement", "paving": "pavement", "brick": "pavement", "gravel": "pavement",
    "asphalt": "road", "plant": "vegetation", "building": "building",
}

# CamVid's class indices (../shared/data/camvid/README.md) for each group.
CAMVID_CLASSES = {"pavement": (4,), "road": (3,), "vegetation": (5,), "building": (1,)}

# Ground classes are cut from the frame's lower half only, where the ground is seen nearest and
# least foreshortened.
GROUND_GROUPS = ("pavement", "road")


class PhotoTextureError(ValueError):
    pass


def parse_classes(text):
    """'pavement=4,road=3,vegetation=5,building=1' (several values: 'road=3+8') -> dict."""
    groups = {}
    for item in (t.strip() for t in text.split(",") if t.strip()):
        name, sep, values = item.partition("=")
        if not sep or name not in CAMVID_CLASSES:
            raise PhotoTextureError(f"--classes: '{item}' is not GROUP=VALUE with GROUP one of "
                                    f"{', '.join(CAMVID_CLASSES)}")
        try:
            groups[name] = tuple(int(v) for v in values.split("+"))
        except ValueError:
            raise PhotoTextureError(f"--classes: '{item}': values must be integers") from None
    return groups


def square_patches(mask, min_side, max_patches, rows=None):
    """Largest axis-aligned squares wholly inside mask (bool HxW), largest first, not overlapping:
    [(x0, y0, side)]. rows=(r0, r1) keeps to those rows."""
    inside = mask.astype(np.uint8)
    if rows is not None:
        inside[:rows[0]] = 0
        inside[rows[1]:] = 0
    out = []
    while len(out) < max_patches:
        # Chessboard distance to the nearest outside pixel: a square of half side d - 1 around
        # a pixel at distance d lies wholly inside. The border counts as outside.
        padded = np.pad(inside, 1)
        dist = cv2.distanceTransform(padded, cv2.DIST_C, 3)[1:-1, 1:-1]
        d = int(dist.max())
        side = 2 * d - 1
        if side < min_side:
            break
        cy, cx = np.unravel_index(int(np.argmax(dist)), dist.shape)
        x0, y0 = int(cx) - (d - 1), int(cy) - (d - 1)
        out.append((x0, y0, side))
        inside[y0:y0 + side, x0:x0 + side] = 0
    return out


def tile(patch, size):
    """patch -> size x size tile."""
    return cv2.resize(patch, (size, size), interpolation=cv2.INTER_AREA)


def cut_frame(image_bgr, labels, classes, min_side=40, max_patches=2, size=128):
    """One labelled frame -> {group: [tile]} (BGR uint8 tiles)."""
    if image_bgr.shape[:2] != labels.shape[:2]:
        raise PhotoTextureError("image %s and mask %s differ in size" % (image_bgr.shape[:2], labels.shape[:2]))
    h = labels.shape[0]
    tiles = {}
    for group, values in classes.items():
        rows = (h // 2, h) if group in GROUND_GROUPS else None
        for x0, y0, side in square_patches(np.isin(labels, values), min_side, max_patches, rows):
            tiles.setdefault(group, []).append(tile(image_bgr[y0:y0 + side, x0:x0 + side], size))
    return tiles


class PhotoTextures:
    """A folder of tiles made by scripts/make_photo_textures: DIR/GROUP/NAME.png."""

    def __init__(self, root):
        self.root = os.path.abspath(root)
        self.files = {}
        for group in CAMVID_CLASSES:
            d = os.path.join(self.root, group)
            if os.path.isdir(d):
                names = sorted(f for f in os.listdir(d) if f.endswith(".png"))
                if names:
                    self.files[group] = [os.path.join(d, f) for f in names]
        if not self.files:
            raise PhotoTextureError(f"{root}: no tiles (GROUP/NAME.png for a group of {', '.join(CAMVID_CLASSES)}); "
                                    "make them with scripts/make_photo_textures")

    def count(self):
        return {g: len(f) for g, f in self.files.items()}


def apply_photo_textures(world, library, rng, p=0.5):
    """An outdoor world's materials each wear, with probability p, a random tile of their group
    (world["materials"][name]["texture_file"]); indoor worlds are left as they are. -> names changed."""
    if world.get("kind") != "outdoor":
        return []
    from .world import MATERIALS
    mats = world.setdefault("materials", {k: dict(v) for k, v in MATERIALS.items()})
    changed = []
    for name in sorted(MATERIAL_GROUPS):
        files = library.files.get(MATERIAL_GROUPS[name])
        if files and name in mats and rng.random() < p:
            mats[name] = dict(mats[name], texture_file=rng.choice(files))
            changed.append(name)
    return changed
