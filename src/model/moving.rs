//! What moves along curves, and how finely a recording draws it: a leaf the tracks and the
//! integrations both read.

/// The most that neighbouring rows of a motion may differ in a recording: the tip of a unit
/// axis (or of a vector, relative to its length when longer than 1) moves this far, about 0.23°
/// of turn. With the default camera a unit is about 250 pixels, so rows are about a pixel
/// apart, and a quaternion's components change by at most 0.002 between them, under a pixel in
/// its plot.
pub const SHOWN_CHANGE: f64 = 0.004;

/// Something that moves along curves: a frame's orientation, a vector.
pub trait Moving: Copy + std::fmt::Debug + PartialEq {
    /// The curves it moves along.
    type Curve: Clone + std::fmt::Debug + PartialEq;

    /// The point of `curve` at `t` in `(0, 1)`.
    fn at(curve: &Self::Curve, t: f64) -> Self;

    /// How far apart two values look: how far the tip of a unit axis or vector moves between
    /// them, in the scene's units.
    fn distance(a: Self, b: Self) -> f64;

    /// At most how far apart, by [`Moving::distance`], two neighbouring ticks of `curve` are when
    /// it is spread over `ticks` ticks from `from`: a bound from the curve's own terms, so that
    /// a million ticks need not be visited to know it. Infinite when nothing smaller holds.
    fn max_step(curve: &Self::Curve, ticks: u64, from: Self) -> f64;

    /// For a curve that chose, as it was computed, which of its ticks a recording draws:
    /// whether it draws its `k`-th tick from its start (1 to its last). `None` for every other
    /// curve, whose rows are spaced evenly by [`Moving::max_step`].
    fn drawn(_curve: &Self::Curve, _k: u64) -> Option<bool> {
        None
    }
}
