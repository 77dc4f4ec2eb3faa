"""Critical buckling loads of a drillstring in compression, and where they are exceeded.

The axial force used is the soft-string (buoyed, i.e. effective) axial force of
:mod:`drillwave.mechanics.torque_drag`: tension positive, compression negative. Buckling is
governed by the effective force (Lubinski 1950), which is what the buoyancy-factor method gives
for a string open at the bit and full of the same mud inside and out.

Critical compressive forces (positive numbers) [N]:

- Sinusoidal (lateral) buckling in an inclined hole, Dawson & Paslay (1984)::

      F_s = 2 sqrt(E I w sin α / r)

- Helical buckling in an inclined hole, Chen, Lin & Cheatham (1990)::

      F_h = 2 √2 sqrt(E I w sin α / r)

- Vertical-well limits, used where the inclined formulas vanish as ``sin α → 0``: sinusoidal
  ``2.55 (E I w²)^(1/3)`` (Lubinski 1950; Wu & Juvkam-Wold 1993) and helical
  ``5.55 (E I w²)^(1/3)`` (Wu & Juvkam-Wold 1993).

Each critical force is the larger of its inclined and vertical value, so the inclined formula
governs in deviated hole and the vertical limit near vertical (the crossover is at a few
degrees for drill pipe). ``E`` is Young's modulus, ``I = π/64 (od⁴ − id⁴)`` the bending moment
of inertia of the body (half the polar moment), ``w`` the buoyed weight per length and
``r = (hole diameter − contact OD) / 2`` the radial clearance. Where the clearance is zero or
negative (a full-gauge stabilizer) the element cannot buckle and the critical forces are
infinite.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

SINUSOIDAL_VERTICAL_COEFFICIENT = 2.55
"""Sinusoidal buckling in a vertical well, ``F = 2.55 (E I w²)^(1/3)`` (Lubinski 1950;
Wu & Juvkam-Wold 1993) [-]."""

HELICAL_VERTICAL_COEFFICIENT = 5.55
"""Helical buckling in a vertical well, ``F = 5.55 (E I w²)^(1/3)`` (Wu & Juvkam-Wold 1993) [-]."""


def critical_buckling_forces(
    inclination_rad,
    buoyed_weight_n_per_m,
    youngs_modulus_pa,
    moment_of_inertia_m4,
    radial_clearance_m,
) -> tuple[np.ndarray, np.ndarray]:
    """Sinusoidal and helical critical compressive forces, element by element.

    Dawson & Paslay (1984) ``F_s = 2 sqrt(E I w sin α / r)``; Chen, Lin & Cheatham (1990)
    ``F_h = 2√2 sqrt(E I w sin α / r)``; each raised to at least its vertical-well limit
    ``2.55 (E I w²)^(1/3)`` (sinusoidal, Lubinski 1950; Wu & Juvkam-Wold 1993) and
    ``5.55 (E I w²)^(1/3)`` (helical, Wu & Juvkam-Wold 1993).

    Parameters
    ----------
    inclination_rad : array_like, shape (n,)
        Inclination of each element [rad].
    buoyed_weight_n_per_m : array_like, shape (n,)
        Buoyed weight per length [N/m], ``>= 0``.
    youngs_modulus_pa : array_like, shape (n,)
        Young's modulus [Pa].
    moment_of_inertia_m4 : array_like, shape (n,)
        Bending (area) moment of inertia ``π/64 (od⁴ − id⁴)`` [m⁴].
    radial_clearance_m : array_like, shape (n,)
        Radial clearance between the contact OD and the hole [m]; ``<= 0`` means no room to
        buckle (critical forces ``inf``).

    Returns
    -------
    sinusoidal_n, helical_n : ndarray, shape (n,)
        Critical compressive forces [N] (positive; ``inf`` where the clearance is ``<= 0``).
    """
    sin_a = np.abs(np.sin(np.asarray(inclination_rad, dtype=float)))
    w = np.asarray(buoyed_weight_n_per_m, dtype=float)
    ei = np.asarray(youngs_modulus_pa, dtype=float) * np.asarray(moment_of_inertia_m4, dtype=float)
    r = np.asarray(radial_clearance_m, dtype=float)
    sin_a, w, ei, r = np.broadcast_arrays(sin_a, w, ei, r)
    room = r > 0.0
    ratio = np.divide(ei * w * sin_a, r, out=np.zeros_like(r), where=room)
    inclined = 2.0 * np.sqrt(ratio)
    vertical = np.cbrt(ei * w * w)
    sinusoidal = np.maximum(inclined, SINUSOIDAL_VERTICAL_COEFFICIENT * vertical)
    helical = np.maximum(np.sqrt(2.0) * inclined, HELICAL_VERTICAL_COEFFICIENT * vertical)
    sinusoidal = np.where(room, sinusoidal, np.inf)
    helical = np.where(room, helical, np.inf)
    return sinusoidal, helical


def element_compression(tension_n) -> np.ndarray:
    """Largest compressive force in each element [N] (positive = compression).

    Parameters
    ----------
    tension_n : array_like, shape (..., n+1)
        Axial force at the nodes [N], tension positive.

    Returns
    -------
    ndarray, shape (..., n)
        ``−min(F_top, F_bot)`` for each element: the more compressive end governs (the
        soft-string force varies monotonically along an element).
    """
    t = np.asarray(tension_n, dtype=float)
    return -np.minimum(t[..., :-1], t[..., 1:])


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.flags.writeable = False
    return a


def _finite_or_none(values: np.ndarray) -> list:
    return [float(v) if np.isfinite(v) else None for v in values]


@dataclass(frozen=True, eq=False)
class BucklingResult:
    """Buckling check of every element, for each torque-and-drag mode.

    Attributes
    ----------
    element_md_m : ndarray, shape (n,)
        MD of each element's midpoint [m].
    radial_clearance_m : ndarray, shape (n,)
        ``(hole diameter − contact OD) / 2`` [m].
    sinusoidal_n, helical_n : ndarray, shape (n,)
        Critical compressive forces [N] (see :func:`critical_buckling_forces`; ``inf`` where
        the element cannot buckle).
    compression_n : Mapping[str, ndarray (n,)]
        Largest compressive force in each element per mode [N] (positive = compression).
    sinusoidal : Mapping[str, ndarray of bool (n,)]
        Elements whose compression exceeds the sinusoidal critical force, per mode.
    helical : Mapping[str, ndarray of bool (n,)]
        Elements whose compression exceeds the helical critical force, per mode.
    """

    element_md_m: np.ndarray
    radial_clearance_m: np.ndarray
    sinusoidal_n: np.ndarray
    helical_n: np.ndarray
    compression_n: Mapping[str, np.ndarray]
    sinusoidal: Mapping[str, np.ndarray]
    helical: Mapping[str, np.ndarray]

    @property
    def any_sinusoidal(self) -> dict[str, bool]:
        """Whether any element buckles sinusoidally, per mode."""
        return {mode: bool(flags.any()) for mode, flags in self.sinusoidal.items()}

    @property
    def any_helical(self) -> dict[str, bool]:
        """Whether any element buckles helically, per mode."""
        return {mode: bool(flags.any()) for mode, flags in self.helical.items()}

    def to_json(self) -> dict:
        """Plain-JSON dict (``null`` for infinite critical forces)."""
        return {
            "element_md_m": self.element_md_m.tolist(),
            "radial_clearance_m": self.radial_clearance_m.tolist(),
            "sinusoidal_critical_n": _finite_or_none(self.sinusoidal_n),
            "helical_critical_n": _finite_or_none(self.helical_n),
            "compression_n": {m: v.tolist() for m, v in self.compression_n.items()},
            "sinusoidal_buckled": {m: v.tolist() for m, v in self.sinusoidal.items()},
            "helical_buckled": {m: v.tolist() for m, v in self.helical.items()},
            "any_sinusoidal": self.any_sinusoidal,
            "any_helical": self.any_helical,
        }


def buckling_check(
    element_md_m,
    inclination_rad,
    buoyed_weight_n_per_m,
    youngs_modulus_pa,
    moment_of_inertia_m4,
    radial_clearance_m,
    tension_n: Mapping[str, np.ndarray],
) -> BucklingResult:
    """Critical buckling forces per element and the elements that exceed them, per mode.

    Parameters
    ----------
    element_md_m : array_like, shape (n,)
        MD of the element midpoints [m].
    inclination_rad, buoyed_weight_n_per_m, youngs_modulus_pa, moment_of_inertia_m4, \
radial_clearance_m : array_like, shape (n,)
        As in :func:`critical_buckling_forces`.
    tension_n : Mapping[str, ndarray (n+1,)]
        Axial force at the nodes per mode [N], tension positive.

    Returns
    -------
    BucklingResult
    """
    sinusoidal, helical = critical_buckling_forces(
        inclination_rad,
        buoyed_weight_n_per_m,
        youngs_modulus_pa,
        moment_of_inertia_m4,
        radial_clearance_m,
    )
    compression = {mode: _readonly(element_compression(t)) for mode, t in tension_n.items()}
    return BucklingResult(
        element_md_m=_readonly(np.asarray(element_md_m, dtype=float)),
        radial_clearance_m=_readonly(np.asarray(radial_clearance_m, dtype=float)),
        sinusoidal_n=_readonly(sinusoidal),
        helical_n=_readonly(helical),
        compression_n=MappingProxyType(compression),
        sinusoidal=MappingProxyType({m: _readonly(c > sinusoidal) for m, c in compression.items()}),
        helical=MappingProxyType({m: _readonly(c > helical) for m, c in compression.items()}),
    )
