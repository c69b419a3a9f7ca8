//! Where the class sees the scene from: the 3D view's eye, as the recording's layout places it,
//! and where a point of the scene lands on the screen from there (for `check`'s warnings about
//! labels too close to read).
//!
//! Rerun's 3D view has a perspective camera only. An orthographic `view` is a 2D view of a
//! pinhole camera so far away, and so long in focus, that the perspective it has left is below
//! a pixel: [`Camera::pinhole`].

use glam::DVec3;

use crate::model::{Eye, Lesson, Pose};
use crate::output::style;

/// The viewer's vertical field of view, in radians (the 3D view's default).
pub const FIELD_OF_VIEW: f64 = 55.0 * std::f64::consts::PI / 180.0;

/// The narrowest the 3D view is drawn in the viewer's layout, its width over its height: beside
/// the narration, over the plots. The eye of a recording for the viewer stands back far enough
/// for what is drawn to fit across that.
pub const NARROWEST: f64 = 0.9;

/// How high the viewer's layout draws the scene, in points, at a 1400 × 900 window: over the
/// plots, three fifths of the height; without them, all of it.
const VIEWER_HEIGHT: (f64, f64) = (480.0, 800.0);

/// How wide the viewer's layout draws the scene, over how high, at a 1400 × 900 window: three
/// fifths of the width beside the narration, over the plots if there are any. Measured, it is
/// wider still; this keeps a narrower window's scene whole.
#[must_use]
pub fn viewer_aspect(lesson: &Lesson) -> f64 {
    if style::plot_views(lesson) == 0 { 1.0 } else { 1.6 }
}

/// How high a lesson's page draws its scene, in pixels, at 1600 × 900 (measured).
pub const PAGE_HEIGHT: f64 = 632.0;

/// How much narrower than the scene an orthographic view's bounds are made for a lesson's page:
/// measured on the page, the page fits a 2D view's bounds less tightly than they say (three
/// quarters of the height across where the view is nine tenths).
pub const PAGE_FIT: f64 = 0.75 / 0.9;

/// How wide a lesson's page draws its scene, over how high (measured at 1600 × 900): the whole
/// width without plots, three fifths beside up to three plots, half beside more.
#[must_use]
pub fn page_aspect(lesson: &Lesson) -> f64 {
    match style::plot_views(lesson) {
        0 => 1.5,
        1..=3 => 0.9,
        _ => 0.75,
    }
}

/// How far an orthographic view's pinhole stands back, in sizes of the scene: its perspective
/// changes a length by at most the scene's depth over this, a thousandth.
const FAR: f64 = 1000.0;

/// The longer side of an orthographic view's image, in its pixels.
const IMAGE_PIXELS: f64 = 1000.0;

/// An eye looking at a point, with a direction up the screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Where the eye is.
    pub eye: DVec3,
    /// What it looks at.
    pub target: DVec3,
    /// Up the screen.
    pub up: DVec3,
    /// Without perspective: half the width and half the height it shows around its target, in
    /// the scene's units. `None` in perspective.
    pub orthographic: Option<(f64, f64)>,
    /// How far what it shows reaches towards or away from the eye, from the target: what an
    /// orthographic view's far pinhole must stand back beyond. 0 in perspective.
    pub depth: f64,
    /// How wide the view it is drawn for is, over how high.
    pub aspect: f64,
    /// How high the view it is drawn for is, in pixels (points, on a screen that has them).
    pub height: f64,
}

/// The camera an orthographic view is drawn through: where it is, how it is turned, and its
/// lens, as Rerun's `Pinhole` takes them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pinhole {
    /// Where it is.
    pub position: DVec3,
    /// Its own x (right), y (down) and z (forward) in the world's coordinates.
    pub axes: [DVec3; 3],
    /// Its focal length, in pixels.
    pub focal_length: f64,
    /// Its image's width and height, in pixels.
    pub resolution: (f64, f64),
}

impl Pinhole {
    /// The part of the image a 2D view is told to show, x and y ranges in pixels: all of it, in
    /// a view at least `narrowest` as wide as it is high. Rerun 0.36 fits a view's bounds by
    /// their height alone (keeping the aspect ratio), so they are made tall enough that the
    /// image's width fits too.
    #[must_use]
    pub fn view_bounds(&self, narrowest: f64) -> ([f64; 2], [f64; 2]) {
        let (width, height) = self.resolution;
        let shown = height.max(width / narrowest);
        ([0.0, width], [(height - shown) / 2.0, (height + shown) / 2.0])
    }

    /// Where `point` lands in the image, in pixels from its top left; `None` behind the camera.
    #[must_use]
    pub fn image_point(&self, point: DVec3) -> Option<[f64; 2]> {
        let r = point - self.position;
        let [x, y, z] = self.axes.map(|axis| r.dot(axis));
        (z > 1e-9).then(|| {
            [self.focal_length * x / z + self.resolution.0 / 2.0, self.focal_length * y / z + self.resolution.1 / 2.0]
        })
    }
}

