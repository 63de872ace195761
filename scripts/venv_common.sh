# Shared by scripts/setup_python.sh and scripts/setup_training.sh (source it): the apt packages
# a tool needs, then the project's .venv (--system-site-packages, so Debian's rospy, cv2, torch and
# numpy 1.24 stay visible) with a pinned requirements file. Idempotent: a second run installs
# nothing. sudo only when not root.
#   ensure_apt NAME PKG...            install the missing Debian packages
#   ensure_venv NAME REQUIREMENTS PIP_ARGS...   pip install -r REQUIREMENTS only if a pin is unmet
export PATH=/usr/bin:$PATH

ensure_apt() {
  local name=$1 missing="" p
  shift
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  [ -z "$missing" ] && return 0
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  echo "$name: apt-get install$missing"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing
}

ensure_venv() {
  local name=$1 requirements=$2
  shift 2
  if [ ! -x .venv/bin/python ]; then
    echo "$name: creating .venv (system site packages)"
    /usr/bin/python3 -m venv --system-site-packages .venv
  fi
  if .venv/bin/python - "$requirements" <<'PY' 2>/dev/null
import sys
from importlib.metadata import version, PackageNotFoundError
from packaging.requirements import Requirement
ok = True
for line in open(sys.argv[1]):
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
    echo "$name: .venv up to date"
  else
    echo "$name: pip install $* -r $requirements"
    .venv/bin/pip install -q --disable-pip-version-check "$@" -r "$requirements"
  fi
  # The source tree's Python package (src/footpath_nav) on the venv's path, as `pip install -e` would.
  local site
  site=$(.venv/bin/python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
  echo "$(pwd)/src" > "$site/footpath_nav_source.pth"
}
