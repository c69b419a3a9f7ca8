//! Serving a site to a class: its files and nothing else, over HTTP, on the web stack the Rerun
//! SDK already builds (tokio, hyper, tower-http, axum), so that no client can stall another.
//!
//! - **Only the site.** A request names a file of the site by its exact path, or gets 404:
//!   the path is checked against the site's own list before anything reads the disk, so nothing
//!   outside the site can be reached, however the path is written (`/../`, `%2e%2e`, `%2f`,
//!   `\`). The files are served from a private folder the server writes them to.
//! - **No client stalls another.** Each connection is a task of its own. A client that sends
//!   its headers too slowly is dropped after [`HEADER_TIMEOUT`], one that stops reading after
//!   [`WRITE_TIMEOUT`] without taking a byte; at most [`MAX_CONNECTIONS`] connections are open
//!   at once, and at most [`MAX_CONNECTIONS_PER_CLIENT`] from one address.
//! - **Fast for a class.** tower-http's `ServeDir` answers: with the precompressed file a
//!   browser accepts (zstd, gzip), a `Content-Length`, `Range` and `If-Modified-Since`. Every
//!   file also has an `ETag`, answered with 304. The viewer's files are in a folder named by
//!   their hash and cached for good; pages and recordings are checked again each time.
//! - **Its own origin only.** Every answer carries the Content-Security-Policy that keeps the
//!   browser to this origin. A server that listens on loopback answers only requests addressed
//!   to a loopback name (`127.0.0.1`, `localhost`, `[::1]`), so a web page elsewhere cannot
//!   reach it by rebinding a name of its own to 127.0.0.1.
//! - **A live stream that only reads.** `play --web` keeps the SDK's gRPC server on 127.0.0.1,
//!   and this server forwards to it the one call a viewer makes to read the stream,
//!   `ReadMessages`: a student's browser can follow the session but never write to it.

use std::collections::HashMap;
use std::net::{IpAddr, SocketAddr};
use std::path::Path;
use std::sync::{Arc, Mutex, RwLock};
use std::time::Duration;

use axum::body::Body;
use axum::extract::Request;
use axum::http::{HeaderMap, HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse as _, Response};
use tower::ServiceExt as _;

use crate::output::site::{CONTENT_SECURITY_POLICY, Site, SiteFile, VIEWER_DIR, content_type};

/// How long a client may take to send a request's headers, from when it connects or its last
/// answer was sent.
pub const HEADER_TIMEOUT: Duration = Duration::from_secs(10);

/// How long a write to a client may wait for the client to take a byte. A browser on slow
/// Wi-Fi takes some every second; a client that never reads is dropped.
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(20);

/// The most connections open at once; more wait until one closes.
pub const MAX_CONNECTIONS: usize = 1024;

/// The most connections one address may hold open; more are closed at once. A browser opens
/// six; a quarter of the server is far more than any class needs.
pub const MAX_CONNECTIONS_PER_CLIENT: usize = MAX_CONNECTIONS / 4;

/// The one call a web viewer makes to follow a live stream.
pub const LIVE_READ_PATH: &str = "/rerun.sdk_comms.v1alpha1.MessageProxyService/ReadMessages";

/// What a watched lesson's page asks the server for: its version, and the errors of its last
/// edit, if it no longer checks.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Watched {
    /// Counts the recordings made, from 1.
    pub version: u64,
    /// The errors of the lesson as it is now, rendered; `None` if it checks.
    pub errors: Option<String>,
    /// Whether its file was deleted: its page says so.
    pub removed: bool,
}

/// Why a server could not start, or a file could not be published.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    /// The address cannot be listened at: taken, say.
    #[error("cannot listen at {address}: {reason}")]
    Listen {
        /// The address.
        address: SocketAddr,
        /// Why not.
        reason: String,
    },
    /// The private folder of the files served cannot be written.
    #[error("cannot write the files to serve: {0}")]
    Files(#[from] std::io::Error),
}

