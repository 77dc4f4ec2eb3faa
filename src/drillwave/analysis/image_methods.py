"""The methods of :func:`drillwave.analysis.image.image`: the images of the transfer-function,
map, cross-correlation and deconvolution methods (each a
:class:`~drillwave.imaging.mapping.ReflectionImage` with the bandwidth it resolves), the
inversion's result, and the features and impedance profile of an image by first-order layer
stripping (the model is in :mod:`drillwave.analysis.image`'s docstring)."""

from __future__ import annotations

import math

import numpy as np

from drillwave.analysis.image_inputs import input_bandwidth_hz, is_step
from drillwave.analysis.image_result import Feature, ImageResult
from drillwave.errors import InputError, whole_number_argument
from drillwave.imaging.record import Record

END_REFLECTION = 0.8
"""|Γ| at or above which a reflector is the string's end (a free or fixed bit) [-]."""


def transfer_picture(rec: Record, c: float, lag_s: float, nperseg):
    """The ``transfer`` image: H1 with Welch segments long enough for the image's two-way
    time, its impulse response tapered at the coherence's usable band.

    Parameters
    ----------
    rec : Record
        The record.
    c : float
        Wave speed [m/s].
    lag_s : float
        The image's two-way time [s].
    nperseg : int or None
        Welch segment [samples]; None: the larger of the estimator's default and the power
        of two that holds twice ``lag_s``.

    Returns
    -------
    (ReflectionImage, float, dict)
        The image, its bandwidth [Hz], and the H1 estimate's frequencies, |H|, coherence and
        segment count for the result.
    """
    from drillwave.imaging.estimation import default_nperseg, transfer_function_h1
    from drillwave.imaging.mapping import transfer_image

    n = rec.time_s.size
    if nperseg is None:
        need = 2 ** math.ceil(math.log2(max(16, 2.0 * lag_s * rec.fs_hz + 1)))
        nperseg = max(default_nperseg(n), need)
        if nperseg > n:
            raise InputError(
                f"the record {rec.source} has {n} samples; a Welch segment twice the image's "
                f"two-way time ({lag_s:.4g} s) needs {need}: give a longer record or a "
                "smaller max_distance_m",
                parameter="source",
            )
    nperseg = whole_number_argument(nperseg, "nperseg", minimum=16, maximum=n)
    if lag_s * rec.fs_hz >= nperseg:
        raise InputError(
            f"a segment of {nperseg} samples is shorter than the image's two-way time "
            f"{lag_s:.4g} s ({math.ceil(lag_s * rec.fs_hz)} samples); give a larger nperseg "
            "or a smaller max_distance_m",
            parameter="nperseg",
        )
    estimate = transfer_function_h1(rec, nperseg=nperseg)
    picture = transfer_image(rec, wave_speed_m_s=c, nperseg=nperseg, max_lag_s=lag_s)
    extra = {
        "frequency_hz": estimate.frequency_hz,
        "transfer_magnitude": np.abs(estimate.h),
        "coherence": estimate.coherence,
        "n_averages": estimate.n_averages,
    }
    return picture, float(picture.bandwidth_hz), extra


def other_picture(rec: Record, method: str, c: float, lag_s: float):
    """The image of ``map``, ``deconvolution`` or ``xcorr`` and its bandwidth [Hz].

    Parameters
    ----------
    rec : Record
        The record.
    method : {'map', 'deconvolution', 'xcorr'}
        The method (:mod:`drillwave.analysis.image`).
    c : float
        Wave speed [m/s].
    lag_s : float
        The image's two-way time [s].

    Returns
    -------
    (ReflectionImage, float)
    """
    from drillwave.imaging import mapping

    if method == "xcorr":
        picture = mapping.xcorr_image(rec, wave_speed_m_s=c, max_lag_s=lag_s)
        return picture, float(picture.bandwidth_hz)
    band = input_bandwidth_hz(rec)
    if method == "map":
        step = is_step(rec.input)  # a start-up: differentiated into a pulse
        picture = mapping.map_image(
            rec, wave_speed_m_s=c, differentiate=step, detrend=not step, max_lag_s=lag_s
        )
        return picture, band
    at_rest = abs(rec.input[0]) <= 1e-6 * float(np.max(np.abs(rec.input)))
    # From rest (a start-up) every lag of the record is solved for: a stuck bit's spring
    # never lets the response decay, and lags cut at the image's end would have to absorb it.
    lags = None if at_rest else lag_s
    try:
        picture = mapping.deconvolution_image(
            rec, wave_speed_m_s=c, max_lag_s=lags, at_rest=at_rest
        )
    except InputError as exc:
        if exc.parameter != "max_lag_s":
            raise
        raise InputError(
            f"{exc.message} (the image's two-way time {lag_s:.4g} s): give a smaller "
            "max_distance_m",
            parameter="max_distance_m",
        ) from None
    return picture, 0.5 * rec.fs_hz  # the regularised deconvolution's band: the record's


