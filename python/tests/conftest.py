"""What the tests share: the CLI (`RAYMAP_BIN`), the repository (`RAYMAP_REPO`) and a map of
the lens example traced by the CLI (`RAYMAP_MAP`), all given by cli/tests/python.rs, which
builds and installs the package first. Run alone, they fail and say what is missing."""

import json
import os
import subprocess

import pytest


def _env(name: str) -> str:
    value = os.environ.get(name)
    if not value:
        pytest.fail(
            f"{name} is not set: these tests run from `cargo test --workspace --release -p raymap-cli --test python`, "
            "which builds the package and traces the map they read"
        )
    return value


@pytest.fixture(scope="session")
def cli():
    exe = _env("RAYMAP_BIN")

    def run(*args, check=True, json_out=False):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=300)
        if check and p.returncode != 0:
            raise AssertionError(f"raymap {' '.join(map(str, args))} failed: {p.stderr}")
        if json_out:
            return json.loads(p.stdout)
        return p

    return run


@pytest.fixture(scope="session")
def repo():
    return _env("RAYMAP_REPO")


@pytest.fixture(scope="session")
def map_path():
    return _env("RAYMAP_MAP")


@pytest.fixture(scope="session")
def m(map_path):
    import raymap

    return raymap.open(map_path)


def cli_error(p) -> str:
    """The CLI's message: stderr from `error: ` on (a criterion's error goes on with the
    criterion and a caret under its column), without the prefix."""
    at = p.stderr.find("error: ")
    assert at >= 0, f"the CLI printed no error: {p.stderr}"
    return p.stderr[at + len("error: "):].rstrip("\n")
