use super::interpolate::Method;
use super::rotate::{Rotation, Space};
use super::*;
use crate::model::{Plot, PlotData, Segment};
use crate::syntax::ast::ExprKind;
use crate::syntax::form::Item;

fn parse_ok(text: &str) -> Vec<StatementKind> {
    let (script, errors) = parse(&Source::new("t", text));
    assert_eq!(errors, []);
    script.statements.into_iter().map(|s| s.kind).collect()
}

fn errors(text: &str) -> Vec<ErrorKind> {
    parse(&Source::new("t", text)).1.into_iter().map(|e| *e.kind).collect()
}

#[test]
fn every_form_of_the_worked_example_issue_parses() {
    let text = r#"
lesson "Global X, then the new local Y, then the new local Z"
say "Markdown narration for the current step."
say """
A longer markdown block, kept as written.
"""
frame body                          # an orientation state
frame other = (0.5, 0.5, 0.5, 0.5)  # (w, x, y, z)
vector v = (0, 1, 0)
step "Rotate about global X by 90°"
rotate body global x 90deg
rotate body local y 90deg
rotate body local y 90deg right
rotate v global x 90deg
map body local z as z_world
slerp body to other frames 60
expect body = (0.5, 0.5, 0.5, 0.5)
expect z_world = (1, 0, 0) within 1e-12
expect body = (-0.5, -0.5, -0.5, -0.5) up to sign
rotate body global (1, 1, 0) pi/2 rad
rotate body global v -45deg
vector w = (1/2, sqrt(2)/2, -pi/4)
vector u = (cos(45deg), 0, 0)
"#;
    let statements = parse_ok(text);
    assert_eq!(statements.len(), 20);
    assert!(matches!(
        &statements[9],
        StatementKind::Rotate(rotate::Rotate { how: Rotation::Axis { space: Space::LocalRight, .. }, .. })
    ));
    assert!(matches!(&statements[15], StatementKind::Expect(expect::Expect { up_to_sign: true, .. })));
    assert!(matches!(
        &statements[12],
        StatementKind::Slerp(slerp::Slerp(interpolate::Interpolate { method: Method::Slerp, frames: Some(_), .. }))
    ));
    // `v -45deg` is the axis v and the angle -45°, not a difference.
    let StatementKind::Rotate(rotate::Rotate { how: Rotation::Axis { axis, angle, .. }, .. }) = &statements[17] else {
        panic!()
    };
    assert!(matches!(&axis.kind, ExprKind::Name(n) if n.text == "v"));
    assert!(matches!(angle.kind, ExprKind::Negate(_)));
}

#[test]
fn keywords_end_an_expression() {
    let statements = parse_ok("rotate v by q(x, 90deg) frames 30\nexpect a = b c within 1e-3");
    assert!(matches!(&statements[0], StatementKind::Rotate(rotate::Rotate { frames: Some(_), .. })));
    assert!(matches!(&statements[1], StatementKind::Expect(expect::Expect { tolerance: Some(_), .. })));
}

#[test]
fn the_words_that_end_an_expression_come_from_the_forms() {
    let words = stop_words();
    for word in ["at", "in", "color", "frames", "right", "within", "up", "hint", "steps", "every", "components"] {
        assert!(words.contains(&word), "{word} ends an expression: {words:?}");
    }
    // Function names never do, so `2 norm(v)` is a product.
    for function in crate::eval::functions::FUNCTIONS {
        assert!(!words.contains(&function.name), "{} is a function", function.name);
    }
}

#[test]
fn every_form_reads_and_names_its_keyword_first() {
    for syntax in SYNTAXES {
        for form in syntax.forms {
            let items = form::read(form);
            assert_eq!(items[0], Item::Words(vec![syntax.keyword]), "{form}");
        }
    }
}

#[test]
fn narration_placeholders_are_expressions() {
    let statements = parse_ok("say \"q is {{ q(x, 90deg) }} and {{1/2}}.\"");
    let StatementKind::Say(say::Say { narration }) = &statements[0] else { panic!() };
    assert_eq!(narration.pieces, ["q is ", " and ", "."]);
    assert_eq!(narration.values.len(), 2);
    assert_eq!(errors("say \"open {{ 1 \""), [ErrorKind::UnclosedPlaceholder]);
}

#[test]
fn unknown_statements_get_a_suggestion() {
    let found = errors("rotat body global x 90deg");
    assert!(
        matches!(&found[..], [ErrorKind::UnknownStatement { found, suggestion: Some(s), .. }] if found == "rotat" && s == "rotate"),
        "{found:?}"
    );
}

#[test]
fn every_bad_line_is_reported() {
    let found =
        errors("frame body\nrotate body globl x 90deg\nrotate body global x 90deg extra\nexpect body (1, 0, 0, 0)\n");
    assert_eq!(found.len(), 3, "{found:?}");
    assert!(matches!(&found[0], ErrorKind::Expected { suggestion: Some(s), .. } if s == "global"));
}

#[test]
fn a_bad_character_is_reported_once() {
    assert_eq!(errors("rotate body global x 90deg $"), [ErrorKind::UnexpectedCharacter('$')]);
}

fn compiled(text: &str) -> Lesson {
    crate::compile(&Source::new("t.lesson", text)).unwrap_or_else(|e| panic!("{}", e.render(false)))
}

fn evaluation_errors(text: &str) -> Vec<ErrorKind> {
    let source = Source::new("t.lesson", text);
    let (script, parse_errors) = parse(&source);
    assert_eq!(parse_errors, []);
    evaluate(&source, &script, false).err().unwrap_or_default().into_iter().map(|e| *e.kind).collect()
}

#[test]
fn together_starts_its_motions_on_one_frame_and_goes_on_after_the_longest() {
    let lesson = compiled(
        "frame a\nframe b at (0, 2, 0)\nvector v = (1, 0, 0)\nstep \"race\"\ntogether\n\
         rotate a global z 90deg frames 30\nrotate b global z 90deg frames 60\nrotate v global x 45deg frames 15\nend\n\
         rotate a global x 10deg frames 5\n",
    );
    let start = lesson.steps[1].first_tick;
    let firsts: Vec<u64> = lesson
        .frames
        .iter()
        .map(|f| f.orientation.segments()[1].first_tick())
        .chain([lesson.vectors[0].track.segments()[1].first_tick()])
        .collect();
    assert_eq!(firsts, [start + 1; 3], "all three start on the frame after the step's");
    assert_eq!(lesson.motions, [(start + 1, start + 60), (start + 61, start + 65)], "one motion, then the next");
    assert_eq!(lesson.frames[0].orientation.segments()[2].first_tick(), start + 61);
    assert_eq!(lesson.ticks, start + 66);
}

#[test]
fn in_together_each_things_motions_follow_each_other_and_others_play_at_once() {
    let lesson = compiled(
        "frame a\nframe b at (0, 2, 0)\nstep \"s\"\ntogether\nrotate a global x 90deg frames 10\n\
         rotate a global y 90deg frames 10\nrotate b global z 90deg frames 30\nend\n",
    );
    let start = lesson.steps[1].first_tick;
    let a: Vec<u64> = lesson.frames[0].orientation.segments().iter().map(Segment::first_tick).collect();
    let b: Vec<u64> = lesson.frames[1].orientation.segments().iter().map(Segment::first_tick).collect();
    assert_eq!(a, [0, start + 1, start + 11], "a's second turn follows its first");
    assert_eq!(b, [0, start + 1], "b turns meanwhile");
    assert_eq!(lesson.motions, [(start + 1, start + 30)]);
}

