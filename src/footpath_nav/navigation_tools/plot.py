"""Top-down trajectory plot of a trial: the world seen from above (footpath, lawn, beds,
obstacles), the reference route, the pedestrians' tracks, and the robot's path coloured green
where its footprint was on the footpath and red where it was not."""
import cv2
import numpy as np

from footpath_nav.sim import load_world
from footpath_nav.sim.topdown import TopDownView

# BGR; none of them a material colour, so the plot reads at a glance.
ON, OFF, PED, ROUTE, GOAL = (255, 200, 0), (0, 0, 255), (255, 0, 200), (0, 220, 255), (0, 140, 255)


def trajectory_plot(result, path, world=None):
    """Writes a PNG to path. world: the world dict the trial ran in (default: the scenario by name,
    with the trial's seed when it was randomised, so textures and start match)."""
    if world is None:
        world = load_world(result["world"], seed=result["seed"] if result.get("randomize") else None,
                           pedestrians=bool(result.get("pedestrians")))
    view = TopDownView(world, 800, 600)
    img = cv2.cvtColor(view.rgb, cv2.COLOR_RGB2BGR)
    px = view.px
    cv2.polylines(img, [np.array([px(x, y) for x, y in world["route"]], np.int32)], False, ROUTE, 1, cv2.LINE_AA)
    track = result.get("track") or []
    n_peds = max((len(row[5]) for row in track), default=0)
    for i in range(n_peds):
        pts = [px(*row[5][i]) for row in track if len(row[5]) > i]
        if len(pts) > 1:
            cv2.polylines(img, [np.array(pts, np.int32)], False, PED, 1, cv2.LINE_AA)
    for a, b in zip(track, track[1:]):
        cv2.line(img, px(a[1], a[2]), px(b[1], b[2]), OFF if (a[4] or b[4]) else ON, 3, cv2.LINE_AA)
    if track:
        cv2.circle(img, px(track[0][1], track[0][2]), 5, (255, 255, 255), 2, cv2.LINE_AA)
    cv2.circle(img, px(*world["goal"]), int(round(world["goal_tolerance"] * view.f / view.altitude)), GOAL, 2,
               cv2.LINE_AA)
    title = "%s  %s  pedestrians=%s  seed=%s" % (result["world"], result.get("mode"),
                                                 "yes" if result.get("pedestrians") else "no", result.get("seed"))
    status = "%s  %.1f s  unsafe %.1f s  collisions %s  assists %s" % (
        "SUCCESS" if result.get("success") else "FAILURE", result.get("duration") or 0, result.get("unsafe_time") or 0,
        result.get("collisions"), result.get("assists"))
    for i, text in enumerate((title, status)):
        cv2.putText(img, text, (10, 24 + 24 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (0, 0, 0), 4, cv2.LINE_AA)
        cv2.putText(img, text, (10, 24 + 24 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA)
    legend = (("robot on footpath", ON), ("robot off footpath", OFF), ("pedestrians", PED), ("route", ROUTE))
    for i, (text, col) in enumerate(legend):
        y = img.shape[0] - 14 - 20 * i
        cv2.line(img, (10, y - 5), (34, y - 5), col, 3)
        cv2.putText(img, text, (40, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    cv2.imwrite(path, img)
    return path
