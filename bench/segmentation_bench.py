#!/usr/bin/env python3
"""OpenCV DNN time per frame of the footpath U-Net (ResNet18 encoder) for several input sizes and
decoder widths, side by side with smp's default decoder at 256x320 (the baseline).

    .venv/bin/python bench/segmentation_bench.py [--threads 2] [--runs 30] [--json out.json]
        [--sizes 256x320,192x256,...] [--decoders default,128,64,32,16,16;64,32,16,16,8]

Each configuration: a randomly initialised model (timing does not depend on the weights: checked
against a trained export, same time within noise), exported by scripts/segmentation_tools (the
same export as scripts/export_onnx), loaded with cv2.dnn.readNetFromONNX, OpenCV backend, CPU
target, cv2.setNumThreads(threads); 3 warm-up forwards each, then --runs rounds in which every
configuration is timed once (round robin, so a burst of load from other processes hits all
configurations alike); reported: the median, 10th and 90th percentile of net.forward() per
configuration, and the load average before and after.
Only the network: the pre/post-processing is timed by the C++ perception_bench.
Sizes are HxW. Prints a markdown table.
"""

import argparse
import json
import os
import sys
import tempfile
import time


import cv2  # noqa: E402
import numpy as np  # noqa: E402


def parse_sizes(text):
    out = []
    for item in text.split(","):
        h, w = item.lower().split("x")
        out.append((int(h), int(w)))
    return out


def load_net(path, h, w):
    net = cv2.dnn.readNetFromONNX(path)
    net.setPreferableBackend(cv2.dnn.DNN_BACKEND_OPENCV)
    net.setPreferableTarget(cv2.dnn.DNN_TARGET_CPU)
    blob = np.random.default_rng(0).standard_normal((1, 3, h, w)).astype(np.float32)
    for _ in range(3):
        net.setInput(blob)
        net.forward()
    return net, blob


def time_model(path, h, w, threads, runs):
    """One model alone (used by ad-hoc checks)."""
    cv2.setNumThreads(threads)
    net, blob = load_net(path, h, w)
    times = []
    for _ in range(runs):
        net.setInput(blob)
        t0 = time.perf_counter()
        net.forward()
        times.append((time.perf_counter() - t0) * 1000.0)
    return float(np.median(times)), float(np.percentile(times, 10)), float(np.percentile(times, 90))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=30, help="timed forwards per configuration (median reported)")
    ap.add_argument("--sizes", default="256x320,224x288,192x256,160x224,128x160",
                    help="HxW list for the slim decoders (default %(default)s)")
    ap.add_argument("--decoders", default="128,64,32,16,16;64,32,16,16,8;32,16,16,8,8",
                    help="';'-separated decoder_channels to time at every size")
    ap.add_argument("--json", help="write the results here too")
    args = ap.parse_args(argv)

    import torch
    torch.set_num_threads(1)
    from footpath_nav.segmentation_tools.model import DEFAULT_DECODER, build_model, parse_channels
    from footpath_nav.segmentation_tools.onnx_tools import export

    configs = [(DEFAULT_DECODER, 256, 320)]
    for dec in args.decoders.split(";"):
        for h, w in parse_sizes(args.sizes):
            configs.append((parse_channels(dec), h, w))

    rows = []
    load_before = os.getloadavg()
    cv2.setNumThreads(args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        nets = []
        for i, (dec, h, w) in enumerate(configs):
            torch.manual_seed(0)
            model = build_model(dec).eval()
            path = os.path.join(tmp, "m%d.onnx" % i)
            export(model, path, w, h)
            nets.append(load_net(path, h, w))
            rows.append({"decoder_channels": list(dec), "height": h, "width": w,
                         "params_m": sum(p.numel() for p in model.parameters()) / 1e6,
                         "onnx_mb": os.path.getsize(path) / 1e6, "threads": args.threads, "runs": args.runs})
        times = [[] for _ in configs]
        for _ in range(args.runs):
            for i, (net, blob) in enumerate(nets):
                net.setInput(blob)
                t0 = time.perf_counter()
                net.forward()
                times[i].append((time.perf_counter() - t0) * 1000.0)
    load_after = os.getloadavg()
    print("| decoder_channels | input HxW | params (M) | ONNX MB | median ms | p10 ms | p90 ms | vs baseline |")
    print("|---|---|---|---|---|---|---|---|")
    for i, row in enumerate(rows):
        row.update(median_ms=float(np.median(times[i])), p10_ms=float(np.percentile(times[i], 10)),
                   p90_ms=float(np.percentile(times[i], 90)))
        base = rows[0]["median_ms"]
        print("| %s%s | %dx%d | %.2f | %.1f | %.1f | %.1f | %.1f | %.2fx |" % (
            ",".join(map(str, row["decoder_channels"])), " (smp default, baseline)" if i == 0 else "",
            row["height"], row["width"], row["params_m"], row["onnx_mb"], row["median_ms"], row["p10_ms"],
            row["p90_ms"], row["median_ms"] / base))
    print("load average (1 min) before %.2f, after %.2f on %d CPUs" % (load_before[0], load_after[0], os.cpu_count()))
    print("OpenCV %s, %d threads, median of %d round-robin forwards after 3 warm-ups"
          % (cv2.__version__, args.threads, args.runs))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"opencv": cv2.__version__, "rows": rows, "loadavg_before": load_before,
                       "loadavg_after": load_after}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
