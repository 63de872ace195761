"""The Python environment of the simulator and the training tools.

MuJoCo and segmentation_models_pytorch come from PyPI into a venv made with
--system-site-packages (scripts/setup_python.sh, scripts/setup_training.sh), so that Debian's
rospy, cv2, torch and numpy stay visible. A tool started by another interpreter (rosrun, roslaunch,
a shebang's /usr/bin/python3) re-runs itself in that venv: the one named by $FOOTPATH_NAV_VENV, else
a .venv beside the scripts/ folder the tool was started from (the source tree).
"""
import importlib.util
import os
import sys

ENV_VAR = "FOOTPATH_NAV_VENV"
_GUARD = "FOOTPATH_NAV_REEXECED"


def find_venv(script_path):
    """The venv directory for the tool at script_path, or None."""
    named = os.environ.get(ENV_VAR)
    if named:
        return named if os.path.isfile(os.path.join(named, "bin", "python")) else None
    beside = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(script_path))), ".venv")
    return beside if os.path.isfile(os.path.join(beside, "bin", "python")) else None


def reexec_in_venv(script_path, needs=None):
    """Re-run the calling script in the venv unless this interpreter already is it, or already
    imports every module in `needs` (then nothing is gained). Returns when no venv is found: the
    caller's imports then fail with the module's name."""
    if needs and all(importlib.util.find_spec(m) is not None for m in needs):
        return
    venv = find_venv(script_path)
    script = os.path.realpath(script_path)
    # The guard names the script, so that the tools this one starts (roslaunch's nodes) may re-run too.
    if venv is None or os.environ.get(_GUARD) == script:
        return
    if os.path.realpath(sys.prefix) == os.path.realpath(venv):
        return
    os.environ[_GUARD] = script
    python = os.path.join(venv, "bin", "python")
    os.execv(python, [python, os.path.abspath(script_path)] + sys.argv[1:])


def missing_module_hint(module):
    """What to do when `module` cannot be imported (for the tools' error messages)."""
    return ("%s is not importable by %s: run `make sim-setup` (or `make train-setup`) in the source tree, "
            "or point $%s at a venv that has it" % (module, sys.executable, ENV_VAR))
