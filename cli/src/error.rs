//! How a failure reaches the user: its message, with one `error:` prefix,
//! and its exit code.

use std::fmt;

/// A usage error: missing or contradictory arguments (exit code 2).
#[derive(Debug)]
pub struct Usage(pub String);

impl fmt::Display for Usage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Usage {}

/// A usage error as an `anyhow::Error`.
pub fn usage(message: impl Into<String>) -> anyhow::Error {
    Usage(message.into()).into()
}

/// Bad input whose message is already whole (the samples out of bound in
/// `validate`, a non-finite value in `extremes`): exit code 1.
pub fn input(message: impl Into<String>) -> anyhow::Error {
    anyhow::Error::msg(message.into())
}

/// The exit code for a failure: 2 for bad usage, 1 for everything else.
pub fn exit_code(error: &anyhow::Error) -> u8 {
    if error.is::<Usage>() { 2 } else { 1 }
}

/// The message for a failure, with exactly one `error:` prefix.
///
/// A spec error renders itself (`error: …` with the file, line, column and
/// caret), and so do the build API's errors. Anything else from the library
/// is either bad input the target cannot express (`EmitError::Unsupported`)
/// or an internal compiler error, which asks to be reported.
pub fn render(error: &anyhow::Error) -> String {
    if let Some(spec) = error.downcast_ref::<lightc::SpecError>() {
        return spec.to_string();
    }
    if let Some(e) = error.downcast_ref::<lightc::Error>() {
        return match e {
            lightc::Error::Spec(spec) => spec.to_string(),
            lightc::Error::Emit(
                emit @ (lightc::EmitError::Unsupported { .. }
                | lightc::EmitError::ModuleForm { .. }),
            ) => {
                format!("error: {emit}")
            }
            other => format!("error: internal compiler error, please report it: {other}"),
        };
    }
    if let Some(emit) = error.downcast_ref::<lightc::EmitError>() {
        return match emit {
            lightc::EmitError::Unsupported { .. } | lightc::EmitError::ModuleForm { .. } => {
                format!("error: {emit}")
            }
            other => format!("error: internal compiler error, please report it: {other}"),
        };
    }
    let text = format!("{error:#}");
    match text.strip_prefix("error: ") {
        Some(_) => text,
        None => format!("error: {text}"),
    }
}
