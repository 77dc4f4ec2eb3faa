"""The string model: everything a solver needs about one case at one bit depth, in SI.

:func:`build_model` is the one way from a :class:`~drillwave.case.Case` to the solvers: it
places the string for the bit depth (the grid), forms the line of the motion, picks the
attachments at the top and at the bit from the registry, collects the damping sources as
physics and the case's sources. Every analysis builds its models through it (or through
:func:`models_for_depths` for depth sweeps); none reads the case's friction, damping or
attachments itself.

The model holds no solver's particulars: the transfer-matrix engine takes ``model.line``,
``model.top``, ``model.bit`` and ``model.damping_per_length(f)``; a time-domain solver takes the
same line, the attachments' time faces and the damping sources.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drillwave.attachments import Attachment, attachment_for
from drillwave.case import as_case
from drillwave.errors import InputError
from drillwave.mechanics.damping import DampingBreakdown, DampingModel, damping_breakdown
from drillwave.mechanics.torque_drag import MODES, TorqueDragResult
from drillwave.model.depths import check_bit_depths, decimal_text
from drillwave.model.friction import (
    FrictionFactors,
    WallFriction,
    torque_drag_of_case,
    wall_friction,
)
from drillwave.model.sources import AotTool, Source, aot_tools
from drillwave.string.builder import build_grid, well_survey
from drillwave.string.grid import Grid
from drillwave.string.line import LineParameters, check_motion, line_parameters


@dataclass(frozen=True)
class DampingSources:
    """The damping a case asks for, as physics (Shor 2016 §3.4); all parts add.

    The hysteretic loss factor is part of the line (``LineParameters.loss_factor``, a complex
    modulus ``k (1 + iη)``); the viscous parts below are per unit length.

    Attributes
    ----------
    viscous_axial_n_s_per_m2 : float
        Constant axial viscous damping per length [N·s/m²] (``damping.constant``).
    viscous_torsional_nm_s_per_m : float
        Constant torsional viscous damping per length [N·m·s/m].
    levels_n_s_per_m2 : tuple of float
        Constant axial levels to compare side by side [N·s/m²] (``damping.levels``); empty
        when none.
    mud : bool
        Mud damping (Lee 1991) from the fluid's viscosity and density.
    mud_viscosity_pa_s : float or None
        The fluid's viscosity [Pa·s] (None when the case gives none).
    mud_density_kg_m3 : float
        The fluid's density [kg/m³].
    coulomb : bool
        Wall friction as an energy-equivalent viscous damping (Shor 2016 eq. 4.5).
    displacement_amplitude_m : float
        Assumed axial amplitude X of the Coulomb equivalent [m].
    angle_amplitude_rad : float or None
        Assumed twist amplitude Θ of the torsional Coulomb equivalent [rad]; None (the
        default of ``damping.torsional_amplitude``): the twist ``Θ = X / r`` that slides each
        element's wall contact as far as the axial amplitude
        (:func:`~drillwave.mechanics.damping.twist_amplitude_from_sliding`).
    self_consistent : bool
        Analyses that support it iterate X to the computed amplitude.
    source : str
        The case file, for errors.
    coulomb_regime : {'reversing', 'from_operation'}
        ``reversing``: the wall friction reverses with the oscillation (Shor 2016 eq. 4.5).
        ``from_operation``: a rotating string's contact slides steadily across the axis at
        ``r Ω``, so axial Coulomb damping is reduced
        (:func:`~drillwave.mechanics.damping.coulomb_cross_sliding_factor`) and torsional
        Coulomb damping follows the reversal factor of the rotation.
    rotation_speed_rad_s : float
        The string's steady rotation the ``from_operation`` regime uses [rad/s]: the operating
        ``rpm`` in the ``rotating`` mode, else 0.
    """

    viscous_axial_n_s_per_m2: float
    viscous_torsional_nm_s_per_m: float
    levels_n_s_per_m2: tuple[float, ...]
    mud: bool
    mud_viscosity_pa_s: float | None
    mud_density_kg_m3: float
    coulomb: bool
    displacement_amplitude_m: float
    angle_amplitude_rad: float | None
    self_consistent: bool
    source: str = "<case>"
    coulomb_regime: str = "reversing"
    rotation_speed_rad_s: float = 0.0

    @classmethod
    def from_case(cls, case) -> DampingSources:
        """The damping sources of ``case.damping`` and ``case.fluid``.

        Parameters
        ----------
        case : drillwave.case.Case
        """
        spec = case.damping
        return cls(
            viscous_axial_n_s_per_m2=spec.constant,
            viscous_torsional_nm_s_per_m=spec.torsional_constant,
            levels_n_s_per_m2=tuple(spec.levels or ()),
            mud=spec.mud,
            mud_viscosity_pa_s=case.fluid.viscosity,
            mud_density_kg_m3=case.fluid.density,
            coulomb=spec.coulomb,
            displacement_amplitude_m=spec.axial_amplitude,
            angle_amplitude_rad=spec.torsional_amplitude,
            self_consistent=spec.self_consistent,
            source=case.source,
            coulomb_regime=spec.coulomb_regime,
            rotation_speed_rad_s=(case.operation.rpm if case.operation.mode == "rotating" else 0.0),
        )

    def damping_model(
        self,
        *,
        constant: float | None = None,
        coulomb: bool | None = None,
        displacement_amplitude_m: float | None = None,
    ) -> DampingModel:
        """The :class:`~drillwave.mechanics.damping.DampingModel` of these sources.

        Parameters
        ----------
        constant : float, optional
            Constant axial level [N·s/m²] instead of :attr:`viscous_axial_n_s_per_m2`.
        coulomb : bool, optional
            Switch the Coulomb equivalent on or off instead of :attr:`coulomb`.
        displacement_amplitude_m : float, optional
            Assumed axial amplitude [m] instead of :attr:`displacement_amplitude_m`.
        """
        if self.mud and self.mud_viscosity_pa_s is None:
            raise InputError(
                "mud damping needs fluid.viscosity", file=self.source, where="fluid.viscosity"
            )
        return DampingModel(
            constant_per_length_axial=(
                self.viscous_axial_n_s_per_m2 if constant is None else constant
            ),
            constant_per_length_torsional=self.viscous_torsional_nm_s_per_m,
            mud_viscosity_pa_s=self.mud_viscosity_pa_s if self.mud else None,
            mud_density_kg_m3=self.mud_density_kg_m3 if self.mud else None,
            coulomb=self.coulomb if coulomb is None else coulomb,
            displacement_amplitude_m=(
                self.displacement_amplitude_m
                if displacement_amplitude_m is None
                else displacement_amplitude_m
            ),
            angle_amplitude_rad=self.angle_amplitude_rad,
            angle_amplitude_from_sliding=self.angle_amplitude_rad is None,
            rotation_speed_rad_s=self._rotation(),
            steady_speed_torsional_rad_s=self._rotation(),
        )

    def _rotation(self) -> float:
        """The steady rotation the Coulomb equivalent sees [rad/s] (0 when reversing)."""
        return self.rotation_speed_rad_s if self.coulomb_regime == "from_operation" else 0.0


@dataclass(frozen=True, eq=False)
class StringModel:
    """One case's string at one bit depth for one motion, in SI.

    Build it with :func:`build_model`. Frozen; the wall friction (a torque-and-drag run) is
    computed the first time it is needed and shared by the models derived with
    :meth:`with_motion`.

    Attributes
    ----------
    case : drillwave.case.Case
        The validated input it was built from (name, unit system, provenance).
    motion : {'axial', 'torsional'}
    grid : Grid
        The string placed for the bit depth.
    line : LineParameters
        The line of ``motion``: stiffness, inertia per length, loss factor, springs, node
        masses; wave speed and impedance per element.
    top_kind, bit_kind : str
        Names of the attachments (:data:`drillwave.attachments.KINDS`).
    top, bit : Attachment
        The attachments at the surface and at the bit.
    damping : DampingSources
        The damping sources.
    friction : FrictionFactors or None
        The case's friction factors (None without a friction section; an analysis that needs
        them gets an InputError from :attr:`wall`).
    rock_stiffness_n_per_m : float or None
        The bit–rock spring that replaced the case's, if one did [N/m] or [N·m/rad].
    """

    case: object
    motion: str
    grid: Grid
    line: LineParameters
    top_kind: str
    top: Attachment
    bit_kind: str
    bit: Attachment
    damping: DampingSources
    friction: FrictionFactors | None
    rock_stiffness_n_per_m: float | None = None
    _shared: dict = field(default_factory=dict, repr=False)

    @property
    def bit_depth_m(self) -> float:
        """Bit depth [m]."""
        return float(self.grid.bit_depth_m)

    @property
    def n_elements(self) -> int:
        """Number of elements."""
        return int(self.grid.n_elements)

    @property
    def units(self) -> str:
        """The case's unit system (``si`` or ``oilfield``), the default of human output."""
        return self.case.units

    @property
    def wall(self) -> WallFriction:
        """Wall friction: normal force in the operating mode, kinetic and static factors
        (computed once, by torque and drag, and shared with :meth:`with_motion`'s models)."""
        if "wall" not in self._shared:
            self._shared["wall"] = wall_friction(self.case, self.grid, self._friction_factors())
        return self._shared["wall"]

    def _friction_factors(self) -> FrictionFactors:
        """The case's friction factors, or the InputError saying the case has none."""
        return FrictionFactors.from_case(self.case) if self.friction is None else self.friction

    def torque_drag(self, modes=MODES) -> TorqueDragResult:
        """Soft-string torque and drag of this string for ``modes``.

        Parameters
        ----------
        modes : sequence of str
            Modes of :data:`drillwave.mechanics.torque_drag.MODES`; default all.
        """
        return torque_drag_of_case(self.case, self.grid, self._friction_factors(), modes)

    def damping_breakdown(
        self,
        frequency_hz,
        *,
        constant: float | None = None,
        coulomb: bool | None = None,
        displacement_amplitude_m=None,
        rotation_speed_rad_s=None,
    ) -> DampingBreakdown:
        """Viscous damping per length by source, every element × frequency.

        The one place the Coulomb equivalent of the wall friction is formed
        (:func:`drillwave.mechanics.damping.damping_breakdown` with :attr:`wall`).

        Parameters
        ----------
        frequency_hz : array_like, shape (nf,)
            Frequencies [Hz].
        constant : float, optional
            Constant axial level [N·s/m²] instead of the case's.
        coulomb : bool, optional
            Coulomb equivalent on or off instead of the case's ``damping.coulomb``.
        displacement_amplitude_m : float or array_like, shape (n,) or (n, nf), optional
            Axial amplitude X of the Coulomb equivalent [m] instead of the case's.
        rotation_speed_rad_s : float or array_like, shape (nf,), optional
            The string's steady rotation [rad/s] instead of the operation's, one value or one
            per frequency (a bounce diagram). Used by the ``from_operation`` regime only; the
            ``reversing`` regime assumes the friction reverses whatever the rotation.

        Returns
        -------
        DampingBreakdown
        """
        scalar = displacement_amplitude_m is not None and np.ndim(displacement_amplitude_m) == 0
        model = self.damping.damping_model(
            constant=constant,
            coulomb=coulomb,
            displacement_amplitude_m=float(displacement_amplitude_m) if scalar else None,
        )
        wall = self.wall if model.coulomb else None
        return damping_breakdown(
            self.grid,
            self.motion,
            frequency_hz,
            model,
            normal_force_n=None if wall is None else wall.normal_force_n,
            friction=None if wall is None else wall.kinetic,
            displacement_amplitude_m=None if scalar else displacement_amplitude_m,
            rotation_speed_rad_s=(
                rotation_speed_rad_s if self.damping.coulomb_regime == "from_operation" else None
            ),
        )

    def damping_per_length(
        self,
        frequency_hz,
        *,
        constant: float | None = None,
        coulomb: bool | None = None,
        displacement_amplitude_m=None,
        rotation_speed_rad_s=None,
    ) -> np.ndarray:
        """Total viscous damping per length ``(n, nf)`` [N·s/m²] or [N·m·s/m].

        Parameters
        ----------
        frequency_hz : array_like, shape (nf,)
            Frequencies [Hz].
        constant : float, optional
            Constant axial level [N·s/m²] instead of the case's.
        coulomb : bool, optional
            Coulomb equivalent on or off instead of the case's.
        displacement_amplitude_m : float or array_like, shape (n,) or (n, nf), optional
            Axial amplitude of the Coulomb equivalent [m] instead of the case's.
        rotation_speed_rad_s : float or array_like, shape (nf,), optional
            The string's rotation for the ``from_operation`` regime [rad/s]
            (:meth:`damping_breakdown`).
        """
        return self.damping_breakdown(
            frequency_hz,
            constant=constant,
            coulomb=coulomb,
            displacement_amplitude_m=displacement_amplitude_m,
            rotation_speed_rad_s=rotation_speed_rad_s,
        ).total

    @property
    def aots(self) -> tuple[AotTool, ...]:
        """The case's axial oscillation tools in this grid, with force, frequency and node
        (empty when none); their errors (a nozzle force without flow) arise here."""
        if "aots" not in self._shared:
            self._shared["aots"] = aot_tools(self.case, self.grid)
        return self._shared["aots"]

    def bit_source(self, amplitude: complex = 1.0) -> Source:
        """A harmonic force (torque) of ``amplitude`` at the bit node [N] or [N·m].

        Parameters
        ----------
        amplitude : complex
            Force amplitude [N] (axial) or torque [N·m] (torsional).
        """
        return Source(node=self.n_elements, amplitude=amplitude, kind="force")

    def aot_sources(self) -> tuple[Source, ...]:
        """The case's AOTs as harmonic forces at their nodes."""
        return tuple(tool.source() for tool in self.aots)

    def with_motion(
        self, motion: str, *, top: str | None = None, bit: str | None = None
    ) -> StringModel:
        """The same string for ``motion`` (its own line and attachments; grid and wall
        friction shared).

        Parameters
        ----------
        motion : {'axial', 'torsional'}
        top, bit : str, optional
            Attachment kinds; default the case's for that motion.
        """
        return _assemble(
            self.case,
            self.grid,
            motion,
            top,
            bit,
            self.rock_stiffness_n_per_m,
            self.friction,
            self._shared,
        )


