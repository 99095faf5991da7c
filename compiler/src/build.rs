//! The build-script API: specs in, typed Rust bindings in `OUT_DIR` out.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), lightc::build::BuildError> {
//!     lightc::build::Builder::new()
//!         .spec("specs/scene.ron")
//!         .generate()?;
//!     Ok(())
//! }
//! ```
//!
//! and in the crate, `mod scene { include!(concat!(env!("OUT_DIR"), "/scene.rs")); }`.
//!
//! [`Builder::generate`] compiles each spec, writes one module per spec
//! (named after the file stem, or [`Builder::spec_as`]) into `OUT_DIR` and
//! nowhere else, prints `cargo:rerun-if-changed` for every spec and every
//! image file its maps read (`Image("...")`), and writes a
//! file only when its content changed, so an unchanged spec leaves the
//! file's mtime alone and cargo rebuilds nothing. The output holds no
//! timestamps and no absolute paths: it is byte-identical from run to run
//! and from machine to machine. A bad spec fails with the message the CLI
//! prints, file, line, column and caret included; [`BuildError`]'s `Debug`
//! is that message too, so `?` from `main` and `.unwrap()` both show it.
//!
//! `lightc` is the compiler alone (no wgpu, no CLI, no features to turn
//! off): `lightc = { path = "…" }` under `[build-dependencies]` is enough.

use std::fmt;
use std::io::Write as _;
use std::path::{Path, PathBuf};

pub use crate::bindings::{BindingsOptions, Target};
use crate::{Options, Scene, SpecError};

/// Generates typed bindings from specs; see the [module docs](self).
#[derive(Clone, Debug)]
pub struct Builder {
    /// Threads compiling the specs (`Builder::jobs`).
    jobs: usize,
    inputs: Vec<Input>,
    /// `None`: [`Target::defaults`]: WGSL alone with the wgpu items.
    targets: Option<Vec<Target>>,
    out_dir: Option<PathBuf>,
    options: Options,
    wgpu: bool,
    cargo_directives: bool,
}

#[derive(Clone, Debug)]
enum Input {
    File { path: PathBuf, name: Option<String> },
    Scene { name: String, scene: Box<Scene> },
}

impl Default for Builder {
    fn default() -> Self {
        Builder {
            jobs: 1,
            inputs: Vec::new(),
            targets: None,
            out_dir: None,
            options: Options::default(),
            wgpu: true,
            cargo_directives: true,
        }
    }
}

/// A failure of [`Builder::generate`].
///
/// `Display` is the whole message with one `error:` prefix. `Debug` is the
/// same text without that prefix: a build script that returns the error
/// from `main` gets Rust's own `Error: ` in front of it (one prefix, not
/// `Error: error:`), and `.unwrap()` shows the message after its own words.
#[derive(thiserror::Error)]
pub enum BuildError {
    /// Neither `OUT_DIR` (which cargo sets for build scripts) nor
    /// [`Builder::out_dir`] says where to write.
    #[error(
        "error: OUT_DIR is not set: run lightc::build from a build script, or give Builder::out_dir"
    )]
    NoOutDir,
    /// A module name cannot be a file name, or two specs share one.
    #[error("error: bad module name `{name}`: {reason}")]
    BadName {
        /// The name.
        name: String,
        /// Why it is refused.
        reason: &'static str,
    },
    /// A spec is invalid: the rendered message, as the CLI prints it.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// Compiling or emitting failed: a target the scene's tier cannot be
    /// compiled to (`accuracy: Half` and GLSL), or a lightc bug, reported
    /// rather than panicking.
    #[error("{}", compile_message(name, source))]
    Compile {
        /// The module being generated.
        name: String,
        /// What failed.
        source: crate::Error,
    },
    /// A file could not be read or written.
    #[error("error: cannot write {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl fmt::Debug for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let message = self.to_string();
        f.write_str(message.strip_prefix("error: ").unwrap_or(&message))
    }
}

/// The message of [`BuildError::Compile`]: the user's error for a target
/// the tier cannot be compiled to, an internal error otherwise.
fn compile_message(name: &str, source: &crate::Error) -> String {
    match source {
        crate::Error::Emit(unsupported @ crate::EmitError::Unsupported { .. }) => {
            format!("error: in `{name}`: {unsupported}")
        }
        other => format!("error: internal compiler error in `{name}`, please report it: {other}"),
    }
}

