"""Shared fixtures for the CLI tests: the hexdual binary, a runner, and the shared data folder."""
import json
import os
import pathlib
import subprocess

import pytest


@pytest.fixture(scope="session")
def hexdual_bin():
    path = os.environ.get("HEXDUAL_BIN")
    if not path or not pathlib.Path(path).exists():
        pytest.fail("HEXDUAL_BIN must name the built hexdual binary (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def shared_data():
    value = os.environ.get("HEXDUAL_SHARED_DATA", "")
    path = pathlib.Path(value)
    if not value or not path.is_dir():
        pytest.skip("../shared/data is absent")
    return path


class Runner:
    def __init__(self, binary):
        self.binary = binary

    def __call__(self, *args, check=True):
        result = subprocess.run([self.binary, *map(str, args)], capture_output=True, text=True, timeout=600)
        if check and result.returncode != 0:
            raise AssertionError(
                f"hexdual {' '.join(map(str, args))} exited {result.returncode}\n{result.stdout}\n{result.stderr}")
        return result

    def json(self, *args):
        return json.loads(self(*args).stdout)


@pytest.fixture(scope="session")
def hexdual(hexdual_bin):
    return Runner(hexdual_bin)
