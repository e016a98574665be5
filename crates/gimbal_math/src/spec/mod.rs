//! Gimbal's text format for rotations and transforms: one grammar for the
//! command line, the UI's paste box and shared URLs.
//!
//! Rotations (angles in degrees, except `rotvec`'s radians):
//! - `quat:w,x,y,z` scalar first, normalised if not unit;
//! - `matrix:r11,r12,r13,r21,r22,r23,r31,r32,r33` row by row;
//! - `axis:nx,ny,nz,deg`;
//! - `rotvec:x,y,z` (radians: the axis scaled by the angle);
//! - `euler:SEQ:a,b,c`, angles in the order of SEQ's letters, SEQ as scipy
//!   writes it (`ZXZ` intrinsic, `zxz` extrinsic).
//!
//! Transforms: factors joined by `*`, in written order (`A * B` applies B
//! first): `translate:x,y,z`, `scale:x,y,z`, `shearx:dy,dz`, `sheary:dx,dz`,
//! `shearz:dx,dy`, `rotx:deg`, `roty:deg`, `rotz:deg`, or any rotation.
//!
//! ```
//! use gimbal_math::spec::{RotationSpec, TransformSpec};
//! let spec: RotationSpec = "euler:ZXZ:10,20,30".parse().unwrap();
//! assert_eq!(spec.to_string(), "euler:ZXZ:10,20,30");
//! let m = "translate:1,0,0 * rotz:90".parse::<TransformSpec>().unwrap().matrix().unwrap();
//! assert!((m.transform_point3(glam::DVec3::X) - glam::DVec3::new(1.0, 1.0, 0.0)).length() < 1e-15);
//! ```

mod error;
pub(crate) mod numbers;
mod rotation_spec;
mod transform_spec;

pub use error::{RotationProblem, SpecError, SpecWarning};
pub use rotation_spec::RotationSpec;
pub use transform_spec::{TransformFactor, TransformSpec};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::euler::EulerSequenceError;
    use glam::DVec3;

    fn err(text: &str) -> String {
        text.parse::<RotationSpec>().expect_err(text).to_string()
    }

    #[test]
    fn every_kind_round_trips_through_text() {
        for text in [
            "quat:1,0,0,0",
            "quat:0.5,-0.5,0.5,-0.5",
            "matrix:0,-1,0,1,0,0,0,0,1",
            "axis:0,0,1,90",
            "rotvec:0.1,-0.2,3",
            "euler:zxz:10,20.5,-30",
            "euler:XYZ:1e-7,179.9999,0",
        ] {
            let spec: RotationSpec = text.parse().expect(text);
            let again: RotationSpec = spec.to_string().parse().expect("its own output");
            assert_eq!(again, spec, "{text} → {spec}");
        }
        let awkward = RotationSpec::Quat([0.1 + 0.2, 1e-300, -0.0, 12345.678901234567]);
        assert_eq!(awkward.to_string().parse::<RotationSpec>(), Ok(awkward));
    }

    #[test]
    fn errors_name_what_is_wrong() {
        assert!(err("").contains("empty"));
        assert!(err("quat 1,0,0,0").contains("no `:`"));
        assert!(err("quaternion:1,0,0,0").contains("unknown rotation kind `quaternion`"));
        assert!(err("quat:1,0,0").contains("needs 4 numbers"));
        assert!(err("quat:1,0,x,0").contains("number 3 of 4, `x`"));
        assert!(err("quat:1,,0,0").contains("number 2 of 4 is missing"));
        assert!(err("quat:1,NaN,0,0").contains("only finite numbers"));
        assert!(err("quat:1,0,inf,0").contains("only finite numbers"));
        assert!(err("euler:ZXZ").contains("euler:SEQ:a,b,c"));
        assert!(err("euler:ZQZ:1,2,3").contains("`Q` is not an axis"));
        assert!(err("euler:ZxZ:1,2,3").contains("mixes upper and lower case"));
        assert!(err("matrix:1,2,3").contains("needs 9 numbers"));
    }

    #[test]
    fn errors_are_typed() {
        assert_eq!(
            "quat:1,0,x,0".parse::<RotationSpec>(),
            Err(SpecError::NotANumber {
                kind: "quat".into(),
                position: 3,
                of: 4,
                text: "x".into()
            })
        );
        assert_eq!(
            "euler:ZQZ:1,2,3".parse::<RotationSpec>(),
            Err(SpecError::Sequence(EulerSequenceError::Letter('Q')))
        );
        assert!(matches!(
            "rotx:1 * scale:1".parse::<TransformSpec>(),
            Err(SpecError::InFactor {
                position: 2,
                of: 2,
                ..
            })
        ));
    }

    #[test]
    fn domain_errors_come_from_the_conversion() {
        let zero: RotationSpec = "quat:0,0,0,0".parse().expect("parses");
        assert!(
            zero.rotation()
                .expect_err("zero")
                .to_string()
                .contains("zero quaternion")
        );
        let mirror: RotationSpec = "matrix:1,0,0,0,1,0,0,0,-1".parse().expect("parses");
        assert!(
            mirror
                .rotation()
                .expect_err("mirror")
                .to_string()
                .contains("reflection")
        );
        let axis: RotationSpec = "axis:0,0,0,30".parse().expect("parses");
        assert!(
            axis.rotation()
                .expect_err("zero axis")
                .to_string()
                .contains("zero vector")
        );
        let (_, warnings) = "quat:2,0,0,0"
            .parse::<RotationSpec>()
            .expect("parses")
            .rotation()
            .expect("normalises");
        assert!(warnings[0].to_string().contains("normalised"));
    }

    #[test]
    fn transforms_compose_in_written_order_and_name_the_bad_factor() {
        let spec: TransformSpec = "rotz:90 * translate:1,0,0".parse().expect("parses");
        let p = spec.matrix().expect("valid").transform_point3(DVec3::ZERO);
        assert!(
            (p - DVec3::Y).length() < 1e-15,
            "translate first, then rotate: {p}"
        );
        assert_eq!(spec.to_string().parse::<TransformSpec>(), Ok(spec));
        let e = "scale:1,2,3 * shearz:1"
            .parse::<TransformSpec>()
            .expect_err("bad");
        assert!(
            e.to_string().contains("factor 2 of 2") && e.to_string().contains("needs 2 numbers"),
            "{e}"
        );
        assert!(
            "rotx:10 * "
                .parse::<TransformSpec>()
                .expect_err("bad")
                .to_string()
                .contains("empty")
        );
        assert!(
            "spin:10"
                .parse::<TransformSpec>()
                .expect_err("bad")
                .to_string()
                .contains("unknown transform")
        );
    }
}
