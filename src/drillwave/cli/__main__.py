"""``python -m drillwave.cli``: the ``drillwave`` command line."""

from drillwave.cli.command import main

if __name__ == "__main__":
    raise SystemExit(main())