/// A site being served, which `--watch` may change while it is.
#[derive(Debug)]
pub struct Served {
    /// The files.
    site: Site,
    /// Each file's entity tag, by path.
    etags: HashMap<String, String>,
    /// The private folder the files are served from.
    root: tempfile::TempDir,
    /// Each watched lesson's state, by its file stem.
    pub watched: HashMap<String, Watched>,
    /// The loopback gRPC server of a live session, whose reads are forwarded.
    live: Option<SocketAddr>,
    /// The lessons served, by stem: a student's answer is drawn into its lesson's recording.
    pub lessons: HashMap<String, crate::output::site::CourseLesson>,
    /// The live session of `play --web`: its page follows the step being presented.
    pub session: Option<Arc<LiveSession>>,
}

/// A live session, as its page needs it: which step the presenter shows, and enough to draw a
/// student's answer into the session's recording at this moment.
#[derive(Debug)]
pub struct LiveSession {
    /// The lesson presented.
    pub lesson: crate::model::Lesson,
    /// The session's recording id.
    pub recording_id: String,
    /// When the session began: its `time` timeline counts from here.
    pub started: std::time::Instant,
    /// The step being presented.
    pub step: std::sync::atomic::AtomicUsize,
}

/// How the folders served from are named, before the serving process's id.
const SERVED_PREFIX: &str = "quatlesson-serve-";

