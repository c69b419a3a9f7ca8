//! A lesson page as a student uses it, in Chromium: the step bar, the keys and the address move
//! the viewer's time into the step; dragging the viewer's cursor moves the bar and the text;
//! answers are checked in the page with the verdicts of `quatlesson quiz`; the viewer's panels
//! fold away and come back; and a class downloads the viewer once.

use std::process::{Command, Stdio};
use std::time::Duration;

use crate::browser::{browser, difference, open};
use crate::support::{PlayWeb, Served, project};

/// Seconds on the `time` timeline, as the viewer counts them.
const NS: f64 = 1e9;

/// The viewer's time on the `time` timeline, in seconds, and whether it plays.
fn viewer_time(page: &crate::browser::Opened, id: &str) -> (f64, bool) {
    let time = page.eval(&format!("window.quatlesson.handle.get_time_for_timeline({id:?}, 'time')"));
    let playing = page.eval(&format!("window.quatlesson.handle.get_playing({id:?})"));
    (time.as_f64().unwrap_or(f64::NAN) / NS, playing == serde_json::Value::Bool(true))
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_step_bar_the_keys_and_the_address_move_the_viewer_into_the_step_and_back() {
    let served = Served::start(project(), &["lessons"]);
    let browser = browser();
    let page = open(&browser, &served.url("lessons/06-worked-example.html#step-2"));
    let id = page.recording();
    let spans = page.eval("JSON.stringify(window.quatlesson.spans)");
    let spans: Vec<(f64, f64)> = serde_json::from_str(spans.as_str().unwrap()).unwrap();
    assert_eq!(spans.len(), 8, "step 0 and seven steps");
    let inside = |step: usize, time: f64| {
        let next = spans.get(step + 1).map_or(f64::INFINITY, |s| s.0);
        time >= spans[step].0 - 1e-6 && time < next
    };
    // `#step-2` opens at step 2 and plays its motion to its end, then stops there.
    page.wait("window.quatlesson.step() === 2", Duration::from_secs(30));
    let ended = format!(
        "!window.quatlesson.handle.get_playing({id:?}) && \
         Math.abs(window.quatlesson.handle.get_time_for_timeline({id:?}, 'time') - {} * 1e9) < 1e6",
        spans[2].1
    );
    page.wait(&ended, Duration::from_secs(30));

    // A click on step 3 moves the viewer's time into step 3.
    page.eval("document.querySelector('.stepbar a[data-step=\"3\"]').click()");
    page.wait("window.quatlesson.step() === 3 && window.location.hash === '#step-3'", Duration::from_secs(10));
    std::thread::sleep(Duration::from_millis(500));
    let (time, _) = viewer_time(&page, &id);
    assert!(inside(3, time), "step 3 is {:?}, the viewer is at {time} s", spans[3]);
    assert!(page.eval("document.getElementById('step-3').classList.contains('current')").as_bool().unwrap());

    // → enters step 4 and plays it to its end; ← shows step 3 again at once.
    page.tab.press_key("ArrowRight").unwrap();
    page.wait("window.quatlesson.step() === 4 && window.location.hash === '#step-4'", Duration::from_secs(10));
    let ended4 = format!(
        "!window.quatlesson.handle.get_playing({id:?}) && \
         Math.abs(window.quatlesson.handle.get_time_for_timeline({id:?}, 'time') - {} * 1e9) < 1e6",
        spans[4].1
    );
    page.wait(&ended4, Duration::from_secs(30));
    page.tab.press_key("ArrowLeft").unwrap();
    page.wait("window.quatlesson.step() === 3", Duration::from_secs(10));
    let (time, playing) = viewer_time(&page, &id);
    assert!((time - spans[3].1).abs() < 1e-3 && !playing, "back at step 3's end at once, not {time} s");

    // The browser's back button goes back a step: to #step-4, as it was entered.
    page.eval("window.history.back()");
    page.wait("window.quatlesson.step() === 4 && window.location.hash === '#step-4'", Duration::from_secs(10));

    // A number key jumps to that step.
    page.tab.press_key("6").unwrap();
    page.wait("window.quatlesson.step() === 6", Duration::from_secs(10));
    std::thread::sleep(Duration::from_millis(500));
    assert!(inside(6, viewer_time(&page, &id).0));

    // A student drags the viewer's own cursor into step 1: the bar and the text follow.
    page.eval(&format!("window.quatlesson.handle.set_time_for_timeline({id:?}, 'time', {} * 1e9)", spans[1].0 + 0.5));
    page.wait(
        "window.quatlesson.step() === 1 && document.getElementById('step-1').classList.contains('current') && \
         document.querySelector('.stepbar a[aria-current]').dataset.step === '1'",
        Duration::from_secs(10),
    );
}

/// A lesson asking one question of each kind `quiz` names.
#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn a_step_without_a_motion_opens_on_its_own_text_not_the_step_before_s() {
    // At 0.7 s a rotation, motions of 61 frames take 0.711666… s, so step 3 starts at a time that
    // is not a whole nanosecond: a time the page truncated to the nanosecond showed step 2.
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("lessons")).unwrap();
    std::fs::write(
        dir.path().join("lessons/still.lesson"),
        "lesson \"Still\"\nframe b at (0, 3, 0)\nstep \"one\"\nrotate b global z 90deg frames 61\n\
         step \"two\"\nrotate b global x 90deg frames 61\nstep \"three\"\nlabel \"still\" at (0, 0, 2)\n",
    )
    .unwrap();
    let served = Served::start(dir.path(), &["lessons", "--seconds-per-rotation", "0.7"]);
    let browser = browser();
    let page = open(&browser, &served.url("lessons/still.html#step-3"));
    let id = page.recording();
    page.wait("window.quatlesson.step() === 3", Duration::from_secs(30));
    let spans = page.eval("JSON.stringify(window.quatlesson.spans)");
    let spans: Vec<(f64, f64)> = serde_json::from_str(spans.as_str().unwrap()).unwrap();
    assert!((spans[3].0 * NS).fract() != 0.0, "the step's start is not a whole nanosecond: {}", spans[3].0);
    #[expect(clippy::cast_possible_truncation, reason = "as the recording rounds it")]
    let logged = (spans[3].0 * NS).round() as i64;
    let settled = format!("window.quatlesson.handle.get_time_for_timeline({id:?}, 'time') >= {logged}");
    page.wait(&settled, Duration::from_secs(30));
}

