//! Viewing and perspective, the lecture after this one: the camera as a
//! rigid transform ([`Camera`]: eye, target and up give its frame, and the
//! view matrix is that frame's inverse), the projections ([`Projection`],
//! perspective and orthographic, in OpenGL's depth range [−1, 1] or the
//! [0, 1] of WebGPU, Vulkan, Direct3D and Metal), and one point's way
//! through the spaces ([`trace`]: world → eye → clip → NDC → window).
//!
//! Each matrix is glm's, derived from the definitions: `lookAtRH`,
//! `perspectiveRH_NO`/`_ZO`, `orthoRH_NO`/`_ZO`, `projectNO`/`_ZO`; the
//! workspace's tests compute the same with Debian's glm and agree to
//! 10⁻¹² relative.

mod camera;
mod projection;
mod trace;

pub use camera::{Camera, CameraError};
pub use projection::{DepthRange, Projection, ProjectionError, Symbols};
pub use trace::{ClipPlane, Trace, frustum_corners, trace};
