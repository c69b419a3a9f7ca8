//! What a site is made of: the course's lessons, how it is built, and where the viewer's files
//! and the pages' policy come from. A leaf: the pages (`html.rs`) and the site (`mod.rs`) read
//! it.

use std::sync::LazyLock;

use re_web_viewer_server::WebViewerData;

use crate::model::Lesson;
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

/// The official web viewer as the rerun crate ships it, if it does.
pub(crate) fn viewer() -> Option<&'static WebViewerData> {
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
