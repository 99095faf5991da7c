//! A variant cache that never makes its caller wait on a compile.
//!
//! [`Cache::get`] keys a scene ([`VariantKey`], computed on the caller's
//! thread: the IR is built, nothing is lowered or emitted) and returns at
//! once: [`Lookup::Ready`] with the compiled variant, or
//! [`Lookup::Pending`] while a worker thread compiles it, so a frame loop
//! draws with a fallback (the ubershader) meanwhile. A miss queues the
//! scene; the workers take the newest request first, since in a frame loop
//! it is the scene on screen. The cache holds at most `capacity` compiled
//! variants and evicts the least recently used.
//!
//! What a variant is depends on the user: `Cache<Compiled>` (from
//! [`Cache::compiler`]) holds lightc's compiled shaders; the runtime's
//! hybrid renderer holds render pipelines built from them, so the driver's
//! compile also stays off the frame thread.

use std::collections::{HashMap, VecDeque};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

use crate::key::{Target, VariantKey};
use crate::{Compiled, Options, Scene, ir};

/// How a cache is set up.
#[derive(Clone, Copy, Debug)]
pub struct CacheOptions {
    /// The most compiled variants held; the least recently used goes first.
    pub capacity: usize,
    /// Worker threads compiling misses (at least 1).
    pub workers: usize,
    /// The options every variant is compiled with.
    pub options: Options,
    /// The target the keys are for.
    pub target: Target,
}

impl Default for CacheOptions {
    fn default() -> Self {
        CacheOptions {
            capacity: 64,
            workers: 1,
            options: Options::default(),
            target: Target::Wgsl,
        }
    }
}

/// What [`Cache::get`] found.
#[derive(Debug)]
pub enum Lookup<V> {
    /// The variant, compiled.
    Ready(Arc<V>),
    /// A worker is compiling it (or will): draw with a fallback.
    Pending,
    /// Its compile failed; the message says why.
    Failed(Arc<str>),
}

/// Counts since the cache was made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CacheStats {
    /// Lookups that found a compiled variant.
    pub hits: u64,
    /// Lookups that found none and queued a compile.
    pub misses: u64,
    /// Lookups that found the compile under way.
    pub pending: u64,
    /// Variants compiled.
    pub compiled: u64,
    /// Variants evicted.
    pub evicted: u64,
}

/// Builds a variant from a scene and its program (built with the cache's
/// options): the work a worker does.
type Build<V> = dyn Fn(&Scene, ir::Program) -> Result<V, String> + Send + Sync;

enum Entry<V> {
    Pending,
    Ready { value: Arc<V>, used: u64 },
    Failed(Arc<str>),
}

struct State<V> {
    entries: HashMap<VariantKey, Entry<V>>,
    /// Requests not yet taken, newest at the front.
    queue: VecDeque<(VariantKey, Scene, ir::Program)>,
    /// Compiles under way.
    running: usize,
    clock: u64,
    stats: CacheStats,
    shutdown: bool,
}

struct Shared<V> {
    state: Mutex<State<V>>,
    /// Signalled when work is queued, and when a compile finishes.
    changed: Condvar,
    build: Box<Build<V>>,
    capacity: usize,
}

/// A thread-safe, bounded (LRU) cache of compiled variants, compiled on
/// worker threads (see the module docs).
pub struct Cache<V: Send + Sync + 'static> {
    shared: Arc<Shared<V>>,
    workers: Vec<JoinHandle<()>>,
    options: Options,
    target: Target,
}

impl Cache<Compiled> {
    /// A cache of lightc's compiled shaders.
    pub fn compiler(options: CacheOptions) -> Cache<Compiled> {
        let compile = options.options;
        Cache::new(options, move |scene, program| {
            crate::compile_program(scene, &compile, program).map_err(|e| e.to_string())
        })
    }
}

