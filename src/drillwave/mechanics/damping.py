"""Damping along the drillstring: what the frequency engine adds as viscous damping per length.

Shor (2016) §3.4 and §4.4.2 name four sources of damping: material hysteresis, friction with
the borehole wall, viscous shear in the drilling fluid and radiation into the formation (the
last is neglected, Lee 1991). In the frequency domain every source except hysteresis becomes a
*distributed viscous damping per unit length* ``C`` that enters the damped wave equation as
``∂F/∂z = ρA ü + C u̇`` (Shor 2016 eq. 3.16, with the sign of a force that opposes motion) and
the propagation constant as ``γ² = (iω/E)(iωρ + C/A)`` (Shor 2016 eq. 4.2). Its unit is
[N·s/m²] axially and [N·m·s/m] torsionally. Hysteresis is carried by the complex modulus
``E(1 + iη)`` of the grid and is not part of :func:`damping_per_length`.

Sources implemented here (derivations in ``docs/models/damping.md``):

- constant damping per unit length (ViBounce, Shor 2016 §4.6.2, Fig. 4.7):
  :func:`constant_damping_per_length`;
- viscous shear in the mud, Lee (1991) as printed in Shor (2016) eq. 3.122–3.123, and its
  torsional counterpart: :func:`mud_damping_per_length`, :func:`mud_added_mass_per_length`;
- Coulomb wall friction as an energy-equivalent viscous damper, Shor (2016) eq. 3.120 / 4.5:
  :func:`coulomb_equivalent_axial`, :func:`coulomb_equivalent_torsional`;
- the viscous equivalent of hysteresis, for reporting and time-domain models:
  :func:`structural_damping_coefficient`, :func:`hysteretic_equivalent_damping_per_length`.

The inner functions are pure and vectorised: element properties have shape ``(n,)``, angular
frequency ``omega`` [rad/s] has shape ``(nf,)``, results have shape ``(n, nf)`` (frequency on the
last axis). :func:`damping_per_length` is the validating wrapper that takes a
:class:`~drillwave.string.grid.Grid` and a :class:`DampingModel`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.results import Result
from drillwave.string.grid import Grid

MOTIONS = ("axial", "torsional")
"""The two kinds of motion."""

SHOR_AXIAL_AMPLITUDE_M = 0.0127
"""Axial displacement amplitude for Coulomb damping [m]: 0.5 in, the value Shor (2016) §4.9.1
found to match the attenuation measured between two downhole recorders."""

AMPLITUDE_FROM_SLIDING = "from_sliding"
"""The torsional Coulomb amplitude tied to the axial one: the twist ``Θ = X / r`` that slides
each element's wall contact (radius ``r``) as far as the axial amplitude ``X``
(:func:`twist_amplitude_from_sliding`)."""

_UNIT_SUFFIX = {"axial": "n_s_per_m2", "torsional": "nm_s_per_m"}
_UNIT_LABEL = {"axial": "N·s/m²", "torsional": "N·m·s/m"}


# ------------------------------------------------------------------------------------------
# Pure array functions
# ------------------------------------------------------------------------------------------


def _column(values) -> np.ndarray:
    """Element values as a column ``(n, 1)`` (a scalar becomes ``(1, 1)``)."""
    return np.atleast_1d(np.asarray(values, dtype=float))[:, np.newaxis]


def _per_element(values) -> np.ndarray:
    """A scalar or ``(n, nf)`` array as is; a 1-D array ``(n,)`` as a column ``(n, 1)``."""
    array = np.asarray(values, dtype=float)
    return array[:, np.newaxis] if array.ndim == 1 else array


def _row(omega) -> np.ndarray:
    """Angular frequencies as a row ``(1, nf)``."""
    return np.atleast_1d(np.asarray(omega, dtype=float))[np.newaxis, :]


def structural_damping_coefficient(stiffness, loss_factor, omega) -> np.ndarray:
    """Viscous coefficient with the same energy loss per cycle as a hysteretic stiffness.

    A stiffness ``k(1 + iη)`` (Shor 2016 eq. 3.105 in the ``exp(+iωt)`` convention) cycled at
    amplitude ``X`` dissipates ``W = π η k X²`` per cycle; a viscous damper ``c`` dissipates
    ``W = π c ω X²`` (Shor 2016 eq. 3.109). They agree at frequency ω when

        c = η k / ω.

    The coefficient acts on the same deformation as the stiffness, so its meaning follows the
    stiffness given: a spring ``k`` [N/m] gives a dashpot in parallel [N·s/m]; an axial
    rigidity ``EA`` [N] gives the Kelvin–Voigt strain-rate coefficient [N·s] (force
    ``EA ε + c ε̇``); a modulus ``E`` [Pa] gives a viscosity [Pa·s]. It is *not* a damping per
    unit length to ground and must not be added to :func:`damping_per_length` (see
    :func:`hysteretic_equivalent_damping_per_length` for that). The frequency engine uses the
    complex modulus directly; this is for reporting and for time-domain models.

    Parameters
    ----------
    stiffness : array_like, shape (n,)
        Spring stiffness [N/m or N·m/rad], rigidity ``EA`` [N] / ``GJ`` [N·m²] or modulus [Pa].
    loss_factor : array_like, shape (n,) or scalar
        Hysteretic loss factor η [-].
    omega : array_like, shape (nf,)
        Angular frequency [rad/s], > 0.

    Returns
    -------
    ndarray, shape (n, nf)
        ``η k / ω`` in the stiffness unit times [s].
    """
    return _column(stiffness) * _column(loss_factor) / _row(omega)


def hysteretic_equivalent_damping_per_length(inertia_per_length, loss_factor, omega) -> np.ndarray:
    """Damping per unit length to ground that attenuates waves as a loss factor η does.

    With the complex modulus the propagation constant is ``γ² = −ω²ρ / (E(1 + iη))``; with a
    viscous damping per length ``C`` it is ``γ² = −ω²ρ/E + iωC/(EA)`` (Shor 2016 eq. 4.2). The
    two agree to first order in η (relative difference ``η²/(1 + η²)``) when

        C = η ω ρA,

    which is also the modal statement of Shor (2016) §3.4.1 that η is twice the viscous damping
    ratio: ``ζ = C / (2 ω ρA) = η / 2``.

    Parameters
    ----------
    inertia_per_length : array_like, shape (n,)
        ``ρA`` [kg/m] (axial) or ``ρJ_p`` [kg·m²/m] (torsional).
    loss_factor : array_like, shape (n,) or scalar
        Loss factor η [-].
    omega : array_like, shape (nf,)
        Angular frequency [rad/s].

    Returns
    -------
    ndarray, shape (n, nf)
        ``C`` [N·s/m²] (axial) or [N·m·s/m] (torsional).
    """
    return _column(inertia_per_length) * _column(loss_factor) * _row(omega)


def constant_damping_per_length(
    level_per_length, n_elements: int, n_frequencies: int
) -> np.ndarray:
    """Uniform viscous damping per unit length along the string (ViBounce, Shor 2016 §4.6.2).

    ViBounce and the base implementation of Shor (2016) use "constant damping along the
    drillstring" (§4.6.2, Fig. 4.7, three values). The only damping coefficient of that
    model is the ``C`` of the damped wave equation (Shor 2016 eq. 3.16) and of the beam transfer
    matrix ``γ² = (iω/E)(iωρ + C/A)`` (eq. 4.2), a force per unit velocity per unit length;
    "constant" means the same ``C`` for every element, independent of frequency and of the
    element's size. (The dissertation does not print the three values, nor the value of §4.4.2
    from Dareing and Livesay 1968.)

    Parameters
    ----------
    level_per_length : float or array_like, shape (n,)
        ``C`` [N·s/m²] (axial) or [N·m·s/m] (torsional), ≥ 0.
    n_elements, n_frequencies : int
        Output shape.

    Returns
    -------
    ndarray, shape (n_elements, n_frequencies)
        The level broadcast to every element and frequency.
    """
    level = np.asarray(level_per_length, dtype=float)
    if level.ndim == 1:
        level = level[:, np.newaxis]
    return np.broadcast_to(level, (n_elements, n_frequencies)).copy()


def _mud_wall_factor(od_m, id_m, motion: str) -> np.ndarray:
    """Σ over wetted surfaces of 2π r (axial) or 2π r³ (torsional) [m or m³], shape (n, 1)."""
    r_o = 0.5 * _column(od_m)
    r_i = 0.5 * _column(id_m)
    if motion == "axial":
        return 2.0 * np.pi * (r_o + r_i)
    if motion == "torsional":
        return 2.0 * np.pi * (r_o**3 + r_i**3)
    raise ValueError(f"motion must be one of {MOTIONS}, got {motion!r}")


def mud_damping_per_length(
    od_m, id_m, mud_viscosity_pa_s, mud_density_kg_m3, omega, motion: str
) -> np.ndarray:
    """Viscous damping of the mud on the pipe's outer and inner wall (Lee 1991).

    Axial, Shor (2016) eq. 3.123 (Lee 1991)::

        c_m = 2π (r_o + r_i) √(ρ_m μ ω / 2)                         [N·s/m²]

    This is the in-phase part of the wall shear stress of Stokes' oscillating boundary layer,
    ``τ = (1 + i) √(ρ_m μ ω / 2) v``, times the wetted perimeter (outside and bore). The
    torsional counterpart follows from the same layer with the wall velocity ``r θ̇`` and the
    moment arm ``r``::

        c_t = 2π (r_o³ + r_i³) √(ρ_m μ ω / 2)                       [N·m·s/m]

    Both are the thin-layer limit, valid when the layer thickness ``δ = √(2μ/(ρ_m ω))`` is much
    smaller than the radii and than the annular gap (the hole diameter does not enter); the
    curvature corrections are ``±δ/(2r)`` (axial) and ``±3δ/(2r)`` (torsional), outer surface
    ``+``, bore ``−`` (see ``docs/models/damping.md``). The ω of eq. 3.123 is the vibration
    frequency. Set ``id_m`` to 0 for an element with no fluid in its bore.

    Parameters
    ----------
    od_m, id_m : array_like, shape (n,)
        Outer and inner diameter of the wetted surfaces [m].
    mud_viscosity_pa_s : float
        Newtonian (plastic) viscosity μ [Pa·s].
    mud_density_kg_m3 : float
        Mud density ρ_m [kg/m³].
    omega : array_like, shape (nf,)
        Angular frequency [rad/s], ≥ 0.
    motion : {'axial', 'torsional'}

    Returns
    -------
    ndarray, shape (n, nf)
        Damping per unit length [N·s/m²] (axial) or [N·m·s/m] (torsional).
    """
    root = np.sqrt(mud_density_kg_m3 * mud_viscosity_pa_s * _row(omega) / 2.0)
    return _mud_wall_factor(od_m, id_m, motion) * root


def mud_added_mass_per_length(
    od_m, id_m, mud_viscosity_pa_s, mud_density_kg_m3, omega, motion: str
) -> np.ndarray:
    """Entrained mud mass (inertia) per length of the boundary layer (Lee 1991).

    Axial, Shor (2016) eq. 3.122: ``m' = 2π (r_o + r_i) √(ρ_m μ / (2ω))`` [kg/m]; torsional
    ``2π (r_o³ + r_i³) √(ρ_m μ / (2ω))`` [kg·m²/m]. It is the quadrature part of the same wall
    stress, so ``c_m = ω m'``. Together they load the pipe with ``(c_m + iω m') v`` per length;
    :func:`damping_per_length` returns only the dissipative ``c_m``; the added mass (about
    3.5 % of the steel's for 5 in drill pipe in 20 cP mud at 1 Hz, growing as 1/√ω) is for the
    caller to add to the inertia if wanted.

    Parameters
    ----------
    od_m, id_m, mud_viscosity_pa_s, mud_density_kg_m3, motion
        As :func:`mud_damping_per_length`.
    omega : array_like, shape (nf,)
        Angular frequency [rad/s], > 0.

    Returns
    -------
    ndarray, shape (n, nf)
        Added mass [kg/m] (axial) or added rotary inertia [kg·m²/m] (torsional).
    """
    root = np.sqrt(mud_density_kg_m3 * mud_viscosity_pa_s / (2.0 * _row(omega)))
    return _mud_wall_factor(od_m, id_m, motion) * root


def coulomb_reversal_factor(steady_speed, velocity_amplitude) -> np.ndarray:
    """Fraction of the Coulomb energy per cycle that is dissipated with a steady sliding speed.

    Friction ``F_c sign(v₀ + V cos ωt)`` against the oscillation ``X sin ωt`` (``V = ωX``)
    dissipates ``4 F_c X √(1 − (v₀/V)²)`` per cycle when ``|v₀| < V`` and nothing when
    ``|v₀| ≥ V`` (the sliding direction never reverses; the friction is then a constant load).
    This returns ``√(1 − (v₀/V)²)`` for ``|v₀| < V``, else 0; it is 1 at ``v₀ = 0``.

    Parameters
    ----------
    steady_speed : array_like
        Steady sliding speed v₀ [m/s] or rotary speed [rad/s] (sign irrelevant).
    velocity_amplitude : array_like
        Oscillation velocity amplitude ``V = ω X`` in the same unit, > 0.

    Returns
    -------
    ndarray
        The factor in [0, 1], broadcast shape of the inputs.
    """
    ratio = np.abs(np.asarray(steady_speed, dtype=float)) / np.asarray(
        velocity_amplitude, dtype=float
    )
    return np.sqrt(np.clip(1.0 - ratio**2, 0.0, 1.0))


_SERIES_FROM = 20.0
"""Cross-sliding ratio above which :func:`coulomb_cross_sliding_factor` uses its series."""


def coulomb_cross_sliding_factor(cross_speed, velocity_amplitude) -> np.ndarray:
    """Share of the reversing Coulomb damping left when the contact also slides steadily
    across the oscillation (an axial oscillation of a rotating pipe).

    The friction force ``μN`` points against the resultant sliding velocity
    ``(V cos ωt, V_c)``: the oscillation speed ``V = ωX`` along the oscillation and a steady
    ``V_c`` across it (the pipe's surface speed ``r Ω`` for an axial oscillation of a rotating
    string). Its component along the oscillation, ``μN V cos ωt / √(V² cos² ωt + V_c²)``, does
    the work ``4 μN X I(k)`` per cycle, ``k = V_c / V``, with

        I(k) = ∫₀^{π/2} cos²s / √(cos²s + k²) ds
             = √(1 + k²) E(m) − k² K(m) / √(1 + k²),   m = 1 / (1 + k²)

    (complete elliptic integrals of the parameter ``m``; docs/models/damping.md). ``I(0) = 1``:
    no cross sliding, the reversing regime of Shor (2016) eq. 4.5; for ``k ≫ 1``
    ``I ≈ π / (4k) (1 − 3/(8k²) + 15/(64k⁴))``, so the equivalent damping tends to the
    linearised ``μN / V_c``: a rotating string damps axial waves by ``μ N′ / (r Ω)`` per length.

    Parameters
    ----------
    cross_speed : array_like
        Steady sliding speed across the oscillation ``V_c`` [m/s] (sign irrelevant).
    velocity_amplitude : array_like
        Oscillation velocity amplitude ``V = ω X`` [m/s], > 0.

    Returns
    -------
    ndarray
        ``I(k)`` in (0, 1], the broadcast shape of the inputs.
    """
    from scipy.special import ellipe, ellipkm1

    k = np.abs(np.asarray(cross_speed, dtype=float)) / np.abs(
        np.asarray(velocity_amplitude, dtype=float)
    )
    small = np.minimum(k, _SERIES_FROM)
    m = 1.0 / (1.0 + small**2)
    # K(m) through ellipkm1(1 − m): finite as k → 0, where m rounds to 1 and K(1) is infinite
    # (k² K → 0 there, so I → E(1) = 1).
    squared = small**2
    with np.errstate(invalid="ignore", divide="ignore"):
        tail = np.where(squared > 0, squared * ellipkm1(squared / (1.0 + squared)), 0.0)
    closed = np.sqrt(1.0 + squared) * ellipe(m) - tail / np.sqrt(1.0 + squared)
    big = np.maximum(k, _SERIES_FROM)
    series = np.pi / (4.0 * big) * (1.0 - 3.0 / (8.0 * big**2) + 15.0 / (64.0 * big**4))
    return np.where(k < _SERIES_FROM, closed, series)


def twist_amplitude_from_sliding(displacement_amplitude_m, contact_radius_m) -> np.ndarray:
    """Twist amplitude that slides a wall contact as far as an axial amplitude [rad].

    ``Θ = X / r``: the contact point at radius ``r`` moves ``r Θ = X`` along the wall. Shor
    (2016) gives a sliding amplitude only for axial motion (X = 0.5 in, tuned against measured
    attenuation in §4.9.1) and none for torsion; with this Θ the torsional Coulomb equivalent
    is the axial one seen at the contact, ``c_t = r² C`` (:func:`coulomb_equivalent_torsional`
    with ``Θ = X/r`` against :func:`coulomb_equivalent_axial` with ``X``): the wall takes the
    same energy per cycle from a contact sliding ``X`` either way, and the ``from_operation``
    regime compares the same two speeds in both motions (the oscillation's ``ωX`` with the
    rotation's ``rΩ``). It is the default of ``damping.torsional_amplitude``.

    Parameters
    ----------
    displacement_amplitude_m : float or array_like, shape (n,) or (n, nf)
        Axial (wall sliding) amplitude X [m], > 0.
    contact_radius_m : array_like, shape (n,)
        Radius of each element's wall contact [m] (half the contact OD), > 0.

    Returns
    -------
    ndarray, shape (n, 1) or (n, nf)
        Θ [rad].
    """
    radius = _column(contact_radius_m)
    if np.any(~np.isfinite(radius)) or np.any(radius <= 0.0):
        raise InputError("contact radii must be finite and > 0 [m]", parameter="contact_radius_m")
    return _per_element(displacement_amplitude_m) / radius


def coulomb_equivalent_axial(
    normal_force_per_length_n_per_m,
    friction,
    omega,
    displacement_amplitude_m,
    steady_speed_m_s=0.0,
    cross_speed_m_s=0.0,
) -> np.ndarray:
    """Energy-equivalent viscous damping per length of axial Coulomb wall friction.

    Shor (2016) eq. 4.5 (= eq. 3.120), per unit length: friction ``μ N`` per length reverses
    with the velocity of the oscillation ``u = X sin ωt`` and dissipates ``4 μ N X`` per cycle
    and per length; a viscous damper dissipates ``π C ω X²`` (eq. 3.117), so::

        C = 4 μ N / (π ω X)                                          [N·s/m²]

    This is the regime of Shor (2016) §3.4 ("valid if the velocity profile crosses zero in a
    cycle"): no steady axial sliding. With a steady axial speed ``v₀`` (tripping) the result
    is multiplied by :func:`coulomb_reversal_factor` ``√(1 − (v₀/ωX)²)`` (0 when the pipe never
    reverses). Rotation of the pipe, which turns the friction vector away from the axis, is not
    accounted for here.

    Parameters
    ----------
    normal_force_per_length_n_per_m : array_like, shape (n,)
        Wall contact force per unit length N [N/m] (element normal force / element length).
    friction : array_like, shape (n,) or scalar
        Coulomb (sliding) friction coefficient μ [-].
    omega : array_like, shape (nf,)
        Angular frequency [rad/s], > 0.
    displacement_amplitude_m : float or array_like, shape (n,) or (n, nf)
        Assumed axial displacement amplitude X [m], > 0 (Shor 2016 §4.4.2, tuned in §4.9.1);
        a 1-D array is one value per element.
    steady_speed_m_s : float or array_like, shape (n,) or (n, nf), optional
        Steady axial sliding speed v₀ [m/s]; 0 (default) is the dissertation's regime.
    cross_speed_m_s : float or array_like, shape (n,) or (n, nf), optional
        Steady sliding speed across the axis at the contact, ``r Ω`` of a rotating string
        [m/s]; the damping is multiplied by :func:`coulomb_cross_sliding_factor`. 0 (default):
        none. Not combined with ``steady_speed_m_s`` (one steady sliding at a time).

    Returns
    -------
    ndarray, shape (n, nf)
        C [N·s/m²].
    """
    w = _row(omega)
    force = _column(normal_force_per_length_n_per_m) * _column(friction)
    amplitude = _per_element(displacement_amplitude_m)
    damping = 4.0 * force / (np.pi * w * amplitude)
    steady = np.any(np.asarray(steady_speed_m_s) != 0.0)
    cross = np.any(np.asarray(cross_speed_m_s) != 0.0)
    if steady and cross:
        raise InputError(
            "give a steady axial speed or a cross-sliding speed, not both: the friction of a "
            "pipe sliding both ways at once is not this product of factors",
            parameter="cross_speed_m_s",
        )
    if steady:
        damping = damping * coulomb_reversal_factor(_per_element(steady_speed_m_s), w * amplitude)
    if cross:
        damping = damping * coulomb_cross_sliding_factor(
            _per_element(cross_speed_m_s), w * amplitude
        )
    return damping


def coulomb_equivalent_torsional(
    normal_force_per_length_n_per_m,
    friction,
    contact_radius_m,
    omega,
    angle_amplitude_rad,
    steady_speed_rad_s=0.0,
) -> np.ndarray:
    """Energy-equivalent viscous damping per length of torsional Coulomb wall friction.

    The torsional counterpart of Shor (2016) eq. 4.5. The wall contact force N per length at
    the contact radius r gives a friction torque ``μ N r`` per length (Johancsik et al. 1984,
    Shor 2016 eq. 3.126 with the pipe radius). In the regime where the rotation reverses with
    the oscillation ``θ = Θ sin ωt`` (no steady rotation: a string that is not rotated, e.g.
    sliding or off-bottom torsional oscillation around rest), this torque dissipates
    ``4 μ N r Θ`` per cycle and per length; equating to ``π c ω Θ²``::

        c_t = 4 μ N r / (π ω Θ)                                      [N·m·s/m]

    With a steady rotation Ω the sliding direction reverses only if ``ωΘ > |Ω|``; the result
    is multiplied by :func:`coulomb_reversal_factor` ``√(1 − (Ω/ωΘ)²)``, which is 0 when the
    string rotates faster than the oscillation's peak speed: a kinetic Coulomb friction with a
    constant coefficient is then a constant torque and takes no energy from the oscillation
    (any damping then comes from the velocity dependence of μ, e.g. Stribeck, not modelled).

    Parameters
    ----------
    normal_force_per_length_n_per_m : array_like, shape (n,)
        Wall contact force per unit length N [N/m].
    friction : array_like, shape (n,) or scalar
        Friction coefficient μ [-].
    contact_radius_m : array_like, shape (n,) or scalar
        Radius at which the pipe touches the wall [m] (half the contact OD).
    omega : array_like, shape (nf,)
        Angular frequency [rad/s], > 0.
    angle_amplitude_rad : float or array_like, shape (n,) or (n, nf)
        Assumed twist amplitude Θ [rad], > 0; a 1-D array is one value per element.
    steady_speed_rad_s : float or array_like, shape (n,) or (n, nf), optional
        Steady rotary speed Ω [rad/s]; 0 (default) is the reversing regime.

    Returns
    -------
    ndarray, shape (n, nf)
        c_t [N·m·s/m].
    """
    w = _row(omega)
    torque = (
        _column(normal_force_per_length_n_per_m) * _column(friction) * _column(contact_radius_m)
    )
    amplitude = _per_element(angle_amplitude_rad)
    damping = 4.0 * torque / (np.pi * w * amplitude)
    if np.any(np.asarray(steady_speed_rad_s) != 0.0):
        damping = damping * coulomb_reversal_factor(_per_element(steady_speed_rad_s), w * amplitude)
    return damping


# ------------------------------------------------------------------------------------------
# What a case asks for, and the validating wrapper
# ------------------------------------------------------------------------------------------


def _check_number(value, where: str, *, positive: bool = False, allow_none: bool = False):
    if value is None:
        if allow_none:
            return
        raise InputError("a value is required", where=where)
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise InputError(f"{value!r} is not a number", where=where)
    if not math.isfinite(float(value)):
        raise InputError(f"{value!r} is not finite", where=where)
    if positive and value <= 0.0:
        raise InputError(f"{value!r} must be > 0", where=where)
    if not positive and value < 0.0:
        raise InputError(f"{value!r} must be ≥ 0", where=where)


@dataclass(frozen=True)
class DampingModel:
    """The damping a case asks for; every part is optional and the parts add up.

    The grid's loss factor η (complex modulus) is separate: the frequency engine applies it.
    Field validation happens on construction (``InputError`` with ``where="damping.<field>"``).

    Attributes
    ----------
    constant_per_length_axial : float
        Uniform axial viscous damping per unit length C [N·s/m²] (ViBounce constant damping,
        Shor 2016 §4.6.2); ≥ 0.
    constant_per_length_torsional : float
        Uniform torsional viscous damping per unit length [N·m·s/m]; ≥ 0.
    mud_viscosity_pa_s : float or None
        Mud viscosity μ [Pa·s] for the mud damping of Lee (1991); None: no mud damping.
    mud_density_kg_m3 : float or None
        Mud density [kg/m³]; required with ``mud_viscosity_pa_s``.
    coulomb : bool
        Add the energy-equivalent Coulomb wall-friction damping (Shor 2016 eq. 4.5); needs the
        per-element normal force and friction in :func:`damping_per_length`.
    displacement_amplitude_m : float
        Assumed axial displacement amplitude X [m] for axial Coulomb damping, > 0; default
        0.5 in (Shor 2016 §4.9.1).
    angle_amplitude_rad : float or None
        Assumed twist amplitude Θ [rad] for torsional Coulomb damping, > 0 (the dissertation
        gives no value); None with ``angle_amplitude_from_sliding`` for ``Θ = X / r``.
    angle_amplitude_from_sliding : bool
        Torsional Coulomb damping at the twist that slides each element's contact as far as
        the axial amplitude X (:func:`twist_amplitude_from_sliding`) instead of
        ``angle_amplitude_rad``; default False. One of the two is required for torsional
        Coulomb damping.
    steady_speed_axial_m_s : float
        Steady axial sliding speed [m/s] for the Coulomb reversal factor; 0: none.
    steady_speed_torsional_rad_s : float
        Steady rotary speed [rad/s] for the Coulomb reversal factor; 0: the string is not
        rotated (the reversing regime). Pass the operating rotary speed to see that steady
        rotation faster than the oscillation removes Coulomb damping.
    rotation_speed_rad_s : float
        Rotary speed of the string [rad/s] seen by *axial* Coulomb damping: the contact slides
        across the axis at ``r Ω`` (``r`` half the contact OD), and the axial equivalent is
        multiplied by :func:`coulomb_cross_sliding_factor`; 0: not rotating.
    """

    constant_per_length_axial: float = 0.0
    constant_per_length_torsional: float = 0.0
    mud_viscosity_pa_s: float | None = None
    mud_density_kg_m3: float | None = None
    coulomb: bool = False
    displacement_amplitude_m: float = SHOR_AXIAL_AMPLITUDE_M
    angle_amplitude_rad: float | None = None
    angle_amplitude_from_sliding: bool = False
    steady_speed_axial_m_s: float = 0.0
    steady_speed_torsional_rad_s: float = 0.0
    rotation_speed_rad_s: float = 0.0

    def __post_init__(self):
        _check_number(self.constant_per_length_axial, "damping.constant_per_length_axial")
        _check_number(self.constant_per_length_torsional, "damping.constant_per_length_torsional")
        _check_number(self.mud_viscosity_pa_s, "damping.mud_viscosity_pa_s", allow_none=True)
        _check_number(self.mud_density_kg_m3, "damping.mud_density_kg_m3", allow_none=True)
        if (self.mud_viscosity_pa_s is None) != (self.mud_density_kg_m3 is None):
            raise InputError(
                "mud damping needs both mud_viscosity_pa_s and mud_density_kg_m3 (or neither)",
                where="damping.mud_density_kg_m3"
                if self.mud_density_kg_m3 is None
                else "damping.mud_viscosity_pa_s",
            )
        if not isinstance(self.coulomb, bool | np.bool_):
            raise InputError(f"{self.coulomb!r} must be true or false", where="damping.coulomb")
        _check_number(
            self.displacement_amplitude_m, "damping.displacement_amplitude_m", positive=True
        )
        _check_number(
            self.angle_amplitude_rad, "damping.angle_amplitude_rad", positive=True, allow_none=True
        )
        if not isinstance(self.angle_amplitude_from_sliding, bool | np.bool_):
            raise InputError(
                f"{self.angle_amplitude_from_sliding!r} must be true or false",
                where="damping.angle_amplitude_from_sliding",
            )
        if self.angle_amplitude_from_sliding and self.angle_amplitude_rad is not None:
            raise InputError(
                "give a twist amplitude or take it from the sliding amplitude, not both",
                where="damping.angle_amplitude_rad",
            )
        for name in (
            "steady_speed_axial_m_s",
            "steady_speed_torsional_rad_s",
            "rotation_speed_rad_s",
        ):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(
                value, int | float | np.floating | np.integer
            ):
                raise InputError(f"{value!r} is not a number", where=f"damping.{name}")
            if not math.isfinite(float(value)):
                raise InputError(f"{value!r} is not finite", where=f"damping.{name}")

    def to_json(self) -> dict:
        """The model as plain JSON values (SI, unit-suffixed keys)."""
        return {
            "constant_per_length_axial_n_s_per_m2": float(self.constant_per_length_axial),
            "constant_per_length_torsional_nm_s_per_m": float(self.constant_per_length_torsional),
            "mud_viscosity_pa_s": self.mud_viscosity_pa_s,
            "mud_density_kg_m3": self.mud_density_kg_m3,
            "coulomb": bool(self.coulomb),
            "displacement_amplitude_m": float(self.displacement_amplitude_m),
            "angle_amplitude_rad": self.angle_amplitude_rad,
            "angle_amplitude_from_sliding": bool(self.angle_amplitude_from_sliding),
            "steady_speed_axial_m_s": float(self.steady_speed_axial_m_s),
            "steady_speed_torsional_rad_s": float(self.steady_speed_torsional_rad_s),
            "rotation_speed_rad_s": float(self.rotation_speed_rad_s),
        }


@dataclass(frozen=True, eq=False)
class DampingBreakdown(Result):
    """Damping per unit length along the string, by source.

    Attributes
    ----------
    motion : str
        ``axial`` or ``torsional``.
    frequency_hz : ndarray, shape (nf,)
    element_md_m : ndarray, shape (n,)
        MD of each element's midpoint [m].
    constant, mud, coulomb : ndarray, shape (n, nf)
        The parts [N·s/m²] (axial) or [N·m·s/m] (torsional); zeros where not requested.
    total : ndarray, shape (n, nf)
        Their sum: what the frequency engine takes as ``damping_per_length``.
    """

    motion: str
    frequency_hz: np.ndarray
    element_md_m: np.ndarray
    constant: np.ndarray
    mud: np.ndarray
    coulomb: np.ndarray
    total: np.ndarray

    def to_json(self) -> dict:
        """Plain lists, SI, unit-suffixed keys (``total_n_s_per_m2`` / ``total_nm_s_per_m``)."""
        suffix = _UNIT_SUFFIX[self.motion]
        out = {
            "motion": self.motion,
            "frequency_hz": self.frequency_hz.tolist(),
            "md_m": self.element_md_m.tolist(),
        }
        for name in ("constant", "mud", "coulomb", "total"):
            out[f"{name}_{suffix}"] = getattr(self, name).tolist()
        return out

    def to_dataframe(self):
        """One row per (element, frequency): ``md_m, frequency_hz`` and the parts, named as in
        :meth:`to_json` (``constant_n_s_per_m2`` ... ``total_n_s_per_m2``).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        suffix = _UNIT_SUFFIX[self.motion]
        return long_frame(
            {"md_m": self.element_md_m, "frequency_hz": self.frequency_hz},
            {
                f"{name}_{suffix}": getattr(self, name)
                for name in ("constant", "mud", "coulomb", "total")
            },
            {"motion": self.motion},
        )

    def summary(self, units: str | None = None) -> str:
        """The parts present and the range of the total damping per length.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system (damping per length is shown in SI either way); None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading

        self.display_units(units)
        parts = [n for n in ("constant", "mud", "coulomb") if np.any(getattr(self, n))]
        total = np.asarray(self.total)
        return heading(
            self,
            f"{self.motion} damping per length, {self.element_md_m.size} elements × "
            f"{self.frequency_hz.size} frequencies; parts {', '.join(parts) or 'none'}; total "
            f"{total.min():.4g} to {total.max():.4g} {_UNIT_LABEL[self.motion]}",
        )

    def plot(self, ax=None, units: str | None = None, frequency_index: int = 0):
        """Damping per length against MD at one frequency, by source
        (:func:`drillwave.plot.damping.plot_damping`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the MD axis (m or ft; damping is shown in SI); None for the case's
            (:attr:`case_units`).
        frequency_index : int
            Which frequency of :attr:`frequency_hz` to show; default the first.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.damping import plot_damping

        units = self.display_units(units)
        return plot_damping(self, ax=ax, units=units, frequency_index=frequency_index)


def _element_array(values, n: int, where: str, *, allow_scalar: bool) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim == 0 and allow_scalar:
        array = np.full(n, float(array))
    if array.shape != (n,):
        raise InputError(
            f"must have one value per element ({n}), got shape {array.shape}", where=where
        )
    if not np.all(np.isfinite(array)):
        raise InputError("values must be finite", where=where)
    if np.any(array < 0.0):
        raise InputError(f"values must be ≥ 0 (minimum {array.min():g})", where=where)
    return array


def damping_breakdown(
    grid: Grid,
    motion: str,
    frequency_hz,
    model: DampingModel,
    *,
    normal_force_n=None,
    friction=None,
    displacement_amplitude_m=None,
    rotation_speed_rad_s=None,
) -> DampingBreakdown:
    """Damping per unit length of every element at every frequency, by source.

    Parameters
    ----------
    grid : Grid
        The discretised string (``od_m``, ``id_m``, ``contact_od_m``, ``length_m`` are used).
    motion : {'axial', 'torsional'}
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], ≥ 0 (> 0 when Coulomb damping is requested).
    model : DampingModel
    normal_force_n : array_like, shape (n,), optional
        Wall contact force of each element [N] (a total per element, from torque & drag);
        required when ``model.coulomb``. Divided by ``grid.length_m`` to get a force per length.
    friction : float or array_like, shape (n,), optional
        Friction coefficient of each element [-] (see
        :func:`drillwave.mechanics.torque_drag.friction_per_element`); required when
        ``model.coulomb``.
    displacement_amplitude_m : float or array_like, shape (n,) or (n, nf), optional
        Axial displacement amplitude X for the Coulomb equivalent [m], > 0, instead of
        ``model.displacement_amplitude_m``: one value per element, or per element and
        frequency (the self-consistent amplitude of the computed response). In torsion it is
        the sliding amplitude of ``model.angle_amplitude_from_sliding``.
    rotation_speed_rad_s : float or array_like, shape (nf,), optional
        The string's steady rotation [rad/s] instead of ``model.rotation_speed_rad_s`` (for
        the axial cross-sliding factor and the torsional reversal factor): one value, or one
        per frequency (a bounce diagram, whose every point turns the string at its own speed).

    Returns
    -------
    DampingBreakdown

    Raises
    ------
    InputError
        On an unknown motion, bad frequencies, Coulomb damping without a normal force, friction
        or (torsional) angle amplitude, or negative / non-finite values.
    """
    if motion not in MOTIONS:
        raise InputError(
            f"motion {motion!r} must be one of {', '.join(MOTIONS)}", parameter="motion"
        )
    if not isinstance(model, DampingModel):
        raise InputError(
            f"expected a DampingModel, got {type(model).__name__}", parameter="damping"
        )
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.ndim != 1 or f.size == 0:
        raise InputError("frequencies must be a non-empty 1-D array", parameter="frequency_hz")
    if not np.all(np.isfinite(f)) or np.any(f < 0.0):
        raise InputError("frequencies must be finite and ≥ 0", parameter="frequency_hz")
    omega = 2.0 * np.pi * f
    n, nf = grid.n_elements, f.size

    level = (
        model.constant_per_length_axial
        if motion == "axial"
        else model.constant_per_length_torsional
    )
    constant = constant_damping_per_length(level, n, nf)

    if model.mud_viscosity_pa_s is None:
        mud = np.zeros((n, nf))
    else:
        mud = mud_damping_per_length(
            grid.od_m, grid.id_m, model.mud_viscosity_pa_s, model.mud_density_kg_m3, omega, motion
        )

    if not model.coulomb:
        coulomb = np.zeros((n, nf))
    else:
        if normal_force_n is None:
            raise InputError(
                "Coulomb damping is requested (damping.coulomb) but no normal force per element"
                " was given (run torque & drag first)",
                parameter="normal_force_n",
            )
        if friction is None:
            raise InputError(
                "Coulomb damping is requested (damping.coulomb) but no friction coefficient was"
                " given",
                parameter="friction",
            )
        normal = _element_array(normal_force_n, n, "normal_force_n", allow_scalar=False)
        mu = _element_array(friction, n, "friction", allow_scalar=True)
        if np.any(f <= 0.0):
            raise InputError(
                "Coulomb damping 4μN/(πωX) is infinite at 0 Hz; frequencies must be > 0",
                parameter="frequency_hz",
            )
        length = np.asarray(grid.length_m, dtype=float)
        if np.any(length <= 0.0):
            raise InputError(
                "grid element lengths must be > 0 for Coulomb damping", where="grid.length_m"
            )
        per_length = normal / length
        torsional_steady: float | np.ndarray = model.steady_speed_torsional_rad_s
        rotation: float | np.ndarray = model.rotation_speed_rad_s
        if rotation_speed_rad_s is not None:
            rotation = np.asarray(rotation_speed_rad_s, dtype=float)
            if rotation.ndim not in (0, 1) or (rotation.ndim == 1 and rotation.size != f.size):
                raise InputError(
                    "rotation_speed_rad_s must be one value or one per frequency",
                    parameter="rotation_speed_rad_s",
                )
            if not np.all(np.isfinite(rotation)):
                raise InputError(
                    "rotation_speed_rad_s must be finite", parameter="rotation_speed_rad_s"
                )
            rotation = rotation[None, :] if rotation.ndim == 1 else rotation
            torsional_steady = rotation
        amplitude = model.displacement_amplitude_m
        if displacement_amplitude_m is not None:
            amplitude = np.asarray(displacement_amplitude_m, dtype=float)
            if amplitude.ndim not in (0, 1, 2) or not np.all(
                np.isfinite(amplitude) & (amplitude > 0)
            ):
                raise InputError(
                    "displacement amplitudes must be finite and > 0 [m]",
                    parameter="displacement_amplitude_m",
                )
        if motion == "axial":
            coulomb = coulomb_equivalent_axial(
                per_length,
                mu,
                omega,
                amplitude,
                model.steady_speed_axial_m_s,
                cross_speed_m_s=0.5
                * np.asarray(grid.contact_od_m, dtype=float)[:, None]
                * rotation,
            )
        else:
            radius = 0.5 * np.asarray(grid.contact_od_m, dtype=float)
            if model.angle_amplitude_from_sliding:
                angle = twist_amplitude_from_sliding(amplitude, radius)
            elif model.angle_amplitude_rad is None:
                raise InputError(
                    "torsional Coulomb damping needs an assumed twist amplitude (> 0 rad) or "
                    "angle_amplitude_from_sliding",
                    where="damping.angle_amplitude_rad",
                )
            else:
                angle = model.angle_amplitude_rad
            coulomb = coulomb_equivalent_torsional(
                per_length, mu, radius, omega, angle, torsional_steady
            )

    return DampingBreakdown(
        motion=motion,
        frequency_hz=f,
        element_md_m=np.asarray(grid.element_md_m, dtype=float),
        constant=constant,
        mud=mud,
        coulomb=coulomb,
        total=constant + mud + coulomb,
    )


def damping_per_length(
    grid: Grid,
    motion: str,
    frequency_hz,
    model: DampingModel,
    *,
    normal_force_n=None,
    friction=None,
    displacement_amplitude_m=None,
) -> np.ndarray:
    """Total viscous damping per unit length for the frequency engine.

    The sum of the constant, mud and Coulomb parts of :func:`damping_breakdown` (same
    errors). Pass it as ``solve(..., damping_per_length=...)``.

    Parameters
    ----------
    grid : Grid
        The discretised string (``od_m``, ``id_m``, ``contact_od_m``, ``length_m`` are used).
    motion : {'axial', 'torsional'}
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], ≥ 0 (> 0 when Coulomb damping is requested).
    model : DampingModel
        Which damping sources are on, and their levels.
    normal_force_n : array_like, shape (n,), optional
        Wall contact force of each element [N] (a total per element, from torque & drag);
        required when ``model.coulomb``.
    friction : float or array_like, shape (n,), optional
        Friction coefficient of each element [-]; required when ``model.coulomb``.
    displacement_amplitude_m : float or array_like, shape (n,) or (n, nf), optional
        Axial amplitude X for the Coulomb equivalent [m] instead of the model's
        (:func:`damping_breakdown`).

    Returns
    -------
    ndarray, shape (n, nf)
        [N·s/m²] (axial) or [N·m·s/m] (torsional).
    """
    return damping_breakdown(
        grid,
        motion,
        frequency_hz,
        model,
        normal_force_n=normal_force_n,
        friction=friction,
        displacement_amplitude_m=displacement_amplitude_m,
    ).total
