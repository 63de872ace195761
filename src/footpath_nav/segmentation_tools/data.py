"""Dataset folders, label maps, validation and augmentation. numpy + cv2 only.

Folder format (what every tool here reads):

    DIR/images/STEM.png|.jpg|.jpeg   RGB (or grey) image, any size
    DIR/masks/STEM.png               one channel, same size as its image, one value per pixel
    DIR/splits.txt                   optional: lines "SPLIT STEM" (e.g. "train 0001TP_006690")

A label map turns mask values into training targets: 1 = footpath, 0 = background, ignore = left
out of the loss and the metrics. Written "VALUE:TARGET,..." with TARGET 0, 1 or ignore, and "*"
for every other value; the default "0:0,1:1,255:1" takes 0 as background and 1 or 255 as footpath
and calls any other value an error. CamVid (class 4 = pavement, 11 = unlabelled):
"4:1,11:ignore,*:0".

A folder may hold its own label map in DIR/label_map.txt (import_labels writes one).

A dataset is named on the command line as a spec: "DIR", "DIR;split=train",
"DIR;labels=4:1,11:ignore,*:0" or both, "DIR;split=val;labels=..." (quote it in the shell);
"prefix=A|B" / "exclude=A|B" keep / drop frames by name prefix (CamVid's sequences), and
"horizon=0.4" marks frames filmed from higher up than the robot (parse_spec says more).
"""

import os

import cv2
import numpy as np

from . import IGNORE

IMAGE_EXTS = (".png", ".jpg", ".jpeg")
DEFAULT_LABEL_MAP = "0:0,1:1,255:1"


class DatasetError(ValueError):
    pass


class LabelMap:
    def __init__(self, text=DEFAULT_LABEL_MAP):
        self.text = text
        self.table = {}
        self.default = None   # None: unknown values are an error
        for item in text.split(","):
            item = item.strip()
            if not item:
                continue
            if ":" not in item:
                raise ValueError("label map item %r: expected VALUE:TARGET (TARGET 0, 1 or ignore)" % item)
            key, target = (s.strip() for s in item.rsplit(":", 1))
            if target == "ignore":
                t = IGNORE
            elif target in ("0", "1"):
                t = int(target)
            else:
                raise ValueError("label map item %r: target must be 0, 1 or ignore" % item)
            if key == "*":
                self.default = t
            else:
                v = int(key)
                if not 0 <= v <= 255:
                    raise ValueError("label map item %r: mask values are 0..255" % item)
                self.table[v] = t
        lut = np.full(256, -1 if self.default is None else self.default, np.int16)
        for v, t in self.table.items():
            lut[v] = t
        self.lut = lut

    def unknown_values(self, mask):
        """Mask values with no target (only when the map has no '*')."""
        if self.default is not None:
            return []
        values = np.unique(mask)
        return [int(v) for v in values if self.lut[v] < 0]

    def apply(self, mask):
        """uint8 mask -> uint8 target (0, 1, IGNORE). Unknown values raise DatasetError."""
        bad = self.unknown_values(mask)
        if bad:
            raise DatasetError("mask values %s not in the label map %r" % (bad, self.text))
        return self.lut[mask].astype(np.uint8)


class DatasetSpec:
    """A dataset as named on the command line: folder, split, label map, frame-name filters and
    the viewpoint it was filmed from (what the viewpoint augmentation needs)."""

    def __init__(self, root, split=None, label_map=None, prefixes=(), excludes=(), horizon=None):
        self.root, self.split = root, split
        self.label_map = label_map or LabelMap(default_label_map(root))
        self.prefixes, self.excludes, self.horizon = tuple(prefixes), tuple(excludes), horizon

    def keep(self, stem):
        if self.prefixes and not stem.startswith(self.prefixes):
            return False
        return not (self.excludes and stem.startswith(self.excludes))

    def scan(self, check=True):
        return [s for s in scan(self.root, self.split, self.label_map, check=check, keep=self.keep)]