impl<V: Send + Sync + 'static> Cache<V> {
    /// A cache whose workers make each variant with `build`.
    pub fn new(
        options: CacheOptions,
        build: impl Fn(&Scene, ir::Program) -> Result<V, String> + Send + Sync + 'static,
    ) -> Cache<V> {
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                entries: HashMap::new(),
                queue: VecDeque::new(),
                running: 0,
                clock: 0,
                stats: CacheStats::default(),
                shutdown: false,
            }),
            changed: Condvar::new(),
            build: Box::new(build),
            capacity: options.capacity.max(1),
        });
        let workers = (0..options.workers.max(1))
            .map(|i| {
                let shared = Arc::clone(&shared);
                std::thread::Builder::new()
                    .name(format!("lightc-cache-{i}"))
                    .spawn(move || work(&shared))
                    .expect("spawning a cache worker")
            })
            .collect();
        Cache {
            shared,
            workers,
            options: options.options,
            target: options.target,
        }
    }

    /// The key of `scene` for this cache, and its program.
    pub fn key(&self, scene: &Scene) -> (VariantKey, ir::Program) {
        let program = crate::build_program(scene, &self.options);
        let key = VariantKey::of_program(scene, &program, &self.options, self.target);
        (key, program)
    }

    /// The variant for `scene`, at once: compiled, or queued for a worker.
    pub fn get(&self, scene: &Scene) -> Lookup<V> {
        let (key, program) = self.key(scene);
        let mut state = self.lock();
        if let Some(found) = lookup(&mut state, &key) {
            return found;
        }
        state.stats.misses += 1;
        state.entries.insert(key, Entry::Pending);
        state.queue.push_front((key, scene.clone(), program));
        drop(state);
        self.shared.changed.notify_one();
        Lookup::Pending
    }

    /// The variant for `key` if it is compiled (or why not), without
    /// queueing anything: `None` for a key never asked for, or evicted.
    pub fn get_key(&self, key: &VariantKey) -> Option<Lookup<V>> {
        lookup(&mut self.lock(), key)
    }

    /// [`Cache::get`], or `fallback` while the variant is not ready.
    pub fn get_or(&self, scene: &Scene, fallback: &Arc<V>) -> Arc<V> {
        match self.get(scene) {
            Lookup::Ready(v) => v,
            Lookup::Pending | Lookup::Failed(_) => Arc::clone(fallback),
        }
    }

    /// Blocks until no compile is queued or under way (for tests, benches
    /// and warm-up; a frame loop never calls it).
    pub fn wait_idle(&self) {
        let mut state = self.lock();
        while !state.queue.is_empty() || state.running > 0 {
            state = self
                .shared
                .changed
                .wait(state)
                .unwrap_or_else(|e| e.into_inner());
        }
    }

    /// How many compiled variants it holds.
    pub fn len(&self) -> usize {
        let state = self.lock();
        state
            .entries
            .values()
            .filter(|e| matches!(e, Entry::Ready { .. }))
            .count()
    }

    /// Whether it holds no compiled variant.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The counts so far.
    pub fn stats(&self) -> CacheStats {
        self.lock().stats
    }

    fn lock(&self) -> MutexGuard<'_, State<V>> {
        self.shared.lock()
    }
}

impl<V> Shared<V> {
    fn lock(&self) -> MutexGuard<'_, State<V>> {
        // A panic in `build` is caught in `work`; no lock is poisoned
        // mid-update, so the state is whole.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The lookup of a known key, counted and marked used.
fn lookup<V>(state: &mut State<V>, key: &VariantKey) -> Option<Lookup<V>> {
    state.clock += 1;
    let now = state.clock;
    let found = match state.entries.get_mut(key)? {
        Entry::Ready { value, used } => {
            *used = now;
            Lookup::Ready(Arc::clone(value))
        }
        Entry::Pending => Lookup::Pending,
        Entry::Failed(e) => Lookup::Failed(Arc::clone(e)),
    };
    match found {
        Lookup::Ready(_) => state.stats.hits += 1,
        Lookup::Pending => state.stats.pending += 1,
        Lookup::Failed(_) => {}
    }
    Some(found)
}

/// A worker: takes the newest request, builds it outside the lock, stores
/// it and evicts down to the capacity.
fn work<V>(shared: &Shared<V>) {
    let mut state = shared.lock();
    loop {
        if state.shutdown {
            return;
        }
        let Some((key, scene, program)) = state.queue.pop_front() else {
            state = shared
                .changed
                .wait(state)
                .unwrap_or_else(|e| e.into_inner());
            continue;
        };
        state.running += 1;
        drop(state);
        let built = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            (shared.build)(&scene, program)
        }))
        .unwrap_or_else(|_| Err("the compile panicked (a lightc bug)".into()));
        state = shared.lock();
        state.running -= 1;
        state.clock += 1;
        let entry = match built {
            Ok(value) => {
                state.stats.compiled += 1;
                Entry::Ready {
                    value: Arc::new(value),
                    used: state.clock,
                }
            }
            Err(e) => Entry::Failed(e.into()),
        };
        state.entries.insert(key, entry);
        evict(&mut state, shared.capacity);
        shared.changed.notify_all();
    }
}

