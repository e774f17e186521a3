//! Tests of RIGID against the triangle fans, the planes' rims and the
//! features (planes, convex edges and vertices, grooves and corners).

use super::*;
use crate::wall::{wall_contact::WallContact, ContactPlane};
use crate::wall::{FaceInterior, WallDetection};

fn patch(w: &mut WallSet, name: &str, pts: &[[Real; 3]], faces: &[&[i32]]) {
    let (flat, offsets, labels) = crate::wall::flat_polygons(pts, faces);
    w.add_patch(name, &flat, &offsets, &labels)
        .expect("valid patch");
}

/// [`mixed_plane`] with a wall rising from its edge x = 2 (a concave
/// valley) and a drop beyond y = 2 (a convex ridge).
fn mixed_plane_wall_and_drop() -> WallSet {
    let mut w = mixed_plane();
    patch(
        &mut w,
        "wall",
        &[
            [2.0, 0.0, 0.0],
            [2.0, 0.0, 1.0],
            [2.0, 2.0, 1.0],
            [2.0, 2.0, 0.0],
        ],
        &[&[0, 1, 2, 3]],
    );
    patch(
        &mut w,
        "drop",
        &[
            [0.0, 2.0, 0.0],
            [2.0, 2.0, 0.0],
            [2.0, 2.0, -1.0],
            [0.0, 2.0, -1.0],
        ],
        &[&[0, 1, 2, 3]],
    );
    w
}

/// The polygon path and the triangle-fan path find the same contacts, for
/// spheres all over a mesh of mixed polygons with edges, vertices and a groove.
#[test]
fn polygon_path_agrees_with_the_triangle_fans() {
    let w = mixed_plane_wall_and_drop();
    let s = RigidSurface::build(&w);
    let faces = all_faces(&w);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let mut rng = crate::math::SplitMix64::new(4);
    let mut compared = 0;
    for _ in 0..20_000 {
        let c = Vec3::new(
            2.2 * rng.next_unit(),
            2.2 * rng.next_unit(),
            0.3 * rng.next_unit() - 0.1,
        );
        s.contacts(&w, &faces, &c, 0.15, &mut a);
        s.contacts_by_triangles(&w, &faces, &c, 0.15, &mut b);
        assert_eq!(a.len(), b.len(), "at {c:?}: {a:?} vs {b:?}");
        for k in &a {
            assert!(
                b.iter()
                    .any(|j| (j.point - k.point).norm() < 1e-9
                        && (j.overlap - k.overlap).abs() < 1e-12),
                "at {c:?}"
            );
        }
        compared += a.len();
    }
    assert!(compared > 1000);
}

/// [`mixed_plane_wall_and_drop`] and, beside it in the same plane, two
/// floors of 8 x 8 squares of 0.125, [3, 4] and [4.05, 5.05] by [0, 1], a
/// slot of 0.05 between them and a hole in the first (its square (3, 2)):
/// a sphere over a face near the slot or the hole also touches their far
/// rim, a real contact in the same plane; faces away from the rims have a
/// clearance to skip by.
fn with_slot_and_hole() -> WallSet {
    let mut w = mixed_plane_wall_and_drop();
    for (name, x0, hole) in [("left", 3.0, Some((3, 2))), ("right", 4.05, None)] {
        let mut pts = Vec::new();
        for j in 0..9 {
            for i in 0..9 {
                pts.push([x0 + 0.125 * i as Real, 0.125 * j as Real, 0.0]);
            }
        }
        let quads: Vec<Vec<i32>> = (0..8)
            .flat_map(|j| (0..8).map(move |i| (i, j)))
            .filter(|&ij| Some(ij) != hole)
            .map(|(i, j)| {
                let id = |a: i32, b: i32| a + 9 * b;
                vec![id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)]
            })
            .collect();
        let quad_refs: Vec<&[i32]> = quads.iter().map(|q| &q[..]).collect();
        patch(&mut w, name, &pts, &quad_refs);
    }
    // the left floor's edge x = 3 rises into a wall and its edge y = 0
    // drops, both meshed in squares that share the floor's edges: a concave
    // valley and a convex ridge edge for edge with the floor
    let step = 0.125;
    grid_patch(
        &mut w,
        "rise",
        [3.0, 0.0, 0.0],
        [0.0, step, 0.0],
        [0.0, 0.0, step],
    );
    grid_patch(
        &mut w,
        "ridge",
        [3.0, 0.0, 0.0],
        [0.0, 0.0, -step],
        [step, 0.0, 0.0],
    );
    w
}

