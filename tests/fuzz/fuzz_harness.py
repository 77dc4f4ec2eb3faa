"""The fuzzing harness of the command line (issue 11): mutated inputs, each run in its own
process under a memory cap and a time bound, and the contract every run must keep.

The contract
------------
Whatever the input, ``drillwave <verb> ...`` exits 0 (done) or 2 (bad input), never 1 (an
internal failure) nor by a signal (the kernel's OOM killer, a segfault, the time bound), within
:data:`TIME_BOUND_S`, and prints on stderr nothing but ``error: ...`` and ``warning: ...``
lines (no traceback, no Python warning, no line a value forged).

The runner
----------
A worker process is started once with its address space capped (``RLIMIT_AS``,
:data:`MEMORY_CAP_BYTES`), imports drillwave and runs each verb once on an embedded case (so
numba's compiled kernels are ready), then forks one child per run: the child inherits the cap,
gets an alarm at the time bound, sends stdout and stderr to files and calls
``drillwave.cli.command.main`` as the ``drillwave`` script does. A fork costs milliseconds
where a fresh interpreter costs seconds of imports, which is what lets CI afford the
campaign; each run is still its own process, so a crash, a signal or a runaway allocation is
seen as exactly what the user would see.

The mutations
-------------
Families of mutations of the embedded cases (``src/drillwave/data/cases/*.yaml``) and of the
survey fixtures (``tests/data``), as hypothesis strategies: :data:`CASE_FAMILIES` and
:data:`SURVEY_FAMILIES`. Each draws one mutation of one document and the verb to run.
"""

from __future__ import annotations

import copy
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "src" / "drillwave" / "data" / "cases"
DATA = ROOT / "tests" / "data"
MEMORY_CAP_BYTES = 2 * 2**30
"""Address-space cap of every run (2 GiB; drillwave imported is about 0.5 GiB of it)."""
TIME_BOUND_S = 60.0
"""Longest a run may take [s] (the cheap verbs take well under 5 s on one busy core)."""

_WORKER = r"""
import io, json, os, signal, sys, time, traceback, contextlib
os.environ["MPLBACKEND"] = "Agg"
from drillwave.cli.command import main

def quiet(argv):
    with open(os.devnull, "w") as null, contextlib.redirect_stdout(null), \
            contextlib.redirect_stderr(null):
        try:
            main(argv)
        except BaseException:
            pass

for argv in json.loads(sys.argv[1]):
    quiet(argv)
print("ready", flush=True)
for line in sys.stdin:
    job = json.loads(line)
    sys.stdout.flush(); sys.stderr.flush()
    start = time.monotonic()
    pid = os.fork()
    if pid == 0:
        code = 1
        try:
            os.chdir(job["cwd"])
            for fd, name in ((1, job["stdout"]), (2, job["stderr"])):
                target = os.open(name, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                os.dup2(target, fd)
                os.close(target)
            signal.alarm(int(job["timeout"]))
            code = main(job["argv"])
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        except BaseException:
            traceback.print_exc()
            code = 1
        finally:
            try:
                sys.stdout.flush(); sys.stderr.flush()
            finally:
                os._exit(code if isinstance(code, int) else 1)
    deadline = start + job["timeout"] + 10
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            done, status = os.waitpid(pid, 0)
            break
        time.sleep(0.005)
    result = {"seconds": time.monotonic() - start}
    if os.WIFSIGNALED(status):
        result.update(code=None, signal=os.WTERMSIG(status))
    else:
        result.update(code=os.WEXITSTATUS(status), signal=None)
    print(json.dumps(result), flush=True)
"""

WARM_UP = [
    ["check", "vibounce"],
    ["torque-drag", "vibounce"],
    ["modes", "vibounce", "--count", "3"],
    ["survey", str(DATA / "survey-ft-header.csv")],
]