/// One generated module.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedModule {
    /// Its name: the spec's file stem, or the name given.
    pub name: String,
    /// The file: `OUT_DIR/NAME.rs`.
    pub path: PathBuf,
    /// Whether this run wrote it (false when it already held this text).
    pub written: bool,
}

/// What [`Builder::generate`] did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Generated {
    /// The modules, in the order the specs were given.
    pub modules: Vec<GeneratedModule>,
    /// The paths given `cargo:rerun-if-changed`, in order (printed unless
    /// [`Builder::cargo_directives`] turned that off): every spec, then
    /// the image files each one's maps read.
    pub rerun_if_changed: Vec<PathBuf>,
}

impl Generated {
    /// The file of the module called `name`.
    pub fn path(&self, name: &str) -> Option<&Path> {
        self.modules
            .iter()
            .find(|m| m.name == name)
            .map(|m| m.path.as_path())
    }
}

impl Builder {
    /// A builder with no specs, WGSL alone, the wgpu items on, and output
    /// to `OUT_DIR`.
    pub fn new() -> Builder {
        Builder::default()
    }

    /// Adds a spec; its module is named after the file stem
    /// (`specs/animated_lights.ron` → `animated_lights.rs`). A relative path
    /// is relative to the current directory, which for a build script is the
    /// package's root.
    pub fn spec(mut self, path: impl AsRef<Path>) -> Builder {
        self.inputs.push(Input::File {
            path: path.as_ref().to_path_buf(),
            name: None,
        });
        self
    }

    /// Adds a spec whose module is called `name` (`NAME.rs`).
    pub fn spec_as(mut self, path: impl AsRef<Path>, name: &str) -> Builder {
        self.inputs.push(Input::File {
            path: path.as_ref().to_path_buf(),
            name: Some(name.to_owned()),
        });
        self
    }

    /// Adds a scene built in code (already checked, as every [`Scene`] from
    /// `lightc::spec` is); there is no file to watch.
    pub fn scene(mut self, name: &str, scene: Scene) -> Builder {
        self.inputs.push(Input::Scene {
            name: name.to_owned(),
            scene: Box::new(scene),
        });
        self
    }

    /// The shaders each module embeds (default: WGSL alone with the wgpu
    /// items, which is what a wgpu program uses; without them
    /// [`Target::DEFAULT`], less GLSL for a spec in the `Half` tier:
    /// [`Target::defaults`]).
    pub fn targets(mut self, targets: &[Target]) -> Builder {
        self.targets = Some(targets.to_vec());
        self
    }

    /// Whether to generate the wgpu items (default: yes); without them the
    /// generated code needs only bytemuck and glam.
    pub fn wgpu(mut self, wgpu: bool) -> Builder {
        self.wgpu = wgpu;
        self
    }

    /// The compile options (SPIR-V's y flip, the specialisation level,
    /// the form).
    pub fn options(mut self, options: Options) -> Builder {
        self.options = options;
        self
    }

    /// Whole shaders (the default), or the module form: the lighting as
    /// WGSL functions for a renderer's own shaders (`docs/abi.md`).
    pub fn form(mut self, form: crate::abi::Form) -> Builder {
        self.options.form = form;
        self
    }

    /// Compiles the specs on `jobs` threads (default 1; `0` means one per
    /// core). The output is the same bytes at any count
    /// ([`crate::batch`]).
    pub fn jobs(mut self, jobs: usize) -> Builder {
        self.jobs = if jobs == 0 {
            crate::batch::available_jobs()
        } else {
            jobs
        };
        self
    }

