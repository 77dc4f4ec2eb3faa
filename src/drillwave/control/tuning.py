"""Tuning a PI at a frequency (Shor 2016 §5.6.2).

The rule: the PI ``kp + ki/s = kp (s + ki/kp)/s`` has its zero at ``ω_t = ki/kp``; tuning
places it at the stick-slip frequency, ``ki = kp · 2π f_t``, so that the controller's phase
turns from integrating to proportional (absorbing) there (§5.6.2: "a zero at the frequency of
the first mode of stick slip"). ``f_t`` is given, or the first torsional natural frequency of
the string at the bit depth with a fixed top (the stiff top drive that lets the standing wave
grow, §5.6.1) and a free bit (off bottom), from the transfer-matrix model. ``kp`` is given, or
4 Z, Z = J_p√(ρG) of the top pipe: the proportional rule of the SoftSpeed-style tuned PI
(NORCE Simulator4nDOF), which the dissertation's tuned gains follow (Fig. 5.10b and
5.12–5.13: kp = 850 ≈ 3.9 Z for the 5 in × 4.5 in pipe of Table 5.1, Z = 219 N·m·s/rad).

Fig. 5.10's gains, 1350/2107.69 and 850/1327.06, share ki/kp = 1.56 rad/s (0.248 Hz); the
modified tuning of Fig. 5.12–5.13, 850/1061.65, is at 1.25 rad/s (0.199 Hz), the lower
frequency of the stick-slip cycle on bottom. The transfer-matrix model of the ``stickslip``
case gives 0.282 Hz for the first fixed–free mode at 5000 ft.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from drillwave.errors import InputError, number_argument
from drillwave.frequency.modes import natural_frequencies
from drillwave.model import as_model

KP_PER_IMPEDANCE = 4.0
"""Default kp over the top pipe's impedance Z [-] (the SoftSpeed-style rule)."""


@dataclass(frozen=True)
class TunedPI:
    """A PI tuned at a frequency.

    Parameters
    ----------
    kp : float
        Proportional gain [N·m·s/rad].
    ki : float
        Integral gain [N·m/rad], kp · 2π f.
    frequency_hz : float
        The tuning frequency f [Hz].
    frequency_source : str
        ``given`` or ``first torsional mode (fixed top, free bit) at <depth> m``.
    """

    kp: float
    ki: float
    frequency_hz: float
    frequency_source: str

    @property
    def zero_rad_s(self) -> float:
        """The PI's zero ki/kp [rad/s]."""
        return self.ki / self.kp

    def as_spec(self) -> dict:
        """The ``controllers:`` entry, ``{"kind": "pi", "kp": ..., "ki": ...}``."""
        return {"kind": "pi", "kp": self.kp, "ki": self.ki}


def first_torsional_mode_hz(case_or_model, bit_depth_m: float | None = None) -> float:
    """The first torsional natural frequency, top fixed and bit free [Hz] (transfer matrices).

    Parameters
    ----------
    case_or_model : Case, str, Path or StringModel
        The case (or a model of it).
    bit_depth_m : float, optional
        Bit depth [m]; default the case's (the model's).
    """
    model = as_model(
        case_or_model, bit_depth_m=bit_depth_m, motion="torsional", top="fixed", bit="free"
    )
    frequencies = natural_frequencies(
        model.line, motion="torsional", top=model.top, bit=model.bit, count=1
    )
    return float(frequencies[0])


def tune_pi(
    case_or_model=None,
    *,
    frequency_hz: float | None = None,
    kp: float | None = None,
    bit_depth_m: float | None = None,
) -> TunedPI:
    """A PI with its zero at a frequency: ki = kp · 2π f (module docstring).

    Parameters
    ----------
    case_or_model : Case, str, Path or StringModel, optional
        The string; needed unless both ``frequency_hz`` and ``kp`` are given.
    frequency_hz : float, optional
        The tuning frequency [Hz]; default the first torsional mode (fixed top, free bit) at
        the bit depth.
    kp : float, optional
        Proportional gain [N·m·s/rad]; default 4 Z of the top pipe.
    bit_depth_m : float, optional
        Bit depth [m] of the mode; default the case's (the model's).

    Returns
    -------
    TunedPI

    Raises
    ------
    InputError
        A frequency or kp that is not a positive number, or neither a case nor both values.
    """
    if frequency_hz is not None:
        frequency_hz = number_argument(frequency_hz, "frequency_hz", above=0.0)
    if kp is not None:
        kp = number_argument(kp, "kp", above=0.0)
    if case_or_model is None and (frequency_hz is None or kp is None):
        raise InputError(
            "give the case (or a model) to take the first torsional mode and the pipe's "
            "impedance from, or both frequency_hz and kp",
            parameter="case_or_model",
        )
    source = "given"
    if frequency_hz is None:
        model = as_model(
            case_or_model, bit_depth_m=bit_depth_m, motion="torsional", top="fixed", bit="free"
        )
        frequency_hz = first_torsional_mode_hz(model)
        source = f"first torsional mode (fixed top, free bit) at {model.bit_depth_m:.1f} m"
    if kp is None:
        model = as_model(case_or_model, bit_depth_m=bit_depth_m, motion="torsional")
        impedance = model.line.impedance
        kp = KP_PER_IMPEDANCE * float(impedance[impedance > 0][0])
    return TunedPI(kp, kp * 2.0 * math.pi * frequency_hz, frequency_hz, source)
