//! A forgiving RON scanner that maps field paths to source spans, and positions back to paths.
//!
//! ron's typed deserializer forgets where each value was once it has been read,
//! so value checks cannot point into the text on their own. This module scans
//! the text a second time, without a schema, and records the byte span of every
//! field value and list element under its path (`lights[2].spot_cutoff`,
//! `front.diffuse[1]`, `model_view[3]`, `scene_ambient`). The span table is used
//! both ways: path → span for value checks, and position → innermost path to
//! name the field that one of ron's own errors falls in.
//!
//! The scanner accepts any text, including text with syntax errors, and never
//! panics: unknown characters are skipped, unterminated strings and comments end
//! at the end of the text, a closing bracket closes the nearest open bracket of
//! its kind and everything opened inside it (and is listed in
//! [`Locations::mismatched`] when that was not the innermost), one that matches
//! nothing is skipped, and brackets still open at the end are closed there (and
//! listed in [`Locations::unclosed`]).
//! It does not recurse, so deep nesting cannot overflow the stack.
//!
//! `Some(...)` is transparent: the value inside has the same path as the
//! `Some` around it, so `back: Some((shininess: 5.0))` records `back.shininess`.

use std::ops::Range;

/// What a token is; only as much as the scanner needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TokenKind {
    /// An identifier, raw (`r#name`) or not: field names, variants, `true`, `None`, `inf`.
    Ident,
    /// A number literal, including a leading sign (`-1.5e3`, `+inf`, `0x10`).
    Number,
    /// A string, raw string, byte string or char literal.
    Text,
    /// `(`, `[` or `{`; the payload is the closing bracket that matches it.
    Open(u8),
    /// `)`, `]` or `}`.
    Close(u8),
    /// `:`.
    Colon,
    /// `,`.
    Comma,
    /// `#`, which starts an `#![enable(...)]` attribute.
    Hash,
    /// `!`.
    Bang,
    /// Any other character.
    Other,
}

/// One token and its byte span in the text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Token {
    pub kind: TokenKind,
    pub span: Range<usize>,
}

/// One recorded value: its path, the span of the value, and the span of the
/// whole `key: value` entry (the same as the value's for list elements).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Entry {
    pub path: String,
    pub value: Range<usize>,
    pub whole: Range<usize>,
}

/// The result of scanning one text.
#[derive(Clone, Debug, Default)]
pub(crate) struct Locations {
    /// The tokens, in order, without whitespace and comments.
    pub tokens: Vec<Token>,
    /// Every value with a path, in the order the scanner finished them.
    pub entries: Vec<Entry>,
    /// The byte offsets of brackets still open at the end, outermost first.
    pub unclosed: Vec<usize>,
    /// Closing brackets that do not match the innermost open one: the byte
    /// offsets of the closing bracket and of the opening bracket it should have closed.
    pub mismatched: Vec<(usize, usize)>,
    /// Where an unterminated block comment starts, if there is one.
    pub unclosed_comment: Option<usize>,
    /// The length of the text, where unclosed values end.
    pub len: usize,
}

impl Locations {
    /// Scans `text`. Never fails and never panics.
    pub fn scan(text: &str) -> Locations {
        let (tokens, unclosed_comment) = tokenize(text);
        let mut locations = Locations {
            tokens,
            entries: Vec::new(),
            unclosed: Vec::new(),
            mismatched: Vec::new(),
            unclosed_comment,
            len: text.len(),
        };
        locations.build(text);
        locations
    }

    /// The span of the value at `path`: the innermost one when `Some(...)`
    /// wraps it, the first one when a duplicated field gives it twice.
    pub fn span_of(&self, path: &str) -> Option<Range<usize>> {
        let mut best: Option<&Entry> = None;
        for entry in self.entries.iter().filter(|entry| entry.path == path) {
            let better = match best {
                None => true,
                Some(old) => {
                    // Nested in the old one (a `Some` wrapper): prefer the inner value.
                    old.value.start <= entry.value.start
                        && entry.value.end <= old.value.end
                        && entry.value.len() < old.value.len()
                }
            };
            if better {
                best = Some(entry);
            }
        }
        best.map(|entry| entry.value.clone())
    }

    /// The innermost path whose `key: value` entry contains byte `offset`,
    /// or `None` when it is outside every field (the top-level scene itself).
    pub fn path_at(&self, offset: usize) -> Option<&str> {
        self.entries
            .iter()
            .filter(|entry| {
                let whole = &entry.whole;
                whole.start <= offset
                    && (offset < whole.end || (offset == whole.end && offset == self.len))
            })
            .min_by_key(|entry| entry.whole.len())
            .map(|entry| entry.path.as_str())
            .filter(|path| !path.is_empty())
    }

