"""The README's pictures: docs/make_pictures.py still makes them, the same set the README shows, small valid PNGs.

"Current": with the matplotlib version that made the committed pictures (PNG tEXt "Software"), the
pictures made now must have the same pixels — a moved line changes about 0.05 % of them, so no
tolerance would do; with another version (anti-aliasing and text placement differ) each must at
least render at the committed size in pixels to within 10 %.
"""

from __future__ import annotations

import os
import re
import struct
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")

from tests.conftest import ROOT, nonempty

DOCS = ROOT / "docs"
PNG = b"\x89PNG\r\n\x1a\n"
MAX_BYTES = 80_000


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) [px] from the IHDR chunk, which the PNG specification puts first."""
    assert data[:8] == PNG and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def made_by(data: bytes) -> str | None:
    """The PNG's tEXt "Software" value (matplotlib writes "Matplotlib version3.11.2, https://matplotlib.org/")."""
    match = re.search(rb"tEXtSoftware\x00([^\x00]*?)(?:, https|\x00)", data)
    return match.group(1).decode("latin-1") if match else None


def readme_pictures() -> set[str]:
    text = (ROOT / "README.md").read_text("utf-8")
    return set(re.findall(r"!\[[^\]]*\]\(docs/([^)]+\.png)\)", text))


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pictures")
    subprocess.run(
        [sys.executable, str(DOCS / "make_pictures.py"), str(folder)],
        check=True,
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        timeout=300,
    )
    return folder


@pytest.mark.slow
def test_the_script_writes_the_pictures_the_readme_shows(made):
    written = {p.name for p in made.iterdir()}
    committed = {p.name for p in DOCS.glob("*.png")}
    assert written == committed == readme_pictures()
    assert len(written) == 4  # pole map, lateral map, CAP chart, response


@pytest.mark.slow
@pytest.mark.parametrize("name", nonempty(sorted(p.name for p in DOCS.glob("*.png")), "committed pictures"))
def test_each_picture_is_a_small_valid_png_like_the_committed_one(made, name):
    import matplotlib
    import matplotlib.image

    new, old = (made / name).read_bytes(), (DOCS / name).read_bytes()
    assert len(new) < MAX_BYTES and len(old) < MAX_BYTES
    (w1, h1), (w0, h0) = png_size(new), png_size(old)
    assert abs(w1 - w0) <= 0.1 * w0 and abs(h1 - h0) <= 0.1 * h0, "regenerate with: python docs/make_pictures.py"
    if made_by(old) == made_by(new) == f"Matplotlib version{matplotlib.__version__}":
        a, b = matplotlib.image.imread(made / name), matplotlib.image.imread(DOCS / name)
        assert a.shape == b.shape and (a == b).all(), "docs picture out of date: python docs/make_pictures.py"
