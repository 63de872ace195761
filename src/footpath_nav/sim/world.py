"""World files: YAML in worlds/, loaded with line numbers, validated, randomisable by seed.

A world is a dict with: name, kind (outdoor|indoor), ground (base material), sun, start, goal
(relative to the start), route (reference route, world xy), surfaces, obstacles, pedestrians.
Errors are WorldError("file:line: problem").
"""
import math
import os
import random
import re

import yaml


def _worlds_dir():
    """worlds/ of the source tree this module sits in (src/footpath_nav/sim/), else the installed
    share/footpath_nav/worlds; $FOOTPATH_NAV_WORLDS overrides both."""
    if os.environ.get("FOOTPATH_NAV_WORLDS"):
        return os.environ["FOOTPATH_NAV_WORLDS"]
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "worlds")
    if os.path.isdir(source):
        return os.path.normpath(source)
    try:
        import rospkg
        return os.path.join(rospkg.RosPack().get_path("footpath_nav"), "worlds")
    except Exception:  # noqa: BLE001 - no ROS environment: say where it was looked for
        return os.path.normpath(source)


WORLDS_DIR = _worlds_dir()

# Material: rgb base colour, texture mark noise, footpath by default, LiDAR intensity (0-255).
MATERIALS = {
    "concrete":  dict(rgb=(0.62, 0.62, 0.60), noise=0.10, footpath=True, intensity=40),
    "paving":    dict(rgb=(0.70, 0.55, 0.45), noise=0.15, footpath=True, intensity=35, checker=True),
    "brick":     dict(rgb=(0.55, 0.25, 0.20), noise=0.15, footpath=True, intensity=30, checker=True),
    "gravel":    dict(rgb=(0.66, 0.63, 0.55), noise=0.35, footpath=True, intensity=30),
    "asphalt":   dict(rgb=(0.22, 0.22, 0.24), noise=0.12, footpath=True, intensity=10),
    "lawn":      dict(rgb=(0.25, 0.50, 0.18), noise=0.35, footpath=False, intensity=60),
    "mulch":     dict(rgb=(0.35, 0.22, 0.12), noise=0.40, footpath=False, intensity=20),
    "soil":      dict(rgb=(0.40, 0.30, 0.20), noise=0.30, footpath=False, intensity=20),
    "floor":     dict(rgb=(0.75, 0.72, 0.66), noise=0.05, footpath=True, intensity=50),
    "carpet":    dict(rgb=(0.30, 0.35, 0.50), noise=0.25, footpath=True, intensity=15),
    "tiles":     dict(rgb=(0.85, 0.85, 0.82), noise=0.05, footpath=True, intensity=60, checker=True),
    "wall":      dict(rgb=(0.85, 0.83, 0.78), noise=0.04, footpath=False, intensity=80),
    "building":  dict(rgb=(0.60, 0.50, 0.45), noise=0.10, footpath=False, intensity=70),
    "wood":      dict(rgb=(0.55, 0.38, 0.22), noise=0.10, footpath=False, intensity=50),
    "metal":     dict(rgb=(0.50, 0.52, 0.55), noise=0.02, footpath=False, intensity=120),
    "plant":     dict(rgb=(0.15, 0.45, 0.12), noise=0.40, footpath=False, intensity=40),
    "bark":      dict(rgb=(0.35, 0.25, 0.15), noise=0.20, footpath=False, intensity=30),
    "glass":     dict(rgb=(0.75, 0.88, 0.95), noise=0.0, footpath=False, intensity=0),
    "person":    dict(rgb=(0.30, 0.30, 0.60), noise=0.05, footpath=False, intensity=50),
}

OBSTACLE_TYPES = ("box", "wall", "glass", "tree", "table", "chair", "plant", "pillar")


class WorldError(ValueError):
    """A world file problem; str() is 'file:line: problem'."""


class Node(dict):
    """A YAML mapping that remembers its line and the line of each key (1-based)."""
    line = 0
    key_lines = None


class NodeList(list):
    line = 0


class _Loader(yaml.SafeLoader):
    pass


def _construct_mapping(loader, node):
    loader.flatten_mapping(node)
    out = Node()
    out.line = node.start_mark.line + 1
    out.key_lines = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        out[key] = loader.construct_object(value_node, deep=True)
        out.key_lines[key] = key_node.start_mark.line + 1
    return out


def _construct_seq(loader, node):
    out = NodeList(loader.construct_object(n, deep=True) for n in node.value)
    out.line = node.start_mark.line + 1
    return out


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_seq)


