//! `serve`, `play --web` and `site` as a classroom's network and a careless teacher would try
//! them: clients that never read, lessons replaced by links, pipes and huge files, a foreign
//! writer on the live stream, a taken port, names that break links, and a site interrupted or
//! written twice at once. Each test reproduces a finding of the attack on the old server.

use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{PlayWeb, Served, project};

/// A copy of some of the course's lessons in a folder of its own, with room beside it.
fn lessons_copy(names: &[&str]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("lessons")).unwrap();
    for name in names {
        std::fs::copy(project().join("lessons").join(name), dir.path().join("lessons").join(name)).unwrap();
    }
    dir
}

/// An answer: its status code, its headers in lower case, its body.
struct Answer {
    status: u16,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
}

impl Answer {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_str())
    }

    fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
}

/// Sends `request` as written and reads the answer, giving up after `within`.
fn raw(port: u16, request: &[u8], within: Duration) -> std::io::Result<Vec<u8>> {
    let mut stream = std::net::TcpStream::connect(("127.0.0.1", port))?;
    stream.set_read_timeout(Some(within))?;
    stream.write_all(request)?;
    let mut response = Vec::new();
    stream.read_to_end(&mut response)?;
    Ok(response)
}

/// `GET path` with `headers`, the connection closed after it.
fn get(port: u16, path: &str, headers: &[&str]) -> Answer {
    let mut request = format!("GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n");
    for header in headers {
        request.push_str(header);
        request.push_str("\r\n");
    }
    request.push_str("\r\n");
    let response = raw(port, request.as_bytes(), Duration::from_secs(30)).expect("an answer within 30 s");
    parse(&response)
}

fn parse(response: &[u8]) -> Answer {
    let split = response.windows(4).position(|w| w == b"\r\n\r\n").expect("a complete head");
    let head = String::from_utf8_lossy(&response[..split]).into_owned();
    let mut lines = head.lines();
    let status = lines.next().unwrap().split(' ').nth(1).unwrap().parse().unwrap();
    let headers = lines
        .filter_map(|line| line.split_once(':'))
        .map(|(n, v)| (n.trim().to_ascii_lowercase(), v.trim().to_owned()))
        .collect();
    Answer { status, headers, body: response[split + 4..].to_vec() }
}

/// The path of the viewer's WebAssembly on a served lesson page.
fn wasm_path(port: u16) -> String {
    let page = get(port, "/lessons/01-complex-numbers.html", &[]).text();
    let at = page.find("data-wasm=\"../").expect("the page names its WebAssembly") + "data-wasm=\"..".len();
    page[at..].split('"').next().unwrap().to_owned()
}

