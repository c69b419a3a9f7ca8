//! The course as a static site a class opens in a browser: an index in teaching order, a page
//! per lesson with the official Rerun web viewer on its recording and its text beside it
//! (readable without the viewer, for screen readers, search and printing), downloads of the
//! `.rrd` and the `.lesson`, and the viewer's files taken byte for byte from the rerun crate.
//!
//! Every link is relative, so the site works from any folder of any web host. Every page
//! carries a Content-Security-Policy that lets it reach its own origin and nothing else: the
//! viewer's usage analytics, which the web build cannot turn off, are blocked, and so is any
//! font or script from elsewhere.

mod compress;
mod html;

use std::borrow::Cow;
use std::path::Path;
use std::sync::LazyLock;

use re_web_viewer_server::WebViewerData;

use crate::model::Lesson;
use crate::output::atomic::{self, WriteError};
use crate::source::Source;

/// The folder, under `lessons/`, of the recordings the pages show: a lesson's own name cannot
/// hold a `/`, so none of them can be mistaken for a lesson's download.
pub const PAGE_RECORDINGS: &str = "page";

/// A lesson of the course, evaluated and recorded.
#[derive(Debug, Clone)]
pub struct CourseLesson {
    /// The lesson.
    pub lesson: Lesson,
    /// Its text.
    pub source: Source,
    /// Its file's name without `.lesson`: the name of its page, recording and download.
    pub stem: String,
    /// Its recording, the bytes `record` writes: the download, for a viewer of its own.
    pub recording: Vec<u8>,
    /// The same recording with the page's layout, which leaves the narration to the page: what
    /// the page's viewer shows.
    pub page_recording: Vec<u8>,
    /// The pace its page's recording was made at: when each step plays on that recording's
    /// `time` timeline.
    pub pace: crate::output::timing::Pace,
}

impl CourseLesson {
    /// Each step's span on the recording's `time` timeline, in seconds: when it is shown, and
    /// when its last motion ends (its start, if it has none). The page plays a step from one to
    /// the other.
    #[must_use]
    pub fn spans(&self) -> Vec<(f64, f64)> {
        let clock = self.pace.clock(&self.lesson);
        (0..self.lesson.steps.len())
            .map(|step| {
                let ticks = self.lesson.ticks_of_step(step);
                let start = clock.seconds(ticks.start);
                let end = ticks
                    .end
                    .checked_sub(1)
                    .filter(|last| *last >= ticks.start)
                    .map_or(start, |last| clock.seconds(last));
                (start, end.max(start))
            })
            .collect()
    }
}

/// One file of the site.
#[derive(Debug, Clone)]
pub struct SiteFile {
    /// Its path in the site, with `/` between folders and no leading `/`.
    pub path: String,
    /// Its bytes.
    pub bytes: Cow<'static, [u8]>,
}

impl SiteFile {
    /// The media type a server sends it with.
    #[must_use]
    pub fn content_type(&self) -> &'static str {
        content_type(&self.path)
    }
}

/// The media type a file of the site at `path` is sent with.
#[must_use]
pub fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next() {
        Some("html") => "text/html; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("ico") => "image/x-icon",
        Some("lesson") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// How the site is built.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SiteOptions {
    /// The course's title, on the index.
    pub title: String,
    /// Whether the pages watch for new recordings (`serve --watch`): they ask the server for
    /// each lesson's version and load a new recording when it changes.
    pub watch: bool,
    /// Whether a quatlesson server serves the pages (`serve`): it draws a student's answer into
    /// the scene.
    pub served: bool,
}

/// The Content-Security-Policy of every page: its own origin, and nothing else. WebAssembly
/// needs `'wasm-unsafe-eval'` to be compiled; the viewer draws into blobs and workers.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; \
     style-src 'self'; img-src 'self' data: blob:; font-src 'self'; connect-src 'self'; \
     worker-src 'self' blob:; object-src 'none'; base-uri 'none'; form-action 'none'";

/// The folder of the viewer's files. Inside it, they sit in a folder named by their hash
/// ([`viewer_dir`]), so that a browser may keep them for good: new files, a new name.
pub const VIEWER_DIR: &str = "viewer/";

/// A whole site, in memory.
#[derive(Debug, Clone, Default)]
pub struct Site {
    /// Its files.
    pub files: Vec<SiteFile>,
}

impl Site {
    /// The site of `lessons`, in the order given (teaching order).
    #[must_use]
    pub fn build(lessons: &[CourseLesson], options: &SiteOptions) -> Self {
        let mut files = Self::index(lessons, options);
        files.extend(compress::with_gzip(vec![
            file("site.css", html::STYLE.as_bytes().to_vec()),
            file("site.js", html::SCRIPT.as_bytes().to_vec()),
        ]));
        files.extend(viewer_files());
        for (index, lesson) in lessons.iter().enumerate() {
            files.extend(lesson_files(lessons, index, lesson, options));
        }
        Self { files }
    }

    /// The site of a live session, `play --web`: one page, whose viewer follows the session's
    /// stream through the server the page came from.
    #[must_use]
    pub fn live(lesson: &Lesson) -> Self {
        let mut files = compress::with_gzip(vec![
            file("index.html", html::live(lesson).into_bytes()),
            file("site.css", html::STYLE.as_bytes().to_vec()),
            file("site.js", html::SCRIPT.as_bytes().to_vec()),
        ]);
        files.extend(viewer_files());
        Self { files }
    }

