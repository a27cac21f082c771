//! A long-run fuzz harness that builds and runs on stable Rust with `cargo test`.
//!
//! Why not cargo-fuzz or bolero: cargo-fuzz needs a nightly toolchain (`-Z sanitizer`), and
//! bolero's coverage-guided engines run through `cargo bolero`, which needs nightly too
//! (without it `bolero::check!` is a plain random test, which this is, without a new
//! dependency). So this is a seeded mutation fuzzer: every input comes from
//! `ChaCha8(seed, iteration)` (the generator the crate already uses), starting from the
//! bundled scenes and map files (`python/apfplan/scenarios`) or from random structure, with
//! mutations aimed at the parsers (numbers swapped for extreme or non-finite ones, lines
//! deleted, duplicated, swapped and spliced between files, characters of YAML syntax
//! inserted, the text truncated). Any failing input is written to `target/fuzz-findings/`
//! and can be replayed with `FUZZ_REPLAY=path cargo test -p apfplan --test fuzz`.
//!
//! Two targets, run side by side:
//!
//! * `fuzz_scenarios`: scenario text → parse + validate → plan with every preset at a small
//!   `max_steps`; no panic, every input finished within the per-input limit (a watchdog
//!   aborts the run and keeps the input otherwise), no NaN/inf in any output (path, lengths,
//!   clearance, escapes, collision, guide), a status of the catalogue, one-line errors in
//!   apfplan's words.
//! * `fuzz_maps`: PGM/PNG bytes, ROS map YAML, MovingAI `.map` and `.scen` → no panic,
//!   bounded time, and (through the scenario `map:` section) a grid within the size limits.
//!
//! Settings (environment): `FUZZ_SECONDS` (per target; default 3, so `cargo test` stays
//! quick; `make fuzz FUZZ_SECONDS=600` is the long run), `FUZZ_SEED` (default 1),
//! `FUZZ_INPUT_SECONDS` (per-input limit, default 30), `FUZZ_REPLAY` (run one saved input).

use apfplan::map::{decode_image, parse_movingai_map, parse_ros_yaml, parse_scen, ros_occupancy};
use apfplan::planner::{plan, PlanResult, Preset};
use apfplan::scenario::MemoryFiles;
use apfplan::{geometry::Vec2, Scenario};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The test binary's allocator counts the live bytes of each fuzzing thread: "bounded
/// memory" is checked, not hoped for. Past the limit (`FUZZ_MEMORY_MB`, default 2048, per
/// target) an allocation is refused: it names its target in [`OVER`] and waits for that
/// target's watchdog, which keeps the input and aborts.
struct Counting;

static LIMIT: AtomicUsize = AtomicUsize::new(usize::MAX);
/// The target (1: scenarios, 2: maps) whose thread went over the limit; 0: none.
static OVER: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// This thread's target (0: not a fuzzing thread) and its live bytes.
    static MINE: Cell<(usize, isize)> = const { Cell::new((0, 0)) };
}

impl Counting {
    fn admit(size: usize) -> bool {
        MINE.try_with(|m| {
            let (target, live) = m.get();
            if target == 0 {
                return true;
            }
            let now = live.saturating_add(size as isize);
            if now.max(0) as usize > LIMIT.load(Ordering::Relaxed) {
                OVER.store(target, Ordering::SeqCst);
                // The watchdog polls every 200 ms; give it the time to keep the input.
                std::thread::sleep(Duration::from_secs(5));
                return false;
            }
            PEAK.fetch_max(now.max(0) as usize, Ordering::Relaxed);
            m.set((target, now));
            true
        })
        .unwrap_or(true)
    }

