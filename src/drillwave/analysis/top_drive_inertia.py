"""Reflection and transmission of the top drive's inertia alone, without and with a
velocity-dependent friction (Shor 2016 §6.3.2.2, eq. 6.10–6.13, Fig. 6.3–6.4).

With no control acting (zero gains), the top drive is its inertia J and, in eq. 6.13, a friction
torque proportional to speed, ``τ_td = (jωJ + b) φ̇``. Its mobility in the dissertation's
chapter-6 convention (eq. 6.11) is ``z_td = 1/(jωJ + b)``, and a torque wave arriving from a pipe
of mobility z0 is reflected with the amplitude coefficient (eq. 6.12)::

    Γ = (z0 − z_td)/(z0 + z_td)

(+1 at a rigid top, −1 at a free one, 0 when matched). Chapter 5 counts the pipe torque the other
way: its top-drive mobility is ``Z_td = −z_td`` (eq. 5.28 with zero gains, ``−1/(Is + b)``), and
its power reflectivity (eq. 5.29) is ``|Γ|²``. The curves are computed with the same objects as
the controller analysis (:class:`drillwave.control.controllers.Controller`, a ``pi`` of zero
gains on a top drive of inertia J and viscous friction b).

What follows:

- a pure inertia (b = 0) is lossless: ``|Γ| = 1`` at every frequency (it absorbs nothing), while
  Γ turns from −1 (the top moves with the pipe, like a free end) to +1 (it stands, like a wall)
  around the cut-off ``f_c = 1/(2π J z0)``; the speed the top takes up, ``1 − Γ =
  2/(1 + jωJ z0)``, falls off as a first-order low pass there: above f_c the inertia reflects,
  and the larger J the lower f_c (§6.3.2.2);
- with friction the top absorbs ``1 − |Γ|² = 4 z0 b/((1 + z0 b)² + (z0 ωJ)²)``: most at low
  frequency, half of that at ``f = (Z + b)/(2π J)`` (Z = 1/z0).

The default pipe is Fig. 6.3's, z0 = 1/500 rad/(N·m·s) (Z = 500 N·m·s/rad), unless a case gives
its top pipe; the default friction is b = Z (the value that absorbs a low-frequency wave
completely), unless the case's top drive has a viscous friction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.controllers import log_frequency_grid
from drillwave.errors import InputError, number_argument
from drillwave.results import Result, heading

FIG_6_3_PIPE_MOBILITY = 1.0 / 500.0
"""Pipe mobility of Shor (2016) Fig. 6.3, "an impedance of 1/500" [rad/(N·m·s)]."""

DEFAULT_INERTIAS_KG_M2 = (300.0, 600.0, 1200.0, 2400.0, 4800.0)
"""Inertias of the default range [kg·m²]: halving and doubling Table 5.2's 1200 kg·m²."""

INERTIA_SCALES = (0.25, 0.5, 1.0, 2.0, 4.0)
"""Multipliers of a case's top-drive inertia for the default range [-]."""


def _inertias(values) -> np.ndarray:
    try:
        array = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise InputError(
            f"inertias_kg_m2 must be numbers [kg·m²], got {values!r}", parameter="inertias_kg_m2"
        ) from None
    if array.ndim != 1 or array.size == 0:
        raise InputError(
            "give one or more inertias [kg·m²] (inertias_kg_m2)", parameter="inertias_kg_m2"
        )
    if not np.all(np.isfinite(array)) or np.any(array <= 0):
        raise InputError(
            "inertias_kg_m2 must be finite and > 0 [kg·m²] (a top drive has an inertia)",
            parameter="inertias_kg_m2",
        )
    return array


def inertia_reflection(frequency_hz, inertia_kg_m2: float, viscous_nm_s_per_rad: float, z0):
    """Γ of eq. 6.12 for a top drive of inertia J and viscous friction b (eq. 6.13), computed
    with :class:`~drillwave.control.controllers.Controller` (a ``pi`` of zero gains).

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz], > 0.
    inertia_kg_m2 : float
        J [kg·m²], > 0.
    viscous_nm_s_per_rad : float
        b [N·m·s/rad], ≥ 0.
    z0 : float
        Pipe mobility [rad/(N·m·s)], > 0.

    Returns
    -------
    numpy.ndarray of complex
        Γ = (z0 − z_td)/(z0 + z_td) with z_td = −Z_td (module docstring).
    """
    from drillwave.case import PIControl, TopDrive
    from drillwave.control.controllers import Controller

    top_drive = TopDrive(inertia=float(inertia_kg_m2), friction={"viscous": viscous_nm_s_per_rad})
    inertia = Controller("inertia", PIControl(kind="pi", kp=0.0, ki=0.0), top_drive, float(z0))
    s = 2j * np.pi * np.asarray(frequency_hz, dtype=float)
    z_td = -inertia.top_drive_mobility(s)
    return (z0 - z_td) / (z0 + z_td)


