#!/usr/bin/env bash
# The simulator's Python environment: Debian packages (EGL/Mesa for headless MuJoCo, yaml, opencv,
# pytest), then .venv (with --system-site-packages) with requirements-sim.txt. Idempotent: a second
# run installs nothing. sudo only when not root.
set -eo pipefail
cd "$(dirname "$0")/.."
. scripts/venv_common.sh
ensure_apt setup_python libegl1 libegl-mesa0 libgl1-mesa-dri python3-venv python3-yaml python3-opencv python3-numpy \
  python3-pytest python3-packaging
ensure_venv setup_python requirements-sim.txt -c <(echo "numpy<2")
MUJOCO_GL=egl .venv/bin/python -c "import mujoco, numpy; print('setup_python: mujoco', mujoco.__version__, 'numpy', numpy.__version__)"
