//! On top of everything: a lesson presented in class ([`present`]) and streamed [`live`] to a
//! viewer, a [`quiz`] on its questions, and the [`terminal`] they are shown in.

pub mod live;
pub mod present;
pub mod quiz;
pub mod server;
pub mod terminal;