const QUESTIONS: &str = r#"frame body
step "Questions"
ask "A vector?" answer (0, 0, 1) hint "It points up."
ask "An angle?" answer 90deg within 0.5deg hint "A right angle."
ask "A quaternion?" answer (0.5, 0.5, 0.5, 0.5)
ask "A number?" answer sqrt(2)/2
step "Answers"
"#;

/// Right, wrong and malformed answers to each question, with the verdict both must give.
const ANSWERS: &[(usize, &str, &str)] = &[
    (0, "(0, 0, 1)", "right"),
    (0, "(0,0,1.005)", "right"),
    (0, "2*(0, 0, 0.5)", "right"),
    (0, "-(0, 0, -1)", "right"),
    (0, "(0, 1, 0)", "wrong"),
    (0, "(1/2, 0, sqrt(3)/2)", "wrong"),
    (0, "(0, 0, 1) + (0, 0, 0.5)", "wrong"),
    (0, "90deg", "wrong kind"),
    (0, "(0, 0", "unreadable"),
    (0, "(0, 0, 1))", "unreadable"),
    (1, "90", "right"),
    (1, "90deg", "right"),
    (1, "90°", "right"),
    (1, "pi/2 rad", "right"),
    (1, "2*45deg", "right"),
    (1, "180deg/2", "right"),
    (1, "90.4deg", "right"),
    (1, "91", "wrong"),
    (1, "(1+1)deg", "wrong"),
    (1, "sin(30deg)", "wrong"),
    (1, "(0, 0, 1)", "wrong kind"),
    (1, "90 deg deg", "unreadable"),
    (1, "90degs", "unreadable"),
    (2, "(0.5, 0.5, 0.5, 0.5)", "right"),
    (2, "(1/2, 1/2, 1/2, 1/2)", "right"),
    (2, "(-0.5, -0.5, -0.5, -0.5)", "other sign"),
    // A quaternion scaled or negated is read, as the language reads it.
    (2, "-(-0.5, -0.5, -0.5, -0.5)", "right"),
    (2, "2*(0.25, 0.25, 0.25, 0.25)", "right"),
    (2, "(1, 1, 1, 1)/2", "right"),
    (2, "(1, 0, 0, 0)", "wrong"),
    (2, "1", "wrong"),
    (2, "(0.5, 0.5)", "wrong"),
    (2, "(0, 0, 1)", "wrong kind"),
    (2, "abc", "unreadable"),
    (3, "sqrt(2)/2", "right"),
    (3, "0.7071", "right"),
    (3, "1/sqrt(2)", "right"),
    (3, "cos(45deg)", "right"),
    (3, "2^-0.5", "right"),
    (3, "0.8", "wrong"),
    (3, "pi", "wrong"),
    (3, "1e", "unreadable"),
    (3, "1 +", "unreadable"),
];

