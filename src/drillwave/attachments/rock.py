"""The rock under the bit as a spring (and damper) to ground.

Shor (2016) §3.2.3 treats the bit–rock contact as "a simple spring": axially the bit's
``axial_stiffness`` [N/m], in torsion its ``torsional_stiffness`` [N·m/rad]. The stick/slip
bit–rock laws of the time domain are separate attachments.
"""

from __future__ import annotations

from drillwave.attachments.base import SpringMassDamper, finite_nonnegative
from drillwave.errors import InputError


def rock_boundary(stiffness, damping=0.0) -> SpringMassDamper:
    """Bit–rock contact as a spring (and damper) to ground: ``K = k + iωc``.

    Parameters
    ----------
    stiffness : float
        Bit–rock spring ``k`` [N/m] (axial) or [N·m/rad] (torsional), ≥ 0.
    damping : float
        Viscous damping ``c`` [N·s/m] or [N·m·s/rad], ≥ 0; default 0.
    """
    return SpringMassDamper(
        spring=finite_nonnegative(stiffness, "stiffness"),
        damping=finite_nonnegative(damping, "damping"),
        name="rock",
    )


def rock_stiffness(case, motion: str) -> float | None:
    """The case's bit–rock spring for ``motion``, or None when the bit has none.

    Parameters
    ----------
    case : drillwave.case.Case
        Its bit's ``axial_stiffness`` [N/m] or ``torsional_stiffness`` [N·m/rad].
    motion : {'axial', 'torsional'}
    """
    bit = case.bit
    if bit is None:
        return None
    return bit.axial_stiffness if motion == "axial" else bit.torsional_stiffness


def rock_from_case(case, motion: str, stiffness_n_per_m: float | None = None) -> SpringMassDamper:
    """The rock attachment of a case (:func:`rock_boundary`).

    Parameters
    ----------
    case : drillwave.case.Case
        Its bit's spring for ``motion`` (:func:`rock_stiffness`) unless ``stiffness_n_per_m``.
    motion : {'axial', 'torsional'}
    stiffness_n_per_m : float, optional
        A bit–rock spring to use instead of the case's [N/m] or [N·m/rad] (formation sweeps).
    """
    stiffness = stiffness_n_per_m if stiffness_n_per_m is not None else rock_stiffness(case, motion)
    if stiffness is None:
        field = "axial_stiffness" if motion == "axial" else "torsional_stiffness"
        raise InputError(
            f"bit boundary 'rock' for {motion} motion needs the bit's {field} (the bit-rock "
            f"spring{' [N·m/rad]' if motion == 'torsional' else ''})",
            file=case.source,
            where=f"string[{len(case.string) - 1}].{field}",
        )
    return rock_boundary(stiffness)