def inverted_result(rec, c, c_from, length, reach, sections, n_cells, bottom, case) -> ImageResult:
    """The ``invert`` method's result: the impedance map fitted with the waves' decay rate
    (:func:`drillwave.imaging.inversion.invert_impedance`), its steps as the features, the
    torque reflection coefficient between cells as the image.

    Parameters
    ----------
    rec : Record
        The record.
    c : float
        Wave speed [m/s].
    c_from : str
        Where it came from.
    length : float or None
        The known string length [m] (the model's end), else None.
    reach : float
        How far the model runs without a known length [m].
    sections : tuple of dict
        The case's sections (:func:`~drillwave.analysis.image_inputs.string_sections`).
    n_cells : int or None
        Cells of the model.
    bottom : {'free', 'fixed'} or None
        The model's bottom end (None: the synthetic truth's bit, else free).
    case : Case or None
        The case (its unit system and name for the result).

    Returns
    -------
    ImageResult
    """
    from drillwave.imaging.inversion import invert_impedance
    from drillwave.imaging.resolution import reflection_coefficient

    if bottom is None:
        told = rec.truth.get("bottom", rec.truth.get("bit"))  # a synthetic's stuck or free bit
        bottom = told if told in ("free", "fixed") else "free"
    kwargs: dict = {"wave_speed_m_s": c, "bottom": bottom, "fit_decay": True}
    if n_cells is not None:
        kwargs["n_cells"] = n_cells
    if length is not None:
        kwargs["length_m"] = length
    elif n_cells is None:
        kwargs["n_cells"] = max(2, round(reach * rec.fs_hz / c))
    inv = invert_impedance(rec, **kwargs)
    z = np.asarray(inv.impedance_relative, dtype=float)
    refl = np.concatenate([[0.0], reflection_coefficient(z[1:] / z[:-1])])
    features = []
    half = 0.5 * inv.resolution_m
    span = float(inv.length_m)
    warnings: tuple[str, ...] = ()
    steps = zip(inv.steps_m, inv.step_ratios, strict=True)
    if span < MIN_RESOLUTION_CELLS * inv.resolution_m:  # as every other method: no feature
        steps = ()
        warnings = (
            f"the resolution ({inv.resolution_m:.3g} m) is coarser than a quarter of the "
            f"image's {span:.3g} m: no reflector can be placed (sample faster, or excite a "
            "wider band)",
        )
    for at, ratio in steps:
        gamma = float(reflection_coefficient(float(ratio)))
        label = _label(float(at), half, gamma, sections, length, end=False)
        features.append(Feature(float(at), half, gamma, float(ratio), label))
    details = {
        "relative_misfit": inv.relative_misfit,
        "misfit_n_m": inv.misfit_nm,
        "n_iterations": inv.n_iterations,
        "converged": inv.converged,
        "bottom": inv.bottom,
        "regularisation": inv.regularisation,
        "cell_length_m": inv.cell_length_m,
    }
    return ImageResult(
        method="invert",
        distance_m=np.asarray(inv.distance_m, dtype=float),
        image=refl,
        features=tuple(features),
        impedance_relative=z,
        wave_speed_m_s=c,
        wave_speed_from=c_from,
        resolution_m=float(inv.resolution_m),
        bandwidth_hz=input_bandwidth_hz(rec),
        length_m=length,
        **record_fields(rec),
        details=details,
        warnings=warnings,
        **case_fields(case),
    )


MIN_RESOLUTION_CELLS = 4
"""Resolution cells an image must span for any feature to be placed in it [-]."""


