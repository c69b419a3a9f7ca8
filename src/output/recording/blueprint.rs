//! The viewer layout sent with every recording: the 3D scene on the left, the narration over
//! the component plots on the right, the timeline below.
//!
//! It is written with the blueprint archetypes directly rather than `rerun::blueprint`, for two
//! things that API does not offer: a camera placed to frame the lesson's scene, and fixed ids,
//! so the same lesson gives the same layout. Its chunks are made here, one per row at time 0 of
//! the `blueprint` timeline, without a recording stream: no threads, and no wall-clock time in
//! the layout.

use glam::DVec3;
use rerun::blueprint::components::{PanelState, PlayState};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, SetStoreInfo, StoreId, StoreInfo, StoreKind};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, EyeControls3D, PanelBlueprint, TimePanelBlueprint, ViewBlueprint, ViewContents,
    ViewportBlueprint,
};
use rerun::external::re_sdk_types::blueprint::components::{
    ColumnShare, ContainerKind, IncludedContent, QueryExpression, RootContainer, RowShare, TimelineName, ViewClass,
};
use rerun::external::re_sdk_types::datatypes::{Float32, Uuid};
use rerun::log::{Chunk, RowId};
use rerun::{AsComponents, EntityPath, RecordingStream, TimePoint, Timeline};

use super::{APPLICATION_ID, RecordError, TIME_TIMELINE};
use crate::model::Lesson;

/// The ids of the layout's containers and views: fixed, so layouts compare equal run to run.
const ROOT: u8 = 1;
const RIGHT: u8 = 2;
const SCENE: u8 = 3;
const NARRATION: u8 = 4;
const PLOTS: u8 = 5;
const PLOT_TABS: u8 = 6;
/// Views of `/plots` groups take the ids from here on.
const FIRST_PLOT_VIEW: u8 = 16;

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
pub fn send(rec: &RecordingStream, lesson: &Lesson, blueprint_id: &str, opening: Opening) -> Result<(), RecordError> {
    let (messages, activation) = messages(lesson, blueprint_id, opening)?;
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
) -> Result<(Vec<LogMsg>, BlueprintActivationCommand), RecordError> {
    let store_id = StoreId::new(StoreKind::Blueprint, APPLICATION_ID, blueprint_id);
    let mut bp = Layout { store_id: store_id.clone(), messages: vec![store_info(StoreKind::Blueprint, blueprint_id)] };
    view(&mut bp, SCENE, "3D", "Scene", "/world")?;
    let (eye, target) = camera(lesson);
    bp.log(
        format!("{}/EyeControls3D", path("view", SCENE)),
        &EyeControls3D::new().with_position(eye).with_look_target(target),
    )?;
    view(&mut bp, NARRATION, "TextDocument", "Narration", "/narration")?;
    view(&mut bp, PLOTS, "TimeSeries", "Quaternion components", "/values")?;
    let groups = plot_groups(lesson);
    let below_narration = if groups.is_empty() && lesson.frames.is_empty() {
        None
    } else if groups.is_empty() {
        Some(view_path(PLOTS))
    } else {
        let mut tabs = Vec::new();
        for (n, (group, title)) in groups.iter().enumerate() {
            let id = FIRST_PLOT_VIEW + n as u8;
            view(&mut bp, id, "TimeSeries", title, &format!("/plots/{group}"))?;
            tabs.push(view_path(id));
        }
        tabs.push(view_path(PLOTS));
        let first = path("view", FIRST_PLOT_VIEW);
        let container =
            ContainerBlueprint::new(ContainerKind::Tabs).with_contents(tabs).with_active_tab(first.as_str());
        bp.log(path("container", PLOT_TABS), &container)?;
        Some(IncludedContent::from(path("container", PLOT_TABS).as_str()))
    };

    // Without frames or plots there is nothing to plot: the narration takes the whole column.
    let right = match below_narration {
        Some(below) => ContainerBlueprint::new(ContainerKind::Vertical)
            .with_contents([view_path(NARRATION), below])
            .with_row_shares([1.3, 1.0].map(|s| RowShare(Float32(s)))),
        None => ContainerBlueprint::new(ContainerKind::Vertical).with_contents([view_path(NARRATION)]),
    };
    bp.log(path("container", RIGHT), &right)?;
    let root = ContainerBlueprint::new(ContainerKind::Horizontal)
        .with_contents([view_path(SCENE), IncludedContent::from(path("container", RIGHT).as_str())])
        .with_col_shares([3.0, 2.0].map(|s| ColumnShare(Float32(s))));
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
struct Layout {
    store_id: StoreId,
    messages: Vec<LogMsg>,
}

impl Layout {
    /// Adds one row, at time 0 of the `blueprint` timeline, which is where the viewer reads a
    /// layout.
    fn log(&mut self, path: impl Into<EntityPath>, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        let time = TimePoint::default().with(Timeline::new_sequence("blueprint"), 0);
        let chunk = Chunk::builder(path).with_archetype(RowId::new(), time, archetype).build()?;
        self.messages.push(LogMsg::ArrowMsg(self.store_id.clone(), chunk.to_arrow_msg()?));
        Ok(())
    }
}

fn view(bp: &mut Layout, id: u8, class: &str, name: &str, origin: &str) -> Result<(), RecordError> {
    let blueprint = ViewBlueprint::new(ViewClass(class.into())).with_display_name(name).with_space_origin(origin);
    bp.log(path("view", id), &blueprint)?;
    bp.log(format!("{}/ViewContents", path("view", id)), &ViewContents::new([QueryExpression("$origin/**".into())]))
}

/// The groups of plotted quantities, each with a title, in the order they first appear. At most
/// as many as there are view ids for them.
fn plot_groups(lesson: &Lesson) -> Vec<(String, String)> {
    let mut groups: Vec<(String, String)> = Vec::new();
    for plot in &lesson.plots {
        let style = super::style::plot(&plot.plot);
        if groups.iter().any(|(g, _)| *g == style.group) || groups.len() >= usize::from(u8::MAX - FIRST_PLOT_VIEW) {
            continue;
        }
        groups.push((style.group, style.title));
    }
    groups
}

/// A camera that sees every frame and vector of the lesson: it looks at the middle of their
/// positions from the front right, a little above, far enough for the widest spread.
fn camera(lesson: &Lesson) -> ([f32; 3], [f32; 3]) {
    let positions: Vec<DVec3> = lesson
        .frames
        .iter()
        .map(|f| f.position)
        .chain(lesson.vectors.iter().map(|v| v.origin))
        .chain([DVec3::ZERO])
        .collect();
    let (low, high) =
        positions.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let target = (low + high) / 2.0;
    // Every axis and vector reaches about 1.5 from where it is drawn.
    let radius = (high - low).length() / 2.0 + 1.6;
    let direction = DVec3::new(1.0, -1.6, 0.9).normalize();
    let eye = target + direction * (1.0 + 1.75 * radius);
    (eye.as_vec3().to_array(), target.as_vec3().to_array())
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
