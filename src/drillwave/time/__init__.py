"""Time-domain solvers on the shared string model (Shor 2016 §3.3, chapter 5).

- :func:`time_line` cuts a :class:`~drillwave.model.StringModel` into cells of equal travel
  time with lumped damping, wall friction and inertia (:class:`TimeLine`);
- :func:`run_line` runs the compiled wave kernel (Riemann invariants at CFL = 1, distributed
  stick/slip, the ends, the top-drive chain) and returns a :class:`LineRun`;
- :class:`BitLaw` is the Stribeck bit–rock law of Shor (2016) eq. 5.17 with a stick phase.

Derivation: ``docs/models/time-domain.md``.
"""

from drillwave.time.bit import BitLaw
from drillwave.time.characteristics import LineRun, Section, TimeLine, run_line, time_line

__all__ = ["BitLaw", "LineRun", "Section", "TimeLine", "run_line", "time_line"]