/// Waits until `condition` holds, or fails saying `what`.
fn wait_until(what: &str, within: Duration, mut condition: impl FnMut() -> bool) {
    let deadline = Instant::now() + within;
    while !condition() {
        assert!(Instant::now() < deadline, "{what}: not within {within:?}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn clients_that_never_read_stall_no_one_else() {
    let dir = lessons_copy(&["01-complex-numbers.lesson"]);
    let server = Served::start(dir.path(), &["lessons"]);
    let wasm = wasm_path(server.port);
    // Four clients with a small receive buffer ask for the 42 MB WebAssembly, and never read.
    let stalled: Vec<socket2::Socket> = (0..4)
        .map(|_| {
            let socket = socket2::Socket::new(socket2::Domain::IPV4, socket2::Type::STREAM, None).unwrap();
            socket.set_recv_buffer_size(4096).unwrap();
            socket.connect(&std::net::SocketAddr::from(([127, 0, 0, 1], server.port)).into()).unwrap();
            let request = format!("GET {wasm} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
            (&socket).write_all(request.as_bytes()).unwrap();
            socket
        })
        .collect();
    std::thread::sleep(Duration::from_millis(500));
    // Everyone else is still answered, page after page.
    for _ in 0..10 {
        let answer = get(server.port, "/site.css", &[]);
        assert_eq!(answer.status, 200);
        assert!(answer.text().contains("quatlesson"));
    }
    let page = get(server.port, "/lessons/01-complex-numbers.html", &["Accept-Encoding: gzip"]);
    assert_eq!((page.status, page.header("content-encoding")), (200, Some("gzip")));
    drop(stalled);
}

#[test]
fn the_viewer_is_sent_compressed_with_its_length_and_cached_for_good_and_pages_answer_304() {
    let dir = lessons_copy(&["01-complex-numbers.lesson"]);
    let server = Served::start(dir.path(), &["lessons"]);
    let wasm = wasm_path(server.port);
    let head = |path: &str, headers: &[&str]| {
        let mut request = format!("HEAD {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n");
        for header in headers {
            request.push_str(&format!("{header}\r\n"));
        }
        request.push_str("\r\n");
        parse(&raw(server.port, request.as_bytes(), Duration::from_secs(10)).unwrap())
    };
    let original = head(&wasm, &[]);
    let zstd = head(&wasm, &["Accept-Encoding: zstd, gzip"]);
    let gzip = head(&wasm, &["Accept-Encoding: gzip"]);
    let length = |answer: &Answer| answer.header("content-length").unwrap().parse::<u64>().unwrap();
    assert_eq!(original.header("content-encoding"), None);
    assert_eq!(zstd.header("content-encoding"), Some("zstd"));
    assert_eq!(gzip.header("content-encoding"), Some("gzip"));
    assert!(length(&zstd) < 12_000_000 && length(&gzip) < 14_500_000, "{} and {}", length(&zstd), length(&gzip));
    assert!(length(&original) > 40_000_000);
    assert_eq!(zstd.header("content-type"), Some("application/wasm"));
    assert_eq!(zstd.header("cache-control"), Some("public, max-age=31536000, immutable"));
    assert!(wasm.starts_with("/viewer/") && wasm.matches('/').count() == 3, "in a folder named by its hash: {wasm}");

    // A page and a recording are checked again each time, and answer 304 when unchanged.
    for path in ["/lessons/01-complex-numbers.html", "/lessons/01-complex-numbers.rrd", "/"] {
        let first = get(server.port, path, &[]);
        assert_eq!(first.header("cache-control"), Some("no-cache"), "{path}");
        let tag = first.header("etag").expect("an ETag").to_owned();
        let again = get(server.port, path, &[&format!("If-None-Match: {tag}")]);
        assert_eq!(again.status, 304, "{path}");
        assert!(again.body.is_empty());
    }
    // A range of a recording.
    let whole = get(server.port, "/lessons/01-complex-numbers.rrd", &[]);
    let part = get(server.port, "/lessons/01-complex-numbers.rrd", &["Range: bytes=0-99"]);
    assert_eq!((part.status, part.body.len()), (206, 100));
    assert_eq!(part.body, whole.body[..100]);
    // Of the file itself, even for a browser that takes gzip; and only of this version of it.
    let gzip = get(server.port, "/lessons/01-complex-numbers.rrd", &["Range: bytes=0-99", "Accept-Encoding: gzip"]);
    assert_eq!((gzip.status, gzip.header("content-encoding")), (206, None));
    assert_eq!(gzip.body, whole.body[..100]);
    let tag = whole.header("etag").unwrap().to_owned();
    let strong = tag.trim_start_matches("W/");
    let resumed =
        get(server.port, "/lessons/01-complex-numbers.rrd", &["Range: bytes=0-99", &format!("If-Range: {strong}")]);
    assert_eq!(resumed.status, 206, "the same version resumes");
    let older =
        get(server.port, "/lessons/01-complex-numbers.rrd", &["Range: bytes=0-99", "If-Range: \"an-older-one\""]);
    assert_eq!((older.status, older.body.len()), (200, whole.body.len()), "another version starts again");
    let changed = get(server.port, "/lessons/01-complex-numbers.rrd", &["If-Match: \"an-older-one\""]);
    assert_eq!(changed.status, 412);
    assert_eq!(get(server.port, "/lessons/01-complex-numbers.rrd", &[&format!("If-Match: {tag}")]).status, 200);
}

#[test]
fn a_loopback_server_answers_only_requests_addressed_to_loopback() {
    let dir = lessons_copy(&["01-complex-numbers.lesson"]);
    let server = Served::start(dir.path(), &["lessons"]);
    let ask = |host: &str| {
        let request = format!("GET / HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n");
        parse(&raw(server.port, request.as_bytes(), Duration::from_secs(10)).unwrap()).status
    };
    assert_eq!(ask(&format!("127.0.0.1:{}", server.port)), 200);
    assert_eq!(ask(&format!("localhost:{}", server.port)), 200);
    // A name of an attacker's own, rebound to 127.0.0.1, is not answered.
    assert_eq!(ask("rebind.attacker.example"), 421);
    assert_eq!(ask(&format!("127.0.0.1:{}@rebind.attacker.example", server.port)), 421);
    assert_eq!(ask(&format!("rebind.attacker.example:{}", server.port)), 421);
}

#[test]
fn malformed_requests_are_answered_or_closed_at_once() {
    let dir = lessons_copy(&["01-complex-numbers.lesson"]);
    let server = Served::start(dir.path(), &["lessons"]);
    for request in [
        &b"GET / HTTP/1.1\nHost: 127.0.0.1\nConnection: close\n\n"[..],
        b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n",
        b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03",
        b"GARBAGE\r\n\r\n",
    ] {
        let started = Instant::now();
        let answered = raw(server.port, request, Duration::from_secs(15));
        assert!(
            started.elapsed() < Duration::from_secs(12),
            "{:?} held the connection open for {:?}",
            String::from_utf8_lossy(request),
            started.elapsed()
        );
        drop(answered);
    }
    // A request in absolute form is a request for the same path.
    let absolute = format!(
        "GET http://127.0.0.1:{}/site.css HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n",
        server.port
    );
    assert_eq!(parse(&raw(server.port, absolute.as_bytes(), Duration::from_secs(10)).unwrap()).status, 200);
    // The line-feed-only request is a request like any other.
    let answer = raw(server.port, b"GET / HTTP/1.1\nHost: 127.0.0.1\nConnection: close\n\n", Duration::from_secs(10));
    assert!(String::from_utf8_lossy(&answer.unwrap()).starts_with("HTTP/1.1 200"));
}

/// The state `serve --watch` gives a lesson's page.
fn watch_state(port: u16, stem: &str) -> serde_json::Value {
    let answer = get(port, &format!("/__watch/{stem}.json"), &[]);
    if answer.status != 200 {
        return serde_json::Value::Null;
    }
    serde_json::from_slice(&answer.body).unwrap()
}

fn errors_of(port: u16, stem: &str) -> String {
    watch_state(port, stem)["errors"].as_str().unwrap_or("").to_owned()
}

#[test]
fn serve_watch_refuses_what_record_refuses_shows_every_failure_and_goes_on() {
    let names = [
        "01-complex-numbers.lesson",
        "02-i-j-k.lesson",
        "03-sandwich-half-angle.lesson",
        "04-foil-term-by-term.lesson",
        "05-state-local-to-global.lesson",
        "06-worked-example.lesson",
    ];
    let dir = lessons_copy(&names);
    let lessons = dir.path().join("lessons");
    let server = Served::start(dir.path(), &["lessons", "--watch"]);
    let port = server.port;

    // Left alone, it reads nothing: looking at the files is no change to look again for.
    let reads = || -> u64 {
        let io = std::fs::read_to_string(format!("/proc/{}/io", server.child.id())).unwrap();
        io.lines().find_map(|l| l.strip_prefix("syscr: ")).unwrap().trim().parse().unwrap()
    };
    std::thread::sleep(Duration::from_secs(2));
    let before = reads();
    std::thread::sleep(Duration::from_secs(3));
    let idle = reads() - before;
    assert!(idle < 100, "an idle serve --watch made {idle} reads in 3 s");

    // A draft that never checked is in nobody's page: nothing of it is published.
    std::fs::write(lessons.join("99-friday-quiz.lesson"), "step \"one\nask \"SECRET-HINT\" answer (1,0,0,0\n").unwrap();
    std::thread::sleep(Duration::from_secs(3));
    assert_eq!(get(port, "/__watch/99-friday-quiz.json", &[]).status, 404);
    assert!(!get(port, "/", &[]).text().contains("99-friday-quiz"));
    std::fs::remove_file(lessons.join("99-friday-quiz.lesson")).unwrap();

    // A lesson over 16 MiB, renamed over one: its page says so; the server goes on.
    let huge = dir.path().join("huge.lesson");
    std::fs::write(&huge, "# ".repeat(10 << 20)).unwrap();
    std::fs::rename(&huge, lessons.join(names[0])).unwrap();
    wait_until("the size error on the page", Duration::from_secs(30), || {
        errors_of(port, "01-complex-numbers").contains("16 MiB")
    });
    assert_eq!(get(port, "/", &[]).status, 200);

    // A link to a secret outside the lessons' folders: refused, named, none of it read.
    let secret = dir.path().join("id_ed25519");
    std::fs::write(&secret, "-----BEGIN OPENSSH PRIVATE KEY-----\nTOP-SECRET-KEY-MATERIAL\n").unwrap();
    let link = lessons.join(names[1]);
    std::fs::remove_file(&link).unwrap();
    std::os::unix::fs::symlink(&secret, &link).unwrap();
    wait_until("the link refused", Duration::from_secs(30), || {
        errors_of(port, "02-i-j-k").contains("outside the lessons' folders")
    });
    let state = watch_state(port, "02-i-j-k").to_string();
    assert!(
        state.contains("02-i-j-k.lesson") && !state.contains("TOP-SECRET") && !state.contains("OPENSSH"),
        "{state}"
    );

    // A link to /dev/zero: refused before a byte is read.
    let zero = lessons.join(names[2]);
    std::fs::remove_file(&zero).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    wait_until("/dev/zero refused", Duration::from_secs(30), || {
        errors_of(port, "03-sandwich-half-angle").contains("outside the lessons' folders")
    });
    let status = std::fs::read_to_string(format!("/proc/{}/status", server.child.id())).unwrap();
    let resident_kib: u64 =
        status.lines().find_map(|l| l.strip_prefix("VmRSS:")).unwrap().trim().trim_end_matches(" kB").parse().unwrap();
    assert!(resident_kib < 1 << 20, "serve holds {resident_kib} KiB");

    // A pipe in place of a lesson: refused, never opened (opening it would wait for a writer).
    let fifo = lessons.join(names[3]);
    std::fs::remove_file(&fifo).unwrap();
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    wait_until("the pipe refused", Duration::from_secs(30), || {
        errors_of(port, "04-foil-term-by-term").contains("not a regular file")
    });

    // A deleted lesson: gone from the index, and its page says it was removed.
    std::fs::remove_file(lessons.join(names[4])).unwrap();
    wait_until("the deleted lesson removed", Duration::from_secs(30), || {
        watch_state(port, "05-state-local-to-global")["removed"] == true
    });
    assert!(!get(port, "/", &[]).text().contains("05-state-local-to-global.html"));
    assert!(get(port, "/lessons/05-state-local-to-global.html", &[]).text().contains("This lesson was removed"));
    assert_eq!(get(port, "/lessons/05-state-local-to-global.rrd", &[]).status, 404);

    // A renamed lesson: served under its new name, the old one removed.
    std::fs::rename(lessons.join(names[5]), lessons.join("06-renamed.lesson")).unwrap();
    wait_until("the renamed lesson served", Duration::from_secs(60), || {
        get(port, "/lessons/06-renamed.html", &[]).status == 200
    });
    let index = get(port, "/", &[]).text();
    assert!(index.contains("lessons/06-renamed.html") && !index.contains("06-worked-example.html"), "{index}");
    assert_eq!(watch_state(port, "06-worked-example")["removed"], true);

    // A new lesson: added to the index.
    std::fs::copy(project().join("lessons/07-composition.lesson"), lessons.join("07-composition.lesson")).unwrap();
    wait_until("the new lesson served", Duration::from_secs(60), || {
        get(port, "/", &[]).text().contains("lessons/07-composition.html")
    });

    // And one Ctrl-C still stops it.
    let mut server = server;
    assert!(Command::new("kill").args(["-INT", &server.child.id().to_string()]).status().unwrap().success());
    let started = Instant::now();
    let status = loop {
        if let Some(status) = server.child.try_wait().unwrap() {
            break status;
        }
        assert!(started.elapsed() < Duration::from_secs(10), "one Ctrl-C did not stop serve");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(130));
}

/// The local addresses `pid` listens at, as `address:port` in hex from /proc/net/tcp.
fn listening_of(pid: u32) -> Vec<(String, u16)> {
    let mut inodes = Vec::new();
    for entry in std::fs::read_dir(format!("/proc/{pid}/fd")).unwrap().flatten() {
        if let Ok(target) = std::fs::read_link(entry.path()) {
            let target = target.to_string_lossy().into_owned();
            if let Some(inode) = target.strip_prefix("socket:[").and_then(|t| t.strip_suffix(']')) {
                inodes.push(inode.to_owned());
            }
        }
    }
    let table = std::fs::read_to_string("/proc/net/tcp").unwrap();
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            let (address, port) = fields[1].split_once(':')?;
            (fields[3] == "0A" && inodes.iter().any(|i| i == fields[9]))
                .then(|| (address.to_owned(), u16::from_str_radix(port, 16).unwrap()))
        })
        .collect()
}

#[test]
fn play_web_streams_to_the_class_read_only_and_refuses_a_taken_port() {
    // A taken port is an error before anything is printed.
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port();
    let output = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["play", "lessons/06-worked-example.lesson", "--web", "--port", &port.to_string()])
        .current_dir(project())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty(), "{}", String::from_utf8_lossy(&output.stdout));
    assert!(String::from_utf8_lossy(&output.stderr).contains(&format!("cannot listen at 127.0.0.1:{port}")));
    drop(taken);

    let play = PlayWeb::start("lessons/06-worked-example.lesson", &["--bind", "0.0.0.0"]);
    let port = play.port;
    std::thread::sleep(Duration::from_millis(500));

    // Only the page's port is open to the network; the SDK's gRPC server is on loopback.
    let listening = listening_of(play.child.process_id().unwrap());
    assert!(listening.contains(&("00000000".to_owned(), port)), "{listening:?}");
    for (address, other) in &listening {
        assert!(*other == port || address == "0100007F", "{address}:{other} is open beyond this machine");
    }
    assert!(!listening.iter().any(|(_, p)| *p == port + 1), "no stream on the port after the page's");

    // A write to the stream through the page's server is refused, in gRPC-web and in gRPC.
    for service in ["WriteMessages", "WriteTable"] {
        let request = format!(
            "POST /rerun.sdk_comms.v1alpha1.MessageProxyService/{service} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\
             Content-Type: application/grpc-web+proto\r\nX-Grpc-Web: 1\r\nContent-Length: 5\r\nConnection: close\r\n\r\n\0\0\0\0\0"
        );
        let answer = parse(&raw(port, request.as_bytes(), Duration::from_secs(10)).unwrap());
        assert_eq!(answer.status, 405, "{service}");
    }
    let preface = raw(port, b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n\0\0\0\x04\0\0\0\0\0", Duration::from_secs(10));
    assert!(!String::from_utf8_lossy(&preface.unwrap_or_default()).contains("HTTP/2"), "no gRPC over HTTP/2 here");
    // The one call that reads is forwarded, and answers as gRPC-web.
    let request = format!(
        "POST {} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/grpc-web+proto\r\nX-Grpc-Web: 1\r\n\
         Content-Length: 5\r\n\r\n\0\0\0\0\0",
        "/rerun.sdk_comms.v1alpha1.MessageProxyService/ReadMessages"
    );
    let mut stream = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
    stream.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    stream.write_all(request.as_bytes()).unwrap();
    let mut first = vec![0; 4096];
    let read = stream.read(&mut first).unwrap();
    let head = String::from_utf8_lossy(&first[..read]).into_owned();
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(head.to_ascii_lowercase().contains("content-type: application/grpc-web"), "{head}");
    assert!(!head.to_ascii_lowercase().contains("access-control-allow-origin"), "{head}");
    drop(stream);

    play.quit();
}

