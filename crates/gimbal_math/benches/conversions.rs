//! Each hot conversion and slerp, gimbal_math against raw glam doing the
//! same work. `cargo xtask bench` runs this and prints each pair's ratio
//! (gimbal / glam); the goal is no measurable overhead.
//!
//! Benchmark ids are `PAIR/gimbal` and `PAIR/glam`.

use criterion::{Criterion, criterion_group, criterion_main};
use gimbal_math::euler::EulerSequence;
use gimbal_math::interpolate::{Arc, slerp};
use gimbal_math::rotation::{Rotation, quat_from_rotation_matrix};
use glam::{DMat3, DQuat, DVec3, EulerRot};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let q = DQuat::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize_or_zero(), 1.234);
    let r = Rotation::from_quat(q).expect("unit");
    let other = Rotation::from_axis_angle(DVec3::new(-0.7, 0.1, 0.2), 2.5).expect("valid");
    let m = r.matrix();
    let seq = EulerSequence::parse("ZYX").expect("valid");
    let angles = [0.4, -0.3, 1.1];

    // criterion black-boxes what each closure returns.
    macro_rules! pair {
        ($name:literal, $ours:expr, $glam:expr) => {{
            let mut group = c.benchmark_group($name);
            group.bench_function("gimbal", |b| b.iter(|| $ours));
            group.bench_function("glam", |b| b.iter(|| $glam));
            group.finish();
        }};
    }
    pair!(
        "quat_to_matrix",
        black_box(r).matrix(),
        DMat3::from_quat(black_box(q))
    );
    pair!(
        "matrix_to_quat",
        quat_from_rotation_matrix(&black_box(m)),
        DQuat::from_mat3(&black_box(m))
    );
    // With the orthonormality check and its report, which glam does not make.
    pair!(
        "matrix_checked",
        Rotation::from_matrix(black_box(m)),
        DQuat::from_mat3(&black_box(m))
    );
    pair!(
        "euler_to_quat",
        seq.quat(black_box(angles)),
        DQuat::from_euler(EulerRot::ZYX, black_box(angles[0]), angles[1], angles[2])
    );
    pair!(
        "quat_to_euler",
        black_box(r).euler(seq),
        black_box(q).to_euler(EulerRot::ZYX)
    );
    pair!(
        "axis_angle",
        black_box(r).axis_angle(),
        black_box(q).to_axis_angle()
    );
    let (qa, qb) = (r.quat(), other.quat());
    pair!(
        "slerp",
        slerp(
            black_box(&r),
            black_box(&other),
            black_box(0.37),
            Arc::Short
        ),
        black_box(qa).slerp(black_box(qb), black_box(0.37))
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
