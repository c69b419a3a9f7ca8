//! The course in a real browser: Chromium (Debian's `chromium`), headless, drawing with its
//! software WebGL, driven over the DevTools protocol by the `headless_chrome` crate. These tests
//! need Chromium, which cargo cannot build: they are ignored without it, and `.ci/run` installs
//! it and runs them. None reaches beyond 127.0.0.1.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use headless_chrome::protocol::cdp::types::Event;
use headless_chrome::protocol::cdp::{Network, Page};
use headless_chrome::{Browser, LaunchOptions, Tab};

use crate::support::{PlayWeb, Served, course_size, folder_with, project};

const NEEDS_CHROMIUM: &str = "needs Chromium (apt-get install chromium); .ci/run installs it";

/// Chromium, headless, drawing on the CPU.
pub(crate) fn browser() -> Browser {
    let path = std::env::var_os("CHROMIUM").map_or_else(|| PathBuf::from("/usr/bin/chromium"), PathBuf::from);
    assert!(path.is_file(), "{NEEDS_CHROMIUM}: no {}", path.display());
    let args = [
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--ignore-gpu-blocklist",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
    ];
    Browser::new(LaunchOptions {
        path: Some(path),
        headless: true,
        // Chromium's sandbox does not start as root.
        sandbox: !crate::support::is_root(),
        window_size: Some((1280, 900)),
        idle_browser_timeout: Duration::from_secs(180),
        args: args.iter().map(std::ffi::OsStr::new).collect(),
        ..LaunchOptions::default()
    })
    .expect("Chromium starts")
}

/// A page open in a tab, with every request it made and every console message it logged.
pub(crate) struct Opened {
    pub(crate) tab: Arc<Tab>,
    requests: Arc<Mutex<Vec<(String, String)>>>,
    blocked: Arc<Mutex<Vec<String>>>,
    pub(crate) console: Arc<Mutex<Vec<String>>>,
}

pub(crate) fn open(browser: &Browser, url: &str) -> Opened {
    let tab = browser.new_tab().unwrap();
    tab.set_default_timeout(Duration::from_secs(60));
    let requests = Arc::new(Mutex::new(Vec::new()));
    let blocked = Arc::new(Mutex::new(Vec::new()));
    let console = Arc::new(Mutex::new(Vec::new()));
    let (r, b, c) = (Arc::clone(&requests), Arc::clone(&blocked), Arc::clone(&console));
    tab.add_event_listener(Arc::new(move |event: &Event| match event {
        Event::NetworkRequestWillBeSent(sent) => {
            r.lock().unwrap().push((sent.params.request_id.clone(), sent.params.request.url.clone()));
        }
        Event::NetworkLoadingFailed(failed) if failed.params.blocked_reason.is_some() => {
            b.lock().unwrap().push(failed.params.request_id.clone());
        }
        Event::LogEntryAdded(entry) if format!("{:?}", entry.params.entry.level) == "Error" => {
            let entry = &entry.params.entry;
            c.lock().unwrap().push(format!("{} ({})", entry.text, entry.url.clone().unwrap_or_default()));
        }
        Event::RuntimeConsoleAPICalled(call) if format!("{:?}", call.params.Type) == "Error" => {
            let text: Vec<String> = call
                .params
                .args
                .iter()
                .map(|a| {
                    a.value.as_ref().map(ToString::to_string).or_else(|| a.description.clone()).unwrap_or_default()
                })
                .collect();
            let at = call.params.stack_trace.as_ref().and_then(|s| s.call_frames.first()).map(|f| f.url.clone());
            c.lock().unwrap().push(format!("{} ({})", text.join(" "), at.unwrap_or_default()));
        }
        _ => {}
    }))
    .unwrap();
    tab.call_method(Network::Enable {
        max_total_buffer_size: None,
        max_resource_buffer_size: None,
        max_post_data_size: None,
        report_direct_socket_traffic: None,
        enable_durable_messages: None,
    })
    .unwrap();
    tab.enable_log().unwrap();
    tab.enable_runtime().unwrap();
    tab.navigate_to(url).unwrap().wait_until_navigated().unwrap();
    Opened { tab, requests, blocked, console }
}

