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
}

/// The source line shown under a diagnostic, and where the caret goes on it.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Snippet {
    line: usize,
    column: usize,
    text: String,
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
#[derive(Debug, thiserror::Error)]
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
    snippet: Option<Snippet>,
}

impl SpecError {
    /// A new error with no location.
    pub(crate) fn new(kind: SpecErrorKind, file: &str, message: impl Into<String>) -> SpecError {
        SpecError {
            details: Box::new(Details {
                kind,
                file: file.to_owned(),
                message: message.into(),
                field: None,
                allowed: None,
                snippet: None,
            }),
            source: None,
        }
    }

    /// Points the error at `span` (byte offsets) in `text`. The caret covers the
    /// span's first line, at least one character.
    pub(crate) fn at(mut self, text: &str, span: Range<usize>) -> SpecError {
        let (line, column) = locate::line_column(text, span.start);
        let line_start = text[..floor_boundary(text, span.start)]
            .rfind('\n')
            .map_or(0, |n| n + 1);
        let line_end = text[line_start..]
            .find('\n')
            .map_or(text.len(), |n| line_start + n);
        let line_text = text[line_start..line_end]
            .strip_suffix('\r')
            .unwrap_or(&text[line_start..line_end]);
        let start = floor_boundary(text, span.start.max(line_start));
        let end = floor_boundary(text, span.end.min(line_start + line_text.len()).max(start));
        let caret_len = text[start..end].chars().count().max(1);
        self.details.snippet = Some(Snippet {
            line,
            column,
            text: line_text.to_owned(),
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
        self.details.allowed = Some(allowed.into());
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
            .take(snippet.column - 1)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        write!(f, "\n{gutter} | {pad}{}", "^".repeat(snippet.caret_len))?;
        if let Some(allowed) = &error.allowed {
            write!(f, " allowed: {allowed}")?;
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
