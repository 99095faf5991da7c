//! The spec stage's error: one diagnostic, located in the RON text and rendered with a caret.

use std::fmt;
use std::ops::Range;

use super::locate;

/// What kind of problem a [`SpecError`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SpecErrorKind {
    /// The file could not be read.
    Io,
    /// The bytes are not UTF-8.
    NotUtf8,
    /// The file holds nothing but whitespace and comments.
    Empty,
    /// The text is not well-formed RON.
    Syntax,
    /// The struct name is not the one expected (`Scen(...)` for `Scene(...)`).
    WrongStructName,
    /// A field that the struct does not have.
    UnknownField,
    /// A field given twice.
    DuplicateField,
    /// An enum variant that does not exist (`shading: Gouraud`).
    UnknownVariant,
    /// A value of the wrong type or length.
    WrongType,
    /// A number outside its allowed range (OpenGL's `GL_INVALID_VALUE`).
    OutOfRange,
    /// An infinity or a NaN.
    NotFinite,
    /// A finite number too large for `f32`, which the shaders compute in.
    NotF32,
    /// A positional light whose point `xyz / w`, or one of whose sample
    /// points, lies outside the value range: `w` too close to 0.
    PointOutOfRange,
    /// More than [`MAX_LIGHTS`](super::MAX_LIGHTS) lights.
    TooManyLights,
    /// `model_view`'s last row is not (0, 0, 0, 1).
    NotAffine,
    /// `model_view`'s upper 3×3 has no inverse that fits in `f32`.
    Singular,
    /// A spotlight whose `spot_direction` is zero.
    ZeroSpotDirection,
    /// A directional light whose direction (`position.xyz`) is zero.
    ZeroDirection,
    /// A `dynamic` entry that names no parameter of this scene.
    UnknownParam,
    /// An area or linear light with no samples, or too many.
    TooManySamples,
    /// An area or linear light that is directional.
    DirectionalShape,
    /// Linear fog whose `end` equals its `start`.
    FogRange,
    /// A required field left out (a texture pattern's fields are required).
    MissingField,
    /// A `Texels(...)` texture whose number of texels is not `width × height`.
    TexelCount,
    /// A scene with both a normal map and a bump map.
    NormalAndBump,
    /// A texture map in a scene that is not shaded per fragment.
    TextureNeedsPerFragment,
    /// A cube map without exactly six faces, or with faces that are not
    /// squares of one size.
    CubeFaces,
    /// An ABI name that naga's WGSL writer would not keep as written, or
    /// a WGSL keyword.
    InvalidName,
    /// Two ABI choices that collide: two attributes at one location, two
    /// resources at one binding, two globals of one name.
    AbiCollision,
    /// A vertex format with fewer components than its attribute has.
    WrongFormat,
    /// A map's image file cannot be read, or is not a PNG lightc decodes.
    Image,
    /// A declared range whose least value exceeds its greatest, or two
    /// declared ranges that no input can meet at once.
    EmptyRange,
    /// A value of the scene itself (its default `model_view`) outside the
    /// ranges it declares.
    OutsideRanges,
    /// A spec longer than [`MAX_SPEC_BYTES`](super::MAX_SPEC_BYTES).
    TooLarge,
    /// Brackets nested deeper than [`MAX_DEPTH`](super::MAX_DEPTH).
    TooDeep,
    /// A list, tuple or struct with more than
    /// [`MAX_ELEMENTS`](super::MAX_ELEMENTS) elements.
    TooManyElements,
}

/// The most characters of a source line a diagnostic quotes: a window
/// around the span, marked with `…` where the line goes on.
pub const EXCERPT_CHARS: usize = 120;

/// The most characters a message or its "allowed" part holds; longer text
/// (a name or a number as the spec wrote it, however long) is cut with `…`.
const MESSAGE_CHARS: usize = 600;

/// The most characters of a name or a literal that a message quotes.
pub(crate) const QUOTE_CHARS: usize = 40;

/// `text`, cut to at most `max` characters with a trailing `…` when it is longer.
pub(crate) fn shorten(text: &str, max: usize) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(max) {
        None => std::borrow::Cow::Borrowed(text),
        Some((cut, _)) => {
            let keep = text[..cut]
                .char_indices()
                .nth(max.saturating_sub(1))
                .map_or(cut, |(i, _)| i);
            std::borrow::Cow::Owned(format!("{}…", &text[..keep]))
        }
    }
}