impl Opened {
    /// Evaluates `expression` in the page.
    pub(crate) fn eval(&self, expression: &str) -> serde_json::Value {
        self.tab.evaluate(expression, true).ok().and_then(|o| o.value).unwrap_or(serde_json::Value::Null)
    }

    /// Waits until `expression` is true in the page.
    pub(crate) fn wait(&self, expression: &str, within: Duration) {
        let deadline = Instant::now() + within;
        while self.eval(expression) != serde_json::Value::Bool(true) {
            assert!(
                Instant::now() < deadline,
                "the page never made `{expression}` true within {within:?}; its console errors: {:#?}",
                self.console.lock().unwrap()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Waits until the viewer has started and opened a recording; returns its id.
    pub(crate) fn recording(&self) -> String {
        self.wait(
            "!!(window.quatlesson && window.quatlesson.handle.get_active_recording_id())",
            Duration::from_secs(120),
        );
        self.eval("window.quatlesson.handle.get_active_recording_id()").as_str().unwrap_or_default().to_owned()
    }

    /// The viewer's canvas, as pixels.
    pub(crate) fn canvas_pixels(&self) -> Vec<u8> {
        let png = self.tab.capture_screenshot(Page::CaptureScreenshotFormatOption::Png, None, None, true).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let mut reader = decoder.read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut pixels).unwrap();
        pixels.truncate(info.buffer_size());
        pixels
    }

    /// The requests that reached the network: all but those the page's policy blocked.
    pub(crate) fn sent(&self) -> Vec<String> {
        let blocked = self.blocked.lock().unwrap().clone();
        self.requests
            .lock()
            .unwrap()
            .iter()
            .filter(|(id, _)| !blocked.contains(id))
            .map(|(_, url)| url.clone())
            .collect()
    }
}

/// How different two pictures of the same size are: the mean absolute difference of a channel.
pub(crate) fn difference(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| f64::from(x.abs_diff(*y))).sum::<f64>() / a.len() as f64
}

/// A plain static web host of a folder, as a teacher's web space would be: for the site written
/// by `quatlesson site`, served from a subfolder.
struct StaticHost {
    stop: Arc<std::sync::atomic::AtomicBool>,
    port: u16,
}

impl StaticHost {
    fn start(root: PathBuf) -> Self {
        let server = tiny_http::Server::http("127.0.0.1:0").unwrap();
        let port = server.server_addr().to_ip().unwrap().port();
        let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
        let stopping = Arc::clone(&stop);
        std::thread::spawn(move || {
            while !stopping.load(std::sync::atomic::Ordering::Relaxed) {
                let Ok(Some(request)) = server.recv_timeout(Duration::from_millis(100)) else { continue };
                // A test's own host of its own temporary folder: no `..` is sent by Chromium.
                let mut path = root.join(request.url().trim_start_matches('/').split('?').next().unwrap_or(""));
                if path.is_dir() {
                    path.push("index.html");
                }
                let response = match std::fs::read(&path) {
                    Ok(bytes) => {
                        let wasm = path.extension().is_some_and(|e| e == "wasm");
                        let kind = if wasm { "application/wasm" } else { "text/html; charset=utf-8" };
                        let kind = match path.extension().and_then(|e| e.to_str()) {
                            Some("js") => "text/javascript",
                            Some("css") => "text/css",
                            _ => kind,
                        };
                        tiny_http::Response::from_data(bytes)
                            .with_header(tiny_http::Header::from_bytes("Content-Type", kind).unwrap())
                    }
                    Err(_) => tiny_http::Response::from_data(b"not found".to_vec()).with_status_code(404),
                };
                let _ = request.respond(response);
            }
        });
        Self { stop, port }
    }
}

impl Drop for StaticHost {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

/// Console errors of the page's own: not those of the viewer's usage analytics, which the
/// page's policy blocks (the browser reports each block, and the viewer each fetch that failed).
pub(crate) fn own_errors(console: &[String]) -> Vec<String> {
    let blocked = console.iter().filter(|m| m.starts_with("Fetch API cannot load https://tel.rerun.io/")).count();
    let failed_fetches = console.iter().filter(|m| m.starts_with("TypeError: Failed to fetch")).count();
    let mut own: Vec<String> = console
        .iter()
        .filter(|m| !m.contains("https://tel.rerun.io/") && !m.starts_with("TypeError: Failed to fetch"))
        .cloned()
        .collect();
    if failed_fetches > blocked {
        own.push(format!("{failed_fetches} fetches failed, but only {blocked} were the blocked analytics"));
    }
    own
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_index_lists_every_lesson_and_a_lesson_page_draws_its_recording() {
    let served = Served::start(project(), &["lessons"]);
    let browser = browser();
    let index = open(&browser, &served.url(""));
    assert_eq!(index.eval("document.querySelectorAll('.course > li').length"), serde_json::json!(course_size()));
    let titles =
        index.eval("Array.from(document.querySelectorAll('.course .title')).map(t => t.textContent).join('\\n')");
    assert!(titles.as_str().unwrap().contains("Global X, then the new local Y, then the new local Z"), "{titles}");

    let lesson = open(&browser, &served.url("lessons/06-worked-example.html"));
    let id = lesson.recording();
    assert!(id.starts_with("06-worked-example-"), "the viewer opened {id}");
    std::thread::sleep(Duration::from_secs(5));
    let sent = lesson.sent();
    // The page's own copy of the recording, laid out beside its text.
    assert!(sent.iter().any(|url| url.ends_with("/lessons/page/06-worked-example.rrd")), "{sent:#?}");
    // No request leaves the site's origin; the viewer's analytics are blocked by the page.
    let origin = served.url("");
    let elsewhere: Vec<&String> = sent
        .iter()
        .filter(|url| !url.starts_with(&origin) && !url.starts_with("data:") && !url.starts_with("blob:"))
        .collect();
    assert!(elsewhere.is_empty(), "requests that left the site: {elsewhere:#?}");
    let errors = own_errors(&lesson.console.lock().unwrap());
    assert!(errors.is_empty(), "the page logged errors of its own: {errors:#?}");
    let index_errors = own_errors(&index.console.lock().unwrap());
    assert!(index_errors.is_empty(), "the index logged errors: {index_errors:#?}");
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn the_written_site_works_from_a_subfolder_of_a_plain_host_and_draws_more_than_an_empty_viewer() {
    let dir = tempfile::tempdir().unwrap();
    let site = dir.path().join("courses/rotations");
    let output = crate::support::quatlesson(project(), &["site", "lessons", "-o", site.to_str().unwrap()]);
    assert_eq!(crate::support::code(&output), 0, "{}", crate::support::stderr(&output));
    // The empty viewer: the same page, its recording gone.
    let page = std::fs::read_to_string(site.join("lessons/06-worked-example.html")).unwrap();
    std::fs::write(
        site.join("lessons/empty.html"),
        page.replace("data-recording=\"page/06-worked-example.rrd\"", "data-recording=\"none.rrd\""),
    )
    .unwrap();
    let host = StaticHost::start(dir.path().to_owned());
    let base = format!("http://127.0.0.1:{}/courses/rotations/", host.port);
    let browser = browser();

    let index = open(&browser, &base);
    assert_eq!(index.eval("document.querySelectorAll('.course > li').length"), serde_json::json!(course_size()));

    let lesson = open(&browser, &format!("{base}lessons/06-worked-example.html"));
    assert!(lesson.recording().starts_with("06-worked-example-"));
    std::thread::sleep(Duration::from_secs(5));
    let drawn = lesson.canvas_pixels();
    let empty = open(&browser, &format!("{base}lessons/empty.html"));
    empty.wait("!!window.quatlesson", Duration::from_secs(120));
    std::thread::sleep(Duration::from_secs(5));
    let nothing = empty.canvas_pixels();
    let by = difference(&drawn, &nothing);
    assert!(by > 2.0, "the lesson's page looks like the empty viewer (mean difference {by:.2})");
    let origin = format!("http://127.0.0.1:{}/", host.port);
    let elsewhere: Vec<String> = lesson.sent().into_iter().filter(|url| !url.starts_with(&origin)).collect();
    assert!(elsewhere.is_empty(), "requests that left the site: {elsewhere:#?}");
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn serve_watch_shows_an_edit_within_two_seconds_and_keeps_the_last_good_recording() {
    let lesson = "lesson \"Watched\"\nframe body\nstep \"Turn\"\nsay \"First version.\"\nrotate body global x 90deg\n";
    let dir = folder_with(&[("watched.lesson", lesson)]);
    let served = Served::start(dir.path(), &["watched.lesson", "--watch"]);
    let browser = browser();
    let page = open(&browser, &served.url("lessons/watched.html"));
    let first = page.recording();
    // An edit: the page shows the new recording, and the new text.
    std::fs::write(dir.path().join("watched.lesson"), lesson.replace("First version.", "Second version.")).unwrap();
    let edited = Instant::now();
    page.wait(&format!("window.quatlesson.handle.get_active_recording_id() !== {first:?}"), Duration::from_secs(5));
    let took = edited.elapsed();
    assert!(took < Duration::from_secs(2), "the edit took {took:?} to show");
    page.wait("document.getElementById('text').textContent.includes('Second version.')", Duration::from_secs(2));
    let second = page.recording();
    // A new title is the page's heading and its tab's too (issue 23's B8).
    std::fs::write(
        dir.path().join("watched.lesson"),
        lesson.replace("First version.", "Second version.").replace("\"Watched\"", "\"Renamed\""),
    )
    .unwrap();
    page.wait("document.querySelector('h1').textContent.includes('Renamed')", Duration::from_secs(5));
    page.wait("document.title.includes('Renamed')", Duration::from_secs(1));
    let second = {
        page.wait(
            &format!("window.quatlesson.handle.get_active_recording_id() !== {second:?}"),
            Duration::from_secs(5),
        );
        page.recording()
    };
    // A lesson that no longer checks: its errors on the page, the last good recording kept.
    std::fs::write(dir.path().join("watched.lesson"), lesson.replace("global x", "globl x")).unwrap();
    page.wait("!document.getElementById('watch-errors').hidden", Duration::from_secs(5));
    let errors = page.eval("document.getElementById('watch-errors').textContent");
    assert!(errors.as_str().unwrap().contains("did you mean `global`?"), "{errors}");
    // Where the teacher sees it, above the fold however the page is laid out.
    let top = page.eval("document.getElementById('watch-errors').getBoundingClientRect().top");
    let bottom = page.eval("document.getElementById('watch-errors').getBoundingClientRect().bottom");
    let height = page.eval("window.innerHeight");
    assert!(
        top.as_f64().unwrap() >= 0.0 && bottom.as_f64().unwrap() <= height.as_f64().unwrap(),
        "{top} {bottom} {height}"
    );
    assert_eq!(page.recording(), second);
}

#[test]
#[ignore = "needs Chromium (apt-get install chromium); .ci/run installs it"]
fn play_web_delivers_step_1_then_step_2_and_a_late_browser_sees_the_current_step() {
    let mut play = PlayWeb::start("lessons/05-state-local-to-global.lesson", &["--seconds-per-rotation", "0.2"]);
    let port = play.port;
    let browser = browser();
    let page = open(&browser, &format!("http://127.0.0.1:{port}/"));
    let recording = page.recording();
    // The newest step the browser has received: the end of its `step` timeline.
    let received = |recording: &str, step: u64| {
        format!("(window.quatlesson.handle.get_timeline_time_range({recording:?}, 'step') || {{}}).max === {step}")
    };
    page.wait(&received(&recording, 0), Duration::from_secs(30));
    // Enter goes on to step 1; "2" Enter to step 2, whether or not step 1 still animates (an
    // Enter during an animation would finish it instead).
    for (next, keystrokes) in [(1, &b"\r"[..]), (2, &b"2\r"[..])] {
        play.press(keystrokes);
        page.wait(&received(&recording, next), Duration::from_secs(30));
    }
    // A browser that joins now sees step 2.
    let late = open(&browser, &format!("http://127.0.0.1:{port}/"));
    let late_recording = late.recording();
    late.wait(&received(&late_recording, 2), Duration::from_secs(30));
    let elsewhere: Vec<String> = page.sent().into_iter().filter(|url| !url.starts_with("http://127.0.0.1:")).collect();
    assert!(elsewhere.is_empty(), "requests that left the machine: {elsewhere:#?}");
    play.quit();
}
