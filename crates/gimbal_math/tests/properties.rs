//! Property tests: every conversion round-trips and every composition
//! matches matrix multiplication, for arbitrary rotations.

use gimbal_math::euler::EulerSequence;
use gimbal_math::interpolate::{Arc, slerp};
use gimbal_math::rotation::Rotation;
use gimbal_math::spec::{RotationSpec, TransformSpec};
use glam::{DQuat, DVec3};
use proptest::prelude::*;

fn rotation() -> impl Strategy<Value = Rotation> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not too close to zero", |(w, x, y, z)| {
            w * w + x * x + y * y + z * z > 1e-6
        })
        .prop_map(|(w, x, y, z)| {
            Rotation::from_quat(DQuat::from_xyzw(x, y, z, w)).expect("non-zero")
        })
}

fn same(a: &Rotation, b: &Rotation) -> bool {
    a.quat().dot(b.quat()).abs() > 1.0 - 1e-12
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn matrix_round_trips(r in rotation()) {
        let (back, report) = Rotation::from_matrix(r.matrix()).expect("orthonormal");
        prop_assert!(report.is_orthonormal());
        prop_assert!(same(&back, &r));
    }

    #[test]
    fn axis_angle_and_rotvec_round_trip(r in rotation()) {
        let aa = r.axis_angle();
        prop_assert!((0.0..=std::f64::consts::PI).contains(&aa.angle_rad));
        prop_assert!(same(&Rotation::from_axis_angle(aa.axis, aa.angle_rad).expect("valid"), &r));
        prop_assert!(same(&Rotation::from_rotvec(r.rotvec()).expect("finite"), &r));
    }

    #[test]
    fn euler_angles_round_trip_in_every_convention(r in rotation()) {
        for seq in EulerSequence::ALL {
            let angles = r.euler(seq);
            let back = Rotation::from_euler(seq, angles.angles_rad).expect("finite");
            prop_assert!(same(&back, &r), "{} {:?}", seq, angles);
        }
    }

    #[test]
    fn composition_is_matrix_multiplication(a in rotation(), b in rotation(), v in prop::array::uniform3(-10.0..10.0f64)) {
        let v = DVec3::from_array(v);
        prop_assert!(a.after(&b).matrix().abs_diff_eq(a.matrix() * b.matrix(), 1e-14));
        prop_assert!((a.after(&b).quat() * v - a.matrix() * (b.matrix() * v)).length() < 1e-12);
        prop_assert!(a.after(&a.inverse()).axis_angle().angle_rad < 1e-7);
    }

    #[test]
    fn slerp_stays_unit_and_hits_its_ends(a in rotation(), b in rotation(), t in 0.0..=1.0f64) {
        let r = slerp(&a, &b, t, Arc::Short);
        prop_assert!((r.quat().length() - 1.0).abs() < 1e-14);
        prop_assert!(same(&slerp(&a, &b, 0.0, Arc::Short), &a));
        prop_assert!(same(&slerp(&a, &b, 1.0, Arc::Short), &b));
        let total = a.angle_to(&b);
        prop_assert!((a.angle_to(&r) - t * total).abs() < 1e-9, "constant speed");
    }

    #[test]
    fn text_format_round_trips(q in prop::array::uniform4(-1e6..1e6f64), deg in -720.0..720.0f64) {
        let spec = RotationSpec::Quat(q);
        prop_assert_eq!(spec.to_string().parse::<RotationSpec>(), Ok(spec));
        let t: TransformSpec = format!("rotz:{deg} * translate:{},{},{} * scale:1,2,{}", q[0], q[1], q[2], q[3]).parse().expect("valid");
        prop_assert_eq!(t.to_string().parse::<TransformSpec>(), Ok(t));
    }

    #[test]
    fn parsing_never_panics(text in ".{0,40}") {
        let _ = text.parse::<RotationSpec>().map(|s| s.rotation());
        let _ = text.parse::<TransformSpec>().map(|s| s.matrix());
    }
}
