//! gimbal_math against scipy's `Rotation`, an independent implementation, on
//! the committed vectors of `conformance/scipy_vectors.json` (made by
//! `conformance/generate_scipy_vectors.py`; scipy is not needed here).
//!
//! Cases: 40 random rotations and the corners where libraries go wrong
//! (identity, 1e-7°, 1e-3°, 90°, 179.9999° and 180° about five axes, gimbal
//! lock in all 24 conventions), each through every representation; Euler
//! angles to quaternions in all 24 conventions; slerp with random, identical,
//! antipodal, nearly parallel and nearly opposite endpoints.

use gimbal_math::euler::EulerSequence;
use gimbal_math::rotation::Rotation;
use glam::{DMat3, DQuat, DVec3};
use serde_json::Value;
use std::f64::consts::PI;

/// Agreement required of every value: a few ulps of the numbers involved.
const TOLERANCE: f64 = 1e-12;

fn vectors() -> Value {
    let text = include_str!("conformance/scipy_vectors.json");
    serde_json::from_str(text).expect("the committed vectors are valid JSON")
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

fn quat(value: &Value) -> DQuat {
    let [w, x, y, z] = numbers(value)[..] else {
        panic!("four components")
    };
    DQuat::from_xyzw(x, y, z, w)
}

fn vec3(value: &Value) -> DVec3 {
    DVec3::from_slice(&numbers(value))
}

fn matrix(value: &Value) -> DMat3 {
    let rows: Vec<DVec3> = value.as_array().expect("rows").iter().map(vec3).collect();
    DMat3::from_cols(rows[0], rows[1], rows[2]).transpose()
}

/// Same rotation: q and −q are.
fn assert_same_rotation(got: DQuat, expected: DQuat, context: &str) {
    let distance = (got - expected).length().min((got + expected).length());
    assert!(
        distance < TOLERANCE,
        "{context}: got {got}, scipy {expected} (distance {distance:e})"
    );
}

/// Angles equal, where ±π are the same angle.
fn assert_same_angle(got: f64, expected: f64, context: &str) {
    let difference = (got - expected).rem_euclid(2.0 * PI);
    let distance = difference.min(2.0 * PI - difference);
    assert!(distance < 1e-9, "{context}: got {got}, scipy {expected}");
}

#[test]
fn every_representation_matches_scipy() {
    let vectors = vectors();
    let cases = vectors["rotations"].as_array().expect("rotations");
    assert!(cases.len() > 100);
    for (index, case) in cases.iter().enumerate() {
        let q = quat(&case["quat"]);
        let r = Rotation::from_quat(q).expect("unit quaternion");
        let context = format!("rotation #{index}");
        assert!(
            r.matrix().abs_diff_eq(matrix(&case["matrix"]), TOLERANCE),
            "{context}: matrix"
        );
        let (from_matrix, _) = Rotation::from_matrix(matrix(&case["matrix"])).expect("orthonormal");
        assert_same_rotation(from_matrix.quat(), q, &format!("{context}: from matrix"));
        let rotvec = vec3(&case["rotvec"]);
        let angle = case["angle"].as_f64().expect("angle");
        assert!(
            (r.axis_angle().angle_rad - angle).abs() < 1e-12,
            "{context}: angle {}",
            r.axis_angle().angle_rad
        );
        if angle < PI - 1e-6 {
            // At exactly 180° the rotation vector's sign is arbitrary.
            assert!(
                (r.rotvec() - rotvec).length() < TOLERANCE,
                "{context}: rotvec {} vs {rotvec}",
                r.rotvec()
            );
        }
        if angle > 0.0 {
            let from_axis = Rotation::from_axis_angle(rotvec / angle, angle).expect("valid");
            assert_same_rotation(from_axis.quat(), q, &format!("{context}: from axis-angle"));
        }
        assert_same_rotation(
            Rotation::from_rotvec(rotvec).expect("finite").quat(),
            q,
            &format!("{context}: from rotvec"),
        );
        for (name, expected) in case["euler"].as_object().expect("euler") {
            let seq = EulerSequence::parse(name).expect("scipy's names");
            let got = r.euler(seq);
            let want = numbers(&expected["angles"]);
            let lock = expected["gimbal_lock"].as_bool().expect("bool");
            assert_eq!(got.gimbal_lock, lock, "{context} {name}: gimbal lock");
            for (k, (&got_k, &want_k)) in got.angles_rad.iter().zip(&want).enumerate() {
                let what = format!("{context} {name} angle {k} ({:?})", got.angles_rad);
                assert_same_angle(got_k, want_k, &what);
            }
        }
    }
}

#[test]
fn euler_angles_compose_as_scipy_does() {
    for case in vectors()["euler_to_quat"].as_array().expect("cases") {
        let seq = EulerSequence::parse(case["seq"].as_str().expect("name")).expect("valid");
        let angles = numbers(&case["angles"]);
        let got = Rotation::from_euler(seq, [angles[0], angles[1], angles[2]]).expect("finite");
        assert_same_rotation(
            got.quat(),
            quat(&case["quat"]),
            &format!("{seq} {angles:?}"),
        );
    }
}

#[test]
fn slerp_matches_scipy() {
    for case in vectors()["slerp"].as_array().expect("cases") {
        let from = Rotation::from_quat(quat(&case["from"])).expect("unit");
        let to = Rotation::from_quat(quat(&case["to"])).expect("unit");
        let t = case["t"].as_f64().expect("t");
        let got =
            gimbal_math::interpolate::slerp(&from, &to, t, gimbal_math::interpolate::Arc::Short);
        assert_same_rotation(got.quat(), quat(&case["result"]), &format!("slerp t = {t}"));
    }
}
