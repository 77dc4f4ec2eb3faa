"""Drillstring imaging with torsional (and axial, flexural) waves, after Shor (2016) chapter 6.

- :mod:`~drillwave.imaging.record`: a uniformly sampled input/output record (:class:`Record`);
- :mod:`~drillwave.imaging.resolution`: wave speeds, resolvable feature size, reflectivity;
- :mod:`~drillwave.imaging.synthetic`: synthetic experiments (beam, laboratory string, rig);
- :mod:`~drillwave.imaging.filters`, :mod:`~drillwave.imaging.estimation`,
  :mod:`~drillwave.imaging.mapping`: filters, transfer-function and cross-correlation
  estimates, time–space maps and reflector picking;
- :mod:`~drillwave.imaging.inversion`: model-based inversion of an impedance map.
"""