/// How a label's text is sized on screen, in pixels: its height, and its width per character.
pub const LABEL_TEXT_HEIGHT: f64 = 15.0;
pub const LABEL_CHAR: f64 = 6.0;
/// How far below its point Rerun 0.36 draws a label's box (its text 5 px below, the box 4 px
/// taller than the text each way), and how much wider than the text (6 px each side) and taller.
const LABEL_DROP: f64 = 1.0;
const LABEL_BOX_MARGIN: (f64, f64) = (12.0, 8.0);
/// How far outside a frame's name's box an arrow must pass, in pixels (negative: the box is
/// reckoned a little larger than [`label_box`], which some words outgrow), and how much further
/// out the name goes when no direction is clear.
const NAME_MARGIN: f64 = -3.0;
const NAME_FURTHER: f64 = 12.0;
/// The clear space left between a label's box and what it labels, in pixels.
const LABEL_GAP: f64 = 4.0;

/// How wide and high the box of a label of these words is drawn, in pixels: centred across its
/// point, its top [`LABEL_DROP`] below it.
#[must_use]
pub fn label_box(words: &str) -> (f64, f64) {
    #[expect(clippy::cast_precision_loss, reason = "a label's few characters")]
    let chars = words.chars().count() as f64;
    (chars * LABEL_CHAR + LABEL_BOX_MARGIN.0, LABEL_TEXT_HEIGHT + LABEL_BOX_MARGIN.1)
}

/// Where the labels `x`, `y`, `z` of a frame at `pose` in the world are drawn, as `camera` sees
/// them: each past its axis's head.
#[must_use]
pub fn frame_letters(camera: &Camera, pose: Pose) -> [DVec3; 3] {
    let axes = crate::math::BODY_AXES.map(|axis| crate::math::local_to_world(pose.q, axis));
    [0, 1, 2].map(|k| camera.label_beyond(pose.p + axes[k], axes[k], ["x", "y", "z"][k]))
}

/// Where the labels of every frame of `lesson` are drawn at `tick`, as `camera` sees them: its
/// letters `x`, `y`, `z` past its axes' heads ([`frame_letters`]), and its name beside its
/// origin ([`Camera::label_between`]), clear of its axes and of the vectors drawn from its
/// origin, and of the other frames' axes, the world's, and every label placed before it: the
/// letters of every frame, the world axes' labels, the lesson's `label`s, the names of vectors
/// not drawn from a frame, the names of the frames before it. `None`
/// for a frame not yet defined then.
#[must_use]
pub fn frames_labels_at(camera: &Camera, lesson: &Lesson, tick: u64) -> Vec<Option<[DVec3; 4]>> {
    let poses: Vec<Option<Pose>> = (0..lesson.frames.len()).map(|i| lesson.world_pose(i, tick)).collect();
    let letters: Vec<Option<[DVec3; 3]>> = poses.iter().map(|p| p.map(|pose| frame_letters(camera, pose))).collect();
    // Every label drawn, but the names: what each name keeps clear of, with the names placed.
    let mut placed: Vec<(DVec3, String)> =
        world_labels(camera, lesson).into_iter().map(|(_, words, at)| (at, words)).collect();
    for (i, frame) in lesson.frames.iter().enumerate() {
        if let (Some(l), false) = (letters[i], frame.drawn.plain) {
            placed.extend(l.into_iter().zip(["x", "y", "z"]).map(|(at, w)| (at, w.to_owned())));
        }
    }
    // Every arrow drawn, as segments in the world: the world's axes and every frame's.
    let mut segments: Vec<(DVec3, DVec3)> = world_labels(camera, lesson)
        .into_iter()
        .map(|(axis, _, _)| (DVec3::ZERO, axis * style::WORLD_AXIS_LENGTH))
        .collect();
    for pose in poses.iter().flatten() {
        segments.extend(crate::math::BODY_AXES.map(|a| (pose.p, pose.p + crate::math::local_to_world(pose.q, a))));
    }
    // The lesson's own words, where it put them.
    let shown = |l: &&crate::model::SceneLabel| l.tick <= tick && l.until.is_none_or(|until| until > tick);
    placed.extend(lesson.labels.iter().filter(shown).map(|l| (l.position, l.text.clone())));
    // The names of the vectors not drawn from a frame's origin, which are placed on their own.
    for (index, vector) in lesson.vectors.iter().enumerate().filter(|(_, v)| v.drawn_at(tick) && !v.drawn.plain) {
        let Some((base, v)) = lesson.vector_in_world(index, tick) else { continue };
        if poses.iter().flatten().any(|pose| pose.p.distance(base) < FROM_ORIGIN) {
            continue;
        }
        placed.push((vector_label(camera, base, v, &vector.name, &[]), vector.name.clone()));
        segments.push((base, base + v));
    }
    let mut out = vec![None; lesson.frames.len()];
    for (i, frame) in lesson.frames.iter().enumerate() {
        let (Some(pose), Some(l)) = (poses[i], letters[i]) else { continue };
        let axes = crate::math::BODY_AXES.map(|axis| crate::math::local_to_world(pose.q, axis));
        let arrows: Vec<DVec3> = axes.iter().copied().chain(vectors_from(lesson, pose.p, tick)).collect();
        let avoid: Vec<(DVec3, &str)> = placed.iter().map(|(at, w)| (*at, w.as_str())).collect();
        let name = camera.label_between(pose.p, &arrows, &segments, &avoid, &frame.name);
        placed.push((name, frame.name.clone()));
        out[i] = Some([l[0], l[1], l[2], name]);
    }
    out
}

