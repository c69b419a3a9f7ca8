//! Work on several lessons at once, reported in the order the lessons were named.

use std::collections::BTreeMap;
use std::num::NonZero;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// Runs `work` on each item, on as many threads as there are cores, and hands each result to
/// `done` in the items' order, as soon as it and every one before it are ready: what a command
/// prints is the same as if the items were taken one by one. Once `done` returns `false`,
/// items not yet started are left alone.
pub(crate) fn in_order<T: Sync, R: Send>(items: &[T], work: impl Fn(&T) -> R + Sync, mut done: impl FnMut(R) -> bool) {
    let threads = std::thread::available_parallelism().map_or(1, NonZero::get).min(items.len());
    if threads <= 1 {
        for item in items {
            if !done(work(item)) {
                return;
            }
        }
        return;
    }
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (sender, results) = mpsc::channel();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            let sender = sender.clone();
            let (next, stop, work) = (&next, &stop, &work);
            scope.spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    let Some(item) = items.get(index) else { break };
                    if sender.send((index, work(item))).is_err() {
                        break;
                    }
                }
            });
        }
        drop(sender);
        let mut ready = BTreeMap::new();
        let mut reported = 0;
        for (index, result) in results {
            ready.insert(index, result);
            while let Some(result) = ready.remove(&reported) {
                reported += 1;
                if !done(result) {
                    stop.store(true, Ordering::Relaxed);
                    return;
                }
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_the_items_order_whatever_finishes_first() {
        let items: Vec<u64> = (0..40).collect();
        let mut seen = Vec::new();
        // Early items take longest, so they finish last.
        in_order(
            &items,
            |&n| {
                std::thread::sleep(std::time::Duration::from_millis(40 - n));
                n * n
            },
            |square| {
                seen.push(square);
                true
            },
        );
        assert_eq!(seen, items.iter().map(|n| n * n).collect::<Vec<_>>());
    }

    #[test]
    fn stopping_leaves_later_items_undone() {
        let items: Vec<usize> = (0..1000).collect();
        let started = AtomicUsize::new(0);
        let mut seen = 0;
        in_order(
            &items,
            |_| {
                started.fetch_add(1, Ordering::Relaxed);
                std::thread::sleep(std::time::Duration::from_millis(2));
            },
            |_| {
                seen += 1;
                seen < 3
            },
        );
        assert_eq!(seen, 3);
        // Two seconds of work in all; stopped after the third, it is a few items in.
        assert!(started.load(Ordering::Relaxed) < 500, "the work stopped early");
    }
}
