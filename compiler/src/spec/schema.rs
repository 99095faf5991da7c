//! What each field path holds, in words, for the "allowed" part of a diagnostic.
//!
//! This mirrors the structs in [`raw`](super::raw); a test in `parse` checks
//! that every field of every raw struct has a shape here.

/// The shape of the value at one path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// The top-level `Scene(...)`.
    Scene,
    /// `front`, or `back` when `none` is set.
    Material { none: bool },
    /// `lights`.
    Lights,
    /// One element of `lights`.
    Light,
    /// `shading`.
    Shading,
    /// `model`.
    Model,
    /// `accuracy`.
    Accuracy,
    /// A flag.
    Bool,
    /// `normalize`: a flag, or `Rescale`.
    Normalize,
    /// `ranges`: the declared input ranges.
    Ranges,
    /// `ranges.position`: a box's two corners.
    Box,
    /// One corner of a box.
    Corner,
    /// A declared range `(lo, hi)`; `range` says which values each end may take.
    Interval { range: Range },
    /// An RGBA colour.
    Colour,
    /// A light's homogeneous position.
    Position,
    /// A spotlight's direction.
    Direction,
    /// `model_view`.
    Matrix,
    /// One column of `model_view`.
    Column,
    /// A light's `shape`.
    Emitter,
    /// An area light's sample counts `(nu, nv)`, or a linear light's `n`.
    Samples,
    /// `fog`: `None`, or fog parameters.
    Fog,
    /// `fog.mode`.
    FogMode,
    /// `dynamic`: a list of parameter paths.
    Params,
    /// One element of `dynamic`.
    ParamPath,
    /// `textures`: the texture maps.
    Textures,
    /// One 2D map: `Map(...)`, or a bare `Checker(...)`, `Gradient(...)`
    /// or `Texels(...)`.
    Texture,
    /// A map's source: `Image("...")` or a pattern.
    Source,
    /// A map's `filter`.
    Filter,
    /// A map's `mipmaps`.
    Mipmaps,
    /// A map's address mode.
    Address,
    /// A map's `color_space`.
    ColorSpace,
    /// `output`.
    Output,
    /// A texture's `(width, height)`.
    TextureSize,
    /// A texel colour, each component in [0, 1].
    Texel,
    /// A texture's list of texels.
    Texels,
    /// `textures.environment`: `CubeMap(...)` or `Cube(faces: [...])`.
    Environment,
    /// A cube map's six faces.
    Faces,
    /// `abi`: the shader ABI's choices.
    Abi,
    /// `abi.entry_points`.
    EntryPoints,
    /// `abi.attributes`.
    Attributes,
    /// One of `abi.attributes`.
    Attribute,
    /// An attribute's `format`.
    Format,
    /// `abi.uniforms`.
    UniformBlock,
    /// `abi.textures`.
    TextureBindings,
    /// `abi.transforms`: `Block` or `User(...)`.
    Transforms,
    /// A name the shaders use: an entry point, a struct, a member.
    Name,
    /// `abi.uniforms.member_prefix`.
    MemberPrefix,
    /// `abi.import_path`: a naga_oil module path.
    ImportPath,
    /// One number; `range` says which values are allowed.
    Number { range: Range },
}

/// The allowed range of one number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Range {
    /// Any number of magnitude at most [`MAX_MAGNITUDE`](super::MAX_MAGNITUDE).
    Any,
    /// A colour component: magnitude at most [`MAX_COLOUR`](super::MAX_COLOUR).
    Colour,
    /// `shininess` and `spot_exponent`: [0, 128].
    Exponent,
    /// `spot_cutoff`: [0, 90] or 180.
    Cutoff,
    /// Attenuations and fog density: 0 or more (and at most `MAX_MAGNITUDE`).
    NonNegative,
    /// Texel components: [0, 1].
    Unit,
    /// A texture's width or height: a power of two from 1 to `MAX_TEXTURE_SIZE`.
    TextureSize,
    /// A vertex location: 0 to `abi::MAX_LOCATION`.
    Location,
    /// A bind group: 0 to `abi::MAX_GROUP`.
    Group,
    /// A binding: 0 to `abi::MAX_BINDING`.
    Binding,
    /// More than 0.
    Positive,
    /// `ranges.normal_spread`: [0, 180] degrees.
    Spread,
}