/// The vectors of `lesson` drawn at `tick` from the point `origin`, as directions in the world.
fn vectors_from(lesson: &Lesson, origin: DVec3, tick: u64) -> Vec<DVec3> {
    (0..lesson.vectors.len())
        .filter(|&index| lesson.vectors[index].drawn_at(tick))
        .filter_map(|index| lesson.vector_in_world(index, tick))
        .filter_map(|(base, v)| (base.distance(origin) < FROM_ORIGIN).then_some(v))
        .collect()
}

/// Where the labels of frame `index` of `lesson` are drawn at `tick` ([`frames_labels_at`]).
#[must_use]
pub fn frame_labels_at(camera: &Camera, lesson: &Lesson, index: usize, tick: u64) -> Option<[DVec3; 4]> {
    frames_labels_at(camera, lesson, tick)[index]
}

/// How nearly a `view from` direction must lie along a world axis for the axis to be seen
/// end-on: the cosine of the angle between them (about 18°).
const END_ON: f64 = 0.95;

/// How near a frame's origin a vector's base is to count as drawn from it.
pub const FROM_ORIGIN: f64 = 0.05;

/// The world's axes a lesson draws ([`world_axes_drawn`]), each with its label's words
/// (`world X`, …) and where `camera` sees the label: past the axis's head.
#[must_use]
pub fn world_labels(camera: &Camera, lesson: &Lesson) -> Vec<(DVec3, String, DVec3)> {
    [DVec3::X, DVec3::Y, DVec3::Z]
        .into_iter()
        .zip(["X", "Y", "Z"])
        .zip(world_axes_drawn(lesson))
        .filter(|(_, drawn)| *drawn)
        .map(|((axis, name), _)| {
            let words = format!("world {name}");
            let at = camera.label_beyond(axis * style::WORLD_AXIS_LENGTH, axis, &words);
            (axis, words, at)
        })
        .collect()
}

/// Whether two boxes on the screen, `(left, top, right, bottom)`, overlap.
fn overlap(a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Where the name `name` of a vector `v` drawn from `base`, both in the world, is drawn, as
/// `camera` sees it: past its head, and further out along it if that is where one of the labels
/// `avoid` (points and words) is, up to [`MOST_SLIDE`] pixels further.
#[must_use]
pub fn vector_label(camera: &Camera, base: DVec3, v: DVec3, name: &str, avoid: &[(DVec3, &str)]) -> DVec3 {
    let tip = base + v;
    let toward = camera.screen_direction(tip, v).unwrap_or((0.0, 1.0));
    let boxes: Vec<_> = avoid.iter().filter_map(|(at, words)| label_rect(camera, *at, words)).collect();
    let clear =
        |anchor: &DVec3| label_rect(camera, *anchor, name).is_none_or(|own| !boxes.iter().any(|b| overlap(own, *b)));
    // Out along it in steps; where none is clear, where it would be anyway.
    let slides = std::iter::successors(Some(0.0), |slide| Some(slide + SLIDE_STEP)).take_while(|s| *s <= MOST_SLIDE);
    slides
        .map(|slide| camera.label_toward_by(tip, toward, name, slide))
        .find(clear)
        .unwrap_or_else(|| camera.label_toward_by(tip, toward, name, 0.0))
}

/// How much further out along its arrow a vector's name may slide, in pixels, to clear a
/// frame's labels, and in what steps.
const MOST_SLIDE: f64 = 40.0;
const SLIDE_STEP: f64 = 4.0;

/// Where the name of vector `index` of `lesson` is drawn at `tick` ([`vector_label`]), as
/// `camera` sees it: clear of the labels of a frame whose origin it is drawn from, `frames`
/// being where every frame's labels are then ([`frames_labels_at`]). `None` where it is not
/// drawn.
#[must_use]
pub fn vector_label_at(
    camera: &Camera,
    lesson: &Lesson,
    index: usize,
    tick: u64,
    frames: &[Option<[DVec3; 4]>],
) -> Option<DVec3> {
    let vector = &lesson.vectors[index];
    if !vector.drawn_at(tick) {
        return None;
    }
    let (base, v) = lesson.vector_in_world(index, tick)?;
    let mut avoid: Vec<(DVec3, &str)> = Vec::new();
    for (frame, track) in lesson.frames.iter().enumerate() {
        let at_base = lesson.world_pose(frame, tick).is_some_and(|pose| pose.p.distance(base) < FROM_ORIGIN);
        if let Some(labels) = frames.get(frame).copied().flatten().filter(|_| at_base) {
            let words = ["x", "y", "z", track.name.as_str()];
            avoid.extend(labels.into_iter().zip(words));
        }
    }
    Some(vector_label(camera, base, v, &vector.name, &avoid))
}

/// The box, on the screen of `camera`'s view, that the label `words` anchored at `anchor` is
/// drawn in: left, top, right, bottom, in pixels; `None` behind the eye.
#[must_use]
pub fn label_rect(camera: &Camera, anchor: DVec3, words: &str) -> Option<(f64, f64, f64, f64)> {
    let (x, y) = camera.project(anchor, camera.pixels())?;
    let (width, height) = label_box(words);
    Some((x - width / 2.0, y + LABEL_DROP, x + width / 2.0, y + LABEL_DROP + height))
}

/// Whether the segment from `a` to `b` (on the screen, in pixels) runs through the box
/// `(left, top, right, bottom)`.
#[must_use]
pub fn crosses(a: (f64, f64), b: (f64, f64), (left, top, right, bottom): (f64, f64, f64, f64)) -> bool {
    // Clipped against each side in turn (Liang and Barsky): what is left is inside.
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
    for (p, q) in [(-dx, a.0 - left), (dx, right - a.0), (-dy, a.1 - top), (dy, bottom - a.1)] {
        if p.abs() < 1e-12 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 { enter = enter.max(t) } else { leave = leave.min(t) }
        }
    }
    enter <= leave
}

