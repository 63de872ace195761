#!/usr/bin/env python3
"""Watches the perception chain while a bag replays and reports what a user wants to see.

Started by scripts/run_perception_demo.sh once the nodelets are loaded. It subscribes to the
camera image and to every output of the chain (which wakes the nodelets' lazy subscriptions),
signals readiness by creating --ready-file once the manager has subscribed to the camera, then
collects one record per frame (keyed by header stamp) until every expected frame's scan has
arrived, or until --timeout (or --grace seconds after --bag-done-file appears), and prints:
frame counts, rates, end-to-end latency, point counts, mask coverage and a scan summary. Writes
overlay.png, mask.png, scan.png and summary.txt into --output.

Exit status: 0 when every expected frame came out as a mask, two clouds and a scan; 1 when
something was missing (the message says what); 2 on a usage error.
"""
import argparse
import math
import os
import sys
import threading
import time

import cv2
import numpy as np
import rosbag
import rosgraph
import rospy
from sensor_msgs.msg import Image, LaserScan, PointCloud2

from footpath_nav import footpath_scene as scene  # noqa: E402

IMAGE = '/camera/color/image_raw'
POINTS = '/camera/depth_registered/points'
MASK = '/footpath/mask'
OVERLAY = '/footpath/overlay'
OBSTACLES = '/footpath/obstacle_points'
FOOTPATH = '/footpath/footpath_points'
SCAN = '/footpath/scan'
MANAGER = '/perception_manager'
OUTPUTS = [MASK, OVERLAY, OBSTACLES, FOOTPATH, SCAN]
SHORT = {IMAGE: 'image', MASK: 'mask', OVERLAY: 'overlay', OBSTACLES: 'obstacle cloud',
         FOOTPATH: 'footpath cloud', SCAN: 'scan'}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--output', required=True, help='folder for overlay.png, mask.png, scan.png, summary.txt')
    p.add_argument('--bag', help='the bag being played: the expected frames are its image stamps')
    p.add_argument('--frames', type=int, help='number of frames expected (default: counted in --bag)')
    p.add_argument('--timeout', type=float, default=30.0,
                   help='wall-clock seconds to wait for all frames, from when the chain is up')
    p.add_argument('--ready-file', help='created once subscribed and the chain is listening')
    p.add_argument('--ready-timeout', type=float, default=20.0, help='seconds to wait for that')
    p.add_argument('--bag-done-file', help='appears when the bag has finished; then wait at most --grace')
    p.add_argument('--grace', type=float, default=3.0)
    args = p.parse_args(rospy.myargv()[1:])
    if args.frames is None and not args.bag:
        p.error('give --frames N or --bag BAG')
    return args


def bag_stamps(path):
    with rosbag.Bag(path) as bag:
        return [m.header.stamp.to_nsec() for _, m, _ in bag.read_messages(topics=[IMAGE])]


class Collector(object):
    """Per topic: {stamp_ns: (wall arrival, payload)}; payloads are small summaries except for the
    images, masks and scans kept for the pictures."""

    def __init__(self):
        self.lock = threading.Lock()
        self.data = {t: {} for t in [IMAGE] + OUTPUTS}
        self.duplicates = {t: 0 for t in self.data}
        self.first_wall = None
        self.subs = []

    def subscribe(self):
        big = 2 ** 26
        self.subs = [
            rospy.Subscriber(IMAGE, Image, self._cb, callback_args=(IMAGE, lambda m: None), queue_size=50,
                             buff_size=big, tcp_nodelay=True),
            rospy.Subscriber(MASK, Image, self._cb, callback_args=(MASK, self._mask), queue_size=50,
                             buff_size=big, tcp_nodelay=True),
            rospy.Subscriber(OVERLAY, Image, self._cb, callback_args=(OVERLAY, lambda m: m), queue_size=50,
                             buff_size=big, tcp_nodelay=True),
            rospy.Subscriber(OBSTACLES, PointCloud2, self._cb, callback_args=(OBSTACLES, self._cloud),
                             queue_size=50, buff_size=big, tcp_nodelay=True),
            rospy.Subscriber(FOOTPATH, PointCloud2, self._cb, callback_args=(FOOTPATH, self._cloud),
                             queue_size=50, buff_size=big, tcp_nodelay=True),
            rospy.Subscriber(SCAN, LaserScan, self._cb, callback_args=(SCAN, lambda m: m), queue_size=50,
                             tcp_nodelay=True),
        ]

    @staticmethod
    def _mask(msg):
        mask = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)[:, :msg.width]
        return {'msg': msg, 'fraction': float(np.count_nonzero(mask == 255)) / mask.size,
                'encoding': msg.encoding, 'frame': msg.header.frame_id}

    @staticmethod
    def _cloud(msg):
        return {'points': msg.width * msg.height, 'frame': msg.header.frame_id}

    def _cb(self, msg, args):
        wall = time.time()
        topic, summarise = args
        payload = summarise(msg)
        stamp = msg.header.stamp.to_nsec()
        with self.lock:
            if self.first_wall is None:
                self.first_wall = wall
            if stamp in self.data[topic]:
                self.duplicates[topic] += 1
            self.data[topic][stamp] = (wall, payload)

    def count(self, topic):
        with self.lock:
            return len(self.data[topic])

    def stamps(self, topic):
        with self.lock:
            return set(self.data[topic])