impl Range {
    /// What the range allows, in words.
    pub(crate) fn allowed(self) -> &'static str {
        match self {
            Range::Any => "a number from -2^126 to 2^126 (about 8.5e37, MAX_MAGNITUDE)",
            Range::Colour => "a colour component from -1024 to 1024 (2^10, MAX_COLOUR)",
            Range::Exponent => "0 to 128 inclusive",
            Range::Cutoff => "0 to 90 inclusive, or exactly 180 (no spotlight)",
            Range::NonNegative => "0 or more, at most 2^126 (about 8.5e37, MAX_MAGNITUDE)",
            Range::Unit => "0 to 1 inclusive",
            Range::TextureSize => "a power of two from 1 to 256 (MAX_TEXTURE_SIZE)",
            Range::Location => {
                "a whole number from 0 to 15 (WebGPU guarantees 16 vertex attributes)"
            }
            Range::Group => "a whole number from 0 to 3 (WebGPU guarantees 4 bind groups)",
            Range::Binding => {
                "a whole number from 0 to 999 (WebGPU guarantees 1000 bindings per bind group)"
            }
            Range::Positive => "more than 0",
            Range::Spread => "0 to 180 degrees inclusive",
        }
    }

    /// Whether `value` is in the range (finiteness is checked on its own).
    pub(crate) fn contains(self, value: f64) -> bool {
        match self {
            Range::Any => value.abs() <= super::MAX_MAGNITUDE,
            Range::Colour => value.abs() <= super::MAX_COLOUR,
            Range::Exponent => (0.0..=128.0).contains(&value),
            Range::Cutoff => (0.0..=90.0).contains(&value) || value == 180.0,
            Range::NonNegative => (0.0..=super::MAX_MAGNITUDE).contains(&value),
            Range::Unit => (0.0..=1.0).contains(&value),
            Range::Positive => value > 0.0,
            Range::Spread => (0.0..=180.0).contains(&value),
            Range::TextureSize => {
                (1.0..=f64::from(super::MAX_TEXTURE_SIZE)).contains(&value)
                    && (value as u32).is_power_of_two()
                    && value.fract() == 0.0
            }
            Range::Location => whole(value, crate::abi::MAX_LOCATION),
            Range::Group => whole(value, crate::abi::MAX_GROUP),
            Range::Binding => whole(value, crate::abi::MAX_BINDING),
        }
    }
}

/// Whether `value` is a whole number from 0 to `max`.
fn whole(value: f64, max: u32) -> bool {
    (0.0..=f64::from(max)).contains(&value) && value.fract() == 0.0
}

impl Shape {
    /// How many elements a tuple of this shape has.
    pub(crate) fn len(self) -> Option<usize> {
        match self {
            Shape::Colour | Shape::Texel | Shape::Position | Shape::Matrix | Shape::Column => {
                Some(4)
            }
            Shape::TextureSize | Shape::Box | Shape::Interval { .. } => Some(2),
            Shape::Corner => Some(3),
            Shape::Direction => Some(3),
            _ => None,
        }
    }

