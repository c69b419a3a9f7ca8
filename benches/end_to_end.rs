//! Recording generated lessons of growing size with the real binary, from process start to the
//! renamed file: `cargo bench --bench end_to_end`. Prints frames per second, bytes per frame and
//! the peak memory of each run, so that growth with the work is visible.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

const SIZES: [u64; 4] = [1_000, 10_000, 100_000, 1_000_000];
const RUNS: usize = 3;

/// One body turned and one vector turned, half the frames each: the animation of a long lesson.
fn lesson(frames: u64) -> String {
    let half = frames / 2;
    format!(
        "lesson \"{frames} frames\"\nframe body\nvector v = (1, 0, 0)\nstep \"Spin\"\n\
         rotate body global (1, 2, 3) 720deg frames {half}\nrotate v global z 720deg frames {half}\n"
    )
}

struct Run {
    seconds: f64,
    peak_kib: i64,
}

/// Runs the binary, returning its wall time and peak resident memory.
#[expect(clippy::zombie_processes, reason = "waited for with wait4, which also gives its resource usage")]
fn run(args: &[&str], dir: &Path) -> Run {
    let started = Instant::now();
    let child = Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .current_dir(dir)
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    let mut status = 0;
    // SAFETY: an all-zero `rusage` is a valid value for wait4 to fill in.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: `child.id()` is our child, not yet waited for; the pointers are to live locals.
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    let seconds = started.elapsed().as_secs_f64();
    assert_eq!(pid, child.id() as libc::pid_t);
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "{args:?} failed");
    Run { seconds, peak_kib: usage.ru_maxrss }
}

fn best(args: &[&str], dir: &Path) -> Run {
    let runs: Vec<Run> = (0..RUNS).map(|_| run(args, dir)).collect();
    let fastest = runs.iter().map(|r| r.seconds).fold(f64::MAX, f64::min);
    let peak = runs.iter().map(|r| r.peak_kib).max().unwrap_or(0);
    Run { seconds: fastest, peak_kib: peak }
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` does not, and gets a quick run.
    let quick = !std::env::args().any(|a| a == "--bench");
    let dir = tempfile::tempdir().unwrap();
    println!("Recording generated lessons, {RUNS} runs each, best time, from process start:");
    println!(
        "{:>10} {:>9} {:>14} {:>12} {:>11} {:>10}",
        "frames", "seconds", "frames/second", "bytes", "bytes/frame", "peak MiB"
    );
    for frames in SIZES.into_iter().filter(|&f| !quick || f <= 10_000) {
        let name = format!("gen-{frames}.lesson");
        std::fs::write(dir.path().join(&name), lesson(frames)).unwrap();
        let out = format!("gen-{frames}.rrd");
        let run = best(&["record", &name, "-o", &out], dir.path());
        let bytes = std::fs::metadata(dir.path().join(&out)).unwrap().len();
        println!(
            "{frames:>10} {:>9.3} {:>14.0} {bytes:>12} {:>11.1} {:>10.1}",
            run.seconds,
            frames as f64 / run.seconds,
            bytes as f64 / frames as f64,
            run.peak_kib as f64 / 1024.0
        );
    }
    let lessons = concat!(env!("CARGO_MANIFEST_DIR"), "/lessons");
    let run = best(&["record", lessons, "--out-dir", "course"], dir.path());
    let bytes: u64 =
        std::fs::read_dir(dir.path().join("course")).unwrap().map(|e| e.unwrap().metadata().unwrap().len()).sum();
    println!(
        "\nThe whole course (lessons/): {:.3} s from process start, {bytes} bytes, peak {:.1} MiB",
        run.seconds,
        run.peak_kib as f64 / 1024.0
    );
}