/// Removes the folders beside `ours` that servers stopped outright (a `kill -9`, a crash) left
/// behind, each about 80 MB: those named for a process that no longer runs, owned by whoever
/// owns `ours`. A server stopped by Ctrl-C or `kill` removes its own. Only where `/proc` says
/// which processes run.
fn remove_left_over(ours: &std::path::Path) {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::MetadataExt as _;
        let (Some(folder), Ok(me)) = (ours.parent(), ours.symlink_metadata()) else { return };
        let Ok(entries) = std::fs::read_dir(folder) else { return };
        for entry in entries.flatten() {
            let name = entry.file_name();
            let Some(rest) = name.to_str().and_then(|name| name.strip_prefix(SERVED_PREFIX)) else { continue };
            let Some(pid) = rest.split('-').next().and_then(|pid| pid.parse::<u32>().ok()) else { continue };
            let path = entry.path();
            // A link is not followed, and another user's folder is not ours to remove.
            let left = path.symlink_metadata().is_ok_and(|it| it.is_dir() && it.uid() == me.uid());
            if left && path != ours && !std::path::Path::new("/proc").join(pid.to_string()).exists() {
                let _ = std::fs::remove_dir_all(&path);
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = ours;
}

impl Served {
    /// The files of `site`, written to a private folder to be served from; `live` is the
    /// loopback address of a live session's gRPC server.
    ///
    /// # Errors
    ///
    /// If the folder cannot be made or written.
    pub fn new(site: Site, live: Option<SocketAddr>) -> std::io::Result<Self> {
        let mut builder = tempfile::Builder::new();
        // Named for this process, so that a later server can tell it is left over.
        let prefix = format!("{SERVED_PREFIX}{}-", std::process::id());
        builder.prefix(&prefix);
        #[cfg(unix)]
        {
            // The teacher's alone: the folder of lessons not yet shown.
            use std::os::unix::fs::PermissionsExt as _;
            builder.permissions(std::fs::Permissions::from_mode(0o700));
        }
        let root = builder.tempdir()?;
        remove_left_over(root.path());
        site.write_to(root.path()).map_err(std::io::Error::other)?;
        let etags = site.files.iter().map(|file| (file.path.clone(), etag(&file.bytes))).collect();
        Ok(Self { site, etags, root, watched: HashMap::new(), live, lessons: HashMap::new(), session: None })
    }

    /// The site served.
    #[must_use]
    pub fn site(&self) -> &Site {
        &self.site
    }

    /// Puts `new` in place of the files of the same paths, or adds them; each is written whole
    /// before it is served.
    ///
    /// # Errors
    ///
    /// If a file cannot be written.
    pub fn replace(&mut self, new: Vec<SiteFile>) -> std::io::Result<()> {
        let changed = Site { files: new };
        // A file written again without a compressed copy must not be served its old one.
        let stale: Vec<String> = changed
            .files
            .iter()
            .flat_map(|file| [format!("{}.gz", file.path), format!("{}.zst", file.path)])
            .filter(|copy| changed.get(copy).is_none() && self.etags.contains_key(copy))
            .collect();
        self.remove(&stale);
        changed.write_to(self.root.path()).map_err(std::io::Error::other)?;
        for file in &changed.files {
            self.etags.insert(file.path.clone(), etag(&file.bytes));
        }
        self.site.replace(changed.files);
        Ok(())
    }

    /// Stops serving the files at `paths`.
    pub fn remove(&mut self, paths: &[String]) {
        self.site.files.retain(|file| !paths.contains(&file.path));
        for path in paths {
            self.etags.remove(path);
            let _ = std::fs::remove_file(self.root.path().join(path));
        }
    }
}

/// A file's entity tag: a hash of its bytes, so that an unchanged file keeps its tag when it is
/// written again.
fn etag(bytes: &[u8]) -> String {
    use std::hash::{Hash as _, Hasher as _};
    let mut hasher = std::hash::DefaultHasher::new();
    bytes.hash(&mut hasher);
    // Weak: one tag stands for the file in every encoding it is sent in.
    format!("W/\"{:016x}-{:x}\"", hasher.finish(), bytes.len())
}

/// A server running on threads of its own until it is dropped; dropping it stops accepting,
/// gives the answers under way a moment to finish, and closes every connection.
pub struct Server {
    address: SocketAddr,
    shutdown: Option<tokio::sync::watch::Sender<bool>>,
    runtime: Option<tokio::runtime::Runtime>,
}

/// What every request's answer is made from.
#[derive(Clone)]
struct Shared {
    served: Arc<RwLock<Served>>,
    /// Whether only loopback names may be asked for.
    loopback: bool,
    client: hyper_util::client::legacy::Client<hyper_util::client::legacy::connect::HttpConnector, Body>,
}

impl Server {
    /// Starts serving `served` at `bind`:`port` (0 for any free port).
    ///
    /// # Errors
    ///
    /// If the address cannot be listened at, before anything is served.
    pub fn start(served: Arc<RwLock<Served>>, bind: IpAddr, port: u16) -> Result<Self, ServeError> {
        let requested = SocketAddr::new(bind, port);
        let listen_error =
            |reason: std::io::Error| ServeError::Listen { address: requested, reason: reason.to_string() };
        let listener = std::net::TcpListener::bind(requested).map_err(listen_error)?;
        listener.set_nonblocking(true).map_err(listen_error)?;
        let address = listener.local_addr().map_err(listen_error)?;
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .thread_name("quatlesson-serve")
            .enable_all()
            .build()
            .map_err(listen_error)?;
        let listener = {
            let _entered = runtime.enter();
            tokio::net::TcpListener::from_std(listener).map_err(listen_error)?
        };
        let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new()).build_http();
        let shared = Shared { served, loopback: bind.is_loopback(), client };
        let (shutdown, stopping) = tokio::sync::watch::channel(false);
        runtime.spawn(accept(listener, shared, stopping));
        Ok(Self { address, shutdown: Some(shutdown), runtime: Some(runtime) })
    }

    /// The port it listens at.
    #[must_use]
    pub fn port(&self) -> u16 {
        self.address.port()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(true);
        }
        if let Some(runtime) = self.runtime.take() {
            // The answers under way get a moment; a long download is cut.
            runtime.shutdown_timeout(Duration::from_millis(500));
        }
    }
}