@dataclass(frozen=True, eq=False)
class TopDriveInertiaResult(Result):
    """Reflection of the top drive's inertia, without and with friction (Fig. 6.3–6.4).

    Attributes
    ----------
    frequency_hz : numpy.ndarray, shape (F,)
        Frequencies [Hz].
    inertias_kg_m2 : numpy.ndarray, shape (J,)
        Top-drive inertias [kg·m²].
    viscous_nm_s_per_rad : float
        The velocity-dependent friction b of the second set [N·m·s/rad].
    pipe_mobility_rad_per_nm_s : float
        z0 of the pipe [rad/(N·m·s)].
    reflection : numpy.ndarray of complex, shape (2, J, F)
        Γ of eq. 6.12: ``[0]`` inertia only, ``[1]`` with the friction.
    """

    frequency_hz: np.ndarray
    inertias_kg_m2: np.ndarray
    viscous_nm_s_per_rad: float
    pipe_mobility_rad_per_nm_s: float
    reflection: np.ndarray

    @property
    def power_reflectivity(self) -> np.ndarray:
        """|Γ|², shape (2, J, F) [-] (eq. 5.29)."""
        return np.abs(self.reflection) ** 2

    @property
    def power_transmissivity(self) -> np.ndarray:
        """1 − |Γ|²: the share of the incident power the top drive absorbs, shape (2, J, F)."""
        return 1.0 - self.power_reflectivity

    @property
    def speed_transmission(self) -> np.ndarray:
        """|1 − Γ|: the top's speed per incident speed wave, shape (2, J, F) [-]."""
        return np.abs(1.0 - self.reflection)

    @property
    def cutoff_hz(self) -> np.ndarray:
        """f_c = 1/(2π J z0) per inertia [Hz]: Re Γ = 0, |1 − Γ| = √2 (inertia only)."""
        return 1.0 / (2.0 * math.pi * self.inertias_kg_m2 * self.pipe_mobility_rad_per_nm_s)

    @property
    def half_absorption_hz(self) -> np.ndarray:
        """(Z + b)/(2π J) per inertia [Hz]: with friction, where the absorbed power is half its
        low-frequency value."""
        impedance = 1.0 / self.pipe_mobility_rad_per_nm_s
        return (impedance + self.viscous_nm_s_per_rad) / (2.0 * math.pi * self.inertias_kg_m2)

    def _set(self, k: int) -> dict:
        gamma = self.reflection[k]
        return {
            "reflection": {"re": gamma.real.tolist(), "im": gamma.imag.tolist()},
            "power_reflectivity": self.power_reflectivity[k].tolist(),
            "power_transmissivity": self.power_transmissivity[k].tolist(),
            "speed_transmission": self.speed_transmission[k].tolist(),
        }

    def to_json(self) -> dict:
        """``frequency_hz``, ``inertia_kg_m2``, ``viscous_friction_nm_s_per_rad``,
        ``pipe_mobility_rad_per_nm_s``, ``cutoff_hz``, ``half_absorption_hz``, and per set
        (``inertia_only``, ``with_friction``) ``reflection`` (``re``/``im``, one row per
        inertia), ``power_reflectivity``, ``power_transmissivity``, ``speed_transmission``."""
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "inertia_kg_m2": self.inertias_kg_m2.tolist(),
            "viscous_friction_nm_s_per_rad": float(self.viscous_nm_s_per_rad),
            "pipe_mobility_rad_per_nm_s": float(self.pipe_mobility_rad_per_nm_s),
            "cutoff_hz": self.cutoff_hz.tolist(),
            "half_absorption_hz": self.half_absorption_hz.tolist(),
            "inertia_only": self._set(0),
            "with_friction": self._set(1),
        }

    def to_dataframe(self):
        """One row per friction × inertia × frequency: ``viscous_friction_nm_s_per_rad``,
        ``inertia_kg_m2``, ``frequency_hz``, ``reflection_re``, ``reflection_im``,
        ``power_reflectivity``, ``power_transmissivity``, ``speed_transmission``."""
        from drillwave.results import long_frame

        return long_frame(
            {
                "viscous_friction_nm_s_per_rad": np.array([0.0, self.viscous_nm_s_per_rad]),
                "inertia_kg_m2": self.inertias_kg_m2,
                "frequency_hz": self.frequency_hz,
            },
            {
                "reflection_re": self.reflection.real,
                "reflection_im": self.reflection.imag,
                "power_reflectivity": self.power_reflectivity,
                "power_transmissivity": self.power_transmissivity,
                "speed_transmission": self.speed_transmission,
            },
        )

    def summary(self, units: str | None = None) -> str:
        """Per inertia: the cut-off above which it reflects, and what the friction absorbs.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol (inertias are in kg·m² in both).
        """
        self.display_units(units)
        z0 = self.pipe_mobility_rad_per_nm_s
        b = self.viscous_nm_s_per_rad
        low = self.power_transmissivity[1, :, 0]
        lines = [
            heading(
                self,
                f"top-drive inertia against a pipe of z0 = {z0:.4g} rad/(N·m·s) "
                f"(Z = {1 / z0:.4g} N·m·s/rad), eq. 6.12-6.13; friction b = {b:.4g} N·m·s/rad",
            ),
            "  inertia alone: |Γ| = 1 at every frequency (nothing absorbed); above f_c the top "
            "stands like a wall (Γ → +1)",
            f"  {'J [kg·m²]':>10s} {'f_c [Hz]':>9s}  with friction: absorbed at "
            f"{self.frequency_hz[0]:.3g} Hz, half of it at [Hz]",
        ]
        for j, inertia in enumerate(self.inertias_kg_m2):
            lines.append(
                f"  {inertia:10.4g} {self.cutoff_hz[j]:9.3g}  {low[j]:27.3f} "
                f"{self.half_absorption_hz[j]:9.3g}"
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Fig. 6.3 (inertia only) above Fig. 6.4 (with friction): amplitude and power.

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            Axes for the amplitude and power panels of the set with friction; a new figure
            with both sets when omitted.
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol.
        """
        from drillwave.plot.controllers import plot_top_drive_inertia

        return plot_top_drive_inertia(self, ax=ax, units=self.display_units(units))


def top_drive_inertia(
    case=None,
    *,
    inertias_kg_m2=None,
    viscous_nm_s_per_rad: float | None = None,
    pipe_mobility_rad_per_nm_s: float | None = None,
    fmin_hz: float = 0.001,
    fmax_hz: float = 10.0,
    n: int = 400,
) -> TopDriveInertiaResult:
    """Reflection and transmission of a top drive's inertia against frequency for a range of
    inertias, without and with a velocity-dependent friction (Shor 2016 eq. 6.10–6.13,
    Fig. 6.3–6.4).

    Parameters
    ----------
    case : drillwave.case.Case, str or Path, optional
        A case: its top pipe's z0, its top drive's inertia (the middle of the default range)
        and viscous friction. Without one, Fig. 6.3's pipe (z0 = 1/500 rad/(N·m·s)).
    inertias_kg_m2 : sequence of float, optional
        Inertias J [kg·m²], > 0; default the case's × (0.25, 0.5, 1, 2, 4), or 300 to
        4800 kg·m² without a case.
    viscous_nm_s_per_rad : float, optional
        Friction b of eq. 6.13 [N·m·s/rad], ≥ 0; default the case's top-drive viscous
        friction when it has one, else the pipe's impedance Z = 1/z0.
    pipe_mobility_rad_per_nm_s : float, optional
        z0 [rad/(N·m·s)], > 0; default the case's top pipe, or 1/500.
    fmin_hz, fmax_hz : float
        Frequency range [Hz] (logarithmic grid); default 0.001 to 10 Hz.
    n : int
        Number of frequencies; default 400.

    Returns
    -------
    TopDriveInertiaResult

    Raises
    ------
    InputError
        Naming the argument that is not allowed.
    """
    frequency = log_frequency_grid(fmin_hz, fmax_hz, n)
    top_drive = None
    label, units = "", "si"
    if case is not None:
        from drillwave.case import as_case
        from drillwave.model import StringModel

        case = case.case if isinstance(case, StringModel) else as_case(case)
        top_drive = case.top_drive
        label, units = case.name, case.units
    if pipe_mobility_rad_per_nm_s is not None:
        z0 = number_argument(pipe_mobility_rad_per_nm_s, "pipe_mobility_rad_per_nm_s", above=0)
    elif case is not None:
        from drillwave.control.controllers import pipe_mobility

        z0 = pipe_mobility(case)
    else:
        z0 = FIG_6_3_PIPE_MOBILITY
    if inertias_kg_m2 is not None:
        inertias = _inertias(inertias_kg_m2)
    elif top_drive is not None:
        inertias = top_drive.quill_inertia_kg_m2 * np.asarray(INERTIA_SCALES)
    else:
        inertias = np.asarray(DEFAULT_INERTIAS_KG_M2)
    if viscous_nm_s_per_rad is not None:
        b = number_argument(viscous_nm_s_per_rad, "viscous_nm_s_per_rad", minimum=0.0)
    elif top_drive is not None and top_drive.friction.viscous > 0:
        b = float(top_drive.friction.viscous)
    else:
        b = 1.0 / z0
    reflection = np.empty((2, inertias.size, frequency.size), dtype=complex)
    for k, friction in enumerate((0.0, b)):
        for j, inertia in enumerate(inertias):
            reflection[k, j] = inertia_reflection(frequency, inertia, friction, z0)
    return TopDriveInertiaResult(
        frequency_hz=frequency,
        inertias_kg_m2=inertias,
        viscous_nm_s_per_rad=b,
        pipe_mobility_rad_per_nm_s=z0,
        reflection=reflection,
        case_units=units,
        case_label=label,
    )


__all__ = [
    "DEFAULT_INERTIAS_KG_M2",
    "FIG_6_3_PIPE_MOBILITY",
    "INERTIA_SCALES",
    "TopDriveInertiaResult",
    "inertia_reflection",
    "top_drive_inertia",
]
