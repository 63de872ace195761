"""scripts/evaluate_segmentation: metrics of an ONNX model (OpenCV DNN) or of predicted masks."""

import argparse
import csv
import json
import os
import sys
import time

import cv2
import numpy as np

from . import FOOTPATH_CLASS, MEAN, STD
from . import data as D
from .metrics import NAMES, Accumulator, counts

DESCRIPTION = """Pixel accuracy, footpath IoU, precision and recall, per image and overall, of
  --model M.onnx   run through OpenCV DNN with the C++ Segmenter's pre/post-processing (resize
                   to the input size, RGB ImageNet normalisation, softmax margin resized
                   bilinearly to the mask's size, footpath where P >= --threshold), or
  --predictions D  a folder of predicted masks D/STEM.png (nonzero = footpath),
against the ground truth of one or more datasets (--data SPEC, see train_segmentation --help;
pixels the label map calls ignore are left out). Metrics are computed at the ground truth's
resolution. Overall: "pooled" (counts summed over all images) and "mean_per_image".
The input size comes from --width/--height, else the model's metadata, else its input shape."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="evaluate_segmentation", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--model", help="ONNX model")
    src.add_argument("--predictions", help="folder of predicted masks STEM.png")
    ap.add_argument("--data", action="append", required=True, metavar="SPEC")
    ap.add_argument("--width", type=int, default=None)
    ap.add_argument("--height", type=int, default=None)
    ap.add_argument("--threshold", type=float, default=0.5)
    ap.add_argument("--footpath-class", type=int, default=None, help="default: metadata, else %d" % FOOTPATH_CLASS)
    ap.add_argument("--threads", type=int, default=2, help="OpenCV threads (default 2, as the robot)")
    ap.add_argument("--per-image", default=None, metavar="CSV", help="write per-image metrics here")
    ap.add_argument("--json", default=None, help="write the summary (and per-image metrics) as JSON here")
    ap.add_argument("--save-masks", default=None, metavar="DIR", help="write the predicted masks here")
    ap.add_argument("--by-source", action="store_true",
                    help="also pool the metrics per source world, from each dataset's sources.txt "
                         "(NAME WORLD per line, written by make_dataset): per scenario of a scenarios set")
    ap.add_argument("--quiet", action="store_true", help="no per-image lines")
    return ap.parse_args(argv)


def fmt(v):
    return "n/a" if v is None else "%.4f" % v


def summary_line(label, sm):
    return ("%s (%d images): pooled " % (label, sm["images"]) +
            " ".join("%s %s" % (k, fmt(sm["pooled"][k])) for k in NAMES) + "; mean per image " +
            " ".join("%s %s" % (k, fmt(sm["mean_per_image"][k])) for k in NAMES))


def read_sources(root):
    """{image stem: source world} from ROOT/sources.txt, or a DatasetError saying how to get one."""
    path = os.path.join(root, "sources.txt")
    if not os.path.exists(path):
        raise D.DatasetError("%s has no sources.txt (NAME WORLD per line) for --by-source: make_dataset "
                             "writes one; regenerate the set, or leave --by-source out" % root)
    out = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            parts = line.split()
            if len(parts) != 2:
                raise D.DatasetError("%s:%d: expected 'NAME WORLD', got %r" % (path, n, line.rstrip()))
            out[parts[0]] = parts[1]
    return out


def main(argv=None):
    args = parse_args(argv)

    def fail(msg):
        print("evaluate_segmentation: error: %s" % msg, file=sys.stderr)
        return 2

    try:
        sets = []
        for spec in args.data:
            ds = D.parse_spec(spec)
            root, lmap = ds.root, ds.label_map
            samples = ds.scan(check=True)
            sources = {}
            if args.by_source:
                sources = read_sources(root)
                missing = [s.stem for s in samples if s.stem not in sources]
                if missing:
                    raise D.DatasetError("%s/sources.txt does not name the world of %d images (%s%s)" % (
                        root, len(missing), ", ".join(missing[:5]), ", ..." if len(missing) > 5 else ""))
            sets.append((spec, lmap, samples, sources))
    except (D.DatasetError, ValueError) as e:
        return fail(str(e))

    seg, info = None, {}
    if args.model:
        from .cvinfer import CvSegmenter, onnx_input_size, onnx_metadata
        if not os.path.exists(args.model):
            return fail("%s: no such file" % args.model)
        meta = onnx_metadata(args.model)
        shape = onnx_input_size(args.model)
        width = args.width or meta.get("input_width") or (shape[0] if shape else None)
        height = args.height or meta.get("input_height") or (shape[1] if shape else None)
        if not width or not height:
            return fail("input size unknown: give --width and --height")
        if shape and shape != (width, height):
            return fail("%s has a fixed input of %dx%d (WxH); --width/--height ask for %dx%d" % (
                args.model, shape[0], shape[1], width, height))
        fp_class = (args.footpath_class if args.footpath_class is not None
                    else meta.get("footpath_class", FOOTPATH_CLASS))
        try:
            seg = CvSegmenter(args.model, width, height, args.threads, meta.get("mean", MEAN), meta.get("std", STD),
                              fp_class, args.threshold)
        except cv2.error as e:
            return fail("OpenCV DNN cannot load %s: %s" % (args.model, e))
        info = {"model": os.path.abspath(args.model), "input_width": width, "input_height": height,
                "footpath_class": fp_class, "threshold": args.threshold, "threads": args.threads}
    else:
        info = {"predictions": os.path.abspath(args.predictions)}
    if args.save_masks:
        os.makedirs(args.save_masks, exist_ok=True)

    overall = Accumulator()
    per_source = {}
    per_set = {}
    rows = []
    times = []
    for spec, lmap, samples, sources in sets:
        acc = Accumulator()
        for s in samples:
            target = D.read_target(s.mask, lmap)
            if seg is not None:
                rgb = D.read_rgb(s.image)
                t0 = time.perf_counter()
                pred = seg.mask(rgb)
                times.append((time.perf_counter() - t0) * 1000)
            else:
                path = os.path.join(args.predictions, s.stem + ".png")
                p = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
                if p is None:
                    return fail("no prediction %s for %s" % (path, s.image))
                if p.shape != target.shape:
                    return fail("prediction %s is %dx%d, ground truth %s is %dx%d (WxH)" % (
                        path, p.shape[1], p.shape[0], s.mask, target.shape[1], target.shape[0]))
                pred = p > 0
            if args.save_masks:
                cv2.imwrite(os.path.join(args.save_masks, s.stem + ".png"), pred.astype(np.uint8) * 255)
            c = counts(pred, target)
            sc = acc.add_counts(s.stem, c)
            overall.add_counts(s.stem, c)
            if args.by_source:
                per_source.setdefault(sources[s.stem], Accumulator()).add_counts(s.stem, c)
            rows.append(dict({"dataset": spec, "image": s.stem}, **sc))
            if not args.quiet:
                print("%s %s: " % (spec, s.stem) + " ".join("%s %s" % (k, fmt(sc[k])) for k in NAMES))
        per_set[spec] = acc.summary()

    summary = overall.summary()
    for spec, sm in per_set.items():
        print(summary_line("dataset " + spec, sm))
    source_summaries = {k: a.summary() for k, a in sorted(per_source.items())}
    for name, sm in source_summaries.items():
        print(summary_line("source " + name, sm))
    print("overall (%d images): pooled " % summary["images"] +
          " ".join("%s %s" % (k, fmt(summary["pooled"][k])) for k in NAMES))
    if times:
        print("OpenCV DNN segment() incl. pre/post-processing: median %.1f ms per image (%d threads)" % (
            float(np.median(times)), args.threads))
        info["median_ms_per_image"] = float(np.median(times))
    if args.per_image:
        with open(args.per_image, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["dataset", "image"] + list(NAMES))
            w.writeheader()
            for r in rows:
                w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"info": info, "overall": summary, "datasets": per_set, "sources": source_summaries,
                       "per_image": rows}, f, indent=1)
    return 0
