//! Recording generated lessons of growing size with the real binary, from process start to the
//! renamed file: `cargo bench --bench end_to_end`. Prints seconds, bytes per frame and the peak
//! memory of each run, for two lessons, beside the official Python SDK writing the second one's
//! transforms column by column, then the whole course.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use quatlesson::source::Source;

const SIZES: [u64; 4] = [1_000, 10_000, 100_000, 1_000_000];
const RUNS: usize = 3;

/// A lesson of so many frames.
type Generator = fn(u64) -> String;

/// One body turned and one vector turned, half the frames each: the animation of a long lesson.
fn rotations(frames: u64) -> String {
    let half = frames / 2;
    format!(
        "lesson \"{frames} frames\"\nframe body\nvector v = (1, 0, 0)\nplot body components\nstep \"Spin\"\n\
         rotate body global (1, 2, 3) 720deg frames {half}\nrotate v global z 720deg frames {half}\n"
    )
}

/// One body with a vector on it, SLERPed to a target over all the frames, its axes tracing arcs.
fn slerp(frames: u64) -> String {
    format!(
        "lesson \"{frames} frames of SLERP\"\nframe body\n\
         frame target = euler(intrinsic, xyz, 120deg, 40deg, 60deg) at (0, 3, 0)\n\
         vector v = (0.5, 0.5, 0) in body\nplot body components\nstep \"SLERP\"\nslerp body to target frames {frames}\n"
    )
}

/// Writes a log of `rows` samples at 100 Hz to `path`, as an IMU writes it: the sensor turning
/// about a wandering axis, its accelerometer reading gravity in its axes.
///
/// Written as it is made, never held: a child's peak memory, as `wait4` reports it, is at least
/// the peak of the process that started it (Linux carries it over the `exec`), so the bench
/// must not hold a log of seventy megabytes while it times one.
fn write_imu_log(rows: u64, path: &Path) {
    use std::io::Write;
    let mut out = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    out.write_all(
        b"Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n",
    )
    .unwrap();
    for k in 0..rows {
        let t = k as f64 * 0.01;
        let (gx, gy, gz) = (30.0 * (0.3 * t).sin(), 20.0 * (0.17 * t).cos(), 45.0 * (0.05 * t).sin());
        let (ax, ay) = (0.1 * (0.2 * t).sin(), 0.1 * (0.3 * t).cos());
        writeln!(out, "{t:.6},{gx:.6},{gy:.6},{gz:.6},{ax:.6},{ay:.6},{:.6}", (1.0 - ax * ax - ay * ay).sqrt())
            .unwrap();
    }
    out.flush().unwrap();
}

struct Run {
    seconds: f64,
    peak_kib: i64,
}

