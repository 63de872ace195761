#!/usr/bin/env bash
# Screenshots rviz (config/rviz/footpath_nav.rviz) on a replayed bag, headless, for the README.
#
#   make build testdata                                   # once: the package and the bag
#   bash scripts/rviz_screenshot.sh [OUTPUT_PNG]          # default docs/images/rviz_footpath_nav.png
#
# Installs what it needs beyond the package's own dependencies (rviz, xvfb, imagemagick, Mesa;
# idempotent: dpkg-query first, apt-get only for what is missing, sudo only when not root), sources
# install/setup.bash, starts a private roscore on a free port (11411 and up, never 11311), sets
# use_sim_time, launches perception.launch and navigation.launch mode:=ss_only, starts
# rviz.launch under Xvfb and waits until rviz has subscribed to its topics, then replays the bag
# once with --clock (slowed down) and sends a goal a few metres ahead on /move_base_simple/goal
# (the bag's robot does not move; the planner's cmd_vel goes nowhere). When every display's topic
# has carried data and the bag is over (the clock then stands still and rviz keeps the last of
# everything), it grabs the screen with ImageMagick's `import -window root`, checks that it is not
# blank and writes a palette PNG. Everything it started is stopped on exit (trap).
# Not looped on purpose: each jump back of a looped --clock clears rviz's displays and every tf
# buffer, and the costmap and planner stop publishing after one (they time it with ros::Time).
# Environment:
#   BAG               bag to replay (default rosbags/footpath_scene.bag, from `make testdata`)
#   SHOT_TIMEOUT      s to wait for rviz and for data (default 90)
#   SHOT_SETTLE       s rviz draws after the end of the bag, before the shot (default 3)
#   SHOT_RATE         rosbag play rate (default 0.5: the chain keeps up on 2 cores)
#   SHOT_GOAL         "x y" of the goal in odom, metres (default "4 0"); "none" sends no goal
#   SHOT_LOG_DIR      logs (default output/rviz_screenshot/logs)
#   SHOT_SKIP_INSTALL 1: do not check or install system packages
#   SHOT_HOLD         s to keep everything running after the shot, to look around (default 0)
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/.." && pwd)"
OUT="$(realpath -m "${1:-$ROOT/docs/images/rviz_footpath_nav.png}")"
BAG="$(realpath -m "${BAG:-$ROOT/rosbags/footpath_scene.bag}")"
TIMEOUT="${SHOT_TIMEOUT:-90}"
SETTLE="${SHOT_SETTLE:-3}"
RATE="${SHOT_RATE:-0.5}"
GOAL="${SHOT_GOAL:-4 0}"
LOGDIR="$(realpath -m "${SHOT_LOG_DIR:-$ROOT/output/rviz_screenshot/logs}")"
CONFIG="$ROOT/config/rviz/footpath_nav.rviz"
WIDTH=1280 HEIGHT=800   # the Xvfb screen; the .rviz file places its window at 0,0 with this size

# ROS 1 here is Debian's: a pyenv python3 earlier in PATH would break its tools.
export PATH="/usr/bin:$PATH"
export PYTHONDONTWRITEBYTECODE=1
export PYTHONUNBUFFERED=1
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1

say() { echo "rviz_screenshot: $*"; }
die() { echo "rviz_screenshot: ERROR: $*" >&2; exit 1; }

# ---- system packages (idempotent) ----
PACKAGES=(rviz xvfb xauth imagemagick libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core)
if [[ "${SHOT_SKIP_INSTALL:-0}" != 1 ]]; then
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    say "system packages present (${PACKAGES[*]})"
  else
    say "installing ${missing[*]}"
    SUDO=""
    if [[ $(id -u) -ne 0 ]]; then
      command -v sudo >/dev/null || die "not root and no sudo: install ${missing[*]} by hand"
      SUDO="sudo"
    fi
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -q || die "apt-get update failed"
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" || die "apt-get install ${missing[*]} failed"
  fi
fi
for c in xvfb-run Xvfb import convert; do
  command -v "$c" >/dev/null || die "$c not found (packages: ${PACKAGES[*]})"
done

