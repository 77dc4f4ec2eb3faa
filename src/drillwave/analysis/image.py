"""Drillstring imaging (Shor 2016 chapter 6): a record of an input and an output at the
surface (speed and torque for torsional waves) to an image of the string against one-way
distance from the sensor, the reflectors in it and an impedance profile.

Methods (``method=``)
---------------------
``transfer``
    The H1 transfer function with Welch averaging and its coherence
    (:func:`drillwave.imaging.estimation.transfer_function_h1`), turned into an impulse
    response through the Gaussian input of eq. 6.14 tapered at the usable bandwidth
    (:func:`drillwave.imaging.mapping.transfer_image`): for long records of a noise-like
    excitation (§6.5.2).
``map``
    Direct time–space mapping of the output after the input's pulse, matched-filtered with
    that pulse (:func:`drillwave.imaging.mapping.map_image`, §6.4.1.2-6.4.1.3): for one event,
    a hammer blow or a start of rotation. An input that ends away from its first level (a
    step or a ramp in speed, :func:`is_step`) is differentiated first, with the output, so
    that the step becomes a pulse (Fig. 6.26); a pulse's record loses its least-squares line
    instead (the output's level before the blow).
``xcorr``
    The cross-correlation of output and input with the input pre-whitened by its AR model
    (:func:`drillwave.imaging.mapping.xcorr_image`, §6.5.2.2).
``invert``
    The impedance map fitted with Drumheller's mass-coordinate wave equation
    (:func:`drillwave.imaging.inversion.invert_impedance`, eq. 6.16-6.24), the waves' decay
    rate fitted with it (on 40 s of the laboratory string the relative misfit drops from
    0.36 to 0.005 and the collar step comes out 6.95 for 6.93), the known length as the
    model's end; its image is the torque reflection coefficient between neighbouring cells.
``flexural``
    A hammer record of flexural (bending) waves, whose speed grows with frequency: the
    matched-filtered acceleration compensated for the Euler-Bernoulli dispersion (Wilcox
    2003, the six steps of §6.4.1.1, :func:`drillwave.imaging.dispersion.flexural_image`)
    with the beam's E, ρ, A and I from a synthetic beam's truth or the case's top section;
    reflectors are the peaks of its envelope, the resolution that of the compensated band.
    The sizes of those peaks are not reflection coefficients of one wave: no impedance step
    is estimated (the features carry no ratio, the profile stays 1 along the image).
``deconvolution``
    The impulse response by Tikhonov-regularised least-squares deconvolution of the record
    itself (λ by generalised cross-validation,
    :func:`drillwave.imaging.mapping.deconvolution_image`, no taper: the regularisation
    keeps the unexcited band's noise down, and the band is the record's own, ``fs/2``). When
    the input starts at zero the system is taken at rest before the record and every lag of
    it is solved for: a stuck bit makes the response a spring's, which never decays, and
    lags cut at the image's end would have to absorb it (the rig start-up with the bit
    stuck: the bit at 3183 m for 3200 m, the BHA top at 3000 m for 3020 m).

Every image is mapped to distance by ``d = c t / 2`` (two-way travel time to one-way
distance, :func:`drillwave.imaging.mapping.time_space_map`) and normalised by its direct
arrival (the peak within half a resolution of the sensor), then its reflectors are picked
(:func:`drillwave.imaging.picking.pick_reflectors`) with an uncertainty of ± half the
resolution limit ``max(2 c Δt, c/(2B))`` (eq. 6.8), ``B`` the usable bandwidth: the
coherence band for ``transfer`` and ``xcorr``, the record's ``fs/2`` for ``deconvolution``,
the compensated band for ``flexural``, and for ``map`` and ``invert`` the band where the
input's power is within :data:`INPUT_BAND_DB` dB of its peak.

Impedance profile
-----------------
For ``invert`` it is the inversion's. For the other methods the reflectivity image is
integrated into a relative impedance by first-order layer stripping: measured at the
surface, speed in and torque out, the impulse response is the string's input impedance,
``Z₁ [δ(t) + 2 Σ Γ_k T_k δ(t − t_k) + multiples]``, so the echo of reflector ``k`` over the
direct arrival is ``2 Γ_k Π_{j<k} (1 − Γ_j²)`` (the factor 2: the echo returns through the
surface, where speed and torque are both measured; ``1 − Γ_j²`` the two-way transmission
through the reflectors above). Each picked reflector's ``Γ_k`` is solved from its peak in
that order (clipped to ±1), and the impedance steps by ``Z_below / Z_above = (1 + Γ)/(1 − Γ)``
(Shor 2016 eq. 6.9 inverted). The reflector within one resolution of the string's known
length (or, with no length known, the farthest with ``|Γ| ≥`` :data:`END_REFLECTION`) is
the end, fixed (Γ > 0, a stuck bit) or free (Γ < 0, off bottom); beyond it the profile holds
the last section's value, as it does past a reflector whose echo is as large as a total
reflection (``|Γ| = 1``, no ratio). Reflectors are searched up to the known length plus half
a resolution: what lies past the end is multiples; an echo weaker than :data:`MIN_ECHO` of
the direct arrival is not reported. The amplitudes carry the waves'
attenuation on the way, which this first-order stripping does not undo: with damping the
steps come out smaller than they are, and a segment of ``transfer`` shorter than the
string's ringing biases them too; the ``invert`` method fits the impedances with the wave
equation instead.

Records
-------
Torsional records are speed in, torque out: their image is an impedance's. A record of a
force in and an acceleration out (a hammer on a beam, an accelerometer) is imaged as its
velocity, the running integral of the acceleration (:func:`~drillwave.analysis.image_inputs.
as_velocity`): a mobility, whose echoes are the pulses of the blow and whose reflection
coefficients are those of the velocity waves, −Γ (:func:`~drillwave.analysis.image_inputs.
is_mobility`); the features give Γ of the force (torque) waves as for the others.

Wave speed, length and the record's duration
--------------------------------------------
The wave speed is ``wave_speed_m_s``, else the torsional ``√(G/ρ)`` of the case's top
section, else a synthetic record's truth. The string's length is the case's, else the
synthetic truth's; the image runs to ``max_distance_m`` (default 1.25 × the length, or, with
no length known, ``c T / 4`` at most :data:`DEFAULT_MAX_DISTANCE_M`). A record shorter than
two travel times over that length (the round trip ``2 L / c``) cannot show its end, and is
refused.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from drillwave.analysis.image_inputs import (
    INPUT_BAND_DB,
    as_velocity,
    check_duration,
    flexural_properties,
    input_bandwidth_hz,
    is_mobility,
    is_step,
    pipe_torque,
    record_of,
    string_length,
    string_sections,
    wave_speed,
)
from drillwave.analysis.image_methods import (
    END_REFLECTION,
    MIN_RESOLUTION_CELLS,
    case_fields,
    features_of,
    impedance_profile,
    inverted_result,
    other_picture,
    record_fields,
    transfer_picture,
)
from drillwave.analysis.image_result import Feature, ImageResult
from drillwave.case import as_case
from drillwave.errors import InputError, number_argument
from drillwave.imaging.record import Record

METHODS = ("transfer", "map", "xcorr", "invert", "deconvolution", "flexural")
"""The imaging methods (module docstring)."""

MIN_ECHO = 0.02
"""Weakest echo reported, relative to the direct arrival [-]: 2 %, a torque reflection of
1 % (an impedance step of 2 %), below which the images' leakage, regularisation and noise
make peaks of their own."""

RECORD_PARAMETERS = ("source", "record", "signal", "min_coherence")
"""Parameters of the imaging functions whose errors are about the record itself: reported
against ``source`` (the file, on the command line)."""

MIN_IMAGE_SAMPLES = 4
"""Fewest samples of two-way travel an image may span [-]."""

DEFAULT_MAX_DISTANCE_M = 12000.0
"""Longest image when no string length is known [m] (no drillstring is longer)."""

LENGTH_MARGIN = 1.25
"""The image runs to this many times the known string length by default [-]."""


def image(
    source=None,
    *,
    method: str | None = None,
    input=None,  # noqa: A002 - the signal's name in the dissertation's terms
    output=None,
    units=None,
    time=None,
    fs_hz: float | None = None,
    wave_speed_m_s: float | None = None,
    case=None,
    synthetic: str | None = None,
    seed: int = 0,
    max_distance_m: float | None = None,
    nperseg: int | None = None,
    n_cells: int | None = None,
    bottom: str | None = None,
    inertia_kg_m2: float | None = None,
    figure_path=None,
    figure_units: str | None = None,
) -> ImageResult:
    """Image a drillstring from a record of surface speed and torque (Shor 2016 §6.4-6.5).

    Parameters
    ----------
    source : str, path-like or Record, optional
        A CSV or LAS file (:func:`drillwave.io.timeseries.read_timeseries`) or a record;
        None with ``synthetic``.
    method : {'transfer', 'map', 'xcorr', 'invert', 'deconvolution', 'flexural'}, optional
        How to image (module docstring). Default: chosen from the record
        (:func:`default_method`) — ``flexural`` for a hammer's bending waves, ``deconvolution``
        for a step of speed from rest (a start of rotation), ``transfer`` otherwise (noise-like
        speed).
    input, output : str or int, optional
        The file's excitation (surface speed) and response (surface torque) columns: a name or
        a 1-based number (file only).
    units : mapping, optional
        Units of the file's columns where its header gives none (``{"torque": "ft*lbf"}``).
    time : str or int, optional
        The file's time column (default: one named time, else the first).
    fs_hz : float, optional
        Sampling rate of a file without a time column [Hz].
    wave_speed_m_s : float, optional
        Wave speed [m/s] (torsion √(G/ρ), about 3200 m/s in steel); default from ``case``.
    case : Case, str or path-like, optional
        The string imaged (a case file or an embedded case's name): its top section's wave
        speed, its length, and the names of its sections for the features; for ``synthetic``
        the string to simulate where the experiment takes one.
    synthetic : str, optional
        A synthetic experiment of :data:`drillwave.imaging.synthetic.SYNTHETIC` to image
        instead of a file (``"laboratory"``, ``"rig-startup"`` ...).
    seed : int
        Seed of the synthetic experiment's noise, ≥ 0.
    max_distance_m : float, optional
        How far the image runs, one-way [m], > 0 (module docstring for the default).
    nperseg : int, optional
        Welch segment length of ``transfer`` [samples]; default the larger of the estimator's
        default and twice the image's two-way time.
    n_cells : int, optional
        Cells of the ``invert`` model; default one cell per sample's travel, ``c/fs``.
    bottom : {'free', 'fixed'}, optional
        The ``invert`` model's bottom end; default the synthetic truth's (its ``bit``: a
        stuck bit is fixed), else free.
    inertia_kg_m2 : float, optional
        The top drive's inertia between the speed sensor and the pipe [kg·m²], ≥ 0, when the
        torque is the drive's (VFD) torque: the record's torque becomes the pipe's,
        ``τ_pipe = τ_vfd − J dΩ/dt`` (Shor 2016 eq. 6.10,
        :func:`drillwave.imaging.inertia.inertia_correction`) before imaging. Default: a
        synthetic record that logged the drive's torque is corrected with its own inertia;
        any other record is imaged as it is (0: no correction).
    figure_path : str or path-like, optional
        Also write the figure (:meth:`ImageResult.plot`) there: a ``.png``, ``.pdf`` or
        ``.svg`` file, or a folder for ``image.png`` (the command line's ``-o``).
    figure_units : {'si', 'oilfield'}, optional
        Unit system of that figure (default the case's).

    Returns
    -------
    ImageResult

    Raises
    ------
    InputError
        Naming the parameter or the file: an unknown method or synthetic name, a file and a
        synthetic both or neither, file options with a record, no wave speed, a record shorter
        than two travel times over the image's length (``source``), bad numbers; the file's
        own errors (a missing column, a non-uniform time column, missing values).
    """
    if method is not None and method not in METHODS:
        raise InputError(
            f"method must be one of {', '.join(METHODS)}, got {method!r}", parameter="method"
        )
    figure = _figure_target(figure_path)
    the_case = None if case is None else as_case(case)
    rec = record_of(source, synthetic, the_case, seed, input, output, units, time, fs_hz)
    if method is None:
        method = default_method(rec)
    rec = pipe_torque(rec, inertia_kg_m2)
    if method != "flexural":  # the dispersion compensation takes the acceleration itself
        rec = as_velocity(rec)
    try:
        _check_signals(rec)
        result = _imaged(
            rec, method, wave_speed_m_s, the_case, max_distance_m, nperseg, n_cells, bottom
        )
    except InputError as exc:
        if exc.parameter in RECORD_PARAMETERS:  # the imaging functions' names for the record
            if isinstance(source, str | os.PathLike):
                raise InputError(exc.message, file=str(source)) from None  # the file's fault
            raise InputError(exc.message, parameter="source") from None
        raise
    if figure is not None:
        write_figure(result, figure, figure_units)
    return result


def default_method(rec: Record) -> str:
    """The method a record is imaged with when none is asked for.

    ``flexural`` for a record of bending waves (a synthetic flexural beam: the other methods
    take its dispersive echoes for many reflectors); ``map`` for a synthetic hammer blow on an
    axial beam, the direct time-space map it is made for; ``deconvolution`` for a step of
    speed (:func:`is_step`: a start of rotation, whose few averages leave an H1 estimate
    biased); ``transfer`` (H1 with Welch averaging) otherwise, the noise-like speed it is made
    for. A measured pulse is imaged with ``method="map"`` when asked.

    Parameters
    ----------
    rec : Record
        The record.

    Returns
    -------
    str
    """
    if rec.truth.get("kind") == "flexural":
        return "flexural"
    if rec.truth.get("kind") == "axial":
        return "map"
    if is_step(rec.input):
        return "deconvolution"
    return "transfer"


def _check_signals(rec: Record) -> None:
    for name, values in ((rec.input_name, rec.input), (rec.output_name, rec.output)):
        if not np.ptp(values) > 0:
            raise InputError(
                f"the {name} of {rec.source} is constant: there is no wave to image",
                parameter="source",
            )


def _imaged(rec, method, wave_speed_m_s, the_case, max_distance_m, nperseg, n_cells, bottom):
    c, c_from = wave_speed(wave_speed_m_s, the_case, rec)
    sections = string_sections(the_case) if the_case is not None else ()
    length = string_length(the_case, rec)
    if max_distance_m is not None:
        reach = number_argument(max_distance_m, "max_distance_m", above=0)
    elif length is not None:
        reach = LENGTH_MARGIN * length
    else:
        reach = min(c * rec.duration_s / 4.0, DEFAULT_MAX_DISTANCE_M)
    check_duration(rec, c, length if max_distance_m is None and length else reach)
    lag_s = 2.0 * reach / c
    if lag_s * rec.fs_hz < MIN_IMAGE_SAMPLES:
        raise InputError(
            f"an image to {reach:.4g} m is {lag_s:.3g} s of two-way travel at {c:.5g} m/s, "
            f"less than {MIN_IMAGE_SAMPLES} samples of the record ({rec.fs_hz:.5g} Hz): "
            "nothing to image; give a larger max_distance_m (or check the wave speed)",
            parameter="max_distance_m" if max_distance_m is not None else "wave_speed_m_s",
        )
    if method == "invert":
        return inverted_result(rec, c, c_from, length, reach, sections, n_cells, bottom, the_case)
    if n_cells is not None or bottom is not None:
        name = "n_cells" if n_cells is not None else "bottom"
        raise InputError(f"{name} applies to the invert method only", parameter=name)
    extra: dict = {}
    if method == "flexural":
        if nperseg is not None:
            raise InputError("nperseg applies to method='transfer' only", parameter="nperseg")
        from drillwave.imaging.dispersion import flexural_image

        beam = flexural_properties(rec, the_case)
        picture = flexural_image(rec, max_distance_m=reach, **beam)
        return _result(
            rec,
            method,
            picture,
            float(picture.wave_speed_m_s),
            "Euler-Bernoulli group speed at the band's top",
            float(picture.bandwidth_hz),
            reach,
            length,
            sections,
            the_case,
            extra,
            resolution=float(picture.resolution_m),
        )
    if method == "transfer":
        picture, bandwidth, extra = transfer_picture(rec, c, lag_s, nperseg)
    else:
        if nperseg is not None:
            raise InputError("nperseg applies to method='transfer' only", parameter="nperseg")
        picture, bandwidth = other_picture(rec, method, c, lag_s)
    return _result(
        rec, method, picture, c, c_from, bandwidth, reach, length, sections, the_case, extra
    )


FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
"""File types ``figure_path`` writes; any other path (without a suffix) is a folder."""


def _figure_target(figure_path):
    if figure_path is None:
        return None
    if not isinstance(figure_path, str | os.PathLike) or not str(figure_path).strip():
        raise InputError(
            f"figure_path must be a file or folder path, got {figure_path!r}",
            parameter="figure_path",
        )
    path = Path(figure_path)
    if path.suffix and path.suffix.lower() not in FIGURE_SUFFIXES:
        raise InputError(
            f"cannot write a figure as '{path.suffix}'; give a {', '.join(FIGURE_SUFFIXES)} "
            "file or a folder",
            parameter="figure_path",
        )
    return path


def write_figure(result: ImageResult, path, units: str | None = None) -> Path:
    """Write ``result.plot(units=units)`` to ``path`` (a .png/.pdf/.svg file, or a folder for
    ``image.png``).

    Parameters
    ----------
    result : ImageResult
        The image.
    path : str or path-like
        The file or folder.
    units : {'si', 'oilfield'}, optional
        Unit system of the figure (default the result's case's).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    InputError
        A path that cannot be written (``figure_path``).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = _figure_target(path)
    fig = result.plot(units=result.display_units(units))
    try:
        if out.suffix:
            out.parent.mkdir(parents=True, exist_ok=True)
        else:
            out.mkdir(parents=True, exist_ok=True)
            out = out / "image.png"
        fig.savefig(out, dpi=120, bbox_inches="tight")
    except OSError as exc:
        raise InputError(
            f"cannot write the figure {out} ({exc.strerror or exc})", parameter="figure_path"
        ) from None
    finally:
        plt.close(fig)
    return out


# ---------------------------------------------------------------------------------------------
# The methods


# ---------------------------------------------------------------------------------------------
# Features and the impedance profile


def _result(
    rec,
    method,
    picture,
    c,
    c_from,
    bandwidth,
    reach,
    length,
    sections,
    case,
    extra,
    resolution=None,
):
    from drillwave.imaging.picking import pick_reflectors, resolution_limit

    if resolution is None:
        resolution = float(resolution_limit(c, rec.fs_hz, bandwidth))
    distance, values = picture.distance_m, np.asarray(picture.image, dtype=float)
    keep = distance <= reach
    distance, values = distance[keep], values[keep]
    near = distance <= 0.5 * resolution
    direct = float(values[near][np.argmax(np.abs(values[near]))]) if near.any() else 0.0
    if direct == 0.0:
        raise InputError(
            f"the image of {rec.source} has no direct arrival (the output does not follow the "
            "input): check the input and output columns",
            parameter="source",
        )
    values = values / direct
    farthest = reach if length is None else min(reach, length + 0.5 * resolution)
    warnings: tuple[str, ...] = ()
    if farthest >= MIN_RESOLUTION_CELLS * resolution:
        picks = pick_reflectors(
            distance,
            values,
            resolution_m=resolution,
            max_distance_m=farthest,
            envelope=picture.envelope,
        )
        sign = -1.0 if is_mobility(rec) else 1.0
        strong = np.abs(picks.amplitude) >= MIN_ECHO  # below: leakage and noise
        at, peaks = picks.features_m[strong], picks.amplitude[strong]
        features = features_of(at, peaks, resolution, sections, length, sign)
        if method == "flexural":  # envelope peaks of a compensated band: no Γ to strip
            features = tuple(
                Feature(
                    f.distance_m,
                    f.uncertainty_m,
                    f.reflection,
                    None,
                    "end" if f.impedance_ratio is None else "reflector",
                )
                for f in features
            )
    else:
        features = ()
        warnings = (
            f"the resolution ({resolution:.3g} m) is coarser than a quarter of the image's "
            f"{farthest:.3g} m: no reflector can be placed (sample faster, or excite a wider "
            "band)",
        )
    return ImageResult(
        method=method,
        distance_m=distance,
        image=values,
        features=features,
        impedance_relative=impedance_profile(distance, features),
        wave_speed_m_s=c,
        wave_speed_from=c_from,
        resolution_m=resolution,
        bandwidth_hz=float(bandwidth),
        length_m=length,
        **record_fields(rec),
        warnings=warnings,
        **extra,
        **case_fields(case),
    )


__all__ = [
    "DEFAULT_MAX_DISTANCE_M",
    "END_REFLECTION",
    "FIGURE_SUFFIXES",
    "INPUT_BAND_DB",
    "LENGTH_MARGIN",
    "METHODS",
    "default_method",
    "MIN_ECHO",
    "MIN_IMAGE_SAMPLES",
    "check_duration",
    "image",
    "input_bandwidth_hz",
    "is_step",
    "string_sections",
    "write_figure",
]
