"""The model layer: one object per (case, bit depth, motion) that every solver consumes.

:func:`build_model` (and :func:`models_for_depths` for depth sweeps) turn a validated case into
a :class:`StringModel` in SI: the grid, the line of the motion, the attachments at both ends,
the damping sources and the wall friction, and the case's sources.
"""

from drillwave.model.depths import check_bit_depths, check_sweep_size, estimated_elements
from drillwave.model.friction import (
    FrictionFactors,
    WallFriction,
    operating_mode,
    torque_drag_of_case,
)
from drillwave.model.sources import (
    AotTool,
    Source,
    aot_components,
    aot_force_n,
    aot_frequency_hz,
    aot_node,
    aot_tools,
    bit_speed_rad_s,
    nozzle_pressure_drop_pa,
)
from drillwave.model.string_model import (
    DampingSources,
    StringModel,
    as_model,
    build_model,
    case_and_depth,
    models_for_depths,
)

__all__ = [
    "AotTool",
    "DampingSources",
    "FrictionFactors",
    "Source",
    "StringModel",
    "WallFriction",
    "as_model",
    "aot_components",
    "aot_force_n",
    "aot_frequency_hz",
    "aot_node",
    "aot_tools",
    "bit_speed_rad_s",
    "build_model",
    "case_and_depth",
    "check_bit_depths",
    "check_sweep_size",
    "estimated_elements",
    "models_for_depths",
    "nozzle_pressure_drop_pa",
    "operating_mode",
    "torque_drag_of_case",
]
