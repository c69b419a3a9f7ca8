//! `check`'s warnings: what will look wrong in a lesson's picture, found in its state at the end
//! of every step, as the recording's camera shows it ([`crate::output::camera`]).

use std::collections::HashSet;

use glam::{DQuat, DVec3};

use crate::error::warning::{Warning, WarningKind};
use crate::math;
use crate::model::{Color, Lesson, Pose};
use crate::output::camera;
use crate::output::style;

/// How near two points are to count as one place.
const SAME_PLACE: f64 = 0.05;
/// How near, in degrees, two orientations or directions are to count as one.
const SAME_TURN_DEG: f64 = 1.0;
const SAME_DIRECTION_DEG: f64 = 4.0;

/// Who draws something: the world's axes, or a statement of the lesson.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Owner {
    World,
    Frame(usize),
    Vector(usize),
    Label(usize),
}

/// An arrow as drawn: from `base` along `direction`, its label at `label`.
struct Arrow {
    owner: Owner,
    /// What messages call it: "world X", "`body`'s x", "vector `v`".
    name: String,
    /// The words of its label, as the recording draws them: "world X", "x", "v".
    words: String,
    base: DVec3,
    direction: DVec3,
    label: DVec3,
}

/// A label as drawn: its words, at `anchor`.
struct Text {
    owner: Owner,
    words: String,
    anchor: DVec3,
}

