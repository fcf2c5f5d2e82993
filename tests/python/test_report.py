"""report.html of `semloc run --out`: one well-formed page, self-contained, matching the run."""

import base64
import html.parser
import json
import shutil
import subprocess
import struct

import pytest

import semloc
from conftest import STATION

VOID = {"meta", "img", "br", "hr", "link", "input", "source", "wbr", "col", "area", "base"}


class Page(html.parser.HTMLParser):
    """Collects what the checks need and every nesting error: a tag closed that is not the
    innermost open one, or one never closed."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.open, self.errors, self.images, self.references = [], [], [], []
        self.metrics, self.polylines, self._cell, self._row = {}, {}, None, []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for name in ("src", "href"):
            if name in attrs:
                self.references.append(attrs[name])
        if tag == "img":
            self.images.append(attrs.get("src", ""))
        if tag == "polyline":
            self.polylines[attrs.get("class")] = attrs.get("points", "").split()
        if tag == "td":
            self._cell = ""
        if tag not in VOID and not tag.endswith("/"):
            self.open.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.open.pop()

    def handle_endtag(self, tag):
        if not self.open or self.open[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.open[-1:] or 'nothing'}")
            return
        self.open.pop()
        if tag == "td":
            self._row.append(self._cell)
            self._cell = None
        if tag == "tr":
            if len(self._row) == 2:
                self.metrics[self._row[0]] = self._row[1]
            self._row = []

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    metrics = semloc.run(STATION, out=out, detector="oracle", steps=12, particles=800,
                         width=512, height=128, seed=5)
    page = Page()
    page.feed((out / "report.html").read_text(encoding="utf-8"))
    page.close()
    return page, metrics, out


def test_page_is_well_formed(report):
    page, _, _ = report
    assert page.errors == []
    assert page.open == []


def test_page_refers_to_nothing_outside_itself(report):
    page, _, _ = report
    assert page.references, "the pictures are embedded"
    assert all(ref.startswith("data:image/png;base64,") for ref in page.references)


def test_embedded_pictures_are_the_reports_pngs(report):
    page, _, out = report
    assert len(page.images) == 3
    embedded = {base64.b64decode(src.split(",", 1)[1]) for src in page.images}
    on_disk = {(out / "report" / name).read_bytes()
               for name in ("map_steps.png", "heatmaps.png", "errors.png")}
    assert embedded == on_disk
    for png in embedded:
        width, height = struct.unpack(">II", png[16:24])  # IHDR
        assert width > 100 and height > 100


def test_metrics_table_shows_metrics_json(report):
    page, metrics, out = report
    assert json.loads((out / "metrics.json").read_text()) == metrics
    assert page.metrics["scene"] == metrics["scene"]
    assert page.metrics["steps"] == "12"
    assert float(page.metrics["final_position_error_m"]) == pytest.approx(
        metrics["final_position_error_m"])
    assert float(page.metrics["ms_per_step.render"]) == pytest.approx(
        metrics["ms_per_step"]["render"])


def test_error_plot_has_a_point_per_step(report):
    page, _, _ = report
    assert len(page.polylines["position"]) == 12
    assert len(page.polylines["heading"]) == 12


@pytest.mark.skipif(shutil.which("chromium") is None, reason="chromium is not installed")
def test_chromium_renders_the_page_without_console_errors(report, tmp_path):
    _, _, out = report
    shot = tmp_path / "report.png"
    done = subprocess.run(
        ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         "--enable-logging=stderr", "--window-size=1200,1900", f"--screenshot={shot}",
         (out / "report.html").as_uri()],
        capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "CONSOLE" not in done.stderr and "Uncaught" not in done.stderr, done.stderr
    png = shot.read_bytes()
    assert struct.unpack(">II", png[16:24]) == (1200, 1900)
    assert len(png) > 50_000, "a blank page compresses to a few kilobytes"