/// Accepts connections until told to stop, each served by a task of its own within the bounds.
async fn accept(listener: tokio::net::TcpListener, shared: Shared, mut stopping: tokio::sync::watch::Receiver<bool>) {
    let permits = Arc::new(tokio::sync::Semaphore::new(MAX_CONNECTIONS));
    let per_client: Arc<Mutex<HashMap<IpAddr, usize>>> = Arc::default();
    let graceful = hyper_util::server::graceful::GracefulShutdown::new();
    loop {
        let permit = tokio::select! {
            permit = Arc::clone(&permits).acquire_owned() => permit,
            _ = stopping.changed() => break,
        };
        let Ok(permit) = permit else { break };
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(accepted) => accepted,
                // Out of file descriptors, say: a moment, then on.
                Err(_) => {
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = stopping.changed() => break,
        };
        let Some(slot) = ClientSlot::take(&per_client, peer.ip()) else { continue };
        let _ = stream.set_nodelay(true);
        let mut timed = tokio_io_timeout::TimeoutStream::new(stream);
        timed.set_write_timeout(Some(WRITE_TIMEOUT));
        let io = hyper_util::rt::TokioIo::new(Box::pin(timed));
        let shared = shared.clone();
        let service = hyper::service::service_fn(move |request: hyper::Request<hyper::body::Incoming>| {
            let shared = shared.clone();
            async move { Ok::<_, std::convert::Infallible>(answer(shared, request.map(Body::new)).await) }
        });
        let connection = hyper::server::conn::http1::Builder::new()
            .timer(hyper_util::rt::TokioTimer::new())
            .header_read_timeout(HEADER_TIMEOUT)
            .serve_connection(io, service);
        let connection = graceful.watch(connection);
        tokio::spawn(async move {
            let _ = connection.await;
            drop((permit, slot));
        });
    }
    drop(listener);
    let _ = tokio::time::timeout(Duration::from_millis(400), graceful.shutdown()).await;
}

/// One of the connections an address may hold, given back when dropped.
struct ClientSlot {
    counts: Arc<Mutex<HashMap<IpAddr, usize>>>,
    ip: IpAddr,
}

impl ClientSlot {
    fn take(counts: &Arc<Mutex<HashMap<IpAddr, usize>>>, ip: IpAddr) -> Option<Self> {
        let mut map = counts.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let count = map.entry(ip).or_default();
        if *count >= MAX_CONNECTIONS_PER_CLIENT {
            return None;
        }
        *count += 1;
        Some(Self { counts: Arc::clone(counts), ip })
    }
}

impl Drop for ClientSlot {
    fn drop(&mut self) {
        let mut map = self.counts.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(count) = map.get_mut(&self.ip) {
            *count -= 1;
            if *count == 0 {
                map.remove(&self.ip);
            }
        }
    }
}

/// A short plain-text answer.
fn plain(status: StatusCode, text: &'static str) -> Response {
    let mut response = (status, text).into_response();
    response.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("text/plain; charset=utf-8"));
    response
}