/// A patch of 8 x 8 squares with corners origin + i u + j v, its normal
/// along v × u (out of the domain).
fn grid_patch(w: &mut WallSet, name: &str, origin: [Real; 3], u: [Real; 3], v: [Real; 3]) {
    let mut pts = Vec::new();
    for j in 0..9 {
        for i in 0..9 {
            pts.push([0, 1, 2].map(|a| origin[a] + u[a] * i as Real + v[a] * j as Real));
        }
    }
    let id = |a: i32, b: i32| a + 9 * b;
    let quads: Vec<Vec<i32>> = (0..8)
        .flat_map(|j| {
            (0..8).map(move |i| vec![id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)])
        })
        .collect();
    let quad_refs: Vec<&[i32]> = quads.iter().map(|q| &q[..]).collect();
    patch(w, name, &pts, &quad_refs);
}

/// The faces of a sphere as the neighbour-list build lists them: those
/// within radius + skin, less those that cannot touch it, the nearest
/// first.
fn listed_faces(s: &RigidSurface, w: &WallSet, c: &Vec3, radius: Real, skin: Real) -> Vec<u32> {
    let mut near: Vec<u32> = all_faces(w)
        .into_iter()
        .filter(|&f| w.faces[f as usize].reached_by(c, radius + skin))
        .collect();
    s.drop_idle_plane_faces(w, c, radius, 0.5 * skin, &mut near);
    if !near.is_empty() {
        crate::scene::nearest_face_first(w, c, &mut near);
    }
    near
}

/// A displacement of `centre` shorter than `travel`, in any direction.
fn moved(rng: &mut crate::math::SplitMix64, centre: &Vec3, travel: Real) -> Vec3 {
    let d = Vec3::new(
        rng.next_unit() - 0.5,
        rng.next_unit() - 0.5,
        rng.next_unit() - 0.5,
    );
    centre + d * (travel * rng.next_unit() / d.norm())
}

/// Two lists of contacts of the sphere centred at `at` are the same to
/// round-off (and of the same patches); the normal to round-off over the
/// distance of the centre from the wall, which a centre 1e-7 from it
/// makes 1e-9.
fn assert_same_contacts(a: &[WallContact], b: &[WallContact], at: &Vec3) {
    assert_eq!(a.len(), b.len(), "at {at:?}: {a:?} vs {b:?}");
    for x in a {
        let normal_tol = 1e-12 + 1e-13 / (at - x.point).norm();
        assert!(
            b.iter().any(|y| x.patch == y.patch
                && (x.point - y.point).norm() < 1e-12
                && (x.normal - y.normal).norm() < normal_tol
                && (x.overlap - y.overlap).abs() < 1e-12),
            "at {at:?}: {a:?} vs {b:?}"
        );
    }
}

