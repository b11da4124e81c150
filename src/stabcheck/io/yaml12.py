"""Read YAML text into plain values and the line and column of every key path.

The aircraft files are read with the YAML 1.2 core schema: ``2.47e7``, ``1e6``
and ``-3E-4`` are numbers, ``yes``/``no`` are strings, ``.nan`` and ``.inf``
are numbers (which the validator then rejects). No Python object is ever
constructed: the composed node tree is converted by hand, so duplicate keys,
unknown tags and alias bombs are caught here.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode
from yaml.parser import Parser
from yaml.reader import Reader
from yaml.resolver import BaseResolver
from yaml.scanner import Scanner

MAX_NODES = 250_000
MAX_DEPTH = 50
MAX_INT_DIGITS = 400  # a float holds at most about 1.8e308

_NULL = "tag:yaml.org,2002:null"
_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_STR = "tag:yaml.org,2002:str"
_MAP = "tag:yaml.org,2002:map"
_SEQ = "tag:yaml.org,2002:seq"


class YamlError(Exception):
    """A file that is not YAML stabcheck can read; carries the 1-based line and column."""

    def __init__(self, message: str, line: int | None = None, column: int | None = None):
        super().__init__(message)
        self.message = message
        self.line = line
        self.column = column


class _CoreResolver(BaseResolver):
    """The YAML 1.2 core schema's implicit tags (yaml.org/spec/1.2.2, section 10.3)."""


# The core schema's scalar forms; an explicitly tagged scalar (``!!float "abc"``) must match its tag's form too.
_FORMS = {
    _NULL: re.compile(r"^(?:~|null|Null|NULL|)$"),
    _BOOL: re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    _INT: re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$"),
    _FLOAT: re.compile(
        r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
        r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
    ),
}
_CoreResolver.yaml_implicit_resolvers = {}
_CoreResolver.add_implicit_resolver(_NULL, _FORMS[_NULL], ["~", "n", "N", ""])
_CoreResolver.add_implicit_resolver(_BOOL, _FORMS[_BOOL], list("tTfF"))
_CoreResolver.add_implicit_resolver(_INT, _FORMS[_INT], list("-+0123456789"))
_CoreResolver.add_implicit_resolver(_FLOAT, _FORMS[_FLOAT], list("-+.0123456789"))


class _PureLoader(Reader, Scanner, Parser, Composer, _CoreResolver):
    def __init__(self, stream: str | bytes) -> None:
        Reader.__init__(self, stream)
        Scanner.__init__(self)
        Parser.__init__(self)
        Composer.__init__(self)
        _CoreResolver.__init__(self)


_Loader: type[_PureLoader | _CLoader]
try:  # libyaml's parser, where PyYAML was built with it: about three times faster on large files
    from yaml._yaml import CParser

    class _CLoader(CParser, _CoreResolver):
        def __init__(self, stream: str | bytes) -> None:
            CParser.__init__(self, stream)
            _CoreResolver.__init__(self)

    _Loader = _CLoader
except ImportError:  # pragma: no cover - depends on how PyYAML was built
    _Loader = _PureLoader

Loader = _Loader  # composes nodes with the core schema's tags and constructs nothing (the walk reads keys with it)


@dataclass(frozen=True, slots=True)
class Document:
    """Plain values of a YAML document and ``marks[path] = (line, column)``, 1-based.

    A path is a tuple of mapping keys and sequence indices; a mapping entry's mark
    is that of its key, a sequence item's that of the item.
    """

    data: Any  # whatever the document holds: dict, list, str, int, float, bool or None, checked by its reader
    marks: dict

    def mark(self, path: tuple) -> tuple[int | None, int | None]:
        """The mark of ``path`` or of its nearest ancestor that has one."""
        path = tuple(path)
        while path:
            if path in self.marks:
                return self.marks[path]
            path = path[:-1]
        return self.marks.get((), (None, None))