#[test]
fn odd_file_names_give_links_that_resolve_and_two_lessons_of_one_name_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let lessons = dir.path().join("lessons");
    std::fs::create_dir(&lessons).unwrap();
    let source = std::fs::read_to_string(project().join("lessons/01-complex-numbers.lesson")).unwrap();
    let names = ["a?b#c", "%25", "%2e%2e", "javascript:alert(1)", "space and ümlaut", "x&y\"z"];
    for name in names {
        std::fs::write(lessons.join(format!("{name}.lesson")), &source).unwrap();
    }
    let out = dir.path().join("site");
    let written = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["site", "lessons", "-o"])
        .arg(&out)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(written.status.success(), "{}", String::from_utf8_lossy(&written.stderr));
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    let links: Vec<String> = index
        .match_indices("href=\"")
        .map(|(at, _)| index[at + 6..].split('"').next().unwrap().to_owned())
        .filter(|link| link.starts_with("lessons/"))
        .collect();
    assert_eq!(links.len(), names.len(), "{links:?}");
    assert!(!index.contains("href=\"javascript:"));
    let server = Served::start(dir.path(), &["lessons"]);
    for link in &links {
        // As a browser would send it: percent-encoded already.
        let decoded = percent_encoding::percent_decode_str(link).decode_utf8().unwrap();
        assert!(out.join(&*decoded).is_file(), "{link} names no file of the site");
        assert_eq!(get(server.port, &format!("/{link}"), &[]).status, 200, "{link}");
    }
    drop(server);

    // Two lessons of one name in two folders would share a page.
    std::fs::create_dir(dir.path().join("more")).unwrap();
    std::fs::write(dir.path().join("more/%25.lesson"), &source).unwrap();
    let refused = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["site", "lessons", "more", "-o", "other"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("lessons/%25.lesson and more/%25.lesson would both be the page"), "{stderr}");
    assert!(!dir.path().join("other").exists());
}

