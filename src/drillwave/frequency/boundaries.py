"""What the ends of the string are attached to, as dynamic stiffnesses ``K(ω)``.

API
---
``Boundary(kind, stiffness=None, spring=0.0, mass=0.0, damping=0.0)``
    ``kind`` is ``"fixed"`` (U = 0), ``"free"`` (F = 0) or ``"impedance"``.
``Boundary.fixed()``, ``Boundary.free()``
``Boundary.spring_mass_damper(stiffness, mass=0.0, damping=0.0)``  ``K = k + iωc − mω²``
``Boundary.impedance(dynamic_stiffness)``  a callable ``omega [rad/s] -> complex array``
``Boundary.dynamic_stiffness(omega, damped=True) -> ndarray``
``hoisting_line_stiffness(n_lines, line_diameter_m, line_length_m, youngs_modulus_pa=1.0e11,
fill_factor=0.53) -> float``  [N/m]
``rig_boundary(surface_mass_kg, n_lines, line_diameter_m, line_length_m, damping=0.0, ...)``
``rock_boundary(stiffness, damping=0.0) -> Boundary``

Sign convention
---------------
``K`` is the dynamic stiffness of the attachment: it exerts ``−K U_end`` on the end of the
string (a reaction opposing the end's displacement, ``U`` positive towards the bit). In terms of
the internal force (tension positive, ``F = k U'``) this is ``F_top = +K_top U_top`` at the
surface and ``F_bit = −K_bit U_bit`` at the bit. A passive attachment has ``Im K ≥ 0`` for
``ω > 0`` under ``exp(+iωt)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError

_WHERE = "<argument>"
KINDS = ("fixed", "free", "impedance")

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


def _finite_nonneg(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number", file=_WHERE, where=name) from None
    if not math.isfinite(v) or v < 0:
        raise InputError(f"{name} must be finite and >= 0 (got {value!r})", file=_WHERE, where=name)
    return v


def _finite_pos(value, name: str) -> float:
    v = _finite_nonneg(value, name)
    if v <= 0:
        raise InputError(f"{name} must be > 0 (got {value!r})", file=_WHERE, where=name)
    return v


@dataclass(frozen=True)
class Boundary:
    """The attachment at one end of the string as a dynamic stiffness.

    Attributes
    ----------
    kind : {'fixed', 'free', 'impedance'}
        Fixed: ``U = 0``; free: ``F = 0``; impedance: ``F_end = ∓K U`` (see module docstring).
    stiffness : callable or None
        For ``"impedance"`` made by :meth:`impedance`: ``K(ω)`` [N/m or N·m/rad], a callable
        ``omega [rad/s] -> complex array``. None for :meth:`spring_mass_damper`, whose ``K``
        follows from ``spring``, ``mass`` and ``damping``.
    spring, mass, damping : float
        For :meth:`spring_mass_damper`: ``k`` [N/m], ``m`` [kg], ``c`` [N·s/m] (or the
        torsional counterparts [N·m/rad], [kg·m²], [N·m·s/rad]).
    """

    kind: str
    stiffness: Callable[[np.ndarray], np.ndarray] | None = None
    spring: float = 0.0
    mass: float = 0.0
    damping: float = 0.0

    def __post_init__(self):
        if self.kind not in KINDS:
            raise InputError(
                f"boundary kind '{self.kind}' is not one of fixed, free, impedance",
                file=_WHERE,
                where="kind",
            )
        if self.stiffness is not None and not callable(self.stiffness):
            raise InputError(
                "boundary stiffness must be a callable omega -> K(omega)",
                file=_WHERE,
                where="stiffness",
            )

    @staticmethod
    def fixed() -> Boundary:
        """A clamped end, ``U = 0``."""
        return Boundary("fixed")

    @staticmethod
    def free() -> Boundary:
        """A free end, ``F = 0``."""
        return Boundary("free")

    @staticmethod
    def spring_mass_damper(stiffness, mass=0.0, damping=0.0) -> Boundary:
        """A mass on a spring and a damper to ground: ``K = k + iωc − mω²``.

        Shor (2016) eq. 4.17 with the DESIGN.md erratum (the mass term is ``−mω²``).

        Parameters
        ----------
        stiffness : float
            Spring ``k`` [N/m] (axial) or [N·m/rad] (torsional), finite and ≥ 0.
        mass : float
            Mass ``m`` [kg] or rotary inertia [kg·m²], finite and ≥ 0; default 0.
        damping : float
            Viscous damping ``c`` [N·s/m] or [N·m·s/rad], finite and ≥ 0; default 0.
        """
        return Boundary(
            "impedance",
            None,
            _finite_nonneg(stiffness, "stiffness"),
            _finite_nonneg(mass, "mass"),
            _finite_nonneg(damping, "damping"),
        )

    @staticmethod
    def impedance(dynamic_stiffness: Callable[[np.ndarray], np.ndarray]) -> Boundary:
        """An arbitrary dynamic stiffness ``K(ω)`` (callable of ω [rad/s]).

        Parameters
        ----------
        dynamic_stiffness : callable
            ``dynamic_stiffness(omega)`` for an array of angular frequencies [rad/s], returning
            ``K`` [N/m] or [N·m/rad] broadcastable to the shape of ``omega``, finite;
            ``Im K ≥ 0`` for a passive attachment.
        """
        if not callable(dynamic_stiffness):
            raise InputError(
                "dynamic_stiffness must be a callable omega -> K(omega)",
                file=_WHERE,
                where="dynamic_stiffness",
            )
        return Boundary("impedance", dynamic_stiffness)

    def dynamic_stiffness(self, omega, damped: bool = True) -> np.ndarray:
        """``K(ω)`` [N/m or N·m/rad] for an impedance boundary, shape of ``omega``.

        With ``damped=False`` the conservative part is returned: ``k − mω²`` for a
        spring-mass-damper, ``Re K(ω)`` for a callable.
        """
        if self.kind != "impedance":
            raise InputError(
                f"a '{self.kind}' boundary has no finite dynamic stiffness",
                file=_WHERE,
                where="kind",
            )
        omega = np.asarray(omega, dtype=float)
        if self.stiffness is None:
            k = self.spring - self.mass * omega**2 + 0j
            if damped:
                k = k + 1j * omega * self.damping
            return k
        k = np.broadcast_to(np.asarray(self.stiffness(omega), dtype=complex), omega.shape)
        if not np.all(np.isfinite(k)):
            raise InputError(
                "the boundary's dynamic stiffness K(omega) is not finite",
                file=_WHERE,
                where="stiffness",
            )
        return k if damped else k.real + 0j

    def state_direction(self, omega, kref, end: str, damped: bool = True):
        """The boundary condition as a scaled state direction ``(U, F/K_ref)``.

        ``end="top"``: ``F = +K U``; ``end="bit"``: ``F = −K U``. Normalised to max 1.

        Parameters
        ----------
        omega : array_like, shape (nf,)
            Angular frequencies [rad/s].
        kref : ndarray, shape (nf,)
            Reference stiffness ``K_ref`` that scales the force [N/m] or [N·m/rad].
        end : {'top', 'bit'}
            Which end of the string the boundary is at.
        damped : bool
            Keep the boundary's damping; False for the conservative part
            (:meth:`dynamic_stiffness`).

        Returns
        -------
        u, f : ndarray, complex, shape (nf,)
            ``(U, F/K_ref)`` with ``max(1, |K/K_ref|)`` divided out: ``(0, 1)`` fixed,
            ``(1, 0)`` free.
        """
        omega = np.asarray(omega, dtype=float)
        one = np.ones(omega.shape, dtype=complex)
        zero = np.zeros(omega.shape, dtype=complex)
        if self.kind == "fixed":
            return zero, one
        if self.kind == "free":
            return one, zero
        k = self.dynamic_stiffness(omega, damped) / kref
        if end == "bit":
            k = -k
        s = np.maximum(1.0, np.abs(k))
        return one / s, k / s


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
            f"n_lines must be a whole number >= 1 (got {n_lines!r})", file=_WHERE, where="n_lines"
        )
    d = _finite_pos(line_diameter_m, "line_diameter_m")
    length = _finite_pos(line_length_m, "line_length_m")
    e = _finite_pos(youngs_modulus_pa, "youngs_modulus_pa")
    fill = _finite_pos(fill_factor, "fill_factor")
    if fill > 1:
        raise InputError(
            f"fill_factor must be in (0, 1] (got {fill_factor!r})", file=_WHERE, where="fill_factor"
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
) -> Boundary:
    """The rig as the surface-equipment mass on the hoisting-line spring with a damper.

    ``K = k + iωc − mω²`` (Shor 2016 eq. 4.17–4.18, corrected per DESIGN.md errata), with
    ``k`` from :func:`hoisting_line_stiffness`.

    Parameters
    ----------
    surface_mass_kg : float
        Mass of the travelling equipment (block, hook, top drive) [kg].
    n_lines, line_diameter_m, line_length_m, youngs_modulus_pa, fill_factor
        See :func:`hoisting_line_stiffness`.
    damping : float
        Viscous damping of the suspension [N·s/m]; default 0 (none stated by Shor 2016).
    """
    k = hoisting_line_stiffness(
        n_lines, line_diameter_m, line_length_m, youngs_modulus_pa, fill_factor
    )
    return Boundary.spring_mass_damper(
        k, _finite_nonneg(surface_mass_kg, "surface_mass_kg"), damping
    )


def rock_boundary(stiffness, damping=0.0) -> Boundary:
    """Bit–rock contact as a spring (and damper) to ground: ``K = k + iωc``
    (Shor 2016 §3.2.3: the rock is "a simple spring").

    Parameters
    ----------
    stiffness : float
        Bit–rock spring ``k`` [N/m] (axial) or [N·m/rad] (torsional), ≥ 0.
    damping : float
        Viscous damping ``c`` [N·s/m] or [N·m·s/rad], ≥ 0; default 0.
    """
    return Boundary.spring_mass_damper(stiffness, 0.0, damping)
