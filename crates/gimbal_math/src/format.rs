//! Numbers as the UI shows them: fixed decimals, aligned, never `-0.000`.

use glam::{DMat3, DMat4};

/// `value` with exactly `decimals` digits after the point, rounded to
/// nearest; a value that rounds to zero is written without a minus sign.
///
/// ```
/// # use gimbal_math::format::fixed;
/// assert_eq!(fixed(0.70710678, 3), "0.707");
/// assert_eq!(fixed(-0.0001, 3), "0.000");
/// assert_eq!(fixed(-1.5, 1), "-1.5");
/// ```
#[must_use]
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.strip_prefix('-') {
        Some(unsigned) if unsigned.bytes().all(|b| b == b'0' || b == b'.') => unsigned.to_owned(),
        _ => text,
    }
}

/// The rows of `m` as arrays, top to bottom: `rows3(m)[r][c]` is row r,
/// column c, as a slide writes it (glam stores columns).
///
/// ```
/// # use gimbal_math::format::rows3;
/// let m = glam::DMat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
/// assert_eq!(rows3(&m)[0], [1.0, 4.0, 7.0]);
/// ```
#[must_use]
pub fn rows3(m: &DMat3) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| m.row(r).to_array())
}

/// The rows of `m`, each entry as [`fixed`] and right-aligned to the widest
/// entry, so that the decimal points line up in a monospace font.
///
/// ```
/// # use gimbal_math::format::matrix_rows;
/// let rows = matrix_rows(&glam::DMat4::IDENTITY, 2);
/// assert_eq!(rows[0], ["1.00", "0.00", "0.00", "0.00"]);
/// ```
#[must_use]
pub fn matrix_rows(m: &DMat4, decimals: usize) -> [[String; 4]; 4] {
    let cells: [[String; 4]; 4] =
        std::array::from_fn(|r| std::array::from_fn(|c| fixed(m.row(r)[c], decimals)));
    let width = cells.iter().flatten().map(String::len).max().unwrap_or(0);
    cells.map(|row| row.map(|cell| format!("{cell:>width$}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zero_and_tiny_negatives_lose_their_sign() {
        assert_eq!(fixed(-0.0, 3), "0.000");
        assert_eq!(fixed(-4e-17, 3), "0.000");
        assert_eq!(fixed(-0.0005, 3), "-0.001");
        assert_eq!(fixed(-0.0004, 0), "0");
    }

    #[test]
    fn rows_align_on_the_widest_entry() {
        let m = DMat4::from_cols_array(&[
            -12.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ]);
        let rows = matrix_rows(&m, 3);
        assert_eq!(rows[0][0], "-12.500");
        assert_eq!(rows[1][1], "  1.000");
        assert!(rows.iter().flatten().all(|c| c.len() == 7));
    }
}