/// Every warning of a lesson, in the order of its text.
#[must_use]
pub fn warnings(lesson: &Lesson) -> Vec<Warning> {
    let camera = camera::camera(lesson);
    let span = |owner: Owner| match owner {
        Owner::World => None,
        Owner::Frame(i) => Some(lesson.frames[i].drawn.span),
        Owner::Vector(i) => Some(lesson.vectors[i].drawn.span),
        Owner::Label(i) => Some(lesson.labels[i].span),
    };
    let meant = |owner: Owner| match owner {
        Owner::World | Owner::Label(_) => false,
        Owner::Frame(i) => lesson.frames[i].drawn.overlapping,
        Owner::Vector(i) => lesson.vectors[i].drawn.overlapping,
    };
    let mut out = Vec::new();
    // Pairs already warned about, whose labels then collide too: said once.
    let mut warned: HashSet<(Owner, Owner)> = HashSet::new();
    // The order things were defined in: the world first.
    let order = |owner: Owner| span(owner).map_or(0, |s| s.start + 1);
    let mut pair = |a: Owner, b: Owner| {
        let key = if order(a) <= order(b) { (a, b) } else { (b, a) };
        warned.insert(key)
    };

    for (index, frame) in lesson.frames.iter().enumerate() {
        let defined_at = lesson.world_pose(index, frame.orientation.first_tick()).map_or(DVec3::ZERO, |pose| pose.p);
        if defined_at.length() < SAME_PLACE && !frame.drawn.overlapping {
            out.push(Warning { span: frame.drawn.span, kind: WarningKind::AtOrigin { frame: frame.name.clone() } });
            pair(Owner::World, Owner::Frame(index));
        }
    }
    out.extend(colour_warnings(lesson));
    out.extend(still_steps(lesson));
    out.extend(single_braces(lesson));
    for step in &lesson.steps {
        let end = lesson.ticks_of_step(step.index).end - 1;
        let frames = &lesson.frames[..step.frames.len()];
        let poses: Vec<Pose> = (0..frames.len()).map(|f| lesson.world_pose(f, end).unwrap_or(Pose::IDENTITY)).collect();
        let turned: Vec<DQuat> = poses.iter().map(|p| p.q).collect();
        let placed_at: Vec<DVec3> = poses.iter().map(|p| p.p).collect();
        // Those hidden by then are not drawn.
        let shown_frame = |i: usize| lesson.frames[i].drawn_at(end);

        // Frames at one place, turned differently.
        for j in 0..frames.len() {
            for i in 0..j {
                let same_place = placed_at[i].distance(placed_at[j]) < SAME_PLACE;
                let differ = math::rotation_angle_between(turned[i], turned[j]).to_degrees() > SAME_TURN_DEG;
                if same_place
                    && differ
                    && shown_frame(i)
                    && shown_frame(j)
                    && !meant(Owner::Frame(i))
                    && !meant(Owner::Frame(j))
                    && pair(Owner::Frame(i), Owner::Frame(j))
                {
                    let kind = WarningKind::SamePlace {
                        frame: frames[j].name.clone(),
                        other: frames[i].name.clone(),
                        other_span: frames[i].drawn.span,
                        step: step.index,
                    };
                    out.push(Warning { span: frames[j].drawn.span, kind });
                }
            }
        }

        // Arrows: the world's axes, each frame's, each vector.
        let mut arrows: Vec<Arrow> = camera::world_labels(&camera, lesson)
            .into_iter()
            .map(|(axis, words, label)| Arrow {
                owner: Owner::World,
                name: words.clone(),
                words,
                base: DVec3::ZERO,
                direction: axis * style::WORLD_AXIS_LENGTH,
                label,
            })
            .collect();
        let all_labels = camera::frames_labels_at(&camera, lesson, end);
        let frame_labels: Vec<[DVec3; 4]> =
            (0..frames.len()).map(|i| all_labels[i].unwrap_or([poses[i].p; 4])).collect();
        for (i, frame) in frames.iter().enumerate().filter(|(i, _)| shown_frame(*i)) {
            for (k, (axis, name)) in math::BODY_AXES.iter().zip(["x", "y", "z"]).enumerate() {
                let direction = math::local_to_world(turned[i], *axis);
                arrows.push(Arrow {
                    owner: Owner::Frame(i),
                    name: format!("`{}`'s {name}", frame.name),
                    words: name.to_owned(),
                    base: placed_at[i],
                    direction,
                    label: frame_labels[i][k],
                });
            }
        }
        // Those hidden by then are not drawn.
        let vector_arrows: Vec<Arrow> = step
            .vectors
            .iter()
            .enumerate()
            .filter(|(j, _)| lesson.vectors[*j].drawn_at(end))
            .map(|(j, named)| {
                let track = &lesson.vectors[j];
                let (base, direction) =
                    match track.frame.as_ref().and_then(|f| frames.iter().position(|t| &t.name == f)) {
                        Some(f) => (poses[f].carry(track.origin), math::local_to_world(turned[f], named.value)),
                        None => (track.origin, named.value),
                    };
                let label = camera::vector_label_at(&camera, lesson, j, end, &all_labels).unwrap_or(base + direction);
                Arrow {
                    owner: Owner::Vector(j),
                    name: format!("vector `{}`", track.name),
                    words: track.name.clone(),
                    base,
                    direction,
                    label,
                }
            })
            .collect();

        // A vector along another arrow from the same point, however long: one covers the other,
        // or the shorter hides the longer's shaft and lies on its label's line.
        for (k, vector) in vector_arrows.iter().enumerate() {
            let Owner::Vector(j) = vector.owner else { continue };
            let length = vector.direction.length();
            if length < 1e-6 || meant(vector.owner) {
                continue;
            }
            let others = arrows.iter().chain(&vector_arrows[..k]);
            for other in others {
                let other_length = other.direction.length();
                let along = vector.base.distance(other.base) < SAME_PLACE
                    && other_length > 1e-6
                    && math::angle_between(vector.direction, other.direction).to_degrees() < SAME_DIRECTION_DEG;
                if along && !meant(other.owner) && pair(vector.owner, other.owner) {
                    let kind = WarningKind::AlongArrow {
                        vector: lesson.vectors[j].name.clone(),
                        arrow: other.name.clone(),
                        arrow_span: span(other.owner),
                        step: step.index,
                    };
                    out.push(Warning { span: lesson.vectors[j].drawn.span, kind });
                }
            }
        }

        // Labels, where the recording draws them: an axis's or a vector's past its tip, a
        // frame's name and a `label`'s words at their point.
        arrows.extend(vector_arrows);
        let plain = |owner: Owner| match owner {
            Owner::Frame(i) => lesson.frames[i].drawn.plain,
            Owner::Vector(i) => lesson.vectors[i].drawn.plain,
            Owner::World | Owner::Label(_) => false,
        };
        let mut texts: Vec<Text> = arrows
            .iter()
            .filter(|a| a.direction.length() > 1e-6 && !plain(a.owner))
            .map(|a| Text { owner: a.owner, words: a.words.clone(), anchor: a.label })
            .collect();
        texts.extend(frames.iter().enumerate().filter(|(i, _)| shown_frame(*i)).map(|(i, f)| Text {
            owner: Owner::Frame(i),
            words: f.name.clone(),
            anchor: frame_labels[i][3],
        }));
        let shown = |l: &&crate::model::SceneLabel| l.tick <= end && l.until.is_none_or(|until| until > end);
        texts.extend(lesson.labels.iter().enumerate().filter(|(_, l)| shown(l)).map(|(i, l)| Text {
            owner: Owner::Label(i),
            words: l.text.clone(),
            anchor: l.position,
        }));
        labels_on_arrows(&texts, &arrows, &camera, |text, arrow| {
            if meant(text.owner) || meant(arrow.owner) || !pair(text.owner, arrow.owner) {
                return;
            }
            let Some(at) = span(text.owner).or(span(arrow.owner)) else { return };
            let kind = WarningKind::LabelOnArrow {
                label: text.words.clone(),
                arrow: arrow.name.clone(),
                arrow_span: span(arrow.owner),
                step: step.index,
            };
            out.push(Warning { span: at, kind });
        });
        let placed: Vec<Option<(f64, f64)>> = texts.iter().map(|t| camera.project(t.anchor, camera.pixels())).collect();
        for b in 0..texts.len() {
            for a in 0..b {
                let (ta, tb) = (&texts[a], &texts[b]);
                let (Some(pa), Some(pb)) = (placed[a], placed[b]) else { continue };
                if ta.owner == tb.owner || meant(ta.owner) || meant(tb.owner) {
                    continue;
                }
                // Both boxes hang below their points alike: they overlap where their points'
                // offsets are less than their half sizes.
                let ((wa, height), (wb, _)) = (camera::label_box(&ta.words), camera::label_box(&tb.words));
                let overlap = (pa.0 - pb.0).abs() < (wa + wb) / 2.0 && (pa.1 - pb.1).abs() < height;
                if !overlap {
                    continue;
                }
                // Said of the later statement, pointing at the earlier.
                let (this, other) = if order(ta.owner) <= order(tb.owner) { (tb, ta) } else { (ta, tb) };
                if !pair(this.owner, other.owner) {
                    continue;
                }
                let Some(at) = span(this.owner) else { continue };
                let kind = WarningKind::LabelsTooClose {
                    label: this.words.clone(),
                    other: other.words.clone(),
                    other_span: span(other.owner),
                    pixels: ((pa.0 - pb.0).powi(2) + (pa.1 - pb.1).powi(2)).sqrt(),
                    step: step.index,
                    automatic: lesson.view.is_none(),
                };
                out.push(Warning { span: at, kind });
            }
        }
    }
    out.sort_by_key(|w| (w.span.start, w.span.end));
    out
}

