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
mod course;
mod file;
mod html;

use course::viewer;
pub use course::{CONTENT_SECURITY_POLICY, CourseLesson, PAGE_RECORDINGS, SiteOptions, VIEWER_DIR, viewer_dir};
use file::file;
pub use file::{SiteFile, content_type};

use std::borrow::Cow;
use std::path::Path;

use crate::model::Lesson;
use crate::output::atomic::{self, WriteError};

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
