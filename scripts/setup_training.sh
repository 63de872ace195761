#!/usr/bin/env bash
# The segmentation training tools' environment: Debian packages (PyTorch 1.13 CPU, torchvision,
# onnx, OpenCV, numpy 1.24, tqdm, pillow, pytest), then .venv (--system-site-packages, shared
# with scripts/setup_python.sh) with requirements-train.txt installed --no-deps (so pip never
# brings a PyPI torch or numpy 2). Idempotent: a second run installs nothing. sudo only when not
# root. Checks the imports at the end.
set -eo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:$PATH
APT_PKGS="python3-venv python3-pip python3-numpy python3-opencv python3-torch python3-torchvision python3-onnx python3-tqdm python3-pil python3-pytest python3-packaging"
missing=""
for p in $APT_PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  echo "setup_training: apt-get install$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
fi
if [ ! -x .venv/bin/python ]; then
  echo "setup_training: creating .venv (system site packages)"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
# Install only when a pinned requirement is not met (so a second run is quiet and offline).
if ! .venv/bin/python - <<'PY' 2>/dev/null
import sys
from importlib.metadata import version, PackageNotFoundError
from packaging.requirements import Requirement
ok = True
for line in open("requirements-train.txt"):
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
  echo "setup_training: pip install --no-deps -r requirements-train.txt"
  .venv/bin/pip install -q --disable-pip-version-check --no-deps -r requirements-train.txt
else
  echo "setup_training: .venv up to date"
fi
.venv/bin/python - <<'PY'
import cv2, numpy, onnx, torch, segmentation_models_pytorch as smp
assert numpy.__version__.startswith("1."), "numpy %s: cv2 needs numpy 1.x" % numpy.__version__
print("setup_training: torch %s (cuda %s), smp %s, onnx %s, opencv %s, numpy %s" % (
    torch.__version__, torch.cuda.is_available(), smp.__version__, onnx.__version__, cv2.__version__,
    numpy.__version__))
PY
