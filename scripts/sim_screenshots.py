#!/usr/bin/env python3
"""Camera view and top-down view of each scenario into docs/images/sim/ (JPEG):
NAME_camera.jpg (the robot's RealSense at the start, 424x240) and NAME_top.jpg (from above,
robot at the start). Usage: scripts/sim_screenshots.py [--out DIR] [--worlds a,b]"""
import argparse
import os

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(HERE)
os.environ.setdefault("MUJOCO_GL", "egl")

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from footpath_nav.sim import known_scenarios, load_world  # noqa: E402
from footpath_nav.sim.core import Simulator  # noqa: E402
from footpath_nav.sim.topdown import TopDownView  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "images", "sim"))
    ap.add_argument("--worlds", default=",".join(known_scenarios()))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for name in a.worlds.split(","):
        w = load_world(name)
        sim = Simulator(w, noise=False)
        sx, sy, syaw = w["start"]
        sim.set_robot_pose(sx + 1.0, sy, syaw) if name == "outdoor_grass" else None
        f = sim.camera_frame(segmentation=False)
        cv2.imwrite(os.path.join(a.out, f"{name}_camera.jpg"), cv2.cvtColor(f["rgb"], cv2.COLOR_RGB2BGR),
                    [cv2.IMWRITE_JPEG_QUALITY, 85])
        sim.close()
        top = TopDownView(w)
        img = cv2.cvtColor(top.rgb, cv2.COLOR_RGB2BGR)
        px = top.px
        route = [px(x, y) for x, y in w["route"]]
        cv2.polylines(img, [np.array(route, np.int32)], False, (0, 220, 255), 1, cv2.LINE_AA)
        cv2.circle(img, px(*w["goal"]), 6, (0, 0, 255), 2, cv2.LINE_AA)
        cv2.putText(img, name, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 2, cv2.LINE_AA)
        cv2.imwrite(os.path.join(a.out, f"{name}_top.jpg"), img, [cv2.IMWRITE_JPEG_QUALITY, 80])
        print(f"sim_screenshots: {name}")


if __name__ == "__main__":
    main()
