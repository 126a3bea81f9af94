"""Shared helpers of the test-suite: the OpenFOAM environment of the project
and small readers/writers of OpenFOAM case files."""

import functools
import pathlib
import shutil
import subprocess
import sys

import pytest

PROJECT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT / "python"))
CASES = PROJECT / "tests" / "cases"


@functools.lru_cache(maxsize=None)
def foam_env():
    """Environment after sourcing etc/bashrc (OpenFOAM v1912 + project)."""
    out = subprocess.run(
        ["bash", "-c", f"source '{PROJECT}/etc/bashrc' >/dev/null && env -0"],
        check=True, capture_output=True).stdout
    env = {}
    for item in out.split(b"\0"):
        if b"=" in item:
            key, _, value = item.partition(b"=")
            env[key.decode()] = value.decode()
    env["FOAM_SIGFPE"] = "true"
    return env


def run(cmd, cwd, log=None, check=True, timeout=None, env=None):
    """Run a shell command in the project environment; stdout+stderr go to
    cwd/log (when given) and are returned."""
    full_env = dict(foam_env())
    if env:
        full_env.update(env)
    proc = subprocess.run(["bash", "-c", cmd], cwd=cwd, env=full_env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=timeout)
    if log:
        pathlib.Path(cwd, log).write_text(proc.stdout)
    if check and proc.returncode != 0:
        raise AssertionError(f"'{cmd}' failed in {cwd} "
                             f"(exit {proc.returncode}):\n{proc.stdout[-4000:]}")
    return proc


def copy_case(name, dest):
    """Copy the case template tests/cases/<name> to dest and return it."""
    target = pathlib.Path(dest) / name
    shutil.copytree(CASES / name, target)
    return target


@pytest.fixture
def foam():
    return run
