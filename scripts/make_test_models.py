#!/usr/bin/env python3
"""Build small, real ONNX test models that stand in for the footpath U-Net.

    .venv/bin/python scripts/make_test_models.py --output-dir models/test [--height 256 --width 320]

Input  "input": float32 1x3xHxW, RGB normalised as (x/255 - mean)/std (ImageNet mean/std).
Net:   Conv 1x1 (folds the de-normalisation, 6 signed channel differences
       r-g, g-r, g-b, b-g, r-b, b-r)  ->  Relu  ->  Conv 3x3 pad 1 stride 2 (smoothing
       kernel [1 2 1]^T[1 2 1]/16), output at half resolution (H/2 x W/2 for even H, W).
       The Relu channels sum to 2*(max - min) = 2*chroma, so with sat = max(r,g,b) - min(r,g,b)
       in 0..1 colour units:
         background logit = K * (sat - T),  footpath logit = K * (T - sat).
Files:
  grey_vs_green.onnx          output "logits" 1x2x(H/2)x(W/2); channel 0 background, 1 footpath
  grey_vs_green_sigmoid.onnx  output "logits" 1x1x(H/2)x(W/2); footpath logit (sigmoid)
  flat_output.onnx            grey_vs_green followed by Flatten -> "logits" 1 x (2*H/2*W/2)
  corrupt.onnx                2048 deterministic garbage bytes (seeded)

Opset 11, float32 initialisers only, no Identity nodes, fixed input shape. Unless
--no-verify is given, every good model is loaded with cv2.dnn.readNetFromONNX and checked
on a synthetic grey/green image (and on the procedural footpath scene if importable).
"""

import argparse
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

MEAN = np.array([0.485, 0.456, 0.406], np.float32)
STD = np.array([0.229, 0.224, 0.225], np.float32)
THRESHOLD = 0.12   # chroma threshold T (0..1 colour units)
GAIN = 60.0        # logit gain K: +-K*T = +-7.2 at full confidence
OPSET = 11
IR_VERSION = 6     # IR version matching opset 11

# (plus channel, minus channel) pairs, channel order R=0, G=1, B=2
DIFF_PAIRS = [(0, 1), (1, 0), (1, 2), (2, 1), (0, 2), (2, 0)]


def _first_conv():
    """Conv 1x1: relu input = (x_p/255 - x_m/255) with x/255 = std*n + mean."""
    w = np.zeros((len(DIFF_PAIRS), 3, 1, 1), np.float32)
    b = np.zeros((len(DIFF_PAIRS),), np.float32)
    for i, (p, m) in enumerate(DIFF_PAIRS):
        w[i, p, 0, 0] = STD[p]
        w[i, m, 0, 0] = -STD[m]
        b[i] = MEAN[p] - MEAN[m]
    return w, b


def _clip_conv():
    """Conv 1x1: sat = 0.5 * sum of the relu'd differences -> (sat, sat - 2T). After a Relu,
    relu(sat) - relu(sat - 2T) - T is sat - T clipped to [-T, T]: pavement and lawn then score
    equally strongly, so the smoothing below does not shift their boundary towards either."""
    w = np.zeros((2, len(DIFF_PAIRS), 1, 1), np.float32)
    w[:, :, 0, 0] = 0.5
    b = np.array([0.0, -2.0 * THRESHOLD], np.float32)
    return w, b


def _second_conv(channels):
    """Conv 3x3 stride 2: smoothed, clipped chroma -> logits. channels: +1 (bg) / -1 (fp)."""
    k1 = np.array([1.0, 2.0, 1.0], np.float32)
    smooth = np.outer(k1, k1) / 16.0
    w = np.zeros((len(channels), 2, 3, 3), np.float32)
    b = np.zeros((len(channels),), np.float32)
    for o, sign in enumerate(channels):
        w[o, 0, :, :] = sign * GAIN * smooth
        w[o, 1, :, :] = -sign * GAIN * smooth
        b[o] = -sign * GAIN * THRESHOLD
    return w.astype(np.float32), b.astype(np.float32)


def build_model(height, width, out_channels=(1.0, -1.0), flatten=False, name="grey_vs_green"):
    """out_channels: sign per output channel (+1 background logit, -1 footpath logit)."""
    w1, b1 = _first_conv()
    wc, bc = _clip_conv()
    w2, b2 = _second_conv(list(out_channels))
    oh = (height + 2 - 3) // 2 + 1
    ow = (width + 2 - 3) // 2 + 1
    nc = len(out_channels)
    inits = [
        numpy_helper.from_array(w1, "conv1_w"), numpy_helper.from_array(b1, "conv1_b"),
        numpy_helper.from_array(wc, "clip_w"), numpy_helper.from_array(bc, "clip_b"),
        numpy_helper.from_array(w2, "conv2_w"), numpy_helper.from_array(b2, "conv2_b"),
    ]
    conv2_out = "conv2_out" if flatten else "logits"
    nodes = [
        helper.make_node("Conv", ["input", "conv1_w", "conv1_b"], ["diff"], name="conv1",
                         kernel_shape=[1, 1], strides=[1, 1], pads=[0, 0, 0, 0]),
        helper.make_node("Relu", ["diff"], ["diff_relu"], name="relu1"),
        helper.make_node("Conv", ["diff_relu", "clip_w", "clip_b"], ["sat"], name="clip",
                         kernel_shape=[1, 1], strides=[1, 1], pads=[0, 0, 0, 0]),
        helper.make_node("Relu", ["sat"], ["sat_relu"], name="relu2"),
        helper.make_node("Conv", ["sat_relu", "conv2_w", "conv2_b"], [conv2_out], name="conv2",
                         kernel_shape=[3, 3], strides=[2, 2], pads=[1, 1, 1, 1]),
    ]
    if flatten:
        nodes.append(helper.make_node("Flatten", ["conv2_out"], ["logits"], name="flatten", axis=1))
        out_shape = [1, nc * oh * ow]
    else:
        out_shape = [1, nc, oh, ow]
    graph = helper.make_graph(
        nodes, name,
        [helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, height, width])],
        [helper.make_tensor_value_info("logits", TensorProto.FLOAT, out_shape)],
        initializer=inits)
    model = helper.make_model(graph, producer_name="footpath_nav.make_test_models",
                              producer_version="1", opset_imports=[helper.make_opsetid("", OPSET)])
    model.ir_version = IR_VERSION
    onnx.checker.check_model(model)
    return model