/// A sphere whose listed faces pass `foot_faces` at the list build gets
/// from its planes, wherever its centre moves within `travel`, the
/// contacts of the full detection and of the triangle fans of every face
/// (the reference path): bitwise while each foot point stays on its face,
/// to round-off where it has crossed onto another face of the plane. Near
/// convex edges and corners, the slot, the hole, the groove and the drop
/// the test refuses, and the full detection is used; in the concave
/// valley (obtuse, so that a foot point may leave its plane) it holds
/// with one plane on each side.
#[test]
fn foot_point_contacts_hold_while_the_centre_moves_less_than_travel() {
    let w = with_slot_and_hole();
    let s = RigidSurface::build(&w);
    let all = all_faces(&w);
    let skin = 0.04;
    let travel = 0.5 * skin;
    let (mut full, mut reference) = (Vec::new(), Vec::new());
    let mut rng = crate::math::SplitMix64::new(23);
    // the fine floors' squares whose rim clearance a sphere may just exceed
    let floor = |f: &usize| ["left", "right"].contains(&w.patch_names[w.faces[*f].patch].as_str());
    let ladder: Vec<usize> = (0..w.faces.len())
        .filter(|f| floor(f) && s.rim_clearance[*f] > 0.07)
        .collect();
    let (mut qualified, mut refused, mut touching, mut crossed, mut valley) = (0, 0, 0, 0, 0);
    // qualified with a foot point near an edge of a face on the outline
    let mut near_outline = 0;
    let mut feet = Vec::new();
    for n in 0..80_000 {
        let (c, radius) = if n % 4 == 3 {
            // in the valley between the left floor and the rise
            let c = Vec3::new(
                2.95 + 0.3 * rng.next_unit(),
                rng.next_unit(),
                0.25 * rng.next_unit(),
            );
            (c, 0.05 + 0.15 * rng.next_unit())
        } else if n % 4 != 0 {
            let c = Vec3::new(
                5.3 * rng.next_unit() - 0.1,
                2.2 * rng.next_unit() - 0.1,
                0.12 * rng.next_unit() - 0.02,
            );
            // from smaller than the floors' squares to wider than the slot
            (c, 0.05 + 0.15 * rng.next_unit())
        } else {
            // over a fine square, a radius within travel below its rim
            // clearance, the centre low: where the rim comes closest
            let f = ladder[(rng.next_unit() * ladder.len() as Real) as usize % ladder.len()];
            let radius = s.rim_clearance[f] - travel * rng.next_unit();
            let o = w.faces[f].centre;
            let c = Vec3::new(
                o.x + 0.125 * (rng.next_unit() - 0.5),
                o.y + 0.125 * (rng.next_unit() - 0.5),
                0.1 * radius * rng.next_unit(),
            );
            (c, radius)
        };
        let near = listed_faces(&s, &w, &c, radius, skin);
        if near.is_empty() {
            continue;
        }
        if !s.foot_faces(&w, &near, &c, radius, travel, &mut feet) {
            refused += 1;
            continue;
        }
        qualified += 1;
        valley += (feet.len() > 1) as usize;
        near_outline += feet.iter().any(|&f| {
            let face = &w.faces[f as usize];
            let (_, foot) = foot_point(face, &c);
            s.outline_clearance[f as usize] <= travel
                && edge_insides(face, foot).any(|(inside, e)| inside < travel * e.norm())
        }) as usize;
        let planes: Vec<ContactPlane> =
            feet.iter().map(|&f| ContactPlane::of_face(&w, f)).collect();
        let moves = if n % 4 == 0 { 8 } else { 4 };
        for j in 0..moves {
            let x = if n % 4 != 0 {
                moved(&mut rng, &c, travel)
            } else {
                // the full travel, along the floor and into it, all round
                let t = std::f64::consts::TAU * (j as Real + rng.next_unit()) / 8.0;
                c + Vec3::new(t.cos(), t.sin(), -0.3).normalize() * (travel * 0.999)
            };
            let fast: Vec<WallContact> = planes
                .iter()
                .filter_map(|p| p.contact(&x, radius))
                .collect();
            s.contacts(&w, &near, &x, radius, &mut full);
            s.contacts_by_triangles(&w, &all, &x, radius, &mut reference);
            assert_same_contacts(&fast, &full, &x);
            assert_same_contacts(&fast, &reference, &x);
            for a in &fast {
                match full.iter().find(|b| b.face == a.face) {
                    Some(b) => assert_eq!(a, b),
                    None => crossed += 1,
                }
            }
            touching += fast.len();
        }
    }
    assert!(
        qualified > 1000
            && refused > 2000
            && touching > 2000
            && crossed > 100
            && valley > 100
            && near_outline > 100,
        "{qualified} {refused} {touching} {crossed} {valley} {near_outline}"
    );
}

