"""Fixtures shared by the test suite: the embedded cases, their reference grids, and builders of
the uniform rod (as a case, as a Grid from arrays, as LineParameters) that closed-form tests use.

The cases, grids and line parameters are immutable (frozen models and dataclasses), so the
objects themselves are session-scoped; builders are session-scoped factories that return a new
object per call. The plain ``build_*`` functions behind the factories are module-level so that
scripts outside pytest (docs/validation/make_figures.py) can build the same set-ups.

Numbers used as defaults: a 5 in × 4.276 in drill-pipe body (API 5DP 19.5 lb/ft, OD 0.127 m,
ID 0.1086 m) in an 8.5 in (0.2159 m) hole, steel with E = 207 GPa, G = 79.3 GPa,
ρ = 7850 kg/m³ (the material of the embedded cases, Shor 2016 Table 4.1).
"""

from __future__ import annotations

from importlib import resources

import numpy as np
import pytest
import yaml

from drillwave.case import case_from_mapping, load_case
from drillwave.frequency.elements import LineParameters
from drillwave.string.builder import build_grid
from drillwave.string.grid import Grid

INCH = 0.0254
STEEL_E, STEEL_G, STEEL_RHO = 207e9, 79.3e9, 7850.0  # [Pa, Pa, kg/m³]
PIPE_OD, PIPE_ID = 0.127, 0.1086  # 5 in drill pipe body as the cases write it [m]
HOLE = 0.2159  # 8.5 in [m]


# ------------------------------------------------------------------------------------------
# Embedded cases (src/drillwave/data/cases/*.yaml) and their reference grids
# ------------------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def vibounce_case():
    """The embedded ``vibounce`` case (src/drillwave/data/cases/vibounce.yaml): Shor (2016)
    Tables 4.1–4.2, the 1992 ViBounce string in an 8487.2 ft (2586.9 m) vertical well, rig on
    10 lines of 1.5 in drill line, a shock sub above a 90 ft collar, a tricone bit on a
    2.85e6 lbf/in bit–rock spring."""
    return load_case("vibounce")


@pytest.fixture(scope="session")
def horizontal_aot_case():
    """The embedded ``horizontal-aot`` case (src/drillwave/data/cases/horizontal-aot.yaml):
    vertical to 4400 ft, 10°/100 ft build to 90°, 5000 ft lateral, a 16 Hz axial oscillation
    tool above a shock sub, after the set-up of Shor (2016) §4.9."""
    return load_case("horizontal-aot")


@pytest.fixture(scope="session")
def stickslip_case():
    """The embedded ``stickslip`` case (src/drillwave/data/cases/stickslip.yaml): Shor (2016)
    Tables 5.1–5.3, 4000 ft of 5 in HWDP, 800 ft of 6 in pipe, 200 ft of 8 in collars in a
    5000 ft vertical well, per-component loss factors."""
    return load_case("stickslip")


@pytest.fixture(scope="session")
def vibounce_grid(vibounce_case):
    """``build_grid(vibounce_case)``: the case's string at its own bit depth with the
    builder's defaults (tool joints smeared into the pipe)."""
    return build_grid(vibounce_case)


@pytest.fixture(scope="session")
def horizontal_aot_grid(horizontal_aot_case):
    """``build_grid(horizontal_aot_case)``: the case's string at its own bit depth with the
    builder's defaults (tool joints smeared into the pipe)."""
    return build_grid(horizontal_aot_case)


def read_case_mapping(name: str) -> dict:
    """The embedded case ``name`` as the plain mapping its YAML file holds (a new dict per
    call, so tests may edit it before ``case_from_mapping``)."""
    text = (resources.files("drillwave") / "data" / "cases" / f"{name}.yaml").read_text()
    return yaml.safe_load(text)


@pytest.fixture(scope="session")
def case_mapping():
    """Factory ``case_mapping(name) -> dict``: an embedded case's YAML as a fresh mapping."""
    return read_case_mapping


