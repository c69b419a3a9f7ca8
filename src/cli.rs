//! The command line: `record`, `check`, `values`, `snapshot`, `list`, `play`, `quiz`.
//!
//! Exit codes: 0 success; 1 a lesson is wrong (syntax, evaluation or a failed `expect`), with
//! every error of the file printed; 2 the command failed (usage, unreadable or unwritable path);
//! 130 interrupted (Ctrl-C), after cleaning up.

use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, bail};
use clap::{Parser, Subcommand, ValueEnum};

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use crate::error::diagnostic::LessonErrors;
use crate::interactive::live::{DEFAULT_URL, Live, Viewer};
use crate::interactive::terminal::ColorChoice;
use crate::limits::MAX_LESSON_BYTES;
use crate::model::Lesson;
use crate::output::timing::{DEFAULT_SECONDS_PER_ROTATION, Pace};
use crate::output::{recording, snapshot, values};
use crate::source::Source;

/// Lessons on 3D rotations with quaternions, recorded for the Rerun viewer.
#[derive(Debug, Parser)]
#[command(name = "quatlesson", version, about, long_about = None)]
pub struct Cli {
    /// When to colour error messages.
    #[arg(long, value_enum, default_value_t = Color::Auto, global = true)]
    pub color: Color,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// When to colour error messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Color {
    /// When standard error is a terminal and `NO_COLOR` is not set.
    Auto,
    /// Always.
    Always,
    /// Never.
    Never,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Record lessons as Rerun recordings (.rrd), one per lesson.
    Record {
        /// Lesson files, or folders whose .lesson files are all recorded.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
        /// The recording to write (one lesson only).
        #[arg(short, long, value_name = "OUT.rrd", conflicts_with = "out_dir")]
        out: Option<PathBuf>,
        /// The folder to write recordings to, as <lesson-file-stem>.rrd.
        #[arg(long, value_name = "DIR", default_value = "recordings")]
        out_dir: PathBuf,
        /// Stop the recording at the end of this step; the viewer then opens it there.
        #[arg(long, value_name = "STEP")]
        until_step: Option<usize>,
        /// How long each rotation takes on the `time` timeline.
        #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_SECONDS_PER_ROTATION)]
        seconds_per_rotation: f64,
    },
    /// Parse and evaluate lessons and test every `expect`; write nothing.
    Check {
        /// Lesson files or folders.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
    },
    /// Print the state at the end of each step.
    Values {
        /// The lesson file.
        lesson: PathBuf,
        /// Print JSON, at full precision, instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Compare each lesson's values with the snapshot kept beside it (NAME.values).
    Snapshot {
        /// Write the snapshots instead of comparing.
        #[arg(long)]
        update: bool,
        /// Lesson files or folders.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
    },
    /// Present a lesson step by step in the terminal, optionally live in a Rerun viewer.
    ///
    /// Keys: Enter or → next step, ← or b back, a number then Enter jumps, q quits. Without a
    /// terminal on standard input it prints every step in order and exits.
    Play {
        /// The lesson file.
        lesson: PathBuf,
        /// Stream each step to a running Rerun viewer as it is shown.
        #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_URL, conflicts_with = "spawn")]
        connect: Option<String>,
        /// Start a Rerun viewer (`rerun` must be on the PATH) and stream to it.
        #[arg(long)]
        spawn: bool,
        /// Also save the session, as presented, to this recording.
        #[arg(long, value_name = "FILE.rrd")]
        save: Option<PathBuf>,
        /// How long each rotation takes when it is streamed.
        #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_SECONDS_PER_ROTATION)]
        seconds_per_rotation: f64,
    },
    /// Ask a lesson's questions and check the answers typed (or piped) in.
    Quiz {
        /// The lesson file.
        lesson: PathBuf,
    },
    /// List lessons with their titles and step counts.
    List {
        /// The folder.
        #[arg(default_value = "lessons")]
        dir: PathBuf,
    },
}

/// Runs the command line and returns the exit code.
#[must_use]
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let choice = match cli.color {
        Color::Auto => ColorChoice::Auto,
        Color::Always => ColorChoice::Always,
        Color::Never => ColorChoice::Never,
    };
    let mut run = Run { color: choice, worst: Outcome::Success };
    if let Err(error) = run.command(cli.command) {
        run.fail(Failure::Command(error));
    }
    ExitCode::from(run.worst as u8)
}

/// How a run ended, worst last.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Outcome {
    Success = 0,
    LessonWrong = 1,
    CommandFailed = 2,
    /// Stopped by Ctrl-C or a kill, after cleaning up.
    Interrupted = 130,
}

