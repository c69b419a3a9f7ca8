//! How a lesson looks, in the viewer and to `check`'s warnings: the entity path of everything
//! drawn, the colours, the labels and the titles of the plots. The only place that decides them.

use crate::math::pose::Pose;
use crate::model::{Color, DriftSeries, FrameTrack, Plot, VectorTrack};

// Labels are drawn in their entity's colour on a box of the viewer's background: every colour
// here is of middle lightness and saturated, so that it reads on the light theme (the web
// viewer's, on a browser's first visit) and on the dark one (the native viewer's) alike.

/// How long the world's axes are drawn, and how far out along each its label is: beyond its tip,
/// away from the frames and vectors drawn along it.
pub const WORLD_AXIS_LENGTH: f64 = 1.5;
/// Where along a world axis its label is drawn.
pub const WORLD_LABEL_AT: f64 = 1.9;
/// How far along a frame's own axis its label (`x`, `y`, `z`) is drawn: just past the tip of the
/// unit arrow, where a vector's label (at its middle) is not.
pub const FRAME_LABEL_AT: f64 = 1.15;

/// How far past a vector's tip its name is drawn.
pub const VECTOR_LABEL_BEYOND: f64 = 0.18;

/// Where the name of the vector `v` drawn from `origin` is: just past its tip, off the arrow.
#[must_use]
pub fn vector_label_at(origin: glam::DVec3, v: glam::DVec3) -> glam::DVec3 {
    origin + v + v.normalize_or_zero() * VECTOR_LABEL_BEYOND
}

/// Where the labels `x`, `y`, `z` of a frame at `pose` in the world are.
#[must_use]
pub fn frame_label_points(pose: Pose) -> [glam::DVec3; 3] {
    crate::math::BODY_AXES.map(|axis| pose.carry(axis * FRAME_LABEL_AT))
}

/// Where a vector of value `value`, drawn from `origin` in the coordinates of a frame at
/// `holder` in the world (the identity for the world's own), starts and has its name, in the
/// world.
#[must_use]
pub fn vector_in_world(holder: Pose, origin: glam::DVec3, value: glam::DVec3) -> (glam::DVec3, glam::DVec3) {
    let base = holder.carry(origin);
    (base, vector_label_at(base, crate::math::local_to_world(holder.q, value)))
}

/// The world axes' colours and labels.
pub const WORLD_AXES: [([u8; 3], &str); 3] = [([205, 45, 40], "X"), ([35, 145, 55], "Y"), ([35, 95, 215], "Z")];
/// The colours of a frame's own axes and of the paths their tips trace.
pub const BODY_AXIS_COLORS: [[u8; 3]; 3] = [[230, 85, 75], [50, 165, 75], [65, 125, 235]];
/// The colour of the dot and label at a frame's origin.
pub const FRAME_NAME_COLOR: [u8; 3] = [105, 110, 130];
/// The colour of a frame moved by SLERP alone, in every lesson: in its plots and on its name.
pub const SLERP_COLOR: [u8; 3] = [255, 150, 0];
/// The same for NLERP.
pub const NLERP_COLOR: [u8; 3] = [0, 155, 175];
/// The same for LERP.
pub const LERP_COLOR: [u8; 3] = [190, 90, 230];
/// The same for an interpolation of Euler angles: a hue far from SLERP's orange, which it races.
pub const EULER_COLOR: [u8; 3] = [225, 100, 165];
/// The colours of the other plotted frames, in the order they are first plotted, and of a
/// drift's series: hues far from each other, from the interpolations' and from the axes' red,
/// green and blue, so that none of them means two things.
pub const PLOT_COLORS: [[u8; 3]; 6] =
    [[150, 95, 55], [195, 150, 0], [115, 120, 20], [85, 95, 165], [0, 120, 105], [110, 110, 110]];

/// How wide a frame's line is drawn in its plots: LERP's wider, so that where NLERP's lies on it,
/// as it does in a speed plot, both are seen, one as the other's rim.
#[must_use]
pub fn line_width(color: [u8; 3]) -> f32 {
    if color == LERP_COLOR { 5.0 } else { MIN_CURVE_WIDTH }
}

/// How wide a curve of measured, noisy data is drawn: thin, so that curves through the same
/// noise each show.
pub const NOISY_WIDTH: f32 = 1.25;

/// How thick the world's axes, a frame's own and a vector are drawn, in the viewer's points (half
/// the width), whatever the scene's size: a scene of many frames drew them as hairlines in
/// world units, a scene of one as bars. A frame's axes are the boldest, the world's the faintest,
/// a reference behind the lesson's own.
pub const WORLD_AXIS_RADIUS: f32 = 1.0;
pub const FRAME_AXIS_RADIUS: f32 = 2.5;
pub const VECTOR_RADIUS: f32 = 2.0;