# ------------------------------------------------------------------------------------------
# The uniform rod
# ------------------------------------------------------------------------------------------


def build_uniform_pipe_case(
    *,
    length: float = 1000.0,
    od: float = PIPE_OD,
    id_: float = PIPE_ID,
    fluid_density: float = 0.0,
    name: str | None = None,
    friction: dict | None = None,
    rig: bool = False,
    lobes: int | None = None,
    rock: float | None = None,
    constant: float | None = None,
    torsional_constant: float | None = None,
    loss_factor: float | None = None,
    extra: dict | None = None,
    source: str | None = None,
):
    """A vertical 8.5 in hole of depth ``length`` [m] holding one uniform drill pipe of that
    length (SI case mapping) and a bit of hole size: the uniform rod of the closed forms.

    Options left at ``None`` are not written into the mapping (the case defaults apply):
    ``lobes`` (bit lobes, 3 = tricone), ``rock`` (bit–rock axial stiffness [N/m]; none: a free
    bit), ``constant`` / ``torsional_constant`` (viscous damping [N·s/m²]), ``loss_factor``
    (material η), ``friction`` (the case's ``friction`` block), ``name``. ``rig=True`` hangs the
    string from 15 000 kg of surface equipment on 10 lines of 0.0381 m (1.5 in) drill line,
    about the rig of Shor (2016) Table 4.2 (35 000 lb); without it the top is fixed.
    ``extra`` updates the top level of the mapping last.
    """
    bit: dict = {"kind": "bit", "od": HOLE}
    if lobes is not None:
        bit["lobes"] = lobes
    if rock is not None:
        bit["axial_stiffness"] = rock
    mapping: dict = {"units": "si"}
    if name is not None:
        mapping["name"] = name
    mapping["well"] = {"plan": {"type": "vertical", "total_depth": length}, "hole_diameter": HOLE}
    mapping["string"] = [{"kind": "drill_pipe", "length": length, "od": od, "id": id_}, bit]
    if loss_factor is not None:
        mapping["material"] = {"loss_factor": loss_factor}
    mapping["fluid"] = {"density": fluid_density}
    if friction is not None:
        mapping["friction"] = dict(friction)
    damping = {}
    if constant is not None:
        damping["constant"] = constant
    if torsional_constant is not None:
        damping["torsional_constant"] = torsional_constant
    if damping:
        mapping["damping"] = damping
    if rig:
        mapping["rig"] = {"surface_mass": 15000.0, "lines": 10, "line_diameter": 0.0381}
    mapping.update(extra or {})
    if source is None:
        return case_from_mapping(mapping)
    return case_from_mapping(mapping, source=source)


@pytest.fixture(scope="session")
def uniform_pipe_case():
    """Factory: :func:`build_uniform_pipe_case` (a uniform drill pipe in a vertical hole as a
    case; test modules bind their own length, fluid and boundaries with ``functools.partial``)."""
    return build_uniform_pipe_case


def _per(value, size: int, dtype=float) -> np.ndarray:
    """``value`` (scalar or array) as a new array of ``size`` entries."""
    return np.array(np.broadcast_to(np.asarray(value, dtype=dtype), (size,)), dtype=dtype)