/// The entries of `dir` whose names start with a dot: what a run left behind.
fn hidden(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect()
}

fn site_command(dir: &Path, out: &str, title: &str) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_quatlesson"));
    command.args(["site", "lessons", "-o", out, "--title", title]).current_dir(dir);
    command
}

/// Every file of a site, by path, and its bytes.
fn files_of(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(folder) = stack.pop() {
        for entry in std::fs::read_dir(&folder).unwrap().flatten() {
            if entry.path().is_dir() {
                stack.push(entry.path());
            } else {
                files.push((entry.path().strip_prefix(dir).unwrap().to_owned(), std::fs::read(entry.path()).unwrap()));
            }
        }
    }
    files.sort();
    files
}

#[test]
fn site_is_written_whole_or_not_at_all() {
    let dir = lessons_copy(&["01-complex-numbers.lesson", "06-worked-example.lesson"]);
    let first = site_command(dir.path(), "site", "First").output().unwrap();
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let before = files_of(&dir.path().join("site"));
    assert!(before.iter().any(|(p, _)| p == Path::new(".quatlesson-site")));

    // Ctrl-C while it works: the old site as it was, nothing beside it.
    let mut child =
        site_command(dir.path(), "site", "Second").stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    std::thread::sleep(Duration::from_millis(300));
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap().success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    assert_eq!(files_of(&dir.path().join("site")), before, "the old site, untouched");
    assert!(hidden(dir.path()).is_empty(), "left behind: {:?}", hidden(dir.path()));

    // Two runs into one folder at once: they take turns, and the site is one of theirs, whole.
    let runs: Vec<Child> = ["Third", "Fourth"]
        .iter()
        .map(|title| {
            site_command(dir.path(), "site", title).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap()
        })
        .collect();
    for run in runs {
        let output = run.wait_with_output().unwrap();
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    }
    let index = std::fs::read_to_string(dir.path().join("site/index.html")).unwrap();
    assert!(index.contains("<h1>Third</h1>") || index.contains("<h1>Fourth</h1>"));
    let after = files_of(&dir.path().join("site"));
    let paths = |files: &[(PathBuf, Vec<u8>)]| files.iter().map(|(p, _)| p.clone()).collect::<Vec<_>>();
    assert_eq!(paths(&after), paths(&before), "the same files, none half-written");
    assert!(hidden(dir.path()).is_empty(), "left behind: {:?}", hidden(dir.path()));

    // A folder that is not a site is never replaced, and nor is one holding the lessons.
    std::fs::create_dir(dir.path().join("notes")).unwrap();
    std::fs::write(dir.path().join("notes/todo.txt"), "mine").unwrap();
    let refused = site_command(dir.path(), "notes", "Notes").output().unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("todo.txt"));
    assert_eq!(std::fs::read_to_string(dir.path().join("notes/todo.txt")).unwrap(), "mine");
    // Nor one whose entries only look like a site's, with the teacher's files inside them.
    std::fs::create_dir_all(dir.path().join("homepage/lessons")).unwrap();
    std::fs::write(dir.path().join("homepage/lessons/answers.txt"), "mine").unwrap();
    std::fs::write(dir.path().join("homepage/index.html"), "<h1>My homepage</h1>").unwrap();
    let refused = site_command(dir.path(), "homepage", "Homepage").output().unwrap();
    assert_eq!(refused.status.code(), Some(2), "{}", String::from_utf8_lossy(&refused.stderr));
    assert_eq!(std::fs::read_to_string(dir.path().join("homepage/lessons/answers.txt")).unwrap(), "mine");
    assert_eq!(std::fs::read_to_string(dir.path().join("homepage/index.html")).unwrap(), "<h1>My homepage</h1>");

    use std::os::unix::fs::PermissionsExt as _;
    let lesson = dir.path().join("lessons/01-complex-numbers.lesson");
    std::fs::set_permissions(&lesson, std::fs::Permissions::from_mode(0o600)).unwrap();
    std::fs::create_dir(dir.path().join("out")).unwrap();
    std::fs::rename(dir.path().join("lessons"), dir.path().join("out/lessons")).unwrap();
    let inside = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["site", "out/lessons", "-o", "out"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(inside.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&inside.stderr).contains("is inside it"),
        "{}",
        String::from_utf8_lossy(&inside.stderr)
    );
    let moved = dir.path().join("out/lessons/01-complex-numbers.lesson");
    assert_eq!(std::fs::metadata(&moved).unwrap().permissions().mode() & 0o777, 0o600, "the lesson untouched");
    assert!(hidden(dir.path()).is_empty(), "left behind: {:?}", hidden(dir.path()));
}