    /// A short noun phrase for messages ("a number", "a colour").
    pub(crate) fn noun(self) -> &'static str {
        match self {
            Shape::Scene => "a scene",
            Shape::Material { .. } => "a material",
            Shape::Lights => "a list of lights",
            Shape::Light => "a light",
            Shape::Shading => "a shading mode",
            Shape::Model => "a lighting model",
            Shape::Accuracy => "an accuracy tier",
            Shape::Bool => "a boolean",
            Shape::Normalize => "a boolean or `Rescale`",
            Shape::Ranges => "a set of declared input ranges",
            Shape::Box => "a box",
            Shape::Corner => "a box corner",
            Shape::Interval { .. } => "a range",
            Shape::Colour => "a colour",
            Shape::Position => "a position",
            Shape::Direction => "a direction",
            Shape::Matrix => "a matrix",
            Shape::Column => "a matrix column",
            Shape::Emitter => "a light shape",
            Shape::Fog => "fog parameters",
            Shape::FogMode => "a fog mode",
            Shape::Samples => "a sample count",
            Shape::Params => "a list of parameter paths",
            Shape::ParamPath => "a parameter path",
            Shape::Textures => "a set of texture maps",
            Shape::Texture => "a texture",
            Shape::Source => "a texture source",
            Shape::Filter => "a filter",
            Shape::Mipmaps => "a mipmap mode",
            Shape::Address => "an address mode",
            Shape::ColorSpace => "a colour space",
            Shape::Output => "an output encoding",
            Shape::TextureSize => "a texture size",
            Shape::Texel => "a texel colour",
            Shape::Texels => "a list of texel colours",
            Shape::Environment => "an environment map",
            Shape::Faces => "a list of cube faces",
            Shape::Abi => "a shader ABI",
            Shape::EntryPoints => "entry point names",
            Shape::Attributes => "a set of vertex attributes",
            Shape::Attribute => "a vertex attribute",
            Shape::Format => "a vertex format",
            Shape::UniformBlock => "a uniform block",
            Shape::TextureBindings => "texture bindings",
            Shape::Transforms => "a transform source",
            Shape::Name => "a name",
            Shape::MemberPrefix => "a member prefix",
            Shape::ImportPath => "an import path",
            Shape::Number { .. } => "a number",
        }
    }

    /// What would be accepted here, in words, with an example.
    pub(crate) fn allowed(self) -> String {
        match self {
            Shape::Scene => "`Scene(...)`, or `(...)` with no name; the smallest is `Scene()`".into(),
            Shape::Material { none: false } => "a material `(ambient: ..., diffuse: ..., specular: ..., emission: ..., shininess: ...)`".into(),
            Shape::Material { none: true } => "`None`, or a material `(ambient: ..., diffuse: ..., specular: ..., emission: ..., shininess: ...)`".into(),
            Shape::Lights => format!("a list of at most {} lights `[(position: ...), ...]`", super::MAX_LIGHTS),
            Shape::Light => "a light `(position: ..., diffuse: ..., ...)`".into(),
            Shape::Shading => "`PerVertex` or `PerFragment`".into(),
            Shape::Model => "`BlinnPhong`, `Phong`, `Lambert` or `NormalizedBlinnPhong`".into(),
            Shape::Accuracy => "`Exact`, `Fast`, `Approximate` or `Half`".into(),
            Shape::Bool => "`true` or `false`".into(),
            Shape::Normalize => "`true` (GL_NORMALIZE), `false`, or `Rescale` (GL_RESCALE_NORMAL)".into(),
            Shape::Ranges => "declared ranges `(position: ((x, y, z), (x, y, z)), normal_length: (lo, hi), normal_spread: degrees, model_view_scale: (lo, hi), eye_distance: (lo, hi), eye_depth: (lo, hi))`, each optional".into(),
            Shape::Box => "2 corners `((x, y, z), (x, y, z))`, the least and the greatest".into(),
            Shape::Corner => "3 numbers `(x, y, z)`".into(),
            Shape::Interval { range } => format!("2 numbers `(lo, hi)` with lo ≤ hi, each {}", range.allowed()),
            Shape::Colour => "4 numbers `(r, g, b, a)`, each from -1024 to 1024".into(),
            Shape::Position => "4 numbers `(x, y, z, w)`, w = 0 for a directional light".into(),
            Shape::Direction => "3 numbers `(x, y, z)`".into(),
            Shape::Matrix => "4 columns of 4 numbers `((x, x, x, 0), (y, y, y, 0), (z, z, z, 0), (t, t, t, 1))`".into(),
            Shape::Column => "4 numbers `(a, b, c, d)`".into(),
            Shape::Emitter => "`Point`, `Area(u: (x, y, z), v: (x, y, z), samples: (nu, nv))` or `Linear(axis: (x, y, z), samples: n)`".into(),
            Shape::Fog => "`None`, or fog `(mode: Linear, start: ..., end: ..., color: ...)` or `(mode: Exp, density: ..., color: ...)`".into(),
            Shape::FogMode => "`Linear`, `Exp` or `Exp2`".into(),
            Shape::Samples => format!("whole numbers of at least 1, at most {} samples in all", super::MAX_SAMPLES_PER_LIGHT),
            Shape::Params => "a list of field paths `[\"lights[0].position\", \"front.shininess\"]`".into(),
            Shape::ParamPath => format!("a string naming {}", super::param::ALLOWED_PATHS),
            Shape::Textures => "texture maps `(diffuse: ..., specular: ..., normal: ..., bump: ..., bump_scale: ..., environment: ..., reflectivity: ...)`".into(),
            Shape::Texture => "`Map(source: Image(\"file.png\"), filter: ..., mipmaps: ..., address: ..., color_space: ...)`, or a bare pattern `Checker(size: (w, h), a: colour, b: colour)`, `Gradient(size: (w, h), from: colour, to: colour)` or `Texels(size: (w, h), texels: [colour, ...])`".into(),
            Shape::Source => "`Image(\"file.png\")` (relative to the spec's folder), `Checker(size: (w, h), a: colour, b: colour)`, `Gradient(size: (w, h), from: colour, to: colour)` or `Texels(size: (w, h), texels: [colour, ...])`".into(),
            Shape::Filter => "`Nearest` or `Linear`".into(),
            Shape::Mipmaps => "`None`, `Nearest` or `Linear`".into(),
            Shape::Address => "`Repeat`, `ClampToEdge` or `MirroredRepeat`".into(),
            Shape::ColorSpace => "`Srgb` (colour maps) or `Linear` (normal and height maps)".into(),
            Shape::Output => "`Linear` (the default) or `Srgb` (for a UNORM framebuffer shown as sRGB)".into(),
            Shape::TextureSize => "2 whole numbers `(width, height)`, each a power of two from 1 to 256".into(),
            Shape::Texel => "4 numbers `(r, g, b, a)`, each from 0 to 1".into(),
            Shape::Texels => "a list of `width × height` colours `[(r, g, b, a), ...]`, row by row".into(),
            Shape::Environment => "`CubeMap(faces: [+x, -x, +y, -y, +z, -z], filter: ..., mipmaps: ..., color_space: ...)`, or `Cube(faces: [...])` of patterns; each face a square image or pattern of one size".into(),
            Shape::Faces => "a list of 6 square faces of one size, in the order +x, -x, +y, -y, +z, -z, each an `Image(\"file.png\")` or a pattern".into(),
            Shape::Abi => "an ABI `(prefix: ..., import_path: ..., entry_points: ..., attributes: ..., uniforms: ..., textures: ..., transforms: ...)`".into(),
            Shape::EntryPoints => "`(vertex: \"vs_main\", fragment: \"fs_main\")`".into(),
            Shape::Attributes => "attributes `(position: ..., normal: ..., texcoord: ..., tangent: ...)`".into(),
            Shape::Attribute => "`(location: n, format: Float32x3)`".into(),
            Shape::Format => "`Float32x2`, `Float32x3`, `Float32x4`, `Float16x2` or `Float16x4`".into(),
            Shape::UniformBlock => "`(group: g, binding: b, struct_name: \"Name\", member_prefix: \"u_\")`".into(),
            Shape::TextureBindings => "`(group: g, sampler: b, first_binding: b)`".into(),
            Shape::Transforms => "`Block`, or `User(group: g, binding: b, struct_name: \"Name\", model_view: \"...\", projection: \"...\", normal_matrix: \"...\")`".into(),
            Shape::Name => format!("a string of {}", crate::abi::IDENTIFIER_ALLOWED),
            Shape::MemberPrefix => "a string of ASCII letters, digits and `_`, starting with a letter, such as \"u_\"".into(),
            Shape::ImportPath => "a string of names joined by `::`, such as \"lighting::scene\"".into(),
            Shape::Number { range: Range::Any } => "a number, such as `1.0`".into(),
            Shape::Number { range } => format!("a number, {}", range.allowed()),
        }
    }
}

