"""Shared fixtures of the asr_sim tests (docs/python.md): the repository, the asr CLI built
beside the module, and scenario paths."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def cli():
    """Runs the asr command; returns the CompletedProcess (text)."""
    path = os.environ.get("ASR_CLI", str(REPO / "build" / "app" / "asr"))
    assert os.path.exists(path), f"no asr CLI at {path}: build it (scripts/setup)"

    def run(*args, check=True):
        done = subprocess.run([path, *map(str, args)], cwd=REPO, capture_output=True, text=True)
        if check:
            assert done.returncode == 0, done.stderr
        return done

    return run


@pytest.fixture(scope="session")
def c1(repo):
    return str(repo / "scenarios" / "C1.yaml")


@pytest.fixture(scope="session")
def c2(repo):
    return str(repo / "scenarios" / "C2.yaml")