def known_scenarios(worlds_dir=WORLDS_DIR):
    if not os.path.isdir(worlds_dir):
        return []
    return sorted(f[:-5] for f in os.listdir(worlds_dir) if f.endswith(".yaml"))


def resolve(scenario, worlds_dir=WORLDS_DIR):
    """A scenario name or a path to a .yaml -> the file path; unknown names list the known ones."""
    if scenario.endswith((".yaml", ".yml")) or os.sep in scenario:
        if not os.path.isfile(scenario):
            raise WorldError(f"{scenario}: no such world file")
        return scenario
    path = os.path.join(worlds_dir, scenario + ".yaml")
    if not os.path.isfile(path):
        raise WorldError(f"unknown scenario '{scenario}'; known scenarios: "
                         + ", ".join(known_scenarios(worlds_dir)))
    return path


class _Checker:
    def __init__(self, filename):
        self.filename = filename

    def fail(self, node, problem, key=None):
        line = 0
        if isinstance(node, Node) and key is not None and node.key_lines and key in node.key_lines:
            line = node.key_lines[key]
        elif isinstance(node, (Node, NodeList)):
            line = node.line
        raise WorldError(f"{self.filename}:{line}: {problem}")

    def number(self, parent, key, default=None, lo=None, hi=None, where=""):
        if key not in parent:
            if default is None:
                self.fail(parent, f"{where}missing required key '{key}'")
            return float(default)
        v = parent[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.fail(parent, f"{where}'{key}' must be a number, got {v!r}", key)
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            self.fail(parent, f"{where}'{key}' = {v} is out of range [{lo}, {hi}]", key)
        return float(v)

    def point(self, parent, key, where="", default=None):
        if key not in parent:
            if default is None:
                self.fail(parent, f"{where}missing required key '{key}'")
            return tuple(default)
        v = parent[key]
        if (not isinstance(v, list) or len(v) not in (2, 3)
                or not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in v)):
            self.fail(parent, f"{where}'{key}' must be a list [x, y], got {v!r}", key)
        return tuple(float(c) for c in v)

    def points(self, parent, key, minimum, where=""):
        if key not in parent:
            self.fail(parent, f"{where}missing required key '{key}'")
        v = parent[key]
        if not isinstance(v, list) or len(v) < minimum:
            self.fail(parent, f"{where}'{key}' must be a list of at least {minimum} [x, y] points", key)
        out = []
        for p in v:
            if (not isinstance(p, list) or len(p) != 2
                    or not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in p)):
                self.fail(v if isinstance(v, NodeList) else parent,
                          f"{where}'{key}' has a bad point {p!r} (want [x, y])", key)
            out.append((float(p[0]), float(p[1])))
        return out

    def material(self, parent, key, default=None, where=""):
        m = parent.get(key, default)
        if m is None:
            self.fail(parent, f"{where}missing required key '{key}'")
        if m not in MATERIALS:
            self.fail(parent, f"{where}unknown material '{m}'; known: {', '.join(sorted(MATERIALS))}", key)
        return m

    def keys(self, node, allowed, where):
        if not isinstance(node, dict):
            self.fail(node, f"{where}must be a mapping, got {node!r}")
        for k in node:
            if k not in allowed:
                self.fail(node, f"{where}unknown key '{k}' (allowed: {', '.join(allowed)})", k)


def path_polygons(points, width):
    """A polyline of the given width as rectangles plus a disc polygon at each interior joint."""
    polys = []
    h = width / 2.0
    for (x0, y0), (x1, y1) in zip(points[:-1], points[1:]):
        dx, dy = x1 - x0, y1 - y0
        n = math.hypot(dx, dy)
        if n < 1e-9:
            continue
        nx, ny = -dy / n * h, dx / n * h
        polys.append([(x0 + nx, y0 + ny), (x0 - nx, y0 - ny), (x1 - nx, y1 - ny), (x1 + nx, y1 + ny)])
    for (x, y) in points[1:-1]:
        polys.append([(x + h * math.cos(a), y + h * math.sin(a))
                      for a in (2 * math.pi * i / 16 for i in range(16))])
    return polys