def _assemble(case, grid, motion, top, bit, rock_stiffness_n_per_m, friction, shared):
    check_motion(motion)
    top_kind, top_attachment = attachment_for(case, "top", motion, top)
    bit_kind, bit_attachment = attachment_for(
        case, "bit", motion, bit, rock_stiffness_n_per_m=rock_stiffness_n_per_m
    )
    return StringModel(
        case=case,
        motion=motion,
        grid=grid,
        line=line_parameters(grid, motion),
        top_kind=top_kind,
        top=top_attachment,
        bit_kind=bit_kind,
        bit=bit_attachment,
        damping=DampingSources.from_case(case),
        friction=friction,
        rock_stiffness_n_per_m=rock_stiffness_n_per_m,
        _shared=shared,
    )


def _friction_of(case) -> FrictionFactors | None:
    return None if case.friction is None else FrictionFactors.from_case(case)


def build_model(
    case,
    *,
    bit_depth_m: float | None = None,
    motion: str = "axial",
    top: str | None = None,
    bit: str | None = None,
    rock_stiffness_n_per_m: float | None = None,
    survey=None,
) -> StringModel:
    """The string model of ``case`` at a bit depth for ``motion``.

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        A validated case, an embedded case's name or a case file.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point (``operation.bit_depth``, else the
        string's length). A given depth is checked by
        :func:`~drillwave.model.depths.check_bit_depths`.
    motion : {'axial', 'torsional'}
        The motion of the line and the attachments.
    top : {'fixed', 'free', 'rig'}, optional
        Top attachment; default ``rig`` for axial motion when the case has a ``rig`` section,
        else ``fixed``.
    bit : {'free', 'fixed', 'rock'}, optional
        Bit attachment; default ``rock`` for axial motion when the bit has an
        ``axial_stiffness``, else ``free``.
    rock_stiffness_n_per_m : float, optional
        A bit–rock spring instead of the case's (formation sweeps) [N/m] or [N·m/rad].
    survey : drillwave.well.survey.Survey, optional
        The case's well path, when the caller has it already (depth sweeps).

    Returns
    -------
    StringModel

    Raises
    ------
    InputError
        An unknown motion or attachment kind (``motion``, ``top``, ``bit``), an attachment the
        case cannot supply, a bit depth the string cannot reach (``bit_depth_m``).
    """
    case = as_case(case)
    check_motion(motion)
    attachment_for(case, "top", motion, top)  # attachment errors before the grid is built
    attachment_for(case, "bit", motion, bit, rock_stiffness_n_per_m=rock_stiffness_n_per_m)
    if bit_depth_m is not None:
        survey = well_survey(case) if survey is None else survey
        bit_depth_m = float(check_bit_depths(case, bit_depth_m, survey, "bit_depth_m")[0])
    grid = build_grid(case, bit_depth_m, survey=survey)
    return _assemble(case, grid, motion, top, bit, rock_stiffness_n_per_m, _friction_of(case), {})


