"""drillwave: the drillstring as a waveguide for axial and torsional waves.

Implements the system of Shor (2016), *The effect of well path, tortuosity and drillstring
design on the transmission of axial and torsional vibrations from the bit and mitigation
control strategies* (PhD dissertation, UT Austin), and goes beyond it.

SI units inside (m, kg, s, N, N·m, rad, Pa); oilfield units at the edges.
"""

from drillwave.errors import InputError

__version__ = "0.1.0"

__all__ = ["InputError", "__version__"]
