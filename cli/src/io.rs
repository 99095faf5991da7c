//! Reading the inputs and writing the outputs: files, standard input and
//! standard output, with the errors a user can act on.

use std::io::{Read, Write};
use std::path::Path;

use anyhow::Context as _;

use lightc::{Compiled, Options, Scene};

use crate::args::Input;
use crate::error::usage;

/// Reads an input's bytes.
pub fn read(input: &Input) -> anyhow::Result<Vec<u8>> {
    match input {
        Input::Stdin => {
            let mut bytes = Vec::new();
            std::io::stdin()
                .lock()
                .read_to_end(&mut bytes)
                .context("cannot read standard input")?;
            Ok(bytes)
        }
        Input::Path(path) => {
            std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))
        }
    }
}

/// Loads and checks a spec.
pub fn load(input: &Input) -> anyhow::Result<Scene> {
    Ok(match input {
        // `spec::load` names the file in its own error.
        Input::Path(path) => lightc::spec::load(path)?,
        // Read through the spec reader, which stops one byte past the size limit.
        Input::Stdin => lightc::spec::read(std::io::stdin().lock(), &input.name())?,
    })
}

/// Loads a spec and compiles it.
pub fn compile(input: &Input, options: &Options) -> anyhow::Result<Compiled> {
    Ok(lightc::compile(&load(input)?, options)?)
}

/// Refuses two inputs that both read standard input.
pub fn one_stdin<'a>(inputs: impl IntoIterator<Item = &'a Input>) -> anyhow::Result<()> {
    if inputs.into_iter().filter(|i| **i == Input::Stdin).count() > 1 {
        return Err(usage("only one input can be `-` (standard input)"));
    }
    Ok(())
}

/// Writes a file.
pub fn write_file(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("cannot write {}", path.display()))
}

/// Writes to standard output; a closed pipe (`lightc ... | head`) is not an error.
pub fn write_stdout(bytes: &[u8]) -> anyhow::Result<()> {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(bytes).and_then(|()| stdout.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(e).context("cannot write to stdout")
        }
        _ => Ok(()),
    }
}

/// Writes to `path`, or to standard output without one.
pub fn write(path: Option<&Path>, bytes: &[u8]) -> anyhow::Result<()> {
    match path {
        Some(path) => write_file(path, bytes),
        None => write_stdout(bytes),
    }
}