def path_outline(points, width, arc_step=2 * math.pi / 16):
    """The outline of path_polygons(points, width) as one simple polygon (round joins outside a
    bend, the offset edges' intersection inside), for drawing: the rectangles and discs overlap, and
    coplanar overlaps are lit twice by the renderer's shadowed-light pass (white joints). None when
    the outline would not be simple (very short segments, sharp bends): then draw the pieces."""
    pts = [tuple(map(float, p)) for i, p in enumerate(points) if i == 0 or math.dist(p, points[i - 1]) > 1e-9]
    if len(pts) < 2:
        return None
    h = width / 2.0
    d = []
    for (x0, y0), (x1, y1) in zip(pts[:-1], pts[1:]):
        n = math.hypot(x1 - x0, y1 - y0)
        d.append(((x1 - x0) / n, (y1 - y0) / n))
    nrm = [(-dy, dx) for dx, dy in d]  # left normals

    def side(sign):
        out = [(pts[0][0] + sign * h * nrm[0][0], pts[0][1] + sign * h * nrm[0][1])]
        for j in range(1, len(pts) - 1):
            a, b = nrm[j - 1], nrm[j]
            turn = d[j - 1][0] * d[j][1] - d[j - 1][1] * d[j][0]  # > 0: left turn
            px, py = pts[j]
            if abs(turn) < 1e-9 and a[0] * b[0] + a[1] * b[1] > 0:
                continue  # straight on
            if turn * sign > 0:  # inner side of the bend: where the two offset edges cross
                k = sign * h / (1.0 + a[0] * b[0] + a[1] * b[1])
                out.append((px + k * (a[0] + b[0]), py + k * (a[1] + b[1])))
            else:  # outer side: arc around the joint
                t0 = math.atan2(sign * a[1], sign * a[0])
                t1 = math.atan2(sign * b[1], sign * b[0])
                dt = (t1 - t0 + math.pi) % (2 * math.pi) - math.pi
                n = max(1, int(math.ceil(abs(dt) / arc_step)))
                out += [(px + h * math.cos(t0 + dt * i / n), py + h * math.sin(t0 + dt * i / n))
                        for i in range(n + 1)]
        out.append((pts[-1][0] + sign * h * nrm[-1][0], pts[-1][1] + sign * h * nrm[-1][1]))
        return out

    poly = side(1) + side(-1)[::-1]
    # Simple? No two non-adjacent edges may cross.
    m = len(poly)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    for i in range(m):
        a, b = poly[i], poly[(i + 1) % m]
        for j in range(i + 2, m):
            if (j + 1) % m == i:
                continue
            c, e = poly[j], poly[(j + 1) % m]
            if (cross(a, b, c) * cross(a, b, e) < 0) and (cross(c, e, a) * cross(c, e, b) < 0):
                return None
    return poly


def _polygon_area(poly):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]))


WALKER_MODELS = ("world", "scripted", "reactive")


def load_world(scenario, worlds_dir=WORLDS_DIR, seed=None, pedestrians=True, walkers="world"):
    """Scenario name or file -> validated world dict. seed randomises textures and lighting, the
    start pose a little and the pedestrians' timing (randomize_appearance, randomize_trial).
    random_KIND_SEED names a generated world instead (evaluation_world). walkers: "world" keeps
    each pedestrian's `reactive` key, "scripted" or "reactive" sets it for all of them."""
    if walkers not in WALKER_MODELS:
        raise WorldError(f"walkers must be one of {', '.join(WALKER_MODELS)}, not '{walkers}'")
    m = EVALUATION_WORLD.match(scenario)
    if m:
        w = evaluation_world(m.group(1), int(m.group(2)), pedestrians=pedestrians)
        w = randomize_trial(w, seed) if seed else w
    else:
        path = resolve(scenario, worlds_dir)
        with open(path) as f:
            text = f.read()
        w = parse_world(text, path, seed=seed, pedestrians=pedestrians)
    if walkers != "world":
        for p in w["pedestrians"]:
            p["reactive"] = walkers == "reactive"
    return w


