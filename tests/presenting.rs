//! `play` and `quiz`, driven through pipes as a script would drive them, and a live session
//! streamed to the official Rerun gRPC server on loopback.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use rerun::external::re_log_types::LogMsg;

use crate::support::{code, project, quatlesson, stderr, stdout};

fn with_input(args: &[&str], input: &str) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .current_dir(project())
        .env("NO_COLOR", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

#[test]
fn play_without_a_terminal_prints_every_step_in_order() {
    let output = with_input(&["play", "lessons/06-worked-example.lesson"], "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let text = stdout(&output);
    let mut at = 0;
    for title in [
        "Global X, then the new local Y, then the new local Z",
        "Step 1 of 7: Rotate v = (0, 1, 0) about X by 90°",
        "Step 4 of 7: Rotate about the new local y by 90°",
        "Step 7 of 7: Both turns as one: SLERP from the start to the final state",
    ] {
        let found = text[at..].find(title).unwrap_or_else(|| panic!("{title:?} missing or out of order in\n{text}"));
        at += found;
    }
    // Values, checks, questions and their answers are all there, as plain text.
    assert!(text.contains("• frame body: (w, x, y, z) = (0.5, 0.5, 0.5, 0.5)"), "{text}");
    assert!(text.contains("• ✔ z_world = (1, 0, 0) within 1e−12"), "{text}");
    assert!(text.contains("Question: Predict: where does the body's new local z axis point"), "{text}");
    assert!(text.contains("Answer: (1, 0, 0)"), "{text}");
    assert!(!text.contains("**") && !text.contains('\u{1b}'), "rendered, not raw markdown");
}

#[test]
fn quiz_checks_piped_answers_gives_hints_and_scores() {
    let answers = "(0, 0, 1)\n(0.5, 0.5, 0.5, 0.6)\n(-0.5, -0.5, -0.5, -0.5)\n(0, 0\n(1, 0, 0)\n";
    let output = with_input(&["quiz", "lessons/06-worked-example.lesson"], answers);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let text = stdout(&output);
    for expected in [
        "Question 1 of 3",
        "> (0, 0, 1)\nRight.",
        "Not quite: its z component is off by 0.1; an answer within 0.01 of the lesson's counts as right.",
        "Hint: Turn about the world axis the local y points along, (0, 0, 1)",
        "Right. You gave −q: it is the same rotation",
        "That is not a value I can read (expected `,` or `)`, found the end of the line); try again.",
        "Score: 3 of 3 right (2 on the first try).",
    ] {
        assert!(text.contains(expected), "missing {expected:?} in\n{text}");
    }
}

#[test]
fn quiz_reveals_the_answer_after_three_wrong_tries_and_stops_at_the_end_of_input() {
    let output = with_input(&["quiz", "lessons/06-worked-example.lesson"], "(1, 0, 0)\n(1, 1, 0)\n90deg\n");
    assert_eq!(code(&output), 1, "below full marks");
    let text = stdout(&output);
    assert!(text.contains("That is an angle, but the answer is a vector."), "{text}");
    assert!(text.contains("The answer is (0, 0, 1)."), "{text}");
    assert!(text.contains("(no more answers)"), "{text}");
    assert!(text.contains("Score: 0 of 3 right (0 on the first try)."), "{text}");
}

#[test]
fn spawn_without_a_viewer_says_how_to_install_one() {
    let output = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["play", "lessons/05-state-local-to-global.lesson", "--spawn"])
        .current_dir(project())
        .env("PATH", "")
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains("pip install rerun-sdk==0.36.3"), "{}", stderr(&output));
}

#[test]
fn connecting_to_nothing_says_so() {
    let port = free_port();
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let output = quatlesson(project(), &["play", "lessons/05-state-local-to-global.lesson", "--connect", &url]);
    assert_eq!(code(&output), 2);
    assert!(stderr(&output).contains(&format!("no Rerun viewer is listening at {url}")), "{}", stderr(&output));
}

/// The official Rerun CLI, serving gRPC on loopback and saving what it receives.
struct OfficialServer {
    child: Child,
    saved: PathBuf,
}