/// The camera of a lesson: its `view` (straight down, from the front or the side, or from a
/// direction), or, by default, from the front right and a little above: from (1, −1.6, 0.9).
/// Either way it looks at the middle of what the lesson draws (unless told otherwise), far
/// enough back that all of it is in view at every step's end: the world's axes and their
/// labels, each frame's axes, each vector from base to tip, each `label`.
///
/// This is the camera of a lesson's page ([`page_aspect`]), which labels are placed for and
/// `check` measures: what a student sees.
#[must_use]
pub fn camera(lesson: &Lesson) -> Camera {
    camera_in(lesson, page_aspect(lesson), PAGE_HEIGHT)
}

/// The camera of a lesson as the viewer's layout draws it: as [`camera`] places it, further back
/// for its narrower scene.
#[must_use]
pub fn viewer_camera(lesson: &Lesson) -> Camera {
    let height = if style::plot_views(lesson) == 0 { VIEWER_HEIGHT.1 } else { VIEWER_HEIGHT.0 };
    camera_in(lesson, viewer_aspect(lesson), height)
}

/// The camera of a lesson, as [`camera`] places it, for a view `aspect` as wide as it is high
/// and `height` pixels high.
#[must_use]
pub fn camera_in(lesson: &Lesson, aspect: f64, height: f64) -> Camera {
    let points = drawn_points(lesson);
    let (low, high) =
        points.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let middle = (low + high) / 2.0;
    let view = lesson.view;
    let eye_from = |direction: DVec3, up: DVec3| {
        // Far enough that every point is inside the field of view, with a margin.
        let direction = direction.normalize();
        let right = direction.cross(up).normalize();
        let screen_up = right.cross(direction);
        // Unless told where to look, at the middle of what is drawn as the screen shows it, so
        // that it fills the view evenly, not at the middle of its box in the scene.
        let centred = || {
            let span = |axis: DVec3| {
                let (low, high) = points
                    .iter()
                    .map(|p| (*p - middle).dot(axis))
                    .fold((f64::MAX, f64::MIN), |(low, high), d| (low.min(d), high.max(d)));
                (low + high) / 2.0
            };
            middle + right * span(right) + screen_up * span(screen_up)
        };
        let target = view.and_then(|v| v.target).unwrap_or_else(centred);
        let half = (FIELD_OF_VIEW / 2.0).tan();
        let back = points
            .iter()
            .map(|p| {
                let r = *p - target;
                let across = (r.dot(right).abs() / aspect).max(r.dot(screen_up).abs());
                // The point's own depth towards the eye brings it nearer.
                across / half + r.dot(-direction)
            })
            .fold(1.0, f64::max);
        (target - direction * back * 1.12, up, target)
    };
    let orthographic = view.is_some_and(|v| v.orthographic);
    let (eye, up, target) = match view.map(|v| v.eye) {
        None => eye_from(DVec3::new(-1.0, 1.6, -0.9), DVec3::Z),
        Some(Eye::Top) => eye_from(-DVec3::Z, DVec3::Y),
        Some(Eye::Front) => eye_from(DVec3::Y, DVec3::Z),
        Some(Eye::Side) => eye_from(-DVec3::X, DVec3::Z),
        // From that direction, as near as keeps everything in view.
        Some(Eye::From(direction)) => {
            let looking = -direction.normalize_or(DVec3::new(1.0, -1.6, 0.9));
            eye_from(looking, if looking.cross(DVec3::Z).length() < 1e-6 { DVec3::Y } else { DVec3::Z })
        }
    };
    let camera = Camera { eye, target, up, orthographic: None, depth: 0.0, aspect, height };
    if !orthographic {
        return camera;
    }
    // Everything in view around the target, with a margin for the labels.
    let (forward, right, screen_up) = camera.basis();
    let half = |axis: DVec3| 1.15 * points.iter().map(|p| (*p - target).dot(axis).abs()).fold(0.5, f64::max);
    Camera { orthographic: Some((half(right), half(screen_up))), depth: half(forward), ..camera }
}