/// The answer to one request.
async fn answer(shared: Shared, request: Request) -> Response {
    if shared.loopback && !is_loopback_host(request.headers()) {
        return plain(StatusCode::MISDIRECTED_REQUEST, "this server answers only at a loopback address\n");
    }
    let mut response = if request.uri().path() == LIVE_READ_PATH && request.method() == Method::POST {
        forward_live_read(&shared, request).await
    } else if matches!(*request.method(), Method::GET | Method::HEAD) {
        file(&shared, request).await
    } else {
        let mut response = plain(StatusCode::METHOD_NOT_ALLOWED, "only GET and HEAD\n");
        response.headers_mut().insert(header::ALLOW, HeaderValue::from_static("GET, HEAD"));
        response
    };
    let headers = response.headers_mut();
    headers.insert(header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(CONTENT_SECURITY_POLICY));
    headers.insert(header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    headers.insert(header::REFERRER_POLICY, HeaderValue::from_static("no-referrer"));
    response
}

/// Whether a request's `Host` names this machine's loopback: `127.x.x.x`, `[::1]` or
/// `localhost`, with any port.
fn is_loopback_host(headers: &HeaderMap) -> bool {
    let mut hosts = headers.get_all(header::HOST).iter();
    let (Some(host), None) = (hosts.next(), hosts.next()) else { return false };
    let Ok(host) = host.to_str() else { return false };
    let (name, port) = match host.strip_prefix('[') {
        Some(rest) => {
            let Some((inside, after)) = rest.split_once(']') else { return false };
            let port = if after.is_empty() { Some("") } else { after.strip_prefix(':') };
            (inside, port)
        }
        None => host.rsplit_once(':').map_or((host, Some("")), |(name, port)| (name, Some(port))),
    };
    // Nothing after the name but a port: `127.0.0.1:8000@evil.example` names no loopback.
    let port_ok =
        port.is_some_and(|p| p.is_empty() || (p.bytes().all(|b| b.is_ascii_digit()) && p.parse::<u16>().is_ok()));
    if !port_ok {
        return false;
    }
    let name = name.trim_end_matches('.').to_ascii_lowercase();
    name == "localhost" || name.ends_with(".localhost") || name.parse::<IpAddr>().is_ok_and(|ip| ip.is_loopback())
}

/// A file of the site, a watched lesson's state, or 404.
async fn file(shared: &Shared, request: Request) -> Response {
    let target = request.uri().path_and_query().map_or("/", |p| p.as_str()).to_owned();
    let Some(path) = site_path(&target) else {
        return plain(StatusCode::NOT_FOUND, "not found\n");
    };
    let (root, tag) = {
        let served = shared.served.read().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(stem) = path.strip_prefix("__watch/").and_then(|p| p.strip_suffix(".json")) {
            return watch_state(served.watched.get(stem));
        }
        if let Some(rest) = path.strip_prefix("__answer/") {
            return drawn_answer(&served, rest, &target);
        }
        if path == "__live/step.json"
            && let Some(session) = &served.session
        {
            let step = session.step.load(std::sync::atomic::Ordering::Relaxed);
            let mut response = serde_json::json!({ "step": step }).to_string().into_response();
            response.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
            response.headers_mut().insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
            return response;
        }
        match served.etags.get(&path) {
            Some(tag) => (served.root.path().to_owned(), tag.clone()),
            None => return plain(StatusCode::NOT_FOUND, "not found\n"),
        }
    };
    let immutable = path.starts_with(VIEWER_DIR);
    let matches_tag = request
        .headers()
        .get(header::IF_NONE_MATCH)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|wanted| wanted.split(',').any(|t| weakly_equal(t.trim(), &tag) || t.trim() == "*"));
    let header_text = |request: &Request, name: header::HeaderName| {
        request.headers().get(name).and_then(|v| v.to_str().ok()).map(str::to_owned)
    };
    // If-Match that names another version: 412, not this one.
    if let Some(wanted) = header_text(&request, header::IF_MATCH)
        && !wanted.split(',').any(|t| t.trim() == "*" || weakly_equal(t.trim(), &tag))
    {
        return plain(StatusCode::PRECONDITION_FAILED, "the file has changed\n");
    }
    let mut request = request;
    if request.headers().contains_key(header::RANGE) {
        // A range is of the file as it is, never of a compressed copy (without the header, any
        // coding would do); and only of this version of it: a resumed download of an older one
        // starts again. A weak tag never matches here (RFC 9110, 13.1.5).
        request.headers_mut().insert(header::ACCEPT_ENCODING, HeaderValue::from_static("identity"));
        if let Some(condition) = header_text(&request, header::IF_RANGE)
            && (condition.starts_with('"') || condition.starts_with("W/"))
            && condition.trim() != tag.trim_start_matches("W/")
        {
            request.headers_mut().remove(header::RANGE);
        }
    }
    let mut response =
        if matches_tag { StatusCode::NOT_MODIFIED.into_response() } else { serve_from(&root, &path, request).await };
    let carries_file = matches!(response.status(), StatusCode::OK | StatusCode::PARTIAL_CONTENT);
    let headers = response.headers_mut();
    if carries_file {
        headers.insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type(&path)));
    }
    if let Ok(value) = HeaderValue::from_str(&tag) {
        headers.insert(header::ETAG, value);
    }
    // The viewer's folder is named by its files' hash: new files, a new name.
    let cache = if immutable { "public, max-age=31536000, immutable" } else { "no-cache" };
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static(cache));
    headers.insert(header::VARY, HeaderValue::from_static("accept-encoding"));
    response
}

