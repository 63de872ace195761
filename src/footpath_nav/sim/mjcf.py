"""Compile a world dict (sim.world) to MJCF, with a per-geom table of what each geom is.

Geom groups: 0 the ground plane, 5 surface polygons (meshes, drawn just above the plane; the
LiDAR casts against the plane and looks the surface up, as mj_multiRay misses meshes around its
origin), 1 opaque obstacles, 2 pedestrians, 3 glass panes (invisible to
the LiDAR and to the depth pass), 4 the robot. Contacts: only the robot (contype 1) against
obstacles, glass and pedestrians (conaffinity 1); the ground takes no part.
"""
import math
from xml.sax.saxutils import quoteattr

from .world import MATERIALS, path_outline

# Grid spacing (m) the ground plane is drawn with. MuJoCo draws a plane as a grid of quads, and
# with 0.1 m the 60 m ground was 40000 quads drawn in every pass (colour, shadow map, shadowed
# light): 3/4 of the render time on llvmpipe. Lighting is directional and shadows are a projected
# depth texture, so a coarse grid looks the same.
PLANE_GRID = 2.0

GROUP_GROUND, GROUP_OBSTACLE, GROUP_PEDESTRIAN, GROUP_GLASS, GROUP_ROBOT, GROUP_SURFACE = 0, 1, 2, 3, 4, 5

# Jackal geometry (m). base_link on the ground plane below the chassis centre.
JACKAL = dict(length=0.508, width=0.430, height=0.25, wheel_radius=0.098, track=0.37559,
              camera_xyz=(0.20, 0.0, 0.40), camera_pitch_deg=15.0,
              velodyne_xyz=(0.0, 0.0, 0.50))


def triangulate(poly):
    """Ear clipping of a simple polygon -> index triangles (counter-clockwise)."""
    pts = list(poly)
    area = 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]))
    idx = list(range(len(pts)))
    if area < 0:
        idx.reverse()

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def inside(p, a, b, c):
        return cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0

    tris = []
    guard = 0
    while len(idx) > 3 and guard < 10000:
        guard += 1
        n = len(idx)
        for k in range(n):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = pts[i0], pts[i1], pts[i2]
            if cross(a, b, c) <= 1e-12:
                continue
            if any(inside(pts[j], a, b, c) for j in idx if j not in (i0, i1, i2)):
                continue
            tris.append((i0, i1, i2))
            del idx[k]
            break
        else:  # degenerate: fan the rest
            break
    for k in range(1, len(idx) - 1):
        tris.append((idx[0], idx[k], idx[k + 1]))
    return tris


def _f(*v):
    return " ".join(f"{x:.6g}" for x in v)


def _yaw_quat(yaw):
    return _f(math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))