    fn release(size: usize) {
        let _ = MINE.try_with(|m| {
            let (target, live) = m.get();
            if target != 0 {
                m.set((target, live - size as isize));
            }
        });
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !Counting::admit(layout.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !Counting::admit(layout.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        Counting::release(layout.size());
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() && !Counting::admit(new_size - layout.size()) {
            return std::ptr::null_mut();
        }
        let out = unsafe { System.realloc(ptr, layout, new_size) };
        if out.is_null() {
            if new_size > layout.size() {
                Counting::release(new_size - layout.size());
            }
        } else if new_size < layout.size() {
            Counting::release(layout.size() - new_size);
        }
        out
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const SCENES: [&str; 10] = [
    include_str!("../../../python/apfplan/scenarios/crossing.yaml"),
    include_str!("../../../python/apfplan/scenarios/gnron.yaml"),
    include_str!("../../../python/apfplan/scenarios/head-on.yaml"),
    include_str!("../../../python/apfplan/scenarios/narrow-gap.yaml"),
    include_str!("../../../python/apfplan/scenarios/paper-fig2.yaml"),
    include_str!("../../../python/apfplan/scenarios/paper-fig3.yaml"),
    include_str!("../../../python/apfplan/scenarios/paper-fig4.yaml"),
    include_str!("../../../python/apfplan/scenarios/symmetric-pair.yaml"),
    include_str!("../../../python/apfplan/scenarios/u-trap.yaml"),
    include_str!("../../../python/apfplan/scenarios/maps/office-map.yaml"),
];
const OFFICE_YAML: &str = include_str!("../../../python/apfplan/scenarios/maps/office.yaml");
const OFFICE_PGM: &[u8] = include_bytes!("../../../python/apfplan/scenarios/maps/office.pgm");
const ROOMS_MAP: &str = include_str!("../../../python/apfplan/scenarios/maps/rooms-64.map");
const ROOMS_SCEN: &str = include_str!("../../../python/apfplan/scenarios/maps/rooms-64.map.scen");

/// Steps per plan: enough to reach the escapes, small enough for many inputs a second.
const MAX_STEPS: usize = 120;

fn env_f64(name: &str, default: f64) -> f64 {
    std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

fn findings_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fuzz-findings")
}

/// Keep a failing input; the path is returned for the failure message.
fn save(target: &str, kind: &str, input: &[u8]) -> PathBuf {
    let dir = findings_dir();
    let _ = std::fs::create_dir_all(&dir);
    let hash = input.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3));
    let path = dir.join(format!("{target}-{kind}-{hash:016x}.txt"));
    let _ = std::fs::write(&path, input);
    path
}

/// The input being checked, with its start.
type Current = Arc<Mutex<Option<(Instant, Vec<u8>)>>>;

/// Aborts the process (keeping the input) when one input runs past the per-input limit.
struct Watchdog {
    current: Current,
}

impl Watchdog {
    fn new(target: &'static str, id: usize, limit: Duration) -> Self {
        let current: Current = Arc::new(Mutex::new(None));
        let watched = Arc::clone(&current);
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(200));
            let guard = watched.lock().unwrap_or_else(|e| e.into_inner());
            if let Some((_, input)) = guard.as_ref().filter(|_| OVER.load(Ordering::SeqCst) == id) {
                let path = save(target, "memory", input);
                eprintln!("fuzz {target}: an input may have gone over {} MiB; kept in {}", LIMIT.load(Ordering::Relaxed) >> 20, path.display());
                std::process::abort();
            }
            if let Some((start, input)) = guard.as_ref() {
                if start.elapsed() > limit {
                    let path = save(target, "hang", input);
                    eprintln!("fuzz {target}: an input ran over {limit:?}; kept in {}", path.display());
                    std::process::abort();
                }
            }
        });
        Watchdog { current }
    }

    fn start(&self, input: &[u8]) {
        *self.current.lock().unwrap_or_else(|e| e.into_inner()) = Some((Instant::now(), input.to_vec()));
    }

    fn stop(&self) {
        *self.current.lock().unwrap_or_else(|e| e.into_inner()) = None;
    }
}

