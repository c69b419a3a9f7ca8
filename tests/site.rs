//! `site` and `serve` without a browser: what the site holds, the server's paths, and where it
//! listens.

use std::io::{Read as _, Write as _};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{code, course_size, free_port, project, quatlesson, stderr, stdout};

/// Writes the course's site into a temporary folder.
fn course_site() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("site");
    let output = quatlesson(project(), &["site", "lessons", "-o", out.to_str().unwrap()]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let wrote = format!("wrote the site of {} lessons", course_size());
    assert!(stdout(&output).contains(&wrote), "{}", stdout(&output));
    dir
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The `href` and `src` values of a page.
fn links(html: &str) -> Vec<String> {
    let mut found = Vec::new();
    for attribute in ["href=\"", "src=\""] {
        let mut rest = html;
        while let Some(at) = rest.find(attribute) {
            rest = &rest[at + attribute.len()..];
            let end = rest.find('"').unwrap();
            found.push(rest[..end].to_owned());
            rest = &rest[end..];
        }
    }
    found
}

#[test]
fn the_site_holds_every_lesson_its_recording_its_script_and_the_official_viewer() {
    let dir = course_site();
    let site = dir.path().join("site");
    let index = read(&site.join("index.html"));
    let lessons: Vec<_> = std::fs::read_dir(project().join("lessons"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "lesson"))
        .collect();
    assert_eq!(lessons.len(), course_size());
    for lesson in &lessons {
        let stem = lesson.file_stem().unwrap().to_str().unwrap();
        assert!(index.contains(&format!("href=\"lessons/{stem}.html\"")), "{stem} is on the index");
        let page = read(&site.join(format!("lessons/{stem}.html")));
        // The page shows its own copy of the recording, laid out beside its text.
        assert!(page.contains(&format!("data-recording=\"page/{stem}.rrd\"")), "{stem}");
        assert!(page.contains(&format!("<a href=\"{stem}.rrd\" download>")), "{stem}");
        // The download is the lesson as written; both recordings verify.
        assert_eq!(std::fs::read(site.join(format!("lessons/{stem}.lesson"))).unwrap(), std::fs::read(lesson).unwrap());
        crate::recording::verify(&site.join(format!("lessons/{stem}.rrd")));
        crate::recording::verify(&site.join(format!("lessons/page/{stem}.rrd")));
    }
    // The same bytes `record` writes, chunk for chunk.
    let recorded = dir.path().join("06.rrd");
    let output =
        quatlesson(project(), &["record", "lessons/06-worked-example.lesson", "-o", recorded.to_str().unwrap()]);
    assert_eq!(code(&output), 0);
    crate::recording::assert_same_recording(&recorded, &site.join("lessons/06-worked-example.rrd"));
    // The viewer, byte for byte as the rerun crate ships it, in a folder named by its hash, and
    // compressed copies that decompress to it.
    let viewer = re_web_viewer_server::WebViewerData::load(None).unwrap();
    let folders: Vec<_> = std::fs::read_dir(site.join("viewer")).unwrap().map(|e| e.unwrap().path()).collect();
    assert_eq!(folders.len(), 1, "{folders:?}");
    let folder = &folders[0];
    assert_eq!(std::fs::read(folder.join("re_viewer.js")).unwrap(), viewer.viewer_js());
    assert_eq!(std::fs::read(folder.join("re_viewer_bg.wasm")).unwrap(), viewer.viewer_wasm());
    let zst = std::fs::read(folder.join("re_viewer_bg.wasm.zst")).unwrap();
    assert_eq!(zstd::stream::decode_all(&zst[..]).unwrap(), viewer.viewer_wasm());
    let mut gunzipped = Vec::new();
    let gz = std::fs::read(folder.join("re_viewer_bg.wasm.gz")).unwrap();
    std::io::Read::read_to_end(&mut flate2::read::GzDecoder::new(&gz[..]), &mut gunzipped).unwrap();
    assert_eq!(gunzipped, viewer.viewer_wasm());
}

#[test]
fn every_page_keeps_to_its_own_origin_and_every_link_is_relative_and_resolves() {
    let dir = course_site();
    let site = dir.path().join("site");
    let mut pages = vec![site.join("index.html")];
    pages.extend(
        std::fs::read_dir(site.join("lessons"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "html")),
    );
    assert_eq!(pages.len(), course_size() + 1, "the index and a page per lesson");
    for page in pages {
        let html = read(&page);
        assert!(
            html.contains("<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self';"),
            "{}",
            page.display()
        );
        assert!(html.contains("connect-src 'self';"), "{}", page.display());
        assert!(!html.contains("http://") && !html.contains("https://"), "no other origin in {}", page.display());
        assert!(
            !html.contains("<script>") && !html.contains(" style=\""),
            "no inline script or style in {}",
            page.display()
        );
        for link in links(&html) {
            // A step's link names a place in its own page.
            if link.starts_with("#step-") {
                let id = format!("id=\"{}\"", &link[1..]);
                assert!(html.contains(&id), "{link} in {} names no step", page.display());
                continue;
            }
            assert!(!link.starts_with('/') && !link.contains("://"), "{link} in {}", page.display());
            let target = page.parent().unwrap().join(&link);
            assert!(target.is_file(), "{link} in {} names no file", page.display());
        }
    }
    let script = read(&site.join("site.js"));
    // site.js names no origin but the page's own: its one address is the live stream's,
    // through the server the page came from.
    assert!(!script.contains("https://"));
    assert_eq!(
        script.matches("http://").count(),
        script.matches("\"rerun+http://\" + window.location.host + ").count()
    );
}

/// The course served on a free port, until dropped.
struct Serve {
    child: Child,
    port: u16,
}

impl Serve {
    fn start(args: &[&str]) -> Self {
        let port = free_port();
        let child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
            .args(["serve", "lessons", "--port", &port.to_string()])
            .args(args)
            .current_dir(project())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let deadline = Instant::now() + Duration::from_secs(60);
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(Instant::now() < deadline, "serve did not start listening");
            std::thread::sleep(Duration::from_millis(50));
        }
        Self { child, port }
    }

    /// The status line of a request sent byte for byte as written, as an attacker would send it
    /// (no client library normalises the path).
    fn status(&self, path: &str) -> String {
        let mut stream = std::net::TcpStream::connect(("127.0.0.1", self.port)).unwrap();
        write!(stream, "GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n").unwrap();
        let mut response = Vec::new();
        let _ = stream.read_to_end(&mut response);
        String::from_utf8_lossy(&response).lines().next().unwrap_or("").to_owned()
    }
}

