"""What an end of the string is attached to: the kinds and their two faces.

Every attachment is a small frozen object with

- a **frequency face**: ``kind`` tells the transfer-matrix engine how the chain is closed
  (``fixed``: ``U = 0``; ``free``: ``F = 0``; ``impedance``: a finite dynamic stiffness
  ``K(ω)`` from :meth:`Attachment.dynamic_stiffness`), and :meth:`Attachment.state_direction`
  gives the end condition as a scaled state;
- a **time face**: :attr:`Attachment.state_names` lists the state variables the attachment
  carries when stepped in time (none for a clamp, a free end or a massless spring; the
  displacement and velocity of a mass on a spring), and :attr:`Attachment.time_domain` says
  whether it has a time-domain form at all (an arbitrary ``K(ω)`` has none).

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

CONDITIONS = ("fixed", "free", "impedance")
"""How an attachment closes the chain (:attr:`Attachment.kind`)."""


def finite_nonnegative(value, name: str) -> float:
    """``value`` as a float, finite and ≥ 0, else InputError naming ``name``.

    Parameters
    ----------
    value : float
        The number to check.
    name : str
        The parameter's name for the error.
    """
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number", parameter=name) from None
    if not math.isfinite(v) or v < 0:
        raise InputError(f"{name} must be finite and >= 0 (got {value!r})", parameter=name)
    return v


def finite_positive(value, name: str) -> float:
    """``value`` as a float, finite and > 0, else InputError naming ``name``.

    Parameters
    ----------
    value : float
        The number to check.
    name : str
        The parameter's name for the error.
    """
    v = finite_nonnegative(value, name)
    if v <= 0:
        raise InputError(f"{name} must be > 0 (got {value!r})", parameter=name)
    return v


@dataclass(frozen=True)
class Attachment:
    """Base of the attachments at the ends of the string.

    Subclasses set :attr:`kind` (the engine's end condition) and :attr:`name` (what it is:
    ``fixed``, ``free``, ``rig``, ``rock``, ``spring_mass_damper``, ``impedance``).
    The constructors :meth:`fixed`, :meth:`free`, :meth:`spring_mass_damper` and
    :meth:`impedance` build the generic ones.
    """

    kind = "impedance"
    """The engine's end condition, one of :data:`CONDITIONS`."""

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the state variables the attachment carries in time (none here)."""
        return ()

    @property
    def time_domain(self) -> bool:
        """True when the attachment has a time-domain form."""
        return True

    @staticmethod
    def fixed() -> Fixed:
        """A clamped end, ``U = 0``."""
        return Fixed()

    @staticmethod
    def free() -> Free:
        """A free end, ``F = 0``."""
        return Free()

    @staticmethod
    def spring_mass_damper(stiffness, mass=0.0, damping=0.0) -> SpringMassDamper:
        """A mass on a spring and a damper to ground: ``K = k + iωc − mω²``.

        Shor (2016) eq. 4.17 with the mass term's sign corrected (``−mω²``).

        Parameters
        ----------
        stiffness : float
            Spring ``k`` [N/m] (axial) or [N·m/rad] (torsional), finite and ≥ 0.
        mass : float
            Mass ``m`` [kg] or rotary inertia [kg·m²], finite and ≥ 0; default 0.
        damping : float
            Viscous damping ``c`` [N·s/m] or [N·m·s/rad], finite and ≥ 0; default 0.
        """
        return SpringMassDamper(
            spring=finite_nonnegative(stiffness, "stiffness"),
            mass=finite_nonnegative(mass, "mass"),
            damping=finite_nonnegative(damping, "damping"),
        )

    @staticmethod
    def impedance(dynamic_stiffness: Callable[[np.ndarray], np.ndarray]) -> Impedance:
        """An arbitrary dynamic stiffness ``K(ω)`` (callable of ω [rad/s]).

        Parameters
        ----------
        dynamic_stiffness : callable
            ``dynamic_stiffness(omega)`` for an array of angular frequencies [rad/s], returning
            ``K`` [N/m] or [N·m/rad] broadcastable to the shape of ``omega``, finite;
            ``Im K ≥ 0`` for a passive attachment.
        """
        return Impedance(dynamic_stiffness)

    def dynamic_stiffness(self, omega, damped: bool = True) -> np.ndarray:
        """``K(ω)`` [N/m or N·m/rad], shape of ``omega``; only for ``kind == 'impedance'``.

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s].
        damped : bool
            False for the conservative part (``k − mω²``, or ``Re K``).
        """
        raise InputError(
            f"a '{self.kind}' boundary has no finite dynamic stiffness", parameter="kind"
        )

    def state_direction(self, omega, kref, end: str, damped: bool = True):
        """The end condition as a scaled state direction ``(U, F/K_ref)``.

        ``end="top"``: ``F = +K U``; ``end="bit"``: ``F = −K U``. Normalised to max 1.

        Parameters
        ----------
        omega : array_like, shape (nf,)
            Angular frequencies [rad/s].
        kref : ndarray, shape (nf,)
            Reference stiffness ``K_ref`` that scales the force [N/m] or [N·m/rad].
        end : {'top', 'bit'}
            Which end of the string the attachment is at.
        damped : bool
            Keep the attachment's damping; False for the conservative part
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


