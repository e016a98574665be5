//! The affine lesson's transform stack: factors in written order (the
//! rightmost is applied first, as in `gimbal affine`), each of which can be
//! switched off, and the partial products step by step.

use gimbal_math::spec::{SpecError, TransformFactor, TransformSpec};
use glam::{DMat4, DVec3, DVec4};
use serde::{Deserialize, Serialize};

/// The most factors a stack holds: more is no lesson, and a link with more
/// is refused (it could not be shown or reordered by hand anyway).
pub const MAX_FACTORS: usize = 16;

/// One factor and whether it is applied.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// The factor, as the text format writes it.
    #[serde(with = "factor_text")]
    pub factor: TransformFactor,
    /// Off: the factor stays in the stack and counts as the identity.
    pub enabled: bool,
}

impl Entry {
    /// An enabled entry.
    #[must_use]
    pub fn on(factor: TransformFactor) -> Self {
        Self {
            factor,
            enabled: true,
        }
    }

    /// The factor's matrix, or the identity when it is off; a rotation spec
    /// that is no rotation (which the stack never keeps) also gives the
    /// identity.
    #[must_use]
    pub fn matrix(&self) -> DMat4 {
        if self.enabled {
            self.factor.matrix().unwrap_or(DMat4::IDENTITY)
        } else {
            DMat4::IDENTITY
        }
    }
}

/// One step of applying the stack: which factor, and the product so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The factor's position in written order (0 = leftmost).
    pub index: usize,
    /// Its matrix (the identity when it is off).
    pub factor: DMat4,
    /// The product of this factor and all applied before it: the factors
    /// from `index` to the right end, in written order.
    pub world_from_object: DMat4,
}

/// The steps in the order they are applied: the rightmost factor first.
/// Step k's product is `F_index ⋯ F_n`.
#[must_use]
pub fn steps(stack: &[Entry]) -> Vec<Step> {
    let mut product = DMat4::IDENTITY;
    stack
        .iter()
        .enumerate()
        .rev()
        .map(|(index, entry)| {
            let factor = entry.matrix();
            product = factor * product;
            Step {
                index,
                factor,
                world_from_object: product,
            }
        })
        .collect()
}

/// The product of the first `shown` steps (all of them when `shown` is
/// `None` or too large).
#[must_use]
pub fn product_up_to(stack: &[Entry], shown: Option<usize>) -> DMat4 {
    let steps = steps(stack);
    let count = shown.unwrap_or(steps.len()).min(steps.len());
    count
        .checked_sub(1)
        .map_or(DMat4::IDENTITY, |last| steps[last].world_from_object)
}

/// A point (w = 1) or a direction (w = 0) through a matrix, homogeneous.
#[must_use]
pub fn carry(m: &DMat4, v: DVec3, w: f64) -> DVec4 {
    *m * v.extend(w)
}

/// The stack as the text format writes it, all factors (switched off ones
/// too; [`off_list`] says which).
#[must_use]
pub fn stack_text(stack: &[Entry]) -> String {
    TransformSpec(stack.iter().map(|e| e.factor).collect()).to_string()
}

/// The 1-based positions of the factors that are off, `2,3`, or `None`.
#[must_use]
pub fn off_list(stack: &[Entry]) -> Option<String> {
    let off: Vec<String> = stack
        .iter()
        .enumerate()
        .filter(|(_, e)| !e.enabled)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    (!off.is_empty()).then(|| off.join(","))
}

/// Why a stack from a link or the paste box was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum StackError {
    /// The text format's own message.
    Spec(SpecError),
    /// More than [`MAX_FACTORS`].
    TooMany(usize),
}

impl std::fmt::Display for StackError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            // In the language in use: a link's issues are shown in the UI.
            Self::Spec(error) => f.write_str(&crate::words::math::spec_error(error)),
            Self::TooMany(count) => f.write_str(&crate::words::fill(
                crate::words::tr().affine_too_many,
                &[&count.to_string(), &MAX_FACTORS.to_string()],
            )),
        }
    }
}

