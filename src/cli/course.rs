//! `site` and `serve`: the course, recorded, as a site on disk or served to a class, and
//! `serve --watch`, the authoring loop: edit, save, look.

use std::collections::HashMap;
use std::io::{IsTerminal as _, Write as _};
use std::net::IpAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};
use std::time::{Duration, Instant};

use anyhow::Context as _;
use notify::Watcher as _;

use super::files::stem;
use super::{Failure, load};
use crate::format::count;
use crate::interactive::server::{self, Served, Server, Watched};
use crate::interactive::terminal::ColorChoice;
use crate::output::recording::{self, Opening, RecordOptions};
pub(crate) use crate::output::site::CourseLesson;
use crate::output::site::{Site, SiteOptions};
use crate::output::timing::Pace;

/// Loads a lesson and records it in memory, as `record` would write it.
pub(crate) fn record(file: &Path, pace: Pace) -> Result<CourseLesson, Failure> {
    let (lesson, source) = load(file)?;
    let id = recording::recording_id(&lesson, source.text());
    let options = RecordOptions { opening: Opening::AtStart, pace, cancel: &AtomicBool::new(false) };
    let recording =
        recording::rrd_bytes(&lesson, &id, options).with_context(|| format!("cannot record {}", file.display()))?;
    Ok(CourseLesson { lesson, source, stem: stem(file), recording })
}

