"""Shared fixtures: the shipped scenes, one simulator per session, a small recorded dataset."""

import os
import pathlib

import pytest

import semloc

ROOT = pathlib.Path(os.environ.get("SEMLOC_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
STATION = ROOT / "scenes" / "station.yaml"
OFFICE = ROOT / "scenes" / "office.yaml"


@pytest.fixture(scope="session")
def station():
    return semloc.Scene.load(STATION)


@pytest.fixture(scope="session")
def station_sim(station):
    return semloc.Simulator(station)


@pytest.fixture(scope="session")
def station_dataset(tmp_path_factory):
    """Four 512 x 128 frames of the station, recorded by `semloc dataset` in this process."""
    out = tmp_path_factory.mktemp("dataset") / "station"
    status, _, err = semloc.cli(["dataset", str(STATION), "--out", str(out), "--frames", "4",
                                 "--width", "512", "--height", "128", "--seed", "3"])
    assert status == 0, err
    return out