    /// The index of the first token that ends after `offset`: the token at
    /// `offset`, or the next one when `offset` is in whitespace or a comment.
    pub fn token_index_from(&self, offset: usize) -> usize {
        self.tokens
            .partition_point(|token| token.span.end <= offset)
    }

    /// Whether no token starts at or after `offset`.
    pub fn only_trivia_after(&self, offset: usize) -> bool {
        self.tokens
            .last()
            .is_none_or(|token| token.span.start < offset)
    }

    fn build(&mut self, text: &str) {
        let tokens = std::mem::take(&mut self.tokens);
        let mut stack = vec![Frame::root()];
        let mut t = 0;
        while let Some(token) = tokens.get(t) {
            let next = tokens.get(t + 1).map(|token| token.kind);
            let start = token.span.start;
            match token.kind {
                TokenKind::Hash if next == Some(TokenKind::Bang) => {
                    // `#![enable(...)]`: skip to the `]` that closes it.
                    t = skip_attribute(&tokens, t);
                    continue;
                }
                TokenKind::Ident if next == Some(TokenKind::Colon) && top(&stack).takes_keys() => {
                    let name = text.get(token.span.clone()).unwrap_or("");
                    let name = name.strip_prefix("r#").unwrap_or(name);
                    let frame = top_mut(&mut stack);
                    frame.key = Some((name.to_owned(), start));
                    frame.has_value = false;
                    t += 2;
                    continue;
                }
                TokenKind::Ident if next == Some(TokenKind::Open(b')')) => {
                    let name = text.get(token.span.clone()).unwrap_or("");
                    let transparent = name == "Some";
                    let open = tokens.get(t + 1).map_or(start, |token| token.span.start);
                    push_group(&mut stack, start, open, b')', transparent);
                    t += 2;
                    continue;
                }
                TokenKind::Open(close) => push_group(&mut stack, start, start, close, false),
                TokenKind::Close(close) => {
                    let innermost = top(&stack);
                    if innermost.close != 0 && innermost.close != close {
                        self.mismatched.push((start, innermost.open));
                    }
                    if let Some(depth) = stack.iter().rposition(|frame| frame.close == close) {
                        while stack.len() > depth {
                            let frame = stack.pop().unwrap_or_else(Frame::root);
                            let end = if stack.len() == depth {
                                token.span.end
                            } else {
                                start
                            };
                            self.finish(frame, end, &mut stack);
                        }
                    }
                }
                TokenKind::Comma => {
                    let frame = top_mut(&mut stack);
                    if frame.key.is_none() && frame.has_value {
                        frame.index += 1;
                    }
                    frame.key = None;
                    frame.has_value = false;
                }
                TokenKind::Ident | TokenKind::Number | TokenKind::Text => {
                    let frame = top_mut(&mut stack);
                    let path = frame.child_path();
                    let whole_start = frame.child_whole_start(start);
                    frame.has_value = true;
                    self.entries.push(Entry {
                        path,
                        value: token.span.clone(),
                        whole: whole_start..token.span.end,
                    });
                }
                TokenKind::Colon | TokenKind::Hash | TokenKind::Bang | TokenKind::Other => {}
            }
            t += 1;
        }
        while stack.len() > 1 {
            let frame = stack.pop().unwrap_or_else(Frame::root);
            self.unclosed.push(frame.open);
            self.finish(frame, text.len(), &mut stack);
        }
        self.unclosed.reverse();
        self.tokens = tokens;
    }

    fn finish(&mut self, frame: Frame, end: usize, stack: &mut [Frame]) {
        if let Some(parent) = stack.last_mut() {
            parent.has_value = true;
        }
        self.entries.push(Entry {
            path: frame.path,
            value: frame.value_start..end,
            whole: frame.whole_start..end,
        });
    }
}

/// An open bracket and what has been seen inside it so far.
#[derive(Debug)]
struct Frame {
    /// The closing bracket, or 0 for the root.
    close: u8,
    /// This group's own path.
    path: String,
    /// Whether the value inside takes this group's path (`Some(...)` and the root).
    transparent: bool,
    /// Where the opening bracket is.
    open: usize,
    value_start: usize,
    whole_start: usize,
    /// The position of the next list element.
    index: usize,
    /// The field name that the next value belongs to, and where it starts.
    key: Option<(String, usize)>,
    /// Whether the current element has a value yet.
    has_value: bool,
}

