"""Synthetic imaging experiments (Shor 2016 §6.5), so every method runs without field data.

Each returns a :class:`~drillwave.imaging.record.Record` whose ``truth`` holds what the
experiment was built with (SI; ``features_m`` one-way from the sensor):

- :func:`~drillwave.imaging.synthetic_beam.beam_hammer`: the free–free beam of §6.5.1 struck
  by a hammer, axial (exact d'Alembert) or flexural (Euler–Bernoulli modes);
- :func:`~drillwave.imaging.synthetic_string.laboratory_string`: the 5750 m laboratory string
  of §6.5.2 under white-noise surface speed, by drillwave's characteristics solver;
- :func:`~drillwave.imaging.synthetic_rig.rig`: a rig of §6.5.3, the time-domain model with
  its top drive and controller, under white noise, square waves, or a start of rotation with
  the bit stuck.

:data:`SYNTHETIC` maps the names the command line's ``--synthetic`` takes to functions
``(case_or_None, seed) -> Record``.
"""

from __future__ import annotations

from drillwave.imaging.synthetic_beam import beam_hammer, free_free_eigenvalues
from drillwave.imaging.synthetic_rig import EXCITATIONS, rig
from drillwave.imaging.synthetic_string import (
    laboratory_string,
    laboratory_transfer_function,
    telegraph_speed,
)

__all__ = [
    "EXCITATIONS",
    "SYNTHETIC",
    "beam_hammer",
    "free_free_eigenvalues",
    "laboratory_string",
    "laboratory_transfer_function",
    "rig",
    "synthetic",
    "telegraph_speed",
]


def _no_case(name: str, case) -> None:
    from drillwave.errors import InputError

    if case is not None:
        raise InputError(
            f"the synthetic experiment '{name}' has its own set-up and takes no case",
            parameter="case",
        )


def _beam_axial(case=None, seed: int = 0):
    _no_case("beam-axial", case)
    return beam_hammer("axial", seed=seed)


def _beam_flexural(case=None, seed: int = 0):
    _no_case("beam-flexural", case)
    return beam_hammer("flexural", seed=seed)


def _laboratory(case=None, seed: int = 0):
    _no_case("laboratory", case)
    return laboratory_string(seed=seed)


def _rig_noise(case=None, seed: int = 0):
    return rig("white_noise", case=case or "stickslip", seed=seed, torque="pipe")


def _rig_square(case=None, seed: int = 0):
    return rig("square", case=case or "stickslip", seed=seed, torque="pipe")


def _rig_startup(case=None, seed: int = 0):
    return rig("startup", case=case, seed=seed)  # default: the start-up string (3200 m)


SYNTHETIC = {
    "beam-axial": _beam_axial,
    "beam-flexural": _beam_flexural,
    "laboratory": _laboratory,
    "rig-noise": _rig_noise,
    "rig-square": _rig_square,
    "rig-startup": _rig_startup,
}
"""Name -> ``function(case_or_None, seed) -> Record`` with each experiment's defaults. The
beam and the laboratory string have their own set-up (a case is refused); the rig runs the
case given, or by default the embedded ``stickslip`` case (noise, square waves) and the
3200 m land-rig string of :func:`~drillwave.imaging.synthetic_rig.startup_case` (start-up)."""


def synthetic(name: str, case=None, seed: int = 0):
    """The synthetic record called ``name`` (:data:`SYNTHETIC`).

    Parameters
    ----------
    name : str
        One of :data:`SYNTHETIC`'s keys.
    case : drillwave.case.Case or str, optional
        The case of a rig experiment (default ``stickslip``); the others take none.
    seed : int
        Seed of the random input and noise, ≥ 0.

    Returns
    -------
    Record
    """
    from drillwave.errors import InputError

    if not isinstance(name, str) or name not in SYNTHETIC:
        raise InputError(
            f"synthetic experiment must be one of {', '.join(SYNTHETIC)}; got {name!r}",
            parameter="name",
        )
    return SYNTHETIC[name](case, seed)