/// How thick the paths that axis tips and vectors trace are drawn, in the viewer's points (half
/// the width): two pixels whatever the scene's size, thinner than an arrow and never a hairline.
pub const TRACE_RADIUS: f32 = 1.0;

/// How wide the `k`-th of `n` curves of one view is drawn: the first widest, each later one
/// narrower, so that curves that coincide (a renormalised run on the plain one, two components
/// that are equal) each show, the later as a line inside the earlier's rim.
#[must_use]
pub fn curve_width(k: usize, n: usize, color: [u8; 3]) -> f32 {
    #[expect(clippy::cast_precision_loss, reason = "at most a few curves")]
    let rim = 2.4 * n.saturating_sub(k + 1).min(3) as f32;
    line_width(color).max(MIN_CURVE_WIDTH + rim)
}

/// The narrowest a curve is drawn, in the viewer's points: a light colour two points wide read
/// as a hairline beside the others in screenshots at 1600×900.
const MIN_CURVE_WIDTH: f32 = 3.0;
/// The colours of a frame's plotted components w, x, y, z, when it is the only frame plotted:
/// x, y and z in the colours of the axes.
pub const COMPONENT_COLORS: [[u8; 3]; 4] = [[140, 140, 140], [220, 50, 47], [40, 170, 60], [38, 110, 230]];
/// The colour of a `label`'s words when none is given: of middle lightness, like the frames'
/// names, so that it reads on the web viewer's light theme and on the native viewer's dark one.
pub const LABEL_COLOR: [u8; 3] = [100, 110, 155];

/// A student's answer, drawn beside the lesson's: a magenta no axis, frame or vector has.
pub const ANSWER_COLOR: [u8; 3] = [205, 60, 185];

/// The colours of a frame's components w, x, y, z in the components plot: the axes' colours for
/// a frame plotted alone; otherwise the frame's own colour ([`frame_colors`]), from dark (w) to
/// light (z), so that each frame's four lines read as one family.
#[must_use]
pub fn component_colors(own: [u8; 3], alone: bool) -> [[u8; 3]; 4] {
    if alone {
        return COMPONENT_COLORS;
    }
    [0.55, 0.8, 1.0, 1.3].map(|shade: f64| {
        own.map(|c| {
            let c = f64::from(c);
            let shaded = if shade <= 1.0 { c * shade } else { c + (255.0 - c) * (shade - 1.0) / 0.6 };
            shaded.round().clamp(0.0, 255.0) as u8
        })
    })
}

/// The colour of the interpolation a frame's motions all are, if they are all one.
fn interpolation_color(track: &crate::model::Track<glam::DQuat>) -> Option<[u8; 3]> {
    use crate::model::{Segment, Turn};
    let mut colors = track.segments().iter().filter_map(|segment| match segment {
        Segment::Set { .. } => None,
        Segment::Motion { curve, .. } => Some(match curve {
            Turn::Slerp { .. } => Some(SLERP_COLOR),
            Turn::Nlerp { .. } => Some(NLERP_COLOR),
            Turn::Lerp { .. } => Some(LERP_COLOR),
            Turn::EulerAngles { .. } => Some(EULER_COLOR),
            Turn::About { .. } | Turn::By { .. } | Turn::Samples(_) | Turn::Integrated(_) => None,
        }),
    });
    let first = colors.next()??;
    colors.all(|c| c == Some(first)).then_some(first)
}

/// Each frame's own colour, if it is plotted (in a plot that follows it, or among several in the
/// components plot): the same in all its plots and on its name in the scene, so that a line is
/// told to belong to a frame at a glance. A frame moved by one interpolation alone has that
/// interpolation's colour, the same in every lesson; the others take [`PLOT_COLORS`] in turn, in
/// the order they are first plotted, as does a frame whose interpolation's colour another has.
#[must_use]
pub fn frame_colors(lesson: &crate::model::Lesson) -> Vec<Option<[u8; 3]>> {
    let mut plotted: Vec<usize> = Vec::new();
    let frame_of = |name: &str| lesson.frames.iter().position(|f| f.name == name);
    let followed =
        lesson.plots.iter().filter(|p| !matches!(p.plot, Plot::Drift { .. })).filter_map(|p| frame_of(p.plot.frame()?));
    let shared = lesson.component_plots.len() > 1;
    for index in followed.chain(lesson.component_plots.iter().copied().filter(|_| shared)) {
        if !plotted.contains(&index) {
            plotted.push(index);
        }
    }
    let mut colors = vec![None; lesson.frames.len()];
    let mut taken: Vec<[u8; 3]> = Vec::new();
    let mut others = PLOT_COLORS.iter().copied().cycle();
    for index in plotted {
        let own = interpolation_color(&lesson.frames[index].orientation).filter(|c| !taken.contains(c));
        let color = own.unwrap_or_else(|| others.next().expect("cycles"));
        taken.push(color);
        colors[index] = Some(color);
    }
    colors
}

