"""scripts/train_segmentation: train the footpath U-Net (ResNet18 encoder, from scratch)."""

import argparse
import json
import logging
import math
import os
import signal
import sys
import time

import numpy as np

from . import FOOTPATH_CLASS, IGNORE, MEAN, STD
from . import data as D
from .metrics import Accumulator

DESCRIPTION = """Train a U-Net with a ResNet18 encoder (segmentation_models_pytorch, randomly
initialised: no pretrained weights can be downloaded here) for footpath (1) vs background (0),
2 output channels (softmax; channel 1 = footpath, the launch files' footpath_class:=1).

Datasets (--data, --val-data; repeatable) are folders DIR/images/STEM.png|jpg + DIR/masks/STEM.png,
named as "DIR", "DIR;split=train" (lines "SPLIT STEM" of DIR/splits.txt) and/or
"DIR;labels=MAP": the label map turns mask values into 1 footpath / 0 background / ignore,
default "0:0,1:1,255:1" (any other value is an error); CamVid: "4:1,11:ignore,*:0".
Every image and mask is checked before training (missing masks, size mismatches, unknown values
are reported by file name).

Augmentation (training only): random crop (half the samples), 50% horizontal flips, cast-shadow
polygons, photometric jitter. Deterministic: the data order and every augmentation draw come from
--seed, the epoch and the sample index, so a resumed run equals an uninterrupted one.

Writes OUTPUT/last.pt (every --ckpt-every steps, each epoch and when stopped by SIGINT/SIGTERM,
--max-steps or --time-limit), OUTPUT/best.pt (best validation footpath IoU, with --val-data),
OUTPUT/train.log and OUTPUT/history.json. --resume continues from a checkpoint (auto:
OUTPUT/last.pt). Uses CUDA when available (--device to choose)."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="train_segmentation", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", action="append", required=True, metavar="SPEC", help="training dataset spec")
    ap.add_argument("--val-data", action="append", default=[], metavar="SPEC",
                    help="validation dataset spec (evaluated at the end of each epoch)")
    ap.add_argument("--output", required=True, help="output folder (checkpoints, log)")
    ap.add_argument("--height", type=int, default=256, help="network input height (multiple of 32)")
    ap.add_argument("--width", type=int, default=320, help="network input width (multiple of 32)")
    ap.add_argument("--decoder-channels", default="64,32,16,16,8",
                    help="5 decoder widths, or 'default' for smp's 256,128,64,32,16 (default %(default)s)")
    ap.add_argument("--epochs", type=int, default=40)
    ap.add_argument("--steps", type=int, default=None,
                    help="train this many steps in all instead of --epochs (the schedule spans them), so that "
                         "runs on data sets of different sizes compare at equal steps")
    ap.add_argument("--batch-size", type=int, default=8)
    ap.add_argument("--lr", type=float, default=2e-3, help="peak AdamW learning rate (cosine decay)")
    ap.add_argument("--weight-decay", type=float, default=1e-4)
    ap.add_argument("--warmup-steps", type=int, default=50)
    ap.add_argument("--dice-weight", type=float, default=0.0,
                    help="add this times the soft Dice loss of the footpath class to the cross-entropy")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--max-steps", type=int, default=None,
                    help="stop (with a checkpoint) after this many steps in all; does not change the schedule")
    ap.add_argument("--time-limit", type=float, default=None, metavar="MIN",
                    help="stop (with a checkpoint) after this many minutes of this run")
    ap.add_argument("--resume", default=None, metavar="CKPT", help="checkpoint to continue from, or 'auto'")
    ap.add_argument("--init-from", default=None, metavar="CKPT",
                    help="start from this checkpoint's weights with a fresh optimizer and schedule (fine-tuning "
                         "on other data); an exported MODEL.onnx works too (its folded BatchNorm is re-split "
                         "on training images); ignored when the run resumes")
    ap.add_argument("--ckpt-every", type=int, default=100, metavar="STEPS")
    ap.add_argument("--device", default="auto", help="auto (cuda when available), cpu, cuda, cuda:1, ...")
    ap.add_argument("--threads", type=int, default=0, help="torch CPU threads (0: torch's default)")
    ap.add_argument("--flip-p", type=float, default=0.5)
    ap.add_argument("--shadow-p", type=float, default=0.4)
    ap.add_argument("--photometric-p", type=float, default=0.8)
    ap.add_argument("--crop-min-scale", type=float, default=0.75)
    ap.add_argument("--viewpoint-p", type=float, default=0.0,
                    help="probability of the low-camera viewpoint warp for frames of a spec with horizon=")
    ap.add_argument("--viewpoint-aim-p", type=float, default=0.0,
                    help="share of the viewpoint warps that put the camera on the footpath (a pavement "
                         "strip beside the road seen from on it) rather than a random sideways step")
    ap.add_argument("--camera-p", type=float, default=0.0,
                    help="probability of camera effects (motion blur, vignetting, exposure, colour cast, JPEG)")
    ap.add_argument("--dice-per-image", action="store_true",
                    help="Dice per image, averaged, so that a small footpath counts as much as a large one")
    ap.add_argument("--no-augment", action="store_true")
    ap.add_argument("--log", default=None, help="log file (default OUTPUT/train.log, appended)")
    ap.add_argument("--log-every", type=int, default=10, metavar="STEPS")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar (log lines only)")
    args = ap.parse_args(argv)
    for name in ("height", "width"):
        v = getattr(args, name)
        if v <= 0 or v % 32:
            ap.error("--%s %d: must be a positive multiple of 32" % (name, v))
    return args


class Progress:
    """tqdm when installed, else a line every few percent."""

    def __init__(self, total, initial, enabled):
        self.bar = None
        self.total, self.n, self.enabled = total, initial, enabled
        self.last_print = 0.0
        if enabled:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)
            except ImportError:
                pass

    def update(self, info):
        self.n += 1
        if self.bar is not None:
            self.bar.set_postfix_str(info, refresh=False)
            self.bar.update(1)
        elif self.enabled and (time.time() - self.last_print > 10 or self.n == self.total):
            self.last_print = time.time()
            print("step %d/%d (%.0f%%) %s" % (self.n, self.total, 100.0 * self.n / max(1, self.total), info),
                  file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def make_logger(path):
    log = logging.getLogger("train_segmentation")
    log.handlers[:] = []
    log.setLevel(logging.INFO)
    log.propagate = False
    fh = logging.FileHandler(path)
    fh.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(fh)
    return log


def load_sets(specs, width, height, log):
    """-> (list of (rgb, target) resized to the input size, list of names, dataset descriptions,
    list of each pair's horizon: None, or the spec's horizon for the viewpoint augmentation)."""
    pairs, names, described, horizons = [], [], [], []
    for spec in specs:
        ds = D.parse_spec(spec)
        samples = ds.scan(check=True)
        for s in samples:
            rgb = D.read_rgb(s.image)
            target = D.read_target(s.mask, ds.label_map)
            pairs.append(D.resize_pair(rgb, target, width, height))
            names.append(s.image)
            horizons.append(ds.horizon)
        described.append({"spec": spec, "root": os.path.abspath(ds.root), "split": ds.split,
                          "labels": ds.label_map.text, "images": len(samples)})
        log.info("dataset %s: %d images", spec, len(samples))
    return pairs, names, described, horizons


def to_tensors(batch, torch, device):
    x = np.stack([p[0] for p in batch]).astype(np.float32) / 255.0
    x = (x - np.asarray(MEAN, np.float32)) / np.asarray(STD, np.float32)
    x = torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2)))
    y = torch.from_numpy(np.stack([p[1] for p in batch]).astype(np.int64))
    return x.to(device), y.to(device)


def soft_dice(logits, y, torch, per_image=False):
    """1 - soft Dice of the footpath class over the batch (or per image, averaged), ignore pixels
    left out."""
    valid = (y != IGNORE).float()
    p = torch.softmax(logits, 1)[:, FOOTPATH_CLASS] * valid
    t = (y == 1).float()
    dims = (1, 2) if per_image else (0, 1, 2)
    inter = (p * t).sum(dims)
    return (1 - (2 * inter + 1) / (p.sum(dims) + t.sum(dims) + 1)).mean()


def validate(model, pairs, torch, device, batch_size):
    model.eval()
    acc = Accumulator()
    with torch.no_grad():
        for i in range(0, len(pairs), batch_size):
            chunk = pairs[i:i + batch_size]
            x, _ = to_tensors(chunk, torch, device)
            logits = model(x)
            pred = (logits.argmax(1) == FOOTPATH_CLASS).cpu().numpy()
            for j, (_, target) in enumerate(chunk):
                acc.add(str(i + j), pred[j], target)
    model.train()
    return acc.summary()


ARCHITECTURE_KEYS = ("decoder_channels", "input_height", "input_width", "encoder")


def architecture_mismatch(saved, config):
    """The first architecture key on which a saved config differs from this run's: (key, saved value)."""
    for key in ARCHITECTURE_KEYS:
        if saved.get(key) != config[key]:
            return key, saved.get(key)
    return None


