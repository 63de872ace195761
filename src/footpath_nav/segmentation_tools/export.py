"""scripts/export_onnx: checkpoint -> ONNX for OpenCV 4.6 DNN, with the parity check."""

import argparse
import json
import os
import sys

from . import data as D

DESCRIPTION = """Export a checkpoint of scripts/train_segmentation to ONNX for the Segmentation
nodelet (OpenCV 4.6 DNN): fixed input 1x3xHxW "input" -> 1x2xHxW "logits" (channel 1 =
footpath), legacy exporter, opset 11, constant folding, eval-mode BatchNorm, float32 weights,
Identity nodes removed; the input size and normalisation are stored in the model's metadata.

Then the parity check, which is part of the export: OpenCV DNN against PyTorch on the same input
blobs of real images (--parity-data, default: the checkpoint's validation data, else its training
data): max |logit diff| <= --max-logit-diff (1e-3) and footpath-mask agreement >= --min-agreement
(99.9%), or the export fails (exit 1) and the ONNX file is removed. Runs on the CPU."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="export_onnx", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="a .pt of scripts/train_segmentation (last.pt, best.pt)")
    ap.add_argument("--output", required=True, help="the .onnx to write")
    ap.add_argument("--height", type=int, default=None, help="input height (default: the training size)")
    ap.add_argument("--width", type=int, default=None, help="input width (default: the training size)")
    ap.add_argument("--parity-data", action="append", default=[], metavar="SPEC",
                    help="dataset spec(s) of the parity images (see train_segmentation --help)")
    ap.add_argument("--parity-images", type=int, default=16, help="how many images (evenly spaced; default 16)")
    ap.add_argument("--max-logit-diff", type=float, default=1e-3)
    ap.add_argument("--min-agreement", type=float, default=0.999)
    ap.add_argument("--threads", type=int, default=2, help="OpenCV threads of the parity run")
    ap.add_argument("--opset", type=int, default=11)
    ap.add_argument("--report", default=None, help="write the export and parity results as JSON here")
    return ap.parse_args(argv)


def pick_images(specs, count):
    samples = []
    for spec in specs:
        samples += D.parse_spec(spec).scan(check=False)
    if not samples:
        return []
    count = min(count, len(samples))
    idx = sorted(set(int(round(i * (len(samples) - 1) / max(1, count - 1))) for i in range(count)))
    return [(samples[i].image, D.read_rgb(samples[i].image)) for i in idx]


def main(argv=None):
    args = parse_args(argv)
    import torch
    torch.set_num_threads(max(1, args.threads))
    from .model import file_sha256, load_checkpoint
    from .onnx_tools import ExportError, export, parity_check

    def fail(msg):
        print("export_onnx: error: %s" % msg, file=sys.stderr)
        return 1

    try:
        model, ckpt = load_checkpoint(args.checkpoint)
    except (OSError, ValueError, RuntimeError, KeyError) as e:
        return fail("cannot load %s: %s" % (args.checkpoint, e))
    cfg = ckpt["config"]
    width = args.width or cfg["input_width"]
    height = args.height or cfg["input_height"]
    specs = args.parity_data or [d["spec"] for d in cfg.get("val_data", [])] or \
        [d["spec"] for d in cfg.get("train_data", [])]
    try:
        images = pick_images(specs, args.parity_images)
    except (D.DatasetError, ValueError) as e:
        return fail("parity images: %s" % e)
    if not images:
        return fail("no parity images (give --parity-data)")

    meta = {"encoder": cfg["encoder"], "decoder_channels": cfg["decoder_channels"], "classes": cfg["classes"],
            "footpath_class": cfg["footpath_class"], "input_width": width, "input_height": height,
            "trained_width": cfg["input_width"], "trained_height": cfg["input_height"],
            "mean": cfg["mean"], "std": cfg["std"], "pretrained": cfg.get("pretrained", False),
            "step": ckpt.get("step"), "checkpoint_sha256": file_sha256(args.checkpoint),
            "train_data": [d["spec"] for d in cfg.get("train_data", [])]}
    out_dir = os.path.dirname(os.path.abspath(args.output))
    os.makedirs(out_dir, exist_ok=True)
    try:
        removed = export(model, args.output, width, height, metadata=meta, opset=args.opset)
        result = parity_check(model, args.output, [img for _, img in images], width, height,
                              threads=args.threads, mean=cfg["mean"], std=cfg["std"],
                              footpath_class=cfg["footpath_class"], max_logit_diff=args.max_logit_diff,
                              min_mask_agreement=args.min_agreement)
    except ExportError as e:
        if os.path.exists(args.output):
            os.remove(args.output)
        return fail(str(e))
    except Exception as e:  # OpenCV's importer raises cv2.error on graphs it cannot load
        if os.path.exists(args.output):
            os.remove(args.output)
        return fail("%s: %s" % (type(e).__name__, e))
    result.update({"onnx": os.path.abspath(args.output), "bytes": os.path.getsize(args.output),
                   "identity_nodes_removed": removed, "input_width": width, "input_height": height,
                   "parity_images": [p for p, _ in images]})
    if args.report:
        with open(args.report, "w") as f:
            json.dump(result, f, indent=1)
    line = ("parity on %d images: max |logit diff| %.3g (limit %g), mask agreement %.5f%% (limit %.3f%%)" % (
        result["images"], result["max_abs_logit_diff"], args.max_logit_diff,
        100 * result["mask_agreement"], 100 * args.min_agreement))
    if not result["passed"]:
        os.remove(args.output)
        return fail(line + ": FAILED, %s removed" % args.output)
    print("export_onnx: %s (%dx%d WxH, %.1f MB): %s: passed" % (
        args.output, width, height, result["bytes"] / 1e6, line))
    return 0
