//! The text format: rotations, transforms, the affine stack, typed numbers.

use crate::text;
use gimbal_app::lessons::affine::stack::{MAX_FACTORS, parse_stack};
use gimbal_math::spec::{RotationSpec, TransformSpec};

/// `text` read as a `T`, if it is one; asserts that what it writes reads
/// back as the same `T`.
fn read_back<T>(text: &str) -> Option<T>
where
    T: std::str::FromStr + std::fmt::Display + std::fmt::Debug + PartialEq,
    T::Err: std::fmt::Debug + PartialEq,
{
    let spec: T = text.parse().ok()?;
    let written = spec.to_string();
    assert_eq!(
        written.parse::<T>().as_ref(),
        Ok(&spec),
        "{text:?} was read as {spec:?}, written as {written:?}"
    );
    Some(spec)
}

/// A rotation spec that parses names a unit rotation of finite numbers, or
/// says why it names none; and it reads back from its own text as it was.
pub fn rotation(data: &[u8]) {
    let text = text(data);
    let Some(spec) = read_back::<RotationSpec>(&text) else {
        return;
    };
    if let Ok((rotation, _warnings)) = spec.rotation() {
        let q = rotation.quat();
        assert!(
            q.is_finite() && (q.length() - 1.0).abs() < 1e-9,
            "{text:?} gave the quaternion {q:?}"
        );
        assert!(rotation.matrix().is_finite(), "{text:?}: {rotation:?}");
    }
}

/// A library's printing, read from every library and automatically (in
/// both frames): what reads gives a spec that Gimbal's text format reads
/// back as written, and, if it names a rotation, a finite unit one.
pub fn printing(data: &[u8]) {
    use gimbal_math::code::read::{From, read};
    use gimbal_math::code::{CodeFrame, Library};
    let text = text(data);
    let froms = std::iter::once(From::Automatic).chain(Library::ALL.map(From::Library));
    for from in froms {
        for frame in [CodeFrame::ZUp, CodeFrame::YUp] {
            let Ok((spec, note)) = read(&text, from, frame) else {
                continue;
            };
            assert!(!note.to_string().is_empty());
            let written = spec.to_string();
            assert_eq!(
                written.parse::<RotationSpec>().as_ref(),
                Ok(&spec),
                "{text:?} from {from:?}: {written}"
            );
            if let Ok((rotation, _)) = spec.rotation() {
                let q = rotation.quat();
                assert!(
                    q.is_finite() && (q.length() - 1.0).abs() < 1e-9,
                    "{text:?} from {from:?}: {q:?}"
                );
            }
        }
    }
}

/// A transform spec that parses reads back from its own text as it was, and
/// a matrix it gives is finite.
pub fn transform(data: &[u8]) {
    let text = text(data);
    let Some(spec) = read_back::<TransformSpec>(&text) else {
        return;
    };
    if let Ok(m) = spec.matrix() {
        assert!(m.is_finite(), "{text:?} gave the matrix {m:?}");
    }
}

/// The affine lesson's stack: what it accepts has at most its limit of
/// factors, each a finite transform.
pub fn stack(data: &[u8]) {
    let text = text(data);
    if let Ok(entries) = parse_stack(&text) {
        assert!(
            entries.len() <= MAX_FACTORS,
            "{text:?}: {} factors",
            entries.len()
        );
        for entry in entries {
            let m = TransformSpec(vec![entry.factor]).matrix();
            assert!(
                m.as_ref().is_ok_and(|m| m.is_finite()),
                "{text:?}: {entry:?} gave {m:?}"
            );
        }
    }
}

/// A typed number is a finite number, or none.
pub fn number(data: &[u8]) {
    let text = text(data);
    if let Some(x) = gimbal_app::words::numbers::parse(&text) {
        assert!(x.is_finite(), "{text:?} read as {x}");
    }
}
