"""Only regular files are read, up to a limit (stabcheck.io.safe_files), for aircraft and configuration files."""

from __future__ import annotations

import os
import threading

import pytest

from stabcheck.config import ConfigError, load_config
from stabcheck.io.aircraft_file import InputError, load_file
from stabcheck.io.safe_files import UnsafeFileError, read_regular_file


def within(seconds: float, function, *args):
    """function(*args) on a thread; fails the test (instead of hanging it) when it has not returned in time."""
    outcome: dict = {}

    def target():
        try:
            outcome["value"] = function(*args)
        except BaseException as exc:
            outcome["error"] = exc

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    thread.join(seconds)
    assert not thread.is_alive(), f"{function.__name__} blocked for more than {seconds} s"
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def test_a_regular_file_is_read_whole(tmp_path):
    path = tmp_path / "a.yaml"
    path.write_bytes(b"x" * 100)
    assert read_regular_file(path, 100) == b"x" * 100


def test_one_byte_over_the_limit_is_refused(tmp_path):
    path = tmp_path / "a.yaml"
    path.write_bytes(b"x" * 101)
    with pytest.raises(UnsafeFileError, match="larger than 0 kB"):
        read_regular_file(path, 100)


@pytest.mark.parametrize(
    "path, kind", [("/dev/zero", "a character device"), ("/dev/null", "a character device"), ("/", "a directory")]
)
def test_devices_and_directories_are_refused_at_once(path, kind):
    with pytest.raises(UnsafeFileError) as info:
        within(5, read_regular_file, path, 1000)
    assert info.value.reason == f"{kind}, not a regular file"


def test_a_fifo_without_a_writer_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with pytest.raises(UnsafeFileError, match=r"a named pipe \(FIFO\), not a regular file"):
        within(5, read_regular_file, fifo, 1000)


def test_the_aircraft_loader_and_the_configuration_use_it(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with pytest.raises(InputError) as info:
        within(5, load_file, fifo)
    assert str(info.value) == f"{fifo}: a named pipe (FIFO), not a regular file"
    with pytest.raises(ConfigError) as config:
        within(5, load_config, (), str(fifo))
    assert str(config.value) == f"{fifo}: cannot read the configuration: a named pipe (FIFO), not a regular file"
    with pytest.raises(ConfigError, match="a character device, not a regular file"):
        within(5, load_config, (), "/dev/zero")


def test_an_endless_configuration_is_cut_at_the_limit(tmp_path):
    path = tmp_path / "stabcheck.yaml"
    path.write_text("# padding\n" * 110_000)
    with pytest.raises(ConfigError, match="cannot read the configuration: file is larger than 1000 kB"):
        load_config((), str(path))
