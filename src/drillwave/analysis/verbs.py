"""Command-line verbs and report entries of the frequency-domain analyses.

``modes``, ``bounce``, ``spectra`` and ``aot`` (CONTRACT.md); each calls the analysis'
``*_for_case`` function and prints its JSON or a short human summary.
"""

from __future__ import annotations

from collections.abc import Callable

from drillwave.errors import InputError


def _float_list(text: str | None, option: str) -> list[float] | None:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(
            f"'{text}' is not a list of numbers", file="<command line>", where=option
        ) from None
    if not values:
        raise InputError("give at least one number", file="<command line>", where=option)
    return values


def _depths_si(case, text: str | None, option: str) -> list[float] | None:
    """Depths from the command line in the case's length unit (ft or m) to metres."""
    from drillwave.units import to_si

    values = _float_list(text, option)
    if values is None:
        return None
    return [to_si(v, "length", case.units) for v in values]


def register(sub, common, emit, save_figure, case_and_grid) -> None:
    """Add the frequency-domain verbs to the ``drillwave`` parser."""
    p = sub.add_parser("modes", help="natural frequencies and mode shapes")
    p.add_argument("case")
    p.add_argument("--motion", choices=("axial", "torsional"), default="axial")
    p.add_argument(
        "--top",
        choices=("fixed", "free", "rig"),
        default=None,
        help="top boundary (default: rig for axial if the case has one, else fixed)",
    )
    p.add_argument(
        "--bit",
        choices=("free", "fixed", "rock"),
        default=None,
        help="bit boundary (default: rock for axial if the bit has a spring, else free)",
    )
    p.add_argument("--count", type=int, default=5, help="number of modes (default 5)")
    common(p)

    def run_modes(args) -> None:
        from drillwave.analysis.modes import modes_for_case
        from drillwave.case import load_case

        if args.count < 1:
            raise InputError("--count must be at least 1", file="<command line>", where="--count")
        case = load_case(args.case)
        result = modes_for_case(
            case, motion=args.motion, top=args.top, bit=args.bit, count=args.count
        )

        def human() -> str:
            freqs = result.to_json()["frequencies_hz"]
            return "\n".join(
                [f"{case.name}: {args.motion} natural frequencies [Hz]"]
                + [f"  {i + 1:3d}  {f:10.4f}" for i, f in enumerate(freqs)]
            )

        emit(args, result.to_json(), human)
        save_figure(result, args, "modes")

    p.set_defaults(func=run_modes)

    p = sub.add_parser("bounce", help="bit-bounce phase diagram against surface RPM")
    p.add_argument("case")
    p.add_argument("--rpm-min", type=float, default=None)
    p.add_argument("--rpm-max", type=float, default=None)
    p.add_argument("--points", type=int, default=500, help="RPM points (default 500)")
    p.add_argument(
        "--levels",
        default=None,
        help="constant damping levels [N·s/m²], e.g. '50,100,200' (default: case)",
    )
    p.add_argument(
        "--collar-lengths",
        default=None,
        help="lengths of collar between shock sub and bit (case length unit): "
        "one curve each (Fig. 4.8) instead of damping levels",
    )
    common(p)

    def run_bounce(args) -> None:
        from drillwave.analysis.bounce import bounce_for_case
        from drillwave.case import load_case

        case = load_case(args.case)
        result = bounce_for_case(
            case,
            rpm_min=args.rpm_min,
            rpm_max=args.rpm_max,
            n_rpm=args.points,
            levels=_float_list(args.levels, "--levels"),
            shock_sub_collar_lengths_m=_depths_si(case, args.collar_lengths, "--collar-lengths"),
        )

        def human() -> str:
            data = result.to_json()
            windows = ", ".join(f"{lo:.0f}-{hi:.0f}" for lo, hi in data["unsafe_rpm"]) or "none"
            return (
                f"{case.name}: {len(data['rpm'])} RPM points, curves "
                f"{', '.join(data['phase_deg'])}; bounce-prone RPM windows: {windows}"
            )

        emit(args, result.to_json(), human)
        save_figure(result, args, "bounce")

    p.set_defaults(func=run_bounce)

    p = sub.add_parser("spectra", help="response at a sensor against frequency and bit depth")
    p.add_argument("case")
    p.add_argument(
        "--sensor", default="bit", help="bit, surface, or a sensor MD in the case's length unit"
    )
    p.add_argument("--motion", choices=("axial", "torsional"), default="axial")
    p.add_argument("--depths", default=None, help="bit depths (case length unit), e.g. '8000,9000'")
    common(p)

    def run_spectra(args) -> None:
        from drillwave.analysis.spectra import spectra_for_case
        from drillwave.case import load_case
        from drillwave.units import to_si

        case = load_case(args.case)
        sensor: object = args.sensor
        if sensor not in ("bit", "surface"):
            try:
                sensor = to_si(float(sensor), "length", case.units)
            except ValueError:
                raise InputError(
                    f"'{args.sensor}' is not bit, surface or an MD",
                    file="<command line>",
                    where="--sensor",
                ) from None
        result = spectra_for_case(
            case,
            sensor=sensor,
            motion=args.motion,
            bit_depths_m=_depths_si(case, args.depths, "--depths"),
        )

        def human() -> str:
            data = result.to_json()
            return (
                f"{case.name}: {len(data['bit_depth_m'])} bit depths × "
                f"{len(data['frequency_hz'])} frequencies at sensor {data['sensor']}"
            )

        emit(args, result.to_json(), human)
        save_figure(result, args, "spectra")

    p.set_defaults(func=run_spectra)

    p = sub.add_parser("aot", help="axial-oscillation-tool placement map")
    p.add_argument("case")
    p.add_argument("--depths", default=None, help="bit depths (case length unit)")
    p.add_argument(
        "--distances", default=None, help="AOT distances from the bit (case length unit)"
    )
    common(p)

    def run_aot(args) -> None:
        from drillwave.analysis.aot import aot_placement_for_case
        from drillwave.case import load_case

        case = load_case(args.case)
        result = aot_placement_for_case(
            case,
            bit_depths_m=_depths_si(case, args.depths, "--depths"),
            aot_distances_m=_depths_si(case, args.distances, "--distances"),
        )

        def human() -> str:
            data = result.to_json()
            best = max(max(row) for row in data["dynamic_fraction"])
            return (
                f"{case.name}: placement map {len(data['bit_depth_m'])} depths × "
                f"{len(data['aot_distance_m'])} distances; best dynamic fraction {best:.2f}"
            )

        emit(args, result.to_json(), human)
        save_figure(result, args, "aot")

    p.set_defaults(func=run_aot)


