//! Reading a spec: bytes → UTF-8 → ron → [`RawScene`] → OpenGL's defaults → [`Scene`] → [`check`](fn@super::check).

use std::ops::Range;
use std::path::Path;

use ron::error::{Error as RonError, SpannedError};

use super::check::{self, Source as Text};
use super::error::{SpecError, SpecErrorKind as Kind, quote};
use super::limits;
use super::locate::{self, Locations, Token, TokenKind};
use super::raw::{
    NormalizeMode, RawAbi, RawEnvironment, RawFog, RawLight, RawMap, RawMaterial, RawMipmaps,
    RawNormalize, RawScene, RawSource, RawTextures, RawTransforms,
};
use super::schema::{self, Shape};
use super::suggest;
use super::{
    Environment, Fog, ImageFile, Light, Map, Material, Mipmaps, Param, Sampling, Scene, Slot,
    Source, Texture, Textures,
};

/// Parses, resolves and checks a spec from its bytes.
///
/// `file_name` is only used in diagnostics. Fields that are left out take
/// OpenGL's initial values ([`Material::default`], [`Light::gl_default`],
/// [`Scene::default`]); a field written as `None` counts as left out. Leaving
/// out `lights` gives GL's one white light, while `lights: []` gives none.
///
/// A UTF-8 byte order mark at the start is skipped. The text is read with
/// ron's `IMPLICIT_SOME`, so fields are written bare, and `back` takes
/// `None`, `Some((...))` or a bare `(...)`. Struct names are optional, but
/// when given they must be right: `Scene(...)`, `Material(...)`, `Light(...)`.
///
/// The input limits come first ([`MAX_SPEC_BYTES`](super::MAX_SPEC_BYTES),
/// [`MAX_DEPTH`](super::MAX_DEPTH), [`MAX_ELEMENTS`](super::MAX_ELEMENTS)),
/// before ron or the span scanner allocate anything per token or level.
/// The span scanner itself runs only to report an error, or to locate a
/// scene's maps.
///
/// A map's `Image("...")` is read and decoded here, relative to the folder
/// of `file_name` (the current directory when it has none), so that a
/// `Scene` holds its texels and compiling reads no file.
pub fn parse(source: &[u8], file_name: &str) -> Result<Scene, SpecError> {
    let folder = Path::new(file_name)
        .parent()
        .unwrap_or_else(|| Path::new(""));
    parse_in(source, file_name, folder)
}

/// [`parse`], reading a map's `Image("...")` relative to `folder` rather
/// than to `file_name`'s folder (messages still name the image as
/// `file_name`'s folder joined with the path written): for text that is
/// named as one file but lives elsewhere, or for a caller whose current
/// directory is not the one `file_name` is relative to.
pub fn parse_in(source: &[u8], file_name: &str, folder: &Path) -> Result<Scene, SpecError> {
    limits::check_size(Some(source.len()), file_name)?;
    let text = match std::str::from_utf8(source) {
        Ok(text) => text,
        Err(err) => return Err(not_utf8(source, &err, file_name)),
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let prescan = limits::prescan(text, file_name)?;
    if !prescan.has_tokens && prescan.unclosed_comment.is_none() {
        return Err(SpecError::new(
            Kind::Empty,
            file_name,
            "the spec is empty: it holds nothing but whitespace and comments",
        )
        .allowing("a scene; the smallest valid spec is `Scene()`"));
    }
    let options =
        ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    let raw: RawScene = options
        .from_str(text)
        .map_err(|err| from_ron(&err, text, &Locations::scan(text), file_name))?;
    let dynamic = raw.dynamic.clone();
    let raw_textures = raw.textures.clone();
    let mut scene = resolve(raw);
    if let Some(raw_textures) = raw_textures {
        let locations = Locations::scan(text);
        let context = Context {
            text,
            locations: &locations,
            file_name,
            base: folder,
        };
        scene.textures = context.textures(raw_textures)?;
    }
    if let Some(paths) = dynamic {
        scene.dynamic = resolve_dynamic(&paths, &scene, text, file_name)?;
    }
    // The checks run without spans first; only a failure scans for them,
    // and the same checks, run again, point into the text.
    if let Err(unlocated) = check::check(&scene) {
        let locations = Locations::scan(text);
        let source = Text {
            text,
            locations: &locations,
            file: file_name,
        };
        return Err(check::check_source(&scene, Some(&source))
            .err()
            .unwrap_or(unlocated));
    }
    Ok(scene)
}

/// Reads the file at `path` and [`parse`]s it, naming it as `path` is displayed.
///
/// A file longer than [`MAX_SPEC_BYTES`](super::MAX_SPEC_BYTES) is refused
/// before it is read: at most one byte more than the limit is read.
pub fn load(path: &Path) -> Result<Scene, SpecError> {
    let file_name = path.display().to_string();
    let io_error = |err: std::io::Error| {
        SpecError::new(
            Kind::Io,
            &file_name,
            format!("cannot read {file_name}: {err}"),
        )
        .with_source(err)
    };
    let file = std::fs::File::open(path).map_err(io_error)?;
    let known_len = file
        .metadata()
        .ok()
        .and_then(|m| usize::try_from(m.len()).ok());
    if let Some(len) = known_len.filter(|&len| len > super::MAX_SPEC_BYTES) {
        limits::check_size(Some(len), &file_name)?;
    }
    read(file, &file_name)
}

/// Reads a spec from `reader` (standard input, say) and [`parse`]s it,
/// naming it `file_name` in diagnostics.
///
/// At most one byte more than [`MAX_SPEC_BYTES`](super::MAX_SPEC_BYTES) is
/// read: a longer input is refused without being read whole.
pub fn read(reader: impl std::io::Read, file_name: &str) -> Result<Scene, SpecError> {
    use std::io::Read as _;
    let mut bytes = Vec::new();
    reader
        .take(super::MAX_SPEC_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|err| {
            SpecError::new(
                Kind::Io,
                file_name,
                format!("cannot read {file_name}: {err}"),
            )
            .with_source(err)
        })?;
    if bytes.len() > super::MAX_SPEC_BYTES {
        limits::check_size(None, file_name)?;
    }
    parse(&bytes, file_name)
}

/// Applies OpenGL's initial values to every field that was left out.
fn resolve(raw: RawScene) -> Scene {
    let defaults = Scene::default();
    Scene {
        shading: raw.shading.unwrap_or(defaults.shading),
        model: raw.model.unwrap_or(defaults.model),
        accuracy: raw.accuracy.unwrap_or(defaults.accuracy),
        local_viewer: raw.local_viewer.unwrap_or(defaults.local_viewer),
        two_side: raw.two_side.unwrap_or(defaults.two_side),
        separate_specular: raw.separate_specular.unwrap_or(defaults.separate_specular),
        scene_ambient: raw.scene_ambient.unwrap_or(defaults.scene_ambient),
        normalize: raw.normalize == Some(RawNormalize::Flag(true)),
        rescale_normal: raw.normalize == Some(RawNormalize::Mode(NormalizeMode::Rescale)),
        model_view: raw.model_view.unwrap_or(defaults.model_view),
        front: raw.front.map_or_else(Material::default, material),
        back: raw.back.map(material),
        dynamic: Vec::new(),
        fog: raw.fog.map(fog),
        // Filled by `Context::textures`, which reads the image files.
        textures: Textures::default(),
        output: raw.output.unwrap_or_default(),
        abi: raw.abi.map_or_else(Default::default, abi),
        ranges: raw.ranges.map_or_else(Default::default, |r| super::Ranges {
            position: r.position,
            normal_length: r.normal_length,
            normal_spread: r.normal_spread,
            model_view_scale: r.model_view_scale,
            eye_distance: r.eye_distance,
            eye_depth: r.eye_depth,
        }),
        lights: match raw.lights {
            Some(lights) => lights
                .into_iter()
                .enumerate()
                .map(|(index, raw)| light(index, raw))
                .collect(),
            None => defaults.lights,
        },
    }
}

/// What resolving the texture maps needs: the text, for spans, and the
/// folder image paths are relative to.
struct Context<'a> {
    text: &'a str,
    locations: &'a Locations,
    file_name: &'a str,
    base: &'a Path,
}

