#!/usr/bin/python3
"""Writes the fuzz targets' seed corpora (fuzz/corpus/<target>/seed_*) from the shipped files.

Each seed is in fuzz/fuzz_input.h's multi-file format: the bytes before the first
"\\n@@file NAME\\n" line are the target's first file, each such line starts another one.
Run from anywhere; rewrites only the seed_* files (the fuzzers' own finds are kept).
"""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"
MARKER = b"\n@@file "


def join(files):
    """files: [(name, bytes)]; the first one's name is the target's first file."""
    out = files[0][1]
    for name, data in files[1:]:
        out += MARKER + name.encode() + b"\n" + data
    return out


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / ("seed_" + name)).write_bytes(data)


def scene_seeds():
    scenes = ROOT / "scenes"
    for name in ("station.yaml", "office.yaml", "office_cluttered.yaml"):
        write("scene", name, (scenes / name).read_bytes())
    write("scene", "overrides", join([
        ("", (scenes / "station.yaml").read_bytes()),
        ("set", b"sensors.laser_2d.noise.range_sigma=0.02\ndegradations={}\n"
                b"robot.start={xy: [10, 5], yaw_deg: 45}\n")]))
    write("scene", "include_chain", join([
        ("", b"format: semloc-scene/1\ninclude: [extra.yaml]\nname: chain\n"
             b"classes: {clock: {scale: 2}}\n"),
        ("extra.yaml", b"format: semloc-scene/1\ninclude: office.yaml\n"
                       b"variation: {color_jitter: 0.1, seed: 4}\n")]))
    write("scene", "anchors", b"format: semloc-scene/1\ninclude: office.yaml\n"
          b"lighting: &l {sun_direction: [0.2, -0.4, -1.0], sun_intensity: 0.4, ambient: 0.6}\n"
          b"robot: {start: {xy: &a [3, 4], yaw_deg: 90}}\n"
          b"trajectory: {waypoints: [*a, [8, 2], *a], speed: 0.5, frame_spacing: 0.5}\n")


def suite_seeds():
    for path in sorted((ROOT / "suites").glob("*.yaml")):
        write("suite", path.name, path.read_bytes())


def dataset_seeds():
    dataset = ROOT / "fuzz" / "data" / "dataset"
    for path in sorted(p for p in dataset.rglob("*") if p.is_file()):
        name = path.relative_to(dataset).as_posix()
        write("dataset", name.replace("/", "_"), join([("", b""), (name, path.read_bytes())]))


def pcd_seeds():
    write("pcd", "planar.pcd", (ROOT / "fuzz/data/dataset/scan/000000.pcd").read_bytes())
    write("pcd", "tilting.pcd", (ROOT / "fuzz/data/scan_tilting.pcd").read_bytes())


