"""semloc.Dataset: length, indexing, iteration, arrays as recorded, errors."""

import json

import numpy as np
import pytest

import semloc


def test_dataset_has_the_recorded_frames(station_dataset):
    dataset = semloc.Dataset(station_dataset)
    assert len(dataset) == 4
    assert dataset.meta["frames"] == 4
    assert dataset.classes == ["clock", "trashcan", "payphone", "ticket_machine"]
    assert dataset.ground_truth.shape == (4, 4)


def test_frame_arrays_have_the_recorded_size(station_dataset):
    frame = semloc.Dataset(station_dataset)[1]
    assert frame["index"] == 1
    assert frame["rgb"].shape == (128, 512, 3) and frame["rgb"].dtype == np.uint8
    assert frame["range"].shape == (128, 512) and frame["instance"].dtype == np.uint16
    assert frame["odometry"].ndim == 2 and frame["odometry"].shape[1] == 3
    assert len(frame["odometry"]) >= 2


def test_frame_pose_is_the_ground_truth_row(station_dataset):
    dataset = semloc.Dataset(station_dataset)
    for index, frame in enumerate(dataset):
        t, x, y, yaw_deg = dataset.ground_truth[index]
        assert frame["timestamp"] == pytest.approx(t)
        assert frame["pose"] == pytest.approx((x, y, yaw_deg))


def test_iteration_and_negative_index_give_the_same_frames(station_dataset):
    dataset = semloc.Dataset(station_dataset)
    frames = list(dataset)
    assert [f["index"] for f in frames] == [0, 1, 2, 3]
    assert np.array_equal(dataset[-1]["rgb"], frames[3]["rgb"])


def test_scans_are_point_arrays_with_the_documented_columns(station_dataset):
    frame = semloc.Dataset(station_dataset)[0]
    assert frame["scans"], "the station carries a laser"
    for name, scan in frame["scans"].items():
        points = scan["points"]
        assert points.shape == (scan["width"] * scan["height"], len(semloc.SCAN_COLUMNS)), name
        hits = points[:, semloc.SCAN_COLUMNS.index("status")] == 0
        assert np.count_nonzero(hits) > 0
        xyz = points[hits][:, :3]
        ranges = points[hits][:, semloc.SCAN_COLUMNS.index("range")]
        assert np.all(np.isfinite(xyz)) and np.all(ranges > 0.0)


def test_annotations_are_the_recorded_json(station_dataset):
    frame = semloc.Dataset(station_dataset)[2]
    recorded = json.loads((station_dataset / "annotations" / "000002.json").read_text())
    assert frame["annotations"] == recorded


def test_index_past_the_end_raises_index_error(station_dataset):
    with pytest.raises(IndexError, match="has 4 frames"):
        semloc.Dataset(station_dataset)[4]


def test_folder_without_meta_raises_input_error_naming_it(tmp_path):
    with pytest.raises(semloc.InputError, match="meta.json"):
        semloc.Dataset(tmp_path)
