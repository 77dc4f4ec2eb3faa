"""The top drive's inertia between the speed sensor and the pipe (Shor 2016 §6.3.2.2,
eq. 6.10–6.13, and eq. 6.25).

The variable-frequency drive measures the motor's torque; the pipe gets that torque less
what accelerates the top drive's rotor and quill, ``τ_pipe = τ_vfd − J_td dΩ/dt`` (eq. 6.10;
eq. 6.25 is the same balance read the other way: a model's pipe torque plus ``J_td dΩ/dt``
is what the drive measures). In the frequency domain the measured transfer function from
speed to torque is the pipe's plus ``jωJ_td``, which grows with frequency and buries the
pipe's reflections above a few hertz. Three tools:

- :func:`inertia_correction`: the record with its torque corrected in the time domain (the
  speed's derivative by the FIR differentiator :func:`~drillwave.imaging.filters.
  fir_derivative`);
- :func:`compensate_inertia`: an H1 estimate less ``jωJ_td``;
- :func:`top_drive_reflection`: the reflection of a torsional wave at the top drive
  (eq. 6.12, with the viscous friction of eq. 6.13) and the share of the measured torque that
  is pipe torque.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.estimation import TransferEstimate
from drillwave.imaging.record import Record


def _non_negative(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"must be a number >= 0, got {value!r}", parameter=name) from None
    if not (math.isfinite(v) and v >= 0):
        raise InputError(f"must be a finite number >= 0, got {value!r}", parameter=name)
    return v


def inertia_correction(
    record: Record, *, inertia_kg_m2: float, window_length: int = 3, polyorder: int = 2
) -> Record:
    """The record with the pipe torque as output: ``τ_pipe = τ_vfd − J_td dΩ/dt``
    (Shor 2016 eq. 6.10).

    Parameters
    ----------
    record : Record
        Input the surface speed Ω [rad/s], output the measured (drive) torque [N·m].
    inertia_kg_m2 : float
        ``J_td`` of the top drive between the speed sensor and the pipe [kg·m²], ≥ 0.
    window_length, polyorder : int
        Of the Savitzky–Golay differentiator
        (:func:`~drillwave.imaging.filters.fir_derivative`); the default, 3 taps of a
        quadratic, is the central difference: the narrowest stencil exact for a quadratic
        speed. Wider windows smooth noise but smear the jumps of the acceleration at a
        ramp's corners, where ``J dΩ/dt`` is largest (the stickslip case's start-up,
        J = 1200 kg·m² at 100 Hz: 313 N·m off there with 3 taps, 597 N·m with 5).

    Returns
    -------
    Record
        The same record with the corrected output, named ``"<output> less J dΩ/dt"``.
    """
    from drillwave.imaging.filters import fir_derivative

    if not isinstance(record, Record):
        raise InputError(
            f"must be a drillwave.imaging.Record, got {type(record).__name__}", parameter="record"
        )
    inertia = _non_negative(inertia_kg_m2, "inertia_kg_m2")
    accel = fir_derivative(
        record.input, record.fs_hz, window_length=window_length, polyorder=polyorder
    )
    return dataclasses.replace(
        record,
        output=record.output - inertia * accel,
        output_name=f"{record.output_name} less J dΩ/dt",
    )


def compensate_inertia(estimate: TransferEstimate, *, inertia_kg_m2: float) -> TransferEstimate:
    """An estimate of the speed-to-torque transfer function less the top drive's inertia:
    ``H_pipe(ω) = H_measured(ω) − jω J_td`` (eq. 6.10 in the frequency domain).

    Parameters
    ----------
    estimate : TransferEstimate
        H1 from the surface speed [rad/s] to the measured torque [N·m].
    inertia_kg_m2 : float
        ``J_td`` [kg·m²], ≥ 0.

    Returns
    -------
    TransferEstimate
        With ``h`` corrected (the coherence is the measured one).
    """
    if not isinstance(estimate, TransferEstimate):
        raise InputError(
            f"must be a TransferEstimate, got {type(estimate).__name__}", parameter="estimate"
        )
    inertia = _non_negative(inertia_kg_m2, "inertia_kg_m2")
    omega = 2.0 * math.pi * estimate.frequency_hz
    return dataclasses.replace(estimate, h=estimate.h - 1j * omega * inertia)


@dataclass(frozen=True)
class TopDriveReflection:
    """The top drive as the end of the pipe, per frequency (eq. 6.11–6.13).

    Attributes
    ----------
    frequency_hz : numpy.ndarray
        [Hz].
    reflection : numpy.ndarray of complex
        Γ of eq. 6.12 in mobilities, ``(z₀ − z_td)/(z₀ + z_td)``, ``z = Ω/τ``.
    transmission : numpy.ndarray of complex
        ``z_td/(z₀ + z_td) = (1 − Γ)/2``: the share of the drive's measured torque that is
        pipe torque, 1 at low frequency, falling as the inertia takes over.
    power_reflectivity : numpy.ndarray
        ``|Γ|²`` [-]: 1 for a pure inertia (a reactive end absorbs nothing; only Γ's phase
        turns, from −1 at low frequency to +1 at high).
    power_absorbed : numpy.ndarray
        ``1 − |Γ|²`` [-]: what the friction of eq. 6.13 absorbs.
    """

    frequency_hz: np.ndarray
    reflection: np.ndarray
    transmission: np.ndarray
    power_reflectivity: np.ndarray
    power_absorbed: np.ndarray


def top_drive_reflection(
    frequency_hz,
    *,
    pipe_impedance_n_m_s: float,
    inertia_kg_m2: float,
    friction_n_m_s: float = 0.0,
) -> TopDriveReflection:
    """Reflection of torsional waves at the top drive (Shor 2016 eq. 6.12, 6.13).

    The top drive's impedance ``Z_td = τ/Ω = jωJ_td + c_f`` (inertia and viscous friction,
    eq. 6.13), its mobility ``z_td = 1/Z_td`` (eq. 6.11); the pipe's mobility
    ``z₀ = 1/Z₀``; ``Γ = (z₀ − z_td)/(z₀ + z_td)`` (eq. 6.12).

    Parameters
    ----------
    frequency_hz : array_like
        [Hz], ≥ 0.
    pipe_impedance_n_m_s : float
        ``Z₀ = J_p √(ρG)`` of the top pipe [N·m·s/rad], > 0.
    inertia_kg_m2 : float
        ``J_td`` [kg·m²], ≥ 0.
    friction_n_m_s : float
        Viscous friction ``c_f`` of eq. 6.13 [N·m·s/rad], ≥ 0.

    Returns
    -------
    TopDriveReflection
    """
    f = np.asarray(frequency_hz, dtype=float)
    if not np.all(np.isfinite(f) & (f >= 0)):
        raise InputError("must be finite frequencies >= 0 Hz", parameter="frequency_hz")
    z_pipe = _non_negative(pipe_impedance_n_m_s, "pipe_impedance_n_m_s")
    if z_pipe == 0:
        raise InputError("must be > 0", parameter="pipe_impedance_n_m_s")
    inertia = _non_negative(inertia_kg_m2, "inertia_kg_m2")
    friction = _non_negative(friction_n_m_s, "friction_n_m_s")
    z_td = 1j * 2.0 * math.pi * f * inertia + friction  # impedance τ/Ω of the drive
    # in impedances Γ = (Z_td − Z₀)/(Z_td + Z₀), the same as eq. 6.12 in mobilities, and it
    # stays finite where the drive's mobility is infinite (no inertia, no friction, f = 0)
    gamma = (z_td - z_pipe) / (z_td + z_pipe)
    share = z_pipe / (z_pipe + z_td)
    power = np.abs(gamma) ** 2
    return TopDriveReflection(
        frequency_hz=f,
        reflection=gamma,
        transmission=share,
        power_reflectivity=power,
        power_absorbed=1.0 - power,
    )