def mesh_seeds():
    assets = ROOT / "scenes" / "assets"
    for obj in sorted(assets.glob("*.obj")):
        if obj.stat().st_size > 26000:
            continue
        files = [("", obj.read_bytes())]
        mtl = obj.with_suffix(".mtl")
        if mtl.exists():
            files.append((mtl.name, mtl.read_bytes()))
        write("mesh", obj.name, join(files))
    # One with its texture; assimp's other common formats, small.
    write("mesh", "textured", join([
        ("", (assets / "air_cleaner.obj").read_bytes()),
        ("air_cleaner.mtl", (assets / "air_cleaner.mtl").read_bytes()),
        ("air_cleaner_front.png", (assets / "air_cleaner_front.png").read_bytes())]))
    tetra_ply = (b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                 b"property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                 b"end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
    write("mesh", "tetra.ply", join([("", b""), ("mesh.ply", tetra_ply)]))
    tetra_stl = b"solid t\n"
    for tri in (((0, 0, 0), (0, 1, 0), (1, 0, 0)), ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
                ((0, 0, 0), (0, 0, 1), (0, 1, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        tetra_stl += b"facet normal 0 0 0\nouter loop\n"
        for v in tri:
            tetra_stl += b"vertex %d %d %d\n" % v
        tetra_stl += b"endloop\nendfacet\n"
    tetra_stl += b"endsolid t\n"
    write("mesh", "tetra.stl", join([("", b""), ("mesh.stl", tetra_stl)]))
    tetra_off = b"OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
    write("mesh", "tetra.off", join([("", b""), ("mesh.off", tetra_off)]))
    gltf = (b'{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],'
            b' "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],'
            b' "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",'
            b' "min": [0, 0, 0], "max": [1, 1, 0]}],'
            b' "bufferViews": [{"buffer": 0, "byteLength": 36}],'
            b' "buffers": [{"byteLength": 36, "uri": "tri.bin"}]}')
    tri_bin = bytes.fromhex("00000000" * 3 + "0000803f" + "00000000" * 2 +
                            "00000000" + "0000803f" + "00000000")
    write("mesh", "tri.gltf", join([("", b""), ("mesh.gltf", gltf), ("tri.bin", tri_bin)]))


YAML_TOKENS = ["&a ", "*a", "<<: ", "!!str ", "!!binary ", "---\n", "...\n", "- ", ": ", "{", "}",
               "[", "]", ", ", "'", '"', "|\n", ">\n", "~", "null", "true", "false", ".inf", ".nan",
               "1e308", "-0", "0x", "\t", "%YAML 1.2\n", "? "]


def backticked(path):
    """The `word`s of a Markdown file that look like keys or values."""
    import re
    words = set(re.findall(r"`([a-z_][a-z0-9_.]*)`", path.read_text()))
    return sorted(w for w in words if len(w) <= 40)


def write_dict(target, words):
    folder = ROOT / "fuzz" / "dict"
    folder.mkdir(exist_ok=True)
    lines = []
    for w in dict.fromkeys(words):
        # libFuzzer's dictionaries know \\, \" and \xAB escapes only.
        escaped = "".join(c if 32 <= ord(c) < 127 and c not in '\\"' else f"\\x{ord(c):02X}"
                          for c in w)
        lines.append(f'"{escaped}"')
    (folder / f"{target}.dict").write_text("".join(line + "\n" for line in lines))


def dictionaries():
    write_dict("scene", backticked(ROOT / "scenes" / "README.md") + YAML_TOKENS +
               ["semloc-scene/1", "include", "office.yaml", "\n@@file set\n", "\n@@file a.yaml\n"])
    write_dict("suite", backticked(ROOT / "docs" / "stress.md") + YAML_TOKENS +
               ["semloc-suite/1", "../scenes/station.yaml"])
    import json
    keys = set()
    def walk(value):
        if isinstance(value, dict):
            for k, v in value.items():
                keys.add(k)
                walk(v)
        elif isinstance(value, list):
            for v in value:
                walk(v)
    dataset = ROOT / "fuzz" / "data" / "dataset"
    for path in [dataset / "meta.json", dataset / "map.json", *sorted((dataset / "annotations").glob("*.json"))]:
        walk(json.loads(path.read_text()))
    names = [p.relative_to(dataset).as_posix() for p in sorted(dataset.rglob("*")) if p.is_file()]
    write_dict("dataset", sorted(keys) + [f"\n@@file {n}\n" for n in names] +
               ["semloc-dataset/1", "1e308", "-1", "NaN", "null", "[]", "{}", "2147483648"])
    write_dict("pcd", ["VERSION 0.7\n", "FIELDS ", "SIZE ", "TYPE ", "COUNT ", "WIDTH ", "HEIGHT ",
                       "VIEWPOINT ", "POINTS ", "DATA binary\n", "DATA ascii\n",
                       "DATA binary_compressed\n", "label", "class_id", "range", "true_range",
                       "status", "time", "4294967295", "-1", "nan"])
    write_dict("mesh", ["v ", "vn ", "vt ", "f ", "o ", "g ", "s ", "usemtl ", "mtllib ", "newmtl ",
                        "Kd ", "Ke ", "map_Kd ", "element vertex ", "element face ", "property ",
                        "end_header\n", "solid ", "facet normal ", "vertex ", "OFF\n",
                        "\n@@file mesh.ply\n", "\n@@file mesh.stl\n", "\n@@file mesh.off\n",
                        "\n@@file mesh.gltf\n", "-1", "1e38", "nan", "4294967295"])


if __name__ == "__main__":
    for make in (scene_seeds, suite_seeds, dataset_seeds, pcd_seeds, mesh_seeds, dictionaries):
        make()
    for target in sorted(CORPUS.iterdir()):
        print(f"{target.name}: {len(list(target.glob('seed_*')))} seeds")