def parse_world(text, filename="<string>", seed=None, pedestrians=True):
    try:
        raw = yaml.load(text, Loader=_Loader)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark else 0
        raise WorldError(f"{filename}:{line}: YAML syntax error: {e.problem or e.context}") from None
    c = _Checker(filename)
    if not isinstance(raw, Node):
        raise WorldError(f"{filename}:1: a world file must be a YAML mapping")
    c.keys(raw, ("name", "description", "kind", "ground", "sun", "start", "goal", "route",
                 "surfaces", "obstacles", "pedestrians", "goal_tolerance", "size"), "")
    w = {"file": filename}
    w["name"] = str(raw.get("name", os.path.splitext(os.path.basename(filename))[0]))
    w["description"] = str(raw.get("description", ""))
    kind = raw.get("kind", "outdoor")
    if kind not in ("outdoor", "indoor"):
        c.fail(raw, f"'kind' must be outdoor or indoor, got {kind!r}", "kind")
    w["kind"] = kind
    w["ground"] = c.material(raw, "ground", "lawn" if kind == "outdoor" else "floor")
    w["ground_footpath"] = MATERIALS[w["ground"]]["footpath"] if kind == "indoor" else False
    w["size"] = c.number(raw, "size", 60.0, 5.0, 1000.0)
    sun = raw.get("sun", Node())
    c.keys(sun, ("azimuth", "elevation", "shadows", "intensity"), "sun: ")
    w["sun"] = dict(azimuth=c.number(sun, "azimuth", 30.0, -360, 360, "sun: "),
                    elevation=c.number(sun, "elevation", 50.0, 1, 90, "sun: "),
                    intensity=c.number(sun, "intensity", 0.8, 0, 2, "sun: "),
                    shadows=bool(sun.get("shadows", kind == "outdoor")))
    if "start" not in raw:
        c.fail(raw, "missing required key 'start'")
    st = raw["start"]
    c.keys(st, ("x", "y", "yaw"), "start: ")
    w["start"] = (c.number(st, "x", 0.0, where="start: "), c.number(st, "y", 0.0, where="start: "),
                  math.radians(c.number(st, "yaw", 0.0, -360, 360, "start: ")))
    if "goal" not in raw:
        c.fail(raw, "missing required key 'goal'")
    g = raw["goal"]
    c.keys(g, ("forward", "left"), "goal: ")
    fwd = c.number(g, "forward", where="goal: ")
    left = c.number(g, "left", 0.0, where="goal: ")
    sx, sy, syaw = w["start"]
    w["goal_relative"] = (fwd, left)
    w["goal"] = (sx + fwd * math.cos(syaw) - left * math.sin(syaw),
                 sy + fwd * math.sin(syaw) + left * math.cos(syaw))
    w["goal_tolerance"] = c.number(raw, "goal_tolerance", 0.5, 0.05, 10)
    w["route"] = c.points(raw, "route", 2, "") if "route" in raw else [(sx, sy), w["goal"]]

    surfaces = raw.get("surfaces", NodeList())
    if not isinstance(surfaces, list):
        c.fail(raw, "'surfaces' must be a list", "surfaces")
    w["surfaces"] = []
    for i, s in enumerate(surfaces):
        where = f"surfaces[{i}]: "
        c.keys(s, ("material", "polygon", "path", "width", "footpath", "name"), where)
        mat = c.material(s, "material", where=where)
        if ("polygon" in s) == ("path" in s):
            c.fail(s, where + "needs exactly one of 'polygon' or 'path'")
        if "polygon" in s:
            poly = c.points(s, "polygon", 3, where)
            if abs(_polygon_area(poly)) < 1e-6:
                c.fail(s, where + "polygon has zero area", "polygon")
            polys = [poly]
        else:
            pts = c.points(s, "path", 2, where)
            width = c.number(s, "width", where=where, lo=0.1, hi=50)
            polys = path_polygons(pts, width)
        path = (pts, width) if "path" in s else None
        fp = s.get("footpath", MATERIALS[mat]["footpath"])
        if not isinstance(fp, bool):
            c.fail(s, where + f"'footpath' must be true or false, got {fp!r}", "footpath")
        w["surfaces"].append(dict(material=mat, polygons=polys, footpath=fp, path=path,
                                  name=str(s.get("name", f"{mat}_{i}"))))

    obstacles = raw.get("obstacles", NodeList())
    if not isinstance(obstacles, list):
        c.fail(raw, "'obstacles' must be a list", "obstacles")
    w["obstacles"] = []
    for i, o in enumerate(obstacles):
        where = f"obstacles[{i}]: "
        if not isinstance(o, dict):
            c.fail(obstacles, where + "must be a mapping")
        t = o.get("type")
        if t not in OBSTACLE_TYPES:
            c.fail(o, where + f"unknown obstacle type {t!r}; known: {', '.join(OBSTACLE_TYPES)}",
                   "type" if "type" in o else None)
        ob = dict(type=t)
        if t in ("wall", "glass"):
            c.keys(o, ("type", "from", "to", "height", "thickness", "material", "frame"), where)
            ob.update(p0=c.point(o, "from", where)[:2], p1=c.point(o, "to", where)[:2],
                      height=c.number(o, "height", 2.5 if t == "wall" else 2.2, 0.05, 20, where),
                      thickness=c.number(o, "thickness", 0.15 if t == "wall" else 0.02, 0.005, 5, where),
                      material=c.material(o, "material", "wall" if t == "wall" else "glass", where),
                      frame=bool(o.get("frame", t == "glass")))
            if math.dist(ob["p0"], ob["p1"]) < 1e-3:
                c.fail(o, where + "'from' and 'to' are the same point", "to")
        else:
            c.keys(o, ("type", "pos", "size", "yaw", "material", "radius", "height"), where)
            ob["pos"] = c.point(o, "pos", where)[:2]
            ob["yaw"] = math.radians(c.number(o, "yaw", 0.0, -360, 360, where))
            defaults = dict(box=("wood", (0.5, 0.5, 0.8)), tree=("bark", (0.15, 0.0, 4.0)),
                            table=("wood", (1.2, 0.8, 0.75)), chair=("wood", (0.45, 0.45, 0.9)),
                            plant=("plant", (0.3, 0.0, 0.6)), pillar=("wall", (0.2, 0.0, 3.0)))
            mat, size = defaults[t]
            ob["material"] = c.material(o, "material", mat, where)
            if "size" in o:
                v = o["size"]
                if (not isinstance(v, list) or len(v) != 3
                        or not all(isinstance(x, (int, float)) and x > 0 for x in v)):
                    c.fail(o, where + f"'size' must be [length, width, height] > 0, got {v!r}", "size")
                size = tuple(float(x) for x in v)
            if "radius" in o:
                size = (c.number(o, "radius", lo=0.01, hi=20, where=where),) + tuple(size[1:])
            if "height" in o:
                size = tuple(size[:2]) + (c.number(o, "height", lo=0.05, hi=50, where=where),)
            ob["size"] = size
        ob["line"] = getattr(o, "line", 0)
        w["obstacles"].append(ob)

    peds = raw.get("pedestrians", NodeList())
    if not isinstance(peds, list):
        c.fail(raw, "'pedestrians' must be a list", "pedestrians")
    w["pedestrians"] = []
    for i, p in enumerate(peds):
        where = f"pedestrians[{i}]: "
        c.keys(p, ("waypoints", "speed", "loop", "delay", "pause", "radius", "reactive"), where)
        w["pedestrians"].append(dict(
            waypoints=c.points(p, "waypoints", 2, where),
            speed=c.number(p, "speed", 1.2, 0.05, 5, where),
            loop=bool(p.get("loop", True)),
            delay=c.number(p, "delay", 0.0, 0, 1e4, where),
            pause=c.number(p, "pause", 0.0, 0, 1e3, where),
            radius=c.number(p, "radius", 0.25, 0.1, 1, where),
            reactive=bool(p.get("reactive", False))))
    if not pedestrians:
        w["pedestrians"] = []
    grow_to_contents(w)
    w["seed"] = seed
    if seed is not None:
        randomize_appearance(w, seed)
        randomize_trial(w, seed)
    return w


