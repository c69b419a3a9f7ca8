//! The viewer layout sent with every recording.
//!
//! In a viewer ([`Layout::Viewer`]): the 3D scene and the narration side by side, and under them
//! every plot in a row, each as tall as a fifth of the screen and more. On a lesson's page
//! ([`Layout::Page`]), whose text already stands beside the viewer: the scene, and the plots in a
//! column beside it (two columns past three plots), so that neither is squeezed by a second copy
//! of the narration.
//!
//! It is written with the blueprint archetypes directly rather than `rerun::blueprint`, for two
//! things that API does not offer: a camera placed to frame the lesson's scene, and fixed ids,
//! so the same lesson gives the same layout. Its chunks are made here, one per row at time 0 of
//! the `blueprint` timeline, without a recording stream: no threads, and no wall-clock time in
//! the layout.

use rerun::blueprint::components::{PanelState, PlayState};
use rerun::components::Range1D;
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, SetStoreInfo, StoreId, StoreInfo, StoreKind};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, EyeControls3D, PanelBlueprint, PlotLegend, ScalarAxis, TimeAxis, TimePanelBlueprint,
    ViewBlueprint, ViewContents, ViewportBlueprint, VisibleTimeRanges, VisualBounds2D,
};
use rerun::external::re_sdk_types::blueprint::components::{
    ColumnShare, ContainerKind, Corner2D, IncludedContent, LinkAxis, LockRangeDuringZoom, QueryExpression,
    RootContainer, RowShare, TimeRange, TimelineName, ViewClass,
};
use rerun::external::re_sdk_types::datatypes::{Float32, Uuid};
use rerun::log::{Chunk, RowId};
use rerun::{AsComponents, EntityPath, RecordingStream, TimePoint, Timeline};

use super::base::{APPLICATION_ID, RecordError, TIME_TIMELINE};
use crate::model::{LEGEND_HEADROOM, Lesson, Plot};
use crate::output::style;
use crate::output::timing::Pace;

/// The ids of the layout's containers and views: fixed, so layouts compare equal run to run.
const ROOT: u8 = 1;
const TOP: u8 = 2;
const PLOT_ROW: u8 = 6;
const SCENE: u8 = 3;
const NARRATION: u8 = 4;
const PLOTS: u8 = 5;
/// Views of `/plots` groups take the ids from here on.
const FIRST_PLOT_VIEW: u8 = 16;

/// Where the recording is shown, which decides whether its layout carries the narration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// In a viewer of its own (native or web): the narration is one of the layout's views.
    Viewer,
    /// On a lesson's page, which shows the narration beside the viewer: the layout leaves it out.
    Page,
}

impl Layout {
    /// The camera the scene is seen through in this layout: the page's, or the viewer's, which
    /// stands further back for its scene, drawn smaller. Labels are placed for it.
    #[must_use]
    pub fn camera(self, lesson: &Lesson) -> crate::output::camera::Camera {
        match self {
            Self::Page => crate::output::camera::camera(lesson),
            Self::Viewer => crate::output::camera::viewer_camera(lesson),
        }
    }
}

/// How the viewer should open the recording.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Opening {
    /// Paused at the start, for a class to read the first step and press play.
    AtStart,
    /// At the end: for a recording cut at a step.
    AtEnd,
    /// Following the newest data as it arrives: for a live session.
    Live,
}

/// Sends the layout for `lesson` to `rec` and makes it the active and default blueprint.
///
/// # Errors
///
/// If a chunk of it cannot be made.
pub fn send(
    rec: &RecordingStream,
    lesson: &Lesson,
    blueprint_id: &str,
    opening: Opening,
    pace: Pace,
) -> Result<(), RecordError> {
    let (messages, activation) = messages(lesson, blueprint_id, opening, Layout::Viewer, pace)?;
    rec.send_blueprint(messages, activation);
    Ok(())
}

/// What a store starts with: its id and what made it.
pub(crate) fn store_info(kind: StoreKind, id: &str) -> LogMsg {
    let store_source = rerun::new_store_info(APPLICATION_ID).store_source;
    let info = StoreInfo::new(StoreId::new(kind, APPLICATION_ID, id), store_source);
    LogMsg::SetStoreInfo(SetStoreInfo { row_id: RowId::new().as_tuid(), info })
}