/// Drops the least recently used compiled variants beyond `capacity`.
fn evict<V>(state: &mut State<V>, capacity: usize) {
    loop {
        let ready = state.entries.iter().filter_map(|(k, e)| match e {
            Entry::Ready { used, .. } => Some((*used, *k)),
            _ => None,
        });
        let (count, oldest) = ready.fold((0, None), |(n, old), (used, k)| {
            let old = match old {
                Some((u, _)) if u <= used => old,
                _ => Some((used, k)),
            };
            (n + 1, old)
        });
        match oldest {
            Some((_, key)) if count > capacity => {
                state.entries.remove(&key);
                state.stats.evicted += 1;
            }
            _ => return,
        }
    }
}

impl<V: Send + Sync + 'static> Drop for Cache<V> {
    /// Stops the workers after the compiles under way (queued ones are dropped).
    fn drop(&mut self) {
        self.lock().shutdown = true;
        self.shared.changed.notify_all();
        for worker in self.workers.drain(..) {
            let _ = worker.join();
        }
    }
}

impl<V: Send + Sync + 'static> std::fmt::Debug for Cache<V> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Cache")
            .field("target", &self.target)
            .field("stats", &self.stats())
            .finish_non_exhaustive()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Scenes that differ in a constant, so in their code.
    fn scene(n: usize) -> Scene {
        let mut scene = Scene::default();
        scene.front.diffuse[0] = 0.1 * n as f64;
        scene
    }

    #[test]
    fn a_miss_is_pending_then_ready() {
        let cache = Cache::compiler(CacheOptions::default());
        assert!(matches!(cache.get(&scene(1)), Lookup::Pending));
        cache.wait_idle();
        let Lookup::Ready(compiled) = cache.get(&scene(1)) else {
            panic!("compiled by now");
        };
        assert!(compiled.wgsl().unwrap().contains("fn fs_main"));
        let stats = cache.stats();
        assert_eq!((stats.misses, stats.hits, stats.compiled), (1, 1, 1));
    }

    #[test]
    fn least_recently_used_goes_first() {
        let cache = Cache::compiler(CacheOptions {
            capacity: 2,
            ..CacheOptions::default()
        });
        for n in [1, 2] {
            cache.get(&scene(n));
            cache.wait_idle();
        }
        // 1 is used again, so 2 is the one to go when 3 arrives.
        assert!(matches!(cache.get(&scene(1)), Lookup::Ready(_)));
        cache.get(&scene(3));
        cache.wait_idle();
        assert_eq!(cache.len(), 2);
        assert!(matches!(cache.get(&scene(1)), Lookup::Ready(_)));
        assert!(matches!(cache.get(&scene(3)), Lookup::Ready(_)));
        let (key, _) = cache.key(&scene(2));
        assert!(cache.get_key(&key).is_none());
        assert_eq!(cache.stats().evicted, 1);
    }

    #[test]
    fn many_threads_share_one_cache_and_compile_each_key_once() {
        let cache = Cache::compiler(CacheOptions {
            workers: 2,
            ..CacheOptions::default()
        });
        std::thread::scope(|scope| {
            for t in 0..4 {
                let cache = &cache;
                scope.spawn(move || {
                    for i in 0..40 {
                        cache.get(&scene((i + t) % 5));
                    }
                });
            }
        });
        cache.wait_idle();
        assert_eq!(cache.stats().compiled, 5);
        for n in 0..5 {
            assert!(matches!(cache.get(&scene(n)), Lookup::Ready(_)));
        }
    }

    #[test]
    fn a_failed_build_is_reported_not_retried() {
        let cache: Cache<()> = Cache::new(CacheOptions::default(), |_, _| Err("no".into()));
        cache.get(&scene(1));
        cache.wait_idle();
        assert!(matches!(cache.get(&scene(1)), Lookup::Failed(e) if &*e == "no"));
        assert_eq!(cache.stats().misses, 1);
    }

    #[test]
    fn get_or_gives_the_fallback_while_pending() {
        let gate = Arc::new(Mutex::new(()));
        let held = gate.lock().unwrap();
        let inside = Arc::clone(&gate);
        let cache: Cache<u32> = Cache::new(CacheOptions::default(), move |_, _| {
            let _wait = inside.lock().unwrap();
            Ok(1)
        });
        let fallback = Arc::new(0);
        assert_eq!(*cache.get_or(&scene(1), &fallback), 0);
        assert_eq!(*cache.get_or(&scene(1), &fallback), 0);
        drop(held);
        cache.wait_idle();
        assert_eq!(*cache.get_or(&scene(1), &fallback), 1);
    }
}
