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
- A candidate is read whole (up to the aircraft file's size limit) and composed as YAML, without
  constructing anything. It is listed in ``skipped`` with the reason (a ``stabcheck.yaml``
  configuration, or "not an aircraft file (no `stabcheck:` key)") only when it provably is not a
  design: every document in it is a mapping whose top-level keys are all plain strings, none of them
  ``stabcheck`` (however it is written: quoted, escaped, tagged, anchored, as an explicit ``? `` key)
  and no merge key ``<<``. Anything else is checked, so it fails loudly rather than being dropped: a
  file that does not parse, is empty, is not UTF-8, is over the size limit, or whose top level is not
  a mapping. A top-level key that looks like a misspelt ``stabcheck`` (``stabchek``, ``stabCheck``:
  at most two edits away, ignoring case) is an error with the suggestion, never a skip.
- Errors (the command exits 2), each naming the path: a folder that cannot be
  listed, a candidate that cannot be read, a dangling symbolic link or a FIFO,
  device or socket with a candidate's name, a symbolic link that leads back into
  a folder being searched (a loop), and a named directory in which nothing is
  left to check.
"""

from __future__ import annotations

import fnmatch
import os
import stat
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode

from stabcheck.io import yaml12
from stabcheck.io.safe_files import UnsafeFileError, read_regular_file

SUFFIXES = (".yaml", ".yml")
NOT_ENTERED = ("venv", "env", "node_modules", "__pycache__", "site-packages")
CONFIG_NAMES = ("stabcheck.yaml",)
MAX_CANDIDATE_BYTES = 1_000_000  # as large as an aircraft file may be
STDIN = "-"
SKIP_CONFIG = "configuration file (stabcheck.yaml), not an aircraft file"
SKIP_NOT_AIRCRAFT = "not an aircraft file (no `stabcheck:` key)"
KEY = "stabcheck"
_STRING_TAG = "tag:yaml.org,2002:str"
_MAP_TAG = "tag:yaml.org,2002:map"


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


class NearMissError(ValueError):
    """A top-level key that looks like a misspelt ``stabcheck``: the walk reports it instead of skipping."""


def _edit_distance(a: str, b: str) -> int:
    """Levenshtein distance (insertions, deletions, substitutions) between two short strings."""
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def looks_like_key(word: str) -> bool:
    """Whether ``word`` is ``stabcheck`` misspelt: another case, or at most two edits away."""
    return word != KEY and _edit_distance(word.lower(), KEY) <= 2


def _documents(text: str) -> list | None:
    """The composed documents of ``text`` (nodes only, nothing constructed); None when it is not YAML."""
    loader = yaml12.Loader(text)
    try:
        documents = []
        while loader.check_node():
            documents.append(loader.get_node())
        return documents
    except yaml.YAMLError:
        return None
    finally:
        loader.dispose()


def _keys_if_plain_mapping(node: Node | None) -> list[str] | None:
    """The top-level keys of a document that is a plain mapping of plain string keys; None otherwise."""
    if not isinstance(node, MappingNode) or node.tag != _MAP_TAG:
        return None
    keys = []
    for key, _value in node.value:
        if not isinstance(key, ScalarNode) or key.tag != _STRING_TAG or key.value == "<<":
            return None
        keys.append(key.value)
    return keys


def skip_reason(data: bytes, name: str) -> str | None:
    """Why a walked candidate is provably not an aircraft file; None when it must be checked.

    Decided on the composed YAML, never on a text pattern: see the module's rules. Raises NearMissError
    for a top-level key that looks like a misspelt ``stabcheck``.
    """
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return None
    documents = _documents(text)
    if not documents:
        return None
    for document in documents:
        keys = _keys_if_plain_mapping(document)
        if keys is None or KEY in keys:
            return None
        for key in keys:
            if looks_like_key(key):
                raise NearMissError(
                    f"top-level key {key!r} looks like a misspelt `{KEY}`: an aircraft file starts with "
                    f"`{KEY}: 1` (rename the key, or --exclude the file, if it is not an aircraft file)"
                )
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
            data = read_regular_file(path, MAX_CANDIDATE_BYTES)
        except UnsafeFileError as exc:
            self.entries.append(WalkEntry(path, exc.reason))
            return
        except OSError as exc:
            self.entries.append(WalkEntry(path, f"cannot read the file: {exc.strerror or exc}"))
            return
        try:
            reason = skip_reason(data, name)
        except NearMissError as exc:
            self.entries.append(WalkEntry(path, str(exc)))
            return
        if reason is None:
            self.entries.append(WalkEntry(path))
        else:
            self.skipped.append((path, reason))


def _sort_key(entry: WalkEntry) -> tuple:
    return Path(entry.path).parts


def expand_paths(paths: Iterable[str | os.PathLike[str]], exclude: tuple[str, ...] = ()) -> WalkResult:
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
