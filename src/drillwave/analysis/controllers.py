"""Top-drive controllers in the frequency domain: mobility, reflectivity and sensitivity of each
controller of a case (Shor 2016 §5.7.1 and §5.7.3, eq. 5.25–5.38, Fig. 5.36–5.37).

:func:`controllers` evaluates, for every ``controllers:`` entry of a case (or the ones named),
on a logarithmic frequency grid ``s = 2πi f`` (eq. 5.38):

- the top-drive mobility ``Z_td(s) = ω_pipe/T_pipe`` [rad/(N·m·s)] of
  :meth:`drillwave.control.controllers.Controller.top_drive_mobility` — eq. 5.28 for the PI
  kinds, eq. 5.36 (with the torque path through the controller, the dimensionally consistent
  form) for impedance matching — built from the same block parameters the time-domain chain
  steps (:mod:`drillwave.control.chain`);
- the power reflectivity ``R = |(Z_td + z0)/(Z_td − z0)|²`` (eq. 5.29) against the top pipe's
  mobility z0 = 1/(J_p√(ρG)) (eq. 5.24): 1 for a rigid or free top, 0 for a matched one
  (``Z_td = −z0``), above 1 where the top drive injects energy into the string (§5.7.3.2);
- the sensitivity ``|S| = |I s Z_td|`` (eq. 5.30/5.37): the top drive's reaction to a change of
  pipe torque; above 2, "problems may arise from controller activity" (§5.7.3.1).

A controller of kind ``speed`` (the top follows the set point exactly) is a rigid top:
``Z_td = 0``, R = 1, S = 0.

The summary gives per controller the frequency bands where R < 1 (the top absorbs), the
lowest R (the strongest absorption) and the peak R, each with its frequency, the peak
sensitivity, and the bands where R > 1. Band edges are interpolated linearly in log f between
grid points; R within :data:`ROUND_OFF` of 1 counts as 1.

The dissertation prints no constants for the impedance-matching observer (§5.6.4); the shapes
of Fig. 5.37 (peaks of R of 1.2 and 1.45 near 1 Hz for 50 % and 100 % matching) depend on them.
With the chain's first-order torque low pass and Table 5.2's delays, R > 1 begins above 1.5 Hz
whatever the low pass's time constant (5 ms to 5 s, high pass 1 s): the observer's lag reaches
90° only where the top drive's inertia takes over from the speed loop. Peaks near 1 Hz need a
steeper low pass (two first-order stages of about 0.45 s give 1.21 and 1.48 at 0.77 Hz).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError, format_value, number_argument, whole_number_argument
from drillwave.limits import MIN_FREQUENCY_HZ
from drillwave.results import Result, heading

DEFAULT_FMIN_HZ = 0.01
"""Lowest frequency of the default grid [Hz]."""

DEFAULT_FMAX_HZ = 50.0
"""Highest frequency of the default grid [Hz] (beyond the R > 1 peaks of the observers)."""

DEFAULT_POINTS = 1000
"""Frequencies of the default grid (logarithmic)."""

MAX_POINTS = 200_000
"""Most frequencies one grid may have."""

MAX_FREQUENCY_HZ = 1e5
"""Highest frequency a grid may reach [Hz]."""

ROUND_OFF = 1e-9
"""How far R must be from 1 to count as absorbing (R < 1) or injecting (R > 1) [-]: a lossless
top computes to 1 within round-off."""

SENSITIVITY_LIMIT = 2.0
"""Sensitivity above which controller activity may cause problems (Shor 2016 §5.7.3.1) [-]."""

OBSERVER_KINDS = ("impedance_matching", "z_torque")
"""Controller kinds with a torque observer (Fig. 5.37); the others are PI-type (Fig. 5.36)."""


def log_frequency_grid(
    fmin_hz: float = DEFAULT_FMIN_HZ, fmax_hz: float = DEFAULT_FMAX_HZ, n: int = DEFAULT_POINTS
) -> np.ndarray:
    """A logarithmic frequency grid from ``fmin_hz`` to ``fmax_hz`` [Hz], checked.

    Parameters
    ----------
    fmin_hz : float
        Lowest frequency [Hz], at least :data:`drillwave.limits.MIN_FREQUENCY_HZ` (1e-6 Hz:
        below it the controllers' integrators overflow in double precision).
    fmax_hz : float
        Highest frequency [Hz], above ``fmin_hz`` and at most :data:`MAX_FREQUENCY_HZ`.
    n : int
        Number of frequencies, 2 to :data:`MAX_POINTS`.

    Returns
    -------
    numpy.ndarray, shape (n,)

    Raises
    ------
    InputError
        Naming ``fmin_hz``, ``fmax_hz`` or ``n``.
    """
    low = number_argument(fmin_hz, "fmin_hz", above=0.0)
    high = number_argument(fmax_hz, "fmax_hz", above=0.0)
    if low < MIN_FREQUENCY_HZ:
        raise InputError(
            f"the lowest frequency must be at least {MIN_FREQUENCY_HZ:g} Hz, got "
            f"{format_value(low)} Hz",
            parameter="fmin_hz",
        )
    if high <= low:
        raise InputError(
            f"fmax_hz ({high:g} Hz) must be above fmin_hz ({low:g} Hz)", parameter="fmax_hz"
        )
    if high > MAX_FREQUENCY_HZ:
        raise InputError(
            f"fmax_hz must be at most {MAX_FREQUENCY_HZ:g} Hz, got {high:g}", parameter="fmax_hz"
        )
    count = whole_number_argument(n, "n", minimum=2, maximum=MAX_POINTS)
    return np.geomspace(low, high, count)


def bands_below(frequency_hz, values, level: float = 1.0) -> list[tuple[float, float]]:
    """The frequency bands where ``values < level``, edges interpolated in log f [Hz].

    Parameters
    ----------
    frequency_hz : array_like, shape (n,)
        Increasing frequencies [Hz], > 0.
    values : array_like, shape (n,)
        The curve (a reflectivity) at those frequencies.
    level : float
        The threshold; default 1.

    Returns
    -------
    list of (float, float)
        ``(low, high)`` per band; a band reaching an end of the grid ends there.
    """
    f = np.asarray(frequency_hz, dtype=float)
    v = np.asarray(values, dtype=float)
    below = v < level
    bands = []
    k = 0
    n = f.size
    log_f = np.log(f)

    def edge(i: int) -> float:  # the crossing between grid points i and i + 1
        t = (level - v[i]) / (v[i + 1] - v[i])
        return float(np.exp(log_f[i] + t * (log_f[i + 1] - log_f[i])))

    while k < n:
        if not below[k]:
            k += 1
            continue
        start = k
        while k < n and below[k]:
            k += 1
        low = float(f[0]) if start == 0 else edge(start - 1)
        high = float(f[-1]) if k == n else edge(k - 1)
        bands.append((low, high))
    return bands


def controller_names(case, controllers=None) -> list[str]:
    """The names of the controllers to evaluate: those given, or every one of the case's.

    Parameters
    ----------
    case : drillwave.case.Case
        The case.
    controllers : str or sequence of str, optional
        Names (a comma-separated text, as the command line gives them, or a list); default
        every entry of the case's ``controllers`` section, in its order.

    Returns
    -------
    list of str

    Raises
    ------
    InputError
        A case without controllers (naming ``controllers`` of the case file), an empty list or
        a name the case does not have (``parameter="controllers"``, listing the names).
    """
    known = list(case.controllers or {})
    if not known:
        raise InputError(
            "the case has no controllers section (e.g. controllers: {stiff: {kind: pi, "
            "kp: 38000, ki: 100000}})",
            file=case.source,
            where="controllers",
        )
    if controllers is None:
        return known
    if isinstance(controllers, str):
        names = [c.strip() for c in controllers.split(",") if c.strip()]
    else:
        try:
            names = [str(c) for c in controllers]
        except TypeError:
            raise InputError(
                f"controllers must be names of the case's controllers, got {controllers!r}",
                parameter="controllers",
            ) from None
    if not names:
        raise InputError(
            f"give one or more controller names; the case's are {', '.join(known)}",
            parameter="controllers",
        )
    unknown = [n for n in names if n not in known]
    if unknown:
        raise InputError(
            f"no controller {', '.join(repr(n) for n in unknown)} in the case; its controllers "
            f"are {', '.join(known)}",
            parameter="controllers",
        )
    if len(set(names)) != len(names):
        raise InputError(
            f"a controller is named twice in {', '.join(names)}", parameter="controllers"
        )
    return names


@dataclass(frozen=True)
class ControllerFigures:
    """What the summary says about one controller's curves.

    Attributes
    ----------
    name : str
        The controller.
    kind : str
        Its kind.
    absorbing_bands_hz : tuple of (float, float)
        Bands where R < 1 [Hz].
    min_reflectivity, min_reflectivity_hz : float
        Lowest R [-] and its frequency [Hz].
    peak_reflectivity, peak_reflectivity_hz : float
        Highest R [-] and its frequency [Hz].
    peak_sensitivity, peak_sensitivity_hz : float
        Highest |S| [-] and its frequency [Hz].
    """

    name: str
    kind: str
    absorbing_bands_hz: tuple
    min_reflectivity: float
    min_reflectivity_hz: float
    peak_reflectivity: float
    peak_reflectivity_hz: float
    peak_sensitivity: float
    peak_sensitivity_hz: float

    def to_json(self) -> dict:
        """The figures as plain values (bands as ``[[low, high], ...]``)."""
        return {
            "kind": self.kind,
            "absorbing_bands_hz": [[lo, hi] for lo, hi in self.absorbing_bands_hz],
            "min_reflectivity": self.min_reflectivity,
            "min_reflectivity_hz": self.min_reflectivity_hz,
            "peak_reflectivity": self.peak_reflectivity,
            "peak_reflectivity_hz": self.peak_reflectivity_hz,
            "peak_sensitivity": self.peak_sensitivity,
            "peak_sensitivity_hz": self.peak_sensitivity_hz,
        }


def _peak_text(value: float) -> str:
    """A reflectivity above 1 for human lines: ``1.0659``, or ``1 + 3.1e-05`` when barely."""
    return f"1 + {value - 1.0:.1e}" if value - 1.0 < 1e-3 else f"{value:.4f}"


def _band_text(bands) -> str:
    if not bands:
        return "none"
    return ", ".join(f"{lo:.3g}-{hi:.3g} Hz" for lo, hi in bands)


@dataclass(frozen=True, eq=False)
class ControllersResult(Result):
    """Top-drive mobility, reflectivity and sensitivity of a case's controllers.

    Attributes
    ----------
    case_name : str
        The case.
    frequency_hz : numpy.ndarray, shape (F,)
        Frequencies [Hz] (logarithmic).
    pipe_mobility_rad_per_nm_s : float
        z0 = 1/(J_p√(ρG)) of the top pipe [rad/(N·m·s)] (Shor 2016 eq. 5.24).
    names : tuple of str
        The controllers, in the case's order (or as asked).
    kinds : tuple of str
        Their kinds.
    top_drive_mobility : numpy.ndarray of complex, shape (C, F)
        Z_td [rad/(N·m·s)] (eq. 5.28/5.36 corrected).
    reflectivity : numpy.ndarray, shape (C, F)
        Power reflectivity R (eq. 5.29) [-].
    sensitivity : numpy.ndarray, shape (C, F)
        |S| = |I s Z_td| (eq. 5.30/5.37) [-].
    """

    case_name: str
    frequency_hz: np.ndarray
    pipe_mobility_rad_per_nm_s: float
    names: tuple
    kinds: tuple
    top_drive_mobility: np.ndarray
    reflectivity: np.ndarray
    sensitivity: np.ndarray

    @property
    def observers(self) -> tuple[bool, ...]:
        """Per controller, whether it has a torque observer (:data:`OBSERVER_KINDS`, Fig. 5.37)
        rather than being PI-type (Fig. 5.36)."""
        return tuple(kind in OBSERVER_KINDS for kind in self.kinds)

    def figures(self, name: str) -> ControllerFigures:
        """The summary's figures of one controller.

        Parameters
        ----------
        name : str
            One of :attr:`names`.

        Returns
        -------
        ControllerFigures

        Raises
        ------
        InputError
            A name the result does not have (``parameter="name"``).
        """
        if name not in self.names:
            raise InputError(
                f"no controller '{name}' in the result; it has {', '.join(self.names)}",
                parameter="name",
            )
        i = self.names.index(name)
        f = self.frequency_hz
        r = self.reflectivity[i]
        s = self.sensitivity[i]
        low, high, peak = int(np.argmin(r)), int(np.argmax(r)), int(np.argmax(s))
        return ControllerFigures(
            name=name,
            kind=self.kinds[i],
            absorbing_bands_hz=tuple(bands_below(f, r, 1.0 - ROUND_OFF)),
            min_reflectivity=float(r[low]),
            min_reflectivity_hz=float(f[low]),
            peak_reflectivity=float(r[high]),
            peak_reflectivity_hz=float(f[high]),
            peak_sensitivity=float(s[peak]),
            peak_sensitivity_hz=float(f[peak]),
        )

    def to_json(self) -> dict:
        """``frequency_hz``, ``pipe_mobility_rad_per_nm_s``, ``reflectivity`` and
        ``sensitivity`` (``{controller: [...]}``), ``top_drive_mobility_rad_per_nm_s``
        (``{controller: {"re": [...], "im": [...]}}``), ``kinds`` and ``per_controller`` (the
        summary's figures)."""
        z = self.top_drive_mobility
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "pipe_mobility_rad_per_nm_s": float(self.pipe_mobility_rad_per_nm_s),
            "reflectivity": {n: self.reflectivity[i].tolist() for i, n in enumerate(self.names)},
            "sensitivity": {n: self.sensitivity[i].tolist() for i, n in enumerate(self.names)},
            "top_drive_mobility_rad_per_nm_s": {
                n: {"re": z[i].real.tolist(), "im": z[i].imag.tolist()}
                for i, n in enumerate(self.names)
            },
            "kinds": dict(zip(self.names, self.kinds, strict=True)),
            "per_controller": {n: self.figures(n).to_json() for n in self.names},
        }

    def to_dataframe(self):
        """One row per controller × frequency: ``controller``, ``kind``, ``frequency_hz``,
        ``reflectivity``, ``sensitivity``, ``top_drive_mobility_re``, ``top_drive_mobility_im``
        [rad/(N·m·s)]."""
        import pandas as pd

        count = self.frequency_hz.size
        return pd.DataFrame(
            {
                "controller": np.repeat(np.asarray(self.names, dtype=object), count),
                "kind": np.repeat(np.asarray(self.kinds, dtype=object), count),
                "frequency_hz": np.tile(self.frequency_hz, len(self.names)),
                "reflectivity": self.reflectivity.ravel(),
                "sensitivity": self.sensitivity.ravel(),
                "top_drive_mobility_re": self.top_drive_mobility.real.ravel(),
                "top_drive_mobility_im": self.top_drive_mobility.imag.ravel(),
            }
        )

    def summary(self, units: str | None = None) -> str:
        """Per controller: where R < 1, the lowest and the peak R, the peak sensitivity.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol (frequencies, R and S are the same in both).
        """
        self.display_units(units)
        f = self.frequency_hz
        z0 = self.pipe_mobility_rad_per_nm_s
        lines = [
            heading(
                self,
                f"top-drive reflectivity R (eq. 5.29) and sensitivity |S| (eq. 5.30/5.37), "
                f"{f[0]:.3g}-{f[-1]:.3g} Hz; top pipe z0 = {z0:.4g} rad/(N·m·s) "
                f"(Z = {1.0 / z0:.4g} N·m·s/rad)",
            ),
            f"  {'controller':18s} {'kind':18s} {'min R (at)':18s} {'peak R (at)':18s} "
            f"{'peak |S| (at)':18s} R < 1 (absorbs)",
        ]
        active = []
        injecting = []
        for name in self.names:
            fig = self.figures(name)
            lines.append(
                f"  {name:18s} {fig.kind:18s} "
                f"{fig.min_reflectivity:6.3f} ({fig.min_reflectivity_hz:6.3g} Hz) "
                f"{fig.peak_reflectivity:6.3f} ({fig.peak_reflectivity_hz:6.3g} Hz) "
                f"{fig.peak_sensitivity:6.2f} ({fig.peak_sensitivity_hz:6.3g} Hz) "
                f"{_band_text(fig.absorbing_bands_hz)}"
            )
            if fig.peak_sensitivity > SENSITIVITY_LIMIT:
                active.append(f"{name} ({fig.peak_sensitivity:.3g})")
            r = self.reflectivity[self.names.index(name)]
            above = bands_below(f, -r, -1.0 - ROUND_OFF)
            if above:
                injecting.append(
                    f"    {name}: {_band_text(above)}, peak {_peak_text(fig.peak_reflectivity)} at "
                    f"{fig.peak_reflectivity_hz:.3g} Hz"
                )
        if injecting:
            lines.append("  R > 1 (the top drive injects energy, §5.7.3.2):")
            lines.extend(injecting)
        if active:
            lines.append(
                f"  |S| > {SENSITIVITY_LIMIT:g} (controller activity may cause problems, "
                f"§5.7.3.1): " + ", ".join(active)
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """R and |S| against frequency side by side (Shor 2016 Fig. 5.36–5.37).

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            Axes for R and |S| (every controller on them); a new figure when omitted, with
            one row for the PI-type controllers (Fig. 5.36) and one for those with a torque
            observer (Fig. 5.37) when the result has both.
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol (the axes are the same in both).
        """
        from drillwave.plot.controllers import plot_controllers

        return plot_controllers(self, ax=ax, units=self.display_units(units))


def controllers(
    case,
    controllers=None,
    fmin_hz: float = DEFAULT_FMIN_HZ,
    fmax_hz: float = DEFAULT_FMAX_HZ,
    n: int = DEFAULT_POINTS,
) -> ControllersResult:
    """Top-drive mobility, power reflectivity and sensitivity of a case's controllers against
    frequency (Shor 2016 §5.7.1, §5.7.3, eq. 5.28–5.38, Fig. 5.36–5.37).

    Parameters
    ----------
    case : drillwave.case.Case, str, Path or drillwave.model.StringModel
        The case (an embedded case's name or a case file), or a model of it (its case is used).
    controllers : str or sequence of str, optional
        Names of ``controllers`` entries (comma-separated text or a list); default all.
    fmin_hz : float
        Lowest frequency [Hz], > 0; default 0.01 Hz.
    fmax_hz : float
        Highest frequency [Hz]; default 50 Hz.
    n : int
        Number of frequencies, logarithmically spaced; default 1000.

    Returns
    -------
    ControllersResult

    Raises
    ------
    InputError
        A case without controllers or without the ``top_drive`` they need, an unknown
        controller (``controllers``), a bad grid (``fmin_hz``, ``fmax_hz``, ``n``).
    """
    from drillwave.case import as_case
    from drillwave.control.controllers import Controller, controller_spec, pipe_mobility
    from drillwave.model import StringModel

    case = case.case if isinstance(case, StringModel) else as_case(case)
    frequency = log_frequency_grid(fmin_hz, fmax_hz, n)
    names = controller_names(case, controllers)
    for name in names:
        controller_spec(case, name)  # a top_drive where a controller needs one
    z0 = pipe_mobility(case)
    s = 2j * np.pi * frequency
    mobility = np.empty((len(names), frequency.size), dtype=complex)
    reflectivity = np.empty((len(names), frequency.size))
    sensitivity = np.empty((len(names), frequency.size))
    kinds = []
    for i, name in enumerate(names):
        controller = Controller.from_case(case, name, pipe_mobility_rad_per_nm_s=z0)
        kinds.append(controller.kind)
        mobility[i] = controller.top_drive_mobility(s)
        reflectivity[i] = controller.reflectivity(s)
        sensitivity[i] = np.abs(controller.sensitivity(s))
    return ControllersResult(
        case_name=case.name,
        frequency_hz=frequency,
        pipe_mobility_rad_per_nm_s=z0,
        names=tuple(names),
        kinds=tuple(kinds),
        top_drive_mobility=mobility,
        reflectivity=reflectivity,
        sensitivity=sensitivity,
        case_units=case.units,
        case_label=case.name,
    )


__all__ = [
    "ControllerFigures",
    "ControllersResult",
    "bands_below",
    "controller_names",
    "controllers",
    "log_frequency_grid",
]
