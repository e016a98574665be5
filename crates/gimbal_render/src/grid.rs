//! The ground grid: lines in the world's `z = 0` plane.

use crate::vertex::LineVertex;

/// Lines every `spacing` out to `±half_extent` in x and y; every
/// `major_every`-th line (counting from the origin) gets `major_color`.
#[must_use]
pub fn ground_grid(
    half_extent: f32,
    spacing: f32,
    major_every: u32,
    minor_color: [f32; 4],
    major_color: [f32; 4],
) -> Vec<LineVertex> {
    let count = (half_extent / spacing).floor() as i32;
    let mut lines = Vec::with_capacity((2 * count as usize + 1) * 4);
    for i in -count..=count {
        let offset = i as f32 * spacing;
        let color = if i.unsigned_abs() % major_every.max(1) == 0 {
            major_color
        } else {
            minor_color
        };
        for (a, b) in [
            ([offset, -half_extent], [offset, half_extent]),
            ([-half_extent, offset], [half_extent, offset]),
        ] {
            lines.push(LineVertex {
                position_world: [a[0], a[1], 0.0],
                color,
            });
            lines.push(LineVertex {
                position_world: [b[0], b[1], 0.0],
                color,
            });
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_symmetric_and_flat() {
        let lines = ground_grid(2.0, 0.5, 2, [0.0; 4], [1.0; 4]);
        assert_eq!(lines.len(), 9 * 2 * 2);
        assert!(lines.iter().all(|v| v.position_world[2] == 0.0));
        let majors = lines.iter().filter(|v| v.color == [1.0; 4]).count();
        assert_eq!(majors, 5 * 2 * 2, "lines at -2, -1, 0, 1, 2 are major");
    }
}
