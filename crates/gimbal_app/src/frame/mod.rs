//! The lesson frame: the app around the lessons, which lays out the bars,
//! panels and viewports for the screen it is on, handles the keyboard, and
//! shows the representations panel beside every lesson. It knows lessons
//! only through [`crate::lessons::LESSONS`] and the `Lesson` trait.

pub mod app;
pub(crate) mod keys;
pub mod layout;
pub mod probe;
pub(crate) mod representations;
pub(crate) mod top_bar;
pub(crate) mod viewport;
pub(crate) mod viewport_callback;
