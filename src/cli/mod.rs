//! The command line: `record`, `check`, `values`, `snapshot`, `list`, `site`, `serve`, `play`,
//! `quiz`.
//!
//! Exit codes: 0 success; 1 a lesson is wrong (syntax, evaluation or a failed `expect`), with
//! every error of the file printed; 2 the command failed (usage, unreadable or unwritable path);
//! 130 interrupted (Ctrl-C), after cleaning up. A reader that stops reading
//! (`quatlesson list | head -n 1`) ends the command quietly, as a pipeline expects.

/// [`say`] with `format!` arguments.
macro_rules! say {
    ($($arg:tt)*) => { crate::cli::outcome::say(format_args!($($arg)*)) };
}

mod args;
mod course;
mod files;
pub mod help;
mod outcome;
mod parallel;

use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context as _, bail};
use clap::Parser;

pub use self::args::{Cli, Command};
use self::files::{create_dir, lesson_files, read_lesson, recording_name};
use self::outcome::{Failure, Outcome, is_closed_pipe, say};
use crate::error::diagnostic::LessonWarnings;
use crate::format::count;
use crate::interactive::live::{Live, Viewer};
use crate::interactive::terminal::ColorChoice;
use crate::model::Lesson;
use crate::output::timing::Pace;
use crate::output::{recording, snapshot, values};
use crate::source::Source;

/// Runs the command line and returns the exit code.
#[must_use]
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let mut run = Run { color: cli.color, worst: Outcome::Success };
    if let Err(error) = run.command(cli.command) {
        run.fail(Failure::Command(error));
    }
    ExitCode::from(run.worst as u8)
}

struct Run {
    color: ColorChoice,
    worst: Outcome,
}

impl Run {
    /// Reports a failure, once, and remembers the worst.
    fn fail(&mut self, failure: Failure) {
        let (outcome, text) = match failure {
            Failure::Stop => return,
            Failure::Command(error) if is_closed_pipe(&error) => return,
            Failure::Lesson(errors) => {
                (Outcome::LessonWrong, errors.render(self.color.enabled(std::io::stderr().is_terminal())))
            }
            Failure::Command(error) => (Outcome::CommandFailed, format!("error: {error:#}\n")),
        };
        // Standard error closed too: nothing more can be said, and the exit code says the rest.
        let _ = std::io::stderr().write_all(text.as_bytes());
        self.worst = self.worst.max(outcome);
    }

    /// Does `work` for each file in turn, reporting each failure, until told to stop.
    fn each(&mut self, files: &[PathBuf], mut work: impl FnMut(&mut Self, &Path) -> Result<(), Failure>) {
        for file in files {
            match work(self, file) {
                Ok(()) => {}
                Err(Failure::Stop) => return,
                Err(failure) => self.fail(failure),
            }
        }
    }

    /// Does `work` for the items, several at once, reporting each outcome (the line it says, or
    /// its failure) in the items' order, until told to stop.
    fn each_at_once<T: Sync>(&mut self, items: &[T], work: impl Fn(&T) -> Result<String, Failure> + Sync) {
        parallel::in_order(items, work, |outcome| match outcome.and_then(|line| say!("{line}")) {
            Ok(()) => true,
            Err(Failure::Stop) => false,
            Err(failure) => {
                self.fail(failure);
                true
            }
        });
    }