def record_fields(rec) -> dict:
    """The :class:`~drillwave.analysis.image_result.ImageResult` fields that describe the
    record imaged: its rate and length, source, signal names and units, and truth.

    Parameters
    ----------
    rec : drillwave.imaging.record.Record
        The record.

    Returns
    -------
    dict
    """
    return {
        "fs_hz": rec.fs_hz,
        "duration_s": rec.duration_s,
        "source": rec.source,
        "input_name": rec.input_name,
        "output_name": rec.output_name,
        "input_unit": rec.input_unit,
        "output_unit": rec.output_unit,
        "truth": dict(rec.truth),
    }


def case_fields(case) -> dict:
    """The result's ``case_units`` and ``case_label`` of a case (none without one).

    Parameters
    ----------
    case : Case or None
        The case.

    Returns
    -------
    dict
    """
    if case is None:
        return {}
    return {"case_units": case.units, "case_label": case.name}


def features_of(at, peaks, resolution, sections, length, sign=1.0) -> tuple[Feature, ...]:
    """The features of an image: Γ of each picked reflector by first-order layer stripping,
    ``Γ_k = sign · peak_k / (2 Π_{j<k}(1 − Γ_j²))`` clipped to ±1, the string's end, labels.

    Parameters
    ----------
    at : array_like
        Picked distances [m], increasing.
    peaks : array_like
        The image's values there, relative to the direct arrival [-].
    resolution : float
        The resolution limit [m] (each feature ± half of it).
    sections : tuple of dict
        The case's sections, for the labels (empty without a case).
    length : float or None
        The known string length [m]: the pick within one resolution of it is the end.
    sign : float
        1, or −1 for a mobility record (velocity over force), whose echoes are −Γ.

    Returns
    -------
    tuple of Feature
        Nearest first, none past the end.
    """
    at = np.asarray(at, dtype=float)
    half = 0.5 * resolution
    out: list[Feature] = []
    transmitted = 1.0
    gammas = []
    for peak in np.asarray(peaks, dtype=float):
        gamma = float(np.clip(sign * peak / (2.0 * transmitted), -1.0, 1.0))
        gammas.append(gamma)
        transmitted *= max(1.0 - gamma * gamma, 1e-12)
    end = None
    if length is not None:  # the pick at the known length is the end, whatever its |Γ|
        near = [k for k in range(at.size) if abs(at[k] - length) <= resolution]
        end = min(near, key=lambda k: abs(at[k] - length)) if near else None
    else:
        ends = [k for k, g in enumerate(gammas) if abs(g) >= END_REFLECTION]
        end = ends[-1] if ends else None
    for k, (x, gamma) in enumerate(zip(at, gammas, strict=True)):
        if end is not None and k > end:
            break  # multiples and noise past the string's end
        is_end = k == end
        total = abs(gamma) >= 1.0  # an echo as large as a total reflection: no ratio
        ratio = None if is_end or total else (1.0 + gamma) / (1.0 - gamma)
        label = _label(float(x), half, gamma, sections, length, end=is_end)
        out.append(Feature(float(x), half, gamma, ratio, label))
    return tuple(out)


def _label(x, half, gamma, sections, length, *, end: bool) -> str:
    if end:
        kind = "fixed: stuck" if gamma > 0 else "free: off bottom"
        if sections:
            return f"bit (string end, {kind})"
        return "end (fixed)" if gamma > 0 else "end (free)"
    for section in sections[1:]:
        if abs(section["top_m"] - x) <= max(half, 1.0):
            return f"{section['label']} top"
    return "reflector"


def impedance_profile(distance, features) -> np.ndarray:
    """The impedance along ``distance`` over the first section's: the product of the
    features' ratios above each point, held from the first feature without a ratio on.

    Parameters
    ----------
    distance : numpy.ndarray
        One-way distances [m].
    features : sequence of Feature
        Nearest first.

    Returns
    -------
    numpy.ndarray
    """
    profile = np.ones_like(distance)
    for f in features:
        if f.impedance_ratio is None:
            break
        profile[distance >= f.distance_m] *= f.impedance_ratio
    return profile


__all__ = [
    "END_REFLECTION",
    "case_fields",
    "record_fields",
    "features_of",
    "impedance_profile",
    "inverted_result",
    "other_picture",
    "transfer_picture",
]
