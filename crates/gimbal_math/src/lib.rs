//! The mathematics of Gimbal: 3D affine transforms and rotations in `f64`.
//!
//! Every number Gimbal shows comes from this crate. It is built on glam's
//! `f64` types ([`DVec3`], [`DMat3`], [`DMat4`], [`DQuat`]) and has no GPU or
//! UI code.
//!
//! # Conventions
//! Stated once, followed everywhere:
//! - **Column vectors.** A matrix acts on the vector to its right, so
//!   `a * b * p` applies `b` first. A rotation matrix's columns are the images
//!   of the basis vectors.
//! - **Column-major storage**, as glam stores matrices: `m.col(0)` is the
//!   first column. Text output is written row by row, as on a slide.
//! - **Radians inside, degrees outside.** Functions here take radians; the UI
//!   and the text format speak degrees and convert at the edge.
//! - **Right-handed, z up.** The world's ground plane is `z = 0`; a positive
//!   angle turns counter-clockwise when its axis points at the viewer.
//! - **Names say the spaces**: `world_from_local * p_local` is `p_world`.
//!
//! # Contents
//! - [`affine`]: the lecture's 4×4 transforms (translate, scale, the six
//!   shears, rotations about x/y/z), inverse, points and directions;
//!   [`decompose`] splits an affine matrix into `T · R · S · H`.
//! - [`rotation::Rotation`] and its conversions: quaternion, matrix
//!   ([`matrix_check`] says whether one is a rotation), axis–angle, rotation
//!   vector, and Euler angles in all 24 conventions ([`euler`]), whose
//!   symbolic matrices are in [`symbolic`] and angle-recovery formulas in
//!   [`euler_formulas`]; [`gimbal`] gives the nested rings of each convention.
//! - [`rodrigues`]: the Rodrigues formula step by step and its inverse.
//! - [`quaternion`]: the sandwich product, the double cover, two reflections.
//! - [`interpolate`]: matrix, Euler and quaternion lerps, nlerp, slerp, with
//!   the metrics that show why they fail or work.
//! - [`spec`]: the text format; [`format`]: numbers as the UI shows them;
//!   [`export`]: LaTeX; [`code`]: the rotation as code for glm, Eigen,
//!   three.js, gl-matrix, Unity, Blender, GLSL, WGSL, numpy, scipy, glam
//!   and nalgebra, the readers of their printings, and the compare of
//!   what was wanted with what the code gives.
//! - [`view`]: the camera as a rigid transform, the projections in both
//!   depth ranges, and a point traced through the spaces (glm's numbers).
//!
//! Everything is checked against scipy (`tests/scipy_conformance.rs`).
//!
//! ```
//! use gimbal_math::affine::{rotation_x, translation};
//! use glam::DVec3;
//!
//! // Rotate a quarter turn about x, then move up by 2: the translation is
//! // written first because it is applied last.
//! let world_from_local = translation(DVec3::new(0.0, 0.0, 2.0))
//!     * rotation_x(std::f64::consts::FRAC_PI_2);
//! let p = world_from_local.transform_point3(DVec3::Y);
//! assert!((p - DVec3::new(0.0, 0.0, 3.0)).length() < 1e-15);
//! ```
//!
//! # Exercises and tests
//! - `exercise/`: the exercises. `rng.rs` (SplitMix64) and `trig.rs` (cosines
//!   of multiples of 7.5° from square roots) make a seed draw the same bits
//!   natively and in wasm; `answer.rs` reads an answer from text, `check.rs`
//!   holds tolerances and verdicts, `diagnosis.rs` the mistakes' stable codes
//!   and English messages, `given.rs` the given data; `tasks/` has one file
//!   per lesson, each exercise behind the `Task` trait: its given data,
//!   expected answer, a `judge` that tries the mistakes in a fixed order, and
//!   the answers each mistake gives, which the generator keeps three
//!   tolerances apart.
//! - `interpolate/speed.rs`: each method's angular speed in closed form and
//!   the angle it turns in all.
//! - `tests/scipy_conformance.rs` checks the crate against scipy's committed
//!   vectors (`tests/conformance/`); `tests/exercises.rs` every exercise over
//!   1 000 seeds, with the mistakes made independently from the given data,
//!   the committed draws (`conformance/exercise_seeds.json`) and scipy's
//!   answers to them; `tests/properties.rs` uses proptest; `benches/` compares
//!   the crate with raw glam.

pub mod affine;
pub mod code;
pub mod decompose;
pub mod euler;
pub mod euler_formulas;
mod euler_recover;
pub mod exercise;
pub mod export;
pub mod format;
pub mod gimbal;
pub mod interpolate;
pub mod matrix_check;
pub mod quaternion;
pub mod rodrigues;
pub mod rotation;
pub mod spec;
pub mod symbolic;
pub mod view;

pub use euler_recover::{EulerAngles, GIMBAL_LOCK_THRESHOLD_RAD};

pub use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