def manager_subscriptions(master):
    """Topics the nodelet manager subscribes to (None while the master does not answer)."""
    try:
        _, subscribers, _ = master.getSystemState()
    except Exception:  # noqa: BLE001 - master busy; try again
        return None
    return set(t for t, nodes in subscribers if MANAGER in nodes)


def wait_until_ready(col, master, timeout):
    """Waits until we are connected to every output of the chain and its lazy subscriptions have
    woken up (the manager subscribes to the mask and the obstacle cloud, and to the camera topics).
    Returns None when ready, else what is missing."""
    end = time.time() + timeout
    chain = (MASK, OBSTACLES)
    camera_since = None
    while not rospy.is_shutdown():
        unconnected = [s.resolved_name for s in col.subs[1:] if s.get_num_connections() == 0]
        subs = manager_subscriptions(master) or set()
        if not unconnected and all(t in subs for t in chain):
            if all(t in subs for t in (IMAGE, POINTS)):
                return None
            # The chain is up but its inputs are remapped away from the bag's camera topics?
            camera_since = camera_since or time.time()
            if time.time() - camera_since > 2.0:
                print('perception demo: warning: %s does not subscribe to %s; the outputs will stay empty'
                      % (MANAGER, ' or '.join(t for t in (IMAGE, POINTS) if t not in subs)))
                return None
        if time.time() > end:
            missing = ['not connected to ' + ', '.join(unconnected)] if unconnected else []
            asleep = [t for t in chain if t not in subs]
            if asleep:
                missing.append('%s not subscribed to %s (lazy subscriptions asleep)' % (MANAGER, ', '.join(asleep)))
            return '; '.join(missing)
        time.sleep(0.05)
    return 'interrupted'


def stats(values, fmt='%.0f'):
    if not values:
        return 'n/a'
    v = np.asarray(values, dtype=float)
    return ('median ' + fmt + ', min ' + fmt + ', max ' + fmt) % (np.median(v), v.min(), v.max())


def rate(times):
    times = sorted(times)
    if len(times) < 2 or times[-1] <= times[0]:
        return float('nan')
    return (len(times) - 1) / (times[-1] - times[0])


def beam_angles(scan):
    return scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges))


def returns_of(scan):
    r = np.asarray(scan.ranges, dtype=float)
    ok = np.isfinite(r) & (r >= scan.range_min) & (r <= scan.range_max)
    return r, ok