/// How far inside a label's box an arrow must run to count as under it, in pixels: one that
/// grazes its edge does not hide its words.
const UNDER_LABEL: f64 = 4.0;

/// Labels drawn over an arrow not their own, at the end of each step.
fn labels_on_arrows(texts: &[Text], arrows: &[Arrow], camera: &camera::Camera, mut warn: impl FnMut(&Text, &Arrow)) {
    for text in texts {
        let Some((left, top, right, bottom)) = camera::label_rect(camera, text.anchor, &text.words) else { continue };
        let inner = (left + UNDER_LABEL, top + UNDER_LABEL, right - UNDER_LABEL, bottom - UNDER_LABEL);
        for arrow in arrows.iter().filter(|a| a.owner != text.owner && a.direction.length() > 1e-6) {
            let (Some(a), Some(b)) = (
                camera.project(arrow.base, camera.pixels()),
                camera.project(arrow.base + arrow.direction, camera.pixels()),
            ) else {
                continue;
            };
            if camera::crosses(a, b, inner) {
                warn(text, arrow);
            }
        }
    }
}

/// Arrows whose colour says an axis they are not: red, green and blue mean x, y and z.
fn colour_warnings(lesson: &Lesson) -> Vec<Warning> {
    let mut out = Vec::new();
    // Each plotted frame's own colour, on its name and its lines in every plot.
    let frame_colors = style::frame_colors(lesson);
    for vector in &lesson.vectors {
        let axis_name = |k: usize| ["x", "y", "z"][k];
        let along = vector.maps_axis.or_else(|| vector.track.at(vector.track.first_tick()).and_then(math::basis_axis));
        if let Some(k) = vector.color.axis()
            && along != Some(k)
        {
            let kind =
                WarningKind::AxisColor { vector: vector.name.clone(), color: vector.color.name(), axis: axis_name(k) };
            out.push(Warning { span: vector.drawn.span, kind });
        }
        if let Some((frame, _)) = frame_colors.iter().enumerate().find(|(_, c)| **c == Some(style::rgb(vector.color))) {
            let frame = &lesson.frames[frame];
            let kind = WarningKind::SharedColor {
                vector: vector.name.clone(),
                frame: frame.name.clone(),
                frame_span: frame.drawn.span,
                color: vector.color.name(),
            };
            out.push(Warning { span: vector.drawn.span, kind });
        }
        if let Some(k) = vector.maps_axis
            && vector.color != Color::AXES[k]
            && vector.color.axis().is_none()
        {
            let kind = WarningKind::MappedAxisColor {
                vector: vector.name.clone(),
                color: vector.color.name(),
                axis: axis_name(k),
                axis_color: Color::AXES[k].name(),
            };
            out.push(Warning { span: vector.drawn.span, kind });
        }
    }
    out
}

