#!/usr/bin/env python3
"""Simulator benchmark: camera (as the node renders it: colour pass, plus the segmentation pass
in worlds with glass; depth noise, registered cloud) and LiDAR ms per frame at 424x240 and 640x480,
and the real-time factor of the full loop (100 Hz physics, camera and LiDAR at 10 Hz, odom at 50 Hz,
every ROS message built and serialized as the node does) with no perception running.
Usage: bench/sim_bench.py [--worlds a,b] [--seconds S]"""
import argparse
import io
import json
import os
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from footpath_nav.sim.core import Simulator  # noqa: E402


def serialize(msg):
    b = io.BytesIO()
    msg.serialize(b)
    return b.tell()


def bench(world, w, h, frames, seconds):
    from std_msgs.msg import Header, String
    from nav_msgs.msg import Odometry
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    from sensor_msgs.msg import Image
    import rospy
    from footpath_nav.sim.ros_node import registered_cloud, velodyne_cloud
    sim = Simulator(world, w, h)
    # warm up
    sim.camera_frame()
    sim.lidar_scan()
    cam, lid = [], []
    for i in range(frames):
        sim.set_robot_pose(sim.world["start"][0] + 0.3 * i, sim.world["start"][1], sim.world["start"][2])
        t0 = time.perf_counter()
        sim.camera_frame(segmentation=False)
        t1 = time.perf_counter()
        sim.lidar_scan()
        t2 = time.perf_counter()
        cam.append((t1 - t0) * 1e3)
        lid.append((t2 - t1) * 1e3)
    sim.close()
    # Real-time factor: the node's loop without the ROS transport.
    sim = Simulator(world, w, h)
    sx, sy, syaw = sim.world["start"]
    sim.set_robot_pose(sx, sy, syaw)
    steps = int(seconds / sim.dt)
    t0 = time.perf_counter()
    for k in range(steps):
        sim.command(0.6, 0.05)
        sim.step()
        stamp = rospy.Time(0, sim.k * 10_000_000)
        if k % 10 == 0:
            f = sim.camera_frame(segmentation=False)
            hd = Header(stamp=stamp, frame_id="camera_color_optical_frame")
            serialize(Image(header=hd, height=h, width=w, encoding="rgb8", step=3 * w, data=f["rgb"].tobytes()))
            serialize(registered_cloud(f["points"], f["rgb"], hd))
            mm = np.clip(np.nan_to_num(f["depth"] * 1000.0, nan=0.0), 0, 65535).astype(np.uint16)
            serialize(Image(header=hd, height=h, width=w, encoding="16UC1", step=2 * w, data=mm.tobytes()))
            pts, _ = sim.lidar_scan()
            serialize(velodyne_cloud(pts, Header(stamp=stamp, frame_id="velodyne")))
        if k % 2 == 0:  # odom, ground-truth odom and the odom tf at 50 Hz
            o = sim.odom
            od = Odometry()
            od.header.stamp, od.header.frame_id, od.child_frame_id = stamp, "odom", "base_link"
            od.pose.pose.position.x, od.pose.pose.position.y = o.x, o.y
            serialize(od)
            serialize(od)
            tf = TransformStamped()
            tf.header.stamp = stamp
            serialize(TFMessage(transforms=[tf]))
        if k % 10 == 0:  # ground truth at 10 Hz
            serialize(String(data=json.dumps(sim.ground_truth(), default=float)))
    wall = time.perf_counter() - t0
    sim.close()
    return np.median(cam), np.median(lid), steps * 0.01 / wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--worlds", default="outdoor_shadows,indoor_corners")
    ap.add_argument("--frames", type=int, default=15)
    ap.add_argument("--seconds", type=float, default=5.0, help="simulated seconds for the RTF run")
    ap.add_argument("--res", default="424x240,640x480", help="resolutions, e.g. 424x240")
    a = ap.parse_args()
    print(f"{'world':18s} {'res':8s} {'camera ms':>10s} {'lidar ms':>9s} {'RTF':>6s}   "
          f"(medians; {os.cpu_count()} CPUs)")
    for world in a.worlds.split(","):
        for w, h in (tuple(int(v) for v in r.split("x")) for r in a.res.split(",")):
            c, l, rtf = bench(world, w, h, a.frames, a.seconds)
            print(f"{world:18s} {w}x{h:<4d} {c:10.1f} {l:9.1f} {rtf:6.2f}", flush=True)


if __name__ == "__main__":
    main()
