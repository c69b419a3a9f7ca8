//! `quatlesson play`: a lesson presented one step at a time in the terminal, at the teacher's
//! pace, and optionally streamed live to a Rerun viewer as each step is reached.
//!
//! Keys: Enter, → or Space for the next step; ← or `b` for the one before; a number then Enter
//! to jump; `q`, Esc or Ctrl-C to quit. Without a terminal on standard input (piped, in CI) it
//! prints every step in order and exits.

use std::io::Write;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crossterm::event::{self, Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use crossterm::{cursor, execute, terminal};

use super::live::{Live, Shown};
use crate::model::Lesson;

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
    for index in 0..lesson.steps.len() {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        if index > 0 {
            writeln!(out, "{}", "─".repeat(width.min(60)))?;
        }
        write!(out, "{}", step_text(lesson, index, width, color))?;
        out.flush()?;
        if live.show_step(index)? == Shown::Interrupted {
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
    Digit(u8),
    Erase,
    Nothing,
}

fn command(key: KeyEvent, typed: &str) -> Command {
    if key.kind == KeyEventKind::Release {
        return Command::Nothing;
    }
    match key.code {
        KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => Command::Quit,
        KeyCode::Char('q') | KeyCode::Esc => Command::Quit,
        KeyCode::Enter if !typed.is_empty() => typed.parse().map_or(Command::Nothing, Command::Jump),
        KeyCode::Enter | KeyCode::Right | KeyCode::Char(' ' | 'n') | KeyCode::PageDown => Command::Next,
        KeyCode::Left | KeyCode::Char('b' | 'p') | KeyCode::PageUp => Command::Back,
        KeyCode::Char(d @ '0'..='9') => Command::Digit(d as u8 - b'0'),
        KeyCode::Backspace => Command::Erase,
        _ => Command::Nothing,
    }
}

/// Presents the lesson interactively until the presenter quits.
///
/// # Errors
///
/// If the terminal cannot be driven, or the live session's SDK refuses the data.
pub fn interactive(lesson: &Lesson, live: &mut Live<'_>, stop: &Arc<AtomicBool>, color: bool) -> anyhow::Result<()> {
    let _raw = RawMode::enter()?;
    let last = lesson.last_step();
    let mut index = 0;
    let mut typed = String::new();
    let mut shown = None;
    loop {
        draw(lesson, index, &typed, color)?;
        if shown != Some(index) {
            shown = Some(index);
            if live.show_step(index).map_err(anyhow::Error::from)? == Shown::Interrupted {
                return Ok(());
            }
        }
        if stop.load(Ordering::Relaxed) {
            return Ok(());
        }
        // Poll, so that a stop asked for by a signal is seen.
        if !event::poll(std::time::Duration::from_millis(200))? {
            continue;
        }
        let Event::Key(key) = event::read()? else { continue };
        match command(key, &typed) {
            Command::Quit => return Ok(()),
            Command::Next => index = (index + 1).min(last),
            Command::Back => index = index.saturating_sub(1),
            Command::Jump(step) => {
                index = step.min(last);
                typed.clear();
            }
            Command::Digit(d) if typed.len() < 6 => typed.push(char::from(b'0' + d)),
            Command::Erase => {
                typed.pop();
            }
            Command::Digit(_) | Command::Nothing => {}
        }
    }
}

fn draw(lesson: &Lesson, index: usize, typed: &str, color: bool) -> std::io::Result<()> {
    let (columns, rows) = terminal::size().unwrap_or((80, 24));
    let width = usize::from(columns).min(100);
    let text = step_text(lesson, index, width, color);
    let mut out = std::io::stdout().lock();
    execute!(out, terminal::Clear(terminal::ClearType::All), cursor::MoveTo(0, 0))?;
    // In raw mode a line break does not return the cursor: write CR LF.
    let body_rows = usize::from(rows).saturating_sub(2);
    for line in text.lines().take(body_rows) {
        write!(out, "{line}\r\n")?;
    }
    let last = lesson.last_step();
    let jump = if typed.is_empty() { String::new() } else { format!("   go to step {typed}_") };
    let footer = format!("step {index} of {last} · Enter/→ next · ←/b back · number+Enter jump · q quit{jump}");
    execute!(out, cursor::MoveTo(0, rows.saturating_sub(1)))?;
    write!(out, "\u{1b}[7m{footer:<width$}\u{1b}[0m", width = usize::from(columns))?;
    out.flush()
}
