//! A lesson presented live: each step streams to a Rerun viewer when the presenter reaches it,
//! its animation paced in real time, so the class watches the body turn as the teacher speaks.
//!
//! A live session has its own `time` timeline, the seconds since it began. Showing a step sends
//! its animation frame by frame. The step after one shown whole carries on from it; any other
//! first clears what the scene holds and sends the state the lesson is in at that step's start:
//! so going back shows the earlier state again, and the viewer, following the newest data,
//! always shows the step being presented.
//!
//! The same session can be saved as it goes: each chunk is encoded into the file as it is
//! sent, so a session of any length takes no more memory than a short one, and the file gets
//! its footer and is renamed into place when the session finishes, however it finishes.

use std::path::Path;
use std::sync::{Arc, RwLock};
use std::time::{Duration, Instant};

use rerun::log::{Chunk, RowId};
use rerun::{Clear, RecordingStream, RecordingStreamBuilder, TimePoint, Timeline};

use rerun::external::re_grpc_server::{MemoryLimit, PlaybackBehavior, ServerOptions};

use crate::interactive::server::{LiveSession, ServeError, Served, Server, addresses};
use crate::model::Lesson;
use crate::output::recording::{
    self, APPLICATION_ID, Chunks, Layout, Opening, RecordError, RrdFile, STEP_TIMELINE, Stamp, TIME_TIMELINE, Writer,
};
use crate::output::site::Site;
use crate::output::style::SCENE_ROOTS;
use crate::output::timing::{Clock, Pace};

/// The address a viewer started with `rerun` listens at.
pub const DEFAULT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// Where a live session goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Viewer {
    /// A running viewer at this gRPC URL.
    Connect(String),
    /// A new viewer, started from the `rerun` on the `PATH`.
    Spawn,
    /// Every browser in the room: a page with the web viewer at `bind`:`port`, which follows
    /// this session's stream through the same server: the SDK's gRPC server listens on
    /// 127.0.0.1 only, and the page's server forwards to it the one call that reads.
    Web {
        /// The address to listen at.
        bind: std::net::IpAddr,
        /// The page's port.
        port: u16,
    },
}

/// How much of a live session its gRPC server keeps for browsers that join late, at most: the
/// oldest goes first, and a class of any length takes no more.
const LIVE_HISTORY_BYTES: u64 = 256 << 20;

/// Why a live session could not start.
#[derive(Debug, thiserror::Error)]
pub enum LiveError {
    /// `--spawn` without a viewer installed.
    #[error("cannot start a viewer: `rerun` is not on the PATH; install it with `pip install rerun-sdk==0.36.3`")]
    NoViewer,
    /// Nothing listens at the address.
    #[error("no Rerun viewer is listening at {url} ({reason}); start one with `rerun`, or pass --spawn")]
    NotListening {
        /// The address.
        url: String,
        /// What the connection said.
        reason: String,
    },
    /// The page of `play --web` cannot be served.
    #[error(transparent)]
    Serve(#[from] ServeError),
    /// The SDK refused.
    #[error(transparent)]
    Record(#[from] RecordError),
}

impl From<rerun::RecordingStreamError> for LiveError {
    fn from(error: rerun::RecordingStreamError) -> Self {
        Self::Record(error.into())
    }
}

/// What a presenter can ask for while a step's animation plays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interrupt {
    /// Show the rest of the animation at once.
    Finish,
    /// Stop showing this step: the presenter went to another step, or quit.
    Leave,
}

/// How showing a step ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shown {
    /// The step's whole animation was sent.
    Complete,
    /// The session was asked to stop part way.
    Interrupted,
}

/// A lesson being presented live, to a viewer, a file, or both.
pub struct Live<'a> {
    lesson: &'a Lesson,
    viewer: Option<RecordingStream>,
    /// The session saved as it goes, encoded chunk by chunk into its file.
    save: Option<Batched<RrdFile<'static>>>,
    clock: Clock,
    started: Instant,
    /// The page of `play --web`, and the addresses it can be opened at.
    web: Option<(Server, Vec<String>)>,
    /// What the page of `play --web` knows of the session: the step shown.
    session: Option<Arc<LiveSession>>,
    /// The step last shown whole, if it was: the next one then carries on from its end.
    complete: Option<usize>,
    /// The camera of the viewer's layout, which labels are placed for.
    camera: crate::output::camera::Camera,
}