/// Runs `check` on inputs from `generate` until the time is up (or once on `FUZZ_REPLAY`);
/// panics with the kept input's path on the first failure.
fn run(target: &'static str, generate: impl Fn(&mut ChaCha8Rng) -> Vec<u8>, check: impl Fn(&[u8]) -> Result<(), String>) {
    let seconds = env_f64("FUZZ_SECONDS", 3.0);
    LIMIT.store((env_f64("FUZZ_MEMORY_MB", 2048.0) as usize) << 20, Ordering::Relaxed);
    let seed = env_f64("FUZZ_SEED", 1.0) as u64;
    let id = if target == "scenarios" { 1 } else { 2 };
    let watchdog = Watchdog::new(target, id, Duration::from_secs_f64(env_f64("FUZZ_INPUT_SECONDS", 30.0)));
    MINE.with(|m| m.set((id, 0)));
    if let Ok(path) = std::env::var("FUZZ_REPLAY") {
        let input = std::fs::read(&path).expect("FUZZ_REPLAY: a readable file");
        if let Err(e) = catch_unwind(AssertUnwindSafe(|| check(&input))).unwrap_or_else(|_| Err("panic".into())) {
            panic!("{target}: {path}: {e}");
        }
        return;
    }
    let start = Instant::now();
    let mut executions = 0u64;
    let mut slowest = Duration::ZERO;
    while start.elapsed().as_secs_f64() < seconds {
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ executions);
        let input = generate(&mut rng);
        watchdog.start(&input);
        let t = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| check(&input)));
        slowest = slowest.max(t.elapsed());
        watchdog.stop();
        executions += 1;
        let failure = match outcome {
            Ok(Ok(())) => continue,
            Ok(Err(e)) => ("bad-output", e),
            Err(p) => ("panic", p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default()),
        };
        let path = save(target, failure.0, &input);
        panic!("fuzz {target}: {} after {executions} executions: {}\n  input kept in {}", failure.0, failure.1, path.display());
    }
    let secs = start.elapsed().as_secs_f64();
    eprintln!(
        "fuzz {target}: {executions} executions in {secs:.1} s ({:.0}/s), slowest input {:.3} s, seed {seed}",
        executions as f64 / secs,
        slowest.as_secs_f64()
    );
}

// ------------------------------------------------------------------------------------------
// Generation and mutation
// ------------------------------------------------------------------------------------------

const EXTREMES: [&str; 24] = [
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e-300",
    "5e-324",
    "1e300",
    "-1e300",
    "1.7976931348623157e308",
    "1e20",
    "-1e20",
    "1e9",
    "4294967296",
    "18446744073709551616",
    "9007199254740993",
    ".nan",
    ".inf",
    "-.inf",
    "1e-9",
    "360",
    "-720",
    "1e6",
    "3",
];

const SYNTAX: [&str; 20] = ["{", "}", "[", "]", ",", ":", "- ", "&a ", "*a", "!!str ", "|", ">", "'", "\"", "#", "\n", "  ", "\t", "~", "<<: "];

const KEYS: [&str; 18] = [
    "time_step: 0.0001",
    "time_step: 1e9",
    "planner: {preset: paper}",
    "planner: {step: 1e-12}",
    "planner: {max_steps: 0}",
    "  motion: {kind: spin, angular_velocity: 1e7}",
    "  motion: {kind: orbit, center: [0, 0], angular_speed: 1e9}",
    "  motion: {kind: linear, velocity: [1e12, -3e11], bounce: true}",
    "  motion: {kind: waypoints, points: [[0, 0], [0, 0]], speed: 5}",
    "  motion: {kind: trajectory, samples: [[0, 0, 0], [1e-300, 1e12, 0]]}",
    "  motion: {kind: trajectory, samples: [[-1e12, 0, 0], [1e12, 1, 1]], outside: hold}",
    "  - {shape: circle, center: [50, 50], radius: 1e-9}",
    "  - {shape: polygon, vertices: [[0, 0], [1e300, 0], [0, 1e300]]}",
    "  - {shape: rectangle, center: [10, 10], size: [0, 0]}",
    "  - {shape: triangle, vertices: [[0, 0], [1, 1], [2, 2]]}",
    "map: {rows: ['..@', '@..'], resolution: 1e-6}",
    "map: {file: office.yaml}",
    "map: {file: rooms-64.map, resolution: 0.5}",
];

fn pick<'a, T>(rng: &mut ChaCha8Rng, items: &'a [T]) -> &'a T {
    &items[rng.random_range(0..items.len())]
}

