//! `site` and `serve`: the course, recorded, as a site on disk or served to a class, and
//! `serve --watch`, the authoring loop: edit, save, look.

use std::collections::HashMap;
use std::io::{IsTerminal as _, Write as _};
use std::net::IpAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};
use std::time::{Duration, Instant};

use anyhow::{Context as _, bail};
use notify::Watcher as _;

use super::files::{lesson_files, lessons_in, read_lesson, read_served_lesson, stem};
use super::outcome::Failure;
use crate::format::count;
use crate::interactive::server::{self, Served, Server, Watched};
use crate::interactive::terminal::ColorChoice;
use crate::output::recording::{self, Layout, Opening, RecordOptions};
pub(crate) use crate::output::site::CourseLesson;
use crate::output::site::{Site, SiteOptions};
use crate::output::timing::Pace;
use crate::source::Source;

/// Loads a lesson and records it in memory, as `record` would write it.
pub(crate) fn record(file: &Path, pace: Pace) -> Result<CourseLesson, Failure> {
    record_source(file, read_lesson(file)?, pace)
}

/// Compiles a lesson's text and records it in memory.
fn record_source(file: &Path, source: Source, pace: Pace) -> Result<CourseLesson, Failure> {
    let lesson = crate::compile(&source).map_err(|errors| Failure::Lesson(Box::new(errors)))?;
    let id = recording::recording_id(&lesson, source.text());
    let cancel = AtomicBool::new(false);
    let bytes = |layout, pace| {
        let options = RecordOptions { opening: Opening::AtStart, layout, pace, cancel: &cancel };
        recording::rrd_bytes(&lesson, &id, options).with_context(|| format!("cannot record {}", file.display()))
    };
    // The download plays on its own, each step held for reading; the page's student moves on.
    let page_pace = pace.on_page();
    let (recording, page_recording) = (bytes(Layout::Viewer, pace)?, bytes(Layout::Page, page_pace)?);
    Ok(CourseLesson { lesson, source, stem: stem(file), recording, page_recording, pace: page_pace })
}

/// Refuses lessons that would share a page (`a/intro.lesson` and `b/intro.lesson`), and names a
/// page cannot have.
///
/// # Errors
///
/// Naming both files, or the one whose name cannot be a page's.
pub(crate) fn check_pages(files: &[PathBuf]) -> anyhow::Result<()> {
    let mut seen: HashMap<String, &PathBuf> = HashMap::new();
    for file in files {
        let stem = stem(file);
        if stem.chars().any(|c| c == '\\' || c.is_control()) {
            bail!(
                "{}: a lesson's file name becomes its page's address, and may not hold a backslash or a control character",
                file.display()
            );
        }
        if let Some(other) = seen.insert(stem.clone(), file) {
            bail!(
                "{} and {} would both be the page lessons/{stem}.html; rename one of them",
                other.display(),
                file.display()
            );
        }
    }
    Ok(())
}

/// The file that marks a folder as a site quatlesson wrote, which `site` may replace.
const SITE_MARK: &str = ".quatlesson-site";

/// `quatlesson site`: writes the course's site into `out`, whole or not at all; `started` is
/// when the command began, for the time it reports. A Ctrl-C (`stop`) removes what was begun.
pub(crate) fn site(
    course: &[CourseLesson],
    files: &[PathBuf],
    out: &Path,
    title: String,
    started: Instant,
    stop: &AtomicBool,
) -> Result<(), Failure> {
    let site = Site::build(course, &SiteOptions { title, watch: false, served: false });
    write_whole(&site, files, out, stop)?;
    say!(
        "wrote the site of {} to {} ({:.1} MB, {:.2} s): open {}",
        count(course.len(), "lesson", "lessons"),
        out.display(),
        site.size() as f64 / 1e6,
        started.elapsed().as_secs_f64(),
        out.join("index.html").display()
    )
}