impl OfficialServer {
    fn start(dir: &Path) -> (Self, u16) {
        let port = free_port();
        let saved = dir.join("received.rrd");
        let child = Command::new(crate::support::rerun_cli())
            .args(["--bind", "127.0.0.1", "--port", &port.to_string(), "--save"])
            .arg(&saved)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("the Rerun CLI starts");
        wait_for_port(port);
        (Self { child, saved }, port)
    }

    /// Stops the server, the way Ctrl-C would, and returns what it saved.
    fn stop(mut self) -> PathBuf {
        interrupt(&self.child);
        let deadline = Instant::now() + Duration::from_secs(20);
        while self.child.try_wait().unwrap().is_none() {
            if Instant::now() > deadline {
                self.child.kill().ok();
                break;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        self.saved.clone()
    }
}

impl Drop for OfficialServer {
    fn drop(&mut self) {
        self.child.kill().ok();
    }
}

/// The SDK's own gRPC server, on loopback in this process: what a viewer would receive.
struct Receiver {
    runtime: tokio::runtime::Runtime,
    rx: re_log_channel::LogReceiver,
    stop: rerun::external::re_grpc_server::shutdown::Signal,
    port: u16,
}

impl Receiver {
    fn start() -> Self {
        use rerun::external::re_grpc_server::{ServerOptions, shutdown, spawn_with_recv};
        let port = free_port();
        let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
        let (stop, shutdown) = shutdown::shutdown();
        let address = std::net::SocketAddr::from(([127, 0, 0, 1], port));
        let (rx, _) = {
            let _inside = runtime.enter();
            spawn_with_recv(address, ServerOptions::default(), shutdown)
        };
        wait_for_port(port);
        Self { runtime, rx, stop, port }
    }

    /// The data chunks received, once nothing more has come for a second.
    fn chunks(&self) -> Vec<rerun::log::Chunk> {
        let mut chunks = Vec::new();
        while let Ok(message) = self.rx.recv_timeout(Duration::from_secs(1)) {
            if let Some(re_log_channel::DataSourceMessage::LogMsg(LogMsg::ArrowMsg(store, arrow))) = message.into_data()
                && store.is_recording()
            {
                chunks.push(rerun::log::Chunk::from_arrow_msg(&arrow).expect("a chunk"));
            }
        }
        chunks
    }
}

impl Drop for Receiver {
    fn drop(&mut self) {
        self.stop.stop();
        let _ = &self.runtime;
    }
}

fn wait_for_port(port: u16) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(Instant::now() < deadline, "the gRPC server did not start listening");
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

fn interrupt(child: &Child) {
    let status = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(status.success());
}

/// What a live session of lesson 05 must have delivered: a narration for each step, in order,
/// and the body turned.
fn assert_lesson_05_arrived(chunks: &[rerun::log::Chunk]) {
    let narrations: Vec<String> = crate::recording::texts(chunks, "/narration");
    assert_eq!(narrations.len(), 4, "{narrations:#?}");
    assert!(narrations[1].contains("Step 1 of 3: Rotate the body about X by 90°"), "{}", narrations[1]);
    let q = crate::recording::last_quaternion(chunks, "/world/frames/body");
    crate::assert_same_rotation!(
        q,
        glam::DQuat::from_xyzw(std::f64::consts::FRAC_1_SQRT_2, 0.0, 0.0, std::f64::consts::FRAC_1_SQRT_2),
        1e-6
    );
}

#[test]
fn a_lesson_streams_live_to_a_grpc_server_on_loopback() {
    let receiver = Receiver::start();
    let url = format!("rerun+http://127.0.0.1:{}/proxy", receiver.port);
    let args = ["play", "lessons/05-state-local-to-global.lesson", "--connect", &url, "--seconds-per-rotation", "0.1"];
    let output = with_input(&args, "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert_lesson_05_arrived(&receiver.chunks());
}

#[test]
#[ignore = "needs the official Rerun CLI (pip install rerun-sdk==0.36.3); .ci/run installs it"]
fn a_lesson_streams_live_to_the_official_rerun_server() {
    let dir = tempfile::tempdir().unwrap();
    let (server, port) = OfficialServer::start(dir.path());
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let args = ["play", "lessons/05-state-local-to-global.lesson", "--connect", &url, "--seconds-per-rotation", "0.1"];
    let output = with_input(&args, "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    std::thread::sleep(Duration::from_millis(500));
    let saved = server.stop();
    assert_lesson_05_arrived(&crate::recording::read_rrd_leniently(&saved));
}

/// Starts `play --save` and interrupts it in the middle of the first step's animation.
fn interrupted_session(dir: &Path) -> PathBuf {
    let saved = dir.join("session.rrd");
    let mut child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["play", "lessons/06-worked-example.lesson", "--seconds-per-rotation", "3", "--save"])
        .arg(&saved)
        .current_dir(project())
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(2500));
    assert!(child.try_wait().unwrap().is_none(), "still playing");
    interrupt(&child);
    let output = child.wait_with_output().unwrap();
    assert_eq!(code(&output), 130, "{}", stderr(&output));
    assert!(saved.is_file(), "{}", stderr(&output));
    // No temporary file is left beside it.
    let names: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["session.rrd"]);
    saved
}

#[test]
fn interrupting_play_save_still_leaves_a_complete_recording() {
    let dir = tempfile::tempdir().unwrap();
    let saved = interrupted_session(dir.path());
    assert!(crate::recording::verify(&saved) > 5);
}

#[test]
#[ignore = "needs the official Rerun CLI (pip install rerun-sdk==0.36.3); .ci/run installs it"]
fn interrupting_play_save_leaves_a_recording_the_official_cli_verifies() {
    let dir = tempfile::tempdir().unwrap();
    let saved = interrupted_session(dir.path());
    let verify = Command::new(crate::support::rerun_cli()).args(["rrd", "verify"]).arg(&saved).output().unwrap();
    assert!(verify.status.success(), "{}", String::from_utf8_lossy(&verify.stderr));
}

#[test]
fn a_session_played_in_order_sends_each_thing_once_in_few_chunks() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("session.rrd");
    let args = ["play", "lessons/06-worked-example.lesson", "--seconds-per-rotation", "0.05", "--save"];
    let output = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .arg(&saved)
        .current_dir(project())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(crate::recording::verify(&saved) > 5);
    let chunks = crate::recording::read_rrd_leniently(&saved);
    let lesson = quatlesson::compile(&quatlesson::source::Source::new(
        "06.lesson",
        &std::fs::read_to_string(project().join("lessons/06-worked-example.lesson")).unwrap(),
    ))
    .unwrap();
    // Each path is sent once, when its motion starts: a step that carries on from the one before
    // does not send the scene again.
    for path in &lesson.paths {
        let entity = format!("/world/paths/{}/{}", path.owner, path.number);
        assert_eq!(chunks.iter().filter(|c| c.entity_path().to_string() == entity).count(), 1, "{entity}");
    }
    let clears = chunks.iter().filter(|c| c.entity_path().to_string() == "/world/frames").count();
    assert_eq!(clears, 1, "the scene is cleared once, at the start");
    // The body's frame-by-frame rows are gathered into a chunk per step, not one per frame.
    let body = chunks.iter().filter(|c| c.entity_path().to_string() == "/world/frames/body").count();
    assert!(body <= 2 * lesson.steps.len(), "{body} chunks for the body's transform");
}

