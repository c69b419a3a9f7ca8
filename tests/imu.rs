//! A real IMU's log and synthetic ones, integrated and filtered by the language and by equations
//! written here again, independently, with nalgebra's quaternions.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use quatlesson::source::Source;

/// A sample: time (s), gyroscope (rad/s), accelerometer (g).
type Sample = (f64, Vector3<f64>, Vector3<f64>);

/// The course's real log, read with the csv crate here too, in rad/s and g.
fn real_log() -> Vec<Sample> {
    let path = format!("{}/lessons/data/fusion-sensor-data.csv", env!("CARGO_MANIFEST_DIR"));
    let mut reader = csv::Reader::from_path(path).unwrap();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            let x = |i: usize| r[i].trim().parse::<f64>().unwrap();
            (x(0), Vector3::new(x(1), x(2), x(3)).map(f64::to_radians), Vector3::new(x(4), x(5), x(6)))
        })
        .collect()
}

/// The gravity measured around sample `j` of `log`, as lessons/README.md says: if every sample
/// within half a second of it turns slower than 5°/s and measures within 0.05 g of one g, the
/// mean of their accelerations; `None` if the sensor is not at rest there.
fn gravity_at_rest(log: &[Sample], j: usize) -> Option<Vector3<f64>> {
    let near = |k: &usize| (log[*k].0 - log[j].0).abs() <= 0.5;
    let first = (0..j).rev().take_while(near).last().unwrap_or(j);
    let last = (j..log.len()).take_while(near).last().unwrap_or(j);
    let around = &log[first..=last];
    let still = around.iter().all(|s| s.1.norm() < 5f64.to_radians() && (s.2.norm() - 1.0).abs() < 0.05);
    still.then(|| around.iter().map(|s| s.2).sum::<Vector3<f64>>() / around.len() as f64)
}

/// Mahony's filter with a proportional gain, as lessons/README.md states it: `e = â × v̂`,
/// `ω ← ω + K e` with â and v̂ where the step starts, then the exponential step with the mean of
/// the two gyroscope samples around it (or an Euler step, ω at the step's start).
/// The tilt after each step is `None` where the sensor is not at rest there ([`at_rest`]).
fn filtered(log: &[Sample], gain: f64, exponential: bool) -> (UnitQuaternion<f64>, Vec<Option<f64>>) {
    let mut q = Quaternion::identity();
    let mut tilts = Vec::new();
    let up = |q: &Quaternion<f64>| UnitQuaternion::from_quaternion(*q).inverse_transform_vector(&Vector3::z());
    for (k, pair) in log.windows(2).enumerate() {
        let ((t0, g0, a0), (t1, g1, _)) = (pair[0], pair[1]);
        let dt = t1 - t0;
        let omega = if exponential { (g0 + g1) / 2.0 } else { g0 };
        let omega = omega + gain * a0.normalize().cross(&up(&q));
        q = if exponential {
            // exp(ω dt / 2) as a quaternion: a turn by |ω| dt about ω.
            let half = omega * (dt / 2.0);
            let n = half.norm();
            let exp =
                if n == 0.0 { Quaternion::identity() } else { Quaternion::from_parts(n.cos(), half * (n.sin() / n)) };
            q * exp
        } else {
            q + q * Quaternion::from_parts(0.0, omega) * (dt / 2.0)
        };
        tilts.push(gravity_at_rest(log, k + 1).map(|gravity| gravity.angle(&up(&q)).to_degrees()));
    }
    (UnitQuaternion::new_unchecked(q), tilts)
}