/// The faces a build drops never touch the sphere while it moves less
/// than travel: the full detection over the listed faces gives the
/// contacts of the triangle fans of every face, for spheres over mixed
/// polygons, a concave valley, a convex drop, a slot and a hole. Most
/// spheres over the fine floors keep a few of their faces.
#[test]
fn dropped_plane_faces_never_touch() {
    let w = with_slot_and_hole();
    let s = RigidSurface::build(&w);
    let all = all_faces(&w);
    let skin = 0.04;
    let (mut full, mut reference) = (Vec::new(), Vec::new());
    let mut rng = crate::math::SplitMix64::new(31);
    let (mut listed, mut kept, mut touching) = (0, 0, 0);
    for _ in 0..20_000 {
        let c = Vec3::new(
            5.3 * rng.next_unit() - 0.1,
            2.2 * rng.next_unit() - 0.1,
            0.3 * rng.next_unit() - 0.1,
        );
        let radius = 0.05 + 0.2 * rng.next_unit();
        let near = listed_faces(&s, &w, &c, radius, skin);
        if c.x > 3.0 {
            // over the fine floors
            kept += near.len();
            listed += all
                .iter()
                .filter(|&&f| w.faces[f as usize].reached_by(&c, radius + skin))
                .count();
        }
        for _ in 0..3 {
            let x = moved(&mut rng, &c, 0.5 * skin);
            s.contacts(&w, &near, &x, radius, &mut full);
            s.contacts_by_triangles(&w, &all, &x, radius, &mut reference);
            assert_same_contacts(&full, &reference, &x);
            touching += full.len();
        }
    }
    assert!(
        touching > 5000 && 10 * kept < 6 * listed,
        "{touching} {kept} of {listed}"
    );
}

