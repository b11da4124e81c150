"""User text (aircraft, condition and file names, messages) made safe for every report format. One place.

A name comes from a file the gate did not write: it may hold a newline (which could
forge a "passed" line or a ``::stop-commands::`` line in a CI log), an ANSI escape,
other control characters, lone surrogates (``os.fsdecode`` turns a file name's
non-UTF-8 bytes into U+DC80..U+DCFF) or characters XML 1.0 cannot hold.

- ``printable``: control characters, bidirectional overrides and lone surrogates
  written as visible escapes (``\\n``, ``\\x1b``, ``\\u202e``; a surrogate-escaped
  byte as ``\\xNN``), for the table, stderr and any one-line field.
- ``xml_text``: what XML 1.0 allows (Char production, W3C XML 1.0 section 2.2),
  the rest escaped as ``printable`` does; keeps tab and newline.
- ``github_data`` / ``github_property``: GitHub's workflow-command escaping
  (``%`` ``%25``, CR ``%0D``, LF ``%0A``; in properties also ``:`` ``%3A`` and
  ``,`` ``%2C``) after ``printable`` for the other control characters.
- ``spreadsheet_cell``: a CSV cell a spreadsheet never runs as a formula (OWASP, CSV injection): a
  leading ``=``, ``+``, ``-``, ``@``, tab or CR gets a ``'`` before it, a number excepted.
- ``json_safe``: every string in a JSON-ready value with lone surrogates escaped,
  so ``json.dumps(..., ensure_ascii=False)`` always encodes to valid UTF-8 (the
  JSON report and the diff's JSON apply it to the document they encode).
"""

from __future__ import annotations

import functools
import re

_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}
# C0 and C1 controls, DEL, bidirectional embeddings/overrides/isolates, line and paragraph separators,
# and every lone surrogate.
# Compiled when first used (the character classes cost milliseconds to compile; most runs need one or none).
_UNSAFE = "[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069\ud800-\udfff]"
_SURROGATE = "[\ud800-\udfff]"
_NOT_XML = "[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]"
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?inf|nan"


@functools.cache
def _pattern(text: str) -> re.Pattern:
    return re.compile(text)


def _escape(match: re.Match) -> str:
    char = match.group()
    if char in _NAMED:
        return _NAMED[char]
    code = ord(char)
    if 0xDC80 <= code <= 0xDCFF:  # a byte that os.fsdecode could not decode (surrogateescape)
        return f"\\x{code - 0xDC00:02x}"
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def printable(text) -> str:
    """``text`` on one line with every control character visible as an escape."""
    return _pattern(_UNSAFE).sub(_escape, str(text))


def no_surrogates(text) -> str:
    """``text`` with lone surrogates escaped (valid UTF-8 once encoded); other characters kept."""
    text = str(text)
    try:
        text.encode("utf-8")  # no lone surrogate: as it is (the pattern is compiled only for one that has)
    except UnicodeEncodeError:
        return _pattern(_SURROGATE).sub(_escape, text)
    return text


def xml_text(text) -> str:
    """``text`` with every character XML 1.0 forbids escaped visibly; tab, newline and CR kept."""
    return _pattern(_NOT_XML).sub(_escape, str(text))


def xml_attribute(text) -> str:
    """An XML attribute value: one line (``printable``), so no parser normalises a newline away."""
    return printable(text)


def github_data(text) -> str:
    """A workflow-command message: ``%``, CR and LF escaped as GitHub reads them; other controls visible."""
    text = str(text).replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    return printable(text)


def github_property(text) -> str:
    """A workflow-command property value (file, title): as ``github_data``, and ``:`` and ``,`` escaped."""
    return github_data(text).replace(":", "%3A").replace(",", "%2C")


def spreadsheet_cell(text) -> str:
    """``text`` as a CSV cell no spreadsheet evaluates: a ``'`` before a leading ``=``, ``+``, ``-``, ``@``, tab
    or CR (OWASP's CSV-injection advice), unless the whole cell is a number (``-0.5``, ``-1e-3``, ``-inf``)."""
    text = str(text)
    if text.startswith(_FORMULA_START) and not _pattern(_NUMBER).fullmatch(text):
        return "'" + text
    return text


def json_safe(value):
    """``value`` (dicts, lists, strings, numbers) with every string and key passed through ``no_surrogates``, and
    every negative zero made 0.0 (a report never shows -0.0)."""
    if isinstance(value, str):
        return no_surrogates(value)
    if isinstance(value, float):
        return value + 0.0
    if isinstance(value, dict):
        return {json_safe(k): json_safe(v) for k, v in value.items()}
    if type(value) is list or type(value) is tuple:
        return [json_safe(v) for v in value]
    return value  # a number, None, or a lazily built array whose items are made safe as they are made
