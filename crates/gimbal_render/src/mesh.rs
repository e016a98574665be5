//! Indexed triangle meshes and the primitives the gizmos are built from.

use crate::vertex::MeshVertex;
use std::f32::consts::TAU;

/// An indexed triangle list, counter-clockwise when seen from outside.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// The vertices.
    pub vertices: Vec<MeshVertex>,
    /// Three indices per triangle.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Adds a convex planar polygon, its corners counter-clockwise as seen
    /// from the side `normal` points to, as a flat-shaded triangle fan.
    pub fn add_polygon(&mut self, corners: &[[f32; 3]], normal: [f32; 3], color: [f32; 4]) {
        let base = self.next_index();
        self.vertices
            .extend(corners.iter().map(|&position_local| MeshVertex {
                position_local,
                normal_local: normal,
                color,
            }));
        for i in 1..corners.len().saturating_sub(1) as u32 {
            self.indices.extend([base, base + i, base + i + 1]);
        }
    }

    /// Adds the axis-aligned box `min..max`, each face coloured by
    /// `face_color(outward normal)`.
    pub fn add_box(
        &mut self,
        min: [f32; 3],
        max: [f32; 3],
        face_color: impl Fn([f32; 3]) -> [f32; 4],
    ) {
        let [x0, y0, z0] = min;
        let [x1, y1, z1] = max;
        // Each face: its outward normal and corners counter-clockwise from outside.
        let faces: [([f32; 3], [[f32; 3]; 4]); 6] = [
            (
                [1.0, 0.0, 0.0],
                [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]],
            ),
            (
                [-1.0, 0.0, 0.0],
                [[x0, y1, z0], [x0, y0, z0], [x0, y0, z1], [x0, y1, z1]],
            ),
            (
                [0.0, 1.0, 0.0],
                [[x1, y1, z0], [x0, y1, z0], [x0, y1, z1], [x1, y1, z1]],
            ),
            (
                [0.0, -1.0, 0.0],
                [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]],
            ),
            (
                [0.0, 0.0, 1.0],
                [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]],
            ),
            (
                [0.0, 0.0, -1.0],
                [[x0, y1, z0], [x1, y1, z0], [x1, y0, z0], [x0, y0, z0]],
            ),
        ];
        for (normal, corners) in faces {
            self.add_polygon(&corners, normal, face_color(normal));
        }
    }

    /// A unit cylinder along local +z: radius 1, from z = 0 to z = 1, capped,
    /// with `segments` sides (at least 3).
    #[must_use]
    pub fn cylinder(segments: u32, color: [f32; 4]) -> Self {
        Self::frustum(segments, 1.0, 1.0, color)
    }

    /// A unit cone along local +z: base radius 1 at z = 0, apex at z = 1.
    #[must_use]
    pub fn cone(segments: u32, color: [f32; 4]) -> Self {
        Self::frustum(segments, 1.0, 0.0, color)
    }

    /// The square `[−1, 1]² × {0}`, facing +z: two triangles.
    #[must_use]
    pub fn square(color: [f32; 4]) -> Self {
        let mut mesh = Self::default();
        mesh.add_polygon(
            &[
                [-1.0, -1.0, 0.0],
                [1.0, -1.0, 0.0],
                [1.0, 1.0, 0.0],
                [-1.0, 1.0, 0.0],
            ],
            [0.0, 0.0, 1.0],
            color,
        );
        mesh
    }

    /// A unit sphere about the origin, smooth-shaded: `rings` bands of
    /// latitude (at least 2) and `segments` of longitude (at least 3).
    #[must_use]
    pub fn sphere(rings: u32, segments: u32, color: [f32; 4]) -> Self {
        let (rings, segments) = (rings.max(2), segments.max(3));
        let mut mesh = Self::default();
        for r in 0..=rings {
            let (sin_polar, cos_polar) = (r as f32 / rings as f32 * std::f32::consts::PI).sin_cos();
            for i in 0..=segments {
                let (s, c) = (i as f32 / segments as f32 * TAU).sin_cos();
                let p = [sin_polar * c, sin_polar * s, cos_polar];
                mesh.vertices.push(MeshVertex {
                    position_local: p,
                    normal_local: p,
                    color,
                });
            }
        }
        let stride = segments + 1;
        for r in 0..rings {
            for i in 0..segments {
                let a = r * stride + i;
                let b = a + stride;
                // The bands at the poles have one empty triangle each.
                if r > 0 {
                    mesh.indices.extend([a, b, a + 1]);
                }
                if r + 1 < rings {
                    mesh.indices.extend([a + 1, b, b + 1]);
                }
            }
        }
        mesh
    }

    /// A capped conical frustum along +z from radius `r0` at z = 0 to `r1` at
    /// z = 1, smooth-shaded on its side.
    fn frustum(segments: u32, r0: f32, r1: f32, color: [f32; 4]) -> Self {
        let segments = segments.max(3);
        let mut mesh = Self::default();
        let ring = |r: f32, z: f32| -> Vec<[f32; 3]> {
            (0..segments)
                .map(|i| {
                    let (s, c) = (i as f32 / segments as f32 * TAU).sin_cos();
                    [r * c, r * s, z]
                })
                .collect()
        };
        // Side: the normal of a frustum tilts by the slope (r0 − r1) per unit z.
        let slope = r0 - r1;
        let base = mesh.next_index();
        for i in 0..=segments {
            let (s, c) = (i as f32 / segments as f32 * TAU).sin_cos();
            let len = (1.0 + slope * slope).sqrt();
            let normal = [c / len, s / len, slope / len];
            for (r, z) in [(r0, 0.0), (r1, 1.0)] {
                mesh.vertices.push(MeshVertex {
                    position_local: [r * c, r * s, z],
                    normal_local: normal,
                    color,
                });
            }
        }
        for i in 0..segments {
            let (a, b) = (base + 2 * i, base + 2 * i + 2);
            mesh.indices.extend([a, b, a + 1]);
            // A cone's top ring is one point: its second triangle would be empty.
            if r1 > 0.0 {
                mesh.indices.extend([a + 1, b, b + 1]);
            }
        }
        // Caps (the apex of a cone has none).
        let mut bottom = ring(r0, 0.0);
        bottom.reverse();
        mesh.add_polygon(&bottom, [0.0, 0.0, -1.0], color);
        if r1 > 0.0 {
            mesh.add_polygon(&ring(r1, 1.0), [0.0, 0.0, 1.0], color);
        }
        mesh
    }

    fn next_index(&self) -> u32 {
        u32::try_from(self.vertices.len()).expect("meshes stay far below 2³² vertices")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// Every triangle's winding agrees with its vertices' normals, so the
    /// front faces point outwards.
    fn assert_outward(mesh: &Mesh) {
        for tri in mesh.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| mesh.vertices[tri[k] as usize]);
            let [pa, pb, pc] = [a, b, c].map(|v| Vec3::from(v.position_local));
            let face = (pb - pa).cross(pc - pa);
            let n = Vec3::from(a.normal_local);
            assert!(face.dot(n) > 0.0, "triangle {tri:?} faces inwards");
        }
    }

    #[test]
    fn primitives_face_outwards_and_index_in_range() {
        let mut cuboid = Mesh::default();
        cuboid.add_box([-1.0, -2.0, -3.0], [1.0, 2.0, 3.0], |_| [1.0; 4]);
        for mesh in [
            Mesh::cylinder(12, [1.0; 4]),
            Mesh::cone(12, [1.0; 4]),
            Mesh::sphere(8, 12, [1.0; 4]),
            cuboid,
        ] {
            assert_outward(&mesh);
            assert!(
                mesh.indices
                    .iter()
                    .all(|&i| (i as usize) < mesh.vertices.len())
            );
            assert_eq!(mesh.indices.len() % 3, 0);
        }
    }
}
