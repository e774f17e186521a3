"""The meshes of the mesh-features test, written into a case folder.

    meshes.py sources NAME CASE   write the mesh's sources (blockMeshDict,
                                  a floor surface and extrudeMeshDict, or a
                                  snappyHexMeshDict) into CASE/system
    meshes.py vgroove CASE        bend the blockMesh box of CASE into the
                                  V-groove (after blockMesh)

NAME is one of
    box        blockMesh box 80 x 80 x 40 mm, cells of 5 mm: vertices, edges
               and faces on round numbers
    triFloor   a triangulated floor (Delaunay, with vertices shared by 7 and
               by 9 triangles) extruded 40 mm in 8 layers of prisms
    polyFloor  a floor of triangles, quadrilaterals, pentagons and hexagons
               (hanging vertices), with vertices shared by 7 and by 9 faces,
               extruded the same way
    vgroove    a blockMesh box of two blocks meeting at x = 20 mm, bent into a
               V-groove whose walls stand 20 degrees from the vertical; the
               crease lies in the blocks' common face plane
    snappy     a 40 mm box cut around a horizontal tube (radius 6 mm) by
               snappyHexMesh, the tube a wall patch of snapped polygons
"""
import math
import os
import sys

import numpy as np

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"

BOX = """convertToMeters 0.001;
vertices ( (0 0 0) (80 0 0) (80 80 0) (0 80 0) (0 0 40) (80 0 40) (80 80 40) (0 80 40) );
blocks ( hex (0 1 2 3 4 5 6 7) (16 16 8) simpleGrading (1 1 1) );
boundary
(
    floor { type wall; faces ( (0 3 2 1) ); }
    walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (4 5 6 7) ); }
);
"""

# Two blocks side by side in x; vgroove() bends the floor into the V
VGROOVE_BOX = """convertToMeters 0.001;
vertices
(
    ( 0 0 0) (20 0 0) (40 0 0) (40 40 0) (20 40 0) ( 0 40 0)
    ( 0 0 100) (20 0 100) (40 0 100) (40 40 100) (20 40 100) ( 0 40 100)
);
blocks
(
    hex (0 1 4 5 6 7 10 11) (4 8 20) simpleGrading (1 1 1)
    hex (1 2 3 4 7 8 9 10) (4 8 20) simpleGrading (1 1 1)
);
boundary
(
    groove { type wall; faces ( (0 5 4 1) (1 4 3 2) ); }
    walls
    {
        type wall;
        faces ( (0 6 11 5) (2 3 9 8) (0 1 7 6) (1 2 8 7) (5 11 10 4) (4 10 9 3)
                (6 7 10 11) (7 8 9 10) );
    }
);
"""

SNAPPY_BACKGROUND = """convertToMeters 0.001;
vertices ( (0 0 0) (40 0 0) (40 40 0) (0 40 0) (0 0 40) (40 0 40) (40 40 40) (0 40 40) );
blocks ( hex (0 1 2 3 4 5 6 7) (8 8 8) simpleGrading (1 1 1) );
boundary
(
    walls { type wall; faces ( (0 3 2 1) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (4 5 6 7) ); }
);
"""

SNAPPY = """#includeEtc "caseDicts/mesh/generation/snappyHexMeshDict.cfg"
castellatedMesh on;
snap            on;
addLayers       off;
geometry
{
    tube { type searchableCylinder; point1 (0.02 -0.1 0.015); point2 (0.02 0.1 0.015); radius 0.006; }
}
castellatedMeshControls
{
    nCellsBetweenLevels 2;
    refinementSurfaces { tube { level (1 1); patchInfo { type wall; } } }
    refinementRegions {}
    locationInMesh (0.0011 0.0012 0.0313);
}
snapControls { implicitFeatureSnap true; }
addLayersControls { layers {} relativeSizes true; expansionRatio 1.2; finalLayerThickness 0.5; minThickness 0.1; }
writeFlags ();
mergeTolerance 1e-6;
"""

EXTRUDE = """constructFrom   surface;
surface         "%s";
flipNormals     false;
extrudeModel    linearNormal;
nLayers         8;
expansionRatio  1.0;
linearNormalCoeffs { thickness 0.04; }
mergeFaces      false;
"""

L = 0.04   # floor side [m]


def valences(faces, n_points):
    """Number of faces at each vertex."""
    count = np.zeros(n_points, int)
    for f in faces:
        for i in f:
            count[i] += 1
    return count


def tri_floor():
    """A Delaunay floor with one vertex in a ring of 9 and one in a ring of 7."""
    from scipy.spatial import Delaunay
    hubs = [((0.012, 0.014), 9), ((0.027, 0.025), 7)]
    pts = []
    h = L / 8
    for j in range(9):
        for i in range(9):
            p = (i * h, j * h)
            if all(math.dist(p, c) > 0.0085 for c, _ in hubs) or i in (0, 8) or j in (0, 8):
                pts.append(p)
    hub_index = []
    for c, n in hubs:
        hub_index.append(len(pts))
        pts.append(c)
        for k in range(n):
            a = 2 * math.pi * (k + 0.3) / n
            pts.append((c[0] + 0.005 * math.cos(a), c[1] + 0.005 * math.sin(a)))
    pts = np.array(pts)
    tris = Delaunay(pts).simplices
    # counter-clockwise seen from +z: the normal points up, into the bed
    tris = [t if np.cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]) > 0 else t[::-1] for t in tris]
    val = valences(tris, len(pts))
    for (c, n), i in zip(hubs, hub_index):
        assert val[i] == n, "hub at %s is shared by %d triangles, not %d" % (c, val[i], n)
    return pts, [list(t) for t in tris]


