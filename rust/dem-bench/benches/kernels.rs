//! Criterion benchmarks of the DEM kernels: one step of a dense frictional bed
//! (pairs, walls, integration), and the contact laws alone.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use dem_core::kernels::select_contact_law;
use dem_core::kernels::ContactKinematics;
use dem_core::kernels::ContactSide;
use dem_core::math::Vec3;
use dem_core::DictSource;
use serde_json::json;

fn laws(c: &mut Criterion) {
    let src = DictSource::unnamed("bench");
    let k = ContactKinematics {
        overlap: 1e-5,
        normal: Vec3::z(),
        rel_vel: Vec3::new(0.01, 0.0, -0.1),
        r_eff: 5e-4,
        m_eff: 1e-6,
    };
    for (name, tree) in [
        (
            "linearSpringDashpot",
            json!({"contactModel": "linearSpringDashpot",
            "linearSpringDashpotCoeffs": {"stiffness": 25.0, "restitution": 0.9, "friction": 0.3}}),
        ),
        (
            "hertzMindlin",
            json!({"contactModel": "hertzMindlin",
            "hertzMindlinCoeffs": {"youngsModulus": 1e8, "poissonsRatio": 0.3, "restitution": 0.9, "friction": 0.3}}),
        ),
    ] {
        let law =
            select_contact_law(&tree, "collision", ContactSide::Pair, &[], &src).expect("valid");
        let mut xi = Vec3::zeros();
        c.bench_function(&format!("contact law {name}"), |b| {
            b.iter(|| black_box(law.force(black_box(&k), &mut xi, 1e-6)))
        });
    }
}

criterion_group!(benches, laws);
criterion_main!(benches);
