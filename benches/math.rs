//! The rotation math at scale: `cargo bench --bench math`.

use glam::{DQuat, DVec3};
use quatlesson::math;
use quatlesson::source::Source;

fn main() {
    divan::main();
}

const N: usize = 1_000_000;

fn vectors() -> Vec<DVec3> {
    (0..N).map(|i| DVec3::new((i as f64).sin(), (i as f64 * 0.7).cos(), 1.0 + (i % 7) as f64)).collect()
}

/// Rotating a million vectors by one quaternion, with the note's sandwich q (0, v) q⁻¹.
#[divan::bench]
fn rotate_1e6_vectors_by_the_sandwich(bencher: divan::Bencher) {
    let q = math::quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
    let vs = vectors();
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench(|| vs.iter().map(|&v| math::sandwich(q, v)).fold(DVec3::ZERO, |a, b| a + b));
}

/// The same with glam's optimised rotation, for comparison.
#[divan::bench]
fn rotate_1e6_vectors_by_glam_mul_vec3(bencher: divan::Bencher) {
    let q = math::quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
    let vs = vectors();
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench(|| vs.iter().map(|&v| q.mul_vec3(v)).fold(DVec3::ZERO, |a, b| a + b));
}

/// A million SLERP samples between two orientations.
#[divan::bench]
fn slerp_1e6_samples(bencher: divan::Bencher) {
    let a = math::quat_from_axis_angle(DVec3::X, 0.3).unwrap();
    let b = math::quat_from_axis_angle(DVec3::new(1.0, 1.0, 0.0), 2.5).unwrap();
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench(|| (0..N).map(|k| math::slerp(a, b, k as f64 / N as f64)).fold(DQuat::IDENTITY, |acc, q| acc * q));
}

/// Composing a million small rotations, each about a global axis: q ← g q.
#[divan::bench]
fn compose_1e6_small_rotations(bencher: divan::Bencher) {
    let axis = DVec3::new(1.0, 2.0, 3.0);
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench(|| (0..N).fold(DQuat::IDENTITY, |q, _| math::rotate_global(q, axis, 1e-4).unwrap()));
}

/// A million small rotations as f32 matrices and quaternions, drift measured (lesson 13).
#[divan::bench]
fn drift_1e6_steps_in_f32(bencher: divan::Bencher) {
    let axis = DVec3::new(1.0, 2.0, 3.0).normalize();
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench(|| math::drift::simulate(axis, 1e-4, N as u64, 10_000).unwrap());
}

/// The note's section 6 expanded symbolically, term by term, parse and narration included.
#[divan::bench]
fn expand_the_notes_sandwich_symbolically() -> usize {
    let text = "symbol a = sqrt(2)/2\nsymbol b = sqrt(2)/2\nexpand (a + b i) j (a - b i) components as r\n";
    let lesson = quatlesson::compile(&Source::new("bench.lesson", divan::black_box(text))).unwrap();
    lesson.steps[0].narration.len()
}

/// A product of two general quaternions with eight symbols, expanded.
#[divan::bench]
fn expand_a_general_product_of_eight_symbols() -> usize {
    let mut text: String =
        ["a", "b", "c", "d", "e", "f", "g", "h"].iter().map(|s| format!("symbol {s} = 0.5\n")).collect();
    text.push_str("expand (a + b i + c j + d k)(e + f i + g j + h k) components\n");
    let lesson = quatlesson::compile(&Source::new("bench.lesson", divan::black_box(&text))).unwrap();
    lesson.steps[0].narration.len()
}

/// Parsing and evaluating the whole course, every expect tested.
#[divan::bench]
fn compile_the_whole_course(bencher: divan::Bencher) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/lessons");
    let sources: Vec<Source> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "lesson"))
        .map(|p| Source::from_bytes(p.display().to_string(), &std::fs::read(&p).unwrap()))
        .collect();
    bencher.bench(|| sources.iter().map(|s| quatlesson::compile(s).unwrap().ticks).sum::<u64>());
}