/// The layout's store, rows, and the command that makes it the active and default layout once
/// it has all arrived.
///
/// # Errors
///
/// If a chunk cannot be made.
pub(crate) fn messages(
    lesson: &Lesson,
    blueprint_id: &str,
    opening: Opening,
    layout: Layout,
    pace: Pace,
) -> Result<(Vec<LogMsg>, BlueprintActivationCommand), RecordError> {
    let clock = pace.clock(lesson);
    // What the plots' time axes show: in a recording, the span of what they plot, so that a step
    // about a plot shows all of it whenever it is played; live, where the times are the
    // session's own, the moments up to now, as long as the longest motion and a little more.
    let time_axis = |ticks: Option<(u64, u64)>| match (opening, ticks) {
        (Opening::Live, _) | (_, None) => TimeWindow::Recent(clock.longest_motion() + 2.5),
        (_, Some((first, last))) => TimeWindow::Span(clock.seconds(first), clock.seconds(last)),
    };
    let store_id = StoreId::new(StoreKind::Blueprint, APPLICATION_ID, blueprint_id);
    let mut bp =
        Messages { store_id: store_id.clone(), messages: vec![store_info(StoreKind::Blueprint, blueprint_id)] };
    // The page's camera, or, for the viewer's layout, as far back again as its narrower scene
    // needs.
    let camera = layout.camera(lesson);
    if camera.orthographic.is_some() {
        // The 2D view of a far pinhole, which sees the whole world: 3D without perspective.
        let everything = format!("{}/**", style::origin(style::WORLD));
        view_of(&mut bp, SCENE, "2D", "Scene (orthographic)", &style::origin(style::EYE), &[&everything])?;
        // All of the camera's image, which holds everything the lesson draws, at once.
        if let Some(pinhole) = camera.pinhole() {
            // A lesson's page draws its scene narrower than the viewer's layout does.
            let narrowest = match layout {
                Layout::Viewer => crate::output::camera::viewer_aspect(lesson),
                Layout::Page => crate::output::camera::page_aspect(lesson) * crate::output::camera::PAGE_FIT,
            };
            let (x_range, y_range) = pinhole.view_bounds(narrowest);
            let image = rerun::datatypes::Range2D { x_range: x_range.into(), y_range: y_range.into() };
            let bounds = VisualBounds2D::new(rerun::blueprint::components::VisualBounds2D(image));
            bp.log(format!("{}/VisualBounds2D", path("view", SCENE)), &bounds)?;
        }
    } else {
        view(&mut bp, SCENE, "3D", "Scene", &style::origin(style::WORLD))?;
        let eye_controls = EyeControls3D::new()
            .with_position(camera.eye.as_vec3().to_array())
            .with_look_target(camera.target.as_vec3().to_array())
            .with_eye_up(camera.up.as_vec3().to_array());
        bp.log(format!("{}/EyeControls3D", path("view", SCENE)), &eye_controls)?;
    }
    if layout == Layout::Viewer {
        view(&mut bp, NARRATION, "TextDocument", "Narration", &style::origin(style::NARRATION))?;
    }
    // Every plot in view at once, under the narration: a plot that a step is about is never on
    // a hidden tab. Each has a fixed scalar range, so that a constant plots as the flat line it
    // is rather than its rounding errors magnified to fill the plot.
    //
    // A plot draws what has happened up to the time cursor, never what a later step will do,
    // on a time axis fixed over everything it plots. Its legend stands in the margin the axis
    // leaves after the last point, clear of the curves; a plot of one quantity has none, its
    // title names it.
    let mut plots = Vec::new();
    let groups = plot_groups(lesson);
    let components = (!lesson.component_plots.is_empty()).then(|| {
        let moving = lesson.component_plots.iter().filter_map(|&f| motion_span(&lesson.frames[f].orientation));
        let ticks = moving.reduce(|(a, b), (c, d)| (a.min(c), b.max(d)));
        let longest = lesson.component_plots.iter().map(|&f| lesson.frames[f].name.chars().count() + 2).max();
        (ticks, legend_room(longest.unwrap_or(0)))
    });
    // Plots of the same motions share one time axis, so that a moment is at one place in each.
    let axes: Vec<(Option<(u64, u64)>, f64)> = groups
        .iter()
        .map(|group| {
            let legend_at_right = group.only_label.is_none() && !group.legend_left;
            (group.ticks, if legend_at_right { legend_room(group.longest_label) } else { 0.04 })
        })
        .chain(components)
        .collect();
    let shared = shared_axes(&axes);
    for (n, group) in groups.into_iter().enumerate() {
        let id = FIRST_PLOT_VIEW + n as u8;
        let title = match &group.only_label {
            Some(label) => format!("{}: {label}", group.title),
            None => group.title.clone(),
        };
        view(&mut bp, id, "TimeSeries", &title, &style::origin(&style::plot_group(&group.path)))?;
        let (ticks, room) = shared[n];
        time_range(&mut bp, id, time_axis(ticks), room)?;
        up_to_now(&mut bp, id)?;
        let corner = if group.legend_left { Corner2D::LeftTop } else { Corner2D::RightTop };
        legend(&mut bp, id, corner, group.only_label.is_none())?;
        if let Some(range) = group.range {
            scalar_range(&mut bp, id, range)?;
        }
        plots.push(view_path(id));
    }
    if !lesson.component_plots.is_empty() {
        view(&mut bp, PLOTS, "TimeSeries", "Quaternion components", &style::origin(style::COMPONENTS_ROOT))?;
        let (ticks, room) = shared[shared.len() - 1];
        time_range(&mut bp, PLOTS, time_axis(ticks), room)?;
        up_to_now(&mut bp, PLOTS)?;
        legend(&mut bp, PLOTS, Corner2D::RightTop, true)?;
        scalar_range(&mut bp, PLOTS, (-1.05, 1.05))?;
        plots.push(view_path(PLOTS));
    }
    let scene_and_text = match layout {
        Layout::Viewer => {
            let top = ContainerBlueprint::new(ContainerKind::Horizontal)
                .with_contents([view_path(SCENE), view_path(NARRATION)])
                .with_col_shares([3.0, 2.0].map(|s| ColumnShare(Float32(s))));
            bp.log(path("container", TOP), &top)?;
            container_path(TOP)
        }
        Layout::Page => view_path(SCENE),
    };
    let root = match (layout, plots.len()) {
        (_, 0) => ContainerBlueprint::new(ContainerKind::Horizontal).with_contents([scene_and_text]),
        // The plots in a row under the scene and the text, two fifths of the height.
        (Layout::Viewer, _) => {
            let row = ContainerBlueprint::new(ContainerKind::Horizontal).with_contents(plots);
            bp.log(path("container", PLOT_ROW), &row)?;
            ContainerBlueprint::new(ContainerKind::Vertical)
                .with_contents([scene_and_text, container_path(PLOT_ROW)])
                .with_row_shares([3.0, 2.0].map(|s| RowShare(Float32(s))))
        }
        // Beside the scene, in a column; past three, in two columns, each still a fifth of the
        // height or more.
        (Layout::Page, n) => {
            let column = if n <= 3 {
                ContainerBlueprint::new(ContainerKind::Vertical)
            } else {
                ContainerBlueprint::new(ContainerKind::Grid).with_grid_columns(2_u32)
            };
            bp.log(path("container", PLOT_ROW), &column.with_contents(plots))?;
            ContainerBlueprint::new(ContainerKind::Horizontal)
                .with_contents([scene_and_text, container_path(PLOT_ROW)])
                .with_col_shares(
                    [if n <= 3 { 3.0 } else { 1.0 }, if n <= 3 { 2.0 } else { 1.0 }].map(|s| ColumnShare(Float32(s))),
                )
        }
    };
    bp.log(path("container", ROOT), &root)?;
    bp.log("viewport", &ViewportBlueprint::new().with_root_container(RootContainer(uuid(ROOT))))?;

    bp.log("blueprint_panel", &PanelBlueprint::new().with_state(PanelState::Collapsed))?;
    bp.log("selection_panel", &PanelBlueprint::new().with_state(PanelState::Collapsed))?;
    let play_state = match opening {
        Opening::AtStart => PlayState::Paused,
        Opening::AtEnd | Opening::Live => PlayState::Following,
    };
    // The `time` timeline plays at a class's pace; `step` and `frame` are a click away.
    let time_panel = TimePanelBlueprint::new()
        .with_state(PanelState::Collapsed)
        .with_timeline(TimelineName(TIME_TIMELINE.into()))
        .with_play_state(play_state);
    bp.log("time_panel", &time_panel)?;
    let activation = BlueprintActivationCommand { blueprint_id: store_id, make_active: true, make_default: true };
    Ok((bp.messages, activation))
}

