"""The bit–rock torque law of the time-domain solver: the Stribeck curve of Shor (2016) eq. 5.17.

Shor (2016) §5.3.2 approximates the reactive torque of the rock on a rotating bit by

    τ_bit(ω) = a / |ω| + b |ω| + c,        |ω| > ω_cutoff,

acting against the rotation (``sign(ω) · τ_bit(|ω|)``), and lets ``τ_bit → ∞`` as ``ω → 0``
below the cutoff. Table 5.3 gives a = 100 N·m·rad/s, b = 30 N·m·s/rad, c = 4000 N·m; it gives
no cutoff. Here the law has a true stick phase instead of the infinite torque: below the cutoff
speed the bit holds (ω = 0) as long as the torque on it stays within the law's value at the
cutoff, ``τ_bit(ω_cutoff)``, and breaks free when the torque exceeds it. While it accelerates
through the band ``0 < |ω| < ω_cutoff`` the resisting torque is that static value (the law
saturated at the cutoff), so the resistance is continuous in speed. The kernel
(:mod:`drillwave.time.kernel`) applies the stick/slip logic; derivation in
``docs/models/time-domain.md``.

Weight on bit: the law describes the bit at the weight it was fitted for (the case's WOB);
at another WOB every term scales in proportion, ``wob_scale = WOB / WOB_reference``
(:meth:`BitLaw.at_wob`) — the reactive torque of a cutting bit grows linearly with the weight
pressing it into the rock (the torque–weight proportionality of drag bits; Shor 2016 gives the
law at one weight only, so the proportional scaling is this model's assumption).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from drillwave.errors import InputError, number_argument

TABLE_5_3 = {"a": 100.0, "b": 30.0, "c": 4000.0}
"""Stribeck parameters of Shor (2016) Table 5.3: ``a`` [N·m·rad/s], ``b`` [N·m·s/rad],
``c`` [N·m]."""


@dataclass(frozen=True)
class BitLaw:
    """Stribeck bit–rock torque law with a stick phase (Shor 2016 eq. 5.17, §5.3.2–5.3.3).

    Attributes
    ----------
    a : float
        Coefficient of the ``a / |ω|`` term [N·m·rad/s], ≥ 0 (Table 5.3: 100).
    b : float
        Coefficient of the ``b |ω|`` term [N·m·s/rad], ≥ 0 (Table 5.3: 30).
    c : float
        Constant term [N·m], ≥ 0 (Table 5.3: 4000).
    cutoff_speed_rad_s : float
        Speed below which the bit sticks [rad/s], > 0: a stuck bit holds while the torque
        on it is at most ``torque(cutoff_speed_rad_s)`` (:attr:`static_torque_nm`).
    wob_scale : float
        Factor on the whole law [-], > 0: the weight on bit over the weight the law describes
        (1 at the case's WOB; :meth:`at_wob`).
    """

    a: float
    b: float
    c: float
    cutoff_speed_rad_s: float
    wob_scale: float = 1.0

    def __post_init__(self):
        for name in ("a", "b", "c"):
            object.__setattr__(self, name, number_argument(getattr(self, name), name, minimum=0))
        object.__setattr__(
            self,
            "cutoff_speed_rad_s",
            number_argument(self.cutoff_speed_rad_s, "cutoff_speed_rad_s", above=0),
        )
        object.__setattr__(self, "wob_scale", number_argument(self.wob_scale, "wob_scale", above=0))
        if self.a == 0 and self.b == 0 and self.c == 0:
            raise InputError(
                "a bit law with a = b = c = 0 exerts no torque; use bit='free' instead",
                parameter="bit",
            )

    @classmethod
    def table_5_3(cls, cutoff_speed_rad_s: float, wob_scale: float = 1.0) -> BitLaw:
        """The law of Shor (2016) Table 5.3 (a = 100, b = 30, c = 4000) with a cutoff.

        Parameters
        ----------
        cutoff_speed_rad_s : float
            Stick band [rad/s], > 0 (the dissertation gives none).
        wob_scale : float
            Factor on the law [-], > 0.
        """
        return cls(cutoff_speed_rad_s=cutoff_speed_rad_s, wob_scale=wob_scale, **TABLE_5_3)

    @classmethod
    def from_case(cls, case, wob_n: float | None = None) -> BitLaw:
        """The law of a case's ``bit_rock`` section at a weight on bit.

        Parameters
        ----------
        case : drillwave.case.Case
            Needs a ``bit_rock`` section (a, b, c, ``cutoff_speed``, optional
            ``reference_wob``).
        wob_n : float, optional
            Weight on bit [N], > 0; default the case's ``operation.wob``. With a
            ``reference_wob`` the law is scaled by ``wob_n / reference_wob``; without one it
            holds as written at any weight.

        Raises
        ------
        InputError
            No ``bit_rock`` section; a zero weight with a ``reference_wob`` (off bottom the
            bit is a free end).
        """
        spec = getattr(case, "bit_rock", None)
        if spec is None:
            raise InputError(
                "the case has no bit_rock section (a, b, c, cutoff_speed)",
                file=getattr(case, "source", None),
                where="bit_rock",
            )
        law = cls(a=spec.a, b=spec.b, c=spec.c, cutoff_speed_rad_s=spec.cutoff_speed)
        reference = getattr(spec, "reference_wob", None)
        if reference is None:
            return law
        wob = case.operation.wob if wob_n is None else wob_n
        if number_argument(wob, "wob_n", minimum=0) == 0:
            raise InputError(
                "with bit_rock.reference_wob the law needs a weight on bit > 0; off bottom the "
                "bit is a free end (bit='free')",
                parameter="wob_n",
            )
        return law.at_wob(wob, reference)

    def at_wob(self, wob_n: float, reference_wob_n: float) -> BitLaw:
        """The law at another weight on bit: every term scaled by ``wob_n / reference_wob_n``.

        Parameters
        ----------
        wob_n : float
            Weight on bit [N], > 0 (off bottom the bit is a free end: ``bit='free'``).
        reference_wob_n : float
            The weight the law describes [N], > 0.
        """
        wob = number_argument(wob_n, "wob_n", above=0)
        ref = number_argument(reference_wob_n, "reference_wob_n", above=0)
        return replace(self, wob_scale=self.wob_scale * wob / ref)

    def torque(self, speed_rad_s):
        """Resisting torque of the sliding bit, ``wob_scale · (a/|ω| + b|ω| + c)`` [N·m].

        The law itself (eq. 5.17), without sign and without the stick phase; speeds below
        the cutoff give the law saturated at the cutoff (:attr:`static_torque_nm`), the
        resistance the kernel applies while the bit accelerates out of the stick band.

        Parameters
        ----------
        speed_rad_s : float or array_like
            Bit speed [rad/s] (its magnitude is used).

        Returns
        -------
        float or ndarray
            Torque [N·m], ≥ 0.
        """
        w = np.maximum(np.abs(np.asarray(speed_rad_s, dtype=float)), self.cutoff_speed_rad_s)
        value = self.wob_scale * (self.a / w + self.b * w + self.c)
        return float(value) if value.ndim == 0 else value

    @property
    def static_torque_nm(self) -> float:
        """Break-out torque [N·m]: the law at the cutoff speed; a stuck bit holds below it."""
        w = self.cutoff_speed_rad_s
        return self.wob_scale * (self.a / w + self.b * w + self.c)

    @property
    def minimum_speed_rad_s(self) -> float:
        """Speed of the law's minimum, ``√(a/b)`` [rad/s] (the law weakens with speed below
        it; infinite when ``b = 0``)."""
        return math.inf if self.b == 0 else math.sqrt(self.a / self.b)

    def kernel_parameters(self) -> np.ndarray:
        """``[a, b, c, cutoff]`` with the WOB scale applied to a, b and c, for the kernel.

        Returns
        -------
        ndarray, shape (4,)
            ``wob_scale·a`` [N·m·rad/s], ``wob_scale·b`` [N·m·s/rad], ``wob_scale·c`` [N·m],
            ``cutoff_speed_rad_s`` [rad/s].
        """
        s = self.wob_scale
        return np.array([s * self.a, s * self.b, s * self.c, self.cutoff_speed_rad_s])