def init_from_onnx(model, path, config, train_pairs, batch, torch, say):
    """--init-from MODEL.onnx: the exported weights, BatchNorm re-split on up to 64 training images
    (onnx_weights.py says why), held to the export's parity check. -> nonzero on error (said)."""
    from .onnx_tools import parity_check
    from .onnx_weights import OnnxWeightsError, load_onnx_weights
    picks = train_pairs[::max(1, len(train_pairs) // 64)][:64]
    batches = [to_tensors(picks[i:i + batch], torch, "cpu")[0] for i in range(0, len(picks), batch)]
    try:
        loaded, cfg = load_onnx_weights(path, batches)
    except (OnnxWeightsError, OSError) as e:
        say("error: --init-from %s: %s", path, e)
        return 1
    wrong = architecture_mismatch(cfg, config)
    if wrong:
        say("error: %s was exported with %s=%s, this run has %s", path, wrong[0], wrong[1], config[wrong[0]])
        return 1
    parity = parity_check(loaded, path, [rgb for rgb, _ in picks[:batch]], config["input_width"],
                          config["input_height"])
    if not parity["passed"]:
        say("error: the weights read from %s do not match OpenCV DNN's run of it: max |logit diff| %.2e, "
            "mask agreement %.5f", path, parity["max_abs_logit_diff"], parity["mask_agreement"])
        return 1
    model.load_state_dict(loaded.state_dict())
    say("initialised from the weights of %s (exported at step %s; BatchNorm re-split on %d training images; "
        "max |logit diff| to OpenCV DNN %.1e); fresh optimizer and schedule", path, cfg.get("step"), len(picks),
        parity["max_abs_logit_diff"])
    return 0


def main(argv=None):
    args = parse_args(argv)
    os.makedirs(args.output, exist_ok=True)
    log = make_logger(args.log or os.path.join(args.output, "train.log"))

    import torch
    from .model import atomic_save, build_model, parse_channels
    if args.threads > 0:
        torch.set_num_threads(args.threads)
    if args.device == "auto":
        device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    else:
        device = torch.device(args.device)
    decoder = parse_channels(args.decoder_channels)

    def say(msg, *a):
        log.info(msg, *a)
        print("train_segmentation: " + (msg % a if a else msg), file=sys.stderr, flush=True)

    say("start: device %s, torch %s, %d threads, argv %s", device, torch.__version__,
        torch.get_num_threads(), " ".join(sys.argv[1:] if argv is None else argv))
    try:
        train_pairs, _, train_desc, train_horizons = load_sets(args.data, args.width, args.height, log)
        val_pairs, _, val_desc, _ = load_sets(args.val_data, args.width, args.height, log)
    except (D.DatasetError, ValueError) as e:
        say("error: %s", e)
        return 2

    n = len(train_pairs)
    batch = min(args.batch_size, n)
    steps_per_epoch = n // batch
    total_steps = args.steps if args.steps else steps_per_epoch * args.epochs
    config = {"encoder": "resnet18", "decoder_channels": list(decoder), "classes": 2,
              "footpath_class": FOOTPATH_CLASS, "input_height": args.height, "input_width": args.width,
              "mean": list(MEAN), "std": list(STD), "pretrained": False, "seed": args.seed,
              "train_data": train_desc, "val_data": val_desc}

    import segmentation_models_pytorch  # noqa: F401  (imported before seeding: importing it draws random numbers)
    torch.manual_seed(args.seed)
    model = build_model(decoder).to(device)
    opt = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=args.weight_decay)

    def lr_factor(step):
        if step < args.warmup_steps:
            return (step + 1) / args.warmup_steps
        t = (step - args.warmup_steps) / max(1, total_steps - args.warmup_steps)
        return 0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(1.0, t)))

    sched = torch.optim.lr_scheduler.LambdaLR(opt, lr_factor)
    loss_fn = torch.nn.CrossEntropyLoss(ignore_index=IGNORE)
    step, best_iou, history = 0, -1.0, []

    resume = args.resume
    if resume == "auto":
        resume = os.path.join(args.output, "last.pt")
        if not os.path.exists(resume):
            resume = None
    start_from = resume or args.init_from
    if start_from and not resume and start_from.endswith(".onnx"):
        if init_from_onnx(model, start_from, config, train_pairs, batch, torch, say):
            return 2
        start_from = None
    if start_from:
        ckpt = torch.load(start_from, map_location=device)
        wrong = architecture_mismatch(ckpt["config"], config)
        if wrong:
            say("error: %s was trained with %s=%s, this run has %s", start_from, wrong[0], wrong[1], config[wrong[0]])
            return 2
        model.load_state_dict(ckpt["model"])
        if not resume:
            say("initialised from the weights of %s (step %d there); fresh optimizer and schedule",
                start_from, ckpt["step"])
    if resume:
        opt.load_state_dict(ckpt["optimizer"])
        sched.load_state_dict(ckpt["scheduler"])
        step, best_iou, history = ckpt["step"], ckpt.get("best_iou", -1.0), ckpt.get("history", [])
        say("resumed from %s at step %d", resume, step)

    augment = None if args.no_augment else D.Augmenter(args.flip_p, args.photometric_p, args.shadow_p,
                                                       args.crop_min_scale, viewpoint_p=args.viewpoint_p,
                                                       camera_p=args.camera_p,
                                                       viewpoint_aim_p=args.viewpoint_aim_p)

    def checkpoint(path, epoch):
        atomic_save({"model": model.state_dict(), "optimizer": opt.state_dict(),
                     "scheduler": sched.state_dict(), "step": step, "epoch": epoch, "best_iou": best_iou,
                     "history": history, "config": config, "args": vars(args)}, path)

    stop = {"why": None}

    def on_signal(signum, _frame):
        stop["why"] = "signal %d" % signum
    old_handlers = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}

    say("%d training images (%d steps/epoch at batch %d, %d steps in all), %d validation images, "
        "input %dx%d (WxH), decoder %s", n, steps_per_epoch, batch, total_steps, len(val_pairs),
        args.width, args.height, ",".join(map(str, decoder)))
    start = time.time()
    progress = Progress(total_steps, step, not args.no_progress)
    model.train()
    run_losses = []
    try:
        while step < total_steps and stop["why"] is None:
            epoch, pos = divmod(step, steps_per_epoch)
            order = np.random.default_rng([args.seed, epoch, 7]).permutation(n)
            b0 = pos * batch
            idx = order[b0:b0 + batch]
            items = []
            for i in idx:
                rgb, target = train_pairs[i]
                if augment is not None:
                    rgb, target = augment(rgb, target, D.sample_rng(args.seed, epoch, int(i)), train_horizons[i])
                items.append((rgb, target))
            x, y = to_tensors(items, torch, device)
            t0 = time.time()
            logits = model(x)
            loss = loss_fn(logits, y)
            if args.dice_weight > 0:
                loss = loss + args.dice_weight * soft_dice(logits, y, torch, args.dice_per_image)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            step += 1
            run_losses.append(float(loss))
            progress.update("loss %.4f lr %.2e" % (float(loss), sched.get_last_lr()[0]))
            if step % args.log_every == 0 or step == total_steps:
                log.info("step %d/%d epoch %d loss %.4f (mean of last %d: %.4f) lr %.3e %.2f s/step",
                         step, total_steps, epoch, float(loss), len(run_losses), float(np.mean(run_losses)),
                         sched.get_last_lr()[0], time.time() - t0)
                run_losses = []
            end_of_epoch = step % steps_per_epoch == 0
            if end_of_epoch:
                entry = {"step": step, "epoch": epoch + 1, "minutes": (time.time() - start) / 60.0}
                if val_pairs:
                    summary = validate(model, val_pairs, torch, device, batch)
                    entry["val_iou"] = summary["pooled"]["iou"]
                    entry["val_pixel_accuracy"] = summary["pooled"]["pixel_accuracy"]
                    say("epoch %d: val pooled footpath IoU %.4f, pixel accuracy %.4f", epoch + 1,
                        entry["val_iou"] or 0.0, entry["val_pixel_accuracy"] or 0.0)
                    if (entry["val_iou"] or 0.0) > best_iou:
                        best_iou = entry["val_iou"] or 0.0
                        checkpoint(os.path.join(args.output, "best.pt"), epoch + 1)
                history.append(entry)
            if end_of_epoch or step % args.ckpt_every == 0:
                checkpoint(os.path.join(args.output, "last.pt"), step // steps_per_epoch)
            if args.max_steps is not None and step >= args.max_steps:
                stop["why"] = "--max-steps %d" % args.max_steps
            elif args.time_limit is not None and time.time() - start > args.time_limit * 60:
                stop["why"] = "--time-limit %g min" % args.time_limit
    finally:
        progress.close()
        for s, h in old_handlers.items():
            signal.signal(s, h)
    checkpoint(os.path.join(args.output, "last.pt"), step // max(1, steps_per_epoch))
    with open(os.path.join(args.output, "history.json"), "w") as f:
        json.dump(history, f, indent=1)
    say("%s at step %d/%d after %.1f min; checkpoint %s", "stopped by " + stop["why"] if stop["why"] else "done",
        step, total_steps, (time.time() - start) / 60.0, os.path.join(args.output, "last.pt"))
    return 0