/// The right answers, to get past the questions before the one asked.
const RIGHT: [&str; 4] = ["(0, 0, 1)", "90deg", "(0.5, 0.5, 0.5, 0.5)", "sqrt(2)/2"];

/// What `quiz` says to `answer`, given to question `index` of `lesson` after the answers
/// `right` to those before: everything after it echoes the answer.
fn quiz_reply(lesson: &std::path::Path, right: &[&str], index: usize, answer: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["quiz"])
        .arg(lesson)
        .env("NO_COLOR", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let input: String = right[..index].iter().map(|a| format!("{a}\n")).collect::<String>() + answer + "\n";
    std::io::Write::write_all(child.stdin.as_mut().unwrap(), input.as_bytes()).unwrap();
    let text = String::from_utf8_lossy(&child.wait_with_output().unwrap().stdout).into_owned();
    let question = text.split(&format!("Question {} of", index + 1)).nth(1).expect("the question was asked").to_owned();
    question.split(&format!("> {answer}\n")).nth(1).expect("the answer was echoed").to_owned()
}

/// `quiz`'s verdict on `answer` to question `index`, and the difference it names.
fn quiz_verdict(lesson: &std::path::Path, index: usize, answer: &str) -> (String, Option<f64>) {
    let said = quiz_reply(lesson, &RIGHT, index, answer);
    let verdict = if said.starts_with("Right. You gave −q") {
        "other sign"
    } else if said.starts_with("Right.") {
        "right"
    } else if said.starts_with("Not quite") {
        "wrong"
    } else if said.starts_with("That is a") || said.starts_with("That is an") || said.starts_with("That is three") {
        "wrong kind"
    } else if said.contains("That is not a value I can read") {
        "unreadable"
    } else {
        panic!("an answer quiz said nothing known to: {said}")
    };
    let by = said
        .split_once(" is off by ")
        .and_then(|(_, rest)| rest.split([';', '°']).next())
        .and_then(|number| number.parse().ok());
    (verdict.to_owned(), by)
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_page_checks_answers_as_quiz_does_right_wrong_and_malformed_alike() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("lessons")).unwrap();
    let lesson = dir.path().join("lessons/questions.lesson");
    std::fs::write(&lesson, QUESTIONS).unwrap();
    let served = Served::start(dir.path(), &["lessons"]);
    let browser = browser();
    let page = open(&browser, &served.url("lessons/questions.html"));
    page.wait("!!window.quatlesson && !!window.quatlesson.judge", Duration::from_secs(120));
    let mut disagreements = Vec::new();
    for &(index, answer, expected) in ANSWERS {
        let (quiz, quiz_by) = quiz_verdict(&lesson, index, answer);
        let judged = page.eval(&format!(
            "JSON.stringify(window.quatlesson.judge(document.getElementById('question-1-{index}'), {answer:?}))"
        ));
        let judged: serde_json::Value = serde_json::from_str(judged.as_str().unwrap()).unwrap();
        let page_verdict = judged["verdict"].as_str().unwrap().to_owned();
        let page_by = judged["by"].as_f64();
        let by_agrees = match (quiz_by, page_by) {
            // quiz writes six decimals, or two figures below 1e-3; and degrees for an angle.
            (Some(q), Some(p)) => {
                let p = if index == 1 { p.to_degrees() } else { p };
                (q - p).abs() <= 1e-6_f64.max(q.abs() * 0.05)
            }
            (None, None) => true,
            _ => false,
        };
        if quiz != expected || page_verdict != expected || !by_agrees {
            disagreements.push(format!(
                "question {index}, {answer:?}: expected {expected}, quiz {quiz} ({quiz_by:?}), page {page_verdict} ({page_by:?})"
            ));
        }
    }
    assert!(disagreements.is_empty(), "{disagreements:#?}");

    // And as a student sees it: a wrong answer with its hint, a malformed one, then the right one.
    let submit = |answer: &str| {
        page.eval(&format!(
            "(() => {{ const f = document.getElementById('question-1-0'); f.elements.answer.value = {answer:?}; \
             f.requestSubmit(); return f.querySelector('.verdict').textContent; }})()"
        ))
        .as_str()
        .unwrap()
        .to_owned()
    };
    let wrong = submit("(0, 1, 0)");
    assert!(
        wrong.starts_with(
            "Not quite: its y component is off by 1; an answer within 0.01 of the lesson's counts as right."
        ) && wrong.contains("Hint: It points up."),
        "{wrong}"
    );
    let malformed = submit("(0, 0");
    assert!(malformed.starts_with("That is not a value I can read"), "{malformed}");
    assert_eq!(submit("(0, 0, 1)"), "Right.");
    let angle = page.eval(
        "(() => { const f = document.getElementById('question-1-1'); f.elements.answer.value = '91'; f.requestSubmit(); \
         return f.querySelector('.verdict').textContent; })()",
    );
    assert!(
        angle
            .as_str()
            .unwrap()
            .starts_with("Not quite: it is off by 1°; an answer within 0.5° of the lesson's counts as right."),
        "{angle}"
    );
}

