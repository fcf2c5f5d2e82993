"""semloc.Scene and semloc.Simulator: scene data, renders as numpy arrays, errors."""

import numpy as np
import pytest

import semloc
from conftest import STATION


def test_scene_lists_the_stations_classes_landmarks_and_trajectory(station):
    assert station.classes == ["clock", "trashcan", "payphone", "ticket_machine"]
    assert len(station.landmarks) == 26
    assert {l["class"] for l in station.landmarks} == set(station.classes)
    assert len(station.trajectory) == 90
    x, y, yaw_deg = station.trajectory[0]
    x_min, y_min, x_max, y_max = station.floor
    assert x_min <= x <= x_max and y_min <= y <= y_max and -180.0 <= yaw_deg <= 180.0
    assert station.camera["width"] == 2048 and station.camera["height"] == 512


def test_missing_scene_raises_input_error_naming_the_file(tmp_path):
    missing = tmp_path / "nope.yaml"
    with pytest.raises(semloc.InputError, match="nope.yaml"):
        semloc.Scene.load(missing)


def test_scene_error_matches_the_command_lines_message(tmp_path):
    bad = tmp_path / "typo.yaml"
    bad.write_text(STATION.read_text().replace("trajectory:", "trajectroy:", 1))
    with pytest.raises(semloc.InputError) as raised:
        semloc.Scene.load(bad)
    status, _, err = semloc.cli(["validate", str(bad)])
    assert status == 2
    assert "trajectroy" in str(raised.value)
    assert err.strip() == "semloc: " + str(raised.value)


def test_render_gives_arrays_of_the_asked_size_and_types(station, station_sim):
    frame = station_sim.render(station.trajectory[0], width=512, height=128)
    assert frame["rgb"].shape == (128, 512, 3) and frame["rgb"].dtype == np.uint8
    assert frame["range"].shape == (128, 512) and frame["range"].dtype == np.float32
    assert frame["class"].dtype == np.uint16 and frame["instance"].dtype == np.uint16
    assert frame["annotations"]["width"] == 512


def test_render_arrays_share_the_rendered_memory(station, station_sim):
    frame = station_sim.render(station.trajectory[0], width=256, height=64)
    for key in ("rgb", "range", "class", "instance"):
        assert not frame[key].flags.owndata, key  # a view on the C++ image, not a copy
        assert frame[key].flags.c_contiguous, key


def test_render_masks_agree_with_the_annotations(station, station_sim):
    frame = station_sim.render(station.trajectory[5], width=1024, height=256)
    landmarks = frame["annotations"]["landmarks"]
    assert landmarks, "the trajectory's sixth frame sees landmarks"
    for landmark in landmarks:
        pixels = int(np.count_nonzero(frame["instance"] == landmark["instance"]))
        assert pixels == landmark["visible_pixels"], landmark["instance"]
    hit = frame["instance"] > 0
    assert np.all(np.isfinite(frame["range"][hit])) and np.all(frame["range"][hit] > 0.0)
    assert np.all((frame["class"] > 0) == hit)


def test_render_is_deterministic(station, station_sim):
    a = station_sim.render(station.trajectory[2], width=256, height=64)
    b = station_sim.render(station.trajectory[2], width=256, height=64)
    assert np.array_equal(a["rgb"], b["rgb"]) and np.array_equal(a["range"], b["range"])


@pytest.mark.parametrize("pose", [(1.0, 2.0), (1.0, "a", 3.0), (float("nan"), 0.0, 0.0), "1,2,3"])
def test_bad_pose_raises_input_error_naming_pose(station_sim, pose):
    with pytest.raises(semloc.InputError, match="pose"):
        station_sim.render(pose)


def test_bad_width_raises_input_error_naming_width(station_sim):
    with pytest.raises(semloc.InputError, match="width"):
        station_sim.render((0.0, 0.0, 0.0), width=0)
