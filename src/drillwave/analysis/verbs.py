"""Command-line verbs and report entries of the frequency-domain analyses.

``modes``, ``bounce``, ``spectra``, ``aot`` (CONTRACT.md), ``attenuation`` and ``recorder``;
each calls the analysis' ``*_for_case`` function and prints its JSON or a short summary.
Option names are the ones the analyses name in their errors (``--sensor-md``, ``--bit-depths``
...). Lengths on the command line are numbers in the case's length unit (ft for an oilfield
case) or quantities with a unit (``"900 m"``); lists are comma-separated.
"""

from __future__ import annotations

from collections.abc import Callable

from drillwave.errors import InputError

_CLI = "<command line>"


def _lengths(case, text: str | None, option: str) -> list[float] | None:
    """A comma-separated list of lengths to metres (bare numbers in the case's unit)."""
    from drillwave.units import to_si

    if text is None:
        return None
    values = []
    for item in (part.strip() for part in text.split(",")):
        if not item:
            raise InputError(f"'{text}' has an empty item", file=_CLI, where=option)
        try:
            value: object = float(item)
        except ValueError:
            value = item
        try:
            values.append(to_si(value, "length", case.units))
        except InputError as exc:
            raise InputError(exc.message, file=_CLI, where=option) from None
    return values


def _length(case, text: str | None, option: str) -> float | None:
    values = _lengths(case, text, option)
    if values is None:
        return None
    if len(values) != 1:
        raise InputError("give one length", file=_CLI, where=option)
    return values[0]


def _numbers(text: str | None, option: str) -> list[float] | None:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise InputError(
            f"'{text}' is not a comma-separated list of numbers", file=_CLI, where=option
        ) from None
    return values


def _stiffnesses(case, text: str) -> dict[str, float] | None:
    """``'soft=1e8,hard=5e9'`` to {name: N/m} (bare numbers in the case's stiffness unit)."""
    from drillwave.units import to_si

    if not text:
        return None
    out: dict[str, float] = {}
    for item in text.split(","):
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise InputError(f"'{item}' is not name=stiffness", file=_CLI, where="--formations")
        try:
            number: object = float(value)
        except ValueError:
            number = value.strip()
        try:
            out[name.strip()] = to_si(number, "stiffness", case.units)
        except InputError as exc:
            raise InputError(exc.message, file=_CLI, where="--formations") from None
    return out