def poly_floor():
    """Squares of 5 mm; around (15, 15) mm the four squares are split into 7
    triangles, around (25, 25) mm into 9 (one square in three, with a hanging
    vertex that turns its neighbour into a pentagon); two squares merged into
    a hexagon; the rest quadrilaterals."""
    n = 8
    h = L / n
    index = {}
    pts = []

    def p(i, j):
        key = (i, j)
        if key not in index:
            index[key] = len(pts)
            pts.append((i * h / 2, j * h / 2))
        return index[key]

    def sq(i, j):   # corners of square (i, j), counter-clockwise, in half-steps
        return [(2 * i, 2 * j), (2 * i + 2, 2 * j), (2 * i + 2, 2 * j + 2), (2 * i, 2 * j + 2)]

    faces = []
    done = set()

    def split_through(v, squares):
        """Split each square in two by its diagonal through vertex v."""
        for (i, j) in squares:
            c = sq(i, j)
            k = c.index(v)
            a, b, o, d = c[k], c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]
            faces.extend([[a, b, o], [a, o, d]])
            done.add((i, j))

    # the 7-vertex at (3, 3) (15 mm): squares (2,2) (3,2) (2,3) split through it, (3,3) not
    v7 = (6, 6)
    split_through(v7, [(2, 2), (3, 2), (2, 3)])
    # the 9-vertex at (5, 5) (25 mm): (4,4) (5,4) (4,5) split through it in
    # two, (5,5) in three with a vertex half-way along its far edge (6,5)-(6,6)
    v9 = (10, 10)
    split_through(v9, [(4, 4), (5, 4), (4, 5)])
    m = (12, 11)                           # on the edge x = 30 mm, y 25..30 mm
    faces += [[(10, 10), (12, 10), m], [(10, 10), m, (12, 12)], [(10, 10), (12, 12), (10, 12)]]
    done.add((5, 5))
    # its neighbour across x = 30 mm becomes a pentagon through m
    faces.append([(12, 10), (14, 10), (14, 12), (12, 12), m])
    done.add((6, 5))
    # a hexagon: squares (1, 6) and (2, 6) merged (its long edges keep the
    # middle vertices their neighbours use)
    faces.append([(2, 12), (4, 12), (6, 12), (6, 14), (4, 14), (2, 14)])
    done.update({(1, 6), (2, 6)})
    for j in range(n):
        for i in range(n):
            if (i, j) not in done:
                faces.append(sq(i, j))
    out = [[p(*v) for v in f] for f in faces]
    val = valences(out, len(pts))
    assert val[index[v7]] == 7 and val[index[v9]] == 9, (val[index[v7]], val[index[v9]])
    kinds = sorted({len(f) for f in out})
    assert kinds == [3, 4, 5, 6], kinds
    return np.array(pts), out


def write_obj(path, pts, faces):
    with open(path, "w") as f:
        for x, y in pts:
            f.write("v %.17g %.17g 0\n" % (x, y))
        for face in faces:
            f.write("f %s\n" % " ".join(str(i + 1) for i in face))


def write_dict(case, name, body):
    with open(os.path.join(case, "system", name), "w") as f:
        f.write(HEADER % name + body)


def sources(name, case):
    if name == "box":
        write_dict(case, "blockMeshDict", BOX)
    elif name == "vgroove":
        write_dict(case, "blockMeshDict", VGROOVE_BOX)
    elif name == "snappy":
        write_dict(case, "blockMeshDict", SNAPPY_BACKGROUND)
        write_dict(case, "snappyHexMeshDict", SNAPPY)
        write_dict(case, "meshQualityDict", '#includeEtc "caseDicts/mesh/generation/meshQualityDict.cfg"\n')
    elif name in ("triFloor", "polyFloor"):
        pts, faces = tri_floor() if name == "triFloor" else poly_floor()
        write_obj(os.path.join(case, "constant", "floor.obj"), pts, faces)
        write_dict(case, "extrudeMeshDict", EXTRUDE % "constant/floor.obj")
    else:
        sys.exit("unknown mesh %s" % name)


def vgroove(case):
    """Bend the box: z' = f + z (H - f)/H with f = |x - 20 mm| / tan(20 deg),
    so the floor becomes two walls 20 degrees from the vertical meeting at
    x = 20 mm, and the lid stays. Points keep their x (the crease plane)."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import polyMesh
    path = os.path.join(case, "constant", "polyMesh", "points")
    pts = polyMesh.points(os.path.dirname(path))
    H = 0.1
    f = np.abs(pts[:, 0] - 0.02) / math.tan(math.radians(20))
    pts[:, 2] = f + pts[:, 2] * (H - f) / H
    text = open(path).read()
    head = text[:text.index("\n(", text.index("FoamFile")) + 1]
    head = head[:head.rstrip().rindex("\n") + 1]
    with open(path, "w") as out:
        out.write(head + "%d\n(\n" % len(pts))
        for p in pts:
            out.write("(%.17g %.17g %.17g)\n" % tuple(p))
        out.write(")\n")


if __name__ == "__main__":
    if sys.argv[1] == "sources":
        sources(sys.argv[2], sys.argv[3])
    elif sys.argv[1] == "vgroove":
        vgroove(sys.argv[2])
    else:
        sys.exit(__doc__)
