"""Drillstring mobility figures: Shor (2016) Fig. 5.27–5.30 and the spectrograms of
Fig. 5.31–5.35.

- :func:`plot_mobility` draws one :class:`~drillwave.analysis.mobility.MobilityResult`: the
  well path with the bit at a few depths on the left, the mobility against frequency on log
  (top) and linear (bottom) axes on the right (``kind="depths"``), or the rows stacked into a
  frequency × bit depth map beside the well path (``kind="spectrogram"``);
- :func:`plot_wells` draws several results (one per well) at one bit depth, as Fig. 5.27–5.30
  compare the four wells of §5.7.2; :func:`plot_spectrograms` their spectrograms side by side
  on one colour scale.
"""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    light_grid,
    small_legend,
    to_display,
    unit_names,
    wrapped_title,
)

KINDS = ("depths", "spectrogram")
"""Figures of one mobility map."""

DEFAULT_FRACTIONS = (0.4, 0.6, 0.8, 1.0)
"""Default bit depths of ``kind="depths"``, as fractions of the deepest (2000, 3000, 4000 and
5000 m for a 5000 m map, the depths of Fig. 5.27–5.30)."""


def _panels(ax, count: int, names: str, layout: str):
    """A figure with the well path on the left and ``count - 1`` panels on the right."""
    if ax is not None:
        panels = list(ax)
        if len(panels) != count:
            raise InputError(f"ax must be {count} Axes ({names})", parameter="ax")
        return panels[0].figure, panels
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(12.0, 6.5), constrained_layout=True)
    grid = fig.add_gridspec(count - 1, 2, width_ratios=(1.0, 2.2))
    well = fig.add_subplot(grid[:, 0])
    right = [fig.add_subplot(grid[i, 1]) for i in range(count - 1)]
    if layout == "shared":
        for other in right[1:]:
            other.sharex(right[0])
    return fig, [well, *right]


def _well_panel(ax, paths, labels, bits, units: str) -> None:
    """TVD against horizontal displacement of each path, the bit of each marked."""
    lu = unit_names(units)["length"]
    for k, (path, label, marks) in enumerate(zip(paths, labels, bits, strict=True)):
        color = f"C{k}"
        ax.plot(
            to_display(path.displacement_m, "length", lu),
            to_display(path.tvd_m, "length", lu),
            color=color,
            label=label,
        )
        x, y = path.at(marks)
        ax.plot(to_display(x, "length", lu), to_display(y, "length", lu), "o", color=color, ms=4)
    depth_downwards(ax)
    ax.set_xlabel(axis_label("horizontal displacement", lu))
    ax.set_ylabel(axis_label("TVD", lu))
    ax.set_title("well path (dots: the bit)")
    ax.set_aspect("equal", adjustable="datalim")
    light_grid(ax)
    if any(labels):
        small_legend(ax)


def _curves(ax_log, ax_lin, fs, curves, labels, scale: float, unit: str) -> None:
    for k, (f, y, label) in enumerate(zip(fs, curves, labels, strict=True)):
        ax_log.semilogy(f, y * scale, color=f"C{k}", lw=1.0, label=label)
        ax_lin.plot(f, y * scale, color=f"C{k}", lw=1.0, label=label)
    for ax in (ax_log, ax_lin):
        ax.set_ylabel(f"|ω/τ| at the bit [{unit}]")
        light_grid(ax)
    ax_lin.set_xlabel("frequency [Hz]")
    small_legend(ax_log, "upper right")


def _picked_rows(result, depths_m) -> list[int]:
    if depths_m is None:
        deepest = float(np.max(result.bit_depth_m))
        targets = [fraction * deepest for fraction in DEFAULT_FRACTIONS]
    else:
        targets = np.atleast_1d(np.asarray(depths_m, dtype=float)).tolist()
        if not targets or not all(np.isfinite(targets)):
            raise InputError("depths_m must be one or more bit depths [m]", parameter="depths_m")
    return list(dict.fromkeys(result.row(d) for d in targets))


