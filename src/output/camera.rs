//! Where the class sees the scene from: the 3D view's eye, as the recording's layout places it,
//! and where a point of the scene lands on the screen from there (for `check`'s warnings about
//! labels too close to read).

use glam::DVec3;

use crate::model::{Eye, Lesson, Pose};
use crate::output::recording::style;

/// The viewer's vertical field of view, in radians (the 3D view's default).
pub const FIELD_OF_VIEW: f64 = 55.0 * std::f64::consts::PI / 180.0;

/// The narrowest the 3D view is drawn, its width over its height: beside the plots on a lesson's
/// page, at 1600 × 900. The eye stands back far enough for what is drawn to fit across that.
const NARROWEST: f64 = 0.9;

/// The size of the 3D view in the default layout, in pixels, at a 1400 × 900 window: what the
/// warnings measure distances on the screen against.
pub const VIEW_PIXELS: (f64, f64) = (820.0, 800.0);

/// An eye looking at a point, with a direction up the screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Where the eye is.
    pub eye: DVec3,
    /// What it looks at.
    pub target: DVec3,
    /// Up the screen.
    pub up: DVec3,
}

/// The camera of a lesson: its `view` (straight down, from the front or the side, or from a
/// direction), or, by default, from the front right and a little above: from (1, −1.6, 0.9).
/// Either way it looks at the middle of what the lesson draws (unless told otherwise), far
/// enough back that all of it is in view at every step's end: the world's axes and their
/// labels, each frame's axes, each vector from base to tip, each `label`.
#[must_use]
pub fn camera(lesson: &Lesson) -> Camera {
    let points = drawn_points(lesson);
    let (low, high) =
        points.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let middle = (low + high) / 2.0;
    let view = lesson.view;
    let target = view.and_then(|v| v.target).unwrap_or(middle);
    let eye_from = |direction: DVec3, up: DVec3| {
        // Far enough that every point is inside the field of view, with a margin.
        let direction = direction.normalize();
        let right = direction.cross(up).normalize();
        let screen_up = right.cross(direction);
        let half = (FIELD_OF_VIEW / 2.0).tan();
        let back = points
            .iter()
            .map(|p| {
                let r = *p - target;
                let across = (r.dot(right).abs() / NARROWEST).max(r.dot(screen_up).abs());
                // The point's own depth towards the eye brings it nearer.
                across / half + r.dot(-direction)
            })
            .fold(1.0, f64::max);
        (target - direction * back * 1.12, up)
    };
    let (eye, up) = match view.map(|v| v.eye) {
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
    Camera { eye, target, up }
}

/// The world axes a lesson draws: not the one its `view` looks straight along, which would be a
/// point under its own label. `[X, Y, Z]`.
#[must_use]
pub fn world_axes_drawn(lesson: &Lesson) -> [bool; 3] {
    match lesson.view.map(|v| v.eye) {
        Some(Eye::Side) => [false, true, true],
        Some(Eye::Front) => [true, false, true],
        Some(Eye::Top) => [true, true, false],
        None | Some(Eye::From(_)) => [true; 3],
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
    points.push(DVec3::ZERO);
    for step in &lesson.steps {
        let end = lesson.ticks_of_step(step.index).end - 1;
        let poses: Vec<Option<Pose>> = (0..step.frames.len()).map(|f| lesson.world_pose(f, end)).collect();
        for pose in poses.iter().flatten() {
            points.push(pose.p);
            points.extend(crate::math::BODY_AXES.map(|axis| pose.carry(axis * style::FRAME_LABEL_AT)));
        }
        for (vector, state) in lesson.vectors.iter().zip(&step.vectors) {
            let holder = vector
                .frame
                .as_ref()
                .and_then(|f| lesson.frames.iter().position(|t| &t.name == f))
                .and_then(|f| poses.get(f).copied().flatten())
                .unwrap_or(Pose::IDENTITY);
            let base = holder.carry(vector.origin);
            let direction = crate::math::local_to_world(holder.q, state.value);
            points.extend([base, style::vector_label_at(base, direction)]);
        }
    }
    points.extend(lesson.labels.iter().map(|l| l.position));
    points
}

impl Camera {
    /// Where `point` lands in a view of `width` × `height` pixels, from its top left; `None`
    /// behind the eye.
    #[must_use]
    pub fn project(&self, point: DVec3, (width, height): (f64, f64)) -> Option<(f64, f64)> {
        let forward = (self.target - self.eye).normalize();
        let right = forward.cross(self.up).normalize();
        let up = right.cross(forward);
        let relative = point - self.eye;
        let depth = relative.dot(forward);
        if depth <= 1e-6 {
            return None;
        }
        let scale = height / 2.0 / (FIELD_OF_VIEW / 2.0).tan() / depth;
        Some((width / 2.0 + relative.dot(right) * scale, height / 2.0 - relative.dot(up) * scale))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_is_in_the_middle_and_up_is_up() {
        let camera = Camera { eye: DVec3::new(0.0, -10.0, 0.0), target: DVec3::ZERO, up: DVec3::Z };
        let size = (800.0, 600.0);
        assert_eq!(camera.project(DVec3::ZERO, size), Some((400.0, 300.0)));
        let (x, y) = camera.project(DVec3::new(1.0, 0.0, 1.0), size).unwrap();
        assert!(x > 400.0 && y < 300.0, "right and up: {x}, {y}");
        assert_eq!(camera.project(DVec3::new(0.0, -20.0, 0.0), size), None, "behind the eye");
        // At distance d a unit spans h / (2 d tan(fov/2)) pixels.
        let expected = 300.0 / 10.0 / (FIELD_OF_VIEW / 2.0).tan();
        assert!((x - 400.0 - expected).abs() < 1e-9);
    }
}