/// A name or literal from the spec, as a message quotes it: at most
/// [`QUOTE_CHARS`] characters.
pub(crate) fn quote(text: &str) -> std::borrow::Cow<'_, str> {
    shorten(text, QUOTE_CHARS)
}

/// The excerpt of the source line shown under a diagnostic, and where the
/// caret goes on it.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Snippet {
    line: usize,
    column: usize,
    /// At most [`EXCERPT_CHARS`] characters of the line, with `…` at a cut end.
    text: String,
    /// The characters of `text` before the caret.
    caret_at: usize,
    caret_len: usize,
}

/// An error from reading, parsing or checking a scene spec.
///
/// Its `Display` is the whole diagnostic, rustc-style, with no colours and no
/// trailing newline:
///
/// ```text
/// error: lights[2].spot_cutoff is 95, out of range
///   --> specs/x.ron:14:26
///    |
/// 14 |             spot_cutoff: 95.0,
///    |                          ^^^^ allowed: 0 to 90 inclusive, or exactly 180 (no spotlight)
/// ```
///
/// Lines and columns are 1-based; columns count characters, not bytes, as ron's do.
///
/// Its `Debug` is the same diagnostic without the leading `error: `, so that
/// `fn main() -> Result<(), SpecError>`, which prints `Error: ` and the
/// `Debug`, shows one prefix, not `Error: error:`.
#[derive(thiserror::Error)]
#[error("{}", Rendered(self))]
pub struct SpecError {
    /// Boxed, so that a `Result<_, SpecError>` stays two words wide.
    details: Box<Details>,
    #[source]
    source: Option<std::io::Error>,
}

#[derive(Debug)]
struct Details {
    kind: SpecErrorKind,
    file: String,
    message: String,
    field: Option<String>,
    allowed: Option<String>,
    help: Option<String>,
    snippet: Option<Snippet>,
}

impl SpecError {
    /// A new error with no location.
    pub(crate) fn new(kind: SpecErrorKind, file: &str, message: impl Into<String>) -> SpecError {
        let message = message.into();
        SpecError {
            details: Box::new(Details {
                kind,
                file: shorten(file, MESSAGE_CHARS).into_owned(),
                message: shorten(&message, MESSAGE_CHARS).into_owned(),
                field: None,
                allowed: None,
                help: None,
                snippet: None,
            }),
            source: None,
        }
    }

    /// Points the error at `span` (byte offsets) in `text`. The caret covers the
    /// span's first line, at least one character, within the excerpt.
    ///
    /// The excerpt is the line when it is at most [`EXCERPT_CHARS`]
    /// characters long, else a window of that many around the span's start
    /// (from up to a third of the window before it), so that a message
    /// stays short however long the line: a spec on one line of megabytes
    /// is quoted by 120 characters.
    pub(crate) fn at(mut self, text: &str, span: Range<usize>) -> SpecError {
        let (line, column) = locate::line_column(text, span.start);
        let start = floor_boundary(text, span.start);
        let line_start = text[..start].rfind('\n').map_or(0, |n| n + 1);
        let mut line_end = text[start..].find('\n').map_or(text.len(), |n| start + n);
        if line_end > start && text[..line_end].ends_with('\r') {
            line_end -= 1;
        }
        // The window: back from the span's start by up to a third of the
        // excerpt, then forward to the excerpt's length.
        let back = EXCERPT_CHARS / 3;
        let short = text[line_start..line_end]
            .char_indices()
            .nth(EXCERPT_CHARS)
            .is_none();
        let window_start = if short {
            line_start
        } else {
            text[line_start..start]
                .char_indices()
                .rev()
                .nth(back - 1)
                .map_or(line_start, |(i, _)| line_start + i)
        };
        let before = text[window_start..start].chars().count();
        let window_end = text[window_start..line_end]
            .char_indices()
            .nth(EXCERPT_CHARS)
            .map_or(line_end, |(i, _)| window_start + i);
        let cut_before = window_start > line_start;
        let cut_after = window_end < line_end;
        let mut excerpt = String::new();
        if cut_before {
            excerpt.push('…');
        }
        excerpt.push_str(&text[window_start..window_end]);
        if cut_after {
            excerpt.push('…');
        }
        let end = floor_boundary(text, span.end.clamp(start, window_end));
        let caret_len = text[start..end].chars().count().max(1);
        self.details.snippet = Some(Snippet {
            line,
            column,
            text: excerpt,
            caret_at: before + usize::from(cut_before),
            caret_len,
        });
        self
    }