def plot_mobility(result, ax=None, units: str = "si", *, kind: str = "depths", depths_m=None):
    """One mobility map as Fig. 5.27–5.30 (``depths``) or as Fig. 5.31–5.35 (``spectrogram``).

    Parameters
    ----------
    result : drillwave.analysis.mobility.MobilityResult
        The map.
    ax : sequence of matplotlib.axes.Axes, optional
        Three Axes (well path, log, linear) for ``depths``, two (well path, map) for
        ``spectrogram``; a new figure when omitted.
    units : {'si', 'oilfield'}
        Depths and displacements in m or ft, the mobility per N·m or per ft·lbf.
    kind : {'depths', 'spectrogram'}
        The figure (:meth:`~drillwave.analysis.mobility.MobilityResult.plot`).
    depths_m : array_like, optional
        Bit depths of the curves of ``depths`` [m] (each the map's nearest); default near
        40, 60, 80 and 100 % of the deepest.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        An unknown ``kind``, ``depths_m`` with a spectrogram or not numbers, ``ax`` not the
        number of Axes the figure needs, units other than si or oilfield.
    """
    shown = unit_names(units)
    lu = shown["length"]
    if kind not in KINDS:
        raise InputError(f"kind '{kind}' is not one of {', '.join(KINDS)}", parameter="kind")
    scale, unit = result.mobility_scale(units), result.mobility_unit(units)
    title = wrapped_title(
        f"{result.case_title or 'mobility'}: drillstring mobility at the bit\n"
        f"{result.top_text}; {result.damping_assumptions.text(units, figure=True)}"
    )
    if kind == "spectrogram":
        if depths_m is not None:
            raise InputError(
                "depths_m picks the curves of kind='depths'; a spectrogram shows every depth",
                parameter="depths_m",
            )
        fig, (ax_well, ax_map) = _panels(ax, 2, "well path, spectrogram", "single")
        _well_panel(ax_well, [result.well_path], [""], [result.bit_depth_m[[0, -1]]], units)
        _spectrogram(ax_map, result, scale, unit, lu)
        fig.suptitle(title)
        return fig
    rows = _picked_rows(result, depths_m)
    fig, (ax_well, ax_log, ax_lin) = _panels(ax, 3, "well path, log, linear", "shared")
    depths = result.bit_depth_m[rows]
    labels = [f"bit at {to_display(d, 'length', lu):.0f} {lu}" for d in depths]
    _well_panel(ax_well, [result.well_path], [""], [depths], units)
    curves = result.mobility[rows]
    _curves(ax_log, ax_lin, [result.frequency_hz] * len(rows), curves, labels, scale, unit)
    fig.suptitle(title)
    return fig


def _spectrogram(ax, result, scale: float, unit: str, lu: str) -> None:
    from matplotlib.colors import LogNorm

    depth = to_display(result.bit_depth_m, "length", lu)
    values = result.mobility * scale
    positive = values[values > 0]
    norm = LogNorm(vmin=positive.min(), vmax=positive.max()) if positive.size else None
    if depth.size > 1:
        mesh = ax.pcolormesh(
            result.frequency_hz, depth, values, norm=norm, shading="nearest", cmap="viridis"
        )
        ax.figure.colorbar(mesh, ax=ax, label=f"|ω/τ| at the bit [{unit}]")
        depth_downwards(ax)
        ax.set_ylabel(axis_label("bit depth", lu))
    else:
        ax.semilogy(result.frequency_hz, values[0])
        ax.set_ylabel(f"|ω/τ| at the bit [{unit}]")
    ax.set_xlabel("frequency [Hz]")
    ax.set_title("spectrogram: the mobility stacked over bit depth")