def sector_lines(scan):
    """The returns in three sectors (left, ahead, right) and the returns on the footpath itself, each
    next to what the scene (footpath_nav.footpath_scene) says they should be."""
    a = beam_angles(scan)
    r, ok = returns_of(scan)
    x, y = r * np.cos(a), r * np.sin(a)
    deg = np.degrees(a)
    edge = math.radians(15.0)
    half = scene.PATH_HALF_WIDTH
    lines = []
    for name, sel, side in [('left  (+15..%+.0f deg)' % deg[-1], a > edge, +1),
                            ('ahead (-15..+15 deg)', np.abs(a) <= edge, 0),
                            ('right (%+.0f..-15 deg)' % deg[0], a < -edge, -1)]:
        hit = sel & ok
        head = '  %-21s %3d/%-3d beams return' % (name, hit.sum(), sel.sum())
        if not hit.any():
            lines.append(head + ', nothing within %.1f m' % scan.range_max)
            continue
        i = np.flatnonzero(hit)[np.argmin(r[hit])]
        text = head + ', nearest %.2f m @ %+.1f deg' % (r[i], deg[i])
        if side:
            near_edge = np.abs(y[hit] - side * half) <= 0.1
            text += ', median y %+.2f m, %d within 0.1 m of the lawn edge y = %+.2f' % (
                np.median(y[hit]), near_edge.sum(), side * half)
        else:
            free = np.flatnonzero(sel & ~ok)
            if free.size:
                text += '; free to %.0f m at %+.1f..%+.1f deg' % (scan.range_max, deg[free].min(), deg[free].max())
        lines.append(text)
    # Returns inside the footpath corridor are obstacles on the path (the box).
    inner = half - 0.15
    on_path = ok & (np.abs(y) < inner)
    if on_path.any():
        lines.append('  obstacle on the path  %3d beams return with |y| < %.2f m: %+.1f..%+.1f deg, x %.2f..%.2f m, '
                     'y %+.2f..%+.2f m (true box: x %.1f..%.1f, y %+.1f..%+.1f)' % (
                         on_path.sum(), inner, deg[on_path].min(), deg[on_path].max(), x[on_path].min(),
                         x[on_path].max(), y[on_path].min(), y[on_path].max(), scene.BOX_MIN[0], scene.BOX_MAX[0],
                         scene.BOX_MIN[1], scene.BOX_MAX[1]))
    else:
        lines.append('  obstacle on the path  none: no return with |y| < %.2f m' % inner)
    return lines


def write_scan_csv(scan, path):
    a = beam_angles(scan)
    r, ok = returns_of(scan)
    with open(path, 'w') as f:
        f.write('beam,angle_deg,range_m,x_m,y_m\n')
        for i, (ai, ri, oi) in enumerate(zip(a, r, ok)):
            if oi:
                f.write('%d,%.2f,%.3f,%.3f,%.3f\n' % (i, math.degrees(ai), ri, ri * math.cos(ai), ri * math.sin(ai)))
            else:
                f.write('%d,%.2f,inf,,\n' % (i, math.degrees(ai)))


def ray_chart(scan, width_deg=10.0):
    """Nearest return per 10-degree sector, left to right."""
    a = np.degrees(beam_angles(scan))
    r, ok = returns_of(scan)
    edges = np.arange(math.ceil(a.max() / width_deg) * width_deg, a.min() - width_deg, -width_deg)
    head, vals = [], []
    for hi, lo in zip(edges[:-1], edges[1:]):
        sel = (a <= hi) & (a > lo) & ok
        head.append('%+4.0f..%+4.0f' % (hi, lo))
        vals.append('%9.2f' % r[sel].min() if sel.any() else '%9s' % '-')
    return ['  sector (deg)  ' + ' '.join('%9s' % h.replace(' ', '') for h in head),
            '  nearest (m)   ' + ' '.join(vals)]


