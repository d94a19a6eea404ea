"""Shared fixtures: the default config and its geometry."""
from pathlib import Path

import pytest

from dascs_repro.config import load_config
from dascs_repro.geometry import geometry_from_config

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def config():
    return load_config(ROOT / "config" / "config.yaml")


@pytest.fixture(scope="session")
def geometry(config):
    return geometry_from_config(config["plant"]["geometry"])