def plot_wells(results, bit_depth_m: float, ax=None, units: str | None = None):
    """Several wells at one bit depth, as Shor (2016) Fig. 5.27–5.30 compare the four wells.

    Parameters
    ----------
    results : sequence of drillwave.analysis.mobility.MobilityResult
        One map per well (each must hold a bit depth within 1 m of ``bit_depth_m``).
    bit_depth_m : float
        The bit depth [m].
    ax : sequence of three matplotlib.axes.Axes, optional
        Well paths, log mobility, linear mobility; a new figure when omitted.
    units : {'si', 'oilfield'}, optional
        Unit system; default the first result's.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        No results, or a result without that bit depth (``bit_depth_m``).
    """
    results = list(results)
    if not results:
        raise InputError("give one or more mobility results", parameter="results")
    units = results[0].display_units(units)
    lu = unit_names(units)["length"]
    rows = []
    for r in results:
        i = r.row(bit_depth_m)
        if abs(r.bit_depth_m[i] - float(bit_depth_m)) > 1.0:
            raise InputError(
                f"{r.case_title or 'a result'} has no bit depth at {float(bit_depth_m):g} m "
                f"(nearest {r.bit_depth_m[i]:g} m)",
                parameter="bit_depth_m",
            )
        rows.append(i)
    fig, (ax_well, ax_log, ax_lin) = _panels(ax, 3, "well paths, log, linear", "shared")
    labels = [r.case_title for r in results]
    _well_panel(
        ax_well,
        [r.well_path for r in results],
        labels,
        [r.bit_depth_m[[i]] for r, i in zip(results, rows, strict=True)],
        units,
    )
    _curves(
        ax_log,
        ax_lin,
        [r.frequency_hz for r in results],
        [r.mobility[i] for r, i in zip(results, rows, strict=True)],
        labels,
        results[0].mobility_scale(units),
        results[0].mobility_unit(units),
    )
    shown = to_display(float(bit_depth_m), "length", lu)
    fig.suptitle(wrapped_title(f"drillstring mobility with the bit at {shown:.0f} {lu}"))
    return fig


def plot_spectrograms(results, units: str | None = None):
    """The spectrograms of several wells side by side on one colour scale (Fig. 5.31–5.35):
    the well path above, the frequency × bit depth map below, one column per well.

    Parameters
    ----------
    results : sequence of drillwave.analysis.mobility.MobilityResult
        One map per well, each of two or more bit depths.
    units : {'si', 'oilfield'}, optional
        Unit system; default the first result's.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        No results, or a result of a single bit depth (``results``).
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    results = list(results)
    if not results or any(r.bit_depth_m.size < 2 for r in results):
        raise InputError(
            "give one or more mobility results of two or more bit depths", parameter="results"
        )
    units = results[0].display_units(units)
    lu = unit_names(units)["length"]
    scale, unit = results[0].mobility_scale(units), results[0].mobility_unit(units)
    values = [r.mobility * scale for r in results]
    norm = LogNorm(vmin=min(v.min() for v in values), vmax=max(v.max() for v in values))
    fig, axes = plt.subplots(
        2,
        len(results),
        figsize=(3.6 * len(results) + 1.0, 8.0),
        gridspec_kw={"height_ratios": (1.0, 2.4)},
        constrained_layout=True,
        squeeze=False,
    )
    for k, (r, v) in enumerate(zip(results, values, strict=True)):
        ax_well, ax_map = axes[0, k], axes[1, k]
        _well_panel(ax_well, [r.well_path], [""], [r.bit_depth_m[[0, -1]]], units)
        ax_well.set_title(r.case_title or "well", fontsize="medium")
        depth = to_display(r.bit_depth_m, "length", lu)
        mesh = ax_map.pcolormesh(
            r.frequency_hz, depth, v, norm=norm, shading="nearest", cmap="viridis"
        )
        depth_downwards(ax_map)
        ax_map.set_xlabel("frequency [Hz]")
        ax_map.set_ylabel(axis_label("bit depth", lu) if k == 0 else "")
    fig.colorbar(mesh, ax=axes[1, :].tolist(), label=f"|ω/τ| at the bit [{unit}]")
    fig.suptitle("drillstring mobility stacked over bit depth (spectrograms)")
    return fig


__all__ = ["DEFAULT_FRACTIONS", "KINDS", "plot_mobility", "plot_spectrograms", "plot_wells"]