/// Questions with an `accept` condition, one of each kind of answer, using every operation a
/// condition may apply; and the lesson's own answer to each, to get past it in `quiz`.
const CONDITIONS: &str = r#"vector a = (1, 0, 0)
step "Conditions"
ask "Q0" answer q(z, 180deg) accept rotate(answer, a) = -a
ask "Q1" answer (0, 1, 0) accept dot(normalize(answer), a) = 0 within 0.001
ask "Q2" answer 120deg accept answer > 90deg
ask "Q3" answer q(z, 120deg) accept angle(answer) > 90deg
ask "Q4" answer 2 accept answer * answer - 4 = 0 within 0.5
ask "Q5" answer q(x, 90deg) accept angle(inv(answer) * q(x, 90deg)) < 10deg
ask "Q6" answer (0, 0, 1) accept cross(answer, a).y - answer.z / 2 + norm(answer) = 1.5 within 0.01
ask "Q7" answer q(y, 30deg) accept angle(conj(answer) (answer + 1) / 2, answer) - 1deg > angle(answer, 1)
ask "Q8" answer q(x, 45deg) accept angle(answer) > 30deg and angle(answer) < 60deg and norm(answer) = 1
ask "Q9" answer (1, 1, 0) accept angle(answer, a) = 45deg within 15
step "Seen"
"#;
const CONDITION_RIGHT: [&str; 10] = [
    "(0, 0, 0, 1)",
    "(0, 1, 0)",
    "120",
    "(0.5, 0, 0, 0.8660254)",
    "2",
    "(0.7071068, 0.7071068, 0, 0)",
    "(0, 0, 1)",
    "(0.9659258, 0, 0.2588190, 0)",
    "(0.9238795, 0.3826834, 0, 0)",
    "(1, 1, 0)",
];