/// The final orientation (w, x, y, z) of `frame`, and its `FRAME_tilt` in degrees, from the
/// lesson's values: `None` if the sensor was never at rest.
fn lesson_result(lesson: &str, text: &str, frame: &str) -> (Quaternion<f64>, Option<f64>) {
    let lesson = quatlesson::compile(&Source::new(lesson, text)).unwrap_or_else(|e| panic!("{}", e.render(false)));
    let json: serde_json::Value = serde_json::from_str(&quatlesson::output::values::json(&lesson)).unwrap();
    let last = json["steps"].as_array().unwrap().last().unwrap().clone();
    let q = &last["frames"][frame];
    let c = |k: &str| q[k].as_f64().unwrap();
    let tilt = last["values"][format!("{frame}_tilt")]["rad"].as_f64().map(f64::to_degrees);
    (Quaternion::new(c("w"), c("x"), c("y"), c("z")), tilt)
}

const READ: &str = "data imu from \"data/fusion-sensor-data.csv\" with time = column 1 in s, \
                    gyro = columns 2 to 4 in deg/s, accel = columns 5 to 7 in g\n";

#[test]
fn the_real_log_integrates_and_filters_as_nalgebra_steps_the_same_samples() {
    let log = real_log();
    assert_eq!(log.len(), 13_514);
    let lesson = format!("{}/lessons/imu-check.lesson", env!("CARGO_MANIFEST_DIR"));
    for (gain, method) in [(0.0, "exponential"), (0.5, "exponential"), (2.0, "euler")] {
        let text = format!(
            "{READ}frame body\nintegrate body with imu.gyro at imu.time in body by {method} fused with imu.accel gain {gain}\n"
        );
        let (ours, tilt) = lesson_result(&lesson, &text, "body");
        let tilt = tilt.expect("the real log rests");
        let (theirs, tilts) = filtered(&log, gain, method == "exponential");
        let worst = (ours.coords - theirs.coords).abs().max();
        assert!(worst < 1e-12, "gain {gain}, {method}: off by {worst:e}");
        // The last tilt at rest; the log ends at rest.
        let last = tilts.iter().rev().find_map(|t| *t).unwrap();
        assert!(tilts.last().unwrap().is_some(), "the log ends at rest");
        assert!((tilt - last).abs() < 1e-9, "gain {gain}: tilt {tilt} against {last}");
    }
}

/// Every step of the real log, read back at its tick as a recording, a plot or a claim reads it
/// (the integration is kept as its recurrence and stepped again on demand), is nalgebra's step:
/// the orientation to 1e-12 and the tilt plotted to 1e-9, forwards, backwards and at random.
#[test]
fn each_step_read_back_at_its_tick_is_the_step_nalgebra_takes() {
    let log = real_log();
    let lesson = format!("{}/lessons/imu-check.lesson", env!("CARGO_MANIFEST_DIR"));
    let text = format!(
        "{READ}frame body\nstep \"Replay\"\nintegrate body with imu.gyro at imu.time in body by exponential fused with imu.accel gain 0.5\n"
    );
    let lesson = quatlesson::compile(&Source::new(&lesson, &text)).unwrap_or_else(|e| panic!("{}", e.render(false)));
    // nalgebra's orientation after each step, and its tilt there.
    let mut q = Quaternion::identity();
    let mut theirs = Vec::new();
    let up = |q: &Quaternion<f64>| UnitQuaternion::from_quaternion(*q).inverse_transform_vector(&Vector3::z());
    for (k, pair) in log.windows(2).enumerate() {
        let ((t0, g0, a0), (t1, g1, _)) = (pair[0], pair[1]);
        let omega = (g0 + g1) / 2.0 + 0.5 * a0.normalize().cross(&up(&q));
        let half = omega * ((t1 - t0) / 2.0);
        let n = half.norm();
        q *= if n == 0.0 { Quaternion::identity() } else { Quaternion::from_parts(n.cos(), half * (n.sin() / n)) };
        theirs.push((q, gravity_at_rest(&log, k + 1).map(|gravity| gravity.angle(&up(&q)).to_degrees())));
    }
    let body = &lesson.frames[0].orientation;
    let tilt =
        lesson.plots.iter().find(|p| matches!(p.plot, quatlesson::model::Plot::Tilt { .. })).expect("a tilt plot");
    let (first, _) = tilt.data.span().expect("tilts");
    assert_eq!(tilt.data.span(), Some((first, first + theirs.len() as u64 - 1)));
    let n = theirs.len() as u64;
    // Both at rest and in motion, where the plot has no point.
    let resting = theirs.iter().filter(|(_, tilt)| tilt.is_some()).count();
    assert!((n as usize / 4..n as usize * 9 / 10).contains(&resting), "{resting} of {n} steps at rest");
    let order = (0..n).chain((0..n).rev()).chain((0..2_000).map(|k| (k * 7_919) % n));
    for k in order {
        let tick = first + k;
        let (q, tilt_theirs) = theirs[k as usize];
        let ours = body.at(tick).unwrap();
        let off = (Quaternion::new(ours.w, ours.x, ours.y, ours.z).coords - q.coords).abs().max();
        assert!(off < 1e-12, "step {k}: orientation off by {off:e}");
        match (lesson.plot_value(tilt, tick), tilt_theirs) {
            (Some(ours), Some(theirs)) => {
                assert!((ours - theirs).abs() < 1e-9, "step {k}: tilt {ours} against {theirs}")
            }
            (None, None) => {}
            (ours, theirs) => panic!("step {k}: tilt {ours:?} against {theirs:?}"),
        }
    }
}

