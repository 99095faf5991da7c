//! Batch compilation across cores: many scenes compiled on `jobs` threads,
//! the results in input order, each the same bytes a lone compile gives.
//!
//! The build-script API ([`crate::build::Builder::jobs`]) and
//! `lightc compile SPEC... --out-dir DIR -j N` use it; `docs/variants.md`
//! has the wall times at 1 and 2 threads.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::{Compiled, Error, Options, Scene};

/// `f` of every item, on up to `jobs` threads (at least 1, at most one
/// per item), in input order. Threads take the next item as they finish
/// one, so uneven items balance.
pub fn map<T: Sync, R: Send>(items: &[T], jobs: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let jobs = jobs.clamp(1, items.len().max(1));
    if jobs == 1 {
        return items.iter().map(f).collect();
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(item) = items.get(i) else { return };
                    let r = f(item);
                    results.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(r);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|r| r.expect("every item was taken by a thread"))
        .collect()
}

/// Compiles every scene with `options` on `jobs` threads, in input order.
pub fn compile_all(
    scenes: &[Scene],
    options: &Options,
    jobs: usize,
) -> Vec<Result<Compiled, Error>> {
    map(scenes, jobs, |scene| crate::compile(scene, options))
}

/// How many threads the machine offers (1 if it cannot say).
pub fn available_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_keep_input_order_at_any_thread_count() {
        let items: Vec<u64> = (0..100).collect();
        for jobs in [1, 2, 7, 1000] {
            assert_eq!(
                map(&items, jobs, |x| x * x),
                items.iter().map(|x| x * x).collect::<Vec<_>>()
            );
        }
        assert!(map(&[] as &[u8], 4, |x| *x).is_empty());
    }

    #[test]
    fn parallel_compiles_are_byte_identical() {
        let scenes: Vec<Scene> = (0..6)
            .map(|n| {
                let mut s = Scene::default();
                s.front.diffuse[1] = 0.1 * n as f64;
                s
            })
            .collect();
        let one = compile_all(&scenes, &Options::default(), 1);
        let two = compile_all(&scenes, &Options::default(), 2);
        for (a, b) in one.iter().zip(&two) {
            assert_eq!(
                a.as_ref().unwrap().wgsl().unwrap(),
                b.as_ref().unwrap().wgsl().unwrap()
            );
        }
    }
}
