"""Hand labels to the dataset folder format, and model masks back to hand labels. numpy + cv2 only.

Readers: LabelMe JSON (one file per image, the image embedded as imageData or next to it as
imagePath) and CVAT "for images 1.1" XML (one file, images found in a folder). Both give a
list of shapes per image, drawn in order (LabelMe: file order; CVAT: z_order, then file order),
each later shape over the earlier ones, as the labelling tools show them.

A shape label map says what each label becomes: "ground=footpath,not ground=background,*=ignore"
(targets footpath / 1, background / 0, ignore). A label the map does not know, with no "*", is an
error naming the file and the shape. Written masks hold 0 (background), 1 (footpath) and 255
(ignore, and every pixel under no shape unless --unlabelled says otherwise), and the folder gets
label_map.txt "0:0,1:1,255:ignore" so that every tool reads it without a labels= option.
"""

import base64
import json
import os
import xml.etree.ElementTree as ET

import cv2
import numpy as np

from . import IGNORE
from .data import DatasetError

FOLDER_LABEL_MAP = "0:0,1:1,255:ignore"
TARGETS = {"footpath": 1, "1": 1, "background": 0, "0": 0, "ignore": IGNORE}
# Points this far outside the image are clipped (tools place vertices on the border's far side);
# farther is a labelling error.
OUTSIDE_TOLERANCE_PX = 2.0


class ShapeLabelMap:
    def __init__(self, text):
        self.text, self.table, self.default = text, {}, None
        for item in text.split(","):
            if not item.strip():
                continue
            if "=" not in item:
                raise ValueError("shape label map item %r: expected LABEL=TARGET (footpath, background, ignore)"
                                 % item)
            label, target = (s.strip() for s in item.rsplit("=", 1))
            if target.lower() not in TARGETS:
                raise ValueError("shape label map item %r: target must be footpath, background or ignore" % item)
            if label == "*":
                self.default = TARGETS[target.lower()]
            else:
                self.table[label] = TARGETS[target.lower()]

    def target(self, label, where):
        if label in self.table:
            return self.table[label]
        if self.default is not None:
            return self.default
        raise DatasetError("%s: label %r is not in the label map %r (add %s=footpath|background|ignore or "
                           "*=ignore)" % (where, label, self.text, label))


class Shape:
    """name: how errors call it ("shape 3", "polygon 2"), after the file."""
    __slots__ = ("label", "kind", "points", "name")

    def __init__(self, label, kind, points, name=None):
        self.label, self.kind, self.points = label, kind, np.asarray(points, np.float64).reshape(-1, 2)
        self.name = name


class LabelledImage:
    """One image's shapes; rgb is loaded by load_rgb()."""

    def __init__(self, source, name, width, height, shapes, image_bytes=None, image_path=None, separator=":"):
        self.source, self.name, self.separator = source, name, separator
        self.width, self.height, self.shapes = width, height, shapes
        self.image_bytes, self.image_path = image_bytes, image_path

    def load_rgb(self):
        if self.image_bytes is not None:
            img = cv2.imdecode(np.frombuffer(self.image_bytes, np.uint8), cv2.IMREAD_COLOR)
            what = "the embedded imageData"
        else:
            img = cv2.imread(self.image_path, cv2.IMREAD_COLOR) if self.image_path else None
            what = self.image_path
        if img is None:
            raise DatasetError("%s: cannot decode %s" % (self.source, what))
        h, w = img.shape[:2]
        if self.width and self.height and (w, h) != (self.width, self.height):
            raise DatasetError("%s: the image is %dx%d but the labels say %dx%d (WxH)" % (
                self.source, w, h, self.width, self.height))
        self.width, self.height = w, h
        return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def _rectangle(points):
    (x0, y0), (x1, y1) = points[0], points[1]
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def _circle(points, n=32):
    (cx, cy), (px, py) = points[0], points[1]
    r = float(np.hypot(px - cx, py - cy))
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], 1)


