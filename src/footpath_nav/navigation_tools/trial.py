"""One closed-loop trial: launch/trial.launch on a fresh ROS master (its own port, so trials never
see each other's topics), guarded by a wall-clock limit; the result is OUT/trial.json, written by
scripts/trial_runner from the simulator's ground truth."""
import json
import os
import signal
import socket
import subprocess
import time

MODES = ("lidar_only", "ss_only", "fused")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def result_line(r):
    """The one-line summary a user reads."""
    if r.get("error"):
        return "%s %s: ERROR %s" % (r.get("world"), r.get("mode"), r["error"])
    return ("%s %s pedestrians=%s seed=%s: %s in %.1f s, unsafe %.1f s, collisions %d, assists %d (%s)"
            % (r["world"], r["mode"], ("reactive" if r.get("walkers") == "reactive" else "yes") if r["pedestrians"]
               else "no", r["seed"],
               "SUCCESS" if r["success"] else "FAILURE", r["duration"] or 0.0, r["unsafe_time"] or 0.0,
               r["collisions"] or 0, r["assists"] or 0, r["end"]))


def run_trial(world, mode, out, pedestrians=False, seed=0, time_limit=150.0, randomize=None, wall_limit=None,
              model=None, record=False, walkers="world", planner_params=None, costmap_params=None):
    """Runs one trial into folder out and returns its result dict (trial.json plus the settings).
    randomize defaults to seed != 0 (seed 0 is the scenario as written). model: (onnx path,
    width, height) instead of the shipped model of the world's kind. record: also write
    out/trial.bag (costmap, walkers, plans, cmd_vel, odom, scan) to look into a failure. walkers:
    world, scripted (blind to the robot) or reactive (social force; sim/social_force.py).
    planner_params / costmap_params: YAML files of parameter overrides (navigation.launch's args)."""
    os.makedirs(out, exist_ok=True)
    if randomize is None:
        randomize = seed != 0
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROS_HOSTNAME="localhost")
    env.pop("ROS_IP", None)
    cmd = ["roslaunch", "-p", str(port), "footpath_nav", "trial.launch", "world:=" + world, "mode:=" + mode,
           "pedestrians:=" + str(bool(pedestrians)).lower(), "seed:=%d" % seed,
           "randomize:=" + str(bool(randomize)).lower(), "out:=" + os.path.abspath(out),
           "time_limit:=%g" % time_limit, "record:=" + str(bool(record)).lower(), "walkers:=" + walkers]
    if model:
        cmd += ["model:=" + os.path.abspath(model[0]), "input_width:=%d" % model[1], "input_height:=%d" % model[2]]
    overrides = {"planner_params": planner_params, "costmap_params": costmap_params}
    for arg, path in overrides.items():
        if path:
            cmd.append("%s:=%s" % (arg, os.path.abspath(path)))
    for f in ("trial.json", "camera_strip.png", "sim_log.json", "trial.bag"):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))
    wall_limit = wall_limit or (time_limit * 3 + 180)  # sim time may run slower than wall time
    t0 = time.time()
    with open(os.path.join(out, "launch.log"), "w") as log:
        p = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            p.wait(timeout=wall_limit)
        except subprocess.TimeoutExpired:
            pass
        finally:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
    r = dict(world=world, mode=mode, pedestrians=bool(pedestrians), walkers=walkers, seed=seed,
             randomize=bool(randomize), model=model[0] if model else "shipped", wall_s=round(time.time() - t0, 1),
             **{k: os.path.abspath(v) if v else "shipped" for k, v in overrides.items()})
    path = os.path.join(out, "trial.json")
    if not os.path.exists(path):
        r["error"] = "no trial.json after %.0f s (see %s)" % (r["wall_s"], os.path.join(out, "launch.log"))
        return r
    with open(path) as f:
        r.update(json.load(f))
    r["world"] = world
    return r
