"""Whether a world can be driven at all: the robot's disc fits along the footpath from the start
to the goal, clear of every obstacle's footprint. Generated evaluation worlds must pass, so that a
failed trial is the robot's failure and not the world's."""
import math

import cv2
import numpy as np


def _box_corners(x, y, yaw, sx, sy):
    c, s = math.cos(yaw), math.sin(yaw)
    corners = ((-sx / 2, -sy / 2), (-sx / 2, sy / 2), (sx / 2, sy / 2), (sx / 2, -sy / 2))
    return [(x + u * c - v * s, y + u * s + v * c) for u, v in corners]


def passable(world, robot_radius=0.35, cell=0.05, margin=3.0):
    """True when a disc of robot_radius (m) can move on the footpath surfaces from world['start'] to within
    world['goal_tolerance'] of world['goal'] without touching an obstacle's footprint (walls, glass,
    boxes, tables, chairs, plants, pillars, tree trunks; pedestrians are left out). For generated
    worlds, which draw their path as surfaces: a hand-written indoor world whose ground is the
    footpath everywhere has no such surface and is not passable here."""
    pts = [world["start"][:2], tuple(world["goal"])] + [tuple(p) for p in world["route"]]
    for s in world["surfaces"]:
        for poly in s["polygons"]:
            pts += [tuple(p) for p in poly]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    x0, y0 = min(xs) - margin, min(ys) - margin
    w = int(math.ceil((max(xs) + margin - x0) / cell))
    h = int(math.ceil((max(ys) + margin - y0) / cell))

    def px(p):
        return [int(round((p[0] - x0) / cell)), int(round((p[1] - y0) / cell))]

    # The footpath surfaces only, even where the ground itself counts as footpath (indoors): the
    # way must lie along the path, not around the ends of its walls.
    footpath = np.zeros((h, w), np.uint8)
    for s in world["surfaces"]:
        value = 1 if s.get("footpath") else 0
        for poly in s["polygons"]:
            cv2.fillPoly(footpath, [np.array([px(p) for p in poly], np.int32)], value)
    blocked = np.zeros((h, w), np.uint8)
    for o in world["obstacles"]:
        t = o["type"]
        if t in ("wall", "glass"):
            thick = max(1, int(round(o.get("thickness", 0.1) / cell)))
            cv2.line(blocked, tuple(px(o["p0"])), tuple(px(o["p1"])), 1, thick)
        elif t in ("box", "table", "chair"):
            sx, sy = o["size"][0], o["size"][1]
            cv2.fillPoly(blocked, [np.array([px(p) for p in _box_corners(*o["pos"], o["yaw"], sx, sy)], np.int32)], 1)
        else:  # tree trunk, plant, pillar: size[0] is the radius
            cv2.circle(blocked, tuple(px(o["pos"])), max(1, int(round(o["size"][0] / cell))), 1, -1)
    # Distance of each cell to the nearest blocked or off-footpath cell: the disc fits where it
    # exceeds the radius.
    free = ((footpath > 0) & (blocked == 0)).astype(np.uint8)
    dist = cv2.distanceTransform(free, cv2.DIST_L2, 5) * cell
    fits = (dist > robot_radius).astype(np.uint8)
    _, labels = cv2.connectedComponents(fits, connectivity=8)
    sx, sy = px(world["start"][:2])
    if not (0 <= sx < w and 0 <= sy < h) or not fits[sy, sx]:
        return False
    gx, gy = px(world["goal"])
    tol = int(round(world.get("goal_tolerance", 0.5) / cell))
    near_goal = np.zeros((h, w), np.uint8)
    cv2.circle(near_goal, (gx, gy), tol, 1, -1)
    return bool(np.any((labels == labels[sy, sx]) & (near_goal > 0)))
