"""extract_frames on a small bag: by time, by distance, near-duplicates skipped, encodings."""

import os

import cv2
import numpy as np
import pytest

from footpath_nav.segmentation_tools import extract_frames as X

rosbag = pytest.importorskip("rosbag")
rospy = pytest.importorskip("rospy")
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import CompressedImage, Image  # noqa: E402


def frame(i, w=64, h=48):
    """Frames 0-9: the robot stands still (the same picture); 10-29: it drives (a moving bar)."""
    img = np.full((h, w, 3), 20, np.uint8)
    x = 0 if i < 10 else (3 * (i - 10)) % w
    img[:, x:x + 6] = (250, 40, 40)
    return img


def image_msg(rgb, stamp, encoding="rgb8"):
    m = Image()
    m.header.stamp = stamp
    m.header.frame_id = "camera_color_optical_frame"
    m.height, m.width = rgb.shape[:2]
    m.encoding = encoding
    data = rgb if encoding == "rgb8" else cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
    m.step = m.width * 3 + 4                          # padded rows, as some drivers send
    m.data = np.pad(data.reshape(m.height, -1), ((0, 0), (0, 4))).tobytes()
    return m


@pytest.fixture(scope="module")
def bag_path(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("bag") / "drive.bag")
    with rosbag.Bag(path, "w") as bag:
        for i in range(30):                           # 10 Hz camera, 3 s
            t = rospy.Time(100 + 0.1 * i)
            bag.write("/camera/color/image_raw", image_msg(frame(i), t, "bgr8" if i % 2 else "rgb8"), t)
            c = CompressedImage()
            c.header.stamp, c.format = t, "jpeg"
            c.data = cv2.imencode(".jpg", cv2.cvtColor(frame(i), cv2.COLOR_RGB2BGR))[1].tobytes()
            bag.write("/camera/color/image_raw/compressed", c, t)
            o = Odometry()
            o.header.stamp = t
            o.pose.pose.position.x = 0.0 if i < 10 else 0.1 * (i - 10)   # 0.1 m per frame once moving
            bag.write("/odom", o, t)
    return path


def kept(out):
    return sorted(os.listdir(os.path.join(out, "images")))


def test_every_second_skips_the_standing_frames(bag_path, tmp_path):
    out = str(tmp_path / "t")
    assert X.main([bag_path, "--out", out, "--every", "0.5"]) == 0
    # due from 0.5 s on, but the standing picture (up to 1.0 s) is skipped: the next kept frame is
    # the first that moved (1.1 s), then one every 0.5 s after it
    stamps = [float(line.split(",")[1]) for line in open(os.path.join(out, "frames.csv")).read().split()[1:]]
    assert np.allclose(stamps, [100.0, 101.1, 101.6, 102.1, 102.6])
    img = cv2.imread(os.path.join(out, "images", kept(out)[1]))
    assert img.shape == (48, 64, 3) and tuple(img[0, 30]) == (20, 20, 20)
    # with --min-change 0 every due frame is kept
    out0 = str(tmp_path / "t0")
    assert X.main([bag_path, "--out", out0, "--every", "0.5", "--min-change", "0"]) == 0
    assert len(kept(out0)) == 6


def test_by_distance(bag_path, tmp_path):
    out = str(tmp_path / "d")
    assert X.main([bag_path, "--out", out, "--distance", "0.5", "--odom-topic", "/odom"]) == 0
    # standing: one frame; then one per 0.5 m of travel (frames 15, 20, 25)
    assert len(kept(out)) == 4


def test_compressed_and_colours(bag_path, tmp_path):
    out = str(tmp_path / "c")
    assert X.main([bag_path, "--topic", "/camera/color/image_raw/compressed", "--out", out, "--every", "1"]) == 0
    img = cv2.imread(os.path.join(out, "images", kept(out)[0]))
    assert img[20, 2][2] > 200 and img[20, 2][0] < 80          # the red bar is red (BGR on disk)


def test_bad_topic_and_encoding(bag_path, tmp_path, capsys):
    assert X.main([bag_path, "--topic", "/nope", "--out", str(tmp_path / "n")]) == 2
    assert "has no topic /nope" in capsys.readouterr().err
    m = image_msg(frame(0), rospy.Time(1))
    m.encoding = "32FC1"
    with pytest.raises(X.FrameError, match="32FC1"):
        X.image_to_bgr(m)
    m = image_msg(frame(0), rospy.Time(1))
    m.data = m.data[:100]
    with pytest.raises(X.FrameError, match="too short"):
        X.image_to_bgr(m)
