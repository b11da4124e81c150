"""Command-line paths to the aircraft files to check: files as given, directories searched.

The rules, each visible in the ``WalkResult`` so the command can print them:

- A path named on the command line is taken as given (a file is checked whatever
  its name; a directory is entered even when hidden); ``-`` (stdin) passes through.
- In a directory, files whose name ends in ``.yaml`` or ``.yml`` in any case
  (``*.YAML``, ``*.Yml``) are candidates; sub-folders are searched recursively and
  symbolic links are followed. The result is sorted.
- Not entered, and counted in ``excluded``: any file or folder whose name starts
  with ``.`` (``.git``, ``.venv``, ``.stabcheck.yaml``), the folders ``venv``,
  ``env``, ``node_modules``, ``__pycache__``, ``site-packages`` and any folder
  holding a ``pyvenv.cfg`` (a virtual environment), and whatever an ``exclude``
  glob matches (against the path relative to the argument, in ``/`` form, or the
  bare name).
- A candidate whose first ``HEAD_BYTES`` bytes show top-level keys but no
  top-level ``stabcheck:`` key is listed in ``skipped`` with the reason (a
  ``stabcheck.yaml`` configuration, or "not an aircraft file (no `stabcheck:`
  key)"). A file that has ``stabcheck:`` at its top is never skipped; one whose
  head shows no key at all (only comments, a flow mapping, text that is not UTF-8)
  is checked, so it fails loudly rather than being dropped.
- Errors (the command exits 2), each naming the path: a folder that cannot be
  listed, a candidate that cannot be read, a dangling symbolic link or a FIFO,
  device or socket with a candidate's name, a symbolic link that leads back into
  a folder being searched (a loop), and a named directory in which nothing is
  left to check.
"""

from __future__ import annotations

import fnmatch
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from stabcheck.io.safe_files import UnsafeFileError, read_head

SUFFIXES = (".yaml", ".yml")
NOT_ENTERED = ("venv", "env", "node_modules", "__pycache__", "site-packages")
CONFIG_NAMES = ("stabcheck.yaml",)
HEAD_BYTES = 16_384
STDIN = "-"
SKIP_CONFIG = "configuration file (stabcheck.yaml), not an aircraft file"
SKIP_NOT_AIRCRAFT = "not an aircraft file (no `stabcheck:` key)"

# A top-level mapping key at column 0 (optionally quoted, after an optional `--- `), and the stabcheck key.
_TOP_KEY = re.compile(r"^(?:---[ \t]+)?(?:\"[^\"\n]*\"|'[^'\n]*'|[^\s#\-?:{\[][^:\n]*?)[ \t]*:(?:[ \t]|$)", re.M)
_STABCHECK_KEY = re.compile(r"^(?:---[ \t]+)?[\"']?stabcheck[\"']?[ \t]*:", re.M)


@dataclass(frozen=True, slots=True)
class WalkEntry:
    """One path to report: an aircraft file to check (``error`` None) or a path that could not be walked."""

    path: str
    error: str | None = None


@dataclass(frozen=True, slots=True)
class WalkResult:
    """``entries`` in order (files to check and walk errors), ``skipped`` (path, reason), ``excluded`` paths."""

    entries: tuple[WalkEntry, ...] = ()
    skipped: tuple[tuple[str, str], ...] = ()
    excluded: tuple[str, ...] = ()

    @property
    def files(self) -> tuple[str, ...]:
        return tuple(e.path for e in self.entries if e.error is None)

    @property
    def errors(self) -> tuple[WalkEntry, ...]:
        return tuple(e for e in self.entries if e.error is not None)


def is_candidate(name: str) -> bool:
    """Whether a file name has an aircraft file's suffix, in any case."""
    return name.lower().endswith(SUFFIXES)


def skip_reason(head: bytes, name: str) -> str | None:
    """Why a walked candidate is not an aircraft file, from its first bytes; None when it must be checked."""
    try:
        text = head.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        if exc.start < len(head) - 4:  # not a multi-byte character cut by the head's end: check it, loudly
            return None
        text = head[: exc.start].decode("utf-8-sig")
    if _STABCHECK_KEY.search(text):
        return None
    if not _TOP_KEY.search(text):
        return None  # no top-level key seen: cannot tell, so it is checked
    return SKIP_CONFIG if name in CONFIG_NAMES else SKIP_NOT_AIRCRAFT


def _excluded(name: str, relative: str, exclude: tuple[str, ...]) -> bool:
    return any(fnmatch.fnmatchcase(relative, g) or fnmatch.fnmatchcase(name, g) for g in exclude)


def _not_entered(path: str, name: str) -> bool:
    return name.startswith(".") or name in NOT_ENTERED or os.path.isfile(os.path.join(path, "pyvenv.cfg"))