impl Context<'_> {
    /// The maps as declared, their defaults applied and their images read.
    fn textures(&self, raw: RawTextures) -> Result<Textures, SpecError> {
        let defaults = Textures::default();
        Ok(Textures {
            diffuse: self.map(raw.diffuse, Slot::Diffuse)?,
            specular: self.map(raw.specular, Slot::Specular)?,
            normal: self.map(raw.normal, Slot::Normal)?,
            bump: self.map(raw.bump, Slot::Bump)?,
            bump_scale: raw.bump_scale.unwrap_or(defaults.bump_scale),
            environment: match raw.environment {
                Some(e) => Some(self.environment(e)?),
                None => None,
            },
            reflectivity: raw.reflectivity.unwrap_or(defaults.reflectivity),
        })
    }

    fn map(&self, raw: Option<RawMap>, slot: Slot) -> Result<Option<Map>, SpecError> {
        let path = format!("textures.{}", slot.field());
        Ok(Some(match raw {
            None => return Ok(None),
            Some(RawMap::Checker { size, a, b }) => Map::pattern(Texture::Checker { size, a, b }),
            Some(RawMap::Gradient { size, from, to }) => {
                Map::pattern(Texture::Gradient { size, from, to })
            }
            Some(RawMap::Texels { size, texels }) => Map::pattern(Texture::Texels { size, texels }),
            Some(RawMap::Map {
                source,
                filter,
                mipmaps,
                address,
                address_u,
                address_v,
                color_space,
            }) => {
                let Some(source) = source else {
                    return Err(self.missing(&path, "source", "Map"));
                };
                let defaults = Sampling::declared(slot);
                let both = address.unwrap_or(defaults.address[0]);
                let sampling = Sampling {
                    filter: filter.unwrap_or(defaults.filter),
                    mipmaps: mipmaps_or(mipmaps, defaults.mipmaps),
                    address: [address_u.unwrap_or(both), address_v.unwrap_or(both)],
                    color_space: color_space.unwrap_or(defaults.color_space),
                };
                Map::declared(self.source(source, &format!("{path}.source"))?, sampling)
            }
        }))
    }

    fn environment(&self, raw: RawEnvironment) -> Result<Environment, SpecError> {
        let path = "textures.environment";
        match raw {
            RawEnvironment::Cube { faces } => Ok(Environment::cube(faces)),
            RawEnvironment::CubeMap {
                faces,
                filter,
                mipmaps,
                color_space,
            } => {
                let Some(faces) = faces else {
                    return Err(self.missing(path, "faces", "CubeMap"));
                };
                let defaults = Sampling::declared(Slot::Environment);
                let faces = faces
                    .into_iter()
                    .enumerate()
                    .map(|(k, face)| self.source(face, &format!("{path}.faces[{k}]")))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Environment {
                    faces,
                    sampling: Sampling {
                        filter: filter.unwrap_or(defaults.filter),
                        mipmaps: mipmaps_or(mipmaps, defaults.mipmaps),
                        address: [super::Address::ClampToEdge; 2],
                        color_space: color_space.unwrap_or(defaults.color_space),
                    },
                    bare: false,
                })
            }
        }
    }

    /// A source; an image is read and decoded, and a failure is reported
    /// at `path` with the image file's name.
    fn source(&self, raw: RawSource, path: &str) -> Result<Source, SpecError> {
        Ok(Source::Pattern(match raw {
            RawSource::Checker { size, a, b } => Texture::Checker { size, a, b },
            RawSource::Gradient { size, from, to } => Texture::Gradient { size, from, to },
            RawSource::Texels { size, texels } => Texture::Texels { size, texels },
            RawSource::Image(file) => return self.image(file, path).map(Source::Image),
        }))
    }

    fn image(&self, file: String, path: &str) -> Result<ImageFile, SpecError> {
        let resolved = self.base.join(&file);
        let shown = Path::new(self.file_name)
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join(&file)
            .display()
            .to_string();
        let fail = |message: String| {
            let error = SpecError::new(Kind::Image, self.file_name, message)
                .in_field(Some(path))
                .allowing(
                    "a PNG file, its path relative to the spec's folder: 8- or 16-bit \
                     greyscale, RGB or RGBA (with or without alpha), or a palette; not interlaced",
                );
            match self.locations.span_of(path) {
                Some(span) => error.at(self.text, span),
                None => error,
            }
        };
        let bytes = match std::fs::read(&resolved) {
            Ok(bytes) => bytes,
            Err(err) => {
                return Err(
                    fail(format!("{path}: cannot read the image {shown}: {err}")).with_source(err),
                );
            }
        };
        let decoded = crate::texture::png::decode(&bytes).map_err(|err| {
            fail(format!(
                "{path}: the image {shown} is not a PNG lightc reads: {err}"
            ))
        })?;
        Ok(ImageFile {
            path: file,
            resolved,
            decoded: std::sync::Arc::new(decoded),
        })
    }

    /// A declaration without a required field.
    fn missing(&self, path: &str, field: &str, what: &str) -> SpecError {
        let error = SpecError::new(
            Kind::MissingField,
            self.file_name,
            format!("{path} is a `{what}(...)` without its `{field}`"),
        )
        .in_field(Some(path))
        .allowing(match field {
            "faces" => {
                "`faces: [+x, -x, +y, -y, +z, -z]`, each an `Image(\"file.png\")` or a pattern"
            }
            _ => "`source: Image(\"file.png\")`, or a pattern such as `source: Checker(...)`",
        });
        match self.locations.span_of(path) {
            Some(span) => error.at(self.text, span),
            None => error,
        }
    }
}

