"""Hardening of the command line (issue 11): sizes refused before allocating, every number
checked, no raw Python warning on stderr, errors naming what the user wrote.

Independent source: the inputs of the fuzzing campaign the issue lists, each run through
``drillwave.cli.main`` (the contract: one ``error:`` line, exit 2, nothing on stdout), and the
arithmetic of each size estimate done by hand in the comments. The memory test runs the large
inputs in a child process under an address-space cap: an input that allocated before being
refused ends there with a MemoryError (exit 1), which fails the test.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

from drillwave.cli import main, parse
from drillwave.errors import InputError
from drillwave.limits import MAX_BIT_DEPTHS, MAX_FREQUENCIES

CASES = Path(__file__).resolve().parents[2] / "src" / "drillwave" / "data" / "cases"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(code, out, err) -> str:
    lines = err.strip().splitlines()
    assert code == 2 and out == "", (code, err)
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "internal failure" not in err and "Traceback" not in err
    return lines[0]


def vibounce_with_plan(tmp_path, plan: str) -> str:
    text = (CASES / "vibounce.yaml").read_text()
    old = "plan: {type: vertical, total_depth: 8487.2 ft}"
    assert old in text
    path = tmp_path / "case.yaml"
    path.write_text(text.replace(old, f"plan: {plan}"))
    return str(path)


# ------------------------------------------------------------------------------------------
# 1. sizes: refused from the estimate, with the limit in the message
# ------------------------------------------------------------------------------------------


def test_plan_with_a_micrometre_step_is_refused_by_check(capsys, tmp_path):
    # 8487.2 ft / 1e-6 m = 2.6e9 stations (it grew to 24 GB and was killed, exit 137)
    case = vibounce_with_plan(tmp_path, '{type: vertical, total_depth: 8487.2 ft, step: "1e-6 m"}')
    line = one_error_line(*run(capsys, "check", case))
    assert ":well.plan.step: about 2.59e+09 stations" in line
    assert "more than the 1000000 allowed; use a larger step" in line


def test_bit_depths_beyond_the_limit_are_refused_without_echoing_them(capsys):
    depths = ",".join(str(5500 + i * 0.5) for i in range(5000))  # all inside the reach
    line = one_error_line(*run(capsys, "spectra", "vibounce", "--bit-depths", depths))
    assert line.startswith("error: <command line>:--bit-depths: ")
    assert f"5000 bit depths is more than the {MAX_BIT_DEPTHS} allowed" in line
    assert len(line) < 300  # the 5,000 values are not quoted whole


def test_n_rpm_beyond_the_limit(capsys):
    line = one_error_line(*run(capsys, "bounce", "vibounce", "--n-rpm", "100000000"))
    assert line.startswith("error: <command line>:--n-rpm: ")
    assert f"more than the {MAX_FREQUENCIES} allowed" in line


def test_sweep_of_depths_times_frequencies_is_refused(capsys):
    # 1000 depths x 100 000 frequencies x ~280 elements = 2.8e10 cells > 5e8
    depths = ",".join(str(5500 + i * 2.5) for i in range(1000))
    argv = ("spectra", "vibounce", "--bit-depths", depths, "--fmax", "10000", "--df", "0.1")
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith("error: <command line>:--bit-depths: ")
    assert "elements x frequencies x bit depths" in line and "5e+08 allowed" in line


def test_formations_times_frequencies_is_refused(capsys):
    springs = ",".join(f"f{i}=1e6" for i in range(3000))
    argv = ("spectra", "vibounce", "--formations", springs, "--fmax", "10000", "--df", "0.1")
    line = one_error_line(*run(capsys, *argv))
    assert "elements x frequencies x formations" in line


def test_rpm_max_whose_excitation_is_too_high(capsys):
    line = one_error_line(*run(capsys, "bounce", "vibounce", "--rpm-max", "1e300"))
    # 3 lobes x 1e300 rpm / 60 = 5e298 Hz
    assert line.startswith("error: <command line>:--rpm-max: ")
    assert "5e+298 Hz" in line and "1e+06 Hz allowed" in line
    # 1e6 rpm: 50 kHz, about 50 000 natural frequencies to find for the critical speeds
    line = one_error_line(*run(capsys, "bounce", "vibounce", "--rpm-max", "1e6"))
    assert line.startswith("error: <command line>:--rpm-max: ")
    assert "natural frequencies below 50000 Hz" in line and "1000 allowed" in line


@pytest.mark.parametrize(
    "argv, flag",
    [
        (("spectra", "vibounce", "--fmax", "1e9", "--df", "1e4"), "--fmax"),
        (("spectra", "vibounce", "--fmin", "2e6"), "--fmin"),
        (("mobility", "stickslip", "--fmax", "1e7"), "--fmax"),
    ],
)
def test_frequencies_above_the_highest_analysed(capsys, argv, flag):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{flag}: "), line


def test_frequency_grid_never_passes_fmax_and_counts_exactly():
    # (1e9 - 0.5) / 1e4 = 99999.99995 steps: 100 000 frequencies, the last 999 990 000.5 Hz
    # (np.arange(fmin, fmax + df / 2, df) made 100 001, the last beyond fmax)
    grid = parse.frequency_grid({"--fmin": 0.5, "--fmax": 1e6, "--df": 10.0})
    assert grid.size == 100_000 and grid[-1] <= 1e6
    grid = parse.frequency_grid({"--fmin": 1.0, "--fmax": 2.0, "--df": 0.1})
    np.testing.assert_allclose(grid, np.linspace(1.0, 2.0, 11), rtol=0, atol=1e-12)


def test_large_inputs_refused_under_a_memory_cap(tmp_path):
    # Each of these allocated gigabytes (or ran minutes) before the limits; under a 1.5 GB
    # address-space cap an allocation first is a MemoryError (exit 1), a refusal exits 2.
    step = vibounce_with_plan(tmp_path, '{type: vertical, total_depth: 8487.2 ft, step: "1e-6 m"}')
    script = textwrap.dedent(
        f"""
        import resource, sys
        resource.setrlimit(resource.RLIMIT_AS, (1_500_000_000, 1_500_000_000))
        from drillwave.cli import main
        runs = [
            ["check", {step!r}],
            ["spectra", {step!r}],
            ["bounce", "vibounce", "--n-rpm", "100000000"],
            ["bounce", "vibounce", "--rpm-max", "1e300"],
            ["spectra", "vibounce", "--fmin", "1e-300", "--fmax", "1e308", "--df", "1e-308"],
        ]
        print([main(argv) for argv in runs])
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[2, 2, 2, 2, 2]", done.stderr
    errors = done.stderr.strip().splitlines()
    assert len(errors) == 5 and all(line.startswith("error: ") for line in errors), errors