/// Where a live session's chunks go: to the viewer and to the saved file.
struct Outputs<'s> {
    viewer: Option<&'s RecordingStream>,
    save: Option<&'s Batched<RrdFile<'static>>>,
}

/// The most rows of one entity gathered into one chunk of a saved session.
const ROWS_PER_SAVED_CHUNK: usize = 1024;

/// A saved session's chunks, gathered per entity before they are written. A live session sends
/// a chunk per moving entity per animation frame, for the viewer to show at once; written so,
/// each would cost the file its own schema and the file's index (its footer, which the official
/// tools require, held in memory until the end) a row. Gathered, a session's file and its index
/// grow with its steps and its motions' rows, not with every frame sent.
struct Batched<C> {
    file: C,
    /// Each entity's rows not yet written, by path.
    pending: std::cell::RefCell<std::collections::BTreeMap<String, Chunk>>,
}

impl<C: Chunks> Batched<C> {
    fn new(file: C) -> Self {
        Self { file, pending: std::cell::RefCell::default() }
    }

    /// Writes every gathered chunk, in the order of their paths.
    fn flush(&self) -> Result<(), RecordError> {
        let pending = std::mem::take(&mut *self.pending.borrow_mut());
        pending.into_values().try_for_each(|chunk| self.file.send(chunk))
    }
}

impl<C: Chunks> Chunks for Batched<C> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if chunk.is_static() {
            return self.file.send(chunk);
        }
        let mut pending = self.pending.borrow_mut();
        let path = chunk.entity_path().to_string();
        let Some(gathered) = pending.get_mut(&path) else {
            pending.insert(path, chunk);
            return Ok(());
        };
        let columns = |chunk: &Chunk| {
            chunk.components().component_descriptors().cloned().collect::<std::collections::BTreeSet<_>>()
        };
        let same_columns = gathered.concatenable(&chunk) && columns(gathered) == columns(&chunk);
        let joined = (same_columns && gathered.num_rows() + chunk.num_rows() <= ROWS_PER_SAVED_CHUNK)
            .then(|| Chunk::concat_and_sort(gathered, &chunk).ok())
            .flatten();
        match joined {
            Some(joined) => *gathered = joined,
            None => self.file.send(std::mem::replace(gathered, chunk))?,
        }
        Ok(())
    }
}

impl Chunks for Outputs<'_> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if let Some(save) = self.save {
            save.send(chunk.clone())?;
        }
        if let Some(viewer) = self.viewer {
            viewer.send_chunk(chunk);
        }
        Ok(())
    }
}