/// `mipmaps` as written, or `default` where it was left out.
fn mipmaps_or(raw: RawMipmaps, default: Mipmaps) -> Mipmaps {
    match raw {
        RawMipmaps::None => Mipmaps::None,
        RawMipmaps::Nearest => Mipmaps::Nearest,
        RawMipmaps::Linear => Mipmaps::Linear,
        RawMipmaps::Unset => default,
    }
}

/// Applies GL's initial fog parameters to the fields left out.
fn fog(raw: RawFog) -> Fog {
    let defaults = Fog::default();
    Fog {
        mode: raw.mode.unwrap_or(defaults.mode),
        density: raw.density.unwrap_or(defaults.density),
        start: raw.start.unwrap_or(defaults.start),
        end: raw.end.unwrap_or(defaults.end),
        color: raw.color.unwrap_or(defaults.color),
    }
}

/// Applies the default ABI's choices to every field that was left out.
fn abi(raw: RawAbi) -> crate::abi::Abi {
    use crate::abi::{AttributeKind, Slot, TransformSource, UserTransforms};
    let mut abi = crate::abi::Abi::default();
    if let Some(prefix) = raw.prefix {
        abi.prefix = prefix;
    }
    abi.import_path = raw.import_path;
    if let Some(entry_points) = raw.entry_points {
        if let Some(vertex) = entry_points.vertex {
            abi.vertex_entry = vertex;
        }
        if let Some(fragment) = entry_points.fragment {
            abi.fragment_entry = fragment;
        }
    }
    if let Some(attributes) = raw.attributes {
        for (kind, raw) in [
            (AttributeKind::Position, attributes.position),
            (AttributeKind::Normal, attributes.normal),
            (AttributeKind::TexCoord, attributes.texcoord),
            (AttributeKind::Tangent, attributes.tangent),
        ] {
            let Some(raw) = raw else { continue };
            let attribute = abi.attributes.get_mut(kind);
            attribute.location = raw.location.unwrap_or(attribute.location);
            attribute.format = raw.format.unwrap_or(attribute.format);
        }
    }
    if let Some(uniforms) = raw.uniforms {
        let block = &mut abi.uniforms;
        block.slot.group = uniforms.group.unwrap_or(block.slot.group);
        block.slot.binding = uniforms.binding.unwrap_or(block.slot.binding);
        block.struct_name = uniforms.struct_name;
        block.member_prefix = uniforms.member_prefix.unwrap_or_default();
    }
    if let Some(textures) = raw.textures {
        let t = &mut abi.textures;
        t.group = textures.group.unwrap_or(t.group);
        t.sampler = textures.sampler.unwrap_or(t.sampler);
        t.first = textures.first_binding.unwrap_or(t.first);
    }
    abi.transforms = match raw.transforms {
        None | Some(RawTransforms::Block) => TransformSource::Block,
        Some(RawTransforms::User {
            group,
            binding,
            struct_name,
            model_view,
            projection,
            normal_matrix,
        }) => TransformSource::User(UserTransforms {
            slot: Slot { group, binding },
            struct_name,
            model_view: model_view.unwrap_or_else(|| "model_view".into()),
            projection: projection.unwrap_or_else(|| "projection".into()),
            normal_matrix: normal_matrix.unwrap_or_else(|| "normal_matrix".into()),
        }),
    };
    abi
}

