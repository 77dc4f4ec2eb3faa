"""The verb table: every ``drillwave`` verb, the public function it calls and its options.

A :class:`Verb` is the API function it calls (``drillwave.modes`` ...), its positional
argument and its :class:`Option` s; each option names the keyword argument of that function it
sets (``--count`` sets ``count``, ``--bit-depths`` sets ``bit_depths_m``) and how its text is
parsed (a parser of :mod:`drillwave.cli.parse`: a finite number, a whole number, lengths in the
case's units). The command line builds its argparse parser from this table, calls the function
with the options given (options left out take the function's defaults), and reports an
:class:`~drillwave.errors.InputError` about a parameter under the option that sets it. An
option the function called does not take (one of another :class:`Variant`) is refused, never
dropped; so are two options of one :attr:`Verb.exclusive` group given together.

Every verb also takes the output options :data:`COMMON_OPTIONS` (``--json``, ``--units``,
``-o``), which are the command line's own, unless the verb declares an option with the same flag
(``report`` and ``demo`` pass ``-o`` and ``--units`` on as ``folder`` and ``units``).
"""

from __future__ import annotations

from drillwave import (
    aot,
    attenuation,
    bounce,
    check,
    compare_controllers,
    controllers,
    demo,
    demo_cases,
    formation_spectra,
    mobility,
    modes,
    recorder,
    report,
    simulate,
    spectra,
    survey,
    torque_drag,
)
from drillwave.cli import parse
from drillwave.cli.image_verb import IMAGE_VERB
from drillwave.cli.verbs import COMMON_OPTIONS, UNIT_CHOICES, Argument, Option, Variant, Verb
from drillwave.limits import MAX_RPM_POINTS
from drillwave.reporting import DEMO_CASES

CASE = Argument("case", "case", "case file or embedded case name")

_TOP = Option(
    "--top",
    parameter="top",
    choices=("fixed", "free", "rig"),
    help="top boundary (default: rig for axial if the case has one, else fixed)",
)
_BIT = Option(
    "--bit",
    parameter="bit",
    choices=("free", "fixed", "rock"),
    help="bit boundary (default: rock for axial if the bit has a spring, else free)",
)


_MOTION = Option(
    "--motion",
    parameter="motion",
    choices=("axial", "torsional"),
    help="axial (default) or torsional",
)
_BIT_DEPTHS = Option(
    "--bit-depths",
    parameter="bit_depths_m",
    parse=parse.lengths,
    help="bit depths, comma-separated (case length unit, or '2500 m')",
)
_FREQUENCY_GRID = (
    Option(
        "--fmin",
        parameter="frequency_hz",
        parse=parse.quantity("frequency"),
        help="lowest frequency [Hz, or with a unit]",
    ),
    Option(
        "--fmax",
        parameter="frequency_hz",
        parse=parse.quantity("frequency"),
        help="highest frequency [Hz, or with a unit]",
    ),
    Option(
        "--df",
        parameter="frequency_hz",
        parse=parse.quantity("frequency"),
        help="frequency step [Hz, or with a unit]",
    ),
)


def _progress(args) -> dict:
    return {"progress": not args.json}


