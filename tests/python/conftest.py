"""Shared by the module's tests: the built `stepwise` program (STEPWISE_BINARY)
and its source tree, to compare the module with the command line."""

import os
import subprocess

import pytest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture
def cli(tmp_path):
    """cli(*arguments) runs `stepwise` into tmp_path/out and returns that folder."""
    binary = os.environ["STEPWISE_BINARY"]

    def run(*arguments):
        out = tmp_path / "out"
        subprocess.run([binary, *arguments, "--out", str(out)], check=True, timeout=600,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return out
    return run


@pytest.fixture
def scenes():
    return os.path.join(SOURCE, "experiments", "scenes")