/// Writes `site` into a new folder beside `out`, then renames it into place: a reader sees the
/// old site or the new one, never half of one, and a failure or a Ctrl-C leaves `out` as it was
/// and nothing beside it. Two runs into one folder take turns. `out` must be new, empty, or a
/// site written before, and hold none of the lessons (`files`).
fn write_whole(site: &Site, files: &[PathBuf], out: &Path, stop: &AtomicBool) -> Result<(), Failure> {
    let name = out.file_name().filter(|n| *n != "." && *n != "..").map(|n| n.to_string_lossy().into_owned());
    let Some(name) = name else {
        return Err(anyhow::anyhow!(
            "cannot write the site to {}: name a folder of its own, such as site",
            out.display()
        )
        .into());
    };
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    super::files::create_dir(parent)?;
    // The lock is on the folder the site goes in, which no run renames.
    let lock = std::fs::File::open(parent).with_context(|| format!("cannot open the folder {}", parent.display()))?;
    lock.lock().with_context(|| format!("cannot lock the folder {}", parent.display()))?;
    if let Ok(out_real) = std::fs::canonicalize(out) {
        for file in files {
            if std::fs::canonicalize(file).is_ok_and(|real| real.starts_with(&out_real)) {
                return Err(anyhow::anyhow!(
                    "cannot write the site to {}: the lesson {} is inside it, and the site replaces the folder whole; \
                     choose another folder",
                    out.display(),
                    file.display()
                )
                .into());
            }
        }
        let metadata = std::fs::symlink_metadata(out).with_context(|| format!("cannot read {}", out.display()))?;
        if !metadata.is_dir() {
            return Err(anyhow::anyhow!("cannot write the site to {}: it is not a folder", out.display()).into());
        }
        let entries: Vec<String> = std::fs::read_dir(out)
            .with_context(|| format!("cannot read the folder {}", out.display()))?
            .filter_map(Result::ok)
            .map(|entry| entry.file_name().to_string_lossy().into_owned())
            .collect();
        if !entries.is_empty() && !entries.iter().any(|entry| entry == SITE_MARK) {
            let shown: Vec<String> = entries.iter().take(3).cloned().collect();
            return Err(anyhow::anyhow!(
                "cannot write the site to {}: it is not empty ({}{}) and no site of quatlesson's (it has no {SITE_MARK}); \
                 the site replaces the folder whole, so choose a new or empty folder",
                out.display(),
                shown.join(", "),
                if entries.len() > 3 { ", …" } else { "" }
            )
            .into());
        }
    }
    let staging = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".tmp")
        .tempdir_in(parent)
        .with_context(|| format!("cannot create a folder in {}", parent.display()))?;
    for file in &site.files {
        if stop.load(Ordering::Relaxed) {
            return Err(Failure::Stop);
        }
        Site { files: vec![file.clone()] }.write_to(staging.path()).map_err(anyhow::Error::new)?;
    }
    std::fs::write(staging.path().join(SITE_MARK), "written by quatlesson site; it may replace this folder\n")
        .with_context(|| format!("cannot write in {}", parent.display()))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        std::fs::set_permissions(staging.path(), std::fs::Permissions::from_mode(0o755))
            .with_context(|| format!("cannot write in {}", parent.display()))?;
    }
    if stop.load(Ordering::Relaxed) {
        return Err(Failure::Stop);
    }
    let staging = staging.keep();
    let put_in_place = || -> anyhow::Result<()> {
        if std::fs::symlink_metadata(out).is_err() {
            return std::fs::rename(&staging, out).with_context(|| format!("cannot write {}", out.display()));
        }
        let old = tempfile::Builder::new()
            .prefix(&format!(".{name}.old."))
            .tempdir_in(parent)
            .with_context(|| format!("cannot create a folder in {}", parent.display()))?
            .keep();
        std::fs::remove_dir(&old).with_context(|| format!("cannot write in {}", parent.display()))?;
        std::fs::rename(out, &old).with_context(|| format!("cannot replace {}", out.display()))?;
        if let Err(error) = std::fs::rename(&staging, out) {
            let _ = std::fs::rename(&old, out);
            return Err(error).with_context(|| format!("cannot write {}", out.display()));
        }
        std::fs::remove_dir_all(&old).with_context(|| format!("cannot remove the old site at {}", old.display()))
    };
    let placed = put_in_place();
    if placed.is_err() {
        let _ = std::fs::remove_dir_all(&staging);
    }
    placed?;
    Ok(())
}

/// How `serve` serves.
pub(crate) struct ServeOptions {
    pub bind: IpAddr,
    pub port: u16,
    pub watch: bool,
    pub title: String,
    pub pace: Pace,
    pub color: ColorChoice,
}