#[test]
fn serve_draws_a_students_answer_as_a_small_recording_of_the_lessons_own() {
    let dir = lessons_copy(&["06-worked-example.lesson"]);
    let server = Served::start(dir.path(), &["lessons"]);
    let port = server.port;
    let fetch = |answer: &str, question: &str| {
        let query: String =
            percent_encoding::utf8_percent_encode(answer, percent_encoding::NON_ALPHANUMERIC).to_string();
        get(port, &format!("/__answer/06-worked-example/{question}.rrd?answer={query}"), &[])
    };
    let lesson = dir.path().join("lesson.rrd");
    std::fs::write(&lesson, get(port, "/lessons/06-worked-example.rrd", &[]).body).unwrap();
    let (_, lesson_id, _) = crate::recording::read_rrd(&lesson);

    // A vector: one arrow, where the student said, in the lesson's own recording.
    let drawn = fetch("(1, 1, 0)", "question-0-0");
    assert_eq!((drawn.status, drawn.header("cache-control")), (200, Some("no-store")));
    let file = dir.path().join("answer.rrd");
    std::fs::write(&file, &drawn.body).unwrap();
    let (application, id, chunks) = crate::recording::read_rrd(&file);
    assert_eq!((application.as_str(), id.as_str()), ("quatlesson", lesson_id.as_str()));
    let arrows: rerun::components::Vector3D = crate::recording::last_value(
        &chunks,
        "/world/answers/your_answer",
        rerun::Arrows3D::descriptor_vectors().component,
    );
    assert_eq!(arrows.0.0, [1.0, 1.0, 0.0]);
    // From where the lesson draws v, (0, -3, 0): beside the truth.
    let origin: rerun::components::Position3D = crate::recording::last_value(
        &chunks,
        "/world/answers/your_answer",
        rerun::Arrows3D::descriptor_origins().component,
    );
    assert_eq!(origin.0.0, [0.0, -3.0, 0.0]);
    let labels = chunks.iter().filter(|c| c.entity_path().to_string() == "/world/answers/your_answer/label").count();
    assert_eq!(labels, 1, "labelled");

    // A quaternion: a frame's three axes.
    let frame = fetch("(0.5, 0.5, 0.5, 0.5)", "question-3-0");
    assert_eq!(frame.status, 200);
    std::fs::write(&file, &frame.body).unwrap();
    let (_, _, chunks) = crate::recording::read_rrd(&file);
    // At the body, (3.5, 0, 0), whose state the question asks for.
    let origin: rerun::components::Position3D = crate::recording::last_value(
        &chunks,
        "/world/answers/your_answer",
        rerun::Arrows3D::descriptor_origins().component,
    );
    assert_eq!(origin.0.0, [3.5, 0.0, 0.0]);
    // What cannot be read, is too long, or asks for no question, is refused.
    assert_eq!(fetch("(1, 1", "question-0-0").status, 400);
    assert_eq!(fetch(&"1+".repeat(600), "question-0-0").status, 400);
    assert_eq!(fetch("(1, 1, 0)", "question-9-0").status, 404);
    assert_eq!(get(port, "/__answer/nothing/question-0-0.rrd?answer=1", &[]).status, 404);
    assert_eq!(get(port, "/__answer/06-worked-example/question-0-0.rrd", &[]).status, 400);
}