# ------------------------------------------------------------------------------------------------
# scan.png: top-down in base_link, x forward = up, y left = left
# ------------------------------------------------------------------------------------------------
def draw_scan(scan, path, frame_index, n_frames):
    ppm = 72.0  # pixels per metre
    x_min, x_max = -0.75, 8.5
    y_min, y_max = -4.5, 4.5  # y left positive, drawn to the left
    top, left, bottom, right = 70, 50, 150, 20  # margins around the plot
    pw, ph = int((y_max - y_min) * ppm), int((x_max - x_min) * ppm)
    font = cv2.FONT_HERSHEY_SIMPLEX
    aa = cv2.LINE_AA

    def px(x, y):  # plot pixel of base_link (x, y)
        return (int(round((y_max - y) * ppm)), int(round((x_max - x) * ppm)))

    # The plot itself, drawn on its own canvas so that everything is clipped to it.
    plot = np.full((ph, pw, 3), (215, 240, 215), np.uint8)  # lawn
    cv2.rectangle(plot, px(x_max, scene.PATH_HALF_WIDTH), px(x_min, -scene.PATH_HALF_WIDTH), (228, 228, 228), -1)
    for gx in np.arange(math.ceil(x_min), x_max + 1e-6, 1.0):
        cv2.line(plot, px(gx, y_max), px(gx, y_min), (185, 185, 185), 1, aa)
    for gy in np.arange(math.ceil(y_min), y_max + 1e-6, 1.0):
        cv2.line(plot, px(x_max, gy), px(x_min, gy), (185, 185, 185), 1, aa)

    a = beam_angles(scan)
    r, ok = returns_of(scan)
    origin = px(0.0, 0.0)
    far = scan.range_max
    # rays, faintly: blue to a return, orange to range_max where a beam has none
    rays = plot.copy()
    for ai, ri, oi in zip(a, r, ok):
        if oi:
            cv2.line(rays, origin, px(ri * math.cos(ai), ri * math.sin(ai)), (230, 150, 90), 1, aa)
        else:
            cv2.line(rays, origin, px(far * math.cos(ai), far * math.sin(ai)), (90, 170, 250), 1, aa)
    plot = cv2.addWeighted(rays, 0.45, plot, 0.55, 0)
    # the scan's field: first / last beam and range_max
    for edge in (a[0], a[-1]):
        cv2.line(plot, origin, px(far * math.cos(edge), far * math.sin(edge)), (120, 120, 120), 1, aa)
    arc = [px(far * math.cos(t), far * math.sin(t)) for t in np.linspace(a[0], a[-1], 100)]
    cv2.polylines(plot, [np.array(arc, np.int32)], False, (120, 120, 120), 1, aa)
    # the camera's horizontal field of view (its image edges), dashed
    cam_xy = scene.CAMERA_LINK_XYZ[:2]
    for side in (+1, -1):
        t = side * math.radians(scene.HFOV_DEG / 2.0)
        for k in range(0, 24, 2):
            p0 = (cam_xy[0] + k * 0.4 * math.cos(t), cam_xy[1] + k * 0.4 * math.sin(t))
            p1 = (cam_xy[0] + (k + 1) * 0.4 * math.cos(t), cam_xy[1] + (k + 1) * 0.4 * math.sin(t))
            cv2.line(plot, px(*p0), px(*p1), (200, 0, 200), 1, aa)
    # ground truth: footpath edges and box outline
    for ey in (scene.PATH_HALF_WIDTH, -scene.PATH_HALF_WIDTH):
        cv2.line(plot, px(x_max, ey), px(x_min, ey), (0, 140, 0), 2, aa)
    cv2.rectangle(plot, px(scene.BOX_MAX[0], scene.BOX_MAX[1]), px(scene.BOX_MIN[0], scene.BOX_MIN[1]),
                  (0, 0, 210), 2, aa)
    # robot (base_link) and camera
    cv2.rectangle(plot, px(0.25, 0.25), px(-0.25, -0.25), (60, 60, 60), 2, aa)
    cv2.arrowedLine(plot, origin, px(0.55, 0.0), (60, 60, 60), 2, aa, tipLength=0.3)
    cam = px(scene.CAMERA_LINK_XYZ[0], scene.CAMERA_LINK_XYZ[1])
    cv2.fillPoly(plot, [np.array([cam, (cam[0] - 7, cam[1] + 11), (cam[0] + 7, cam[1] + 11)], np.int32)],
                 (200, 0, 200), aa)
    # returns
    for ai, ri in zip(a[ok], r[ok]):
        cv2.circle(plot, px(ri * math.cos(ai), ri * math.sin(ai)), 3, (170, 40, 0), -1, aa)

    img = np.full((top + ph + bottom, left + pw + right, 3), 255, np.uint8)
    img[top:top + ph, left:left + pw] = plot
    cv2.rectangle(img, (left - 1, top - 1), (left + pw, top + ph), (80, 80, 80), 1)
    grey = (70, 70, 70)
    for gx in np.arange(math.ceil(x_min), x_max + 1e-6, 1.0):
        cv2.putText(img, '%d' % gx, (left - 22, top + px(gx, 0)[1] + 5), font, 0.45, grey, 1, aa)
    for gy in np.arange(math.ceil(y_min), y_max + 1e-6, 1.0):
        cv2.putText(img, '%+d' % gy if gy else '0', (left + px(0, gy)[0] - 10, top + ph + 18), font, 0.45, grey, 1,
                    aa)
    cv2.putText(img, 'x (m)', (6, top - 8), font, 0.45, grey, 1, aa)
    cv2.putText(img, 'y (m), left is +', (left + px(0, 0)[0] + 45, top + ph + 36), font, 0.45, grey, 1, aa)

    title = '/footpath/scan, frame %d/%d (t=%.2f s), top-down in %s' % (
        frame_index + 1, n_frames, scan.header.stamp.to_sec(), scan.header.frame_id or '?')
    cv2.putText(img, title, (10, 24), font, 0.55, (0, 0, 0), 1, aa)
    sub = '%d beams of %.1f deg, %d with a return; x forward (up), y left; 1 m grid' % (
        len(r), math.degrees(scan.angle_increment), ok.sum())
    cv2.putText(img, sub, (10, 48), font, 0.45, (60, 60, 60), 1, aa)
    ly = top + ph + 62
    entries = [('dot', (170, 40, 0), 'scan return (blue rays: beams with a return)'),
               ('line', (90, 170, 250), 'beam with no return within range_max (%.0f m)' % far),
               ('line2', (0, 140, 0), 'true footpath edges y = +-%.2f m (grey: footpath, green: lawn)'
                % scene.PATH_HALF_WIDTH),
               ('rect', (0, 0, 210), 'true box: x %.1f..%.1f m, y %.1f..%.1f m' % (
                   scene.BOX_MIN[0], scene.BOX_MAX[0], scene.BOX_MIN[1], scene.BOX_MAX[1])),
               ('rect', (60, 60, 60), 'robot (base_link origin, arrow = forward)'),
               ('tri', (200, 0, 200), 'camera (x = %.1f m, %.1f m up); dashed: its field of view +-%.1f deg' % (
                   scene.CAMERA_LINK_XYZ[0], scene.CAMERA_LINK_XYZ[2], scene.HFOV_DEG / 2.0))]
    for kind, colour, text in entries:
        x0 = 20
        if kind == 'dot':
            cv2.circle(img, (x0 + 10, ly - 4), 3, colour, -1, aa)
        elif kind == 'rect':
            cv2.rectangle(img, (x0 + 3, ly - 10), (x0 + 17, ly + 2), colour, 2, aa)
        elif kind == 'tri':
            cv2.fillPoly(img, [np.array([(x0 + 10, ly - 11), (x0 + 3, ly), (x0 + 17, ly)], np.int32)], colour, aa)
        else:
            cv2.line(img, (x0, ly - 4), (x0 + 20, ly - 4), colour, 2, aa)
        cv2.putText(img, text, (x0 + 30, ly), font, 0.42, (0, 0, 0), 1, aa)
        ly += 17
    cv2.imwrite(path, img)


