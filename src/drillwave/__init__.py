"""drillwave: the drillstring as a waveguide for axial and torsional waves.

Implements the system of Shor (2016), *The effect of well path, tortuosity and drillstring
design on the transmission of axial and torsional vibrations from the bit and mitigation
control strategies* (PhD dissertation, UT Austin), and goes beyond it.

SI units inside (m, kg, s, N, N·m, rad, Pa); oilfield units at the edges.

The public API has one function per command-line verb, named after it::

    import drillwave as dw

    case = dw.load_case("horizontal-aot")          # an embedded case, or a case file
    td = dw.torque_drag(case)                      # drillwave torque-drag
    print(td.summary())                            # what the command line prints
    td.to_dataframe()                              # the numbers, SI columns
    td.plot()                                      # a matplotlib Figure
    deeper = case.replace(operation={"bit_depth": "9000 ft"})
    dw.modes(deeper, motion="torsional", count=3)  # drillwave modes --motion torsional

Every function that takes a case also takes an embedded case name or a case file path, or a
string model (:func:`build_model`: the case's string at one bit depth for one motion, which
every solver consumes) so that one model serves several analyses. Its
arguments are SI numbers (``bit_depths_m=[2500.0, 3000.0]``); a bad argument raises
:class:`InputError` with ``parameter`` naming it. Every result has ``to_json()``,
``to_dataframe()``, ``summary(units=None)``, ``plot()`` and a notebook view
(:class:`drillwave.results.Result`).

Verbs: :func:`survey` (a survey file), :func:`check`, :func:`torque_drag`, :func:`modes`,
:func:`bounce`, :func:`spectra`, :func:`aot`, :func:`attenuation`, :func:`recorder`,
:func:`simulate`, :func:`controllers`, :func:`mobility`, :func:`image` (a time-series file or a
synthetic experiment), :func:`report`, :func:`demo`; and
:func:`compare_controllers` (``simulate --compare``), :func:`stick_slip_map`,
:func:`stick_slip_envelope`, :func:`top_drive_inertia`, :func:`controller_assessment`,
:func:`broomstick`, :func:`formation_spectra`, :func:`aot_response`, :func:`aot_benefit` (in the
report). Note that ``drillwave.report`` is the function; the report module's other contents
import with ``from drillwave.reporting import``.
"""

from drillwave.analysis.aot import aot, aot_benefit, aot_response
from drillwave.analysis.assessment import controller_assessment
from drillwave.analysis.attenuation import attenuation, recorder
from drillwave.analysis.bounce import bounce
from drillwave.analysis.check import check
from drillwave.analysis.controllers import controllers
from drillwave.analysis.envelope import stick_slip_envelope
from drillwave.analysis.image import image
from drillwave.analysis.mobility import mobility
from drillwave.analysis.modes import modes
from drillwave.analysis.simulate import compare_controllers, simulate
from drillwave.analysis.spectra import formation_spectra, spectra
from drillwave.analysis.stickslip_map import stick_slip_map
from drillwave.analysis.top_drive_inertia import top_drive_inertia
from drillwave.analysis.torque_drag import broomstick, torque_drag
from drillwave.case import Case, as_case, embedded_case_names, load_case
from drillwave.errors import InputError, InputErrors
from drillwave.io.surveys import read_survey as survey
from drillwave.model import StringModel, build_model
from drillwave.reporting import demo, demo_cases, report
from drillwave.results import Result

__version__ = "0.1.0"

__all__ = [
    "Case",
    "InputError",
    "InputErrors",
    "Result",
    "StringModel",
    "__version__",
    "aot",
    "aot_benefit",
    "aot_response",
    "as_case",
    "attenuation",
    "bounce",
    "broomstick",
    "build_model",
    "check",
    "compare_controllers",
    "controller_assessment",
    "controllers",
    "demo",
    "demo_cases",
    "embedded_case_names",
    "formation_spectra",
    "image",
    "load_case",
    "mobility",
    "modes",
    "recorder",
    "report",
    "simulate",
    "spectra",
    "stick_slip_envelope",
    "stick_slip_map",
    "survey",
    "top_drive_inertia",
    "torque_drag",
]