    /// Writes into `dir` instead of `OUT_DIR` (for tests, or a tool that is
    /// not a build script). It is created if missing.
    pub fn out_dir(mut self, dir: impl AsRef<Path>) -> Builder {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Whether to print `cargo:rerun-if-changed` lines to stdout (default:
    /// yes, as a build script must). [`Generated::rerun_if_changed`] lists
    /// them either way.
    pub fn cargo_directives(mut self, print: bool) -> Builder {
        self.cargo_directives = print;
        self
    }

    /// Prints `cargo:rerun-if-changed` for each path, when asked to.
    fn print_rerun(&self, paths: &[PathBuf]) {
        if !self.cargo_directives {
            return;
        }
        let mut stdout = std::io::stdout().lock();
        for path in paths {
            // A path with a newline cannot be said to cargo; it is watched
            // through the package's own change tracking instead.
            let text = path.display().to_string();
            if !text.contains('\n') {
                let _ = writeln!(stdout, "cargo:rerun-if-changed={text}");
            }
        }
    }

    /// Compiles every spec and writes its module; see the [module docs](self).
    ///
    /// The `rerun-if-changed` lines are printed first, for every spec, so
    /// that cargo reruns the script once a bad spec is fixed. Nothing is
    /// written unless every spec compiles.
    pub fn generate(&self) -> Result<Generated, BuildError> {
        let out_dir = match &self.out_dir {
            Some(dir) => dir.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(BuildError::NoOutDir)?,
        };

        let mut rerun_if_changed: Vec<PathBuf> = self
            .inputs
            .iter()
            .filter_map(|input| match input {
                Input::File { path, .. } => Some(path.clone()),
                Input::Scene { .. } => None,
            })
            .collect();
        self.print_rerun(&rerun_if_changed);

        let mut loaded: Vec<(String, Scene, Option<String>)> = Vec::new();
        for input in &self.inputs {
            let (name, scene, source_name) = match input {
                Input::File { path, name } => {
                    let name = match name {
                        Some(name) => name.clone(),
                        None => path
                            .file_stem()
                            .map(|s| s.to_string_lossy().into_owned())
                            .unwrap_or_default(),
                    };
                    let scene = crate::spec::load(path)?;
                    let source_name = path.file_name().map(|n| n.to_string_lossy().into_owned());
                    (name, scene, source_name)
                }
                Input::Scene { name, scene } => (name.clone(), (**scene).clone(), None),
            };
            // The maps' image files are inputs too.
            let images: Vec<PathBuf> = scene
                .textures
                .files()
                .into_iter()
                .map(|f| f.resolved.clone())
                .filter(|p| !rerun_if_changed.contains(p))
                .collect();
            self.print_rerun(&images);
            rerun_if_changed.extend(images);
            check_name(&name)?;
            if loaded.iter().any(|(n, _, _)| *n == name) {
                return Err(BuildError::BadName {
                    name,
                    reason: "two specs generate a module of this name; give one another with spec_as",
                });
            }
            loaded.push((name, scene, source_name));
        }
        // The compiles, on `jobs` threads; the first error in input order wins.
        let outputs = crate::batch::map(&loaded, self.jobs, |(name, scene, source_name)| {
            let internal = |source: crate::Error| BuildError::Compile {
                name: name.clone(),
                source,
            };
            let compiled = crate::compile(scene, &self.options).map_err(internal)?;
            let options = BindingsOptions {
                wgpu: self.wgpu,
                targets: self.targets.clone().unwrap_or_else(|| {
                    Target::defaults(self.wgpu, self.options.form, compiled.scene().accuracy)
                }),
                source_name: source_name.clone(),
            };
            let text = crate::bindings::rust_module(&compiled, &options)
                .map_err(|e| internal(e.into()))?;
            Ok((name.clone(), text))
        })
        .into_iter()
        .collect::<Result<Vec<(String, String)>, BuildError>>()?;

        std::fs::create_dir_all(&out_dir).map_err(|source| BuildError::Io {
            path: out_dir.clone(),
            source,
        })?;
        let mut modules = Vec::new();
        for (name, text) in outputs {
            let path = out_dir.join(format!("{name}.rs"));
            let written = write_if_changed(&path, text.as_bytes())?;
            modules.push(GeneratedModule {
                name,
                path,
                written,
            });
        }
        Ok(Generated {
            modules,
            rerun_if_changed,
        })
    }
}

/// A module name must make a plain file name: ASCII letters, digits, `_`
/// and `-`, not empty.
fn check_name(name: &str) -> Result<(), BuildError> {
    let ok = !name.is_empty()
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
    if ok {
        Ok(())
    } else {
        Err(BuildError::BadName {
            name: name.to_owned(),
            reason: "a module name is ASCII letters, digits, `_` and `-` (the file is NAME.rs)",
        })
    }
}

/// Writes `bytes` to `path` unless it already holds them; returns whether it wrote.
fn write_if_changed(path: &Path, bytes: &[u8]) -> Result<bool, BuildError> {
    if std::fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(false);
    }
    std::fs::write(path, bytes).map_err(|source| BuildError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(true)
}