/// Whether two entity tags are the same, weakly (RFC 9110, 8.8.3.2).
fn weakly_equal(a: &str, b: &str) -> bool {
    a.trim_start_matches("W/") == b.trim_start_matches("W/")
}

/// `path` of the folder `root`, by tower-http's `ServeDir`: precompressed, ranges, conditions.
async fn serve_from(root: &Path, path: &str, mut request: Request) -> Response {
    // The path checked, percent-encoded again, is all ServeDir is given.
    let encoded: String = path
        .split('/')
        .map(|segment| percent_encoding::utf8_percent_encode(segment, percent_encoding::NON_ALPHANUMERIC).to_string())
        .collect::<Vec<_>>()
        .join("/");
    let Ok(uri) = format!("/{encoded}").parse() else { return plain(StatusCode::NOT_FOUND, "not found\n") };
    *request.uri_mut() = uri;
    let service = tower_http::services::ServeDir::new(root)
        .precompressed_zstd()
        .precompressed_gzip()
        .append_index_html_on_directories(false);
    match service.oneshot(request).await {
        Ok(response) => response.map(Body::new),
        Err(never) => match never {},
    }
}

/// The longest answer drawn: a student's answer is a few numbers.
const MAX_ANSWER_BYTES: usize = 1024;

/// A student's answer to question `STEP-INDEX` of lesson `STEM` (`rest` is `STEM/question-STEP-INDEX.rrd`,
/// the answer the query's `answer`), as a small recording of that lesson's to add to the open
/// one: read as `quiz` reads it, and drawn as a vector or a frame's axes. 204 for an answer with
/// nothing to draw, 400 for one that cannot be read.
fn drawn_answer(served: &Served, rest: &str, target: &str) -> Response {
    let not_found = || plain(StatusCode::NOT_FOUND, "not found\n");
    let Some((stem, question)) = rest.rsplit_once('/') else { return not_found() };
    let Some((step, index)) =
        question.strip_prefix("question-").and_then(|q| q.strip_suffix(".rrd")).and_then(|q| q.split_once('-'))
    else {
        return not_found();
    };
    let (Ok(step), Ok(index)) = (step.parse::<usize>(), index.parse::<usize>()) else { return not_found() };
    // The lesson, its recording's id, and when the answer is drawn; the question must be one of
    // the lesson's before anything is made of it.
    let asks = |lesson: &crate::model::Lesson| lesson.steps.get(step).is_some_and(|s| index < s.questions.len());
    let (lesson, id, at, until) = match (&served.session, served.lessons.get(stem)) {
        (Some(session), _) if stem == "live" && asks(&session.lesson) => {
            let now = session.started.elapsed().as_secs_f64();
            let step_now = session.step.load(std::sync::atomic::Ordering::Relaxed);
            let at = crate::output::recording::live_point(step_now, now);
            (&session.lesson, session.recording_id.clone(), at, None)
        }
        (_, Some(lesson)) if asks(&lesson.lesson) => {
            let id = crate::output::recording::recording_id(&lesson.lesson, lesson.source.text());
            let (at, until) = crate::output::recording::answer_span(&lesson.lesson, lesson.pace, step);
            (&lesson.lesson, id, at, until)
        }
        _ => return not_found(),
    };
    let query = target.split_once('?').map_or("", |(_, q)| q);
    let Some(answer) = query.split('&').find_map(|pair| pair.strip_prefix("answer=")) else {
        return plain(StatusCode::BAD_REQUEST, "no answer\n");
    };
    let answer = percent_encoding::percent_decode_str(&answer.replace('+', " ")).decode_utf8_lossy().into_owned();
    if answer.len() > MAX_ANSWER_BYTES {
        return plain(StatusCode::BAD_REQUEST, "an answer is a few numbers\n");
    }
    let Ok(value) = crate::evaluate_answer(&answer) else { return plain(StatusCode::BAD_REQUEST, "not an answer\n") };
    let origin = crate::output::recording::answer_origin(lesson, step, index);
    let eye = crate::output::camera::orthographic(lesson);
    match crate::output::recording::answer_rrd(&id, at, until, origin, &value, eye.as_ref()) {
        Ok(Some(bytes)) => {
            let mut response = bytes.into_response();
            let headers = response.headers_mut();
            headers.insert(header::CONTENT_TYPE, HeaderValue::from_static("application/octet-stream"));
            headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
            response
        }
        Ok(None) => StatusCode::NO_CONTENT.into_response(),
        Err(_) => plain(StatusCode::INTERNAL_SERVER_ERROR, "cannot draw the answer\n"),
    }
}

