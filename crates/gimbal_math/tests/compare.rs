//! `code::compare` against mistakes made here, independently of it: each
//! wanted rotation is drawn (all 24 conventions, axis–angle, quaternions,
//! rotation vectors), each mistake is made as code makes it (a transposed
//! matrix, glam's other `EulerRot`, the quaternion's parts shifted, a
//! matrix with two axes exchanged or one negated), and draws where two
//! mistakes land near each other are passed over, as the exercises' draws
//! keep their mistakes apart. The verdict must name the mistake made.

use gimbal_math::code::compare::{Verdict, compare};
use gimbal_math::euler::{EulerSequence, Frame};
use gimbal_math::spec::RotationSpec;
use glam::{DMat3, DQuat, EulerRot};

/// A small deterministic generator (SplitMix64).
struct Draws(u64);

impl Draws {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.next()
    }
}

/// glam's variant of a convention, written here from its name.
fn glam_rot(sequence: EulerSequence) -> EulerRot {
    use EulerRot::*;
    let all = [
        ("XYZ", XYZ),
        ("XZY", XZY),
        ("YXZ", YXZ),
        ("YZX", YZX),
        ("ZXY", ZXY),
        ("ZYX", ZYX),
        ("XYX", XYX),
        ("XZX", XZX),
        ("YXY", YXY),
        ("YZY", YZY),
        ("ZXZ", ZXZ),
        ("ZYZ", ZYZ),
        ("xyz", XYZEx),
        ("xzy", XZYEx),
        ("yxz", YXZEx),
        ("yzx", YZXEx),
        ("zxy", ZXYEx),
        ("zyx", ZYXEx),
        ("xyx", XYXEx),
        ("xzx", XZXEx),
        ("yxy", YXYEx),
        ("yzy", YZYEx),
        ("zxz", ZXZEx),
        ("zyz", ZYZEx),
    ];
    all.into_iter()
        .find(|(name, _)| *name == sequence.name())
        .map(|(_, r)| r)
        .expect("all 24")
}

fn quat_spec(q: DQuat) -> RotationSpec {
    RotationSpec::Quat([q.w, q.x, q.y, q.z])
}

fn matrix_spec(m: DMat3) -> RotationSpec {
    RotationSpec::Matrix(m.transpose().to_cols_array())
}

/// `m` with the axes `i` and `j` exchanged (rows and columns), by index.
fn exchanged(m: DMat3, i: usize, j: usize) -> DMat3 {
    let swap = |k: usize| {
        if k == i {
            j
        } else if k == j {
            i
        } else {
            k
        }
    };
    let a = m.to_cols_array_2d();
    let mut out = [[0.0; 3]; 3];
    for (c, column) in out.iter_mut().enumerate() {
        for (r, entry) in column.iter_mut().enumerate() {
            *entry = a[swap(c)][swap(r)];
        }
    }
    DMat3::from_cols_array_2d(&out)
}

/// `m` with axis `i` negated (its row and column): M m M for the mirror M.
fn mirrored(m: DMat3, i: usize) -> DMat3 {
    let mut mirror = [1.0; 3];
    mirror[i] = -1.0;
    let a = m.to_cols_array_2d();
    let out: [[f64; 3]; 3] =
        std::array::from_fn(|c| std::array::from_fn(|r| a[c][r] * mirror[c] * mirror[r]));
    DMat3::from_cols_array_2d(&out)
}

