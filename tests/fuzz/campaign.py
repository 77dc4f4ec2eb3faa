"""The long fuzzing campaign of the command line (issue 11), as a script.

    python tests/fuzz/campaign.py [--examples 200] [--seed 1] [--families a,b] [--out report.json]

Runs every mutation family of ``fuzz_harness`` (the same as the CI test, many more examples, a
new sample per seed), records every run that breaks the contract instead of stopping at the
first, and prints one line per failure (family, arguments, outcome, first stderr line) and a
summary per family; ``--out`` writes the failures with their inputs as JSON.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fuzz_harness as fh  # noqa: E402


def _campaign(runner, family: str, examples: int, seed_value: int) -> tuple[int, list[dict]]:
    failures: list[dict] = []
    count = 0
    is_case = family in fh.CASE_FAMILIES
    is_option = family in fh.OPTION_FAMILIES
    strategy = {**fh.CASE_FAMILIES, **fh.SURVEY_FAMILIES, **fh.OPTION_FAMILIES}[family]
    verbs = fh.CASE_VERBS if is_case else fh.SURVEY_VERBS

    @seed(seed_value)
    @settings(
        max_examples=examples,
        database=None,
        deadline=None,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )
    @given(st.data())
    def one(data):
        nonlocal count
        document = data.draw(strategy)
        verb = data.draw(st.sampled_from(verbs))
        if is_option:
            outcome = runner.run(document[1], input_text=" ".join(document[1]))
        elif is_case:
            outcome = fh.run_case(runner, document[1], verb)
        else:
            outcome = fh.run_survey(runner, document[0], document[1], verb)
        count += 1
        problems = outcome.problems()
        if problems:
            failures.append(
                {
                    "family": family,
                    "argv": outcome.argv,
                    "code": outcome.code,
                    "signal": outcome.signal,
                    "seconds": round(outcome.seconds, 2),
                    "problems": problems,
                    "stderr": outcome.stderr[-2000:],
                    "input": outcome.input_text[:20_000],
                }
            )
            first = (outcome.stderr.strip().splitlines() or [""])[0][:160]
            print(f"FAIL {family}: {'; '.join(problems)} | {first}", flush=True)

    one()
    return count, failures


def main(argv=None) -> int:
    """Run the campaign; returns 1 if any run broke the contract.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (module docstring).
    """
    families = [*fh.CASE_FAMILIES, *fh.SURVEY_FAMILIES, *fh.OPTION_FAMILIES]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=200, help="examples per family")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--families", default=",".join(families))
    parser.add_argument("--out", type=Path, default=None, help="JSON file of the failures")
    args = parser.parse_args(argv)
    start = time.monotonic()
    all_failures: list[dict] = []
    with fh.Runner() as runner:
        for family in args.families.split(","):
            t0 = time.monotonic()
            count, failures = _campaign(runner, family, args.examples, args.seed)
            all_failures += failures
            print(
                f"{family}: {count} runs, {len(failures)} broke the contract "
                f"({time.monotonic() - t0:.0f} s)",
                flush=True,
            )
    print(f"total: {len(all_failures)} failures in {time.monotonic() - start:.0f} s")
    if args.out is not None:
        args.out.write_text(json.dumps(all_failures, indent=1, ensure_ascii=False))
    return 1 if all_failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