impl Frame {
    fn root() -> Frame {
        Frame {
            close: 0,
            path: String::new(),
            transparent: true,
            open: 0,
            value_start: 0,
            whole_start: 0,
            index: 0,
            key: None,
            has_value: false,
        }
    }

    fn takes_keys(&self) -> bool {
        self.close == b')' && !self.transparent
    }

    fn child_path(&self) -> String {
        if self.transparent {
            self.path.clone()
        } else if let Some((name, _)) = &self.key {
            if self.path.is_empty() {
                name.clone()
            } else {
                format!("{}.{name}", self.path)
            }
        } else {
            format!("{}[{}]", self.path, self.index)
        }
    }

    fn child_whole_start(&self, value_start: usize) -> usize {
        match &self.key {
            Some((_, key_start)) if !self.transparent => *key_start,
            _ => value_start,
        }
    }
}

fn top(stack: &[Frame]) -> &Frame {
    // The root frame is never popped, so the stack is never empty.
    &stack[stack.len() - 1]
}

fn top_mut(stack: &mut [Frame]) -> &mut Frame {
    let last = stack.len() - 1;
    &mut stack[last]
}

fn push_group(
    stack: &mut Vec<Frame>,
    value_start: usize,
    open: usize,
    close: u8,
    transparent: bool,
) {
    let parent = top(stack);
    let frame = Frame {
        close,
        path: parent.child_path(),
        transparent,
        open,
        value_start,
        whole_start: parent.child_whole_start(value_start),
        index: 0,
        key: None,
        has_value: false,
    };
    stack.push(frame);
}

/// Skips `#![...]` starting at token `t` (the `#`), returning the index after its `]`.
fn skip_attribute(tokens: &[Token], t: usize) -> usize {
    let mut depth = 0usize;
    let mut i = t + 2;
    while let Some(token) = tokens.get(i) {
        i += 1;
        match token.kind {
            TokenKind::Open(_) => depth += 1,
            TokenKind::Close(_) => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    break;
                }
            }
            _ if depth == 0 => break,
            _ => {}
        }
    }
    i
}

/// Splits `text` into tokens, dropping whitespace and comments. Also returns
/// where an unterminated block comment starts.
pub(crate) fn tokenize(text: &str) -> (Vec<Token>, Option<usize>) {
    let mut lexer = Lexer::new(text);
    let tokens = lexer.by_ref().collect();
    (tokens, lexer.unclosed_comment)
}

/// The tokens of a text, one at a time: what [`tokenize`] collects, and
/// what the input limits (`limits.rs`) walk without storing any.
pub(crate) struct Lexer<'a> {
    text: &'a str,
    i: usize,
    /// Where an unterminated block comment starts, once the lexer has met it.
    pub unclosed_comment: Option<usize>,
}

impl<'a> Lexer<'a> {
    pub(crate) fn new(text: &'a str) -> Lexer<'a> {
        Lexer {
            text,
            i: 0,
            unclosed_comment: None,
        }
    }
}

impl Iterator for Lexer<'_> {
    type Item = Token;

    fn next(&mut self) -> Option<Token> {
        let text = self.text;
        let mut i = self.i;
        while let Some(c) = char_at(text, i) {
            let start = i;
            let next = char_at(text, i + c.len_utf8());
            let kind = match c {
                _ if is_whitespace(c) => {
                    i += c.len_utf8();
                    continue;
                }
                '/' if next == Some('/') => {
                    i = text[i..].find('\n').map_or(text.len(), |n| i + n);
                    continue;
                }
                '/' if next == Some('*') => {
                    match block_comment_end(text, i) {
                        Some(end) => i = end,
                        None => {
                            self.unclosed_comment = Some(i);
                            i = text.len();
                        }
                    }
                    continue;
                }
                '"' => {
                    i = quoted_end(text, i + 1, '"');
                    TokenKind::Text
                }
                '\'' => {
                    i = quoted_end(text, i + 1, '\'');
                    TokenKind::Text
                }
                'b' if next == Some('"') => {
                    i = quoted_end(text, i + 2, '"');
                    TokenKind::Text
                }
                'b' if next == Some('\'') => {
                    i = quoted_end(text, i + 2, '\'');
                    TokenKind::Text
                }
                'r' | 'b' if raw_string_start(text, i).is_some() => {
                    let (hashes, body) = raw_string_start(text, i).unwrap_or((0, i + 1));
                    i = raw_string_end(text, body, hashes);
                    TokenKind::Text
                }
                'r' if next == Some('#') && char_at(text, i + 2).is_some_and(is_ident_char) => {
                    i = ident_end(text, i + 2);
                    TokenKind::Ident
                }
                _ if c == '_' || c.is_alphabetic() => {
                    i = ident_end(text, i);
                    TokenKind::Ident
                }
                '0'..='9' | '+' | '-' | '.' => {
                    i = number_end(text, i);
                    TokenKind::Number
                }
                '(' | '[' | '{' => {
                    i += 1;
                    TokenKind::Open(match c {
                        '(' => b')',
                        '[' => b']',
                        _ => b'}',
                    })
                }
                ')' | ']' | '}' => {
                    i += 1;
                    TokenKind::Close(c as u8)
                }
                ':' => {
                    i += 1;
                    TokenKind::Colon
                }
                ',' => {
                    i += 1;
                    TokenKind::Comma
                }
                '#' => {
                    i += 1;
                    TokenKind::Hash
                }
                '!' => {
                    i += 1;
                    TokenKind::Bang
                }
                _ => {
                    i += c.len_utf8();
                    TokenKind::Other
                }
            };
            self.i = i;
            return Some(Token {
                kind,
                span: start..i,
            });
        }
        self.i = i;
        None
    }
}

