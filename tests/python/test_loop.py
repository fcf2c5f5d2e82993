"""The soft detector, the particle filter and semloc.run on numpy inputs."""

import json
import math

import numpy as np
import pytest

import semloc
from conftest import STATION


@pytest.fixture(scope="module")
def detector(station_sim):
    return semloc.SoftDetector(station_sim, width=1024, height=256)


def test_soft_detector_gives_one_heatmap_per_class(station, station_sim, detector):
    frame = station_sim.render(station.trajectory[0], width=1024, height=256)
    heatmaps = detector.detect(frame["rgb"])
    assert sorted(heatmaps) == sorted(station.classes)
    for values in heatmaps.values():
        assert values.shape == (360,)
        assert values.min() >= 0.0 and values.max() <= 1.0


def test_soft_detector_refuses_a_panorama_of_another_size(station, station_sim, detector):
    frame = station_sim.render(station.trajectory[0], width=512, height=128)
    with pytest.raises(semloc.InputError):
        detector.detect(frame["rgb"])


def test_soft_detector_refuses_a_grey_image(detector):
    with pytest.raises(semloc.InputError, match="rgb"):
        detector.detect(np.zeros((256, 1024), dtype=np.uint8))


def odometry_between(a, b):
    """The forward distance (m) and turn (rad) from pose a to pose b, as one second's v and w."""
    (x0, y0, a0), (x1, y1, a1) = a, b
    heading = math.radians(a0)
    forward = (x1 - x0) * math.cos(heading) + (y1 - y0) * math.sin(heading)
    return forward, math.remainder(math.radians(a1 - a0), 2 * math.pi)


def test_particle_filter_tracks_along_the_trajectory(station, station_sim, detector):
    """Tracking from the soft heatmaps: 15 frames, started 0.5 m and 5 degrees around the truth."""
    pf = semloc.ParticleFilter(station_sim, particles=2000, seed=2, gain=0.5)
    poses = station.trajectory[:15]
    pf.initialize_gaussian(poses[0], 0.5, 5.0)
    errors = []
    for k, pose in enumerate(poses):
        if k > 0:
            pf.predict(*odometry_between(poses[k - 1], pose), 1.0)
        rgb = station_sim.render(pose, width=1024, height=256)["rgb"]
        x, y, _ = pf.update(detector.detect(rgb))["estimate"]
        errors.append(math.hypot(x - pose[0], y - pose[1]))
    assert max(errors) < 1.0, errors
    assert pf.particles.shape == (2000, 3)
    assert pf.weights.sum() == pytest.approx(1.0)


def test_particle_filter_prediction_moves_the_cloud_by_the_odometry(station_sim):
    pf = semloc.ParticleFilter(station_sim, particles=500, seed=3)
    pf.initialize_gaussian((20.0, 10.0, 0.0), 0.01, 0.1)
    before = pf.particles.mean(axis=0)
    pf.predict(2.0, 0.0, 1.5)
    after = pf.particles.mean(axis=0)
    assert after[0] - before[0] == pytest.approx(3.0, abs=0.1)
    assert after[1] - before[1] == pytest.approx(0.0, abs=0.1)


def test_particle_filter_refuses_zero_particles(station_sim):
    with pytest.raises(semloc.InputError, match="particles"):
        semloc.ParticleFilter(station_sim, particles=0)


def test_particle_filter_refuses_an_unknown_class(station_sim):
    pf = semloc.ParticleFilter(station_sim, particles=100)
    with pytest.raises(semloc.InputError, match="bench"):
        pf.update({"bench": np.zeros(360)})


def test_run_returns_the_command_lines_metrics(tmp_path):
    flags = dict(detector="oracle", steps=6, particles=500, seed=4, width=512, height=128)
    metrics = semloc.run(STATION, out=tmp_path, **flags)
    written = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics == written
    assert metrics["steps"] == 6 and metrics["particles"] == 500 and metrics["seed"] == 4
    assert metrics["final_position_error_m"] >= 0.0


def test_run_error_carries_the_command_lines_message():
    with pytest.raises(semloc.InputError) as raised:
        semloc.run(STATION, particles=0, steps=3)
    status, _, err = semloc.cli(["run", str(STATION), "--particles", "0", "--steps", "3"])
    assert status == 2
    assert str(raised.value) == err.strip()[len("semloc: "):]
    assert "--particles" in str(raised.value)