@dataclass(frozen=True)
class Fixed(Attachment):
    """A clamped end: ``U = 0`` (no state in time: the end is held)."""

    kind = "fixed"
    name: str = "fixed"


@dataclass(frozen=True)
class Free(Attachment):
    """A free end: ``F = 0`` (no state in time)."""

    kind = "free"
    name: str = "free"


@dataclass(frozen=True)
class SpringMassDamper(Attachment):
    """A mass on a spring and a damper to ground: ``K = k + iωc − mω²``.

    The rig (mass of the travelling equipment on the hoisting line) and the bit–rock spring
    are of this kind.

    Attributes
    ----------
    spring : float
        ``k`` [N/m] (axial) or [N·m/rad] (torsional), ≥ 0.
    mass : float
        ``m`` [kg] or rotary inertia [kg·m²], ≥ 0.
    damping : float
        ``c`` [N·s/m] or [N·m·s/rad], ≥ 0.
    name : str
        What it is (``spring_mass_damper``, ``rig``, ``rock``).
    """

    kind = "impedance"
    spring: float = 0.0
    mass: float = 0.0
    damping: float = 0.0
    name: str = "spring_mass_damper"

    def __post_init__(self):
        for field in ("spring", "mass", "damping"):
            object.__setattr__(self, field, finite_nonnegative(getattr(self, field), field))

    @property
    def state_names(self) -> tuple[str, ...]:
        """``('displacement', 'velocity')`` of the mass in time; none for a massless spring
        (its force follows from the end's displacement and speed)."""
        return ("displacement", "velocity") if self.mass > 0 else ()

    def dynamic_stiffness(self, omega, damped: bool = True) -> np.ndarray:
        """``k + iωc − mω²`` [N/m or N·m/rad], shape of ``omega``.

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s].
        damped : bool
            False drops ``iωc``.
        """
        omega = np.asarray(omega, dtype=float)
        k = self.spring - self.mass * omega**2 + 0j
        if damped:
            k = k + 1j * omega * self.damping
        return k


@dataclass(frozen=True)
class Impedance(Attachment):
    """An arbitrary dynamic stiffness ``K(ω)``: frequency domain only.

    Attributes
    ----------
    stiffness : callable
        ``K(ω)`` [N/m or N·m/rad], a callable ``omega [rad/s] -> complex array``.
    name : str
        What it is; default ``impedance``.
    """

    kind = "impedance"
    stiffness: Callable[[np.ndarray], np.ndarray] | None = None
    name: str = "impedance"

    def __post_init__(self):
        if not callable(self.stiffness):
            raise InputError(
                "dynamic_stiffness must be a callable omega -> K(omega)",
                parameter="dynamic_stiffness",
            )

    @property
    def time_domain(self) -> bool:
        """False: a ``K(ω)`` given as a function has no time-domain form."""
        return False

    def dynamic_stiffness(self, omega, damped: bool = True) -> np.ndarray:
        """``K(ω)`` [N/m or N·m/rad], shape of ``omega``; ``Re K`` with ``damped=False``.

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s].
        damped : bool
            False for the conservative part ``Re K``.
        """
        omega = np.asarray(omega, dtype=float)
        k = np.broadcast_to(np.asarray(self.stiffness(omega), dtype=complex), omega.shape)
        if not np.all(np.isfinite(k)):
            raise InputError(
                "the boundary's dynamic stiffness K(omega) is not finite",
                parameter="stiffness",
            )
        return k if damped else k.real + 0j
