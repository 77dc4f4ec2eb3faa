"""Run every benchmark and print one table: ``python -m benchmarks [FILTER]``."""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path

from benchmarks.harness import best_time


def main(argv: list[str]) -> int:
    pattern = argv[0] if argv else ""
    here = Path(__file__).parent
    rows = []
    for info in sorted(pkgutil.iter_modules([str(here)]), key=lambda m: m.name):
        if not info.name.startswith("bench_"):
            continue
        module = importlib.import_module(f"benchmarks.{info.name}")
        for bench in module.benchmarks():
            if pattern and pattern not in bench.name:
                continue
            t = best_time(bench.run, bench.repeat)
            base = None
            if bench.baseline is not None:
                base = best_time(bench.baseline, max(1, bench.repeat // 2)) * bench.baseline_scale
            rows.append((bench, t, base))
            print(f"  ran {bench.name}", file=sys.stderr)
    header = (
        f"{'benchmark':58s} {'time':>10s} {'target':>10s} {'ok':>3s} "
        f"{'baseline':>10s} {'ratio':>8s}"
    )
    print(header)
    print("-" * len(header))
    for bench, t, base in rows:
        target = f"{bench.target_s * 1e3:8.1f}ms" if bench.target_s else "-"
        ok = "-" if bench.target_s is None else ("yes" if t <= bench.target_s else "NO")
        base_s = f"{base * 1e3:8.1f}ms" if base is not None else "-"
        ratio = f"{base / t:7.1f}x" if base is not None else "-"
        print(f"{bench.name:58s} {t * 1e3:8.2f}ms {target:>10s} {ok:>3s} {base_s:>10s} {ratio:>8s}")
        if base is not None:
            print(f"{'  baseline: ' + bench.baseline_name:58s}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