/// The components of a quaternion, in the order they are plotted.
pub const COMPONENTS: [&str; 4] = ["w", "x", "y", "z"];

/// The colour a label's words are drawn in, for something drawn in `color`: the same hue, darkened
/// where it is light, so that the words read on the viewer's pale label boxes (over the scene,
/// and over the lines they may sit on) as well as on its dark ones.
#[must_use]
pub fn label_color(color: [u8; 3]) -> [u8; 3] {
    // Relative luminance, with the display's gamma taken as 2.
    let luminance = |[r, g, b]: [f64; 3]| 0.2126 * r * r + 0.7152 * g * g + 0.0722 * b * b;
    let rgb = color.map(|c| f64::from(c) / 255.0);
    let most = 0.22;
    let scale = (most / luminance(rgb)).sqrt().min(1.0);
    rgb.map(|c| (c * scale * 255.0).round() as u8)
}

/// How a named colour looks.
#[must_use]
pub fn rgb(color: Color) -> [u8; 3] {
    match color {
        Color::Orange => [255, 150, 0],
        Color::Purple => [190, 90, 230],
        Color::Cyan => [0, 155, 175],
        Color::Magenta => [230, 60, 160],
        Color::Gold => [195, 150, 0],
        Color::Brown => [160, 110, 70],
        Color::Green => [45, 160, 60],
        Color::Red => [230, 70, 60],
        Color::Blue => [70, 130, 240],
        Color::Pink => [225, 100, 165],
        Color::White => [240, 240, 240],
        Color::Gray => [125, 125, 125],
    }
}

/// The world: its view coordinates, and everything the 3D scene draws, below it.
pub const WORLD: &str = "world";
/// The world's axes, X, Y and Z.
pub const WORLD_AXES_PATH: &str = "world/axes";
/// Their labels, past their tips.
pub const WORLD_AXIS_LABELS: &str = "world/axes/labels";
/// Each step's text.
pub const NARRATION: &str = "narration";
/// A student's answer, drawn beside the lesson's own scene.
pub const ANSWER: &str = "world/answers/your_answer";
/// Where the frames' quaternion components are plotted, one entity a frame ([`components`]).
pub const COMPONENTS_ROOT: &str = "values";
/// Where what `plot`, `drift` and `integrate` plot is, one group of views below it ([`plot`]).
pub const PLOTS_ROOT: &str = "plots";

/// The view origin of the scene, of a plot group, or of the components: an entity path as a
/// blueprint names it, from the root.
#[must_use]
pub fn origin(path: &str) -> String {
    format!("/{path}")
}

/// Where a frame's own axes are drawn, below its transform at `frame` ([`frame`]).
#[must_use]
pub fn frame_axes(frame: &str) -> String {
    format!("{frame}/axes")
}

/// Where the labels `x`, `y`, `z` of a frame's axes are.
#[must_use]
pub fn frame_axis_labels(frame: &str) -> String {
    format!("{frame}/axes/labels")
}

/// Where the name of a frame is: beside its origin, clear of its axes.
#[must_use]
pub fn frame_name_label(frame: &str) -> String {
    format!("{frame}/name/label")
}

/// Where the dot and name at a frame's origin are.
#[must_use]
pub fn frame_name(frame: &str) -> String {
    format!("{frame}/name")
}

/// Where the name of a vector drawn at `vector` ([`vector`]), or of the answer, is.
#[must_use]
pub fn label_of(arrow: &str) -> String {
    format!("{arrow}/label")
}

/// Where a group of plots is, below [`PLOTS_ROOT`].
#[must_use]
pub fn plot_group(group: &str) -> String {
    format!("{PLOTS_ROOT}/{group}")
}

/// Where frame `index`'s transform is: `world/frames/NAME` for a frame in the world, and under its
/// parent's, `…/PARENT/frames/NAME`, for one placed in a parent, so that the viewer carries it
/// with the parent's transform.
#[must_use]
pub fn frame(frames: &[FrameTrack], index: usize) -> String {
    let mut names = vec![frames[index].name.as_str()];
    let mut at = frames[index].parent;
    while let Some(parent) = at {
        names.push(&frames[parent].name);
        at = frames[parent].parent;
    }
    let chain: Vec<String> = names.iter().rev().map(|name| format!("frames/{name}")).collect();
    format!("world/{}", chain.join("/"))
}

