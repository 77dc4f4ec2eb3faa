"""Material damping of the time-domain line: a generalized Maxwell body fitted to a loss factor.

The frequency domain carries material hysteresis as a complex modulus ``G(1 + iη)`` (Shor 2016
eq. 3.105, §3.4.1): a loss factor that does not depend on frequency, and an internal loss — it
acts on the deformation, never on a rigid rotation. A time-stepping model cannot have exactly
that (a frequency-independent loss is not causal), but a few relaxation mechanisms give it
within a few per cent over a chosen band. Each cell's torque (force) is

    τ = G_U J θ' − Σ_k ξ_k,        T_k dξ_k/dt + ξ_k = r_k G_U J θ',

with ``G_U`` the unrelaxed (instantaneous) modulus, ``T_k`` the relaxation times and ``r_k ≥ 0``
the relaxation strengths; in the frequency domain

    G*(ω) = G_U [1 − Σ_k r_k / (1 + iωT_k)],   η(ω) = Im G* / Re G*.

The memory torques ``ξ_k`` are driven by the cell's elastic torque, so a string that turns
rigidly (no twist) carries none, and under a constant twist they settle to ``r_k G_U J θ'``:
the static stiffness is ``G_R = G_U (1 − Σ r_k)``, reached after a few ``T_k`` (a bounded
relaxation, no creep without end). The waves of the line travel at the unrelaxed speed
(``√(G_U/G)`` times the model's) so that the Riemann-invariant scheme stays exact at CFL = 1 and
the memory terms are a pure relaxation source; ``G_U`` is set so that ``Re G*`` equals the
model's ``G`` at a reference frequency (the stick-slip mode by default). Away from it the
modulus disperses by about ``(2η/π) ln(f/f_ref)`` (the Kramers–Kronig price of a causal
constant loss); the wave speed by half that.

The kernel (:mod:`drillwave.time.kernel`) advances each ``ξ_k`` by an exponential integrator
with the cell's torque at the half step, ``τ_c^{n+½} = Z (a_j^n − b_{j+1}^n)`` (the two waves
that leave the cell's ends at step n meet in its middle half a step later):

    ξ_k^{n+1} = e^{−h/T_k} ξ_k^n + r_k (1 − e^{−h/T_k}) τ_c^{n+½},

and applies ``Σ ξ_k`` as a torque pair on the cell's end nodes. The fit below includes that
update's discrete response, ``H_k = (1 − e^{−x}) / (e^{iωh/2} − e^{−x} e^{−iωh/2})`` with
``x = h/T_k`` (``1/(1 + iωT_k)`` as ``h → 0``), so the loss factor of the stepped line, not
only of the continuous body, is within the stated error. Derivation and measured agreement:
``docs/models/time-domain.md``, "Material damping".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import nnls

from drillwave.errors import InputError, number_argument

RELAXATION_BAND_HZ = (0.05, 20.0)
"""Band over which the loss factor is fitted [Hz]: stick-slip (0.1–0.3 Hz) to the tenth
torsional mode of a few-km string and the top drive's control band."""

RELAXATION_MECHANISMS = 3
"""Relaxation mechanisms per cell: three, their frequencies ``1/(2πT_k)`` spaced evenly in log
from 1.5 times the band's lower end to its upper end over 1.5, fit the loss factor within
8–10 % over 0.05–20 Hz for η ≤ 0.1 (four, from end to end: 4 %, at a third more run time)."""

INSET = {3: 1.5}
"""How far inside the band the outer mechanisms sit, by count (default 1: at the ends)."""

FIT_POINTS = 120
"""Frequencies (log-spaced over the band) of the least-squares fit."""

WORST_ACCEPTED_ERROR = 0.2
"""Largest relative loss-factor error of a fit kept without a warning."""


@dataclass(frozen=True)
class RelaxationFit:
    """Relaxation mechanisms that give a loss factor over a band (:func:`fit_relaxation`).

    Attributes
    ----------
    loss_factor : float
        The target η [-].
    relaxation_times_s : ndarray, shape (K,)
        ``T_k`` [s].
    strengths : ndarray, shape (K,)
        ``r_k`` [-], ≥ 0, ``Σ r_k < 1``.
    unrelaxed_ratio : float
        ``G_U / G``: the unrelaxed modulus over the model's [-] (≥ 1).
    relaxed_ratio : float
        ``G_R / G = (G_U / G)(1 − Σ r_k)``: the static modulus over the model's [-].
    reference_hz : float
        Where ``Re G* = G`` [Hz].
    band_hz : tuple of float
        The fitted band [Hz].
    time_step_s : float
        The step whose discrete response was fitted [s] (0: the continuous body).
    max_error : float
        Largest ``|η_fit/η − 1|`` over the band [-].
    """

    loss_factor: float
    relaxation_times_s: np.ndarray
    strengths: np.ndarray
    unrelaxed_ratio: float
    relaxed_ratio: float
    reference_hz: float
    band_hz: tuple
    time_step_s: float
    max_error: float

    def modulus_ratio(self, frequency_hz) -> np.ndarray:
        """``G*(ω) / G`` of the stepped line at these frequencies [-] (complex).

        Parameters
        ----------
        frequency_hz : array_like
            Frequencies [Hz], ≥ 0.
        """
        f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
        h = discrete_response(self.relaxation_times_s, 2 * np.pi * f, self.time_step_s)
        return self.unrelaxed_ratio * (1.0 - h @ self.strengths)

    def loss_factor_at(self, frequency_hz) -> np.ndarray:
        """The loss factor ``Im G*/Re G*`` of the stepped line at these frequencies [-].

        Parameters
        ----------
        frequency_hz : array_like
            Frequencies [Hz], ≥ 0.
        """
        m = self.modulus_ratio(frequency_hz)
        return m.imag / m.real