def grow_to_contents(world, margin=12.0):
    """The ground plane (and the ground-truth raster) is world["size"] square about the origin; a
    size smaller than the world's contents left the far end of a route with no ground under it
    (no floor labelled footpath, nothing for the depth camera). Grow it to the contents + margin."""
    pts = [p for s in world["surfaces"] for poly in s["polygons"] for p in poly] + list(world["route"])
    pts += [o[k] for o in world["obstacles"] for k in ("pos", "p0", "p1") if o.get(k) is not None]
    pts += [p for ped in world["pedestrians"] for p in ped["waypoints"]]
    extent = max(max(abs(float(c)) for c in p[:2]) for p in pts) if pts else 0.0
    world["size"] = max(world["size"], 2.0 * (extent + margin))
    return world


def randomize_trial(world, seed):
    """What varies between the trials of one scenario besides appearance: the start pose
    (+-0.15 m along and across the start heading, +-0.15 rad) and when each pedestrian sets off
    (+0-3 s). The goal stays where it is in the world."""
    rng = random.Random(seed * 7919 + 1)
    x, y, yaw = world["start"]
    a, b = rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15)
    world["start"] = (x + a * math.cos(yaw) - b * math.sin(yaw), y + a * math.sin(yaw) + b * math.cos(yaw),
                      yaw + rng.uniform(-0.15, 0.15))
    for p in world["pedestrians"]:
        p["delay"] = p["delay"] + rng.uniform(0.0, 3.0)
    return world


def randomize_appearance(world, seed):
    """Jitter material colours, texture noise and the sun by seed (layout unchanged)."""
    rng = random.Random(seed)
    mats = {}
    for name, m in MATERIALS.items():
        k = rng.uniform(0.75, 1.2)
        rgb = tuple(min(1.0, max(0.0, c * k + rng.uniform(-0.05, 0.05))) for c in m["rgb"])
        mats[name] = dict(m, rgb=rgb, noise=min(0.6, m["noise"] * rng.uniform(0.5, 1.6)))
    world["materials"] = mats
    s = world["sun"]
    world["sun"] = dict(s, azimuth=s["azimuth"] + rng.uniform(-60, 60),
                        elevation=min(85.0, max(15.0, s["elevation"] + rng.uniform(-20, 20))),
                        intensity=s["intensity"] * rng.uniform(0.7, 1.2))
    return world