def default_label_map(root):
    """A folder's own label map (ROOT/label_map.txt, written by import_labels), else the default."""
    path = os.path.join(root, "label_map.txt")
    if os.path.exists(path):
        with open(path) as f:
            text = f.read().strip()
        if text:
            return text
    return DEFAULT_LABEL_MAP


def parse_spec(spec):
    """'DIR;split=train;labels=MAP;prefix=A|B;exclude=C|D;horizon=0.45' -> DatasetSpec.

    prefix/exclude keep or drop the frames whose name starts with one of the '|'-separated
    prefixes (CamVid's sequences: exclude=0006R0 holds that whole sequence out). horizon is the
    row of the horizon as a fraction of the image height, given for frames filmed from higher up
    than the robot's camera (a car's dashboard): those frames get the viewpoint augmentation."""
    parts = spec.split(";")
    root, split, labels, prefixes, excludes, horizon = parts[0], None, None, (), (), None
    for part in parts[1:]:
        key, _, value = part.partition("=")
        key, value = key.strip(), value.strip()
        if key == "split":
            split = value or None
        elif key in ("labels", "label_map", "label-map"):
            labels = value
        elif key == "prefix":
            prefixes = tuple(v for v in value.split("|") if v)
        elif key == "exclude":
            excludes = tuple(v for v in value.split("|") if v)
        elif key == "horizon":
            try:
                horizon = float(value)
            except ValueError:
                horizon = -1.0
            if not 0.0 <= horizon < 1.0:
                raise ValueError("dataset spec %r: horizon=%r must be a fraction of the image height in [0, 1)"
                                 % (spec, value))
        else:
            raise ValueError("dataset spec %r: unknown option %r (split=NAME, labels=MAP, prefix=A|B, "
                             "exclude=A|B, horizon=FRACTION)" % (spec, key))
    return DatasetSpec(root, split, LabelMap(labels) if labels else None, prefixes, excludes, horizon)


class Sample:
    __slots__ = ("stem", "image", "mask")

    def __init__(self, stem, image, mask):
        self.stem, self.image, self.mask = stem, image, mask


def _image_size(path):
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None:
        return None
    return img.shape[1], img.shape[0]