/// Narration that writes a name or a call in single braces, `{ matrix(a) }`: one brace short of a
/// placeholder, it reaches the page as it is written. Said at the step's `step` line (the first
/// step's narration at the lesson's first line), once a step.
fn single_braces(lesson: &Lesson) -> Vec<Warning> {
    let mut out = Vec::new();
    for step in &lesson.steps {
        let Some(written) = single_braced(&step.narration) else { continue };
        let span = step.span.unwrap_or(crate::source::Span { start: 0, end: 0 });
        out.push(Warning { span, kind: WarningKind::SingleBraces { step: step.index, written } });
    }
    out
}

/// The first `{ … }` in `text` that is no part of a `{{ … }}` and holds what reads as a value: a
/// name, maybe called, with nothing but names, numbers, operators and spaces.
fn single_braced(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut at = 0;
    while let Some(offset) = text[at..].find('{') {
        let open = at + offset;
        at = open + 1;
        if bytes.get(open + 1) == Some(&b'{') || (open > 0 && bytes[open - 1] == b'{') {
            at = open + 2;
            continue;
        }
        let Some(length) = text[open + 1..].find(['}', '{', '\n']) else { break };
        let close = open + 1 + length;
        if bytes[close] != b'}' || bytes.get(close + 1) == Some(&b'}') {
            continue;
        }
        let inner = text[open + 1..close].trim();
        let reads_as_value = inner.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && inner.chars().all(|c| c.is_ascii_alphanumeric() || " _.,()+-*/^:".contains(c));
        if reads_as_value {
            return Some(text[open..=close].to_owned());
        }
    }
    None
}