#[test]
fn together_is_ended_once_and_holds_no_step() {
    let base = "frame a\nstep \"s\"\n";
    type Case = (&'static str, fn(&ErrorKind) -> bool);
    let cases: [Case; 4] = [
        ("together\ntogether\nend\n", |k| matches!(k, ErrorKind::NestedTogether { .. })),
        ("end\n", |k| matches!(k, ErrorKind::EndWithoutTogether)),
        ("together\nrotate a global x 9deg\n", |k| matches!(k, ErrorKind::UnclosedTogether)),
        ("together\nstep \"t\"\nend\n", |k| matches!(k, ErrorKind::StepInTogether { .. })),
    ];
    for (text, wanted) in cases {
        let found = evaluation_errors(&format!("{base}{text}"));
        assert!(found.iter().any(wanted), "{text:?}: {found:?}");
    }
}

#[test]
fn a_plot_is_summed_up_for_expect_as_the_plot_shows_it() {
    let lesson = compiled(
        "frame s at (0, -3, 0)\nframe n at (0, 3, 0)\nframe l at (0, 6, 0)\nframe goal = q(z, 120deg)\n\
         plot s speed\nplot n speed\nplot l norm\nstep \"race\"\ntogether\n\
         interpolate s to goal by slerp frames 40\ninterpolate n to goal by nlerp frames 40\n\
         interpolate l to goal by lerp frames 40\nend\n\
         expect spread(speeds(s)) = 0deg within 1e-9deg\nexpect mean(speeds(s)) = 3deg within 1e-9deg\n\
         expect max(speeds(n)) > 3deg\nexpect min(speeds(n)) < 3deg\n\
         expect min(norms(l)) = cos(30deg) within 1e-9\nexpect max(norms(l)) = 1 within 1e-9\n\
         expect swept(s) = 120deg within 1e-9deg\nexpect swept(n) = 120deg within 1e-9deg\n",
    );
    assert_eq!(lesson.check_count(), 8);
}

#[test]
fn swept_is_the_road_not_the_distance() {
    // Two quarter turns about different axes: 180° of road to a rotation of 120° from the start.
    let lesson = compiled(
        "frame b\nvector v = (1, 0, 0) color gold\nstep \"s\"\nrotate b global x 90deg\nrotate b global y 90deg\n\
         rotate v global z 90deg\nexpect swept(b) = 90deg within 1e-9deg\nexpect angle(b) = 120deg within 1e-9deg\n\
         expect swept(v) = 90deg within 1e-9deg\n",
    );
    assert_eq!(lesson.check_count(), 3, "swept is of the last motion");
}

#[test]
fn a_series_needs_a_plot_and_an_angle_swept_needs_a_motion() {
    let found = evaluation_errors("frame b\nstep \"s\"\nrotate b global x 9deg\nlet s = speeds(b)\n");
    assert!(matches!(&found[..], [ErrorKind::NotPlotted { frame, what: "speed" }] if frame == "b"), "{found:?}");
    let found = evaluation_errors("frame b\nlet s = swept(b)\n");
    assert!(matches!(&found[..], [ErrorKind::NeverMoved(name)] if name == "b"), "{found:?}");
    let found = evaluation_errors("frame b\nplot b speed\nstep \"s\"\nrotate b global x 9deg\nlet s = max(b)\n");
    assert!(matches!(&found[..], [ErrorKind::Type { .. }]), "{found:?}");
}

#[test]
fn a_4x4_matrix_moves_a_point_whatever_its_last_row() {
    // Scaled, its last row is (0, 0, 0, 2): the point is its first three rows applied to
    // (x, y, z, 1), and nothing asserts the row away.
    let lesson = compiled("let m = 2 * matrix4(q(z, 90deg))\nexpect m * (1, 0, 0) = (0, 2, 0)\n");
    assert_eq!(lesson.check_count(), 1);
}

#[test]
fn view_and_label_are_kept_and_a_second_view_is_an_error() {
    let lesson = compiled("view top at (1, 2, 0)\nlabel \"row\" at (0, 0, 3) color blue\n");
    assert_eq!(
        lesson.view,
        Some(crate::model::View {
            eye: crate::model::Eye::Top,
            target: Some(glam::DVec3::new(1.0, 2.0, 0.0)),
            orthographic: false
        })
    );
    assert_eq!(lesson.labels.len(), 1);
    assert_eq!(lesson.labels[0].text, "row");
    // A label at the point of an earlier one replaces it from then on; one elsewhere does not.
    let lesson = compiled(
        "frame b\nlabel \"1\" at (0, 0, 2)\nlabel \"far\" at (0, 3, 2)\nstep \"turn\"\nrotate b global z 90deg\n\
         label \"2\" at (0, 0, 2)\n",
    );
    let second = lesson.labels[2].tick;
    assert_eq!(lesson.labels.iter().map(|l| l.until).collect::<Vec<_>>(), [Some(second), None, None]);
    for text in [
        "view front orthographic\n",
        "view from (1, -2, 1) at (0, 0, 1) orthographic\n",
        "view top orthographic at (0, 0, 1)\n",
    ] {
        assert!(compiled(text).view.is_some_and(|v| v.orthographic), "{text}");
    }
    let found = evaluation_errors("view top\nview side\n");
    assert!(matches!(&found[..], [ErrorKind::SecondView { .. }]), "{found:?}");
    let found = evaluation_errors("view from (0, 0, 0)\n");
    assert!(matches!(&found[..], [ErrorKind::NoViewDirection]), "{found:?}");
}

#[test]
fn the_components_plot_shows_the_frames_named_in_order() {
    let lesson = compiled("frame a\nframe b\nframe c\nplot c components\nplot a components\nplot c components\n");
    assert_eq!(lesson.component_plots, [2, 0]);
    assert_eq!(compiled("frame a\n").component_plots, [] as [usize; 0]);
}

#[test]
fn set_carries_a_value_round_a_repeat_and_the_step_ends_with_it() {
    let text = "let total = 0\nlet m = q(z, 0deg)\nstep \"sum\"\nrepeat 4 as n\nset total = total + n\nset m = m q(z, 10deg)\nend\n";
    let lesson = crate::compile(&Source::new("t", text)).unwrap();
    let lets = &lesson.steps[1].lets;
    let value = |name: &str| lets.iter().find(|l| l.name == name).unwrap().value;
    assert_eq!(value("total"), Value::Number(10.0));
    let Value::Quat(m) = value("m") else { panic!("{:?}", value("m")) };
    assert!(
        crate::math::rotation_angle_between(
            m,
            crate::math::quat_from_axis_angle(glam::DVec3::Z, 40_f64.to_radians()).unwrap()
        ) < 1e-12
    );
    // The first step still shows what it ended with.
    assert_eq!(lesson.steps[0].lets.iter().find(|l| l.name == "total").unwrap().value, Value::Number(0.0));
}

#[test]
fn an_integration_error_is_given_its_new_value_by_a_later_integration_and_in_a_repeat() {
    let integrate = "integrate body with (0, 0, 1) in body by euler for 1 seconds in 10 steps against q(z, (t) rad)";
    let text = format!("frame body\n{integrate}\nlet first = body_error\nstep \"again\"\nrepeat 3\n{integrate}\nend\n");
    let lesson = crate::compile(&Source::new("t", &text)).unwrap();
    let value = |step: usize, name: &str| lesson.steps[step].lets.iter().find(|l| l.name == name).unwrap().value;
    let (Value::Angle(first), Value::Angle(last)) = (value(0, "body_error"), value(1, "body_error")) else { panic!() };
    assert!(first > 0.0 && last != first, "{first} {last}");
    // The narration lists what `set` (here, the integration) changed in the step.
    let narration = crate::output::narration::markdown(&lesson, 1);
    assert!(narration.contains("`body_error` ="), "{narration}");
    assert!(!narration.contains("`first` ="), "{narration}");
}

/// Two bodies that start and end together but part on the way: SLERP and Euler-angle
/// interpolation between the same two orientations.
const PARTING: &str = "frame goal = euler(intrinsic, xyz, 120deg, 40deg, 60deg)\nframe a at (0, -3, 0)\n\
                       frame b at (0, 3, 0)\nstep \"race\"\ntogether\ninterpolate a to goal by slerp frames 30\n\
                       interpolate b to goal by euler xyz frames 30\nend\n";

#[test]
fn throughout_fails_at_the_first_frame_where_a_claim_breaks_though_the_ends_agree() {
    assert_eq!(compiled(&format!("{PARTING}expect a = b up to sign\n")).check_count(), 1);
    let errors = evaluation_errors(&format!("{PARTING}expect a = b up to sign throughout\n"));
    let [ErrorKind::FailedAt { moment, failure }] = errors.as_slice() else { panic!("{errors:?}") };
    assert_eq!((moment.frame, moment.of, moment.step, moment.time), (1, 30, 1, None));
    assert!(matches!(**failure, ErrorKind::ExpectFailed { .. }), "{failure:?}");
    // What does hold at every frame passes, and counts once.
    let holds =
        format!("{PARTING}expect angle(a, goal) decreasing throughout\nexpect angle(a, b) < 90deg throughout\n");
    assert_eq!(compiled(&holds).check_count(), 2);
}

#[test]
fn throughout_looks_back_at_the_last_step_that_moved_and_reads_plots_at_each_frame() {
    let text = format!(
        "{PARTING}step \"talk\"\nexpect angle(a, goal) decreasing throughout\n\
         step \"drift\"\ndrift spin about z by 1deg steps 100 every 10\nstep \"again\"\n\
         expect spin_quat_norm_error < 1e-5 throughout\nexpect spin_quat_norm_error increasing throughout\n"
    );
    assert_eq!(compiled(&text).check_count(), 3);
    // At a moment the plot's point is read, not its last: the norm error grows, so it is not
    // decreasing, and before the drift's own motion it is not there.
    let errors = evaluation_errors(
        "step \"drift\"\ndrift spin about z by 1deg steps 100 every 10\nexpect spin_quat_norm_error decreasing throughout\n",
    );
    assert!(matches!(errors.as_slice(), [ErrorKind::FailedAt { .. }]), "{errors:?}");
    let errors = evaluation_errors(&format!(
        "{PARTING}drift spin about z by 1deg steps 100 every 10\nexpect spin_quat_norm_error < 1 throughout\n"
    ));
    assert_eq!(errors, [ErrorKind::NotThereYet { name: "spin_quat_norm_error".into() }]);
}

#[test]
fn follow_is_on_its_formula_at_every_frame_and_t_runs_on_its_clock() {
    let text = "frame exact\nframe fixed at (3, 0, 0)\nstep \"go\"\ntogether\n\
                follow exact with q(z, (1.5 t) rad) * q(x, (0.8 t) rad) for 4 seconds in 20 steps\n\
                rotate fixed by q(z, 6 rad) * q(x, 3.2 rad) frames 20\nend\n\
                expect exact = q(z, (1.5 t) rad) * q(x, (0.8 t) rad) throughout\n\
                expect fixed = exact\n";
    let lesson = compiled(text);
    assert_eq!(lesson.check_count(), 2);
    let track = &lesson.frames[0].orientation;
    let first = lesson.steps[1].first_tick;
    for k in 0..=20_u32 {
        let t = f64::from(k) * 0.2;
        let exact = crate::math::quat_from_axis_angle(glam::DVec3::Z, 1.5 * t).unwrap()
            * crate::math::quat_from_axis_angle(glam::DVec3::X, 0.8 * t).unwrap();
        assert!(crate::math::rotation_angle_between(track.at(first + u64::from(k)).unwrap(), exact) < 1e-12, "t = {t}");
    }
    // The fixed-axis turn ends at the same place, and is off the formula on the way, from t = 0.2 s.
    let errors = evaluation_errors(&text.replace("expect exact =", "expect fixed ="));
    let [ErrorKind::FailedAt { moment, .. }] = errors.as_slice() else { panic!("{errors:?}") };
    assert_eq!((moment.frame, moment.time), (1, Some(0.2)));
}

#[test]
fn follow_starts_where_the_frame_is() {
    let errors =
        evaluation_errors("frame body = q(x, 90deg)\nfollow body with q(z, t rad) for 1 seconds in 10 steps\n");
    assert!(matches!(errors.as_slice(), [ErrorKind::FollowJumps { .. }]), "{errors:?}");
    let lesson =
        compiled("frame body = q(x, 90deg)\nfollow body with q(z, t rad) q(x, 90deg) for 1 seconds in 10 steps\n");
    assert_eq!(lesson.ticks, 11);
}

#[test]
fn throughout_explains_what_it_cannot_look_at() {
    let kinds = |text: &str| evaluation_errors(text);
    assert_eq!(kinds("frame a\nexpect a = a throughout\n"), [ErrorKind::ThroughoutWithoutMotion]);
    assert!(matches!(
        kinds("frame a\ntogether\nrotate a global z 90deg\nexpect a = a throughout\nend\n").as_slice(),
        [ErrorKind::ThroughoutInTogether { .. }]
    ));
    assert_eq!(
        kinds("frame a\nrotate a global z 90deg\nframe b\nexpect angle(a, b) < 1deg throughout\n"),
        [ErrorKind::NotThereYet { name: "b".into() }]
    );
    for function in ["speeds(a)", "swept(a)"] {
        let errors = kinds(&format!(
            "frame a\nplot a speed\nrotate a global z 90deg\nexpect max({function}) < 4deg throughout\n"
        ));
        assert!(matches!(errors.as_slice(), [ErrorKind::WholeMotionThroughout { .. }]), "{function}: {errors:?}");
    }
    assert_eq!(errors("expect 1 increasing\n"), [ErrorKind::TrendWithoutThroughout]);
    let errors =
        kinds("frame a\nrotate a global z 90deg frames 30\nexpect angle((1, 0, 0, 0), a) decreasing throughout\n");
    let [ErrorKind::FailedAt { moment, failure }] = errors.as_slice() else { panic!("{errors:?}") };
    assert_eq!(moment.frame, 2);
    assert!(matches!(**failure, ErrorKind::NotMonotone { trend: "decreasing", .. }), "{failure:?}");
}

#[test]
fn throughout_checks_are_bounded_in_all_so_a_repeat_cannot_multiply_them() {
    // The work adds up over the lesson's checks, one in a `repeat` included.
    let source = Source::new("t.lesson", "");
    let mut ev = Evaluator::new(&source, &[], false);
    let span = Span { start: 0, end: 0 };
    assert!(ev.count_throughout(span, crate::limits::MAX_TICKS, 6).is_ok());
    let error = ev.count_throughout(span, crate::limits::MAX_TICKS, 6).unwrap_err();
    assert_eq!(*error.kind, ErrorKind::TooManyThroughout { max: crate::limits::MAX_THROUGHOUT_TERMS });
    // A long flat check costs as much as many frames, and is refused before it is evaluated.
    let long = vec!["1"; 100_000].join(" + ");
    let errors =
        evaluation_errors(&format!("frame a\nrotate a global z 90deg frames 300\nexpect {long} > 0 throughout\n"));
    assert_eq!(errors, [ErrorKind::TooManyThroughout { max: crate::limits::MAX_THROUGHOUT_TERMS }]);
    // A short call of a long function costs its body's terms at every frame, too.
    let body = vec!["a"; 5_000].join(" + ");
    let errors = evaluation_errors(&format!(
        "define long(a) = {body}\nframe a\nrotate a global z 90deg frames 6000\nexpect long(1) > 0 throughout\n"
    ));
    assert_eq!(errors, [ErrorKind::TooManyThroughout { max: crate::limits::MAX_THROUGHOUT_TERMS }]);
    assert_eq!(
        evaluation_errors(&format!(
            "define long(a) = {body}\nframe a\nrotate a global z 90deg frames 30\nexpect long(1) > 0 throughout\n"
        )),
        []
    );
}

#[test]
fn a_lesson_s_function_cannot_recurse_nor_multiply_its_work_past_the_limits() {
    // No definition may call itself, nor one defined after it: recursion cannot be written.
    assert_eq!(evaluation_errors("define f(a) = f(a)\n"), [ErrorKind::CallsItself { name: "f".into() }]);
    let errors = evaluation_errors("define f(a) = g(a)\ndefine g(a) = f(a)\nlet r = g(1)\n");
    assert!(
        matches!(&errors[..], [ErrorKind::UnknownFunction { name, .. }, ErrorKind::InDefinition { inner, .. }]
        if name == "g" && matches!(**inner, ErrorKind::BrokenFunction { .. })),
        "{errors:?}"
    );
    // Each of 14 definitions calling the one before twice: 2^14 calls, refused when defined.
    let mut text = "define d0(a) = a + 1\n".to_owned();
    for n in 1..14 {
        text.push_str(&format!("define d{n}(a) = d{m}(a) + d{m}(a)\n", m = n - 1));
    }
    text.push_str("let r = d13(1)\n");
    let errors = evaluation_errors(&text);
    assert!(
        matches!(errors.first(), Some(ErrorKind::DefinitionTooLarge { .. } | ErrorKind::DefinitionTooDeep { .. })),
        "{errors:?}"
    );
    // The deepest chain the limits allow, with each body as deeply bracketed as the parser
    // allows, still evaluates, in a thread with a test's small stack.
    let bracketed = |inner: &str, n: usize| format!("{}{inner}{}", "(".repeat(n), ")".repeat(n));
    let parses = |line: &str| parse(&Source::new("t.lesson", line)).1.is_empty();
    let deepest = (0..crate::limits::MAX_DEPTH)
        .rev()
        .find(|&n| parses(&format!("define c2(a) = {}\n", bracketed("c1(a)", n))))
        .unwrap();
    let mut text = format!("define c1(a) = {}\n", bracketed("a", deepest));
    for n in 2..=crate::limits::MAX_DEFINITION_DEPTH {
        text.push_str(&format!("define c{n}(a) = {}\n", bracketed(&format!("c{}(a)", n - 1), deepest)));
    }
    text.push_str(&format!("let r = c{}(7)\nexpect r = 7\n", crate::limits::MAX_DEFINITION_DEPTH));
    assert_eq!(evaluation_errors(&text), []);
}

#[test]
fn a_matrix_that_ends_its_line_is_set_out_row_under_row() {
    let lesson = compiled(
        "frame b = q(x, 90deg)\nsay \"\"\"\nIts matrix:\n\n{{ matrix(b) }}\n\nand inline, {{ matrix(b) }}, too.\n\"\"\"\n",
    );
    let narration = &lesson.steps[0].narration;
    let block = "```text\n 1    0    0\n 0    0   −1\n 0    1    0\n```";
    assert!(narration.contains(&format!("Its matrix:\n\n{block}\n")), "{narration}");
    // In the middle of a sentence it stays on the line, its rows in turn.
    assert!(
        narration.contains("and inline, the matrix with rows (1, 0, 0), (0, 0, −1), (0, 1, 0), too."),
        "{narration}"
    );
    // At the end of a sentence, the mark goes with the line.
    let lesson = compiled("frame b = q(x, 90deg)\nsay \"R = {{ matrix(b) }}.\"\n");
    assert_eq!(lesson.steps[0].narration, format!("R =\n\n{block}\n\n"));
}

#[test]
fn a_label_fills_in_its_placeholders_on_one_line() {
    let lesson =
        compiled("let n = 12.5deg\nframe b = q(x, 90deg)\nlabel \"{{ n }} apart, {{ matrix(b) }}\" at (0, 0, 2)\n");
    assert_eq!(lesson.labels[0].text, "12.5° apart, the matrix with rows (1, 0, 0), (0, 0, −1), (0, 1, 0)");
}

#[test]
fn a_failed_inequality_hides_no_later_failure() {
    // Each kind of failed check leaves the state as meant: every later failure is reported too.
    for first in ["expect 1 < 0", "expect 0 > 1", "expect 1 = 0", "expect angle(a, goal) increasing throughout"] {
        let errors = evaluation_errors(&format!("{PARTING}{first}\nexpect 2 = 0\nexpect 3 < 1\n"));
        assert_eq!(errors.len(), 3, "{first}: {errors:?}");
        assert!(matches!(errors[1], ErrorKind::ExpectFailed { .. }), "{first}: {errors:?}");
        assert!(matches!(errors[2], ErrorKind::InequalityFailed { .. }), "{first}: {errors:?}");
    }
}

#[test]
fn normalize_refuses_what_has_no_direction_rather_than_guess_one() {
    for (text, what) in [
        ("let v = normalize((0, 0, 0))", "vector"),
        ("let v = normalize((1e-300, 0, 0))", "vector"),
        ("let q = normalize((0, 0, 0, 0))", "quaternion"),
        // b = −a: the shortest arc's 1 + a·b + a × b is rounding noise, not the identity.
        (
            "vector a = (1, 2, 3)\nlet b = -a\nlet q = normalize(1 + dot(a, b) / (norm(a) norm(b)) + cross(a, b))",
            "quaternion",
        ),
    ] {
        let errors = evaluation_errors(&format!("{text}\n"));
        assert!(matches!(&errors[..], [ErrorKind::NoDirection { what: w, .. }] if *w == what), "{text}: {errors:?}");
    }
    let description = ErrorKind::NoDirection { what: "vector", length: 1e-300 }.describe();
    assert_eq!(description.message, "a vector of length 1e-300 has no direction to normalise to");
}

#[test]
fn a_failed_inequality_shows_enough_digits_to_tell_its_sides_apart() {
    let errors = evaluation_errors("let small = 3e-9\nexpect small < 1e-12\nexpect 0.5 > 0.75\n");
    let messages: Vec<String> = errors.iter().map(|e| e.describe().message).collect();
    assert_eq!(
        messages,
        [
            "expectation failed: 3e-9 < 1e-12 does not hold",
            "expectation failed: 0.500000000 > 0.750000000 does not hold"
        ]
    );
}

#[test]
fn a_question_fills_in_its_placeholders() {
    let lesson = compiled("let n = 3\nstep \"q\"\nask \"What is {{ n }} times 2?\" answer 2 n\n");
    assert_eq!(lesson.steps[1].questions[0].text, "What is 3 times 2?");
}

#[test]
fn a_condition_may_come_among_the_options_in_any_order_and_is_revealed_with_the_answer() {
    use crate::eval::condition::{Outcome, judge};
    use crate::value::Value;
    for options in [
        "accept angle(answer, a) = 90deg within 0.5 hint \"Any.\"",
        "within 0.5 accept angle(answer, a) = 90deg",
        "hint \"Any.\" within 0.5 accept angle(answer, a) = 90deg",
    ] {
        // A value named `answer` does not stand for the student's in a condition.
        let lesson = compiled(&format!(
            "let a = (1, 0, 0)\nlet answer = (1, 0, 0)\nstep \"q\"\nask \"Q\" answer (0, 1, 0) {options}\nstep \"a\"\n"
        ));
        let question = &lesson.steps[1].questions[0];
        let condition = question.accept.as_ref().expect("the condition is kept");
        // Half a degree, in radians: the unit of what is compared, an angle; the answer, a
        // vector, has its tolerance in plain units.
        assert!((condition.clauses[0].tolerance - 0.5_f64.to_radians()).abs() < 1e-15, "{options}");
        assert!((question.tolerance - 0.5).abs() < 1e-15, "{options}");
        let at = |degrees: f64| {
            let r = degrees.to_radians();
            judge(condition, Value::Vector(glam::DVec3::new(r.cos(), r.sin(), 0.0)))
        };
        assert_eq!(at(90.4), Outcome::Holds);
        assert_eq!(at(-90.0), Outcome::Holds);
        assert!(matches!(at(91.0), Outcome::Unmet { by: Some(by), .. } if (by - 1_f64.to_radians()).abs() < 1e-9));
        assert!(
            crate::output::narration::markdown(&lesson, 2)
                .contains("> **Answer:** (0, 1, 0), or any answer for which `angle(answer, a) = 90deg` holds")
        );
    }
}

#[test]
fn a_condition_at_its_bound_up_to_rounding_counts_as_at_it_and_conditions_join_with_and() {
    use crate::eval::condition::{Outcome, judge};
    use crate::value::Value;
    let lesson = compiled(
        "ask \"Q\" answer q(x, 45deg) accept angle(answer) = 45deg and angle(answer) > 30deg and norm(answer) = 1 within 1e-6\n",
    );
    let condition = lesson.steps[0].questions[0].accept.as_ref().unwrap();
    assert_eq!(condition.clauses.len(), 3);
    let turn = |degrees: f64, scale: f64| {
        let q = glam::DQuat::from_axis_angle(glam::DVec3::X, degrees.to_radians()) * scale;
        judge(condition, Value::Quat(q))
    };
    // One tolerance for every `=`, each in its unit: 1e-6°, and 1e-6 of length.
    let tolerances: Vec<f64> = condition.clauses.iter().map(|clause| clause.tolerance).collect();
    assert_eq!(tolerances, [1e-6_f64.to_radians(), 1e-6_f64.to_radians(), 1e-6]);
    assert_eq!(turn(45.0, 1.0), Outcome::Holds);
    assert!(matches!(turn(45.001, 1.0), Outcome::Unmet { clause: 0, .. }));
    // Within a student's rounding of unit length, `angle` reads it; `norm` then judges it.
    assert!(matches!(turn(45.0, 1.001), Outcome::Unmet { clause: 2, .. }));
    assert!(matches!(turn(45.0, 1.1), Outcome::Fails { clause: 0, .. }));
    // 29.999999999999993° is within 15° of 45°; a turn of 30° is not more than 30°.
    let lesson =
        compiled("ask \"Q\" answer q(x, 45deg) accept angle(answer) = 45deg and angle(answer) > 30deg within 15\n");
    let condition = lesson.steps[0].questions[0].accept.as_ref().unwrap();
    let turn = |degrees: f64| {
        judge(condition, Value::Quat(glam::DQuat::from_axis_angle(glam::DVec3::X, degrees.to_radians())))
    };
    assert!(matches!(turn(30.0), Outcome::Unmet { clause: 1, .. }), "{:?}", turn(30.0));
    assert_eq!(turn(60.0), Outcome::Holds);
    assert!(matches!(turn(60.0000001), Outcome::Unmet { clause: 0, .. }));
}

#[test]
fn a_zero_vector_has_no_angle_to_another() {
    let messages: Vec<String> =
        evaluation_errors("let a = angle((0, 0, 0), z)\n").iter().map(|e| e.describe().message).collect();
    assert_eq!(messages, ["a vector of length 0 has no direction to normalise to"]);
}

#[test]
fn a_placeholder_may_say_how_to_write_its_numbers() {
    let lesson = compiled(
        "let tiny = 3.85e-16\nsay \"{{ tiny }}, {{ tiny :e2 }}, {{ 0.5 :f3 }}, {{ (1, -2, 0.25) :e1 }}, {{ 90deg :f1 }}\"\n",
    );
    // By default anything below 1e-12 is rounding noise, 0.
    assert_eq!(lesson.steps[0].narration, "0, 3.85e−16, 0.500, (1.0e0, −2.0e0, 2.5e−1), 90.0°");
    for bad in ["{{ tiny :g4 }}", "{{ tiny : }}", "{{ tiny :e99 }}", "{{ tiny :e-1 }}"] {
        let errors = errors(&format!("let tiny = 1\nsay \"{bad}\"\n"));
        assert!(matches!(&errors[..], [ErrorKind::BadNumberFormat { .. }]), "{bad}: {errors:?}");
    }
}

#[test]
fn errors_of_a_frame_hold_every_integration_against_it() {
    let run = |steps: u32| {
        format!(
            "integrate f with (0, 0, 1) in body by euler for 1 seconds in {steps} steps against q(z, (1 + t) rad)\n"
        )
    };
    let one = compiled(&format!("frame f\nstep \"a\"\n{}", run(10)));
    let two = compiled(&format!("frame f\nstep \"a\"\n{}step \"b\"\n{}", run(10), run(5)));
    let count = |lesson: &Lesson| {
        lesson
            .plots
            .iter()
            .filter(|p| matches!(p.plot, crate::model::Plot::Integration { .. }))
            .map(|p| p.values(&lesson.frames).count())
            .sum::<usize>()
    };
    assert_eq!((count(&one), count(&two)), (10, 15));
    // `errors(f)` reads both runs, as its plot draws them: 15 values, the worst from either.
    let text = format!("frame f\nstep \"a\"\n{}step \"b\"\n{}expect count(errors(f)) = 15\n", run(10), run(5));
    assert_eq!(compiled(&text).check_count(), 1);
}

#[test]
fn swept_totals_a_step_s_motions_or_the_lesson_s() {
    // The sum issue 23's drone lesson kept by hand after every motion, and the total that
    // replaces it.
    let by_hand = "frame pilot\nlet turned = 0deg\nstep \"fly\"\nrepeat 10 as n\n\
                   rotate pilot global z n deg frames 4\nrotate pilot local x 2deg frames 2\n\
                   set turned = turned + swept(pilot)\nend\n";
    let lesson = compiled(&format!(
        "{by_hand}expect swept(pilot, step) = turned + 55deg\nexpect swept(pilot, lesson) = swept(pilot, step)\n\
         step \"still\"\nexpect swept(pilot, step) = 0deg\nrotate pilot global y 7deg\n\
         expect swept(pilot, step) = 7deg\nexpect swept(pilot, lesson) = turned + 62deg\n"
    ));
    assert_eq!(lesson.steps.iter().map(|s| s.checks.len()).sum::<usize>(), 5);
    // Asked for again and again after a long motion, the total is worked out once.
    let lesson = compiled(
        "frame f\nrotate f global z 90deg frames 200000\nlet total = 0deg\nrepeat 10000\n\
         set total = swept(f, lesson)\nend\nexpect total = 90deg within 1e-6\n",
    );
    assert_eq!(lesson.steps[0].checks.len(), 1);
}

#[test]
fn a_joint_turns_to_an_angle_about_its_own_axis_keeping_its_swing() {
    // Issue 23's arm reached −45° with `rotate wrist local x -135deg`, the delta worked out by hand.
    let lesson = compiled(
        "frame forearm at (2, 0, 0)\nframe wrist in forearm at (1, 0, 0)\nrotate wrist local x 90deg\n\
         rotate wrist local x to -45deg\nexpect wrist = q(x, -45deg)\n\
         rotate wrist global z 30deg\nrotate wrist local (1, 1, 0) 25deg\nlet before = wrist\nrotate wrist local x to 170deg\n\
         let after = wrist\n",
    );
    let value = |name: &str| match lesson.steps[0].lets.iter().find(|l| l.name == name).map(|l| l.value) {
        Some(Value::Quat(q)) => q,
        other => panic!("{name}: {other:?}"),
    };
    let (before, after) = (value("before"), value("after"));
    let x = glam::DVec3::X;
    assert!((crate::math::twist_angle(after, x).unwrap() - 170f64.to_radians()).abs() < 1e-12);
    // The swing, what is left once the twist is undone, is as it was.
    let swing = |q: glam::DQuat| q * glam::DQuat::from_axis_angle(x, -crate::math::twist_angle(q, x).unwrap());
    let (a, b) = (swing(before), swing(after));
    assert!(a.dot(b).abs() > 1.0 - 1e-12, "{a:?} {b:?}");
    // A half-turn swing leaves no angle about the axis to turn to.
    assert_eq!(
        evaluation_errors("frame hinge\nrotate hinge local y 180deg\nrotate hinge local x to 20deg\n"),
        [ErrorKind::NoJointAngle { frame: "hinge".into() }]
    );
    assert_eq!(
        evaluation_errors("vector v = (1, 0, 0)\nrotate v local x to 20deg\n"),
        [ErrorKind::LocalAxisOfVector("v".into())]
    );
}

#[test]
fn plot_expression_follows_any_number_or_angle_at_every_frame() {
    // Issue 23's lessons could plot built-in quantities only.
    let lesson = compiled(
        "frame pilot\nframe target = q(z, 60deg) at (3, 0, 0)\nplot angle(pilot, target) as error\n\
         plot norm(rotate(pilot, x) - (1, 0, 0))\nstep \"turn\"\nrotate pilot global z 60deg frames 20\n",
    );
    let series = |label: &str| {
        let plot =
            lesson.plots.iter().find(|p| matches!(&p.plot, Plot::Expression { label: l, .. } if l == label)).unwrap();
        let PlotData::Series { first_tick, values } = &plot.data else { panic!("{plot:?}") };
        (*first_tick, values.clone())
    };
    let (first, error) = series("error");
    assert_eq!(first, 0);
    // At step 0, at the tick between the steps, then at each of the 20 frames.
    assert_eq!(error.len(), 22);
    for (k, degrees) in error.iter().enumerate().skip(1) {
        let turned = 3.0 * (k as f64 - 1.0);
        assert!((degrees - (60.0 - turned)).abs() < 1e-9, "frame {k}: {degrees}");
    }
    // Without `as`, the legend names it as written; a number is plotted as it is.
    let (_, chord) = series("norm(rotate(pilot, x) - (1, 0, 0))");
    let last = chord.last().unwrap();
    assert!((last - 2.0 * 30f64.to_radians().sin()).abs() < 1e-12, "{last}");
    // What cannot be plotted is an error: a vector, a frame without its quantity, a value that
    // cannot be computed at some frame.
    let errors = evaluation_errors("frame b\nplot rotate(b, x)\n");
    assert!(matches!(&errors[..], [ErrorKind::Type { expected: "a number or an angle, to plot", .. }]), "{errors:?}");
    let errors = evaluation_errors("frame b\nplot b\n");
    assert!(matches!(&errors[..], [ErrorKind::Expected { .. }]), "{errors:?}");
    let errors = evaluation_errors(
        "frame a\nframe b = q(z, 30deg) at (2, 0, 0)\nplot 1 / (angle(a, b) / 1rad)\nrotate a global z 30deg frames 10\n",
    );
    assert!(matches!(&errors[..], [ErrorKind::NotFinite(_)]), "{errors:?}");
}

#[test]
fn an_integrate_s_omega_may_name_the_frame_for_a_closed_loop() {
    // Issue 23's drone turned towards its target in a `repeat` of `rotate pilot by
    // align(q_target inv(pilot), 1)^0.3`. Now ω reads the frame's state: a proportional
    // controller, ω = k rotvec(target · pilot⁻¹). Its axis stays put, so each exponential step
    // of dt shrinks the error by exactly k dt of itself: θ_N = θ_0 (1 − k dt)^N.
    let lesson = compiled(
        "frame pilot\nlet target = q(z, 90deg) q(x, 30deg)\nlet start = angle(pilot, target)\n\
         integrate pilot with 2 rotvec(align(target inv(pilot), 1)) in world by exponential for 4 seconds in 200 steps\n\
         let left = angle(pilot, target)\n",
    );
    let angle = |name: &str| match lesson.steps[0].lets.iter().find(|l| l.name == name).map(|l| l.value) {
        Some(Value::Angle(a)) => a,
        other => panic!("{name}: {other:?}"),
    };
    let expected = angle("start") * (1.0 - 2.0 * 0.02_f64).powi(200);
    assert!((angle("left") - expected).abs() < 1e-12, "{} against {expected}", angle("left"));
}

#[test]
fn trace_draws_a_child_frame_s_world_path_as_its_parent_carries_it() {
    // Issue 23's camera lesson turned a "boom" vector by hand beside the pivot to draw this.
    let lesson = compiled(
        "frame pivot\nframe camera in pivot = q(z, 90deg) at (3, 0, 1)\ntrace camera\ntrace camera\n\
         step \"orbit\"\nrotate pivot global z 180deg\nstep \"rise\"\nmove pivot to (0, 0, 1)\nstep \"still\"\n\
         rotate camera local z 30deg\n",
    );
    let traced: Vec<_> = lesson.paths.iter().filter(|p| p.owner == "camera" && p.frame.is_none()).collect();
    // One path a motion that carries the origin (traced once, however often asked): the orbit
    // and the rise, not the camera's turn on the spot.
    assert_eq!(traced.len(), 2, "{traced:?}");
    let orbit = &traced[0].strips[0].points;
    assert!(orbit.iter().all(|p| (p.truncate().length() - 3.0).abs() < 1e-9 && (p.z - 1.0).abs() < 1e-12), "{orbit:?}");
    assert!(orbit.first().unwrap().distance(glam::DVec3::new(3.0, 0.0, 1.0)) < 1e-12);
    assert!(orbit.last().unwrap().distance(glam::DVec3::new(-3.0, 0.0, 1.0)) < 1e-9);
    let rise = &traced[1].strips[0].points;
    assert!(rise.last().unwrap().distance(glam::DVec3::new(-3.0, 0.0, 2.0)) < 1e-9, "{rise:?}");
    assert!(orbit.len() <= crate::limits::MAX_PATH_POINTS as usize);
}

#[test]
fn tiny_angles_keep_their_digits_in_rotvec_log_and_the_angle_between_vectors() {
    // The second trial's numbers: rotvec(q(x, 1e-7 rad)) had length 9.884e-8, 1.2 % short,
    // and the angle between (1, 0, 0) and a vector 1e-9 rad from it was 0.
    let lesson = compiled(
        "let r = norm(rotvec(q(x, 1e-7 rad)))\nlet l = norm(vec(log(q(x, 1e-7 rad))))\n\
         let a = angle((1, 0, 0), normalize((1, 1e-9, 0)))\nlet b = angle((1, 0, 0), (1, 1e-7, 0))\n",
    );
    let number = |name: &str| match lesson.steps[0].lets.iter().find(|l| l.name == name).map(|l| l.value) {
        Some(Value::Number(x) | Value::Angle(x)) => x,
        other => panic!("{name}: {other:?}"),
    };
    let relative = |got: f64, want: f64| ((got - want) / want).abs();
    assert!(relative(number("r"), 1e-7) < 1e-12, "{}", number("r"));
    assert!(relative(number("l"), 5e-8) < 1e-12, "{}", number("l"));
    assert!(relative(number("a"), 1e-9) < 1e-12, "{}", number("a"));
    assert!(relative(number("b"), 1e-7_f64.atan()) < 1e-12, "{}", number("b"));
}

#[test]
fn an_integrate_in_a_together_cannot_read_a_frame_that_moves_beside_it() {
    // The second trial's repro: ω read `late` and `early` as they were before their `follow`s
    // (0.2 rad) or after them (8.2 rad), by the order of the lines, where 4.2 rad was right.
    let text = "let h = 0.1\nframe early at (0, -3, 0)\nframe late = q(z, (h^2) rad) at (0, 3, 0)\nframe seen at (0, 0, 2)\n\
                together\nfollow early with q(z, (t^2) rad) for 2 seconds in 20 steps\n\
                follow late with q(z, ((t + h)^2) rad) for 2 seconds in 20 steps\n\
                integrate seen with rotvec(late inv(early)) / h in world by exponential for 2 seconds in 20 steps\nend\n";
    let errors = evaluation_errors(text);
    assert!(
        matches!(&errors[..], [ErrorKind::MovesInTogether { name, statement: "integrate" }] if name == "late"),
        "{errors:?}"
    );
    // Through a function of the lesson's too; its own parameters are not the lesson's frames.
    let through = text
        .replace("together\n", "define quotient(a, b) = rotvec(b inv(a)) / h\ntogether\n")
        .replace("rotvec(late inv(early)) / h", "quotient(early, late)");
    assert!(matches!(&evaluation_errors(&through)[..], [ErrorKind::MovesInTogether { .. }]));
    // And through a function that a function calls.
    let deeper = text
        .replace("together\n", "define late_now(a) = late a\ndefine quotient(a) = rotvec(late_now(a)) / h\ntogether\n")
        .replace("rotvec(late inv(early)) / h", "quotient(1)");
    let errors = evaluation_errors(&deeper);
    assert!(
        matches!(&errors[..], [ErrorKind::MovesInTogether { name, .. }] if name == "late" || name == "early"),
        "{errors:?}"
    );
    let own = "define spin(late) = rotvec(late)\nframe body\nframe late\ntogether\n\
               integrate body with spin(q(z, 1 rad)) in world by exponential for 1 seconds in 10 steps\nend\n";
    assert_eq!(evaluation_errors(own), []);
    // Outside a `together` nothing moves beside it, and the frames are read as they are.
    assert_eq!(evaluation_errors(&text.replace("together\n", "").replace("\nend\n", "\n")), []);
}

#[test]
fn what_the_second_trial_could_not_write_directly() {
    // A frame takes a pose, a link's `dh`; `angle` takes 1 for the identity; `max` and `min`
    // take two or more numbers or angles.
    let lesson = compiled(
        "frame base at (1, 1, 0)\nframe link in base = dh(30deg, 0.5, 1, 90deg)\n\
         expect position(link) = (cos(30deg), sin(30deg), 0.5)\nexpect link = q(z, 30deg) q(x, 90deg)\n\
         expect angle(link, 1) = angle(q(z, 30deg) q(x, 90deg))\nexpect angle(-1, link) = angle(link)\n\
         expect max(1, 3, 2) = 3\nexpect min(10deg, 5deg, 7deg) = 5deg\nexpect max(2, -4) = 2\n",
    );
    assert_eq!(lesson.steps[0].checks.len(), 7);
    // A frame passed to a function of the lesson is the frame to the functions that want one.
    let lesson = compiled(
        "frame pivot at (1, 1, 0)\nframe camera in pivot = q(z, 90deg) at (3, 0, 1)\n\
         define forward(c) = rotate(world_orientation(c), z)\n\
         define aim(c, p) = angle(forward(c), normalize(p - world_position(c)))\nrotate pivot global z 90deg\n\
         expect forward(camera) = rotate(world_orientation(camera), z)\nexpect aim(camera, (1, 1, 1)) = angle(forward(camera), normalize((1, 1, 1) - world_position(camera)))\n",
    );
    assert_eq!(lesson.steps[0].checks.len(), 2);
    assert_eq!(
        evaluation_errors("frame b\nframe l in b = dh(30deg, 0.5, 1, 90deg) at (1, 0, 0)\n"),
        [ErrorKind::PoseAndAt]
    );
    let errors = evaluation_errors("let m = max(1, 2deg)\n");
    assert!(matches!(&errors[..], [ErrorKind::Type { expected: "a number, as the first is", .. }]), "{errors:?}");
}

#[test]
fn a_named_expression_plot_is_a_value_and_a_series_from_the_next_line_on() {
    // The second trial: `plot angle(d, 1) as err` then `expect max(err) > 0deg` said "unknown
    // name `err`".
    let lesson = compiled(
        "frame pilot\nframe target = q(z, 60deg) at (3, 0, 0)\nplot angle(pilot, target) as err\nstep \"turn\"\n\
         rotate pilot global z 60deg frames 20\nexpect err = 0deg\nexpect max(series(err)) = 60deg\n\
         expect min(series(err)) = 0deg\nexpect count(series(err)) = 22\nexpect err decreasing throughout\n\
         expect err < 60.000001deg throughout\n",
    );
    assert_eq!(lesson.steps[1].checks.len(), 6);
    let errors = evaluation_errors("let s = series(nothing)\n");
    assert!(matches!(&errors[..], [ErrorKind::NotAnExpressionPlot { name }] if name == "nothing"), "{errors:?}");
}

#[test]
fn a_hidden_vector_keeps_its_value_but_cannot_move_or_be_hidden_again() {
    let lesson = compiled("vector p = (1, 0, 0)\nstep \"a\"\nhide p\nexpect p = (1, 0, 0)\n");
    assert_eq!(lesson.vectors[0].hidden_at(), Some(lesson.steps[1].first_tick));
    assert!(lesson.vectors[0].drawn_at(0) && !lesson.vectors[0].drawn_at(lesson.steps[1].first_tick));
    let narration = crate::output::narration::markdown(&lesson, 1);
    assert!(narration.contains("- vector `p`: hidden"), "{narration}");
    assert!(matches!(
        &evaluation_errors("vector p = (1, 0, 0)\nhide p\nrotate p global z 90deg\n")[..],
        [ErrorKind::MovesHidden { what: "vector", name, .. }] if name == "p"
    ));
    assert!(matches!(
        &evaluation_errors("vector p = (1, 0, 0)\nhide p\nhide p\n")[..],
        [ErrorKind::AlreadyHidden { what: "vector", name, .. }] if name == "p"
    ));
    assert!(matches!(
        &evaluation_errors("let a = 1\nhide a\n")[..],
        [ErrorKind::WrongKind { found: "value", wanted: "vector or frame", .. }]
    ));
}

#[test]
fn a_hidden_frame_keeps_its_value_but_cannot_move_nor_leave_what_it_holds_shown() {
    let lesson = compiled(
        "frame b at (3, 0, 0)\nstep \"a\"\nrotate b global z 90deg\nstep \"b\"\nhide b\nexpect b = q(z, 90deg)\n",
    );
    let hidden = lesson.steps[2].first_tick;
    assert_eq!(lesson.frames[0].hidden_at(), Some(hidden));
    assert!(lesson.frames[0].drawn_at(hidden - 1) && !lesson.frames[0].drawn_at(hidden));
    assert!(lesson.world_pose(0, hidden - 1).is_some() && lesson.world_pose(0, hidden).is_none(), "not drawn");
    let narration = crate::output::narration::markdown(&lesson, 2);
    assert!(narration.contains("- frame `b`: hidden"), "{narration}");
    for motion in
        ["rotate b global z 90deg", "move b by (1, 0, 0)", "slerp b to c", "euler b intrinsic zyx (1deg, 2deg, 3deg)"]
    {
        let found = evaluation_errors(&format!("frame b\nframe c at (3, 0, 0)\nhide b\n{motion}\n"));
        assert!(
            matches!(&found[..], [ErrorKind::MovesHidden { what: "frame", name, .. }] if name == "b"),
            "{motion}: {found:?}"
        );
    }
    let found = evaluation_errors("frame b\nhide b\nhide b\n");
    assert!(matches!(&found[..], [ErrorKind::AlreadyHidden { what: "frame", .. }]), "{found:?}");
    // What it holds goes where it goes: hidden first, or an error.
    let found = evaluation_errors("frame b\nframe c in b at (1, 0, 0)\nhide b\n");
    assert!(matches!(&found[..], [ErrorKind::HidesHolder { held, .. }] if held == "frame `c`"), "{found:?}");
    let found = evaluation_errors("frame b\nvector v = (1, 0, 0) in b\nhide b\n");
    assert!(matches!(&found[..], [ErrorKind::HidesHolder { held, .. }] if held == "vector `v`"), "{found:?}");
    let lesson = compiled("frame b\nframe c in b at (1, 0, 0)\nvector v = (1, 0, 0) in b\nhide c\nhide v\nhide b\n");
    assert!(lesson.frames.iter().all(|f| f.hidden.is_some()));
}

#[test]
fn hide_paths_of_takes_the_roads_travelled_so_far_and_leaves_the_body_shown() {
    let lesson = compiled(
        "frame b at (3, 0, 0)\nvector v = (1, 0, 0)\ntrace b\nstep \"turn\"\nrotate b global z 90deg frames 5\n\
         rotate b global x 90deg frames 5\nrotate v global z 90deg frames 5\nstep \"compare\"\nhide paths of b\n\
         rotate b global y 90deg frames 5\n",
    );
    let erased = lesson.steps[2].first_tick;
    let of_b: Vec<_> = lesson.paths.iter().filter(|p| p.owner == "b").map(|p| (p.tick < erased, p.until)).collect();
    // Both turns of step 1 go, and the later one, traced after the `hide`, stays.
    assert_eq!(of_b.iter().filter(|(before, until)| *before && *until == Some(erased)).count(), 2, "{of_b:?}");
    assert!(of_b.iter().any(|(before, until)| !before && until.is_none()), "{of_b:?}");
    assert!(lesson.paths.iter().filter(|p| p.owner == "v").all(|p| p.until.is_none()), "v's stays");
    assert!(lesson.frames[0].hidden.is_none() && lesson.frames[0].drawn_at(erased), "b itself stays");
    let narration = crate::output::narration::markdown(&lesson, 2);
    assert_eq!(narration.matches("- the paths of frame `b`: hidden").count(), 1, "{narration}");
    // The path `trace` draws of a frame's origin goes with its own.
    let lesson =
        compiled("frame b\ntrace b\nstep \"move\"\nmove b to (2, 0, 0) frames 5\nstep \"on\"\nhide paths of b\n");
    assert_eq!(lesson.paths.len(), 2, "the move's and trace's: {:?}", lesson.paths);
    assert!(lesson.paths.iter().all(|p| p.until == Some(lesson.steps[2].first_tick)));
    // A vector's too; `hide paths` alone is a vector or a frame called `paths`.
    let lesson =
        compiled("vector paths = (1, 0, 0)\nrotate paths global z 90deg frames 5\nhide paths of paths\nhide paths\n");
    assert!(lesson.paths[0].until.is_some() && lesson.vectors[0].hidden.is_some());
    // Nothing traced, hidden already, or hidden with its owner: an error that says so.
    for text in [
        "frame b\nhide paths of b\n",
        "frame b\nrotate b global z 90deg frames 1\nhide paths of b\n",
        "frame b\nrotate b global z 90deg frames 5\nhide paths of b\nhide paths of b\n",
        "vector v = (1, 0, 0)\nrotate v global z 90deg frames 5\nhide v\nhide paths of v\n",
    ] {
        let found = evaluation_errors(text);
        assert!(matches!(&found[..], [ErrorKind::NoPathsShown { .. }]), "{text}: {found:?}");
    }
    let found = evaluation_errors("let a = 1\nhide paths of a\n");
    assert!(matches!(&found[..], [ErrorKind::WrongKind { found: "value", .. }]), "{found:?}");
    // A step that only takes a road away changes the screen.
    let lesson = compiled("frame b\nstep \"a\"\nrotate b global z 90deg frames 5\nstep \"b\"\nhide paths of b\n");
    let warnings = crate::output::warnings::warnings(&lesson);
    assert!(
        warnings.iter().all(|w| !matches!(w.kind, crate::error::warning::WarningKind::NothingChanges { .. })),
        "{warnings:?}"
    );
}

#[test]
fn the_world_s_axes_are_hidden_for_a_whole_lesson_or_not_at_all() {
    let lesson = compiled("hide world axes\nframe b at (3, 0, 0)\nstep \"turn\"\nrotate b global z 90deg\n");
    assert!(lesson.world_axes_hidden);
    assert_eq!(crate::output::camera::world_axes_drawn(&lesson), [false; 3]);
    assert!(crate::output::camera::world_labels(&crate::output::camera::camera(&lesson), &lesson).is_empty());
    assert!(!compiled("frame b\n").world_axes_hidden);
    // A vector called `world` is still hidden by `hide world`.
    let lesson = compiled("vector world = (1, 0, 0)\nstep \"a\"\nhide world\n");
    assert!(!lesson.world_axes_hidden && lesson.vectors[0].hidden_at().is_some());
    let found = evaluation_errors("frame b\nstep \"a\"\nhide world axes\n");
    assert!(matches!(&found[..], [ErrorKind::WorldAxesLate { .. }]), "{found:?}");
    let found = evaluation_errors("hide world axes\nhide world axes\n");
    assert!(matches!(&found[..], [ErrorKind::WorldAxesHiddenTwice { .. }]), "{found:?}");
}

#[test]
fn a_jump_of_one_frame_traces_nothing() {
    let lesson = compiled(
        "frame a\nvector v = (1, 0, 0) at (0, 3, 0)\nstep \"jump\"\nrotate a global z 90deg frames 1\n\
         rotate v global z 90deg frames 1\nmove a by (1, 0, 0) frames 1\nstep \"turn\"\nrotate a global z 90deg frames 2\n",
    );
    assert_eq!(lesson.paths.len(), 1, "only the turn of two frames: {:?}", lesson.paths);
    assert_eq!(lesson.paths[0].tick, lesson.steps[2].first_tick);
}

#[test]
fn a_label_is_hidden_by_its_words_as_written() {
    let text = "let a = 30deg\nlabel \"turned {{ a }}\" at (0, 0, 2)\nlabel \"here\" at (0, 0, 3)\nstep \"on\"\n\
                hide \"turned {{ a }}\"\n";
    let lesson = compiled(text);
    assert_eq!(lesson.labels[0].until, Some(lesson.steps[1].first_tick));
    assert_eq!(lesson.labels[1].until, None, "the other stays");
    // Words no label shown has: an error that lists those shown.
    let found = evaluation_errors(&text.replace("hide \"turned {{ a }}\"", "hide \"turned 30°\""));
    assert!(
        matches!(&found[..], [ErrorKind::NoSuchLabel { written, shown }] if written == "\"turned 30°\"" && shown.len() == 2),
        "{found:?}"
    );
}
