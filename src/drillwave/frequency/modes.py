"""Natural frequencies, resonance peaks and mode shapes of the axial/torsional chain.

API
---
``natural_frequencies(params, *, motion, top, bit, count=5, fmax_hz=None, loads=())
-> ndarray``  undamped, by root finding, ascending [Hz]
``characteristic(params, frequency_hz, *, motion, top, bit, loads=()) -> ndarray``
    the real, pole-free frequency function whose zeros are the natural frequencies
``peak_frequencies(response_magnitude, frequency_hz) -> ndarray``  damped, by peak picking [Hz]
``mode_shapes(params, frequencies_hz, *, motion, top, bit, loads=()) -> ndarray (count, n+1)``
    undamped shapes normalised to max |u| = 1 (largest entry +1)

Method
------
The undamped problem (η = 0, no viscous damping, lumped dampers dropped, boundary stiffness
``k − mω²`` or ``Re K``) has real transfer matrices. The state direction of the part above the
bit, propagated down from the top with per-step normalisation by a positive factor, is a
continuous real function of ω; its Wronskian with the bit's boundary condition,
``χ(ω) = t_F b_U − t_U b_F``, is continuous, has no poles (unlike a dynamic-stiffness mismatch
``Z_up + K_bit``, which has poles at the clamped-end resonances of the upper part) and vanishes
exactly at the natural frequencies, where it changes sign (the eigenvalues of a 1-D
Sturm–Liouville chain are simple). Roots are bracketed on a scan whose step is 1/32 of the
spacing ``1/(2τ)`` of a string with the same wave travel time ``τ`` and refined with
:func:`scipy.optimize.brentq`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.optimize import brentq

from drillwave.errors import InputError, format_value
from drillwave.frequency.elements import as_line_parameters, check_frequency
from drillwave.frequency.solve import prepare_chain
from drillwave.limits import (
    MAX_FREQUENCY_HZ,
    MAX_NATURAL_FREQUENCIES,
    MAX_SWEEP_CELLS,
    check_size,
)

_SCAN_PER_SPACING = 32
_CHUNK = 2048
_CHUNK_BUDGET = 10_000_000
"""Most elements × frequencies per characteristic-function scan (bounds memory)."""
_F_LIMIT_HZ = MAX_FREQUENCY_HZ


def characteristic(params, frequency_hz, *, motion: str, top, bit, loads: Sequence = ()):
    """Real characteristic function ``χ(f)`` of the undamped chain, shape (nf,).

    Zeros are the natural frequencies; continuous and pole-free (see module docstring).

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    top, bit : Attachment
        End attachments; their damping is dropped (``k − mω²``, or ``Re K(ω)``).
    loads : sequence of LumpedLoad
        Lumped masses and springs (their dampers are dropped).

    Returns
    -------
    ndarray, shape (nf,)
        ``χ = t_F b_U − t_U b_F`` at the bit [-] (scaled; only its sign and zeros matter).
    """
    chain = prepare_chain(
        params, frequency_hz, motion=motion, top=top, bit=None, loads=loads, undamped=True
    )
    omega = 2 * np.pi * chain.frequency_hz
    bu, bf = bit.state_direction(omega, chain.kref, "bit", damped=False)
    tu, tf, _ = chain.down
    return (tf[-1] * bu - tu[-1] * bf).real


def _frequency_scale(p, loads) -> float:
    tau = p.travel_time_s()
    if tau > 0:
        return 1.0 / (2.0 * tau)
    k = float(np.sum(p.spring)) + sum(float(ld.stiffness) for ld in loads)
    m = float(np.sum(p.inertia_per_length * p.length_m)) + sum(float(ld.mass) for ld in loads)
    if k <= 0 or m <= 0:
        raise InputError(
            "a chain of springs needs lumped masses and stiffnesses to have natural frequencies",
            parameter="loads",
        )
    return float(np.sqrt(k / m) / (2 * np.pi))


def natural_frequencies(
    params,
    *,
    motion: str,
    top,
    bit,
    count: int | None = 5,
    fmax_hz: float | None = None,
    loads: Sequence = (),
) -> np.ndarray:
    """Undamped natural frequencies [Hz], ascending (Shor 2016 §4.6.1 checks eq. 4.14).

    Parameters
    ----------
    params : LineParameters or Grid
    motion : {'axial', 'torsional'}
    top, bit : Attachment
        Damping in the boundaries is dropped (``k − mω²``, or ``Re K(ω)`` for a callable).
    count : int or None
        Number of lowest natural frequencies wanted; None for all up to ``fmax_hz``.
    fmax_hz : float or None
        Upper limit [Hz], at most :data:`drillwave.limits.MAX_FREQUENCY_HZ`; the result is the
        lowest ``count`` frequencies not above it. Without ``count`` the search up to it may find
        about :data:`drillwave.limits.MAX_NATURAL_FREQUENCIES` roots and scan
        :data:`drillwave.limits.MAX_SWEEP_CELLS` elements × frequencies.
    loads : sequence of LumpedLoad
        Lumped masses and springs (their dampers are dropped).
    """
    p = as_line_parameters(params, motion)
    if count is None and fmax_hz is None:
        raise InputError("give count, fmax_hz or both", parameter="count")
    if count is not None and (isinstance(count, bool) or int(count) != count or count < 1):
        raise InputError(
            f"count must be a whole number >= 1 (got {format_value(count)})", parameter="count"
        )
    if fmax_hz is not None:
        check_frequency(fmax_hz)
        if float(fmax_hz) > MAX_FREQUENCY_HZ:
            raise InputError(
                f"fmax_hz must be at most {MAX_FREQUENCY_HZ:.6g} Hz, got {float(fmax_hz):.6g}",
                parameter="fmax_hz",
            )
    loads = tuple(loads)
    df = _frequency_scale(p, loads) / _SCAN_PER_SPACING
    if fmax_hz is not None:
        limit = float(fmax_hz)
        if count is None:  # the scan runs to fmax_hz: the roots, elements x scanned frequencies
            check_size(
                limit / (df * _SCAN_PER_SPACING),
                MAX_NATURAL_FREQUENCIES,
                what=f"natural frequencies below {limit:.6g} Hz (an estimate)",
                parameter="fmax_hz",
                hint="ask for a lower highest frequency",
            )
            check_size(
                p.n_elements * (limit / df),
                MAX_SWEEP_CELLS,
                what=f"elements x frequencies to scan for natural frequencies up to "
                f"{limit:.6g} Hz ({p.n_elements} elements, steps of {df:.3g} Hz)",
                parameter="fmax_hz",
                hint="ask for a lower highest frequency",
            )
    else:  # modes are spaced about 1/(2τ); a wide margin for strongly non-uniform strings
        limit = min(_F_LIMIT_HZ, 64.0 * (count + 1) * df * _SCAN_PER_SPACING)

    def chi(f):
        return characteristic(p, f, motion=motion, top=top, bit=bit, loads=loads)

    def chi1(f):
        return float(chi(np.array([f]))[0])

    roots: list[float] = []
    f_lo = 0.25 * df
    chunk = max(64, min(_CHUNK, _CHUNK_BUDGET // max(p.n_elements, 1)))
    while f_lo < limit and (count is None or len(roots) < count):
        grid = f_lo + df * np.arange(chunk + 1)
        if grid[-1] > limit:
            grid = np.append(grid[grid < limit], limit)
        if grid.size < 2:
            break
        values = chi(grid)
        for a in range(grid.size - 1):
            va, vb = values[a], values[a + 1]
            if va == 0.0:
                if not roots or grid[a] > roots[-1] * (1 + 1e-12):
                    roots.append(float(grid[a]))
            elif va * vb < 0:
                roots.append(
                    float(
                        brentq(
                            chi1,
                            grid[a],
                            grid[a + 1],
                            xtol=1e-14,
                            rtol=4 * np.finfo(float).eps,
                            maxiter=200,
                        )
                    )
                )
            if count is not None and len(roots) >= count:
                break
        f_lo = float(grid[-1])
    out = np.asarray(roots, dtype=float)
    if count is not None:
        out = out[:count]
    if fmax_hz is not None:
        out = out[out <= fmax_hz]
    return out


def mode_shapes(
    params, frequencies_hz, *, motion: str, top, bit, loads: Sequence = ()
) -> np.ndarray:
    """Undamped mode shapes at given natural frequencies, shape (count, n+1).

    The shape is the undamped solution satisfying the top boundary condition, rebuilt from the
    downward sweep by bounded ratios; normalised so that max |u| = 1 with the largest entry
    positive. ``frequencies_hz`` should be natural frequencies (from
    :func:`natural_frequencies`); elsewhere the result is the top-constrained forced shape.

    Parameters
    ----------
    params : LineParameters or Grid
    frequencies_hz : array_like, shape (count,)
        Natural frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    top : Attachment
        Top attachment (damping dropped).
    bit : Attachment
        Not used: the shape is built from the top condition alone (at a natural frequency it
        satisfies the bit's as well); accepted for a signature like
        :func:`natural_frequencies`.
    loads : sequence of LumpedLoad
        Lumped masses and springs (their dampers are dropped).
    """
    chain = prepare_chain(
        params, frequencies_hz, motion=motion, top=top, bit=None, loads=loads, undamped=True
    )
    tu, _, nu = chain.down
    loglam = np.cumsum(np.log(nu), axis=0)  # λ_{i+1} = λ_i ν_{i+1}, λ_0 = 1 (g = 0 undamped)
    u = tu.real
    with np.errstate(divide="ignore"):
        logmag = loglam + np.log(np.abs(u))
    top_mag = np.max(logmag, axis=0)
    shape = np.sign(u) * np.exp(logmag - top_mag)
    idx = np.argmax(np.abs(shape), axis=0)
    sign = np.sign(shape[idx, np.arange(shape.shape[1])])
    return (shape * sign).T


def peak_frequencies(response_magnitude, frequency_hz) -> np.ndarray:
    """Frequencies of the local maxima of a damped response magnitude [Hz], ascending.

    Each interior local maximum is refined by the vertex of the parabola through it and its two
    neighbours in ``log |response|``.

    Parameters
    ----------
    response_magnitude : array_like, shape (nf,)
        The response, finite (complex values are taken in magnitude).
    frequency_hz : array_like, shape (nf,)
        Strictly increasing frequencies [Hz], > 0.

    Returns
    -------
    ndarray
        Empty with fewer than three frequencies.
    """
    f = check_frequency(frequency_hz)
    y = np.abs(np.asarray(response_magnitude))
    if y.shape != f.shape:
        raise InputError(
            f"response_magnitude has shape {y.shape}; expected {f.shape} (one value per frequency)",
            parameter="response_magnitude",
        )
    if not np.all(np.isfinite(y)):
        raise InputError("response_magnitude must be finite", parameter="response_magnitude")
    if np.any(np.diff(f) <= 0):
        raise InputError("frequency_hz must be strictly increasing", parameter="frequency_hz")
    if f.size < 3:
        return np.zeros(0)
    with np.errstate(divide="ignore"):
        ly = np.log(y)
    k = np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:])) + 1
    out = []
    for i in k:
        x0, x1, x2 = f[i - 1], f[i], f[i + 1]
        y0, y1, y2 = ly[i - 1], ly[i], ly[i + 1]
        if not np.all(np.isfinite([y0, y1, y2])):
            out.append(x1)
            continue
        den = (x0 - x1) * (x0 - x2) * (x1 - x2)
        a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        b = (x2**2 * (y0 - y1) + x1**2 * (y2 - y0) + x0**2 * (y1 - y2)) / den
        out.append(float(np.clip(-b / (2 * a), x0, x2)) if a < 0 else x1)
    return np.asarray(out, dtype=float)
