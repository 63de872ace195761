"""Hand labels in and out: LabelMe and CVAT imports (real files and broken ones), pre-labels that a
person can correct, and the mask -> polygons -> mask round trip."""

import base64
import json
import os
import re

import cv2
import numpy as np
import pytest

from seg_fixtures import REPO, scene
from footpath_nav.segmentation_tools import IGNORE
from footpath_nav.segmentation_tools import data as D
from footpath_nav.segmentation_tools import import_labels as IL
from footpath_nav.segmentation_tools import labels as L
from footpath_nav.segmentation_tools import prelabel as P

INDOOR_MAP = "ground=footpath,not ground=background"


def shared_labelme():
    """../shared/data/real_indoor_labelme (real LabelMe 5.8.1 files), wherever the checkout is."""
    for root in (os.environ.get("FOOTPATH_SHARED_DATA"), os.path.join(REPO, "..", "shared", "data"),
                 "/work/shared/data"):
        if root and os.path.isdir(os.path.join(root, "real_indoor_labelme")):
            return os.path.join(root, "real_indoor_labelme")
    return None


def png_b64(rgb):
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    assert ok
    return base64.b64encode(buf.tobytes()).decode()


def write_labelme(path, rgb, shapes, embed=True, image_path=None):
    doc = L.labelme_document([{"label": lab, "points": pts, "shape_type": kind, "group_id": None, "flags": {}}
                              for lab, kind, pts in shapes],
                             image_path or os.path.basename(path).replace(".json", ".png"),
                             rgb.shape[1], rgb.shape[0], png_b64(rgb) if embed else None)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def expect_error(argv, message, capsys):
    """import_labels refuses (exit 2) and its one error line matches message."""
    assert IL.main(argv) == 2
    err = capsys.readouterr().err
    assert re.search(message, err), err