/// The layout's messages, as they are made.
struct Messages {
    store_id: StoreId,
    messages: Vec<LogMsg>,
}

impl Messages {
    /// Adds one row, at time 0 of the `blueprint` timeline, which is where the viewer reads a
    /// layout.
    fn log(&mut self, path: impl Into<EntityPath>, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        let time = TimePoint::default().with(Timeline::new_sequence("blueprint"), 0);
        let chunk = Chunk::builder(path).with_archetype(RowId::new(), time, archetype).build()?;
        self.messages.push(LogMsg::ArrowMsg(self.store_id.clone(), chunk.to_arrow_msg()?));
        Ok(())
    }
}

fn view(bp: &mut Messages, id: u8, class: &str, name: &str, origin: &str) -> Result<(), RecordError> {
    view_of(bp, id, class, name, origin, &["$origin/**"])
}

/// A view of what `contents` (a query over entity paths) selects, seen from `origin`.
fn view_of(
    bp: &mut Messages,
    id: u8,
    class: &str,
    name: &str,
    origin: &str,
    contents: &[&str],
) -> Result<(), RecordError> {
    let blueprint = ViewBlueprint::new(ViewClass(class.into())).with_display_name(name).with_space_origin(origin);
    bp.log(path("view", id), &blueprint)?;
    let contents = contents.iter().map(|c| QueryExpression((*c).into()));
    bp.log(format!("{}/ViewContents", path("view", id)), &ViewContents::new(contents))
}