def scan(root, split=None, label_map=None, check=True, max_listed=10, keep=None):
    """-> list of Sample, sorted by stem. With check, reads every mask and image and raises
    DatasetError naming the files with problems: images without a mask, masks without an image,
    unreadable files, image/mask size mismatches, masks that are not one channel, mask values
    the label map does not know."""
    label_map = label_map or LabelMap()
    img_dir, mask_dir = os.path.join(root, "images"), os.path.join(root, "masks")
    for d in (img_dir, mask_dir):
        if not os.path.isdir(d):
            raise DatasetError("%s: no such folder (a dataset is DIR/images/*.png|jpg + DIR/masks/*.png)" % d)
    images = {}
    for name in sorted(os.listdir(img_dir)):
        stem, ext = os.path.splitext(name)
        if ext.lower() in IMAGE_EXTS:
            if stem in images:
                raise DatasetError("%s: two images with the stem %r" % (img_dir, stem))
            images[stem] = os.path.join(img_dir, name)
    masks = {}
    for name in sorted(os.listdir(mask_dir)):
        stem, ext = os.path.splitext(name)
        if ext.lower() == ".png":
            masks[stem] = os.path.join(mask_dir, name)

    stems = sorted(images)
    if split is not None:
        split_file = os.path.join(root, "splits.txt")
        if not os.path.exists(split_file):
            raise DatasetError("%s: split %r asked for but there is no splits.txt" % (root, split))
        wanted = []
        with open(split_file) as f:
            for line in f:
                fields = line.split()
                if len(fields) >= 2 and fields[0] == split:
                    wanted.append(fields[1])
        if not wanted:
            raise DatasetError("%s: no %r lines in splits.txt" % (split_file, split))
        missing_img = [s for s in wanted if s not in images]
        if missing_img:
            raise DatasetError("%s: %d stems of split %r have no image in %s: %s" % (
                split_file, len(missing_img), split, img_dir, ", ".join(missing_img[:max_listed])))
        stems = sorted(set(wanted))
    if keep is not None:
        stems = [s for s in stems if keep(s)]
        if not stems:
            raise DatasetError("%s: no image left after the spec's prefix/exclude filters" % root)

    problems = []

    def note(kind, items):
        if items:
            shown = ", ".join(items[:max_listed]) + (" (and %d more)" % (len(items) - max_listed)
                                                     if len(items) > max_listed else "")
            problems.append("%s (%d): %s" % (kind, len(items), shown))

    note("images without a mask in %s" % mask_dir, [images[s] for s in stems if s not in masks])
    if split is None and keep is None:
        note("masks without an image in %s" % img_dir, [masks[s] for s in sorted(masks) if s not in images])
    samples = [Sample(s, images[s], masks[s]) for s in stems if s in masks]
    if check:
        unreadable, mismatched, not_mono, unknown = [], [], [], []
        for smp in samples:
            mask = cv2.imread(smp.mask, cv2.IMREAD_UNCHANGED)
            size = _image_size(smp.image)
            if mask is None or size is None:
                unreadable.append(smp.mask if mask is None else smp.image)
                continue
            if mask.ndim != 2 or mask.dtype != np.uint8:
                not_mono.append("%s (%s %s)" % (smp.mask, mask.dtype, "x".join(map(str, mask.shape))))
                continue
            if (mask.shape[1], mask.shape[0]) != size:
                mismatched.append("%s (image %dx%d, mask %dx%d)" % (
                    os.path.basename(smp.image), size[0], size[1], mask.shape[1], mask.shape[0]))
            bad = label_map.unknown_values(mask)
            if bad:
                unknown.append("%s (values %s)" % (smp.mask, ",".join(map(str, bad[:8]))))
        note("unreadable files", unreadable)
        note("masks that are not one 8-bit channel", not_mono)
        note("image/mask size mismatches (WxH) in %s" % root, mismatched)
        note("mask values not in the label map %r (add VALUE:TARGET or *:TARGET)" % label_map.text, unknown)
    if problems:
        raise DatasetError("dataset %s:\n  " % root + "\n  ".join(problems))
    if not samples:
        raise DatasetError("dataset %s: no image/mask pairs" % root)
    return samples


def read_rgb(path):
    img = cv2.imread(path, cv2.IMREAD_COLOR)
    if img is None:
        raise DatasetError("cannot read image %s" % path)
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_target(path, label_map):
    mask = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if mask is None:
        raise DatasetError("cannot read mask %s" % path)
    try:
        return label_map.apply(mask)
    except DatasetError as e:
        raise DatasetError("%s: %s" % (path, e))


def resize_pair(rgb, target, width, height):
    """Image as the C++ Segmenter resizes it; target by nearest neighbour."""
    from .cvinfer import resize_like_segmenter
    return (resize_like_segmenter(rgb, width, height),
            cv2.resize(target, (width, height), interpolation=cv2.INTER_NEAREST))


# ---- augmentation (deterministic: every draw comes from the Generator passed in) ----

def random_crop(rgb, target, rng, min_scale):
    """A random crop covering min_scale..1 of each side (same aspect ratio), resized back."""
    if min_scale >= 1.0:
        return rgb, target
    h, w = target.shape
    s = rng.uniform(min_scale, 1.0)
    ch, cw = max(8, int(round(h * s))), max(8, int(round(w * s)))
    y0 = int(rng.integers(0, h - ch + 1))
    x0 = int(rng.integers(0, w - cw + 1))
    rgb = cv2.resize(rgb[y0:y0 + ch, x0:x0 + cw], (w, h), interpolation=cv2.INTER_LINEAR)
    target = cv2.resize(target[y0:y0 + ch, x0:x0 + cw], (w, h), interpolation=cv2.INTER_NEAREST)
    return rgb, target


