//! A mutation fuzzer over the whole path, bytes → parse → evaluate → values, narration and
//! (for some inputs) the recording: the real lessons with bytes flipped, lines dropped,
//! duplicated and swapped, numbers replaced by huge, tiny, NaN-like and malformed values, and
//! tokens of the language inserted. Nothing may panic, hang or overflow the stack.
//!
//! `cargo test` runs a few thousand inputs. The long run:
//!
//! ```sh
//! QUATLESSON_FUZZ_CASES=1000000 cargo test --release --test lib mutations -- --nocapture
//! ```
//!
//! An input that fails is written to `target/fuzz-failures/`; keep it in `tests/fixtures/fuzz/`
//! so it is tested ever after.

use std::panic::AssertUnwindSafe;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use crate::support::{Rng, Watchdog, exercise, project_path};

const NUMBERS: [&str; 16] = [
    "1e308",
    "-1e308",
    "1e-308",
    "0",
    "-0",
    "nan",
    "inf",
    "1e999",
    "1..2",
    "--3",
    "0x10",
    "99999999999999999999",
    "1e-400",
    "1999999",
    "2000000",
    "0.0000001",
];

const TOKENS: [&str; 24] = [
    "(",
    ")",
    ",",
    "=",
    "{{",
    "}}",
    "\"\"\"",
    "\"",
    "#",
    "\n",
    "deg",
    "rad",
    "frames",
    "step \"x\"\n",
    "rotate",
    "frame f\n",
    "^",
    "/",
    "*",
    " i ",
    "\r\n",
    "\u{feff}",
    "\0",
    "\u{ff}",
];

fn corpus() -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    for dir in ["lessons", "tests/fixtures/errors", "tests/fixtures/fuzz"] {
        let Ok(entries) = std::fs::read_dir(project_path(dir)) else { continue };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "lesson") {
                files.push((path.display().to_string(), std::fs::read(&path).unwrap()));
            }
        }
    }
    files.sort();
    files
}

fn mutate(rng: &mut Rng, input: &[u8]) -> Vec<u8> {
    let mut bytes = input.to_vec();
    for _ in 0..1 + rng.below(4) {
        match rng.below(7) {
            0 if !bytes.is_empty() => {
                let at = rng.below(bytes.len());
                bytes[at] ^= 1 << rng.below(8);
            }
            1..=3 => {
                let mut lines: Vec<Vec<u8>> = bytes.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
                let (a, b) = (rng.below(lines.len()), rng.below(lines.len()));
                match rng.below(3) {
                    0 => {
                        lines.remove(a);
                    }
                    1 => {
                        let line = lines[a].clone();
                        lines.insert(b, line);
                    }
                    _ => lines.swap(a, b),
                }
                bytes = lines.join(&b'\n');
            }
            4 => {
                // A number replaced.
                let text = String::from_utf8_lossy(&bytes).into_owned();
                let digits: Vec<usize> =
                    text.char_indices().filter(|(_, c)| c.is_ascii_digit()).map(|(i, _)| i).collect();
                if !digits.is_empty() {
                    let start = digits[rng.below(digits.len())];
                    let end = text[start..]
                        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
                        .map_or(text.len(), |n| start + n);
                    bytes =
                        format!("{}{}{}", &text[..start], NUMBERS[rng.below(NUMBERS.len())], &text[end..]).into_bytes();
                }
            }
            5 => {
                let at = rng.below(bytes.len() + 1);
                let token = TOKENS[rng.below(TOKENS.len())].as_bytes();
                bytes.splice(at..at, token.iter().copied());
            }
            _ => bytes.truncate(rng.below(bytes.len() + 1)),
        }
    }
    bytes
}

fn failures_dir() -> PathBuf {
    project_path("target/fuzz-failures")
}

#[test]
fn mutated_lessons_never_panic_or_hang() {
    let cases: usize = std::env::var("QUATLESSON_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(3_000);
    let seed: u64 = std::env::var("QUATLESSON_FUZZ_SEED").ok().and_then(|n| n.parse().ok()).unwrap_or(0x5eed);
    let corpus = corpus();
    assert!(corpus.len() > 20, "the lessons and fixtures are the corpus");
    let mut rng = Rng(seed | 1);
    let started = Instant::now();
    let mut slowest = Duration::ZERO;
    let mut failures = Vec::new();
    let watchdog = Watchdog::start();
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for case in 0..cases {
        let (name, original) = &corpus[rng.below(corpus.len())];
        let input = mutate(&mut rng, original);
        watchdog.watch(format!("{seed}-{case}"), &input);
        let began = Instant::now();
        let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| exercise(&input, case % 25 == 0)));
        let took = began.elapsed();
        slowest = slowest.max(took);
        if outcome.is_err() {
            std::fs::create_dir_all(failures_dir()).unwrap();
            let path = failures_dir().join(format!("case-{seed}-{case}.lesson"));
            std::fs::write(&path, &input).unwrap();
            failures.push(format!("panicked: a mutation of {name}, kept as {}", path.display()));
        }
    }
    std::panic::set_hook(hook);
    println!(
        "{cases} mutated lessons in {:.1} s ({:.0} a second), the slowest {:.1} ms",
        started.elapsed().as_secs_f64(),
        cases as f64 / started.elapsed().as_secs_f64(),
        slowest.as_secs_f64() * 1e3
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn inputs_that_once_failed_still_do_not() {
    for entry in std::fs::read_dir(project_path("tests/fixtures/fuzz")).unwrap() {
        let path = entry.unwrap().path();
        let bytes = std::fs::read(&path).unwrap();
        exercise(&bytes, true);
    }
}
