"""semloc from Python: scenes, renders, datasets, the soft detector, the particle filter and the
closed loop, with images as numpy arrays. docs/python.md describes every call.

    import semloc
    scene = semloc.Scene.load("scenes/station.yaml")
    sim = semloc.Simulator(scene)
    frame = sim.render((10.0, 5.0, 90.0), width=1024, height=256)
    frame["rgb"].shape          # (256, 1024, 3), uint8
    metrics = semloc.run(scene.path, detector="soft", steps=20)
"""

import json
import os

from ._semloc import (  # noqa: F401  (the module's public names)
    SCAN_COLUMNS,
    Dataset,
    InputError,
    ParticleFilter,
    Scene,
    Simulator,
    SoftDetector,
    __version__,
    cli,
)

__all__ = [
    "SCAN_COLUMNS",
    "Dataset",
    "InputError",
    "ParticleFilter",
    "Scene",
    "Simulator",
    "SoftDetector",
    "cli",
    "run",
]


def _iterate_dataset(self):
    for index in range(len(self)):
        yield self[index]


Dataset.__iter__ = _iterate_dataset


def _flag_arguments(flags):
    """Keyword arguments as `semloc run` flags: particles=500 -> --particles 500, a True flag
    alone, a False or None one left out, a list repeated."""
    args = []
    for key, value in flags.items():
        flag = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if value is True:
            args.append(flag)
        elif isinstance(value, (list, tuple)):
            for item in value:
                args += [flag, os.fspath(item) if isinstance(item, os.PathLike) else str(item)]
        else:
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return args


def _error_text(stderr):
    text = stderr.strip()
    return text[len("semloc: "):] if text.startswith("semloc: ") else text


def run(scene=None, **flags):
    """Runs the closed loop as `semloc run` does, in this process, and returns its metrics.json
    as a dict. SCENE is a scene file (default: the shipped station); every keyword is the
    flag of the same name (detector="soft", localizer="pf", particles=2000, steps=40, seed=1,
    dataset=DIR, out=DIR, no_degrade=True, ...; docs/cli.md lists them). Raises InputError
    with the command line's message for bad input, RuntimeError for a failure."""
    args = ["run"]
    if scene is not None:
        args.append(os.fspath(scene))
    status, stdout, stderr = cli(args + _flag_arguments(flags))
    if status == 2:
        raise InputError(_error_text(stderr))
    if status != 0:
        raise RuntimeError(_error_text(stderr))
    metrics, _ = json.JSONDecoder().raw_decode(stdout)
    return metrics