    /// The index of the course, and its compressed copy.
    #[must_use]
    pub fn index(lessons: &[CourseLesson], options: &SiteOptions) -> Vec<SiteFile> {
        compress::with_gzip(vec![file("index.html", html::index(lessons, &options.title).into_bytes())])
    }

    /// The page of one lesson, its recording and its download: what changes when the lesson
    /// is edited.
    #[must_use]
    pub fn lesson(lessons: &[CourseLesson], index: usize, options: &SiteOptions) -> Vec<SiteFile> {
        lesson_files(lessons, index, &lessons[index], options)
    }

    /// The paths of a lesson's files that go when its file is deleted; its page stays, saying so
    /// ([`Site::removed_page`]).
    #[must_use]
    pub fn removed_paths(stem: &str) -> Vec<String> {
        let own = ["rrd", "rrd.gz", "lesson", "lesson.gz"].iter().map(|ext| format!("lessons/{stem}.{ext}"));
        own.chain(["rrd", "rrd.gz"].iter().map(|ext| format!("lessons/{PAGE_RECORDINGS}/{stem}.{ext}"))).collect()
    }

    /// The page of a lesson whose file was deleted: it says so, and leads to the index.
    #[must_use]
    pub fn removed_page(title: &str, stem: &str) -> Vec<SiteFile> {
        compress::with_gzip(vec![file(&format!("lessons/{stem}.html"), html::removed(title).into_bytes())])
    }

    /// The file at `path`, if the site has one.
    #[must_use]
    pub fn get(&self, path: &str) -> Option<&SiteFile> {
        self.files.iter().find(|f| f.path == path)
    }

    /// Puts `new` in place of the files of the same paths, or adds them.
    pub fn replace(&mut self, new: Vec<SiteFile>) {
        for file in new {
            match self.files.iter_mut().find(|f| f.path == file.path) {
                Some(old) => *old = file,
                None => self.files.push(file),
            }
        }
    }

    /// The bytes of all its files.
    #[must_use]
    pub fn size(&self) -> u64 {
        self.files.iter().map(|f| f.bytes.len() as u64).sum()
    }

    /// Writes the site into `dir`, each file atomically.
    ///
    /// # Errors
    ///
    /// If a folder cannot be made or a file cannot be written.
    pub fn write_to(&self, dir: &Path) -> Result<(), WriteError> {
        for file in &self.files {
            let path = dir.join(&file.path);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent).map_err(|e| WriteError::write(&path, e))?;
            }
            atomic::write(&path, &file.bytes)?;
        }
        Ok(())
    }
}

fn file(path: &str, bytes: Vec<u8>) -> SiteFile {
    SiteFile { path: path.to_owned(), bytes: Cow::Owned(bytes) }
}

/// The official web viewer as the rerun crate ships it, if it does.
fn viewer() -> Option<&'static WebViewerData> {
    static VIEWER: LazyLock<Option<WebViewerData>> = LazyLock::new(|| WebViewerData::load(None).ok());
    VIEWER.as_ref()
}

/// The folder the viewer's files are in, named by their hash: `viewer/0123456789ab`.
#[must_use]
pub fn viewer_dir() -> &'static str {
    static DIR: LazyLock<String> = LazyLock::new(|| {
        use std::hash::{Hash as _, Hasher as _};
        let mut hasher = std::hash::DefaultHasher::new();
        if let Some(viewer) = viewer() {
            viewer.viewer_js().hash(&mut hasher);
            viewer.viewer_wasm().hash(&mut hasher);
        }
        format!("{VIEWER_DIR}{:012x}", hasher.finish() >> 16)
    });
    &DIR
}

/// The official web viewer, byte for byte as the rerun crate ships it: its script, its
/// WebAssembly and its icon, and the script and WebAssembly compressed (zstd and gzip) for
/// the browsers that accept them. Its stock `index.html` is not used, for it loads fonts and a
/// script from other origins; the lesson pages start the viewer themselves.
fn viewer_files() -> Vec<SiteFile> {
    let Some(viewer) = viewer() else { return Vec::new() };
    let borrowed = |path: String, bytes: &'static [u8]| SiteFile { path, bytes: Cow::Borrowed(bytes) };
    let dir = viewer_dir();
    let mut files = vec![
        borrowed(format!("{dir}/re_viewer.js"), viewer.viewer_js()),
        borrowed(format!("{dir}/re_viewer_bg.wasm"), viewer.viewer_wasm()),
        borrowed("favicon.ico".to_owned(), viewer.favicon()),
    ];
    files.extend(
        compress::viewer(viewer.viewer_js(), viewer.viewer_wasm(), dir.trim_start_matches(VIEWER_DIR))
            .iter()
            .map(|(name, bytes)| borrowed(format!("{dir}/{name}"), bytes)),
    );
    files
}

fn lesson_files(lessons: &[CourseLesson], index: usize, lesson: &CourseLesson, options: &SiteOptions) -> Vec<SiteFile> {
    let stem = &lesson.stem;
    compress::with_gzip(vec![
        file(&format!("lessons/{stem}.html"), html::lesson(lessons, index, options).into_bytes()),
        file(&format!("lessons/{stem}.rrd"), lesson.recording.clone()),
        file(&format!("lessons/{PAGE_RECORDINGS}/{stem}.rrd"), lesson.page_recording.clone()),
        file(&format!("lessons/{stem}.lesson"), lesson.source.text().as_bytes().to_vec()),
    ])
}