/// The camera an orthographic view of `lesson` is drawn through; `None` in perspective.
#[must_use]
pub fn orthographic(lesson: &Lesson) -> Option<Pinhole> {
    lesson.view.is_some_and(|v| v.orthographic).then(|| camera(lesson).pinhole()).flatten()
}

/// The world axes a lesson draws: none after `hide world axes`, and not the one its `view` looks
/// straight or nearly along, which would be a point or a stub under its own label. `[X, Y, Z]`.
#[must_use]
pub fn world_axes_drawn(lesson: &Lesson) -> [bool; 3] {
    if lesson.world_axes_hidden {
        return [false; 3];
    }
    match lesson.view.map(|v| v.eye) {
        Some(Eye::Side) => [false, true, true],
        Some(Eye::Front) => [true, false, true],
        Some(Eye::Top) => [true, true, false],
        None => [true; 3],
        // Nor one seen so nearly end-on that it is a stub under its label.
        Some(Eye::From(direction)) => {
            let along = direction.normalize_or_zero();
            [DVec3::X, DVec3::Y, DVec3::Z].map(|axis| along.dot(axis).abs() < END_ON)
        }
    }
}

/// Every point the lesson draws something at, at the end of each of its steps.
fn drawn_points(lesson: &Lesson) -> Vec<DVec3> {
    let reach = style::WORLD_LABEL_AT;
    let drawn = world_axes_drawn(lesson);
    let mut points: Vec<DVec3> = [DVec3::X, DVec3::Y, DVec3::Z]
        .into_iter()
        .zip(drawn)
        .filter(|(_, d)| *d)
        .map(|(axis, _)| axis * reach)
        .collect();
    if !lesson.world_axes_hidden {
        points.push(DVec3::ZERO);
    }
    for step in &lesson.steps {
        let end = lesson.ticks_of_step(step.index).end - 1;
        let poses: Vec<Option<Pose>> = (0..step.frames.len()).map(|f| lesson.world_pose(f, end)).collect();
        for pose in poses.iter().flatten() {
            points.push(pose.p);
            points.extend(style::frame_label_points(*pose));
        }
        for (vector, state) in lesson.vectors.iter().zip(&step.vectors).filter(|(v, _)| v.drawn_at(end)) {
            let holder = vector
                .frame
                .as_ref()
                .and_then(|f| lesson.frames.iter().position(|t| &t.name == f))
                .and_then(|f| poses.get(f).copied().flatten())
                .unwrap_or(Pose::IDENTITY);
            let (base, label) = style::vector_in_world(holder, vector.origin, state.value);
            points.extend([base, label]);
        }
    }
    points.extend(lesson.labels.iter().map(|l| l.position));
    // A lesson that draws nothing yet is looked at around the origin.
    if points.is_empty() {
        points.push(DVec3::ZERO);
    }
    points
}

impl Camera {
    /// Its forward, right and up directions.
    fn basis(&self) -> (DVec3, DVec3, DVec3) {
        let forward = (self.target - self.eye).normalize();
        let right = forward.cross(self.up).normalize();
        (forward, right, right.cross(forward))
    }

    /// Where `point` lands in a view of `width` × `height` pixels, from its top left; `None`
    /// behind the eye.
    #[must_use]
    pub fn project(&self, point: DVec3, (width, height): (f64, f64)) -> Option<(f64, f64)> {
        let (forward, right, up) = self.basis();
        if let Some((half_width, half_height)) = self.orthographic {
            let shown = self.shown_height(half_width, half_height);
            let scale = height / shown;
            let relative = point - self.target;
            return Some((width / 2.0 + relative.dot(right) * scale, height / 2.0 - relative.dot(up) * scale));
        }
        let relative = point - self.eye;
        let depth = relative.dot(forward);
        if depth <= 1e-6 {
            return None;
        }
        let scale = height / 2.0 / (FIELD_OF_VIEW / 2.0).tan() / depth;
        Some((width / 2.0 + relative.dot(right) * scale, height / 2.0 - relative.dot(up) * scale))
    }

    /// How big the view it is drawn for is, in pixels: as a lesson's page draws it.
    #[must_use]
    pub fn pixels(&self) -> (f64, f64) {
        (self.height * self.aspect, self.height)
    }

    /// How high, in the scene's units, an orthographic view of these half sizes is shown, as a
    /// lesson's page shows it: its height holds the image's, or its width over the narrowest
    /// its bounds are fit to ([`PAGE_FIT`]).
    fn shown_height(&self, half_width: f64, half_height: f64) -> f64 {
        (2.0 * half_height).max(2.0 * half_width / (self.aspect * PAGE_FIT))
    }

    /// Where `point` lands in the view ([`Camera::pixels`]), and how many pixels a unit of the
    /// scene spans across the screen there; `None` behind the eye.
    fn scale_at(&self, point: DVec3) -> Option<((f64, f64), f64)> {
        let at = self.project(point, self.pixels())?;
        let height = self.pixels().1;
        let scale = match self.orthographic {
            Some((half_width, half_height)) => height / self.shown_height(half_width, half_height),
            None => height / 2.0 / (FIELD_OF_VIEW / 2.0).tan() / (point - self.eye).dot(self.basis().0),
        };
        Some((at, scale))
    }

