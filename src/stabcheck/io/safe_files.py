"""Read only regular files, and never more than a limit: a FIFO, a device or a directory is refused at once.

A CI gate must not hang on a named pipe (``open`` blocks until a writer comes) nor
fill memory from ``/dev/zero``. The file is opened with ``O_NONBLOCK`` (so opening a
FIFO returns at once), checked with ``fstat`` on the open descriptor (so a file
swapped between the check and the read cannot slip through), and read up to
``limit_bytes + 1`` bytes, so a file over the limit is known without reading it all.
"""

from __future__ import annotations

import os
import stat


class UnsafeFileError(OSError):
    """A path that is not a regular file, or a file larger than the limit. ``reason`` is a short phrase."""

    def __init__(self, path, reason: str):
        super().__init__(reason)
        self.path = os.fspath(path)
        self.reason = reason
        self.strerror = reason


def _kind(mode: int) -> str:
    """What a non-regular file is, in words."""
    for test, word in (
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a named pipe (FIFO)"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return word
    return "not a regular file"


def _open_regular(path) -> int:
    """A blocking descriptor of ``path``, opened without blocking and checked with fstat to be a regular file."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0) | getattr(os, "O_NOCTTY", 0)
    fd = os.open(path, flags)
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise UnsafeFileError(path, f"{_kind(mode)}, not a regular file")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
    except BaseException:
        os.close(fd)
        raise
    return fd


def read_regular_file(path, limit_bytes: int) -> bytes:
    """The bytes of ``path`` when it is a regular file of at most ``limit_bytes`` bytes.

    Raises UnsafeFileError (an OSError) for a directory, FIFO, device or socket, or
    when the file holds more than ``limit_bytes`` bytes; other OSErrors (missing,
    permission denied) pass through with their ``strerror``.
    """
    fd = _open_regular(path)
    chunks, size = [], 0
    try:
        while size <= limit_bytes:
            chunk = os.read(fd, min(1 << 20, limit_bytes + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(fd)
    if size > limit_bytes:
        raise UnsafeFileError(path, f"file is larger than {limit_bytes // 1000} kB")
    return b"".join(chunks)


def read_head(path, limit_bytes: int) -> bytes:
    """At most the first ``limit_bytes`` bytes of a regular file (to decide what it is); the same refusals."""
    fd = _open_regular(path)
    try:
        return os.read(fd, limit_bytes)
    finally:
        os.close(fd)
