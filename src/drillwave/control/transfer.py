"""A controller's response as a python-control transfer function (the optional extra).

python-control is imported here only, when asked for (``pip install drillwave[control]``).
Delays become Padé approximants (:func:`control.pade`); the rest is the same algebra as
:meth:`drillwave.control.controllers.Controller.responses`.
"""

from __future__ import annotations

import math

from drillwave.errors import whole_number_argument

_MISSING = (
    "Controller.to_tf needs python-control, an optional extra: pip install drillwave[control]"
)


def _control():
    try:
        import control
    except ImportError as exc:  # an optional dependency
        raise ImportError(_MISSING) from exc
    return control


def transfer_function(controller, pade_order: int = 4):
    """P_ω(s) of a controller (motor torque per speed error) as a TransferFunction.

    Parameters
    ----------
    controller : drillwave.control.controllers.Controller
        The controller (not ``speed``).
    pade_order : int
        Padé order of each delay, 1 to 10.

    Returns
    -------
    control.TransferFunction

    Raises
    ------
    ImportError
        Without python-control.
    """
    order = whole_number_argument(pade_order, "pade_order", minimum=1, maximum=10)
    ct = _control()
    controller._needs_chain()
    one = ct.tf([1.0], [1.0])
    s = ct.tf([1.0, 0.0], [1.0])

    def low_pass(time_constant=None, cutoff=None):
        if cutoff is None:
            cutoff = math.inf if time_constant == 0 else 1.0 / time_constant
        return one if math.isinf(cutoff) else ct.tf([1.0], [1.0 / cutoff, 1.0])

    def high_pass(time_constant):
        if time_constant == 0:
            return one
        return ct.tf([1.0, 0.0], [1.0, 1.0 / time_constant])

    def delay(seconds):
        if seconds == 0:
            return one
        num, den = ct.pade(seconds, order)
        return ct.tf(num, den)

    td = controller.top_drive
    spec = controller.spec
    g = controller.gains
    measurement = low_pass(td.encoder_filter) * delay(td.sensor_delay) * low_pass(td.speed_filter)
    vfd_cutoff = math.inf if td.vfd.cutoff is None else td.vfd.cutoff
    actuation = delay(td.controller_delay) * low_pass(cutoff=vfd_cutoff) * delay(td.vfd.delay)
    if controller.kind == "pi2":
        law = spec.cf * ct.tf([spec.a1, spec.a2], [1.0, 0.0]) * ct.tf([spec.b1, spec.b2], [1, 0])
    else:
        law = ct.tf([g["kd"], g["kp"], g["ki"]], [1.0, 0.0])
    if controller.kind in ("pi", "pi2", "impedance_matching"):
        return actuation * law * measurement
    if controller.kind == "soft_speed":
        return actuation * (law - g["acceleration_torque"] * s) * measurement
    filters = g["match"] * high_pass(spec.high_pass) * low_pass(spec.low_pass)
    q = one + actuation * law * filters * low_pass(spec.torque_filter) * measurement
    inner = (
        low_pass(spec.encoder_filter)
        - filters * g["acceleration_torque"] * low_pass(spec.acceleration_filter) * s
    )
    return actuation * law * measurement * inner / q