    fn command(&mut self, command: Command) -> anyhow::Result<()> {
        match command {
            Command::Help { topic } => {
                let text = help::help(topic.as_deref())?;
                if let Err(failure) = say(format_args!("{}", text.trim_end())) {
                    self.fail(failure);
                }
            }
            Command::Record { lessons, out, out_dir, until_step, seconds_per_rotation } => {
                let pace = pace(seconds_per_rotation)?;
                let files = lesson_files(&lessons)?;
                if out.is_some() && files.len() > 1 {
                    bail!("-o names one recording, but {} lessons were given: use --out-dir for several", files.len());
                }
                if out.is_none() {
                    create_dir(&out_dir)?;
                }
                let targets: Vec<(PathBuf, PathBuf)> = files
                    .iter()
                    .map(|file| (file.clone(), out.clone().unwrap_or_else(|| out_dir.join(recording_name(file)))))
                    .collect();
                same_target(&targets)?;
                let cancel = on_interrupt()?;
                self.each_at_once(&targets, |(file, target)| {
                    if cancel.load(Ordering::Relaxed) {
                        return Err(Failure::Stop);
                    }
                    record(file, target, until_step, pace, &cancel)
                });
                if cancel.load(Ordering::Relaxed) {
                    self.worst = Outcome::Interrupted;
                }
            }
            Command::Check { lessons, deny_warnings } => self.each(&lesson_files(&lessons)?, |run, file| {
                let (lesson, source) = load(file)?;
                let warnings = crate::output::warnings::warnings(&lesson);
                if !warnings.is_empty() {
                    let text = LessonWarnings { source, warnings: warnings.clone() }
                        .render(run.color.enabled(std::io::stderr().is_terminal()));
                    let _ = std::io::stderr().write_all(text.as_bytes());
                    if deny_warnings {
                        run.worst = run.worst.max(Outcome::LessonWrong);
                        let denied = count(warnings.len(), "warning", "warnings");
                        let _ = writeln!(std::io::stderr(), "{}: {denied}, denied by --deny-warnings", file.display());
                        return Ok(());
                    }
                }
                let warned = if warnings.is_empty() {
                    String::new()
                } else {
                    format!(", {}", count(warnings.len(), "warning", "warnings"))
                };
                say!(
                    "ok {}: {}, {}{warned}",
                    file.display(),
                    count(lesson.last_step(), "step", "steps"),
                    count(lesson.check_count(), "check holds", "checks hold")
                )
            }),
            Command::Values { lesson, json } => self.each(&[lesson], |_, file| {
                let (lesson, _) = load(file)?;
                let text = if json { values::json(&lesson) } else { values::text(&lesson) };
                say!("{}", text.trim_end_matches('\n'))
            }),
            Command::Snapshot { update, lessons } => {
                self.each(&lesson_files(&lessons)?, |run, file| run.snapshot(file, update));
            }
            Command::Site { lessons, out, title, seconds_per_rotation } => {
                let started = std::time::Instant::now();
                let pace = pace(seconds_per_rotation)?;
                let files = lesson_files(&lessons)?;
                course::check_pages(&files)?;
                let stop = on_interrupt()?;
                self.each_course(&files, pace, |_, course| {
                    course::site(&course, &files, &out, title.clone(), started, &stop)
                });
                if stop.load(Ordering::Relaxed) {
                    self.worst = self.worst.max(Outcome::Interrupted);
                }
            }
            Command::Serve { lessons, bind, port, watch, title, seconds_per_rotation } => {
                let pace = pace(seconds_per_rotation)?;
                let files = lesson_files(&lessons)?;
                course::check_pages(&files)?;
                let folders = files::lesson_folders(&lessons);
                for file in &files {
                    files::read_served_lesson(file, &folders)?;
                }
                let stop = on_interrupt()?;
                let options = course::ServeOptions { bind, port, watch, title, pace, color: self.color };
                self.each_course(&files, pace, |_, course| course::serve(course, &lessons, &options, &stop));
                if stop.load(Ordering::Relaxed) {
                    self.worst = self.worst.max(Outcome::Interrupted);
                }
            }
            Command::Play { lesson, connect, spawn, web, bind, port, save, seconds_per_rotation } => {
                let pace = pace(seconds_per_rotation)?;
                let viewer = if spawn {
                    Some(Viewer::Spawn)
                } else if web {
                    Some(Viewer::Web { bind, port })
                } else {
                    connect.map(Viewer::Connect)
                };
                self.each(&[lesson], |run, file| {
                    let (lesson, source) = load(file)?;
                    Ok(run.play(&lesson, &source, viewer.as_ref(), save.as_deref(), pace)?)
                });
            }
            Command::Quiz { lesson, json } => self.each(&[lesson], |run, file| {
                let (lesson, _) = load(file)?;
                let terminal = if json { std::io::stderr().is_terminal() } else { std::io::stdout().is_terminal() };
                let style = crate::interactive::quiz::Style {
                    color: run.color.enabled(terminal),
                    echo: !std::io::stdin().is_terminal(),
                };
                let mut input = std::io::stdin().lock();
                let score = if json {
                    crate::interactive::quiz::run(&lesson, &mut input, &mut std::io::stderr().lock(), style)
                } else {
                    crate::interactive::quiz::run(&lesson, &mut input, &mut std::io::stdout().lock(), style)
                }
                .context("cannot run the quiz")?;
                if json {
                    say!("{}", crate::interactive::quiz::json(&file.display().to_string(), &lesson, &score))?;
                }
                // Below full marks the quiz exits 1, as a failed check does: a script can grade by it.
                if !score.full_marks() {
                    run.worst = run.worst.max(Outcome::LessonWrong);
                }
                Ok(())
            }),
            Command::List { dir } => self.each(&lesson_files(&[dir])?, |run, file| {
                let name = file.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                match load(file) {
                    Ok((lesson, _)) => {
                        let steps = count(lesson.last_step(), "step ", "steps");
                        say!("{name:<36} {steps:>9}  {}", lesson.title)
                    }
                    // The listing names a broken lesson; `check` shows why.
                    Err(Failure::Lesson(_)) => {
                        run.worst = run.worst.max(Outcome::LessonWrong);
                        say!("{name:<36}   ? steps  (has errors: run `quatlesson check {}`)", file.display())
                    }
                    Err(failure) => Err(failure),
                }
            }),
        }
        Ok(())
    }

