//! Gimbal's renderer: wgpu pipelines for the 3D viewport, its meshes and
//! gizmos, and headless rendering for tests and figures.
//!
//! # Spaces
//! - **local**: an object's own frame, the one its mesh is modelled in.
//! - **world**: the scene's frame, right-handed, z up, ground at `z = 0`.
//! - **view**: the camera at the origin looking down −z, y up.
//! - **clip**: what the vertex shader outputs; depth 0..1 as in WebGPU.
//!
//! Transforms are named `b_from_a` and map points in space `a` to space `b`,
//! so `clip_from_world * world_from_local * p_local` reads right to left.
//! Everything is `f64` until it is written to a GPU buffer, where it becomes
//! `f32` ([`vertex::MeshInstance::new`] is that one place for objects).
//!
//! # Frame flow
//! A [`Scene`] (plain data) becomes a [`scene::DrawList`] of instances; a
//! [`SceneRenderer`] draws it into a [`SceneTarget`] (multisampled, with
//! depth); the app shows the resolved texture with a [`BlitPipeline`], tests
//! read it back with [`headless::HeadlessGpu`].
//!
//! # Files
//! - `camera.rs`: the orbit camera; `mesh.rs`, `figure.rs`: the meshes (the
//!   block letter F).
//! - `gizmo.rs`: arrows; `tube.rs`: rings and arcs as chains of cylinders, and
//!   trails (a point's path as a tube).
//! - `scene.rs`: the scene as plain data, ghosts among it: drawn translucent
//!   after the opaque pass, in one instanced draw from a buffer of their own
//!   that is uploaded only when they change; translucent planes such as
//!   mirrors.
//! - `renderer.rs`: the renderer, which returns `FrameStats` (draw calls,
//!   ghosts, bytes uploaded); `target.rs`: the offscreen multisampled target
//!   with depth each view owns; `blit.rs`: the copy into egui; `headless.rs`:
//!   rendering for tests, on a device limited to WebGL2's limits.

pub mod blit;
pub mod camera;
pub mod figure;
pub mod gizmo;
pub mod grid;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
pub mod mesh;
pub mod readback;
pub mod renderer;
pub mod scene;
pub mod shaders;
pub mod target;
pub mod tube;
pub mod vertex;

pub use blit::BlitPipeline;
pub use camera::OrbitCamera;
pub use renderer::{FrameStats, SceneRenderer};
pub use scene::{Ghost, Scene, SceneArrow, ScenePlane, ScenePoint, SceneStyle, Trail};
pub use target::SceneTarget;
pub use tube::{Arc, Ring};