/// A group of plotted quantities, shown in one view.
struct PlotGroup {
    /// Its path below `/plots`.
    path: String,
    /// Its view's title.
    title: String,
    /// The legend's one name, if it plots one quantity only: the title says it instead.
    only_label: Option<String>,
    /// How many characters its longest name in the legend has.
    longest_label: usize,
    /// The scalar range its view shows; the data's own if `None`.
    range: Option<(f64, f64)>,
    /// The first and last ticks of what it plots.
    ticks: Option<(u64, u64)>,
    /// Whether its legend stands at the top left, not in the room the time axis leaves after
    /// the last point at the right: for errors that grow from zero, whose worst is at the end.
    legend_left: bool,
}

/// The groups of plotted quantities, in the order they first appear. At most as many as there
/// are view ids for them.
fn plot_groups(lesson: &Lesson) -> Vec<PlotGroup> {
    let mut groups: Vec<PlotGroup> = Vec::new();
    for plot in &lesson.plots {
        let style = style::plot(&plot.plot);
        if groups.iter().any(|g| g.path == style.group) || groups.len() >= usize::from(u8::MAX - FIRST_PLOT_VIEW) {
            continue;
        }
        let members: Vec<_> = lesson.plots.iter().filter(|p| style::plot(&p.plot).group == style.group).collect();
        let ticks = members.iter().filter_map(|p| p.data.span()).reduce(|(a, b), (c, d)| (a.min(c), b.max(d)));
        let only_label = (members.len() == 1).then(|| style.label.clone());
        let longest_label = members.iter().map(|p| style::plot(&p.plot).label.chars().count()).max().unwrap_or(0);
        // The greatest value any plot of this kind shows.
        let largest = |kind: &dyn Fn(&Plot) -> bool| {
            lesson
                .plots
                .iter()
                .filter(|p| kind(&p.plot))
                .filter_map(|p| super::base::plot_extent(lesson, p))
                .map(|(_, max)| max)
                .fold(0.0, f64::max)
        };
        let range = match plot.plot {
            // As the quantity says, over every frame's curves of it.
            Plot::Followed { quantity, .. } => Some(
                quantity
                    .range()
                    .for_largest(|| largest(&|p| matches!(p, Plot::Followed { quantity: q, .. } if *q == quantity))),
            ),
            // From zero, to a little above the worst, but never finer than a thousandth of a
            // degree: an error of rounding alone is the flat line at zero it is.
            Plot::Integration { .. } => {
                Some((0.0, (LEGEND_HEADROOM * largest(&|p| matches!(p, Plot::Integration { .. }))).max(1e-3)))
            }
            // From zero to well above the worst tilt at rest, the only tilt plotted: the legend
            // of three bodies stands over the top, clear of where the curves end.
            Plot::Tilt { .. } => {
                Some((0.0, (RISING_HEADROOM * largest(&|p| matches!(p, Plot::Tilt { .. }))).max(1e-3)))
            }
            // Errors grow as the steps go: from zero to well above the worst of the view's, so
            // that the worst, where each curve ends, is not under the legend. A renormalised
            // run's rounding noise, which does not grow, so fills the view's lower half.
            Plot::Drift { .. } => {
                let high = members
                    .iter()
                    .filter_map(|p| super::base::plot_extent(lesson, p))
                    .map(|(_, max)| max)
                    .fold(0.0, f64::max);
                (high > 0.0).then_some((0.0, RISING_HEADROOM * high))
            }
            // Zero and every value of the group, with a margin: a constant reads as the
            // constant it is, not as its rounding noise stretched over the whole height.
            Plot::Expression { .. } => {
                let (low, high) = members
                    .iter()
                    .filter_map(|p| super::base::plot_extent(lesson, p))
                    .fold((0.0_f64, 0.0_f64), |(low, high), (min, max)| (low.min(min), high.max(max)));
                if low == 0.0 && high == 0.0 {
                    Some((0.0, 1.0))
                } else {
                    let margin = 0.1 * (high - low);
                    Some((if low < 0.0 { low - margin } else { 0.0 }, if high > 0.0 { high + margin } else { 0.0 }))
                }
            }
        };
        let legend_left = matches!(plot.plot, Plot::Drift { .. });
        groups.push(PlotGroup {
            path: style.group,
            title: style.title,
            only_label,
            longest_label,
            range,
            ticks,
            legend_left,
        });
    }
    groups
}