/// Turns the `dynamic` paths into parameters, sorted and without repeats.
fn resolve_dynamic(
    paths: &[String],
    scene: &Scene,
    text: &str,
    file_name: &str,
) -> Result<Vec<Param>, SpecError> {
    let mut params = Vec::new();
    for (index, path) in paths.iter().enumerate() {
        match Param::parse_path(path, scene.lights.len(), scene.back.is_some()) {
            Ok(found) => params.extend(found),
            Err(message) => {
                let field = format!("dynamic[{index}]");
                // A suggestion only for a name that is no parameter at all, not
                // for a light or back material the scene lacks.
                let suggestion = message
                    .ends_with("is not a parameter")
                    .then(|| Param::suggestion(path, scene.lights.len(), scene.back.is_some()))
                    .flatten();
                let error = SpecError::new(Kind::UnknownParam, file_name, message)
                    .in_field(Some(field.as_str()))
                    .allowing(super::param::ALLOWED_PATHS)
                    .suggesting(suggestion.as_deref());
                return Err(match Locations::scan(text).span_of(&field) {
                    Some(span) => error.at(text, span),
                    None => error,
                });
            }
        }
    }
    params.sort();
    params.dedup();
    Ok(params)
}

fn material(raw: RawMaterial) -> Material {
    let defaults = Material::default();
    Material {
        ambient: raw.ambient.unwrap_or(defaults.ambient),
        diffuse: raw.diffuse.unwrap_or(defaults.diffuse),
        specular: raw.specular.unwrap_or(defaults.specular),
        emission: raw.emission.unwrap_or(defaults.emission),
        shininess: raw.shininess.unwrap_or(defaults.shininess),
    }
}

fn light(index: usize, raw: RawLight) -> Light {
    let defaults = Light::gl_default(index);
    Light {
        position: raw.position.unwrap_or(defaults.position),
        ambient: raw.ambient.unwrap_or(defaults.ambient),
        diffuse: raw.diffuse.unwrap_or(defaults.diffuse),
        specular: raw.specular.unwrap_or(defaults.specular),
        spot_direction: raw.spot_direction.unwrap_or(defaults.spot_direction),
        spot_exponent: raw.spot_exponent.unwrap_or(defaults.spot_exponent),
        spot_cutoff: raw.spot_cutoff.unwrap_or(defaults.spot_cutoff),
        constant_attenuation: raw
            .constant_attenuation
            .unwrap_or(defaults.constant_attenuation),
        linear_attenuation: raw
            .linear_attenuation
            .unwrap_or(defaults.linear_attenuation),
        quadratic_attenuation: raw
            .quadratic_attenuation
            .unwrap_or(defaults.quadratic_attenuation),
        shape: raw.shape.unwrap_or(defaults.shape),
    }
}

/// Reports the first byte that is not UTF-8, at its line and column.
fn not_utf8(source: &[u8], err: &std::str::Utf8Error, file_name: &str) -> SpecError {
    let valid = err.valid_up_to();
    // The lossy text equals the source up to `valid`, then has one U+FFFD (3 bytes).
    let lossy = String::from_utf8_lossy(source);
    let locations = Locations::scan(&lossy);
    let bad = source.get(valid).copied().unwrap_or(0);
    let message = match err.error_len() {
        Some(_) => format!("the file is not valid UTF-8: byte 0x{bad:02X} does not belong here"),
        None => {
            format!("the file is not valid UTF-8: it ends inside a character (byte 0x{bad:02X})")
        }
    };
    SpecError::new(Kind::NotUtf8, file_name, message)
        .at(&lossy, valid..valid + '\u{fffd}'.len_utf8())
        .in_field(known(locations.path_at(valid)))
        .allowing("UTF-8 text")
}

/// Codes where the text ending early is the likely cause, when ron stops at the end.
fn ends_early(code: &RonError) -> bool {
    !matches!(
        code,
        RonError::ExpectedStringEnd
            | RonError::UnclosedBlockComment
            | RonError::UnclosedLineComment
            | RonError::InvalidEscape(_)
            | RonError::NoSuchStructField { .. }
            | RonError::NoSuchEnumVariant { .. }
            | RonError::DuplicateStructField { .. }
            | RonError::ExpectedDifferentStructName { .. }
    )
}

/// Turns one of ron's errors into a diagnostic with a field path and what is allowed.
fn from_ron(err: &SpannedError, text: &str, locations: &Locations, file_name: &str) -> SpecError {
    let start = locate::offset_of(text, err.span.start.line, err.span.start.col);
    let end = locate::offset_of(text, err.span.end.line, err.span.end.col).max(start);

    if locations.only_trivia_after(end) && ends_early(&err.code) {
        if let Some(&open) = locations.unclosed.last() {
            return unclosed_bracket(text, locations, open, file_name);
        }
    }
    if let RonError::Message(message) = &err.code {
        if message.contains("RawNormalize") {
            return wrong_normalize(text, locations, file_name, start);
        }
    }
    let culprit = Culprit::new(text, locations, file_name, start);
    if let Some(error) = culprit.mismatched_bracket(&err.code) {
        return error;
    }
    culprit
        .misnamed(&err.code)
        .or_else(|| culprit.wrong_value(&err.code))
        .or_else(|| culprit.wrong_length(&err.code))
        .unwrap_or_else(|| culprit.syntax_error(&err.code))
}

