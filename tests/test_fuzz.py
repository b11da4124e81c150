"""Property tests: random mutations of the valid reference files never crash the gate.

Mutations (Hypothesis): drop a key, change a number's type, insert an unknown key,
truncate the text, duplicate a line. Always: exit code 0, 1 or 2 and no traceback
on stderr. When a required value was lost (a required key dropped, a number made
a non-number, an unknown or duplicate key): exit 2. When the file is accepted,
the shipped JSON Schema accepts it too (the schema is never stricter than the gate).
"""

from __future__ import annotations

import re

import jsonschema
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stabcheck import vocabulary
from stabcheck.io.schema import schema
from stabcheck.io.yaml12 import load
from tests.conftest import REFERENCE

FILES = [REFERENCE / n for n in ("etkin-747-cruise.yaml", "navion-nelson.yaml", "nt33a-approach.yaml")]
TEXTS = [p.read_text() for p in FILES]
VALIDATOR = jsonschema.Draft202012Validator(schema())
# Keys whose absence the file format allows (defaults, or a motion's optional derivatives).
OPTIONAL = {"source", "units", "class", "name", "axes", "gamma0", "CL", "g", "E", "category", "CLa", "primed"}
for (_lr, lon_opt), (_tr, lat_opt), _other in vocabulary.BLOCK_KEYS.values():
    OPTIONAL.update(lon_opt + lat_opt)
SETTINGS = settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
GARBAGE = st.one_of(
    st.booleans(),
    st.none(),
    st.text(max_size=8),
    st.lists(st.integers(), max_size=2),
    st.dictionaries(st.sampled_from(["x", "V"]), st.integers(), max_size=1),
)


def paths(data, prefix=()):
    """Every key path in the document (mapping entries and sequence items)."""
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for key, value in items:
        yield prefix + (key,)
        yield from paths(value, prefix + (key,))


def get(data, path):
    for part in path:
        data = data[part]
    return data


def run(run_cli, tmp_path, text: str):
    path = tmp_path / "mutant.yaml"
    path.write_text(text)
    result = run_cli("--format", "json", path)
    assert result.exit_code in (0, 1, 2), result.stderr
    assert "Traceback" not in result.stderr
    if result.exit_code in (0, 1):
        assert VALIDATOR.is_valid(load(text).data), "the schema rejects a file the validator accepts"
    return result.exit_code


def dump(data) -> str:
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


@SETTINGS
@given(index=st.sampled_from(range(len(FILES))), choice=st.randoms(use_true_random=False))
def test_drop_a_key(run_cli, tmp_path, index, choice):
    data = load(TEXTS[index]).data
    path = choice.choice([p for p in paths(data) if isinstance(p[-1], str)])
    del get(data, path[:-1])[path[-1]]
    code = run(run_cli, tmp_path, dump(data))
    if path[-1] not in OPTIONAL:
        assert code == 2, f"dropping {path} was accepted"


@SETTINGS
@given(index=st.sampled_from(range(len(FILES))), choice=st.randoms(use_true_random=False), garbage=GARBAGE)
def test_change_a_number_to_another_type(run_cli, tmp_path, index, choice, garbage):
    data = load(TEXTS[index]).data
    numbers = [p for p in paths(data) if isinstance(get(data, p), (int, float)) and not isinstance(get(data, p), bool)]
    path = choice.choice(numbers)
    get(data, path[:-1])[path[-1]] = garbage
    assert run(run_cli, tmp_path, dump(data)) == 2, f"{path} = {garbage!r} was accepted"


@SETTINGS
@given(
    index=st.sampled_from(range(len(FILES))),
    choice=st.randoms(use_true_random=False),
    key=st.text(min_size=1, max_size=10),
    value=GARBAGE,
)
def test_insert_an_unknown_key(run_cli, tmp_path, index, choice, key, value):
    data = load(TEXTS[index]).data
    mappings = [()] + [p for p in paths(data) if isinstance(get(data, p), dict)]
    target = get(data, choice.choice(mappings))
    if key in target:
        return
    target[key] = value
    assert run(run_cli, tmp_path, dump(data)) == 2


@SETTINGS
@given(index=st.sampled_from(range(len(FILES))), cut=st.floats(0, 1))
def test_truncate(run_cli, tmp_path, index, cut):
    text = TEXTS[index]
    run(run_cli, tmp_path, text[: int(cut * len(text))])


@SETTINGS
@given(index=st.sampled_from(range(len(FILES))), choice=st.randoms(use_true_random=False))
def test_duplicate_a_key_line(run_cli, tmp_path, index, choice):
    lines = TEXTS[index].splitlines(keepends=True)
    candidates = [i for i, line in enumerate(lines) if re.match(r"^ *[A-Za-z]\w*: \S", line)]
    i = choice.choice(candidates)
    assert run(run_cli, tmp_path, "".join(lines[: i + 1] + lines[i:])) == 2


@SETTINGS
@given(data=st.data())
def test_arbitrary_text_never_crashes(run_cli, tmp_path, data):
    text = data.draw(st.text(alphabet=st.characters(codec="utf-8"), max_size=200))
    run(run_cli, tmp_path, text)
