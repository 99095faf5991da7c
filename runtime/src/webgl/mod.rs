//! WebGL2 in headless Chromium: a browser's own GLSL ES compiler (ANGLE,
//! here on SwiftShader, so no GPU is needed), with no wgpu in front of it.
//!
//! ```text
//!  &[Job] ─page.rs─▶ page.html (jobs as JSON, runner.js) ─chromium --dump-dom─▶ DOM ─▶ pixels per job and pass
//! ```
//!
//! The page does what `crate::gl` does, in WebGL2's API: each job's two
//! programs (uniform blocks bound to 0, samplers to units by name), its
//! textures (every level in its format, with its map's sampling
//! parameters, `consumer::Texture`), then every pass into an `RGBA32F` framebuffer
//! (`EXT_color_buffer_float`) with a 24-bit depth buffer, read back with
//! `readPixels(RGBA, FLOAT)`: the same `f32`s the wgpu harness reads, so
//! the bounds apply unchanged (no 8-bit rounding to allow for). The
//! runner writes base64 rows into the page, and Chromium's `--dump-dom`
//! prints the page once its script has run. Many jobs share one page and
//! one browser start (about a second).
//!
//! The browser is `chromium-headless-shell` (Debian's package of that
//! name), or the program `LIGHTC_CHROMIUM` names. It runs with
//! `--use-angle=swiftshader --enable-unsafe-swiftshader`, and a fresh
//! profile in a temporary folder.

mod page;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::validate::consumer::{Job, from_gl_rows};

/// The variable naming the browser to run instead of `chromium-headless-shell`.
pub const BROWSER_VAR: &str = "LIGHTC_CHROMIUM";

/// The browser run when [`BROWSER_VAR`] is unset.
pub const DEFAULT_BROWSER: &str = "chromium-headless-shell";

/// How long one page may take before the browser is stopped.
pub const TIMEOUT: Duration = Duration::from_secs(600);

/// A failure of the WebGL2 runner as a whole (a job's own failure is one
/// of [`Outcome::jobs`]).
#[derive(Debug, thiserror::Error)]
pub enum WebGlError {
    /// The browser could not be started.
    #[error(
        "cannot run `{browser}` ({error}): install headless Chromium with `apt-get install -y chromium-headless-shell`, or name a Chromium in {BROWSER_VAR}"
    )]
    NoBrowser {
        /// The program.
        browser: String,
        /// Why not.
        error: String,
    },
    /// Writing the page failed.
    #[error("writing the page {path}: {error}")]
    Io {
        /// The page's path.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
    /// The browser ran but did not run the page to its end.
    #[error("{browser} did not run the page {page}: {what}\n{stderr}")]
    Page {
        /// The program.
        browser: String,
        /// The page's path.
        page: PathBuf,
        /// What went wrong.
        what: String,
        /// The end of the browser's standard error.
        stderr: String,
    },
}

/// What the browser drew.
#[derive(Debug)]
pub struct Outcome {
    /// The context: WebGL version, renderer and the browser's version.
    pub description: String,
    /// Per job, in order: its pixels (one `Vec` per pass, top row first),
    /// or why it failed (a shader that does not compile, a GL error).
    pub jobs: Vec<Result<Vec<Vec<[f32; 4]>>, String>>,
}

/// The browser: `LIGHTC_CHROMIUM`, else `chromium-headless-shell`.
pub fn browser() -> String {
    std::env::var(BROWSER_VAR).unwrap_or_else(|_| DEFAULT_BROWSER.into())
}