@dataclass
class Outcome:
    """One run: its arguments, exit code (None when a signal ended it), signal, streams."""

    argv: list[str]
    code: int | None
    signal: int | None
    seconds: float
    stdout: str
    stderr: str
    input_text: str = ""

    def problems(self) -> list[str]:
        """What breaks the contract (empty when the run kept it)."""
        found = []
        if self.signal == signal.SIGALRM:
            found.append(f"took longer than {TIME_BOUND_S:.0f} s")
        elif self.signal is not None:
            found.append(f"ended by signal {signal.Signals(self.signal).name}")
        elif self.code not in (0, 2):
            found.append(f"exit {self.code}")
        lines = [ln for ln in self.stderr.splitlines() if ln.strip()]
        other = [ln for ln in lines if not ln.startswith(("error: ", "warning: "))]
        if other:
            found.append(f"stderr line {other[0][:200]!r}")
        if any(ln.startswith(("error: forged", "warning: forged")) for ln in lines):
            found.append("a value forged a line of its own")
        if self.code == 2 and not any(ln.startswith("error: ") for ln in lines):
            found.append("exit 2 without an error line")
        if self.code == 0 and "--json" in self.argv:
            found += _json_problems(self.stdout)
        return found

    def report(self) -> str:
        """The run as a failure report: arguments, outcome, stderr, the input's start."""
        status = f"signal {self.signal}" if self.signal is not None else f"exit {self.code}"
        text = self.input_text if len(self.input_text) < 1500 else self.input_text[:1500] + "..."
        return (
            f"drillwave {' '.join(self.argv)} -> {status} in {self.seconds:.1f} s: "
            f"{'; '.join(self.problems())}\n--- stderr ---\n{self.stderr[-2000:]}\n"
            f"--- input ---\n{text}"
        )


def _refuse_constant(name: str):
    raise ValueError(f"{name} in the JSON")


def _json_problems(stdout: str) -> list[str]:
    """A successful ``--json`` run prints one strict JSON object: no NaN, no Infinity."""
    try:
        json.loads(stdout, parse_constant=_refuse_constant)
    except ValueError as exc:
        return [f"--json output is not strict JSON ({str(exc)[:100]})"]
    return []


