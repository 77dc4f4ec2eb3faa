"""Reading a user's file: regular files only, of a bounded size, in a named encoding.

Every reader of a file the user names (case, survey, set point, time series) goes through
:func:`read_bytes` (and :func:`read_text` for text formats) so that ``/dev/zero`` is refused
instead of filling the memory, a FIFO is refused instead of blocking forever, and a file
larger than the reader's limit is refused before it is read.
"""

from __future__ import annotations

import codecs
import os
import stat
from pathlib import Path

from drillwave.errors import InputError

MAX_FILE_BYTES = 200 * 1024 * 1024
"""Largest file any reader accepts [bytes] (200 MiB): a survey or a case is a few kB, a
time-series log of a day at 100 Hz with ten channels about 100 MB."""


def read_bytes(
    path: str | os.PathLike, *, what: str, file: str | None = None, max_bytes: int | None = None
) -> bytes:
    """The bytes of a regular file of at most ``max_bytes``.

    Parameters
    ----------
    path : str or path-like
        The file.
    what : str
        What the file is, for messages (``"survey file"``, ``"case file"``).
    file : str, optional
        How errors name the file (default: ``path`` as given).
    max_bytes : int, optional
        Size limit [bytes]; default :data:`MAX_FILE_BYTES`.

    Returns
    -------
    bytes

    Raises
    ------
    InputError
        A missing file, a directory, a device, FIFO or socket, a file over the limit, or an
        unreadable one.
    """
    name = str(path) if file is None else file
    limit = MAX_FILE_BYTES if max_bytes is None else int(max_bytes)
    p = Path(path)
    try:
        info = p.stat()
    except FileNotFoundError:
        raise InputError(f"{what} not found", file=name) from None
    except OSError as exc:
        raise InputError(f"cannot read the {what} ({exc.strerror or exc})", file=name) from None
    if stat.S_ISDIR(info.st_mode):
        raise InputError(f"is a directory, not a {what}", file=name)
    if not stat.S_ISREG(info.st_mode):
        raise InputError(
            f"is not a regular file (a device, FIFO or socket); a {what} must be a regular file",
            file=name,
        )
    if info.st_size > limit:
        raise InputError(
            f"the {what} is {info.st_size / 2**20:.1f} MiB; at most {limit / 2**20:.0f} MiB "
            "is read",
            file=name,
        )
    try:
        # opened without blocking and checked again on the open descriptor: a file swapped for
        # a FIFO after the stat() above is refused too, instead of blocking the open
        descriptor = os.open(p, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise InputError(f"cannot read the {what} ({exc.strerror or exc})", file=name) from None
    with os.fdopen(descriptor, "rb") as stream:
        if not stat.S_ISREG(os.fstat(descriptor).st_mode):
            raise InputError(
                f"is not a regular file (a device, FIFO or socket); a {what} must be a regular "
                "file",
                file=name,
            )
        try:
            data = stream.read(limit + 1)
        except OSError as exc:
            raise InputError(f"cannot read the {what} ({exc.strerror or exc})", file=name) from None
    if len(data) > limit:  # grew while being read
        raise InputError(f"the {what} is larger than {limit / 2**20:.0f} MiB", file=name)
    return data


_BOMS = (
    (codecs.BOM_UTF8, "utf-8-sig"),
    (codecs.BOM_UTF32_LE, "utf-32"),
    (codecs.BOM_UTF32_BE, "utf-32"),
    (codecs.BOM_UTF16_LE, "utf-16"),
    (codecs.BOM_UTF16_BE, "utf-16"),
)


def decode_text(data: bytes, *, what: str, file: str) -> str:
    """Text of a file's bytes: UTF-8, or UTF-8/16/32 with a byte-order mark.

    Parameters
    ----------
    data : bytes
        The file's contents.
    what : str
        What the file is, for messages.
    file : str
        How errors name the file.

    Returns
    -------
    str

    Raises
    ------
    InputError
        Bytes that are none of these, naming the first offending byte offset.
    """
    encoding = next((enc for bom, enc in _BOMS if data.startswith(bom)), "utf-8")
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as exc:
        raise InputError(
            f"the {what} is not {encoding.upper().replace('-SIG', '')} text (byte {exc.start}); "
            "save it as UTF-8 (or UTF-16 with a byte-order mark)",
            file=file,
        ) from None


def read_text(
    path: str | os.PathLike, *, what: str, file: str | None = None, max_bytes: int | None = None
) -> str:
    """The text of a regular file (:func:`read_bytes`, then :func:`decode_text`).

    Parameters
    ----------
    path : str or path-like
        The file.
    what : str
        What the file is, for messages.
    file : str, optional
        How errors name the file (default: ``path`` as given).
    max_bytes : int, optional
        Size limit [bytes]; default :data:`MAX_FILE_BYTES`.

    Returns
    -------
    str
    """
    name = str(path) if file is None else file
    data = read_bytes(path, what=what, file=name, max_bytes=max_bytes)
    return decode_text(data, what=what, file=name)
