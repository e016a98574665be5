//! Every exercise over 1 000 seeds: the expected answer is right, each
//! equivalent form of it is right, and each known mistake gets its
//! diagnosis. The mistakes are made here, from the expected answer and the
//! given data with the crate's public conversions, not by the exercises'
//! own code, so a slip in either shows.

use gimbal_math::euler::EulerSequence;
use gimbal_math::exercise::{
    Answer, AnswerForm, Detail, Diagnosis, Exercise, ExerciseId, GivenValue, NumbersForm,
    answer_text,
};
use gimbal_math::gimbal::{equivalent, other_frame};
use gimbal_math::interpolate::{Arc, Method, interpolate, slerp};
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::TransformSpec;
use glam::{DMat3, DQuat, DVec3, DVec4};
use std::collections::BTreeSet;
use std::f64::consts::PI;

const SEEDS: u32 = 1000;

fn given(e: &Exercise, name: &str) -> GivenValue {
    e.given()
        .into_iter()
        .find(|g| g.name == name)
        .unwrap_or_else(|| panic!("{} {} gives no `{name}`", e.id(), e.seed()))
        .value
}

fn rotation(e: &Exercise, name: &str) -> Rotation {
    match given(e, name) {
        GivenValue::Rotation(spec) => spec.rotation().expect("a rotation").0,
        other => panic!("`{name}` is {other:?}"),
    }
}

fn vector(e: &Exercise, name: &str) -> DVec3 {
    match given(e, name) {
        GivenValue::Vector(v) => v,
        other => panic!("`{name}` is {other:?}"),
    }
}

fn expected(e: &Exercise) -> Vec<f64> {
    e.expected().numbers().to_vec()
}

fn quat_numbers(q: DQuat) -> Vec<f64> {
    vec![q.w, q.x, q.y, q.z]
}

fn rows(m: &DMat3) -> Vec<f64> {
    (0..3).flat_map(|r| m.row(r).to_array()).collect()
}

fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The given axis–angle rotation's axis as written and angle in degrees.
fn axis_and_angle(e: &Exercise, name: &str) -> (DVec3, f64) {
    match given(e, name) {
        GivenValue::Rotation(gimbal_math::spec::RotationSpec::AxisAngle { axis, angle_deg }) => {
            (axis, angle_deg)
        }
        other => panic!("`{name}` is {other:?}"),
    }
}

fn about(axis: DVec3, degrees: f64) -> Rotation {
    Rotation::from_axis_angle(axis, degrees.to_radians()).expect("an axis")
}

/// The rotation the exercise is about, read from its given data.
fn euler_target(e: &Exercise) -> (EulerSequence, Rotation) {
    let GivenValue::Convention(sequence) = given(e, "convention") else {
        panic!("no convention")
    };
    (sequence, rotation(e, "rotation"))
}

fn euler_of(r: &Rotation, sequence: EulerSequence) -> Vec<f64> {
    r.euler(sequence).angles_rad.map(f64::to_degrees).to_vec()
}

