"""The ``drillwave`` command line.

``drillwave <verb> [ARGS] [--json] [--units si|oilfield] [-o PATH]``

The verbs, the public functions they call and their options are one table,
:data:`drillwave.cli.table.VERBS`; :mod:`drillwave.cli.parse` reads command-line values
(lengths in the case's units) into the SI arguments of those functions;
:mod:`drillwave.cli.command` builds the argparse parser from the table and runs a verb.
``python -m drillwave`` and ``python -m drillwave.cli`` run it too.

Exit status: 0 success; 2 bad input, with one line ``error: <file>[:<where>]: <what>`` on
stderr and no traceback; 1 an internal failure. ``--json`` prints one JSON object on stdout
and nothing else there; JSON keys are SI with a unit suffix whatever ``--units`` says. stderr
holds only ``error:`` and ``warning:`` lines (and ``wrote <path>``, progress without ``--json``):
Python warnings raised during a run are not printed. Sizes an input sets (stations, depths,
frequencies, RPM points and their products) are refused before the work, with the limit in the
message (:mod:`drillwave.limits`).
"""

from drillwave.cli.command import build_parser, main

__all__ = ["build_parser", "main"]