    /// Names the field the error is in.
    pub(crate) fn in_field(mut self, field: Option<impl Into<String>>) -> SpecError {
        self.details.field = field.map(Into::into);
        self
    }

    /// Says what would have been accepted.
    pub(crate) fn allowing(mut self, allowed: impl Into<String>) -> SpecError {
        self.details.allowed = Some(shorten(&allowed.into(), MESSAGE_CHARS).into_owned());
        self
    }

    /// Adds a `help:` line suggesting `name`, the allowed name closest to
    /// what was written; nothing when there is none.
    pub(crate) fn suggesting(mut self, name: Option<&str>) -> SpecError {
        if let Some(name) = name {
            self.details.help = Some(format!("did you mean `{}`?", quote(name)));
        }
        self
    }

    pub(crate) fn with_source(mut self, source: std::io::Error) -> SpecError {
        self.source = Some(source);
        self
    }

    /// What kind of problem this is.
    pub fn kind(&self) -> SpecErrorKind {
        self.details.kind
    }

    /// The file name given to [`parse`](fn@super::parse), or the path given to [`load`](super::load).
    pub fn file(&self) -> &str {
        &self.details.file
    }

    /// The 1-based line, for a problem located in the text.
    pub fn line(&self) -> Option<usize> {
        self.details.snippet.as_ref().map(|snippet| snippet.line)
    }

    /// The 1-based column, in characters, for a problem located in the text.
    pub fn column(&self) -> Option<usize> {
        self.details.snippet.as_ref().map(|snippet| snippet.column)
    }

    /// The path of the field the problem is in, such as `lights[2].spot_cutoff`,
    /// `front.shininess` or `model_view[3]`.
    pub fn field(&self) -> Option<&str> {
        self.details.field.as_deref()
    }

    /// The one-line summary, without the location.
    pub fn message(&self) -> &str {
        &self.details.message
    }

    /// What would have been accepted, when that can be said.
    pub fn allowed(&self) -> Option<&str> {
        self.details.allowed.as_deref()
    }

    /// A hint, such as "did you mean `shininess`?" for a misspelt name.
    pub fn help(&self) -> Option<&str> {
        self.details.help.as_deref()
    }
}

impl fmt::Debug for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let rendered = self.to_string();
        f.write_str(rendered.strip_prefix("error: ").unwrap_or(&rendered))
    }
}

/// Renders a [`SpecError`] as its full diagnostic.
struct Rendered<'a>(&'a SpecError);

impl fmt::Display for Rendered<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let error = &self.0.details;
        write!(f, "error: {}", error.message)?;
        let Some(snippet) = &error.snippet else {
            write!(f, "\n --> {}", error.file)?;
            if let Some(allowed) = &error.allowed {
                write!(f, "\n  = allowed: {allowed}")?;
            }
            if let Some(help) = &error.help {
                write!(f, "\n  = help: {help}")?;
            }
            return Ok(());
        };
        let number = snippet.line.to_string();
        let gutter = " ".repeat(number.len());
        write!(
            f,
            "\n{gutter}--> {}:{}:{}",
            error.file, snippet.line, snippet.column
        )?;
        write!(f, "\n{gutter} |")?;
        write!(f, "\n{number} |")?;
        if !snippet.text.is_empty() {
            write!(f, " {}", snippet.text)?;
        }
        // Keep tabs so that the caret lines up however wide the reader's tabs are.
        let pad: String = snippet
            .text
            .chars()
            .take(snippet.caret_at)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        write!(f, "\n{gutter} | {pad}{}", "^".repeat(snippet.caret_len))?;
        if let Some(allowed) = &error.allowed {
            write!(f, " allowed: {allowed}")?;
        }
        if let Some(help) = &error.help {
            write!(f, "\n{gutter} = help: {help}")?;
        }
        Ok(())
    }
}

fn floor_boundary(text: &str, offset: usize) -> usize {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}
