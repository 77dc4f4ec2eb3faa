"""The lumped n-DOF model as a system: matrices, state space, G(s), modes, time stepping.

:class:`LumpedModel` is built by :func:`drillwave.time.lumped.lumped_model` (whose docstring
gives the lumping rule, Shor 2016 eq. 3.99–3.104 and 5.12–5.16 with the erratum of eq. 3.100 /
5.13). State ``z = [q, r, v]``: spring twists (axial: elongations), deflections of the springs
to ground, lump speeds. Torques are transmitted torques, what the part above exerts on the part
below, positive in the drilling direction (axial forces positive downhole, compression).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from drillwave.errors import InputError, whole_number_argument
from drillwave.time.lumped_kernels import (
    dense_discretisation,
    modal_discretisation,
    numeric_array,
    step_dense,
    step_modal,
    time_axis,
    tridiagonal_solve,
)

INPUTS = ("top", "top_speed", "top_torque", "bit_torque", "node_torques")
"""Input names of :meth:`LumpedModel.state_space` (axial: ``top_force``, ``bit_force``,
``node_forces`` are accepted for the torque names)."""

OUTPUTS = ("top_speed", "bit_speed", "top_torque", "bit_torque", "speeds", "torques")
"""Output names of :meth:`LumpedModel.state_space` (axial: ``*_force`` / ``forces``)."""

HOLDS = ("zoh", "foh")
"""How :meth:`LumpedModel.simulate` holds the input between samples."""

METHODS = ("auto", "modal", "dense")
"""How :meth:`LumpedModel.simulate` steps: in modal coordinates or with the dense matrices."""

_AXIAL_ALIASES = {
    "top_force": "top_torque",
    "bit_force": "bit_torque",
    "node_forces": "node_torques",
    "forces": "torques",
}
_RIGID_EIGENVALUE = 1e-9
"""Eigenvalues ``ω²`` below this fraction of the largest are rigid-body modes (dropped)."""


# ------------------------------------------------------------------------------------------
# Results
# ------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class LumpedModes:
    """Undamped natural frequencies and mode shapes of a lumped model.

    Attributes
    ----------
    frequency_hz : ndarray, shape (k,)
        Natural frequencies [Hz], ascending; rigid-body (zero-frequency) modes left out.
    shapes : ndarray, shape (k, n)
        Mode shapes at the lumps (the degrees of freedom), normalised to max |φ| = 1 with the
        largest entry positive (as :func:`drillwave.frequency.modes.mode_shapes`).
    node_md_m : ndarray, shape (n,)
        MD of the lumps [m].
    """

    frequency_hz: np.ndarray
    shapes: np.ndarray
    node_md_m: np.ndarray


@dataclass(frozen=True, eq=False)
class LumpedSimulation:
    """Time response of a lumped model (:meth:`LumpedModel.simulate`).

    Attributes
    ----------
    time_s : ndarray, shape (nt,)
        Sample times [s].
    output : ndarray, shape (nt, ny)
        The outputs at the sample times, SI ([rad/s], [N·m]; axial [m/s], [N]).
    output_names : tuple of str
        Name of each column of ``output`` (``speeds[i]``, ``torques[j]`` for the vectors).
    input_names : tuple of str
        Name of each input column.
    final_state : ndarray, shape (nz,)
        The state ``[q, r, v]`` at the last sample.
    method : {'modal', 'dense'}
        How it was stepped.
    """

    time_s: np.ndarray
    output: np.ndarray
    output_names: tuple[str, ...]
    input_names: tuple[str, ...]
    final_state: np.ndarray
    method: str

    def signal(self, name: str) -> np.ndarray:
        """One output column by name, shape (nt,).

        Parameters
        ----------
        name : str
            One of :attr:`output_names`.
        """
        if name not in self.output_names:
            raise InputError(
                f"no output '{name}'; the outputs are {', '.join(self.output_names)}",
                parameter="name",
            )
        return self.output[:, self.output_names.index(name)]


# ------------------------------------------------------------------------------------------
# The model
# ------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class LumpedModel:
    """A chain of ``n`` lumped inertias on springs (Shor 2016 eq. 3.99–3.104, 5.12–5.16).

    Build it with :func:`lumped_model`. Lumps (degrees of freedom) are numbered from the top;
    spring ``j`` joins chain node ``j`` (upper) to ``j + 1`` (lower); a fixed end is a chain
    node that is the support, not a lump.

    Attributes
    ----------
    motion : {'axial', 'torsional'}
    inertia : ndarray, shape (n,)
        Lump inertias [kg·m²] (axial [kg]), the diagonal of :attr:`mass`.
    spring_stiffness : ndarray, shape (m,)
        ``k_j`` [N·m/rad] (axial [N/m]).
    spring_damping : ndarray, shape (m,)
        Dashpot in parallel with each spring [N·m·s/rad] (axial [N·s/m]): the loss factor's
        equivalent at :attr:`damping_frequency_hz`.
    ground_stiffness : ndarray, shape (n,)
        Springs from lumps to ground [N·m/rad] (the end attachments' springs).
    ground_damping : ndarray, shape (n,)
        Dampers from lumps to ground [N·m·s/rad]: viscous damping per length lumped, and the
        end attachments' dampers.
    node_md_m : ndarray, shape (n,)
        MD of the lumps [m] (grid nodes).
    node_index : ndarray of int, shape (n,)
        Grid node of each lump.
    chain_md_m : ndarray, shape (m + 1,)
        MD of the chain nodes [m], supports included.
    top_fixed, bit_fixed : bool
        Whether the end is a support (``fixed`` attachment): its motion is prescribed (the
        ``top_speed`` input) or zero.
    top_support_inertia, bit_support_inertia : float
        Inertia lumped at a fixed end's chain node [kg·m²] (axial [kg]); 0 at an end that is
        not fixed. It moves with the support: a speed-driven top delivers
        ``top_torque + top_support_damping·ω_0 + top_support_inertia·dω_0/dt``.
    top_support_damping, bit_support_damping : float
        Viscous damping to ground lumped at a fixed end's chain node [N·m·s/rad]; 0 at an
        end that is not fixed.
    damping_frequency_hz : float
        Frequency the damping sources and the loss factor's dashpots are evaluated at [Hz].
    top_kind, bit_kind : str
        The model's attachment kinds.
    """

    motion: str
    inertia: np.ndarray
    spring_stiffness: np.ndarray
    spring_damping: np.ndarray
    ground_stiffness: np.ndarray
    ground_damping: np.ndarray
    node_md_m: np.ndarray
    node_index: np.ndarray
    chain_md_m: np.ndarray
    top_fixed: bool
    bit_fixed: bool
    top_support_inertia: float
    bit_support_inertia: float
    top_support_damping: float
    bit_support_damping: float
    damping_frequency_hz: float
    top_kind: str
    bit_kind: str

    # --- matrices ----------------------------------------------------------------------

    @property
    def n_dof(self) -> int:
        """Number of lumps (degrees of freedom)."""
        return int(self.inertia.size)

    @property
    def n_springs(self) -> int:
        """Number of springs between chain nodes."""
        return int(self.spring_stiffness.size)

    @property
    def mass(self) -> np.ndarray:
        """Mass (inertia) matrix ``M`` (n, n) [kg·m²] or [kg], diagonal (eq. 3.101)."""
        return np.diag(self.inertia)

    @property
    def stiffness(self) -> np.ndarray:
        """Stiffness matrix ``K`` (n, n) [N·m/rad] or [N/m], tridiagonal (eq. 3.102, 5.14)."""
        return self._assemble(self.spring_stiffness, self.ground_stiffness)

    @property
    def damping(self) -> np.ndarray:
        """Damping matrix ``C`` (n, n) [N·m·s/rad] or [N·s/m]: the ground dampers on the
        diagonal (eq. 3.101) plus the springs' dashpots (tridiagonal)."""
        return self._assemble(self.spring_damping, self.ground_damping)

    def _incidence(self) -> tuple[np.ndarray, np.ndarray]:
        """``D`` (m, n) with ``q = D u + d0 u_0`` and the top-support column ``d0`` (m,)."""
        n, m = self.n_dof, self.n_springs
        offset = 1 if self.top_fixed else 0
        inc = np.zeros((m, n))
        for j in range(m):
            upper, lower = j - offset, j + 1 - offset
            if 0 <= upper < n:
                inc[j, upper] = 1.0
            if 0 <= lower < n:
                inc[j, lower] = -1.0
        d0 = np.zeros(m)
        if self.top_fixed:
            d0[0] = 1.0
        return inc, d0

    def _assemble(self, spring_values, ground_values) -> np.ndarray:
        inc, _ = self._incidence()
        return inc.T @ (spring_values[:, None] * inc) + np.diag(ground_values)

    # --- signals -----------------------------------------------------------------------

    def _word(self) -> str:
        return "force" if self.motion == "axial" else "torque"

    def _names(self, names, allowed, parameter: str) -> list[str]:
        """``names`` (a name or a sequence of names) as canonical names, checked."""
        items = [names] if isinstance(names, str) else list(names)
        if not items:
            raise InputError(f"{parameter} must name at least one signal", parameter=parameter)
        out = []
        for item in items:
            key = _AXIAL_ALIASES.get(item, item) if isinstance(item, str) else item
            if key not in allowed:
                raise InputError(
                    f"{parameter} '{item}' is not one of {', '.join(allowed)}",
                    parameter=parameter,
                )
            if key in out:
                raise InputError(f"{parameter} names '{item}' twice", parameter=parameter)
            out.append(key)
        return out

    def _input_columns(self, inputs) -> tuple[list, list[str]]:
        """Input columns as ``('speed',)`` or ``('load', lump)`` and their names."""
        word = self._word()
        columns, labels = [], []
        for name in self._names(inputs, INPUTS, "inputs"):
            if name == "top":
                name = "top_speed" if self.top_fixed else "top_torque"
            if name == "top_speed":
                if not self.top_fixed:
                    raise InputError(
                        "a top_speed input needs a fixed (speed-driven) top; this top is "
                        f"'{self.top_kind}': use top_torque",
                        parameter="inputs",
                    )
                columns.append(("speed",))
                labels.append("top_speed")
            elif name == "top_torque":
                if self.top_fixed:
                    raise InputError(
                        f"a fixed top is driven by top_speed, not by a top_{word}",
                        parameter="inputs",
                    )
                columns.append(("load", 0))
                labels.append(f"top_{word}")
            elif name == "bit_torque":
                if self.bit_fixed:
                    raise InputError(
                        f"a fixed bit does not move: no bit_{word} input", parameter="inputs"
                    )
                columns.append(("load", self.n_dof - 1))
                labels.append(f"bit_{word}")
            else:
                columns += [("load", i) for i in range(self.n_dof)]
                labels += [f"node_{word}s[{i}]" for i in range(self.n_dof)]
        if len(set(columns)) != len(columns):
            raise InputError("inputs name one input twice", parameter="inputs")
        return columns, labels

    def _output_rows(self, outputs, columns) -> tuple[list, list[str]]:
        """Output rows as ``('speed', lump)``, ``('top_speed',)`` or ``('torque', spring)``."""
        word = self._word()
        rows, labels = [], []
        for name in self._names(outputs, OUTPUTS, "outputs"):
            if name == "top_speed":
                if self.top_fixed:
                    if ("speed",) not in columns:
                        raise InputError(
                            "a fixed top without the top_speed input does not move",
                            parameter="outputs",
                        )
                    rows.append(("top_speed",))
                else:
                    rows.append(("speed", 0))
                labels.append("top_speed")
            elif name == "bit_speed":
                if self.bit_fixed:
                    raise InputError("a fixed bit does not move: no bit_speed", parameter="outputs")
                rows.append(("speed", self.n_dof - 1))
                labels.append("bit_speed")
            elif name in ("top_torque", "bit_torque"):
                rows.append(("torque", 0 if name == "top_torque" else self.n_springs - 1))
                labels.append(name.replace("torque", word))
            elif name == "speeds":
                rows += [("speed", i) for i in range(self.n_dof)]
                labels += [f"speeds[{i}]" for i in range(self.n_dof)]
            else:
                rows += [("torque", j) for j in range(self.n_springs)]
                labels += [f"{word}s[{j}]" for j in range(self.n_springs)]
        return rows, labels

    # --- state space -------------------------------------------------------------------

    def state_names(self) -> tuple[str, ...]:
        """Names of the state variables ``[q, r, v]``: ``twist[j]`` (axial ``elongation[j]``)
        of each spring, ``ground[i]`` of each spring to ground at lump ``i``, ``speed[i]``."""
        q = "elongation" if self.motion == "axial" else "twist"
        grounded = np.flatnonzero(self.ground_stiffness > 0)
        return (
            tuple(f"{q}[{j}]" for j in range(self.n_springs))
            + tuple(f"ground[{i}]" for i in grounded)
            + tuple(f"speed[{i}]" for i in range(self.n_dof))
        )

    def state_space(self, inputs="top", outputs="bit_speed"):
        """The model as ``ż = A z + B w``, ``y = C z + D w`` (Shor 2016 eq. 3.103, 5.15).

        State ``z = [q, r, v]`` (:meth:`state_names`): spring twists ``q = D u + d_0 u_0``,
        deflections ``r`` of the springs to ground, lump speeds ``v``;
        ``q̇ = D v + d_0 ω_0``, ``ṙ = v_grounded``,
        ``M v̇ = −Dᵀ(K_s q + C_s q̇) − C_g v − K_g r + loads``.

        Inputs (``w``, in the order named):

        - ``top``: ``top_speed`` for a fixed top, else ``top_torque`` (the default);
        - ``top_speed``: speed ω_0 of a fixed (speed-driven) top [rad/s] — eq. 5.15's ideal
          velocity source;
        - ``top_torque``: external torque on the top lump [N·m] (a top that is not fixed);
        - ``bit_torque``: external torque on the bit lump [N·m], positive in the drilling
          direction (a rock's resisting torque enters negative);
        - ``node_torques``: the general form, an external torque on every lump (n inputs).

        Outputs (``y``, in the order named):

        - ``bit_speed`` (default), ``top_speed``: speed of the bit lump, of the top lump (for a
          speed-driven top the input itself);
        - ``top_torque``, ``bit_torque``: torque transmitted by the first / last spring, the
          pipe torque below the top lump and above the bit lump (a speed-driven top delivers
          more by its support's share, :attr:`top_support_inertia`);
        - ``speeds`` (n), ``torques`` (m): the general form, every lump speed and every
          spring torque.

        Axial models take ``top_force``, ``bit_force``, ``node_forces``, ``forces`` [N] and
        speeds in [m/s].

        Parameters
        ----------
        inputs : str or sequence of str
            Input names (above); default ``'top'``.
        outputs : str or sequence of str
            Output names (above); default ``'bit_speed'``.

        Returns
        -------
        A, B, C, D : ndarray
            Shapes (nz, nz), (nz, nw), (ny, nz), (ny, nw), SI.
        """
        columns, _ = self._input_columns(inputs)
        rows, _ = self._output_rows(outputs, columns)
        return self._matrices(columns, rows)

    def _matrices(self, columns, rows):
        n, m = self.n_dof, self.n_springs
        inc, d0 = self._incidence()
        grounded = np.flatnonzero(self.ground_stiffness > 0)
        g = grounded.size
        nz = m + g + n
        minv = 1.0 / self.inertia
        ks, cs = self.spring_stiffness, self.spring_damping
        a = np.zeros((nz, nz))
        a[:m, m + g :] = inc
        a[m + np.arange(g), m + g + grounded] = 1.0
        a[m + g :, :m] = -minv[:, None] * (inc.T * ks[None, :])
        a[m + g + grounded, m + np.arange(g)] = -minv[grounded] * self.ground_stiffness[grounded]
        a[m + g :, m + g :] = -minv[:, None] * self.damping
        b = np.zeros((nz, len(columns)))
        for col, what in enumerate(columns):
            if what[0] == "speed":
                b[:m, col] = d0
                b[m + g :, col] = -minv * (inc.T @ (cs * d0))
            else:
                b[m + g + what[1], col] = minv[what[1]]
        c = np.zeros((len(rows), nz))
        d = np.zeros((len(rows), len(columns)))
        speed_col = columns.index(("speed",)) if ("speed",) in columns else None
        for row, what in enumerate(rows):
            if what[0] == "speed":
                c[row, m + g + what[1]] = 1.0
            elif what[0] == "top_speed":
                d[row, speed_col] = 1.0
            else:
                j = what[1]
                c[row, j] = ks[j]
                c[row, m + g :] = cs[j] * inc[j]
                if speed_col is not None:
                    d[row, speed_col] = cs[j] * d0[j]
        return a, b, c, d

    def transfer_function(self, s, inputs="top", outputs="bit_speed") -> np.ndarray:
        """``G(s)`` of Shor (2016) eq. 3.104 / 5.16, vectorised over ``s``.

        ``(M s² + C s + K) V = s·loads − Dᵀ(K_s + s C_s) d_0 ω_0`` is solved for the lump
        speeds by a tridiagonal elimination with partial pivoting per ``s`` (compiled); spring
        torques follow as ``(K_s/s + C_s)(D V + d_0 ω_0)``. For a speed-driven top and the bit
        speed this is ``(k_1 + c_1 s) e_nᵀ (M s² + C s + K)⁻¹ e_1``: eq. 5.16 with the first
        spring's dashpot. Equal to ``C (sI − A)⁻¹ B + D`` of :meth:`state_space`.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable(s) [rad/s], e.g. ``2j·π·f``; finite, not a pole.
        inputs : str or sequence of str
            As :meth:`state_space`; default ``'top'``.
        outputs : str or sequence of str
            As :meth:`state_space`; default ``'bit_speed'``.

        Returns
        -------
        ndarray, complex
            Shape of ``s`` for one input and one output; else (ny, nw, *shape of s).

        Raises
        ------
        InputError
            ``s`` not finite, ``s = 0`` with a torque output, or ``s`` a pole of the model.
        """
        columns, _ = self._input_columns(inputs)
        rows, _ = self._output_rows(outputs, columns)
        s_arr = numeric_array(s, "s", complex)
        shape = s_arr.shape
        sv = s_arr.reshape(-1)
        if not np.all(np.isfinite(sv)):
            raise InputError("s must be finite", parameter="s")
        torque_out = any(r[0] == "torque" for r in rows)
        if torque_out and np.any(sv == 0):
            raise InputError(
                "s = 0 is a limit of the spring torques (k/s): evaluate at s != 0",
                parameter="s",
            )
        n = self.n_dof
        inc, d0 = self._incidence()
        ks, cs = self.spring_stiffness, self.spring_damping
        kmat, cmat = self.stiffness, self.damping
        s2 = sv[:, None]
        diag = s2**2 * self.inertia[None, :] + s2 * np.diag(cmat) + np.diag(kmat)
        off = s2 * np.diag(cmat, 1) + np.diag(kmat, 1)
        rhs = np.zeros((sv.size, n, len(columns)), dtype=complex)
        for col, what in enumerate(columns):
            if what[0] == "speed":
                rhs[:, :, col] = -(inc.T @ (d0 * ks))[None, :] - s2 * (inc.T @ (d0 * cs))[None]
            else:
                rhs[:, what[1], col] = sv
        speeds, ok = tridiagonal_solve(
            np.ascontiguousarray(off), np.ascontiguousarray(diag), np.ascontiguousarray(off), rhs
        )
        if not np.all(ok):
            bad = sv[~ok][0]
            raise InputError(f"s = {bad:.6g} is a pole of the lumped model", parameter="s")
        v0 = np.array([1.0 if what[0] == "speed" else 0.0 for what in columns])
        out = np.empty((len(rows), len(columns), sv.size), dtype=complex)
        with np.errstate(divide="ignore", invalid="ignore"):
            for row, what in enumerate(rows):
                if what[0] == "speed":
                    out[row] = speeds[:, what[1], :].T
                elif what[0] == "top_speed":
                    out[row] = v0[:, None]
                else:
                    j = what[1]
                    relative = np.einsum("i,kic->ck", inc[j], speeds) + (d0[j] * v0)[:, None]
                    out[row] = (ks[j] / sv + cs[j])[None, :] * relative
        if len(rows) == 1 and len(columns) == 1:
            return out[0, 0].reshape(shape)
        return out.reshape((len(rows), len(columns), *shape))

    # --- modes -------------------------------------------------------------------------

    def modes(self, count: int | None = None) -> LumpedModes:
        """Undamped natural frequencies and shapes: ``K φ = ω² M φ`` (generalised, symmetric).

        Solved as the symmetric tridiagonal problem ``M^{-1/2} K M^{-1/2}``
        (:func:`scipy.linalg.eigh_tridiagonal`); rigid-body modes (ω² ≤ 1e-9 ω²_max) are
        left out, as :func:`drillwave.frequency.modes.natural_frequencies` leaves them out.

        Parameters
        ----------
        count : int, optional
            Number of lowest modes; default all.

        Returns
        -------
        LumpedModes
        """
        if count is not None:
            count = whole_number_argument(count, "count", minimum=1, maximum=self.n_dof)
        root = 1.0 / np.sqrt(self.inertia)
        kmat = self.stiffness
        diag = np.diag(kmat) * root**2
        off = np.diag(kmat, 1) * root[:-1] * root[1:]
        if self.n_dof == 1:
            lam, vec = diag.copy(), np.ones((1, 1))
        else:
            lam, vec = scipy.linalg.eigh_tridiagonal(diag, off)
        keep = lam > _RIGID_EIGENVALUE * max(float(np.max(np.abs(lam))), 1e-300)
        lam, vec = lam[keep], vec[:, keep]
        if count is not None:
            lam, vec = lam[:count], vec[:, :count]
        shapes = (root[:, None] * vec).T
        if shapes.size:
            peak = shapes[np.arange(shapes.shape[0]), np.argmax(np.abs(shapes), axis=1)]
            shapes = shapes / peak[:, None]
        return LumpedModes(np.sqrt(lam) / (2 * np.pi), shapes, self.node_md_m.copy())

    # --- python-control ----------------------------------------------------------------

    def to_ss(self, inputs="top", outputs="bit_speed"):
        """The model as a :class:`control.StateSpace` with named signals and states.

        Parameters
        ----------
        inputs : str or sequence of str
            As :meth:`state_space`; default ``'top'``.
        outputs : str or sequence of str
            As :meth:`state_space`; default ``'bit_speed'``.

        Raises
        ------
        ImportError
            python-control is not installed (``pip install drillwave[control]``).
        """
        control = _control()
        columns, in_labels = self._input_columns(inputs)
        rows, out_labels = self._output_rows(outputs, columns)
        a, b, c, d = self._matrices(columns, rows)
        return control.ss(
            a, b, c, d, inputs=in_labels, outputs=out_labels, states=list(self.state_names())
        )

    def to_tf(self, inputs="top", outputs="bit_speed"):
        """The model as a :class:`control.TransferFunction` (from :meth:`to_ss`).

        Polynomial coefficients lose precision as the order grows (2n + m states): use it for
        small models (the dissertation's seven lumps); :meth:`to_ss` for large ones.

        Parameters
        ----------
        inputs : str or sequence of str
            As :meth:`state_space`; default ``'top'``.
        outputs : str or sequence of str
            As :meth:`state_space`; default ``'bit_speed'``.

        Raises
        ------
        ImportError
            python-control is not installed (``pip install drillwave[control]``).
        """
        control = _control()
        return control.ss2tf(self.to_ss(inputs, outputs))

    # --- time integration --------------------------------------------------------------

    def simulate(
        self,
        time_s,
        input_signal,
        *,
        inputs="top",
        outputs="bit_speed",
        initial_state=None,
        hold: str = "zoh",
        method: str = "auto",
    ) -> LumpedSimulation:
        """Time response by the exact discretisation of :meth:`state_space`, compiled.

        With step ``Δt``: ``z_{k+1} = e^{AΔt} z_k + Γ_0 w_k`` (``zoh``: the input held over each
        step) or ``+ Γ_1 (w_{k+1} − w_k)`` (``foh``: linear between samples); exact for inputs
        of that form at any ``Δt`` (the chain's stiffness sets no step limit). ``modal``
        diagonalises ``A = V Λ V⁻¹`` and steps each mode by ``e^{λΔt}`` with the scalar hold
        integrals ``Δt φ_1(λΔt)``, ``Δt φ_2(λΔt)`` (O(nz) per step); ``dense`` takes
        ``e^{AΔt}`` and the Γ from one :func:`scipy.linalg.expm` of the augmented system
        (O(nz²) per step). Both loops are numba-compiled, no Python per step.

        Parameters
        ----------
        time_s : array_like, shape (nt,)
            Sample times [s], equally spaced and increasing, nt ≥ 2.
        input_signal : array_like, shape (nt,) or (nt, nw)
            Input samples in SI, one column per input (one input may be 1-D).
        inputs : str or sequence of str
            As :meth:`state_space`; default ``'top'``.
        outputs : str or sequence of str
            As :meth:`state_space`; default ``'bit_speed'``.
        initial_state : array_like, shape (nz,), optional
            ``z`` at ``time_s[0]`` (:meth:`state_names`); default at rest (zeros).
        hold : {'zoh', 'foh'}
            Input between samples; default ``'zoh'``.
        method : {'auto', 'modal', 'dense'}
            ``auto`` (default): modal unless the eigenvector matrix's condition number exceeds
            :data:`MAX_MODAL_CONDITION` (a nearly defective ``A``, e.g. a critically damped
            mode), then dense.

        Returns
        -------
        LumpedSimulation
        """
        columns, in_labels = self._input_columns(inputs)
        rows, out_labels = self._output_rows(outputs, columns)
        a, b, c, d = self._matrices(columns, rows)
        if hold not in HOLDS:
            raise InputError(f"hold '{hold}' is not one of {', '.join(HOLDS)}", parameter="hold")
        if method not in METHODS:
            raise InputError(
                f"method '{method}' is not one of {', '.join(METHODS)}", parameter="method"
            )
        t = time_axis(time_s)
        u = numeric_array(input_signal, "input_signal")
        if u.ndim == 1 and len(columns) == 1:
            u = u[:, None]
        if u.shape != (t.size, len(columns)):
            raise InputError(
                f"input_signal has shape {u.shape}; expected ({t.size}, {len(columns)}): one "
                f"row per sample, one column per input ({', '.join(in_labels)})",
                parameter="input_signal",
            )
        if not np.all(np.isfinite(u)):
            raise InputError("input_signal must be finite", parameter="input_signal")
        nz = a.shape[0]
        if initial_state is None:
            z0 = np.zeros(nz)
        else:
            z0 = numeric_array(initial_state, "initial_state")
            if z0.shape != (nz,) or not np.all(np.isfinite(z0)):
                raise InputError(
                    f"initial_state must be {nz} finite values ({', '.join(self.state_names())})",
                    parameter="initial_state",
                )
        dt = float(t[1] - t[0])
        u = np.ascontiguousarray(u)
        modal = None if method == "dense" else modal_discretisation(a, b, c, dt, hold)
        if modal is None and method == "modal":
            raise InputError(
                "the state matrix is nearly defective (ill-conditioned eigenvectors): use "
                "method='dense' or 'auto'",
                parameter="method",
            )
        if modal is not None:
            mult, b0, b1, cm, vec, keep, weight = modal
            xi0 = np.linalg.solve(vec, z0.astype(complex))[keep]
            y, xi = step_modal(mult, b0, b1, cm, d, u, xi0)
            z = (vec[:, keep] @ (weight * xi)).real
            used = "modal"
        else:
            ad, b0, b1 = dense_discretisation(a, b, dt, hold)
            y, z = step_dense(ad, b0, b1, c, d, u, z0)
            used = "dense"
        return LumpedSimulation(t, y, tuple(out_labels), tuple(in_labels), z, used)


def _control():
    try:
        import control
    except ImportError as err:  # pragma: no cover - depends on the environment
        raise ImportError(
            "python-control is needed for to_ss()/to_tf(): pip install drillwave[control]"
        ) from err
    return control