def _add_glass_doors(w, pts, width, count, rng):
    """Leaves across the corridor from one wall, covering 35-70 % of its width (a gap stays)."""
    for _ in range(count):
        i = rng.randrange(1, len(pts) - 1)
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        d = math.dist(pts[i], pts[i + 1])
        t = rng.uniform(0.2, 0.8)
        cx, cy = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        nx, ny = -(y1 - y0) / d, (x1 - x0) / d
        side = rng.choice([-1, 1])
        a = side * width / 2
        b = a - side * width * rng.uniform(0.35, 0.7)
        w["obstacles"].append(dict(type="glass", p0=(cx + nx * a, cy + ny * a), p1=(cx + nx * b, cy + ny * b),
                                   height=2.2, thickness=0.02, material="glass", frame=rng.random() < 0.5))


def _add_furniture(w, pts, width, count, rng):
    """count pieces on the corridor's floor: tables (1.5 chairs about each on average), chairs,
    boxes, plants and pillars, plus a rug of another floor material. indoor_corners' room has
    tables and chairs on thin legs and a carpet; random corridors had walls and glass only, and
    the model lost those legs and their shadows."""
    floors = [m for m in ("floor", "carpet", "tiles") if m != w["ground"]]
    i = rng.randrange(len(pts) - 1)
    (x0, y0), (x1, y1) = pts[i], pts[i + 1]
    L, heading = math.dist(pts[i], pts[i + 1]), math.atan2(y1 - y0, x1 - x0)
    a = rng.uniform(0.0, max(0.0, L - 4.0))
    u0, v0 = a, -width / 2 * rng.uniform(0.4, 1.0)  # the rug's corners along / across the segment
    u1, v1 = a + rng.uniform(2.0, 4.0), width / 2 * rng.uniform(0.4, 1.0)
    c, s = math.cos(heading), math.sin(heading)
    corners = [(u0, v0), (u0, v1), (u1, v1), (u1, v0)]
    w["surfaces"].append(dict(material=rng.choice(floors), footpath=True, path=None, name="rug",
                              polygons=[[(x0 + u * c - v * s, y0 + u * s + v * c) for u, v in corners]]))

    def place(t, pos, yaw, size, material):
        w["obstacles"].append(dict(type=t, pos=pos, yaw=yaw, size=size, material=material, line=0))

    for _ in range(count):
        i = rng.randrange(len(pts) - 1)
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        d = math.dist(pts[i], pts[i + 1])
        t = rng.uniform(0.1, 0.9)
        nx, ny = -(y1 - y0) / d, (x1 - x0) / d
        off = rng.uniform(-1, 1) * max(0.0, width / 2 - 0.5)
        px, py = x0 + t * (x1 - x0) + off * nx, y0 + t * (y1 - y0) + off * ny
        kind = rng.choice(["table", "table", "chair", "chair", "box", "plant", "pillar"])
        yaw = rng.uniform(-math.pi, math.pi)
        mat = rng.choice(["wood", "wood", "metal"])
        if kind == "table":
            size = (rng.uniform(0.7, 1.6), rng.uniform(0.6, 1.0), rng.uniform(0.70, 0.78))
            place("table", (px, py), yaw, size, mat)
            for _ in range(rng.choice([0, 1, 2, 3])):  # chairs at the table's sides, facing it
                side = rng.randrange(4)
                along = size[0] / 2 + 0.3 if side < 2 else size[1] / 2 + 0.3
                ang = yaw + (0.0, math.pi, math.pi / 2, -math.pi / 2)[side]
                place("chair", (px + along * math.cos(ang), py + along * math.sin(ang)), ang + math.pi,
                      (0.45, 0.45, rng.uniform(0.8, 0.95)), mat)
        elif kind == "chair":
            place("chair", (px, py), yaw, (0.45, 0.45, rng.uniform(0.8, 0.95)), mat)
        elif kind == "box":
            place("box", (px, py), yaw, (rng.uniform(0.3, 0.8), rng.uniform(0.3, 0.8), rng.uniform(0.3, 1.0)),
                  rng.choice(["wood", "metal"]))
        elif kind == "plant":
            place("plant", (px, py), 0.0, (rng.uniform(0.2, 0.4), 0.0, rng.uniform(0.4, 1.2)), "plant")
        else:
            place("pillar", (px, py), 0.0, (rng.uniform(0.1, 0.3), 0.0, 2.5), "wall")