    fn play(
        &mut self,
        lesson: &Lesson,
        source: &Source,
        viewer: Option<&Viewer>,
        save: Option<&Path>,
        pace: Pace,
    ) -> anyhow::Result<()> {
        // Ctrl-C (or a kill) ends the presentation the way `q` does, so the terminal is restored
        // and a recording being saved gets its footer.
        let stop = on_interrupt()?;
        let id = recording::recording_id(lesson, source.text());
        let mut live = Live::start(lesson, &id, viewer, save, pace)?;
        if !live.web_addresses().is_empty() {
            let addresses = live.web_addresses().join(" or ");
            let _ = writeln!(
                std::io::stderr(),
                "students open {addresses} in a browser; each step reaches it as you show it"
            );
        }
        let color = self.color.enabled(std::io::stdout().is_terminal());
        let presented = if std::io::stdin().is_terminal() {
            crate::interactive::present::interactive(lesson, &mut live, &stop, color)
        } else {
            crate::interactive::present::print_all(lesson, &mut live, &mut std::io::stdout().lock(), color, &stop)
        };
        let finished = live.finish();
        presented?;
        if stop.load(Ordering::Relaxed) {
            self.worst = self.worst.max(Outcome::Interrupted);
        }
        if let Some(save) = save {
            finished.with_context(|| format!("cannot save the session to {}", save.display()))?;
            let _ = writeln!(std::io::stderr(), "saved the session to {}", save.display());
        }
        Ok(())
    }

    fn snapshot(&mut self, file: &Path, update: bool) -> Result<(), Failure> {
        let (lesson, _) = load(file)?;
        let now = values::Values::of(&lesson);
        let kept_path = snapshot::path_for(file);
        if update {
            crate::output::atomic::write(&kept_path, now.text().as_bytes()).map_err(anyhow::Error::new)?;
            return say!("wrote {}", kept_path.display());
        }
        let kept = match std::fs::read_to_string(&kept_path) {
            Ok(kept) => kept,
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => {
                self.worst = self.worst.max(Outcome::LessonWrong);
                return say!(
                    "{}: no snapshot {}: run `quatlesson snapshot --update {}`",
                    file.display(),
                    kept_path.display(),
                    file.display()
                );
            }
            Err(error) => {
                return Err(anyhow::Error::new(error).context(format!("cannot read {}", kept_path.display())).into());
            }
        };
        let changes = snapshot::diff(&values::read(&kept), &now);
        if changes.is_empty() {
            return say!("ok {}: values match {}", file.display(), kept_path.display());
        }
        self.worst = self.worst.max(Outcome::LessonWrong);
        say!("{}: {} differ from {}:", file.display(), count(changes.len(), "value", "values"), kept_path.display())?;
        for change in changes {
            say!("{change}")?;
        }
        say!("(if the change is meant, run `quatlesson snapshot --update {}`)", file.display())
    }
}

