"""The trial tools without ROS: the paper's tables from trial results, the result line, the
goal relative to the start, and the trajectory plot's colours on a made-up track."""
import math
import os

import cv2
import numpy as np
import pytest
from script_module import load_script

from conftest import ROOT
from footpath_nav.navigation_tools.goal import relative_goal
from footpath_nav.navigation_tools.tables import (cell, least_glass_gap, least_pedestrian_gap, mean_sd, reversing_time,
                                                  tables_markdown, write_csv)
from footpath_nav.navigation_tools.trial import result_line


def trial(world="outdoor_grass", mode="fused", peds=False, seed=0, **kw):
    r = dict(world=world, mode=mode, pedestrians=peds, seed=seed, success=True, goal_reached=True, duration=60.0,
             unsafe_time=0.0, collisions=0, assists=0, end="goal reached")
    r.update(kw)
    return r


def test_mean_sd_is_the_sample_sd():
    m, sd = mean_sd([1.0, 2.0, 3.0])
    assert m == 2.0 and sd == pytest.approx(1.0)
    assert mean_sd([5.0]) == (5.0, 0.0)


def test_cell_counts_errors_as_failures_and_leaves_them_out_of_averages():
    rs = [trial(duration=50.0), trial(success=False, duration=70.0, unsafe_time=4.0),
          dict(world="outdoor_grass", mode="fused", pedestrians=False, seed=2, error="no trial.json")]
    c = cell(rs)
    assert c["n"] == 3
    assert c["success"] == pytest.approx(100.0 / 3)
    assert c["duration"][0] == pytest.approx(60.0)
    assert c["unsafe_time"][0] == pytest.approx(2.0)


def test_tables_split_outdoor_and_indoor_rows_per_mode_and_pedestrians(tmp_path):
    rs = [trial(), trial(mode="lidar_only", success=False, unsafe_time=12.0),
          trial(world="indoor_glass", mode="lidar_only", peds=True, success=False, collisions=1),
          trial(world="indoor_glass", mode="fused", peds=True),
          trial(world="indoor_glass", mode="fused", peds=True, walkers="reactive", success=False)]
    md = tables_markdown(rs)
    outdoor, indoor = md.split("### Indoor")
    assert "| fused | no | 1 | 100.0 |" in outdoor and "| lidar_only | no | 1 | 0.0 |" in outdoor
    assert "12.0 ± 0.0" in outdoor
    assert "| lidar_only | yes | 1 | 0.0 |" in indoor and "| 1.0 ± 0.0 |" in indoor
    # scripted and reactive walkers are cells of their own
    assert "| fused | yes | 1 | 100.0 |" in indoor and "| fused | yes, reactive | 1 | 0.0 |" in indoor
    assert "collisions by cause" not in md
    rs[2]["collision_events"] = [dict(object="ped7", cause="walker_turned_into_standing_robot"),
                                 dict(object="wall_3"), dict(object="ped7", cause="robot_moving")]
    indoor = tables_markdown(rs).split("### Indoor")[1]
    assert ("Pedestrian collisions by cause: 1 by the robot moving, 1 by a walker turning into the robot "
            "standing clear of its way") in indoor
    write_csv(rs, str(tmp_path / "t.csv"))
    lines = (tmp_path / "t.csv").read_text().splitlines()
    assert lines[0].startswith("world,mode,pedestrians,walkers,seed,success") and len(lines) == 6


def test_least_glass_gap_from_the_track():
    # indoor_glass's door leaf stands at x = 18 from y = -1.35 to its free end at 0.15 (2 cm thick).
    # The robot (0.508 x 0.430 m) at (17.5, 0.5) facing +x: the end is 0.246 m ahead of its front
    # and 0.135 m right of its side, a gap of hypot(0.246, 0.135) - 0.01.
    track = [[0.0, 17.5, 0.5, 0.0, False, []]]
    assert least_glass_gap(dict(world="indoor_glass", track=track)) == pytest.approx(0.2706, abs=2e-3)
    track.append([0.1, 17.9, 0.55, 0.0, False, []])  # beside the end: 0.55 - 0.215 - 0.15 - 0.01
    assert least_glass_gap(dict(world="indoor_glass", track=track)) == pytest.approx(0.175, abs=2e-3)
    track.append([0.2, 17.8, 0.0, 0.0, False, []])  # its front through the leaf
    assert least_glass_gap(dict(world="indoor_glass", track=track)) == 0.0
    assert least_glass_gap(dict(world="outdoor_grass", track=track)) is None


def test_least_pedestrian_gap_from_the_track():
    # outdoor_grass has one pedestrian (radius 0.25 m). The robot (0.508 x 0.430 m) at the origin
    # facing +x; the pedestrian 1.0 m ahead, then 0.5 m to its left: gaps 1.0 - 0.254 - 0.25 and
    # 0.5 - 0.215 - 0.25; no pedestrians in the track (or in the world): None.
    track = [[0.0, 0.0, 0.0, 0.0, False, [[1.0, 0.0]]], [0.1, 0.0, 0.0, 0.0, False, [[0.0, 0.5]]]]
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=track)) == pytest.approx(0.035, abs=1e-3)
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=track[:1])) == pytest.approx(0.496, abs=1e-3)
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=[[0.0, 0.0, 0.0, 0.0, False, []]])) is None