/// The rim clearance of every face against the distance from its fan
/// triangles to points sampled along the rim edges (edges that one face
/// of the plane has, other than concave valleys with another plane), and
/// capped at the reach when the surface is built for one.
#[test]
fn rim_clearances_are_exact_up_to_the_reach() {
    let w = with_slot_and_hole();
    let exact = RigidSurface::build(&w);
    let reach = 0.3;
    let capped = RigidSurface::build_with_reach(&w, reach);
    let key = |p: &Vec3| [p.x, p.y, p.z].map(|x| (x * 1e9).round() as i64);
    let edges_of = |f: &WallFace| -> Vec<(Vec3, Vec3)> {
        let v = &f.vertices;
        (0..v.len()).map(|k| (v[k], v[(k + 1) % v.len()])).collect()
    };
    let same_edge = |a: (Vec3, Vec3), b: (Vec3, Vec3)| {
        (key(&a.0) == key(&b.0) && key(&a.1) == key(&b.1))
            || (key(&a.0) == key(&b.1) && key(&a.1) == key(&b.0))
    };
    let mut checked = 0;
    for (f, face) in w.faces.iter().enumerate() {
        let p = exact.plane[f];
        if p == NO_PLANE {
            continue;
        }
        let mut rim = Vec::new();
        for (g, other) in w
            .faces
            .iter()
            .enumerate()
            .filter(|&(g, _)| exact.plane[g] == p)
        {
            for e in edges_of(other) {
                let sharing: Vec<usize> = (0..w.faces.len())
                    .filter(|&h| {
                        h != g && edges_of(&w.faces[h]).into_iter().any(|x| same_edge(x, e))
                    })
                    .collect();
                let in_plane = sharing.iter().any(|&h| exact.plane[h] == p);
                let valley = sharing.len() == 1 && {
                    let h = &w.faces[sharing[0]];
                    exact.plane[sharing[0]] != NO_PLANE
                        && (h.centre - other.centre).dot(&other.normal) < 0.0
                        && (other.centre - h.centre).dot(&h.normal) < 0.0
                };
                if !in_plane && !valley {
                    rim.push(e);
                }
            }
        }
        let mut sampled = Real::INFINITY;
        for (a, b) in &rim {
            for k in 0..=200 {
                let x = a + (b - a) * (k as Real / 200.0);
                for [t0, t1, t2] in face.triangles() {
                    let (q, _) = closest_point_on_triangle(&x, &t0, &t1, &t2);
                    sampled = sampled.min((x - q).norm());
                }
            }
        }
        let c = exact.rim_clearance[f];
        // the samples along an edge are at most 1/400 of its length from its nearest point
        assert!(
            c <= sampled + 1e-12 && sampled - c <= 1e-2 + 1e-9 * sampled,
            "face {f}: {c} vs sampled {sampled}"
        );
        let expected = c.min(reach * (1.0 - 1e-9));
        assert!(
            (capped.rim_clearance[f] - expected).abs() <= 1e-12,
            "face {f}: {} vs {expected}",
            capped.rim_clearance[f]
        );
        checked += (c > 0.0) as usize;
    }
    assert!(checked > 50, "{checked}");
    // the left floor's squares along the valley x = 3 keep a clearance
    // (the hole is nearest), those along the ridge y = 0 touch the rim
    let at = |x: Real, y: Real| {
        (0..w.faces.len())
            .find(|&f| (w.faces[f].centre - Vec3::new(x, y, 0.0)).norm() < 1e-9)
            .expect("a square")
    };
    let to_hole = (0.25 as Real).hypot(0.125);
    assert!((exact.rim_clearance[at(3.0625, 0.5625)] - to_hole).abs() < 1e-9);
    assert_eq!(exact.rim_clearance[at(3.5625, 0.0625)], 0.0);
}

/// Skipping the rest of a plane once its first face clears it loses no
/// contact and adds none: against the triangle fans of every face, for
/// spheres over a mixed plane, a concave wall, a convex drop and floors
/// with a slot and a hole (whose rims are real contacts next to a face
/// interior of the same plane, and bound the rim clearance),
/// with the nearest face first (as the neighbour-list build orders them)
/// and with a random face first.
#[test]
fn skipping_a_cleared_plane_loses_no_contact() {
    let w = with_slot_and_hole();
    let s = RigidSurface::build(&w);
    let faces = all_faces(&w);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let mut rng = crate::math::SplitMix64::new(11);
    let (mut compared, mut rims, mut cleared) = (0, 0, 0);
    for n in 0..40_000 {
        let c = if n % 2 == 0 {
            Vec3::new(
                2.2 * rng.next_unit(),
                2.2 * rng.next_unit(),
                0.3 * rng.next_unit() - 0.1,
            )
        } else {
            Vec3::new(
                3.0 + 2.05 * rng.next_unit(),
                rng.next_unit(),
                0.35 * rng.next_unit(),
            )
        };
        let r = 0.05 + 0.35 * rng.next_unit();
        s.contacts_by_triangles(&w, &faces, &c, r, &mut b);
        let mut ordered = faces.clone();
        crate::scene::nearest_face_first(&w, &c, &mut ordered);
        let mut shuffled = faces.clone();
        let k = (rng.next_unit() * faces.len() as Real) as usize % faces.len();
        shuffled[..=k].rotate_right(1);
        for list in [&ordered, &shuffled] {
            s.contacts(&w, list, &c, r, &mut a);
            assert_eq!(a.len(), b.len(), "at {c:?}, r {r}: {a:?} vs {b:?}");
            for (x, y) in a.iter().zip(&b) {
                assert!(
                    (x.point - y.point).norm() < 1e-9 && (x.overlap - y.overlap).abs() < 1e-12,
                    "at {c:?}, r {r}: {a:?} vs {b:?}"
                );
            }
            compared += a.len();
        }
        // the rim clearance at work: a disk crossing its first face's
        // edges, and clear of the rim
        let first = ordered[0] as usize;
        if c.x > 3.0 && s.rim_clearance[first] > 0.0 && c.z < r {
            let rho = (r * r - c.z * c.z).sqrt();
            let centre = w.faces[first].centre;
            let out_x = (c.x - centre.x).abs() + rho > 0.0625;
            if out_x && rho <= s.rim_clearance[first] {
                cleared += 1;
            }
        }
        // a face interior and a far rim at once
        if c.x > 3.0 && a.len() == 2 && b.iter().any(|k| k.normal.z < 0.999) {
            rims += 1;
        }
    }
    assert!(
        compared > 10_000 && rims > 100 && cleared > 1000,
        "{compared} contacts, {rims} at a rim, {cleared} spheres cleared by a rim clearance"
    );
}