# ---- the package and the bag ----
[[ -f "$ROOT/install/setup.bash" ]] || die "no $ROOT/install/setup.bash: build first (make build)"
set +u; source "$ROOT/install/setup.bash"; set -u
rospack find footpath_nav >/dev/null 2>&1 || die "package footpath_nav not found after sourcing install/setup.bash"
rospack find rviz >/dev/null 2>&1 || die "ROS package rviz not found (apt package rviz)"
[[ -f "$BAG" ]] || die "no bag at $BAG (make testdata writes rosbags/footpath_scene.bag)"
[[ -f "$CONFIG" && -f "$ROOT/launch/rviz.launch" ]] || die "no $CONFIG or $ROOT/launch/rviz.launch"

mkdir -p "$(dirname "$OUT")"
rm -rf "$LOGDIR"
mkdir -p "$LOGDIR"
export ROS_LOG_DIR="$LOGDIR"
RUNDIR="$(mktemp -d "${TMPDIR:-/tmp}/rviz_screenshot.XXXXXX")"
export ROS_HOME="$RUNDIR/ros_home"   # rviz keeps its "recent configs" file here, not in ~/.ros

# Each background job runs detached by setsid so its whole group can be signalled;
# roslaunch puts nodes in their own groups, so descendants are also stopped by pid.
declare -A PGID=()
start_bg() {  # name logfile cmd...
  local name=$1 log=$2; shift 2
  setsid "$@" >"$log" 2>&1 &
  PGID[$name]=$!
}
alive() { kill -0 "$1" 2>/dev/null; }
descendants() {
  local kids
  kids=$(ps -e -o pid=,ppid= | awk -v p="$1" '$2 == p {print $1}')
  for k in $kids; do echo "$k"; descendants "$k"; done
}
stop() {  # name signal wait_s
  local name=$1 sig=$2 wait_s=$3 pid=${PGID[$1]:-}
  [[ -n "$pid" ]] || return 0
  local tree
  tree="$pid $(descendants "$pid" | tr '\n' ' ')"
  local end=$((SECONDS + wait_s)) p left
  if alive "$pid"; then
    kill -s "$sig" -- "-$pid" 2>/dev/null || true
    while alive "$pid" && ((SECONDS < end)); do sleep 0.1; done
  fi
  while ((SECONDS < end)); do  # let the rest finish (Xvfb removes its lock file as it exits)
    left=0
    for p in $tree; do alive "$p" && left=1; done
    ((left)) || break
    sleep 0.1
  done
  for p in $tree; do
    if alive "$p"; then kill -KILL -- "-$p" 2>/dev/null || kill -KILL "$p" 2>/dev/null || true; fi
  done
  wait "$pid" 2>/dev/null || true
  unset "PGID[$name]"
}
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  stop watcher INT 3
  stop goal INT 3
  stop rviz TERM 5
  stop rosbag INT 3
  stop navigation INT 10
  stop perception INT 10
  stop roscore INT 10
  # An Xvfb that had to be killed leaves its lock and socket; remove ours if its owner is gone.
  if [[ -n "${DISP:-}" && -f /tmp/.X$DISP-lock ]] && ! alive "$(tr -dc 0-9 </tmp/.X$DISP-lock)"; then
    rm -f "/tmp/.X$DISP-lock" "/tmp/.X11-unix/X$DISP"
  fi
  rm -rf "${RUNDIR:?}"
  ((rc == 0)) || echo "rviz_screenshot: failed (exit $rc); logs in $LOGDIR" >&2
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "rviz_screenshot: interrupted" >&2; exit 130' INT
trap 'echo "rviz_screenshot: terminated" >&2; exit 143' TERM

