//! Serving a site to a class: its files and nothing else, over HTTP, by tiny_http.
//!
//! A request names a file of the site by its exact path, or gets 404: no path is ever joined
//! onto a folder of the disk, so nothing outside the site can be reached, however the path is
//! written (`/../`, `%2e%2e`, `%2f`, `\`). Every page goes with the Content-Security-Policy that
//! keeps the browser to this origin.

use std::borrow::Cow;
use std::collections::HashMap;
use std::io::Cursor;
use std::net::{IpAddr, SocketAddr};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};
use std::time::Duration;

use crate::output::site::{CONTENT_SECURITY_POLICY, Site, SiteFile};

/// How many requests are answered at once: enough for a class fetching the viewer together.
const WORKERS: usize = 4;

/// What a watched lesson's page asks the server for: its version, and the errors of its last
/// edit, if it no longer checks.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Watched {
    /// Counts the recordings made, from 1.
    pub version: u64,
    /// The errors of the lesson as it is now, rendered; `None` if it checks.
    pub errors: Option<String>,
}

/// A site being served, which `--watch` may change while it is.
#[derive(Debug, Default)]
pub struct Served {
    /// The files.
    pub site: Site,
    /// Each watched lesson's state, by its file stem.
    pub watched: HashMap<String, Watched>,
    /// Other origins a page may connect to (the gRPC server of a live session), as a port:
    /// allowed on whatever host the browser used to reach this one.
    pub connect_port: Option<u16>,
}

/// Why a server could not start.
#[derive(Debug, thiserror::Error)]
#[error("cannot listen at {address}: {reason}")]
pub struct ListenError {
    /// The address.
    pub address: SocketAddr,
    /// Why not.
    pub reason: String,
}

/// A server running on threads of its own until it is dropped.
pub struct Server {
    http: Arc<tiny_http::Server>,
    stop: Arc<AtomicBool>,
    workers: Vec<std::thread::JoinHandle<()>>,
}

impl Server {
    /// Starts serving `served` at `bind`:`port` (0 for any free port).
    ///
    /// # Errors
    ///
    /// If the address cannot be listened at.
    pub fn start(served: Arc<RwLock<Served>>, bind: IpAddr, port: u16) -> Result<Self, ListenError> {
        let address = SocketAddr::new(bind, port);
        let http = tiny_http::Server::http(address)
            .map(Arc::new)
            .map_err(|e| ListenError { address, reason: e.to_string() })?;
        let stop = Arc::new(AtomicBool::new(false));
        let workers = (0..WORKERS)
            .map(|_| {
                let (http, stop, served) = (Arc::clone(&http), Arc::clone(&stop), Arc::clone(&served));
                std::thread::spawn(move || {
                    while !stop.load(Ordering::Relaxed) {
                        match http.recv_timeout(Duration::from_millis(100)) {
                            Ok(Some(request)) => answer(request, &served),
                            Ok(None) => {}
                            Err(_) => std::thread::sleep(Duration::from_millis(10)),
                        }
                    }
                })
            })
            .collect();
        Ok(Self { http, stop, workers })
    }

    /// The port it listens at.
    #[must_use]
    pub fn port(&self) -> u16 {
        self.http.server_addr().to_ip().map_or(0, |a| a.port())
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        self.http.unblock();
        for worker in self.workers.drain(..) {
            let _ = worker.join();
        }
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

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("a valid header")
}

fn answer(request: tiny_http::Request, served: &RwLock<Served>) {
    let method = request.method().clone();
    if !matches!(method, tiny_http::Method::Get | tiny_http::Method::Head) {
        let _ = request.respond(tiny_http::Response::empty(405).with_header(header("Allow", "GET, HEAD")));
        return;
    }
    let host = request
        .headers()
        .iter()
        .find(|h| h.field.equiv("Host"))
        .map(|h| h.value.as_str().to_owned())
        .unwrap_or_default();
    let found = {
        let served = served.read().unwrap_or_else(std::sync::PoisonError::into_inner);
        site_path(request.url()).and_then(|path| find(&served, &path, &host))
    };
    let Some((file, policy)) = found else {
        let body = Cursor::new(Cow::Borrowed(&b"not found\n"[..]));
        let response =
            tiny_http::Response::new(404.into(), vec![header("Content-Type", "text/plain")], body, Some(10), None);
        let _ = request.respond(response);
        return;
    };
    let length = file.bytes.len();
    let mut headers = vec![
        header("Content-Type", file.content_type()),
        header("Content-Security-Policy", &policy),
        header("X-Content-Type-Options", "nosniff"),
        header("Referrer-Policy", "no-referrer"),
    ];
    // The pages and recordings change under `--watch`; the viewer's files do not.
    if !file.path.starts_with("viewer/") {
        headers.push(header("Cache-Control", "no-cache"));
    }
    // tiny_http sends no body for HEAD, but the length of the one GET would get.
    let body = Cursor::new(file.bytes);
    let response = tiny_http::Response::new(200.into(), headers, body, Some(length), None);
    let _ = request.respond(response);
}

/// The file at `path`, and the policy it goes with; the watch state of a lesson as JSON.
fn find(served: &Served, path: &str, host: &str) -> Option<(SiteFile, String)> {
    let mut policy = CONTENT_SECURITY_POLICY.to_owned();
    if let Some(port) = served.connect_port {
        // A live page connects to the gRPC server beside this one, on the host it came from.
        let hostname = host.rsplit_once(':').map_or(host, |(name, _)| name);
        if !hostname.is_empty() && hostname.chars().all(|c| c.is_ascii_alphanumeric() || ".-[]:".contains(c)) {
            policy = policy.replace("connect-src 'self'", &format!("connect-src 'self' http://{hostname}:{port}"));
        }
    }
    if let Some(stem) = path.strip_prefix("__watch/").and_then(|p| p.strip_suffix(".json")) {
        let watched = served.watched.get(stem)?;
        let json = serde_json::json!({ "version": watched.version, "errors": watched.errors });
        let file = SiteFile { path: path.to_owned(), bytes: Cow::Owned(json.to_string().into_bytes()) };
        return Some((file, policy));
    }
    served.site.get(path).map(|file| (file.clone(), policy))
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
}