/// Answers that mean the expected one, as text a student types.
fn equivalents(e: &Exercise) -> Vec<String> {
    let x = expected(e);
    let mut forms = Vec::new();
    if !x.is_empty() {
        forms.push(list(&x));
        forms.push(format!(
            "[{}]",
            x.iter()
                .map(|v| format!("{v:.3}"))
                .collect::<Vec<_>>()
                .join(" ")
        ));
    }
    match e.form() {
        AnswerForm::Numbers(NumbersForm::Quat) => {
            forms.push(list(&x.iter().map(|v| -v).collect::<Vec<_>>()));
            forms.push(format!("quat:{}", list(&x)));
        }
        AnswerForm::Numbers(NumbersForm::AxisAngle) => {
            forms.push(list(&[-x[0], -x[1], -x[2], -x[3]]));
            forms.push(list(&[2.5 * x[0], 2.5 * x[1], 2.5 * x[2], x[3]]));
            forms.push(list(&[x[0], x[1], x[2], x[3] + 360.0]));
            forms.push(format!("axis:{}", list(&x)));
        }
        AnswerForm::Numbers(NumbersForm::Euler(sequence)) => {
            forms.push(list(&[x[0] + 360.0, x[1], x[2] - 360.0]));
            let middle = if sequence.is_proper() {
                -x[1]
            } else {
                180.0 - x[1]
            };
            forms.push(list(&[x[0] + 180.0, middle, x[2] + 180.0]));
            forms.push(format!("euler:{sequence}:{}", list(&x)));
        }
        AnswerForm::Numbers(NumbersForm::EulerPair(_)) => {
            forms.push(list(&[&x[3..], &x[..3]].concat()));
            forms.push(list(&[x[0] - 360.0, x[1], x[2], x[3], x[4] + 720.0, x[5]]));
        }
        AnswerForm::Numbers(NumbersForm::RotVec) => {
            let v = DVec3::from_slice(&x);
            let other_way = v - v.try_normalize().expect("a turn") * 2.0 * PI;
            forms.push(list(&other_way.to_array()));
            forms.push(format!("rotvec:{}", list(&x)));
        }
        AnswerForm::Numbers(NumbersForm::Matrix3) => forms.push(format!("matrix:{}", list(&x))),
        AnswerForm::Rotation => {
            let target = e.target().expect("a target");
            let q = target.quat();
            forms.push(format!("quat:{}", list(&quat_numbers(-q))));
            forms.push(format!("matrix:{}", list(&rows(&target.matrix()))));
            forms.push(format!(
                "euler:zxz:{}",
                list(&euler_of(
                    &target,
                    EulerSequence::parse("zxz").expect("zxz")
                ))
            ));
        }
        AnswerForm::Choice(choices) => {
            let Answer::Choice(right) = e.expected() else {
                panic!("a choice")
            };
            forms.push(choices[right].id.to_lowercase());
            forms.extend(choices[right].aliases.iter().map(|a| a.to_uppercase()));
        }
        _ => {}
    }
    forms
}

