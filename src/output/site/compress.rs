//! The site's files compressed, each beside its original (`FILE.gz`, `FILE.zst`), so that a
//! browser that accepts a compressed file gets it, from `serve` or from a static host that
//! serves such copies (nginx's `gzip_static`, say).
//!
//! The viewer's WebAssembly is 42 MB; zstd at level 9 makes it 11 MB and gzip at level 6
//! 13.7 MB. It is compressed once per process, on two threads, and only the small files of
//! the pages are compressed again when they change.

use std::borrow::Cow;
use std::io::Write as _;
use std::sync::OnceLock;

use super::SiteFile;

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

/// The viewer's script and WebAssembly compressed, by file name: computed once, on two threads.
pub(super) fn viewer(js: &'static [u8], wasm: &'static [u8]) -> &'static [(String, Vec<u8>)] {
    static VIEWER: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    VIEWER.get_or_init(|| {
        let (wasm_zst, rest) = std::thread::scope(|scope| {
            let zst = scope.spawn(|| zstd(wasm));
            let rest = (gzip(wasm), zstd(js), gzip(js));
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
