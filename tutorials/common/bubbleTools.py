"""Bubbles in a void fraction field on a regular grid, and the grid itself.

A bubble is a connected region (cells sharing a face) of void fraction above
a threshold that does not reach the top layer of the grid (the freeboard),
with at least a minimum number of cells. Its equivalent diameter is that of
the circle (2D grid) or sphere (3D grid) of the same area or volume.
"""
import os
import re

import numpy as np
from scipy import ndimage

from fields import internal_field

THRESHOLD = 0.8


def entry(path, name):
    """A scalar entry `name value;` of an OpenFOAM dictionary (first match)."""
    m = re.search(r"^\s*%s\s+([-+.\deE]+)\s*;" % re.escape(name), open(path).read(), re.M)
    if not m:
        raise SystemExit("%s: no entry %s" % (path, name))
    return float(m.group(1))


def find_bubbles(eps, spacing, min_cells, threshold=THRESHOLD):
    """Bubbles of eps, an array (nz, ny) or (nz, ny, nx) on cells of size
    spacing (dz, dy[, dx]) with z up; NaN marks no gas (an obstacle).

    Returns a list of (equivalent diameter, centroid z, centroid y, mask)."""
    gas = np.nan_to_num(eps, nan=0.0) > threshold
    labels, count = ndimage.label(gas)
    freeboard = set(np.unique(labels[-1])) - {0}
    cell = float(np.prod(spacing))
    out = []
    for label in range(1, count + 1):
        if label in freeboard:
            continue
        mask = labels == label
        cells = int(mask.sum())
        if cells < min_cells:
            continue
        if eps.ndim == 2:
            D = np.sqrt(4 * cells * cell / np.pi)
        else:
            D = (6 * cells * cell / np.pi) ** (1 / 3)
        idx = np.nonzero(mask)
        out.append((D, (idx[0].mean() + 0.5) * spacing[0], (idx[1].mean() + 0.5) * spacing[1], mask))
    return out


class BoxGrid:
    """The blockMesh box of a case (x0 x1 y0 y1 height nDepth nWidth nHeight
    in system/blockMeshDict) and fields on it."""

    def __init__(self, case):
        bmd = os.path.join(case, "system/blockMeshDict")
        self.x0, self.x1, self.y0, self.y1, self.height = (
            entry(bmd, k) for k in ("x0", "x1", "y0", "y1", "height"))
        self.n = tuple(int(entry(bmd, k)) for k in ("nDepth", "nWidth", "nHeight"))
        self.case = case


class StructuredVoidFraction(BoxGrid):
    """alpha.air of a plain blockMesh box (x fastest, then y, then z)."""

    def __call__(self, time):
        nx, ny, nz = self.n
        eps = internal_field(os.path.join(self.case, time, "alpha.air"), nx * ny * nz)[:, 0]
        return eps.reshape(nz, ny, nx)


class DepthAveragedVoidFraction(BoxGrid):
    """alpha.air of any mesh inside the box (snappyHexMesh), averaged over the
    depth x and binned on a (y, z) grid of bin size `size`, volume-weighted;
    bins holding no cell centre (inside an obstacle) are NaN, so `size` must
    be at least the background cell size. The cell centres and volumes come
    from `postProcess -func writeCellCentres/writeCellVolumes -time 0` (0/C,
    0/V)."""

    def __init__(self, case, size):
        super().__init__(case)
        self.ny = int(round((self.y1 - self.y0) / size))
        self.nz = int(round(self.height / size))
        self.spacing = (self.height / self.nz, (self.y1 - self.y0) / self.ny)
        V = internal_field(os.path.join(case, "0/V"), 1)[:, 0]
        C = internal_field(os.path.join(case, "0/C"), len(V))
        j = np.clip(((C[:, 1] - self.y0) / self.spacing[1]).astype(int), 0, self.ny - 1)
        k = np.clip((C[:, 2] / self.spacing[0]).astype(int), 0, self.nz - 1)
        self.bin = k * self.ny + j
        self.C, self.V = C, V
        self.volume = np.bincount(self.bin, V, self.nz * self.ny)

    def cells(self, time):
        """The void fraction of each cell at `time`."""
        return internal_field(os.path.join(self.case, time, "alpha.air"), len(self.V))[:, 0]

    def __call__(self, time):
        eps = self.cells(time)
        with np.errstate(invalid="ignore"):
            grid = np.bincount(self.bin, eps * self.V, self.nz * self.ny) / self.volume
        return grid.reshape(self.nz, self.ny)