/// `normalize` is neither a boolean nor `Rescale`: ron reads it through an
/// untagged enum, whose error says nothing of where or what.
fn wrong_normalize(text: &str, locations: &Locations, file_name: &str, start: usize) -> SpecError {
    let span = locations
        .span_of("normalize")
        .unwrap_or(start..(start + 1).min(text.len()));
    let written = text.get(span.clone()).unwrap_or("").trim();
    let shape = Shape::Normalize;
    SpecError::new(
        Kind::WrongType,
        file_name,
        format!("normalize must be {}, found `{written}`", shape.noun()),
    )
    .at(text, span)
    .in_field(Some("normalize"))
    .allowing(shape.allowed())
}

/// The bracket that closes `bracket`.
fn closing(bracket: &str) -> &'static str {
    match bracket {
        "[" => "]",
        "{" => "}",
        _ => ")",
    }
}

/// The file ends while the bracket at `open` is still open.
fn unclosed_bracket(text: &str, locations: &Locations, open: usize, file_name: &str) -> SpecError {
    let bracket = text.get(open..open + 1).unwrap_or("(");
    let close = closing(bracket);
    SpecError::new(
        Kind::Syntax,
        file_name,
        format!("unclosed `{bracket}`: the file ends before its `{close}`"),
    )
    .at(text, open..open + 1)
    .in_field(known(locations.path_at(open)))
    .allowing(format!("a `{close}` to close it"))
}

/// Where ron stopped, and what the scanner knows of that place: what every
/// message of [`from_ron`] past an unclosed bracket is built from.
struct Culprit<'a> {
    text: &'a str,
    locations: &'a Locations,
    file_name: &'a str,
    /// The byte offset where ron's span starts.
    start: usize,
    /// The index of the first token at or after `start`.
    token_index: usize,
    /// That token, if the text has one there.
    token: Option<&'a Token>,
    /// That token's span, or the empty span at the end of the text.
    span: Range<usize>,
    /// The field path at the culprit, as written.
    path: Option<String>,
    /// The shape the schema gives that path.
    shape: Option<Shape>,
    /// The innermost enclosing field that the scene really has.
    field: Option<String>,
    /// The culprit, described for a "found ..." clause.
    found: String,
}

impl<'a> Culprit<'a> {
    /// The culprit of an error whose span starts at `start`.
    fn new(text: &'a str, locations: &'a Locations, file_name: &'a str, start: usize) -> Self {
        // ron's span often starts in the whitespace before the culprit: move to the next token.
        let token_index = locations.token_index_from(start);
        let token = locations.tokens.get(token_index);
        let span: Range<usize> = token.map_or(text.len()..text.len(), |token| token.span.clone());
        let path = locations.path_at(span.start).map(str::to_owned);
        let shape = schema::shape_of(path.as_deref().unwrap_or(""));
        let field = known(path.as_deref());
        let found = describe(text, locations, token_index);
        Culprit {
            text,
            locations,
            file_name,
            start,
            token_index,
            token,
            span,
            path,
            shape,
            field,
            found,
        }
    }

    /// The path as written, or `fallback` where there is none.
    fn subject<'s>(&'s self, fallback: &'s str) -> &'s str {
        self.path.as_deref().unwrap_or(fallback)
    }

    /// A syntax error at the culprit.
    fn syntax(&self, message: String) -> SpecError {
        SpecError::new(Kind::Syntax, self.file_name, message)
            .at(self.text, self.span.clone())
            .in_field(self.field.clone())
    }

    /// An error of `kind` at the culprit, in the enclosing field.
    fn error(&self, kind: Kind, message: String) -> SpecError {
        SpecError::new(kind, self.file_name, message)
            .at(self.text, self.span.clone())
            .in_field(self.field.clone())
    }

    /// Where a value of the wrong type is reported: the whole value when it starts here.
    fn value_span(&self) -> Range<usize> {
        self.path
            .as_deref()
            .and_then(|path| self.locations.span_of(path))
            .filter(|span| span.start == self.span.start)
            .unwrap_or_else(|| self.span.clone())
    }

    /// A value that is not of `shape`.
    fn wrong_type(&self, shape: Shape) -> SpecError {
        let found = &self.found;
        let message = match shape {
            Shape::Scene => format!("expected `Scene(...)`, found {found}"),
            _ => format!(
                "{} must be {}, found {found}",
                self.subject("the spec"),
                shape.noun()
            ),
        };
        SpecError::new(Kind::WrongType, self.file_name, message)
            .at(self.text, self.value_span())
            .in_field(self.field.clone())
            .allowing(shape.allowed())
    }