/// A number: usually ordinary, sometimes extreme.
fn number(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> String {
    if rng.random_bool(0.08) {
        pick(rng, &EXTREMES).to_string()
    } else {
        format!("{}", (lo + (hi - lo) * rng.random::<f64>() * 100.0).round() / 100.0)
    }
}

fn point(rng: &mut ChaCha8Rng, s: f64) -> String {
    format!("[{}, {}]", number(rng, 0.0, s), number(rng, 0.0, s))
}

/// A random scenario of the right structure (workspace, robot, obstacles with motions, a
/// planner section).
fn random_scene(rng: &mut ChaCha8Rng) -> String {
    let s = [10.0, 100.0, 1000.0][rng.random_range(0..3)];
    let mut t = format!("version: 1\nworkspace: {{bounds: [[0, 0], [{s}, {}]], walls: {}}}\n", number(rng, s * 0.5, s), rng.random_bool(0.3));
    if rng.random_bool(0.5) {
        t += &format!("time_step: {}\n", number(rng, 0.01, 2.0));
    }
    t += &format!("robot: {{start: {}, goal: {}, radius: {}}}\n", point(rng, s), point(rng, s), number(rng, 0.0, s * 0.02));
    if rng.random_bool(0.3) {
        t += &format!(
            "planner: {{step: {}, repulsive: {{influence: {}}}, goal_tolerance: {}}}\n",
            number(rng, s * 0.001, s * 0.05),
            number(rng, s * 0.01, s * 0.3),
            number(rng, s * 0.001, s * 0.02)
        );
    }
    t += "obstacles:\n";
    for _ in 0..rng.random_range(0..7) {
        let shape = match rng.random_range(0..4) {
            0 => format!("shape: circle, center: {}, radius: {}", point(rng, s), number(rng, 0.0, s * 0.1)),
            1 => format!(
                "shape: rectangle, center: {}, size: [{}, {}], angle: {}",
                point(rng, s),
                number(rng, 0.0, s * 0.2),
                number(rng, 0.0, s * 0.2),
                number(rng, -180.0, 180.0)
            ),
            2 => format!("shape: triangle, vertices: [{}, {}, {}]", point(rng, s), point(rng, s), point(rng, s)),
            _ => {
                let n = rng.random_range(3..8);
                let c = (s * rng.random::<f64>(), s * rng.random::<f64>());
                let vs: Vec<String> = (0..n)
                    .map(|k| {
                        let a = k as f64 / n as f64 * std::f64::consts::TAU;
                        let r = s * 0.05 * (0.5 + rng.random::<f64>());
                        format!("[{:.3}, {:.3}]", c.0 + r * a.cos(), c.1 + r * a.sin())
                    })
                    .collect();
                format!("shape: polygon, vertices: [{}]", vs.join(", "))
            }
        };
        let motion = match rng.random_range(0..6) {
            0 => {
                format!(", motion: {{kind: linear, velocity: [{}, {}], bounce: {}}}", number(rng, -50.0, 50.0), number(rng, -50.0, 50.0), rng.random_bool(0.7))
            }
            1 => format!(
                ", motion: {{kind: orbit, center: {}, angular_speed: {}, angular_velocity: {}}}",
                point(rng, s),
                number(rng, -720.0, 720.0),
                number(rng, -90.0, 90.0)
            ),
            2 => format!(", motion: {{kind: spin, angular_velocity: {}}}", number(rng, -30000.0, 30000.0)),
            3 => format!(
                ", motion: {{kind: waypoints, points: [[0, 0], {}, {}], speed: {}, mode: {}}}",
                point(rng, s * 0.2),
                point(rng, s * 0.2),
                number(rng, 0.0, 200.0),
                pick(rng, &["loop", "pingpong"])
            ),
            4 => {
                // A recorded trajectory: a few samples at increasing times near the obstacle.
                let mut tk = number(rng, -5.0, 5.0).parse::<f64>().unwrap_or(0.0);
                let samples: Vec<String> = (0..rng.random_range(1..6))
                    .map(|_| {
                        tk += 0.01 + 3.0 * rng.random::<f64>();
                        format!("[{tk}, {:.3}, {:.3}]", s * rng.random::<f64>(), s * rng.random::<f64>())
                    })
                    .collect();
                format!(", motion: {{kind: trajectory, samples: [{}], outside: {}}}", samples.join(", "), pick(rng, &["absent", "hold"]))
            }
            _ => String::new(),
        };
        t += &format!("  - {{{shape}{motion}}}\n");
    }
    t
}

/// One mutation of the text (kept valid UTF-8 by working on lines and whole characters).
fn mutate(rng: &mut ChaCha8Rng, text: &mut String) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    let n = lines.len();
    match rng.random_range(0..9) {
        // A number replaced by an extreme value.
        0 | 1 => {
            let i = rng.random_range(0..n);
            let l = &lines[i];
            let starts: Vec<usize> =
                l.char_indices().filter(|&(k, c)| c.is_ascii_digit() && (k == 0 || !l.as_bytes()[k - 1].is_ascii_digit())).map(|(k, _)| k).collect();
            if let Some(&k) = starts.get(rng.random_range(0..starts.len().max(1))) {
                let end = l[k..].find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e')).map_or(l.len(), |e| k + e);
                lines[i] = format!("{}{}{}", &l[..k], pick(rng, &EXTREMES), &l[end..]);
            }
        }
        2 => {
            lines.remove(rng.random_range(0..n));
        }
        3 => {
            let i = rng.random_range(0..n);
            let l = lines[i].clone();
            for _ in 0..rng.random_range(1..4) {
                lines.insert(i, l.clone());
            }
        }
        4 => {
            let (i, j) = (rng.random_range(0..n), rng.random_range(0..n));
            lines.swap(i, j);
        }
        // A line from another file, or a known key.
        5 => {
            let other = if rng.random_bool(0.5) { pick(rng, &SCENES).to_string() } else { pick(rng, &KEYS).to_string() };
            let from: Vec<&str> = other.lines().collect();
            let l = from[rng.random_range(0..from.len())].to_string();
            lines.insert(rng.random_range(0..=n), l);
        }
        // Characters of YAML syntax.
        6 | 7 => {
            let i = rng.random_range(0..n);
            let chars: Vec<char> = lines[i].chars().collect();
            let k = rng.random_range(0..=chars.len());
            let mut l: String = chars[..k].iter().collect();
            if rng.random_bool(0.3) && k < chars.len() {
                l += &chars[k + 1..].iter().collect::<String>();
            } else {
                l += *pick(rng, &SYNTAX);
                l += &chars[k..].iter().collect::<String>();
            }
            lines[i] = l;
        }
        _ => {
            lines.truncate(rng.random_range(0..=n));
        }
    }
    *text = lines.join("\n");
    text.push('\n');
}