def normalise(rgb):
    """HxWx3 uint8 RGB -> 1x3xHxW float32 network input."""
    x = (rgb.astype(np.float32) / 255.0 - MEAN) / STD
    return np.ascontiguousarray(x.transpose(2, 0, 1)[None])


def footpath_mask_from_output(out):
    """Network output (1xCxhxw) -> bool footpath mask (h x w)."""
    if out.shape[1] == 1:
        return out[0, 0] > 0.0            # sigmoid(logit) > 0.5
    return np.argmax(out[0], axis=0) == 1


def verify(output_dir, height, width):
    import cv2
    ok = True
    # synthetic image: left half grey pavement, right half green grass
    rng = np.random.default_rng(123)
    img = np.zeros((height, width, 3), np.float64)
    img[:, : width // 2] = (135, 135, 130)
    img[:, width // 2:] = (60, 130, 50)
    img += rng.standard_normal((height, width, 1)) * 6 + rng.standard_normal((height, width, 3)) * 2
    img = np.clip(np.rint(img), 0, 255).astype(np.uint8)
    blob = normalise(img)

    scene = None
    try:
        from footpath_nav import footpath_scene as fs
        r = fs.render(0)
        srgb = cv2.resize(r["rgb"], (width, height), interpolation=cv2.INTER_AREA)
        slab = cv2.resize(r["label"], (width // 2, height // 2), interpolation=cv2.INTER_NEAREST)
        scene = (normalise(srgb), slab, fs)
    except Exception as e:  # pragma: no cover - scene is optional here
        print("  (scene check skipped: %s)" % e)

    for fname in ("grey_vs_green.onnx", "grey_vs_green_sigmoid.onnx", "flat_output.onnx"):
        path = os.path.join(output_dir, fname)
        net = cv2.dnn.readNetFromONNX(path)
        net.setInput(blob)
        out = net.forward()
        msg = "  %-28s loaded by OpenCV %s, output shape %s" % (fname, cv2.__version__, tuple(out.shape))
        if out.ndim == 4:
            mask = footpath_mask_from_output(out)
            hw = mask.shape[1] // 2
            left = mask[:, :hw].mean()
            right = mask[:, hw:].mean()
            good = left == 1.0 and right == 0.0
            ok &= good
            msg += ", synthetic: grey->footpath %.3f, green->footpath %.3f %s" % (
                left, right, "OK" if good else "FAIL")
            if out.shape[1] == 2:
                z = out[0] - out[0].max(0)
                p = np.exp(z) / np.exp(z).sum(0)
                msg += ", p(fp|grey) min %.4f" % p[1, :, 1:hw - 1].min()
            if scene is not None:
                sblob, slab, fs = scene
                net.setInput(sblob)
                smask = footpath_mask_from_output(net.forward())
                truth = slab == fs.LABEL_FOOTPATH
                acc = (smask == truth).mean()
                msg += ", scene pixel accuracy %.4f" % acc
                ok &= acc > 0.97
        else:
            good = out.shape == (1, 2 * (height // 2) * (width // 2))
            ok &= good
            msg += " (2-D, as intended)" if good else " FAIL"
        print(msg)
    try:
        cv2.dnn.readNetFromONNX(os.path.join(output_dir, "corrupt.onnx"))
        print("  corrupt.onnx                 unexpectedly loaded!")
        ok = False
    except cv2.error:
        print("  corrupt.onnx                 rejected by OpenCV (as intended)")
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--output-dir", default="models/test")
    ap.add_argument("--height", type=int, default=256)
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--no-verify", action="store_true", help="skip the OpenCV load/mask check")
    args = ap.parse_args()
    if args.height % 2 or args.width % 2:
        ap.error("--height and --width must be even")
    os.makedirs(args.output_dir, exist_ok=True)

    models = {
        "grey_vs_green.onnx": build_model(args.height, args.width, (1.0, -1.0)),
        "grey_vs_green_sigmoid.onnx": build_model(args.height, args.width, (-1.0,),
                                                  name="grey_vs_green_sigmoid"),
        "flat_output.onnx": build_model(args.height, args.width, (1.0, -1.0), flatten=True,
                                        name="flat_output"),
    }
    for fname, model in models.items():
        path = os.path.join(args.output_dir, fname)
        with open(path, "wb") as f:
            f.write(model.SerializeToString())
        print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))
    garbage = np.random.default_rng(20240501).integers(0, 256, size=2048, dtype=np.uint8).tobytes()
    path = os.path.join(args.output_dir, "corrupt.onnx")
    with open(path, "wb") as f:
        f.write(garbage)
    print("wrote %s (%d bytes)" % (path, len(garbage)))

    if not args.no_verify:
        if not verify(args.output_dir, args.height, args.width):
            print("verification FAILED", file=sys.stderr)
            return 1
        print("verification OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