/// Makes plot view `id` draw its points up to the time cursor only, on the `time` timeline.
fn up_to_now(bp: &mut Messages, id: u8) -> Result<(), RecordError> {
    use rerun::datatypes::TimeRangeBoundary::{CursorRelative, Infinite};
    let range = rerun::datatypes::VisibleTimeRange {
        timeline: super::base::TIME_TIMELINE.into(),
        range: rerun::datatypes::TimeRange { start: Infinite, end: CursorRelative(rerun::datatypes::TimeInt(0)) },
    };
    let ranges = VisibleTimeRanges::new([rerun::blueprint::components::VisibleTimeRange(range)]);
    bp.log(format!("{}/VisibleTimeRanges", path("view", id)), &ranges)
}

/// Shows plot view `id`'s legend in `corner`: at the top right, where the time axis leaves room
/// after the last point, or at the top left, over the start of curves that rise from zero; or
/// hides it.
fn legend(bp: &mut Messages, id: u8, corner: Corner2D, shown: bool) -> Result<(), RecordError> {
    let legend = PlotLegend::new().with_corner(corner).with_visible(shown);
    bp.log(format!("{}/PlotLegend", path("view", id)), &legend)
}

/// Fixes the scalar axis of view `id` to `range`.
fn scalar_range(bp: &mut Messages, id: u8, (low, high): (f64, f64)) -> Result<(), RecordError> {
    let axis = ScalarAxis::new().with_range(Range1D::new(low, high)).with_zoom_lock(LockRangeDuringZoom(false.into()));
    bp.log(format!("{}/ScalarAxis", path("view", id)), &axis)
}

/// How far above its worst a drift's view goes: its errors rise to their worst at the very end,
/// where the legend stands, and a legend of two or three rows is a third of a short plot.
const RISING_HEADROOM: f64 = 1.8;

/// The share of a plot's time span its axis adds after the last point, where the legend stands:
/// this much for names of up to [`SHORT_NAME`] characters, more for longer ones, up to
/// [`MOST_LEGEND_ROOM`].
const LEGEND_ROOM: f64 = 0.3;
const SHORT_NAME: usize = 12;
const MOST_LEGEND_ROOM: f64 = 0.75;

/// The room a legend of names `longest` characters long needs after the last point.
fn legend_room(longest: usize) -> f64 {
    (LEGEND_ROOM + 0.025 * longest.saturating_sub(SHORT_NAME) as f64).min(MOST_LEGEND_ROOM)
}

/// The time axis of each plot view, given the ticks it plots and the room its legend needs:
/// views whose ticks overlap, directly or through others, share the span of them all and the
/// most room any of them needs.
fn shared_axes(axes: &[(Option<(u64, u64)>, f64)]) -> Vec<(Option<(u64, u64)>, f64)> {
    let mut shared = axes.to_vec();
    // Merged until nothing changes: at most one pass per view.
    for _ in 0..axes.len() {
        let mut changed = false;
        for i in 0..shared.len() {
            for j in 0..shared.len() {
                let (Some((a, b)), Some((c, d))) = (shared[i].0, shared[j].0) else { continue };
                if i != j && a <= d && c <= b {
                    let merged = (Some((a.min(c), b.max(d))), shared[i].1.max(shared[j].1));
                    changed |= shared[i] != merged;
                    shared[i] = merged;
                }
            }
        }
        if !changed {
            break;
        }
    }
    shared
}