impl<'a> Live<'a> {
    /// Starts a session.
    ///
    /// # Errors
    ///
    /// [`LiveError`] if no viewer can be reached or started.
    pub fn start(
        lesson: &'a Lesson,
        recording_id: &str,
        viewer: Option<&Viewer>,
        save: Option<&Path>,
        pace: Pace,
    ) -> Result<Self, LiveError> {
        let id = format!("{recording_id}-live");
        let started = Instant::now();
        let mut web = None;
        let mut session = None;
        let builder = || RecordingStreamBuilder::new(APPLICATION_ID).recording_id(id.as_str());
        let viewer = match viewer {
            None => None,
            Some(Viewer::Connect(url)) => {
                check_listening(url)?;
                Some(builder().connect_grpc_opts(url.clone())?)
            }
            Some(Viewer::Spawn) => {
                if !on_path("rerun") {
                    return Err(LiveError::NoViewer);
                }
                Some(builder().spawn()?)
            }
            Some(Viewer::Web { bind, port }) => {
                // The page's address first: a port that is taken is an error before anything
                // is printed or streamed.
                let listen_error = |reason: std::io::Error| ServeError::Listen {
                    address: std::net::SocketAddr::new(*bind, *port),
                    reason: reason.to_string(),
                };
                let loopback = std::net::TcpListener::bind((std::net::Ipv4Addr::LOCALHOST, 0))
                    .and_then(|listener| listener.local_addr())
                    .map_err(listen_error)?;
                let site = Site::live(lesson);
                let mut served = Served::new(site, Some(loopback)).map_err(ServeError::Files)?;
                let live = Arc::new(LiveSession {
                    lesson: lesson.clone(),
                    recording_id: id.clone(),
                    started,
                    step: std::sync::atomic::AtomicUsize::new(0),
                });
                served.session = Some(Arc::clone(&live));
                session = Some(live);
                let server = Server::start(Arc::new(RwLock::new(served)), *bind, *port)?;
                let options = ServerOptions {
                    playback_behavior: PlaybackBehavior::OldestFirst,
                    memory_limit: MemoryLimit::from_bytes(LIVE_HISTORY_BYTES),
                    // No browser talks to it: its reads reach it through the page's server.
                    cors_allowed_origins: Vec::new(),
                };
                let stream = builder().serve_grpc_opts(loopback.ip().to_string(), loopback.port(), options)?;
                let url = format!("rerun+http://{loopback}/proxy");
                wait_listening(&url)?;
                web = Some((server, addresses(*bind, *port)));
                Some(stream)
            }
        };
        if let Some(viewer) = &viewer {
            recording::blueprint::send(viewer, lesson, &format!("{id}-layout"), Opening::Live, pace)?;
        }
        let save = save
            .map(|path| RrdFile::create(lesson, &id, Opening::Live, Layout::Viewer, pace, path, None).map(Batched::new))
            .transpose()?;
        let clock = pace.clock(lesson);
        let camera = Layout::Viewer.camera(lesson);
        let live = Self { lesson, viewer, save, clock, started, web, session, complete: None, camera };
        recording::send_scene(lesson, &live.outputs(), &live.camera)?;
        Ok(live)
    }

    /// The addresses students open for `play --web`.
    #[must_use]
    pub fn web_addresses(&self) -> &[String] {
        self.web.as_ref().map_or(&[], |(_, addresses)| addresses)
    }