fn files() -> MemoryFiles {
    MemoryFiles(
        [("office.yaml", OFFICE_YAML.as_bytes()), ("office.pgm", OFFICE_PGM), ("rooms-64.map", ROOMS_MAP.as_bytes())]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_vec()))
            .collect(),
    )
}

// ------------------------------------------------------------------------------------------
// Target 1: scenarios
// ------------------------------------------------------------------------------------------

fn scenario_input(rng: &mut ChaCha8Rng) -> Vec<u8> {
    let mut text = if rng.random_bool(0.35) { random_scene(rng) } else { pick(rng, &SCENES).to_string() };
    if rng.random_bool(0.15) {
        // As JSON: the same data through the JSON side of the parser.
        if let Ok(v) = apfplan::scenario::from_yaml_str::<serde_json::Value>(&text) {
            text = serde_json::to_string(&v).unwrap_or(text);
        }
    }
    for _ in 0..rng.random_range(0..5) {
        mutate(rng, &mut text);
    }
    text.into_bytes()
}

fn finite_point(p: Vec2) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// Every output of a plan finite.
fn check_plan(sc: &Scenario, r: &PlanResult, preset: Preset) -> Result<(), String> {
    let bad = |what: &str| Err(format!("{preset:?}: {what} (status {})", r.status));
    if r.path.is_empty() || !r.path.iter().all(|&p| finite_point(p)) {
        return bad("a path point is not finite");
    }
    if r.steps > MAX_STEPS + 1 {
        return bad("more steps than max_steps");
    }
    if !r.path_length.is_finite() || !r.final_goal_distance.is_finite() || !r.time_step.is_finite() {
        return bad("a length is not finite");
    }
    // Nothing to be near: the clearance is +inf (and only then).
    let empty = sc.world.obstacles.is_empty() && sc.world.map.is_none() && !sc.world.walls;
    if r.min_clearance.is_nan() || (r.min_clearance.is_infinite() && !(empty && r.min_clearance > 0.0)) {
        return bad(&format!("min_clearance is {}", r.min_clearance));
    }
    if !r.escapes.iter().all(|e| finite_point(e.stall_point) && finite_point(e.target)) {
        return bad("an escape point is not finite");
    }
    if let Some(c) = r.collision {
        if !(finite_point(c.point) && c.time.is_finite()) {
            return bad("the collision is not finite");
        }
    }
    if !r.guide.iter().all(|&p| finite_point(p)) {
        return bad("a guide point is not finite");
    }
    Ok(())
}

