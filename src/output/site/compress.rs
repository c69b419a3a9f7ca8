//! The site's files compressed, each beside its original (`FILE.gz`, `FILE.zst`), so that a
//! browser that accepts a compressed file gets it, from `serve` or from a static host that
//! serves such copies (nginx's `gzip_static`, say).
//!
//! The viewer's WebAssembly is 42 MB; zstd at level 9 makes it 11 MB and gzip at level 6
//! 13.9 MB, in about 1.5 s on two threads. The viewer is the same for every site a machine writes,
//! so its compressed copies are kept in the user's cache folder (`$XDG_CACHE_HOME/quatlesson`,
//! or `~/.cache/quatlesson`), each named by its own hash, which is checked when it is read
//! again: a copy that does not match is made anew. Without a cache folder, each run compresses.
//! Only the small files of the pages are compressed again when they change.

use std::borrow::Cow;
use std::io::Write as _;
use std::sync::OnceLock;

use super::file::SiteFile;

/// zstd's level for the viewer: as small as its time allows (about 3 s for the WebAssembly). Its
/// window stays within the 8 MiB browsers decode.
const ZSTD_LEVEL: i32 = 9;

/// gzip's level: the default, for every browser and static host.
const GZIP_LEVEL: u32 = 6;

/// Files smaller than this are sent as they are.
const MIN_BYTES: usize = 1024;

/// `bytes` in gzip.
fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::new(GZIP_LEVEL));
    encoder.write_all(bytes).expect("writing to memory");
    encoder.finish().expect("writing to memory")
}

/// `bytes` in zstd.
fn zstd(bytes: &[u8]) -> Vec<u8> {
    zstd::bulk::compress(bytes, ZSTD_LEVEL).expect("compressing in memory")
}

/// The viewer's script and WebAssembly compressed, by file name: from the cache, or computed on
/// two threads; once per process.
pub(super) fn viewer(js: &'static [u8], wasm: &'static [u8], key: &str) -> &'static [(String, Vec<u8>)] {
    static VIEWER: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    VIEWER.get_or_init(|| {
        let cache = cache_folder(key);
        let (wasm_zst, rest) = std::thread::scope(|scope| {
            let zst = scope.spawn(|| cached(cache.as_deref(), "re_viewer_bg.wasm.zst", || zstd(wasm)));
            let rest = (
                cached(cache.as_deref(), "re_viewer_bg.wasm.gz", || gzip(wasm)),
                cached(cache.as_deref(), "re_viewer.js.zst", || zstd(js)),
                cached(cache.as_deref(), "re_viewer.js.gz", || gzip(js)),
            );
            (zst.join().expect("zstd does not panic"), rest)
        });
        let (wasm_gz, js_zst, js_gz) = rest;
        vec![
            ("re_viewer.js.gz".to_owned(), js_gz),
            ("re_viewer.js.zst".to_owned(), js_zst),
            ("re_viewer_bg.wasm.gz".to_owned(), wasm_gz),
            ("re_viewer_bg.wasm.zst".to_owned(), wasm_zst),
        ]
    })
}

/// The cache folder of this viewer's compressed copies, named by `key` (the viewer's hash) and
/// the levels, if the user has a cache folder.
fn cache_folder(key: &str) -> Option<std::path::PathBuf> {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(std::path::PathBuf::from)
        .filter(|dir| dir.is_absolute())
        .or_else(|| std::env::var_os("HOME").map(|home| std::path::PathBuf::from(home).join(".cache")))?;
    Some(base.join("quatlesson").join(format!("viewer-{key}-zstd{ZSTD_LEVEL}-gzip{GZIP_LEVEL}")))
}

/// A hash of `bytes`, in hex, to name and check a cached copy by.
fn hash(bytes: &[u8]) -> String {
    use std::hash::{Hash as _, Hasher as _};
    let mut hasher = std::hash::DefaultHasher::new();
    bytes.hash(&mut hasher);
    format!("{:016x}", hasher.finish())
}

/// The copy `name` from the cache folder, if it is there and its hash is its name's; or made by
/// `make` and kept there, if it can be.
fn cached(folder: Option<&std::path::Path>, name: &str, make: impl FnOnce() -> Vec<u8>) -> Vec<u8> {
    let Some(folder) = folder else { return make() };
    let found = std::fs::read_dir(folder).into_iter().flatten().flatten().find_map(|entry| {
        let file = entry.file_name().to_string_lossy().into_owned();
        let tag = file.strip_prefix(name)?.strip_prefix('.')?.to_owned();
        let bytes = std::fs::read(entry.path()).ok()?;
        if hash(&bytes) == tag {
            return Some(bytes);
        }
        // A copy cut short or changed: made anew.
        let _ = std::fs::remove_file(entry.path());
        None
    });
    if let Some(bytes) = found {
        return bytes;
    }
    let bytes = make();
    if std::fs::create_dir_all(folder).is_ok() {
        let _ = crate::output::atomic::write(&folder.join(format!("{name}.{}", hash(&bytes))), &bytes);
    }
    bytes
}

/// `files`, each followed by its gzip copy where that is worth sending: the file is larger than
/// [`MIN_BYTES`] and its copy a tenth smaller at least.
pub(super) fn with_gzip(files: Vec<SiteFile>) -> Vec<SiteFile> {
    let mut out = Vec::with_capacity(files.len() * 2);
    for file in files {
        let compressed = (file.bytes.len() >= MIN_BYTES)
            .then(|| gzip(&file.bytes))
            .filter(|gz| gz.len() * 10 <= file.bytes.len() * 9);
        let path = file.path.clone();
        out.push(file);
        if let Some(gz) = compressed {
            out.push(SiteFile { path: format!("{path}.gz"), bytes: Cow::Owned(gz) });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cached_copy_is_used_only_if_its_hash_matches_its_name() {
        let dir = tempfile::tempdir().unwrap();
        let made = cached(Some(dir.path()), "a.gz", || b"compressed".to_vec());
        assert_eq!(made, b"compressed");
        assert_eq!(cached(Some(dir.path()), "a.gz", || unreachable!("taken from the cache")), b"compressed");
        // Corrupted: made anew, and the bad copy replaced.
        let file = std::fs::read_dir(dir.path()).unwrap().next().unwrap().unwrap().path();
        std::fs::write(&file, b"compresse").unwrap();
        assert_eq!(cached(Some(dir.path()), "a.gz", || b"compressed".to_vec()), b"compressed");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        assert_eq!(cached(None, "a.gz", || b"made".to_vec()), b"made");
    }

    #[test]
    fn a_compressed_copy_decompresses_to_its_original() {
        let text = "the sandwich q v q⁻¹ turns v by twice the half angle. ".repeat(200);
        let files = with_gzip(vec![
            SiteFile { path: "a.html".into(), bytes: Cow::Owned(text.clone().into_bytes()) },
            SiteFile { path: "tiny.css".into(), bytes: Cow::Borrowed(b"p {}") },
        ]);
        let paths: Vec<&str> = files.iter().map(|f| f.path.as_str()).collect();
        assert_eq!(paths, ["a.html", "a.html.gz", "tiny.css"]);
        let mut back = String::new();
        std::io::Read::read_to_string(&mut flate2::read::GzDecoder::new(&files[1].bytes[..]), &mut back).unwrap();
        assert_eq!(back, text);
        assert_eq!(zstd::bulk::decompress(&zstd(text.as_bytes()), text.len()).unwrap(), text.as_bytes());
    }
}
