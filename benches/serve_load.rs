//! `quatlesson serve` under a class's load, on loopback: how long a page request waits while
//! the server is busy. Two scenes, each run once:
//!
//! 1. **Stalled and crowded.** Four clients with a 4 KiB receive buffer ask for the viewer's
//!    WebAssembly and never read; meanwhile 200 clients download it at once (zstd, as a
//!    browser accepts it), and a probe asks for `site.css` every 100 ms.
//! 2. **A class arrives.** 30 browsers load a first lesson at once: the page, its style sheet
//!    and script, the viewer's script and WebAssembly, the recording, each compressed as a
//!    browser would accept it; a probe asks for another lesson's page every 100 ms.
//!
//! Each scene reports whether every load completed, how long the loads took, the bytes a
//! browser received, and the probe's median and worst wait. `cargo bench --bench serve_load`.

use std::io::{Read as _, Write as _};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

fn project() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

struct Serve(Child);

impl Drop for Serve {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

/// `GET path`, read to the end: the body's length, or an error.
fn get(port: u16, path: &str, encoding: &str) -> std::io::Result<usize> {
    let mut stream = TcpStream::connect(("127.0.0.1", port))?;
    stream.set_read_timeout(Some(Duration::from_secs(120)))?;
    write!(
        stream,
        "GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nAccept-Encoding: {encoding}\r\nConnection: close\r\n\r\n"
    )?;
    let mut response = Vec::new();
    stream.read_to_end(&mut response)?;
    if !response.starts_with(b"HTTP/1.1 200") {
        return Err(std::io::Error::other(String::from_utf8_lossy(&response[..response.len().min(60)]).into_owned()));
    }
    let head = response.windows(4).position(|w| w == b"\r\n\r\n").unwrap_or(0) + 4;
    Ok(response.len() - head)
}

/// The probe: asks for `path` every 100 ms until `done`, and gives each wait, in seconds.
fn probe(port: u16, path: String, done: Arc<AtomicBool>) -> std::thread::JoinHandle<Vec<f64>> {
    std::thread::spawn(move || {
        let mut waits = Vec::new();
        while !done.load(Ordering::Relaxed) {
            let started = Instant::now();
            let answered = get(port, &path, "gzip").is_ok();
            waits.push(if answered { started.elapsed().as_secs_f64() } else { f64::INFINITY });
            std::thread::sleep(Duration::from_millis(100));
        }
        waits
    })
}

fn summary(mut waits: Vec<f64>) -> String {
    waits.sort_by(f64::total_cmp);
    let median = waits.get(waits.len() / 2).copied().unwrap_or(f64::NAN);
    let worst = waits.last().copied().unwrap_or(f64::NAN);
    format!("{} probes, median {:.3} s, worst {:.3} s", waits.len(), median, worst)
}

fn main() {
    let port = free_port();
    let child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["serve", "lessons", "--port", &port.to_string()])
        .current_dir(project())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let serve = Serve(child);
    let deadline = Instant::now() + Duration::from_secs(120);
    while TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(Instant::now() < deadline, "serve did not start");
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut page = Vec::new();
    let mut stream = TcpStream::connect(("127.0.0.1", port)).unwrap();
    write!(stream, "GET /lessons/06-worked-example.html HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
        .unwrap();
    stream.read_to_end(&mut page).unwrap();
    let page = String::from_utf8_lossy(&page).into_owned();
    let at = page.find("data-wasm=\"../").unwrap() + "data-wasm=\"..".len();
    let wasm = page[at..].split('"').next().unwrap().to_owned();
    let viewer_js = wasm.replace("re_viewer_bg.wasm", "re_viewer.js");

    // 1. Stalled and crowded.
    let stalled: Vec<socket2::Socket> = (0..4)
        .map(|_| {
            let socket = socket2::Socket::new(socket2::Domain::IPV4, socket2::Type::STREAM, None).unwrap();
            socket.set_recv_buffer_size(4096).unwrap();
            socket.connect(&std::net::SocketAddr::from(([127, 0, 0, 1], port)).into()).unwrap();
            (&socket).write_all(format!("GET {wasm} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n").as_bytes()).unwrap();
            socket
        })
        .collect();
    let done = Arc::new(AtomicBool::new(false));
    let probing = probe(port, "/site.css".to_owned(), Arc::clone(&done));
    let started = Instant::now();
    let downloads: Vec<_> = (0..200)
        .map(|_| {
            let wasm = wasm.clone();
            std::thread::spawn(move || get(port, &wasm, "zstd, gzip"))
        })
        .collect();
    let results: Vec<_> = downloads.into_iter().map(|d| d.join().unwrap()).collect();
    let took = started.elapsed().as_secs_f64();
    done.store(true, Ordering::Relaxed);
    let waits = probing.join().unwrap();
    let complete = results.iter().filter(|r| r.is_ok()).count();
    let bytes = results.iter().find_map(|r| r.as_ref().ok().copied()).unwrap_or(0);
    println!("stalled and crowded: 4 clients that never read, 200 downloads of the WebAssembly at once");
    println!("  {complete} of 200 downloads complete in {took:.1} s, {:.1} MB each", bytes as f64 / 1e6);
    println!("  site.css while they run: {}", summary(waits));
    drop(stalled);

    // 2. A class arrives.
    let done = Arc::new(AtomicBool::new(false));
    let probing = probe(port, "/lessons/11-slerp-and-what-it-beats.html".to_owned(), Arc::clone(&done));
    let started = Instant::now();
    let resources = [
        ("/lessons/06-worked-example.html", "gzip"),
        ("/site.css", "gzip"),
        ("/site.js", "gzip"),
        (viewer_js.as_str(), "zstd, gzip"),
        (wasm.as_str(), "zstd, gzip"),
        ("/lessons/06-worked-example.rrd", "gzip"),
    ]
    .map(|(path, encoding)| (path.to_owned(), encoding));
    let browsers: Vec<_> = (0..30)
        .map(|_| {
            let resources = resources.clone();
            std::thread::spawn(move || {
                let mut total = 0;
                for (path, encoding) in &resources {
                    total += get(port, path, encoding)?;
                }
                Ok::<_, std::io::Error>(total)
            })
        })
        .collect();
    let results: Vec<_> = browsers.into_iter().map(|b| b.join().unwrap()).collect();
    let took = started.elapsed().as_secs_f64();
    done.store(true, Ordering::Relaxed);
    let waits = probing.join().unwrap();
    let complete = results.iter().filter(|r| r.is_ok()).count();
    let bytes = results.iter().find_map(|r| r.as_ref().ok().copied()).unwrap_or(0);
    println!("a class arrives: 30 browsers load lesson 06 at once");
    println!("  {complete} of 30 loads complete in {took:.1} s, {:.2} MB each", bytes as f64 / 1e6);
    println!("  another lesson's page while they load: {}", summary(waits));

    let status = std::fs::read_to_string(format!("/proc/{}/status", serve.0.id())).unwrap_or_default();
    let peak = status.lines().find_map(|l| l.strip_prefix("VmHWM:")).unwrap_or("?").trim().to_owned();
    println!("serve's peak resident memory: {peak}");
}