/// ron's whitespace (Rust's `Pattern_White_Space`); anything else is a token.
fn is_whitespace(c: char) -> bool {
    matches!(
        c,
        ' ' | '\t'
            | '\n'
            | '\r'
            | '\x0B'
            | '\x0C'
            | '\u{85}'
            | '\u{200E}'
            | '\u{200F}'
            | '\u{2028}'
            | '\u{2029}'
    )
}

fn char_at(text: &str, i: usize) -> Option<char> {
    text.get(i..)?.chars().next()
}

fn is_ident_char(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

fn ident_end(text: &str, mut i: usize) -> usize {
    while let Some(c) = char_at(text, i).filter(|&c| is_ident_char(c)) {
        i += c.len_utf8();
    }
    i
}

fn number_end(text: &str, start: usize) -> usize {
    let mut i = start;
    let mut prev = '\0';
    while let Some(c) = char_at(text, i) {
        let continues = is_ident_char(c)
            || c == '.'
            || (i == start && (c == '+' || c == '-'))
            || ((c == '+' || c == '-') && (prev == 'e' || prev == 'E'));
        if !continues {
            break;
        }
        prev = c;
        i += c.len_utf8();
    }
    i.max(start + 1)
}

/// The end of a `"..."` or `'...'` body starting at `i`, past the closing quote
/// (or the end of the text when there is none).
fn quoted_end(text: &str, mut i: usize, quote: char) -> usize {
    while let Some(c) = char_at(text, i) {
        i += c.len_utf8();
        if c == '\\' {
            if let Some(escaped) = char_at(text, i) {
                i += escaped.len_utf8();
            }
        } else if c == quote {
            return i;
        }
    }
    text.len()
}

/// For `r"`, `r#"`, `br"`, `br#"` at `i`: the number of `#` and where the body starts.
fn raw_string_start(text: &str, i: usize) -> Option<(usize, usize)> {
    let rest = text.get(i..)?;
    let after_r = rest.strip_prefix("br").or_else(|| rest.strip_prefix('r'))?;
    let hashes = after_r.len() - after_r.trim_start_matches('#').len();
    after_r[hashes..]
        .starts_with('"')
        .then(|| (hashes, text.len() - after_r.len() + hashes + 1))
}

fn raw_string_end(text: &str, body: usize, hashes: usize) -> usize {
    let mut closing = String::from("\"");
    closing.push_str(&"#".repeat(hashes));
    text.get(body..)
        .and_then(|rest| rest.find(&closing))
        .map_or(text.len(), |n| body + n + closing.len())
}

/// The end of the (nested) block comment starting at `i`, or `None` when it is unterminated.
fn block_comment_end(text: &str, mut i: usize) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    while i + 1 < bytes.len() {
        match (bytes[i], bytes[i + 1]) {
            (b'/', b'*') => {
                depth += 1;
                i += 2;
            }
            (b'*', b'/') => {
                depth -= 1;
                i += 2;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => i += 1,
        }
    }
    None
}

/// The byte offset of a ron position (1-based line, 1-based column in characters),
/// clamped to the text.
pub(crate) fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut line_start = 0;
    for _ in 1..line.max(1) {
        match text[line_start..].find('\n') {
            Some(n) => line_start += n + 1,
            None => return text.len(),
        }
    }
    let line_text = &text[line_start..];
    let line_end = line_text.find('\n').map_or(text.len(), |n| line_start + n);
    line_text
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(text.len(), |(n, _)| line_start + n)
        .min(line_end.max(line_start))
        .max(line_start)
}

