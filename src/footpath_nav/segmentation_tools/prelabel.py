"""scripts/prelabel_frames: a model's masks as LabelMe JSON polygons, for a person to correct."""

import argparse
import json
import os
import sys


from . import data as D
from . import labels as L

DESCRIPTION = """Run an ONNX model (OpenCV DNN, the C++ Segmenter's pre/post-processing) on every
image of a folder and write IMAGE.json next to it (or into --out): LabelMe polygons labelled
--footpath-label around the footpath and --background-label around the holes in it, so that
LabelMe opens each frame with the model's answer to correct rather than an empty canvas.
Existing .json files are kept unless --overwrite. Then: import_labels --labelme FOLDER ..."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="prelabel_frames", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("images", help="folder of images (extract_frames' OUT/images)")
    ap.add_argument("--model", required=True, help="ONNX model (e.g. models/footpath_outdoor.onnx)")
    ap.add_argument("--out", default=None, help="folder for the JSON files (default: next to the images)")
    ap.add_argument("--footpath-label", default="ground")
    ap.add_argument("--background-label", default="not ground")
    ap.add_argument("--epsilon", type=float, default=0.7, help="polygon simplification in pixels")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--overwrite", action="store_true")
    return ap.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    from .cvinfer import CvSegmenter, onnx_input_size, onnx_metadata
    if not os.path.isdir(args.images):
        print("prelabel_frames: error: %s: no such folder" % args.images, file=sys.stderr)
        return 2
    if not os.path.exists(args.model):
        print("prelabel_frames: error: %s: no such file" % args.model, file=sys.stderr)
        return 2
    meta = onnx_metadata(args.model)
    size = onnx_input_size(args.model) or (meta.get("input_width"), meta.get("input_height"))
    seg = CvSegmenter(args.model, size[0], size[1], args.threads)
    out = args.out or args.images
    os.makedirs(out, exist_ok=True)
    written = kept = 0
    for name in sorted(os.listdir(args.images)):
        stem, ext = os.path.splitext(name)
        if ext.lower() not in D.IMAGE_EXTS:
            continue
        path = os.path.join(out, stem + ".json")
        if os.path.exists(path) and not args.overwrite:
            kept += 1
            continue
        image_path = os.path.join(args.images, name)
        rgb = D.read_rgb(image_path)
        shapes = L.mask_to_shapes(seg.mask(rgb), args.footpath_label, args.background_label, args.epsilon)
        doc = L.labelme_document(shapes, os.path.relpath(image_path, out), rgb.shape[1], rgb.shape[0])
        with open(path, "w") as f:
            json.dump(doc, f, indent=1)
        written += 1
    print("prelabel_frames: %d LabelMe files written to %s, %d kept" % (written, out, kept))
    return 0 if written + kept else 1