class _Walker:
    def __init__(self, root: str, exclude: tuple[str, ...]):
        self.root = root
        self.exclude = exclude
        self.entries: list[WalkEntry] = []
        self.skipped: list[tuple[str, str]] = []
        self.excluded: list[str] = []
        self.visited: set[tuple[int, int]] = set()

    def relative(self, path: str) -> str:
        return PurePosixPath(Path(os.path.relpath(path, self.root))).as_posix()

    def walk(self, folder: str, chain: tuple[tuple[int, int], ...]) -> None:
        try:
            with os.scandir(folder) as iterator:
                children = sorted(iterator, key=lambda e: e.name)
        except OSError as exc:
            self.entries.append(WalkEntry(folder, f"cannot list the folder: {exc.strerror or exc}"))
            return
        for entry in children:
            self.visit(entry, chain)

    def visit(self, entry: os.DirEntry, chain: tuple[tuple[int, int], ...]) -> None:
        path, name = entry.path, entry.name
        try:
            info = os.stat(path)  # follows symbolic links
        except FileNotFoundError:
            if entry.is_symlink() and is_candidate(name):
                self.entries.append(WalkEntry(path, "dangling symbolic link (its target does not exist)"))
            return
        except OSError as exc:
            if entry.is_symlink():
                self.entries.append(WalkEntry(path, f"symbolic link cannot be followed: {exc.strerror or exc}"))
            elif is_candidate(name):
                self.entries.append(WalkEntry(path, f"cannot read the file: {exc.strerror or exc}"))
            return
        if stat.S_ISDIR(info.st_mode):
            self.folder(path, name, info, chain)
        elif is_candidate(name):
            self.candidate(path, name, info)

    def folder(self, path: str, name: str, info: os.stat_result, chain: tuple[tuple[int, int], ...]) -> None:
        if _not_entered(path, name) or _excluded(name, self.relative(path), self.exclude):
            self.excluded.append(path)
            return
        key = (info.st_dev, info.st_ino)
        if key in chain:
            self.entries.append(WalkEntry(path, "symbolic link loop: leads back into a folder being searched"))
            return
        if key in self.visited:  # reached again through another link: searched once
            self.skipped.append((path, "folder already searched through another path"))
            return
        self.visited.add(key)
        self.walk(path, (*chain, key))

    def candidate(self, path: str, name: str, info: os.stat_result) -> None:
        if name.startswith(".") or _excluded(name, self.relative(path), self.exclude):
            self.excluded.append(path)
            return
        if not stat.S_ISREG(info.st_mode):
            kind = "a named pipe (FIFO)" if stat.S_ISFIFO(info.st_mode) else "a device or socket"
            self.entries.append(WalkEntry(path, f"{kind}, not a regular file"))
            return
        try:
            head = read_head(path, HEAD_BYTES)
        except UnsafeFileError as exc:
            self.entries.append(WalkEntry(path, exc.reason))
            return
        except OSError as exc:
            self.entries.append(WalkEntry(path, f"cannot read the file: {exc.strerror or exc}"))
            return
        reason = skip_reason(head, name)
        if reason is None:
            self.entries.append(WalkEntry(path))
        else:
            self.skipped.append((path, reason))


def _sort_key(entry: WalkEntry) -> tuple:
    return Path(entry.path).parts


def expand_paths(paths, exclude: tuple[str, ...] = ()) -> WalkResult:
    """Files as given and each directory's aircraft files (recursively, sorted); see the module's rules.

    A named directory in which no aircraft file is found (and nothing failed) is an error of its own.
    """
    entries: list[WalkEntry] = []
    skipped: list[tuple[str, str]] = []
    excluded: list[str] = []
    for given in paths:
        name = os.fspath(given)
        if name == STDIN or not os.path.isdir(name):
            entries.append(WalkEntry(name))
            continue
        walker = _Walker(name, tuple(exclude))
        info = os.stat(name)
        walker.visited.add((info.st_dev, info.st_ino))
        walker.walk(name, ((info.st_dev, info.st_ino),))
        if not walker.entries:
            entries.append(WalkEntry(name, _empty_message(walker)))
        entries.extend(sorted(walker.entries, key=_sort_key))
        skipped.extend(sorted(walker.skipped))
        excluded.extend(sorted(walker.excluded))
    return WalkResult(tuple(entries), tuple(skipped), tuple(excluded))


def _empty_message(walker: _Walker) -> str:
    if not walker.skipped and not walker.excluded:
        return "directory holds no *.yaml or *.yml file"
    parts = []
    if walker.skipped:
        parts.append(f"{len(walker.skipped)} skipped as not aircraft files (no `stabcheck:` key)")
    if walker.excluded:
        parts.append(f"{len(walker.excluded)} excluded")
    return f"directory holds no aircraft file to check ({', '.join(parts)})"