def image_to_bgr(msg):
    ch = {'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4, 'mono8': 1}[msg.encoding]
    a = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)[:, :msg.width * ch]
    a = a.reshape(msg.height, msg.width, ch)
    conv = {'rgb8': cv2.COLOR_RGB2BGR, 'rgba8': cv2.COLOR_RGBA2BGR, 'bgra8': cv2.COLOR_BGRA2BGR}
    return cv2.cvtColor(a, conv[msg.encoding]) if msg.encoding in conv else a.copy()


def main():
    args = parse_args()
    out_dir = os.path.abspath(args.output)
    os.makedirs(out_dir, exist_ok=True)
    expected = bag_stamps(args.bag) if args.bag else None
    n_expected = args.frames if args.frames is not None else len(expected)
    if expected is not None and args.frames is not None and args.frames != len(expected):
        print('note: --frames %d but the bag has %d images; expecting %d' % (args.frames, len(expected), args.frames))
        expected = None if args.frames > len(expected) else expected[:args.frames]

    rospy.init_node('perception_demo_report', disable_signals=False)
    col = Collector()
    col.subscribe()
    master = rosgraph.Master(rospy.get_name())

    # Ready: connected to every output of the chain and the manager listening to the camera.
    not_ready = wait_until_ready(col, master, args.ready_timeout)
    if not_ready:
        print('perception demo: FAILED: the chain did not come up within %.0f s: %s' % (args.ready_timeout, not_ready))
        return 1
    if args.ready_file:
        open(args.ready_file, 'w').close()
    deadline = time.time() + args.timeout

    # Collect until every expected frame has its scan, the timeout, or grace after the bag ended.
    bag_done_at = None
    reason = 'timed out after %.0f s' % args.timeout
    while not rospy.is_shutdown():
        now = time.time()
        scans = col.stamps(SCAN)
        if (expected is not None and set(expected) <= scans) or (expected is None and len(scans) >= n_expected):
            time.sleep(0.3)  # the frame's overlay / footpath cloud may trail its scan a little
            reason = 'complete'
            break
        if bag_done_at is None and args.bag_done_file and os.path.exists(args.bag_done_file):
            bag_done_at = now
        if bag_done_at is not None and now - bag_done_at > args.grace:
            reason = 'stopped %.0f s after the bag ended' % args.grace
            break
        if now > deadline:
            break
        time.sleep(0.02)
    if reason != 'complete' and rospy.is_shutdown():
        reason = 'interrupted'
    for s in col.subs:
        s.unregister()

    with col.lock:
        data = {t: dict(d) for t, d in col.data.items()}
        duplicates = dict(col.duplicates)
    lines, ok = report(args, data, duplicates, expected, n_expected, reason, out_dir)
    text = '\n'.join(lines) + '\n'
    sys.stdout.write(text)
    sys.stdout.flush()
    with open(os.path.join(out_dir, 'summary.txt'), 'w') as f:
        f.write(text)
    return 0 if ok else 1


