"""Shared fixtures of the Python module's tests (run by ctest: python/CMakeLists.txt sets PYTHONPATH
to the build's module, VGAS_EXE to the build's CLI, MPLBACKEND=Agg)."""
import os
import pathlib
import subprocess
import sys

import pytest

import vgas

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Small runs: the default scene (200 disks, n = 2, f = 20 Hz) for 20 cycles after 5 (about 0.1 s).
SHORT = {"run.cycles": 20, "run.transient": 5}
SHORT_CLI = ["--set", "run.cycles=20", "--set", "run.transient=5"]


@pytest.fixture(scope="session")
def vgas_exe():
    exe = os.environ.get("VGAS_EXE")
    if not exe:
        pytest.fail("VGAS_EXE is not set: run the tests through ctest (python/CMakeLists.txt)")
    return exe


@pytest.fixture(scope="session")
def root():
    return ROOT


def cli(vgas_exe, *args, cwd=ROOT, timeout=300):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([vgas_exe, "-q", *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def python_child(code, **kwargs):
    """A child interpreter (this one) running `code` with this environment."""
    return subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=ROOT, **kwargs)


@pytest.fixture
def short_scene():
    return vgas.Scene(overrides=SHORT)
