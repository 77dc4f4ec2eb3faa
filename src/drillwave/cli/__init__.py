"""The ``drillwave`` command line.

``drillwave <verb> [ARGS] [--json] [--units si|oilfield] [-o PATH]``

The verbs, the public functions they call and their options are one table,
:data:`drillwave.cli.table.VERBS`; :mod:`drillwave.cli.parse` reads command-line values
(lengths in the case's units) into the SI arguments of those functions;
:mod:`drillwave.cli.command` builds the argparse parser from the table and runs a verb.
``python -m drillwave`` and ``python -m drillwave.cli`` run it too.

Exit status: 0 success; 2 bad input, with one line ``error: <file>[:<where>]: <what>`` on
stderr and no traceback; 1 an internal failure. ``--json`` prints one JSON object on stdout
and nothing else there; JSON keys are SI with a unit suffix whatever ``--units`` says.
"""

from drillwave.cli.command import build_parser, main

__all__ = ["build_parser", "main"]