/// What a plot's time axis shows.
#[derive(Debug, Clone, Copy)]
enum TimeWindow {
    /// From this many seconds before the time cursor to just after it.
    Recent(f64),
    /// From one time to another, in seconds, wherever the cursor is.
    Span(f64, f64),
}

/// Sets what the time axis of plot view `id` shows: not the whole lesson, mostly reading time,
/// in which a motion is a sliver, but the motions plotted, and `room`, a share of their span,
/// after them for the legend.
fn time_range(bp: &mut Messages, id: u8, window: TimeWindow, room: f64) -> Result<(), RecordError> {
    use rerun::datatypes::TimeRangeBoundary::{Absolute, CursorRelative};
    let nanos = |s: f64| rerun::datatypes::TimeInt(super::base::seconds_to_nanos(s));
    let (start, end) = match window {
        TimeWindow::Recent(seconds) => (CursorRelative(nanos(-seconds)), CursorRelative(nanos(0.25))),
        TimeWindow::Span(first, last) => {
            // A little before the first point, and room for the legend after the last.
            let span = (last - first).max(0.5);
            (Absolute(nanos(first - 0.04 * span)), Absolute(nanos(last + room * span)))
        }
    };
    let axis = TimeAxis::new()
        .with_link(LinkAxis::Independent)
        .with_view_range(TimeRange(rerun::datatypes::TimeRange { start, end }));
    bp.log(format!("{}/TimeAxis", path("view", id)), &axis)
}

/// The first and last ticks of a track's motions.
fn motion_span<T: crate::model::Moving>(track: &crate::model::Track<T>) -> Option<(u64, u64)> {
    let motions = track.segments().iter().filter_map(|s| match s {
        crate::model::Segment::Motion { start, end, .. } => Some((*start, *end)),
        crate::model::Segment::Set { .. } => None,
    });
    motions.reduce(|(a, b), (c, d)| (a.min(c), b.max(d)))
}

fn uuid(id: u8) -> Uuid {
    let mut bytes = [0; 16];
    bytes[6] = 0x40; // version 4 ...
    bytes[8] = 0x80; // ... variant 1, so the viewer reads a well-formed UUID
    bytes[15] = id;
    Uuid { bytes }
}