/// Whether the browser starts (`--version` succeeds).
pub fn browser_version() -> Result<String, WebGlError> {
    let browser = browser();
    let out = Command::new(&browser)
        .arg("--version")
        .output()
        .map_err(|e| WebGlError::NoBrowser {
            browser: browser.clone(),
            error: e.to_string(),
        })?;
    if !out.status.success() {
        return Err(WebGlError::NoBrowser {
            browser,
            error: format!("`--version` exited with {}", out.status),
        });
    }
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Draws every job in one page in headless Chromium.
pub fn draw(jobs: &[Job]) -> Result<Outcome, WebGlError> {
    let version = browser_version()?;
    let dir = scratch_dir();
    let path = dir.join("page.html");
    let io = |error| WebGlError::Io {
        path: path.clone(),
        error,
    };
    std::fs::create_dir_all(&dir).map_err(io)?;
    std::fs::write(&path, page::page(jobs)).map_err(io)?;
    let result = run_page(&path, &dir.join("profile"));
    let _ = std::fs::remove_dir_all(&dir);
    let (stdout, stderr) = result?;
    let fail = |what: String| WebGlError::Page {
        browser: browser(),
        page: path.clone(),
        what,
        stderr: tail(&stderr, 2000),
    };
    let text = page::result_text(&stdout)
        .ok_or_else(|| fail("the dumped page has no result element".into()))?;
    let mut lines = text.lines();
    let first = lines.next().unwrap_or_default();
    let Some(context) = first.strip_prefix("context ") else {
        return Err(fail(first.to_string()));
    };
    let mut outcome = Outcome {
        description: format!("{context} ({version})"),
        jobs: Vec::with_capacity(jobs.len()),
    };
    let mut done = false;
    let mut current: Option<(usize, Vec<Vec<[f32; 4]>>)> = None;
    let finish = |current: &mut Option<(usize, Vec<Vec<[f32; 4]>>)>, outcome: &mut Outcome| {
        if let Some((_, passes)) = current.take() {
            outcome.jobs.push(Ok(passes));
        }
    };
    for line in lines {
        if line == "done" {
            finish(&mut current, &mut outcome);
            done = true;
            break;
        }
        if let Some(encoded) = line.strip_prefix("pass ") {
            let Some((k, passes)) = current.as_mut() else {
                return Err(fail("a pass outside a job".into()));
            };
            let Some(pass) = jobs[*k].passes.get(passes.len()) else {
                return Err(fail(format!("more passes than job {k} has")));
            };
            let bytes = page::unbase64(encoded)
                .ok_or_else(|| fail(format!("job {k}: a pass that is not base64")))?;
            passes.push(from_gl_rows(&bytes, pass.render.size()));
            continue;
        }
        finish(&mut current, &mut outcome);
        let expected = outcome.jobs.len();
        let rest = line
            .strip_prefix(&format!("job {expected} "))
            .ok_or_else(|| fail(format!("unexpected line `{}`", tail(line, 200))))?;
        if rest == "ok" {
            current = Some((expected, Vec::new()));
        } else if let Some(message) = rest.strip_prefix("error ") {
            outcome.jobs.push(Err(message.to_string()));
        } else {
            return Err(fail(format!("unexpected line `{}`", tail(line, 200))));
        }
    }
    if !done || outcome.jobs.len() != jobs.len() {
        return Err(fail(format!(
            "the runner stopped after {} of {} jobs",
            outcome.jobs.len(),
            jobs.len()
        )));
    }
    Ok(outcome)
}

/// A fresh folder for one page and its browser profile.
fn scratch_dir() -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    std::env::temp_dir().join(format!(
        "lightc-webgl-{}-{}",
        std::process::id(),
        NEXT.fetch_add(1, Ordering::Relaxed)
    ))
}

/// Runs the browser on the page and returns its standard output (the
/// DOM) and error, stopping it after [`TIMEOUT`].
fn run_page(page: &Path, profile: &Path) -> Result<(String, String), WebGlError> {
    let browser = browser();
    let url = format!("file://{}", page.display());
    let mut child = Command::new(&browser)
        .args([
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-gpu-watchdog",
            // Shared memory in /tmp: a container's small /dev/shm cannot
            // then stop a large page.
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--allow-file-access-from-files",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| WebGlError::NoBrowser {
            browser: browser.clone(),
            error: e.to_string(),
        })?;
    // Read both pipes on threads, so a full pipe cannot stall the browser.
    let mut stdout_pipe = child.stdout.take().expect("piped");
    let mut stderr_pipe = child.stderr.take().expect("piped");
    let stdout = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut stdout_pipe, &mut s);
        s
    });
    let stderr = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut stderr_pipe, &mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if start.elapsed() > TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(_) => break None,
        }
    };
    let stdout = String::from_utf8_lossy(&stdout.join().unwrap_or_default()).into_owned();
    let stderr = String::from_utf8_lossy(&stderr.join().unwrap_or_default()).into_owned();
    match status {
        Some(s) if s.success() => Ok((stdout, stderr)),
        other => Err(WebGlError::Page {
            browser,
            page: page.to_path_buf(),
            what: match other {
                Some(s) => format!("it exited with {s}"),
                None => format!("it ran past {} s and was stopped", TIMEOUT.as_secs()),
            },
            stderr: tail(&stderr, 2000),
        }),
    }
}

/// The last `n` bytes of `s` (at a character boundary).
fn tail(s: &str, n: usize) -> String {
    let mut at = s.len().saturating_sub(n);
    while !s.is_char_boundary(at) {
        at += 1;
    }
    s[at..].to_string()
}