/// A watched lesson's state, as its page asks for it.
fn watch_state(watched: Option<&Watched>) -> Response {
    let Some(watched) = watched else { return plain(StatusCode::NOT_FOUND, "not found\n") };
    let json = serde_json::json!({
        "version": watched.version,
        "errors": watched.errors,
        "removed": watched.removed,
    });
    let mut response = json.to_string().into_response();
    let headers = response.headers_mut();
    headers.insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    response
}

/// A viewer's read of the live stream, forwarded to the session's gRPC server on loopback;
/// its answer streams back as it comes.
async fn forward_live_read(shared: &Shared, request: Request) -> Response {
    let Some(live) = shared.served.read().unwrap_or_else(std::sync::PoisonError::into_inner).live else {
        return plain(StatusCode::NOT_FOUND, "not found\n");
    };
    let (parts, body) = request.into_parts();
    let Ok(uri) = format!("http://{live}{LIVE_READ_PATH}").parse::<axum::http::Uri>() else {
        return plain(StatusCode::BAD_GATEWAY, "no live stream\n");
    };
    let mut forwarded = hyper::Request::builder().method(Method::POST).uri(uri);
    // Only what gRPC-web needs goes on: no cookie, no origin, no host of the browser's.
    for name in [header::CONTENT_TYPE, header::ACCEPT, header::HeaderName::from_static("x-grpc-web")] {
        if let Some(value) = parts.headers.get(&name) {
            forwarded = forwarded.header(name, value);
        }
    }
    for (name, value) in &parts.headers {
        if name.as_str().starts_with("grpc-") {
            forwarded = forwarded.header(name, value);
        }
    }
    let Ok(forwarded) = forwarded.body(body) else { return plain(StatusCode::BAD_REQUEST, "bad request\n") };
    match shared.client.request(forwarded).await {
        Ok(response) => {
            let (mut parts, body) = response.into_parts();
            // The gRPC server's own CORS answers are not this origin's.
            parts.headers.retain(|name, _| !name.as_str().starts_with("access-control-"));
            Response::from_parts(parts, Body::new(body))
        }
        Err(_) => plain(StatusCode::BAD_GATEWAY, "the live stream is not running\n"),
    }
}

