//! A plot's points as the eye sees them, found as they come: every point where the plot's ticks
//! are fewer than a plot is pixels wide; past that, the least and the greatest of each run of
//! neighbouring ticks, in tick order, so that every peak stays and no more than
//! [`MAX_SERIES_POINTS`] are sent. Nothing is collected: a plot of a million ticks takes the
//! memory of one run.

/// The most points a plot is drawn with: more than a plot is pixels wide, even on a wide
/// screen.
pub(crate) const MAX_SERIES_POINTS: u64 = 4096;

/// The points of a plot whose ticks are `first..=last`, thinned to its envelope.
pub(crate) struct Envelope {
    first: u64,
    /// How many ticks a run spans: 1 when every point is kept.
    width: u64,
    run: Option<Run>,
}

/// The run of ticks being read: its number, and its least and greatest points so far.
struct Run {
    number: u64,
    least: (u64, f64),
    greatest: (u64, f64),
}

impl Envelope {
    /// For points at ticks from `first` to `last`, both included.
    pub(crate) fn new(first: u64, last: u64) -> Self {
        let ticks = last.saturating_sub(first).saturating_add(1);
        let width = if ticks <= MAX_SERIES_POINTS { 1 } else { ticks.div_ceil(MAX_SERIES_POINTS / 2) };
        Self { first, width, run: None }
    }

    /// Takes the point at `tick`, after those taken before it; `emit` gets each point kept, in
    /// tick order, once its run is over.
    pub(crate) fn push<E>(
        &mut self,
        tick: u64,
        value: f64,
        emit: &mut impl FnMut(u64, f64) -> Result<(), E>,
    ) -> Result<(), E> {
        let number = tick.saturating_sub(self.first) / self.width;
        match &mut self.run {
            Some(run) if run.number == number => {
                // Ties keep the earliest, so that a flat stretch gives one point.
                if value < run.least.1 {
                    run.least = (tick, value);
                }
                if value > run.greatest.1 {
                    run.greatest = (tick, value);
                }
                Ok(())
            }
            _ => {
                self.flush(emit)?;
                self.run = Some(Run { number, least: (tick, value), greatest: (tick, value) });
                Ok(())
            }
        }
    }

    /// Emits what is left.
    pub(crate) fn finish<E>(mut self, emit: &mut impl FnMut(u64, f64) -> Result<(), E>) -> Result<(), E> {
        self.flush(emit)
    }

    fn flush<E>(&mut self, emit: &mut impl FnMut(u64, f64) -> Result<(), E>) -> Result<(), E> {
        let Some(Run { least, greatest, .. }) = self.run.take() else { return Ok(()) };
        match least.0.cmp(&greatest.0) {
            std::cmp::Ordering::Equal => emit(least.0, least.1),
            std::cmp::Ordering::Less => {
                emit(least.0, least.1)?;
                emit(greatest.0, greatest.1)
            }
            std::cmp::Ordering::Greater => {
                emit(greatest.0, greatest.1)?;
                emit(least.0, least.1)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thinned(first: u64, last: u64, points: &[(u64, f64)]) -> Vec<(u64, f64)> {
        let mut kept = Vec::new();
        let mut emit = |tick, value| {
            kept.push((tick, value));
            Ok::<(), ()>(())
        };
        let mut envelope = Envelope::new(first, last);
        for &(tick, value) in points {
            envelope.push(tick, value, &mut emit).unwrap();
        }
        envelope.finish(&mut emit).unwrap();
        kept
    }

    #[test]
    fn a_short_plot_is_drawn_whole() {
        let whole: Vec<(u64, f64)> = (5..5 + MAX_SERIES_POINTS).map(|t| (t, (t % 3) as f64)).collect();
        assert_eq!(thinned(5, 4 + MAX_SERIES_POINTS, &whole), whole);
    }

    #[test]
    fn a_long_one_keeps_its_peaks_in_tick_order_and_no_more_than_the_limit() {
        let long: Vec<(u64, f64)> =
            (0..100_000).map(|k| (k, if k == 61_234 { 50.0 } else { (k % 7) as f64 })).collect();
        let points = thinned(0, 99_999, &long);
        assert!(points.len() as u64 <= MAX_SERIES_POINTS, "{}", points.len());
        assert!(points.windows(2).all(|w| w[0].0 < w[1].0), "in tick order");
        assert!(points.contains(&(61_234, 50.0)), "the spike is kept");
        let (low, high) = points.iter().fold((f64::MAX, f64::MIN), |(lo, hi), (_, x)| (lo.min(*x), hi.max(*x)));
        assert_eq!((low, high), (0.0, 50.0));
    }

    #[test]
    fn sparse_points_over_a_long_span_are_all_kept() {
        // A slow turn of a million ticks has a row every few hundred: each alone in its run.
        let sparse: Vec<(u64, f64)> = (0..1_000_000).step_by(500).map(|k| (k, k as f64)).collect();
        assert_eq!(thinned(0, 999_999, &sparse), sparse);
    }
}