    /// A closing bracket that does not match the innermost open one.
    fn mismatched_bracket(&self, code: &RonError) -> Option<SpecError> {
        let token = self
            .token
            .filter(|token| matches!(token.kind, TokenKind::Close(_)))?;
        let &(close, open) = self
            .locations
            .mismatched
            .iter()
            .find(|(close, _)| *close == token.span.start)
            .filter(|_| ends_early(code))?;
        let (line, column) = locate::line_column(self.text, open);
        let bracket = self.text.get(open..open + 1).unwrap_or("(");
        let expected = closing(bracket);
        let found = self.text.get(close..close + 1).unwrap_or(")");
        Some(
            SpecError::new(
                Kind::Syntax,
                self.file_name,
                format!("mismatched `{found}`: the `{bracket}` at {line}:{column} is still open"),
            )
            .at(self.text, close..close + 1)
            .in_field(known(self.locations.path_at(open)))
            .allowing(format!("a `{expected}` to close the `{bracket}` first")),
        )
    }

    /// Errors in the names the text writes: struct names, fields and
    /// variants that do not exist, fields missing or given twice.
    fn misnamed(&self, code: &RonError) -> Option<SpecError> {
        Some(match code {
            RonError::ExpectedDifferentStructName { found, .. } if found == "None" => {
                let subject = self.subject("this field");
                self.error(
                    Kind::WrongType,
                    format!("{subject} is `Some(None)`; write `None` without `Some`"),
                )
                .allowing(
                    self.shape
                        .map_or_else(|| "`None`".to_owned(), Shape::allowed),
                )
            }
            RonError::ExpectedDifferentStructName { expected, found } => self
                .error(
                    Kind::WrongStructName,
                    format!(
                        "wrong struct name `{}`, expected `{expected}`",
                        quote(found)
                    ),
                )
                .allowing(format!("`{expected}(...)`, or `(...)` with no name")),
            RonError::NoSuchStructField {
                expected, found, ..
            } => self.unknown_field(expected, found),
            RonError::NoSuchEnumVariant {
                expected, found, ..
            } => {
                let noun = self.shape.map_or("a variant", Shape::noun);
                self.error(
                    Kind::UnknownVariant,
                    format!("`{}` is not {noun}", quote(found)),
                )
                .allowing(one_of(expected))
                .suggesting(suggest::closest(found, expected.iter().copied()))
            }
            RonError::MissingStructField { field: name, .. } => self.missing_field(name),
            RonError::DuplicateStructField { field: name, .. } => self
                .error(
                    Kind::DuplicateField,
                    format!("field `{name}` is given twice"),
                )
                .allowing("each field at most once"),
            _ => return None,
        })
    }

    /// A field that its owner does not have.
    fn unknown_field(&self, expected: &[&str], found: &str) -> SpecError {
        // The scanner knows the name is a field only once it has seen the `:` after it.
        let written = self.subject("");
        let unknown = if written == found || written.ends_with(&format!(".{found}")) {
            written.to_owned()
        } else {
            join(self.field.as_deref().unwrap_or(""), found)
        };
        let owner = schema::parent(&unknown).unwrap_or("");
        let owner = if owner.is_empty() {
            "the scene".to_owned()
        } else {
            owner.to_owned()
        };
        SpecError::new(
            Kind::UnknownField,
            self.file_name,
            format!("unknown field `{}` in {owner}", quote(found)),
        )
        .at(self.text, self.span.clone())
        .in_field(Some(unknown))
        .allowing(one_of(expected))
        .suggesting(suggest::closest(found, expected.iter().copied()))
    }

    /// A required field left out: only a texture pattern's fields are required.
    fn missing_field(&self, name: &str) -> SpecError {
        let owner = self.field.clone().unwrap_or_default();
        let owner_shape = schema::shape_of(&owner).unwrap_or(Shape::Scene);
        let subject = if owner.is_empty() {
            "the scene".to_owned()
        } else {
            owner.clone()
        };
        SpecError::new(
            Kind::MissingField,
            self.file_name,
            format!("{subject} is missing its field `{name}`"),
        )
        .at(
            self.text,
            self.locations
                .span_of(&owner)
                .unwrap_or_else(|| self.span.clone()),
        )
        .in_field(Some(owner.as_str()))
        .allowing(owner_shape.allowed())
    }

    /// A value where the schema expects another shape: numbers ron cannot
    /// read, a name with parentheses, a suffix, a value out of range.
    fn wrong_value(&self, code: &RonError) -> Option<SpecError> {
        let shape = self.shape?;
        let subject = self.subject("the value");
        let found = &self.found;
        let is_number = self
            .token
            .is_some_and(|token| token.kind == TokenKind::Number);
        Some(match code {
            RonError::ExpectedComma
                if is_number
                    && self
                        .token
                        .is_some_and(|token| token.span.start < self.start) =>
            {
                // ron stopped inside a number it could not read as a float, such as `0x10`.
                self.error(
                    Kind::WrongType,
                    format!(
                        "{subject} must be {}, found {found}, which is not a decimal number",
                        shape.noun()
                    ),
                )
                .allowing(shape.allowed())
            }
            RonError::ExpectedComma if self.is_call() => self.call_for_value(shape),
            RonError::IntegerOutOfBounds => {
                let Shape::Number { range } = shape else {
                    return None;
                };
                // A negative texture size, read as an unsigned integer.
                SpecError::new(
                    Kind::OutOfRange,
                    self.file_name,
                    format!("{subject} is {found}, out of range"),
                )
                .at(self.text, self.value_span())
                .in_field(self.field.clone())
                .allowing(range.allowed())
            }
            RonError::ExpectedIdentifier
            | RonError::SuggestRawIdentifier(_)
            | RonError::InvalidIdentifier(_)
                if matches!(shape, Shape::Shading | Shape::Model)
                    && self.token.is_some_and(|token| {
                        !matches!(token.kind, TokenKind::Comma | TokenKind::Close(_))
                    }) =>
            {
                self.wrong_type(shape)
            }
            RonError::InvalidValueForType { .. } if is_number => {
                // ron reads `5f32` as an f32, which serde will not widen to f64.
                self.error(
                    Kind::WrongType,
                    format!(
                        "{subject} must be {}, found {found} with a type suffix",
                        shape.noun()
                    ),
                )
                .allowing(format!("{}, written without a suffix", shape.allowed()))
            }
            RonError::ExpectedFloat
            | RonError::ExpectedInteger
            | RonError::ExpectedBoolean
            | RonError::ExpectedString
            | RonError::ExpectedArray
            | RonError::ExpectedStructLike
            | RonError::ExpectedNamedStructLike(_)
            | RonError::ExpectedOption
            | RonError::ExpectedUnit
            | RonError::ExpectedMap
            | RonError::ExpectedChar
            | RonError::InvalidValueForType { .. } => self.wrong_type(shape),
            _ => return None,
        })
    }