def models_for_depths(
    case,
    bit_depths_m,
    *,
    motion: str = "axial",
    top: str | None = None,
    bit: str | None = None,
    rock_stiffness_n_per_m: float | None = None,
    survey=None,
    parameter: str = "bit_depths_m",
):
    """String models of ``case`` at each bit depth (a generator; one well path for all).

    Parameters
    ----------
    case : drillwave.case.Case
    bit_depths_m : array_like, shape (nd,)
        Bit depths [m], checked by :func:`~drillwave.model.depths.check_bit_depths` before the
        first model is built.
    motion : {'axial', 'torsional'}
    top, bit : str, optional
        Attachment kinds (see :func:`build_model`).
    rock_stiffness_n_per_m : float, optional
        Bit–rock spring instead of the case's [N/m] or [N·m/rad].
    survey : drillwave.well.survey.Survey, optional
        The case's well path, when the caller has it already.
    parameter : str
        The argument named in a depth error.

    Yields
    ------
    StringModel
    """
    check_motion(motion)
    attachment_for(case, "top", motion, top)
    attachment_for(case, "bit", motion, bit, rock_stiffness_n_per_m=rock_stiffness_n_per_m)
    survey = well_survey(case) if survey is None else survey
    depths = check_bit_depths(case, bit_depths_m, survey, parameter)
    friction = _friction_of(case)
    return (
        _assemble(
            case,
            build_grid(case, float(d), survey=survey),
            motion,
            top,
            bit,
            rock_stiffness_n_per_m,
            friction,
            {},
        )
        for d in depths
    )