# How each tag is named and what it takes, for the message on a tagged scalar that does not match its form.
_TAG_WORDS = {
    _NULL: ("!!null", "null, Null, NULL, ~ or nothing"),
    _BOOL: ("!!bool", "only true or false"),
    _INT: ("!!int", "an integer (decimal, 0o octal or 0x hexadecimal)"),
    _FLOAT: ("!!float", "a number (for example 2.47e7, 12, .inf or .nan)"),
}


def _check_tagged(node: ScalarNode) -> None:
    """A scalar whose tag is null, bool, int or float must be written in that tag's core-schema form.

    Plain scalars were resolved by the same forms, so only an explicit tag (``!!bool "yes"``,
    ``!!int "12.5"``) can fail here; ``!!float`` also takes the integer forms (YAML 1.2.2, 10.3.2).
    """
    form = _FORMS.get(node.tag)
    if form is None:
        return
    if form.match(node.value) or (node.tag == _FLOAT and _FORMS[_INT].match(node.value)):
        return
    word, expected = _TAG_WORDS[node.tag]
    raise YamlError(
        f"{word} {node.value!r} is not valid YAML 1.2: {word} takes {expected}",
        node.start_mark.line + 1,
        node.start_mark.column + 1,
    )


def _scalar(node: ScalarNode) -> Any:
    value = node.value
    _check_tagged(node)
    if node.tag == _NULL:
        return None
    if node.tag == _BOOL:
        return value.lower() == "true"
    if node.tag == _INT:
        base, digits = {"0o": (8, value[2:]), "0x": (16, value[2:])}.get(value[:2], (10, value))
        if len(digits) > MAX_INT_DIGITS:  # beyond any float; int() would refuse or take long
            return -math.inf if value.startswith("-") else math.inf
        return int(digits, base)
    if node.tag == _FLOAT:
        lowered = value.lower()
        if lowered.endswith("nan"):
            return math.nan
        if lowered.endswith("inf"):
            return -math.inf if value.startswith("-") else math.inf
        return float(value)
    if node.tag == _STR:
        return value
    raise YamlError(f"unsupported tag {node.tag!r}", node.start_mark.line + 1, node.start_mark.column + 1)


class _Converter:
    """Node graph to plain values; load() has bounded its size and depth first."""

    def __init__(self) -> None:
        self.marks: dict = {}

    def convert(self, node: Node, path: tuple) -> Any:
        if isinstance(node, ScalarNode):
            return _scalar(node)
        if isinstance(node, SequenceNode):
            if node.tag != _SEQ:
                raise YamlError(f"unsupported tag {node.tag!r}", node.start_mark.line + 1, node.start_mark.column + 1)
            items = []
            for index, child in enumerate(node.value):
                self.marks[path + (index,)] = (child.start_mark.line + 1, child.start_mark.column + 1)
                items.append(self.convert(child, path + (index,)))
            return items
        if isinstance(node, MappingNode):
            if node.tag != _MAP:
                raise YamlError(f"unsupported tag {node.tag!r}", node.start_mark.line + 1, node.start_mark.column + 1)
            mapping: dict = self._merged(node, path)
            explicit: set = set()
            for key_node, value_node in node.value:
                if _is_merge_key(key_node):
                    continue
                line, column = key_node.start_mark.line + 1, key_node.start_mark.column + 1
                if not isinstance(key_node, ScalarNode):
                    raise YamlError("a mapping key must be a plain word", line, column)
                key = _scalar(key_node)
                if not isinstance(key, str):
                    key = key_node.value
                if key in explicit:
                    first = self.marks[path + (key,)][0]
                    raise YamlError(f"duplicate key {key!r} (first on line {first})", line, column)
                if key in mapping:  # given explicitly over a merged value: the explicit one wins
                    self._forget(path + (key,))
                explicit.add(key)
                self.marks[path + (key,)] = (line, column)
                mapping[key] = self.convert(value_node, path + (key,))
            return mapping
        raise YamlError("unsupported YAML node")  # pragma: no cover - the composer makes no other kind

    def _merged(self, node: MappingNode, path: tuple) -> dict:
        """The entries a mapping takes from its merge keys (``<<: *base`` or ``<<: [*a, *b]``).

        YAML merge key semantics (yaml.org/type/merge.html): the mapping's own keys win over
        merged ones, and of several merged mappings the earlier wins. A merged value keeps the
        line and column where it is written (in the anchored mapping).
        """
        merged: dict = {}
        for key_node, value_node in node.value:
            if not _is_merge_key(key_node):
                continue
            line, column = key_node.start_mark.line + 1, key_node.start_mark.column + 1
            sources = value_node.value if isinstance(value_node, SequenceNode) else [value_node]
            if not sources or not all(isinstance(n, MappingNode) for n in sources):
                raise YamlError("a merge key (<<) takes a mapping or a list of mappings, such as *base", line, column)
            for source in reversed(sources):  # the earlier source wins, so it is applied last
                for key, value in self.convert(source, path).items():
                    merged[key] = value
        return merged

    def _forget(self, path: tuple) -> None:
        """Drop the marks of ``path`` and everything under it (a merged value being replaced)."""
        for known in [p for p in self.marks if p[: len(path)] == path]:
            del self.marks[known]


