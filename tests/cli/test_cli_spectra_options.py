"""The command line's excitation and boundary options of ``spectra`` and the recorder's sign.

- ``--force`` is an axial force amplitude at the bit in the case's force unit (lbf for an
  oilfield case) or with a unit; ``--torque`` a torque in the case's torque unit (ft-lbf),
  torsional only. Without them the map is per unit force (``magnitude_unit``). Expected
  values: exact definitions 1 lbf = 4.4482216152605 N, 1 ft = 0.3048 m, so 1 ft-lbf =
  1.3558179483314004 N·m.
- ``--top`` and ``--bit`` set the boundaries; a map that a boundary makes zero (the torsional
  defaults seen from the surface) warns on stderr and still exits 0.
- ``--formations`` refuses ``--motion``, ``--torque`` and ``--bit``, saying why.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import drillwave as dw
from drillwave.cli import main

LBF = 4.4482216152605  # [N]
FT_LBF = LBF * 0.3048  # [N·m]
SMALL = ["--bit-depths", "8000", "--fmin", "1", "--fmax", "3", "--df", "1"]  # ft, Hz


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def warnings_of(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith("warning: ")]


def test_force_is_read_in_the_case_force_unit(capsys):
    # Source: linearity (the JSON magnitudes are the API's unit-force map times the force).
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, "--force", "5000", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["force_amplitude_n"] == pytest.approx(5000 * LBF, rel=1e-15)
    assert data["magnitude_unit"] == "m/s^2" and data["per_unit_force"] is False
    unit = dw.spectra("vibounce", bit_depths_m=[8000 * 0.3048], frequency_hz=[1.0, 2.0, 3.0])
    np.testing.assert_allclose(data["magnitude"], 5000 * LBF * unit.magnitude, rtol=1e-12)
    # a quantity with a unit is read as such; the human line gives the force in klbf
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, "--force", "22.2411 kN")
    assert code == 0 and "for a 5 klbf force at the bit [ft/s^2]" in out  # the case's units


def test_default_is_per_unit_force(capsys):
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, "--json")
    data = json.loads(out)
    assert data["magnitude_unit"] == "m/s^2 per N" and data["force_amplitude_n"] == 1.0
    assert data["unit"] == "m/s^2" and data["force_amplitude"] == 1.0  # the keys of old
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL)
    assert "per unit force at the bit [ft/s^2 per lbf]" in out  # human lines: case units
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, "--units", "si")
    assert "per unit force at the bit [m/s^2 per N]" in out


def test_torque_is_read_in_the_case_torque_unit(capsys):
    argv = ["spectra", "vibounce", *SMALL, "--motion", "torsional", "--json"]
    code, out, err = run(capsys, *argv, "--torque", "1000")
    assert code == 0
    data = json.loads(out)
    assert data["torque_amplitude_nm"] == pytest.approx(1000 * FT_LBF, rel=1e-12)
    assert data["magnitude_unit"] == "rad/s^2" and data["force_unit"] == "N.m"


@pytest.mark.parametrize(
    "argv, flag, text",
    [
        (["--motion", "torsional", "--force", "5000"], "--force", "driven by a torque"),
        (["--torque", "1000"], "--torque", "driven by a force"),
        (["--force", "1", "--torque", "1"], "--torque", "cannot be given with --force"),
        (["--force", "-5"], "--force", "> 0"),
        (["--force", "1,2"], "--force", "give one value"),
        (["--force", "5 ft"], "--force", ""),
    ],
)
def test_bad_excitation_options(capsys, argv, flag, text):
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, *argv)
    assert code == 2 and out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith(f"error: <command line>:{flag}: ") and text in line, line


def test_torsional_surface_map_warns_and_a_free_top_draws_it(tmp_path, capsys):
    # The torsional defaults (fixed top, free bit): zero at the surface, a warning on stderr,
    # exit 0; --top free gives the response at a free top, without that warning.
    argv = ["spectra", "vibounce", *SMALL, "--motion", "torsional", "--sensor", "surface"]
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0
    data = json.loads(out)
    assert not np.any(data["magnitude"]) and data["top"] == "fixed"
    zero = [w for w in warnings_of(err) if "zero at every frequency" in w]
    assert (
        len(zero) == 1
        and "the top is fixed" in zero[0]
        and "top='free'" in zero[0]
        and "--" not in zero[0]
    )
    figure = tmp_path / "free.png"
    code, out, err = run(capsys, *argv, "--top", "free", "-o", str(figure))
    assert code == 0 and figure.is_file()
    assert not [w for w in warnings_of(err) if "zero at every frequency" in w]
    assert [w for w in warnings_of(err) if "no damping at all" in w]  # vibounce in torsion
    code, out, err = run(capsys, *argv, "--top", "free", "--json")
    assert np.all(np.asarray(json.loads(out)["magnitude"]) > 0)


def test_bit_option_of_spectra(capsys):
    code, out, err = run(capsys, "spectra", "vibounce", *SMALL, "--bit", "fixed", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["bit"] == "fixed" and not np.any(data["magnitude"])
    assert any("the bit is fixed" in w for w in data["warnings"])


def test_recorder_sign_convention_on_the_command_line(capsys):
    # positive above the tool, negative below (the MWD between the AOT and the bit)
    depths = ["--bit-depths", "9000,10000"]
    code, out, err = run(
        capsys, "recorder", "horizontal-aot", "--recorder-from-aot", "-30", *depths, "--json"
    )
    assert code == 0, err
    data = json.loads(out)
    assert data["recorder_from_aot_m"] == pytest.approx(-30 * 0.3048)
    assert all(r > a for r, a in zip(data["recorder_md_m"], data["aot_md_m"], strict=True))
    np.testing.assert_allclose(
        data["acceleration_rms_m_s2"], np.asarray(data["acceleration_m_s2"]) / np.sqrt(2)
    )
    with pytest.raises(SystemExit):
        main(["recorder", "--help"])
    assert "positive above the tool" in " ".join(capsys.readouterr().out.split())
