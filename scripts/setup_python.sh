#!/usr/bin/env bash
# The simulator's Python environment: Debian packages (EGL/Mesa for headless MuJoCo, yaml, opencv,
# pytest), then .venv (with --system-site-packages) with requirements-sim.txt. Idempotent: a second
# run installs nothing. sudo only when not root.
set -eo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:$PATH
APT_PKGS="libegl1 libegl-mesa0 libgl1-mesa-dri python3-venv python3-yaml python3-opencv python3-numpy python3-pytest"
missing=""
for p in $APT_PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  echo "setup_python: apt-get install$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi
if [ ! -x .venv/bin/python ]; then
  echo "setup_python: creating .venv (system site packages)"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
# Install only when a pinned requirement is not met (so a second run is quiet and offline).
if ! .venv/bin/python - <<'PY' 2>/dev/null
import sys
from importlib.metadata import version, PackageNotFoundError
from packaging.requirements import Requirement
ok = True
for line in open("requirements-sim.txt"):
    line = line.split("#")[0].strip()
    if not line:
        continue
    r = Requirement(line)
    try:
        ok &= r.specifier.contains(version(r.name), prereleases=True)
    except PackageNotFoundError:
        ok = False
sys.exit(0 if ok else 1)
PY
then
  echo "setup_python: pip install -r requirements-sim.txt"
  .venv/bin/pip install -q --disable-pip-version-check -r requirements-sim.txt -c <(echo "numpy<2")
else
  echo "setup_python: .venv up to date"
fi
MUJOCO_GL=egl .venv/bin/python -c "import mujoco, numpy; print('setup_python: mujoco', mujoco.__version__, 'numpy', numpy.__version__)"
