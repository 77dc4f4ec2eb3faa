"""Axial oscillation tools: response, dynamic-friction criterion, placement map and benefit.

Shor (2016) §4.3–4.5 and §4.9. An AOT is a harmonic force source inside the string
(eq. 4.6–4.7): displacement continuous, the internal force jumps by the tool's force at the
bottom of the tool, just above its shock sub (Fig. 4.2; node from
:func:`drillwave.model.aot_node`). Its amplitude is given, or the nozzle pressure drop
times the shock sub's pump-open area (eq. 4.8–4.9 with ``C_d`` squared, see docs/models/errata.md:
``ΔP[psi] = ρ[ppg] Q[gpm]² / (12032 C_d² A[in²]²)``; :func:`drillwave.model.aot_force_n`).

Dynamic-friction criterion (eq. 4.11)
------------------------------------
A part of an element is in dynamic friction where the force amplitude reaching it can overcome
static friction: ``|F| ≥ μ_s N′ L_ref`` over a reference length of string (criterion
``stand``, one stand by default: independent of the mesh), or ``|F_i| ≥ μ_s F_n,i`` per element
as eq. 4.11 prints it (``element``), with the torque-and-drag normal force of the case's
operating mode and the static factor (``friction.static_cased`` / ``static_open_hole``, default
the kinetic one). ``|F|`` is taken linear along each element between its two ends, and the
freed share of the element is where it reaches the limit (:func:`dynamic_share`). The
**dynamic fraction** is the length-weighted share of the string in wall contact that is freed.
See docs/models/aot-criterion.md.

The tool's force
----------------
``force_model: pair`` (the default when a shock sub sits directly below the AOT): the
pump-open pressure pushes on both ends of the shock sub, −F above the spring and +F below it;
``external``: Shor's point force at the AOT's lower end (eq. 4.6).

Coulomb damping
---------------
:meth:`drillwave.model.StringModel.damping_per_length` with the torque-and-drag normal force of
the case's operating mode, at the amplitude the model computes per element
(``aot.amplitude: self_consistent``, the default; :mod:`drillwave.analysis.coulomb`), or at the
case's assumed ``damping.axial_amplitude`` (``fixed``, Shor's).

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
"""

from __future__ import annotations

from drillwave.analysis.aot.benefit import AotBenefit, aot_benefit
from drillwave.analysis.aot.criterion import (
    AMPLITUDE_RULES,
    FORCE_MODELS,
    MOVE_MODES,
    best_distances,
    dynamic_fraction,
    dynamic_friction,
    dynamic_share,
    element_force_amplitude,
)
from drillwave.analysis.aot.placement import AotPlacementResult, aot
from drillwave.analysis.aot.response import AotResponse, aot_response

__all__ = [
    "AMPLITUDE_RULES",
    "FORCE_MODELS",
    "MOVE_MODES",
    "AotBenefit",
    "AotPlacementResult",
    "AotResponse",
    "aot",
    "aot_benefit",
    "aot_response",
    "best_distances",
    "dynamic_fraction",
    "dynamic_friction",
    "dynamic_share",
    "element_force_amplitude",
]