# ------------------------------------------------------------------------------------------
# 2. numbers: non-finite, overflowing and huge text are exit 2, quoted short
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv, flag",
    [
        (("spectra", "vibounce", "--fmax", "inf"), "--fmax"),
        (("spectra", "vibounce", "--df", "nan"), "--df"),
        (("bounce", "vibounce", "--rpm-max", "1e300"), "--rpm-max"),
        (("bounce", "vibounce", "--rpm-max", "1e400"), "--rpm-max"),
        (("modes", "vibounce", "--count", "9" * 5000), "--count"),
        (("bounce", "vibounce", "--n-rpm", "9" * 5000), "--n-rpm"),
        (("spectra", "vibounce", "--fmax", "9" * 5000), "--fmax"),
        (("modes", "vibounce", "--count", "1" * 20), "--count"),
    ],
)
def test_numbers_refused_with_exit_2(capsys, argv, flag):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{flag}: "), line
    assert len(line) < 300, line  # a 5,000-digit text is quoted as an excerpt


def test_lists_longer_than_the_limit_are_refused_before_conversion(capsys):
    levels = ",".join(["25"] * (parse.MAX_LIST_ITEMS + 1))
    line = one_error_line(*run(capsys, "bounce", "vibounce", "--levels", levels))
    assert line.startswith("error: <command line>:--levels: 10001 items is more than the 10000")


def test_one_solve_beyond_elements_times_frequencies():
    from drillwave.frequency.solve import end_dynamic_stiffness
    from drillwave.model import build_model

    model = build_model("vibounce", motion="axial")
    # 284 elements x 200 000 frequencies = 5.7e7 > 5e7, refused before the arrays
    with pytest.raises(InputError, match="elements x frequencies in one solve") as info:
        end_dynamic_stiffness(
            model.line, np.linspace(1, 100, 200_000), motion="axial", top=model.top, at="bit"
        )
    assert info.value.parameter == "frequency_hz"


def test_typed_excerpt():
    assert parse.typed(" 12 ") == "'12'"
    long = parse.typed("1" * 5000)
    assert len(long) < 80 and "(5000 characters)" in long
    assert "\n" not in parse.typed("a\nerror: forged")


def test_empty_output_path_is_an_error(capsys, tmp_path):
    line = one_error_line(*run(capsys, "check", "vibounce", "-o", ""))
    assert line.startswith("error: <command line>:-o: is empty")
    line = one_error_line(*run(capsys, "report", "vibounce", "-o", " "))
    assert line.startswith("error: <command line>:-o: is empty")


