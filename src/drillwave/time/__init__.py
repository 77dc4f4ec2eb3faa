"""Time-domain solvers on the shared string model (Shor 2016 §3.3, chapter 5).

- :func:`time_line` cuts a :class:`~drillwave.model.StringModel` into cells of equal travel
  time with lumped damping, wall friction and inertia (:class:`TimeLine`);
- :func:`run_line` runs the compiled wave kernel (Riemann invariants at CFL = 1, distributed
  stick/slip, the ends, the top-drive chain) and returns a :class:`LineRun`;
- :class:`BitLaw` is the Stribeck bit–rock law of Shor (2016) eq. 5.17 with a stick phase;
- :func:`lumped_model` builds the lumped n-DOF model of eq. 3.99–3.104 / 5.12–5.16
  (:class:`LumpedModel`: M, C, K, state space, G(s), modes, python-control, time stepping).

Derivations: ``docs/models/time-domain.md``, ``docs/models/lumped.md``.
"""

from drillwave.time.bit import BitLaw
from drillwave.time.characteristics import LineRun, Section, TimeLine, run_line, time_line
from drillwave.time.lumped import LumpedModel, lumped_model

__all__ = [
    "BitLaw",
    "LineRun",
    "LumpedModel",
    "Section",
    "TimeLine",
    "lumped_model",
    "run_line",
    "time_line",
]
