"""The registry of attachment kinds a case can put at each end of the string.

A kind is a name, the ends and motions it applies to, and how it is built from a case. The
model layer picks an attachment by name through :func:`attachment_for`; adding a kind (the top
drive with its controller, a bit–rock law) is one :class:`AttachmentKind` entry in
:data:`KINDS`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from types import MappingProxyType

from drillwave.attachments.base import Attachment, Fixed, Free
from drillwave.attachments.rig import rig_from_case
from drillwave.attachments.rock import rock_from_case, rock_stiffness
from drillwave.errors import InputError

ENDS = ("top", "bit")
"""The two ends of the string."""


@dataclass(frozen=True)
class AttachmentKind:
    """One kind of attachment.

    Attributes
    ----------
    name : str
        What users call it (``fixed``, ``free``, ``rig``, ``rock``).
    ends : tuple of str
        The ends it may be put at (``top``, ``bit``), in the order the kinds are listed there.
    motions : tuple of str
        The motions it applies to.
    build : callable
        ``build(case, motion, rock_stiffness_n_per_m) -> Attachment``.
    description : str
        One line for help texts.
    """

    name: str
    ends: tuple[str, ...]
    motions: tuple[str, ...]
    build: Callable[..., Attachment]
    description: str


KINDS = MappingProxyType(
    {
        kind.name: kind
        for kind in (
            AttachmentKind(
                "fixed", ("top", "bit"), ("axial", "torsional"), lambda *_: Fixed(), "U = 0"
            ),
            AttachmentKind(
                "free", ("top", "bit"), ("axial", "torsional"), lambda *_: Free(), "F = 0"
            ),
            AttachmentKind(
                "rig",
                ("top",),
                ("axial",),
                lambda case, motion, _k: rig_from_case(case),
                "surface equipment on the hoisting-line spring (the case's rig section)",
            ),
            AttachmentKind(
                "rock",
                ("bit",),
                ("axial", "torsional"),
                lambda case, motion, k: rock_from_case(case, motion, k),
                "the bit-rock spring of the case's bit",
            ),
        )
    }
)
"""Every attachment kind, by name."""

_ORDER = {"top": ("fixed", "free", "rig"), "bit": ("free", "fixed", "rock")}


def kinds_at(end: str) -> tuple[str, ...]:
    """Names of the kinds allowed at ``end``, in the order help texts list them.

    Parameters
    ----------
    end : {'top', 'bit'}
    """
    return tuple(name for name in _ORDER[end] if end in KINDS[name].ends) + tuple(
        name for name, kind in KINDS.items() if end in kind.ends and name not in _ORDER[end]
    )


def default_kind(case, end: str, motion: str, rock_stiffness_n_per_m: float | None = None) -> str:
    """The kind a case gets at ``end`` when none is asked for.

    Top: ``rig`` for axial motion when the case has a ``rig`` section, else ``fixed``. Bit:
    ``rock`` for axial motion when there is a bit–rock spring (``rock_stiffness_n_per_m`` or
    the bit's ``axial_stiffness``), else ``free``.

    Parameters
    ----------
    case : drillwave.case.Case
    end : {'top', 'bit'}
    motion : {'axial', 'torsional'}
    rock_stiffness_n_per_m : float, optional
        A bit–rock spring that stands in for the case's [N/m].
    """
    if end == "top":
        return "rig" if (motion == "axial" and case.rig is not None) else "fixed"
    stiffness = (
        rock_stiffness_n_per_m
        if rock_stiffness_n_per_m is not None
        else rock_stiffness(case, "axial")
    )
    return "rock" if (motion == "axial" and stiffness is not None) else "free"


def attachment_for(
    case,
    end: str,
    motion: str,
    kind: str | None = None,
    *,
    rock_stiffness_n_per_m: float | None = None,
) -> tuple[str, Attachment]:
    """The attachment of kind ``kind`` (default :func:`default_kind`) at ``end``.

    Parameters
    ----------
    case : drillwave.case.Case
    end : {'top', 'bit'}
    motion : {'axial', 'torsional'}
    kind : str, optional
        A name of :data:`KINDS` allowed at ``end``; None for the default.
    rock_stiffness_n_per_m : float, optional
        Bit–rock spring instead of the case's (formation sweeps) [N/m] or [N·m/rad].

    Returns
    -------
    name : str
        The kind's name.
    attachment : Attachment

    Raises
    ------
    InputError
        An unknown kind or one not allowed at this end (``parameter`` = ``end``), a kind that
        does not apply to ``motion``, or a case that lacks what the kind needs.
    """
    if end not in ENDS:
        raise InputError(f"end '{end}' is not one of top, bit", parameter="end")
    name = default_kind(case, end, motion, rock_stiffness_n_per_m) if kind is None else kind
    allowed = kinds_at(end)
    if name not in allowed:
        raise InputError(
            f"{end} boundary '{name}' is not one of {', '.join(allowed)}", parameter=end
        )
    entry = KINDS[name]
    if motion not in entry.motions:
        other = ", ".join(n for n in allowed if motion in KINDS[n].motions)
        raise InputError(
            f"the {name} boundary is {' or '.join(entry.motions)}; for {motion} motion use {other}",
            parameter=end,
        )
    return name, entry.build(case, motion, rock_stiffness_n_per_m)
