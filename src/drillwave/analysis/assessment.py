"""Controller × well assessment: the top drive's reflectivity at each structural mode of the
string along bit depth, and what a PI retuned at every depth leaves at the second mode
(Shor 2016 §5.7.3).

For each bit depth the string is placed as every depth sweep places it (the top drill pipe
lengthened) and its torsional natural frequencies are found with the top fixed (the stiff top
that lets the standing waves of stick-slip grow, §5.6.1) and the bit free (off bottom) or
fixed, from the transfer-matrix model (:func:`drillwave.frequency.modes.natural_frequencies`);
a ``bit_rock.bha_inertia`` of the case is a lumped inertia at the bit, as in the time domain.
At each mode frequency the controller's power reflectivity R (eq. 5.29,
:meth:`drillwave.control.controllers.Controller.reflectivity`) says how much of a wave the top
sends back: 1 − R is what it absorbs from that mode per reflection.

A tuned PI has to be retuned as the bit deepens (§5.7.3: "tuned controllers must be retuned for
each depth ... but these controllers fall victim to higher order modes"): at each depth its
zero ki/kp is placed at the first mode, ``ki = kp · 2π f_1`` (:func:`drillwave.control.tuning.
tune_pi`), with the kp of the controller assessed when it is a ``pi``, else 4 Z of the top pipe
(the tuning rule's default), and its reflectivity is evaluated at every mode of that depth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError, whole_number_argument
from drillwave.results import Result, heading, length_text

DEFAULT_MODE_COUNT = 3
"""Modes per depth by default."""

MAX_MODE_COUNT = 20
"""Most modes per depth."""

DEFAULT_DEPTH_COUNT = 12
"""Bit depths of the default sweep."""

BIT_KINDS = ("free", "fixed")
"""Bit boundaries of the modes: off bottom (free) or clamped."""


@dataclass(frozen=True, eq=False)
class AssessmentResult(Result):
    """A controller's reflectivity at the string's modes along bit depth.

    Attributes
    ----------
    case_name : str
        The case.
    controller : str
        The controller assessed.
    kind : str
        Its kind.
    bit : str
        Bit boundary of the modes (``free`` or ``fixed``); the top is fixed.
    bha_inertia_kg_m2 : float
        The lumped inertia at the bit the modes include [kg·m²] (0: none).
    pipe_mobility_rad_per_nm_s : float
        z0 of the top pipe [rad/(N·m·s)].
    bit_depth_m : numpy.ndarray, shape (D,)
        Bit depths [m].
    mode_frequency_hz : numpy.ndarray, shape (D, K)
        Natural frequencies, top fixed [Hz].
    reflectivity : numpy.ndarray, shape (D, K)
        The controller's R at each mode [-].
    retuned_kp : float or None
        kp of the retuned PI [N·m·s/rad] (None: the case has no top drive).
    retuned_ki : numpy.ndarray or None, shape (D,)
        ki of the PI retuned at each depth, kp · 2π f_1 [N·m/rad].
    retuned_reflectivity : numpy.ndarray or None, shape (D, K)
        The retuned PI's R at each mode [-].
    """

    case_name: str
    controller: str
    kind: str
    bit: str
    bha_inertia_kg_m2: float
    pipe_mobility_rad_per_nm_s: float
    bit_depth_m: np.ndarray
    mode_frequency_hz: np.ndarray
    reflectivity: np.ndarray
    retuned_kp: float | None = None
    retuned_ki: np.ndarray | None = None
    retuned_reflectivity: np.ndarray | None = None

    def to_json(self) -> dict:
        """``controller``, ``kind``, ``bit``, ``bha_inertia_kg_m2``,
        ``pipe_mobility_rad_per_nm_s``, ``bit_depth_m``, ``mode_frequency_hz`` and
        ``reflectivity`` (one row per depth, one column per mode), and ``retuned_pi``
        (``kp``, ``ki`` per depth, ``tuning_frequency_hz`` per depth, ``reflectivity``) or
        None."""
        retuned = None
        if self.retuned_reflectivity is not None:
            retuned = {
                "kp": float(self.retuned_kp),
                "ki": self.retuned_ki.tolist(),
                "tuning_frequency_hz": self.mode_frequency_hz[:, 0].tolist(),
                "reflectivity": self.retuned_reflectivity.tolist(),
            }
        return {
            "controller": self.controller,
            "kind": self.kind,
            "bit": self.bit,
            "bha_inertia_kg_m2": float(self.bha_inertia_kg_m2),
            "pipe_mobility_rad_per_nm_s": float(self.pipe_mobility_rad_per_nm_s),
            "bit_depth_m": self.bit_depth_m.tolist(),
            "mode_frequency_hz": self.mode_frequency_hz.tolist(),
            "reflectivity": self.reflectivity.tolist(),
            "retuned_pi": retuned,
        }

    def to_dataframe(self):
        """One row per depth × mode: ``bit_depth_m``, ``mode``, ``mode_frequency_hz``,
        ``reflectivity`` and (with a top drive) ``retuned_ki``, ``retuned_reflectivity``."""
        from drillwave.results import long_frame

        values = {"mode_frequency_hz": self.mode_frequency_hz, "reflectivity": self.reflectivity}
        if self.retuned_reflectivity is not None:
            values["retuned_ki"] = self.retuned_ki
            values["retuned_reflectivity"] = self.retuned_reflectivity
        modes = np.arange(1, self.mode_frequency_hz.shape[1] + 1)
        return long_frame({"bit_depth_m": self.bit_depth_m, "mode": modes}, values)

    def summary(self, units: str | None = None) -> str:
        """Per depth the modes and R at each; the retuned PI's R at the first two modes.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the depths; None for the case's.
        """
        units = self.display_units(units)
        count = self.mode_frequency_hz.shape[1]
        bha = (
            f", BHA inertia {self.bha_inertia_kg_m2:g} kg·m² at the bit"
            if self.bha_inertia_kg_m2
            else ""
        )
        lines = [
            heading(
                self,
                f"controller {self.controller} ({self.kind}) at the torsional modes (top fixed, "
                f"bit {self.bit}{bha}): power reflectivity R (eq. 5.29), 1 − R absorbed",
            )
        ]
        header = (
            "  "
            + f"{'bit depth':>12s}"
            + "".join(
                f" {'f' + str(k + 1) + ' [Hz]':>9s} {'R' + str(k + 1):>6s}" for k in range(count)
            )
        )
        retuned = self.retuned_reflectivity is not None and count >= 1
        if retuned:
            header += f" | retuned PI {'ki':>9s}" + "".join(
                f" {'R' + str(k + 1):>6s}" for k in range(min(count, 2))
            )
        lines.append(header)
        for d, depth in enumerate(self.bit_depth_m):
            row = (
                "  "
                + f"{length_text(depth, units):>12s}"
                + "".join(
                    f" {self.mode_frequency_hz[d, k]:9.3f} {self.reflectivity[d, k]:6.3f}"
                    for k in range(count)
                )
            )
            if retuned:
                row += f" | {'':10s} {self.retuned_ki[d]:9.4g}" + "".join(
                    f" {self.retuned_reflectivity[d, k]:6.3f}" for k in range(min(count, 2))
                )
            lines.append(row)
        absorbed = 1.0 - self.reflectivity
        for k in range(min(count, 2)):
            lines.append(
                f"  {self.controller} absorbs {100 * absorbed[:, k].min():.1f}-"
                f"{100 * absorbed[:, k].max():.1f} % of mode {k + 1} per reflection"
            )
        if retuned:
            first = 1.0 - self.retuned_reflectivity[:, 0]
            line = (
                f"  PI retuned at each depth (kp {self.retuned_kp:.4g} N·m·s/rad, zero at the "
                f"first mode): absorbs {100 * first.min():.1f}-{100 * first.max():.1f} % of mode 1"
            )
            if count >= 2:
                second = 1.0 - self.retuned_reflectivity[:, 1]
                line += (
                    f", and leaves mode 2 with {100 * second.min():.1f}-{100 * second.max():.1f} %"
                )
            lines.append(line)
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Modes against bit depth (left) and R at each (right; the retuned PI dashed).

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the depth axis; None for the case's.
        """
        from drillwave.plot.controllers import plot_assessment

        return plot_assessment(self, ax=ax, units=self.display_units(units))


