"""drillwave benchmarks: ``python -m benchmarks`` prints a table of timings and ratios."""
