"""The rig seen by axial waves: the travelling equipment on the hoisting-line spring.

Shor (2016) eq. 4.17–4.18 model the surface as the mass of the travelling equipment (block,
hook, top drive) hung from the drilling line, whose ``n`` strung lines act as parallel springs
(Dareing 1984). As an attachment at the top of the string its dynamic stiffness is
``K = k + iωc − mω²`` (the dissertation prints the mass term with the wrong sign; see
docs/models/errata.md).
"""

from __future__ import annotations

import math

from drillwave.attachments.base import SpringMassDamper, finite_nonnegative, finite_positive
from drillwave.errors import InputError

DEFAULT_DERRICK_LINE_LENGTH_M = 30.48
"""Line length between crown and travelling block when the rig gives none [m] (100 ft)."""

DEFAULT_ROPE_MODULUS_PA = 1.0e11
"""Assumed effective Young's modulus of a 6-strand IWRC drilling line on its metallic area
[Pa] (≈ 14.5 Mpsi). Rope moduli quoted for 6 × 19 / 6 × 36 IWRC ropes on metallic area lie
around 90–110 GPa (Wire Rope Technical Board, *Wire Rope Users Manual*, 4th ed., "Elongation";
API RP 9B, *Application, Care and Use of Wire Rope for Oil Field Service*); override it with the
rope maker's value."""

DEFAULT_FILL_FACTOR = 0.53
"""Assumed ratio of a rope's metallic (steel) area to its nominal circle ``π d²/4`` [-]. The
metallic area of 6 × 19 / 6 × 36 class IWRC ropes is ≈ 0.41–0.42 d² (Wire Rope Users Manual,
metallic-area factors), i.e. 0.52–0.54 of the circle."""


def hoisting_line_stiffness(
    n_lines,
    line_diameter_m,
    line_length_m,
    youngs_modulus_pa=DEFAULT_ROPE_MODULUS_PA,
    fill_factor=DEFAULT_FILL_FACTOR,
) -> float:
    """Axial stiffness of the travelling block's suspension on ``n`` lines [N/m].

    ``k = n E_rope A / L`` with metallic area ``A = fill · π d² / 4``: the ``n`` lines strung
    between crown and travelling block act as parallel springs of length ``L`` (Dareing 1984,
    "Drill collar length is a major factor in vibration control", JPT 36(4), models the rig as
    the block mass on the drilling-line spring; Shor 2016 Table 4.2 gives ``n`` and ``d``).

    Parameters
    ----------
    n_lines : int
        Number of lines strung [-], ≥ 1.
    line_diameter_m : float
        Nominal rope diameter [m].
    line_length_m : float
        Length of each line between crown and travelling block [m].
    youngs_modulus_pa : float
        Effective rope modulus on the metallic area [Pa]; default
        :data:`DEFAULT_ROPE_MODULUS_PA` (assumed, 100 GPa).
    fill_factor : float
        Metallic area / nominal circle [-], in (0, 1]; default :data:`DEFAULT_FILL_FACTOR`
        (assumed, 0.53).
    """
    if isinstance(n_lines, bool) or int(n_lines) != n_lines or n_lines < 1:
        raise InputError(
            f"n_lines must be a whole number >= 1 (got {n_lines!r})", parameter="n_lines"
        )
    d = finite_positive(line_diameter_m, "line_diameter_m")
    length = finite_positive(line_length_m, "line_length_m")
    e = finite_positive(youngs_modulus_pa, "youngs_modulus_pa")
    fill = finite_positive(fill_factor, "fill_factor")
    if fill > 1:
        raise InputError(
            f"fill_factor must be in (0, 1] (got {fill_factor!r})", parameter="fill_factor"
        )
    area = fill * math.pi * d**2 / 4.0
    return float(n_lines) * e * area / length


def rig_boundary(
    surface_mass_kg,
    n_lines,
    line_diameter_m,
    line_length_m,
    damping=0.0,
    youngs_modulus_pa=DEFAULT_ROPE_MODULUS_PA,
    fill_factor=DEFAULT_FILL_FACTOR,
) -> SpringMassDamper:
    """The rig as the surface-equipment mass on the hoisting-line spring with a damper.

    ``K = k + iωc − mω²`` (Shor 2016 eq. 4.17–4.18 with the mass term's sign corrected), with
    ``k`` from :func:`hoisting_line_stiffness`.

    Parameters
    ----------
    surface_mass_kg : float
        Mass of the travelling equipment (block, hook, top drive) [kg].
    n_lines : int
        Number of lines strung [-], ≥ 1.
    line_diameter_m : float
        Nominal rope diameter [m].
    line_length_m : float
        Length of each line between crown and travelling block [m].
    damping : float
        Viscous damping of the suspension [N·s/m]; default 0 (none stated by Shor 2016).
    youngs_modulus_pa : float
        Effective rope modulus on the metallic area [Pa]; default
        :data:`DEFAULT_ROPE_MODULUS_PA`.
    fill_factor : float
        Metallic area / nominal circle [-], in (0, 1]; default :data:`DEFAULT_FILL_FACTOR`.
    """
    k = hoisting_line_stiffness(
        n_lines, line_diameter_m, line_length_m, youngs_modulus_pa, fill_factor
    )
    return SpringMassDamper(
        spring=k,
        mass=finite_nonnegative(surface_mass_kg, "surface_mass_kg"),
        damping=finite_nonnegative(damping, "damping"),
        name="rig",
    )


def rig_from_case(case) -> SpringMassDamper:
    """The rig attachment of a case's ``rig`` section (:func:`rig_boundary`).

    Parameters
    ----------
    case : drillwave.case.Case
        Needs a ``rig`` section (``surface_mass``, ``lines``, ``line_diameter``; optional
        ``line_length``, default :data:`DEFAULT_DERRICK_LINE_LENGTH_M`, and ``damping``).
    """
    if case.rig is None:
        raise InputError(
            "top boundary 'rig' needs a rig section (surface_mass, lines, line_diameter)",
            file=case.source,
            where="rig",
        )
    rig = case.rig
    return rig_boundary(
        rig.surface_mass,
        rig.lines,
        rig.line_diameter,
        rig.line_length or DEFAULT_DERRICK_LINE_LENGTH_M,
        damping=rig.damping,
    )