def discrete_response(relaxation_times_s, omega, time_step_s: float) -> np.ndarray:
    """``ξ_k / (r_k τ)`` of the kernel's memory update at angular frequency ω (complex).

    ``(1 − e^{−x}) / (e^{iωh/2} − e^{−x} e^{−iωh/2})``, ``x = h/T_k``: the exponential
    integrator driven by the torque at the half step; ``1/(1 + iωT_k)`` for ``h = 0``.

    Parameters
    ----------
    relaxation_times_s : array_like, shape (K,)
        ``T_k`` [s], > 0.
    omega : array_like, shape (nf,)
        Angular frequencies [rad/s].
    time_step_s : float
        Wave step ``h`` [s], ≥ 0.

    Returns
    -------
    ndarray, shape (nf, K)
    """
    t = np.asarray(relaxation_times_s, dtype=float)[None, :]
    w = np.asarray(omega, dtype=float)[:, None]
    if time_step_s <= 0.0:
        return 1.0 / (1.0 + 1j * w * t)
    x = time_step_s / t
    half = 0.5j * w * time_step_s
    return -np.expm1(-x) / (np.exp(half) - np.exp(-x) * np.exp(-half))


def fit_relaxation(
    loss_factor: float,
    *,
    reference_hz: float,
    time_step_s: float = 0.0,
    band_hz: tuple = RELAXATION_BAND_HZ,
    mechanisms: int = RELAXATION_MECHANISMS,
) -> RelaxationFit:
    """Relaxation strengths that make a generalized Maxwell body's loss factor ``η`` over a band.

    The relaxation frequencies ``1/(2πT_k)`` are log-spaced between the band's ends (moved
    inwards by :data:`INSET`). ``Im G* = η Re G*`` is linear in the strengths,
    ``Σ_k r_k (η Re H_k − Im H_k) = η``; it is solved by non-negative least squares on
    :data:`FIT_POINTS` log-spaced frequencies (rows divided by η: a relative error). ``G_U``
    then follows from ``Re G*(f_ref) = G``. This is the causal counterpart of the hysteretic
    loss factor of Shor (2016) §3.4.1 (``ζ = η/2`` at every mode).

    Parameters
    ----------
    loss_factor : float
        η [-], 0 ≤ η < 1 (0 gives no mechanisms' strength and ratios 1).
    reference_hz : float
        Where the real modulus equals the model's [Hz], > 0.
    time_step_s : float
        The kernel's step ``h`` [s] (its discrete response is fitted), ≥ 0; 0 for the
        continuous body.
    band_hz : tuple of float
        ``(f_low, f_high)`` [Hz], ``0 < f_low < f_high``.
    mechanisms : int
        Number of mechanisms, ≥ 1.

    Returns
    -------
    RelaxationFit

    Raises
    ------
    InputError
        A loss factor outside [0, 1), a bad band, reference or count.
    """
    eta = number_argument(loss_factor, "loss_factor", minimum=0)
    if eta >= 1.0:
        raise InputError(f"loss_factor must be below 1 (got {eta:g})", parameter="loss_factor")
    f_ref = number_argument(reference_hz, "reference_hz", above=0)
    h = number_argument(time_step_s, "time_step_s", minimum=0)
    try:
        low, high = (float(v) for v in band_hz)
    except (TypeError, ValueError):
        raise InputError("band_hz must be two frequencies [Hz]", parameter="band_hz") from None
    if not (0.0 < low < high and math.isfinite(high)):
        raise InputError(
            f"band_hz must be 0 < f_low < f_high (got {band_hz!r})", parameter="band_hz"
        )
    if isinstance(mechanisms, bool) or not isinstance(mechanisms, int) or mechanisms < 1:
        raise InputError("mechanisms must be a whole number >= 1", parameter="mechanisms")
    inset = INSET.get(mechanisms, 1.0)
    times = 1.0 / (2.0 * np.pi * np.geomspace(low * inset, high / inset, mechanisms))
    if eta == 0.0:
        return RelaxationFit(0.0, times, np.zeros(mechanisms), 1.0, 1.0, f_ref, (low, high), h, 0.0)
    f = np.geomspace(low, high, FIT_POINTS)
    resp = discrete_response(times, 2 * np.pi * f, h)
    rows = (eta * resp.real - resp.imag) / eta
    strengths, _ = nnls(rows, np.ones(f.size))
    ref = discrete_response(times, np.array([2 * np.pi * f_ref]), h)[0]
    unrelaxed = 1.0 / float(1.0 - (ref @ strengths).real)
    fit = RelaxationFit(
        loss_factor=eta,
        relaxation_times_s=times,
        strengths=strengths,
        unrelaxed_ratio=unrelaxed,
        relaxed_ratio=unrelaxed * (1.0 - float(strengths.sum())),
        reference_hz=f_ref,
        band_hz=(low, high),
        time_step_s=h,
        max_error=0.0,
    )
    error = float(np.max(np.abs(fit.loss_factor_at(f) / eta - 1.0)))
    return RelaxationFit(**{**fit.__dict__, "max_error": error})