impl Drop for Serve {
    fn drop(&mut self) {
        crate::support::stop(&mut self.child);
    }
}

#[test]
fn serve_answers_its_files_and_404_for_every_path_outside_them() {
    let server = Serve::start(&[]);
    assert_eq!(server.status("/"), "HTTP/1.1 200 OK");
    assert_eq!(server.status("/lessons/06-worked-example.html"), "HTTP/1.1 200 OK");
    assert_eq!(server.status("/lessons/06-worked-example.rrd"), "HTTP/1.1 200 OK");
    for escape in [
        "/../Cargo.toml",
        "/lessons/../../Cargo.toml",
        "/%2e%2e/Cargo.toml",
        "/%2E%2E/%2E%2E/Cargo.toml",
        "/lessons%2f..%2f..%2fCargo.toml",
        "/..%5cCargo.toml",
        "/lessons/..%2F06-worked-example.html",
        "/./index.html",
        "//etc/passwd",
        "/lessons/06-worked-example.lesson/..",
        "/Cargo.toml",
        "/src/lib.rs",
        "/lessons/README.md",
    ] {
        assert_eq!(server.status(escape), "HTTP/1.1 404 Not Found", "{escape}");
    }
}

/// The local addresses of sockets listening on `port`, from /proc/net/tcp: `0100007F` for
/// 127.0.0.1, `00000000` for all of them.
fn listening_at(port: u16) -> Vec<String> {
    let table = std::fs::read_to_string("/proc/net/tcp").unwrap();
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let (address, local_port) = fields[1].split_once(':')?;
            (u16::from_str_radix(local_port, 16).ok()? == port && fields[3] == "0A").then(|| address.to_owned())
        })
        .collect()
}

/// The folder a `serve` of process `pid` serves from, if there is one.
fn served_folder(pid: u32) -> Option<std::path::PathBuf> {
    let prefix = format!("quatlesson-serve-{pid}-");
    std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .flatten()
        .find(|entry| entry.file_name().to_string_lossy().starts_with(&prefix))
        .map(|entry| entry.path())
}

#[test]
fn a_stopped_server_removes_its_folder_and_the_next_removes_one_a_killed_server_left() {
    // Killed outright, a server leaves its folder of files (the viewer alone is 80 MB)…
    let mut killed = Serve::start(&[]);
    let left = served_folder(killed.child.id()).expect("it serves from a folder of its own");
    killed.child.kill().unwrap();
    killed.child.wait().unwrap();
    assert!(left.exists(), "nothing could remove it");
    // …which the next server removes; stopped as `kill` or Ctrl-C stops it, it removes its own.
    let next = Serve::start(&[]);
    if cfg!(target_os = "linux") {
        assert!(!left.exists(), "{} is left over", left.display());
    }
    let own = served_folder(next.child.id()).expect("its own folder");
    drop(next);
    assert!(!own.exists(), "{} is left over", own.display());
}

#[test]
fn serve_listens_on_loopback_unless_told_otherwise() {
    let server = Serve::start(&[]);
    assert_eq!(listening_at(server.port), ["0100007F"], "127.0.0.1 only");
    drop(server);
    let mut open = Serve::start(&["--bind", "0.0.0.0"]);
    assert_eq!(listening_at(open.port), ["00000000"], "every address, when asked");
    crate::support::stop(&mut open.child);
    let mut out = String::new();
    open.child.stdout.take().unwrap().read_to_string(&mut out).unwrap();
    let serving = format!("serving {} lessons at http://", course_size());
    assert!(out.contains(&serving), "it prints the addresses students open: {out}");
    assert!(!out.contains("http://0.0.0.0"), "not an address to open: {out}");
}

#[test]
fn ctrl_c_stops_serve_at_once() {
    let mut server = Serve::start(&[]);
    let started = Instant::now();
    let status = Command::new("kill").args(["-INT", &server.child.id().to_string()]).status().unwrap();
    assert!(status.success());
    let status = loop {
        if let Some(status) = server.child.try_wait().unwrap() {
            break status;
        }
        assert!(started.elapsed() < Duration::from_secs(5), "serve did not stop");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(130));
}
