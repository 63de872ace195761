#!/usr/bin/env bash
# The segmentation training tools' environment: Debian packages (PyTorch 1.13 CPU, torchvision,
# onnx, OpenCV, numpy 1.24, tqdm, pillow, pytest), then .venv (--system-site-packages, shared
# with scripts/setup_python.sh) with requirements-train.txt installed --no-deps (so pip never
# brings a PyPI torch or numpy 2). Idempotent: a second run installs nothing. sudo only when not
# root. Checks the imports at the end.
set -eo pipefail
cd "$(dirname "$0")/.."
. scripts/venv_common.sh
ensure_apt setup_training python3-venv python3-pip python3-numpy python3-opencv python3-torch python3-torchvision \
  python3-onnx python3-tqdm python3-pil python3-pytest python3-packaging
ensure_venv setup_training requirements-train.txt --no-deps
.venv/bin/python - <<'PY'
import cv2, numpy, onnx, torch, segmentation_models_pytorch as smp
assert numpy.__version__.startswith("1."), "numpy %s: cv2 needs numpy 1.x" % numpy.__version__
print("setup_training: torch %s (cuda %s), smp %s, onnx %s, opencv %s, numpy %s" % (
    torch.__version__, torch.cuda.is_available(), smp.__version__, onnx.__version__, cv2.__version__,
    numpy.__version__))
PY
