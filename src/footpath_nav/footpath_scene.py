#!/usr/bin/env python3
"""Procedural footpath scene shared by the test-bag generator and the tests.

Importable without ROS (numpy only).  Everything the tests may want to predict
is a module constant or a pure function:

Camera (RealSense D435-like colour camera, no distortion)
    WIDTH x HEIGHT = 424 x 240, HFOV_DEG = 69.4,
    FX = FY = (WIDTH / 2) / tan(radians(HFOV_DEG / 2)) (~306.19), CX = 211.5, CY = 119.5.
    Pixel (u, v) (column, row, 0-based) has its centre at image coordinates (u, v),
    i.e. OpenCV convention; its ray in the optical frame is ((u-CX)/FX, (v-CY)/FY, 1).

Frames (REP-103/105)
    odom -> base_link                      identity (robot static)
    base_link -> camera_link               translation CAMERA_LINK_XYZ = (0.2, 0, 0.5),
                                           rotation CAMERA_LINK_RPY = (0, +20 deg, 0)
                                           (pitched DOWN by 20 deg)
    camera_link -> camera_color_optical_frame
                                           translation 0, rotation OPTICAL_RPY = (-pi/2, 0, -pi/2)
                                           (z forward, x right, y down)
    RPY convention is ROS/tf: R = Rz(yaw) * Ry(pitch) * Rx(roll).

Scene (in base_link, ground plane z = 0)
    footpath:  |y| <= PATH_HALF_WIDTH (0.75 m), along x, grey concrete
    lawn:      rest of the ground, green
    box:       axis-aligned, centre BOX_CENTER (x, y, z) = (2.5, -0.3, 0.25),
               size BOX_SIZE = (0.4, 0.4, 0.5), i.e. x 2.3..2.7, y -0.5..-0.1, z 0..0.5
    sky:       rays that hit nothing

render(seed) returns rgb / xyz / label images; depth is exact (no noise), only the
colour texture depends on the seed.
"""

import math

import numpy as np

# --------------------------------------------------------------------------------------
# Camera intrinsics
# --------------------------------------------------------------------------------------
WIDTH = 424
HEIGHT = 240
HFOV_DEG = 69.4
FX = (WIDTH / 2.0) / math.tan(math.radians(HFOV_DEG / 2.0))
FY = FX
CX = 211.5
CY = 119.5
DISTORTION_MODEL = "plumb_bob"
D = (0.0, 0.0, 0.0, 0.0, 0.0)

# --------------------------------------------------------------------------------------
# Frames / extrinsics
# --------------------------------------------------------------------------------------
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
CAMERA_LINK_FRAME = "camera_link"
OPTICAL_FRAME = "camera_color_optical_frame"

CAMERA_PITCH_DEG = 20.0  # positive pitch about +y tilts the x axis downwards
CAMERA_LINK_XYZ = (0.2, 0.0, 0.5)
CAMERA_LINK_RPY = (0.0, math.radians(CAMERA_PITCH_DEG), 0.0)
OPTICAL_XYZ = (0.0, 0.0, 0.0)
OPTICAL_RPY = (-math.pi / 2.0, 0.0, -math.pi / 2.0)

# --------------------------------------------------------------------------------------
# Scene geometry (base_link) and colours (RGB, uint8 nominal)
# --------------------------------------------------------------------------------------
GROUND_Z = 0.0
PATH_HALF_WIDTH = 0.75
BOX_CENTER = (2.5, -0.3, 0.25)
BOX_SIZE = (0.4, 0.4, 0.5)
BOX_MIN = tuple(c - s / 2.0 for c, s in zip(BOX_CENTER, BOX_SIZE))  # (2.3, -0.5, 0.0)
BOX_MAX = tuple(c + s / 2.0 for c, s in zip(BOX_CENTER, BOX_SIZE))  # (2.7, -0.1, 0.5)
MAX_DEPTH = 10.0  # Euclidean range (m) from the optical centre beyond which xyz is NaN

