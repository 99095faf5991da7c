//! Golden files: compare text with a checked-in file, or rewrite it with `LIGHTC_BLESS=1`.

use std::path::Path;

/// The environment variable that rewrites golden files instead of comparing them.
pub const BLESS_VAR: &str = "LIGHTC_BLESS";

/// Whether this run rewrites golden files.
pub fn blessing() -> bool {
    std::env::var_os(BLESS_VAR).is_some_and(|v| v != "0" && !v.is_empty())
}

/// Compares `actual` with the golden file at `path` (relative to the workspace root).
///
/// Returns a description of the mismatch, or `None` when they agree. With
/// `LIGHTC_BLESS=1` the file is written instead and `None` is returned.
pub fn compare(path: &str, actual: &str) -> Option<String> {
    let full = crate::workspace_root().join(path);
    if blessing() {
        if let Some(dir) = full.parent() {
            std::fs::create_dir_all(dir).expect("create golden dir");
        }
        let unchanged = std::fs::read_to_string(&full).is_ok_and(|old| old == actual);
        if !unchanged {
            std::fs::write(&full, actual).expect("write golden file");
        }
        return None;
    }
    let expected = match std::fs::read_to_string(&full) {
        Ok(text) => text,
        Err(err) => {
            return Some(format!(
                "{path}: cannot read golden file ({err}); run with {BLESS_VAR}=1 to create it"
            ));
        }
    };
    if expected == actual {
        return None;
    }
    Some(first_difference(path, &expected, actual))
}

/// Asserts that every comparison agreed, listing all the files that did not.
pub fn assert_all(mismatches: Vec<String>) {
    assert!(
        mismatches.is_empty(),
        "{} golden file(s) differ (rerun with {BLESS_VAR}=1 to accept):\n{}",
        mismatches.len(),
        mismatches.join("\n")
    );
}

fn first_difference(path: &str, expected: &str, actual: &str) -> String {
    let mut expected_lines = expected.lines();
    let mut actual_lines = actual.lines();
    let mut line = 1;
    loop {
        match (expected_lines.next(), actual_lines.next()) {
            (Some(e), Some(a)) if e == a => line += 1,
            (e, a) => {
                return format!(
                    "{path}:{line}: expected {:?}, got {:?}",
                    e.unwrap_or("<end of file>"),
                    a.unwrap_or("<end of file>")
                );
            }
        }
    }
}

/// Reads a file relative to the workspace root.
pub fn read(path: impl AsRef<Path>) -> String {
    std::fs::read_to_string(crate::workspace_root().join(path)).expect("read file")
}
