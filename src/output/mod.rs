//! The outputs: everything that reads an evaluated [`crate::model::Lesson`] and writes it for
//! someone: a Rerun [`recording`], the [`values`] as text and JSON, [`snapshot`]s of them, each
//! step's [`narration`], and the [`timing`] a class plays it at.

pub mod atomic;
pub mod camera;
pub mod narration;
pub mod recording;
pub mod site;
pub mod snapshot;
pub mod style;
pub mod timing;
pub mod values;
pub mod warnings;