def test_least_pedestrian_gap_counts_only_while_the_trial_runs():
    # A walker on the robot's start before the goal is given (t < start) or after the trial ended
    # (t > start + duration) is not a pass; without `start` (older trials) the whole track counts.
    track = [[0.0, 0.0, 0.0, 0.0, False, [[0.1, 0.0]]], [3.5, 0.0, 0.0, 0.0, False, [[1.0, 0.0]]],
             [9.0, 0.0, 0.0, 0.0, False, [[0.0, 0.3]]]]
    running = dict(world="outdoor_grass", track=track, start=3.2, duration=5.0)
    assert least_pedestrian_gap(running) == pytest.approx(1.0 - 0.254 - 0.25, abs=1e-3)
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=track)) < 0.0
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=track, duration=5.0)) < 0.0
    # A start without a duration (a trial cut short before its result) counts to the track's end.
    assert least_pedestrian_gap(dict(world="outdoor_grass", track=track, start=3.2)) == pytest.approx(
        0.3 - 0.215 - 0.25, abs=1e-3)


def test_reversing_time_counts_only_driving_against_the_heading():
    # 10 Hz: 0.3 s forward at 0.5 m/s facing +x, 0.2 s backwards at 0.1 m/s, 0.1 s turning on the
    # spot, 0.1 s facing -x driving towards -x (forwards), 0.1 s creeping back at 0.02 m/s (noise).
    poses = [(0, 0), (0.05, 0), (0.1, 0), (0.15, 0), (0.14, 0), (0.13, 0), (0.13, math.pi), (0.08, math.pi),
             (0.082, math.pi)]
    track = [[0.1 * k, x, 0.0, yaw, False, []] for k, (x, yaw) in enumerate(poses)]
    assert reversing_time(dict(track=track)) == pytest.approx(0.2)
    assert reversing_time(dict(track=track[:4])) == 0.0
    assert reversing_time(dict(track=[])) == 0.0


def test_result_line_says_success_and_the_numbers():
    line = result_line(trial(duration=72.94))
    assert "outdoor_grass fused pedestrians=no seed=0: SUCCESS in 72.9 s, unsafe 0.0 s, collisions 0" in line
    assert "ERROR" in result_line(dict(world="w", mode="fused", error="no trial.json"))


def load_trial_runner():
    return load_script("trial_runner")


def test_goal_is_given_relative_to_the_start_pose():
    # Start at (2, 1) facing +y; the goal 3 m ahead of it in the world is (2, 4): 3 m forward in odom.
    gx, gy = relative_goal(dict(goal=[2.0, 4.0], x=2.0, y=1.0, yaw=math.pi / 2))
    assert (gx, gy) == pytest.approx((3.0, 0.0))
    gx, gy = relative_goal(dict(goal=[1.0, 1.0], x=2.0, y=1.0, yaw=math.pi / 2))
    assert (gx, gy) == pytest.approx((0.0, 1.0))  # 1 m to the robot's left


def test_trajectory_plot_colours_the_off_footpath_part_red(tmp_path):
    from footpath_nav.navigation_tools.plot import OFF, ON, trajectory_plot
    track = [[0.1 * i, 0.2 * i, 0.0, 0.0, i >= 20, []] for i in range(40)]  # 8 m along x, off after 4 m
    r = trial(track=track, success=False, unsafe_time=2.0)
    path = trajectory_plot(r, str(tmp_path / "t.png"))
    img = cv2.imread(path)
    assert img.shape == (600, 800, 3)
    near = lambda col: np.all(np.abs(img.astype(int) - col) < 30, axis=2)  # noqa: E731
    assert near(ON).sum() > 50 and near(OFF).sum() > 50
    # The red part lies to the right (larger x) of the green part.
    assert np.nonzero(near(OFF))[1].mean() > np.nonzero(near(ON))[1].mean()


def test_evaluate_navigation_runs_scripted_and_reactive_walkers_as_cells_of_their_own(tmp_path, monkeypatch):
    """With pedestrians, each trial is run with the scripted walkers (the worst case) and with
    reactive ones, into folders of their own; without, once."""
    ev = load_script("evaluate_navigation")
    calls = []

    def fake_run_trial(world, mode, out, pedestrians=False, seed=0, time_limit=150.0, model=None, walkers="world",
                       **overrides):
        calls.append((os.path.basename(out), pedestrians, walkers))
        os.makedirs(out, exist_ok=True)
        return dict(world=world, mode=mode, pedestrians=pedestrians, walkers=walkers, seed=seed, error="fake")

    monkeypatch.setattr(ev, "run_trial", fake_run_trial)
    monkeypatch.setattr("sys.argv", ["evaluate_navigation", "--out", str(tmp_path), "--worlds", "indoor_glass",
                                     "--modes", "fused", "--trials", "1", "--no-plots"])
    assert ev.main() == 0
    assert calls == [("indoor_glass_fused_nopeds_seed0", False, "scripted"),
                     ("indoor_glass_fused_peds_seed0", True, "scripted"),
                     ("indoor_glass_fused_reactive_seed0", True, "reactive")]
    monkeypatch.setattr("sys.argv", ["evaluate_navigation", "--out", str(tmp_path), "--walkers", "polite"])
    with pytest.raises(SystemExit):
        ev.main()


