"""scripts/extract_frames: camera frames from a rosbag, for labelling (numpy + cv2 + rosbag)."""

import argparse
import math
import os
import sys

import cv2
import numpy as np

DESCRIPTION = """Write a bag's camera frames to OUT/images/STEM.png, one every --every seconds of
bag time, or one every --distance metres travelled (from --odom-topic), skipping near-duplicates
(a robot standing still): a frame is kept only when its 32x24 grey thumbnail differs from the last
kept one by at least --min-change (mean absolute difference, 0-255). OUT/frames.csv lists the
stamp of each kept frame. Reads sensor_msgs/Image (rgb8, bgr8, rgba8, bgra8, mono8, mono16) and
sensor_msgs/CompressedImage. Next: prelabel_frames OUT/images --model ..., then LabelMe."""


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="extract_frames", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag", nargs="+", help="rosbag file(s)")
    ap.add_argument("--topic", default="/camera/color/image_raw")
    ap.add_argument("--out", default="frames", help="output folder (default %(default)s)")
    ap.add_argument("--every", type=float, default=1.0, metavar="S", help="seconds of bag time between frames")
    ap.add_argument("--distance", type=float, default=None, metavar="M",
                    help="metres travelled between frames (instead of --every), from --odom-topic")
    ap.add_argument("--odom-topic", default="/odom")
    ap.add_argument("--min-change", type=float, default=2.0,
                    help="skip a frame whose thumbnail differs from the last kept one by less (0 keeps all)")
    ap.add_argument("--max-frames", type=int, default=0, help="stop after this many (0: no limit)")
    args = ap.parse_args(argv)
    if args.every <= 0 and args.distance is None:
        ap.error("--every must be > 0 (or give --distance)")
    if args.distance is not None and args.distance <= 0:
        ap.error("--distance must be > 0")
    return args


class FrameError(ValueError):
    pass


def image_to_bgr(msg):
    """sensor_msgs/Image or CompressedImage -> BGR uint8 array."""
    if hasattr(msg, "format") and not hasattr(msg, "encoding"):
        img = cv2.imdecode(np.frombuffer(msg.data, np.uint8), cv2.IMREAD_COLOR)
        if img is None:
            raise FrameError("compressed image (%s) cannot be decoded" % msg.format)
        return img
    enc = msg.encoding.lower()
    channels = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8uc1": 1, "8uc3": 3, "mono16": 1}
    if enc not in channels:
        raise FrameError("encoding %r is not supported (rgb8, bgr8, rgba8, bgra8, mono8, mono16)" % msg.encoding)
    dtype = np.uint16 if enc == "mono16" else np.uint8
    itemsize = np.dtype(dtype).itemsize
    c = channels[enc]
    if msg.step < msg.width * c * itemsize or len(msg.data) < msg.step * msg.height:
        raise FrameError("%dx%d %s image with step %d and %d bytes: too short" % (
            msg.width, msg.height, msg.encoding, msg.step, len(msg.data)))
    buf = np.frombuffer(msg.data, np.uint8)[:msg.step * msg.height].reshape(msg.height, msg.step)
    img = buf[:, :msg.width * c * itemsize].copy().view(dtype).reshape(msg.height, msg.width, c)
    if dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    if c == 1:
        return cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    code = {"rgb8": cv2.COLOR_RGB2BGR, "rgba8": cv2.COLOR_RGBA2BGR, "bgra8": cv2.COLOR_BGRA2BGR}.get(enc)
    return cv2.cvtColor(img, code) if code is not None else img


def thumbnail(bgr):
    return cv2.resize(cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY), (32, 24), interpolation=cv2.INTER_AREA).astype(np.float32)


class Selector:
    """Which frames to keep: by time or distance, then not a near-duplicate of the last kept one."""

    def __init__(self, every, distance, min_change):
        self.every, self.distance, self.min_change = every, distance, min_change
        self.last_t, self.last_pos, self.last_thumb = None, None, None
        self.pos = None
        self.skipped_duplicates = 0

    def odom(self, x, y):
        self.pos = (x, y)

    def due(self, t):
        if self.distance is not None:
            if self.pos is None:
                return False
            return self.last_pos is None or math.hypot(self.pos[0] - self.last_pos[0],
                                                       self.pos[1] - self.last_pos[1]) >= self.distance
        return self.last_t is None or t - self.last_t >= self.every - 1e-6

    def offer(self, t, bgr):
        """-> True when this frame is kept."""
        if not self.due(t):
            return False
        thumb = thumbnail(bgr)
        if self.last_thumb is not None and self.min_change > 0 and \
                float(np.abs(thumb - self.last_thumb).mean()) < self.min_change:
            self.skipped_duplicates += 1
            return False
        self.last_t, self.last_pos, self.last_thumb = t, self.pos, thumb
        return True


def main(argv=None):
    args = parse_args(argv)
    try:
        import rosbag
    except ImportError:
        print("extract_frames: error: python3-rosbag is needed (make setup)", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(args.out, "images"), exist_ok=True)
    sel = Selector(args.every, args.distance, args.min_change)
    topics = [args.topic] + ([args.odom_topic] if args.distance is not None else [])
    kept, bad, seen = [], 0, 0
    for path in args.bag:
        try:
            bag = rosbag.Bag(path)
        except Exception as e:  # rosbag raises ROSBagException, OSError, ...
            print("extract_frames: error: %s: %s" % (path, e), file=sys.stderr)
            return 2
        with bag:
            info = bag.get_type_and_topic_info().topics
            if args.topic not in info:
                print("extract_frames: error: %s has no topic %s (it has: %s)" % (
                    path, args.topic, ", ".join(sorted(info))), file=sys.stderr)
                return 2
            if args.distance is not None and args.odom_topic not in info:
                print("extract_frames: error: %s has no %s for --distance" % (path, args.odom_topic), file=sys.stderr)
                return 2
            prefix = os.path.splitext(os.path.basename(path))[0]
            for topic, msg, t in bag.read_messages(topics=topics):
                if topic == args.odom_topic and args.distance is not None:
                    p = msg.pose.pose.position
                    sel.odom(p.x, p.y)
                    continue
                seen += 1
                stamp = msg.header.stamp.to_sec() if msg.header.stamp.to_sec() > 0 else t.to_sec()
                try:
                    bgr = image_to_bgr(msg)
                except FrameError as e:
                    bad += 1
                    if bad <= 3:
                        print("extract_frames: skipped a frame at %.3f: %s" % (stamp, e), file=sys.stderr)
                    continue
                if not sel.offer(t.to_sec(), bgr):
                    continue
                stem = "%s_%06d" % (prefix, len(kept))
                cv2.imwrite(os.path.join(args.out, "images", stem + ".png"), bgr)
                kept.append((stem, stamp))
                if args.max_frames and len(kept) >= args.max_frames:
                    break
    with open(os.path.join(args.out, "frames.csv"), "w") as f:
        f.write("stem,stamp\n")
        f.writelines("%s,%.6f\n" % k for k in kept)
    print("extract_frames: %d of %d frames kept in %s/images (%d near-duplicates skipped, %d unreadable)" % (
        len(kept), seen, args.out, sel.skipped_duplicates, bad))
    return 0 if kept else 1
