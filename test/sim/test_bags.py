"""scripts/make_sim_bags: a bag written from the simulator core has the node's topics, frames,
sizes and consistent sim-time stamps (a short one is generated here; rosbags/sim_*.bag, when
present, are checked too)."""
import glob
import json
import os

import numpy as np
import pytest
from script_module import load_script

rosbag = pytest.importorskip("rosbag")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
W, H = 424, 240


def _load_script():
    return load_script("make_sim_bags")


@pytest.fixture(scope="module")
def short_bag(tmp_path_factory):
    mod = _load_script()
    spec = dict(mod.BAGS["outdoor_grass"], seconds=1.0)
    path = str(tmp_path_factory.mktemp("bags") / "sim_outdoor_grass.bag")
    mod.record(spec, path, seed=0, cloud_rate=2.0, lidar_rate=5.0)
    return path, spec


def check_bag(path, seconds, cloud_rate, lidar_rate, max_mb=12.0):
    assert os.path.getsize(path) < max_mb * 1e6
    b = rosbag.Bag(path)
    info = b.get_type_and_topic_info()
    topics = {t: (v.msg_type, v.message_count) for t, v in info.topics.items()}
    n_cam = int(round(seconds * 10)) + 1
    expect = {
        "/clock": ("rosgraph_msgs/Clock", int(round(seconds * 100)) + 2),
        "/tf": ("tf2_msgs/TFMessage", int(round(seconds * 50)) + 1),
        "/tf_static": ("tf2_msgs/TFMessage", 1),
        "/odom": ("nav_msgs/Odometry", int(round(seconds * 50)) + 1),
        "/cmd_vel": ("geometry_msgs/Twist", n_cam),
        "/camera/color/image_raw": ("sensor_msgs/Image", n_cam),
        "/camera/color/camera_info": ("sensor_msgs/CameraInfo", n_cam),
        "/camera/aligned_depth_to_color/image_raw": ("sensor_msgs/Image", n_cam),
        "/camera/aligned_depth_to_color/camera_info": ("sensor_msgs/CameraInfo", n_cam),
        "/camera/depth_registered/points": ("sensor_msgs/PointCloud2", int(seconds * cloud_rate + 1e-9) + 1),
        "/velodyne_points": ("sensor_msgs/PointCloud2", int(seconds * lidar_rate + 1e-9) + 1),
        "/footpath_sim/ground_truth": ("std_msgs/String", n_cam),
        "/footpath_sim/ground_truth_odom": ("nav_msgs/Odometry", n_cam),
        "/footpath_sim/ground_truth_mask": ("sensor_msgs/Image", n_cam),
    }
    assert topics == expect
    clock = []
    static = None
    frames = set()
    last = {}
    for topic, msg, t in b.read_messages():
        if topic in last:  # per topic, bag time never goes back
            assert t >= last[topic]
        last[topic] = t
        if topic == "/clock":
            clock.append(msg.clock)
            assert msg.clock == t
            continue
        if topic == "/tf_static":
            static = {(x.header.frame_id, x.child_frame_id) for x in msg.transforms}
            continue
        if topic == "/tf":
            for x in msg.transforms:
                assert x.header.stamp == t
                frames.add((x.header.frame_id, x.child_frame_id))
            continue
        if topic == "/cmd_vel":
            continue
        if topic == "/footpath_sim/ground_truth":
            gt = json.loads(msg.data)
            assert abs(gt["t"] - t.to_sec()) < 1e-6 and len(gt["corners"]) == 4
            continue
        assert msg.header.stamp == t, topic  # every stamp is sim time, the bag time too
        if topic.startswith("/camera/"):
            assert msg.header.frame_id == "camera_color_optical_frame"
        if topic == "/camera/color/image_raw":
            assert (msg.width, msg.height, msg.encoding, msg.step, len(msg.data)) == (W, H, "rgb8", 3 * W, 3 * W * H)
        elif topic == "/footpath_sim/ground_truth_mask":
            assert (msg.width, msg.height, msg.encoding, len(msg.data)) == (W, H, "mono8", W * H)
            m = np.frombuffer(msg.data, np.uint8)
            assert set(np.unique(m)) <= {0, 255} and 0.05 < (m == 255).mean() < 0.95  # the path ahead
        elif topic == "/camera/aligned_depth_to_color/image_raw":
            assert (msg.width, msg.height, msg.encoding, len(msg.data)) == (W, H, "16UC1", 2 * W * H)
            mm = np.frombuffer(msg.data, np.uint16)
            assert 0.3 < (mm > 0).mean() < 1.0 and mm.max() <= 10000
        elif topic.endswith("camera_info"):
            assert (msg.width, msg.height) == (W, H) and msg.K[0] > 0 and msg.K[2] == pytest.approx(W / 2 - 0.5)
        elif topic == "/camera/depth_registered/points":
            assert (msg.width, msg.height, msg.point_step, len(msg.data)) == (W, H, 32, 32 * W * H)
            assert [f.name for f in msg.fields] == ["x", "y", "z", "rgb"] and not msg.is_dense
            z = np.frombuffer(msg.data, np.float32).reshape(H, W, 8)[..., 2]
            assert 0.3 < np.isfinite(z).mean() < 1.0 and np.nanmax(z) <= 10.0
        elif topic == "/velodyne_points":
            assert msg.header.frame_id == "velodyne" and msg.height == 1 and msg.width > 20000
            assert [f.name for f in msg.fields] == ["x", "y", "z", "intensity", "ring"]
            ring = np.frombuffer(msg.data, np.uint8).reshape(-1, 32)[:, 16:18].copy().view(np.uint16).ravel()
            assert ring.min() == 0 and ring.max() == 31
        elif topic == "/odom":
            assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_link")
        elif topic == "/footpath_sim/ground_truth_odom":
            assert (msg.header.frame_id, msg.child_frame_id) == ("world", "base_link")
    b.close()
    assert static == {("base_link", "camera_link"), ("camera_link", "camera_color_optical_frame"),
                      ("base_link", "velodyne")}
    assert frames == {("odom", "base_link")}
    d = np.diff([c.to_nsec() for c in clock])
    assert (d[1:] == 10_000_000).all()  # 100 Hz in sim time (the first is the start stamp again)


def test_generated_bag_topics_counts_frames_stamps(short_bag):
    path, spec = short_bag
    check_bag(path, spec["seconds"], cloud_rate=2.0, lidar_rate=5.0)


def test_bag_is_deterministic(short_bag, tmp_path):
    path, spec = short_bag
    mod = _load_script()
    p2 = str(tmp_path / "again.bag")
    mod.record(dict(spec, seconds=0.3), p2, seed=0, cloud_rate=2.0, lidar_rate=5.0)
    p3 = str(tmp_path / "again2.bag")
    mod.record(dict(spec, seconds=0.3), p3, seed=0, cloud_rate=2.0, lidar_rate=5.0)
    assert open(p2, "rb").read() == open(p3, "rb").read()


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(ROOT, "rosbags", "sim_*.bag"))))
def test_committed_bags(path):
    mod = _load_script()
    name = os.path.basename(path)[4:-4]
    cloud_rate = mod.BAGS[name].get("cloud_rate", 1.0)
    # lz4 chunks: ~1.4 MB a registered cloud, ~6 MB a second the rest (images, depth, Velodyne)
    seconds = mod.BAGS[name]["seconds"]
    check_bag(path, seconds, cloud_rate=cloud_rate, lidar_rate=2.0, max_mb=seconds * (6.0 + 1.4 * cloud_rate))
