//! Motions: every rotation, multiplication and interpolation sampled over animation frames, and
//! the paths and plots they leave.

use glam::{DQuat, DVec3};

use super::expr::{order_of, sequence_of};
use super::{DEGREES_PER_FRAME, Entity, Evaluator, MAX_DRIFT_STEPS, MAX_PATH_POINTS, MAX_TICKS, Result, last};
use crate::ast::{EulerOrder, Expr, Method, Name, Plotted, Rotation, Space};
use crate::error::{Error, ErrorKind};
use crate::lesson::{FrameTrack, PlotTrack, Sample, Strip, Tracer};
use crate::math::{self, drift, euler};
use crate::value::Value;

impl Evaluator<'_> {
    /// Reserves `count` more ticks, returning the last.
    pub(super) fn next_ticks(&self, span: crate::source::Span, count: u64) -> Result<u64> {
        let last = self.tick.saturating_add(count);
        if last >= MAX_TICKS {
            return Err(Error::new(span, ErrorKind::TooManyFrames { max: MAX_TICKS }));
        }
        Ok(last)
    }

    /// `frames N`, or `default` frames if absent.
    fn frame_count(&self, frames: Option<&Expr>, default: f64) -> Result<u64> {
        let Some(expr) = frames else {
            return Ok(default.ceil().clamp(1.0, MAX_TICKS as f64) as u64);
        };
        let found = self.number(expr)?;
        if found.fract() != 0.0 || found < 1.0 || found >= MAX_TICKS as f64 {
            return Err(Error::new(expr.span, ErrorKind::FrameCount { max: MAX_TICKS - 1, found }));
        }
        Ok(found as u64)
    }

    /// Frames for turning by `angle` radians, by default one per [`DEGREES_PER_FRAME`].
    fn frames_for_angle(&self, frames: Option<&Expr>, angle: f64) -> Result<u64> {
        self.frame_count(frames, angle.to_degrees().abs() / DEGREES_PER_FRAME)
    }

    pub(super) fn rotate(&mut self, target: &Name, how: &Rotation, frames: Option<&Expr>) -> Result<()> {
        let entity = self.lookup(target, "frame or vector")?;
        match (entity, how) {
            (Entity::Frame(index), Rotation::Axis { space, axis, angle }) => {
                let axis_value = self.axis_value(axis)?;
                let angle_rad = self.angle(angle)?;
                let count = self.frames_for_angle(frames, angle_rad)?;
                let start = last(&self.frames[index].samples);
                let axis_in_world = match space {
                    Space::Global => axis_value,
                    Space::Local | Space::LocalRight => math::local_to_world(start, axis_value),
                };
                let end = match space {
                    Space::Global => math::rotate_global(start, axis_value, angle_rad),
                    Space::Local => math::rotate_local(start, axis_value, angle_rad),
                    Space::LocalRight => math::rotate_local_right(start, axis_value, angle_rad),
                }
                .map_err(|e| Error::new(axis.span, e.into()))?;
                let turn = |t: f64| math::rotate_global(start, axis_in_world, angle_rad * t).unwrap_or(start);
                self.animate_frame(index, angle.span, count, turn, end)
            }
            (Entity::Frame(index), Rotation::By { quaternion, right }) => {
                let g = self.unit_quat(quaternion)?;
                let count = self.frames_for_angle(frames, math::rotation_angle_between(DQuat::IDENTITY, g))?;
                let start = last(&self.frames[index].samples);
                let partial = |t: f64| math::slerp(DQuat::IDENTITY, g, t);
                if *right {
                    self.animate_frame(index, quaternion.span, count, |t| start * partial(t), start * g)
                } else {
                    self.animate_frame(index, quaternion.span, count, |t| partial(t) * start, g * start)
                }
            }
            (Entity::Vector(index), Rotation::Axis { space: Space::Global, axis, angle }) => {
                let axis_value = self.axis_value(axis)?;
                let angle_rad = self.angle(angle)?;
                let count = self.frames_for_angle(frames, angle_rad)?;
                let start = last(&self.vectors[index].samples);
                let at = |t: f64| math::rodrigues(axis_value, angle_rad * t, start);
                let g =
                    math::quat_from_axis_angle(axis_value, angle_rad).map_err(|e| Error::new(axis.span, e.into()))?;
                self.animate_vector(index, angle.span, count, at, math::sandwich(g, start))
            }
            (Entity::Vector(_), Rotation::Axis { .. }) => {
                Err(Error::new(target.span, ErrorKind::LocalAxisOfVector(target.text.clone())))
            }
            (Entity::Vector(index), Rotation::By { quaternion, .. }) => {
                let g = self.unit_quat(quaternion)?;
                let count = self.frames_for_angle(frames, math::rotation_angle_between(DQuat::IDENTITY, g))?;
                let start = last(&self.vectors[index].samples);
                let at = |t: f64| math::sandwich(math::slerp(DQuat::IDENTITY, g, t), start);
                self.animate_vector(index, quaternion.span, count, at, math::sandwich(g, start))
            }
            (other, _) => Err(super::wrong_kind(target, other, "frame or vector")),
        }
    }

    /// `v ← w v` with both read as complex numbers of the XY plane: `w = r e^{iφ}` turns the
    /// point by φ and scales it by r, which the animation does gradually.
    pub(super) fn multiply(&mut self, target: &Name, by: &Expr, frames: Option<&Expr>) -> Result<()> {
        let index = self.vector(target)?;
        let start = last(&self.vectors[index].samples);
        if start.z.abs() > 1e-12 {
            return Err(Error::new(target.span, ErrorKind::NotInPlane(target.text.clone())));
        }
        let w = self.quat_value(by)?;
        if w.y.abs() > 1e-12 || w.z.abs() > 1e-12 {
            return Err(Error::new(by.span, ErrorKind::NotComplex));
        }
        let (r, phi) = (w.w.hypot(w.x), w.x.atan2(w.w));
        let count = self.frames_for_angle(frames, phi)?;
        let times = |t: f64| {
            let (scale, turn) = (r.powf(t), phi * t);
            let (sin, cos) = turn.sin_cos();
            DVec3::new(scale * (cos * start.x - sin * start.y), scale * (sin * start.x + cos * start.y), 0.0)
        };
        let end = DVec3::new(w.w * start.x - w.x * start.y, w.x * start.x + w.w * start.y, 0.0);
        self.animate_vector(index, by.span, count, times, end)
    }

    /// Three turns, one after the other, each about a world axis (extrinsic) or about the
    /// body's axis as it points then, mapped into the world and left-multiplied (intrinsic).
    pub(super) fn euler(
        &mut self,
        frame: &Name,
        order: EulerOrder,
        sequence: &Name,
        angles: &Expr,
        frames: Option<&Expr>,
    ) -> Result<()> {
        let index = self.frame(frame)?;
        let sequence = sequence_of(sequence)?;
        let angles_value = match self.value(angles)? {
            Value::Angles(a) => a,
            other => {
                return Err(Error::new(angles.span, ErrorKind::Type { expected: "three angles", found: other.kind() }));
            }
        };
        let order = order_of(order);
        for (&axis, &angle) in sequence.0.iter().zip(&angles_value) {
            let start = last(&self.frames[index].samples);
            let world_axis = euler::turn_axis(order, axis, start);
            let count = self.frames_for_angle(frames, angle)?;
            let end = math::rotate_global(start, world_axis, angle).expect("a basis axis has a direction");
            let turn = |t: f64| math::rotate_global(start, world_axis, angle * t).unwrap_or(start);
            self.animate_frame(index, angles.span, count, turn, end)?;
        }
        Ok(())
    }

    pub(super) fn interpolate(
        &mut self,
        frame: &Name,
        target: &Name,
        method: &Method,
        long: bool,
        frames: Option<&Expr>,
    ) -> Result<()> {
        let index = self.frame(frame)?;
        let target_index = self.frame(target)?;
        let start = last(&self.frames[index].samples);
        let goal = last(&self.frames[target_index].samples);
        // Head for whichever of ±goal is nearer (or farther, the long way).
        let end = if long { -math::nearer(start, goal) } else { math::nearer(start, goal) };
        let arc = 2.0 * start.dot(end).clamp(-1.0, 1.0).acos();
        let count = self.frames_for_angle(frames, arc)?;
        match method {
            Method::Slerp => {
                let at = |t| if long { math::slerp_long(start, goal, t) } else { math::slerp(start, goal, t) };
                self.animate_frame(index, frame.span, count, at, end)
            }
            Method::Nlerp => self.animate_frame(index, frame.span, count, |t| math::nlerp(start, end, t), end),
            Method::Lerp => self.animate_frame(index, frame.span, count, |t| math::lerp(start, end, t), end),
            Method::Euler(sequence) => {
                let sequence = sequence_of(sequence)?;
                let from = euler::from_quat(euler::Order::Intrinsic, sequence, start);
                let to = euler::from_quat(euler::Order::Intrinsic, sequence, end);
                let at = |t: f64| {
                    let angles = [0, 1, 2].map(|i| from[i] + t * (to[i] - from[i]));
                    euler::to_quat(euler::Order::Intrinsic, sequence, angles)
                };
                let end = at(1.0);
                self.animate_frame(index, frame.span, count, at, end)
            }
        }
    }

    /// Samples a frame's motion over `count` ticks, `at(t)` for `t` in `(0, 1)` and exactly
    /// `end` at the last, and records the paths its axis tips trace and what `plot` follows.
    pub(super) fn animate_frame(
        &mut self,
        index: usize,
        span: crate::source::Span,
        count: u64,
        at: impl Fn(f64) -> DQuat,
        end: DQuat,
    ) -> Result<()> {
        let end_tick = self.next_ticks(span, count)?;
        let start_tick = self.tick;
        let first_new = self.frames[index].samples.len();
        let track = &mut self.frames[index];
        let start = last(&track.samples);
        sample_motion(&mut track.samples, start_tick, end_tick, &at, end);
        let position = track.position;
        let strips = (0..3)
            .map(|axis| Strip {
                tracer: Tracer::Axis(axis),
                points: path_parameters(count)
                    .map(|t| {
                        let q = if t == 1.0 { end } else { at(t) };
                        position + math::local_to_world(math::normalized_or_identity(q), math::BODY_AXES[axis])
                    })
                    .collect(),
            })
            .collect();
        let owner = track.name.clone();
        self.push_path(owner, start_tick, strips);
        self.motions.push((start_tick + 1, end_tick));
        self.follow(index, start, first_new);
        self.tick = end_tick;
        Ok(())
    }

    /// Appends to the plots that `plot` asked for the frame's samples from `first_new` on.
    fn follow(&mut self, index: usize, start: DQuat, first_new: usize) {
        let Some(wanted) = self.plotted.get(&index).cloned() else { return };
        let track: &FrameTrack = &self.frames[index];
        let name = track.name.clone();
        let new: Vec<Sample<DQuat>> = track.samples[first_new..].to_vec();
        for quantity in wanted {
            let (path, label) = match quantity {
                Plotted::Speed => (format!("speed/{name}"), format!("{name}: degrees turned per frame")),
                Plotted::Norm => (format!("norm/{name}"), format!("{name}: norm |q|")),
            };
            let mut previous = start;
            let samples: Vec<Sample<f64>> = new
                .iter()
                .map(|sample| {
                    let value = match quantity {
                        Plotted::Speed => math::rotation_angle_between(previous, sample.value).to_degrees(),
                        Plotted::Norm => sample.value.length(),
                    };
                    previous = sample.value;
                    Sample { tick: sample.tick, value }
                })
                .collect();
            self.plot_samples(&path, &label, samples);
        }
    }

    fn plot_samples(&mut self, path: &str, label: &str, samples: Vec<Sample<f64>>) {
        match self.plots.iter_mut().find(|p| p.path == path) {
            Some(plot) => plot.samples.extend(samples),
            None => self.plots.push(PlotTrack { path: path.to_owned(), label: label.to_owned(), samples }),
        }
    }

    pub(super) fn animate_vector(
        &mut self,
        index: usize,
        span: crate::source::Span,
        count: u64,
        at: impl Fn(f64) -> DVec3,
        end: DVec3,
    ) -> Result<()> {
        let end_tick = self.next_ticks(span, count)?;
        let start_tick = self.tick;
        let track = &mut self.vectors[index];
        sample_motion(&mut track.samples, start_tick, end_tick, &at, end);
        // A vector given in a frame's coordinates traces its path where the frame holds it.
        let (origin, frame, owner) = (track.origin, track.frame.clone(), track.name.clone());
        let (frame_q, frame_position) = match frame.and_then(|f| self.frames.iter().find(|t| t.name == f)) {
            Some(frame) => (math::normalized_or_identity(last(&frame.samples)), frame.position),
            None => (DQuat::IDENTITY, DVec3::ZERO),
        };
        let points = path_parameters(count)
            .map(|t| frame_position + math::sandwich(frame_q, origin + if t == 1.0 { end } else { at(t) }))
            .collect();
        let strips = vec![Strip { tracer: Tracer::Vector, points }];
        self.push_path(owner, start_tick, strips);
        self.motions.push((start_tick + 1, end_tick));
        self.tick = end_tick;
        Ok(())
    }

    fn push_path(&mut self, owner: String, tick: u64, strips: Vec<Strip>) {
        let count = self.path_counts.entry(owner.clone()).or_insert(0);
        *count += 1;
        let number = *count;
        self.paths.push(crate::lesson::Path { owner, number, tick, strips });
    }

    /// Composes many small rotations in `f32`, as matrices and as quaternions, and plots how far
    /// each drifts; the frame `name` turns with the `f32` quaternion.
    pub(super) fn drift(
        &mut self,
        name: &Name,
        axis: &Expr,
        angle: &Expr,
        steps: &Expr,
        every: Option<&Expr>,
    ) -> Result<()> {
        let axis_value = self.axis_value(axis)?;
        let angle_rad = self.angle(angle)?;
        let steps_value = self.number(steps)?;
        if steps_value.fract() != 0.0 || !(1.0..=MAX_DRIFT_STEPS as f64).contains(&steps_value) {
            return Err(Error::new(steps.span, ErrorKind::DriftSteps { max: MAX_DRIFT_STEPS, found: steps_value }));
        }
        let steps_count = steps_value as u64;
        let every_count = match every {
            Some(expr) => self.frame_count(Some(expr), 1.0)?,
            None => (steps_count / 100).max(1),
        };
        // One animation frame per sample after the first: checked before the work is done.
        let frames_needed = steps_count.div_ceil(every_count);
        self.next_ticks(name.span, frames_needed)?;
        let samples = drift::simulate(axis_value, angle_rad, steps_count, every_count)
            .map_err(|e| Error::new(axis.span, e.into()))?;
        debug_assert_eq!(samples.len() as u64, frames_needed + 1);
        self.define(name, Entity::Frame(self.frames.len()))?;
        let start_tick = self.tick;
        let ticks: Vec<u64> = (0..samples.len() as u64).map(|k| start_tick + k).collect();
        self.frames.push(FrameTrack {
            name: name.text.clone(),
            position: DVec3::ZERO,
            samples: samples
                .iter()
                .zip(&ticks)
                .map(|(s, &tick)| Sample { tick, value: math::normalized_or_identity(s.quat) })
                .collect(),
        });
        let series: [Series; 6] = [
            ("f32 matrix: orthogonality error max|M^T M − I|", |e| e.matrix_orthogonality),
            ("f32 quaternion: norm error ||q| − 1|", |e| e.quat_norm),
            ("f32 matrix, re-orthonormalised each step", |e| e.matrix_orthogonality_fixed),
            ("f32 quaternion, renormalised each step", |e| e.quat_norm_fixed),
            ("f32 matrix: max|M − R| from the f64 matrix R", |e| e.matrix_from_reference),
            ("f32 quaternion: degrees from the f64 reference", |e| e.quat_angle_from_reference_deg),
        ];
        for (k, (label, get)) in series.iter().enumerate() {
            let group = if k < 4 { "errors" } else { "reference" };
            let samples = samples.iter().zip(&ticks).map(|(s, &tick)| Sample { tick, value: get(s) }).collect();
            self.plot_samples(&format!("drift/{}/{group}/{k}", name.text), label, samples);
        }
        let last_sample = samples.last().expect("at least the start");
        let results = [
            ("matrix_error", Value::Number(last_sample.matrix_orthogonality)),
            ("quat_norm_error", Value::Number(last_sample.quat_norm)),
            ("matrix_fixed_error", Value::Number(last_sample.matrix_orthogonality_fixed)),
            ("quat_fixed_error", Value::Number(last_sample.quat_norm_fixed)),
            ("matrix_reference_error", Value::Number(last_sample.matrix_from_reference)),
            ("quat_reference_angle", Value::Angle(last_sample.quat_angle_from_reference_deg.to_radians())),
            ("reference", Value::Quat(last_sample.reference)),
        ];
        for (suffix, value) in results {
            let let_name = Name { text: format!("{}_{suffix}", name.text), span: name.span };
            self.define(&let_name, Entity::Let(value))?;
            self.lets.push((let_name.text, format!("drift {}", name.text)));
        }
        if frames_needed > 0 {
            self.motions.push((start_tick + 1, start_tick + frames_needed));
        }
        self.tick = start_tick + frames_needed;
        Ok(())
    }

    /// `expand`: the product written out term by term into the narration.
    pub(super) fn expand(&mut self, expr: &Expr, components: bool, name: Option<&Name>) -> Result<()> {
        let symbols: Vec<(String, f64, String)> = self
            .lets
            .iter()
            .filter_map(|(symbol, definition)| match self.names.get(symbol) {
                Some((Entity::Symbol(value), _)) => Some((symbol.clone(), *value, definition.clone())),
                _ => None,
            })
            .collect();
        let expansion = crate::symbolic::expand(expr, &symbols, components, &|e| self.value(e))?;
        self.say(&expansion.markdown);
        if let Some(name) = name {
            self.define(name, Entity::Let(Value::Quat(expansion.value)))?;
            self.lets.push((name.text.clone(), self.source.slice(expr.span).to_owned()));
        }
        Ok(())
    }
}

/// Appends a motion's samples: `at(t)` at each tick after `start_tick`, with `t` running up to 1,
/// and exactly `end` at `end_tick`, so that rounding in `at` never shows in the final state.
fn sample_motion<T>(samples: &mut Vec<Sample<T>>, start_tick: u64, end_tick: u64, at: &impl Fn(f64) -> T, end: T) {
    let count = end_tick - start_tick;
    samples.extend((1..count).map(|k| Sample { tick: start_tick + k, value: at(k as f64 / count as f64) }));
    samples.push(Sample { tick: end_tick, value: end });
}

/// A drift quantity to plot: its label and how to read it off the errors.
type Series = (&'static str, fn(&drift::Errors) -> f64);

/// The parameters `t` at which a motion of `count` frames is traced: from 0 to 1, at most
/// [`MAX_PATH_POINTS`] of them.
fn path_parameters(count: u64) -> impl Iterator<Item = f64> {
    let segments = count.min(MAX_PATH_POINTS - 1);
    (0..=segments).map(move |k| k as f64 / segments as f64)
}
