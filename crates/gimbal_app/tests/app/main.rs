//! The app's integration tests, one module per concern, in one test
//! binary: each module was a binary of its own, and each linked every
//! crate; one binary links once, and its tests share the machine's cores.
//! `common` is their shared set-up.

#![cfg(not(target_arch = "wasm32"))]

mod common;

mod access;
mod affine;
mod class;
mod class_mosquitto;
mod class_screens;
mod cli;
mod code;
mod embed;
mod exercises;
mod frame;
mod german;
mod glyphs;
mod interp;
mod layout;
mod lessons;
mod limits;
mod link;
mod mirror_names;
mod posters;
mod quat;
mod render;
mod rodrigues;
mod save;
mod sheet;
mod sheet_mode;
mod view;