/// Where a vector's arrow is: under its frame, whose transform carries it, or in the world.
#[must_use]
pub fn vector(frames: &[FrameTrack], track: &VectorTrack) -> String {
    match track.frame.as_ref().and_then(|f| frames.iter().position(|t| &t.name == f)) {
        Some(frame) => format!("{}/vectors/{}", self::frame(frames, frame), track.name),
        None => format!("world/vectors/{}", track.name),
    }
}

/// Where the curves of `owner`'s `number`-th motion are: under the frame whose coordinates they
/// are in, which carries them, or in the world.
#[must_use]
pub fn path(frames: &[FrameTrack], path: &crate::model::Path) -> String {
    let (owner, number) = (&path.owner, path.number);
    match path.frame {
        Some(frame) => format!("{}/paths/{owner}/{number}", self::frame(frames, frame)),
        None => format!("world/paths/{owner}/{number}"),
    }
}

/// Where the `index`-th `label` is.
#[must_use]
pub fn label(index: usize) -> String {
    format!("{WORLD}/labels/{index}")
}

/// Where a frame's quaternion components are plotted, as four series.
#[must_use]
pub fn components(frame: &str) -> String {
    format!("{COMPONENTS_ROOT}/{frame}")
}

/// Where an orthographic view's camera is: a pinhole, the 2D view's origin.
pub const EYE: &str = "world/eye";

/// Where the words labelling something drawn at `path` are shown in an orthographic view: in its
/// camera's image, at the same path below it. Rerun's 2D view draws 3D shapes seen through a
/// pinhole but not their labels, so each label has this twin in the image.
#[must_use]
pub fn projected(path: &str) -> String {
    format!("{EYE}/labels/{}", path.strip_prefix("world/").unwrap_or(path))
}

/// The entity roots a live session clears when it shows a step: a student's answer drawn in
/// their own browser (`world/answers`) goes with the step it answered. The labels an
/// orthographic view shows of them go too.
pub const SCENE_ROOTS: [&str; 11] = [
    "world/frames",
    "world/vectors",
    "world/paths",
    "world/labels",
    "world/answers",
    "world/eye/labels/frames",
    "world/eye/labels/vectors",
    "world/eye/labels/labels",
    "world/eye/labels/answers",
    "values",
    "plots",
];

/// How many plot views a lesson's layout has: one for each group of its plots, and one for the
/// quaternion components if it plots any.
#[must_use]
pub fn plot_views(lesson: &crate::model::Lesson) -> usize {
    let mut groups: Vec<String> = lesson.plots.iter().map(|p| plot(&p.plot).group).collect();
    groups.sort_unstable();
    groups.dedup();
    groups.len() + usize::from(!lesson.component_plots.is_empty())
}

/// Where a plot is, its group (one view for each) and the group's title, and its legend.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlotStyle {
    /// The entity path.
    pub path: String,
    /// The group it is shown in: the path of its view's origin below `/plots`.
    pub group: String,
    /// The title of its group's view.
    pub title: String,
    /// Its name in the legend: the frame's alone where the view's title says what is plotted,
    /// so that the legend covers little of the plot.
    pub label: String,
}