# ------------------------------------------------------------------------------------------
# 3. Python warnings never reach stderr
# ------------------------------------------------------------------------------------------


def test_python_warnings_of_a_run_do_not_reach_stderr(capsys, monkeypatch):
    import drillwave.cli.command as command

    real = command.call

    def noisy(verb, args):  # what numpy does on an overflow inside an analysis
        warnings.warn("overflow encountered in multiply", RuntimeWarning, stacklevel=1)
        return real(verb, args)

    monkeypatch.setattr(command, "call", noisy)
    monkeypatch.delenv("DRILLWAVE_DEBUG", raising=False)
    code, out, err = run(capsys, "check", "vibounce", "--json")
    assert code == 0 and json.loads(out)
    assert "RuntimeWarning" not in err and "overflow" not in err
    assert all(line.startswith("warning: ") for line in err.splitlines())
    monkeypatch.setenv("DRILLWAVE_DEBUG", "1")
    code, out, err = run(capsys, "check", "vibounce", "--json")
    assert code == 0 and "debug: RuntimeWarning" in err


# ------------------------------------------------------------------------------------------
# 4. locations: the option the user wrote, in the case's units
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ("spectra", "vibounce", "--bit-depths", "1e300"),
        ("torque-drag", "vibounce", "--bit-depth", "1e300"),
        ("aot", "horizontal-aot", "--bit-depths", "10000", "--aot-distances", "1e300"),
    ],
)
def test_huge_lengths_are_shown_with_six_digits(capsys, argv):
    # 1e300 ft printed with :.1f was 301 digits
    line = one_error_line(*run(capsys, *argv))
    assert "e+299" in line or "e+300" in line
    assert "0000000000" not in line


def test_bit_depth_beyond_the_well_names_the_option(capsys):
    line = one_error_line(*run(capsys, "torque-drag", "vibounce", "--bit-depth", "99999"))
    assert line.startswith("error: <command line>:--bit-depth: ")
    assert "99999.0 ft" in line and "<plan" not in line


def test_collar_length_names_the_option_in_the_case_units(capsys):
    line = one_error_line(*run(capsys, "bounce", "vibounce", "--collar-lengths", "-5"))
    assert line.startswith("error: <command line>:--collar-lengths: (given '-5') ")
    assert "-5 ft" in line and "shock_sub_collar_lengths_m" not in line


def test_formation_stiffness_names_the_option(capsys):
    line = one_error_line(*run(capsys, "spectra", "vibounce", "--formations", "soft=-1"))
    assert line.startswith("error: <command line>:--formations: (given 'soft=-1') ")
    # in the case's stiffness unit first: 1 lbf/in = 175.127 N/m
    assert "got -1 lbf/in (-175.127 N/m)" in line and "--stiffness" not in line


@pytest.mark.parametrize(
    "argv, flag",
    [
        (("bounce", "vibounce", "--rpm-max", "-5"), "--rpm-max"),
        (("bounce", "vibounce", "--rpm-max", "10"), "--rpm-max"),  # below the default rpm_min
        (("bounce", "vibounce", "--rpm-min", "300"), "--rpm-min"),  # above the default rpm_max
    ],
)
def test_rpm_range_blames_the_bound_given(capsys, argv, flag):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{flag}: "), line


def test_modes_more_than_a_short_string_has(capsys, tmp_path):
    # a 1 ft collar: modes about 8.4 kHz apart (c / 2L = 5100 m/s / 0.61 m), so 119 below the
    # 1e6 Hz the search looks up to, not the 200 asked for
    case = tmp_path / "short.yaml"
    case.write_text(
        textwrap.dedent(
            """\
            name: short
            units: oilfield
            well:
              plan: {type: vertical, total_depth: 10 ft}
              hole_diameter: 8.5 in
            string:
              - {kind: collar, name: DC, length: 1 ft, od: 6.5 in, id: 2.875 in}
              - {kind: bit, od: 8.5 in}
            material: {youngs_modulus: 207 GPa, shear_modulus: 79.3 GPa, density: 7850 kg/m3}
            fluid: {density: 10 ppg}
            """
        )
    )
    line = one_error_line(*run(capsys, "modes", str(case), "--count", "200"))
    assert line.startswith("error: <command line>:--count: the search found 119 natural")
    assert "ask for 119 or fewer" in line


def test_api_rpm_bounds_name_the_argument(vibounce_case=None):
    from drillwave import bounce

    with pytest.raises(InputError) as info:
        bounce("vibounce", rpm_max=-5)
    assert info.value.parameter == "rpm_max"
    with pytest.raises(InputError) as info:
        bounce("vibounce", n_rpm=10**8)
    assert info.value.parameter == "n_rpm"
