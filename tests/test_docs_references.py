"""The code's references point at the contract in docs/: every `docs/NAME.md §N` in src/ names a document that
exists and a heading of it that carries §N (so a renumbered or moved section fails here, not in a reader's hands).
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REFERENCE = re.compile(r"docs/([a-z-]+\.md)\s+((?:§\d+(?:\.\d+)?(?:,\s*|\s+and\s+)?)+)")


def _headings(document: Path) -> set[str]:
    return {
        number
        for line in document.read_text("utf-8").splitlines()
        if line.startswith("#")
        for number in re.findall(r"§(\d+(?:\.\d+)?)", line)
    }


def test_every_reference_in_the_code_names_a_section_of_a_document():
    found = 0
    for path in sorted((ROOT / "src" / "stabcheck").rglob("*.py")):
        for match in REFERENCE.finditer(path.read_text("utf-8")):
            document = ROOT / "docs" / match.group(1)
            assert document.is_file(), f"{path}: {match.group(0)!r}: no such document"
            for number in re.findall(r"§(\d+(?:\.\d+)?)", match.group(2)):
                assert number in _headings(document), f"{path}: {match.group(0)!r}: no heading §{number}"
                found += 1
    assert found > 100  # the code's references (about 140) were found, so the pattern still reads them


def test_the_index_maps_every_section_to_its_document_and_the_code_cites_no_outside_file():
    index = (ROOT / "docs" / "contract.md").read_text("utf-8")
    for name in ("physics.md", "file-format.md", "rules.md", "output.md", "envelopes.md"):
        assert f"]({name})" in index
    # Three messages a user sees still say SPEC: outputs do not change in this release.
    kept = ("(SPEC section 5)", "(SPEC section 7)", "(SPEC 1.6)")
    for path in sorted((ROOT / "src" / "stabcheck").rglob("*.py")):
        text = path.read_text("utf-8")
        for message in kept:
            text = text.replace(message, "")
        assert "SPEC" not in text, path