@dataclass
class Runner:
    """The forking worker (module docstring). Use as a context manager."""

    memory_cap_bytes: int = MEMORY_CAP_BYTES
    time_bound_s: float = TIME_BOUND_S
    workdir: Path = field(default_factory=lambda: Path(tempfile.mkdtemp(prefix="dw-fuzz-")))
    _process: subprocess.Popen | None = None
    _count: int = 0

    def __enter__(self) -> Runner:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def start(self) -> None:
        cap = self.memory_cap_bytes

        def limit():  # in the worker, before exec: every fork inherits it
            import resource

            resource.setrlimit(resource.RLIMIT_AS, (cap, cap))

        env = dict(os.environ)
        env.update(
            MPLBACKEND="Agg",
            OPENBLAS_NUM_THREADS="1",
            OMP_NUM_THREADS="1",
            MKL_NUM_THREADS="1",
            # GNU OpenMP aborts a fork after a parallel region; numba's own pool does not
            NUMBA_THREADING_LAYER="workqueue",
        )
        env.pop("DRILLWAVE_DEBUG", None)
        self._process = subprocess.Popen(  # noqa: S603 - our own interpreter and script
            [sys.executable, "-c", _WORKER, json.dumps(WARM_UP)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            text=True,
            preexec_fn=limit,  # noqa: PLW1509 - no threads in the parent at this point
            env=env,
            cwd=self.workdir,
        )
        ready = self._process.stdout.readline()
        if ready.strip() != "ready":
            raise RuntimeError(f"the fuzzing worker did not start ({ready!r})")

    def stop(self) -> None:
        if self._process is not None:
            self._process.stdin.close()
            self._process.wait(timeout=30)
            self._process = None

    def run(self, argv: list[str], input_text: str = "", timeout_s: float | None = None) -> Outcome:
        """Run ``drillwave argv`` in a forked child in :attr:`workdir` (``timeout_s``: the time
        bound of this run, default :attr:`time_bound_s`)."""
        if self._process is None or self._process.poll() is not None:
            self.start()
        self._count += 1
        out = self.workdir / f"run-{self._count}.out"
        err = self.workdir / f"run-{self._count}.err"
        job = {
            "argv": argv,
            "cwd": str(self.workdir),
            "stdout": str(out),
            "stderr": str(err),
            "timeout": self.time_bound_s if timeout_s is None else timeout_s,
        }
        self._process.stdin.write(json.dumps(job) + "\n")
        self._process.stdin.flush()
        result = json.loads(self._process.stdout.readline())
        outcome = Outcome(
            argv=argv,
            code=result["code"],
            signal=result["signal"],
            seconds=result["seconds"],
            stdout=_read(out),
            stderr=_read(err),
            input_text=input_text,
        )
        out.unlink(missing_ok=True)
        err.unlink(missing_ok=True)
        return outcome

    def write(self, name: str, data: str | bytes) -> Path:
        """A file in the work folder (a mutated input)."""
        path = self.workdir / name
        if isinstance(data, str):
            path.write_text(data, encoding="utf-8")
        else:
            path.write_bytes(data)
        return path


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return ""


# ---------------------------------------------------------------------------------------------
# Case mutations
# ---------------------------------------------------------------------------------------------

CASE_TEXTS = {p.stem: p.read_text(encoding="utf-8") for p in sorted(CASES.glob("*.yaml"))}
CASE_DATA = {name: yaml.safe_load(text) for name, text in CASE_TEXTS.items()}
CASE_VERBS = [["check"], ["torque-drag"], ["modes", "--count", "3"], ["check", "--json"]]

_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S.*)?$")
OTHER_UNITS = [
    "kg",
    "s",
    "deg",
    "rad",
    "%",
    "ft/ft",
    "Hz",
    "rpm",
    "psi",
    "GPa",
    "lbf",
    "klbf",
    "N*m",
    "ft*lbf",
    "m/s",
    "ppg",
    "kg/m3",
    "lb/ft",
    "lbf/in",
    "in",
    "ft",
    "1/s",
    "degC",
    "dimensionless",
    "furlong",
    "m**2",
]
MAGNITUDES = [
    "0",
    "-1",
    "-0.0",
    "1e-300",
    "1e-160",
    "8.5e-97",
    "1e-6",
    "5e9",
    "1e20",
    "1e300",
    "-1e300",
    "1e307",
    "1e400",
    "1" + "0" * 400,
    "1" * 4301,
    ".inf",
    "-.inf",
    ".nan",
    "nan",
    "inf",
]
NASTY_TEXT = [
    "",
    " ",
    "yes",
    "no",
    "on",
    "off",
    "null",
    "~",
    "010",
    "1:30",
    "0x1F",
    "é",
    "\u202e" + "evil",
    "a\nerror: forged",
    "b\rwarning: forged",
    "c\u2028error: forged",
    "\x1b[31mred",
    "😀",
    "x" * 5000,
    "[",
    "{",
    "*",
    "&",
    "!!python/object:os.system",
    "#/ft",
    "20 deg",
    "90 %",
    "45 ft/ft",
]


def _paths(data, prefix=()):
    """Every place in the document: (path tuple, value)."""
    yield prefix, data
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _paths(value, (*prefix, i))


def _set(data, path, value):
    data = copy.deepcopy(data)
    if not path:
        return value
    target = data
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return data


def _dump(data) -> str:
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=1000)


@st.composite
def _place(draw, leaves_only=False):
    name = draw(st.sampled_from(sorted(CASE_DATA)))
    data = CASE_DATA[name]
    places = [
        (p, v) for p, v in _paths(data) if p and (not leaves_only or not isinstance(v, dict | list))
    ]
    path, value = draw(st.sampled_from(places))
    return name, data, path, value


_ANY_WRONG = st.one_of(
    st.sampled_from([None, [], {}, [1, 2], {"a": 1}, "text", 1, 1.5, -3, [[[]]], {"": None}]),
    st.lists(st.integers(-5, 5), max_size=5),
    st.dictionaries(st.sampled_from(["od", "id", "kind", "x"]), st.integers(), max_size=3),
)