/// Runs a program, returning its wall time and peak resident memory.
#[expect(clippy::zombie_processes, reason = "waited for with wait4, which also gives its resource usage")]
fn run(program: &Path, args: &[&str], dir: &Path) -> Run {
    let started = Instant::now();
    let child = Command::new(program)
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

fn best(program: &Path, args: &[&str], dir: &Path) -> Run {
    let runs: Vec<Run> = (0..RUNS).map(|_| run(program, args, dir)).collect();
    let fastest = runs.iter().map(|r| r.seconds).fold(f64::MAX, f64::min);
    let peak = runs.iter().map(|r| r.peak_kib).max().unwrap_or(0);
    Run { seconds: fastest, peak_kib: peak }
}

/// A Python with the official SDK, `rerun-sdk==0.36.3`: `RERUN_PYTHON`, or the virtualenv the
/// project's tools install it into.
fn python_with_rerun() -> Option<PathBuf> {
    let candidates = std::env::var_os("RERUN_PYTHON").map(PathBuf::from).into_iter().chain(
        ["/var/tmp/rerun-sdk-0.36.3", "/var/tmp/quatlesson-rerun-sdk-0.36.3"]
            .into_iter()
            .map(|venv| Path::new(venv).join("bin/python")),
    );
    candidates.into_iter().find(|python| {
        Command::new(python)
            .args(["-c", "import rerun, numpy; assert rerun.__version__ == '0.36.3'"])
            .output()
            .is_ok_and(|out| out.status.success())
    })
}

/// The orientation the SLERP lesson ends at, as quatlesson computes it.
fn slerp_goal() -> [f64; 4] {
    let lesson = quatlesson::compile(&Source::new("goal.lesson", &slerp(10))).expect("the lesson compiles");
    let body = &lesson.steps.last().expect("a step").frames[0];
    [body.value.w, body.value.x, body.value.y, body.value.z]
}

fn print_row(what: &str, frames: u64, run: &Run, bytes: u64) {
    println!(
        "| {what} | {frames} | {:.3} | {:.0} | {bytes} | {:.1} | {:.1} |",
        run.seconds,
        frames as f64 / run.seconds,
        bytes as f64 / frames as f64,
        run.peak_kib as f64 / 1024.0
    );
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` does not, and gets a quick run.
    let quick = !std::env::args().any(|a| a == "--bench");
    let dir = tempfile::tempdir().unwrap();
    let quatlesson = Path::new(env!("CARGO_BIN_EXE_quatlesson"));
    let python = python_with_rerun();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/python_sdk_columns.py");
    let goal = slerp_goal().map(|c| format!("{c:.17}"));
    println!("Recording generated lessons, {RUNS} runs each, best time, from process start; peak memory the most:\n");
    println!("| lesson | frames | seconds | frames / second | bytes | bytes / frame | peak MiB |");
    println!("|---|---|---|---|---|---|---|");
    let lessons: [(&str, Generator); 2] = [("rotations", rotations), ("SLERP, traced", slerp)];
    for (what, lesson) in lessons {
        for frames in SIZES.into_iter().filter(|&f| !quick || f <= 10_000) {
            let name = format!("gen-{frames}.lesson");
            std::fs::write(dir.path().join(&name), lesson(frames)).unwrap();
            let out = format!("gen-{frames}.rrd");
            let run = best(quatlesson, &["record", &name, "-o", &out], dir.path());
            print_row(what, frames, &run, std::fs::metadata(dir.path().join(&out)).unwrap().len());
        }
    }
    // A gyroscope's log of so many rows read, integrated, filtered and recorded.
    for rows in SIZES.into_iter().filter(|&f| !quick || f <= 10_000) {
        let csv = format!("imu-{rows}.csv");
        write_imu_log(rows, &dir.path().join(&csv));
        let name = format!("imu-{rows}.lesson");
        let lesson = format!(
            "lesson \"{rows} samples\"\ndata imu from \"{csv}\" with time = column 1 in s, gyro = columns 2 to 4 in deg/s, \
             accel = columns 5 to 7 in g\nframe body\nplot body angles\nstep \"Replay\"\n\
             integrate body with imu.gyro at imu.time in body by exponential fused with imu.accel gain 0.5\n"
        );
        std::fs::write(dir.path().join(&name), lesson).unwrap();
        let out = format!("imu-{rows}.rrd");
        let run = best(quatlesson, &["record", &name, "-o", &out], dir.path());
        print_row(
            "IMU log, read, filtered, angles plotted",
            rows,
            &run,
            std::fs::metadata(dir.path().join(&out)).unwrap().len(),
        );
    }
    match &python {
        Some(python) => {
            for frames in SIZES.into_iter().filter(|&f| !quick || f <= 10_000) {
                let out = format!("python-{frames}.rrd");
                let frames_text = frames.to_string();
                let mut args = vec![script, frames_text.as_str(), out.as_str()];
                args.extend(goal.iter().map(String::as_str));
                let run = best(python, &args, dir.path());
                let bytes = std::fs::metadata(dir.path().join(&out)).unwrap().len();
                print_row("Python SDK, SLERP transforms only, every frame, columnar", frames, &run, bytes);
            }
            println!("\n(Python SDK: {} {script} FRAMES OUT.rrd {})", python.display(), goal.join(" "));
        }
        None => println!(
            "\n(The Python SDK rows need a Python with rerun-sdk==0.36.3 and numpy: set RERUN_PYTHON, or run \
             ../shared/tools/rerun-cli --version once to install one.)"
        ),
    }
    let lessons = concat!(env!("CARGO_MANIFEST_DIR"), "/lessons");
    let run = best(quatlesson, &["record", lessons, "--out-dir", "course"], dir.path());
    let bytes: u64 =
        std::fs::read_dir(dir.path().join("course")).unwrap().map(|e| e.unwrap().metadata().unwrap().len()).sum();
    println!(
        "\nThe whole course (lessons/): {:.3} s from process start, {bytes} bytes, peak {:.1} MiB",
        run.seconds,
        run.peak_kib as f64 / 1024.0
    );
}