def read_labelme(path):
    """A LabelMe JSON file -> LabelledImage. Errors name the file and the shape."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise DatasetError("%s: not a readable LabelMe JSON file (%s)" % (path, e))
    if not isinstance(doc, dict) or not isinstance(doc.get("shapes"), list):
        raise DatasetError("%s: no 'shapes' list: not a LabelMe file" % path)
    shapes = []
    for i, s in enumerate(doc["shapes"]):
        where = "%s: shape %d (%r)" % (path, i, s.get("label"))
        kind = s.get("shape_type") or "polygon"
        pts = s.get("points") or []
        if kind == "polygon" and len(pts) >= 3:
            shapes.append(Shape(s.get("label"), kind, pts))
        elif kind == "rectangle" and len(pts) == 2:
            shapes.append(Shape(s.get("label"), kind, _rectangle(pts)))
        elif kind == "circle" and len(pts) == 2:
            shapes.append(Shape(s.get("label"), kind, _circle(pts)))
        else:
            raise DatasetError("%s: a %s with %d points encloses no area (polygons of 3+ points, rectangles "
                               "and circles do)" % (where, kind, len(pts)))
    image_bytes, image_path = None, None
    if doc.get("imageData"):
        try:
            image_bytes = base64.b64decode(doc["imageData"])
        except (ValueError, TypeError) as e:
            raise DatasetError("%s: imageData is not base64 (%s)" % (path, e))
    else:
        rel = doc.get("imagePath")
        image_path = os.path.join(os.path.dirname(path), rel) if rel else None
        if not image_path or not os.path.exists(image_path):
            raise DatasetError("%s: image %r (imagePath) not found and no imageData embedded" % (path, rel))
    name = os.path.splitext(os.path.basename(path))[0]
    return LabelledImage(path, name, int(doc.get("imageWidth") or 0), int(doc.get("imageHeight") or 0),
                         shapes, image_bytes, image_path)


def read_cvat(path, images_dir):
    """A CVAT "for images 1.1" XML file -> list of LabelledImage (images looked up in images_dir)."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise DatasetError("%s: not a readable CVAT XML file (%s)" % (path, e))
    if root.tag != "annotations":
        raise DatasetError("%s: root element <%s>, expected <annotations> (CVAT for images 1.1)" % (path, root.tag))
    out = []
    for img in root.iter("image"):
        name = img.get("name") or ""
        where_img = "%s: image %r" % (path, name)
        shapes = []
        for order, el in enumerate(img):
            where = "%s, %s %d (%r)" % (where_img, el.tag, order, el.get("label"))
            if el.tag == "polygon":
                try:
                    pts = [[float(v) for v in p.split(",")] for p in (el.get("points") or "").split(";") if p]
                except ValueError:
                    raise DatasetError("%s: points %r are not 'x,y;x,y;...'" % (where, el.get("points")))
                if len(pts) < 3 or any(len(p) != 2 for p in pts):
                    raise DatasetError("%s: a polygon needs 3 or more x,y points" % where)
            elif el.tag == "box":
                try:
                    x0, y0, x1, y1 = (float(el.get(k)) for k in ("xtl", "ytl", "xbr", "ybr"))
                except (TypeError, ValueError):
                    raise DatasetError("%s: a box needs numeric xtl, ytl, xbr, ybr" % where)
                pts = _rectangle([[x0, y0], [x1, y1]])
            elif el.tag in ("tag", "attribute"):
                continue
            else:
                raise DatasetError("%s: <%s> encloses no area or is not supported (export polygons or boxes)"
                                   % (where, el.tag))
            shapes.append((int(el.get("z_order") or 0), order,
                           Shape(el.get("label"), el.tag, pts, "%s %d" % (el.tag, order))))
        shapes = [s for _, _, s in sorted(shapes, key=lambda t: (t[0], t[1]))]
        image_path = os.path.join(images_dir, name)
        if not os.path.exists(image_path):
            alt = os.path.join(images_dir, os.path.basename(name))
            if not os.path.exists(alt):
                raise DatasetError("%s: not found in %s" % (where_img, images_dir))
            image_path = alt
        stem = os.path.splitext(name.replace("/", "_"))[0]
        out.append(LabelledImage(where_img, stem, int(img.get("width") or 0), int(img.get("height") or 0),
                                 shapes, image_path=image_path, separator=","))
    if not out:
        raise DatasetError("%s: no <image> elements" % path)
    return out


def rasterise(item, label_map, unlabelled=IGNORE):
    """-> uint8 mask (0, 1, IGNORE) of item's shapes, drawn in order. Points beyond the image by
    more than OUTSIDE_TOLERANCE_PX are an error naming the shape."""
    w, h = item.width, item.height
    mask = np.full((h, w), unlabelled, np.uint8)
    for i, s in enumerate(item.shapes):
        where = "%s%s %s (%r)" % (item.source, item.separator, s.name or "shape %d" % i, s.label)
        target = label_map.target(s.label, where)
        p = s.points
        lo, hi = p.min(0), p.max(0)
        t = OUTSIDE_TOLERANCE_PX
        if lo[0] < -t or lo[1] < -t or hi[0] > w - 1 + t or hi[1] > h - 1 + t:
            bad = p[(p[:, 0] < -t) | (p[:, 1] < -t) | (p[:, 0] > w - 1 + t) | (p[:, 1] > h - 1 + t)][0]
            raise DatasetError("%s: point (%.1f, %.1f) lies outside the %dx%d image" % (where, bad[0], bad[1], w, h))
        pts = np.round(np.clip(p, 0, [w - 1, h - 1]) * 8).astype(np.int32)
        cv2.fillPoly(mask, [pts], int(target), lineType=cv2.LINE_8, shift=3)
    return mask


def write_folder_label_map(out_dir):
    with open(os.path.join(out_dir, "label_map.txt"), "w") as f:
        f.write(FOLDER_LABEL_MAP + "\n")


def mask_to_shapes(mask, footpath_label="ground", background_label="not ground", epsilon=0.7, min_area=4.0,
                   max_levels=8):
    """A bool footpath mask -> LabelMe shapes (dicts) that rasterise back to it: the footpath's
    outlines, then outlines of what those filled wrongly (holes: background), then of what that
    left out (islands in holes: footpath), ..., each level drawn over the previous one as the
    labelling tools do. Outlines of fewer than min_area pixels are dropped (a person would not
    draw them)."""
    want = np.asarray(mask) > 0
    have = np.zeros(want.shape, np.uint8)
    shapes = []
    for level in range(max_levels):
        value = 1 if level % 2 == 0 else 0
        todo = (want != (have > 0)) & (want == bool(value))
        if not todo.any():
            break
        contours, _ = cv2.findContours(todo.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        for c in contours:
            if cv2.contourArea(c) + len(c) < min_area:
                continue
            poly = cv2.approxPolyDP(c, epsilon, True).reshape(-1, 2) if epsilon > 0 else c.reshape(-1, 2)
            if len(poly) < 3:
                continue
            cv2.fillPoly(have, [poly.astype(np.int32)], value)
            shapes.append({"label": footpath_label if value else background_label,
                           "points": [[float(x), float(y)] for x, y in poly], "group_id": None,
                           "description": "", "shape_type": "polygon", "flags": {}})
    return shapes


def labelme_document(shapes, image_path, width, height, image_data=None):
    return {"version": "5.8.1", "flags": {}, "shapes": shapes, "imagePath": image_path,
            "imageData": image_data, "imageHeight": int(height), "imageWidth": int(width)}
