"""The assumption lines every AOT summary states: criterion, force model, amplitude rule."""

from __future__ import annotations

import numpy as np

from drillwave.units import display_units, from_si


def assumption_lines(
    *,
    units: str,
    criterion: str,
    reference_length_m: float,
    force_model: str,
    amplitude: str,
    amplitude_floor_m: float,
    fixed_amplitude_m: float | None,
    iterations,
    residual,
    tolerance: float,
) -> list[str]:
    """Lines saying how an AOT result was computed (Shor 2016 eq. 4.5, 4.6, 4.11).

    Parameters
    ----------
    units : {'si', 'oilfield'}
        Unit system of the lengths shown.
    criterion : {'stand', 'element'}
        The static-friction criterion.
    reference_length_m : float
        Its reference length [m] (``stand``).
    force_model : {'pair', 'external'}
        How the tool's force acts.
    amplitude : {'self_consistent', 'fixed'}
        The amplitude rule of the Coulomb equivalent.
    amplitude_floor_m : float
        Floor of the self-consistent amplitude [m].
    fixed_amplitude_m : float or None
        The assumed amplitude of the ``fixed`` rule [m]; None when the case has no Coulomb
        damping.
    iterations : array_like of int
        Solves per column (position or frequency).
    residual : array_like of float
        Final relative residual per column [-].
    tolerance : float
        The residual the iteration aims at [-].

    Returns
    -------
    list of str
        Indented lines.
    """
    shown = display_units(units)
    length = shown["length"]
    small = "mm" if units == "si" else "in"
    if criterion == "stand":
        limit = (
            f"static friction over {from_si(reference_length_m, 'length', length):.0f} "
            f"{length} of string (μs N′ L_ref)"
        )
    else:
        limit = "static friction of each element (eq. 4.11 as printed, mesh-dependent)"
    force = (
        "pair: equal and opposite forces on both ends of the shock sub"
        if force_model == "pair"
        else "external point force at the tool's lower end (eq. 4.6)"
    )
    its = np.asarray(iterations, dtype=int).ravel()
    res = np.asarray(residual, dtype=float).ravel()
    if fixed_amplitude_m is None:
        rule = "none (the case has no Coulomb damping)"
    elif amplitude == "fixed":
        rule = (
            f"fixed at {from_si(fixed_amplitude_m, 'length', small):.3g} {small} "
            "(damping.axial_amplitude)"
        )
    else:
        done = bool(np.all(res <= tolerance))
        count = f"{its.min()}" if its.min() == its.max() else f"{its.min()}-{its.max()}"
        floor_um = amplitude_floor_m * 1e6
        rule = (
            f"self-consistent ({count} solves, "
            + ("converged" if done else "NOT converged")
            + f": max |X − |U||/X = {float(res.max()):.2g}, aim {tolerance:g}; "
            f"floor {floor_um:g} µm where the string sticks)"
        )
    return [
        f"  criterion: {limit}",
        f"  AOT force: {force}",
        f"  Coulomb amplitude: {rule}",
    ]


def not_converged_warning(residual) -> str:
    """The warning of a self-consistent amplitude that did not converge, or ``""``.

    Parameters
    ----------
    residual : array_like or None
        Final relative residual per column (position or frequency) [-].

    Returns
    -------
    str
    """
    from drillwave.analysis.coulomb import AOT_TOLERANCE

    if residual is None:
        return ""
    res = np.asarray(residual, dtype=float).ravel()
    bad = int(np.sum(res > AOT_TOLERANCE))
    if bad == 0:
        return ""
    return (
        f"the self-consistent Coulomb amplitude did not converge at {bad} of {res.size} "
        f"positions or frequencies (largest residual {float(res.max()):.2g}, aim "
        f"{AOT_TOLERANCE:g}): their damping follows an amplitude up to that share off the "
        "computed one"
    )
