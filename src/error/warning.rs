//! What will look wrong in a lesson's picture, though every value is right: `check`'s warnings.
//! Each kind's words are here, as errors' are in [`super::ErrorKind::describe`]; what finds them
//! is [`crate::output::warnings`].

use super::{Description, Earlier};
use crate::source::Span;

/// One thing that will look wrong, at the statement that draws it.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// The statement.
    pub span: Span,
    /// What.
    pub kind: WarningKind,
}

/// What will look wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum WarningKind {
    /// Two frames drawn at one place, turned differently: their axes tangle.
    SamePlace {
        /// This frame.
        frame: String,
        /// The other.
        other: String,
        /// Where the other is defined.
        other_span: Span,
        /// The first step at which they differ.
        step: usize,
    },
    /// A vector drawn along another arrow from the same point: one covers the other.
    AlongArrow {
        /// This vector.
        vector: String,
        /// The arrow it lies along: `world X`, `body's y`, `vector w`.
        arrow: String,
        /// Where that arrow is defined, if in the lesson.
        arrow_span: Option<Span>,
        /// The first step at which it does.
        step: usize,
    },
    /// Two labels drawn too close to read, at the recording's camera.
    /// An arrow in the colour a plotted frame has on its name and its plot lines: one colour,
    /// two meanings.
    SharedColor {
        /// The arrow.
        vector: String,
        /// The frame.
        frame: String,
        /// Where the frame is defined.
        frame_span: Span,
        /// Their colour.
        color: &'static str,
    },
    LabelsTooClose {
        /// This label.
        label: String,
        /// The other.
        other: String,
        /// Where the other is defined, if in the lesson.
        other_span: Option<Span>,
        /// How far apart their middles are, in pixels of the default view.
        pixels: f64,
        /// The first step at which they are.
        step: usize,
        /// Whether the camera is the one placed to show the whole lesson, not a `view`'s.
        automatic: bool,
    },
    /// A label drawn over an arrow that is not its own: the arrow's shaft runs under its words.
    LabelOnArrow {
        /// The label.
        label: String,
        /// The arrow: "world X", "`body`'s y", "vector `v`".
        arrow: String,
        /// Where the arrow is defined, if in the lesson.
        arrow_span: Option<Span>,
        /// The first step at which it is.
        step: usize,
    },
    /// A frame at the world origin: its axes and labels lie on the world's.
    AtOrigin {
        /// The frame.
        frame: String,
    },
    /// An arrow drawn red, green or blue that is not along x, y or z: those colours mean the
    /// axes, in every lesson.
    AxisColor {
        /// The vector.
        vector: String,
        /// Its colour's name.
        color: &'static str,
        /// The axis its colour means: `x`, `y` or `z`.
        axis: &'static str,
    },
    /// A frame's x, y or z mapped into the world (`map`), drawn in another colour than every x,
    /// y or z has.
    MappedAxisColor {
        /// The vector.
        vector: String,
        /// Its colour's name.
        color: &'static str,
        /// The axis it maps.
        axis: &'static str,
        /// The colour that axis has.
        axis_color: &'static str,
    },
    /// A step after which the scene looks as it did before it: nothing moved, appeared or changed.
    NothingChanges {
        /// The step.
        step: usize,
    },
    /// Narration that writes a value in single braces, `{ x }`, which is shown as it is: a
    /// placeholder is written `{{ x }}`.
    SingleBraces {
        /// The step.
        step: usize,
        /// What stands between the braces, braces included.
        written: String,
    },
}

const SILENCE: &str = "if it is meant, end the statement with `overlapping`";

