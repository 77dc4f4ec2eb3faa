"""Drillstring imaging with torsional (and axial, flexural) waves, after Shor (2016) chapter 6.

- :mod:`~drillwave.imaging.record`: a uniformly sampled input/output record (:class:`Record`);
- :mod:`~drillwave.imaging.resolution`: wave speeds (eq. 6.1-6.5), the resolvable feature size
  (eq. 6.8) and its bandwidth limit, reflectivity against impedance contrast (eq. 6.9);
- :mod:`~drillwave.imaging.synthetic` (with ``synthetic_beam``, ``synthetic_string``,
  ``synthetic_rig``): synthetic experiments — a hammer on a free-free beam, the laboratory
  string of §6.5.2, a rig with its top drive — and the :data:`SYNTHETIC` registry;
- :mod:`~drillwave.imaging.filters`: matched, detrend, FIR derivative, Gaussian input
  (eq. 6.14), Butterworth, moving average;
- :mod:`~drillwave.imaging.estimation`: the H1 transfer function with Welch averaging and
  coherence, impulse responses from it and by regularised deconvolution;
- :mod:`~drillwave.imaging.correlation`: cross-correlation with pre-whitening;
- :mod:`~drillwave.imaging.inertia`: the top-drive inertia correction (eq. 6.10, 6.25) and its
  reflection (eq. 6.12-6.13);
- :mod:`~drillwave.imaging.mapping`, :mod:`~drillwave.imaging.dispersion`,
  :mod:`~drillwave.imaging.picking`: time-space maps, flexural dispersion compensation (Wilcox
  2003) and reflector picking with its uncertainty;
- :mod:`~drillwave.imaging.inversion` (with ``mass_coordinate``, ``inversion_fit``,
  ``inversion_result``): model-based inversion of an impedance map with the mass-coordinate
  wave equation (eq. 6.16-6.23) and adjoint gradients.
"""

from drillwave.imaging.inversion import invert_impedance
from drillwave.imaging.inversion_result import Inversion
from drillwave.imaging.record import Record, record
from drillwave.imaging.resolution import (
    reflection_coefficient,
    resolution_limit_m,
    resolvable_feature_m,
)
from drillwave.imaging.synthetic import SYNTHETIC, synthetic

__all__ = [
    "SYNTHETIC",
    "Inversion",
    "Record",
    "invert_impedance",
    "record",
    "reflection_coefficient",
    "resolution_limit_m",
    "resolvable_feature_m",
    "synthetic",
]