/// One step of a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Step<'a> {
    Field(&'a str),
    Index(usize),
}

fn steps(path: &str) -> Option<Vec<Step<'_>>> {
    let mut steps = Vec::new();
    let mut rest = path;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix('[') {
            let close = after.find(']')?;
            steps.push(Step::Index(after[..close].parse().ok()?));
            rest = &after[close + 1..];
        } else {
            let after = rest.strip_prefix('.').unwrap_or(rest);
            let end = after.find(['.', '[']).unwrap_or(after.len());
            steps.push(Step::Field(&after[..end]));
            rest = &after[end..];
        }
    }
    Some(steps)
}

/// The shape at `path` (`""` is the scene), or `None` when the scene has no such path.
pub(crate) fn shape_of(path: &str) -> Option<Shape> {
    let steps = steps(path)?;
    let mut shape = Shape::Scene;
    for step in steps {
        shape = child(shape, step)?;
    }
    Some(shape)
}

/// The path of the value that contains `path`: `lights[3]` for `lights[3].spot_cutoff`.
pub(crate) fn parent(path: &str) -> Option<&str> {
    if path.is_empty() {
        return None;
    }
    let cut = path.rfind(['.', '[']).unwrap_or(0);
    Some(&path[..cut])
}

fn child(shape: Shape, step: Step<'_>) -> Option<Shape> {
    use Shape::*;
    let any = Number { range: Range::Any };
    Some(match (shape, step) {
        (Scene, Step::Field(name)) => match name {
            "shading" => Shading,
            "model" => Model,
            "accuracy" => Accuracy,
            "local_viewer" | "two_side" | "separate_specular" => Bool,
            "normalize" => Normalize,
            "ranges" => Ranges,
            "scene_ambient" => Colour,
            "model_view" => Matrix,
            "front" => Material { none: false },
            "back" => Material { none: true },
            "lights" => Lights,
            "dynamic" => Params,
            "fog" => Fog,
            "textures" => Textures,
            "abi" => Abi,
            "output" => Output,
            _ => return None,
        },
        (Abi, Step::Field(name)) => match name {
            "prefix" => Name,
            "import_path" => ImportPath,
            "entry_points" => EntryPoints,
            "attributes" => Attributes,
            "uniforms" => UniformBlock,
            "textures" => TextureBindings,
            "transforms" => Transforms,
            _ => return None,
        },
        (EntryPoints, Step::Field("vertex" | "fragment")) => Name,
        (Attributes, Step::Field("position" | "normal" | "texcoord" | "tangent")) => Attribute,
        (Attribute, Step::Field("location")) => Number {
            range: Range::Location,
        },
        (Attribute, Step::Field("format")) => Format,
        (UniformBlock | TextureBindings | Transforms, Step::Field("group")) => Number {
            range: Range::Group,
        },
        (UniformBlock | Transforms, Step::Field("binding"))
        | (TextureBindings, Step::Field("sampler" | "first_binding")) => Number {
            range: Range::Binding,
        },
        (UniformBlock | Transforms, Step::Field("struct_name")) => Name,
        (UniformBlock, Step::Field("member_prefix")) => MemberPrefix,
        (Transforms, Step::Field("model_view" | "projection" | "normal_matrix")) => Name,
        (Fog, Step::Field(name)) => match name {
            "mode" => FogMode,
            "density" => Number {
                range: Range::NonNegative,
            },
            "start" | "end" => any,
            "color" => Colour,
            _ => return None,
        },
        (Ranges, Step::Field(name)) => match name {
            "position" => Box,
            "normal_length" => Interval {
                range: Range::NonNegative,
            },
            "normal_spread" => Number {
                range: Range::Spread,
            },
            "model_view_scale" => Interval {
                range: Range::Positive,
            },
            "eye_distance" => Interval {
                range: Range::NonNegative,
            },
            "eye_depth" => Interval { range: Range::Any },
            _ => return None,
        },
        (Box, Step::Index(i)) if i < 2 => Corner,
        (Corner, Step::Index(i)) if i < 3 => any,
        (Interval { range }, Step::Index(i)) if i < 2 => Number { range },
        (Textures, Step::Field("diffuse" | "specular" | "normal" | "bump")) => Texture,
        (Textures, Step::Field("bump_scale")) => any,
        (Textures, Step::Field("environment")) => Environment,
        (Textures, Step::Field("reflectivity")) => Texel,
        (Environment, Step::Field(name)) => match name {
            "faces" => Faces,
            "filter" => Filter,
            "mipmaps" => Mipmaps,
            "color_space" => ColorSpace,
            _ => return None,
        },
        (Faces, Step::Index(i)) if i < 6 => Source,
        (Texture, Step::Field(name)) => match name {
            "size" => TextureSize,
            "a" | "b" | "from" | "to" => Texel,
            "texels" => Texels,
            "source" => Source,
            "filter" => Filter,
            "mipmaps" => Mipmaps,
            "address" | "address_u" | "address_v" => Address,
            "color_space" => ColorSpace,
            _ => return None,
        },
        (Source, Step::Field(name)) => match name {
            "size" => TextureSize,
            "a" | "b" | "from" | "to" => Texel,
            "texels" => Texels,
            _ => return None,
        },
        (Texels, Step::Index(_)) => Texel,
        (TextureSize, Step::Index(i)) if i < 2 => Number {
            range: Range::TextureSize,
        },
        (Texel, Step::Index(i)) if i < 4 => Number { range: Range::Unit },
        (Material { .. }, Step::Field(name)) => match name {
            "ambient" | "diffuse" | "specular" | "emission" => Colour,
            "shininess" => Number {
                range: Range::Exponent,
            },
            _ => return None,
        },
        (Lights, Step::Index(_)) => Light,
        (Params, Step::Index(_)) => ParamPath,
        (Light, Step::Field(name)) => match name {
            "position" => Position,
            "ambient" | "diffuse" | "specular" => Colour,
            "spot_direction" => Direction,
            "spot_exponent" => Number {
                range: Range::Exponent,
            },
            "spot_cutoff" => Number {
                range: Range::Cutoff,
            },
            "constant_attenuation" | "linear_attenuation" | "quadratic_attenuation" => Number {
                range: Range::NonNegative,
            },
            "shape" => Emitter,
            _ => return None,
        },
        (Emitter, Step::Field(name)) => match name {
            "u" | "v" | "axis" => Direction,
            "samples" => Samples,
            _ => return None,
        },
        (Matrix, Step::Index(i)) if i < 4 => Column,
        (Colour, Step::Index(i)) if i < 4 => Number {
            range: Range::Colour,
        },
        (Position | Direction | Column, Step::Index(i)) if shape.len().is_some_and(|n| i < n) => {
            any
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes() {
        assert_eq!(shape_of(""), Some(Shape::Scene));
        assert_eq!(
            shape_of("lights[3].spot_cutoff"),
            Some(Shape::Number {
                range: Range::Cutoff
            })
        );
        assert_eq!(
            shape_of("model_view[3][2]"),
            Some(Shape::Number { range: Range::Any })
        );
        assert_eq!(shape_of("model_view[4]"), None);
        assert_eq!(shape_of("front.diffuse[4]"), None);
        assert_eq!(shape_of("back"), Some(Shape::Material { none: true }));
        assert_eq!(shape_of("front.colour"), None);
        assert_eq!(shape_of("lights[x]"), None);
        assert_eq!(parent("lights[3].spot_cutoff"), Some("lights[3]"));
        assert_eq!(parent("lights[3]"), Some("lights"));
        assert_eq!(parent("lights"), Some(""));
        assert_eq!(parent(""), None);
    }
}