def report_analyses(not_applicable: type[Exception]) -> list:
    """Report entries for the frequency-domain analyses that apply to a case."""
    from drillwave.report import Analysis

    def modes(case):
        from drillwave.analysis.modes import modes_for_case

        return modes_for_case(case, motion="axial")

    def torsional_modes(case):
        from drillwave.analysis.modes import modes_for_case

        return modes_for_case(case, motion="torsional")

    def bounce(case):
        from drillwave.analysis.bounce import bounce_for_case

        if case.rig is None or case.bit is None or case.bit.lobes is None:
            raise not_applicable("bit bounce needs a rig section and a bit with lobes")
        return bounce_for_case(case)

    def spectra(case):
        from drillwave.analysis.spectra import spectra_for_case

        return spectra_for_case(case, sensor="bit")

    def has_aot(case):
        from drillwave.analysis.setup import aot_components

        if not aot_components(case):
            raise not_applicable("the case has no AOT")

    def aot_response(case):
        from drillwave.analysis.aot import aot_response_for_case

        has_aot(case)
        return aot_response_for_case(case)

    def aot_placement(case):
        from drillwave.analysis.aot import aot_placement_for_case

        has_aot(case)
        return aot_placement_for_case(case)

    entries: list[tuple[str, str, Callable]] = [
        ("modes-axial", "Axial natural frequencies and mode shapes", modes),
        ("modes-torsional", "Torsional natural frequencies and mode shapes", torsional_modes),
        ("bounce", "Bit-bounce phase diagram against surface RPM (Shor 2016 Fig. 4.7)", bounce),
        ("spectra", "Response near the bit against frequency and bit depth (Fig. 4.12)", spectra),
        ("aot-response", "AOT response along the string (Fig. 4.3/4.21)", aot_response),
        ("aot-placement", "AOT placement map (Fig. 4.4/4.23)", aot_placement),
    ]
    return [Analysis(name, title, run) for name, title, run in entries]
