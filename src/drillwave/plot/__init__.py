"""drillwave.plot: every figure of drillwave, one module per result family.

Each ``plot_<thing>(result, ax=None, units="si", ...)`` draws a result (SI data) in a unit
system and returns the matplotlib Figure; the results' ``plot()`` methods delegate here and
import these modules lazily, so computing a result never imports matplotlib.

- :mod:`~drillwave.plot.axes`: shared helpers (axes, display units, labels);
- :mod:`~drillwave.plot.check` (the string as placed), :mod:`~drillwave.plot.survey`,
  :mod:`~drillwave.plot.torque_drag`, :mod:`~drillwave.plot.frequency`,
  :mod:`~drillwave.plot.damping`;
- :mod:`~drillwave.plot.modes`, :mod:`~drillwave.plot.bounce`, :mod:`~drillwave.plot.spectra`,
  :mod:`~drillwave.plot.aot`, :mod:`~drillwave.plot.attenuation`.
"""