def photometric(rgb, rng, strength=1.0):
    """Brightness, contrast, saturation, per-channel gain (white balance), gamma, noise, blur."""
    img = rgb.astype(np.float32) / 255.0
    img = img * rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength)                   # brightness
    mean = img.mean()
    img = (img - mean) * rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength) + mean   # contrast
    grey = img.mean(axis=2, keepdims=True)
    img = (img - grey) * rng.uniform(1 - 0.4 * strength, 1 + 0.4 * strength) + grey  # saturation
    img = img * rng.uniform(1 - 0.08 * strength, 1 + 0.08 * strength, size=3)        # white balance
    img = np.clip(img, 0, 1) ** rng.uniform(1 - 0.25 * strength, 1 + 0.25 * strength)  # gamma
    if rng.random() < 0.3:
        img = img + rng.normal(0, 0.02 * strength, size=img.shape)
    if rng.random() < 0.2:
        img = cv2.GaussianBlur(img.astype(np.float32), (0, 0), rng.uniform(0.5, 1.2))
    return (np.clip(img, 0, 1) * 255.0 + 0.5).astype(np.uint8)


def shadow(rgb, rng, min_factor=0.35, max_factor=0.75):
    """Darken a random soft-edged polygon (a cast shadow crossing the scene), slightly blue-tinted
    as shade under sky light is."""
    h, w = rgb.shape[:2]
    n = int(rng.integers(3, 7))
    cx, cy = rng.uniform(0, w), rng.uniform(0, h)
    r = rng.uniform(0.2, 0.8) * max(w, h)
    angles = np.sort(rng.uniform(0, 2 * np.pi, n))
    radii = r * rng.uniform(0.4, 1.0, n)
    pts = np.stack([cx + radii * np.cos(angles), cy + radii * np.sin(angles)], 1).astype(np.int32)
    alpha = np.zeros((h, w), np.float32)
    cv2.fillPoly(alpha, [pts], 1.0)
    blur = max(1.0, rng.uniform(0.005, 0.03) * max(w, h))
    alpha = cv2.GaussianBlur(alpha, (0, 0), blur)
    factor = rng.uniform(min_factor, max_factor)
    tint = np.array([1.0, 1.0, rng.uniform(1.0, 1.15)], np.float32)
    gain = 1.0 - alpha[..., None] * (1.0 - factor * tint)
    return np.clip(rgb.astype(np.float32) * gain + 0.5, 0, 255).astype(np.uint8)


def viewpoint(rgb, target, rng, horizon, max_shear=0.6, max_above=0.12, aim=False, max_aim_shear=2.0):
    """A frame filmed from higher up and farther back (a car's dashboard) seen as from a low camera
    pitched down on the footpath itself. For the ground plane, moving the camera sideways by s is a
    shear about the horizon row (x += s/height * rows below it) and lowering and pitching it
    down brings the horizon up and the near ground closer: a crop from just above the horizon to
    the bottom, scaled up. One affine warp; pixels with no source become IGNORE in the target.
    horizon: the horizon's row as a fraction of the height. aim: move the camera onto the footpath
    (a pavement strip beside the road then runs from the bottom of the view to the horizon, as seen
    by a robot on it) instead of a random sideways step; frames without footpath below the horizon
    get the random step."""
    h, w = target.shape
    vh = horizon * h
    k = rng.uniform(-max_shear, max_shear)
    top = max(0.0, vh - rng.uniform(0.0, max_above) * h)
    ch = h - top
    cw = min(float(w), ch * (w / float(h)) * rng.uniform(0.8, 1.25))
    x0 = rng.uniform(0.0, w - cw)
    if aim:
        # a footpath pixel well below the horizon (rows near it would need an extreme shear)
        first = int(vh + 0.15 * h)
        ys, xs = np.nonzero(target[first:] == 1)
        if len(ys):
            i = int(rng.integers(len(ys)))
            r, c = ys[i] + first, xs[i]
            # the shear that brings column c of row r under the vanishing point (the image's centre
            # column), the crop centred there give or take a sixth of its width
            k = float(np.clip((w / 2.0 - c) / (r - vh), -max_aim_shear, max_aim_shear))
            x0 = w / 2.0 - cw / 2.0 + rng.uniform(-1.0, 1.0) * cw / 6.0
    sx, sy = w / cw, h / ch
    m = np.array([[sx, sx * k, -sx * (k * vh + x0)], [0.0, sy, -sy * top]], np.float32)
    rgb = cv2.warpAffine(np.ascontiguousarray(rgb), m, (w, h), flags=cv2.INTER_LINEAR,
                         borderMode=cv2.BORDER_REFLECT_101)
    target = cv2.warpAffine(np.ascontiguousarray(target), m, (w, h), flags=cv2.INTER_NEAREST,
                            borderMode=cv2.BORDER_CONSTANT, borderValue=IGNORE)
    return rgb, target