/// Steps after which the scene looks as it did before them: no motion, nothing new drawn, no
/// frame or vector changed, no plot begun.
fn still_steps(lesson: &Lesson) -> Vec<Warning> {
    let mut out = Vec::new();
    for pair in lesson.steps.windows(2) {
        let (before, step) = (&pair[0], &pair[1]);
        let Some(span) = step.span else { continue };
        let ticks = lesson.ticks_of_step(step.index);
        let moves = lesson.motions.iter().any(|(first, last)| ticks.contains(first) || ticks.contains(last));
        let labelled =
            lesson.labels.iter().any(|l| ticks.contains(&l.tick) || l.until.is_some_and(|u| ticks.contains(&u)));
        let traced =
            lesson.paths.iter().any(|p| ticks.contains(&p.tick) || p.until.is_some_and(|until| ticks.contains(&until)));
        let hidden = lesson
            .vectors
            .iter()
            .map(crate::model::VectorTrack::hidden_at)
            .chain(lesson.frames.iter().map(crate::model::FrameTrack::hidden_at))
            .any(|at| at.is_some_and(|at| ticks.contains(&at)));
        let plotted = lesson.plots.iter().any(|p| p.data.span().is_some_and(|(first, _)| ticks.contains(&first)));
        let same = before.frames == step.frames && before.positions == step.positions && before.vectors == step.vectors;
        if same && !moves && !labelled && !traced && !plotted && !hidden {
            out.push(Warning { span, kind: WarningKind::NothingChanges { step: step.index } });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Source;

    fn kinds(text: &str) -> Vec<WarningKind> {
        let lesson = crate::compile(&Source::new("w.lesson", text)).unwrap_or_else(|e| panic!("{}", e.render(false)));
        warnings(&lesson).into_iter().map(|w| w.kind).collect()
    }

    /// Far from the world's axes, and from each other.
    const APART: &str = "frame a at (0, -5, 0)\nframe b at (0, 5, 0)\n";

    #[test]
    fn a_lesson_drawn_apart_has_no_warning() {
        assert_eq!(kinds(APART), []);
        assert_eq!(
            kinds(&format!("{APART}vector v = (0.7, 0.3, 0.5) in a\nstep \"s\"\nrotate a global z 40deg\n")),
            []
        );
    }

    #[test]
    fn a_frame_at_the_world_origin_is_warned_of_unless_meant() {
        assert!(matches!(&kinds("frame body\n")[..], [WarningKind::AtOrigin { frame }] if frame == "body"));
        assert_eq!(kinds("frame body overlapping\n"), []);
    }

    #[test]
    fn two_frames_at_one_place_turned_differently_are_warned_of_once() {
        let text = "frame a at (3, 0, 0)\nframe b = q(z, 40deg) at (3, 0, 0)\nstep \"s\"\nrotate b global x 30deg\n";
        let found = kinds(text);
        assert!(
            matches!(&found[..], [WarningKind::SamePlace { frame, other, step: 0, .. }] if frame == "b" && other == "a"),
            "{found:?}"
        );
        assert_eq!(kinds(&text.replace("(3, 0, 0)\nstep", "(3, 0, 0) overlapping\nstep")), []);
        // Turned alike, the axes are one picture, but the names still fall on each other.
        let found = kinds("frame a at (3, 0, 0)\nframe b at (3, 0, 0)\n");
        assert!(matches!(&found[..], [WarningKind::LabelsTooClose { pixels, .. }] if *pixels < 1.0), "{found:?}");
    }

    #[test]
    fn a_vector_covering_another_arrow_is_warned_of_unless_meant() {
        let found = kinds(&format!("{APART}vector v = (0, 1, 0) in a\n"));
        assert!(
            matches!(&found[..], [WarningKind::AlongArrow { vector, arrow, .. }] if vector == "v" && arrow == "`a`'s y"),
            "{found:?}"
        );
        assert_eq!(kinds(&format!("{APART}vector v = (0, 1, 0) in a overlapping\n")), []);
        let found =
            kinds(&format!("{APART}vector p = (1, 1, 1) at (0, 0, 3)\nvector q = (1.1, 1.1, 1.1) at (0, 0, 3)\n"));
        assert!(matches!(&found[..], [WarningKind::AlongArrow { vector, .. }] if vector == "q"), "{found:?}");
        // Shorter than the world's axis it lies along, it hides the axis's shaft and its label
        // is on the axis's line.
        let found = kinds(&format!("{APART}vector p = (1, 0, 0) color orange\n"));
        assert!(matches!(&found[..], [WarningKind::AlongArrow { arrow, .. }] if arrow == "world X"), "{found:?}");
        assert_eq!(kinds(&format!("{APART}vector p = (1, 0, 0) at (0, 0, 2)\n")), []);
    }

    #[test]
    fn red_green_and_blue_are_for_x_y_and_z_alone() {
        let found = kinds(&format!("{APART}vector w = (1, 1, 0) at (0, 0, 2) color green\n"));
        assert!(
            matches!(&found[..], [WarningKind::AxisColor { vector, color: "green", axis: "y" }] if vector == "w"),
            "{found:?}"
        );
        // Along y, in its frame's coordinates or the world's, green is right.
        assert_eq!(kinds(&format!("{APART}vector w = (0, 2, 0) in a at (0, 0, 1) color green\n")), []);
        assert_eq!(kinds(&format!("{APART}vector w = (1, 1, 0) at (0, 0, 2) color gold\n")), []);
    }

    #[test]
    fn a_mapped_axis_keeps_its_axis_colour() {
        // Without a colour, a mapped y is green; given another, it is warned of.
        let lesson =
            crate::compile(&Source::new("w.lesson", &format!("{APART}map a local y as y_world at (0, 0, 2)\n")))
                .unwrap();
        assert_eq!(lesson.vectors[0].color, Color::Green);
        assert_eq!(warnings(&lesson), []);
        let found = kinds(&format!("{APART}map a local y as y_world at (0, 0, 2) color purple\n"));
        assert!(
            matches!(
                &found[..],
                [WarningKind::MappedAxisColor { color: "purple", axis: "y", axis_color: "green", .. }]
            ),
            "{found:?}"
        );
        // A mapped direction that is no axis takes the colours in turn.
        assert_eq!(kinds(&format!("{APART}map a local (1, 1, 0) as d at (0, 0, 2) color cyan\n")), []);
    }

    #[test]
    fn an_arrow_in_a_plotted_frame_s_colour_is_warned_of() {
        // Lesson 06's vector v was orange, the colour of SLERP and so of the frame it slerps.
        let text = format!("{APART}vector v = (0, 1, 0) at (0, 0, 3)\nplot b speed\nslerp b to a frames 10\n");
        let found = kinds(&text);
        assert!(
            matches!(&found[..], [WarningKind::SharedColor { vector, frame, color: "orange", .. }] if vector == "v" && frame == "b"),
            "{found:?}"
        );
        assert_eq!(kinds(&text.replace("at (0, 0, 3)", "at (0, 0, 3) color gold")), []);
        // A frame that is not plotted has no colour of its own to share.
        assert_eq!(kinds(&text.replace("plot b speed\n", "")), []);
    }

    #[test]
    fn a_step_that_changes_nothing_on_screen_is_warned_of() {
        let text = format!("{APART}step \"turn\"\nrotate a global z 30deg\nstep \"talk\"\nsay \"It turned.\"\n");
        let found = kinds(&text);
        assert!(matches!(&found[..], [WarningKind::NothingChanges { step: 2 }]), "{found:?}");
        // Each of these changes the picture.
        for change in [
            "label \"30°\" at (0, -4, 1.5)",
            "vector v = (0.5, 0.5, 0.5) in a at (0, 0, 0.5)",
            "rotate b local x 10deg",
            "frame c at (0, 0, 4)",
        ] {
            assert_eq!(kinds(&format!("{text}{change}\n")), [], "{change}");
        }
    }

    #[test]
    fn a_hidden_vector_is_not_warned_of_and_hiding_changes_the_screen() {
        // A frame comes where the vector was, along its y: drawn over it, unless it is hidden.
        let text = format!("{APART}vector v = (0, 1, 0) at (0, 0, 3)\nstep \"gone\"\nframe c at (0, 0, 3)\n");
        let found = kinds(&text);
        assert!(matches!(&found[..], [WarningKind::AlongArrow { step: 1, .. }]), "{found:?}");
        assert_eq!(kinds(&text.replace("frame c", "hide v\nframe c")), []);
        // A step that only hides something is no still step.
        let still = kinds(&format!("{APART}vector v = (0, 0, 1) at (0, 0, 3)\nstep \"gone\"\nhide v\n"));
        assert_eq!(still, []);
    }

    #[test]
    fn a_hidden_frame_is_not_warned_of_and_hiding_it_changes_the_screen() {
        // A second frame comes where the first is, turned: two frames at one place, unless the
        // first is hidden by then.
        let text = format!("{APART}frame f = q(z, 30deg) at (0, 0, 3)\nstep \"gone\"\nframe g at (0, 0, 3)\n");
        let found = kinds(&text);
        assert!(found.iter().any(|k| matches!(k, WarningKind::SamePlace { step: 1, .. })), "{found:?}");
        assert_eq!(kinds(&text.replace("frame g", "hide f\nframe g")), []);
        let still = kinds(&format!("{APART}frame f at (0, 0, 3)\nstep \"gone\"\nhide f\n"));
        assert_eq!(still, []);
    }

    #[test]
    fn a_value_in_single_braces_is_warned_of_and_placeholders_and_prose_are_not() {
        let found = kinds(&format!("{APART}say \"R = {{ matrix(a) }}, and a set {{1, 2}}\"\n"));
        assert!(
            matches!(&found[..], [WarningKind::SingleBraces { step: 0, written }] if written == "{ matrix(a) }"),
            "{found:?}"
        );
        // A placeholder, and braces around what reads as no value, are not.
        assert_eq!(kinds(&format!("{APART}say \"R = {{{{ matrix(a) }}}}, a set {{1, 2}}, {{}}\"\n")), []);
        assert_eq!(single_braced("{{ a }} and {b}"), Some("{b}".into()));
        assert_eq!(single_braced("{ 2 x }, {a\nb}, {{a}}"), None);
    }

    #[test]
    fn a_label_over_an_arrow_not_its_own_is_warned_of_unless_meant() {
        let text = format!("{APART}vector v = (0, 0, 2) at (0, 0, 3)\nstep \"s\"\nlabel \"mid\" at (0, 0, 4)\n");
        let found = kinds(&text);
        assert!(
            matches!(&found[..], [WarningKind::LabelOnArrow { label, arrow, step: 1, .. }] if label == "mid" && arrow == "vector `v`"),
            "{found:?}"
        );
        assert_eq!(kinds(&text.replace("at (0, 0, 3)", "at (0, 0, 3) overlapping")), []);
        // Beside it, clear.
        assert_eq!(kinds(&text.replace("(0, 0, 4)", "(0, -2, 4)")), []);
    }

    #[test]
    fn labels_too_close_to_read_are_warned_of_at_the_step_they_meet() {
        let text = format!(
            "{APART}label \"a heading\" at (0, 0, 4)\nstep \"s\"\nlabel \"another heading\" at (0, 0.2, 4.05)\n"
        );
        let found = kinds(&text);
        assert!(
            matches!(&found[..], [WarningKind::LabelsTooClose { label, other, step: 1, .. }] if label == "another heading" && other == "a heading"),
            "{found:?}"
        );
        // The same labels, apart.
        assert_eq!(kinds(&text.replace("(0, 0.2, 4.05)", "(0, 0.2, 6)")), []);
        // With no `view`, the warning says that the camera shows the whole lesson, so that a
        // frame a later step adds may change it (issue 23's B10); with one, it does not.
        let automatic = |found: &[WarningKind]| match found {
            [WarningKind::LabelsTooClose { automatic, .. }] => *automatic,
            other => panic!("{other:?}"),
        };
        assert!(automatic(&found));
        let note = WarningKind::describe(&found[0]).notes.join(" ");
        assert!(note.contains("a frame a later step adds moves it"), "{note}");
        let with_view = kinds(&format!(
            "view from (1, -1, 1)
{text}"
        ));
        assert!(!automatic(&with_view));
        assert!(WarningKind::describe(&with_view[0]).notes.is_empty());
    }

    #[test]
    fn the_course_draws_nothing_that_will_look_wrong() {
        for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/lessons")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "lesson") {
                let text = std::fs::read_to_string(&path).unwrap();
                let lesson = crate::compile(&Source::new(path.display().to_string(), &text)).unwrap();
                assert_eq!(warnings(&lesson), [], "{}", path.display());
            }
        }
    }
}