/// The 1-based line and 1-based column (in characters) of byte `offset`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = 1 + before.matches('\n').count();
    let line_start = before.rfind('\n').map_or(0, |n| n + 1);
    (line, 1 + before[line_start..].chars().count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_and_spans() {
        let text = "Scene(\n  front: (diffuse: (0.1, 0.2, 0.3, 1.0), shininess: Some(5.0)),\n  back: Some((shininess: 2)),\n  lights: [(spot_cutoff: 95.0), (position: (1, 2, 3, 0))],\n)";
        let locations = Locations::scan(text);
        let at = |path: &str| locations.span_of(path).map(|span| &text[span]);
        assert_eq!(at("front.diffuse"), Some("(0.1, 0.2, 0.3, 1.0)"));
        assert_eq!(at("front.diffuse[1]"), Some("0.2"));
        assert_eq!(at("front.shininess"), Some("5.0"));
        assert_eq!(at("back.shininess"), Some("2"));
        assert_eq!(at("lights[0].spot_cutoff"), Some("95.0"));
        assert_eq!(at("lights[1].position[3]"), Some("0"));
        assert_eq!(at("lights[1]"), Some("(position: (1, 2, 3, 0))"));
        assert_eq!(at("lights[2]"), None);
        let offset = text.find("95.0").unwrap_or(0);
        assert_eq!(locations.path_at(offset), Some("lights[0].spot_cutoff"));
        let offset = text.find("spot_cutoff").unwrap_or(0);
        assert_eq!(locations.path_at(offset), Some("lights[0].spot_cutoff"));
        assert_eq!(locations.path_at(0), None);
        assert!(locations.unclosed.is_empty());
    }

    #[test]
    fn comments_strings_and_attributes() {
        let text = "#![enable(implicit_some)]\n/* a /* nested */ ( */ Scene( // ) [\n x: r#\"a)\"#, y: \"b\\\")\", z: 'c', w: [1, -inf, NaN],\n)";
        let locations = Locations::scan(text);
        let at = |path: &str| locations.span_of(path).map(|span| &text[span]);
        assert_eq!(at("x"), Some("r#\"a)\"#"));
        assert_eq!(at("y"), Some("\"b\\\")\""));
        assert_eq!(at("z"), Some("'c'"));
        assert_eq!(at("w[1]"), Some("-inf"));
        assert_eq!(at("w[2]"), Some("NaN"));
        assert!(locations.unclosed.is_empty());
    }

    #[test]
    fn unclosed_and_mismatched() {
        let text = "Scene(lights: [(position: (1, 2";
        let locations = Locations::scan(text);
        assert_eq!(locations.unclosed, vec![5, 14, 15, 26]);
        assert_eq!(locations.path_at(text.len()), Some("lights[0].position[1]"));
        assert!(locations.only_trivia_after(text.len() - 1 + 1));
        assert!(!locations.only_trivia_after(text.len() - 1));

        // A `]` closes the `[` and everything opened inside it.
        let text = "Scene(lights: [(position: (1, 2], x: 1)";
        let locations = Locations::scan(text);
        assert!(locations.unclosed.is_empty());
        assert_eq!(locations.mismatched, vec![(31, 26)]);
        assert_eq!(
            locations.span_of("lights").map(|span| &text[span]),
            Some("[(position: (1, 2]")
        );
        assert_eq!(locations.span_of("x").map(|span| &text[span]), Some("1"));
    }

    #[test]
    fn positions() {
        let text = "ab\nc\u{e9}d\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 3), (2, 1));
        assert_eq!(line_column(text, 6), (2, 3));
        assert_eq!(offset_of(text, 2, 3), 6);
        assert_eq!(offset_of(text, 9, 9), text.len());
    }

    #[test]
    fn never_panics_on_odd_text() {
        for text in [
            "", "(", ")", "]]]", "r#", "r#\"", "b'", "'", "\"\\", "/*", "/* /* */", "#!", "#![",
            "a:", ":", "Some(", "é(", "0x", "+", "1e+",
        ] {
            let locations = Locations::scan(text);
            for offset in 0..=text.len() + 1 {
                let _ = locations.path_at(offset);
                let _ = locations.tokens.get(locations.token_index_from(offset));
                let _ = line_column(text, offset);
            }
        }
    }
}
