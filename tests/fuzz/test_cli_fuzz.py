"""Property-based test of the command line (issue 11): whatever the mutated case or survey,
every run exits 0 or 2, never 1 or by a signal, within the time bound and under the memory
cap, with nothing but ``error:``/``warning:`` lines on stderr (fuzz_harness documents the
contract, the runner and the mutation families).

Independent source: the command line's documented contract (exit statuses and the one-line
errors of ``drillwave --help``). There is no tolerance: a run keeps the contract or not.

CI runs a bounded, reproducible sample (``derandomize=True``: the same examples every run,
about 60 runs of 0.1-1 s each); ``tests/fuzz/campaign.py`` runs the long campaign. Every
family must pass: none is marked as an expected failure.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fuzz_harness as fh  # noqa: E402

EXAMPLES = 6
"""Examples per mutation family in CI (7 case, 4 survey and 1 option family)."""

CI_SETTINGS = settings(
    max_examples=EXAMPLES,
    derandomize=True,  # the same examples on every run: CI is reproducible
    database=None,
    deadline=None,
    phases=[Phase.explicit, Phase.generate],  # no shrinking: each step is a process
    suppress_health_check=list(HealthCheck),
)


@pytest.fixture(scope="module")
def runner():
    with fh.Runner() as worker:
        yield worker


@pytest.mark.parametrize("family", fh.CASE_FAMILIES)
def test_mutated_cases_keep_the_contract(runner, family):
    @CI_SETTINGS
    @given(st.data())
    def one(data):
        _, text = data.draw(fh.CASE_FAMILIES[family], label="case")
        verb = data.draw(st.sampled_from(fh.CASE_VERBS), label="verb")
        outcome = fh.run_case(runner, text, verb)
        assert not outcome.problems(), outcome.report()

    one()


@pytest.mark.parametrize("family", fh.SURVEY_FAMILIES)
def test_mutated_surveys_keep_the_contract(runner, family):
    @CI_SETTINGS
    @given(st.data())
    def one(data):
        name, content = data.draw(fh.SURVEY_FAMILIES[family], label="survey")
        verb = data.draw(st.sampled_from(fh.SURVEY_VERBS), label="verb")
        outcome = fh.run_survey(runner, name, content, verb)
        assert not outcome.problems(), outcome.report()

    one()


@pytest.mark.parametrize("family", fh.OPTION_FAMILIES)
def test_extreme_options_keep_the_contract(runner, family):
    @CI_SETTINGS
    @given(st.data())
    def one(data):
        _, argv = data.draw(fh.OPTION_FAMILIES[family], label="argv")
        outcome = runner.run(argv, input_text=" ".join(argv))
        assert not outcome.problems(), outcome.report()

    one()


def test_files_that_are_not_files_keep_the_contract(runner):
    # a FIFO would block forever and /dev/zero fill the memory: 10 s is ample for a refusal
    for argv, label in fh.special_files(runner):
        outcome = runner.run(argv, input_text=label, timeout_s=10)
        assert not outcome.problems(), outcome.report()
        assert outcome.code == 2


@pytest.mark.parametrize(
    "label, argv, text", fh.issue_runs(), ids=[run[0] for run in fh.issue_runs()]
)
def test_the_issues_inputs_keep_the_contract(runner, label, argv, text):
    # each of these took minutes, gigabytes, or ended in exit 1 or a silent wrong value before
    if text:
        path = runner.write("issue.yaml", text)
        argv = [str(path) if arg == "{case}" else arg for arg in argv]
    outcome = runner.run(argv, input_text=text or label, timeout_s=20)
    assert not outcome.problems(), outcome.report()
    assert outcome.code == 2  # every one is bad input


@pytest.mark.parametrize(
    "code, sig, stderr, stdout, argv, broken",
    [
        (0, None, "", "{}", ["check", "c"], None),
        (2, None, "error: c: bad\nwarning: w\n", "", ["check", "c"], None),
        (1, None, "error: internal failure (TypeError: x)\n", "", ["check", "c"], "exit 1"),
        (None, 9, "", "", ["check", "c"], "signal SIGKILL"),
        (None, 14, "", "", ["check", "c"], "longer than"),
        (2, None, "Traceback (most recent call last):\n", "", ["check", "c"], "stderr line"),
        (0, None, "x.py:3: RuntimeWarning: overflow\n", "", ["check", "c"], "stderr line"),
        (2, None, "", "", ["check", "c"], "without an error line"),
        (2, None, "error: c:x: bad\nerror: forged: x\n", "", ["check", "c"], "forged"),
        (0, None, "", '{"a": NaN}', ["check", "c", "--json"], "not strict JSON"),
        (0, None, "", '{"a": Infinity}', ["check", "c", "--json"], "not strict JSON"),
    ],
)
def test_the_contract_check_sees_every_breach(code, sig, stderr, stdout, argv, broken):
    # the harness itself: a breach that went unseen would make the campaign pass vacuously
    outcome = fh.Outcome(argv, code, sig, 0.1, stdout, stderr)
    problems = "; ".join(outcome.problems())
    assert (broken in problems) if broken else not problems