def _add_walkers(w, pts, width, count, rng):
    """count pedestrians walking the route there and back, off its centre line (indoor_corners and
    indoor_corridors have walkers in half of their test images; random corridors had none)."""
    for _ in range(count):
        off = rng.uniform(-1, 1) * max(0.0, width / 2 - 0.4)
        way = []
        for k, p in enumerate(pts):
            a, b = pts[max(0, k - 1)], pts[min(len(pts) - 1, k + 1)]
            d = math.dist(a, b)
            way.append((p[0] - off * (b[1] - a[1]) / d, p[1] + off * (b[0] - a[0]) / d))
        if rng.random() < 0.5:
            way.reverse()
        w["pedestrians"].append(dict(waypoints=way + way[-2::-1], speed=rng.uniform(0.8, 1.5), loop=True,
                                     delay=0.0, pause=0.0, radius=0.25))


def _close_patch_joints(w):
    """A path of per-segment patches has a notch of lawn outside each bend (the patches are
    rectangles): fill it with a disc of the next patch's material, as one-piece paths have."""
    patches = [s for s in w["surfaces"] if s.get("name") == "patch"]
    for a, b in zip(patches[:-1], patches[1:]):
        (p0, joint), width = a["path"]
        discs = path_polygons([p0, joint, b["path"][0][1]], width)[2:]
        w["surfaces"].append(dict(material=b["material"], polygons=discs, path=None, footpath=True, name="joint"))


def _goal_before_the_end(w, back=2.0):
    """The goal `back` m before the path's end, as the scenarios have path beyond their goals: on
    the end edge itself the footprint has no room on the footpath within the goal tolerance, and
    the robot stops short of it (random_outdoor_900 and _902 did, docs/results.md)."""
    (x0, y0), (x1, y1) = w["route"][-2], w["route"][-1]
    k = max(0.0, math.dist((x0, y0), (x1, y1)) - back) / math.dist((x0, y0), (x1, y1))
    g = (x0 + k * (x1 - x0), y0 + k * (y1 - y0))
    w["route"] = w["route"][:-1] + [g]
    w["goal"] = g
    w["goal_relative"] = g  # the start is the origin, facing +x


# random_outdoor_900, random_indoor_901: worlds made from their seed (evaluation_world).
EVALUATION_WORLD = re.compile(r"^random_(outdoor|indoor)_(\d+)$")