/// Reads `translate:2,0,0 * rotz:90`: every factor must parse, and a
/// rotation factor must be a rotation (a matrix that is none is refused
/// here, where the matrix lesson would keep it).
///
/// # Errors
/// The first factor that is wrong, by position; too many factors.
pub fn parse_stack(text: &str) -> Result<Vec<Entry>, StackError> {
    // Counted before parsing: a 1000-factor link is refused at once.
    let count = text.split('*').count();
    if count > MAX_FACTORS {
        return Err(StackError::TooMany(count));
    }
    let spec: TransformSpec = text.parse().map_err(StackError::Spec)?;
    spec.matrix().map_err(StackError::Spec)?;
    Ok(spec.0.into_iter().map(Entry::on).collect())
}

/// Reads `2,3` (1-based positions, for [`off_list`]) against a stack of
/// `len` factors.
///
/// # Errors
/// A position that is no whole number from 1 to `len`.
pub fn parse_off(text: &str, len: usize) -> Result<Vec<usize>, String> {
    text.split(',')
        .map(|part| {
            part.trim()
                .parse::<usize>()
                .ok()
                .filter(|p| (1..=len).contains(p))
                .map(|p| p - 1)
                .ok_or_else(|| part.trim().to_owned())
        })
        .collect()
}

/// A factor is stored as its text (`rotz:90`).
mod factor_text {
    use gimbal_math::spec::TransformFactor;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(factor: &TransformFactor, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&factor.to_string())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<TransformFactor, D::Error> {
        let text = String::deserialize(d)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gimbal_math::affine;

    fn stack(text: &str) -> Vec<Entry> {
        parse_stack(text).expect("a valid stack")
    }

    #[test]
    fn steps_apply_the_rightmost_factor_first() {
        let s = stack("translate:2,0,0 * rotz:90");
        let steps = steps(&s);
        assert_eq!(steps.len(), 2);
        assert_eq!(steps[0].index, 1, "rotz first");
        let rz = affine::rotation_z(90f64.to_radians());
        let t = affine::translation(DVec3::new(2.0, 0.0, 0.0));
        assert!(steps[0].world_from_object.abs_diff_eq(rz, 1e-15));
        assert!(steps[1].world_from_object.abs_diff_eq(t * rz, 1e-15));
        let whole = TransformSpec::matrix(&"translate:2,0,0 * rotz:90".parse().expect("spec"))
            .expect("matrix");
        assert_eq!(steps[1].world_from_object, whole);
        assert_eq!(product_up_to(&s, Some(1)), steps[0].world_from_object);
        assert_eq!(product_up_to(&s, Some(0)), DMat4::IDENTITY);
        assert_eq!(product_up_to(&s, None), whole);
    }

    #[test]
    fn a_factor_switched_off_counts_as_the_identity() {
        let mut s = stack("translate:2,0,0 * scale:2,2,2");
        s[1].enabled = false;
        let t = affine::translation(DVec3::new(2.0, 0.0, 0.0));
        assert_eq!(product_up_to(&s, None), t);
        assert_eq!(off_list(&s).as_deref(), Some("2"));
        assert_eq!(parse_off("2", 2), Ok(vec![1]));
        assert_eq!(parse_off("3", 2), Err("3".into()));
        assert_eq!(parse_off("x", 2), Err("x".into()));
    }

    #[test]
    fn translation_moves_points_and_not_directions() {
        let t = affine::translation(DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(carry(&t, DVec3::X, 1.0), DVec4::new(2.0, 2.0, 3.0, 1.0));
        assert_eq!(carry(&t, DVec3::X, 0.0), DVec4::new(1.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn text_round_trips_and_bad_stacks_are_refused() {
        let s = stack("translate:2,0.5,0 * euler:ZYX:30,20,10 * shearz:0.5,0");
        assert_eq!(stack(&stack_text(&s)), s);
        assert!(matches!(parse_stack("spin:1"), Err(StackError::Spec(_))));
        assert!(matches!(parse_stack("rotz:1,2"), Err(StackError::Spec(_))));
        assert!(matches!(parse_stack("rotz:NaN"), Err(StackError::Spec(_))));
        assert!(matches!(
            parse_stack("matrix:2,0,0,0,2,0,0,0,2"),
            Err(StackError::Spec(_))
        ));
        let long = vec!["rotz:1"; 1000].join("*");
        assert_eq!(parse_stack(&long), Err(StackError::TooMany(1000)));
    }
}
