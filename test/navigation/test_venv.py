"""footpath_nav.venv: the tools re-run in the venv that has MuJoCo and the training libraries."""
import os
import sys

import pytest

from footpath_nav import venv


@pytest.fixture
def fake_venv(tmp_path, monkeypatch):
    (tmp_path / "venv" / "bin").mkdir(parents=True)
    (tmp_path / "venv" / "bin" / "python").write_text("")
    monkeypatch.setenv(venv.ENV_VAR, str(tmp_path / "venv"))
    monkeypatch.delenv(venv._GUARD, raising=False)
    calls = []
    monkeypatch.setattr(os, "execv", lambda exe, argv: calls.append((exe, argv)))
    return tmp_path / "venv", calls


def test_reruns_in_the_named_venv(fake_venv, tmp_path):
    path, calls = fake_venv
    venv.reexec_in_venv(str(tmp_path / "tool"))
    assert calls and calls[0][0] == str(path / "bin" / "python")
    assert calls[0][1][1] == str(tmp_path / "tool")


def test_a_node_started_by_a_rerun_tool_reruns_too(fake_venv, tmp_path, monkeypatch):
    # run_trial re-ran itself; the sim_node its roslaunch starts inherits the guard and must re-run.
    _, calls = fake_venv
    monkeypatch.setenv(venv._GUARD, os.path.realpath(str(tmp_path / "run_trial")))
    venv.reexec_in_venv(str(tmp_path / "sim_node"))
    assert len(calls) == 1
    monkeypatch.setenv(venv._GUARD, os.path.realpath(str(tmp_path / "sim_node")))
    venv.reexec_in_venv(str(tmp_path / "sim_node"))  # the re-run itself: no loop
    assert len(calls) == 1


def test_nothing_to_gain_when_the_modules_import_here(fake_venv, tmp_path):
    _, calls = fake_venv
    venv.reexec_in_venv(str(tmp_path / "tool"), needs=("os", "json"))
    assert calls == []


def test_no_venv_no_rerun(tmp_path, monkeypatch):
    monkeypatch.setenv(venv.ENV_VAR, str(tmp_path / "missing"))
    monkeypatch.setattr(os, "execv", lambda *a: pytest.fail("re-ran without a venv"))
    venv.reexec_in_venv(str(tmp_path / "tool"))
    assert "make sim-setup" in venv.missing_module_hint("mujoco") and sys.executable in venv.missing_module_hint("x")