    fn outputs(&self) -> Outputs<'_> {
        Outputs { viewer: self.viewer.as_ref(), save: self.save.as_ref() }
    }

    /// Shows step `index`: the state at its start, its narration, then its animation in real
    /// time. Between animation frames it calls `wait` with the time until the next one is due;
    /// `wait` may return early with what the presenter asked for: [`Interrupt::Finish`] sends
    /// the rest of the animation at once, [`Interrupt::Leave`] stops sending it.
    ///
    /// The step after one shown whole carries on from it, sending only what is new; any other
    /// (going back, jumping ahead, after a step left part way) first clears the scene and sends
    /// the whole state at its start. A class that goes through a lesson in order is sent each
    /// thing once, however long it goes on. With `play --web`, whose server forgets the oldest
    /// of a long session, every step is sent whole.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the SDK refuses the data.
    pub fn show_step(
        &mut self,
        index: usize,
        wait: &mut dyn FnMut(Duration) -> Option<Interrupt>,
    ) -> Result<Shown, RecordError> {
        // Browsers that join `play --web` late are sent the history the server still holds, the
        // oldest forgotten first: there every step is sent whole, so that the latest always is.
        let carries_on = self.web.is_none() && index > 0 && self.complete == Some(index - 1);
        if let Some(session) = &self.session {
            session.step.store(index, std::sync::atomic::Ordering::Relaxed);
        }
        self.complete = None;
        let shown = self.send_step(index, carries_on, wait);
        if let Some(save) = &self.save {
            save.flush()?;
        }
        let shown = shown?;
        if shown == Shown::Complete {
            self.complete = Some(index);
        }
        Ok(shown)
    }

    fn send_step(
        &self,
        index: usize,
        carries_on: bool,
        wait: &mut dyn FnMut(Duration) -> Option<Interrupt>,
    ) -> Result<Shown, RecordError> {
        let out = self.outputs();
        if out.viewer.is_none() && out.save.is_none() {
            return Ok(Shown::Complete);
        }
        let ticks = self.lesson.ticks_of_step(index);
        let now = self.started.elapsed().as_secs_f64();
        if !carries_on {
            let clear_point = TimePoint::default()
                .with(Timeline::new_sequence(STEP_TIMELINE), index as i64)
                .with(Timeline::new_duration(TIME_TIMELINE), recording::seconds_to_nanos(now));
            for root in SCENE_ROOTS {
                let clear = Chunk::builder(root).with_archetype(RowId::new(), clear_point.clone(), &Clear::recursive());
                out.send(clear.build()?)?;
            }
        }
        // A millisecond after the clear, so the new state is the newer.
        let base = self.clock.seconds(ticks.start) - now - 0.001;
        let clock = &self.clock;
        let stamp = |tick: u64| Stamp { step: index as i64, frame: tick as i64, seconds: clock.seconds(tick) - base };
        let first = ticks.start;
        let hold = !carries_on;
        Writer { lesson: self.lesson, out: &out, camera: &self.camera, stamp: &stamp, window: first..first + 1, hold }
            .send()?;
        for tick in first + 1..ticks.end {
            let due = Duration::from_secs_f64(stamp(tick).seconds.max(0.0));
            while let Some(left) = due.checked_sub(self.started.elapsed()) {
                match wait(left) {
                    None => {}
                    Some(Interrupt::Leave) => return Ok(Shown::Interrupted),
                    Some(Interrupt::Finish) => {
                        // The rest of the animation, now: a microsecond a frame.
                        let now = self.started.elapsed().as_secs_f64();
                        let at_once = |t: u64| Stamp {
                            step: index as i64,
                            frame: t as i64,
                            seconds: now + 1e-6 * (t - tick + 1) as f64,
                        };
                        let window = tick..ticks.end;
                        Writer {
                            lesson: self.lesson,
                            out: &out,
                            camera: &self.camera,
                            stamp: &at_once,
                            window,
                            hold: false,
                        }
                        .send()?;
                        return Ok(Shown::Complete);
                    }
                }
            }
            Writer {
                lesson: self.lesson,
                out: &out,
                camera: &self.camera,
                stamp: &stamp,
                window: tick..tick + 1,
                hold: false,
            }
            .send()?;
        }
        Ok(Shown::Complete)
    }

    /// Ends the session: flushes what the viewer has not received yet, and writes the saved
    /// recording, if any, complete with its footer.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the saved recording cannot be written.
    pub fn finish(mut self) -> Result<(), RecordError> {
        if let Some(viewer) = self.viewer.take() {
            // A viewer that went away must not hold the presenter up.
            viewer.flush_with_timeout(Duration::from_secs(2)).ok();
        }
        if let Some(save) = self.save.take() {
            // Finished however the session ended: a stop asked for by Ctrl-C is why we are here.
            save.flush()?;
            save.file.finish()?;
        }
        Ok(())
    }
}

/// Whether something answers at the URL's host and port, for a clear message when nothing does.
fn check_listening(url: &str) -> Result<(), LiveError> {
    let not_listening = |reason: String| LiveError::NotListening { url: url.to_owned(), reason };
    let authority = url.split_once("://").map_or(url, |(_, rest)| rest);
    let authority = authority.split('/').next().unwrap_or(authority);
    let addresses = std::net::ToSocketAddrs::to_socket_addrs(authority).map_err(|e| not_listening(e.to_string()))?;
    let mut last = String::from("no address");
    for address in addresses {
        match std::net::TcpStream::connect_timeout(&address, Duration::from_secs(2)) {
            Ok(_) => return Ok(()),
            Err(error) => last = error.to_string(),
        }
    }
    Err(not_listening(last))
}

/// Waits, a few seconds at most, for the gRPC server just started at `url` to listen.
fn wait_listening(url: &str) -> Result<(), LiveError> {
    let deadline = Instant::now() + Duration::from_secs(5);
    loop {
        match check_listening(url) {
            Ok(()) => return Ok(()),
            Err(error) if Instant::now() > deadline => return Err(error),
            Err(_) => std::thread::sleep(Duration::from_millis(10)),
        }
    }
}

/// Whether an executable of this name is on the `PATH`.
fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(program).is_file()))
}