/// How a plot is shown.
#[must_use]
pub fn plot(plot: &Plot) -> PlotStyle {
    match plot {
        Plot::Followed { frame, quantity, curve } => PlotStyle {
            path: plot_group(&quantity.path(frame, *curve)),
            group: quantity.group(frame),
            title: quantity.title(frame),
            label: quantity.label(frame, *curve),
        },
        Plot::Integration { frame } => PlotStyle {
            path: plot_group(&format!("integration/{frame}")),
            group: "integration".into(),
            title: "Degrees from the exact orientation".into(),
            label: frame.clone(),
        },
        Plot::Tilt { frame } => PlotStyle {
            path: plot_group(&format!("tilt/{frame}")),
            group: "tilt".into(),
            title: "Tilt at rest, from the measured gravity (°)".into(),
            label: frame.clone(),
        },
        // One view for the angles, one for the numbers: two units are not drawn on one axis.
        Plot::Expression { label, index, degrees } => {
            let (group, title) = if *degrees {
                ("expressions/degrees", "Plotted (degrees)")
            } else {
                ("expressions/numbers", "Plotted")
            };
            PlotStyle {
                path: plot_group(&format!("{group}/{index}")),
                group: group.into(),
                title: title.into(),
                label: label.clone(),
            }
        }
        Plot::Drift { frame, series } => {
            let index = DriftSeries::ALL.iter().position(|s| s == series).unwrap_or(0);
            // One unit a plot: a matrix's entries and a quaternion's degrees are not drawn on
            // one axis. The fixed runs have a plot of their own: at the limit of f32, ten
            // thousand times below the plain runs' errors, on their axis they are its zero line.
            // Short, for four views side by side: the legend says the rest.
            let (group, title) = if series.is_fixed() {
                (format!("drift/{frame}/fixed"), format!("{frame} renormalised"))
            } else if series.is_rotation_error() {
                (format!("drift/{frame}/errors"), format!("{frame}: off a rotation"))
            } else if *series == DriftSeries::MatrixFromReference {
                (format!("drift/{frame}/matrix"), format!("{frame}: matrix off f64"))
            } else {
                (format!("drift/{frame}/reference"), format!("{frame}: degrees off f64"))
            };
            PlotStyle {
                path: plot_group(&format!("{group}/{index}")),
                group,
                title,
                label: drift_label(*series).into(),
            }
        }
    }
}

/// The colour of the `index`th expression plotted: the course's plot colours in turn, after
/// those its frames took.
#[must_use]
pub fn expression_color(index: usize, taken: &[Option<[u8; 3]>]) -> [u8; 3] {
    let free: Vec<[u8; 3]> = PLOT_COLORS.iter().copied().filter(|c| !taken.contains(&Some(*c))).collect();
    let colors = if free.is_empty() { PLOT_COLORS.to_vec() } else { free };
    colors[index % colors.len()]
}

/// A drift series's name in the legend: short, as its view's title says what is measured.
/// The colour of a drift's series, by what it measures: a matrix's always one colour and a
/// quaternion's another, fixed or not, in every plot they are in.
#[must_use]
pub fn drift_color(series: DriftSeries) -> [u8; 3] {
    let [matrix, quaternion, matrix_fixed, quaternion_fixed, ..] = PLOT_COLORS;
    match series {
        DriftSeries::MatrixOrthogonality | DriftSeries::MatrixFromReference => matrix,
        DriftSeries::QuatNorm | DriftSeries::QuatAngleFromReference => quaternion,
        DriftSeries::MatrixOrthogonalityFixed => matrix_fixed,
        DriftSeries::QuatNormFixed | DriftSeries::QuatFixedAngleFromReference => quaternion_fixed,
    }
}

fn drift_label(series: DriftSeries) -> &'static str {
    match series {
        DriftSeries::MatrixOrthogonality => "matrix: max|M^T M − I|",
        DriftSeries::QuatNorm => "quaternion: ||q| − 1|",
        DriftSeries::MatrixOrthogonalityFixed => "matrix, re-orthonormalised",
        DriftSeries::QuatNormFixed => "quaternion, renormalised",
        DriftSeries::MatrixFromReference => "matrix: max|M − R|",
        DriftSeries::QuatAngleFromReference => "quaternion",
        DriftSeries::QuatFixedAngleFromReference => "quaternion, renormalised",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_of_one_view_narrow_one_after_another_so_that_coinciding_ones_both_show() {
        let widths: Vec<f32> = (0..4).map(|k| curve_width(k, 4, PLOT_COLORS[0])).collect();
        assert!(widths.windows(2).all(|w| w[0] > w[1]), "{widths:?}");
        assert_eq!(widths[3], MIN_CURVE_WIDTH, "the last at the plain width");
        assert_eq!(curve_width(0, 1, PLOT_COLORS[0]), MIN_CURVE_WIDTH, "a curve alone is plain");
        // Six curves: the first three as wide as the widest of four, no wider.
        assert_eq!(curve_width(0, 6, PLOT_COLORS[0]), widths[0]);
        // LERP's line, wide so that NLERP's shows inside it, is never narrower.
        assert_eq!(curve_width(3, 4, LERP_COLOR), 5.0);
    }

    #[test]
    fn a_live_session_clears_the_projected_labels_of_what_it_clears() {
        for root in SCENE_ROOTS.iter().filter(|r| r.starts_with("world/") && !r.starts_with(EYE)) {
            // Paths are lines: they have no labels to project.
            if *root == "world/paths" {
                continue;
            }
            assert!(SCENE_ROOTS.contains(&projected(root).as_str()), "{root}");
        }
        assert_eq!(projected("world/frames/a/axes/labels"), "world/eye/labels/frames/a/axes/labels");
    }
}
