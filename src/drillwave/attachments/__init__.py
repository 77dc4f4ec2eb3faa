"""What the ends of the string are attached to.

:mod:`~drillwave.attachments.base` defines the attachments (fixed, free, a mass on a spring and
damper, an arbitrary dynamic stiffness), each with its face for the frequency engine and its
state in time; :mod:`~drillwave.attachments.rig` and :mod:`~drillwave.attachments.rock` the
physics of the rig's hoisting line and the bit–rock spring; :mod:`~drillwave.attachments.registry`
the kinds a case can name at each end.
"""

from drillwave.attachments.base import (
    CONDITIONS,
    Attachment,
    Fixed,
    Free,
    Impedance,
    SpringMassDamper,
)
from drillwave.attachments.registry import KINDS, attachment_for, default_kind, kinds_at
from drillwave.attachments.rig import hoisting_line_stiffness, rig_boundary, rig_from_case
from drillwave.attachments.rock import rock_boundary, rock_from_case, rock_stiffness

__all__ = [
    "CONDITIONS",
    "KINDS",
    "Attachment",
    "Fixed",
    "Free",
    "Impedance",
    "SpringMassDamper",
    "attachment_for",
    "default_kind",
    "hoisting_line_stiffness",
    "kinds_at",
    "rig_boundary",
    "rig_from_case",
    "rock_boundary",
    "rock_from_case",
    "rock_stiffness",
]