def as_model(
    case_or_model,
    *,
    bit_depth_m: float | None = None,
    motion: str = "axial",
    top: str | None = None,
    bit: str | None = None,
) -> StringModel:
    """A model of a case, or the model given (so one model can serve several analyses).

    Parameters
    ----------
    case_or_model : drillwave.case.Case, str, Path or StringModel
        A case, an embedded case's name or a case file (the model is built by
        :func:`build_model`), or a model already built.
    bit_depth_m : float, optional
        Bit depth [m]. With a model, it must be the model's (or None).
    motion : {'axial', 'torsional'}
        With a model of the other motion, the model for this motion on the same grid.
    top, bit : str, optional
        Attachment kinds; with a model, other kinds give the model with those attachments.

    Raises
    ------
    InputError
        A model with another bit depth than ``bit_depth_m``.
    """
    if not isinstance(case_or_model, StringModel):
        return build_model(
            as_case(case_or_model), bit_depth_m=bit_depth_m, motion=motion, top=top, bit=bit
        )
    model = case_or_model
    if bit_depth_m is not None and abs(float(bit_depth_m) - model.bit_depth_m) > 1e-9 * max(
        1.0, model.bit_depth_m
    ):
        raise InputError(
            f"the model is at bit depth {decimal_text(model.bit_depth_m, 2)} m, not "
            f"{decimal_text(bit_depth_m, 2)} m;"
            " build one for that depth or leave bit_depth_m out",
            parameter="bit_depth_m",
        )
    same_motion = motion == model.motion
    want_top = top if top is not None else (model.top_kind if same_motion else None)
    want_bit = bit if bit is not None else (model.bit_kind if same_motion else None)
    if same_motion and want_top == model.top_kind and want_bit == model.bit_kind:
        return model
    return model.with_motion(motion, top=want_top, bit=want_bit)


def case_and_depth(case_or_model, bit_depth_m: float | None = None):
    """The case and the bit depth an analysis at one depth works at.

    Parameters
    ----------
    case_or_model : drillwave.case.Case, str, Path or StringModel
        A case (or an embedded case's name, or a case file), or a model of it.
    bit_depth_m : float, optional
        Bit depth [m]; None for the model's (a model given) or the case's own.

    Returns
    -------
    case : drillwave.case.Case
    bit_depth_m : float or None
        ``bit_depth_m``, else the model's bit depth, else None (the case's operating point).

    Raises
    ------
    InputError
        A model with another bit depth than ``bit_depth_m`` (``parameter="bit_depth_m"``).
    """
    if isinstance(case_or_model, StringModel):
        model = as_model(case_or_model, bit_depth_m=bit_depth_m, motion=case_or_model.motion)
        return model.case, model.bit_depth_m
    return as_case(case_or_model), bit_depth_m