/// One line, in apfplan's words (no parser Debug struct).
fn check_message(msg: &str) -> Result<(), String> {
    if msg.contains('\n') || msg.contains("budget breached") || msg.contains("Nodes {") || msg.contains("ChunkType {") {
        return Err(format!("error message not in apfplan's words: {msg:?}"));
    }
    Ok(())
}

fn check_scenario(input: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(input);
    let verbose = std::env::var_os("FUZZ_REPLAY").is_some();
    let t = Instant::now();
    let sc = match Scenario::from_text_with(&text, &files()) {
        Ok(sc) => sc,
        Err(e) => return check_message(&e.to_string()),
    };
    if verbose {
        eprintln!("loaded in {:?}", t.elapsed());
    }
    for preset in Preset::ALL {
        let mut problem = match sc.problem(Some(preset), None) {
            Ok(p) => p,
            Err(e) => {
                check_message(&e.to_string())?;
                continue;
            }
        };
        problem.params.max_steps = problem.params.max_steps.min(MAX_STEPS);
        let t = Instant::now();
        let r = plan(&problem);
        if verbose {
            eprintln!("{preset:?}: {} after {} steps in {:?}, peak {} MiB", r.status, r.steps, t.elapsed(), PEAK.swap(0, Ordering::Relaxed) >> 20);
        }
        check_plan(&sc, &r, preset)?;
    }
    Ok(())
}

#[test]
fn fuzz_scenarios() {
    run("scenarios", scenario_input, check_scenario);
}

// ------------------------------------------------------------------------------------------
// Target 2: map readers
// ------------------------------------------------------------------------------------------

fn png_of(rng: &mut ChaCha8Rng) -> Vec<u8> {
    let (w, h) = (rng.random_range(1..40u32), rng.random_range(1..40u32));
    let (color, channels) =
        *pick(rng, &[(png::ColorType::Grayscale, 1), (png::ColorType::GrayscaleAlpha, 2), (png::ColorType::Rgb, 3), (png::ColorType::Rgba, 4)]);
    let data: Vec<u8> = (0..w * h * channels).map(|_| rng.random()).collect();
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(color);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc.write_header().expect("header");
        wr.write_image_data(&data).expect("data");
    }
    out
}

fn pgm_of(rng: &mut ChaCha8Rng) -> Vec<u8> {
    let (w, h) = (rng.random_range(0..30usize), rng.random_range(0..30usize));
    let maxval = *pick(rng, &[1u32, 255, 256, 65535, 0, 70000]);
    let ascii = rng.random_bool(0.5);
    let (ws, hs) = if rng.random_bool(0.1) { (pick(rng, &EXTREMES).to_string(), pick(rng, &EXTREMES).to_string()) } else { (w.to_string(), h.to_string()) };
    let mut out = format!("{}\n# comment\n{ws} {hs}\n{maxval}\n", if ascii { "P2" } else { "P5" }).into_bytes();
    let n = (w * h + rng.random_range(0..3)).saturating_sub(1);
    for _ in 0..n {
        let v = rng.random_range(0..=maxval.max(1) + 1);
        if ascii {
            out.extend_from_slice(format!("{v} ").as_bytes());
        } else if maxval < 256 {
            out.push(v as u8);
        } else {
            out.extend_from_slice(&(v as u16).to_be_bytes());
        }
    }
    out
}

/// Bytes mutated at random (flips, insertions, deletions, truncation, a header field
/// replaced by a huge size).
fn mutate_bytes(rng: &mut ChaCha8Rng, b: &mut Vec<u8>) {
    for _ in 0..rng.random_range(0..4) {
        if b.is_empty() {
            return;
        }
        let i = rng.random_range(0..b.len());
        match rng.random_range(0..5) {
            0 => b[i] ^= 1 << rng.random_range(0..8),
            1 => b.insert(i, rng.random()),
            2 => {
                b.remove(i);
            }
            3 => b.truncate(i),
            _ => {
                let len = b.len();
                let at = i.min(len.saturating_sub(4));
                let k = (len - at).min(4);
                let huge = rng.random_range(0..u32::MAX).to_be_bytes();
                b[at..at + k].copy_from_slice(&huge[..k]);
            }
        }
    }
}