def camera_effects(rgb, rng):
    """What a real camera adds that renders and curated photos lack: motion blur, vignetting,
    over- or under-exposure, a strong white-balance cast and JPEG artefacts (each at random)."""
    img = rgb.astype(np.float32)
    h, w = img.shape[:2]
    if rng.random() < 0.3:
        n = int(rng.integers(3, 10))
        kernel = np.zeros((n, n), np.float32)
        kernel[n // 2, :] = 1.0 / n
        rot = cv2.getRotationMatrix2D(((n - 1) / 2.0, (n - 1) / 2.0), rng.uniform(0, 180), 1.0)
        kernel = cv2.warpAffine(kernel, rot, (n, n))
        img = cv2.filter2D(img, -1, kernel / max(1e-6, kernel.sum()))
    if rng.random() < 0.4:
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        r2 = ((xx - w / 2.0) / (w / 2.0)) ** 2 + ((yy - h / 2.0) / (h / 2.0)) ** 2
        img = img * (1.0 - rng.uniform(0.1, 0.45) * r2 / 2.0)[..., None]
    if rng.random() < 0.4:
        img = img * rng.uniform(0.5, 1.7)                                    # exposure
    if rng.random() < 0.3:
        img = img * rng.uniform(0.8, 1.2, size=3)                            # white-balance cast
    out = np.clip(img + 0.5, 0, 255).astype(np.uint8)
    if rng.random() < 0.4:
        ok, buf = cv2.imencode(".jpg", out, [cv2.IMWRITE_JPEG_QUALITY, int(rng.integers(25, 90))])
        if ok:
            out = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED).reshape(out.shape)
    return out


class Augmenter:
    """viewpoint_p, camera_p and viewpoint_aim_p are 0 by default, so that the earlier recipes draw
    the same numbers."""

    def __init__(self, flip_p=0.5, photometric_p=0.8, shadow_p=0.4, crop_min_scale=0.75, strength=1.0,
                 viewpoint_p=0.0, camera_p=0.0, viewpoint_aim_p=0.0):
        self.flip_p, self.photometric_p, self.shadow_p = flip_p, photometric_p, shadow_p
        self.crop_min_scale, self.strength = crop_min_scale, strength
        self.viewpoint_p, self.camera_p, self.viewpoint_aim_p = viewpoint_p, camera_p, viewpoint_aim_p

    def __call__(self, rgb, target, rng, horizon=None):
        warped = False
        if horizon is not None and self.viewpoint_p > 0 and rng.random() < self.viewpoint_p:
            # the aim is drawn only when asked for, so that earlier recipes draw the same numbers
            aim = self.viewpoint_aim_p > 0 and rng.random() < self.viewpoint_aim_p
            rgb, target = viewpoint(rgb, target, rng, horizon, aim=aim)
            warped = True
        if not warped and rng.random() < 0.5:
            rgb, target = random_crop(rgb, target, rng, self.crop_min_scale)
        if rng.random() < self.flip_p:
            rgb, target = rgb[:, ::-1], target[:, ::-1]
        if rng.random() < self.shadow_p:
            rgb = shadow(np.ascontiguousarray(rgb), rng)
        if rng.random() < self.photometric_p:
            rgb = photometric(rgb, rng, self.strength)
        if self.camera_p > 0 and rng.random() < self.camera_p:
            rgb = camera_effects(np.ascontiguousarray(rgb), rng)
        return np.ascontiguousarray(rgb), np.ascontiguousarray(target)


def sample_rng(seed, epoch, index):
    """The Generator of one sample in one epoch: independent of batch order, workers and resume."""
    return np.random.default_rng([int(seed), int(epoch), int(index)])
