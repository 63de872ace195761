#!/usr/bin/env bash
# The install space on its own (part of make test): a copy of install/ at another prefix, in an
# environment that knows nothing of the source tree, must name no path inside the tree, find its
# launch files, models and worlds, run footpath_nav.launch (every nodelet loaded in one manager,
# no FATAL) and answer the installed tools' --help.
set -eo pipefail
cd "$(dirname "$0")/.."
SRC=$PWD
[ -f install/setup.bash ] || { echo "check_install: no install/ here: make build first"; exit 1; }
WORK=$(mktemp -d /tmp/footpath_nav_install.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cp -a install "$WORK/install"

# The install prefix's own path (in setup.sh, the CMake config, the .pc) is allowed: it is inside
# the source tree only because install/ is.
if hits=$(grep -rIlP --exclude='*.pyc' -- "\Q$SRC\E(?!/install(/|\"|$))" "$WORK/install"); then
  echo "check_install: these installed files name the source tree $SRC:"; echo "$hits"; exit 1
fi

cat > "$WORK/run.sh" <<'SH'
set -eo pipefail
WORK=$1 PORT=$2 SRC=$3
if [ -e "$SRC/package.xml" ]; then
  echo "check_install: (no mount namespace here: the source tree stays visible, but nothing names it)"
fi
source "$WORK/install/setup.bash"
cd /
share=$(rospack find footpath_nav)
[[ $share == "$WORK"/install/*/share/footpath_nav ]] || { echo "check_install: rospack finds $share"; exit 1; }
[ ! -e "$share/models/test" ] || { echo "check_install: test models installed"; exit 1; }
python3 -c "
import footpath_nav.sim as s, footpath_nav.sim.world as w
assert w.WORLDS_DIR == '$share/worlds', w.WORLDS_DIR
assert 'outdoor_grass' in s.known_scenarios(), s.known_scenarios()
import footpath_nav.cfg.CloudToScanConfig
"
for tool in evaluate_segmentation import_labels extract_frames; do
  rosrun footpath_nav $tool --help | grep -q "usage: $tool" || { echo "check_install: $tool --help failed"; exit 1; }
done
roslaunch -p "$PORT" footpath_nav footpath_nav.launch > "$WORK/launch.log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null || true' EXIT
want="/footpath/segmentation /footpath/mask_to_cloud /footpath/cloud_to_scan /costmap /planner"
for _ in $(seq 60); do
  loaded=$(rosservice call /footpath_nav_manager/list 2>/dev/null || true)
  missing=""
  for n in $want; do grep -q -- "$n" <<<"$loaded" || missing="$missing $n"; done
  [ -z "$missing" ] && break
  sleep 1
done
if [ -n "$missing" ] || grep -E "FATAL|Failed to load nodelet|ERROR: cannot launch" "$WORK/launch.log"; then
  echo "check_install: footpath_nav.launch from the install space: missing nodelets:$missing"
  tail -30 "$WORK/launch.log"; exit 1
fi
echo "check_install: footpath_nav.launch ran from a copy of install/ ($(wc -w <<<"$want") nodelets loaded)"
SH

# The source tree hidden under an empty tmpfs in a private mount namespace where that is allowed
# (root, or user namespaces): as if it had been moved away.
PORT=$((20000 + RANDOM % 20000))
run=(env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 ROS_LOG_DIR="$WORK/log" ROS_HOME="$WORK/ros"
     ROS_MASTER_URI="http://localhost:$PORT" bash "$WORK/run.sh" "$WORK" "$PORT" "$SRC")
if unshare -m --propagation private true 2>/dev/null; then
  unshare -m --propagation private bash -c 'mount -t tmpfs none "$0" && exec "$@"' "$SRC" "${run[@]}"
else
  "${run[@]}"
fi
