//! Cosines and sines of the exercises' angles from square roots alone.
//!
//! `f64::sin` is the platform's libm natively and a Rust port of musl's in
//! wasm; the two may differ in the last bit. The exercises' angles are
//! multiples of 7.5° (half of the 15° steps the given data use), whose
//! cosines are nested square roots, and IEEE 754 rounds `+ − × ÷ √` the
//! same everywhere: so the given data are the same bits in every build.

use std::f64::consts::SQRT_2;

/// `cos` of `0°, 7.5°, …, 90°`.
fn first_quadrant(step: usize) -> f64 {
    let (s2, s3, s6) = (SQRT_2, 3.0_f64.sqrt(), 6.0_f64.sqrt());
    let c15 = (s6 + s2) / 4.0;
    let c45 = s2 / 2.0;
    let c75 = (s6 - s2) / 4.0;
    // cos(x/2) = √((1 + cos x)/2): the odd steps from the even ones.
    let half = |c: f64| ((1.0 + c) / 2.0).sqrt();
    match step {
        0 => 1.0,
        1 => half(c15),
        2 => c15,
        3 => half(c45),
        4 => s3 / 2.0,
        5 => half(c75),
        6 => c45,
        7 => half(-c75),
        8 => 0.5,
        9 => half(-c45),
        10 => c75,
        11 => half(-c15),
        _ => 0.0,
    }
}

/// `(cos, sin)` of `degrees`: from square roots when it is a multiple of
/// 7.5° (so every build gives the same bits), else libm's.
///
/// ```
/// # use gimbal_math::exercise::cos_sin_deg;
/// assert_eq!(cos_sin_deg(90.0), (0.0, 1.0));
/// assert_eq!(cos_sin_deg(-180.0), (-1.0, 0.0));
/// let (c, s) = cos_sin_deg(22.5);
/// assert!((c - 22.5_f64.to_radians().cos()).abs() < 1e-16);
/// assert!((s - 22.5_f64.to_radians().sin()).abs() < 1e-16);
/// ```
#[must_use]
pub fn cos_sin_deg(degrees: f64) -> (f64, f64) {
    let steps = degrees / 7.5;
    if steps.fract() != 0.0 || steps.abs() > 1e9 {
        let (s, c) = degrees.to_radians().sin_cos();
        return (c, s);
    }
    // 48 steps make a full turn; the cast is exact for |steps| ≤ 1e9.
    #[allow(clippy::cast_possible_truncation)]
    let step = (steps as i64).rem_euclid(48) as usize;
    let (quadrant, within) = (step / 12, step % 12);
    let (c, s) = (first_quadrant(within), first_quadrant(12 - within));
    match quadrant {
        0 => (c, s),
        1 => (-s, c),
        2 => (-c, -s),
        _ => (s, -c),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_agrees_with_libm() {
        for step in -96..=96 {
            let degrees = f64::from(step) * 7.5;
            let (c, s) = cos_sin_deg(degrees);
            let (ls, lc) = degrees.to_radians().sin_cos();
            // libm's own error grows with the angle: π is not exact in f64.
            let allowed = 3e-16 * (1.0 + degrees.abs() / 90.0);
            assert!(
                (c - lc).abs() < allowed && (s - ls).abs() < allowed,
                "{degrees}"
            );
        }
        assert_eq!(cos_sin_deg(10.0).0, 10.0_f64.to_radians().cos());
    }
}