PATH_RGB = (135, 135, 130)
LAWN_RGB = (60, 130, 50)
BOX_RGB = (150, 70, 40)
SKY_RGB = (140, 175, 225)

# label values
LABEL_SKY = 0
LABEL_FOOTPATH = 1
LABEL_LAWN = 2
LABEL_BOX = 3
LABEL_NAMES = {LABEL_SKY: "sky", LABEL_FOOTPATH: "footpath", LABEL_LAWN: "lawn", LABEL_BOX: "box"}


# --------------------------------------------------------------------------------------
# Math helpers
# --------------------------------------------------------------------------------------
def rpy_to_matrix(roll, pitch, yaw):
    """3x3 rotation R = Rz(yaw) Ry(pitch) Rx(roll) (tf / URDF convention)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rpy_to_quaternion(roll, pitch, yaw):
    """Quaternion (x, y, z, w) for R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def make_transform(xyz, rpy):
    """4x4 homogeneous matrix parent<-child from translation xyz and rpy."""
    t = np.eye(4)
    t[:3, :3] = rpy_to_matrix(*rpy)
    t[:3, 3] = xyz
    return t


def camera_matrix():
    """3x3 intrinsic matrix K."""
    return np.array([[FX, 0.0, CX], [0.0, FY, CY], [0.0, 0.0, 1.0]])


def transforms():
    """4x4 matrices (parent <- child): base_link<-camera_link, camera_link<-optical,
    base_link<-optical, as a dict with keys 'base_T_camera_link', 'camera_link_T_optical',
    'base_T_optical'. Multiply a column point p_child (homogeneous) to get p_parent."""
    b_c = make_transform(CAMERA_LINK_XYZ, CAMERA_LINK_RPY)
    c_o = make_transform(OPTICAL_XYZ, OPTICAL_RPY)
    return {
        "base_T_camera_link": b_c,
        "camera_link_T_optical": c_o,
        "base_T_optical": b_c @ c_o,
    }


def base_T_camera_link():
    return transforms()["base_T_camera_link"]


def camera_link_T_optical():
    return transforms()["camera_link_T_optical"]


def base_T_optical():
    return transforms()["base_T_optical"]


def static_transforms():
    """List of (parent, child, xyz, quaternion_xyzw) for the two static transforms."""
    return [
        (BASE_FRAME, CAMERA_LINK_FRAME, CAMERA_LINK_XYZ, rpy_to_quaternion(*CAMERA_LINK_RPY)),
        (CAMERA_LINK_FRAME, OPTICAL_FRAME, OPTICAL_XYZ, rpy_to_quaternion(*OPTICAL_RPY)),
    ]


def optical_to_base(points):
    """Transform (..., 3) points from camera_color_optical_frame to base_link."""
    t = base_T_optical()
    p = np.asarray(points, dtype=np.float64)
    return p @ t[:3, :3].T + t[:3, 3]


def base_to_optical(points):
    """Transform (..., 3) points from base_link to camera_color_optical_frame."""
    t = np.linalg.inv(base_T_optical())
    p = np.asarray(points, dtype=np.float64)
    return p @ t[:3, :3].T + t[:3, 3]