VERBS: tuple[Verb, ...] = (
    Verb(
        "survey",
        survey,
        "minimum-curvature positions of a survey file",
        Argument("file", "path", "survey file (CSV/TSV, XLSX or WITSML XML)", is_case=False),
        (
            Option(
                "--depth-unit",
                parameter="depth_unit",
                choices=("m", "ft"),
                help="depth unit where the file's header does not say (default m)",
            ),
        ),
    ),
    Verb(
        "torque-drag",
        torque_drag,
        "soft-string torque and drag",
        CASE,
        (
            Option(
                "--bit-depth",
                parameter="bit_depth_m",
                parse=parse.length,
                help="bit depth (number in the case's length unit or '3000 m')",
            ),
        ),
    ),
    Verb("check", check, "validate a case and summarise it; -o draws the string as placed", CASE),
    Verb(
        "demo",
        demo,
        "reports of the demo cases (or --case); --list the cases",
        None,
        (
            Option("--list", action="store_true", help="print the embedded case names"),
            Option(
                "--case",
                parameter="case",
                help="embedded case name or case file (default: the demo cases "
                + ", ".join(DEMO_CASES)
                + ")",
            ),
            Option(
                "--units",
                parameter="units",
                choices=UNIT_CHOICES,
                help="units of the figures (default: each case's unit system); JSON is SI",
            ),
            Option(
                ("-o", "--output"),
                parameter="folder",
                metavar="DIR",
                help="output folder (default drillwave-demo)",
            ),
        ),
        variants=(Variant("--list", demo_cases),),
        figure=False,
        keywords=_progress,
    ),
    Verb(
        "report",
        report,
        "an HTML report with every analysis that applies",
        CASE,
        (
            Option(
                "--units",
                parameter="units",
                choices=UNIT_CHOICES,
                help="units of the figures (default: the case's unit system); JSON is SI",
            ),
            Option(
                ("-o", "--output"),
                parameter="folder",
                metavar="DIR",
                help="the folder to write",
                missing="report needs -o DIR (the folder to write)",
            ),
        ),
        figure=False,
        keywords=_progress,
    ),
    Verb(
        "modes",
        modes,
        "natural frequencies and mode shapes",
        CASE,
        (
            _MOTION,
            _TOP,
            _BIT,
            Option(
                "--count",
                parameter="count",
                parse=parse.integer,
                help="number of modes (default 5)",
            ),
        ),
    ),
    Verb(
        "bounce",
        bounce,
        "bit-bounce phase diagram against surface RPM",
        CASE,
        (
            Option(
                "--rpm-min",
                parameter="rpm_min",
                parse=parse.quantity("angular_velocity", to="rpm"),
                help="lowest surface speed [rpm, or with a unit] (default 20)",
            ),
            Option(
                "--rpm-max",
                parameter="rpm_max",
                parse=parse.quantity("angular_velocity", to="rpm"),
                help="highest surface speed [rpm, or with a unit] (default 250)",
            ),
            Option(
                "--n-rpm",
                parameter="n_rpm",
                parse=parse.whole_number(MAX_RPM_POINTS, "one frequency per RPM point"),
                help=f"RPM points (default 500, at most {MAX_RPM_POINTS})",
            ),
            Option(
                "--threshold",
                parameter="threshold_deg",
                parse=parse.quantity("angle", to="deg"),
                help="phase above which the bit is bounce-prone [deg] (default 90)",
            ),
            Option(
                "--levels",
                parameter="levels",
                parse=parse.quantities("damping_per_length"),
                help="constant damping levels [N·s/m², or with a unit], e.g. '25,50,100' or "
                "'1 lbf*s/ft^2' (default: the case's damping.levels)",
            ),
            Option(
                "--collar-lengths",
                parameter="shock_sub_collar_lengths_m",
                parse=parse.lengths,
                help="lengths of collar between shock sub and bit, one curve each (Fig. 4.8)",
            ),
        ),
    ),
    Verb(
        "spectra",
        spectra,
        "response at a sensor against frequency and bit depth",
        CASE,
        (
            Option(
                "--sensor",
                parameter="sensor",
                choices=("bit", "surface"),
                help="sensor at the bit (default) or at surface",
            ),
            Option(
                "--sensor-md",
                parameter="sensor",
                parse=parse.length,
                help="a sensor at this MD instead (not with --sensor or --sensor-from-bit)",
            ),
            Option(
                "--sensor-from-bit",
                parameter="sensor_from_bit_m",
                parse=parse.length,
                help="a sensor this far above the bit instead (moves with it)",
            ),
            _MOTION,
            Option(
                "--quantity",
                parameter="quantity",
                choices=("acceleration", "displacement", "force"),
                help="acceleration (default), displacement or force",
            ),
            Option(
                "--force",
                parameter="force_n",
                parse=parse.quantity("force"),
                help="axial force amplitude at the bit (case force unit, or '5 klbf'): the "
                "levels for that force; default a unit force, responses per N",
            ),
            Option(
                "--torque",
                parameter="torque_nm",
                parse=parse.quantity("torque"),
                help="with --motion torsional: torque amplitude at the bit (case torque unit, "
                "or '1000 ft-lbf'); default a unit torque, responses per N.m",
            ),
            _TOP,
            _BIT,
            _BIT_DEPTHS,
            Option(
                "--formations",
                parameter="stiffnesses_n_per_m",
                parse=parse.stiffnesses,
                nargs="?",
                const="",
                help="response by formation instead of by depth: 'soft=1e8,hard=5e9' bit-rock "
                "springs (case stiffness unit), or no value for soft/medium/hard defaults",
            ),
            Option(
                "--bit-depth",
                parameter="bit_depth_m",
                parse=parse.length,
                help="with --formations: the bit depth (default: the case's)",
            ),
            *_FREQUENCY_GRID,
        ),
        variants=(
            Variant(
                "--formations",
                formation_spectra,
                why={
                    "--motion": "the formation response is axial only (the formations are "
                    "axial bit-rock springs); leave --motion out",
                    "--torque": "the formation response is axial only; give --force",
                    "--bit": "each formation is its own bit-rock spring",
                    "--bit-depths": "the formation response is at one bit depth; give --bit-depth",
                },
            ),
        ),
        combine={"sensor": parse.sensor, "frequency_hz": parse.frequency_grid},
        exclusive=(("--sensor", "--sensor-md", "--sensor-from-bit"), ("--force", "--torque")),
    ),
    Verb(
        "aot",
        aot,
        "axial-oscillation-tool placement map",
        CASE,
        (
            _BIT_DEPTHS,
            Option(
                "--aot-distances",
                parameter="aot_distances_m",
                parse=parse.lengths,
                help="AOT distances from the bit, comma-separated",
            ),
            Option(
                "--force",
                parameter="force_n",
                parse=parse.quantity("force"),
                help="AOT force amplitude instead of the case's (case force unit, or '5 klbf')",
            ),
            Option(
                "--move",
                parameter="move",
                choices=("source", "with_shock_sub"),
                help="move the force alone, or the force with its shock sub",
            ),
            Option(
                "--aot-index",
                parameter="aot_index",
                parse=parse.integer,
                help="which AOT (its index in the string list) when the case has several",
            ),
            Option(
                "--criterion",
                parameter="criterion",
                choices=("stand", "element"),
                help="static-friction limit: over a reference length of string (stand, "
                "default) or per element as eq. 4.11 prints it (element, mesh-dependent)",
            ),
            Option(
                "--reference-length",
                parameter="reference_length_m",
                parse=parse.length,
                help="reference length of the stand criterion (default one stand of the top "
                "drill pipe)",
            ),
            Option(
                "--amplitude",
                parameter="amplitude",
                choices=("self_consistent", "fixed"),
                help="Coulomb amplitude: the string's own computed motion (self_consistent, "
                "default) or damping.axial_amplitude (fixed, Shor's 0.5 in)",
            ),
            Option(
                "--force-model",
                parameter="force_model",
                choices=("pair", "external"),
                help="the tool's force: a pair across the shock sub (pair, default when the "
                "shock sub moves with the tool) or eq. 4.6's point force (external)",
            ),
        ),
    ),
    Verb(
        "attenuation",
        attenuation,
        "attenuation between two sensors against bit depth (eq. 4.20)",
        CASE,
        (
            Option(
                "--upper-sensor",
                parameter="upper_sensor_from_bit_m",
                parse=parse.length,
                required=True,
                help="upper sensor's distance above bit",
            ),
            Option(
                "--lower-sensor",
                parameter="lower_sensor_from_bit_m",
                parse=parse.length,
                required=True,
                help="lower sensor's distance above bit",
            ),
            Option(
                "--frequency",
                parameter="frequency_hz",
                parse=parse.quantity("frequency"),
                help="[Hz, or with a unit] (default: the AOT's frequency)",
            ),
            Option(
                "--source",
                parameter="source",
                choices=("bit", "aot"),
                help="unit force at the bit (default) or the case's AOTs",
            ),
            _BIT_DEPTHS,
            Option(
                "--friction-scales",
                parameter="friction_scales",
                parse=parse.numbers,
                help="multipliers of the Coulomb damping, one curve each (1,2,4,8)",
            ),
            _TOP,
            _BIT,
        ),
    ),
    Verb(
        "recorder",
        recorder,
        "acceleration (peak and RMS) an AOT produces at a recorder as it moves (Fig. 4.24)",
        CASE,
        (
            Option(
                "--recorder-from-aot",
                parameter="recorder_from_aot_m",
                parse=parse.length,
                required=True,
                help="recorder's distance from the AOT: positive above the tool, negative "
                "below it (the dissertation's MWD, between the AOT and the bit, is below: "
                "negative)",
            ),
            Option(
                "--bit-depths",
                parameter="bit_depths_m",
                parse=parse.lengths,
                help="bit depths, comma-separated (case length unit, or '2500 m'); default 200 "
                "from 30 %% of the operating depth to it",
            ),
            _TOP,
            _BIT,
        ),
    ),
    Verb(
        "simulate",
        simulate,
        "time-domain torsional run with the top drive, controller and bit (Fig. 5.19-5.24)",
        CASE,
        (
            Option(
                "--controller",
                parameter="controller",
                help="a controllers entry of the case (default: its first)",
            ),
            Option(
                "--controllers",
                parameter="controllers",
                help="with --compare: controllers to compare, comma-separated (default: all)",
            ),
            Option(
                "--compare",
                parameter=None,
                action="store_true",
                help="run the controllers side by side over the same set point (120 s by "
                "default) and tabulate the stick-slip metrics",
            ),
            Option(
                "--duration",
                parameter="duration_s",
                parse=parse.quantity("time"),
                help="run length [s, or with a unit] (default 60 s; 120 s with --compare)",
            ),
            Option(
                "--bit",
                parameter="bit",
                choices=("on", "off"),
                help="on the rock (the case's bit_rock) or a free end (default: on when the "
                "case has bit_rock)",
            ),
            Option(
                "--rpm",
                parameter="speed_rad_s",
                parse=parse.quantity("angular_velocity"),
                help="final set-point speed [rpm, or with a unit] (default: operation.rpm)",
            ),
            Option(
                "--wob",
                parameter="wob_n",
                parse=parse.quantity("wob"),
                help="weight on bit [case's WOB unit, or with a unit] (default: operation.wob)",
            ),
            Option(
                "--setpoint",
                parameter="setpoint",
                choices=("step", "ramp"),
                help="set point from rest (default: the case's setpoint, else a 1 s ramp)",
            ),
            Option(
                "--probe-md",
                parameter="probe_md_m",
                parse=parse.lengths,
                help="measured depths to record speed and torque at, comma-separated",
            ),
            Option(
                "--window",
                parameter="window_s",
                parse=parse.numbers,
                metavar="START,END",
                help="window of the metrics [s] (default: the last quarter of the run)",
            ),
            Option(
                "--cell-length",
                parameter="cell_length_m",
                parse=parse.length,
                help="cell length of the wave solver (default: the case's element length)",
            ),
            Option(
                "--csv",
                parameter="csv_path",
                metavar="PATH",
                help="also write the time series as CSV",
            ),
        ),
        variants=(
            Variant(
                "--compare",
                compare_controllers,
                why={
                    "--controller": "--compare runs several; name them with --controllers",
                    "--probe-md": "the comparison records the bit and the top only",
                    "--csv": "the comparison writes no time series; run one controller",
                },
            ),
        ),
    ),
    Verb(
        "controllers",
        controllers,
        "top-drive reflectivity and sensitivity of the case's controllers against frequency "
        "(Fig. 5.36-5.37)",
        CASE,
        (
            Option(
                "--controllers",
                parameter="controllers",
                help="controllers to compare, comma-separated (default: all of the case's)",
            ),
            Option(
                "--fmin",
                parameter="fmin_hz",
                parse=parse.quantity("frequency"),
                help="lowest frequency [Hz, or with a unit] (default 0.01 Hz)",
            ),
            Option(
                "--fmax",
                parameter="fmax_hz",
                parse=parse.quantity("frequency"),
                help="highest frequency [Hz, or with a unit] (default 50 Hz)",
            ),
        ),
    ),
    Verb(
        "mobility",
        mobility,
        "drillstring mobility |w/T| at the bit against frequency and bit depth, with the top "
        "drive's Z_td at the surface (Fig. 5.27-5.35)",
        CASE,
        (
            Option(
                "--bit-depths",
                parameter="bit_depths_m",
                parse=parse.lengths,
                help="bit depths, comma-separated (case length unit, or '2500 m'); default 81 "
                "from 20 %% of the operating depth to it",
            ),
            Option(
                "--fmin",
                parameter="fmin_hz",
                parse=parse.quantity("frequency"),
                help="lowest frequency [Hz, or with a unit] (default 0.02 Hz)",
            ),
            Option(
                "--fmax",
                parameter="fmax_hz",
                parse=parse.quantity("frequency"),
                help="highest frequency [Hz, or with a unit] (default 5 Hz)",
            ),
            Option(
                "--df",
                parameter="df_hz",
                parse=parse.quantity("frequency"),
                help="a linear grid of this step [Hz, or with a unit] (default: 2000 "
                "frequencies spaced geometrically)",
            ),
            Option(
                "--controller",
                parameter="controller",
                help="a controllers entry of the case whose Z_td holds the top (default: its "
                "first)",
            ),
            Option(
                "--top",
                parameter="top",
                choices=("top_drive", "fixed", "free"),
                help="the top drive with --controller (default), a fixed top (ideal speed "
                "control) or a free top",
            ),
            Option(
                "--coulomb-regime",
                parameter="coulomb_regime",
                choices=("reversing", "from_operation"),
                help="regime of the wall friction's Coulomb equivalent (default: the case's "
                "damping.coulomb_regime)",
            ),
        ),
        figure_kinds=("depths", "spectrogram"),  # Fig. 5.27-5.30; Fig. 5.31-5.35
    ),
    IMAGE_VERB,
)
"""Every verb, in the order of ``drillwave --help``."""


__all__ = [
    "COMMON_OPTIONS",
    "VERBS",
    "Argument",
    "Option",
    "Variant",
    "Verb",
]
