"""The paper's result tables from trial results: per scenario kind (outdoor, indoor), for each
mode and pedestrian condition, success rate % and the average and SD of trial duration, unsafe
time, collisions and assists (sample SD, n-1, as a table of 3 trials per cell would)."""
import csv
import math

from .trial import MODES

COLUMNS = ("world", "mode", "pedestrians", "walkers", "seed", "success", "goal_reached", "duration", "unsafe_time",
           "collisions", "assists", "least_pedestrian_gap", "least_glass_gap", "reversing_time", "route_progress",
           "end", "wall_s",
           "model", "planner_params", "costmap_params", "error")


def least_pedestrian_gap(trial):
    """The least distance (m) between the robot's footprint and a pedestrian's disc over a trial,
    from its ground-truth track (10 Hz); None without pedestrians. Under 0.1 m counts as a collision.
    Only while the trial runs (from its `start`, the goal given, for its `duration`), as collisions
    are counted: before the goal a generated walker may set off from where the robot waits."""
    from footpath_nav.sim.groundtruth import footprint_gap
    from footpath_nav.sim.world import load_world
    radii = [p["radius"] for p in load_world(trial["world"])["pedestrians"]]
    start, end = trial.get("start"), float("inf")
    if start is None:
        start = float("-inf")  # older trials: the whole track
    elif trial.get("duration") is not None:
        end = start + trial["duration"]
    gaps = [footprint_gap(row[1], row[2], row[3], p[0], p[1]) - r
            for row in trial.get("track", []) if start <= row[0] <= end
            for p, r in zip(row[5] or [], radii)]
    return round(min(gaps), 3) if gaps else None


def least_glass_gap(trial, step=0.01):
    """The least distance (m) between the robot's footprint and a glass pane (walls and doors of
    glass, their frames not counted) over a trial, from its ground-truth track; None in a world
    without glass. Under 0.1 m counts as a collision, as for pedestrians."""
    from footpath_nav.sim.groundtruth import footprint_gap
    from footpath_nav.sim.world import load_world
    panes = [o for o in load_world(trial["world"])["obstacles"] if o["type"] == "glass"]
    track = trial.get("track", [])
    if not panes or not track:
        return None
    points = []  # each pane's centre line every `step` m, with its half thickness
    for o in panes:
        (x0, y0), (x1, y1) = o["p0"], o["p1"]
        n = max(2, int(math.ceil(math.hypot(x1 - x0, y1 - y0) / step)) + 1)
        points += [(x0 + (x1 - x0) * k / (n - 1), y0 + (y1 - y0) * k / (n - 1), o["thickness"] / 2) for k in range(n)]
    gaps = [footprint_gap(row[1], row[2], row[3], px, py) - half for row in track
            for px, py, half in points if abs(px - row[1]) + abs(py - row[2]) < 2.0]
    return round(max(min(gaps), 0.0), 3) if gaps else None


def reversing_time(trial, speed=0.03):
    """The time (s) the robot drove backwards, faster than `speed` m/s against its heading, over a
    trial, from its ground-truth track (the Planner backs away from walkers: escape_vel)."""
    track = trial.get("track", [])
    total = 0.0
    for a, b in zip(track, track[1:]):
        dt = b[0] - a[0]
        if dt > 0 and ((b[1] - a[1]) * math.cos(a[3]) + (b[2] - a[2]) * math.sin(a[3])) / dt < -speed:
            total += dt
    return round(total, 2)


def mean_sd(values):
    if not values:
        return float("nan"), float("nan")
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, 0.0
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def cell(results):
    """Statistics of the trials of one cell. Failed runs (error) count as failures."""
    ok = [r for r in results if not r.get("error")]
    stat = dict(n=len(results), success=100.0 * sum(bool(r.get("success")) for r in results) / max(1, len(results)))
    for key in ("duration", "unsafe_time", "collisions", "assists"):
        stat[key] = mean_sd([float(r.get(key) or 0.0) for r in ok])
    return stat


def world_kind(name):
    """outdoor or indoor, from a scenario's name (indoor_glass) or a generated world's (random_indoor_7)."""
    return "indoor" if name.startswith(("indoor", "random_indoor")) else "outdoor"


def walker_condition(r):
    """no, scripted or reactive: a result's pedestrians (results before reactive walkers: scripted)."""
    if not r.get("pedestrians"):
        return "no"
    return "reactive" if r.get("walkers") == "reactive" else "scripted"


CAUSE_WORDS = dict(robot_moving="the robot moving", stood_in_its_way="the robot standing in the walker's way",
                   walker_turned_into_standing_robot="a walker turning into the robot standing clear of its way "
                                                     "(the scripted walkers' limit)")


def collision_causes(results):
    """{cause: count} of the pedestrian collisions of results (sim/core.py's COLLISION_CAUSES)."""
    out = {}
    for r in results:
        for ev in r.get("collision_events") or []:
            if str(ev.get("object", "")).startswith("ped"):
                out[ev.get("cause", "unknown")] = out.get(ev.get("cause", "unknown"), 0) + 1
    return out


def tables_markdown(results):
    """Markdown tables, one per kind present, rows = mode x pedestrians, as the paper's; the
    pedestrians are none, scripted (blind to the robot) or reactive (social force)."""
    out = []
    for kind in ("outdoor", "indoor"):
        rs = [r for r in results if world_kind(r["world"]) == kind]
        if not rs:
            continue
        worlds = sorted({r["world"] for r in rs})
        named = ", ".join(worlds) if len(worlds) <= 8 else "%d worlds: %s ... %s" % (len(worlds), worlds[0], worlds[-1])
        out.append("### %s (%s)\n" % (kind.capitalize(), named))
        out.append("| mode | pedestrians | trials | success % | duration s | unsafe time s | collisions | assists |")
        out.append("|---|---|---|---|---|---|---|---|")
        for mode in MODES:
            for peds in ("no", "scripted", "reactive"):
                c = [r for r in rs if r["mode"] == mode and walker_condition(r) == peds]
                if not c:
                    continue
                s = cell(c)
                fmt = lambda k: "%.1f ± %.1f" % s[k]  # noqa: E731
                out.append("| %s | %s | %d | %.1f | %s | %s | %s | %s |" % (
                    mode, {"no": "no", "scripted": "yes", "reactive": "yes, reactive"}[peds], s["n"], s["success"],
                    fmt("duration"), fmt("unsafe_time"), fmt("collisions"), fmt("assists")))
        causes = collision_causes(rs)
        if causes:
            out.append("")
            out.append("Pedestrian collisions by cause: " + ", ".join(
                "%d by %s" % (n, CAUSE_WORDS.get(k, k)) for k, n in sorted(causes.items())) + ".")
        out.append("")
    return "\n".join(out)


def write_csv(results, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in results:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