def project_base_points(points):
    """Project (..., 3) base_link points to pixel coordinates (u, v) (float, ..., 2).
    Points behind the camera give NaN."""
    p = base_to_optical(points)
    z = p[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = FX * p[..., 0] / z + CX
        v = FY * p[..., 1] / z + CY
    uv = np.stack([u, v], axis=-1)
    uv[z <= 0] = np.nan
    return uv


def pixel_rays():
    """(H, W, 3) ray directions in the optical frame, z component = 1."""
    u, v = np.meshgrid(np.arange(WIDTH, dtype=np.float64), np.arange(HEIGHT, dtype=np.float64))
    return np.stack([(u - CX) / FX, (v - CY) / FY, np.ones_like(u)], axis=-1)


def is_footpath_xy(x, y):
    """True where a ground point (base_link x, y) lies on the footpath."""
    return np.abs(np.asarray(y)) <= PATH_HALF_WIDTH


def is_in_box_footprint(x, y):
    x = np.asarray(x)
    y = np.asarray(y)
    return (x >= BOX_MIN[0]) & (x <= BOX_MAX[0]) & (y >= BOX_MIN[1]) & (y <= BOX_MAX[1])


# --------------------------------------------------------------------------------------
# Geometry (seed independent, cached)
# --------------------------------------------------------------------------------------
_GEOMETRY = None


def _geometry():
    """Ray cast every pixel centre. Returns dict with
    t      (H, W) optical-frame depth z of the hit (inf where none),
    label  (H, W) uint8,
    hit_b  (H, W, 3) hit point in base_link (NaN where none),
    face   (H, W) int8 box face index (0..5 = -x,+x,-y,+y,-z,+z; -1 not box)."""
    global _GEOMETRY
    if _GEOMETRY is not None:
        return _GEOMETRY
    tf = base_T_optical()
    rot, origin = tf[:3, :3], tf[:3, 3]
    d_opt = pixel_rays()
    d = d_opt @ rot.T  # base_link direction; parameter t along d equals optical depth z

    # ground plane z = 0
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ground = (GROUND_Z - origin[2]) / d[..., 2]
    t_ground = np.where((d[..., 2] < 0) & (t_ground > 0), t_ground, np.inf)

    # box (slab method)
    bmin = np.array(BOX_MIN)
    bmax = np.array(BOX_MAX)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        t1 = (bmin - origin) * inv
        t2 = (bmax - origin) * inv
    tlo = np.minimum(t1, t2)
    thi = np.maximum(t1, t2)
    tlo = np.where(np.isnan(tlo), -np.inf, tlo)
    thi = np.where(np.isnan(thi), np.inf, thi)
    t_enter = tlo.max(axis=-1)
    t_exit = thi.min(axis=-1)
    box_hit = (t_exit >= t_enter) & (t_enter > 0)
    t_box = np.where(box_hit, t_enter, np.inf)
    enter_axis = tlo.argmax(axis=-1)  # axis of the entered face
    # entered face sign: ray moving +axis enters through the min face
    d_axis = np.take_along_axis(d, enter_axis[..., None], axis=-1)[..., 0]
    face = (enter_axis * 2 + (d_axis < 0)).astype(np.int8)

    t = np.minimum(t_ground, t_box)
    hit = np.isfinite(t)
    hit_b = origin + d * np.where(hit, t, np.nan)[..., None]

    label = np.full((HEIGHT, WIDTH), LABEL_SKY, np.uint8)
    ground = hit & (t_ground <= t_box)
    label[ground & is_footpath_xy(hit_b[..., 0], hit_b[..., 1])] = LABEL_FOOTPATH
    label[ground & ~is_footpath_xy(hit_b[..., 0], hit_b[..., 1])] = LABEL_LAWN
    is_box = hit & (t_box < t_ground)
    label[is_box] = LABEL_BOX
    face = np.where(is_box, face, -1).astype(np.int8)

    xyz = (d_opt * np.where(hit, t, np.nan)[..., None])
    rng = np.linalg.norm(xyz, axis=-1)
    xyz[~(rng <= MAX_DEPTH)] = np.nan

    _GEOMETRY = {"t": t, "label": label, "hit_b": hit_b, "face": face,
                 "xyz": xyz.astype(np.float32)}
    return _GEOMETRY


# --------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------
def render(seed=0):
    """Render the scene.

    Returns dict:
      rgb    (H, W, 3) uint8 RGB image (texture noise seeded by `seed`)
      xyz    (H, W, 3) float32 points in camera_color_optical_frame, exact ray cast of each
             pixel centre; NaN where the ray hits nothing or the Euclidean range > MAX_DEPTH
      label  (H, W) uint8: 0 sky, 1 footpath ground, 2 lawn, 3 box.  The label is what the
             pixel shows, independent of MAX_DEPTH (distant ground is labelled but has NaN xyz)
      valid  (H, W) bool, finite xyz
    Geometry is identical for every seed.
    """
    g = _geometry()
    rng = np.random.default_rng(seed)
    label = g["label"]
    hb = g["hit_b"]
    hx = np.nan_to_num(hb[..., 0])
    hy = np.nan_to_num(hb[..., 1])

    base = np.zeros((HEIGHT, WIDTH, 3), np.float64)
    base[label == LABEL_SKY] = SKY_RGB
    base[label == LABEL_FOOTPATH] = PATH_RGB
    base[label == LABEL_LAWN] = LAWN_RGB
    base[label == LABEL_BOX] = BOX_RGB

    # slight low-frequency brightness variation on the ground (phases seeded)
    ph = rng.uniform(0, 2 * np.pi, size=4)
    bright = 1.0 + 0.04 * np.sin(2 * np.pi * hx / 1.9 + ph[0]) * np.cos(2 * np.pi * hy / 1.3 + ph[1]) \
        + 0.02 * np.sin(2 * np.pi * hx / 0.7 + ph[2] + 2 * np.pi * hy / 0.9)
    ground = (label == LABEL_FOOTPATH) | (label == LABEL_LAWN)
    factor = np.where(ground, bright, 1.0)
    # simple face shading for the box: top bright, sides facing the camera slightly darker
    face = g["face"]
    shade = np.ones(face.shape)
    shade[face == 0] = 0.9   # -x face (towards the robot)
    shade[face == 3] = 0.8   # +y face (towards the path)
    shade[face == 5] = 1.1   # top
    factor = factor * shade
    # sky: mild vertical gradient (lighter towards the horizon)
    rows = np.arange(HEIGHT, dtype=np.float64)[:, None] * np.ones((1, WIDTH))
    factor = np.where(label == LABEL_SKY, 1.0 + 0.002 * rows, factor)
    img = base * factor[..., None]

    # texture noise: integer luminance noise, identical on all three channels, so grey stays
    # grey and the bag compresses (independent per-channel noise roughly triples the size)
    lum_sigma = np.select([label == LABEL_FOOTPATH, label == LABEL_LAWN, label == LABEL_BOX],
                          [5.0, 9.0, 4.0], 2.0)
    img = np.rint(img) + np.rint(rng.standard_normal((HEIGHT, WIDTH, 1)) * lum_sigma[..., None])
    rgb = np.clip(np.rint(img), 0, 255).astype(np.uint8)

    xyz = g["xyz"].copy()
    return {"rgb": rgb, "xyz": xyz, "label": label.copy(),
            "valid": np.isfinite(xyz[..., 2])}


def pack_rgb_float(rgb):
    """PCL-style packed rgb: uint32 (r << 16 | g << 8 | b) reinterpreted as float32.
    Accepts (..., 3) uint8, returns (...) float32."""
    rgb = np.asarray(rgb, dtype=np.uint32)
    packed = (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]
    return packed.astype(np.uint32).view(np.float32)


def label_to_color(label):
    """Colourise a label image for viewing (sky blue, footpath grey, lawn green, box red)."""
    lut = np.array([[140, 175, 225], [160, 160, 160], [40, 160, 40], [200, 40, 40]], np.uint8)
    return lut[np.asarray(label)]


if __name__ == "__main__":
    import time
    t0 = time.time()
    r = render(0)
    t1 = time.time()
    r = render(1)
    t2 = time.time()
    print("fx=%.6f render first %.1f ms, cached %.1f ms" % (FX, (t1 - t0) * 1e3, (t2 - t1) * 1e3))
    for k, n in LABEL_NAMES.items():
        print(n, int((r["label"] == k).sum()))
    print("valid", int(r["valid"].sum()))