def build_grid_from_arrays(node_md, **fields) -> Grid:
    """A :class:`~drillwave.string.grid.Grid` straight from arrays, without the case builder.

    ``node_md`` gives the nodes' MD [m]; any other Grid field may be given by its name, as a
    scalar (broadcast to every element or node) or an array. Defaults: a straight vertical
    string (inclination, azimuth, dogleg, north, east 0; TVD = MD) of 5 in × 4.276 in steel pipe
    (E 207 GPa, G 79.3 GPa, ρ 7850 kg/m³) touching the wall with its body, undamped
    (loss factor 0), without springs, cased, in an 8.5 in hole, all of one component. Derived
    fields follow the given ones: ``area_m2 = π/4 (od² − id²)``,
    ``polar_moment_m4 = π/32 (od⁴ − id⁴)``, ``mass_per_length = ρ A``,
    ``rotary_inertia_per_length = ρ J_p``, ``contact_od = od``.
    """
    node_md = np.asarray(node_md, dtype=float)
    n = node_md.size - 1
    known = set(Grid.__dataclass_fields__)
    unknown = set(fields) - known
    if unknown:
        raise TypeError(f"not Grid fields: {sorted(unknown)}")

    def per_element(key, default, dtype=float):
        return _per(fields[key], n, dtype) if key in fields else _per(default, n, dtype)

    def per_node(key, default):
        return _per(fields[key], n + 1) if key in fields else _per(default, n + 1)

    od = per_element("od_m", 5 * INCH)
    id_ = per_element("id_m", 4.276 * INCH)
    area = per_element("area_m2", np.pi / 4 * (od**2 - id_**2))
    polar = per_element("polar_moment_m4", np.pi / 32 * (od**4 - id_**4))
    density = per_element("density_kg_m3", STEEL_RHO)
    values = {
        "bit_depth_m": float(node_md[-1]),
        "node_md_m": node_md,
        "length_m": per_element("length_m", np.diff(node_md)),
        "od_m": od,
        "id_m": id_,
        "contact_od_m": per_element("contact_od_m", od),
        "area_m2": area,
        "polar_moment_m4": polar,
        "mass_per_length_kg_m": per_element("mass_per_length_kg_m", density * area),
        "rotary_inertia_per_length_kg_m": per_element(
            "rotary_inertia_per_length_kg_m", density * polar
        ),
        "youngs_modulus_pa": per_element("youngs_modulus_pa", STEEL_E),
        "shear_modulus_pa": per_element("shear_modulus_pa", STEEL_G),
        "density_kg_m3": density,
        "loss_factor": per_element("loss_factor", 0.0),
        "axial_spring_n_per_m": per_element("axial_spring_n_per_m", 0.0),
        "torsional_spring_nm_per_rad": per_element("torsional_spring_nm_per_rad", 0.0),
        "inclination_rad": per_node("inclination_rad", 0.0),
        "azimuth_rad": per_node("azimuth_rad", 0.0),
        "tvd_m": per_node("tvd_m", node_md),
        "north_m": per_node("north_m", 0.0),
        "east_m": per_node("east_m", 0.0),
        "dogleg_rad": per_element("dogleg_rad", 0.0),
        "cased": per_element("cased", True, bool),
        "hole_diameter_m": per_element("hole_diameter_m", 8.5 * INCH),
        "component_index": per_element("component_index", 0, int),
    }
    for key in ("bit_depth_m", "components", "lumped"):
        if key in fields:
            values[key] = fields[key]
    return Grid(**values)


@pytest.fixture(scope="session")
def grid_from_arrays():
    """Factory: :func:`build_grid_from_arrays` (a Grid from node MDs and per-element arrays,
    by default a straight vertical 5 in steel drill pipe)."""
    return build_grid_from_arrays


def build_uniform_line(
    n: int = 40,
    length: float = 1200.0,
    area: float = 3.6e-3,
    loss: float = 0.0,
    *,
    modulus: float = STEEL_E,
    density: float = STEEL_RHO,
) -> LineParameters:
    """Uniform rod as line parameters: ``n`` equal elements over ``length`` [m], stiffness
    ``modulus · area``, inertia per length ``density · area``, loss factor ``loss``, no springs.
    Defaults: a 1200 m steel rod of 3.6e-3 m² (about a 5 in drill pipe body) in 40 elements.
    For torsion pass ``area=J_p`` and ``modulus=G`` (stiffness G J_p, inertia ρ J_p)."""
    return LineParameters(
        np.full(n, length / n),
        np.full(n, modulus * area),
        np.full(n, density * area),
        np.full(n, loss),
        np.zeros(n),
    )


@pytest.fixture(scope="session")
def uniform_line():
    """Factory: :func:`build_uniform_line` (uniform rod as LineParameters)."""
    return build_uniform_line