    /// Which way an arrow that ends at `tip`, pointing along `along`, points on the screen: a
    /// unit direction, x right and y down; `None` for one seen end-on (or of no length).
    #[must_use]
    pub fn screen_direction(&self, tip: DVec3, along: DVec3) -> Option<(f64, f64)> {
        let along = along.try_normalize()?;
        let ((x, y), scale) = self.scale_at(tip)?;
        let (bx, by) = self.project(tip - along * (4.0 / scale), self.pixels())?;
        let (dx, dy) = (x - bx, y - by);
        let length = dx.hypot(dy);
        // Less than a pixel across for four along: seen end-on, or nearly.
        (length > 1.0).then(|| (dx / length, dy / length))
    }

    /// Where to put the point of a label of `words` so that its box, as the viewer draws it
    /// ([`label_box`]), lies on the screen just off `point`, `toward` a screen direction (x right,
    /// y down, of unit length): beside it, not on it.
    #[must_use]
    pub fn label_toward(&self, point: DVec3, toward: (f64, f64), words: &str) -> DVec3 {
        self.label_toward_by(point, toward, words, 0.0)
    }

    /// [`Camera::label_toward`], `further` pixels further out.
    #[must_use]
    pub fn label_toward_by(&self, point: DVec3, toward: (f64, f64), words: &str, further: f64) -> DVec3 {
        let Some((_, scale)) = self.scale_at(point) else { return point };
        let (width, height) = label_box(words);
        // The box's centre, as far along `toward` as its own half extent that way, and a gap.
        let reach = further + LABEL_GAP + (toward.0.abs() * width + toward.1.abs() * height) / 2.0;
        let centre = (toward.0 * reach, toward.1 * reach);
        // Its point, above the centre by as much as the viewer puts the box below it.
        let (dx, dy) = (centre.0, centre.1 - LABEL_DROP - height / 2.0);
        let (_, right, up) = self.basis();
        point + right * (dx / scale) - up * (dy / scale)
    }

    /// Where to put the point of the label `words` of an arrow that ends at `tip`, pointing
    /// along `along`: past its head on the screen, so that neither covers the other. An arrow
    /// seen end-on has its label below its tip.
    #[must_use]
    pub fn label_beyond(&self, tip: DVec3, along: DVec3, words: &str) -> DVec3 {
        self.label_toward(tip, self.screen_direction(tip, along).unwrap_or((0.0, 1.0)), words)
    }

    /// Where to put the point of a frame's name `words`, beside its origin `origin`: on the
    /// screen, below it, unless its box would lie on one of the `arrows` drawn from the origin
    /// (directions in the world: its axes, and vectors), on one of the `others` (segments in the
    /// world: other arrows) or on one of the labels `avoid`; then the first of the diagonals
    /// below, the sides, the diagonals above and above where it lies clear; then the same, a
    /// little further out, and further; if none is clear, the direction furthest from the
    /// arrows.
    #[must_use]
    pub fn label_between(
        &self,
        origin: DVec3,
        arrows: &[DVec3],
        others: &[(DVec3, DVec3)],
        avoid: &[(DVec3, &str)],
        words: &str,
    ) -> DVec3 {
        let pixels = self.pixels();
        let segments: Vec<((f64, f64), (f64, f64))> = arrows
            .iter()
            .map(|arrow| (origin, origin + *arrow))
            .chain(others.iter().copied())
            .filter_map(|(a, b)| Some((self.project(a, pixels)?, self.project(b, pixels)?)))
            .collect();
        let boxes: Vec<_> = avoid.iter().filter_map(|(at, w)| label_rect(self, *at, w)).collect();
        let clear = |anchor: DVec3| {
            let Some(own @ (l, t, r, b)) = label_rect(self, anchor, words) else { return false };
            let inner = (l + NAME_MARGIN, t + NAME_MARGIN, r - NAME_MARGIN, b - NAME_MARGIN);
            segments.iter().all(|(a, z)| !crosses(*a, *z, inner)) && !boxes.iter().any(|other| overlap(own, *other))
        };
        // Below first, then the diagonals below, the sides, the diagonals above, above.
        let candidates = [90.0_f64, 45.0, 135.0, 0.0, 180.0, -45.0, -135.0, -90.0].map(|deg: f64| {
            let r = deg.to_radians();
            (r.cos(), r.sin())
        });
        for further in [0.0, NAME_FURTHER, 2.0 * NAME_FURTHER] {
            for toward in candidates {
                let anchor = self.label_toward_by(origin, toward, words, further);
                if clear(anchor) {
                    return anchor;
                }
            }
        }
        let drawn: Vec<(f64, f64)> =
            arrows.iter().filter_map(|arrow| self.screen_direction(origin + *arrow, *arrow)).collect();
        let clearance =
            |(x, y): (f64, f64)| drawn.iter().map(|(ax, ay)| (x * ax + y * ay).acos()).fold(f64::MAX, f64::min);
        let best = candidates
            .into_iter()
            .fold((0.0, 1.0), |best, c| if clearance(c) > clearance(best) + 1e-9 { c } else { best });
        self.label_toward(origin, best, words)
    }