fn all_faces(w: &WallSet) -> Vec<u32> {
    (0..w.faces.len() as u32).collect()
}

fn rigid(w: &WallSet, c: Vec3, r: Real) -> Vec<WallContact> {
    let s = RigidSurface::build(w);
    let mut out = Vec::new();
    s.contacts(w, &all_faces(w), &c, r, &mut out);
    out
}

/// The plane z = 0 meshed as triangles, quads and an irregular pentagon
/// (domain above): one contact wherever the sphere sits, normal +z.
fn mixed_plane() -> WallSet {
    let mut w = WallSet::default();
    // vertices seen from above, faces ordered clockwise (outward normal −z)
    let pts = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
        [2.0, 1.0, 0.0],
        [0.0, 2.0, 0.0],
        [1.3, 2.0, 0.0],
        [2.0, 2.0, 0.0],
        [0.6, 1.5, 0.0],
    ];
    patch(
        &mut w,
        "floor",
        &pts,
        &[
            &[0, 3, 4, 1],
            &[1, 4, 5],
            &[1, 5, 2],
            &[3, 6, 9],
            &[6, 7, 9],
            &[3, 9, 7, 8, 4],
            &[4, 8, 5],
        ],
    );
    w
}

#[test]
fn tessellated_plane_gives_one_contact_everywhere() {
    let w = mixed_plane();
    for f in &w.faces {
        assert!(
            (f.normal - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-12,
            "{:?}",
            f.normal
        );
    }
    // face interiors, shared edges, shared vertices, face centres
    for (x, y) in [
        (0.5, 0.5),
        (1.0, 0.5),
        (1.0, 1.0),
        (1.5, 1.0),
        (0.6, 1.5),
        (1.3, 1.8),
        (1.7, 0.3),
        (0.0, 1.0),
    ] {
        let out = rigid(&w, Vec3::new(x, y, 0.08), 0.1);
        assert_eq!(out.len(), 1, "at ({x}, {y}): {out:?}");
        assert!((out[0].overlap - 0.02).abs() < 1e-12);
        assert!((out[0].normal - Vec3::z()).norm() < 1e-12);
    }
}

/// A ridge: faces z = 0 (x < 0) and x = 0 (z < 0) meeting at a convex edge
/// along y; the domain is the outside (x > 0 or z > 0 quadrants' union).
fn ridge() -> WallSet {
    let mut w = WallSet::default();
    let pts = [
        [-1.0, 0.0, 0.0],
        [-1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, 1.0, -1.0],
        [0.0, 0.0, -1.0],
    ];
    // top face (normal out of domain is −z), side face (normal −x)
    patch(&mut w, "step", &pts, &[&[0, 1, 2, 3], &[3, 2, 4, 5]]);
    w
}

#[test]
fn convex_edge_gives_one_contact_along_the_feature() {
    let w = ridge();
    assert!((w.faces[0].normal - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
    assert!((w.faces[1].normal - Vec3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    let s = 0.07 / 2.0_f64.sqrt();
    let c = Vec3::new(s, 0.5, s);
    let out = rigid(&w, c, 0.1);
    assert_eq!(out.len(), 1, "{out:?}");
    let n = Vec3::new(1.0, 0.0, 1.0).normalize();
    assert!((out[0].normal - n).norm() < 1e-12);
    assert!((out[0].overlap - 0.03).abs() < 1e-12);
    // face interiors alone miss it: the sphere would sink into the edge
    let bins = crate::wall::FaceBins::build(&w.faces, 0.5);
    let mut scratch = Vec::new();
    let mut naive = Vec::new();
    bins.candidates(
        &(c - Vec3::repeat(0.1)),
        &(c + Vec3::repeat(0.1)),
        &mut scratch,
    );
    FaceInterior.contacts(&w, &scratch, &c, 0.1, &mut naive);
    assert!(naive.is_empty(), "{naive:?}");
    // on the top face, past the edge: the face contact only
    let out = rigid(&w, Vec3::new(-0.2, 0.5, 0.09), 0.1);
    assert_eq!(out.len(), 1);
    assert!((out[0].normal - Vec3::z()).norm() < 1e-12);
}

#[test]
fn convex_vertex_gives_one_contact() {
    // the corner x, y, z <= 0 of a solid block: three faces, domain outside
    let mut w = WallSet::default();
    let pts = [
        [0.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [-1.0, -1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
        [0.0, -1.0, -1.0],
        [-1.0, 0.0, -1.0],
    ];
    patch(
        &mut w,
        "block",
        &pts,
        &[&[0, 3, 2, 1], &[0, 4, 5, 3], &[0, 1, 6, 4]],
    );
    for f in &w.faces {
        assert!(f.normal.dot(&Vec3::repeat(1.0)) < 0.0, "{:?}", f.normal);
    }
    let c = Vec3::repeat(0.05 / 3.0_f64.sqrt());
    let out = rigid(&w, c, 0.1);
    assert_eq!(out.len(), 1, "{out:?}");
    assert!((out[0].normal - Vec3::repeat(1.0).normalize()).norm() < 1e-12);
    assert!((out[0].overlap - 0.05).abs() < 1e-12);
}

#[test]
fn v_groove_and_concave_corner_give_one_contact_per_face() {
    // V-groove: planes through the y axis at 30° to the horizontal, domain above
    let a = 30.0_f64.to_radians();
    let (ca, sa) = (a.cos(), a.sin());
    let mut w = WallSet::default();
    let pts = [
        [0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-ca, 1.0, sa],
        [-ca, 0.0, sa],
        [ca, 1.0, sa],
        [ca, 0.0, sa],
    ];
    patch(&mut w, "groove", &pts, &[&[0, 3, 2, 1], &[0, 1, 4, 5]]);
    let r = 0.1;
    let c = Vec3::new(0.0, 0.5, 0.099 / ca);
    let out = rigid(&w, c, r);
    assert_eq!(out.len(), 2, "{out:?}");
    for k in &out {
        assert!((k.overlap - 0.001).abs() < 1e-9, "{k:?}");
    }
    // corner of a box (x, y, z >= 0): three faces
    let mut w = WallSet::default();
    let pts = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
    ];
    patch(
        &mut w,
        "box",
        &pts,
        &[&[0, 3, 2, 1], &[0, 4, 5, 3], &[0, 1, 6, 4]],
    );
    let out = rigid(&w, Vec3::repeat(0.09), 0.1);
    assert_eq!(out.len(), 3, "{out:?}");
}