    /// Whether the culprit is a `(` right after a name, as in `PerVertex(1)`.
    fn is_call(&self) -> bool {
        self.token
            .is_some_and(|token| token.kind == TokenKind::Open(b')'))
            && self
                .token_index
                .checked_sub(1)
                .and_then(|index| self.locations.tokens.get(index))
                .is_some_and(|before| {
                    before.kind == TokenKind::Ident
                        && Some(before.span.end) == self.token.map(|token| token.span.start)
                })
    }

    /// `PerVertex(1)`: a name with parentheses where a plain value of `shape` goes.
    fn call_for_value(&self, shape: Shape) -> SpecError {
        let subject = self.subject("the value");
        let before = &self.locations.tokens[self.token_index - 1];
        let found = describe(self.text, self.locations, self.token_index - 1);
        SpecError::new(
            Kind::WrongType,
            self.file_name,
            format!("{subject} must be {}, found {found}", shape.noun()),
        )
        .at(self.text, before.span.start..self.span.end)
        .in_field(self.field.clone())
        .allowing(shape.allowed())
    }

    /// A tuple or list of the wrong length: too few elements, or one too many.
    fn wrong_length(&self, code: &RonError) -> Option<SpecError> {
        match code {
            RonError::ExpectedDifferentLength { found, .. } => {
                let (Some(shape), Some(len)) = (self.shape, self.shape.and_then(Shape::len)) else {
                    return Some(self.syntax(lowercase_first(&code.to_string())));
                };
                let subject = self.subject("the value");
                let elements = if *found == 1 { "element" } else { "elements" };
                Some(
                    SpecError::new(
                        Kind::WrongType,
                        self.file_name,
                        format!(
                            "{subject} has {found} {elements}, but {} has {len}",
                            shape.noun()
                        ),
                    )
                    .at(
                        self.text,
                        self.locations
                            .span_of(self.subject(""))
                            .unwrap_or_else(|| self.span.clone()),
                    )
                    .in_field(self.field.clone())
                    .allowing(shape.allowed()),
                )
            }
            RonError::ExpectedStructLikeEnd | RonError::ExpectedArrayEnd
                if self.shape.is_none() =>
            {
                Some(self.too_many_elements())
            }
            _ => None,
        }
    }

    /// One element too many: the culprit is an element the tuple does not have.
    fn too_many_elements(&self) -> SpecError {
        let owner = self.path.as_deref().and_then(schema::parent);
        match owner.and_then(|owner| schema::shape_of(owner).map(|shape| (owner, shape))) {
            Some((owner, owner_shape)) if owner_shape.len().is_some() => SpecError::new(
                Kind::WrongType,
                self.file_name,
                format!(
                    "{owner} has too many elements: {} has {}",
                    owner_shape.noun(),
                    owner_shape.len().unwrap_or(0)
                ),
            )
            .at(self.text, self.span.clone())
            .in_field(Some(owner))
            .allowing(owner_shape.allowed()),
            _ => self.syntax("expected a closing bracket".to_owned()),
        }
    }

    /// The errors in the text's punctuation and tokens, and ron's own
    /// message for anything else.
    fn syntax_error(&self, code: &RonError) -> SpecError {
        let found = &self.found;
        match code {
            RonError::ExpectedStructLikeEnd => self
                .syntax("expected `)`".to_owned())
                .allowing("a `,` and another field, or `)` to close the struct"),
            RonError::ExpectedArrayEnd => self
                .syntax("expected `]`".to_owned())
                .allowing("a `,` and another element, or `]` to close the list"),
            RonError::SuggestRawIdentifier(name) | RonError::InvalidIdentifier(name) => self
                .syntax(format!("`{}` is not a valid field name", quote(name)))
                .allowing("a field name: letters, digits and `_`, not starting with a digit"),
            RonError::ExpectedIdentifier => self
                .syntax(format!("expected a field name or `)`, found {found}"))
                .allowing("a field `name: value`, or `)` to close the struct"),
            RonError::ExpectedComma => self
                .syntax(format!("expected `,`, found {found}"))
                .allowing("a `,` between fields and between elements"),
            RonError::ExpectedMapColon => self
                .syntax(format!("expected `:` after the field name, found {found}"))
                .allowing("`name: value`"),
            RonError::UnexpectedChar(_) if self.text.get(self.span.clone()) == Some("/") => self
                .syntax("a lone `/`: comments start with `//` or `/*`".to_owned())
                .allowing("`// to the end of the line` or `/* ... */`"),
            RonError::TrailingCharacters => self
                .syntax(format!("found {found} after the end of the scene"))
                .allowing("only whitespace and comments after the scene's closing `)`"),
            RonError::UnclosedBlockComment => {
                let open = self.locations.unclosed_comment.unwrap_or(self.span.start);
                SpecError::new(
                    Kind::Syntax,
                    self.file_name,
                    "unclosed block comment: the file ends inside it",
                )
                .at(self.text, open..open + 2)
                .in_field(known(self.locations.path_at(open)))
                .allowing("a `*/` to close every `/*`")
            }
            RonError::Eof => self.syntax("unexpected end of the file".to_owned()),
            RonError::NoSuchExtension(name) => self
                .syntax(format!("no RON extension is named `{}`", quote(name)))
                .allowing(
                    "`implicit_some`, `unwrap_newtypes`, `unwrap_variant_newtypes`, `explicit_struct_names`",
                ),
            RonError::ExceededRecursionLimit => self
                .syntax("values are nested too deeply".to_owned())
                .allowing("at most 128 levels of brackets"),
            code => self.syntax(lowercase_first(&code.to_string())),
        }
    }
}