/// Each mistake's answer with its code, made from the given data.
fn mistakes(e: &Exercise) -> Vec<(&'static str, Answer)> {
    let x = expected(e);
    let mut m: Vec<(&'static str, Answer)> = Vec::new();
    let scalar_last = |q: &[f64]| numbers(&[q[1], q[2], q[3], q[0]]);
    match e.id() {
        ExerciseId::AffineMatrix | ExerciseId::AffinePoint => {
            let GivenValue::Stack(TransformSpec(factors)) = given(e, "stack") else {
                panic!("a stack")
            };
            let reversed = TransformSpec(factors.iter().rev().copied().collect())
                .matrix()
                .expect("valid");
            let forward = TransformSpec(factors).matrix().expect("valid");
            if e.id() == ExerciseId::AffineMatrix {
                m.push((
                    "order",
                    numbers(
                        &(0..4)
                            .flat_map(|r| reversed.row(r).to_array())
                            .collect::<Vec<_>>(),
                    ),
                ));
            } else {
                let (v, w) = e
                    .given()
                    .iter()
                    .find_map(|g| match (g.name, &g.value) {
                        ("p", GivenValue::Vector(v)) => Some((*v, 1.0)),
                        ("d", GivenValue::Vector(v)) => Some((*v, 0.0)),
                        _ => None,
                    })
                    .expect("p or d");
                let image = |mat: glam::DMat4, w: f64| {
                    (mat * DVec4::new(v.x, v.y, v.z, w)).truncate().to_array()
                };
                m.push(("order", numbers(&image(reversed, w))));
                m.push(("w", numbers(&image(forward, 1.0 - w))));
            }
        }
        ExerciseId::AffineOrder | ExerciseId::MatrixIsRotation | ExerciseId::InterpMethod => {
            let (AnswerForm::Choice(choices), Answer::Choice(right)) = (e.form(), e.expected())
            else {
                panic!("a choice")
            };
            let code = match e.id() {
                ExerciseId::AffineOrder => "order",
                ExerciseId::InterpMethod => "method",
                _ => "none",
            };
            m.extend(
                (0..choices.len())
                    .filter(|c| *c != right)
                    .map(|c| (code, Answer::Choice(c))),
            );
        }
        ExerciseId::MatrixOf => {
            let (axis, angle) = axis_and_angle(e, "rotation");
            let r = DMat3::from_cols_array(&x.clone().try_into().expect("9")).transpose();
            m.push(("inverse", numbers(&rows(&r.transpose()))));
            m.push((
                "half_angle",
                numbers(&rows(&about(axis, angle / 2.0).matrix())),
            ));
            m.push((
                "half_angle",
                numbers(&rows(&about(axis, angle * 2.0).matrix())),
            ));
            if (axis.length() - 1.0).abs() > 1e-9 {
                // I + sin ω K + (1 − cos ω) K², K the cross-product matrix of the axis as written.
                let k = DMat3::from_cols(
                    DVec3::new(0.0, axis.z, -axis.y),
                    DVec3::new(-axis.z, 0.0, axis.x),
                    DVec3::new(axis.y, -axis.x, 0.0),
                );
                let (s, c) = angle.to_radians().sin_cos();
                m.push((
                    "not_unit",
                    numbers(&rows(&(DMat3::IDENTITY + k * s + k * k * (1.0 - c)))),
                ));
            }
        }
        ExerciseId::MatrixInverse => {
            m.push(("inverse", numbers(&rows(&rotation(e, "rotation").matrix()))))
        }
        ExerciseId::EulerAngles => {
            let (sequence, r) = euler_target(e);
            m.push(("inverse", numbers(&euler_of(&r.inverse(), sequence))));
            m.push(("extrinsic", numbers(&euler_of(&r, other_frame(sequence)))));
            m.push(("angle_order", numbers(&[x[2], x[1], x[0]])));
            for used in EulerSequence::ALL {
                if ![sequence, other_frame(sequence), equivalent(sequence)].contains(&used) {
                    m.push(("convention", numbers(&euler_of(&r, used))));
                }
            }
            m.push((
                "radians",
                numbers(&x.iter().map(|a| a.to_radians()).collect::<Vec<_>>()),
            ));
        }
        ExerciseId::EulerLock => {
            let (sequence, r) = euler_target(e);
            let second = &x[3..];
            m.push((
                "inverse",
                numbers(&[euler_of(&r.inverse(), sequence).as_slice(), second].concat()),
            ));
            m.push((
                "extrinsic",
                numbers(&[euler_of(&r, other_frame(sequence)).as_slice(), second].concat()),
            ));
            let radians: Vec<f64> = x[..3].iter().map(|a| a.to_radians()).collect();
            m.push(("radians", numbers(&[radians.as_slice(), second].concat())));
            m.push(("none", numbers(&[&x[..3], &x[..3]].concat())));
        }
        ExerciseId::AxisAngleOf => {
            m.push(("inverse", numbers(&[x[0], x[1], x[2], -x[3]])));
            m.push(("radians", numbers(&[x[0], x[1], x[2], x[3].to_radians()])));
            m.push(("half_angle", numbers(&[x[0], x[1], x[2], x[3] / 2.0])));
        }
        ExerciseId::RodriguesPoint => {
            let (axis, angle) = axis_and_angle(e, "rotation");
            let p = vector(e, "p");
            m.push((
                "inverse",
                numbers(&(about(axis, -angle).matrix() * p).to_array()),
            ));
            m.push((
                "half_angle",
                numbers(&(about(axis, angle * 2.0).matrix() * p).to_array()),
            ));
            m.push((
                "half_angle",
                numbers(&(about(axis, angle / 2.0).matrix() * p).to_array()),
            ));
            if (axis.length() - 1.0).abs() > 1e-9 {
                let (s, c) = angle.to_radians().sin_cos();
                let raw = p * c + axis.cross(p) * s + axis * axis.dot(p) * (1.0 - c);
                m.push(("not_unit", numbers(&raw.to_array())));
            }
        }
        ExerciseId::RotvecOf => {
            let (axis, angle) = axis_and_angle(e, "rotation");
            m.push((
                "inverse",
                numbers(&x.iter().map(|v| -v).collect::<Vec<_>>()),
            ));
            m.push((
                "degrees",
                numbers(&x.iter().map(|v| v.to_degrees()).collect::<Vec<_>>()),
            ));
            m.push((
                "half_angle",
                numbers(&x.iter().map(|v| v * 2.0).collect::<Vec<_>>()),
            ));
            if (axis.length() - 1.0).abs() > 1e-9 {
                m.push(("not_unit", numbers(&(axis * angle.to_radians()).to_array())));
            }
        }
        ExerciseId::QuatOf => {
            let r = rotation(e, "rotation");
            let aa = r.axis_angle();
            m.push(("inverse", numbers(&[x[0], -x[1], -x[2], -x[3]])));
            m.push(("scalar_last", scalar_last(&x)));
            // cos ω and sin ω · n: the angle where its half belongs.
            let (s, c) = aa.angle_rad.sin_cos();
            m.push((
                "half_angle",
                numbers(&quat_numbers(DQuat::from_xyzw(
                    aa.axis.x * s,
                    aa.axis.y * s,
                    aa.axis.z * s,
                    c,
                ))),
            ));
            m.push((
                "not_unit",
                numbers(&x.iter().map(|v| v * 1.5).collect::<Vec<_>>()),
            ));
        }
        ExerciseId::QuatProduct => {
            let (q1, q2) = (rotation(e, "q1").quat(), rotation(e, "q2").quat());
            m.push(("inverse", numbers(&[x[0], -x[1], -x[2], -x[3]])));
            m.push(("scalar_last", scalar_last(&x)));
            m.push((
                "not_unit",
                numbers(&x.iter().map(|v| v * 2.0).collect::<Vec<_>>()),
            ));
            m.push(("order", numbers(&quat_numbers(q2 * q1))));
        }
        ExerciseId::QuatRotate => {
            let GivenValue::Rotation(gimbal_math::spec::RotationSpec::Quat(q)) =
                given(e, "rotation")
            else {
                panic!("a quaternion")
            };
            let v = vector(e, "v");
            let r = rotation(e, "rotation");
            m.push(("inverse", numbers(&(r.inverse().matrix() * v).to_array())));
            // Read as x, y, z, w: w is taken for x, and so on.
            let misread =
                Rotation::from_quat(DQuat::from_xyzw(q[0], q[1], q[2], q[3])).expect("unit");
            m.push(("scalar_last", numbers(&(misread.matrix() * v).to_array())));
            let aa = r.axis_angle();
            m.push((
                "half_angle",
                numbers(&(about(aa.axis, aa.angle_rad.to_degrees() / 2.0).matrix() * v).to_array()),
            ));
        }
        ExerciseId::InterpSlerp => {
            let (from, to) = (rotation(e, "from"), rotation(e, "to"));
            let GivenValue::Number(t) = given(e, "t") else {
                panic!("t")
            };
            m.push(("scalar_last", scalar_last(&x)));
            m.push((
                "not_unit",
                numbers(&x.iter().map(|v| v * 0.7).collect::<Vec<_>>()),
            ));
            m.push((
                "long_way",
                numbers(&quat_numbers(slerp(&from, &to, t, Arc::Long).quat())),
            ));
            let nlerp = interpolate(Method::Nlerp, &from.into(), &to.into(), t)
                .quat
                .expect("a quaternion");
            m.push(("method", numbers(&quat_numbers(nlerp))));
            let zyx = EulerSequence::parse("ZYX").expect("ZYX");
            let euler = interpolate(Method::EulerLerp(zyx), &from.into(), &to.into(), t)
                .quat
                .expect("a quaternion");
            m.push(("method", numbers(&quat_numbers(euler))));
        }
        ExerciseId::ViewMatrixOf => {
            let (eye, target, up) = (vector(e, "eye"), vector(e, "target"), vector(e, "up"));
            let f = (target - eye).try_normalize().expect("a view");
            let s = f.cross(up).try_normalize().expect("up across the view");
            let u = s.cross(f);
            // The camera's world matrix: columns s, u, −f and the eye.
            let mut world = Vec::new();
            for r in 0..3 {
                world.extend([s[r], u[r], -f[r], eye[r]]);
            }
            world.extend([0.0, 0.0, 0.0, 1.0]);
            m.push(("camera_matrix", numbers(&world)));
            // Looking down +z: rows s' = up × f, u' = f × s', f.
            let s2 = up.cross(f).try_normalize().expect("across");
            let u2 = f.cross(s2);
            let mut left = Vec::new();
            for row in [s2, u2, f] {
                left.extend([row.x, row.y, row.z, -row.dot(eye)]);
            }
            left.extend([0.0, 0.0, 0.0, 1.0]);
            m.push(("forward", numbers(&left)));
        }
        ExerciseId::ProjectPoint | ExerciseId::NdcDepth => {
            let number = |name| match given(e, name) {
                GivenValue::Number(x) => x,
                other => panic!("`{name}` is {other:?}"),
            };
            let GivenValue::Depth(depth) = given(e, "depth") else {
                panic!("a depth range")
            };
            let (n, f) = (number("near"), number("far"));
            let (p, t, a) = if e.id() == ExerciseId::ProjectPoint {
                let fovy = number("fovy");
                (
                    vector(e, "p"),
                    (fovy.to_radians() / 2.0).tan(),
                    number("aspect"),
                )
            } else {
                (DVec3::new(0.0, 0.0, number("z")), 1.0, 1.0)
            };
            // The z row of perspectiveRH: OpenGL's or [0, 1]'s.
            let z_row = |zero: bool| {
                if zero {
                    (f / (n - f), -f * n / (f - n))
                } else {
                    (-(f + n) / (f - n), -2.0 * f * n / (f - n))
                }
            };
            let zero = depth == gimbal_math::view::DepthRange::ZeroToOne;
            // Right-handed: w = −z; left-handed (looking down +z): z's sign
            // flipped before the same matrix.
            let clip = |zero: bool, looking_down_minus_z: bool| {
                let z = if looking_down_minus_z { p.z } else { -p.z };
                let (zz, wz) = z_row(zero);
                DVec4::new(p.x / (a * t), p.y / t, zz * z + wz, -z)
            };
            let answer = |c: DVec4, divide: bool| {
                let k = if divide { c.w } else { 1.0 };
                if e.id() == ExerciseId::ProjectPoint {
                    numbers(&[c.x, c.y, c.z, c.w, c.x / k, c.y / k, c.z / k])
                } else {
                    numbers(&[c.z / k])
                }
            };
            m.push(("no_divide", answer(clip(zero, true), false)));
            m.push(("depth_range", answer(clip(!zero, true), true)));
            m.push(("forward", answer(clip(zero, false), true)));
        }
        ExerciseId::MatchGhost => {
            let target = e.target().expect("a target").inverse();
            m.push((
                "inverse",
                Answer::Rotation(
                    format!("quat:{}", list(&quat_numbers(target.quat())))
                        .parse()
                        .expect("spec"),
                ),
            ));
        }
    }
    m
}

#[test]
fn every_right_answer_is_right_and_every_mistake_is_named() {
    for id in ExerciseId::ALL {
        let mut seen = BTreeSet::new();
        for seed in 0..SEEDS {
            let e = Exercise::new(id, seed);
            let right = e.check(&e.expected());
            assert!(
                right.correct && right.diagnosis.is_none(),
                "{id} {seed}: expected answer judged {right:?}"
            );
            assert!(
                e.check_text(&e.expected_text()).expect("reads").correct,
                "{id} {seed}: its own text"
            );
            for text in equivalents(&e) {
                let verdict = e
                    .check_text(&text)
                    .unwrap_or_else(|err| panic!("{id} {seed}: `{text}`: {err}"));
                assert!(verdict.correct, "{id} {seed}: `{text}` judged {verdict:?}");
            }
            for (code, answer) in mistakes(&e) {
                let verdict = e.check(&answer);
                let found = verdict.diagnosis.map(|d| d.code());
                assert!(
                    !verdict.correct && found == Some(code),
                    "{id} {seed}: `{}` is `{code}`, judged {found:?}",
                    answer_text(&answer, e.form())
                );
                if let Some(Diagnosis::Convention { used, asked }) = verdict.diagnosis {
                    let fits = Rotation::from_euler(
                        used,
                        answer.numbers()[..3]
                            .try_into()
                            .map(|a: [f64; 3]| a.map(f64::to_radians))
                            .expect("3"),
                    )
                    .expect("finite");
                    assert!(
                        fits.angle_to(&e.target().expect("a target")) < 1e-6,
                        "{id} {seed}: {used} does not fit"
                    );
                    assert_eq!(
                        Some(asked),
                        match e.form() {
                            AnswerForm::Numbers(NumbersForm::Euler(s)) => Some(s),
                            _ => None,
                        }
                    );
                }
                if id == ExerciseId::MatrixIsRotation {
                    assert!(
                        matches!(verdict.detail, Some(Detail::MatrixTests { .. })),
                        "{id} {seed}"
                    );
                }
                if id == ExerciseId::EulerLock && code == "none" {
                    assert_eq!(verdict.detail, Some(Detail::SameTriple), "{id} {seed}");
                }
                if code != "none" {
                    seen.insert(code);
                }
            }
        }
        let listed: BTreeSet<&str> = id.diagnoses().iter().copied().collect();
        assert_eq!(seen, listed, "{id}: the diagnoses it gives");
    }
}

#[test]
fn an_answer_of_no_known_mistake_says_how_far_off_it_is() {
    let tilt =
        Rotation::from_axis_angle(DVec3::new(0.3, -0.5, 0.8), 12_f64.to_radians()).expect("valid");
    for seed in 0..50 {
        let e = Exercise::new(ExerciseId::QuatOf, seed);
        let off = tilt.after(&e.target().expect("a target"));
        let verdict = e.check(&numbers(&quat_numbers(off.quat())));
        assert_eq!(verdict.diagnosis, Some(Diagnosis::None), "seed {seed}");
        let degrees = verdict.off.expect("an angle").value();
        assert!((degrees - 12.0).abs() < 1e-9, "seed {seed}: {degrees}");
        assert!(verdict.to_string().contains("12.0° off"), "{verdict}");
    }
}

#[test]
fn given_data_read_back_through_the_text_format() {
    for id in ExerciseId::ALL {
        for seed in 0..100 {
            for g in Exercise::new(id, seed).given() {
                let text = g.value.to_string();
                match &g.value {
                    GivenValue::Rotation(spec) => {
                        let back: gimbal_math::spec::RotationSpec = text.parse().expect("parses");
                        let (a, warnings) = back.rotation().expect("a rotation");
                        assert!(warnings.is_empty(), "{id} {seed} {}: {warnings:?}", g.name);
                        assert!(a.angle_to(&spec.rotation().expect("valid").0) < 1e-12);
                    }
                    GivenValue::Stack(stack) => {
                        assert_eq!(&text.parse::<TransformSpec>().expect("parses"), stack)
                    }
                    _ => assert!(!text.is_empty()),
                }
            }
        }
    }
}

#[test]
fn a_seed_draws_the_same_exercise_every_time_and_seeds_differ() {
    for id in ExerciseId::ALL {
        let text = |seed| {
            let e = Exercise::new(id, seed);
            format!("{:?} {}", e.given(), e.expected_text())
        };
        assert_eq!(text(5), text(5), "{id}");
        let distinct: BTreeSet<String> = (0..20).map(text).collect();
        assert!(
            distinct.len() >= 10,
            "{id}: only {} of 20 seeds differ",
            distinct.len()
        );
    }
}

/// The committed draws: what each id's first seeds give. A change here
/// changes what shared links and graded class lists mean, so it fails
/// until the file is written anew (`UPDATE_SNAPSHOTS=1`); scipy's answers
/// (`exercise_scipy.json`) and the browser's wasm draws are checked
/// against the same file.
fn seed_listing() -> serde_json::Value {
    let mut all = Vec::new();
    for id in ExerciseId::ALL {
        for seed in 0..20 {
            let e = Exercise::new(id, seed);
            let given: serde_json::Map<String, serde_json::Value> = e
                .given()
                .into_iter()
                .map(|g| (g.name.to_owned(), g.value.to_string().into()))
                .collect();
            all.push(serde_json::json!({
                "id": id.name(),
                "seed": seed,
                "given": given,
                "answer": e.expected_text(),
            }));
        }
    }
    serde_json::Value::Array(all)
}

#[test]
fn seeds_keep_their_meaning() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/conformance/exercise_seeds.json");
    let now = serde_json::to_string_pretty(&seed_listing()).expect("JSON") + "\n";
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &now).expect("written");
    }
    let committed = std::fs::read_to_string(&path)
        .expect("the committed draws (UPDATE_SNAPSHOTS=1 writes them)");
    assert!(
        committed == now,
        "the draws changed: links to exercises would change meaning"
    );
}