/// A flag that Ctrl-C (or a kill) sets, so that work in progress can stop cleanly; a second
/// Ctrl-C ends the process at once.
fn on_interrupt() -> anyhow::Result<Arc<AtomicBool>> {
    let flag = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register_conditional_shutdown(signal, 130, Arc::clone(&flag))?;
        signal_hook::flag::register(signal, Arc::clone(&flag))?;
    }
    Ok(flag)
}

impl Run {
    /// Loads every lesson and records it, reporting the lessons that are wrong; then, if all
    /// are right, does `work` with the course.
    fn each_course(
        &mut self,
        files: &[PathBuf],
        pace: Pace,
        work: impl FnOnce(&mut Self, Vec<course::CourseLesson>) -> Result<(), Failure>,
    ) {
        let mut lessons = Vec::new();
        let mut wrong = false;
        parallel::in_order(
            files,
            |file| course::record(file, pace),
            |recorded| {
                match recorded {
                    Ok(lesson) => lessons.push(lesson),
                    Err(failure) => {
                        wrong = true;
                        self.fail(failure);
                    }
                }
                true
            },
        );
        if wrong {
            let _ = writeln!(std::io::stderr(), "error: nothing was written: the lessons above must check first");
            return;
        }
        match work(self, lessons) {
            Ok(()) | Err(Failure::Stop) => {}
            Err(failure) => self.fail(failure),
        }
    }
}

/// Reads and compiles a lesson.
pub(crate) fn load(file: &Path) -> Result<(Lesson, Source), Failure> {
    let source = read_lesson(file)?;
    match crate::compile(&source) {
        Ok(lesson) => Ok((lesson, source)),
        Err(errors) => Err(Failure::Lesson(Box::new(errors))),
    }
}

fn record(
    file: &Path,
    target: &Path,
    until_step: Option<usize>,
    pace: Pace,
    cancel: &AtomicBool,
) -> Result<String, Failure> {
    let (lesson, source) = load(file)?;
    let lesson = match until_step {
        Some(step) => lesson.until_step(step),
        None => lesson,
    };
    let id = recording::recording_id(&lesson, source.text());
    let opening = if until_step.is_some() { recording::Opening::AtEnd } else { recording::Opening::AtStart };
    let options = recording::RecordOptions { opening, layout: recording::Layout::Viewer, pace, cancel };
    recording::write_rrd(&lesson, &id, options, target).with_context(|| format!("cannot record {}", file.display()))?;
    Ok(format!(
        "recorded {} → {} ({}, {})",
        file.display(),
        target.display(),
        count(lesson.last_step(), "step", "steps"),
        count(lesson.ticks as usize, "frame", "frames")
    ))
}

/// Refuses to record two lessons into one file, where the second would replace the first.
fn same_target(targets: &[(PathBuf, PathBuf)]) -> anyhow::Result<()> {
    let mut seen: std::collections::HashMap<&Path, &Path> = std::collections::HashMap::new();
    for (file, target) in targets {
        if let Some(first) = seen.insert(target, file) {
            bail!(
                "{} and {} would both be recorded to {}: record them into different folders with --out-dir",
                first.display(),
                file.display(),
                target.display()
            );
        }
    }
    Ok(())
}

fn pace(seconds_per_rotation: f64) -> anyhow::Result<Pace> {
    if !(seconds_per_rotation.is_finite() && (0.01..=3600.0).contains(&seconds_per_rotation)) {
        bail!("--seconds-per-rotation must be from 0.01 to 3600, not {seconds_per_rotation}");
    }
    Ok(Pace { seconds_per_rotation, held_for_reading: true })
}