    /// The camera an orthographic view is drawn through, [`FAR`] sizes of the scene back along
    /// the eye's direction, its image just holding what the view shows; `None` in perspective.
    #[must_use]
    pub fn pinhole(&self) -> Option<Pinhole> {
        let (half_width, half_height) = self.orthographic?;
        let (forward, right, up) = self.basis();
        // Far beyond the scene's depth as well as its breadth, so that nothing is behind it and
        // the nearest and farthest differ in scale by a thousandth at most.
        let distance = FAR * half_width.hypot(half_height).max(self.depth);
        let pixels_per_unit = IMAGE_PIXELS / (2.0 * half_width.max(half_height));
        Some(Pinhole {
            position: self.target - forward * distance,
            axes: [right, -up, forward],
            focal_length: pixels_per_unit * distance,
            resolution: ((2.0 * half_width * pixels_per_unit).round(), (2.0 * half_height * pixels_per_unit).round()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A camera 10 back along −y, looking at the origin, z up, in perspective.
    fn facing_y() -> Camera {
        Camera {
            eye: DVec3::new(0.0, -10.0, 0.0),
            target: DVec3::ZERO,
            up: DVec3::Z,
            orthographic: None,
            depth: 0.0,
            aspect: 1.0,
            height: PAGE_HEIGHT,
        }
    }

    #[test]
    fn the_target_is_in_the_middle_and_up_is_up() {
        let camera = facing_y();
        let size = (800.0, 600.0);
        assert_eq!(camera.project(DVec3::ZERO, size), Some((400.0, 300.0)));
        let (x, y) = camera.project(DVec3::new(1.0, 0.0, 1.0), size).unwrap();
        assert!(x > 400.0 && y < 300.0, "right and up: {x}, {y}");
        assert_eq!(camera.project(DVec3::new(0.0, -20.0, 0.0), size), None, "behind the eye");
        // At distance d a unit spans h / (2 d tan(fov/2)) pixels.
        let expected = 300.0 / 10.0 / (FIELD_OF_VIEW / 2.0).tan();
        assert!((x - 400.0 - expected).abs() < 1e-9);
    }

    /// The box a label at `anchor` is drawn in, on the screen: left, top, right, bottom.
    fn drawn_box(camera: &Camera, anchor: DVec3, words: &str) -> (f64, f64, f64, f64) {
        let (x, y) = camera.project(anchor, camera.pixels()).unwrap();
        let (width, height) = label_box(words);
        (x - width / 2.0, y + LABEL_DROP, x + width / 2.0, y + LABEL_DROP + height)
    }

    #[test]
    fn a_label_is_drawn_past_its_arrow_s_head_whichever_way_it_points() {
        for orthographic in [None, Some((4.0, 4.0))] {
            let camera = Camera { orthographic, depth: 1.0, ..facing_y() };
            for k in 0..24 {
                let angle = f64::from(k) * std::f64::consts::TAU / 24.0;
                // In the screen's plane, and tilted towards the eye.
                for along in [DVec3::new(angle.cos(), 0.0, angle.sin()), DVec3::new(angle.cos(), -0.7, angle.sin())] {
                    let base = DVec3::new(0.5, 0.0, -0.3);
                    let tip = base + along;
                    let words = "p_world";
                    let (left, top, right, bottom) = drawn_box(&camera, camera.label_beyond(tip, along, words), words);
                    let (tx, ty) = camera.project(tip, camera.pixels()).unwrap();
                    let (bx, by) = camera.project(base, camera.pixels()).unwrap();
                    let d = ((tx - bx), (ty - by));
                    let length = d.0.hypot(d.1);
                    let d = (d.0 / length, d.1 / length);
                    // Every corner of the box is at least the gap past the tip, along the arrow.
                    for (x, y) in [(left, top), (right, top), (left, bottom), (right, bottom)] {
                        let past = (x - tx) * d.0 + (y - ty) * d.1;
                        assert!(
                            past >= LABEL_GAP - 1e-6,
                            "{along:?} {orthographic:?}: a corner {past} px past the tip"
                        );
                    }
                }
            }
            // Seen end-on, below its tip.
            let tip = DVec3::new(0.3, -1.0, 0.2);
            let (_, top, _, _) = drawn_box(&camera, camera.label_beyond(tip, -DVec3::Y, "v"), "v");
            assert!(top > camera.project(tip, camera.pixels()).unwrap().1, "below the tip");
        }
    }

    #[test]
    fn a_vector_s_name_slides_out_along_it_to_clear_a_label_where_it_would_be() {
        let camera = facing_y();
        let (base, v) = (DVec3::ZERO, DVec3::X);
        let free = vector_label(&camera, base, v, "p", &[]);
        let slid = vector_label(&camera, base, v, "p", &[(free, "y")]);
        let (a, b) = (camera.project(free, camera.pixels()).unwrap(), camera.project(slid, camera.pixels()).unwrap());
        assert!(b.0 > a.0 && (b.1 - a.1).abs() < 1e-6, "further out along the arrow: {a:?} {b:?}");
        let (l, t, r, bottom) = label_rect(&camera, slid, "p").unwrap();
        let (l2, t2, r2, b2) = label_rect(&camera, free, "y").unwrap();
        assert!(r <= l2 || r2 <= l || bottom <= t2 || b2 <= t, "clear of it");
        // Nothing in the way: where it would be anyway.
        assert_eq!(vector_label(&camera, base, v, "p", &[(DVec3::new(0.0, 0.0, 3.0), "y")]), free);
    }

    #[test]
    fn a_segment_crosses_a_box_it_runs_through_and_not_one_it_passes() {
        let rect = (0.0, 0.0, 10.0, 10.0);
        assert!(crosses((-5.0, 5.0), (15.0, 5.0), rect), "through");
        assert!(crosses((5.0, 5.0), (5.0, 6.0), rect), "inside");
        assert!(!crosses((-5.0, -1.0), (15.0, -1.0), rect), "above");
        assert!(!crosses((-5.0, 5.0), (-1.0, 5.0), rect), "short of it");
        assert!(crosses((-5.0, -5.0), (15.0, 15.0), rect), "diagonally");
        assert!(!crosses((-5.0, 6.0), (6.0, 17.0), rect) || crosses((-5.0, 6.0), (6.0, 17.0), (0.0, 0.0, 10.0, 10.0)));
    }

    #[test]
    fn a_frame_s_name_is_below_its_origin_unless_an_axis_points_there() {
        let camera = facing_y();
        let origin = DVec3::new(1.0, 0.0, 1.0);
        let at = camera.project(origin, camera.pixels()).unwrap();
        let placed =
            |axes: [DVec3; 3]| drawn_box(&camera, camera.label_between(origin, &axes, &[], &[], "body"), "body");
        // Lined up with the world: x right, y away, z up; below is clear.
        let (left, top, right, _) = placed([DVec3::X, DVec3::Y, DVec3::Z]);
        assert!(((left + right) / 2.0 - at.0).abs() < 1e-6 && top > at.1, "below: {left} {top}");
        // Upside down, z points down the screen, and x down and to the right: no axis runs
        // through the name's box.
        for axes in [[DVec3::X, DVec3::Y, -DVec3::Z], [DVec3::new(0.7, 0.0, -0.7), DVec3::Y, DVec3::new(0.7, 0.0, 0.7)]]
        {
            let (l, t, r, b) = placed(axes);
            let rect = (l + NAME_MARGIN, t + NAME_MARGIN, r - NAME_MARGIN, b - NAME_MARGIN);
            for axis in axes {
                let tip = camera.project(origin + axis, camera.pixels()).unwrap();
                assert!(!crosses(at, tip, rect), "{axis:?} through {rect:?}");
            }
        }
    }

    #[test]
    fn an_orthographic_view_draws_what_is_equal_as_equal_at_any_depth() {
        let source = crate::source::Source::new("t.lesson", "view front orthographic\nframe a at (-3, 0, 0)\n");
        let camera = camera(&crate::compile(&source).unwrap());
        let (half_width, half_height) = camera.orthographic.expect("orthographic");
        assert!(half_width >= 1.0 && half_height >= 1.0, "the world's axes are in view: {half_width}, {half_height}");
        let pinhole = camera.pinhole().expect("a pinhole");
        let centre = pinhole.image_point(camera.target).unwrap();
        assert!(
            (centre[0] - pinhole.resolution.0 / 2.0).abs() < 1e-6
                && (centre[1] - pinhole.resolution.1 / 2.0).abs() < 1e-6
        );
        // One unit to the right, near and far: the same place within a pixel.
        let near = pinhole.image_point(camera.target + DVec3::new(1.0, -2.0, 0.0)).unwrap();
        let far = pinhole.image_point(camera.target + DVec3::new(1.0, 2.0, 0.0)).unwrap();
        assert!((near[0] - far[0]).abs() < 1.0 && (near[1] - far[1]).abs() < 1e-6, "{near:?} {far:?}");
        assert!(near[0] > centre[0], "right is right");
        // A row of frames that runs away from the eye, deeper than it is wide: the camera stands
        // back beyond it, and the far end is drawn the size of the near within a thousandth.
        let source = crate::source::Source::new("t.lesson", "view front orthographic\nframe a at (0, 60, 0)\n");
        let deep = super::camera(&crate::compile(&source).unwrap());
        let pinhole = deep.pinhole().unwrap();
        let size = |y: f64| {
            let [a, b] = [DVec3::new(0.0, y, 0.0), DVec3::new(1.0, y, 0.0)].map(|p| pinhole.image_point(p).unwrap());
            b[0] - a[0]
        };
        assert!((size(60.0) / size(0.0) - 1.0).abs() < 2e-3, "{} {}", size(0.0), size(60.0));
        let up = pinhole.image_point(camera.target + DVec3::Z).unwrap();
        assert!(up[1] < centre[1], "up is up the image");
        // `check` measures the same picture: equal offsets, equal distances on the screen.
        let a = camera.project(camera.target + DVec3::new(1.0, -2.0, 0.0), camera.pixels()).unwrap();
        let b = camera.project(camera.target + DVec3::new(1.0, 2.0, 0.0), camera.pixels()).unwrap();
        assert_eq!(a, b);
    }
}