def spans(numbers):
    """[1, 2, 3, 7] -> '1-3, 7'."""
    out = []
    for n in numbers:
        if out and n == out[-1][1] + 1:
            out[-1][1] = n
        else:
            out.append([n, n])
    return ', '.join('%d' % a if a == b else '%d-%d' % (a, b) for a, b in out)


def report(args, data, duplicates, expected, n_expected, reason, out_dir):
    L = []
    frames = sorted(expected) if expected is not None else sorted(data[IMAGE])
    images, masks, scans = data[IMAGE], data[MASK], data[SCAN]
    L.append('=== footpath_nav perception demo ===')
    L.append('bag: %s' % (os.path.abspath(args.bag) if args.bag else '(not given)'))
    L.append('frames: %d expected, %d images in, %d masks, %d overlays, %d obstacle clouds, %d footpath clouds, '
             '%d scans out' % (n_expected, len(images), len(masks), len(data[OVERLAY]), len(data[OBSTACLES]),
                               len(data[FOOTPATH]), len(scans)))

    def rates(topic):
        d = data[topic]
        if len(d) < 2:
            return '(%d message%s, no rate)' % (len(d), '' if len(d) == 1 else 's')
        return '%5.2f Hz by stamp, %5.2f Hz by wall-clock arrival' % (
            rate([s * 1e-9 for s in d]), rate([w for w, _ in d.values()]))
    L.append('rates: images %s' % rates(IMAGE))
    L.append('       scans  %s' % rates(SCAN))
    lat = [(scans[s][0] - images[s][0]) * 1e3 for s in scans if s in images]
    lat_mask = [(masks[s][0] - images[s][0]) * 1e3 for s in masks if s in images]
    if lat:
        L.append('latency image -> scan (wall clock): median %.1f ms, max %.1f ms (image -> mask: median %.1f ms, '
                 'max %.1f ms)' % (np.median(lat), np.max(lat), np.median(lat_mask) if lat_mask else float('nan'),
                                   np.max(lat_mask) if lat_mask else float('nan')))
    obst = [p['points'] for _, p in data[OBSTACLES].values()]
    foot = [p['points'] for _, p in data[FOOTPATH].values()]
    frac = [p['fraction'] * 100 for _, p in masks.values()]
    L.append('obstacle points per frame: %s' % stats(obst))
    L.append('footpath points per frame: %s' % stats(foot))
    L.append('footpath share of the mask: %s %%' % stats(frac, '%.1f'))

    # per-frame table
    L.append('')
    fmt = '%5s  %10s  %6s  %8s  %8s  %13s  %17s  %8s'
    L.append(fmt % ('frame', 'stamp (s)', 'mask %', 'obstacle', 'footpath', 'returns/beams', 'nearest return',
                    'latency'))
    for i, s in enumerate(frames):
        m, o, f, sc = masks.get(s), data[OBSTACLES].get(s), data[FOOTPATH].get(s), scans.get(s)
        cells = ['%d' % (i + 1), '%.3f' % (s * 1e-9), '%.1f' % (m[1]['fraction'] * 100) if m else '-',
                 '%d' % o[1]['points'] if o else '-', '%d' % f[1]['points'] if f else '-', '-', '-', '-']
        if sc:
            r, okb = returns_of(sc[1])
            a = beam_angles(sc[1])
            cells[5] = '%d/%d' % (okb.sum(), len(r))
            if okb.any():
                j = np.flatnonzero(okb)[np.argmin(r[okb])]
                cells[6] = '%.2f m @ %+.1f deg' % (r[j], math.degrees(a[j]))
            else:
                cells[6] = 'none'
            if s in images:
                cells[7] = '%.1f ms' % ((sc[0] - images[s][0]) * 1e3)
        L.append(fmt % tuple(cells))

    # the scan in the scene's terms (middle frame) and how the scans agree
    middle = None
    have = [s for s in frames if s in scans]
    if have:
        middle = have[len(have) // 2]
        scan = scans[middle][1]
        r, okb = returns_of(scan)
        a = beam_angles(scan)
        L.append('')
        L.append('scan (frame %d, frame_id %s): %d beams %.1f..%+.1f deg at %.2f deg, '
                 '%d with a return (range %.2f..%.1f m)'
                 % (frames.index(middle) + 1, scan.header.frame_id, len(r), math.degrees(a[0]), math.degrees(a[-1]),
                    math.degrees(scan.angle_increment), okb.sum(), scan.range_min, scan.range_max))
        if okb.any():
            j = np.flatnonzero(okb)[np.argmin(r[okb])]
            L.append('  nearest return %.2f m at %+.1f deg' % (r[j], math.degrees(a[j])))
        L.extend(sector_lines(scan))
        L.extend(ray_chart(scan))
        ref = np.where(okb, r, np.inf)
        worst, differing = 0.0, 0
        for s in have:
            rr, ok2 = returns_of(scans[s][1])
            other = np.where(ok2, rr, np.inf)
            with np.errstate(invalid='ignore'):
                same = (ref == other) | (np.abs(ref - other) < 1e-4)
            differing += int(not same.all())
            both = np.isfinite(ref) & np.isfinite(other)
            if both.any():
                worst = max(worst, float(np.max(np.abs(ref[both] - other[both]))))
        if differing == 0:
            L.append('  all %d scans are identical (the scene is static)' % len(have))
        else:
            L.append('  the %d scans agree to %.3f m on common beams (%d differ from this one: the mask edge moves a '
                     'pixel with the texture noise)' % (len(have), worst, differing))

    # pictures
    L.append('')
    files = []
    mid_any = middle if middle is not None else (frames[len(frames) // 2] if frames else None)
    pick = lambda d: d.get(mid_any) or (d[sorted(d)[len(d) // 2]] if d else None)  # noqa: E731
    ov = pick(data[OVERLAY])
    if ov:
        p = os.path.join(out_dir, 'overlay.png')
        cv2.imwrite(p, image_to_bgr(ov[1]))
        files.append((p, 'camera image with the footpath mask tinted cyan, t=%.2f s' % ov[1].header.stamp.to_sec()))
    mk = pick(masks)
    if mk:
        p = os.path.join(out_dir, 'mask.png')
        cv2.imwrite(p, image_to_bgr(mk[1]['msg']))
        files.append((p, 'footpath mask (white = footpath), t=%.2f s' % mk[1]['msg'].header.stamp.to_sec()))
    if middle is not None:
        p = os.path.join(out_dir, 'scan.png')
        draw_scan(scans[middle][1], p, frames.index(middle), len(frames))
        files.append((p, 'top-down scan in base_link with the true footpath edges and box'))
        p = os.path.join(out_dir, 'scan.csv')
        write_scan_csv(scans[middle][1], p)
        files.append((p, 'that scan, one beam a line'))

    # verdict
    ok = True
    problems = []
    for topic in [IMAGE] + OUTPUTS:
        miss = [i + 1 for i, s in enumerate(frames) if s not in data[topic]]
        if miss:
            ok = False
            problems.append('%s missing for %s' % (
                topic, 'every frame' if len(miss) == len(frames) else
                '%d of %d frames (%s)' % (len(miss), len(frames), spans(miss))))
    if expected is None and len(frames) < n_expected:
        ok = False
        problems.append('only %d of the %d expected images arrived' % (len(frames), n_expected))
    for topic, n in duplicates.items():
        if n:
            problems.append('%s: %d message(s) repeated a stamp' % (topic, n))
    if files:
        L.append('files:')
        for p, what in files + [(os.path.join(out_dir, 'summary.txt'), 'this text')]:
            L.append('  %s  (%s)' % (p, what))
    if ok:
        L.append('result: OK, all %d frames came out as mask, overlay, obstacle and footpath clouds and a scan (%s)'
                 % (len(frames), reason))
    else:
        L.append('result: FAILED: %s (%s)' % ('; '.join(problems), reason))
    if ok and problems:
        L.append('note: ' + '; '.join(problems))
    return L, ok


if __name__ == '__main__':
    sys.exit(main())
