//! How long a student waits for a lesson in the browser: from navigation to the viewer drawing
//! the lesson's recording, in headless Chromium (Debian's `chromium`, software WebGL), through
//! `quatlesson serve` on loopback. A first lesson in a new browser (the viewer's WebAssembly
//! downloaded and compiled), then a second lesson in the same browser (the viewer cached).
//! Three new browsers, each figure's median and worst. `cargo bench --bench page_load`; needs
//! Chromium (`CHROMIUM`, or /usr/bin/chromium).
//!
//! "Drawn" is the first animation frame after the viewer has started and holds the recording's
//! `time` timeline: the viewer draws every frame, so that frame shows the lesson.

use std::io::Read as _;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use headless_chrome::{Browser, LaunchOptions};

struct Serve(Child);

impl Drop for Serve {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Milliseconds from the navigation's start to the first frame drawn with the recording.
const DRAWN: &str = "new Promise((done) => { \
    const ready = () => { const h = window.quatlesson && window.quatlesson.handle; \
      const id = h && h.get_active_recording_id(); \
      if (id && h.get_timeline_time_range(id, 'time')) requestAnimationFrame(() => done(performance.now())); \
      else setTimeout(ready, 20); }; ready(); })";

fn main() {
    let chromium = std::env::var_os("CHROMIUM").map_or_else(|| "/usr/bin/chromium".into(), std::path::PathBuf::from);
    if !chromium.is_file() {
        println!("page_load: no Chromium at {}; install it with `apt-get install chromium`", chromium.display());
        return;
    }
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let mut child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(["serve", "lessons", "--port", &port.to_string()])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(120);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        if Instant::now() > deadline {
            let mut err = String::new();
            let _ = child.stderr.take().unwrap().read_to_string(&mut err);
            panic!("serve did not start: {err}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let _serve = Serve(child);
    let (mut first, mut second) = (Vec::new(), Vec::new());
    for _ in 0..3 {
        let root = unsafe { libc::geteuid() } == 0;
        let browser = Browser::new(LaunchOptions {
            path: Some(chromium.clone()),
            headless: true,
            sandbox: !root,
            window_size: Some((1280, 900)),
            idle_browser_timeout: Duration::from_secs(180),
            args: [
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
                "--ignore-gpu-blocklist",
                "--disable-background-networking",
            ]
            .iter()
            .map(std::ffi::OsStr::new)
            .collect(),
            ..LaunchOptions::default()
        })
        .unwrap();
        let tab = browser.new_tab().unwrap();
        tab.set_default_timeout(Duration::from_secs(120));
        for (lesson, into) in [("06-worked-example", &mut first), ("07-composition", &mut second)] {
            tab.navigate_to(&format!("http://127.0.0.1:{port}/lessons/{lesson}.html")).unwrap();
            tab.wait_until_navigated().unwrap();
            let drawn = tab.evaluate(DRAWN, true).unwrap().value.and_then(|v| v.as_f64()).unwrap();
            into.push(drawn / 1e3);
        }
    }
    let summary = |mut seconds: Vec<f64>| {
        seconds.sort_by(f64::total_cmp);
        format!("median {:.2} s, worst {:.2} s", seconds[seconds.len() / 2], seconds[seconds.len() - 1])
    };
    println!("navigation to the lesson drawn, headless Chromium, software WebGL, 3 new browsers:");
    println!("  first lesson (lesson 06, a new browser): {}", summary(first));
    println!("  second lesson (lesson 07, the same browser): {}", summary(second));
}
