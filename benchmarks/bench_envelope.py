"""Stick-slip envelope: 20 RPM × 20 WOB, 60 s runs at 30 ft cells, for one controller (the stiff
PI) of the embedded ``stickslip`` case with the Stribeck bit scaled by the WOB, and the
frequency-domain prediction of the same 400 points (issue target: ≤ 60 s on the shared 2-core
machine).

The job is :func:`drillwave.analysis.envelope.stick_slip_envelope`: the 400 time-domain runs
(threads over both cores) plus the linear stability of steady rotation at each point (a
40-lump chain, roots by continuation along RPM). Baseline, in the same run: the prediction
alone (:func:`~drillwave.analysis.envelope.predict_stick_slip`), so the report shows what the
quick half costs beside the whole.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.analysis.envelope import predict_stick_slip, stick_slip_envelope
from drillwave.analysis.metrics import RPM
from drillwave.case import load_case

KLBF = 4448.2216152605
CELL_M = 30 * 0.3048
RPMS = np.linspace(10, 200, 20) * RPM
WOBS = np.linspace(5, 40, 20) * KLBF


def _case():
    return load_case("stickslip").replace(
        bit_rock={"reference_wob": "20 klbf"}, operation={"wob": "20 klbf"}
    )


def _envelope():
    case = _case()

    def run():
        return stick_slip_envelope(
            case, RPMS, WOBS, controllers="stiff", duration_s=60.0, cell_length_m=CELL_M
        )

    return run


def _prediction():
    case = _case()

    def run():
        return predict_stick_slip(case, RPMS, WOBS, controller="stiff")

    return run


def benchmarks() -> list[Benchmark]:
    return [
        Benchmark(
            name="stick-slip envelope: 20 rpm x 20 WOB x 60 s at 30 ft cells, one controller",
            run=_envelope(),
            target_s=60.0,
            baseline=_prediction(),
            baseline_name="the frequency-domain prediction of the same grid alone",
            repeat=2,
        )
    ]