/// `quatlesson serve`: serves the course until Ctrl-C; `inputs` are the files and folders named,
/// which `--watch` watches for lessons changed, added and removed.
pub(crate) fn serve(
    course: Vec<CourseLesson>,
    inputs: &[PathBuf],
    options: &ServeOptions,
    stop: &AtomicBool,
) -> Result<(), Failure> {
    let site_options = SiteOptions { title: options.title.clone(), watch: options.watch, served: true };
    let site = Site::build(&course, &site_options);
    let mut served = Served::new(site, None).context("cannot write the files to serve")?;
    served.watched =
        course.iter().map(|lesson| (lesson.stem.clone(), Watched { version: 1, ..Watched::default() })).collect();
    served.lessons = course.iter().map(|lesson| (lesson.stem.clone(), lesson.clone())).collect();
    let served = Arc::new(RwLock::new(served));
    let server = Server::start(Arc::clone(&served), options.bind, options.port).map_err(anyhow::Error::new)?;
    let addresses = server::addresses(options.bind, server.port());
    say!(
        "serving {} at {}{}",
        count(course.len(), "lesson", "lessons"),
        addresses.join(" and "),
        if options.watch { ", re-recording each lesson when its file changes" } else { "" }
    )?;
    if options.bind.is_loopback() {
        say!("(only this machine can open it; --bind 0.0.0.0 opens it to the classroom's network)")?;
    }
    say!("press Ctrl-C to stop")?;
    let mut watcher = if options.watch { Some(Watch::start(course, inputs, &site_options, options)?) } else { None };
    while !stop.load(Ordering::Relaxed) {
        match &mut watcher {
            Some(watch) => watch.wait_for_changes(&served, Duration::from_millis(50))?,
            None => std::thread::sleep(Duration::from_millis(50)),
        }
    }
    drop(server);
    Ok(())
}

/// The lessons being watched, and what their files last held.
struct Watch {
    /// The lessons served, in the order of `files`.
    course: Vec<CourseLesson>,
    /// Their files.
    files: Vec<PathBuf>,
    /// The files and folders named, looked through again on every change.
    inputs: Vec<PathBuf>,
    /// The folders no lesson may be read from outside of.
    folders: Vec<PathBuf>,
    /// What each file last held, so that an event that changed nothing is ignored, and the
    /// errors shown for it, so that they are shown once.
    seen: HashMap<PathBuf, Seen>,
    events: std::sync::mpsc::Receiver<notify::Result<notify::Event>>,
    site_options: SiteOptions,
    pace: Pace,
    color: bool,
    _watcher: notify::RecommendedWatcher,
}

/// What a watched file last held.
#[derive(PartialEq, Eq)]
enum Seen {
    /// These bytes.
    Text(Vec<u8>),
    /// Nothing that could be read: this error.
    Unreadable(String),
}