/// The addresses a class can open a server at: the machine's own, when it listens on all of
/// them (`0.0.0.0`), or the one it listens at.
#[must_use]
pub fn addresses(bind: IpAddr, port: u16) -> Vec<String> {
    let url = |ip: IpAddr| match ip {
        IpAddr::V4(v4) => format!("http://{v4}:{port}/"),
        IpAddr::V6(v6) => format!("http://[{v6}]:{port}/"),
    };
    if !bind.is_unspecified() {
        return vec![url(bind)];
    }
    let mut found: Vec<String> = if_addrs::get_if_addrs()
        .unwrap_or_default()
        .into_iter()
        .filter(|interface| !interface.is_loopback() && interface.ip().is_ipv4() == bind.is_ipv4())
        .map(|interface| url(interface.ip()))
        .collect();
    found.sort();
    found.dedup();
    if found.is_empty() {
        found.push(url(if bind.is_ipv4() {
            IpAddr::from([127, 0, 0, 1])
        } else {
            IpAddr::from([0u16, 0, 0, 0, 0, 0, 0, 1])
        }));
    }
    found
}

/// The site's path a request names, or `None` if it names none: a path with an encoded slash
/// or backslash, a `.` or `..` segment, an empty segment or a byte that is not text.
#[must_use]
pub fn site_path(url: &str) -> Option<String> {
    let path = url.split(['?', '#']).next().unwrap_or("");
    let lower = path.to_ascii_lowercase();
    if !path.starts_with('/') || ["%2f", "%5c", "%00", "\\"].iter().any(|bad| lower.contains(bad)) {
        return None;
    }
    let decoded = percent_encoding::percent_decode_str(&path[1..]).decode_utf8().ok()?;
    let mut relative = decoded.into_owned();
    if relative.is_empty() || relative.ends_with('/') {
        relative.push_str("index.html");
    }
    let segments_ok = relative.split('/').all(|s| !s.is_empty() && s != "." && s != ".." && !s.contains('\\'));
    segments_ok.then_some(relative)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_paths_name_a_file() {
        assert_eq!(site_path("/").as_deref(), Some("index.html"));
        assert_eq!(site_path("/lessons/06-worked-example.html?x=1").as_deref(), Some("lessons/06-worked-example.html"));
        assert_eq!(site_path("/a%20b.html").as_deref(), Some("a b.html"));
        for bad in [
            "/../etc/passwd",
            "/lessons/../../x",
            "/%2e%2e/x",
            "/%2E%2E/%2E%2E/x",
            "/lessons%2f06.html",
            "/lessons%2F..%2Fx",
            "/..%5cx",
            "/a\\b",
            "//etc/passwd",
            "/./index.html",
            "/%00",
            "/%ff",
            "relative",
        ] {
            assert_eq!(site_path(bad), None, "{bad}");
        }
    }

    #[test]
    fn a_loopback_server_answers_only_loopback_names() {
        let host = |value: &str| {
            let mut headers = HeaderMap::new();
            headers.insert(header::HOST, HeaderValue::from_str(value).unwrap());
            is_loopback_host(&headers)
        };
        for good in
            ["127.0.0.1", "127.0.0.1:8000", "127.1.2.3:80", "localhost", "LOCALHOST:8000", "[::1]:8000", "a.localhost"]
        {
            assert!(host(good), "{good}");
        }
        for bad in [
            "evil.example",
            "evil.example:8000",
            "127.0.0.1.evil.example",
            "[::2]:80",
            "10.0.0.1",
            "localhost.evil",
            "",
        ] {
            assert!(!host(bad), "{bad}");
        }
        assert!(!is_loopback_host(&HeaderMap::new()), "no Host at all");
        let mut two = HeaderMap::new();
        two.append(header::HOST, HeaderValue::from_static("localhost"));
        two.append(header::HOST, HeaderValue::from_static("evil.example"));
        assert!(!is_loopback_host(&two), "two Hosts");
    }
}
