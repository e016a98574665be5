//! The vertex and instance formats the pipelines read, and their layouts.

use bytemuck::{Pod, Zeroable};
use glam::{DMat3, DMat4};

/// A mesh vertex in its object's local space.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// Position, local space.
    pub position_local: [f32; 3],
    /// Outward unit normal, local space.
    pub normal_local: [f32; 3],
    /// Linear RGBA in 0..1, multiplied by the instance tint.
    pub color: [f32; 4],
}

impl MeshVertex {
    /// The layout `mesh.wgsl` reads at locations 0–2.
    pub const LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Self>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4],
    };
}

/// One placement of a mesh: `mesh.wgsl`'s per-instance input.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshInstance {
    /// Columns of `world_from_local`.
    pub world_from_local: [[f32; 4]; 4],
    /// Columns of the inverse transpose of `world_from_local`'s linear part.
    pub normal_world_from_local: [[f32; 3]; 3],
    /// Multiplies the vertex colour.
    pub tint: [f32; 4],
}

impl MeshInstance {
    /// The layout `mesh.wgsl` reads at locations 3–10.
    pub const LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Self>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &wgpu::vertex_attr_array![
            3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4,
            7 => Float32x3, 8 => Float32x3, 9 => Float32x3,
            10 => Float32x4,
        ],
    };

    /// An instance placed by `world_from_local` (f64, rounded to f32 here, the
    /// one place it is), tinted by `tint`.
    #[must_use]
    pub fn new(world_from_local: DMat4, tint: [f32; 4]) -> Self {
        Self {
            world_from_local: world_from_local.as_mat4().to_cols_array_2d(),
            normal_world_from_local: normal_matrix(world_from_local).as_mat3().to_cols_array_2d(),
            tint,
        }
    }
}

/// The matrix that carries local normals to world normals: the inverse
/// transpose of the linear part, scaled by its determinant's sign only (the
/// fragment stage normalises, so the magnitude is irrelevant). Equals the
/// cofactor matrix, which exists even when the linear part is singular: a
/// flattened object keeps the normals of the faces that survive.
#[must_use]
pub fn normal_matrix(world_from_local: DMat4) -> DMat3 {
    let m = DMat3::from_mat4(world_from_local);
    // cofactor(M) = det(M) · M⁻ᵀ, written with cross products of the columns.
    DMat3::from_cols(
        m.y_axis.cross(m.z_axis),
        m.z_axis.cross(m.x_axis),
        m.x_axis.cross(m.y_axis),
    )
}

/// A world-space line vertex: `line.wgsl`'s input.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LineVertex {
    /// Position, world space.
    pub position_world: [f32; 3],
    /// Linear RGBA in 0..1.
    pub color: [f32; 4],
}

impl LineVertex {
    /// The layout `line.wgsl` reads at locations 0–1.
    pub const LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Self>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4],
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn normal_matrix_is_the_cofactor_matrix() {
        let m = DMat4::from_scale_rotation_translation(
            DVec3::new(2.0, 0.5, 3.0),
            glam::DQuat::from_euler(glam::EulerRot::XYZ, 0.3, -0.4, 1.2),
            DVec3::new(1.0, 2.0, 3.0),
        );
        let linear = DMat3::from_mat4(m);
        let expected = linear.inverse().transpose() * linear.determinant();
        assert!(normal_matrix(m).abs_diff_eq(expected, 1e-12));
    }

    #[test]
    fn normals_stay_perpendicular_under_shear() {
        let shear = DMat4::from_cols_array(&[
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.7, -0.2, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ]);
        // The plane x = 0 (normal x) contains y and z; after the shear it
        // contains the images of y and z, and the transformed normal must be
        // perpendicular to both.
        let n = normal_matrix(shear) * DVec3::X;
        assert!(n.dot(shear.transform_vector3(DVec3::Y)).abs() < 1e-15);
        assert!(n.dot(shear.transform_vector3(DVec3::Z)).abs() < 1e-15);
    }
}
