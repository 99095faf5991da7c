//! How values are spelled as Rust literals in the generated module.

/// A Rust string literal holding `text` exactly: a raw string where it can
/// be, escaped otherwise.
pub(super) fn string_literal(text: &str) -> String {
    if text.contains('\r') {
        return format!("{text:?}");
    }
    let hashes = (1..)
        .map(|n| "#".repeat(n))
        .find(|h| !text.contains(&format!("\"{h}")))
        .expect("some number of hashes is free");
    format!("r{hashes}\"{text}\"{hashes}")
}

/// A number as a Rust `f32` literal that reads back to exactly this `f32`.
pub(super) fn f32_literal(x: f32) -> String {
    format!("{x:?}")
}

/// An array of `f32` literals, each value rounded to `f32`.
pub(super) fn f32_array(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|&v| f32_literal(v as f32)).collect();
    format!("[{}]", parts.join(", "))
}

/// A Rust byte-string literal holding `bytes` exactly: printable ASCII as
/// itself (but `"` and `\\`), everything else as `\xNN`.
pub(super) fn bytes_literal(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len() * 2 + 3);
    out.push_str("b\"");
    for &b in bytes {
        match b {
            b'"' | b'\\' => {
                out.push('\\');
                out.push(char::from(b));
            }
            0x20..=0x7e => out.push(char::from(b)),
            _ => out.push_str(&format!("\\x{b:02x}")),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_strings_escape_what_they_must() {
        assert_eq!(
            bytes_literal(&[0, b'a', b'"', b'\\', 255]),
            r#"b"\x00a\"\\\xff""#
        );
    }

    #[test]
    fn raw_strings_pick_free_delimiters() {
        assert_eq!(string_literal("a"), "r#\"a\"#");
        assert_eq!(string_literal("say \"#hi\""), "r##\"say \"#hi\"\"##");
        assert_eq!(string_literal("a\r\nb"), "\"a\\r\\nb\"");
    }

    #[test]
    fn float_literals_round_trip() {
        for x in [
            0.0f32,
            -0.0,
            1.0,
            0.6,
            1e-7,
            3.402_823_5e38,
            f32::MIN_POSITIVE,
        ] {
            let text = f32_literal(x);
            assert_eq!(
                text.parse::<f32>().unwrap().to_bits(),
                x.to_bits(),
                "{text}"
            );
            assert!(
                text.contains('.') || text.contains('e'),
                "{text} is a float literal"
            );
        }
    }
}