def register(sub, common, emit, save_figure, case_and_grid) -> None:
    """Add the frequency-domain verbs to the ``drillwave`` parser.

    Parameters
    ----------
    sub : argparse subparsers action
        From ``parser.add_subparsers()``; each verb is added with ``sub.add_parser``.
    common : callable
        ``common(parser)`` adds the options every verb shares (``--json``, ``--units``, ``-o``).
    emit : callable
        ``emit(args, payload, human)`` prints the JSON ``payload`` (``--json``) or the text of
        ``human()``.
    save_figure : callable
        ``save_figure(result, args, name)`` writes ``result.plot()`` where ``-o`` says.
    case_and_grid : callable
        ``case_and_grid(args) -> (Case, Grid)``; accepted for the registrar signature of
        :mod:`drillwave.cli`, not used by these verbs (they build their own grids).
    """
    from drillwave.case import load_case

    def verb(name: str, help_text: str, run: Callable, options: Callable) -> None:
        p = sub.add_parser(name, help=help_text)
        p.add_argument("case", help="case file or embedded case name")
        options(p)
        common(p)

        def handler(args) -> None:
            case = load_case(args.case)
            args.units = args.units or case.units
            result, human = run(case, args)
            save_figure(result, args, name)
            emit(args, result.to_json(), human)

        p.set_defaults(func=handler)

    def top_bit(p) -> None:
        p.add_argument(
            "--top",
            choices=("fixed", "free", "rig"),
            default=None,
            help="top boundary (default: rig for axial if the case has one)",
        )
        p.add_argument(
            "--bit",
            choices=("free", "fixed", "rock"),
            default=None,
            help="bit boundary (default: rock for axial if the bit has a spring)",
        )

    # modes ------------------------------------------------------------------------------
    def modes_options(p) -> None:
        p.add_argument("--motion", choices=("axial", "torsional"), default="axial")
        top_bit(p)
        p.add_argument("--count", type=int, default=5, help="number of modes (default 5)")

    def modes_run(case, args):
        from drillwave.analysis.modes import modes

        result = modes(case, motion=args.motion, top=args.top, bit=args.bit, count=args.count)
        freqs = result.to_json()["frequencies_hz"]
        return result, lambda: "\n".join(
            [f"{case.name}: {args.motion} natural frequencies [Hz]"]
            + [f"  {i + 1:3d}  {f:10.4f}" for i, f in enumerate(freqs)]
        )

    verb("modes", "natural frequencies and mode shapes", modes_run, modes_options)

    # bounce -----------------------------------------------------------------------------
    def bounce_options(p) -> None:
        p.add_argument("--rpm-min", type=float, default=None, help="default 20")
        p.add_argument("--rpm-max", type=float, default=None, help="default 250")
        p.add_argument("--n-rpm", type=int, default=500, help="RPM points (default 500)")
        p.add_argument(
            "--threshold",
            type=float,
            default=90.0,
            help="phase above which the bit is bounce-prone [deg] (default 90)",
        )
        p.add_argument(
            "--levels",
            default=None,
            help="constant damping levels [N·s/m²], e.g. '25,50,100' (default: "
            "the case's damping.levels)",
        )
        p.add_argument(
            "--collar-lengths",
            default=None,
            help="lengths of collar between shock sub and bit, one curve each (Fig. 4.8)",
        )

    def bounce_run(case, args):
        from drillwave.analysis.bounce import bounce

        result = bounce(
            case,
            rpm_min=args.rpm_min,
            rpm_max=args.rpm_max,
            n_rpm=args.n_rpm,
            threshold_deg=args.threshold,
            levels=_numbers(args.levels, "--levels"),
            shock_sub_collar_lengths_m=_lengths(case, args.collar_lengths, "--collar-lengths"),
        )
        data = result.to_json()
        windows = ", ".join(f"{lo:.0f}-{hi:.0f}" for lo, hi in data["unsafe_rpm"]) or "none"
        return (
            result,
            lambda: (
                f"{case.name}: {len(data['rpm'])} RPM points, curves "
                f"{', '.join(data['phase_deg'])}; bounce-prone surface RPM: "
                f"{windows}"
            ),
        )

    verb("bounce", "bit-bounce phase diagram against surface RPM", bounce_run, bounce_options)

    # spectra ----------------------------------------------------------------------------
    def frequency_grid(p) -> None:
        p.add_argument("--fmin", type=float, default=None, help="lowest frequency [Hz]")
        p.add_argument("--fmax", type=float, default=None, help="highest frequency [Hz]")
        p.add_argument("--df", type=float, default=None, help="frequency step [Hz]")

    def frequencies(args):
        import numpy as np

        if args.fmin is None and args.fmax is None and args.df is None:
            return None
        fmin = 0.5 if args.fmin is None else args.fmin
        fmax = 100.0 if args.fmax is None else args.fmax
        df = 0.1 if args.df is None else args.df
        if not (0 < fmin < fmax) or df <= 0:
            raise InputError("need 0 < --fmin < --fmax and --df > 0", file=_CLI, where="--fmin")
        from drillwave.analysis.spectra import MAX_FREQUENCIES

        count = int((fmax - fmin) / df) + 1
        if count > MAX_FREQUENCIES:
            raise InputError(
                f"{count} frequencies is more than the {MAX_FREQUENCIES} allowed; use a larger "
                "--df or a narrower band",
                file=_CLI,
                where="--df",
            )
        return np.arange(fmin, fmax + 0.5 * df, df)

    def spectra_options(p) -> None:
        p.add_argument(
            "--sensor",
            choices=("bit", "surface"),
            default="bit",
            help="sensor at the bit (default) or at surface",
        )
        p.add_argument("--sensor-md", default=None, help="a sensor at this MD instead")
        p.add_argument(
            "--sensor-from-bit",
            default=None,
            help="a sensor this far above the bit instead (moves with it)",
        )
        p.add_argument("--motion", choices=("axial", "torsional"), default="axial")
        p.add_argument(
            "--quantity", choices=("acceleration", "displacement", "force"), default="acceleration"
        )
        p.add_argument("--bit-depths", default=None, help="bit depths, e.g. '8000,9000'")
        p.add_argument(
            "--formations",
            nargs="?",
            const="",
            default=None,
            help="response by formation instead of by depth: 'soft=1e8,hard=5e9' bit-rock "
            "springs (case stiffness unit), or no value for soft/medium/hard defaults",
        )
        frequency_grid(p)

    def spectra_run(case, args):
        from drillwave.analysis.spectra import formation_spectra, spectra

        sensor: object = args.sensor
        if args.sensor_md is not None:
            sensor = _length(case, args.sensor_md, "--sensor-md")
        if args.formations is not None:
            result = formation_spectra(
                case,
                stiffnesses_n_per_m=_stiffnesses(case, args.formations),
                sensor=sensor,
                sensor_from_bit_m=_length(case, args.sensor_from_bit, "--sensor-from-bit"),
                quantity=args.quantity,
                frequency_hz=frequencies(args),
            )
            data = result.to_json()
            return (
                result,
                lambda: (
                    f"{case.name}: {args.quantity} at {sensor} for formations "
                    f"{', '.join(str(k) for k in data.get('stiffness_n_per_m', {}))}"
                ),
            )
        result = spectra(
            case,
            sensor=sensor,
            sensor_from_bit_m=_length(case, args.sensor_from_bit, "--sensor-from-bit"),
            motion=args.motion,
            quantity=args.quantity,
            bit_depths_m=_lengths(case, args.bit_depths, "--bit-depths"),
            frequency_hz=frequencies(args),
        )
        data = result.to_json()
        return (
            result,
            lambda: (
                f"{case.name}: {len(data['bit_depth_m'])} bit depths × "
                f"{len(data['frequency_hz'])} frequencies, {data['quantity']} "
                f"at {data['sensor']}"
            ),
        )

    verb(
        "spectra",
        "response at a sensor against frequency and bit depth",
        spectra_run,
        spectra_options,
    )

    # aot --------------------------------------------------------------------------------
    def aot_options(p) -> None:
        p.add_argument("--bit-depths", default=None, help="bit depths, comma-separated")
        p.add_argument(
            "--aot-distances", default=None, help="AOT distances from the bit, comma-separated"
        )
        p.add_argument(
            "--force",
            type=float,
            default=None,
            help="AOT force amplitude [N] instead of the case's",
        )
        p.add_argument(
            "--move",
            choices=("source", "with_shock_sub"),
            default=None,
            help="move the force alone, or the force with its shock sub",
        )
        p.add_argument(
            "--aot-index",
            type=int,
            default=None,
            help="which AOT (its index in the string list) when the case has several",
        )

    def aot_run(case, args):
        from drillwave.analysis.aot import aot

        result = aot(
            case,
            bit_depths_m=_lengths(case, args.bit_depths, "--bit-depths"),
            aot_distances_m=_lengths(case, args.aot_distances, "--aot-distances"),
            force_n=args.force,
            move=args.move,
            aot_index=args.aot_index,
        )
        data = result.to_json()
        best = max(max(row) for row in data["dynamic_fraction"])
        return (
            result,
            lambda: (
                f"{case.name}: placement map {len(data['bit_depth_m'])} depths"
                f" × {len(data['aot_distance_m'])} distances; best dynamic "
                f"fraction {best:.2f}"
            ),
        )

    verb("aot", "axial-oscillation-tool placement map", aot_run, aot_options)

    # attenuation ------------------------------------------------------------------------
    def attenuation_options(p) -> None:
        p.add_argument("--upper-sensor", required=True, help="upper sensor's distance above bit")
        p.add_argument("--lower-sensor", required=True, help="lower sensor's distance above bit")
        p.add_argument(
            "--frequency", type=float, default=None, help="[Hz] (default: the AOT's frequency)"
        )
        p.add_argument("--source", choices=("bit", "aot"), default="bit")
        p.add_argument("--bit-depths", default=None, help="bit depths, comma-separated")
        p.add_argument(
            "--friction-scales",
            default=None,
            help="multipliers of the Coulomb damping, one curve each (1,2,4,8)",
        )
        top_bit(p)

    def attenuation_run(case, args):
        from drillwave.analysis.attenuation import DEFAULT_FRICTION_SCALES, attenuation

        scales = _numbers(args.friction_scales, "--friction-scales")
        result = attenuation(
            case,
            upper_sensor_from_bit_m=_length(case, args.upper_sensor, "--upper-sensor"),
            lower_sensor_from_bit_m=_length(case, args.lower_sensor, "--lower-sensor"),
            frequency_hz=args.frequency,
            source=args.source,
            bit_depths_m=_lengths(case, args.bit_depths, "--bit-depths"),
            friction_scales=DEFAULT_FRICTION_SCALES if scales is None else scales,
            top=args.top,
            bit=args.bit,
        )
        data = result.to_json()
        return (
            result,
            lambda: (
                f"{case.name}: attenuation Z_U/L at "
                f"{len(data['bit_depth_m'])} bit depths, curves "
                f"{', '.join(data['attenuation'])}"
            ),
        )

    verb(
        "attenuation",
        "attenuation between two sensors against bit depth (eq. 4.20)",
        attenuation_run,
        attenuation_options,
    )

    # recorder ---------------------------------------------------------------------------
    def recorder_options(p) -> None:
        p.add_argument(
            "--recorder-from-aot",
            required=True,
            help="recorder's distance above the AOT (negative: below)",
        )
        p.add_argument("--bit-depths", default=None, help="bit depths, comma-separated")
        top_bit(p)

    def recorder_run(case, args):
        from drillwave.analysis.attenuation import recorder

        result = recorder(
            case,
            recorder_from_aot_m=_length(case, args.recorder_from_aot, "--recorder-from-aot"),
            bit_depths_m=_lengths(case, args.bit_depths, "--bit-depths"),
            top=args.top,
            bit=args.bit,
        )
        data = result.to_json()
        return (
            result,
            lambda: (
                f"{case.name}: AOT acceleration at the recorder, "
                f"max {max(data['acceleration_g']):.3f} g over "
                f"{len(data['bit_depth_m'])} bit depths"
            ),
        )

    verb(
        "recorder",
        "acceleration an AOT produces at a recorder as it moves (Fig. 4.24)",
        recorder_run,
        recorder_options,
    )


