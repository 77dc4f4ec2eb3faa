"""Progress of long runs, on stderr, off unless asked for.

An analysis that loops over bit depths (or another long axis) makes a :class:`Progress` and
calls :meth:`Progress.advance` once per step. Nothing is printed unless the caller has turned
reporting on with :func:`reporting` (the command line does, except with ``--json``; the Python
API stays silent by default), and then only for runs that last: the first line comes after
``after_s`` seconds and the next ones at most every ``every_s`` seconds (5 s each by
default), so a short run prints nothing at all::

    spectra: 8/40 bit depths, 5 s, about 20 s left
    spectra: done, 40 bit depths in 26.4 s

Reporting is a context variable (:mod:`contextvars`): it applies to the calls made inside the
``with`` block of the thread or task that opened it, and to nothing else.

>>> from drillwave.analysis.progress import reporting  # doctest: +SKIP
>>> with reporting():  # doctest: +SKIP
...     dw.spectra("vibounce", frequency_hz=np.arange(0.01, 100, 0.01))
"""

from __future__ import annotations

import contextlib
import contextvars
import sys
import time
from dataclasses import dataclass

from drillwave.errors import number_argument

DEFAULT_AFTER_S = 5.0
"""Seconds a run lasts before its first progress line [s]: a default map (a few seconds)
stays quiet, a fine one (``spectra --df 0.01``, about half a minute) reports."""

DEFAULT_EVERY_S = 5.0
"""Seconds between progress lines [s]."""


@dataclass(frozen=True)
class _Settings:
    stream: object
    after_s: float
    every_s: float


_REPORTING: contextvars.ContextVar[_Settings | None] = contextvars.ContextVar(
    "drillwave_progress", default=None
)


@contextlib.contextmanager
def reporting(stream=None, *, after_s: float | None = None, every_s: float | None = None):
    """Turn progress lines on for the calls made inside the ``with`` block.

    Parameters
    ----------
    stream : file-like, optional
        Where the lines go; default ``sys.stderr`` (never stdout: the command line's results
        and JSON are there).
    after_s : float, optional
        Seconds before a run's first line [s], ≥ 0; default :data:`DEFAULT_AFTER_S` (5 s).
    every_s : float, optional
        Seconds between lines [s], ≥ 0; default :data:`DEFAULT_EVERY_S` (5 s).

    Yields
    ------
    None
    """
    settings = _Settings(
        sys.stderr if stream is None else stream,
        number_argument(DEFAULT_AFTER_S if after_s is None else after_s, "after_s", minimum=0.0),
        number_argument(DEFAULT_EVERY_S if every_s is None else every_s, "every_s", minimum=0.0),
    )
    token = _REPORTING.set(settings)
    try:
        yield
    finally:
        _REPORTING.reset(token)


def is_reporting() -> bool:
    """Whether progress lines are on here (inside :func:`reporting`)."""
    return _REPORTING.get() is not None


class Progress:
    """The progress of one run over ``total`` steps (see the module docstring).

    Parameters
    ----------
    label : str
        What runs, first on each line (``spectra``).
    total : int
        Number of steps.
    what : str
        What a step is, plural (``bit depths``); default ``steps``.
    """

    def __init__(self, label: str, total: int, what: str = "steps"):
        self.label = label
        self.total = int(total)
        self.what = what
        self.count = 0
        self._settings = _REPORTING.get()
        self._start = time.perf_counter()
        self._last: float | None = None

    def _print(self, text: str) -> None:
        print(f"{self.label}: {text}", file=self._settings.stream, flush=True)

    def advance(self, steps: int = 1) -> None:
        """Count ``steps`` more steps done; print a line when it is time to.

        Parameters
        ----------
        steps : int
            Steps done since the last call; default 1.
        """
        self.count += steps
        if self._settings is None:
            return
        now = time.perf_counter()
        elapsed = now - self._start
        if elapsed < self._settings.after_s:
            return
        if self._last is not None and now - self._last < self._settings.every_s:
            return
        self._last = now
        left = ""
        if 0 < self.count < self.total:
            left = f", about {elapsed * (self.total - self.count) / self.count:.0f} s left"
        self._print(f"{self.count}/{self.total} {self.what}, {elapsed:.0f} s{left}")

    def done(self) -> None:
        """Say the run is over, when it printed anything."""
        if self._settings is not None and self._last is not None:
            elapsed = time.perf_counter() - self._start
            self._print(f"done, {self.count} {self.what} in {elapsed:.1f} s")


__all__ = ["DEFAULT_AFTER_S", "DEFAULT_EVERY_S", "Progress", "is_reporting", "reporting"]