/// A synthetic log of `n` samples every `dt`, the body truly at `truth(t)`, its gyroscope
/// reading `gyro(t)` and its accelerometer the true up in its axes plus `accel_noise(k)`.
fn synthetic(
    n: usize,
    dt: f64,
    truth: impl Fn(f64) -> UnitQuaternion<f64>,
    gyro: impl Fn(f64, usize) -> Vector3<f64>,
    accel_noise: impl Fn(usize) -> Vector3<f64>,
) -> (tempfile::TempDir, Vec<Sample>) {
    let dir = tempfile::tempdir().unwrap();
    let log: Vec<Sample> = (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            (t, gyro(t, k), truth(t).inverse_transform_vector(&Vector3::z()) + accel_noise(k))
        })
        .collect();
    let mut text = String::from("t (s),gx (rad/s),gy (rad/s),gz (rad/s),ax (g),ay (g),az (g)\n");
    for (t, g, a) in &log {
        text.push_str(&format!("{t:?},{:?},{:?},{:?},{:?},{:?},{:?}\n", g.x, g.y, g.z, a.x, a.y, a.z));
    }
    std::fs::write(dir.path().join("log.csv"), text).unwrap();
    (dir, log)
}

fn run(dir: &tempfile::TempDir, gain: f64) -> (Quaternion<f64>, Option<f64>) {
    let text = format!(
        "data imu from \"log.csv\" with time = column 1 in s, gyro = columns 2 to 4 in rad/s, accel = columns 5 to 7 in g\n\
         frame body\nintegrate body with imu.gyro at imu.time in body by exponential fused with imu.accel gain {gain}\n"
    );
    lesson_result(&dir.path().join("l.lesson").to_string_lossy(), &text, "body")
}

