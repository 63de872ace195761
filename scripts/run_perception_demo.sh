#!/usr/bin/env bash
# Replays a RealSense bag through the footpath_nav perception chain, headless, and reports.
#
#   source install/setup.bash
#   bash scripts/run_perception_demo.sh [BAG] [OUTDIR]
#
# Starts a private roscore on a free port (never touches another master), sets use_sim_time,
# launches perception.launch (its own nodelet manager), waits for the three nodelets, starts the
# report node (scripts/perception_demo_report.py), waits until it is subscribed, then plays the
# bag at real rate with --clock. Exits with the report's status; everything it started is stopped
# on exit. Logs go to OUTDIR/logs.
# Environment: DEMO_TIMEOUT (s, default 30), DEMO_FRAMES (default: the bag's images),
# DEMO_LAUNCH_ARGS (extra perception.launch arguments, e.g. "target:=cuda backend:=cuda").
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BAG="$(realpath -m "${1:-$HERE/../rosbags/footpath_scene.bag}")"
OUTDIR="$(realpath -m "${2:-$HERE/../output/perception_demo}")"
TIMEOUT="${DEMO_TIMEOUT:-30}"  # seconds the report waits for all frames once the chain is up
FRAMES="${DEMO_FRAMES:-}"      # frames expected; empty: every image in the bag
read -r -a LAUNCH_ARGS <<<"${DEMO_LAUNCH_ARGS:-}"  # extra perception.launch args, e.g. target:=cuda
# ROS 1 here is Debian's: a pyenv python3 earlier in PATH would break its tools.
export PATH="/usr/bin:$PATH"
export PYTHONDONTWRITEBYTECODE=1
export PYTHONUNBUFFERED=1
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1  # the nodes' log lines reach the launch log as they happen

die() { echo "run_perception_demo: $*" >&2; exit 1; }

[[ -f "$BAG" ]] || die "no bag at $BAG (make testdata writes rosbags/footpath_scene.bag)"
command -v roslaunch >/dev/null || die "roslaunch not found: source install/setup.bash first"
rospack find footpath_nav >/dev/null 2>&1 || die "package footpath_nav not found: source install/setup.bash first"

mkdir -p "$OUTDIR"
rm -f "$OUTDIR"/{overlay,mask,scan}.png "$OUTDIR"/{summary.txt,scan.csv}
LOGDIR="$OUTDIR/logs"
rm -rf "$LOGDIR"
mkdir -p "$LOGDIR"
export ROS_LOG_DIR="$LOGDIR"   # node logs here, not in ~/.ros/log
RUNDIR="$(mktemp -d "${TMPDIR:-/tmp}/perception_demo.XXXXXX")"