fn map_input(rng: &mut ChaCha8Rng) -> Vec<u8> {
    // One tag byte says which reader the rest is for.
    let kind = rng.random_range(0..5u8);
    let mut body = match kind {
        0 => png_of(rng),
        1 => {
            if rng.random_bool(0.3) {
                OFFICE_PGM.to_vec()
            } else {
                pgm_of(rng)
            }
        }
        2 => {
            let mut t = OFFICE_YAML.to_string();
            for _ in 0..rng.random_range(0..4) {
                mutate(rng, &mut t);
            }
            t.into_bytes()
        }
        3 => {
            let mut t = if rng.random_bool(0.5) {
                ROOMS_MAP.to_string()
            } else {
                let (w, h) = (rng.random_range(1..20), rng.random_range(1..20));
                let rows: Vec<String> = (0..h).map(|_| (0..w).map(|_| *pick(rng, &['.', '@', 'T', 'G', 'S', 'W', 'O', 'x'])).collect()).collect();
                format!("type octile\nheight {h}\nwidth {w}\nmap\n{}\n", rows.join("\n"))
            };
            for _ in 0..rng.random_range(0..4) {
                mutate(rng, &mut t);
            }
            t.into_bytes()
        }
        _ => {
            let mut t = ROOMS_SCEN.to_string();
            for _ in 0..rng.random_range(0..4) {
                mutate(rng, &mut t);
            }
            t.into_bytes()
        }
    };
    if kind <= 1 {
        mutate_bytes(rng, &mut body);
    }
    let mut input = vec![kind];
    input.extend(body);
    input
}

fn check_map(input: &[u8]) -> Result<(), String> {
    let Some((&kind, body)) = input.split_first() else { return Ok(()) };
    let text = String::from_utf8_lossy(body);
    match kind {
        0 | 1 => match decode_image(body) {
            Ok(img) => {
                if img.data.len() != img.width * img.height * img.channels {
                    return Err(format!("{} bytes for {} x {} x {}", img.data.len(), img.width, img.height, img.channels));
                }
                // Through a ROS map: the pixel rules and the scenario `map:` section.
                let meta = parse_ros_yaml(OFFICE_YAML).map_err(|e| e.to_string())?;
                let _ = ros_occupancy(&meta, &img, false);
                let fs = MemoryFiles(
                    [("m.yaml".to_string(), OFFICE_YAML.replace("office.pgm", "m.img").into_bytes()), ("m.img".to_string(), body.to_vec())]
                        .into_iter()
                        .collect(),
                );
                let scene = "version: 1\nrobot: {start: [0.5, 0.5], goal: [1.5, 1.5], radius: 0.1}\nmap: {file: m.yaml}\n";
                if let Err(e) = Scenario::from_text_with(scene, &fs) {
                    check_message(&e.to_string())?;
                }
            }
            Err(e) => check_message(&e.to_string())?,
        },
        2 => {
            if let Ok(meta) = parse_ros_yaml(&text) {
                if let Ok(img) = decode_image(OFFICE_PGM) {
                    let cells = ros_occupancy(&meta, &img, true);
                    if cells.len() != img.width * img.height {
                        return Err("ROS occupancy of the wrong size".into());
                    }
                }
                let fs = MemoryFiles([("m.yaml".to_string(), body.to_vec()), ("office.pgm".to_string(), OFFICE_PGM.to_vec())].into_iter().collect());
                let scene = "version: 1\nrobot: {start: [0.5, 0.5], goal: [1.5, 1.5], radius: 0.1}\nmap: {file: m.yaml}\n";
                if let Err(e) = Scenario::from_text_with(scene, &fs) {
                    check_message(&e.to_string())?;
                }
            }
        }
        3 => match parse_movingai_map(&text, 1.0, Vec2::ZERO) {
            Ok(g) => {
                if g.cells().len() != g.width() * g.height() {
                    return Err("MovingAI grid of the wrong size".into());
                }
            }
            Err(e) => check_message(&e.to_string())?,
        },
        _ => {
            if let Err(e) = parse_scen(&text) {
                check_message(&e.to_string())?;
            }
        }
    }
    Ok(())
}

#[test]
fn fuzz_maps() {
    run("maps", map_input, check_map);
}
