"""Progress of long runs (drillwave.analysis.progress): on stderr when asked, silent otherwise.

Source: the documented behaviour (module docstring and CONTRACT of the command line: progress
on stderr, never on stdout, never with --json). The thresholds are set to 0 s so that a short
run reports; nothing here measures time.
"""

from __future__ import annotations

import io

import pytest

import drillwave as dw
from drillwave.analysis import progress
from drillwave.cli.command import main
from drillwave.errors import InputError

DEPTHS = [1800.0, 2000.0, 2500.0]
FREQUENCIES = [1.0, 2.0]


def test_silent_unless_asked(capsys):
    dw.spectra("vibounce", bit_depths_m=DEPTHS, frequency_hz=FREQUENCIES)
    out, err = capsys.readouterr()
    assert out == "" and err == ""
    assert not progress.is_reporting()


def test_lines_on_the_stream_when_asked():
    stream = io.StringIO()
    with progress.reporting(stream, after_s=0.0, every_s=0.0):
        assert progress.is_reporting()
        dw.spectra("vibounce", bit_depths_m=DEPTHS, frequency_hz=FREQUENCIES)
    assert not progress.is_reporting()
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("spectra: 1/3 bit depths, ")
    assert lines[-2].startswith("spectra: 3/3 bit depths")
    assert lines[-1].startswith("spectra: done, 3 bit depths in ")


def test_a_short_run_prints_nothing_with_the_default_thresholds():
    stream = io.StringIO()
    with progress.reporting(stream):  # 5 s before the first line: a 3-depth map is shorter
        run = progress.Progress("test", 3)
        run.advance()
        run.done()
    assert stream.getvalue() == ""


def test_bad_thresholds_are_refused():
    with pytest.raises(InputError) as info, progress.reporting(after_s=-1.0):
        pass
    assert info.value.parameter == "after_s"


def test_command_line_reports_on_stderr_but_not_with_json(capsys, monkeypatch):
    monkeypatch.setattr(progress, "DEFAULT_AFTER_S", 0.0)
    monkeypatch.setattr(progress, "DEFAULT_EVERY_S", 0.0)
    argv = ["spectra", "vibounce", "--bit-depths", "6000,7000", "--fmin", "1", "--fmax", "2"]
    assert main(argv) == 0
    out, err = capsys.readouterr()
    assert "spectra: 2/2 bit depths" in err and "spectra:" not in out
    assert main([*argv, "--json"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