/// `quatlesson site`: writes the course's site into `out`; `started` is when the command began,
/// for the time it reports.
pub(crate) fn site(course: &[CourseLesson], out: &Path, title: String, started: Instant) -> Result<(), Failure> {
    let site = Site::build(course, &SiteOptions { title, watch: false });
    site.write_to(out).map_err(anyhow::Error::new)?;
    say!(
        "wrote the site of {} to {} ({:.1} MB, {:.2} s): open {}",
        count(course.len(), "lesson", "lessons"),
        out.display(),
        site.size() as f64 / 1e6,
        started.elapsed().as_secs_f64(),
        out.join("index.html").display()
    )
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

/// `quatlesson serve`: serves the course until Ctrl-C.
pub(crate) fn serve(
    course: Vec<CourseLesson>,
    files: &[PathBuf],
    options: &ServeOptions,
    stop: &AtomicBool,
) -> Result<(), Failure> {
    let site_options = SiteOptions { title: options.title.clone(), watch: options.watch };
    let site = Site::build(&course, &site_options);
    let watched = course.iter().map(|lesson| (lesson.stem.clone(), Watched { version: 1, errors: None })).collect();
    let served = Arc::new(RwLock::new(Served { site, watched, connect_port: None }));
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
    let watcher = if options.watch { Some(Watch::start(course, files, &site_options, options)?) } else { None };
    while !stop.load(Ordering::Relaxed) {
        match &watcher {
            Some(watch) => watch.wait_for_changes(&served, Duration::from_millis(50))?,
            None => std::thread::sleep(Duration::from_millis(50)),
        }
    }
    drop(server);
    Ok(())
}

/// The lessons being watched, and what their files last held.
struct Watch {
    course: std::cell::RefCell<Vec<CourseLesson>>,
    files: Vec<PathBuf>,
    /// The text each lesson was last built from, so that an event that changed nothing is
    /// ignored.
    texts: std::cell::RefCell<HashMap<PathBuf, Vec<u8>>>,
    events: std::sync::mpsc::Receiver<notify::Result<notify::Event>>,
    site_options: SiteOptions,
    pace: Pace,
    color: bool,
    _watcher: notify::RecommendedWatcher,
}

impl Watch {
    fn start(
        course: Vec<CourseLesson>,
        files: &[PathBuf],
        site_options: &SiteOptions,
        options: &ServeOptions,
    ) -> Result<Self, Failure> {
        let (tx, events) = std::sync::mpsc::channel();
        let mut watcher = notify::recommended_watcher(move |event| {
            let _ = tx.send(event);
        })
        .context("cannot watch the lessons' files")?;
        // Editors often write a new file and rename it over the old: the folder is watched.
        let mut folders: Vec<PathBuf> = files.iter().map(|f| folder(f)).collect();
        folders.sort();
        folders.dedup();
        for dir in &folders {
            watcher
                .watch(dir, notify::RecursiveMode::NonRecursive)
                .with_context(|| format!("cannot watch the folder {}", dir.display()))?;
        }
        let texts = files.iter().filter_map(|f| Some((absolute(f), std::fs::read(f).ok()?))).collect();
        Ok(Self {
            course: std::cell::RefCell::new(course),
            files: files.to_vec(),
            texts: std::cell::RefCell::new(texts),
            events,
            site_options: site_options.clone(),
            pace: options.pace,
            color: options.color.enabled(std::io::stderr().is_terminal()),
            _watcher: watcher,
        })
    }

    /// Waits up to `timeout` for a lesson's file to change, and re-records each that did.
    fn wait_for_changes(&self, served: &RwLock<Served>, timeout: Duration) -> Result<(), Failure> {
        let Ok(first) = self.events.recv_timeout(timeout) else { return Ok(()) };
        // An editor's save is often several events: take them all, a moment apart.
        let mut changed: Vec<PathBuf> = Vec::new();
        let mut take = |event: notify::Result<notify::Event>| {
            if let Ok(event) = event {
                changed.extend(event.paths.iter().map(|p| absolute(p)));
            }
        };
        take(first);
        std::thread::sleep(Duration::from_millis(30));
        while let Ok(event) = self.events.try_recv() {
            take(event);
        }
        for (index, file) in self.files.iter().enumerate() {
            let path = absolute(file);
            if !changed.contains(&path) {
                continue;
            }
            let Ok(text) = std::fs::read(file) else { continue };
            if self.texts.borrow().get(&path) == Some(&text) {
                continue;
            }
            self.texts.borrow_mut().insert(path, text);
            self.rerecord(index, file, served)?;
        }
        Ok(())
    }

    fn rerecord(&self, index: usize, file: &Path, served: &RwLock<Served>) -> Result<(), Failure> {
        let stem = self.course.borrow()[index].stem.clone();
        match record(file, self.pace) {
            Ok(lesson) => {
                let files = {
                    let mut course = self.course.borrow_mut();
                    course[index] = lesson;
                    let mut files = Site::lesson(&course, index, &self.site_options);
                    // The neighbours' links and the index name the lesson's title.
                    for neighbour in [index.wrapping_sub(1), index + 1] {
                        if neighbour < course.len() {
                            files.extend(Site::lesson(&course, neighbour, &self.site_options));
                        }
                    }
                    files.push(Site::index(&course, &self.site_options));
                    files
                };
                let mut served = served.write().unwrap_or_else(std::sync::PoisonError::into_inner);
                served.site.replace(files);
                let watched = served.watched.entry(stem).or_default();
                watched.version += 1;
                watched.errors = None;
                let version = watched.version;
                drop(served);
                say!("re-recorded {} (version {version})", file.display())
            }
            Err(Failure::Lesson(errors)) => {
                let text = errors.render(false);
                let _ = std::io::stderr().write_all(errors.render(self.color).as_bytes());
                let _ = writeln!(std::io::stderr(), "{}: kept the last recording that checked", file.display());
                let mut served = served.write().unwrap_or_else(std::sync::PoisonError::into_inner);
                served.watched.entry(stem).or_default().errors = Some(text);
                Ok(())
            }
            Err(other) => Err(other),
        }
    }
}

fn folder(file: &Path) -> PathBuf {
    file.parent().filter(|p| !p.as_os_str().is_empty()).map_or_else(|| PathBuf::from("."), Path::to_owned)
}

/// A file's path, absolute, so that the watcher's paths and the lessons' compare.
fn absolute(file: &Path) -> PathBuf {
    let dir = std::fs::canonicalize(folder(file)).unwrap_or_else(|_| folder(file));
    file.file_name().map_or(dir.clone(), |name| dir.join(name))
}