# ---- a private master and a private X display ----
port_free() { /usr/bin/python3 -c 'import socket,sys
s=socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
try: s.bind(("127.0.0.1", int(sys.argv[1])))
except OSError: sys.exit(1)' "$1"; }
PORT=""
for _ in $(seq 50); do
  p=$((11411 + RANDOM % 20000))
  if ((p != 11999)) && port_free "$p"; then PORT=$p; break; fi
done
[[ -n "$PORT" ]] || die "no free port found for roscore"
export ROS_MASTER_URI="http://localhost:$PORT"
export ROS_IP=127.0.0.1
unset ROS_HOSTNAME
DISP=""
for _ in $(seq 50); do
  n=$((100 + RANDOM % 400))
  if [[ ! -e /tmp/.X$n-lock && ! -e /tmp/.X11-unix/X$n ]]; then DISP=$n; break; fi
done
[[ -n "$DISP" ]] || die "no free X display number found"

wait_until() {  # timeout_s description command...
  local timeout=$1 what=$2; shift 2
  local end=$((SECONDS + timeout))
  until "$@"; do
    ((SECONDS < end)) || die "timed out after ${timeout}s waiting for $what"
    sleep 0.3
  done
}
need_alive() {  # name logfile
  if ! alive "${PGID[$1]}"; then
    echo "rviz_screenshot: $1 exited early; last lines of $2:" >&2
    tail -n 30 "$2" >&2 || true
    exit 1
  fi
}

T0=$SECONDS
say "bag $BAG, roscore at $ROS_MASTER_URI, X display :$DISP, logs in $LOGDIR"
start_bg roscore "$LOGDIR/roscore.log" roscore -p "$PORT"
master_up() { need_alive roscore "$LOGDIR/roscore.log"; rosparam get /run_id >/dev/null 2>&1; }
wait_until 30 "roscore on port $PORT" master_up
rosparam set /use_sim_time true

# The procedural bag's scene is made for the hand-built stand-in model (models/test).
start_bg perception "$LOGDIR/perception_launch.log" roslaunch --wait footpath_nav perception.launch \
  model:="$(rospack find footpath_nav)/models/test/grey_vs_green.onnx" input_width:=320 input_height:=256
start_bg navigation "$LOGDIR/navigation_launch.log" roslaunch --wait footpath_nav navigation.launch mode:=ss_only
nodelets_loaded() {  # manager count
  need_alive perception "$LOGDIR/perception_launch.log"
  need_alive navigation "$LOGDIR/navigation_launch.log"
  [[ $(rosservice call "$1/list" 2>/dev/null | grep -c '^ *- ') -ge $2 ]]
}
wait_until 60 "the perception nodelets" nodelets_loaded /perception_manager 3
wait_until 60 "the costmap and planner nodelets" nodelets_loaded /navigation_manager 2
say "nodelets loaded"

# rviz under Xvfb, through rviz.launch (this tree's, so a rebuild is not needed after editing it or
# the config). The glsl120 link error in its log is harmless (Mesa).
XAUTH="$RUNDIR/Xauthority"
start_bg rviz "$LOGDIR/rviz.log" env LIBGL_ALWAYS_SOFTWARE=1 \
  xvfb-run -n "$DISP" -f "$XAUTH" -s "-screen 0 ${WIDTH}x${HEIGHT}x24 -nolisten tcp" \
  roslaunch --wait "$ROOT/launch/rviz.launch" config:="$CONFIG"

# The watcher (python, below) waits until rviz has subscribed to its topics, subscribes to them
# itself and says so (ready file); we then play the bag once. It waits for data on every topic and
# for the end of the bag, lets rviz draw for SETTLE s and grabs the screen. Once the bag is over
# the clock stands still, so every display keeps its last message: the shot does not depend on
# timing.
TOPICS=(/costmap/costmap /costmap/footprint /footpath/scan /footpath/obstacle_points /footpath/overlay)
[[ "$GOAL" != none ]] && TOPICS+=(/planner/plan /planner/local_plan /move_base_simple/goal)
TMP_PNG="$RUNDIR/shot.png"
need_alive rviz "$LOGDIR/rviz.log"
say "waiting (up to ${TIMEOUT}s) for rviz to subscribe to: ${TOPICS[*]}"
cat >"$RUNDIR/watcher.py" <<'EOF'
import os, subprocess, sys, time
import rosbag, rosgraph, rospy

bag_path, timeout, settle, rviz_pid, shot, ready = sys.argv[1:7]
timeout, settle, rviz_pid = float(timeout), float(settle), int(rviz_pid)
topics = sys.argv[7:]
with rosbag.Bag(bag_path) as b:
    t_end = b.get_end_time() - 0.01  # the clock stops at the last message
deadline = time.time() + timeout

def fail(msg):
    print("ERROR: " + msg, flush=True)
    sys.exit(1)

def check_rviz():
    try:
        os.kill(rviz_pid, 0)
    except OSError:
        fail("rviz exited (see rviz.log)")

master = rosgraph.Master("/rviz_screenshot_watcher")
missing = topics
while missing:
    check_rviz()
    try:
        subs = dict(master.getSystemState()[1])
        missing = [t for t in topics if "/rviz" not in subs.get(t, [])]
    except Exception:
        pass
    if missing and time.time() > deadline:
        fail("rviz did not subscribe to %s within %g s" % (" ".join(missing), timeout))
    time.sleep(0.5)
print("rviz is subscribed to every topic", flush=True)

rospy.init_node("rviz_screenshot_watcher", anonymous=True, disable_signals=True)
got = set()
subs = [rospy.Subscriber(t, rospy.AnyMsg, lambda m, t=t: got.add(t), queue_size=1) for t in topics]
time.sleep(1.0)  # let the subscriptions connect before the bag starts
open(ready, "w").close()
deadline = time.time() + timeout
while len(got) < len(topics) or rospy.get_rostime().to_sec() < t_end:
    check_rviz()
    if time.time() > deadline:
        fail("after %g s: %s" % (timeout, "no data on " + " ".join(t for t in topics if t not in got)
             if len(got) < len(topics) else "the bag did not reach its end (sim time %.2f < %.2f)"
             % (rospy.get_rostime().to_sec(), t_end)))
    time.sleep(0.05)
print("data on every topic, the bag is over (sim time %.2f); drawing for %g s"
      % (rospy.get_rostime().to_sec(), settle), flush=True)
time.sleep(settle)
check_rviz()
sys.exit(subprocess.call(["import", "-window", "root", shot]) and 2)
EOF
start_bg watcher "$LOGDIR/watcher.log" env DISPLAY=":$DISP" XAUTHORITY="$XAUTH" /usr/bin/python3 "$RUNDIR/watcher.py" \
  "$BAG" "$TIMEOUT" "$SETTLE" "${PGID[rviz]}" "$TMP_PNG" "$RUNDIR/ready" "${TOPICS[@]}"
watcher_ready() {
  [[ -f "$RUNDIR/ready" ]] && return 0
  if ! alive "${PGID[watcher]}"; then
    sed 's/^/rviz_screenshot: /' "$LOGDIR/watcher.log" >&2
    die "rviz did not come up; last lines of $LOGDIR/rviz.log:
$(grep -v glsl "$LOGDIR/rviz.log" | tail -n 15)"
  fi
  return 1
}
wait_until "$((TIMEOUT + 10))" "rviz to subscribe to its topics" watcher_ready
say "rviz is up; playing the bag once at rate $RATE"
start_bg rosbag "$LOGDIR/rosbag_play.log" rosbag play --clock -q -d 1 -r "$RATE" "$BAG"
if [[ "$GOAL" != none ]]; then
  read -r GX GY <<<"$GOAL"
  # Re-sent at 2 Hz (sim time) so the planner plans again at once; stamp 0: the latest transform.
  start_bg goal "$LOGDIR/goal.log" rostopic pub -r 2 /move_base_simple/goal geometry_msgs/PoseStamped \
    "{header: {frame_id: odom}, pose: {position: {x: $GX, y: $GY, z: 0.0}, orientation: {w: 1.0}}}"
fi
watcher_rc=0
wait "${PGID[watcher]}" || watcher_rc=$?
unset "PGID[watcher]"
sed 's/^/rviz_screenshot: /' "$LOGDIR/watcher.log"
((watcher_rc == 0)) || die "no screenshot (watcher exit $watcher_rc; logs: rviz.log, *_launch.log, rosbag_play.log)"

[[ -s "$TMP_PNG" ]] || die "import -window root wrote nothing on :$DISP"
# A blank or uniform screen means rviz did not render (GL, or the window did not come up).
sd=$(convert "$TMP_PNG" -colorspace Gray -format '%[fx:standard_deviation]' info:)
awk -v s="$sd" 'BEGIN { exit !(s > 0.02) }' || die "the screenshot is blank (grey std $sd); see $LOGDIR/rviz.log"
# Truecolour PNG (a palette one shifts the costmap's greys): ~250 KB, mostly the noisy camera image
convert "$TMP_PNG" -strip -define png:compression-level=9 PNG24:"$OUT" || die "could not write $OUT"
say "wrote $OUT ($(du -k "$OUT" | cut -f1) KB, ${WIDTH}x${HEIGHT}) in $((SECONDS - T0)) s"
if [[ "${SHOT_HOLD:-0}" != 0 ]]; then
  say "holding for ${SHOT_HOLD} s: export ROS_MASTER_URI=$ROS_MASTER_URI DISPLAY=:$DISP XAUTHORITY=$XAUTH"
  sleep "$SHOT_HOLD"
fi