@pytest.fixture
def labelme_dir(tmp_path):
    """Two frames as LabelMe writes them: a floor polygon with a box drawn over it, one with the
    image next to the JSON instead of embedded."""
    d = tmp_path / "lm"
    d.mkdir()
    rgb, _ = scene(0, 96, 72)
    write_labelme(str(d / "a.json"), rgb, [("ground", "polygon", [[0, 40], [95, 40], [95, 71], [0, 71]]),
                                           ("not ground", "rectangle", [[10, 50], [30, 65]])])
    cv2.imwrite(str(d / "b.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    write_labelme(str(d / "b.json"), rgb, [("ground", "polygon", [[0, 30], [95, 30], [95, 71]])], embed=False)
    return d


def test_labelme_import_draws_in_order(labelme_dir, tmp_path):
    out = tmp_path / "ds"
    assert IL.main(["--labelme", str(labelme_dir), "--out", str(out), "--labels", INDOOR_MAP]) == 0
    samples = D.parse_spec(str(out)).scan()          # label_map.txt: no labels= needed
    assert [s.stem for s in samples] == ["a", "b"]
    a = D.read_target(samples[0].mask, D.LabelMap(D.default_label_map(str(out))))
    assert a[60, 50] == 1 and a[55, 20] == 0 and a[10, 50] == IGNORE   # box over floor; sky unlabelled
    b = cv2.imread(samples[1].mask, cv2.IMREAD_UNCHANGED)
    assert b[40, 90] == 1 and b[65, 5] == IGNORE                         # the triangle's two sides
    assert (out / "splits.txt").read_text().split() == ["train", "a", "train", "b"]
    # unlabelled pixels as background when asked
    assert IL.main(["--labelme", str(labelme_dir / "a.json"), "--out", str(tmp_path / "bg"), "--labels", INDOOR_MAP,
                    "--unlabelled", "background"]) == 0
    assert cv2.imread(str(tmp_path / "bg" / "masks" / "a.png"), cv2.IMREAD_UNCHANGED)[10, 50] == 0


@pytest.mark.parametrize("broken, message", [
    ("missing_image", r"b\.json: image 'b\.png' \(imagePath\) not found and no imageData"),
    ("unknown_label", r"a\.json: shape 1 \('chair'\): label 'chair' is not in the label map"),
    ("outside", r"a\.json: shape 0 \('ground'\): point \(140\.0, 40\.0\) lies outside the 96x72 image"),
    ("line", r"a\.json: shape 2 \('ground'\): a line with 2 points encloses no area"),
])
def test_labelme_errors_name_file_and_shape(labelme_dir, tmp_path, capsys, broken, message):
    a = json.loads((labelme_dir / "a.json").read_text())
    if broken == "missing_image":
        os.remove(str(labelme_dir / "b.png"))
    elif broken == "unknown_label":
        a["shapes"][1]["label"] = "chair"
    elif broken == "outside":
        a["shapes"][0]["points"][1] = [140, 40]
    elif broken == "line":
        a["shapes"].append({"label": "ground", "points": [[0, 0], [5, 5]], "shape_type": "line"})
    (labelme_dir / "a.json").write_text(json.dumps(a))
    out = tmp_path / "ds"
    expect_error(["--labelme", str(labelme_dir), "--out", str(out), "--labels", INDOOR_MAP], message, capsys)
    assert not out.exists()                      # nothing written when one file is broken


def test_points_just_outside_are_clipped(labelme_dir, tmp_path):
    a = json.loads((labelme_dir / "a.json").read_text())
    a["shapes"][0]["points"][1] = [96.8, 40]     # LabelMe puts border vertices past the last pixel
    (labelme_dir / "a.json").write_text(json.dumps(a))
    assert IL.main(["--labelme", str(labelme_dir / "a.json"), "--out", str(tmp_path / "ds"),
                    "--labels", INDOOR_MAP]) == 0


CVAT_XML = """<?xml version="1.0" encoding="utf-8"?>
<annotations>
  <version>1.1</version>
  <meta><task><name>sidewalk</name><labels><label><name>sidewalk</name></label><label><name>bike</name></label>
  </labels></task></meta>
  <image id="0" name="frames/f0.png" width="96" height="72">
    <polygon label="bike" source="manual" occluded="0" points="20.0,45.0;40.0,45.0;40.0,70.0;20.0,70.0" z_order="1">
    </polygon>
    <polygon label="sidewalk" source="manual" occluded="0" points="0.0,35.0;95.0,35.0;95.0,71.0;0.0,71.0" z_order="0">
    </polygon>
    <tag label="sunny" source="manual"></tag>
  </image>
  <image id="1" name="frames/f1.png" width="96" height="72">
    <box label="sidewalk" source="manual" occluded="0" xtl="0" ytl="50" xbr="95" ybr="71" z_order="0"></box>
  </image>
</annotations>
"""


@pytest.fixture
def cvat_task(tmp_path):
    d = tmp_path / "task"
    (d / "frames").mkdir(parents=True)
    rgb, _ = scene(1, 96, 72)
    for n in ("f0", "f1"):
        cv2.imwrite(str(d / "frames" / (n + ".png")), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    (d / "annotations.xml").write_text(CVAT_XML)
    return d


def test_cvat_import_by_z_order(cvat_task, tmp_path):
    out = tmp_path / "ds"
    assert IL.main(["--cvat", str(cvat_task / "annotations.xml"), "--images", str(cvat_task), "--out", str(out),
                    "--labels", "sidewalk=footpath,*=background"]) == 0
    m0 = cv2.imread(str(out / "masks" / "frames_f0.png"), cv2.IMREAD_UNCHANGED)
    assert m0[60, 30] == 0 and m0[60, 60] == 1 and m0[10, 10] == IGNORE   # the bike is drawn over (z_order 1)
    m1 = cv2.imread(str(out / "masks" / "frames_f1.png"), cv2.IMREAD_UNCHANGED)
    assert m1[60, 10] == 1 and m1[40, 10] == IGNORE


@pytest.mark.parametrize("broken, message", [
    ("missing_image", r"image 'frames/f1\.png': not found in"),
    ("unknown_label", r"image 'frames/f0\.png', polygon 0 \('bike'\): label 'bike' is not in the label map"),
    ("outside", r"image 'frames/f1\.png', box 0 \('sidewalk'\): point \(95\.0, 171\.0\) lies outside the 96x72"),
    ("polyline", r"image 'frames/f1\.png', polyline 1 \('sidewalk'\): <polyline> encloses no area"),
])
def test_cvat_errors_name_file_and_shape(cvat_task, tmp_path, capsys, broken, message):
    xml = CVAT_XML
    if broken == "missing_image":
        os.remove(str(cvat_task / "frames" / "f1.png"))
    elif broken == "outside":
        xml = xml.replace('ybr="71"', 'ybr="171"')
    elif broken == "polyline":
        xml = xml.replace('</box>', '</box><polyline label="sidewalk" points="0,0;5,5" z_order="0"></polyline>')
    (cvat_task / "annotations.xml").write_text(xml)
    labels = "sidewalk=footpath" if broken == "unknown_label" else "sidewalk=footpath,*=background"
    expect_error(["--cvat", str(cvat_task / "annotations.xml"), "--images", str(cvat_task), "--out",
                  str(tmp_path / "ds"), "--labels", labels], message, capsys)


def random_mask(seed, w=224, h=160):
    rng = np.random.default_rng(seed)
    m = np.zeros((h, w), np.uint8)
    pts = np.array([[0, h - 1], [w - 1, h - 1], [int(w * 0.6), h // 3], [int(w * 0.4), h // 3]], np.int32)
    cv2.fillPoly(m, [pts], 1)
    for _ in range(4):     # holes (things on the path) and islands in them
        c = (int(rng.integers(w // 3, 2 * w // 3)), int(rng.integers(h // 2, h - 10)))
        cv2.circle(m, c, int(rng.integers(8, 20)), 0, -1)
        cv2.circle(m, c, int(rng.integers(2, 6)), 1, -1)
    cv2.ellipse(m, (30, 40), (20, 8), 15, 0, 360, 1, -1)      # a patch apart from the path
    return m


def iou(a, b):
    return float(((a > 0) & (b > 0)).sum()) / float(((a > 0) | (b > 0)).sum())


@pytest.mark.parametrize("seed", range(4))
def test_mask_polygon_round_trip(seed):
    m = random_mask(seed)
    shapes = L.mask_to_shapes(m)
    _, hierarchy = cv2.findContours(m, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    holes = bool((hierarchy[0][:, 3] >= 0).any())
    assert {s["label"] for s in shapes} == ({"ground", "not ground"} if holes else {"ground"})
    item = L.LabelledImage("x", "x", m.shape[1], m.shape[0], [L.Shape(s["label"], "polygon", s["points"])
                                                              for s in shapes])
    back = L.rasterise(item, L.ShapeLabelMap(INDOOR_MAP), unlabelled=0)
    assert iou(back, m) >= 0.98


def test_prelabel_round_trip_through_labelme(tmp_path):
    """The model's masks, written as LabelMe files and imported, give the model's masks back."""
    from footpath_nav.segmentation_tools.cvinfer import CvSegmenter, onnx_input_size
    model = os.path.join(REPO, "models", "test", "grey_vs_green.onnx")
    images = tmp_path / "frames" / "images"
    images.mkdir(parents=True)
    for i in range(3):
        rgb, _ = scene(i, 160, 120)
        cv2.imwrite(str(images / ("f%d.png" % i)), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    assert P.main([str(images), "--model", model]) == 0
    assert P.main([str(images), "--model", model]) == 0             # kept, not overwritten
    doc = json.loads((images / "f0.json").read_text())
    assert doc["imagePath"] == "f0.png" and doc["shapes"] and doc["shapes"][0]["label"] == "ground"
    out = tmp_path / "ds"
    assert IL.main(["--labelme", str(images), "--out", str(out), "--labels", INDOOR_MAP,
                    "--unlabelled", "background"]) == 0
    size = onnx_input_size(model)
    seg = CvSegmenter(model, size[0], size[1], 1)
    for i in range(3):
        want = seg.mask(D.read_rgb(str(images / ("f%d.png" % i))))
        got = cv2.imread(str(out / "masks" / ("f%d.png" % i)), cv2.IMREAD_UNCHANGED)
        assert want.any() and iou(got, want) >= 0.98


@pytest.mark.skipif(shared_labelme() is None, reason="../shared/data/real_indoor_labelme is not here")
def test_real_labelme_files(tmp_path):
    """The ten real corridor frames: every file imports; floors and walls where a camera sees them."""
    src = shared_labelme()
    out = tmp_path / "real"
    assert IL.main(["--labelme", src, "--out", str(out), "--labels", INDOOR_MAP]) == 0
    samples = D.parse_spec(str(out)).scan()
    assert len(samples) == 10
    for s in samples:
        t = cv2.imread(s.mask, cv2.IMREAD_UNCHANGED)
        h = t.shape[0]
        floor_bottom = (t[int(0.8 * h):] == 1).mean()
        floor_top = (t[:int(0.2 * h)] == 1).mean()
        assert floor_bottom > 0.3 and floor_bottom > floor_top + 0.2, s.stem
        assert (t == 0).any() and set(np.unique(t)) <= {0, 1, IGNORE}
        # the mask lines up with the embedded picture
        assert cv2.imread(s.image).shape[:2] == t.shape