/// Why one lesson's work did not happen.
enum Failure {
    Lesson(Box<LessonErrors>),
    Command(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(error: anyhow::Error) -> Self {
        Self::Command(error)
    }
}

struct Run {
    color: ColorChoice,
    worst: Outcome,
}

impl Run {
    /// Reports a failure, once, and remembers the worst.
    fn fail(&mut self, failure: Failure) {
        // A reader that stopped reading (`quatlesson values x | head`) is not a failure of any
        // command.
        if let Failure::Command(error) = &failure
            && error.chain().any(|cause| {
                cause.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
            })
        {
            return;
        }
        let (outcome, text) = match failure {
            Failure::Lesson(errors) => {
                (Outcome::LessonWrong, errors.render(self.color.enabled(std::io::stderr().is_terminal())))
            }
            Failure::Command(error) => (Outcome::CommandFailed, format!("error: {error:#}\n")),
        };
        eprint!("{text}");
        self.worst = self.worst.max(outcome);
    }

    fn command(&mut self, command: Command) -> anyhow::Result<()> {
        match command {
            Command::Record { lessons, out, out_dir, until_step, seconds_per_rotation } => {
                let pace = pace(seconds_per_rotation)?;
                let files = lesson_files(&lessons)?;
                if out.is_some() && files.len() > 1 {
                    bail!("-o names one recording, but {} lessons were given: use --out-dir for several", files.len());
                }
                if out.is_none() {
                    create_dir(&out_dir)?;
                }
                let cancel = on_interrupt()?;
                for file in files {
                    if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                        break;
                    }
                    let target = out.clone().unwrap_or_else(|| out_dir.join(recording_name(&file)));
                    if let Err(failure) = record(&file, &target, until_step, pace, &cancel) {
                        self.fail(failure);
                    }
                }
                if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                    self.worst = Outcome::Interrupted;
                }
            }
            Command::Check { lessons } => {
                for file in lesson_files(&lessons)? {
                    match load(&file) {
                        Ok((lesson, _)) => {
                            let checks = lesson.check_count();
                            println!("ok {}: {} steps, {checks} checks hold", file.display(), lesson.last_step());
                        }
                        Err(failure) => self.fail(failure),
                    }
                }
            }
            Command::Values { lesson, json } => match load(&lesson) {
                Ok((lesson, _)) => {
                    let text = if json { values::json(&lesson) + "\n" } else { values::text(&lesson) };
                    write_stdout(&text)?;
                }
                Err(failure) => self.fail(failure),
            },
            Command::Snapshot { update, lessons } => {
                for file in lesson_files(&lessons)? {
                    if let Err(failure) = self.snapshot(&file, update) {
                        self.fail(failure);
                    }
                }
            }
            Command::Play { lesson, connect, spawn, save, seconds_per_rotation } => {
                let pace = pace(seconds_per_rotation)?;
                let viewer = if spawn { Some(Viewer::Spawn) } else { connect.map(Viewer::Connect) };
                match load(&lesson) {
                    Ok((lesson, source)) => self.play(&lesson, &source, viewer.as_ref(), save.as_deref(), pace)?,
                    Err(failure) => self.fail(failure),
                }
            }
            Command::Quiz { lesson } => match load(&lesson) {
                Ok((lesson, _)) => {
                    let color = self.color.enabled(std::io::stdout().is_terminal());
                    let style = crate::interactive::quiz::Style { color, echo: !std::io::stdin().is_terminal() };
                    let mut input = std::io::stdin().lock();
                    let mut output = std::io::stdout().lock();
                    crate::interactive::quiz::run(&lesson, &mut input, &mut output, style)
                        .context("cannot run the quiz")?;
                }
                Err(failure) => self.fail(failure),
            },
            Command::List { dir } => {
                for file in lesson_files(&[dir])? {
                    let name = file.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                    match load(&file) {
                        Ok((lesson, _)) => println!("{name:<36} {:>3} steps  {}", lesson.last_step(), lesson.title),
                        // The listing names a broken lesson; `check` shows why.
                        Err(Failure::Lesson(_)) => {
                            println!("{name:<36}   ? steps  (has errors: run `quatlesson check {}`)", file.display());
                            self.worst = self.worst.max(Outcome::LessonWrong);
                        }
                        Err(failure) => self.fail(failure),
                    }
                }
            }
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
        let mut live = Live::start(lesson, &id, viewer, save, pace, Arc::clone(&stop))?;
        let color = self.color.enabled(std::io::stdout().is_terminal());
        let presented = if std::io::stdin().is_terminal() {
            crate::interactive::present::interactive(lesson, &mut live, &stop, color)
        } else {
            crate::interactive::present::print_all(lesson, &mut live, &mut std::io::stdout().lock(), color, &stop)
        };
        let finished = live.finish();
        presented?;
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            self.worst = self.worst.max(Outcome::Interrupted);
        }
        if let Some(save) = save {
            finished.with_context(|| format!("cannot save the session to {}", save.display()))?;
            eprintln!("saved the session to {}", save.display());
        }
        Ok(())
    }

    fn snapshot(&mut self, file: &Path, update: bool) -> Result<(), Failure> {
        let (lesson, _) = load(file)?;
        let now = values::Values::of(&lesson);
        let kept_path = snapshot::path_for(file);
        if update {
            crate::output::atomic::write(&kept_path, now.text().as_bytes())
                .with_context(|| format!("cannot write {}", kept_path.display()))?;
            println!("wrote {}", kept_path.display());
            return Ok(());
        }
        let kept = match std::fs::read_to_string(&kept_path) {
            Ok(kept) => kept,
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => {
                println!(
                    "{}: no snapshot {}: run `quatlesson snapshot --update {}`",
                    file.display(),
                    kept_path.display(),
                    file.display()
                );
                self.worst = self.worst.max(Outcome::LessonWrong);
                return Ok(());
            }
            Err(error) => {
                return Err(anyhow::Error::new(error).context(format!("cannot read {}", kept_path.display())).into());
            }
        };
        let changes = snapshot::diff(&values::read(&kept), &now);
        if changes.is_empty() {
            println!("ok {}: values match {}", file.display(), kept_path.display());
        } else {
            println!("{}: {} value(s) differ from {}:", file.display(), changes.len(), kept_path.display());
            for change in changes {
                println!("{change}");
            }
            println!("(if the change is meant, run `quatlesson snapshot --update {}`)", file.display());
            self.worst = self.worst.max(Outcome::LessonWrong);
        }
        Ok(())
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

/// Reads and compiles a lesson.
fn load(file: &Path) -> Result<(Lesson, Source), Failure> {
    let size = std::fs::metadata(file).with_context(|| format!("cannot read {}", file.display()))?.len();
    if size > MAX_LESSON_BYTES {
        let message =
            format!("{} has {size} bytes; a lesson may have at most {MAX_LESSON_BYTES} (16 MiB)", file.display());
        return Err(Failure::Command(anyhow::anyhow!(message)));
    }
    let bytes = std::fs::read(file).with_context(|| format!("cannot read {}", file.display()))?;
    let source = Source::from_bytes(file.display().to_string(), &bytes);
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
) -> Result<(), Failure> {
    let (lesson, source) = load(file)?;
    let lesson = match until_step {
        Some(step) => lesson.until_step(step),
        None => lesson,
    };
    let id = recording::recording_id(&lesson, source.text());
    let opening = if until_step.is_some() { recording::Opening::AtEnd } else { recording::Opening::AtStart };
    let options = recording::RecordOptions { opening, pace, cancel };
    recording::write_rrd(&lesson, &id, options, target).with_context(|| format!("cannot record {}", file.display()))?;
    println!(
        "recorded {} → {} ({} steps, {} frames)",
        file.display(),
        target.display(),
        lesson.last_step(),
        lesson.ticks
    );
    Ok(())
}

/// `<stem>.rrd`: only the lesson's file name is used, so a recording lands in the chosen folder
/// whatever the lesson is called.
fn recording_name(lesson: &Path) -> PathBuf {
    let stem = lesson.file_stem().map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    // `..lesson` has the stem `.`: never a name that means a folder.
    let stem = if stem.is_empty() || stem.chars().all(|c| c == '.') { "lesson".to_owned() } else { stem };
    PathBuf::from(format!("{stem}.rrd"))
}

/// The lesson files named: files as they are, folders by their `*.lesson` files, in name order.
fn lesson_files(inputs: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for input in inputs {
        let metadata = std::fs::metadata(input).with_context(|| format!("cannot read {}", input.display()))?;
        if !metadata.is_dir() {
            files.push(input.clone());
            continue;
        }
        let mut found: Vec<PathBuf> = std::fs::read_dir(input)
            .with_context(|| format!("cannot read the folder {}", input.display()))?
            .map(|entry| entry.map(|e| e.path()))
            .collect::<Result<_, _>>()
            .with_context(|| format!("cannot read the folder {}", input.display()))?;
        found.retain(|path| path.extension().is_some_and(|ext| ext == "lesson") && path.is_file());
        if found.is_empty() {
            bail!("the folder {} has no .lesson files", input.display());
        }
        found.sort();
        files.extend(found);
    }
    Ok(files)
}

fn pace(seconds_per_rotation: f64) -> anyhow::Result<Pace> {
    if !(seconds_per_rotation.is_finite() && (0.01..=3600.0).contains(&seconds_per_rotation)) {
        bail!("--seconds-per-rotation must be from 0.01 to 3600, not {seconds_per_rotation}");
    }
    Ok(Pace { seconds_per_rotation })
}

fn create_dir(dir: &Path) -> anyhow::Result<()> {
    match std::fs::create_dir(dir) {
        Ok(()) => Ok(()),
        Err(_) if dir.is_dir() => Ok(()),
        Err(error) => Err(error).with_context(|| format!("cannot create the folder {}", dir.display())),
    }
}

fn write_stdout(text: &str) -> anyhow::Result<()> {
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(text.as_bytes()).and_then(|()| stdout.flush()).context("cannot write to standard output")
}
