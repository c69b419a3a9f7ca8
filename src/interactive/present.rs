//! `quatlesson play`: a lesson presented one step at a time in the terminal, at the teacher's
//! pace, and optionally streamed live to a Rerun viewer as each step is reached.
//!
//! Keys: Enter, → or Space for the next step; ← or `b` for the one before; a number then Enter
//! to jump; `q`, Esc or Ctrl-C to quit. Keys act at once, even while a step's animation plays:
//! the first → finishes the animation, a second goes on. Without a terminal on standard input
//! (piped, in CI) it prints every step in order and exits.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use crossterm::event::{self, Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use crossterm::{cursor, execute, terminal};

use super::live::{Interrupt, Live, Shown};
use crate::model::Lesson;

/// How often a stop asked for by a signal is looked for, at most.
const POLL: Duration = Duration::from_millis(20);

/// The text of one step as the terminal shows it.
#[must_use]
pub fn step_text(lesson: &Lesson, index: usize, width: usize, color: bool) -> String {
    super::terminal::render(&crate::output::narration::markdown(lesson, index), width, color)
}

/// Prints every step in order, streaming each to `live` as it goes. Stops early if `stop` is
/// set.
///
/// # Errors
///
/// If writing fails or the live session's SDK refuses the data.
pub fn print_all(
    lesson: &Lesson,
    live: &mut Live<'_>,
    out: &mut dyn Write,
    color: bool,
    stop: &AtomicBool,
) -> anyhow::Result<()> {
    let width = terminal::size().map_or(80, |(columns, _)| usize::from(columns).min(100));
    let mut wait = |left: Duration| {
        std::thread::sleep(left.min(POLL));
        stop.load(Ordering::Relaxed).then_some(Interrupt::Leave)
    };
    for index in 0..lesson.steps.len() {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        if index > 0 {
            writeln!(out, "{}", "─".repeat(width.min(60)))?;
        }
        write!(out, "{}", step_text(lesson, index, width, color))?;
        out.flush()?;
        if live.show_step(index, &mut wait)? == Shown::Interrupted {
            break;
        }
    }
    Ok(())
}

/// Puts the terminal back as it was, however the presentation ends.
struct RawMode;

impl RawMode {
    fn enter() -> std::io::Result<Self> {
        terminal::enable_raw_mode()?;
        let guard = Self;
        execute!(std::io::stdout(), terminal::EnterAlternateScreen, cursor::Hide)?;
        Ok(guard)
    }
}

impl Drop for RawMode {
    fn drop(&mut self) {
        let _ = execute!(std::io::stdout(), cursor::Show, terminal::LeaveAlternateScreen);
        let _ = terminal::disable_raw_mode();
    }
}

/// What a key asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Command {
    Next,
    Back,
    Jump(usize),
    Quit,
    /// Ctrl-C, which raw mode delivers as a key: quit, as the signal would.
    Interrupt,
    Digit(u8),
    Erase,
    Nothing,
}

fn command(key: KeyEvent, typed: &str) -> Command {
    if key.kind == KeyEventKind::Release {
        return Command::Nothing;
    }
    match key.code {
        KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => Command::Interrupt,
        KeyCode::Char('q') | KeyCode::Esc => Command::Quit,
        KeyCode::Enter if !typed.is_empty() => typed.parse().map_or(Command::Nothing, Command::Jump),
        KeyCode::Enter | KeyCode::Right | KeyCode::Char(' ' | 'n') | KeyCode::PageDown => Command::Next,
        KeyCode::Left | KeyCode::Char('b' | 'p') | KeyCode::PageUp => Command::Back,
        KeyCode::Char(d @ '0'..='9') => Command::Digit(d as u8 - b'0'),
        KeyCode::Backspace => Command::Erase,
        _ => Command::Nothing,
    }
}

/// Where the presenter is, and what they have typed.
struct Presenter<'a> {
    lesson: &'a Lesson,
    index: usize,
    typed: String,
    color: bool,
    /// Whether the step shown is still animating.
    animating: bool,
}

/// What a key did.
enum Done {
    /// Stay on this step.
    Stay,
    /// Show another step.
    Move,
    /// End the presentation.
    Quit,
}

