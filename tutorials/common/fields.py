"""Internal values of OpenFOAM volume fields written in ascii."""
import re

import numpy as np


def internal_field(path, n_cells):
    """Internal values of an ascii volScalarField/volVectorField: (n_cells, k)."""
    text = open(path).read()
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|[^;]+);", text)
    if m:
        vals = np.array(m.group(1).strip("()").split(), dtype=float)
        return np.tile(vals, (n_cells, 1))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError("%s: no internalField" % path)
    n = int(m.group(1))
    body = text[m.end():]
    end = body.index("\n)")
    vals = np.array(body[:end].replace("(", " ").replace(")", " ").split(), dtype=float)
    return vals.reshape(n, vals.size // n)