def evaluation_world(kind, seed, pedestrians=True):
    """A random world to evaluate navigation in places nobody tuned it on: random_world's layout
    (bends, widths, materials, walls and glass indoors, trees, plants and boxes beside outdoor paths)
    and, drawn from the seed, 0-1 glass doors and 0-6 pieces of furniture indoors and, with
    pedestrians, 1-2 walkers along the path; extras that close the way are dropped (passability).
    The segmentation's training worlds use seeds from
    100003 up (make_dataset: --seed S gives S * 100003 + i), so small seeds are unseen places."""
    from .passability import passable  # cv2: only here
    rng = random.Random(seed * 104729 + 17)
    doors = rng.choice([0, 1]) if kind == "indoor" else 0
    furniture = rng.choice([0, 0, 3, 6]) if kind == "indoor" else 0
    walkers = rng.choice([1, 2]) if pedestrians else 0
    # Fewer extras until the robot fits through (a door or a table may close a narrow corridor).
    for doors_, furniture_ in ((doors, furniture), (0, furniture), (0, furniture // 2), (0, 0)):
        w = random_world(kind, seed, glass_doors=doors_, furniture=furniture_, walkers=walkers)
        _close_patch_joints(w)
        _goal_before_the_end(w)
        if passable(w):
            return w
    raise WorldError(f"random_{kind}_{seed}: no passable layout (the robot does not fit along the path)")


def random_world(kind, seed, glass_doors=0, furniture=0, walkers=0):
    """A wholly random world (layout, widths, materials) for training data. glass_doors (indoor):
    that many glass leaves standing part-way across the corridor, half of them frameless (what
    indoor_glass's door is like; side walls alone never teach that a pane across the floor is
    not floor). furniture (indoor): that many pieces on a corridor 2.5-6 m wide (a room),
    walkers: that many pedestrians. Each extra draws from its own generator, so worlds without
    them are unchanged."""
    rng = random.Random(seed)
    w = dict(file=f"<random {kind} {seed}>", name=f"random_{kind}_{seed}", description="random",
             kind=kind, size=60.0, start=(0.0, 0.0, 0.0), goal_tolerance=0.5, pedestrians=[],
             obstacles=[], surfaces=[], seed=seed)
    pts = [(-5.0, 0.0), (0.0, 0.0)]
    heading = 0.0
    for _ in range(rng.randint(2, 4)):
        heading += rng.uniform(-0.8, 0.8)
        L = rng.uniform(5, 12)
        x, y = pts[-1]
        pts.append((x + L * math.cos(heading), y + L * math.sin(heading)))
    width = rng.uniform(1.0, 3.0) if kind == "outdoor" else rng.uniform(1.4, 3.5)
    frng = random.Random(seed * 31 + 11)
    if kind == "indoor" and furniture > 0:
        width = max(width, frng.uniform(2.5, 6.0))
    if kind == "outdoor":
        w["ground"] = rng.choice(["lawn", "lawn", "mulch", "soil"])
        w["ground_footpath"] = False
        mats = ["concrete", "paving", "brick", "gravel", "asphalt"]
        if rng.random() < 0.5:
            w["surfaces"].append(dict(material=rng.choice(mats), polygons=path_polygons(pts, width), path=(pts, width),
                                      footpath=True, name="path"))
        else:  # patches of different materials
            for a, b in zip(pts[:-1], pts[1:]):
                w["surfaces"].append(dict(material=rng.choice(mats), polygons=path_polygons([a, b], width),
                                          path=([a, b], width), footpath=True, name="patch"))
        for _ in range(rng.randint(0, 6)):
            i = rng.randrange(len(pts) - 1)
            t = rng.random()
            (x0, y0), (x1, y1) = pts[i], pts[i + 1]
            side = rng.choice([-1, 1]) * rng.uniform(width / 2 + 1.0, width / 2 + 5)
            d = math.hypot(x1 - x0, y1 - y0)
            px = x0 + t * (x1 - x0) - side * (y1 - y0) / d
            py = y0 + t * (y1 - y0) + side * (x1 - x0) / d
            w["obstacles"].append(dict(type=rng.choice(["tree", "plant", "box"]), pos=(px, py),
                                       yaw=rng.uniform(0, 6.28), material=None, size=None))
        w["sun"] = dict(azimuth=rng.uniform(0, 360), elevation=rng.uniform(20, 80),
                        intensity=rng.uniform(0.5, 1.0), shadows=True)
    else:
        w["ground"] = rng.choice(["floor", "carpet", "tiles"])
        w["ground_footpath"] = True
        w["surfaces"].append(dict(material=w["ground"], polygons=path_polygons(pts, width), path=(pts, width),
                                  footpath=True, name="floor"))
        for a, b in zip(pts[:-1], pts[1:]):
            d = math.dist(a, b)
            nx, ny = -(b[1] - a[1]) / d, (b[0] - a[0]) / d
            for s in (-1, 1):
                off = s * (width / 2 + 0.08)
                t = "glass" if rng.random() < 0.2 else "wall"
                w["obstacles"].append(dict(type=t, p0=(a[0] + nx * off, a[1] + ny * off),
                                           p1=(b[0] + nx * off, b[1] + ny * off), height=2.5,
                                           thickness=0.15 if t == "wall" else 0.02,
                                           material="wall" if t == "wall" else "glass", frame=t == "glass"))
        w["sun"] = dict(azimuth=rng.uniform(0, 360), elevation=rng.uniform(40, 80),
                        intensity=rng.uniform(0.3, 0.7), shadows=False)
    for o in w["obstacles"]:
        if o["type"] not in ("wall", "glass"):
            mat, size = dict(box=("wood", (0.5, 0.5, 0.8)), tree=("bark", (0.15, 0.0, 4.0)),
                             plant=("plant", (0.3, 0.0, 0.6)))[o["type"]]
            o["material"], o["size"] = mat, size
        o["line"] = 0
    if kind == "indoor" and glass_doors > 0:
        _add_glass_doors(w, pts, width, glass_doors, random.Random(seed * 31 + 7))
    if kind == "indoor" and furniture > 0:
        _add_furniture(w, pts[1:], width, furniture, frng)
    if walkers > 0:
        _add_walkers(w, pts[1:], width, walkers, random.Random(seed * 31 + 13))
    w["route"] = pts[1:]
    w["goal"] = pts[-1]
    w["goal_relative"] = (math.dist(pts[1], pts[-1]), 0.0)
    return randomize_appearance(w, seed)
