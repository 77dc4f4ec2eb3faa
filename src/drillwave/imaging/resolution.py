"""Wave speeds, resolvable feature size and reflectivity (Shor 2016 §6.3).

- wave speeds: torsional ``√(G/ρ)`` and axial ``√(E/ρ)`` (eq. 6.6–6.7), and the dispersive
  Euler–Bernoulli flexural phase and group speeds (eq. 6.1–6.5);
- resolution: the sampling (Nyquist) limit ``2 c Δt`` (eq. 6.8), the input-bandwidth limit
  ``c / (2 B)``, and the larger of the two as the resolution limit — all one-way distances;
- contrast: the reflection and transmission coefficients of a wave meeting an impedance step
  (eq. 6.9) and the impedance ratio that gives a reflection.

Impedance here is the drillwave characteristic impedance, load over speed (``J √(G ρ)`` in
torsion [N·m·s/rad], ``A √(E ρ)`` axially [N·s/m]); Shor (2016) eq. 6.11 writes ``z`` as its
inverse, speed over torque, which is why eq. 6.9 reads ``(z₁ − z₂)/(z₁ + z₂)`` there and
``(Z₂ − Z₁)/(Z₂ + Z₁)`` for the torque wave here: the same number.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError, number_argument

QUANTITIES = ("torque", "speed")
"""Wave quantities whose reflection :func:`reflection_coefficient` gives (torque: also axial
force; speed: also axial velocity)."""


def _positive_array(value, parameter: str, *, allow_zero: bool = False) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"{parameter} must be numbers, got {value!r}", parameter=parameter
        ) from None
    if arr.dtype == bool or not np.all(np.isfinite(arr)):
        raise InputError(f"{parameter} must be finite numbers", parameter=parameter)
    bad = arr < 0 if allow_zero else arr <= 0
    if np.any(bad):
        rule = ">= 0" if allow_zero else "> 0"
        raise InputError(
            f"{parameter} must be {rule}, got {arr[bad].reshape(-1)[0]:g}", parameter=parameter
        )
    return arr


def _out(arr: np.ndarray):
    return float(arr) if arr.ndim == 0 else arr


def torsional_wave_speed_m_s(shear_modulus_pa: float, density_kg_m3: float) -> float:
    """Torsional wave speed ``c_t = √(G/ρ)`` [m/s] (Shor 2016 eq. 6.7).

    Parameters
    ----------
    shear_modulus_pa : float
        Shear modulus G [Pa], > 0.
    density_kg_m3 : float
        Density ρ [kg/m³], > 0.

    Returns
    -------
    float
    """
    g = number_argument(shear_modulus_pa, "shear_modulus_pa", above=0)
    rho = number_argument(density_kg_m3, "density_kg_m3", above=0)
    return math.sqrt(g / rho)


def axial_wave_speed_m_s(youngs_modulus_pa: float, density_kg_m3: float) -> float:
    """Axial (bar) wave speed ``c_a = √(E/ρ)`` [m/s] (Shor 2016 eq. 6.6).

    Parameters
    ----------
    youngs_modulus_pa : float
        Young's modulus E [Pa], > 0.
    density_kg_m3 : float
        Density ρ [kg/m³], > 0.

    Returns
    -------
    float
    """
    e = number_argument(youngs_modulus_pa, "youngs_modulus_pa", above=0)
    rho = number_argument(density_kg_m3, "density_kg_m3", above=0)
    return math.sqrt(e / rho)


def _flexural_constant(youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4) -> float:
    e = number_argument(youngs_modulus_pa, "youngs_modulus_pa", above=0)
    rho = number_argument(density_kg_m3, "density_kg_m3", above=0)
    area = number_argument(area_m2, "area_m2", above=0)
    inertia = number_argument(second_moment_m4, "second_moment_m4", above=0)
    return math.sqrt(e * inertia / (rho * area))


def flexural_phase_speed_m_s(
    frequency_hz,
    youngs_modulus_pa: float,
    density_kg_m3: float,
    area_m2: float,
    second_moment_m4: float,
):
    """Phase speed of Euler–Bernoulli flexural waves, ``v_p = √ω (EI/ρA)^¼`` [m/s]
    (Shor 2016 eq. 6.5, from the dispersion relation ω = β² √(EI/ρA), eq. 6.3).

    Parameters
    ----------
    frequency_hz : float or array_like
        Frequency [Hz], ≥ 0.
    youngs_modulus_pa : float
        Young's modulus E [Pa], > 0.
    density_kg_m3 : float
        Density ρ [kg/m³], > 0.
    area_m2 : float
        Cross-section area A [m²], > 0.
    second_moment_m4 : float
        Second moment of area I of the section about the bending axis [m⁴], > 0.

    Returns
    -------
    float or numpy.ndarray
        As ``frequency_hz``.
    """
    f = _positive_array(frequency_hz, "frequency_hz", allow_zero=True)
    a = _flexural_constant(youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4)
    return _out(np.sqrt(2.0 * math.pi * f) * math.sqrt(a))


def flexural_group_speed_m_s(
    frequency_hz,
    youngs_modulus_pa: float,
    density_kg_m3: float,
    area_m2: float,
    second_moment_m4: float,
):
    """Group speed of Euler–Bernoulli flexural waves, ``v_g = dω/dβ = 2 √ω (EI/ρA)^¼``
    [m/s], twice the phase speed (Shor 2016 eq. 6.4).

    Parameters
    ----------
    frequency_hz : float or array_like
        Frequency [Hz], ≥ 0.
    youngs_modulus_pa : float
        Young's modulus E [Pa], > 0.
    density_kg_m3 : float
        Density ρ [kg/m³], > 0.
    area_m2 : float
        Cross-section area A [m²], > 0.
    second_moment_m4 : float
        Second moment of area I [m⁴], > 0.

    Returns
    -------
    float or numpy.ndarray
        As ``frequency_hz``.
    """
    phase = flexural_phase_speed_m_s(
        frequency_hz, youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4
    )
    return 2.0 * phase


def flexural_wavenumber_rad_m(
    frequency_hz,
    youngs_modulus_pa: float,
    density_kg_m3: float,
    area_m2: float,
    second_moment_m4: float,
):
    """Euler–Bernoulli flexural wavenumber ``β = √ω (ρA/EI)^¼`` [rad/m] (Shor 2016 eq. 6.3).

    Parameters
    ----------
    frequency_hz : float or array_like
        Frequency [Hz], ≥ 0.
    youngs_modulus_pa : float
        Young's modulus E [Pa], > 0.
    density_kg_m3 : float
        Density ρ [kg/m³], > 0.
    area_m2 : float
        Cross-section area A [m²], > 0.
    second_moment_m4 : float
        Second moment of area I [m⁴], > 0.

    Returns
    -------
    float or numpy.ndarray
        As ``frequency_hz``.
    """
    f = _positive_array(frequency_hz, "frequency_hz", allow_zero=True)
    a = _flexural_constant(youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4)
    return _out(np.sqrt(2.0 * math.pi * f / a))


def resolvable_feature_m(wave_speed_m_s, fs_hz):
    """Smallest resolvable feature set by the sampling, ``2 c Δt = 2 c / fs`` [m]
    (Shor 2016 eq. 6.8).

    Parameters
    ----------
    wave_speed_m_s : float or array_like
        Wave speed c [m/s], > 0 (for dispersive waves the fastest speed in the band).
    fs_hz : float or array_like
        Sampling rate [Hz], > 0.

    Returns
    -------
    float or numpy.ndarray
        One-way length [m].
    """
    c = _positive_array(wave_speed_m_s, "wave_speed_m_s")
    fs = _positive_array(fs_hz, "fs_hz")
    return _out(2.0 * c / fs)


def bandwidth_resolution_m(wave_speed_m_s, bandwidth_hz):
    """Smallest resolvable feature set by the input's bandwidth, ``c / (2 B)`` [m].

    An echo cannot be timed better than about ``1/B`` of two-way travel; one way that is
    ``c / (2 B)`` (Shor 2016 §6.3.2 and §6.5.2, where 8.5 Hz gives 376 m of two-way
    distance).

    Parameters
    ----------
    wave_speed_m_s : float or array_like
        Wave speed c [m/s], > 0.
    bandwidth_hz : float or array_like
        Usable bandwidth B of the input [Hz], > 0.

    Returns
    -------
    float or numpy.ndarray
        One-way length [m].
    """
    c = _positive_array(wave_speed_m_s, "wave_speed_m_s")
    band = _positive_array(bandwidth_hz, "bandwidth_hz")
    return _out(c / (2.0 * band))


def resolution_limit_m(wave_speed_m_s, fs_hz, bandwidth_hz):
    """The resolution limit: the larger of ``2 c Δt`` (eq. 6.8) and ``c / (2 B)`` [m].

    Parameters
    ----------
    wave_speed_m_s : float or array_like
        Wave speed c [m/s], > 0.
    fs_hz : float or array_like
        Sampling rate [Hz], > 0.
    bandwidth_hz : float or array_like
        Usable bandwidth of the input [Hz], > 0; above ``fs_hz / 2`` it cannot be used, and
        the sampling limit rules.

    Returns
    -------
    float or numpy.ndarray
        One-way length [m].
    """
    sampling = np.asarray(resolvable_feature_m(wave_speed_m_s, fs_hz))
    band = np.asarray(bandwidth_resolution_m(wave_speed_m_s, bandwidth_hz))
    return _out(np.maximum(sampling, band))


def _quantity(quantity: str) -> str:
    if not isinstance(quantity, str) or quantity not in QUANTITIES:
        raise InputError(
            f"quantity must be one of {', '.join(QUANTITIES)}; got {quantity!r}",
            parameter="quantity",
        )
    return quantity


def reflection_coefficient(impedance_ratio, quantity: str = "torque"):
    """Reflection coefficient of a wave meeting an impedance step (Shor 2016 eq. 6.9).

    With ``a = Z₂ / Z₁`` (the impedance beyond the step over the one the wave comes from;
    Z load over speed, ``J √(G ρ)``), the torque (or axial force) wave reflects with
    ``Γ = (a − 1)/(a + 1)`` and the speed wave with ``−Γ``. A contrast of 2 gives Γ = 1/3
    (a step up: the torque echo has the sign of the incident torque), a contrast of ½ gives
    −1/3; a free end (a → 0) reflects torque with −1, a clamped end (a → ∞) with +1.

    Parameters
    ----------
    impedance_ratio : float or array_like
        ``Z₂ / Z₁`` [-], ≥ 0 (0: a free end); ``inf`` is a clamped end.
    quantity : {'torque', 'speed'}
        Which wave's reflection.

    Returns
    -------
    float or numpy.ndarray
        Γ [-], in [−1, 1].
    """
    try:
        a = np.asarray(impedance_ratio, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"impedance_ratio must be numbers, got {impedance_ratio!r}",
            parameter="impedance_ratio",
        ) from None
    if np.any(np.isnan(a)) or np.any(a < 0):
        raise InputError(
            "impedance_ratio must be >= 0 (Z2/Z1; 0 a free end, inf a clamped end)",
            parameter="impedance_ratio",
        )
    kind = _quantity(quantity)
    with np.errstate(invalid="ignore"):
        gamma = np.where(np.isinf(a), 1.0, (a - 1.0) / (a + 1.0))
    return _out(gamma if kind == "torque" else -gamma)


def transmission_coefficient(impedance_ratio, quantity: str = "torque"):
    """Transmission coefficient across an impedance step (Shor 2016 §6.3.2.1).

    With ``a = Z₂ / Z₁``: the torque wave transmits ``2a/(1 + a)`` (= 1 + Γ) and the speed
    wave ``2/(1 + a)`` (= 1 − Γ); the power transmitted is ``1 − Γ²``.

    Parameters
    ----------
    impedance_ratio : float or array_like
        ``Z₂ / Z₁`` [-], ≥ 0 and finite.
    quantity : {'torque', 'speed'}
        Which wave's transmission.

    Returns
    -------
    float or numpy.ndarray
        τ [-].
    """
    a = _positive_array(impedance_ratio, "impedance_ratio", allow_zero=True)
    kind = _quantity(quantity)
    return _out(2.0 * a / (1.0 + a) if kind == "torque" else 2.0 / (1.0 + a))


def impedance_ratio_from_reflection(reflection, quantity: str = "torque"):
    """The impedance contrast ``Z₂ / Z₁`` that reflects with ``reflection`` (eq. 6.9
    inverted): ``a = (1 + Γ)/(1 − Γ)`` for a torque wave (Γ of the speed wave: its sign
    flipped first).

    Parameters
    ----------
    reflection : float or array_like
        The reflection coefficient [-], in (−1, 1).
    quantity : {'torque', 'speed'}
        Which wave's reflection it is.

    Returns
    -------
    float or numpy.ndarray
        ``Z₂ / Z₁`` [-].
    """
    try:
        gamma = np.asarray(reflection, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"reflection must be numbers, got {reflection!r}", parameter="reflection"
        ) from None
    if not np.all(np.isfinite(gamma)) or np.any(np.abs(gamma) >= 1):
        raise InputError(
            "reflection must be strictly between -1 and 1 (±1 are a free or clamped end)",
            parameter="reflection",
        )
    if _quantity(quantity) == "speed":
        gamma = -gamma
    return _out((1.0 + gamma) / (1.0 - gamma))


def resolution_table() -> list[dict]:
    """The four set-ups of Shor (2016) §6.3.2 and their resolvable feature size (eq. 6.8).

    Returns
    -------
    list of dict
        Each with ``setup``, ``wave``, ``wave_speed_m_s``, ``fs_hz`` and ``feature_m``.
    """
    rows = [
        ("7.2 m beam", "flexural", 2436.2, 50_000.0),
        ("7.2 m beam", "axial", 5188.7, 50_000.0),
        ("drilling rig", "torsional", 3202.6, 100.0),
        ("laboratory string", "torsional", 3202.6, 125.0),
    ]
    return [
        {
            "setup": setup,
            "wave": wave,
            "wave_speed_m_s": c,
            "fs_hz": fs,
            "feature_m": resolvable_feature_m(c, fs),
        }
        for setup, wave, c, fs in rows
    ]
