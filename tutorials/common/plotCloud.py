#!/usr/bin/python3
"""Render a PNG picture of an OpenFOAM Lagrangian particle cloud (headless).

usage: plotCloud.py CASE_DIR [--cloud NAME] [--time T|latest]
                             [--output FILE.png] [--field U]

Reads CASE_DIR/<time>/lagrangian/<cloud>/{positions,U,d} (ASCII, optionally
gzipped) and the mesh CASE_DIR/constant/polyMesh/{points,faces,owner,boundary}.
Particles are drawn as a 3-D scatter coloured by |field| (speed for U), sized
roughly by diameter, inside the feature-edge outline of the mesh boundary.
Only the Debian python3-numpy / python3-matplotlib packages are needed.
"""
import argparse
import gzip
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")                      # headless: never needs a display
import matplotlib.pyplot as plt            # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
from matplotlib.transforms import Bbox     # noqa: E402
from mpl_toolkits.mplot3d import proj3d    # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

FEATURE_ANGLE = 30.0                       # degrees between face normals


def fail(msg):
    """Print an error message and exit with status 1."""
    sys.exit("plotCloud.py: error: " + msg)


def warn(msg):
    """Warnings go to stderr, so stdout carries only the PNG path."""
    print("plotCloud.py: warning: " + msg, file=sys.stderr)


# --------------------------------------------------------------------------
# OpenFOAM ASCII file reading
# --------------------------------------------------------------------------
def find_file(path):
    """Return path or path.gz, whichever exists, else None."""
    for p in (path, path + ".gz"):
        if os.path.isfile(p):
            return p
    return None