def _is_merge_key(node: Node) -> bool:
    """A plain (unquoted) ``<<`` key: YAML's merge key."""
    return isinstance(node, ScalarNode) and node.value == "<<" and not node.style  # libyaml: "", pure: None


def _expanded_size(node: Node, memo: dict, depth: int = 0) -> int:
    """How many values ``node`` stands for with every alias expanded, counted on the shared
    node graph (each node once), so an alias bomb is measured without being expanded."""
    key = id(node)
    if key in memo:
        if memo[key] is None:  # reached again while being counted: an alias to an enclosing node
            raise YamlError(
                "a YAML alias refers to a node that contains it", node.start_mark.line + 1, node.start_mark.column + 1
            )
        return memo[key]
    if depth > MAX_DEPTH:
        raise YamlError(
            f"document nested more than {MAX_DEPTH} levels deep", node.start_mark.line + 1, node.start_mark.column + 1
        )
    memo[key] = None
    size = 1
    if isinstance(node, SequenceNode):
        size += sum(_expanded_size(child, memo, depth + 1) for child in node.value)
    elif isinstance(node, MappingNode):
        size += sum(_expanded_size(k, memo, depth + 1) + _expanded_size(v, memo, depth + 1) for k, v in node.value)
    memo[key] = min(size, MAX_NODES + 1)
    return memo[key]


def load(text: str) -> Document:
    """Parse one YAML document. Raises YamlError with line and column on any problem."""
    loader = None
    try:
        loader = _Loader(text)
        node = loader.get_single_node()
    except yaml.reader.ReaderError as exc:  # control characters and other unreadable text
        position = min(exc.position, len(text))
        line = text.count("\n", 0, position) + 1
        column = position - (text.rfind("\n", 0, position) + 1) + 1
        message = f"YAML syntax error: control character #x{exc.character:04x} is not allowed"
        raise YamlError(message, line, column) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "invalid YAML"
        if mark is None:
            raise YamlError(f"YAML syntax error: {problem}") from None
        raise YamlError(f"YAML syntax error: {problem}", mark.line + 1, mark.column + 1) from None
    except yaml.YAMLError as exc:
        raise YamlError(f"YAML error: {exc}") from None
    finally:
        if loader is not None:
            loader.dispose()
    if node is None:
        raise YamlError("the file is empty", 1, 1)
    if _expanded_size(node, {}) > MAX_NODES:
        raise YamlError(
            f"document too large: more than {MAX_NODES} values with aliases expanded",
            node.start_mark.line + 1,
            node.start_mark.column + 1,
        )
    converter = _Converter()
    converter.marks[()] = (node.start_mark.line + 1, node.start_mark.column + 1)
    data = converter.convert(node, ())
    return Document(data, converter.marks)
