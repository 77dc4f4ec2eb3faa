"""Plain-JSON values of results: what ``--json`` prints and the report writes.

Results' ``to_json()`` methods return dicts of plain values already; :func:`jsonable` is the
last guard before ``json.dumps``: it turns any array or numpy scalar that is left into a list
or a Python number, and refuses a number that is not finite (NaN or infinity is never printed).
"""

from __future__ import annotations

import math

import numpy as np


def jsonable(value):
    """Plain-Python form of a result for ``json.dumps`` (arrays to lists, non-finite refused).

    Parameters
    ----------
    value : object
        A result's ``to_json()`` or any part of it: dicts (keys made str), lists, tuples,
        ndarrays, numpy scalars; other values are returned as they are.

    Returns
    -------
    object
        The same structure made of dicts, lists, str, bool, int, float and None.

    Raises
    ------
    RuntimeError
        On a NaN or infinite number (an internal failure: exit status 1 on the command line).
    """
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.bool_ | bool):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating | float):
        number = float(value)
        if not math.isfinite(number):
            raise RuntimeError("a result is not finite; refusing to print NaN/inf")
        return number
    return value


__all__ = ["jsonable"]
