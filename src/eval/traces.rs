//! `trace FRAME`: the path a frame's origin takes in the world, drawn for every motion from the
//! statement on, however it moves: by its own motions, or carried by a parent that turns or
//! moves. A frame's own motions trace its axes' tips in its parent's coordinates; a camera on a
//! boom, placed in a turning pivot, traces nothing of its own, and this is its path.

use super::Evaluator;
use super::state::Traced;
use crate::limits::MAX_PATH_POINTS;
use crate::model::{Strip, Tracer};

impl Evaluator<'_> {
    /// Traces the frame `index` from now on (a frame traced already goes on as it was).
    pub fn trace(&mut self, index: usize) {
        if self.scene.traced.iter().any(|t| t.frame == index) {
            return;
        }
        let next_tick = self.timeline.tick + 1;
        self.scene.traced.push(Traced { frame: index, next_tick });
    }

    /// Draws the paths of the frames traced, for every motion up to the latest tick: one path
    /// a motion, shown from its start as a motion's own paths are, where the origin moves.
    pub fn extend_traces(&mut self) {
        let now = self.timeline.tick;
        let traced = std::mem::take(&mut self.scene.traced);
        for trace in &traced {
            // Motions are in tick order: those not traced yet are a tail, found without a walk
            // through all of them at every statement.
            let from = self.timeline.motions.partition_point(|&(first, _)| first < trace.next_tick);
            let motions: Vec<(u64, u64)> = self.timeline.motions[from..].to_vec();
            for (first, last) in motions {
                let at = |tick: u64| crate::model::world_pose(&self.scene.frames, trace.frame, Some(tick)).map(|p| p.p);
                let ticks = last - first + 1;
                let segments = ticks.min(MAX_PATH_POINTS - 1);
                let points: Vec<_> =
                    (0..=segments).filter_map(|k| at(first - 1 + (k * ticks).div_ceil(segments.max(1)))).collect();
                let moved = points.windows(2).any(|pair| pair[0].distance(pair[1]) > 1e-9);
                if moved {
                    let owner = self.scene.frames[trace.frame].name.clone();
                    self.push_path(owner, None, first - 1, vec![Strip { tracer: Tracer::Origin, points }]);
                }
            }
        }
        self.scene.traced = traced.into_iter().map(|t| Traced { next_tick: now + 1, ..t }).collect();
    }
}
