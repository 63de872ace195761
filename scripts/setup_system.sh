#!/usr/bin/env bash
# Installs every system dependency of footpath_nav from Debian 12's own ROS 1 packages.
# Idempotent and non-interactive: a second run only checks that the packages are there.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  ros-base-dev catkin python3-catkin-pkg python3-rospkg python3-empy
  ros-message-generation ros-message-runtime python3-gencpp python3-genpy
  colcon python3-colcon-ros python3-colcon-bash python3-colcon-package-selection
  libnodeletlib-dev libnodeletlib-tools libnodelet-dev python3-nodelet
  libmessage-filters-dev libtf2-ros-dev libtf2-sensor-msgs-dev libtf2-eigen-dev libtf2-geometry-msgs-dev python3-tf2-ros
  libcv-bridge-dev python3-cv-bridge libimage-transport-dev libopencv-dev python3-opencv
  libpcl-ros-dev libpcl-dev libpcl-conversions-dev libeigen3-dev
  liblaser-geometry-dev libsensor-msgs-dev libstd-srvs-dev python3-sensor-msgs
  libactionlib-dev libmove-base-msgs-dev libnav-msgs-dev libdiagnostic-msgs-dev python3-nav-msgs python3-diagnostic-msgs python3-std-srvs python3-actionlib python3-move-base-msgs
  libvisualization-msgs-dev python3-visualization-msgs
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  librostest-dev python3-rostest python3-rosbag librosbag-dev python3-roslaunch python3-rosnode
  python3-rostopic rosbash tf2-tools
  libgtest-dev libgmock-dev googletest
  clang-format python3-flake8
  python3-numpy python3-venv
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#PACKAGES[@]} system packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
