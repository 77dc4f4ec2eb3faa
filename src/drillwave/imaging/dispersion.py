"""Dispersion compensation of flexural waves (Wilcox 2003; Shor 2016 §6.4.1.1).

An Euler–Bernoulli beam's flexural waves disperse, ``ω = a k²`` with ``a = √(EI/(ρA))``
(eq. 6.3): the high frequencies arrive first, and an echo is smeared over time. Writing the
recorded signal as a sum of waves that each travelled the same distance ``x`` with their own
wavenumber, ``Y(ω) = S(ω) e^{−i k(ω) x}``, the integral over wavenumber

    h(x') = ∫ Y(ω(k)) v_g(k) e^{i k x'} dk    (dω = v_g dk)

gathers every frequency back at ``x' = x``. The six steps (§6.4.1.1): take the signal; its
FFT ``Y(ω)``; map each ω to its wavenumber ``k(ω) = √(ω/a)`` and resample ``Y`` on a uniform
``k`` grid (linear interpolation of the real and imaginary parts); the group speed
``v_g = 2 a k`` (eq. 6.4) of each; multiply; the inverse FFT over ``k`` gives ``h`` against
travelled distance (one-sided in ``k``, so ``h`` is analytic: ``|h|`` is its envelope).
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.estimation import _record
from drillwave.imaging.mapping import (
    PULSE_THRESHOLD,
    ReflectionImage,
    after_pulse,
    pulse_template,
)
from drillwave.imaging.record import Record

OVERSAMPLE = 4
"""Zero padding of the wavenumber spectrum before its inverse FFT (finer distance steps)."""


def _positive(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = float("nan")
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"must be a finite number > 0, got {value!r}", parameter=name)
    return v


def flexural_constant(
    youngs_modulus_pa: float, density_kg_m3: float, area_m2: float, second_moment_m4: float
) -> float:
    """``a = √(EI/(ρA))`` of the dispersion relation ω = a k² (Shor 2016 eq. 6.3) [m²/s].

    Parameters
    ----------
    youngs_modulus_pa : float
        E [Pa], > 0.
    density_kg_m3 : float
        ρ [kg/m³], > 0.
    area_m2 : float
        Cross-section A [m²], > 0.
    second_moment_m4 : float
        Second moment of area I about the bending axis [m⁴], > 0.

    Returns
    -------
    float
    """
    e = _positive(youngs_modulus_pa, "youngs_modulus_pa")
    rho = _positive(density_kg_m3, "density_kg_m3")
    area = _positive(area_m2, "area_m2")
    inertia = _positive(second_moment_m4, "second_moment_m4")
    return math.sqrt(e * inertia / (rho * area))


def dispersion_compensation(
    signal,
    fs_hz: float,
    *,
    youngs_modulus_pa: float,
    density_kg_m3: float,
    area_m2: float,
    second_moment_m4: float,
    band_hz: tuple[float, float] | None = None,
    two_way: bool = True,
    max_distance_m: float | None = None,
):
    """A flexural signal mapped to distance with its dispersion removed (module docstring).

    Parameters
    ----------
    signal : array_like, shape (n,)
        The response (an acceleration, or its matched-filtered version) from the excitation
        at sample 0 on.
    fs_hz : float
        Sampling rate [Hz], > 0.
    youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4 : float
        The beam's E [Pa], ρ [kg/m³], A [m²] and I [m⁴] (:func:`flexural_constant`).
    band_hz : (float, float), optional
        Frequencies used [Hz], ``0 ≤ low < high ≤ fs/2``; default the whole band.
    two_way : bool
        Whether the sensor is at the excitation's end (an echo travels twice the distance to
        its reflector): the distance returned is half the travelled one.
    max_distance_m : float, optional
        Farthest distance returned [m]; default how far the fastest wave in the band travels
        (one way: half of it) during the record.

    Returns
    -------
    distance_m, image : numpy.ndarray
        Uniform distances from 0 [m] and the analytic compensated signal on them (complex;
        ``abs`` is its envelope), on a relative scale.
    """
    from scipy import fft

    y = np.asarray(signal, dtype=float)
    if y.ndim != 1 or y.size < 8 or not np.all(np.isfinite(y)):
        raise InputError(
            f"must be one finite signal of at least 8 samples, got shape {y.shape}",
            parameter="signal",
        )
    fs = _positive(fs_hz, "fs_hz")
    a = flexural_constant(youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4)
    try:
        lo, hi = (0.0, fs / 2) if band_hz is None else (float(band_hz[0]), float(band_hz[1]))
    except (TypeError, ValueError, IndexError):
        lo, hi = float("nan"), float("nan")
    if not 0 <= lo < hi <= fs / 2:
        raise InputError(
            f"must be 0 <= low < high <= fs_hz/2 = {fs / 2:g} Hz, got {band_hz!r}",
            parameter="band_hz",
        )
    n_fft = fft.next_fast_len(2 * y.size, real=True)  # zero padding: no wrap in time
    spectrum = fft.rfft(y, n_fft)  # step 2
    omega = 2.0 * math.pi * fft.rfftfreq(n_fft, 1.0 / fs)
    k_hi = math.sqrt(2 * math.pi * hi / a)
    v_fast = 2.0 * a * k_hi  # group speed at the top of the band, eq. 6.4
    travel = v_fast * n_fft / fs  # farthest travel the FFT block holds
    dk = 2.0 * math.pi / travel
    k = np.arange(0.0, k_hi + dk, dk)
    k = k[k <= k_hi * (1 + 1e-12)]
    w_of_k = a * k**2  # step 3: each wavenumber's frequency
    inside = (w_of_k >= 2 * math.pi * lo) & (w_of_k <= omega[-1])
    h_k = np.interp(w_of_k, omega, spectrum.real) + 1j * np.interp(w_of_k, omega, spectrum.imag)
    h_k = np.where(inside, h_k * 2.0 * a * k, 0.0)  # steps 4-5: times v_g = 2 a k
    m = OVERSAMPLE * fft.next_fast_len(k.size)  # distance step travel/m
    image = fft.ifft(h_k, m) * (m * dk / math.pi)  # step 6, ∫ ... dk one-sided
    x = np.arange(m) * (2.0 * math.pi / (m * dk))
    scale = 0.5 if two_way else 1.0
    far = travel * scale if max_distance_m is None else _positive(max_distance_m, "max_distance_m")
    keep = x * scale <= min(far, travel * scale)
    return x[keep] * scale, image[keep]


def flexural_resolution_m(
    fs_hz: float, band_hz: tuple[float, float] | None, a: float, two_way: bool = True
) -> float:
    """Resolution of a compensated flexural image [m]: ``π/(k_high − k_low)`` one-way for
    an echo (``2π/Δk`` travelled; for ``k = ω/c`` it is ``c/(2B)``), at least the Nyquist
    size ``2 v_g Δt`` of eq. 6.8 at the top of the band.

    Parameters
    ----------
    fs_hz : float
        Sampling rate [Hz].
    band_hz : (float, float) or None
        Band used [Hz]; None for 0 … fs/2.
    a : float
        ``√(EI/(ρA))`` [m²/s] (:func:`flexural_constant`).
    two_way : bool
        Echo (True) or one-way travel.

    Returns
    -------
    float
    """
    lo, hi = (0.0, fs_hz / 2) if band_hz is None else band_hz
    k_lo, k_hi = math.sqrt(2 * math.pi * lo / a), math.sqrt(2 * math.pi * hi / a)
    spread = (math.pi if two_way else 2 * math.pi) / (k_hi - k_lo)
    return max(spread, 2.0 * (2.0 * a * k_hi) / fs_hz)


def flexural_image(
    record: Record,
    *,
    youngs_modulus_pa: float,
    density_kg_m3: float,
    area_m2: float,
    second_moment_m4: float,
    band_hz: tuple[float, float] | None = None,
    matched: bool = True,
    max_distance_m: float | None = None,
    pulse_threshold: float = PULSE_THRESHOLD,
) -> ReflectionImage:
    """A hammer record of flexural waves as a dispersion-compensated image (Shor 2016
    §6.5.1.2, Fig. 6.13): the output from the input pulse's start on, matched-filtered with
    the pulse (:func:`~drillwave.imaging.mapping.pulse_template`), then
    :func:`dispersion_compensation` (sensor at the struck end: two-way).

    Parameters
    ----------
    record : Record
        Hammer force and the transverse acceleration near the struck end.
    youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4 : float
        The beam's E [Pa], ρ [kg/m³], A [m²], I [m⁴].
    band_hz : (float, float), optional
        Frequencies used [Hz]; default 0 … fs/2.
    matched : bool
        Matched-filter the output with the input's pulse first.
    max_distance_m : float, optional
        Farthest one-way distance [m].
    pulse_threshold : float
        Of :func:`~drillwave.imaging.mapping.pulse_template`.

    Returns
    -------
    ReflectionImage
        ``image`` the real part of the analytic compensated signal, ``envelope`` True
        (reflectors are peaks of its envelope), ``wave_speed_m_s`` the group speed at the
        top of the band.
    """
    from drillwave.imaging.filters import matched_filter

    rec = _record(record)
    a = flexural_constant(youngs_modulus_pa, density_kg_m3, area_m2, second_moment_m4)
    start, template = pulse_template(rec.input, pulse_threshold)
    y = after_pulse(rec.output, start)
    if matched:
        y = matched_filter(y, template)
    d, h = dispersion_compensation(
        y,
        rec.fs_hz,
        youngs_modulus_pa=youngs_modulus_pa,
        density_kg_m3=density_kg_m3,
        area_m2=area_m2,
        second_moment_m4=second_moment_m4,
        band_hz=band_hz,
        max_distance_m=max_distance_m,
    )
    hi = rec.fs_hz / 2 if band_hz is None else float(band_hz[1])
    return ReflectionImage(
        distance_m=d,
        image=h.real,
        method="flexural",
        wave_speed_m_s=2.0 * math.sqrt(a * 2 * math.pi * hi),
        fs_hz=rec.fs_hz,
        bandwidth_hz=hi,
        resolution_m=flexural_resolution_m(rec.fs_hz, band_hz, a),
        envelope=True,
    )
