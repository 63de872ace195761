#!/usr/bin/env python3
"""Write a rosbag of the procedural footpath scene (see src/footpath_nav/footpath_scene.py).

    .venv/bin/python scripts/make_test_bag.py --output rosbags/footpath_scene.bag \
        [--rate 5 --duration 3] [--compression bz2|lz4|none] [--preview-dir /tmp]

No ROS master needed (rosbag.Bag).  Topics:
  /tf_static                        tf2_msgs/TFMessage, once at the start (both static transforms)
  /tf                               tf2_msgs/TFMessage, odom->base_link identity at every frame stamp
  /camera/color/camera_info         sensor_msgs/CameraInfo (plumb_bob, zero D)
  /camera/color/image_raw           sensor_msgs/Image rgb8, frame camera_color_optical_frame
  /camera/depth_registered/points   sensor_msgs/PointCloud2, organised 424x240, fields
                                    x,y,z,rgb (FLOAT32 at 0,4,8,12), point_step 16,
                                    is_dense False, NaN for invalid points
Frame i has stamp START_TIME + i / rate (image, info, cloud and tf identical); the number
of frames is round(duration * rate).  Frame i uses colour-noise seed i; geometry is identical.
"""

import argparse
import os
import sys
import time

import numpy as np

from footpath_nav import footpath_scene as fs  # noqa: E402

START_TIME = 1000.0
TOPIC_IMAGE = "/camera/color/image_raw"
TOPIC_INFO = "/camera/color/camera_info"
TOPIC_POINTS = "/camera/depth_registered/points"
TOPIC_TF = "/tf"
TOPIC_TF_STATIC = "/tf_static"


def _stamp(t):
    """rospy.Time from seconds, rounded to whole nanoseconds (1000.4 s -> 1000 s + 400000000 ns)."""
    import rospy
    ns = int(round(t * 1e9))
    return rospy.Time(ns // 1000000000, ns % 1000000000)


def make_tf_static(stamp):
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    msg = TFMessage()
    for parent, child, xyz, q in fs.static_transforms():
        ts = TransformStamped()
        ts.header.stamp = stamp
        ts.header.frame_id = parent
        ts.child_frame_id = child
        ts.transform.translation.x, ts.transform.translation.y, ts.transform.translation.z = xyz
        (ts.transform.rotation.x, ts.transform.rotation.y,
         ts.transform.rotation.z, ts.transform.rotation.w) = q
        msg.transforms.append(ts)
    return msg


def make_tf_odom(stamp):
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    ts = TransformStamped()
    ts.header.stamp = stamp
    ts.header.frame_id = fs.ODOM_FRAME
    ts.child_frame_id = fs.BASE_FRAME
    ts.transform.rotation.w = 1.0
    return TFMessage(transforms=[ts])


def make_camera_info(stamp):
    from sensor_msgs.msg import CameraInfo
    ci = CameraInfo()
    ci.header.stamp = stamp
    ci.header.frame_id = fs.OPTICAL_FRAME
    ci.width = fs.WIDTH
    ci.height = fs.HEIGHT
    ci.distortion_model = fs.DISTORTION_MODEL
    ci.D = list(fs.D)
    ci.K = [fs.FX, 0.0, fs.CX, 0.0, fs.FY, fs.CY, 0.0, 0.0, 1.0]
    ci.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    ci.P = [fs.FX, 0.0, fs.CX, 0.0, 0.0, fs.FY, fs.CY, 0.0, 0.0, 0.0, 1.0, 0.0]
    return ci


def make_image(stamp, rgb):
    from sensor_msgs.msg import Image
    im = Image()
    im.header.stamp = stamp
    im.header.frame_id = fs.OPTICAL_FRAME
    im.height, im.width = rgb.shape[:2]
    im.encoding = "rgb8"
    im.is_bigendian = 0
    im.step = im.width * 3
    im.data = np.ascontiguousarray(rgb, np.uint8).tobytes()
    return im


def make_cloud(stamp, xyz, rgb):
    from sensor_msgs.msg import PointCloud2, PointField
    h, w = xyz.shape[:2]
    buf = np.empty((h, w, 4), np.float32)
    buf[..., :3] = xyz
    buf[..., 3] = fs.pack_rgb_float(rgb)
    pc = PointCloud2()
    pc.header.stamp = stamp
    pc.header.frame_id = fs.OPTICAL_FRAME
    pc.height, pc.width = h, w
    pc.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                 for i, n in enumerate(("x", "y", "z", "rgb"))]
    pc.is_bigendian = False
    pc.point_step = 16
    pc.row_step = 16 * w
    pc.is_dense = False
    pc.data = buf.astype("<f4").tobytes()
    return pc