/// Describes the token at `index` for a "found ..." clause.
fn describe(text: &str, locations: &Locations, index: usize) -> String {
    let Some(token) = locations.tokens.get(index) else {
        return "the end of the file".to_owned();
    };
    let mut written: String = text.get(token.span.clone()).unwrap_or("").to_owned();
    if written.chars().count() > 24 {
        written = written.chars().take(20).collect::<String>() + "...";
    }
    let next = locations.tokens.get(index + 1).map(|token| token.kind);
    match token.kind {
        TokenKind::Number if written.replace('_', "").parse::<f64>().is_ok() => {
            format!("the number `{written}`")
        }
        TokenKind::Text => format!("the string `{written}`"),
        TokenKind::Ident if written == "true" || written == "false" => {
            format!("the boolean `{written}`")
        }
        TokenKind::Ident if next == Some(TokenKind::Open(b')')) => format!("`{written}(...)`"),
        TokenKind::Ident => format!("`{written}`"),
        TokenKind::Open(b')') => "`(...)`".to_owned(),
        TokenKind::Open(b']') => "a list `[...]`".to_owned(),
        TokenKind::Open(_) => "a map `{...}`".to_owned(),
        _ => format!("`{written}`"),
    }
}

/// The innermost of `path` and its parents that the scene has, or `None` for the scene itself.
pub(crate) fn known(path: Option<&str>) -> Option<String> {
    let mut path = path?;
    while schema::shape_of(path).is_none() {
        path = schema::parent(path)?;
    }
    (!path.is_empty()).then(|| path.to_owned())
}

fn join(owner: &str, name: &str) -> String {
    if owner.is_empty() {
        name.to_owned()
    } else {
        format!("{owner}.{name}")
    }
}

/// "`a`", "`a` or `b`", "one of `a`, `b` or `c`".
fn one_of(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|name| format!("`{name}`")).collect();
    match quoted.as_slice() {
        [] => "nothing".to_owned(),
        [one] => one.clone(),
        [first, second] => format!("{first} or {second}"),
        [init @ .., last] => format!("one of {} or {last}", init.join(", ")),
    }
}

fn lowercase_first(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().chain(chars).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field that ron knows of has a shape, so every error can say what is allowed.
    #[test]
    fn every_raw_field_has_a_shape() {
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        for (text, owner) in [
            ("Scene(zzz: 1)", ""),
            ("Scene(front: (zzz: 1))", "front"),
            ("Scene(back: (zzz: 1))", "back"),
            ("Scene(lights: [(zzz: 1)])", "lights[0]"),
            ("Scene(fog: (zzz: 1))", "fog"),
            ("Scene(textures: (zzz: 1))", "textures"),
            ("Scene(ranges: (zzz: 1))", "ranges"),
            (
                "Scene(textures: (diffuse: Checker(zzz: 1)))",
                "textures.diffuse",
            ),
            (
                "Scene(textures: (diffuse: Gradient(zzz: 1)))",
                "textures.diffuse",
            ),
            (
                "Scene(textures: (diffuse: Texels(zzz: 1)))",
                "textures.diffuse",
            ),
            ("Scene(abi: (zzz: 1))", "abi"),
            ("Scene(abi: (entry_points: (zzz: 1)))", "abi.entry_points"),
            ("Scene(abi: (attributes: (zzz: 1)))", "abi.attributes"),
            (
                "Scene(abi: (attributes: (normal: (zzz: 1))))",
                "abi.attributes.normal",
            ),
            ("Scene(abi: (uniforms: (zzz: 1)))", "abi.uniforms"),
            ("Scene(abi: (textures: (zzz: 1)))", "abi.textures"),
            ("Scene(abi: (transforms: User(zzz: 1)))", "abi.transforms"),
        ] {
            let err = options.from_str::<RawScene>(text).err();
            let Some(RonError::NoSuchStructField { expected, .. }) = err.map(|err| err.code) else {
                panic!("{text}: expected an unknown-field error");
            };
            for field in expected {
                let path = if owner.is_empty() {
                    (*field).to_owned()
                } else {
                    format!("{owner}.{field}")
                };
                assert!(schema::shape_of(&path).is_some(), "{path} has no shape");
            }
        }
    }

    #[test]
    fn lists() {
        assert_eq!(one_of(&["a"]), "`a`");
        assert_eq!(one_of(&["a", "b"]), "`a` or `b`");
        assert_eq!(one_of(&["a", "b", "c"]), "one of `a`, `b` or `c`");
    }
}