@st.composite
def wrong_types(draw):
    """Any place of a case replaced by a value of another type."""
    name, data, path, _ = draw(_place())
    return name, _dump(_set(data, path, draw(_ANY_WRONG)))


@st.composite
def wrong_dimensions(draw):
    """A number or quantity given a unit of another dimension (angles for ratios too)."""
    name, data, path, value = draw(_place(leaves_only=True))
    unit = draw(st.sampled_from(OTHER_UNITS))
    match = _QUANTITY.match(str(value)) if isinstance(value, int | float | str) else None
    number = match.group(1) if match else "1"
    return name, _dump(_set(data, path, f"{number} {unit}"))


@st.composite
def extreme_magnitudes(draw):
    """A number or quantity at an extreme: 0, negative, tiny, huge, beyond float, inf, nan."""
    name, data, path, value = draw(_place(leaves_only=True))
    magnitude = draw(st.sampled_from(MAGNITUDES))
    match = _QUANTITY.match(str(value)) if isinstance(value, int | float | str) else None
    unit = match.group(2) if match and match.group(2) else ""
    text = _dump(_set(data, path, "@@VALUE@@"))
    # written plain (not quoted) so that YAML reads 1e300 as a number and 1e400 as it may
    plain = f"{magnitude} {unit}".strip() if unit else magnitude
    return name, text.replace("'@@VALUE@@'", plain).replace("@@VALUE@@", plain)


@st.composite
def booleans(draw):
    """A place given a boolean, or a word YAML 1.1 reads as one."""
    name, data, path, _ = draw(_place(leaves_only=True))
    word = draw(st.sampled_from(["true", "false", "yes", "no", "on", "off", "True", "NO"]))
    text = _dump(_set(data, path, "@@VALUE@@"))
    return name, text.replace("'@@VALUE@@'", word)


@st.composite
def unicode_text(draw):
    """A place (or a key) given nasty text: control characters, bidi, long, YAML syntax."""
    name, data, path, _ = draw(_place())
    if draw(st.booleans()):  # a name: the case stays valid and the text reaches the results
        names = [p for p, v in _paths(CASE_DATA[name]) if p and p[-1] in ("name", "description")]
        path = draw(st.sampled_from(names))
    value = draw(st.one_of(st.sampled_from(NASTY_TEXT), st.text(max_size=30)))
    if draw(st.booleans()) and isinstance(path[-1], str):  # a key instead of a value
        parent = _get(data, path[:-1])
        renamed = {(value if k == path[-1] else k): v for k, v in parent.items()}
        return name, _dump(_set(data, path[:-1], renamed))
    return name, _dump(_set(data, path, value))


def _get(data, path):
    for key in path:
        data = data[key]
    return data


