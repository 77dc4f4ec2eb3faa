"""The lumped n-DOF model of the string: M, C, K, state space, G(s), modes and time stepping.

Shor (2016) §3.3.3 and §5.3.1 replace the distributed string by ``n`` inertias on springs,
``M ü + C u̇ + K u = k_1 e_1 u_0`` (eq. 3.99–3.102, 5.12–5.14, with the erratum of eq. 3.100 /
5.13: the second term is ``k_i (u_i − u_{i+1})``), and use its transfer function
``G(s) = k_1 e_nᵀ (M s² + C s + K)⁻¹ e_1`` (eq. 3.104, 5.16) for control design. Here the lumps
come from the shared :class:`~drillwave.model.StringModel` (its grid, line, attachments and
damping sources), so the lumped, the transfer-matrix and the time-domain models are one string.

Lumping rule
------------
The chain has ``m`` springs between ``m + 1`` chain nodes, which are grid nodes picked at equal
wave travel time from the top (``m = n − 1`` plus one per fixed end; a fixed end's chain node is
the support, not a degree of freedom). Spring ``j`` is the exact static stiffness of its run of
elements, ``1/k_j = Σ ℓ_e / (G J_p)_e`` (+ ``1/k`` of spring elements). The inertia (and the
viscous damping per length) of every element is split between the two chain nodes of its run by
the lever rule in the *compliance* coordinate ``σ(x) = ∫ dx / G J_p``, the shape of the static
twist of a non-uniform run (for a uniform run: half to each end); concentrated node masses are
split the same way. This row-sums the consistent matrices with the exact static shape functions,
conserves the total inertia, and gives the classic chain ``f_k = (c / π h) sin((2k − 1) π / 4n)``
for a uniform fixed–free string, which tends to the distributed ``(2k − 1) c / 4L`` as ``1/n²``.
The loss factor ``η`` becomes a dashpot ``η_j k_j / ω_ref`` in parallel with each spring (the
same loss per cycle at ``ω_ref``), ``η_j`` the compliance-weighted mean over the run.

State space
-----------
State ``z = [q, r, v]``: the twists of the ``m`` springs ``q_j = u_upper − u_lower`` [rad]
(or elongations [m], axial), the deflections ``r`` of the attachments' springs to ground, and
the speeds ``v`` of the ``n`` lumps [rad/s] or [m/s]. A speed-driven top (a fixed top with the
``top_speed`` input, the ideal velocity source of eq. 5.15) then needs no integrator state.
Torques are *transmitted* torques: what the part above exerts on the part below, positive in
the drilling direction (the pipe torque of a top drive turning the string); axial forces
likewise, positive downhole (compression). See :meth:`LumpedModel.state_space` for the inputs
and outputs.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from drillwave.attachments import Attachment, SpringMassDamper
from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.model import StringModel
from drillwave.time.lumped_system import (
    HOLDS,
    INPUTS,
    OUTPUTS,
    LumpedModel,
    LumpedModes,
    LumpedSimulation,
)

__all__ = [
    "HOLDS",
    "INPUTS",
    "OUTPUTS",
    "LumpedModel",
    "LumpedModes",
    "LumpedSimulation",
    "lumped_model",
]


# ------------------------------------------------------------------------------------------
# Building the chain from the string model
# ------------------------------------------------------------------------------------------


def _chain_nodes(line, m: int) -> np.ndarray:
    """Grid node indices of ``m + 1`` chain nodes at equal wave travel time (strictly
    increasing, 0 and n included)."""
    n = line.n_elements
    travel = np.where(line.is_spring, 0.0, line.length_m / line.wave_speed_m_s)
    tau = np.concatenate([[0.0], np.cumsum(travel)])
    target = np.linspace(0.0, tau[-1], m + 1)
    idx = np.clip(np.searchsorted(tau, target), 1, n)
    idx = np.where(np.abs(tau[idx - 1] - target) <= np.abs(tau[idx] - target), idx - 1, idx)
    idx[0], idx[-1] = 0, n
    for j in range(1, m):
        idx[j] = max(idx[j], idx[j - 1] + 1)
    for j in range(m - 1, 0, -1):
        idx[j] = min(idx[j], idx[j + 1] - 1)
    return idx.astype(int)


def _end(attachment: Attachment, end: str, extra: float):
    """``(fixed, mass, stiffness, damping)`` an end attachment adds to its end lump."""
    if attachment.kind == "fixed":
        if extra > 0:
            raise InputError(
                f"{end}_inertia needs a moving {end}; the model's {end} is fixed",
                parameter=f"{end}_inertia",
            )
        return True, 0.0, 0.0, 0.0
    if attachment.kind == "free":
        return False, extra, 0.0, 0.0
    if isinstance(attachment, SpringMassDamper):
        return False, attachment.mass + extra, attachment.spring, attachment.damping
    raise InputError(
        f"the model's {end} attachment '{getattr(attachment, 'name', attachment.kind)}' has no "
        "lumped form (fixed, free and spring-mass-damper ends have)",
        parameter="model",
    )


def lumped_model(
    model: StringModel,
    n_dof: int,
    *,
    top_inertia: float = 0.0,
    bit_inertia: float = 0.0,
    damping_frequency_hz: float | None = None,
    hysteretic: bool = True,
) -> LumpedModel:
    """The lumped n-DOF model of a string model (Shor 2016 eq. 3.99–3.104, 5.12–5.16).

    Lumps by the rule of the module docstring; the model's attachments close the chain: a
    ``fixed`` end is a support (a fixed top is the speed-driven top of eq. 5.15), a ``free`` end
    a lump with nothing attached, a spring–mass–damper end (the axial rig, the bit–rock spring)
    adds its mass to the end lump and its spring and damper to ground.

    Parameters
    ----------
    model : drillwave.model.StringModel
        The string (:func:`drillwave.model.build_model`, either motion).
    n_dof : int
        Number of lumps (degrees of freedom), a whole number: ≥ 1 with a fixed end (≥ 2 with
        none), and at most one spring per grid element (``n_elements + 1 − fixed ends``).
    top_inertia : float
        Inertia added to the top lump [kg·m²] (axial [kg]), e.g. a top drive's 1200 kg·m²
        (Shor 2016 Table 5.2); needs a top that is not fixed. Default 0.
    bit_inertia : float
        Inertia added to the bit lump [kg·m²] (axial [kg]) beyond the string's own (whose BHA
        is already lumped); needs a bit that is not fixed. Default 0.
    damping_frequency_hz : float, optional
        Frequency [Hz] at which the frequency-dependent damping sources
        (``model.damping_per_length``) and the loss factor's dashpots ``η k / ω`` are
        evaluated; default the chain's first undamped natural frequency (the stick-slip mode).
    hysteretic : bool
        Include the line's loss factor as spring dashpots; default True.

    Returns
    -------
    LumpedModel

    Raises
    ------
    InputError
        ``model`` not a StringModel or with an attachment without lumped form, ``n_dof`` out
        of range, a negative or misplaced ``top_inertia`` / ``bit_inertia``, a non-positive
        ``damping_frequency_hz``, a lump without inertia (``n_dof``).
    """
    if not isinstance(model, StringModel):
        raise InputError(
            "model must be a StringModel (drillwave.model.build_model)", parameter="model"
        )
    if not isinstance(hysteretic, bool | np.bool_):
        raise InputError("hysteretic must be True or False", parameter="hysteretic")
    top_extra = number_argument(top_inertia, "top_inertia", minimum=0.0)
    bit_extra = number_argument(bit_inertia, "bit_inertia", minimum=0.0)
    if damping_frequency_hz is not None:
        damping_frequency_hz = number_argument(
            damping_frequency_hz, "damping_frequency_hz", above=0
        )
    line = model.line
    top_fixed, top_mass, top_spring, top_damper = _end(model.top, "top", top_extra)
    bit_fixed, bit_mass, bit_spring, bit_damper = _end(model.bit, "bit", bit_extra)
    fixed = int(top_fixed) + int(bit_fixed)
    n_el = line.n_elements
    n = whole_number_argument(n_dof, "n_dof", minimum=1 if fixed else 2, maximum=n_el + 1 - fixed)
    m = n - 1 + fixed
    chain = _chain_nodes(line, m)

    # compliance coordinate σ and each element's run (segment) and lever weight
    spring = line.is_spring
    compliance = np.where(
        spring,
        1.0 / np.where(spring, line.spring, 1.0),
        line.length_m / np.where(spring, 1.0, line.stiffness),
    )
    sigma = np.concatenate([[0.0], np.cumsum(compliance)])
    run = np.searchsorted(chain, np.arange(n_el), side="right") - 1
    run_compliance = sigma[chain[1:]] - sigma[chain[:-1]]
    lower_weight = (0.5 * (sigma[:-1] + sigma[1:]) - sigma[chain[run]]) / run_compliance[run]

    def lump(per_element):
        out = np.zeros(m + 1)
        np.add.at(out, run, (1.0 - lower_weight) * per_element)
        np.add.at(out, run + 1, lower_weight * per_element)
        return out

    inertia = lump(line.inertia_per_length * line.length_m)
    node_run = np.minimum(np.searchsorted(chain, np.arange(n_el + 1), side="right") - 1, m - 1)
    node_weight = (sigma - sigma[chain[node_run]]) / run_compliance[node_run]
    np.add.at(inertia, node_run, (1.0 - node_weight) * line.node_mass)
    np.add.at(inertia, node_run + 1, node_weight * line.node_mass)
    stiffness = 1.0 / run_compliance
    loss = np.bincount(run, line.loss_factor * compliance, minlength=m) / run_compliance

    dof = np.arange(1 if top_fixed else 0, m if bit_fixed else m + 1)
    lumps = inertia[dof].copy()
    lumps[0] += top_mass if not top_fixed else 0.0
    lumps[-1] += bit_mass if not bit_fixed else 0.0
    if np.any(lumps <= 0):
        raise InputError(
            f"with n_dof = {n} a lump has no inertia (a run of massless springs); "
            "choose another n_dof",
            parameter="n_dof",
        )
    ground_k = np.zeros(n)
    ground_c = np.zeros(n)
    if not top_fixed:
        ground_k[0] += top_spring
        ground_c[0] += top_damper
    if not bit_fixed:
        ground_k[-1] += bit_spring
        ground_c[-1] += bit_damper

    base = LumpedModel(
        motion=model.motion,
        inertia=lumps,
        spring_stiffness=stiffness,
        spring_damping=np.zeros(m),
        ground_stiffness=ground_k,
        ground_damping=ground_c,
        node_md_m=np.asarray(model.grid.node_md_m, dtype=float)[chain[dof]],
        node_index=chain[dof].copy(),
        chain_md_m=np.asarray(model.grid.node_md_m, dtype=float)[chain],
        top_fixed=top_fixed,
        bit_fixed=bit_fixed,
        top_support_inertia=float(inertia[0]) if top_fixed else 0.0,
        bit_support_inertia=float(inertia[-1]) if bit_fixed else 0.0,
        top_support_damping=0.0,
        bit_support_damping=0.0,
        damping_frequency_hz=0.0,  # replaced below, once the first mode is known
        top_kind=model.top_kind,
        bit_kind=model.bit_kind,
    )
    if damping_frequency_hz is None:
        first = base.modes(count=1).frequency_hz
        if first.size == 0:
            raise InputError(
                "the chain has no natural frequency to evaluate damping at; give "
                "damping_frequency_hz",
                parameter="damping_frequency_hz",
            )
        damping_frequency_hz = float(first[0])
    per_length = np.asarray(model.damping_per_length(np.array([damping_frequency_hz])))[:, 0]
    omega_ref = 2 * np.pi * damping_frequency_hz
    viscous = lump(per_length * line.length_m)
    result = dataclasses.replace(
        base,
        spring_damping=loss * stiffness / omega_ref if hysteretic else np.zeros(m),
        ground_damping=ground_c + viscous[dof],
        top_support_damping=float(viscous[0]) if top_fixed else 0.0,
        bit_support_damping=float(viscous[-1]) if bit_fixed else 0.0,
        damping_frequency_hz=float(damping_frequency_hz),
    )
    for value in vars(result).values():
        if isinstance(value, np.ndarray):
            value.setflags(write=False)
    return result