def _bha_inertia(case) -> float:
    rock = case.bit_rock
    value = getattr(rock, "bha_inertia", None) if rock is not None else None
    return 0.0 if value is None else float(value)


def controller_assessment(
    case,
    controller: str | None = None,
    *,
    bit_depths_m=None,
    count: int = DEFAULT_MODE_COUNT,
    bit: str = "free",
) -> AssessmentResult:
    """A controller's reflectivity at each torsional mode of the string at each bit depth, and
    a PI retuned at every depth (Shor 2016 §5.7.3).

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case (an embedded case's name or a case file).
    controller : str, optional
        A ``controllers`` entry; default the case's first.
    bit_depths_m : sequence of float, optional
        Bit depths [m]; default 12 from 30 % of the case's bit depth (or the shallowest the
        string reaches) to it.
    count : int
        Modes per depth, 1 to 20; default 3.
    bit : {'free', 'fixed'}
        Bit boundary of the modes: off bottom (default) or clamped.

    Returns
    -------
    AssessmentResult

    Raises
    ------
    InputError
        An unknown controller (``controller``), bit depths the string cannot reach
        (``bit_depths_m``), a bad ``count`` or ``bit``.
    """
    from drillwave.analysis.spectra import default_bit_depths_m
    from drillwave.case import PIControl, as_case
    from drillwave.control.controllers import Controller, controller_spec, pipe_mobility
    from drillwave.control.tuning import KP_PER_IMPEDANCE, tune_pi
    from drillwave.frequency.modes import natural_frequencies
    from drillwave.frequency.solve import LumpedLoad
    from drillwave.model import models_for_depths
    from drillwave.string.builder import well_survey

    case = as_case(case)
    name, spec = controller_spec(case, controller)
    count = whole_number_argument(count, "count", minimum=1, maximum=MAX_MODE_COUNT)
    if bit not in BIT_KINDS:
        raise InputError(
            f"bit '{bit}' is not one of {', '.join(BIT_KINDS)} (the modes' bit boundary)",
            parameter="bit",
        )
    survey = well_survey(case)
    if bit_depths_m is None:
        bit_depths_m = default_bit_depths_m(case, DEFAULT_DEPTH_COUNT)
    models = list(
        models_for_depths(
            case, bit_depths_m, motion="torsional", top="fixed", bit=bit, survey=survey
        )
    )
    depths = np.array([m.bit_depth_m for m in models])
    bha = _bha_inertia(case) if bit == "free" else 0.0
    modes = np.empty((depths.size, count))
    for d, model in enumerate(models):
        loads = (LumpedLoad(node=model.n_elements, mass=bha),) if bha > 0 else ()
        found = natural_frequencies(
            model.line, motion="torsional", top=model.top, bit=model.bit, count=count, loads=loads
        )
        if found.size < count:
            raise InputError(
                f"only {found.size} torsional modes found at bit depth "
                f"{length_text(depths[d], case.units)}; ask for fewer",
                parameter="count",
            )
        modes[d] = found[:count]
    z0 = pipe_mobility(models[0])
    assessed = Controller.from_case(case, name, pipe_mobility_rad_per_nm_s=z0)
    s = 2j * np.pi * modes
    reflectivity = assessed.reflectivity(s)
    kp = ki = retuned = None
    if case.top_drive is not None:
        kp = float(spec.kp) if spec.kind == "pi" else KP_PER_IMPEDANCE / z0
        ki = np.empty(depths.size)
        retuned = np.empty_like(reflectivity)
        for d in range(depths.size):
            tuned = tune_pi(frequency_hz=float(modes[d, 0]), kp=kp)
            ki[d] = tuned.ki
            pi = Controller("retuned", PIControl(kind="pi", kp=kp, ki=tuned.ki), case.top_drive, z0)
            retuned[d] = pi.reflectivity(s[d])
    return AssessmentResult(
        case_name=case.name,
        controller=name,
        kind=spec.kind,
        bit=bit,
        bha_inertia_kg_m2=bha,
        pipe_mobility_rad_per_nm_s=z0,
        bit_depth_m=depths,
        mode_frequency_hz=modes,
        reflectivity=reflectivity,
        retuned_kp=kp,
        retuned_ki=ki,
        retuned_reflectivity=retuned,
        case_units=case.units,
        case_label=case.name,
    )


__all__ = ["AssessmentResult", "controller_assessment"]
