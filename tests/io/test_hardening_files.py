"""The shared reader of user files (drillwave.io.files) and the readers that use it, against
devices, FIFOs and oversized files (issue 11).

Independent source: the contract (a device or FIFO is refused from stat() without opening it,
a file over the limit before it is read; every error one InputError line) and POSIX itself
(os.mkfifo, /dev/zero, a sparse file of a given size).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from drillwave.case import Setpoint
from drillwave.control.setpoint import read_setpoint_file
from drillwave.errors import InputError
from drillwave.io.files import decode_text, read_bytes, read_text


@pytest.fixture
def fifo(tmp_path) -> Path:
    path = tmp_path / "pipe.csv"
    os.mkfifo(path)
    return path


def test_devices_and_fifos_are_refused(fifo):
    for path in (fifo, Path("/dev/zero")):
        with pytest.raises(InputError) as err:
            read_bytes(path, what="survey file")
        assert "not a regular file" in err.value.message and err.value.file == str(path)


def test_size_limit_is_checked_before_reading(tmp_path):
    path = tmp_path / "big.bin"
    with path.open("wb") as stream:
        stream.truncate(2**20 + 1)  # sparse
    with pytest.raises(InputError) as err:
        read_bytes(path, what="log", max_bytes=2**20)
    assert "1.0 MiB; at most 1 MiB" in err.value.message
    assert len(read_bytes(path, what="log", max_bytes=2**21)) == 2**20 + 1


@pytest.mark.parametrize("encoding", ["utf-8-sig", "utf-16", "utf-32"])
def test_byte_order_marks_are_read(encoding):
    text = "MD [m];Inc [°]\n"
    assert decode_text(text.encode(encoding), what="file", file="f") == text


def test_not_utf8_names_the_byte(tmp_path):
    path = tmp_path / "f.txt"
    path.write_bytes(b"ok\n\xe9t\xe9")  # 'été' in Latin-1
    with pytest.raises(InputError) as err:
        read_text(path, what="case file")
    assert "not UTF-8 text (byte 3)" in err.value.message


def _setpoint(file: str) -> Setpoint:
    return Setpoint.model_validate({"kind": "file", "file": file}, context={"units": "si"})


def test_setpoint_file_fifo_and_device_are_refused(fifo):
    for path in (fifo, Path("/dev/zero")):
        with pytest.raises(InputError) as err:
            read_setpoint_file(_setpoint(str(path)))
        assert "not a regular file" in err.value.message
        assert err.value.where == "setpoint.file"


def test_setpoint_file_in_utf16_is_read(tmp_path):
    path = tmp_path / "sp.csv"
    path.write_bytes("time_s,rpm\n0,0\n1,60\n".encode("utf-16"))
    times, speeds = read_setpoint_file(_setpoint("sp.csv"), base_dir=tmp_path)
    assert list(times) == [0.0, 1.0]
    assert speeds[1] == pytest.approx(2 * 3.141592653589793, rel=1e-12)  # 60 rpm = 2π rad/s


def test_a_fifo_swapped_in_after_the_check_is_refused_on_the_open_file(tmp_path, monkeypatch):
    # the type is checked again on the descriptor (opened without blocking): a regular file
    # replaced by a FIFO between stat() and open() cannot block the reader
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    real_stat = Path.stat
    regular = (tmp_path / "regular.csv").resolve()
    regular.write_text("x")

    def stat_as_regular(self, *args, **kwargs):
        return real_stat(regular if self == fifo else self, *args, **kwargs)

    monkeypatch.setattr(Path, "stat", stat_as_regular)
    with pytest.raises(InputError) as err:
        read_bytes(fifo, what="survey file")
    assert "not a regular file" in err.value.message
