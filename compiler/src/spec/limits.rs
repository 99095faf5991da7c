//! The input limits: a spec's size, its nesting depth and the length of its
//! lists, checked before anything allocates per byte, per token or per level.
//!
//! [`check_size`] runs on the bytes before anything else. [`prescan`] then
//! walks the text's tokens once with the lexer the span scanner uses
//! ([`Lexer`]), storing none of them: it keeps one element counter per
//! open bracket in a fixed array of [`MAX_DEPTH`] counters, so a bomb of
//! 10⁵ unclosed `(` is refused at the 33rd, in microseconds, before ron or
//! the span scanner (which keep a frame per open bracket) see it. Only the
//! refusal itself scans for the field it is in, and only the text before
//! the culprit.

use super::error::{SpecError, SpecErrorKind as Kind};
use super::locate::{Lexer, Locations, TokenKind};

/// The largest spec, in bytes: 1 MiB.
///
/// Enough for any hand-written scene, and for a 256 × 256 `Texels(...)`
/// map written with short numbers (`(0,0,0,1),` is 10 bytes a texel: 655
/// kB); larger texture data belongs in a `Checker` or `Gradient`, or a
/// smaller map. A larger file is refused before it is read whole. The
/// bound is what keeps an error's cost bounded: the span scanner that
/// locates an error keeps about 100 bytes per byte of the spec, so a
/// spec of 1 MiB with an error at its end is reported in under 100 MB.
pub const MAX_SPEC_BYTES: usize = 1 << 20;

/// The deepest nesting of brackets a spec may have: 32. A scene needs at
/// most 8 (`Scene(textures: (environment: Cube(faces: [Texels(texels: [(`,
/// with a `Some(` or two); ron's own limit is 128, and it is only reached
/// after the scanner has kept a frame per level.
pub const MAX_DEPTH: usize = 32;

/// The most elements one list, tuple or struct may have: 65 536, the texels
/// of a 256 × 256 map. Every other list is far shorter (32 lights), and
/// says so in its own error once it has been read; this limit is what
/// keeps a list of a million lights from being read at all.
pub const MAX_ELEMENTS: usize = 65_536;

/// What the prescan found out about a text that is within the limits.
pub(crate) struct Prescan {
    /// Whether the text has any token: nothing but whitespace and comments is
    /// the empty spec.
    pub has_tokens: bool,
    /// Where an unterminated block comment starts.
    pub unclosed_comment: Option<usize>,
}

/// Refuses more than [`MAX_SPEC_BYTES`]; `len` is the spec's length, or
/// `None` when it is only known to be longer than the limit.
pub(crate) fn check_size(len: Option<usize>, file: &str) -> Result<(), SpecError> {
    let too_large = |message: String| {
        Err(
            SpecError::new(Kind::TooLarge, file, message).allowing(format!(
                "a spec of at most {} MiB ({MAX_SPEC_BYTES} bytes, MAX_SPEC_BYTES)",
                MAX_SPEC_BYTES >> 20
            )),
        )
    };
    match len {
        Some(len) if len <= MAX_SPEC_BYTES => Ok(()),
        Some(len) => too_large(format!(
            "the spec is {len} bytes ({:.1} MiB), more than a spec may be",
            len as f64 / f64::from(1 << 20)
        )),
        None => too_large(format!(
            "the spec is more than {MAX_SPEC_BYTES} bytes, more than a spec may be"
        )),
    }
}

/// Walks `text` once, refusing nesting deeper than [`MAX_DEPTH`] and
/// lists longer than [`MAX_ELEMENTS`]. Allocates nothing per token or level.
pub(crate) fn prescan(text: &str, file: &str) -> Result<Prescan, SpecError> {
    // commas[d]: the commas seen so far directly inside the open bracket at depth d + 1.
    let mut commas = [0usize; MAX_DEPTH + 1];
    let mut depth = 0usize;
    let mut has_tokens = false;
    let mut lexer = Lexer::new(text);
    for token in lexer.by_ref() {
        has_tokens = true;
        match token.kind {
            TokenKind::Open(_) => {
                depth += 1;
                if depth > MAX_DEPTH {
                    let bracket = text.get(token.span.clone()).unwrap_or("(");
                    return Err(SpecError::new(
                        Kind::TooDeep,
                        file,
                        format!(
                            "brackets are nested more than {MAX_DEPTH} deep: this `{bracket}` opens level {depth}"
                        ),
                    )
                    .at(text, token.span.clone())
                    .in_field(field_at(text, token.span.start))
                    .allowing(format!(
                        "at most {MAX_DEPTH} levels of brackets (MAX_DEPTH); a scene needs at most 8"
                    )));
                }
                commas[depth] = 0;
            }
            TokenKind::Close(_) => depth = depth.saturating_sub(1),
            TokenKind::Comma => {
                commas[depth] += 1;
                // A trailing comma is allowed: n elements have at most n commas.
                if commas[depth] > MAX_ELEMENTS {
                    return Err(SpecError::new(
                        Kind::TooManyElements,
                        file,
                        format!(
                            "a list or tuple has more than {MAX_ELEMENTS} elements: this `,` starts element {}",
                            MAX_ELEMENTS + 2
                        ),
                    )
                    .at(text, token.span.clone())
                    .in_field(field_at(text, token.span.start))
                    .allowing(format!(
                        "at most {MAX_ELEMENTS} elements in a list (MAX_ELEMENTS, the texels of a 256 × 256 map); at most {} lights",
                        super::MAX_LIGHTS
                    )));
                }
            }
            _ => {}
        }
    }
    Ok(Prescan {
        has_tokens,
        unclosed_comment: lexer.unclosed_comment,
    })
}

/// The field that byte `offset` is in, from the text before it: the span
/// scanner's answer, bounded by what the prescan has already walked.
fn field_at(text: &str, offset: usize) -> Option<String> {
    let end = (offset + 1).min(text.len());
    let end = (end..=text.len())
        .find(|&i| text.is_char_boundary(i))
        .unwrap_or(text.len());
    let locations = Locations::scan(&text[..end]);
    super::parse::known(locations.path_at(offset))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_is_refused_at_the_first_level_too_many() {
        let text = "(".repeat(100_000);
        let err = prescan(&text, "deep.ron").err().expect("too deep");
        assert_eq!(err.kind(), Kind::TooDeep);
        assert_eq!(err.column(), Some(MAX_DEPTH + 1));
        let ok = format!("{}{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert!(prescan(&ok, "ok.ron").is_ok());
        // Brackets in strings and comments do not count.
        let quoted = format!(
            "Scene(dynamic: [\"{}\"]) // {}",
            "(".repeat(100),
            "[".repeat(100)
        );
        assert!(prescan(&quoted, "ok.ron").is_ok());
    }

    #[test]
    fn elements_are_counted_per_list() {
        let mut text = String::from("Scene(lights: [");
        text.push_str(&"(),".repeat(MAX_ELEMENTS));
        text.push_str("])");
        assert!(prescan(&text, "ok.ron").is_ok(), "a trailing comma is fine");
        let text = text.replace("])", "()])").replace("[(),", "[(),(),");
        let err = prescan(&text, "long.ron").err().expect("too many");
        assert_eq!(err.kind(), Kind::TooManyElements);
        assert_eq!(err.field(), Some("lights"));
    }

    #[test]
    fn size() {
        assert!(check_size(Some(MAX_SPEC_BYTES), "f").is_ok());
        let err = check_size(Some(MAX_SPEC_BYTES + 1), "f").expect_err("too large");
        assert_eq!(err.kind(), Kind::TooLarge);
        assert!(check_size(None, "f").is_err());
    }
}
