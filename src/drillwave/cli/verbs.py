"""The pieces of the verb table (:mod:`drillwave.cli.table`): :class:`Option`, :class:`Argument`,
:class:`Variant`, :class:`Verb` and the output options every verb takes. They live apart from the
table so that a verb defined in its own module (``image``) can use them without importing the
table that lists it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from drillwave.cli import parse
from drillwave.cli.parse import CLI
from drillwave.errors import InputError

UNIT_CHOICES = ("si", "oilfield")
"""Values of ``--units``."""


@dataclass(frozen=True)
class Option:
    """One option of a verb and the API parameter it sets.

    Attributes
    ----------
    flags : str or tuple of str
        ``"--count"``, or ``("-o", "--output")``; the last is the long name.
    parameter : str or None
        Keyword argument of the verb's function that the option sets; None for an option of
        the command line itself (the output options, a :class:`Variant`'s switch).
    parse : drillwave.cli.parse.CaseParser, optional
        Called with the text and the loaded case once argparse has run (``parse.number``,
        ``parse.integer``, ``parse.lengths`` ...); its errors are reported under the option.
        None: the text (or the choice) as it is. A bare ``int``/``float`` is refused (argparse's
        ``float`` takes ``inf`` and ``nan``).
    help : str
        Help text.
    choices : tuple, optional
        Allowed values.
    required : bool
        argparse refuses the command line without it.
    missing : str, optional
        Message of the error when the option is left out (checked before any work).
    action : str, optional
        ``"store_true"`` for a switch.
    nargs, const : optional
        As argparse's (``nargs="?"`` with a ``const`` for an option whose value is optional).
    metavar : str, optional
        Name of the value in the help.
    """

    flags: str | tuple[str, ...]
    parameter: str | None = None
    parse: Callable | None = None
    help: str = ""
    choices: tuple | None = None
    required: bool = False
    missing: str | None = None
    action: str | None = None
    nargs: str | None = None
    const: object = None
    metavar: str | None = None

    def __post_init__(self):
        if self.parse is not None and not isinstance(self.parse, parse.CaseParser):
            raise TypeError(
                f"{self.flag}: parse must be a drillwave.cli.parse parser (a CaseParser), "
                f"not {self.parse!r}"
            )

    @property
    def names(self) -> tuple[str, ...]:
        """All flags of the option."""
        return (self.flags,) if isinstance(self.flags, str) else tuple(self.flags)

    @property
    def flag(self) -> str:
        """The option's name in errors: its first flag (``-o``, ``--count``)."""
        return self.names[0]

    @property
    def dest(self) -> str:
        """The argparse destination: the long name without dashes (``bit_depths``)."""
        return self.names[-1].lstrip("-").replace("-", "_")

    @property
    def parses_with_case(self) -> bool:
        """Whether :attr:`parse` runs after the case is loaded (every parser does)."""
        return isinstance(self.parse, parse.CaseParser)

    @property
    def converts(self) -> bool:
        """Whether :attr:`parse` converts the text from the case's units to SI."""
        return self.parses_with_case and self.parse.converts


@dataclass(frozen=True)
class Argument:
    """The positional argument of a verb.

    Attributes
    ----------
    name : str
        Its name in the usage line (``case``, ``file``).
    parameter : str
        The API parameter it is passed as.
    help : str
        Help text.
    is_case : bool
        A case file or embedded case name: the command line loads it first (the option parsers
        read its unit system, errors name its file) and passes the case.
    """

    name: str
    parameter: str
    help: str
    is_case: bool = True


@dataclass(frozen=True)
class Variant:
    """Another API function a verb calls when one of its options is given.

    Attributes
    ----------
    flag : str
        The option that switches (``--formations``).
    api : callable
        The function called instead. An option given that sets none of its parameters is an
        error (``--bit-depths: does not apply with --formations``); so is an option given
        without the switch that only this function takes (``applies only with ...``).
    why : mapping of str to str
        Flag → why it does not apply with this variant, added to that error
        (``--motion: does not apply with --formations: the formation response is axial
        ...``).
    """

    flag: str
    api: Callable
    why: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Verb:
    """One ``drillwave`` verb.

    Attributes
    ----------
    name : str
        The verb as typed (``torque-drag``).
    api : callable
        The public function it calls; its result is printed with ``summary()`` or
        ``to_json()``.
    help : str
        One line for ``drillwave --help``.
    argument : Argument, optional
        The positional argument.
    options : tuple of Option
        The verb's own options (the output options are added to every verb).
    variants : tuple of Variant
        Other functions called when an option is given.
    combine : mapping of str to callable
        For a parameter that several options set: ``combine[parameter](values)`` with
        ``values`` the parsed values by flag of those given.
    exclusive : tuple of tuple of str
        Groups of flags of which at most one may be given (``--sensor``, ``--sensor-md``,
        ``--sensor-from-bit``: three ways to place one sensor).
    figure : bool
        ``-o PATH`` writes ``result.plot()`` (the verbs whose ``-o`` is not a folder). A verb
        without a figure that does not declare ``-o`` itself refuses ``-o``.
    keywords : callable, optional
        ``keywords(args) -> dict``: arguments the command line passes that no option sets
        (``progress`` of ``report``).
    figure_kinds : tuple of str
        The figures ``result.plot(kind=...)`` draws when there are several (the first is the
        default); the verb then takes the command line's ``--figure KIND``, which chooses the
        one ``-o`` writes.
    """

    name: str
    api: Callable
    help: str
    argument: Argument | None = None
    options: tuple[Option, ...] = ()
    variants: tuple[Variant, ...] = ()
    combine: Mapping[str, Callable] = field(default_factory=dict)
    exclusive: tuple[tuple[str, ...], ...] = ()
    figure: bool = True
    keywords: Callable | None = None
    figure_kinds: tuple[str, ...] = ()

    @property
    def flags(self) -> set[str]:
        """Every flag the verb declares itself."""
        return {name for option in self.options for name in option.names}

    def all_options(self) -> tuple[Option, ...]:
        """The verb's options and the output options it does not declare itself.

        Returns
        -------
        tuple of Option
        """
        own = self.flags
        common = tuple(o for o in COMMON_OPTIONS if not own.intersection(o.names))
        if self.figure_kinds:
            kinds = ", ".join(self.figure_kinds)
            common += (
                Option(
                    "--figure",
                    choices=self.figure_kinds,
                    help=f"the figure -o writes: {kinds} (default {self.figure_kinds[0]})",
                ),
            )
        return self.options + common

    def api_for(self, given: set[str]) -> Callable:
        """The function to call for the options given (a variant's when its flag is given).

        Parameters
        ----------
        given : set of str
            Flags (first names) of the options given on the command line.

        Returns
        -------
        callable
        """
        for variant in self.variants:
            if variant.flag in given:
                return variant.api
        return self.api

    def check_given(self, given: set[str]) -> None:
        """Refuse options that do not apply to the function called, and exclusive options
        given together.

        Parameters
        ----------
        given : set of str
            Flags (first names) of the options given on the command line.

        Raises
        ------
        InputError
            At ``<command line>:<flag>``: an option whose parameter the function called
            (:meth:`api_for`) does not take, or the second option given of an
            :attr:`exclusive` group.
        """
        api = self.api_for(given)
        chosen = next((v.flag for v in self.variants if v.api is api), None)
        for option in self.options:
            if option.parameter is None or option.flag not in given:
                continue
            if _takes(api, option.parameter):
                continue
            if chosen is not None:
                message = f"does not apply with {chosen}"
                reason = next(v for v in self.variants if v.flag == chosen).why.get(option.flag)
                if reason:
                    message = f"{message}: {reason}"
            else:
                switches = [v.flag for v in self.variants if _takes(v.api, option.parameter)]
                message = (
                    f"applies only with {' or '.join(switches)}"
                    if switches
                    else f"does not apply to {self.name}"
                )
            raise InputError(message, file=CLI, where=option.flag)
        for group in self.exclusive:
            used = [flag for flag in group if flag in given]
            if len(used) > 1:
                choices = f"{', '.join(group[:-1])} or {group[-1]}"
                raise InputError(
                    f"cannot be given with {used[0]}: give one of {choices}",
                    file=CLI,
                    where=used[1],
                )

    def flag_for(self, parameter: str, given: set[str] = frozenset()) -> str | None:
        """The option reported for an error about ``parameter``.

        Parameters
        ----------
        parameter : str
            A keyword argument of the verb's function.
        given : set of str
            Flags given on the command line: of several options that set the parameter, the
            last one given (in table order), else the first.

        Returns
        -------
        str or None
            None when no option sets the parameter.
        """
        setters = [o.flag for o in self.options if o.parameter == parameter]
        if not setters:
            return None
        used = [flag for flag in setters if flag in given]
        return (used or setters)[-1 if used else 0]

    def parameters(self) -> set[str]:
        """Names of the parameters of :attr:`api` and of every variant's function.

        Returns
        -------
        set of str
        """
        names: set[str] = set()
        for function in (self.api, *(v.api for v in self.variants)):
            names.update(inspect.signature(function).parameters)
        return names


def _takes(function: Callable, parameter: str) -> bool:
    """Whether ``function`` has a parameter ``parameter`` (or takes any keyword)."""
    parameters = inspect.signature(function).parameters
    return parameter in parameters or any(p.kind is p.VAR_KEYWORD for p in parameters.values())


COMMON_OPTIONS = (
    Option("--json", action="store_true", help="print one JSON object on stdout"),
    Option(
        "--units",
        choices=UNIT_CHOICES,
        help="units of human tables and figures (default: the case's unit system; si for "
        "survey files). JSON is always SI",
    ),
    Option(("-o", "--output"), metavar="PATH", help="figure file or output folder"),
)
"""Output options every verb takes (the command line's own, not the API's)."""
