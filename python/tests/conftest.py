"""Shared fixtures: the shipped CMU take, the CLI (handed over by ctest as DANCECUT_CLI) and a
scratch folder. Run by ctest (python.pytest); by hand:
PYTHONPATH=build/python DANCECUT_CLI=build/dancecut python3 -m pytest python/tests"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DANCECUT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLE = SOURCE_DIR / "examples" / "data" / "cmu_05_02.bvh"


@pytest.fixture(scope="session")
def example():
    return str(EXAMPLE)


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("DANCECUT_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("DANCECUT_CLI is not set to the dancecut executable (ctest sets it)")
    return path


def run_cli(cli, *args, check=True):
    """Runs the CLI; returns the CompletedProcess (stdout, stderr as text)."""
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("dancecut %s failed (%d): %s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p


def cli_json(cli, *args):
    return json.loads(run_cli(cli, *args).stdout)


@pytest.fixture(scope="session")
def motion(example):
    import dancecut
    return dancecut.read(example)