impl Watch {
    fn start(
        course: Vec<CourseLesson>,
        inputs: &[PathBuf],
        site_options: &SiteOptions,
        options: &ServeOptions,
    ) -> Result<Self, Failure> {
        let (tx, events) = std::sync::mpsc::channel();
        let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            // Reading a lesson is an event too (an access): only a change is one to act on, or
            // every look at the files would start another.
            if event.as_ref().is_ok_and(|e| matches!(e.kind, notify::EventKind::Access(_))) {
                return;
            }
            let _ = tx.send(event);
        })
        .context("cannot watch the lessons' files")?;
        // Editors often write a new file and rename it over the old: the folders are watched.
        let folders = super::files::lesson_folders(inputs);
        for dir in &folders {
            watcher
                .watch(dir, notify::RecursiveMode::NonRecursive)
                .with_context(|| format!("cannot watch the folder {}", dir.display()))?;
        }
        let files = lesson_files(inputs)?;
        let seen = course
            .iter()
            .zip(&files)
            .map(|(lesson, file)| (file.clone(), Seen::Text(lesson.source.text().as_bytes().to_vec())))
            .collect();
        Ok(Self {
            course,
            files,
            inputs: inputs.to_vec(),
            folders,
            seen,
            events,
            site_options: site_options.clone(),
            pace: options.pace,
            color: options.color.enabled(std::io::stderr().is_terminal()),
            _watcher: watcher,
        })
    }

    /// Waits up to `timeout` for a change in the lessons' folders; then looks through them again,
    /// re-records each lesson that changed, adds the new and removes the deleted. Whatever goes
    /// wrong is shown in the terminal and on the lesson's page, and the server goes on.
    fn wait_for_changes(&mut self, served: &RwLock<Served>, timeout: Duration) -> Result<(), Failure> {
        if self.events.recv_timeout(timeout).is_err() {
            return Ok(());
        }
        // An editor's save is often several events: take them all, a moment apart.
        std::thread::sleep(Duration::from_millis(30));
        while self.events.try_recv().is_ok() {}
        let now = match lessons_in(&self.inputs).and_then(|files| check_pages(&files).map(|()| files)) {
            Ok(files) => files,
            Err(error) => {
                self.report(&format!("{error:#}"));
                return Ok(());
            }
        };
        let mut course = Vec::with_capacity(now.len());
        let mut changed: Vec<String> = Vec::new();
        let mut errors: Vec<(String, Option<String>)> = Vec::new();
        for file in &now {
            let stem = stem(file);
            let old = self.files.iter().position(|f| f == file).map(|i| self.course[i].clone());
            let read = read_served_lesson(file, &self.folders);
            let seen = match &read {
                Ok(source) => Seen::Text(source.text().as_bytes().to_vec()),
                Err(error) => Seen::Unreadable(format!("{error:#}")),
            };
            if self.seen.get(file) == Some(&seen) {
                course.extend(old);
                continue;
            }
            self.seen.insert(file.clone(), seen);
            let recorded = read.map_err(Failure::from).and_then(|source| record_source(file, source, self.pace));
            match recorded {
                Ok(lesson) => {
                    say!("{} {}", if old.is_some() { "re-recorded" } else { "added" }, file.display())?;
                    changed.push(stem.clone());
                    errors.push((stem, None));
                    course.push(lesson);
                }
                Err(Failure::Stop) => return Err(Failure::Stop),
                Err(failure) => {
                    let (plain, shown) = match &failure {
                        Failure::Lesson(lesson_errors) => {
                            (lesson_errors.render(false), lesson_errors.render(self.color))
                        }
                        Failure::Command(error) => (format!("error: {error:#}\n"), format!("error: {error:#}\n")),
                        Failure::Stop => unreachable!("handled above"),
                    };
                    let _ = std::io::stderr().write_all(shown.as_bytes());
                    let kept = if old.is_some() {
                        "kept the last recording that checked"
                    } else {
                        "not served until it checks"
                    };
                    let _ = writeln!(std::io::stderr(), "{}: {kept}", file.display());
                    errors.push((stem, Some(plain)));
                    course.extend(old);
                }
            }
        }
        let kept: Vec<&PathBuf> = now.iter().filter(|f| course.iter().any(|l| l.stem == stem(f))).collect();
        let removed: Vec<CourseLesson> =
            self.course.iter().filter(|lesson| !course.iter().any(|l| l.stem == lesson.stem)).cloned().collect();
        for lesson in &removed {
            say!("removed {}", lesson.source.name())?;
        }
        self.seen.retain(|file, _| now.contains(file));
        self.files = kept.into_iter().cloned().collect();
        self.course = course;
        if changed.is_empty() && removed.is_empty() && errors.is_empty() {
            return Ok(());
        }
        self.publish(served, &changed, &removed, errors)
    }

    /// Serves the course as it is now: every page (the neighbours' links and the index name
    /// the lessons), the new recordings, and each lesson's state for its open page.
    fn publish(
        &self,
        served: &RwLock<Served>,
        changed: &[String],
        removed: &[CourseLesson],
        errors: Vec<(String, Option<String>)>,
    ) -> Result<(), Failure> {
        let mut files = Site::index(&self.course, &self.site_options);
        for index in 0..self.course.len() {
            files.extend(Site::lesson(&self.course, index, &self.site_options));
        }
        let gone: Vec<String> = removed.iter().flat_map(|lesson| Site::removed_paths(&lesson.stem)).collect();
        files.extend(removed.iter().flat_map(|lesson| Site::removed_page(&lesson.lesson.title, &lesson.stem)));
        let mut served = served.write().unwrap_or_else(std::sync::PoisonError::into_inner);
        served.remove(&gone);
        served.lessons = self.course.iter().map(|lesson| (lesson.stem.clone(), lesson.clone())).collect();
        if let Err(error) = served.replace(files) {
            drop(served);
            self.report(&format!("cannot write the files to serve: {error}"));
            return Ok(());
        }
        for stem in changed {
            let watched = served.watched.entry(stem.clone()).or_default();
            watched.version += 1;
            watched.removed = false;
            watched.errors = None;
        }
        // A draft that never checked is nobody's page: its errors stay in the terminal.
        for (stem, error) in errors {
            if let Some(watched) = served.watched.get_mut(&stem) {
                watched.errors = error;
            }
        }
        for lesson in removed {
            let watched = served.watched.entry(lesson.stem.clone()).or_default();
            watched.removed = true;
            watched.errors = None;
        }
        Ok(())
    }

    /// Shows an error that is no one lesson's, in the terminal.
    fn report(&self, error: &str) {
        let _ = writeln!(std::io::stderr(), "error: {error}");
    }
}