/// scipy's answers to the committed draws (`conformance/generate_exercise_scipy.py`).
#[test]
fn expected_answers_agree_with_scipy() {
    let scipy: serde_json::Value =
        serde_json::from_str(include_str!("conformance/exercise_scipy.json")).expect("JSON");
    let cases = scipy.as_array().expect("an array");
    assert!(cases.len() > 200, "{} cases", cases.len());
    for case in cases {
        let id = ExerciseId::parse(case["id"].as_str().expect("id")).expect("an id");
        let seed = u32::try_from(case["seed"].as_u64().expect("seed")).expect("u32");
        let e = Exercise::new(id, seed);
        let ours = expected(&e);
        let theirs: Vec<f64> = case["answer"]
            .as_array()
            .expect("numbers")
            .iter()
            .map(|v| v.as_f64().expect("a number"))
            .collect();
        let close = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
        };
        let agrees = match case["compare"].as_str().expect("how") {
            "numbers" => close(&ours, &theirs),
            "quat" => {
                close(&ours, &theirs)
                    || close(&ours, &theirs.iter().map(|v| -v).collect::<Vec<_>>())
            }
            // Euler angles, axis–angle and rotation vectors: the same rotation.
            "rotation" => {
                let target = e.target().expect("a target");
                let (sequence, _) =
                    if matches!(e.form(), AnswerForm::Numbers(NumbersForm::Euler(_))) {
                        euler_target(&e)
                    } else {
                        (EulerSequence::ALL[0], target)
                    };
                let theirs_rotation = match e.form() {
                    AnswerForm::Numbers(NumbersForm::Euler(_)) => Rotation::from_euler(
                        sequence,
                        [theirs[0], theirs[1], theirs[2]].map(f64::to_radians),
                    )
                    .expect("finite"),
                    _ => Rotation::from_rotvec(DVec3::from_slice(&theirs)).expect("finite"),
                };
                theirs_rotation.angle_to(&target) < 1e-9 && e.check(&e.expected()).correct
            }
            other => panic!("{other}"),
        };
        assert!(agrees, "{id} {seed}: ours {ours:?}, scipy's {theirs:?}");
    }
}