def read_foam(path, header_only=False):
    """Read an OpenFOAM file; return (header dict, body text without header).

    Handles gzip, strips C/C++ comments and refuses binary-format files."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rb") as f:
        raw = f.read(4096 if header_only else -1)
    text = raw.decode("latin-1")
    m = re.search(r"FoamFile\s*\{(.*?)\}", text[:4096], re.S)
    header = {}
    if m:
        for key, val in re.findall(r"(\w+)\s+([^;]*);", m.group(1)):
            header[key] = val.strip().strip('"')
    if header.get("format", "ascii") != "ascii" or (not m and b"\0" in raw):
        fail("%s is in binary format; only ASCII is supported (set "
             "'writeFormat ascii' in system/controlDict, or run "
             "foamFormatConvert)" % path)
    body = text[m.end():] if m else text
    body = re.sub(r"/\*.*?\*/|//[^\n]*", "", body, flags=re.S)
    return header, body


def list_parts(body, path):
    """Split a list body 'N ( ... )' or 'N{value}' into (N, kind, contents)."""
    m = re.match(r"\s*(\d+)\s*([({])", body)
    if not m:
        fail("cannot find a list ('N (...)' or 'N{...}') in %s" % path)
    n, opener = int(m.group(1)), m.group(2)
    closer = ")" if opener == "(" else "}"
    end = body.rfind(closer)
    if end < m.end():
        fail("unterminated list in %s" % path)
    return n, opener, body[m.end():end]


def numbers(s):
    """All numbers of a string, parentheses ignored, as a float array."""
    s = s.replace("(", " ").replace(")", " ")
    return np.array(s.split(), dtype=float)


def read_field(path, ncomp=None):
    """Read a scalar/vector list (also 'N{value}' and empty) -> (N, k) array.

    For Cloud 'positions' each entry is '(x y z) celli': k is then 4, and
    the caller keeps the first three columns."""
    _, body = read_foam(path)
    n, opener, inner = list_parts(body, path)
    vals = numbers(inner)
    if opener == "{":                          # uniform shorthand N{value}
        return np.tile(vals, (n, 1))
    if n == 0:
        return np.zeros((0, ncomp or 1))
    if vals.size % n:
        fail("%s: %d numbers do not split into %d entries" % (path, vals.size, n))
    return vals.reshape(n, vals.size // n)


def read_faces(path, start=0):
    """Read faces start.. of polyMesh/faces (faceList '4(0 1 2 3)' lines, or
    faceCompactList).  Returns (flat vertex labels, offsets) in compact form;
    only the wanted (boundary) faces are converted, which keeps big meshes
    fast."""
    header, body = read_foam(path)
    if header.get("class") == "faceCompactList":      # offsets list + labels
        m = re.match(r"\s*\d+\s*\(([^)]*)\)\s*\d+\s*\(([^)]*)\)", body)
        if not m:
            fail("cannot parse faceCompactList %s" % path)
        off = numbers(m.group(1)).astype(np.int64)[start:]
        labels = numbers(m.group(2)).astype(np.int64)
        return labels[off[0]:off[-1]], off - off[0]
    n, _, inner = list_parts(body, path)
    pieces = inner.split(")")                  # one piece 'k(v0 .. vk-1' per face
    if len(pieces) < n:
        fail("%s: expected %d faces, found %d" % (path, n, len(pieces)))
    ints = numbers(" ".join(pieces[start:n])).astype(np.int64)
    m = n - start
    k = ints[0] if ints.size else 0
    if ints.size == m * (k + 1) and np.all(ints[::k + 1] == k):
        sizes = np.full(m, k, dtype=np.int64)  # fast path: all faces k-gons
        keep = np.arange(ints.size) % (k + 1) != 0
    else:                                      # mixed polygons: walk once
        sizes = np.empty(m, dtype=np.int64)
        keep = np.ones(ints.size, dtype=bool)
        pos = 0
        for i in range(m):
            sizes[i] = ints[pos]
            keep[pos] = False
            pos += ints[pos] + 1
    offsets = np.concatenate(([0], np.cumsum(sizes)))
    return ints[keep], offsets


def read_boundary(path):
    """Return [(name, type, startFace, nFaces)] from polyMesh/boundary."""
    _, body = read_foam(path)
    patches = []
    for name, d in re.findall(r"(\S+)\s*\{([^}]*)\}", body):
        get = lambda k: (re.search(r"\b%s\s+([^;]+);" % k, d) or [0, ""])[1]
        patches.append((name, get("type").strip(), int(get("startFace")),
                        int(get("nFaces"))))
    return patches


# --------------------------------------------------------------------------
# Mesh outline: feature edges of the boundary surface
# --------------------------------------------------------------------------
def feature_edges(case):
    """Return an (E, 2, 3) array of boundary feature-edge segments."""
    mesh = os.path.join(case, "constant", "polyMesh")
    files = {k: find_file(os.path.join(mesh, k))
             for k in ("points", "faces", "owner", "boundary")}
    if not (files["points"] and files["faces"]):
        warn("no mesh in %s; no outline drawn" % mesh)
        return np.zeros((0, 2, 3))
    pts = read_field(files["points"], 3)
    # Boundary faces: the patches of 'boundary' (processor patches skipped);
    # fall back to owner's "nInternalFaces" note when 'boundary' is missing.
    if files["boundary"]:
        bfaces = [np.arange(s, s + n) for _, t, s, n in
                  read_boundary(files["boundary"]) if t != "processor"]
        bfaces = np.concatenate(bfaces) if bfaces else np.arange(0)
    else:
        note = read_foam(files["owner"], True)[0].get("note", "") \
            if files["owner"] else ""
        m = re.search(r"nFaces:\s*(\d+)\s+nInternalFaces:\s*(\d+)", note)
        if not m:
            warn("no boundary information; no outline")
            return np.zeros((0, 2, 3))
        bfaces = np.arange(int(m.group(2)), int(m.group(1)))
    if bfaces.size == 0:
        return np.zeros((0, 2, 3))
    first = int(bfaces.min())                  # boundary faces come last
    flat, off = read_faces(files["faces"], first)
    bfaces = bfaces - first                    # index into what was read
    bfaces = bfaces[bfaces < off.size - 1]

    # Flatten the boundary faces' vertex loops (vectorised): for every
    # face-vertex a we need its successor b in the same face.
    size = off[bfaces + 1] - off[bfaces]
    fid = np.repeat(np.arange(bfaces.size), size)   # face of each face-vertex
    base = off[bfaces][fid]                         # its face's first label
    local = np.arange(fid.size) - np.repeat(np.cumsum(size) - size, size)
    a = flat[base + local]
    b = flat[base + (local + 1) % size[fid]]

    # Face normals (Newell's method about the face centre, then normalised).
    centre = np.zeros((bfaces.size, 3))
    np.add.at(centre, fid, pts[a])
    centre /= size[:, None]
    normal = np.zeros((bfaces.size, 3))
    np.add.at(normal, fid, np.cross(pts[a] - centre[fid], pts[b] - centre[fid]))
    normal /= np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]

    # Group identical edges (vertex pair sorted) and count faces per edge.
    # One int64 key per edge (lo * nPoints + hi) keeps np.unique fast.
    npts = np.int64(pts.shape[0])
    key = np.minimum(a, b) * npts + np.maximum(a, b)
    ukey, inv, count = np.unique(key, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    order = np.argsort(inv, kind="stable")
    first_occ = np.concatenate(([0], np.cumsum(count)[:-1]))
    f1 = fid[order[first_occ]]
    f2 = fid[order[np.minimum(first_occ + 1, order.size - 1)]]
    cosang = np.einsum("ij,ij->i", normal[f1], normal[f2])
    feature = (count == 1) | (count > 2) | \
              ((count == 2) & (cosang < np.cos(np.radians(FEATURE_ANGLE))))
    e = np.stack((ukey[feature] // npts, ukey[feature] % npts), axis=1)
    return np.stack((pts[e[:, 0]], pts[e[:, 1]]), axis=1)


# --------------------------------------------------------------------------
# Case / time / cloud selection
# --------------------------------------------------------------------------
def time_dirs(case):
    """Sorted [(value, name)] of the numeric time directories of a case."""
    out = []
    for name in os.listdir(case):
        try:
            out.append((float(name), name))
        except ValueError:
            pass
    return sorted(t for t in out if os.path.isdir(os.path.join(case, t[1])))


def select(case, time, cloud):
    """Resolve (time directory name, cloud name); exit clearly on failure."""
    if not os.path.isdir(case):
        fail("case directory '%s' does not exist" % case)
    times = time_dirs(case)
    clouds_at = lambda t: sorted(os.listdir(os.path.join(case, t, "lagrangian"))) \
        if os.path.isdir(os.path.join(case, t, "lagrangian")) else []
    if time == "latest":                        # latest time holding a cloud
        has = (lambda t: cloud in clouds_at(t)) if cloud else clouds_at
        with_cloud = [n for _, n in times if has(n)]
        if not with_cloud:
            fail("no time directory of '%s' has a lagrangian cloud%s"
                 % (case, " '%s'" % cloud if cloud else ""))
        tname = with_cloud[-1]
    else:
        try:                                    # '0.1' also finds '0.10'
            tval = float(time)
        except ValueError:
            fail("--time must be a number or 'latest', not '%s'" % time)
        match = [n for v, n in times if n == time or
                 abs(v - tval) <= 1e-9 * max(1.0, abs(v))]
        if not match:
            fail("time '%s' not found in '%s' (available: %s)"
                 % (time, case, " ".join(n for _, n in times) or "none"))
        tname = match[0]
    available = clouds_at(tname)
    if not available:
        fail("no lagrangian cloud in %s/%s" % (case, tname))
    if cloud is None:                           # auto: kinematicCloud or 1st
        cloud = "kinematicCloud" if "kinematicCloud" in available \
            else available[0]
    if cloud not in available:
        fail("cloud '%s' not found in %s/%s/lagrangian (available: %s)"
             % (cloud, case, tname, " ".join(available) or "none"))
    return tname, cloud


# --------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", metavar="CASE_DIR")
    ap.add_argument("--cloud", help="cloud name (default: auto, "
                    "e.g. kinematicCloud)")
    ap.add_argument("--time", default="latest", help="time or 'latest' "
                    "(latest time that has the cloud; default)")
    ap.add_argument("--output", help="PNG file (default: "
                    "CASE_DIR/<cloud>_<time>.png)")
    ap.add_argument("--field", default="U", help="colour field (default U; "
                    "vectors are coloured by magnitude)")
    args = ap.parse_args()

    case = os.path.abspath(args.case)
    tname, cloud = select(case, args.time, args.cloud)
    cdir = os.path.join(case, tname, "lagrangian", cloud)

    # Particle data: positions (required), colour field and d (optional).
    ppath = find_file(os.path.join(cdir, "positions"))
    if not ppath:
        hint = " (only barycentric 'coordinates': set writeLagrangianPositions" \
            " 1 in OptimisationSwitches)" if find_file(
                os.path.join(cdir, "coordinates")) else ""
        fail("no positions file in %s%s" % (cdir, hint))
    pos = read_field(ppath, 3)
    if pos.shape[0] and pos.shape[1] not in (3, 4):
        fail("%s: unexpected entry format (expected '(x y z) celli')" % ppath)
    pos = pos[:, :3]
    n = pos.shape[0]
    fpath = find_file(os.path.join(cdir, args.field))
    if fpath:
        val = read_field(fpath)
        if val.shape[0] != n:
            fail("%s has %d entries, positions has %d" % (fpath, val.shape[0], n))
        val = np.linalg.norm(val, axis=1)       # |U| (or |scalar|)
    else:
        warn("no field '%s' in %s" % (args.field, cdir))
        val = np.zeros(n)
    dpath = find_file(os.path.join(cdir, "d"))
    diam = read_field(dpath)[:, 0] if dpath else None
    if diam is not None and diam.size != n:
        fail("%s has %d entries, positions has %d" % (dpath, diam.size, n))

    edges = feature_edges(case)

    # Figure extent: mesh outline if present, else the particles.
    allp = edges.reshape(-1, 3) if edges.size else pos
    if allp.size == 0:
        allp = np.zeros((1, 3))
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    if not edges.size:                          # no mesh: small margin
        lo, hi = lo - 0.05 * (hi - lo).max(), hi + 0.05 * (hi - lo).max()
    span = hi - lo
    span = np.maximum(span, 1e-3 * max(span.max(), 1e-12))   # no flat axes

    fig = plt.figure(figsize=(8, 8), dpi=150)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlim(lo[0], lo[0] + span[0])
    ax.set_ylim(lo[1], lo[1] + span[1])
    ax.set_zlim(lo[2], lo[2] + span[2])
    ax.set_box_aspect(tuple(span), zoom=0.85)   # equal aspect (copy: mpl
    #                                             scales its argument in place)
    # Axis ticks: fewer on short axes; none on very thin ones (their tick
    # labels would pile up), whose thickness goes into the axis label.
    for i, (axis, c) in enumerate(zip((ax.xaxis, ax.yaxis, ax.zaxis), "xyz")):
        text = "%s [m]" % c
        if span[i] < 0.15 * span.max():
            axis.set_ticks([])
            text = "%s (%.3g m)" % (c, span[i])
        else:
            axis.set_major_locator(MaxNLocator(max(2, int(6 * span[i] /
                                                          span.max()))))
        axis.set_label_text(text)
        # matplotlib offsets a 3-D axis label from its axis by a fraction of
        # the *other* axes' ranges, so narrow boxes need a bigger labelpad.
        others = max(span[j] for j in range(3) if j != i)
        axis.labelpad = min(100.0, 25.0 * span.max() / others - 21.0)
    # View: look slightly off the thinnest axis so 2-D-like slabs show up
    # face-on; otherwise matplotlib's default perspective.
    thin = int(np.argmin(span))
    if span[thin] < 0.2 * span.max():
        ax.view_init(*{0: (20, -30), 1: (20, -60), 2: (60, -60)}[thin])
    if edges.size:
        ax.add_collection3d(Line3DCollection(edges, colors="k",
                                             linewidths=0.6))

    unit = " m/s" if args.field.startswith("U") else ""
    label = "|%s|%s" % (args.field, " [m/s]" if unit else "")
    vmax = float(val.max()) if n else 0.0
    vmin = float(val.min()) if n else 0.0
    if vmax - vmin <= 1e-12 * max(1.0, abs(vmax)):   # uniform: span 0..v
        vmin, vmax = min(0.0, vmin), (vmax if vmax > 0 else 1.0)
    if n:
        # Marker size: diameter converted to points with the on-screen scale
        # of the longest box edge (measured through the 3-D projection).
        fig.canvas.draw()                       # fixes the projection
        ends = np.array([lo, lo]) + np.outer([0, 1], np.eye(3)[np.argmax(span)]
                                             * span.max())
        x2, y2, _ = proj3d.proj_transform(ends[:, 0], ends[:, 1], ends[:, 2],
                                          ax.get_proj())
        px = ax.transData.transform(np.column_stack((x2, y2)))
        pt_per_m = np.hypot(*(px[1] - px[0])) * 72.0 / fig.dpi / span.max()
        size = (diam * pt_per_m) ** 2 if diam is not None else 4.0
        size = np.maximum(size, 0.3)           # keep tiny particles visible
        sc = ax.scatter(pos[:, 0], pos[:, 1], pos[:, 2], c=val, s=size,
                        cmap="viridis", vmin=vmin, vmax=vmax,
                        depthshade=False, linewidths=0)
    stat = "max |%s| = %.4g%s" % (args.field, val.max(), unit) if n \
        else "(empty cloud)"
    ax.set_title("%s   t = %s   %s: %d particles   %s"
                 % (os.path.basename(case), tname, cloud, n, stat), fontsize=10)
    if n:
        # Colourbar right next to the drawn 3-D box (the 3-D axes reserve a
        # square area, which leaves a wide gap for tall/narrow domains).
        fig.canvas.draw()
        rend = fig.canvas.get_renderer()
        bb = Bbox.union([a.get_tightbbox(rend) for a in
                         (ax.xaxis, ax.yaxis, ax.zaxis)])
        bb = bb.transformed(fig.transFigure.inverted())
        cax = fig.add_axes([bb.x1 + 0.02, bb.y0 + 0.2 * bb.height,
                            0.025, 0.6 * bb.height])
        fig.colorbar(sc, cax=cax, label=label)

    out = os.path.abspath(args.output or
                          os.path.join(case, "%s_%s.png" % (cloud, tname)))
    if not os.path.isdir(os.path.dirname(out)):
        fail("output directory '%s' does not exist" % os.path.dirname(out))
    fig.savefig(out, format="png", bbox_inches="tight", bbox_extra_artists=[
        ax.xaxis.label, ax.yaxis.label, ax.zaxis.label])
    print(out)


if __name__ == "__main__":
    main()