/// A deterministic noise in −1…1, so that the test is the same on every machine.
fn noise(k: usize, axis: u64) -> f64 {
    let mut x = (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ axis.wrapping_mul(0xD1B5_4A32_D192_ED03);
    x ^= x >> 31;
    x = x.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x ^= x >> 29;
    (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

#[test]
fn the_filter_on_synthetic_logs_matches_its_equations_and_the_known_truth() {
    // A constant turn about a tilted axis, read exactly: exact with or without the pull.
    let axis = Vector3::new(0.3, -0.2, 1.0).normalize();
    let truth = move |t: f64| UnitQuaternion::from_scaled_axis(axis * (0.8 * t));
    let (dir, log) = synthetic(400, 0.01, truth, |_, _| axis * 0.8, |_| Vector3::zeros());
    for gain in [0.0, 1.0] {
        // Turning at 46°/s throughout, it never rests: no tilt is plotted, and none is the last.
        let (ours, tilt) = run(&dir, gain);
        assert_eq!(tilt, None, "gain {gain}");
        let (theirs, _) = filtered(&log, gain, true);
        assert!((ours.coords - theirs.coords).abs().max() < 1e-12, "gain {gain}");
        let from_truth = UnitQuaternion::from_quaternion(ours).angle_to(&truth(3.99));
        assert!(from_truth < 1e-9, "gain {gain}: a constant turn is exact, not {from_truth} off");
    }

    // A body at rest whose gyroscope has a bias of 1°/s about x: alone it tilts by 1°/s; pulled
    // with K = 2/s it settles at a tilt of about bias / K, 0.5°.
    let bias = Vector3::new(1f64.to_radians(), 0.0, 0.0);
    let (dir, log) = synthetic(2_001, 0.01, |_| UnitQuaternion::identity(), move |_, _| bias, |_| Vector3::zeros());
    let (_, alone) = run(&dir, 0.0);
    let (ours, pulled) = run(&dir, 2.0);
    let (alone, pulled) = (alone.expect("at rest"), pulled.expect("at rest"));
    assert!((alone - 20.0).abs() < 1e-6, "20 s at 1°/s alone: {alone}°");
    assert!((pulled - 0.5).abs() < 0.01, "held at bias / K: {pulled}°");
    let (theirs, _) = filtered(&log, 2.0, true);
    assert!((ours.coords - theirs.coords).abs().max() < 1e-12);

    // At rest with noisy sensors: alone the noise wanders off; pulled, the tilt stays small.
    let gyro_noise = |_: f64, k: usize| Vector3::new(noise(k, 1), noise(k, 2), noise(k, 3)) * 0.02;
    let accel_noise = |k: usize| Vector3::new(noise(k, 4), noise(k, 5), noise(k, 6)) * 0.02;
    let (dir, log) = synthetic(3_000, 0.01, |_| UnitQuaternion::identity(), gyro_noise, accel_noise);
    let (ours, pulled) = run(&dir, 1.0);
    let (theirs, _) = filtered(&log, 1.0, true);
    assert!((ours.coords - theirs.coords).abs().max() < 1e-12);
    let tilt_from_truth =
        UnitQuaternion::from_quaternion(ours).inverse_transform_vector(&Vector3::z()).angle(&Vector3::z());
    assert!(tilt_from_truth.to_degrees() < 1.0, "pulled, near level: {}°", tilt_from_truth.to_degrees());
    let pulled = pulled.expect("its noise is within what is at rest");
    assert!(pulled < 2.0, "{pulled}");
}

#[test]
fn values_show_what_a_table_read_not_its_samples() {
    let path = format!("{}/lessons/17-real-imu.lesson", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let lesson = quatlesson::compile(&Source::new(path, &text)).unwrap();
    let json: serde_json::Value = serde_json::from_str(&quatlesson::output::values::json(&lesson)).unwrap();
    assert_eq!(
        json["tables"],
        serde_json::json!([{
            "name": "imu",
            "file": "data/fusion-sensor-data.csv",
            "rows": 13514,
            "columns": [
                {"name": "time", "columns": [1], "unit": "s"},
                {"name": "gyro", "columns": [2, 3, 4], "unit": "deg/s"},
                {"name": "accel", "columns": [5, 6, 7], "unit": "g"},
            ],
        }])
    );
    let written = quatlesson::output::values::json(&lesson);
    assert!(written.len() < 100_000, "no samples: {} bytes", written.len());
    // A lesson without tables writes no `tables` key.
    let plain = quatlesson::compile(&Source::new("p.lesson", "frame body\n")).unwrap();
    assert!(!quatlesson::output::values::json(&plain).contains("tables"));
}