def write_previews(directory, frame):
    import cv2
    os.makedirs(directory, exist_ok=True)
    p1 = os.path.join(directory, "footpath_scene_frame0_rgb.png")
    p2 = os.path.join(directory, "footpath_scene_frame0_label.png")
    cv2.imwrite(p1, frame["rgb"][..., ::-1])
    cv2.imwrite(p2, fs.label_to_color(frame["label"])[..., ::-1])
    return p1, p2


def open_bag(path, compression):
    """rosbag.Bag for writing; compression 'bz2', 'lz4' (needs roslz4) or 'none'."""
    import rosbag
    return rosbag.Bag(path, "w", compression=compression)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--output", default="rosbags/footpath_scene.bag")
    ap.add_argument("--rate", type=float, default=5.0, help="frames per second")
    ap.add_argument("--duration", type=float, default=3.0, help="seconds of data")
    ap.add_argument("--compression", default="bz2", choices=["lz4", "bz2", "none"],
                    help="bag chunk compression (default bz2: ~9 MB for 15 frames; lz4 works "
                         "but gives ~17 MB because the per-pixel noise and float xyz only "
                         "yield to entropy coding)")
    ap.add_argument("--preview-dir", default="",
                    help="if set, write PNGs of frame 0's image and label map there")
    args = ap.parse_args()
    if args.rate <= 0 or args.duration <= 0:
        ap.error("--rate and --duration must be positive")
    n_frames = max(1, int(round(args.duration * args.rate)))

    t0 = time.time()
    out_dir = os.path.dirname(os.path.abspath(args.output))
    os.makedirs(out_dir, exist_ok=True)
    bag = open_bag(args.output, args.compression)
    comp = args.compression
    try:
        start = _stamp(START_TIME)
        bag.write(TOPIC_TF_STATIC, make_tf_static(start), start)
        for i in range(n_frames):
            stamp = _stamp(START_TIME + i / args.rate)  # exact ns, no float drift
            frame = fs.render(seed=i)
            if i == 0 and args.preview_dir:
                for p in write_previews(args.preview_dir, frame):
                    print("preview: %s" % p)
            bag.write(TOPIC_TF, make_tf_odom(stamp), stamp)
            bag.write(TOPIC_INFO, make_camera_info(stamp), stamp)
            bag.write(TOPIC_IMAGE, make_image(stamp, frame["rgb"]), stamp)
            bag.write(TOPIC_POINTS, make_cloud(stamp, frame["xyz"], frame["rgb"]), stamp)
    finally:
        bag.close()
    size = os.path.getsize(args.output)
    print("wrote %s: %d frames @ %g Hz (stamps %.1f..%.3f), %.2f MB, compression %s, %.1f s, "
          "topics %s" % (args.output, n_frames, args.rate, START_TIME,
                         START_TIME + (n_frames - 1) / args.rate, size / 1e6, comp,
                         time.time() - t0,
                         ", ".join([TOPIC_TF_STATIC, TOPIC_TF, TOPIC_INFO, TOPIC_IMAGE, TOPIC_POINTS])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