/// What `quiz` says first to `answer`, given to question `index` of `lesson` after the right
/// answers to those before.
fn quiz_says(lesson: &std::path::Path, right: &[&str], index: usize, answer: &str) -> String {
    quiz_reply(lesson, right, index, answer).lines().next().unwrap_or_default().to_owned()
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_page_grades_a_condition_as_quiz_does_word_for_word_on_random_answers() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("lessons")).unwrap();
    let lesson = dir.path().join("lessons/conditions.lesson");
    std::fs::write(&lesson, CONDITIONS).unwrap();
    let served = Served::start(dir.path(), &["lessons"]);
    let browser = browser();
    let page = open(&browser, &served.url("lessons/conditions.html"));
    page.wait("!!window.quatlesson && !!window.quatlesson.judge", Duration::from_secs(120));
    // xorshift64*, so that a failure names answers that come again.
    let mut state = 0x2545_F491_4F6C_DD1D_u64;
    let mut random = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        #[expect(clippy::cast_precision_loss, reason = "53 random bits")]
        let unit = (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        format!("{:.3}", unit * 4.0 - 2.0)
    };
    let (mut seen_right, mut seen_refused, mut disagreements) = (0, 0, Vec::new());
    for (index, right) in CONDITION_RIGHT.iter().enumerate() {
        let components = [4, 3, 1, 4, 1, 4, 3, 4, 4, 3][index];
        let mut answers: Vec<String> = (0..6)
            .map(|_| {
                let c: Vec<String> = (0..components).map(|_| random()).collect();
                if components == 1 { c[0].clone() } else { format!("({})", c.join(", ")) }
            })
            .collect();
        // The edges: the lesson's own, zero, and its negative; and bounds met up to rounding.
        answers.push((*right).to_owned());
        if index == 8 {
            answers.extend(
                ["(0.9659258, 0.2588190, 0, 0)", "(0.8660254, 0.5, 0, 0)", "(0.92, 0.38, 0, 0)"].map(String::from),
            );
        }
        if index == 9 {
            answers.extend(["(cos(30deg), sin(30deg), 0)", "(cos(60deg), sin(60deg), 0)"].map(String::from));
        }
        answers.push(if components == 1 { "0".to_owned() } else { format!("({})", vec!["0"; components].join(", ")) });
        answers.push(format!("-{right}"));
        for answer in &answers {
            let quiz = quiz_says(&lesson, &CONDITION_RIGHT, index, answer);
            let said = page.eval(&format!(
                "(() => {{ const f = document.getElementById('question-1-{index}'); f.dataset.tries = '0'; \
                 f.elements.answer.value = {answer:?}; f.requestSubmit(); return f.querySelector('.verdict').textContent; }})()"
            ));
            let said = said.as_str().unwrap();
            if said.starts_with("Right.") {
                seen_right += 1;
            } else {
                seen_refused += 1;
            }
            // The page says on one line what quiz says on two: the verdict, then the hint; and
            // it shows quiz's `code` as code.
            if !said.starts_with(&quiz.replace('`', "")) || quiz.is_empty() {
                disagreements.push(format!("Q{index} {answer}:\n  quiz {quiz}\n  page {said}"));
            }
        }
    }
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n"));
    assert!(seen_right >= 12 && seen_refused >= 12, "{seen_right} right, {seen_refused} refused");
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_viewers_panels_fold_away_and_come_back_with_one_control() {
    let served = Served::start(project(), &["lessons"]);
    let browser = browser();
    // Step 3 has no motion: the picture holds still.
    let page = open(&browser, &served.url("lessons/06-worked-example.html#step-3"));
    page.recording();
    page.wait("window.quatlesson.step() === 3", Duration::from_secs(30));
    std::thread::sleep(Duration::from_secs(4));
    let folded = page.canvas_pixels();
    page.eval("document.getElementById('full-viewer').click()");
    std::thread::sleep(Duration::from_secs(3));
    let full = page.canvas_pixels();
    assert_eq!(page.eval("document.getElementById('full-viewer').getAttribute('aria-pressed')"), "true");
    page.eval("document.getElementById('full-viewer').click()");
    std::thread::sleep(Duration::from_secs(3));
    let again = page.canvas_pixels();
    let (opened, closed) = (difference(&folded, &full), difference(&folded, &again));
    assert!(
        opened > 4.0 * closed.max(0.25),
        "the panels changed the picture by {opened}, folding them back left {closed}"
    );
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn a_first_lesson_costs_at_most_12_mb_and_a_second_at_most_300_kb() {
    let served = Served::start(project(), &["lessons"]);
    let browser = browser();
    // What the browser itself says it transferred, page and resources.
    let transferred = "performance.getEntriesByType('navigation').concat(performance.getEntriesByType('resource'))\
                       .reduce((sum, e) => sum + e.transferSize, 0)";
    let first = open(&browser, &served.url("lessons/06-worked-example.html"));
    first.recording();
    std::thread::sleep(Duration::from_secs(2));
    let first_bytes = first.eval(transferred).as_f64().unwrap();
    first.tab.navigate_to(&served.url("lessons/07-composition.html")).unwrap().wait_until_navigated().unwrap();
    first.wait(
        "!!(window.quatlesson && window.quatlesson.handle && window.quatlesson.handle.get_active_recording_id())",
        Duration::from_secs(120),
    );
    std::thread::sleep(Duration::from_secs(2));
    let second_bytes = first.eval(transferred).as_f64().unwrap();
    println!("first lesson view: {first_bytes} bytes; second: {second_bytes} bytes");
    assert!(first_bytes <= 12e6, "the first lesson view transferred {first_bytes} bytes");
    assert!(second_bytes <= 300e3, "the second lesson view transferred {second_bytes} bytes");
}

/// How many pixels of the viewer's 3D view (the left half of its canvas) differ between two
/// screenshots of the page, by more than a shade.
fn changed_in_scene(page: &crate::browser::Opened, a: &[u8], b: &[u8]) -> usize {
    let rect = page.eval(
        "JSON.stringify((() => { const r = document.getElementById('viewer').getBoundingClientRect(); \
         return [Math.round(r.left), Math.round(r.top), Math.round(r.width / 2), Math.round(r.height), window.innerWidth]; })())",
    );
    let [left, top, width, height, page_width]: [usize; 5] = serde_json::from_str(rect.as_str().unwrap()).unwrap();
    let mut changed = 0;
    for y in top..top + height {
        for x in left..left + width {
            let at = (y * page_width + x) * 4;
            let (Some(p), Some(q)) = (a.get(at..at + 3), b.get(at..at + 3)) else { continue };
            let d: u32 = p.iter().zip(q).map(|(u, v)| u32::from(u.abs_diff(*v))).sum();
            if d > 60 {
                changed += 1;
            }
        }
    }
    changed
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn with_serve_a_wrong_answer_is_drawn_in_the_scene_beside_the_truth() {
    let served = Served::start(project(), &["lessons"]);
    let browser = browser();
    // Step 0 asks where v = (0, 1, 0) points after 90° about X, and holds still.
    let page = open(&browser, &served.url("lessons/06-worked-example.html#step-0"));
    page.recording();
    page.wait("window.quatlesson.step() === 0", Duration::from_secs(30));
    std::thread::sleep(Duration::from_secs(4));
    let before = page.canvas_pixels();
    std::thread::sleep(Duration::from_secs(2));
    let still = page.canvas_pixels();
    let noise = changed_in_scene(&page, &before, &still);
    let verdict = page.eval(
        "(() => { const f = document.getElementById('question-0-0'); f.elements.answer.value = '(1, 1, 0)'; \
         f.requestSubmit(); return f.querySelector('.verdict').textContent; })()",
    );
    assert!(verdict.as_str().unwrap().starts_with("Not quite"), "{verdict}");
    std::thread::sleep(Duration::from_secs(5));
    let after = page.canvas_pixels();
    let drawn = changed_in_scene(&page, &still, &after);
    assert!(drawn > 200 && drawn > 5 * noise, "the scene changed in {drawn} pixels with the answer, {noise} without");
    // The lesson is still open, at the same step.
    assert_eq!(page.eval("window.quatlesson.step()"), serde_json::json!(0));
    let id = page.eval("window.quatlesson.handle.get_active_recording_id()");
    assert!(id.as_str().is_some_and(|id| id.starts_with("06-worked-example-")), "{id}");
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn a_play_web_page_follows_the_presenter_asks_the_step_s_question_and_draws_the_answer() {
    let mut play = PlayWeb::start("lessons/06-worked-example.lesson", &["--seconds-per-rotation", "0.2"]);
    let port = play.port;
    let browser = browser();
    let page = open(&browser, &format!("http://127.0.0.1:{port}/"));
    let id = page.recording();
    page.wait(
        "window.quatlesson.step() === 0 && document.getElementById('step-0').classList.contains('current')",
        Duration::from_secs(30),
    );
    std::thread::sleep(Duration::from_secs(3));
    let still = page.canvas_pixels();
    let verdict = page.eval(
        "(() => { const f = document.getElementById('question-0-0'); f.elements.answer.value = '(1, 1, 0)'; \
         f.requestSubmit(); return f.querySelector('.verdict').textContent; })()",
    );
    assert!(verdict.as_str().unwrap().starts_with("Not quite"), "{verdict}");
    std::thread::sleep(Duration::from_secs(4));
    let after = page.canvas_pixels();
    let drawn = changed_in_scene(&page, &still, &after);
    assert!(drawn > 200, "the scene changed in {drawn} pixels with the answer");
    assert_eq!(page.eval("window.quatlesson.handle.get_active_recording_id()"), serde_json::json!(id));
    // The presenter goes on: the page shows step 1, and its text.
    play.press(b"\r");
    page.wait(
        "window.quatlesson.step() === 1 && document.getElementById('step-1').classList.contains('current')",
        Duration::from_secs(30),
    );
    play.quit();
}
