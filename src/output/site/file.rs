//! One file of the site: its path and bytes, and the media type it is sent with.

use std::borrow::Cow;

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

pub(crate) fn file(path: &str, bytes: Vec<u8>) -> SiteFile {
    SiteFile { path: path.to_owned(), bytes: Cow::Owned(bytes) }
}