impl WarningKind {
    /// The message, the label under the caret, the hint and a second place to point at.
    #[must_use]
    pub fn describe(&self) -> Description {
        let text =
            |message: String, label: &str| Description { message, label: label.into(), ..Description::default() };
        match self {
            Self::SamePlace { frame, other, other_span, step } => Description {
                help: Some(format!("place one elsewhere with `at (x, y, z)`; {SILENCE}")),
                earlier: Some(Earlier { span: *other_span, label: "the other frame" }),
                ..text(
                    format!("frames `{frame}` and `{other}` are drawn at one place, turned differently (step {step})"),
                    "drawn on top of another frame",
                )
            },
            Self::AlongArrow { vector, arrow, arrow_span, step } => Description {
                help: Some(format!("draw it from another point with `at (x, y, z)`; {SILENCE}")),
                earlier: arrow_span.map(|span| Earlier { span, label: "the other arrow" }),
                ..text(
                    format!("vector `{vector}` lies along {arrow} (step {step}): one covers the other"),
                    "drawn along another arrow",
                )
            },
            Self::LabelsTooClose { label, other, other_span, pixels, step, automatic } => Description {
                help: Some(format!("move one of them with `at (x, y, z)`, or choose a `view`; {SILENCE}")),
                notes: if *automatic {
                    vec!["with no `view`, the camera is placed to show every step's frames and vectors: a frame a later step adds moves it, and so what this warning measures; a `view` keeps it where it is".into()]
                } else {
                    Vec::new()
                },
                earlier: other_span.map(|span| Earlier { span, label: "the other label's statement" }),
                ..text(
                    format!(
                        "labels `{label}` and `{other}` overlap at the recording's camera (step {step}): their middles are {pixels:.0} pixels apart, less than their words need"
                    ),
                    "its label is drawn over another",
                )
            },
            Self::LabelOnArrow { label, arrow, arrow_span, step } => Description {
                help: Some(format!("move the label's statement, or the arrow's, with `at (x, y, z)`; {SILENCE}")),
                earlier: arrow_span.map(|span| Earlier { span, label: "the arrow's statement" }),
                ..text(
                    format!("label `{label}` is drawn over {arrow} at the recording's camera (step {step}): the arrow runs under its words"),
                    "its label is drawn over an arrow",
                )
            },
            Self::SharedColor { vector, frame, frame_span, color } => Description {
                help: Some("give the vector another colour with `color COLOR`: one colour, one meaning (lessons/README.md lists what each means)".into()),
                earlier: Some(Earlier { span: *frame_span, label: "the frame with this colour" }),
                ..text(
                    format!("vector `{vector}` is drawn {color}, the colour of frame `{frame}`'s name and plot lines: one colour, two meanings"),
                    "a plotted frame's colour",
                )
            },
            Self::AxisColor { vector, color, axis } => Description {
                help: Some(format!(
                    "red, green and blue mean x, y and z in every lesson; choose another colour (lessons/README.md lists what each means), or draw `{axis}` itself"
                )),
                ..text(
                    format!("vector `{vector}` is drawn {color}, the colour of every {axis} axis, but it does not point along {axis}"),
                    "drawn in an axis's colour",
                )
            },
            Self::MappedAxisColor { vector, color, axis, axis_color } => Description {
                help: Some(format!("leave out `color {color}`: a mapped {axis} is drawn {axis_color}, as every {axis} axis is")),
                ..text(
                    format!("vector `{vector}` maps a frame's {axis} into the world, but is drawn {color}: every {axis} axis is {axis_color}"),
                    "an axis drawn in another colour",
                )
            },
            Self::NothingChanges { step } => Description {
                help: Some(
                    "draw what the step computes (a `vector`, a `label`, a frame placed or turned), or say it in the step before"
                        .into(),
                ),
                ..text(
                    format!("step {step} changes nothing on screen: the scene looks as it did at the end of step {}", step - 1),
                    "the scene stays as it was",
                )
            },
            Self::SingleBraces { step, written } => Description {
                help: Some(format!(
                    "a value is shown with two braces on each side, {{{{ {} }}}}; single braces are shown as they are",
                    written.trim_start_matches('{').trim_end_matches('}').trim()
                )),
                ..text(
                    format!("step {step}'s narration shows `{written}` as it is written, not its value"),
                    "its narration has a value in single braces",
                )
            },
            Self::AtOrigin { frame } => Description {
                help: Some(format!("place it away from the world axes with `at (x, y, z)`; {SILENCE}")),
                ..text(
                    format!("frame `{frame}` is drawn at the world origin, its axes and their labels on the world's"),
                    "at the world origin",
                )
            },
        }
    }
}