def compile_world(world, camera_width=424, camera_height=240, hfov_deg=69.0, near_margin=0.10,
                  shadow_size=1024):
    """-> (xml string, geom_info: dict geom name -> info dict). """
    mats = world.get("materials", MATERIALS)
    info = {}
    L = []
    size = world["size"]
    L.append(f'<mujoco model={quoteattr(world["name"])}>')
    L.append('<compiler angle="radian"/>')
    L.append(f'<statistic extent="{size:.6g}" center="0 0 0"/>')
    L.append('<option timestep="0.01" gravity="0 0 0"/>')
    ow, oh = max(640, camera_width), max(480, camera_height)
    L.append('<visual>')
    L.append(f'<global offwidth="{max(ow, 800)}" offheight="{max(oh, 800)}" fovy="45"/>')
    L.append(f'<map znear="{0.05 / size:.6g}" zfar="{300.0 / size:.6g}" shadowclip="{40.0 / size:.6g}"/>')
    L.append(f'<quality shadowsize="{shadow_size}" offsamples="0"/>')
    ambient = 0.35 if world["kind"] == "outdoor" else 0.45
    L.append(f'<headlight ambient="{ambient} {ambient} {ambient}" diffuse="0.2 0.2 0.2" specular="0 0 0"/>')
    L.append('</visual>')

    L.append('<asset>')
    sky = "0.55 0.7 0.9" if world["kind"] == "outdoor" else "0.8 0.8 0.8"
    L.append(f'<texture name="sky" type="skybox" builtin="gradient" rgb1="{sky}" rgb2="0.9 0.9 0.95" '
             'width="64" height="64"/>')
    for name, m in mats.items():
        r, g, b = m["rgb"]
        dark = _f(r * 0.8, g * 0.8, b * 0.8)
        builtin = "checker" if m.get("checker") else "flat"
        rnd = max(m["noise"], 0.0)
        mark = (f' mark="random" random="{rnd:.3g}" '
                f'markrgb="{_f(min(1, r * 1.3), min(1, g * 1.3), min(1, b * 1.3))}"' if rnd > 0 else "")
        if m.get("texture_file"):  # a photograph's tile (sim/photo_textures.py)
            L.append(f'<texture name="t_{name}" type="2d" file={quoteattr(m["texture_file"])}/>')
        else:
            L.append(f'<texture name="t_{name}" type="2d" builtin="{builtin}" rgb1="{_f(r, g, b)}" rgb2="{dark}" '
                     f'width="128" height="128"{mark}/>')
        if name == "glass":
            L.append(f'<material name="m_{name}" rgba="{_f(r, g, b)} 0.18" specular="0.8" shininess="0.9" '
                     'reflectance="0"/>')
        else:
            L.append(f'<material name="m_{name}" texture="t_{name}" texuniform="true" texrepeat="1 1" '
                     'specular="0.05"/>')
            # Surface meshes carry their own texture coordinates (world x, y). With texuniform the
            # renderer ignores them and generates coordinates in the mesh's principal-axes frame,
            # where one axis is the 1 cm thickness: the texture came out as streaks along a path
            # and as a single texel (white) on the joint discs.
            L.append(f'<material name="ms_{name}" texture="t_{name}" texuniform="false" texrepeat="1 1" '
                     'specular="0.05"/>')
    mesh_id = 0
    meshes = []
    for si, s in enumerate(world["surfaces"]):
        ztop = 0.002 * (si + 1)
        polys = s["polygons"]
        if s.get("path") and len(polys) > 1:
            outline = path_outline(*s["path"])
            polys = [outline] if outline else polys
        for pi, poly in enumerate(polys):
            tris = triangulate(poly)
            n = len(poly)
            z = ztop - (0.0008 if pi else 0.0)  # overlapping pieces (no outline): not coplanar
            verts = [(x, y, z) for x, y in poly] + [(x, y, z - 0.01) for x, y in poly]
            # Top and bottom only: side faces would share the top vertices and tilt their normals
            # (the mesh is 1 cm thick and lies flush with the layer below, so no side shows).
            faces = list(tris) + [(c + n, b + n, a + n) for a, b, c in tris]
            tex = []
            for x, y, _ in verts:
                tex += [x, y]  # 1 texture repeat per metre, 8 mm texels
            name = f"surf{mesh_id}"
            mesh_id += 1
            L.append(f'<mesh name="{name}" vertex="{_f(*[c for v in verts for c in v])}" '
                     f'face="{" ".join(str(i) for f in faces for i in f)}" texcoord="{_f(*tex)}" inertia="shell"/>')
            meshes.append((name, si))
    L.append('</asset>')

    L.append('<worldbody>')
    sun = world["sun"]
    az, el = math.radians(sun["azimuth"]), math.radians(sun["elevation"])
    d = (-math.cos(el) * math.cos(az), -math.cos(el) * math.sin(az), -math.sin(el))
    it = sun["intensity"]
    L.append(f'<light name="sun" directional="true" pos="{_f(-d[0] * 30, -d[1] * 30, -d[2] * 30)}" dir="{_f(*d)}" '
             f'diffuse="{_f(it, it, it * 0.95)}" specular="0.1 0.1 0.1" '
             f'castshadow="{"true" if sun["shadows"] else "false"}"/>')
    if world["kind"] == "indoor":
        L.append('<light name="ceiling" pos="0 0 6" dir="0 0 -1" directional="true" diffuse="0.3 0.3 0.3" '
                 'castshadow="false"/>')
    gm = world["ground"]
    L.append(f'<geom name="ground" type="plane" size="{size / 2:.6g} {size / 2:.6g} {PLANE_GRID:.6g}" '
             f'material="m_{gm}" group="{GROUP_GROUND}" contype="0" conaffinity="0"/>')
    info["ground"] = dict(kind="ground", material=gm, footpath=world.get("ground_footpath", False), surface=-1)
    for name, si in meshes:
        s = world["surfaces"][si]
        L.append(f'<geom name="g_{name}" type="mesh" mesh="{name}" material="ms_{s["material"]}" '
                 f'group="{GROUP_SURFACE}" contype="0" conaffinity="0"/>')
        info[f"g_{name}"] = dict(kind="ground", material=s["material"], footpath=s["footpath"], surface=si)

    counter = [0]

    def geom(kind, material, body, group=GROUP_OBSTACLE, rgba=None, **attrs):
        name = f"{kind}{counter[0]}"
        counter[0] += 1
        a = " ".join(f'{k}="{v}"' for k, v in attrs.items())
        col = f' rgba="{rgba}"' if rgba else f' material="m_{material}"'
        conaff = 1 if kind != "canopy" else 0
        body.append(f'<geom name="{name}" {a}{col} group="{group}" contype="0" conaffinity="{conaff}"/>')
        info[name] = dict(kind="glass" if group == GROUP_GLASS else
                          ("pedestrian" if group == GROUP_PEDESTRIAN else "obstacle"),
                          material=material, footpath=False, surface=-1)
        return name

    for oi, o in enumerate(world["obstacles"]):
        t = o["type"]
        if t in ("wall", "glass"):
            (x0, y0), (x1, y1) = o["p0"], o["p1"]
            ln = math.hypot(x1 - x0, y1 - y0)
            yaw = math.atan2(y1 - y0, x1 - x0)
            cx, cy, h, th = (x0 + x1) / 2, (y0 + y1) / 2, o["height"], o["thickness"]
            if t == "wall":
                geom("wall", o["material"], L, type="box", size=_f(ln / 2, th / 2, h / 2),
                     pos=_f(cx, cy, h / 2), quat=_yaw_quat(yaw))
            else:
                geom("glass", "glass", L, group=GROUP_GLASS, type="box", size=_f(ln / 2, th / 2, h / 2),
                     pos=_f(cx, cy, h / 2), quat=_yaw_quat(yaw))
                if o["frame"]:
                    ux, uy = math.cos(yaw), math.sin(yaw)
                    for e in (-1, 1):
                        px, py = cx + e * (ln / 2 + 0.03) * ux, cy + e * (ln / 2 + 0.03) * uy
                        geom("frame", "metal", L, type="box", size=_f(0.03, 0.04, h / 2),
                             pos=_f(px, py, h / 2), quat=_yaw_quat(yaw))
                    geom("frame", "metal", L, type="box", size=_f(ln / 2 + 0.06, 0.04, 0.03),
                         pos=_f(cx, cy, h + 0.03), quat=_yaw_quat(yaw))
            continue
        x, y = o["pos"]
        yaw = o["yaw"]
        sx, sy, sz = o["size"]
        q = _yaw_quat(yaw)
        if t == "box":
            geom("box", o["material"], L, type="box", size=_f(sx / 2, sy / 2, sz / 2), pos=_f(x, y, sz / 2), quat=q)
        elif t == "pillar":
            geom("pillar", o["material"], L, type="cylinder", size=_f(sx, sz / 2), pos=_f(x, y, sz / 2))
        elif t == "plant":
            geom("plant", o["material"], L, type="ellipsoid", size=_f(sx, sx, sz / 2), pos=_f(x, y, sz / 2))
        elif t == "tree":
            geom("trunk", o["material"], L, type="cylinder", size=_f(sx, sz * 0.35), pos=_f(x, y, sz * 0.35))
            cr = max(1.0, sz * 0.3)
            geom("canopy", "plant", L, type="ellipsoid", size=_f(cr, cr, sz * 0.25), pos=_f(x, y, sz * 0.7 + sz * 0.1))
        elif t in ("table", "chair"):
            top_z = sz if t == "table" else 0.45
            c, s = math.cos(yaw), math.sin(yaw)
            geom(t, o["material"], L, type="box", size=_f(sx / 2, sy / 2, 0.02), pos=_f(x, y, top_z - 0.02), quat=q)
            leg_r = 0.02 if t == "table" else 0.015
            for ex in (-1, 1):
                for ey in (-1, 1):
                    lx, ly = ex * (sx / 2 - 0.05), ey * (sy / 2 - 0.05)
                    geom("leg", "metal", L, type="cylinder", size=_f(leg_r, (top_z - 0.04) / 2),
                         pos=_f(x + c * lx - s * ly, y + s * lx + c * ly, (top_z - 0.04) / 2))
            if t == "chair":
                bx, by = -(sx / 2 - 0.02), 0.0
                geom("chairback", o["material"], L, type="box", size=_f(0.02, sy / 2, (sz - 0.45) / 2),
                     pos=_f(x + c * bx - s * by, y + s * bx + c * by, 0.45 + (sz - 0.45) / 2), quat=q)
        o_id = oi  # noqa: F841

    for pi, p in enumerate(world["pedestrians"]):
        x, y = p["waypoints"][0]
        r = p["radius"]
        L.append(f'<body name="ped{pi}" pos="{_f(x, y, 0)}"><freejoint name="ped{pi}_joint"/>')
        body = []
        geom("ped", "person", body, group=GROUP_PEDESTRIAN, type="capsule", fromto=_f(0, 0, r, 0, 0, 1.45 - r),
             size=_f(r))
        geom("ped", "person", body, group=GROUP_PEDESTRIAN, type="sphere", pos=_f(0, 0, 1.62), size="0.11",
             rgba="0.85 0.7 0.6 1")
        L.extend(body)
        L.append('</body>')

    J = JACKAL
    sx, sy, sz = world["start"]
    L.append(f'<body name="base_link" pos="{_f(sx, sy, 0)}" quat="{_yaw_quat(sz)}"><freejoint name="robot_joint"/>')
    L.append(f'<geom name="chassis" type="box" size="{_f(J["length"] / 2, J["width"] / 2, 0.09)}" pos="0 0 0.16" '
             f'rgba="0.15 0.15 0.15 1" group="{GROUP_ROBOT}" contype="1" conaffinity="0" margin="{near_margin:.4g}"/>')
    info["chassis"] = dict(kind="robot", material="metal", footpath=False, surface=-1)
    for wx in (-0.131, 0.131):
        for wy in (-0.187795, 0.187795):
            nm = f"wheel{len(info)}"
            L.append(f'<geom name="{nm}" type="cylinder" size="{J["wheel_radius"]} 0.02" '
                     f'pos="{_f(wx, wy, J["wheel_radius"])}" quat="0.7071068 0.7071068 0 0" rgba="0.05 0.05 0.05 1" '
                     f'group="{GROUP_ROBOT}" contype="0" conaffinity="0"/>')
            info[nm] = dict(kind="robot", material="metal", footpath=False, surface=-1)
    cxyz, pitch = J["camera_xyz"], math.radians(J["camera_pitch_deg"])
    # camera_link: ROS x forward, y left, z up, pitched down about y.
    L.append(f'<body name="camera_link" pos="{_f(*cxyz)}" quat="{_f(math.cos(pitch / 2), 0, math.sin(pitch / 2), 0)}">')
    aspect = camera_width / camera_height
    fovy = 2 * math.degrees(math.atan(math.tan(math.radians(hfov_deg) / 2) / aspect))
    L.append(f'<camera name="rgbd" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="{fovy:.6g}"/>')
    L.append('</body>')
    L.append(f'<body name="velodyne" pos="{_f(*J["velodyne_xyz"])}"/>')
    L.append('</body>')
    # Top-down camera for screenshots.
    L.append(f'<camera name="topdown" pos="{_f(world["route"][0][0], world["route"][0][1], 30)}" '
             'xyaxes="1 0 0 0 1 0" fovy="60"/>')
    L.append('</worldbody>')
    L.append('</mujoco>')
    return "\n".join(L), info