def test_evaluate_navigation_runs_a_candidate_model_and_does_not_mix_results(tmp_path, monkeypatch):
    """--model: every trial segments with the given ONNX at its fixed input size; a kept result
    of the shipped model (or of another model) is run again, not counted for this one."""
    ev = load_script("evaluate_navigation")
    calls = []

    def fake_run_trial(world, mode, out, pedestrians=False, seed=0, time_limit=150.0, model=None, walkers="world",
                       **overrides):
        calls.append(model)
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, "trial.json"), "w") as f:
            f.write('{"world": "%s", "track": []}' % world)
        return dict(world=world, mode=mode, pedestrians=pedestrians, seed=seed, error="fake",
                    model=model[0] if model else "shipped")

    monkeypatch.setattr(ev, "run_trial", fake_run_trial)
    candidate = os.path.join(ROOT, "models", "test", "grey_vs_green.onnx")
    base = ["evaluate_navigation", "--out", str(tmp_path), "--worlds", "indoor_glass", "--modes", "fused",
            "--pedestrians", "no", "--trials", "1", "--no-plots"]
    monkeypatch.setattr("sys.argv", base)
    assert ev.main() == 0 and calls == [None]
    monkeypatch.setattr("sys.argv", base + ["--model", candidate])
    assert ev.main() == 0
    from footpath_nav.segmentation_tools.cvinfer import onnx_input_size
    assert calls[1] == (os.path.abspath(candidate),) + tuple(onnx_input_size(candidate))
    assert ev.main() == 0 and len(calls) == 2  # its own result is kept
    monkeypatch.setattr("sys.argv", base)
    assert ev.main() == 0 and calls[2] is None  # the shipped model's run again
    monkeypatch.setattr("sys.argv", base + ["--model", str(tmp_path / "missing.onnx")])
    with pytest.raises(SystemExit):
        ev.main()


def test_evaluate_navigation_runs_parameter_overrides_and_does_not_mix_results(tmp_path, monkeypatch):
    """--planner-params / --costmap-params: every trial gets the YAML files (navigation.launch loads
    them last); a kept result run without them (or with other files) is run again."""
    ev = load_script("evaluate_navigation")
    calls = []

    def fake_run_trial(world, mode, out, pedestrians=False, seed=0, time_limit=150.0, model=None, walkers="world",
                       planner_params=None, costmap_params=None):
        calls.append((planner_params, costmap_params))
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, "trial.json"), "w") as f:
            f.write('{"world": "%s", "track": []}' % world)
        return dict(world=world, mode=mode, pedestrians=pedestrians, seed=seed, error="fake",
                    planner_params=planner_params or "shipped", costmap_params=costmap_params or "shipped")

    monkeypatch.setattr(ev, "run_trial", fake_run_trial)
    mine = tmp_path / "mine.yaml"
    mine.write_text("TrajectoryPlannerROS:\n  walker_uncertainty: 0.0\n")
    base = ["evaluate_navigation", "--out", str(tmp_path / "eval"), "--worlds", "indoor_glass", "--modes", "fused",
            "--pedestrians", "no", "--trials", "1", "--no-plots"]
    monkeypatch.setattr("sys.argv", base)
    assert ev.main() == 0 and calls == [(None, None)]
    monkeypatch.setattr("sys.argv", base + ["--planner-params", str(mine)])
    assert ev.main() == 0 and calls[1] == (str(mine), None)
    assert ev.main() == 0 and len(calls) == 2  # its own result is kept
    monkeypatch.setattr("sys.argv", base + ["--costmap-params", str(mine)])
    assert ev.main() == 0 and calls[2] == (None, str(mine))
    monkeypatch.setattr("sys.argv", base + ["--planner-params", str(tmp_path / "missing.yaml")])
    with pytest.raises(SystemExit):
        ev.main()


def test_run_trial_passes_the_override_files_to_the_launch(tmp_path, monkeypatch):
    """run_trial gives roslaunch the files as planner_params:= / costmap_params:= (absolute paths) and
    records them in the result."""
    from footpath_nav.navigation_tools import trial as trial_module
    seen = {}

    class FakePopen:
        def __init__(self, cmd, **kw):
            seen["cmd"] = cmd
            self.pid = 0

        def wait(self, timeout=None):
            return 0

        def poll(self):
            return 0

    monkeypatch.setattr(trial_module.subprocess, "Popen", FakePopen)
    mine = tmp_path / "mine.yaml"
    mine.write_text("{}\n")
    r = trial_module.run_trial("indoor_glass", "fused", str(tmp_path / "t"), planner_params=str(mine))
    assert "planner_params:=" + str(mine) in seen["cmd"]
    assert not any(c.startswith("costmap_params:=") for c in seen["cmd"])
    assert r["planner_params"] == str(mine) and r["costmap_params"] == "shipped" and "error" in r