fn path(kind: &str, id: u8) -> String {
    let hex: String = uuid(id).bytes.iter().map(|b| format!("{b:02x}")).collect();
    format!("{kind}/{}-{}-{}-{}-{}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..])
}

fn view_path(id: u8) -> IncludedContent {
    IncludedContent::from(path("view", id).as_str())
}

fn container_path(id: u8) -> IncludedContent {
    IncludedContent::from(path("container", id).as_str())
}

#[cfg(test)]
mod tests {
    use rerun::components::Range1D;

    use super::*;
    use crate::source::Source;

    #[test]
    fn plots_of_the_same_motions_share_a_time_axis_and_others_keep_their_own() {
        // Two plots of one motion (one with a legend), one overlapping the second only, one of a
        // later motion, one of nothing.
        let axes = [
            (Some((10, 50)), 0.04),
            (Some((12, 60)), 0.3),
            (Some((55, 70)), 0.04),
            (Some((90, 99)), 0.04),
            (None, 0.3),
        ];
        let shared = shared_axes(&axes);
        assert_eq!(shared[0], (Some((10, 70)), 0.3), "through the second, the third's span too");
        assert_eq!(shared[1], shared[0]);
        assert_eq!(shared[2], shared[0]);
        assert_eq!(shared[3], (Some((90, 99)), 0.04), "a later motion keeps its own");
        assert_eq!(shared[4], (None, 0.3));
    }

    /// The layout's chunks, by entity path.
    fn layout(text: &str, opening: Opening) -> Vec<Chunk> {
        layout_for(text, opening, Layout::Viewer)
    }

    fn layout_for(text: &str, opening: Opening, layout: Layout) -> Vec<Chunk> {
        let lesson = crate::compile(&Source::new("b.lesson", text)).unwrap();
        let (messages, _) = messages(&lesson, "b-layout", opening, layout, Pace::default()).unwrap();
        messages
            .into_iter()
            .filter_map(|m| match m {
                LogMsg::ArrowMsg(_, arrow) => Some(Chunk::from_arrow_msg(&arrow).unwrap()),
                _ => None,
            })
            .collect()
    }

    fn range_of(chunks: &[Chunk], view: u8) -> Range1D {
        let entity = format!("/{}/ScalarAxis", path("view", view));
        let chunk = chunks.iter().find(|c| c.entity_path().to_string() == entity).unwrap_or_else(|| panic!("{entity}"));
        chunk.iter_component::<Range1D>(ScalarAxis::descriptor_range().component).next().unwrap()[0]
    }

    const RACE: &str = "frame s at (0, -3, 0)\nframe n at (0, 3, 0)\nframe goal = q(z, 120deg)\nplot s speed\nplot n speed\n\
                        plot n norm\nplot s components\nstep \"race\"\ntogether\ninterpolate s to goal by slerp frames 40\n\
                        interpolate n to goal by lerp frames 40\nend\n";

    #[test]
    fn a_constant_plots_flat_because_the_ranges_are_fixed() {
        let chunks = layout(RACE, Opening::AtStart);
        // Speeds from 0 to well above the fastest (the top is the legend's), so SLERP's
        // constant 3° a frame is a flat line, whatever its rounding; the norm from 0; the
        // components from −1 to 1.
        let speed = range_of(&chunks, FIRST_PLOT_VIEW);
        assert_eq!(speed.start(), 0.0);
        assert!((3.0 * LEGEND_HEADROOM..4.5 * LEGEND_HEADROOM).contains(&speed.end()), "{speed:?}");
        assert_eq!(
            (range_of(&chunks, FIRST_PLOT_VIEW + 1).start(), range_of(&chunks, FIRST_PLOT_VIEW + 1).end()),
            (0.0, LEGEND_HEADROOM)
        );
        assert_eq!((range_of(&chunks, PLOTS).start(), range_of(&chunks, PLOTS).end()), (-1.05, 1.05));
    }

    #[test]
    fn a_drift_s_fixed_runs_have_a_plot_of_their_own_and_its_legends_stand_at_the_left() {
        let text = "step \"drift\"\ndrift spin about (1, 2, 3) by 0.01deg steps 20000 every 1000\n";
        let lesson = crate::compile(&crate::source::Source::new("d.lesson", text)).unwrap();
        let groups = plot_groups(&lesson);
        let titles: Vec<&str> = groups.iter().map(|g| g.title.as_str()).collect();
        assert_eq!(
            titles,
            ["spin: off a rotation", "spin renormalised", "spin: matrix off f64", "spin: degrees off f64"]
        );
        // Their errors rise from zero at the left: the legend stands over where they start.
        assert!(groups.iter().all(|g| g.legend_left));
        // At the limit of f32, the fixed runs are far below the plain ones, and their axis too.
        let top = |g: &PlotGroup| g.range.expect("a range").1;
        assert!(top(&groups[1]) * 100.0 < top(&groups[0]), "{} against {}", top(&groups[1]), top(&groups[0]));
        assert!(top(&groups[1]) > 0.0);
    }

    /// The ids a container holds, in order.
    fn contents_of(chunks: &[Chunk], container: u8) -> Vec<String> {
        let entity = format!("/{}", path("container", container));
        let chunk = chunks.iter().find(|c| c.entity_path().to_string() == entity).unwrap_or_else(|| panic!("{entity}"));
        let contents = chunk
            .iter_component::<IncludedContent>(ContainerBlueprint::descriptor_contents().component)
            .next()
            .unwrap();
        contents.iter().map(|c| c.0.0.as_str().to_owned()).collect()
    }

    #[test]
    fn every_plot_is_in_view_in_a_row_under_the_scene_and_the_narration() {
        let chunks = layout(RACE, Opening::AtStart);
        assert_eq!(contents_of(&chunks, ROOT), [path("container", TOP), path("container", PLOT_ROW)]);
        assert_eq!(contents_of(&chunks, TOP), [SCENE, NARRATION].map(|id| path("view", id)));
        let plots = [FIRST_PLOT_VIEW, FIRST_PLOT_VIEW + 1, PLOTS].map(|id| path("view", id));
        assert_eq!(contents_of(&chunks, PLOT_ROW), plots, "each plot group, then the components: no tabs");
        // No plot at all: the scene and the narration alone.
        let chunks = layout(
            "frame b at (0, 3, 0)
",
            Opening::AtStart,
        );
        assert_eq!(contents_of(&chunks, ROOT), [path("container", TOP)]);
        assert!(!chunks.iter().any(|c| c.entity_path().to_string().contains(&path("view", PLOTS))));
    }

    #[test]
    fn a_page_shows_the_scene_and_the_plots_and_leaves_the_narration_to_the_page() {
        let chunks = layout_for(RACE, Opening::AtStart, Layout::Page);
        assert_eq!(contents_of(&chunks, ROOT), [path("view", SCENE), path("container", PLOT_ROW)]);
        let plots = [FIRST_PLOT_VIEW, FIRST_PLOT_VIEW + 1, PLOTS].map(|id| path("view", id));
        assert_eq!(contents_of(&chunks, PLOT_ROW), plots);
        assert!(!chunks.iter().any(|c| c.entity_path().to_string().contains(&path("view", NARRATION))));
        let chunks = layout_for(
            "frame b at (0, 3, 0)
",
            Opening::AtStart,
            Layout::Page,
        );
        assert_eq!(contents_of(&chunks, ROOT), [path("view", SCENE)]);
    }

    #[test]
    fn a_top_view_looks_straight_down_with_y_up() {
        let lesson = crate::compile(&Source::new("t.lesson", "view top\nvector p = (2, 1, 0)\n")).unwrap();
        let camera = crate::output::camera::camera(&lesson);
        let down = (camera.target - camera.eye).normalize();
        assert!(down.abs_diff_eq(-glam::DVec3::Z, 1e-12) && camera.up == glam::DVec3::Y, "{camera:?}");
        assert_eq!(crate::output::camera::world_axes_drawn(&lesson), [true, true, false], "Z would be a point");
        // Everything drawn is in view.
        let (width, height) = camera.pixels();
        let tip = camera.project(glam::DVec3::new(2.0, 1.0, 0.0), (width, height)).unwrap();
        assert!((0.0..width).contains(&tip.0) && (0.0..height).contains(&tip.1), "{tip:?}");
    }

    #[test]
    fn an_orthographic_view_is_a_2d_view_of_the_pinhole_that_shows_all_of_its_image() {
        let text = "view front orthographic\nframe a at (-3, 0, 0)\nframe b at (3, 0, 0)\n";
        let lesson = crate::compile(&Source::new("b.lesson", text)).unwrap();
        let pinhole = crate::output::camera::camera(&lesson).pinhole().unwrap();
        for layout in [Layout::Viewer, Layout::Page] {
            let chunks = layout_for(text, Opening::AtStart, layout);
            let scene = format!("/{}", path("view", SCENE));
            let view = chunks.iter().find(|c| c.entity_path().to_string() == scene).unwrap();
            let class = view.iter_component::<ViewClass>(ViewBlueprint::descriptor_class_identifier().component);
            assert_eq!(class.map(|row| row[0].0.as_str().to_owned()).next().as_deref(), Some("2D"));
            let origin = view.iter_component::<rerun::blueprint::components::ViewOrigin>(
                ViewBlueprint::descriptor_space_origin().component,
            );
            assert_eq!(origin.map(|row| row[0].0.to_string()).next().as_deref(), Some("/world/eye"));
            assert!(
                !chunks.iter().any(|c| c.entity_path().to_string().ends_with("EyeControls3D")),
                "no 3D eye in a 2D view"
            );
            // The bounds hold the whole image, and are tall enough for its width to fit a view
            // as narrow as the layout's: the viewer fits them by their height.
            let bounds = format!("{scene}/VisualBounds2D");
            let chunk = chunks.iter().find(|c| c.entity_path().to_string() == bounds).unwrap();
            let range = chunk
                .iter_component::<rerun::blueprint::components::VisualBounds2D>(
                    VisualBounds2D::descriptor_range().component,
                )
                .map(|row| row[0])
                .next()
                .unwrap();
            let (x, y) = (range.0.x_range, range.0.y_range);
            let (width, height) = pinhole.resolution;
            assert!(x.0[0] <= 0.0 && x.0[1] >= width && y.0[0] <= 0.0 && y.0[1] >= height, "{range:?}");
            let narrowest = if layout == Layout::Page {
                crate::output::camera::page_aspect(&lesson) * crate::output::camera::PAGE_FIT
            } else {
                crate::output::camera::viewer_aspect(&lesson)
            };
            assert!((y.0[1] - y.0[0]) * narrowest >= width - 1e-9, "{range:?}");
        }
    }
}
