"""The linear closed loop of the stick-slip envelope's prediction: the lumped string, the top
drive's impedance and the linearised bit law, and the exact root search of its characteristic
equation (:mod:`drillwave.analysis.envelope`, whose docstring derives it;
``docs/models/envelope.md``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from drillwave.errors import InputError

PROBES = 24
"""Probe frequencies of the seeding (log-spaced from :data:`LOWEST_PROBE_HZ`)."""

LOWEST_PROBE_HZ = 0.005
"""Lowest probe frequency of the seeding [Hz]."""

REAL_AXIS_POINTS = 400
"""Points per half of the real axis scanned for sign changes (log-spaced from 1e-5 1/s)."""

NEWTON_STEPS = 60
"""Most Newton steps per root."""

ROOT_RESIDUAL = 1e-6
"""Largest ``|det(I + H G)|`` of a converged root [-] (the function is 1 far from the roots and
infinite at the string's open-loop poles, where Newton's step also vanishes)."""


# ------------------------------------------------------------------------------------------
# The closed loop of string, top drive and linearised bit
# ------------------------------------------------------------------------------------------


def bit_damping(law, speed_rad_s):
    """The bit law linearised about a steady speed: ``d = wob_scale·(b − a/Ω²)`` [N·m·s/rad].

    The slope of Shor (2016) eq. 5.17 at Ω (0 inside the stick band, where the law is held at
    its value at the cutoff, :class:`~drillwave.time.bit.BitLaw`). Negative below
    ``Ω = √(a/b)``: there the bit feeds energy into the string.

    Parameters
    ----------
    law : drillwave.time.bit.BitLaw
        The bit law at the WOB.
    speed_rad_s : float or array_like
        Steady bit speed Ω [rad/s], > 0.
    """
    speed = np.asarray(speed_rad_s, dtype=float)
    slope = law.wob_scale * (law.b - law.a / np.maximum(speed, 1e-300) ** 2)
    return np.where(speed > law.cutoff_speed_rad_s, slope, 0.0)


@dataclass(frozen=True)
class ClosedLoop:
    """String, top drive and linearised bit as one linear system (module docstring).

    Build it with :meth:`from_lumped`.

    Attributes
    ----------
    poles : ndarray of complex, shape (nz,)
        Eigenvalues of the string's state matrix (top and bit open) [1/s].
    residues : ndarray of complex, shape (nz, k, k)
        ``H(s) = Σ residues[j] / (s − poles[j])``: end mobilities [rad/(N·m·s)], ``k = 2``
        (top, bit) with a free top, ``k = 1`` (bit) with a fixed one.
    state_matrix, input_matrix, output_matrix : ndarray
        ``A``, ``B`` (external torques on the end lumps), ``C`` (their speeds).
    top_impedance : callable or None
        ``Y(s)`` [N·m·s/rad]: the top's torque on the string per top speed, with a minus sign
        (``T = −Y ω``); None for a fixed top.
    """

    poles: np.ndarray
    residues: np.ndarray
    state_matrix: np.ndarray
    input_matrix: np.ndarray
    output_matrix: np.ndarray
    top_impedance: object

    @classmethod
    def from_lumped(cls, lumped, top_impedance=None) -> ClosedLoop:
        """The closed loop of a lumped chain (:func:`drillwave.time.lumped.lumped_model`).

        Parameters
        ----------
        lumped : drillwave.time.lumped.LumpedModel
            The chain, torsional; its bit not fixed. With a fixed top the top is held (a
            ``speed`` controller); with a free one ``top_impedance`` closes it.
        top_impedance : callable, optional
            ``Y(s)`` [N·m·s/rad], vectorised over complex ``s``: the top drive as the string
            sees it (``−1/Z_td``); needed for a free top, refused for a fixed one.

        Raises
        ------
        InputError
            A fixed bit; a missing or misplaced ``top_impedance``.
        """
        if lumped.bit_fixed:
            raise InputError(
                "the chain's bit is fixed; the bit law needs it free", parameter="lumped"
            )
        if lumped.top_fixed and top_impedance is not None:
            raise InputError(
                "the chain's top is fixed (held at its speed); a top_impedance needs a free top",
                parameter="top_impedance",
            )
        if not lumped.top_fixed and top_impedance is None:
            raise InputError(
                "the chain's top is free: give the top drive's top_impedance Y(s) = −1/Z_td",
                parameter="top_impedance",
            )
        if top_impedance is not None and not callable(top_impedance):
            raise InputError("top_impedance must be a function of s", parameter="top_impedance")
        ends = ["bit_torque"] if lumped.top_fixed else ["top_torque", "bit_torque"]
        speeds = ["bit_speed"] if lumped.top_fixed else ["top_speed", "bit_speed"]
        a, b, c, _ = lumped.state_space(inputs=ends, outputs=speeds)
        poles, vectors = scipy.linalg.eig(a)
        left = np.linalg.solve(vectors, b.astype(complex))  # V⁻¹ B
        right = c @ vectors  # C V
        residues = right.T[:, :, None] * left[:, None, :]
        return cls(poles, residues, a, b, c, top_impedance)

    @property
    def top_held(self) -> bool:
        """Whether the top is fixed (no top impedance)."""
        return self.top_impedance is None

    def mobility(self, s) -> np.ndarray:
        """``H(s)`` [rad/(N·m·s)], shape ``s.shape + (k, k)``.

        Parameters
        ----------
        s : complex or ndarray of complex
            Laplace variable [1/s].
        """
        s = np.asarray(s, dtype=complex)
        weights = 1.0 / (s[..., None] - self.poles)
        return np.einsum("...j,jab->...ab", weights, self.residues)

    def characteristic(self, s, damping) -> np.ndarray:
        """``det(I + H(s) diag(Y(s), d))`` (``1 + H(s) d`` with a held top) [-].

        Parameters
        ----------
        s : complex or ndarray of complex
            Laplace variable [1/s].
        damping : float or ndarray
            The bit's linearised damping d [N·m·s/rad], broadcast with ``s``.
        """
        s = np.asarray(s, dtype=complex)
        h = self.mobility(s)
        if self.top_held:
            return 1.0 + h[..., 0, 0] * damping
        y = self.top_impedance(s)
        top, bit = 1.0 + h[..., 0, 0] * y, 1.0 + h[..., 1, 1] * damping
        return top * bit - h[..., 0, 1] * h[..., 1, 0] * y * damping

    def _frozen_roots(self, frequency_hz: float, damping) -> np.ndarray:
        """Eigenvalues with the top drive replaced by its tangent at ``s_p = 2πi f``:
        ``Y(s) ≈ Y(s_p) + Y'(s_p)(s − s_p)``, a (complex) damper and an inertia ``Y'(s_p)`` on
        the top lump, right to first order near ``s_p`` (exact for a held top)."""
        a = self.state_matrix - (self.input_matrix[:, -1:] * damping) @ self.output_matrix[-1:]
        if self.top_held:
            return scipy.linalg.eigvals(a)
        probe = 2j * np.pi * frequency_hz
        step = 1e-6 * probe
        y0 = complex(self.top_impedance(probe))
        y1 = complex(self.top_impedance(probe + step) - self.top_impedance(probe - step)) / (
            2 * step
        )
        a = a - (self.input_matrix[:, :1] * (y0 - y1 * probe)) @ self.output_matrix[:1]
        row = int(np.flatnonzero(self.input_matrix[:, 0])[0])
        lump = 1.0 / self.input_matrix[row, 0]
        total = lump + y1
        if abs(total) < 1e-9 * max(lump, abs(y1)):
            return np.zeros(0, dtype=complex)
        a[row] *= lump / total
        return scipy.linalg.eigvals(a)

    def _polish(self, seeds, damping) -> tuple[np.ndarray, np.ndarray]:
        """Newton's method on :meth:`characteristic` from each seed: ``(roots, converged)``
        (converged: a step below 1e-10 of ``|s|`` and a residual below :data:`ROOT_RESIDUAL`)."""
        s = np.asarray(seeds, dtype=complex).copy()
        done = np.zeros(s.shape, dtype=bool)
        for _ in range(NEWTON_STEPS):
            scale = np.maximum(np.abs(s), 1e-3)
            h = 1e-6 * scale
            f = self.characteristic(s, damping)
            slope = (self.characteristic(s + h, damping) - self.characteristic(s - h, damping)) / (
                2 * h
            )
            with np.errstate(divide="ignore", invalid="ignore"):
                step = np.where(done, 0.0, f / slope)
            step = np.where(np.isfinite(step), step, 0.0)
            big = np.abs(step) > 0.3 * scale
            step = np.where(big, step * (0.3 * scale / np.maximum(np.abs(step), 1e-300)), step)
            s = s - step
            done |= (np.abs(step) < 1e-10 * scale) & ~big
            if np.all(done):
                break
        # Newton also settles on a pole of H (f/f' → 0 there too): a root has f ≈ 0
        residual = np.abs(self.characteristic(s, damping))
        return s, done & (residual < ROOT_RESIDUAL)

    def roots(self, damping, max_frequency_hz: float, seeds=None) -> np.ndarray:
        """The closed loop's roots up to ``max_frequency_hz`` (upper half plane) [1/s].

        Parameters
        ----------
        damping : float
            The bit's linearised damping d [N·m·s/rad].
        max_frequency_hz : float
            Highest ``|Im s|/2π`` kept [Hz].
        seeds : array_like of complex, optional
            Starting points (continuation); default a fresh seeding from the probes.

        Returns
        -------
        ndarray of complex
            Distinct converged roots with ``Im s ≥ 0`` and ``|s| ≤ 1.5 · 2π max_frequency_hz``.
        """
        return self._roots(damping, max_frequency_hz, seeds)[0]

    def _roots(self, damping, max_frequency_hz: float, seeds=None):
        """``(roots, lost)``: :meth:`roots`, and whether a seed failed to converge or two
        merged (a continuation step that needs fresh seeds)."""
        lost = False
        if self.top_held:  # no top impedance: the eigenvalues are the roots
            roots = self._frozen_roots(0.0, damping)
        else:
            if seeds is None:
                seeds = self._seeds(damping, max_frequency_hz)
            roots, ok = self._polish(seeds, damping)
            lost = not np.all(ok)
            roots = roots[ok]
        roots = np.where(roots.imag < 0, roots.conj(), roots)
        distinct = _distinct(roots)
        lost = lost or distinct.size < roots.size
        # followed: the roots within 1.5 max_frequency_hz of the origin (the fast real roots of
        # the controller's filters and of the dashpots are stable and ill-conditioned here)
        return distinct[np.abs(distinct) <= 2 * np.pi * max_frequency_hz * 1.5], lost

    def _seeds(self, damping, max_frequency_hz: float) -> np.ndarray:
        probes = np.geomspace(LOWEST_PROBE_HZ, max(max_frequency_hz, 2 * LOWEST_PROBE_HZ), PROBES)
        ratio = np.sqrt(probes[1] / probes[0])
        seeds = []
        for k, f in enumerate(probes):
            lam = self._frozen_roots(f, damping)
            lam = lam[lam.imag >= 0]
            fr = lam.imag / (2 * np.pi)
            low = 0.0 if k == 0 else f / ratio
            high = np.inf if k == probes.size - 1 else f * ratio
            seeds.append(lam[(fr >= low) & (fr < high)])
        seeds.append(self._real_seeds(damping, max_frequency_hz))
        return np.concatenate(seeds)

    def _real_seeds(self, damping, max_frequency_hz: float) -> np.ndarray:
        """Sign changes of the (real) characteristic function along both halves of the real
        axis: the real roots a controller's own dynamics bring (a PI2's slow pole), which the
        tangent form at the probes does not produce."""
        radius = 2 * np.pi * max_frequency_hz * 1.5
        magnitude = np.geomspace(1e-5, radius, REAL_AXIS_POINTS)
        points = np.concatenate([-magnitude[::-1], magnitude])
        with np.errstate(all="ignore"):
            values = self.characteristic(points.astype(complex), damping).real
        finite = np.isfinite(values)
        change = (np.sign(values[:-1]) != np.sign(values[1:])) & finite[:-1] & finite[1:]
        change &= np.sign(points[:-1]) == np.sign(points[1:])
        k = np.flatnonzero(change)
        return (0.5 * (points[k] + points[k + 1])).astype(complex)

    def growth(self, dampings, max_frequency_hz: float) -> tuple[np.ndarray, np.ndarray]:
        """Largest real part of the roots and the frequency of that root, per bit damping.

        The dampings are visited in increasing order, each from the previous roots
        (continuation), seeded afresh at the first and whenever roots merge.

        Parameters
        ----------
        dampings : array_like
            Bit dampings d [N·m·s/rad].
        max_frequency_hz : float
            Highest root frequency considered [Hz].

        Returns
        -------
        growth_rate_1_s, frequency_hz : ndarray
            Shaped like ``dampings``: max Re s [1/s] and Im s/2π of that root [Hz].
        """
        growth, frequency, _ = self._growth(dampings, max_frequency_hz)
        return growth, frequency

    def _growth(self, dampings, max_frequency_hz: float, seeds=None):
        """:meth:`growth` from ``seeds`` at the smallest damping (fresh seeds when None or
        when they lose a root), and the roots there (seeds for a neighbouring grid row)."""
        dampings = np.asarray(dampings, dtype=float)
        flat = dampings.ravel()
        growth, frequency = np.empty(flat.size), np.empty(flat.size)
        previous, first = seeds, None
        for k in np.argsort(flat, kind="stable"):
            roots, lost = None, True
            if previous is not None and previous.size:
                roots, lost = self._roots(flat[k], max_frequency_hz, seeds=previous)
                lost = lost or roots.size < previous.size
            if lost:
                roots, _ = self._roots(flat[k], max_frequency_hz)
            if roots.size == 0:
                raise InputError(
                    "no root of the closed loop converged below max_frequency_hz; raise it",
                    parameter="max_frequency_hz",
                )
            previous = roots
            first = roots if first is None else first
            kept = roots[roots.imag <= 2 * np.pi * max_frequency_hz]
            kept = roots if kept.size == 0 else kept
            j = int(np.argmax(kept.real))
            growth[k], frequency[k] = kept[j].real, kept[j].imag / (2 * np.pi)
        return growth.reshape(dampings.shape), frequency.reshape(dampings.shape), first


def _distinct(roots: np.ndarray) -> np.ndarray:
    out: list[complex] = []
    for r in roots[np.argsort(np.abs(roots))]:
        if all(abs(r - q) > 1e-6 * max(abs(r), 1e-3) for q in out):
            out.append(complex(r))
    return np.asarray(out, dtype=complex)


def top_impedance(case, controller: str | None):
    """``Y(s) = −1/Z_td(s)`` of a case's controller [N·m·s/rad], or None for a ``speed`` one.

    Parameters
    ----------
    case : drillwave.case.Case
        The case.
    controller : str or None
        A ``controllers`` entry; None for the first.
    """
    from drillwave.control.controllers import Controller

    chosen = Controller.from_case(case, controller)
    if chosen.kind == "speed":
        return None

    def impedance(s):
        return -1.0 / chosen.top_drive_mobility(s)

    return impedance