/// The wanted spec and its mistakes, each made here: (code, obtained).
fn made(draws: &mut Draws) -> (RotationSpec, Vec<(&'static str, RotationSpec)>) {
    let kind = (draws.next() * 4.0) as usize;
    let angle = draws.between(20.0, 160.0);
    let axis = glam::DVec3::new(
        draws.between(-1.0, 1.0),
        draws.between(-1.0, 1.0),
        draws.between(-1.0, 1.0),
    );
    let axis = axis.try_normalize().unwrap_or(glam::DVec3::Z);
    let mut out = Vec::new();
    let (wanted, q) = match kind {
        0 => {
            let sequence = EulerSequence::ALL[(draws.next() * 24.0) as usize];
            let (middle_low, middle_high) = if sequence.is_proper() {
                (25.0, 155.0)
            } else {
                (-65.0, 65.0)
            };
            let d = [
                draws.between(-150.0, 150.0),
                draws.between(middle_low, middle_high),
                draws.between(-150.0, 150.0),
            ];
            let r = d.map(f64::to_radians);
            let q = DQuat::from_euler(glam_rot(sequence), r[0], r[1], r[2]);
            let other = EulerSequence::new(
                sequence.axes(),
                match sequence.frame() {
                    Frame::Intrinsic => Frame::Extrinsic,
                    Frame::Extrinsic => Frame::Intrinsic,
                },
            )
            .expect("valid");
            let o = glam_rot(other);
            out.push((
                "extrinsic",
                quat_spec(DQuat::from_euler(o, r[0], r[1], r[2])),
            ));
            // For a proper convention the swapped angles are the other
            // frame (extrinsic zxz (a, b, c) is intrinsic ZXZ (c, b, a)):
            // one rotation, named extrinsic.
            if !sequence.is_proper() {
                out.push((
                    "angle_order",
                    quat_spec(DQuat::from_euler(glam_rot(sequence), r[2], r[1], r[0])),
                ));
            }
            out.push((
                "radians",
                quat_spec(DQuat::from_euler(glam_rot(sequence), d[0], d[1], d[2])),
            ));
            (
                RotationSpec::Euler {
                    sequence,
                    angles_deg: d,
                },
                q,
            )
        }
        1 => {
            let q = DQuat::from_axis_angle(axis, angle.to_radians());
            out.push(("radians", quat_spec(DQuat::from_axis_angle(axis, angle))));
            // Radians handed to an API that takes degrees.
            out.push((
                "degrees",
                quat_spec(DQuat::from_axis_angle(
                    axis,
                    angle.to_radians().to_radians(),
                )),
            ));
            out.push((
                "half_angle",
                quat_spec(DQuat::from_axis_angle(axis, (angle / 2.0).to_radians())),
            ));
            (
                RotationSpec::AxisAngle {
                    axis,
                    angle_deg: angle,
                },
                q,
            )
        }
        2 => {
            let q = DQuat::from_axis_angle(axis, angle.to_radians());
            // The parts as x, y, z, w, read as w, x, y, z.
            out.push(("scalar_last", RotationSpec::Quat([q.x, q.y, q.z, q.w])));
            out.push((
                "half_angle",
                quat_spec(DQuat::from_axis_angle(axis, 2.0 * angle.to_radians())),
            ));
            (quat_spec(q), q)
        }
        _ => {
            let q = DQuat::from_axis_angle(axis, angle.to_radians());
            (matrix_spec(DMat3::from_quat(q)), q)
        }
    };
    let m = DMat3::from_quat(q);
    out.push(("inverse", matrix_spec(m.transpose())));
    out.push(("axes", matrix_spec(exchanged(m, 1, 2))));
    out.push((
        "handedness",
        matrix_spec(mirrored(m, (draws.next() * 3.0) as usize)),
    ));
    (wanted, out)
}

/// The angle between two specs' rotations, degrees.
fn apart(a: &RotationSpec, b: &RotationSpec) -> f64 {
    let (a, _) = a.rotation().expect("a rotation");
    let (b, _) = b.rotation().expect("a rotation");
    a.angle_to(&b).to_degrees()
}

#[test]
fn each_mistake_made_independently_is_named() {
    let mut draws = Draws(0x5EED_C0DE);
    let mut checked = std::collections::BTreeMap::<&str, usize>::new();
    let mut tried = 0;
    while checked.values().sum::<usize>() < 1500 && tried < 10000 {
        tried += 1;
        let (wanted, mistakes) = made(&mut draws);
        // Kept apart: every mistake far from the wanted rotation and from
        // every other mistake (and from the other conventions' readings,
        // which compare also tries, for Euler angles).
        let far = |a: &RotationSpec, b: &RotationSpec| apart(a, b) > 2.0;
        let mut results: Vec<RotationSpec> = mistakes.iter().map(|(_, s)| *s).collect();
        results.push(wanted);
        if let RotationSpec::Euler {
            sequence,
            angles_deg,
        } = wanted
        {
            // The other frame is the extrinsic mistake itself, and the
            // reversed letters in the other frame are the swapped angles
            // (extrinsic yxz (a, b, c) is intrinsic ZXY (c, b, a)).
            let [x, y, z] = sequence.axes();
            let same = |s: &EulerSequence| {
                s.axes() == [x, y, z] || (s.axes() == [z, y, x] && s.frame() != sequence.frame())
            };
            for other in EulerSequence::ALL.into_iter().filter(|s| !same(s)) {
                results.push(RotationSpec::Euler {
                    sequence: other,
                    angles_deg,
                });
            }
        }
        let distinct = mistakes
            .iter()
            .all(|(_, m)| results.iter().filter(|r| !far(m, r)).count() == 1);
        if !distinct {
            continue;
        }
        for (code, obtained) in &mistakes {
            let verdict = compare(&wanted, obtained).expect("rotations").verdict;
            assert_eq!(
                verdict.code(),
                *code,
                "wanted {wanted}, obtained {obtained}: {verdict:?}"
            );
            *checked.entry(code).or_default() += 1;
        }
        assert_eq!(
            compare(&wanted, &wanted).expect("rotations").verdict,
            Verdict::Same
        );
    }
    for code in [
        "inverse",
        "extrinsic",
        "angle_order",
        "radians",
        "degrees",
        "scalar_last",
        "half_angle",
        "axes",
        "handedness",
    ] {
        assert!(
            checked.get(code).copied().unwrap_or(0) >= 20,
            "{code} checked {checked:?}"
        );
    }
}

#[test]
fn another_convention_is_named_and_an_unknown_difference_gives_the_angle() {
    let wanted: RotationSpec = "euler:ZXZ:30,45,60".parse().expect("spec");
    let d = [30.0_f64, 45.0, 60.0].map(f64::to_radians);
    let yxy = DQuat::from_euler(EulerRot::YXY, d[0], d[1], d[2]);
    let c = compare(&wanted, &quat_spec(yxy)).expect("rotations");
    let Verdict::Mistake(mistake) = c.verdict else {
        panic!("a mistake: {c:?}");
    };
    assert_eq!(mistake.code(), "convention");
    assert!(
        mistake.to_string().contains("as YXY (intrinsic), not ZXZ"),
        "{mistake}"
    );
    let off = quat_spec(DQuat::from_euler(EulerRot::ZXZ, d[0], d[1], d[2] + 0.2));
    let c = compare(&wanted, &off).expect("rotations");
    assert_eq!(c.verdict, Verdict::None);
    assert!((c.angle_deg - 0.2_f64.to_degrees()).abs() < 1e-9, "{c:?}");
}
