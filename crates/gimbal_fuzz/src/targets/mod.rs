//! The targets, one file per kind of door.

pub mod answers;
pub mod class;
pub mod link;
pub mod specs;
