"""Well paths from directional surveys by the minimum curvature method.

A survey is a list of stations (measured depth, inclination, azimuth). Between two stations the
minimum curvature method takes the well path to be the circular arc that is tangent to both
station directions (Shor 2016 Appendix C, after Sawaryn and Thorogood 2005). Positions follow
from the ratio factor ``RF = 2/β tan(β/2)`` (Shor 2016 eqs. C.8–C.11), and points between the
stations lie on the same arc, found by spherical linear interpolation (slerp) of the tangent
vectors (eq. C.16 has a typo; see docs/models/errata.md).

Frame: north, east, vertical (down); ``tvd`` positive downwards. Inclination is measured from
the vertical (0 = straight down, 90° horizontal, > 90° pointing upwards), azimuth clockwise
from north. Angles are degrees at this module's public surface and radians inside.

The pure function :func:`minimum_curvature` works on arrays and has no Python loop over
stations; :func:`survey_from_stations` validates and builds a :class:`Survey`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError, format_value
from drillwave.limits import MAX_STATIONS, check_size
from drillwave.results import Result
from drillwave.units import from_si

_SERIES_BELOW = 1e-4
"""Doglegs [rad] below which the ratio factor uses its Taylor series (exact to < 1e-18)."""

_OPPOSITE_LIMIT = np.pi * (1.0 - 1e-9)
"""Doglegs [rad] at or above this are two opposite tangents: the arc is undefined."""

LISTED_ROUNDING = 0.01
"""Rounding step of a survey file's listed numbers: MD (in the file's depth unit), inclination
and azimuth [deg] and DLS [deg/30 m or deg/100 ft] (a vendor report lists two decimals), the
basis of :func:`listed_dls_tolerance_deg_per_30m`."""


# ---------------------------------------------------------------------------------------------
# Pure array functions
# ---------------------------------------------------------------------------------------------


def tangent_vectors(inc_rad, azi_rad) -> np.ndarray:
    """Unit tangent vectors (north, east, down) of the well path, Shor (2016) eq. C.2.

    Parameters
    ----------
    inc_rad, azi_rad : array_like, shape (...)
        Inclination from the vertical and azimuth from north [rad].

    Returns
    -------
    ndarray, shape (..., 3)
        ``(sin θ cos φ, sin θ sin φ, cos θ)``.
    """
    inc = np.asarray(inc_rad, dtype=float)
    azi = np.asarray(azi_rad, dtype=float)
    sin_inc = np.sin(inc)
    return np.stack([sin_inc * np.cos(azi), sin_inc * np.sin(azi), np.cos(inc)], axis=-1)


def dogleg_angle(t1, t2) -> np.ndarray:
    """Angle between unit tangent vectors [rad], the dogleg β of Shor (2016) eq. C.8.

    Computed as ``2 atan2(|t2 − t1|, |t2 + t1|)``, which equals eq. C.8 and keeps full
    relative precision both for tiny doglegs and near 180°.

    Parameters
    ----------
    t1, t2 : array_like, shape (..., 3)
        Unit tangent vectors.

    Returns
    -------
    ndarray, shape (...)
        Dogleg angle in ``[0, π]`` [rad].
    """
    t1 = np.asarray(t1, dtype=float)
    t2 = np.asarray(t2, dtype=float)
    return 2.0 * np.arctan2(np.linalg.norm(t2 - t1, axis=-1), np.linalg.norm(t2 + t1, axis=-1))


def ratio_factor(dogleg_rad) -> np.ndarray:
    """Minimum-curvature ratio factor ``RF = 2/β tan(β/2)``, Shor (2016) eq. C.11.

    Uses the Taylor series ``1 + β²/12 + β⁴/120 + 17β⁶/20160`` for ``β < 1e-4`` rad, where the
    closed form is 0/0 at β = 0 (the truncation error there is below 1e-26).

    Parameters
    ----------
    dogleg_rad : array_like
        Dogleg angle β [rad], in ``[0, π)``.

    Returns
    -------
    ndarray
        The ratio factor (dimensionless, ≥ 1).
    """
    beta = np.asarray(dogleg_rad, dtype=float)
    small = beta < _SERIES_BELOW
    b2 = beta * beta
    series = 1.0 + b2 / 12.0 + b2 * b2 / 120.0 + 17.0 * b2 * b2 * b2 / 20160.0
    safe = np.where(small, 1.0, beta)
    closed = np.tan(0.5 * safe) / (0.5 * safe)
    return np.where(small, series, closed)


def minimum_curvature(md_m, inc_rad, azi_rad):
    """Positions of survey stations by the minimum curvature method, Shor (2016) eqs. C.8–C.11.

    Each interval is the circular arc tangent to both station directions; the displacement over
    it is ``ΔMD/2 · RF(β) · (t₁ + t₂)`` (eq. C.10). Vectorised over stations (a cumulative sum,
    no Python loop).

    Parameters
    ----------
    md_m : array_like, shape (n,)
        Measured depth of the stations [m], strictly increasing (not checked here; see
        :func:`survey_from_stations`).
    inc_rad, azi_rad : array_like, shape (n,)
        Inclination and azimuth at the stations [rad].

    Returns
    -------
    tvd, north, east : ndarray, shape (n,)
        Position of each station relative to the first one [m] (TVD positive down).
    dogleg_rad : ndarray, shape (n - 1,)
        Dogleg angle β of each interval [rad] (eq. C.8).
    """
    md = np.asarray(md_m, dtype=float)
    inc = np.asarray(inc_rad, dtype=float)
    azi = np.asarray(azi_rad, dtype=float)
    # tangent components (eq. C.2), kept as separate 1-D arrays: faster than (n, 3) stacks
    sin_inc = np.sin(inc)
    tn = sin_inc * np.cos(azi)
    te = sin_inc * np.sin(azi)
    tv = np.cos(inc)
    dn, de, dv = np.diff(tn), np.diff(te), np.diff(tv)
    sn, se, sv = tn[1:] + tn[:-1], te[1:] + te[:-1], tv[1:] + tv[:-1]
    # β = 2 atan2(|t2 − t1|, |t2 + t1|), as dogleg_angle (eq. C.8)
    beta = 2.0 * np.arctan2(
        np.sqrt(dn * dn + de * de + dv * dv), np.sqrt(sn * sn + se * se + sv * sv)
    )
    half = 0.5 * np.diff(md) * ratio_factor(beta)  # eq. C.10
    n = md.shape[0]
    north = np.zeros(n)
    east = np.zeros(n)
    tvd = np.zeros(n)
    np.cumsum(half * sn, out=north[1:])
    np.cumsum(half * se, out=east[1:])
    np.cumsum(half * sv, out=tvd[1:])
    return tvd, north, east, beta


def _sin_ratio(x, beta):
    """``sin(x β) / sin(β)`` for ``x`` in [0, 1], stable as β → 0 (limit: x)."""
    return x * np.sinc(x * beta / np.pi) / np.sinc(beta / np.pi)


def arc_interpolate(t1, t2, beta, length_m, fraction):
    """Tangent and displacement at a fraction of a minimum-curvature arc.

    The tangent is the spherical linear interpolation of the end tangents,
    ``t* = [sin((1 − s)β) t₁ + sin(sβ) t₂] / sin β``, and the displacement from the arc's start
    is the minimum-curvature step of the sub-arc, ``s L/2 · RF(sβ) · (t₁ + t*)`` — both exact on
    the circular arc (Shor 2016 eqs. C.12–C.18; eq. C.16 has a typo, docs/models/errata.md).

    Parameters
    ----------
    t1, t2 : ndarray, shape (m, 3)
        Unit tangents at the start and end of each arc.
    beta : ndarray, shape (m,)
        Dogleg of each arc [rad].
    length_m : ndarray, shape (m,)
        Arc length (MD interval) [m].
    fraction : ndarray, shape (m,)
        Position along the arc as a fraction of its length, in [0, 1].

    Returns
    -------
    tangent : ndarray, shape (m, 3)
        Unit tangent at the point.
    displacement : ndarray, shape (m, 3)
        Position of the point relative to the arc's start (north, east, down) [m].
    """
    s = np.asarray(fraction, dtype=float)
    w1 = _sin_ratio(1.0 - s, beta)
    w2 = _sin_ratio(s, beta)
    tangent = w1[:, None] * t1 + w2[:, None] * t2
    tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
    disp = (0.5 * s * length_m * ratio_factor(s * beta))[:, None] * (t1 + tangent)
    return tangent, disp


def _angles_from_tangent(t):
    """Inclination and azimuth [rad] of unit tangents ``(..., 3)``; azimuth in [0, 2π)."""
    horizontal = np.hypot(t[..., 0], t[..., 1])
    inc = np.arctan2(horizontal, t[..., 2])
    azi = np.mod(np.arctan2(t[..., 1], t[..., 0]), 2.0 * np.pi)
    azi = np.where(azi >= 2.0 * np.pi, 0.0, azi)
    return inc, azi, horizontal


# ---------------------------------------------------------------------------------------------
# Result dataclasses
# ---------------------------------------------------------------------------------------------


def _frozen_array(values) -> np.ndarray:
    arr = np.array(values, dtype=float)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class SurveyPoints:
    """Points on a well path (interpolated along the minimum-curvature arcs).

    Arrays have the shape of the MD that was asked for (0-d for a scalar).

    Attributes
    ----------
    md_m : ndarray
        Measured depth [m].
    inc_deg, azi_deg : ndarray
        Inclination and azimuth [deg] (azimuth in [0, 360)).
    tvd_m, north_m, east_m : ndarray
        Position [m] (TVD positive down).
    """

    md_m: np.ndarray
    inc_deg: np.ndarray
    azi_deg: np.ndarray
    tvd_m: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray

    @property
    def inc_rad(self) -> np.ndarray:
        """Inclination [rad]."""
        return np.radians(self.inc_deg)

    @property
    def azi_rad(self) -> np.ndarray:
        """Azimuth [rad]."""
        return np.radians(self.azi_deg)

    def to_json(self) -> dict:
        """Plain lists keyed ``md_m, inc_deg, azi_deg, tvd_m, north_m, east_m``."""
        return {
            key: np.atleast_1d(getattr(self, key)).tolist()
            for key in ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m")
        }


@dataclass(frozen=True, eq=False)
class Survey(Result):
    """A directional survey and its minimum-curvature well path.

    Build it with :func:`survey_from_stations`, :func:`drillwave.io.surveys.read_survey` or a
    plan from :mod:`drillwave.well.plans`; those validate. Arrays are read-only.

    Attributes
    ----------
    md_m : ndarray, shape (n,)
        Measured depth of the stations [m], strictly increasing.
    inc_deg : ndarray, shape (n,)
        Inclination from the vertical [deg], in [0, 180].
    azi_deg : ndarray, shape (n,)
        Azimuth clockwise from north [deg], in [0, 360).
    tvd_m, north_m, east_m : ndarray, shape (n,)
        Position of the stations [m] (TVD positive down), minimum curvature (Shor 2016 eq. C.10).
    dls_deg_per_30m : ndarray, shape (n,)
        Dogleg severity of the interval ending at each station [deg/30 m]; 0 at the first.
    source : str
        Where the stations came from: a file name, ``"<stations>"`` or ``"<plan:TYPE>"``.
    """

    md_m: np.ndarray
    inc_deg: np.ndarray
    azi_deg: np.ndarray
    tvd_m: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    dls_deg_per_30m: np.ndarray
    source: str

    def __post_init__(self):
        n = None
        for name in ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m"):
            arr = _frozen_array(getattr(self, name))
            if arr.ndim != 1 or (n is not None and arr.shape[0] != n):
                raise ValueError(f"Survey.{name} must be 1-D with one value per station")
            n = arr.shape[0]
            object.__setattr__(self, name, arr)
        if n < 2:
            raise ValueError("a Survey needs at least two stations")

    # -- derived quantities ------------------------------------------------------------------

    @property
    def n_stations(self) -> int:
        """Number of stations."""
        return int(self.md_m.shape[0])

    @property
    def inc_rad(self) -> np.ndarray:
        """Inclination at the stations [rad]."""
        return np.radians(self.inc_deg)

    @property
    def azi_rad(self) -> np.ndarray:
        """Azimuth at the stations [rad]."""
        return np.radians(self.azi_deg)

    @property
    def tangents(self) -> np.ndarray:
        """Unit tangent (north, east, down) at each station, shape (n, 3)."""
        return tangent_vectors(self.inc_rad, self.azi_rad)

    @property
    def dogleg_rad(self) -> np.ndarray:
        """Dogleg angle of each interval [rad], shape (n − 1,) (Shor 2016 eq. C.8)."""
        t = self.tangents
        return dogleg_angle(t[:-1], t[1:])

    @property
    def dls_rad_per_m(self) -> np.ndarray:
        """Dogleg severity of the interval ending at each station [rad/m], 0 at the first."""
        out = np.zeros(self.n_stations)
        out[1:] = self.dogleg_rad / np.diff(self.md_m)
        return out

    @property
    def closure_azimuth_deg(self) -> float:
        """Azimuth of the last station seen from the first one [deg] (0 if straight below)."""
        dn = self.north_m[-1] - self.north_m[0]
        de = self.east_m[-1] - self.east_m[0]
        if np.hypot(dn, de) == 0.0:
            return 0.0
        return float(np.mod(np.degrees(np.arctan2(de, dn)), 360.0))

    def vertical_section_m(self, azimuth_deg: float | None = None) -> np.ndarray:
        """Horizontal displacement from the first station projected on an azimuth [m].

        Parameters
        ----------
        azimuth_deg : float, optional
            Section azimuth [deg]; the closure azimuth when omitted.
        """
        az = np.radians(self.closure_azimuth_deg if azimuth_deg is None else azimuth_deg)
        return (self.north_m - self.north_m[0]) * np.cos(az) + (
            self.east_m - self.east_m[0]
        ) * np.sin(az)

    # -- interpolation -----------------------------------------------------------------------

    def at(self, md_m, *, extrapolate: bool = False) -> SurveyPoints:
        """Points at any MD, on the minimum-curvature arcs between the stations.

        The tangent is the slerp of the two station tangents and the position the
        minimum-curvature step of the partial arc (:func:`arc_interpolate`), so a point is exact
        on the arc and inserting it as a station changes nothing. At a station the station's own
        inclination and azimuth are returned. Where the interpolated path is exactly vertical
        the azimuth of the interval's upper station is reported.

        Parameters
        ----------
        md_m : float or array_like
            Measured depth [m].
        extrapolate : bool
            Allow MD outside the survey: the path continues straight along the first/last
            station's tangent. Without it, such an MD is an error.

        Returns
        -------
        SurveyPoints
            With arrays of the shape of ``md_m``.

        Raises
        ------
        InputError
            If an MD is not finite, or outside ``[md_m[0], md_m[-1]]`` without ``extrapolate``.
        """
        query = np.asarray(md_m, dtype=float)
        shape = query.shape
        x = query.reshape(-1)
        if not np.all(np.isfinite(x)):
            raise InputError("measured depth must be finite", file=self.source)
        md = self.md_m
        outside = (x < md[0]) | (x > md[-1])
        if np.any(outside) and not extrapolate:
            bad = x[outside][0]
            raise InputError(
                f"MD {bad:.6g} m is outside the survey (from {md[0]:.6g} m to {md[-1]:.6g} m)",
                file=self.source,
            )
        t = self.tangents
        idx = np.clip(np.searchsorted(md, x, side="right") - 1, 0, md.shape[0] - 2)
        length = md[idx + 1] - md[idx]
        frac = np.clip((x - md[idx]) / length, 0.0, 1.0)
        t1, t2 = t[idx], t[idx + 1]
        beta = dogleg_angle(t1, t2)
        tangent, disp = arc_interpolate(t1, t2, beta, length, frac)
        pos0 = np.stack([self.north_m, self.east_m, self.tvd_m], axis=-1)
        pos = pos0[idx] + disp
        inc, azi, horizontal = _angles_from_tangent(tangent)
        inc_deg = np.degrees(inc)
        azi_deg = np.degrees(azi)
        azi_deg = np.where(horizontal < 1e-12, self.azi_deg[idx], azi_deg)
        # exact station values at the stations
        at_upper = frac == 0.0
        at_lower = frac == 1.0
        inc_deg = np.where(at_upper, self.inc_deg[idx], inc_deg)
        azi_deg = np.where(at_upper, self.azi_deg[idx], azi_deg)
        inc_deg = np.where(at_lower, self.inc_deg[idx + 1], inc_deg)
        azi_deg = np.where(at_lower, self.azi_deg[idx + 1], azi_deg)
        azi_deg = np.where(azi_deg >= 360.0, 0.0, azi_deg)
        if np.any(outside):
            above = x < md[0]
            below = x > md[-1]
            pos = np.where(above[:, None], pos0[0] + (x - md[0])[:, None] * t[0], pos)
            pos = np.where(below[:, None], pos0[-1] + (x - md[-1])[:, None] * t[-1], pos)
            inc_deg = np.where(above, self.inc_deg[0], np.where(below, self.inc_deg[-1], inc_deg))
            azi_deg = np.where(above, self.azi_deg[0], np.where(below, self.azi_deg[-1], azi_deg))
        return SurveyPoints(
            md_m=x.reshape(shape),
            inc_deg=inc_deg.reshape(shape),
            azi_deg=azi_deg.reshape(shape),
            tvd_m=pos[:, 2].reshape(shape),
            north_m=pos[:, 0].reshape(shape),
            east_m=pos[:, 1].reshape(shape),
        )

    def resample(self, step_m: float, *, keep_stations: bool = True) -> Survey:
        """The same well path with stations every ``step_m`` of MD.

        New stations sit at the multiples of ``step_m`` inside the survey, plus the first and
        last station. With ``keep_stations`` (the default) every original station is kept as
        well, so the path is made of exactly the same arcs and the resampled survey describes
        the identical well (intervals next to an original station may then be shorter than
        ``step_m``). Without it only the regular stations are kept; the positions are still exact
        on the original arcs, but the new stations' own minimum-curvature arcs cut the corners
        where an original station fell between them.

        Parameters
        ----------
        step_m : float
            Station spacing [m], > 0; at most :data:`drillwave.limits.MAX_STATIONS` stations.
        keep_stations : bool
            Keep the original stations (default True).

        Returns
        -------
        Survey
            Positions interpolated on the original arcs (exact), DLS of the new intervals.
        """
        if not (np.isfinite(step_m) and step_m > 0):
            raise InputError(
                f"resample step must be a positive number of metres, got {format_value(step_m)}"
            )
        md = self.md_m
        check_size(
            (md[-1] - md[0]) / step_m + md.size,
            MAX_STATIONS,
            what=f"stations (every {step_m:.6g} m over {md[-1] - md[0]:.6g} m)",
            parameter="step_m",
            hint="use a larger step",
        )
        k0 = np.floor(md[0] / step_m) + 1
        k1 = np.ceil(md[-1] / step_m) - 1
        grid = np.arange(k0, k1 + 1) * step_m if k1 >= k0 else np.empty(0)
        grid = grid[(grid > md[0]) & (grid < md[-1])]
        parts = [md[:1], grid, md[-1:]]
        if keep_stations:
            parts.append(md)
        new_md = np.unique(np.concatenate(parts))
        # drop regular points that duplicate a station up to rounding
        tol = 1e-9 * (1.0 + np.abs(new_md[1:]))
        new_md = np.concatenate([new_md[:1], new_md[1:][np.diff(new_md) > tol]])
        new_md[-1] = md[-1]
        pts = self.at(new_md)
        t = tangent_vectors(np.radians(pts.inc_deg), np.radians(pts.azi_deg))
        beta = dogleg_angle(t[:-1], t[1:])
        return Survey(
            md_m=new_md,
            inc_deg=pts.inc_deg,
            azi_deg=pts.azi_deg,
            tvd_m=pts.tvd_m,
            north_m=pts.north_m,
            east_m=pts.east_m,
            dls_deg_per_30m=_dls_deg_per_30m(beta, np.diff(new_md)),
            source=self.source,
        )

    # -- output ------------------------------------------------------------------------------

    def to_json(self) -> dict:
        """``{"source": ..., "stations": [{"md_m", "inc_deg", "azi_deg", "tvd_m", "north_m",
        "east_m", "dls_deg_per_30m"}, ...]}``, as ``drillwave survey --json`` prints it."""
        keys = ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m")
        columns = [getattr(self, k).tolist() for k in keys]
        stations = [dict(zip(keys, row, strict=True)) for row in zip(*columns, strict=True)]
        return {"source": self.source, "stations": stations}

    def to_dataframe(self):
        """One row per station: the keys of :meth:`to_json`'s ``stations``.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        keys = ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m")
        return pd.DataFrame({k: np.asarray(getattr(self, k)) for k in keys})

    def summary(self, units: str | None = None) -> str:
        """The station table of ``drillwave survey``: MD, inclination, azimuth, TVD, north,
        east and DLS, with a units row.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Metres and deg/30 m, or feet and deg/100 ft; None for :attr:`case_units` (SI for
            a survey read from a file).

        Returns
        -------
        str
        """
        from drillwave.units import display_units

        shown = display_units(self.display_units(units))
        length, dls = shown["length"], shown["dogleg"]
        rows = [
            f"{'MD':>10s} {'Inc':>7s} {'Azi':>7s} {'TVD':>10s} {'North':>10s} "
            f"{'East':>10s} {'DLS':>7s}",
            f"{'[' + length + ']':>10s} {'[deg]':>7s} {'[deg]':>7s} {'[' + length + ']':>10s} "
            f"{'[' + length + ']':>10s} {'[' + length + ']':>10s} {'[' + dls + ']':>7s}",
        ]

        def conv(x):
            return from_si(x, "length", length)

        dls_values = from_si(self.dls_rad_per_m, "dogleg", dls)
        for i in range(self.md_m.size):
            rows.append(
                f"{conv(self.md_m[i]):10.2f} {self.inc_deg[i]:7.2f} {self.azi_deg[i]:7.2f} "
                f"{conv(self.tvd_m[i]):10.2f} {conv(self.north_m[i]):10.2f} "
                f"{conv(self.east_m[i]):10.2f} {dls_values[i]:7.2f}"
            )
        return "\n".join(rows)

    def findings(self, units: str | None = None) -> list[str]:
        """One line on the well path: stations, depth, TVD, horizontal reach, the largest
        inclination and dogleg severity.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for :attr:`case_units`.

        Returns
        -------
        list of str
        """
        from drillwave.units import display_units

        shown = display_units(self.display_units(units))
        length, dls = shown["length"], shown["dogleg"]
        reach = float(np.hypot(self.north_m[-1], self.east_m[-1]))
        worst = int(np.argmax(self.dls_rad_per_m))
        return [
            f"{self.md_m.size} stations to MD {from_si(self.md_m[-1], 'length', length):.1f} "
            f"{length}: TVD {from_si(self.tvd_m[-1], 'length', length):.1f} {length}, "
            f"horizontal reach {from_si(reach, 'length', length):.1f} {length}, inclination up "
            f"to {float(np.max(self.inc_deg)):.1f} deg, DLS up to "
            f"{float(from_si(self.dls_rad_per_m[worst], 'dogleg', dls)):.2f} {dls} at MD "
            f"{from_si(self.md_m[worst], 'length', length):.1f} {length}"
        ]

    def plot(
        self, ax=None, units: str | None = None, *, azimuth_deg: float | None = None, fig=None
    ):
        """Plan view, vertical section and DLS against MD (see
        :func:`drillwave.plot.survey.plot_survey`).

        Parameters
        ----------
        ax : sequence of three matplotlib.axes.Axes, optional
            Where to draw (plan view, vertical section, DLS); not with ``fig``.
        units : {'si', 'oilfield'}, optional
            Metres and deg/30 m, or feet and deg/100 ft; None for :attr:`case_units`.
        azimuth_deg : float, optional
            Azimuth of the vertical section [deg]; the closure azimuth when omitted.
        fig : matplotlib.figure.Figure, optional
            Figure to draw the three panels in (a new one when neither ``ax`` nor ``fig``).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.survey import plot_survey

        units = self.display_units(units)
        return plot_survey(self, ax=ax, units=units, azimuth_deg=azimuth_deg, fig=fig)


# ---------------------------------------------------------------------------------------------
# Validating wrapper
# ---------------------------------------------------------------------------------------------


def listed_dls_tolerance_deg_per_30m(
    survey: Survey, *, md_step_m: float = LISTED_ROUNDING, step: float = LISTED_ROUNDING
) -> np.ndarray:
    """How far a file's listed DLS may lie from the computed one by rounding alone [deg/30 m].

    With every listed number rounded to ``step`` (MD to ``md_step_m``), at the station that
    ends an interval of ``ΔMD``:

    - absolute, the listed DLS itself: ``step / 2``;
    - absolute, the angles: each inclination and azimuth is within ``step / 2`` degrees of the
      true one, so each station's direction within ``step / √2`` degrees and the interval's
      dogleg within ``√2 step`` degrees (triangle inequality on the sphere), i.e.
      ``√2 step · 30 m / ΔMD`` of DLS;
    - relative, the MD: ``ΔMD`` is within ``md_step_m`` of the true interval, a relative
      ``md_step_m / ΔMD`` of the DLS.

    The sum is a worst case: for the vendor report of the tests (two decimals, stations
    ~28 m apart) it is about 0.02 deg/30 m, and the listed DLS of 78 of its 80 stations lie
    within 0.005 of the computed ones.

    Parameters
    ----------
    survey : Survey
        The survey computed from the file's MD, inclination and azimuth.
    md_step_m : float
        Rounding step of the listed MD [m] (0.01 of the file's depth unit, in metres).
    step : float
        Rounding step of the listed angles [deg] and DLS [deg/30 m]; default
        :data:`LISTED_ROUNDING`.

    Returns
    -------
    ndarray, shape (n,)
        Per station; ``inf`` at the first (no interval ends there).
    """
    dmd = np.diff(np.asarray(survey.md_m, dtype=float))
    computed = np.abs(np.asarray(survey.dls_deg_per_30m, dtype=float))[1:]
    tolerance = np.full(survey.n_stations, np.inf)
    tolerance[1:] = (
        0.5 * step + np.sqrt(2.0) * step * 30.0 / dmd + computed * float(md_step_m) / dmd
    )
    return tolerance


def listed_dls_warnings(
    survey: Survey,
    listed_deg_per_30m,
    *,
    labels: Sequence[str] | None = None,
    units: str = "si",
    md_step_m: float = LISTED_ROUNDING,
) -> tuple[str, ...]:
    """A warning when a file's DLS column disagrees with the survey's minimum-curvature DLS.

    A station disagrees when ``|listed − computed|`` exceeds
    :func:`listed_dls_tolerance_deg_per_30m` (what rounding the file's numbers to
    :data:`LISTED_ROUNDING` can explain). Such a column was computed from other angles or in
    another unit than it says, or the angles were edited: the well path drillwave uses comes
    from the angles, not from the listed DLS.

    Parameters
    ----------
    survey : Survey
        Computed from the file's MD, inclination and azimuth.
    listed_deg_per_30m : array_like, shape (n,) or None
        The listed DLS [deg/30 m]; NaN for an empty cell (not checked). None: nothing to check.
    labels : sequence of str, optional
        Where each station is in the file (``"row 84"``); default ``station i``.
    units : {'si', 'oilfield'}
        Unit system of the text (MD in m or ft, DLS per 30 m or per 100 ft).
    md_step_m : float
        Rounding step of the listed MD [m].

    Returns
    -------
    tuple of str
        One line, or empty when the column agrees (or there is none).
    """
    if listed_deg_per_30m is None:
        return ()
    listed = np.asarray(listed_deg_per_30m, dtype=float)
    if listed.shape != (survey.n_stations,):
        return ()
    computed = np.asarray(survey.dls_deg_per_30m, dtype=float)
    tolerance = listed_dls_tolerance_deg_per_30m(survey, md_step_m=md_step_m)
    checked = np.isfinite(listed)
    checked[0] = False
    bad = np.flatnonzero(checked & (np.abs(listed - computed) > tolerance))
    if bad.size == 0:
        return ()
    from drillwave.units import convert, display_units

    shown = display_units(units)
    length, dls = shown["length"], shown["dogleg"]
    factor = convert(1.0, "deg/30m", dls)

    def where(i: int) -> str:
        place = labels[i] if labels is not None else f"station {i}"
        md = float(from_si(survey.md_m[i], "length", length))
        return (
            f"{place} (MD {md:.2f} {length}) lists {listed[i] * factor:.2f}, computed "
            f"{computed[i] * factor:.2f}"
        )

    shown_count = 3
    listing = "; ".join(where(int(i)) for i in bad[:shown_count])
    if bad.size > shown_count:
        listing += f"; and {bad.size - shown_count} more"
    return (
        f"the file's DLS column disagrees with the minimum-curvature DLS of its own MD, "
        f"inclination and azimuth at {bad.size} of {int(checked.sum())} stations, by more than "
        f"rounding to {LISTED_ROUNDING:g} explains: {listing} {dls}; the well path follows the "
        "angles, so check those stations' angles and the DLS column's unit",
    )


def _dls_deg_per_30m(beta, dmd) -> np.ndarray:
    """DLS at each station [deg/30 m] from interval doglegs [rad] and MD intervals [m]."""
    dls = np.zeros(beta.shape[0] + 1)
    dls[1:] = from_si(beta / dmd, "dogleg", "deg/30m")
    return dls


def survey_from_stations(
    md_m,
    inc_deg,
    azi_deg,
    *,
    source: str = "<stations>",
    file: str | None = None,
    tie_in_tvd_m: float = 0.0,
    tie_in_north_m: float = 0.0,
    tie_in_east_m: float = 0.0,
    where: str = "stations",
    station_labels: Sequence[str] | None = None,
) -> Survey:
    """Validate survey stations and compute the well path (minimum curvature).

    Parameters
    ----------
    md_m : array_like, shape (n,)
        Measured depth [m], finite and strictly increasing, n ≥ 2.
    inc_deg : array_like, shape (n,)
        Inclination [deg], finite, in [0, 180].
    azi_deg : array_like, shape (n,)
        Azimuth [deg], finite; wrapped into [0, 360) (−10 becomes 350, 360 becomes 0).
    source : str
        Recorded as :attr:`Survey.source`.
    file : str, optional
        File named in error messages (defaults to ``source`` when that is not ``<...>``).
    tie_in_tvd_m, tie_in_north_m, tie_in_east_m : float
        Position of the first station [m].
    where : str
        Name of the station list in error messages: station ``i`` is ``f"{where}[{i}]"``.
    station_labels : sequence of str, optional
        Place of each station in error messages instead (e.g. ``"row 12"`` from a reader).

    Returns
    -------
    Survey

    Raises
    ------
    InputError
        Naming the station (row) and the rule: fewer than two stations or more than
        :data:`drillwave.limits.MAX_STATIONS`, lengths differ,
        a value not finite, MD not strictly increasing, inclination outside [0, 180], or two
        consecutive stations pointing in opposite directions (arc undefined).
    """
    err_file = file if file is not None else (None if source.startswith("<") else source)

    def label(i: int) -> str:
        if station_labels is not None:
            return station_labels[i]
        return f"{where}[{i}]"

    arrays = {}
    for name, values in (("md", md_m), ("inclination", inc_deg), ("azimuth", azi_deg)):
        try:
            arr = np.asarray(values, dtype=float)
        except (TypeError, ValueError) as exc:
            raise InputError(
                f"{name} values must be numbers ({exc})", file=err_file, where=where
            ) from None
        if arr.ndim != 1:
            raise InputError(
                f"{name} must be a 1-D list of numbers, one per station", file=err_file, where=where
            )
        arrays[name] = arr
    md, inc, azi = arrays["md"], arrays["inclination"], arrays["azimuth"]
    if not (md.shape == inc.shape == azi.shape):
        raise InputError(
            f"MD, inclination and azimuth must have one value per station "
            f"(got {md.shape[0]}, {inc.shape[0]}, {azi.shape[0]})",
            file=err_file,
            where=where,
        )
    n = md.shape[0]
    check_size(n, MAX_STATIONS, what="stations", file=err_file, where=where)
    if station_labels is not None and len(station_labels) != n:
        raise ValueError("station_labels must have one label per station")
    if n < 2:
        raise InputError(
            f"a survey needs at least two stations, got {n}", file=err_file, where=where
        )
    for name, arr, unit in (("MD", md, "m"), ("inclination", inc, "deg"), ("azimuth", azi, "deg")):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            i = int(bad[0])
            raise InputError(
                f"{name} {arr[i]!r} {unit} is not a finite number", file=err_file, where=label(i)
            )
    for name, value in (
        ("tie-in TVD", tie_in_tvd_m),
        ("tie-in north", tie_in_north_m),
        ("tie-in east", tie_in_east_m),
    ):
        if not np.isfinite(value):
            raise InputError(
                f"{name} {value!r} m is not a finite number", file=err_file, where=where
            )
    steps = np.diff(md)
    bad = np.flatnonzero(~(steps > 0))
    if bad.size:
        i = int(bad[0]) + 1
        raise InputError(
            f"MD must increase strictly from station to station: {md[i]:.6g} m follows "
            f"{md[i - 1]:.6g} m",
            file=err_file,
            where=label(i),
        )
    bad = np.flatnonzero((inc < 0.0) | (inc > 180.0))
    if bad.size:
        i = int(bad[0])
        raise InputError(
            f"inclination {inc[i]:.6g} deg is outside [0, 180] deg", file=err_file, where=label(i)
        )
    azi = np.mod(azi, 360.0)
    azi = np.where(azi >= 360.0, 0.0, azi)  # np.mod(-1e-17, 360) rounds to 360

    tvd, north, east, beta = minimum_curvature(md, np.radians(inc), np.radians(azi))
    bad = np.flatnonzero(beta >= _OPPOSITE_LIMIT)
    if bad.size:
        i = int(bad[0]) + 1
        raise InputError(
            f"stations {label(i - 1)} and {label(i)} point in opposite directions "
            f"(dogleg 180 deg): the minimum-curvature arc between them is undefined",
            file=err_file,
            where=label(i),
        )
    return Survey(
        md_m=md,
        inc_deg=inc,
        azi_deg=azi,
        tvd_m=tvd + float(tie_in_tvd_m),
        north_m=north + float(tie_in_north_m),
        east_m=east + float(tie_in_east_m),
        dls_deg_per_30m=_dls_deg_per_30m(beta, steps),
        source=source,
    )