def _laughs(levels: int) -> str:
    lines = ['  l0: &l0 ["lol","lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for k in range(1, levels):
        lines.append(f"  l{k}: &l{k} [" + ",".join([f"*l{k - 1}"] * 10) + "]")
    return "\n".join(lines)


@st.composite
def yaml_tricks(draw):
    """YAML-level attacks: alias bombs, recursion, depth, YAML 1.1 numbers, duplicate keys."""
    name = draw(st.sampled_from(sorted(CASE_TEXTS)))
    text = CASE_TEXTS[name]
    trick = draw(
        st.sampled_from(
            [
                "bomb",
                "recursive",
                "deep",
                "octal",
                "sexagesimal",
                "duplicate",
                "bigint",
                "tab",
                "tag",
                "documents",
                "merge",
            ]
        )
    )
    if trick == "tag":
        tag = draw(
            st.sampled_from(
                [
                    "!!binary aGVsbG8=",
                    "!!set {a, b}",
                    "!!omap [a: 1]",
                    "!!timestamp 2024-01-01",
                    "!!python/object:os.system ls",
                    "!!str 5",
                    "!!float 1",
                    "!!int '010'",
                    "!custom x",
                ]
            )
        )
        key = draw(st.sampled_from(["description", "name", "units"]))
        kept = "\n".join(ln for ln in text.splitlines() if not ln.startswith(key + ":"))
        return name, f"{kept}\n{key}: {tag}\n"
    if trick == "documents":
        return name, text + "\n---\n" + text
    if trick == "merge":
        merged = draw(st.sampled_from(["5", "[1, 2]", "*nothing", "{a: 1}"]))
        return name, text + f"\nextra: {{<<: {merged}}}\n"
    if trick == "bomb":
        levels = draw(st.integers(3, 10))
        key = draw(st.sampled_from(["description", "damping", "name", "fluid"]))
        kept = "\n".join(ln for ln in text.splitlines() if not ln.startswith(key + ":"))
        return name, f"{kept}\nx_anchors:\n{_laughs(levels)}\n{key}: *l{levels - 1}\n"
    if trick == "recursive":
        return name, text + "\nloop: &loop [1, *loop]\n"
    if trick == "deep":
        depth = draw(st.sampled_from([50, 200, 1000, 5000]))
        return name, text + "\ndeep: " + "[" * depth + "]" * depth + "\n"
    numbers = list(re.finditer(r"(?<=[:\[, ])(\d+(?:\.\d+)?)(?=[ ,\]\n])", text))
    if trick in ("octal", "sexagesimal", "bigint") and numbers:
        match = draw(st.sampled_from(numbers))
        new = {"octal": "0" + match.group(1).split(".")[0], "sexagesimal": "1:30"}.get(
            trick, "9" * 5000
        )
        return name, text[: match.start()] + new + text[match.end() :]
    if trick == "duplicate":
        first = text.splitlines()[0]
        return name, text + "\n" + first + "\n"
    return name, text.replace("\n  ", "\n\t", 1)


@st.composite
def scaled_numbers(draw):
    """One to three numbers scaled by plausible factors, units kept: cases that often stay
    valid, so the verbs run deeper than the schema."""
    name = draw(st.sampled_from(sorted(CASE_DATA)))
    data = CASE_DATA[name]
    for _ in range(draw(st.integers(1, 3))):
        places = [
            (p, v)
            for p, v in _paths(data)
            if p
            and isinstance(v, int | float | str)
            and not isinstance(v, bool)
            and _QUANTITY.match(str(v))
        ]
        path, value = draw(st.sampled_from(places))
        match = _QUANTITY.match(str(value))
        factor = draw(st.sampled_from([1e-3, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e3]))
        number = float(match.group(1)) * factor
        if isinstance(value, int) and float(number).is_integer():
            number = int(number)
        new = f"{number:g} {match.group(2)}" if match.group(2) else number
        data = _set(data, path, new)
    return name, _dump(data)


OPTIONS = {
    "check": [],
    "torque-drag": ["--bit-depth", "--units"],
    "modes": ["--count", "--motion", "--top", "--bit", "--units"],
    "spectra": ["--fmin", "--fmax", "--df", "--bit-depth", "--bit-depths", "--sensor-md"],
    "bounce": ["--rpm-min", "--rpm-max", "--n-rpm", "--levels", "--collar-lengths"],
}


@st.composite
def option_values(draw):
    """An embedded case run with one option given an extreme or nasty value (the cheap verbs,
    and spectra and bounce with a coarse grid so that a valid run stays cheap)."""
    name = draw(st.sampled_from(sorted(CASE_DATA)))
    verb = draw(st.sampled_from([v for v in OPTIONS if OPTIONS[v]]))
    option = draw(st.sampled_from(OPTIONS[verb]))
    value = draw(st.one_of(st.sampled_from(MAGNITUDES + NASTY_TEXT), st.text(max_size=12)))
    cheap = {
        "modes": ["--count", "3"],
        "spectra": ["--fmax", "5", "--df", "0.5", "--bit-depth", "1000"],
        "bounce": ["--n-rpm", "5"],
    }.get(verb, [])
    for k in range(0, len(cheap), 2):  # the drawn option replaces its cheap default
        if cheap[k] == option:
            cheap = cheap[:k] + cheap[k + 2 :]
            break
    return name, [verb, name, *cheap, f"{option}={value}"]


CASE_FAMILIES = {
    "scaled": scaled_numbers(),
    "wrong_types": wrong_types(),
    "wrong_dimensions": wrong_dimensions(),
    "extreme_magnitudes": extreme_magnitudes(),
    "booleans": booleans(),
    "unicode": unicode_text(),
    "yaml_tricks": yaml_tricks(),
}
"""Mutation families of the embedded cases: strategies of (case name, YAML text)."""

OPTION_FAMILIES = {"options": option_values()}
"""Mutation families of the command-line options: strategies of (case name, argv)."""


# ---------------------------------------------------------------------------------------------
# Survey mutations
# ---------------------------------------------------------------------------------------------

SURVEY_FIXTURES = {
    p.name: p.read_bytes() for p in sorted(DATA.iterdir()) if p.suffix in (".csv", ".txt", ".xml")
}
SURVEY_VERBS = [["survey"], ["survey", "--json"], ["survey", "--depth-unit", "ft"]]
CELL_VALUES = [
    "",
    "x",
    "1e400",
    "-1e300",
    "1e-300",
    "nan",
    "inf",
    "-5",
    "1" * 5000,
    "0,5",
    "1.2.3",
    "é",
    "a\nb",
    "[" * 1000,
    "181",
    "-10",
    "1e9",
]
HEADER_UNITS = ["[%]", "[ft/ft]", "[kg]", "[rad]", "[deg]", "[m]", "[ft]", "[s]", "[gon]", "[]"]


@st.composite
def survey_cells(draw):
    """A cell of a delimited survey fixture replaced (numbers, text, huge, empty)."""
    name = draw(st.sampled_from([n for n in SURVEY_FIXTURES if not n.endswith(".xml")]))
    lines = SURVEY_FIXTURES[name].decode("utf-8").splitlines()
    k = draw(st.integers(0, len(lines) - 1))
    delimiter = ";" if ";" in lines[k] else ","
    cells = lines[k].split(delimiter)
    j = draw(st.integers(0, max(len(cells) - 1, 0)))
    value = draw(st.one_of(st.sampled_from(CELL_VALUES), st.text(max_size=20)))
    cells[j] = value
    lines[k] = delimiter.join(cells)
    return name, "\n".join(lines) + "\n"


@st.composite
def survey_headers(draw):
    """Header units of the wrong kind, long header cells, encodings."""
    name = draw(st.sampled_from([n for n in SURVEY_FIXTURES if not n.endswith(".xml")]))
    text = SURVEY_FIXTURES[name].decode("utf-8")
    kind = draw(st.sampled_from(["unit", "long", "encoding", "rows"]))
    if kind == "unit":
        unit = draw(st.sampled_from(HEADER_UNITS))
        target = draw(st.sampled_from(["(deg)", "(ft)", "deg", "m"]))
        return name, text.replace(target, unit.replace("[", "(").replace("]", ")"), 1)
    if kind == "long":
        size = draw(st.sampled_from([300, 20_000, 120_000]))
        return name, text.replace("Inclination", "Inclination" + "[" * size, 1)
    if kind == "rows":
        lines = text.splitlines()
        return name, "\n".join(lines + lines[-3:] * draw(st.integers(1, 3))) + "\n"
    encoding = draw(st.sampled_from(["utf-16", "utf-16-le", "utf-8-sig", "utf-32", "cp1252"]))
    return name, text.encode(encoding, errors="replace")


@st.composite
def witsml_mutations(draw):
    """The WITSML fixture with a value, a uom, a uid or the structure changed."""
    text = SURVEY_FIXTURES["iscwsa-2-trajectory.xml"].decode("utf-8")
    kind = draw(st.sampled_from(["value", "uom", "uid", "entity", "nest", "truncate"]))
    if kind == "value":
        values = list(re.finditer(r">(-?\d+(?:\.\d+)?)<", text))
        match = draw(st.sampled_from(values))
        new = draw(st.sampled_from(CELL_VALUES[:12]))
        new = new.replace("&", "&amp;").replace("<", "&lt;")
        return "t.xml", text[: match.start(1)] + new + text[match.end(1) :]
    if kind == "uom":
        uom = draw(st.sampled_from(["kg", "dega", "rad", "ft", "%", "", "m/s", "gon"]))
        old = draw(st.sampled_from(['uom="ft"', 'uom="dega"']))
        return "t.xml", text.replace(old, f'uom="{uom}"', draw(st.integers(1, 5)))
    if kind == "uid":
        return "t.xml", text.replace('uid="S3"', 'uid="S3&#10;error: fake"')
    if kind == "entity":
        enc = draw(st.sampled_from(["utf-8", "utf-16"]))
        body = text.split("?>", 1)[1].replace(">100<", ">&x;<", 1)
        head = f'<?xml version="1.0" encoding="{enc}"?><!DOCTYPE t [<!ENTITY x "150">]>'
        return "t.xml", (head + body).encode(enc)
    if kind == "nest":
        return "t.xml", text.replace("<trajectoryStation", "<g><trajectoryStation", 1).replace(
            "</trajectoryStation>", "</trajectoryStation></g>", 1
        )
    return "t.xml", text[: draw(st.integers(0, len(text) - 1))]


XLSX_FIXTURE = DATA / "vendor-wellpath-report.xlsx"


@st.composite
def xlsx_mutations(draw):
    """The spreadsheet fixture with a cell changed, a far cell added, or bytes flipped."""
    import io

    import openpyxl

    kind = draw(st.sampled_from(["cell", "far", "flip", "truncate"]))
    data = XLSX_FIXTURE.read_bytes()
    if kind in ("flip", "truncate"):
        raw = bytearray(data)
        if kind == "truncate":
            return "s.xlsx", bytes(raw[: draw(st.integers(0, len(raw) - 1))])
        for _ in range(draw(st.integers(1, 8))):
            raw[draw(st.integers(0, len(raw) - 1))] = draw(st.integers(0, 255))
        return "s.xlsx", bytes(raw)
    book = openpyxl.load_workbook(io.BytesIO(data))
    sheet = book.worksheets[0]
    if kind == "cell":
        row = draw(st.integers(1, max(sheet.max_row, 1)))
        column = draw(st.integers(1, max(sheet.max_column, 1)))
        value = draw(st.sampled_from([*CELL_VALUES[:13], 1e300, -1.0, True, None, 0]))
        sheet.cell(row=row, column=column, value=value)
    else:
        row = draw(st.sampled_from([50, 5000, 300_000, 1_048_576]))
        column = draw(st.sampled_from([5, 500, 2000, 16_384]))
        sheet.cell(row=row, column=column, value=1)
    out = io.BytesIO()
    book.save(out)
    return "s.xlsx", out.getvalue()


SURVEY_FAMILIES = {
    "xlsx": xlsx_mutations(),
    "survey_cells": survey_cells(),
    "survey_headers": survey_headers(),
    "witsml": witsml_mutations(),
}
"""Mutation families of the survey fixtures: strategies of (file name, text or bytes)."""


# ---------------------------------------------------------------------------------------------
# The inputs of issue 11
# ---------------------------------------------------------------------------------------------

ISSUE_CASES = [
    # (label, (text of vibounce.yaml, its replacement), the verb and options after the case)
    (
        "step 1e-6 m",
        (
            "plan: {type: vertical, total_depth: 8487.2 ft}",
            'plan: {type: vertical, total_depth: 8487.2 ft, step: "1e-6 m"}',
        ),
        ["check"],
    ),
    ("total_depth 5e9 ft", ("total_depth: 8487.2 ft}", "total_depth: 5e9 ft}"), ["check"]),
    ("total_depth 8.5e-97 ft", ("total_depth: 8487.2 ft}", "total_depth: 8.5e-97 ft}"), ["check"]),
    (
        "youngs_modulus 1e300 GPa",
        ("youngs_modulus: 207 GPa", 'youngs_modulus: "1e300 GPa"'),
        ["torque-drag"],
    ),
    (
        "youngs_modulus 1e-300 Pa",
        ("youngs_modulus: 207 GPa", 'youngs_modulus: "1e-300 Pa"'),
        ["modes", "--count", "3"],
    ),
    (
        "axial_stiffness 1e307 lbf/in",
        ("axial_stiffness: 7.5e4 lbf/in", 'axial_stiffness: "1e307 lbf/in"'),
        ["check"],
    ),
    (
        "od 1e-160 in",
        (
            "od: 6.5 in, id: 2.875 in, weight: 90.74 lb/ft, joint_length: 33.33 ft",
            'od: "1e-160 in", id: 2.875 in, weight: 90.74 lb/ft, joint_length: 33.33 ft',
        ),
        ["modes", "--count", "3"],
    ),
    (
        "friction 20 deg",
        ("friction: {cased: 0.2, open_hole: 0.3}", 'friction: {cased: "20 deg", open_hole: 0.3}'),
        ["check"],
    ),
    ("lines yes", ("lines: 10", "lines: yes"), ["check"]),
    ("lobes true", ("lobes: 3", "lobes: true"), ["check"]),
    ("length 010", ("length: 90 ft, od: 5 in", "length: 010, od: 5 in"), ["check"]),
    ("length 1:30", ("length: 90 ft, od: 5 in", "length: 1:30, od: 5 in"), ["check"]),
]
"""The case inputs of issue 11 (each broke the contract before it was resolved)."""

ISSUE_OPTIONS = [
    ["spectra", "vibounce", "--fmax", "inf"],
    ["spectra", "vibounce", "--df", "nan"],
    ["spectra", "vibounce", "--fmax", "1e9", "--df", "1e4"],
    ["bounce", "vibounce", "--rpm-max", "1e300"],
    ["bounce", "vibounce", "--rpm-max", "-5"],
    ["bounce", "vibounce", "--n-rpm", "1e8"],
    ["bounce", "vibounce", "--collar-lengths", "-5"],
    ["spectra", "vibounce", "--bit-depths", ",".join(str(1000 + k) for k in range(5000))],
    ["spectra", "vibounce", "--formations", "soft=-1"],
    ["torque-drag", "vibounce", "--bit-depth", "1e6"],
    ["check", "vibounce", "-o", ""],
]
"""The command lines of issue 11 (each broke the contract before it was resolved)."""


def run_case(runner: Runner, text: str, verb: list[str]) -> Outcome:
    """Write the mutated case and run ``verb`` on it."""
    path = runner.write("case.yaml", text)
    return runner.run([verb[0], str(path), *verb[1:]], input_text=text)


def run_survey(runner: Runner, name: str, data: str | bytes, verb: list[str]) -> Outcome:
    """Write the mutated survey (under its fixture's suffix) and run ``verb`` on it."""
    path = runner.write("survey" + Path(name).suffix, data)
    shown = data if isinstance(data, str) else data[:3000].decode("latin-1")
    return runner.run([verb[0], str(path), *verb[1:]], input_text=shown)


def issue_runs() -> list[tuple[str, list[str], str]]:
    """(label, argv with ``{case}`` for the case file, case text or "") of the issue's inputs."""
    base = CASE_TEXTS["vibounce"]
    runs = []
    for label, (old, new), verb in ISSUE_CASES:
        if old not in base:
            raise ValueError(f"vibounce.yaml no longer has {old!r} ({label})")
        runs.append((label, [verb[0], "{case}", *verb[1:]], base.replace(old, new, 1)))
    for argv in ISSUE_OPTIONS:
        runs.append((" ".join(argv)[:60], argv, ""))
    return runs


def special_files(runner: Runner) -> list[tuple[list[str], str]]:
    """(argv, label) of the runs on files that are not files: a FIFO, /dev/zero, a folder."""
    fifo = runner.workdir / "fifo.yaml"
    if not fifo.exists():
        os.mkfifo(fifo)
    folder = runner.workdir / "folder.csv"
    folder.mkdir(exist_ok=True)
    runs = []
    for target in (str(fifo), "/dev/zero", str(folder)):
        runs.append((["check", target], target))
        runs.append((["survey", target], target))
    return runs


def elapsed(start: float) -> float:
    """Seconds since ``start`` (``time.monotonic``)."""
    return time.monotonic() - start