def report_analyses(not_applicable: type[Exception]) -> list:
    """Report entries for the frequency-domain analyses that apply to a case.

    Parameters
    ----------
    not_applicable : type of Exception
        Raised by an entry's ``run(case)`` when the analysis does not apply to the case (no
        rig, no AOT ...); :func:`drillwave.report.write_report` passes its ``NotApplicable``
        and lists such analyses as skipped.

    Returns
    -------
    list of drillwave.report.Analysis
    """
    from drillwave.report import Analysis

    def modes(case):
        from drillwave.analysis.modes import modes

        return modes(case, motion="axial")

    def torsional_modes(case):
        from drillwave.analysis.modes import modes

        return modes(case, motion="torsional")

    def bounce(case):
        from drillwave.analysis.bounce import bounce

        if case.rig is None or case.bit is None or case.bit.lobes is None:
            raise not_applicable("bit bounce needs a rig section and a bit with lobes")
        return bounce(case)

    def spectra(case):
        from drillwave.analysis.spectra import spectra

        return spectra(case, sensor="bit")

    def formations(case):
        from drillwave.analysis.spectra import formation_spectra

        return formation_spectra(case)

    def has_aot(case):
        from drillwave.analysis.setup import aot_components

        if not aot_components(case):
            raise not_applicable("the case has no AOT")

    def aot_response(case):
        from drillwave.analysis.aot import aot_response

        has_aot(case)
        return aot_response(case)

    def aot_placement(case):
        from drillwave.analysis.aot import aot

        has_aot(case)
        return aot(case)

    def aot_benefit(case):
        from drillwave.analysis.aot import aot_benefit

        has_aot(case)
        return aot_benefit(case)

    entries: list[tuple[str, str, Callable]] = [
        ("modes-axial", "Axial natural frequencies and mode shapes", modes),
        ("modes-torsional", "Torsional natural frequencies and mode shapes", torsional_modes),
        ("bounce", "Bit-bounce phase diagram against surface RPM (Shor 2016 Fig. 4.7)", bounce),
        ("spectra", "Response near the bit against frequency and bit depth (Fig. 4.12)", spectra),
        ("formations", "Response near the bit by formation stiffness (Fig. 4.13-4.14)", formations),
        ("aot-response", "AOT response along the string (Fig. 4.3/4.21)", aot_response),
        ("aot-placement", "AOT placement map (Fig. 4.4/4.23)", aot_placement),
        (
            "aot-benefit",
            "What the AOT buys: sliding hookload and WOB with and without it",
            aot_benefit,
        ),
    ]
    return [Analysis(name, title, run) for name, title, run in entries]
