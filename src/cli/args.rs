//! The command line's words, as clap reads them: the subcommands and their options.

use std::net::IpAddr;
use std::path::PathBuf;

use clap::{Parser, Subcommand};

use crate::interactive::live::DEFAULT_URL;
use crate::interactive::terminal::ColorChoice;
use crate::output::timing::DEFAULT_SECONDS_PER_ROTATION;

/// The title of a course's site, unless one is given.
const DEFAULT_TITLE: &str = "Quaternions for 3D rotations";

/// Lessons on 3D rotations with quaternions, recorded for the Rerun viewer.
#[derive(Debug, Parser)]
#[command(name = "quatlesson", version, about, long_about = None, disable_help_subcommand = true)]
pub struct Cli {
    /// When to colour error messages.
    #[arg(long, value_enum, default_value_t = ColorChoice::Auto, global = true)]
    pub color: ColorChoice,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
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
    /// Parse and evaluate lessons and test every `expect`; write nothing. Warns, as a compiler
    /// does, about what will look wrong in a lesson's picture: frames drawn on top of each other,
    /// a vector along another arrow, labels too close to read or on an arrow, a frame at the
    /// world origin, red, green or blue on what is not x, y or z, a step that changes nothing on
    /// screen
    Check {
        /// Lesson files or folders.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
        /// Exit with 1 if there is any warning.
        #[arg(long)]
        deny_warnings: bool,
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
    /// Write the course as a static site: an index, a page per lesson with the web viewer on
    /// its recording and its text, downloads. Any web host serves it, from any folder.
    Site {
        /// Lesson files, or folders of them, in teaching order.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
        /// The folder to write the site to.
        #[arg(short, long, value_name = "DIR")]
        out: PathBuf,
        /// The course's title, on the index.
        #[arg(long, default_value = DEFAULT_TITLE)]
        title: String,
        /// How long each rotation takes on the `time` timeline.
        #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_SECONDS_PER_ROTATION)]
        seconds_per_rotation: f64,
    },
    /// Build the course's site and serve it for a class, on 127.0.0.1 unless told otherwise.
    Serve {
        /// Lesson files, or folders of them, in teaching order.
        #[arg(required = true)]
        lessons: Vec<PathBuf>,
        /// The address to listen at: 0.0.0.0 for every network of the machine (a classroom).
        #[arg(long, default_value = "127.0.0.1")]
        bind: IpAddr,
        /// The port to listen at.
        #[arg(long, default_value_t = 8000)]
        port: u16,
        /// Re-record a lesson when its file changes; its open page shows the new recording.
        #[arg(long)]
        watch: bool,
        /// The course's title, on the index.
        #[arg(long, default_value = DEFAULT_TITLE)]
        title: String,
        /// How long each rotation takes on the `time` timeline.
        #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_SECONDS_PER_ROTATION)]
        seconds_per_rotation: f64,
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
        #[arg(long, conflicts_with = "web")]
        spawn: bool,
        /// Put the presentation on every screen in the room: students open the printed address
        /// in a browser, and each step reaches them as it is shown.
        #[arg(long, conflicts_with = "connect")]
        web: bool,
        /// With --web, the address to listen at: 0.0.0.0 for every network of the machine.
        #[arg(long, default_value = "127.0.0.1", requires = "web")]
        bind: IpAddr,
        /// With --web, the port of the page and of the live stream it follows (read-only).
        #[arg(long, default_value_t = 9090, requires = "web")]
        port: u16,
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
        /// Print the score as one line of JSON on standard output, for a grade book; the
        /// questions and the replies go to standard error.
        #[arg(long)]
        json: bool,
    },
    /// List lessons with their titles and step counts.
    List {
        /// The folder.
        #[arg(default_value = "lessons")]
        dir: PathBuf,
    },
    /// Print the help of a command, or a statement's or a function's forms and what it does;
    /// `help statements` and `help functions` list the language.
    Help {
        /// A command (`record`), a statement (`rotate`), a function (`slerp`), `statements` or
        /// `functions`.
        topic: Option<String>,
    },
}