// --- Traps a teacher fell into ---

const ANGLES: &str = "lesson \"Angles\"\nframe body\nstep \"Guess\"\n\
                      ask \"How far?\" answer 31.5deg within 0.5\n\
                      ask \"And now?\" answer 31.5deg within 0.5deg\n\
                      say \"Tiny: {{ 1e-7 deg }} and {{ 3e-9 rad }}.\"\n\
                      say \"| axis | angle |\\n|---|---|\\n| x | 90° |\\n| y | 45° |\"\n";

fn in_folder(args: &[&str], input: &str, env: &[(&str, &str)]) -> std::process::Output {
    let dir = crate::support::folder_with(&[("angles.lesson", ANGLES)]);
    let mut command = Command::new(env!("CARGO_BIN_EXE_quatlesson"));
    command.args(args).current_dir(dir.path()).env_remove("NO_COLOR");
    for (key, value) in env {
        command.env(key, value);
    }
    let mut child = command.stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

#[test]
fn an_angle_s_tolerance_is_in_degrees_with_or_without_a_unit() {
    let output = in_folder(&["quiz", "angles.lesson"], "20\n31.8\n20\n31.3deg\n", &[("NO_COLOR", "1")]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let text = stdout(&output);
    assert_eq!(
        text.matches("Not quite: it is off by 11.5°; an answer within 0.5° of the lesson's counts as right.").count(),
        2,
        "{text}"
    );
    assert!(text.contains("Score: 2 of 2 right (0 on the first try)."), "{text}");
}

#[test]
fn small_angles_are_written_small_and_tables_keep_their_columns() {
    let output = in_folder(&["play", "angles.lesson"], "", &[("NO_COLOR", "1")]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("Tiny: 1e−7° and 1.7e−7°."), "{text}");
    assert!(text.contains("axis │ angle\n─────┼──────\nx    │ 90°\ny    │ 45°"), "{text}");
}

#[test]
fn color_never_and_no_color_are_honoured_by_play_and_quiz() {
    for (args, input) in [(&["play", "angles.lesson"][..], ""), (&["quiz", "angles.lesson"][..], "31.5\n31.5\n")] {
        let never = in_folder(&[args, &["--color", "never"]].concat(), input, &[]);
        assert!(!stdout(&never).contains('\u{1b}'), "{args:?} --color never");
        let no_color = in_folder(args, input, &[("NO_COLOR", "1")]);
        assert!(!stdout(&no_color).contains('\u{1b}'), "{args:?} with NO_COLOR");
        let always = in_folder(&[args, &["--color", "always"]].concat(), input, &[]);
        assert!(stdout(&always).contains('\u{1b}'), "{args:?} --color always");
    }
}

#[test]
fn quiz_grades_exits_1_below_full_marks_and_writes_json_for_a_grade_book() {
    // One right of three: exit 1, as a failed check.
    let answers = "(0, 0, 1)\n(1, 0, 0, 0)\n(1, 0, 0, 0)\n(1, 0, 0, 0)\n";
    let output = with_input(&["quiz", "lessons/06-worked-example.lesson"], answers);
    assert_eq!(code(&output), 1, "{}", stdout(&output));
    assert!(stdout(&output).contains("Score: 1 of 3 right (1 on the first try)."), "{}", stdout(&output));
    // With --json, standard output holds the score alone; the questions go to standard error.
    let output = with_input(&["quiz", "--json", "lessons/06-worked-example.lesson"], answers);
    assert_eq!(code(&output), 1);
    assert!(stderr(&output).contains("Question 1 of 3"), "{}", stderr(&output));
    let graded: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
    assert_eq!(graded["file"], "lessons/06-worked-example.lesson");
    assert_eq!((graded["questions"].as_u64(), graded["right"].as_u64()), (Some(3), Some(1)));
    assert_eq!(graded["full_marks"], false);
    assert_eq!(graded["answers"][0]["right"], true);
    assert_eq!(graded["answers"][1]["tries"], 3);
    // The answers ran out at the third question: asked, never answered.
    assert_eq!(graded["answers"][2]["tries"], 0);
    assert_eq!(graded["answers"].as_array().unwrap().len(), 3);
}

#[test]
fn a_quiz_of_a_lesson_without_questions_says_so() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("plain.lesson"), "lesson \"Plain\"\nframe b\n").unwrap();
    let output = crate::support::quatlesson(dir.path(), &["quiz", "plain.lesson"]);
    assert_eq!(code(&output), 0);
    assert_eq!(stdout(&output), "quiz: Plain asks no questions: a lesson asks them with `ask`.\n");
}
