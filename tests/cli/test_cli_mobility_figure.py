"""``mobility --figure``: the command line writes either of the mobility result's two figures
(Shor 2016 Fig. 5.27-5.30 curves by depth, Fig. 5.31-5.35 spectrogram), and refuses the
option without ``-o`` before any work."""

from __future__ import annotations

import pytest

from drillwave.cli import main


def test_the_spectrogram_is_written_under_its_kind(tmp_path, capsys):
    out = tmp_path / "figs"
    code = main(
        [
            "mobility",
            "mobility-vertical",
            "--bit-depths",
            "2000,3000",
            "--figure",
            "spectrogram",
            "-o",
            str(out),
            "--json",
        ]
    )
    assert code == 0
    assert [p.name for p in out.iterdir()] == ["mobility-spectrogram.png"]
    assert (out / "mobility-spectrogram.png").stat().st_size > 1000  # a drawn PNG, not empty


def test_the_default_figure_keeps_the_verb_name(tmp_path):
    out = tmp_path / "figs"
    assert main(["mobility", "mobility-vertical", "--bit-depths", "2000", "-o", str(out)]) == 0
    assert [p.name for p in out.iterdir()] == ["mobility.png"]


@pytest.mark.parametrize("argv", [["--figure", "spectrogram"], ["--figure", "bars", "-o", "x"]])
def test_bad_figure_options_are_one_error_line(argv, capsys):
    code = main(["mobility", "mobility-vertical", *argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("error: <command line>:--figure")
