//! The object students rotate: a block letter "F", chosen because no
//! rotation or reflection of it looks like another, so its orientation reads
//! at a glance.

use crate::mesh::Mesh;

/// The front face's colour (the side facing −y at identity): amber.
pub const FRONT_COLOR: [f32; 4] = [0.96, 0.72, 0.18, 1.0];
/// The back face's colour (+y at identity): violet.
pub const BACK_COLOR: [f32; 4] = [0.52, 0.38, 0.82, 1.0];
/// The colour of the edges' faces (top, bottom, sides): cream.
pub const SIDE_COLOR: [f32; 4] = [0.86, 0.84, 0.78, 1.0];

/// Half the size of the F's bounding box, which is centred on the origin:
/// 0.8 wide (x), 0.2 thick (y), 1.2 tall (z).
pub const HALF_EXTENTS: [f64; 3] = [0.4, 0.1, 0.6];

/// The "F" in local space: upright along +z, arms towards +x, 0.2 thick in y,
/// reading correctly from −y. Its bounding box is centred on the origin so
/// that it turns about its middle.
#[must_use]
pub fn letter_f() -> Mesh {
    let face_color = |normal: [f32; 3]| match normal[1] {
        n if n < -0.5 => FRONT_COLOR,
        n if n > 0.5 => BACK_COLOR,
        _ => SIDE_COLOR,
    };
    // (x0, z0, x1, z1) of the stem and the two arms, before centring.
    let parts: [[f32; 4]; 3] = [
        [0.0, 0.0, 0.26, 1.2],
        [0.26, 0.94, 0.8, 1.2],
        [0.26, 0.48, 0.62, 0.72],
    ];
    let (cx, cz, half_thickness) = (0.4, 0.6, 0.1);
    let mut mesh = Mesh::default();
    for [x0, z0, x1, z1] in parts {
        mesh.add_box(
            [x0 - cx, -half_thickness, z0 - cz],
            [x1 - cx, half_thickness, z1 - cz],
            face_color,
        );
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letter_is_centred_and_upright() {
        let mesh = letter_f();
        let (mut min, mut max) = ([f32::MAX; 3], [f32::MIN; 3]);
        for v in &mesh.vertices {
            for k in 0..3 {
                min[k] = min[k].min(v.position_local[k]);
                max[k] = max[k].max(v.position_local[k]);
            }
        }
        for k in 0..3 {
            assert!((min[k] + max[k]).abs() < 1e-6, "axis {k} is not centred");
        }
        assert!(max[2] - min[2] > max[0] - min[0], "taller than wide");
        for k in 0..3 {
            assert!(
                (f64::from(max[k]) - HALF_EXTENTS[k]).abs() < 1e-6,
                "axis {k}'s extent"
            );
        }
    }

    #[test]
    fn front_and_back_differ() {
        let mesh = letter_f();
        let color_facing = |y: f32| {
            mesh.vertices
                .iter()
                .find(|v| v.normal_local == [0.0, y, 0.0])
                .map(|v| v.color)
        };
        assert_eq!(color_facing(-1.0), Some(FRONT_COLOR));
        assert_eq!(color_facing(1.0), Some(BACK_COLOR));
    }
}