impl Presenter<'_> {
    /// Carries out a key. While the step animates, the first → finishes the animation.
    fn key(&mut self, key: KeyEvent, stop: &AtomicBool) -> Done {
        let last = self.lesson.last_step();
        match command(key, &self.typed) {
            Command::Interrupt => {
                stop.store(true, Ordering::Relaxed);
                Done::Quit
            }
            Command::Quit => Done::Quit,
            Command::Next if self.animating => {
                self.animating = false;
                Done::Stay
            }
            Command::Next if self.index < last => {
                self.index += 1;
                Done::Move
            }
            Command::Back if self.index > 0 => {
                self.index -= 1;
                Done::Move
            }
            Command::Jump(step) => {
                self.typed.clear();
                let step = step.min(last);
                if step == self.index {
                    return Done::Stay;
                }
                self.index = step;
                Done::Move
            }
            Command::Digit(d) if self.typed.len() < 6 => {
                self.typed.push(char::from(b'0' + d));
                Done::Stay
            }
            Command::Erase => {
                self.typed.pop();
                Done::Stay
            }
            _ => Done::Stay,
        }
    }

    fn draw(&self) -> std::io::Result<()> {
        let (columns, rows) = terminal::size().unwrap_or((80, 24));
        let width = usize::from(columns).min(100);
        let text = step_text(self.lesson, self.index, width, self.color);
        let mut out = std::io::stdout().lock();
        execute!(out, terminal::Clear(terminal::ClearType::All), cursor::MoveTo(0, 0))?;
        // In raw mode a line break does not return the cursor: write CR LF.
        let body_rows = usize::from(rows).saturating_sub(2);
        for line in text.lines().take(body_rows) {
            write!(out, "{line}\r\n")?;
        }
        let last = self.lesson.last_step();
        let jump = if self.typed.is_empty() { String::new() } else { format!("   go to step {}_", self.typed) };
        let next = if self.animating { "→ finish" } else { "Enter/→ next" };
        let footer = format!("step {} of {last} · {next} · ←/b back · number+Enter jump · q quit{jump}", self.index);
        execute!(out, cursor::MoveTo(0, rows.saturating_sub(1)))?;
        if self.color {
            let footer = format!("{footer:<width$}", width = usize::from(columns));
            write!(out, "{}", crossterm::style::Stylize::reverse(footer.as_str()))?;
        } else {
            write!(out, "{footer}")?;
        }
        out.flush()
    }
}

/// Presents the lesson interactively until the presenter quits. Ctrl-C, pressed or sent as a
/// signal, quits and sets `stop`.
///
/// # Errors
///
/// If the terminal cannot be driven, or the live session's SDK refuses the data.
pub fn interactive(lesson: &Lesson, live: &mut Live<'_>, stop: &AtomicBool, color: bool) -> anyhow::Result<()> {
    let _raw = RawMode::enter()?;
    let mut presenter = Presenter { lesson, index: 0, typed: String::new(), color, animating: true };
    loop {
        presenter.animating = true;
        presenter.draw()?;
        let index = presenter.index;
        // Keys are read while the animation plays, so each acts at once.
        let mut outcome: std::io::Result<Option<Done>> = Ok(None);
        let mut wait = |left: Duration| -> Option<Interrupt> {
            if stop.load(Ordering::Relaxed) {
                outcome = Ok(Some(Done::Quit));
                return Some(Interrupt::Leave);
            }
            match read_key(left.min(POLL)) {
                Ok(None) => None,
                Ok(Some(key)) => match presenter.key(key, stop) {
                    Done::Stay if presenter.animating => {
                        let _ = presenter.draw();
                        None
                    }
                    Done::Stay => Some(Interrupt::Finish),
                    done => {
                        outcome = Ok(Some(done));
                        Some(Interrupt::Leave)
                    }
                },
                Err(error) => {
                    outcome = Err(error);
                    Some(Interrupt::Leave)
                }
            }
        };
        let shown = live.show_step(index, &mut wait)?;
        let during = outcome?;
        presenter.animating = false;
        match (shown, during) {
            (_, Some(Done::Quit)) => return Ok(()),
            (Shown::Interrupted, _) => continue,
            _ => {}
        }
        // The step is shown whole: wait for the presenter.
        presenter.draw()?;
        loop {
            if stop.load(Ordering::Relaxed) {
                return Ok(());
            }
            let Some(key) = read_key(Duration::from_millis(200))? else { continue };
            match presenter.key(key, stop) {
                Done::Stay => presenter.draw()?,
                Done::Move => break,
                Done::Quit => return Ok(()),
            }
        }
    }
}

/// The next key pressed within `timeout`, if any.
fn read_key(timeout: Duration) -> std::io::Result<Option<KeyEvent>> {
    if !event::poll(timeout)? {
        return Ok(None);
    }
    Ok(match event::read()? {
        Event::Key(key) => Some(key),
        _ => None,
    })
}
