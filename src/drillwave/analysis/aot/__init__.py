"""Axial oscillation tools: response, dynamic-friction criterion, placement map and benefit.

Shor (2016) §4.3–4.5 and §4.9. An AOT is a harmonic force source inside the string
(eq. 4.6–4.7): displacement continuous, the internal force jumps by the tool's force at the
bottom of the tool, just above its shock sub (Fig. 4.2; node from
:func:`drillwave.model.aot_node`). Its amplitude is given, or the nozzle pressure drop
times the shock sub's pump-open area (eq. 4.8–4.9 with ``C_d`` squared, see docs/models/errata.md:
``ΔP[psi] = ρ[ppg] Q[gpm]² / (12032 C_d² A[in²]²)``; :func:`drillwave.model.aot_force_n`).

Dynamic-friction criterion (eq. 4.11)
------------------------------------
An element is in dynamic friction when the force amplitude reaching it can overcome static
friction, ``|F_i| ≥ μ_s,i F_n,i`` with ``F_n,i`` the element's torque-and-drag normal force
[N] (integrated over the element, in the case's operating mode) and ``μ_s`` the static factor
(``friction.static_cased`` / ``static_open_hole``, default the kinetic factor). The element force
``|F_i|`` is the mean of ``|F|`` at its two ends (the internal force at the element's top and
bottom, so a force jump at a source node does not count twice). Elements without contact
(``F_n = 0``) satisfy the criterion trivially. The **dynamic fraction** is the length-weighted
fraction of the string's elements in dynamic friction.

Several AOTs
------------
All AOTs of a case act at once. Tools with the same frequency are superposed (one solve with
several sources). Tools at different frequencies are solved per frequency and reported per
frequency; the combined amplitude used for the criterion, the displacement and the acceleration
is the **sum of the per-frequency amplitudes**: the peak of a sum of sinusoids at
incommensurate frequencies approaches ``Σ |F_k|`` over time, so this is the peak force the
string sees (an upper bound for commensurate frequencies).

Acceleration is ``a = −ω² U`` (eq. 4.10 prints ``+ω² U``, docs/models/errata.md); the amplitude
``ω² |U|`` is reported.

Damping is :meth:`drillwave.model.StringModel.damping_per_length` with the torque-and-drag
normal force of the case's operating mode (Coulomb at the case's assumed amplitude, Shor's
default), or the self-consistent amplitude of :mod:`drillwave.analysis.coulomb` when
``case.damping.self_consistent`` is set.
"""

from __future__ import annotations

from drillwave.analysis.aot.benefit import AotBenefit, aot_benefit
from drillwave.analysis.aot.criterion import (
    MOVE_MODES,
    dynamic_fraction,
    dynamic_friction,
    element_force_amplitude,
)
from drillwave.analysis.aot.placement import AotPlacementResult, aot
from drillwave.analysis.aot.response import AotResponse, aot_response

__all__ = [
    "MOVE_MODES",
    "AotBenefit",
    "AotPlacementResult",
    "AotResponse",
    "aot",
    "aot_benefit",
    "aot_response",
    "dynamic_fraction",
    "dynamic_friction",
    "element_force_amplitude",
]