# A free port for our own master: 11411 + random, checked by binding it.
port_free() { /usr/bin/python3 -c 'import socket,sys
s=socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
try: s.bind(("127.0.0.1", int(sys.argv[1])))
except OSError: sys.exit(1)' "$1"; }
PORT=""
for _ in $(seq 50); do
  p=$((11411 + RANDOM % 20000))
  if port_free "$p"; then PORT=$p; break; fi
done
[[ -n "$PORT" ]] || die "no free port found for roscore"
export ROS_MASTER_URI="http://localhost:$PORT"
export ROS_IP=127.0.0.1
unset ROS_HOSTNAME

# Process bookkeeping: each background job runs detached by setsid, so its process
# group can be signalled; roslaunch also puts each node in its own group, so we note every
# descendant and stop stragglers by pid.
declare -A PGID=()
start_bg() {  # name logfile cmd...
  local name=$1 log=$2; shift 2
  if [[ "$log" == - ]]; then setsid "$@" & else setsid "$@" >"$log" 2>&1 & fi
  PGID[$name]=$!
}
alive() { kill -0 "$1" 2>/dev/null; }
descendants() {  # all descendants of pid $1
  local kids
  kids=$(ps -e -o pid=,ppid= | awk -v p="$1" '$2 == p {print $1}')
  for k in $kids; do echo "$k"; descendants "$k"; done
}
stop() {  # name signal wait_s: signal the group, wait for its leader, then SIGKILL the rest
  local name=$1 sig=$2 wait_s=$3 pid=${PGID[$1]:-}
  [[ -n "$pid" ]] || return 0
  local tree
  tree="$pid $(descendants "$pid" | tr '\n' ' ')"
  if alive "$pid"; then
    kill -s "$sig" -- "-$pid" 2>/dev/null || true
    local end=$((SECONDS + wait_s))
    while alive "$pid" && ((SECONDS < end)); do sleep 0.1; done
  fi
  for p in $tree; do
    if alive "$p"; then kill -KILL -- "-$p" 2>/dev/null || kill -KILL "$p" 2>/dev/null || true; fi
  done
  wait "$pid" 2>/dev/null || true
  unset "PGID[$name]"
}
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  stop report INT 3
  stop rosbag INT 3
  stop launch INT 10   # roslaunch stops its nodes itself on SIGINT
  stop roscore INT 10
  rm -rf "$RUNDIR"
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "run_perception_demo: interrupted" >&2; exit 130' INT
trap 'echo "run_perception_demo: terminated" >&2; exit 143' TERM

wait_until() {  # timeout_s description command...: poll command until it succeeds
  local timeout=$1 what=$2; shift 2
  local end=$((SECONDS + timeout))
  until "$@"; do
    ((SECONDS < end)) || die "timed out after ${timeout}s waiting for $what"
    sleep 0.2
  done
}
need_alive() {  # name logfile: fail with the log's tail when a background job has died
  if ! alive "${PGID[$1]}"; then
    echo "run_perception_demo: $1 exited early; last lines of $2:" >&2
    tail -n 30 "$2" >&2 || true
    exit 1
  fi
}

T0=$SECONDS
echo "perception demo: bag $BAG"
echo "perception demo: private roscore at $ROS_MASTER_URI, logs in $LOGDIR"
start_bg roscore "$LOGDIR/roscore.log" roscore -p "$PORT"
master_up() { need_alive roscore "$LOGDIR/roscore.log"; rosparam get /run_id >/dev/null 2>&1; }
wait_until 20 "roscore on port $PORT" master_up
rosparam set /use_sim_time true

# The procedural bag's scene is made for the hand-built stand-in model (models/test).
start_bg launch "$LOGDIR/perception_launch.log" roslaunch --wait footpath_nav perception.launch \
  model:="$(rospack find footpath_nav)/models/test/grey_vs_green.onnx" input_width:=320 input_height:=256 \
  ${LAUNCH_ARGS[@]+"${LAUNCH_ARGS[@]}"}
nodelets_loaded() {
  need_alive launch "$LOGDIR/perception_launch.log"
  [[ $(rosservice call /perception_manager/list 2>/dev/null | grep -o '/footpath/[a-z_]*' | wc -l) -ge 3 ]]
}
wait_until 30 "the three nodelets in /perception_manager" nodelets_loaded
echo "perception demo: nodelets loaded: $(rosservice call /perception_manager/list | grep -o '/footpath/[a-z_]*' | tr '\n' ' ')"

start_bg report - /usr/bin/python3 "$HERE/perception_demo_report.py" --output "$OUTDIR" --bag "$BAG" \
  --timeout "$TIMEOUT" --ready-file "$RUNDIR/ready" --bag-done-file "$RUNDIR/bag_done" ${FRAMES:+--frames "$FRAMES"}
report_ready() { alive "${PGID[report]}" || die "the report exited before it was ready"; [[ -f "$RUNDIR/ready" ]]; }
wait_until 30 "the report node to subscribe" report_ready

echo "perception demo: playing the bag at real rate (rosbag play --clock -d 1)"
start_bg rosbag "$LOGDIR/rosbag_play.log" rosbag play --clock -q -d 1 "$BAG"
bag_rc=0
wait "${PGID[rosbag]}" || bag_rc=$?
unset "PGID[rosbag]"
touch "$RUNDIR/bag_done"
if ((bag_rc != 0)); then
  echo "run_perception_demo: rosbag play failed (exit $bag_rc):" >&2
  tail -n 20 "$LOGDIR/rosbag_play.log" >&2 || true
fi

report_rc=0
wait "${PGID[report]}" || report_rc=$?
unset "PGID[report]"

stop launch INT 10  # the nodes flush their logs as they exit

# What the nodelets said that a user should know about (warnings and errors).
problems=$(sed 's/\x1b\[[0-9;]*m//g' "$LOGDIR/perception_launch.log" | grep -E '^\[ *(WARN|ERROR|FATAL)\]' || true)
if [[ -n "$problems" ]]; then
  echo "nodelet warnings/errors (from $LOGDIR/perception_launch.log):"
  echo "$problems" | sed 's/^/  /'
else
  echo "nodelet log: no warnings or errors ($LOGDIR/perception_launch.log)"
fi
echo "perception demo: finished in $((SECONDS - T0)) s, exit $report_rc"
((bag_rc == 0)) || exit "$bag_rc"
exit "$report_rc"
