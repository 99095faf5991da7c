//! The value checks every [`Scene`] passes: OpenGL's `GL_INVALID_VALUE` rules and ours.
//!
//! The ABI's checks (`abi: (...)`) are in `check/abi.rs`.

mod abi;

use std::ops::Range;

use super::error::{SpecError, SpecErrorKind as Kind};
use super::locate::Locations;
use super::schema::Range as Allowed;
use super::{
    Fog, FogMode, Light, LightShape, MAX_LIGHTS, MAX_MAGNITUDE, MAX_POINT_LIGHTS,
    MAX_SAMPLES_PER_LIGHT, Material, Scene,
};

/// The text a scene was parsed from, so that errors can point into it.
pub(crate) struct Source<'a> {
    pub text: &'a str,
    pub locations: &'a Locations,
    pub file: &'a str,
}

/// Checks the invariants that every [`Scene`] obeys, and reports the first one broken.
///
/// [`parse`](fn@super::parse) and [`load`](super::load) run this, so a scene from
/// a file has already passed. It is public for scenes built in code; their
/// errors have no location and name the file `<scene>`.
///
/// The checks, in the order they run:
///
/// 1. At most [`MAX_LIGHTS`] lights. The error points at the first one too many.
/// 2. Every number, field by field in declaration order, is
///    - finite: no infinity and no NaN (ron reads `inf`, `-inf` and `NaN`,
///      and a literal too large for `f64`, such as `1e400`, reads as infinity);
///    - representable as `f32`, since the shaders compute in `f32`: rounded to
///      the nearest `f32` it stays finite ([`ir::fits`](crate::ir::fits), the
///      test the IR verifier applies to every constant);
///    - inside the value range (`docs/spec-format.md`, "Value range"): a
///      colour component at most [`MAX_COLOUR`](super::MAX_COLOUR) = 2¹⁰ in
///      magnitude (the range OpenGL 2.1 §2.1.1 requires for colours), any
///      other number at most [`MAX_MAGNITUDE`] = 2¹²⁶;
///    - in range, as `glLightfv` and `glMaterialfv` require (`GL_INVALID_VALUE`):
///      `shininess` and `spot_exponent` in [0, 128], `spot_cutoff` in [0, 90]
///      or exactly 180, and each attenuation 0 or more.
///
/// These are ours, not OpenGL's, and keep the shaders free of infinities and NaNs:
///
/// 3. `model_view` is affine: its last row, element `[3]` of each column, is
///    (0, 0, 0, 1). The generated shaders treat it as an affine transform.
/// 4. The upper 3×3 of `model_view`, rounded to `f32`, is invertible, and its
///    inverse transpose, which carries normals, is inside the value range
///    (every entry at most `MAX_MAGNITUDE`). The error gives the determinant.
/// 5. A spotlight (`spot_cutoff != 180`) has a `spot_direction` that the shaders
///    can normalise: some component non-zero in `f32`.
/// 6. A directional light (`position.w == 0`) has an `xyz` that the shaders can
///    normalise, on the same terms.
/// 7. The declared `ranges`: each number finite and in its field's range,
///    each `(lo, hi)` with `lo ≤ hi` (a box corner by corner), `eye_depth`
///    and `eye_distance` met by some point, and the scene's own
///    `model_view` scaling within `model_view_scale`.
/// 8. Each pattern's width and height are powers of two from 1 to
///    [`MAX_TEXTURE_SIZE`](super::MAX_TEXTURE_SIZE), its colours'
///    components are in [0, 1] (as an image's are: this also keeps every
///    modulated term finite), a `Texels(...)` pattern has
///    `width × height` texels, and a scene with a map is shaded
///    `PerFragment` (the maps modulate the material inside the sum, per
///    fragment). A scene has at most one of a normal map and a bump map
///    (each replaces the normal), and a finite `bump_scale`. A cube map
///    has six square faces of one size, all images or all patterns.
///    (An image's size and format are checked when it is read.)
/// 8. The ABI (`abi`, `docs/abi.md`): every name is one naga's WGSL
///    writer keeps as written (ASCII, starting with a letter, ending with
///    a letter, no `__`, not a WGSL keyword) and no other module-scope
///    name of either form takes; locations, groups and bindings are in
///    WebGPU's guaranteed limits; each attribute's format has the
///    components the lighting reads; no two attributes the vertex stage
///    declares share a location, and no two resources the shaders declare
///    (the uniform block, the transforms struct, the samplers, the maps)
///    share a group and binding.
/// 9. Each positional light's point, `xyz / w`, and each sample point of an
///    area or linear light, is inside the value range in every coordinate
///    (computed from the values rounded to `f32`, as the shaders see them).
///    This is where `w → 0` is refused: a light that far away is written
///    `w = 0` (`docs/spec-format.md`, "Value range").
pub fn check(scene: &Scene) -> Result<(), SpecError> {
    check_source(scene, None)
}

/// [`check`], with errors located in `source` when it is given.
pub(crate) fn check_source(scene: &Scene, source: Option<&Source<'_>>) -> Result<(), SpecError> {
    let checker = Checker { source };
    checker.light_count(scene)?;

    checker.colour("scene_ambient", &scene.scene_ambient)?;
    for (column, values) in scene.model_view.iter().enumerate() {
        checker.vector(&format!("model_view[{column}]"), values)?;
    }
    for (name, material) in [("front", Some(&scene.front)), ("back", scene.back.as_ref())] {
        if let Some(material) = material {
            checker.material(name, material)?;
        }
    }
    for (index, light) in scene.lights.iter().enumerate() {
        checker.light(&format!("lights[{index}]"), light)?;
    }
    if let Some(fog) = &scene.fog {
        checker.fog(fog)?;
    }

    checker.model_view(&scene.model_view)?;
    checker.ranges(scene)?;
    checker.textures(scene)?;
    checker.light_shapes(scene)?;
    checker.light_points(scene)?;
    checker.light_directions(scene)?;
    checker.abi(scene)
}

struct Checker<'a> {
    source: Option<&'a Source<'a>>,
}

impl Checker<'_> {
    /// An error in `field`, pointing at the value at `at` (or the nearest enclosing value written).
    fn error(
        &self,
        kind: Kind,
        field: &str,
        at: &str,
        message: String,
        allowed: impl Into<String>,
    ) -> SpecError {
        let Some(source) = self.source else {
            return SpecError::new(kind, "<scene>", message)
                .in_field(Some(field))
                .allowing(allowed);
        };
        let error = SpecError::new(kind, source.file, message)
            .in_field(Some(field))
            .allowing(allowed);
        match self.span(at) {
            Some(span) => error.at(source.text, span),
            None => error,
        }
    }

    fn span(&self, path: &str) -> Option<Range<usize>> {
        let source = self.source?;
        let mut path = path;
        loop {
            if let Some(span) = source.locations.span_of(path) {
                return Some(span);
            }
            path = super::schema::parent(path).filter(|parent| !parent.is_empty())?;
        }
    }

    /// The number as written, when it was.
    fn written(&self, path: &str) -> Option<&str> {
        let source = self.source?;
        let span = source.locations.span_of(path)?;
        source.text.get(span)
    }

    fn vector(&self, path: &str, values: &[f64]) -> Result<(), SpecError> {
        for (index, &value) in values.iter().enumerate() {
            self.number(&format!("{path}[{index}]"), value, Allowed::Any)?;
        }
        Ok(())
    }

    fn colour(&self, path: &str, values: &[f64]) -> Result<(), SpecError> {
        for (index, &value) in values.iter().enumerate() {
            self.number(&format!("{path}[{index}]"), value, Allowed::Colour)?;
        }
        Ok(())
    }

    fn number(&self, path: &str, value: f64, allowed: Allowed) -> Result<(), SpecError> {
        if !value.is_finite() {
            // A literal such as `1e400` overflows `f64` and reads as infinity.
            let written = self
                .written(path)
                .filter(|text| !text.contains("inf") && !text.contains("NaN"));
            return Err(match written {
                Some(written) => self.error(
                    Kind::NotF32,
                    path,
                    path,
                    format!(
                        "{path} is {}, not representable as f32",
                        super::error::quote(written)
                    ),
                    allowed.allowed(),
                ),
                None => self.error(
                    Kind::NotFinite,
                    path,
                    path,
                    format!("{path} is {}, not a finite number", number(value)),
                    "a finite number",
                ),
            });
        }
        // Rounding to the nearest f32, as the shaders' uniforms do, must stay finite.
        if !crate::ir::fits(value, false) {
            return Err(self.error(
                Kind::NotF32,
                path,
                path,
                format!("{path} is {}, not representable as f32", number(value)),
                allowed.allowed(),
            ));
        }
        if !allowed.contains(value) {
            return Err(self.error(
                Kind::OutOfRange,
                path,
                path,
                format!("{path} is {}, out of range", number(value)),
                allowed.allowed(),
            ));
        }
        Ok(())
    }

    /// At most [`MAX_LIGHTS`] lights; the error points at the first one too many.
    fn light_count(&self, scene: &Scene) -> Result<(), SpecError> {
        if scene.lights.len() > MAX_LIGHTS {
            let field = format!("lights[{MAX_LIGHTS}]");
            return Err(self.error(
                Kind::TooManyLights,
                &field,
                &field,
                format!(
                    "too many lights: {}, at most {MAX_LIGHTS}",
                    scene.lights.len()
                ),
                format!("at most {MAX_LIGHTS} lights (MAX_LIGHTS)"),
            ));
        }
        Ok(())
    }

    /// The numbers of the material `name` (`front` or `back`).
    fn material(&self, name: &str, material: &Material) -> Result<(), SpecError> {
        self.colour(&format!("{name}.ambient"), &material.ambient)?;
        self.colour(&format!("{name}.diffuse"), &material.diffuse)?;
        self.colour(&format!("{name}.specular"), &material.specular)?;
        self.colour(&format!("{name}.emission"), &material.emission)?;
        self.number(
            &format!("{name}.shininess"),
            material.shininess,
            Allowed::Exponent,
        )
    }

    /// The numbers of the light `name` (`lights[i]`), its shape's included.
    fn light(&self, name: &str, light: &Light) -> Result<(), SpecError> {
        self.vector(&format!("{name}.position"), &light.position)?;
        self.colour(&format!("{name}.ambient"), &light.ambient)?;
        self.colour(&format!("{name}.diffuse"), &light.diffuse)?;
        self.colour(&format!("{name}.specular"), &light.specular)?;
        self.vector(&format!("{name}.spot_direction"), &light.spot_direction)?;
        self.number(
            &format!("{name}.spot_exponent"),
            light.spot_exponent,
            Allowed::Exponent,
        )?;
        self.number(
            &format!("{name}.spot_cutoff"),
            light.spot_cutoff,
            Allowed::Cutoff,
        )?;
        for (field, value) in [
            ("constant_attenuation", light.constant_attenuation),
            ("linear_attenuation", light.linear_attenuation),
            ("quadratic_attenuation", light.quadratic_attenuation),
        ] {
            self.number(&format!("{name}.{field}"), value, Allowed::NonNegative)?;
        }
        match light.shape {
            LightShape::Point => {}
            LightShape::Area { u, v, .. } => {
                self.vector(&format!("{name}.shape.u"), &u)?;
                self.vector(&format!("{name}.shape.v"), &v)?;
            }
            LightShape::Linear { axis, .. } => {
                self.vector(&format!("{name}.shape.axis"), &axis)?;
            }
        }
        Ok(())
    }

    /// The fog's numbers, and a linear fog's range.
    fn fog(&self, fog: &Fog) -> Result<(), SpecError> {
        self.number("fog.density", fog.density, Allowed::NonNegative)?;
        self.number("fog.start", fog.start, Allowed::Any)?;
        self.number("fog.end", fog.end, Allowed::Any)?;
        self.colour("fog.color", &fog.color)?;
        // Linear fog divides by end − start: the shader multiplies by its
        // reciprocal, which must be inside the value range.
        let reciprocal = 1.0 / (fog.end - fog.start);
        if fog.mode == FogMode::Linear && !Allowed::Any.contains(reciprocal) {
            return Err(self.error(
                Kind::FogRange,
                "fog.end",
                "fog.end",
                format!(
                    "fog.end is {} and fog.start is {}: linear fog divides by end − start",
                    number(fog.end),
                    number(fog.start)
                ),
                "an end that differs from start, by more than 2^-126 (about 1.2e-38)",
            ));
        }
        Ok(())
    }

    /// Each area or linear light's sample count, its being positional, and
    /// the number of point lights all the lights expand into.
    fn light_shapes(&self, scene: &Scene) -> Result<(), SpecError> {
        let mut points = 0;
        for (index, light) in scene.lights.iter().enumerate() {
            let count = light.shape.sample_count();
            let field = format!("lights[{index}].shape");
            if light.shape != LightShape::Point {
                let samples = format!("{field}.samples");
                if count == 0 || count > MAX_SAMPLES_PER_LIGHT {
                    return Err(self.error(
                        Kind::TooManySamples,
                        &samples,
                        &samples,
                        format!("lights[{index}] has {count} samples"),
                        format!("at least 1 sample along each edge, at most {MAX_SAMPLES_PER_LIGHT} in all (MAX_SAMPLES_PER_LIGHT)"),
                    ));
                }
                if light.is_directional() {
                    return Err(self.error(
                        Kind::DirectionalShape,
                        &field,
                        &field,
                        format!("lights[{index}] is directional (w = 0), so it has no place to spread an area or a line around"),
                        "a positional light (w not 0) for an Area or Linear shape",
                    ));
                }
            }
            points += count;
            if points > MAX_POINT_LIGHTS {
                return Err(self.error(
                    Kind::TooManyLights,
                    &field,
                    &field,
                    format!("the lights expand into more than {MAX_POINT_LIGHTS} point lights (lights[0..={index}] make {points})"),
                    format!("at most {MAX_POINT_LIGHTS} point lights in all once area and linear lights are expanded (MAX_POINT_LIGHTS)"),
                ));
            }
        }
        Ok(())
    }

    /// Each positional light's point `xyz / w`, and each sample point of its
    /// shape, lies inside the value range: the `w → 0` limit is refused.
    ///
    /// The point is computed as the shaders compute it, from the values
    /// rounded to `f32` (a `w` that is not 0 but rounds to 0 in `f32` puts
    /// the light at infinity there), and as the folder computes it, in
    /// `f64` from the values as written; both must be in range.
    fn light_points(&self, scene: &Scene) -> Result<(), SpecError> {
        for (index, light) in scene.lights.iter().enumerate() {
            if light.is_directional() {
                continue;
            }
            let [x, y, z, w] = light.position;
            let rounded = |v: f64| f64::from(v as f32);
            let exact = [x / w, y / w, z / w];
            let as_f32 = [x, y, z].map(|v| rounded(v) / rounded(w));
            let in_range = |p: &[f64; 3]| p.iter().all(|&c| Allowed::Any.contains(c));
            if !in_range(&exact) || !in_range(&as_f32) {
                let field = format!("lights[{index}].position");
                let message = if rounded(w) == 0.0 {
                    format!(
                        "{field} has w = {}, which is not 0 but rounds to 0 in the shaders' f32, where xyz / w is not a point",
                        number(w)
                    )
                } else {
                    let point = if in_range(&exact) { as_f32 } else { exact };
                    format!(
                        "{field} {} puts the light at {}, beyond 2^126 (about 8.5e37): its w is too close to 0 for a light at a point",
                        tuple(&light.position),
                        tuple(&point.map(significant)),
                    )
                };
                return Err(self.error(
                    Kind::PointOutOfRange,
                    &field,
                    &field,
                    message,
                    "w = 0 for a light at infinity (a directional light), or a w that keeps x/w, y/w and z/w within 2^126 (MAX_MAGNITUDE)",
                ));
            }
            for (k, offset) in light.shape.offsets().iter().enumerate() {
                let sample: [f64; 3] = std::array::from_fn(|c| exact[c] + offset[c]);
                if !in_range(&sample) {
                    let field = format!("lights[{index}].shape");
                    return Err(self.error(
                        Kind::PointOutOfRange,
                        &field,
                        &field,
                        format!(
                            "lights[{index}] has a sample point at {} (sample {k}), beyond 2^126 (about 8.5e37)",
                            tuple(&sample.map(significant)),
                        ),
                        "a shape whose sample points, the light's point plus up to half of each edge, stay within 2^126 (MAX_MAGNITUDE) in every coordinate",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Each spotlight's `spot_direction` and each directional light's `xyz`
    /// can be normalised.
    fn light_directions(&self, scene: &Scene) -> Result<(), SpecError> {
        for (index, light) in scene.lights.iter().enumerate() {
            if light.is_spot() && !normalisable(&light.spot_direction) {
                let field = format!("lights[{index}].spot_direction");
                return Err(self.error(
                    Kind::ZeroSpotDirection,
                    &field,
                    &field,
                    format!(
                        "lights[{index}] is a spotlight (spot_cutoff {}), but its spot_direction {} cannot be normalised",
                        number(light.spot_cutoff),
                        tuple(&light.spot_direction),
                    ),
                    "a non-zero spot_direction when spot_cutoff is not 180",
                ));
            }
            if light.is_directional() && !normalisable(&light.position[..3]) {
                let field = format!("lights[{index}].position");
                return Err(self.error(
                    Kind::ZeroDirection,
                    &field,
                    &field,
                    format!(
                        "lights[{index}] is a directional light (w = 0), but its direction {} cannot be normalised",
                        tuple(&light.position[..3])
                    ),
                    "a non-zero x, y, z when w is 0",
                ));
            }
        }
        Ok(())
    }

    fn textures(&self, scene: &Scene) -> Result<(), SpecError> {
        use super::{Slot, Source as Texels};
        self.number(
            "textures.bump_scale",
            scene.textures.bump_scale,
            Allowed::Any,
        )?;
        if scene.textures.normal.is_some() && scene.textures.bump.is_some() {
            return Err(self.error(
                Kind::NormalAndBump,
                "textures.bump",
                "textures.bump",
                "textures has both a normal map and a bump map; each replaces the normal".into(),
                "at most one of `normal` and `bump`",
            ));
        }
        for (c, &x) in scene.textures.reflectivity.iter().enumerate() {
            self.number(&format!("textures.reflectivity[{c}]"), x, Allowed::Unit)?;
        }
        for slot in [Slot::Diffuse, Slot::Specular, Slot::Normal, Slot::Bump] {
            let Some(map) = scene.textures.map(slot) else {
                continue;
            };
            let name = format!("textures.{}", slot.field());
            if let Texels::Pattern(texture) = &map.source {
                self.pattern(&map.source_path(&name), texture)?;
            }
            if scene.shading != super::Shading::PerFragment {
                return Err(self.error(
                    Kind::TextureNeedsPerFragment,
                    &name,
                    &name,
                    format!("{name} needs `shading: PerFragment`; this scene is shaded PerVertex"),
                    "texture maps with `shading: PerFragment`: they modulate the material per fragment",
                ));
            }
        }
        if let Some(environment) = &scene.textures.environment {
            self.environment(scene, environment)?;
        }
        Ok(())
    }

    /// The environment map: per fragment, six square faces of one size,
    /// all patterns or all images, each pattern valid.
    fn environment(
        &self,
        scene: &Scene,
        environment: &super::Environment,
    ) -> Result<(), SpecError> {
        use super::Source as Texels;
        if scene.shading != super::Shading::PerFragment {
            let name = "textures.environment";
            return Err(self.error(
                Kind::TextureNeedsPerFragment,
                name,
                name,
                format!("{name} needs `shading: PerFragment`; this scene is shaded PerVertex"),
                "an environment map with `shading: PerFragment`: it is sampled per fragment",
            ));
        }
        let faces = environment.faces();
        let field = "textures.environment.faces";
        if faces.len() != 6 {
            return Err(self.error(
                Kind::CubeFaces,
                field,
                field,
                format!("{field} has {} faces, but a cube has 6", faces.len()),
                "exactly 6 faces, in the order +x, -x, +y, -y, +z, -z",
            ));
        }
        let first = faces[0].size();
        let images = matches!(faces[0], Texels::Image(_));
        for (k, face) in faces.iter().enumerate() {
            let size = face.size();
            let path = format!("{field}[{k}]");
            if size[0] != size[1] || size != first {
                return Err(self.error(
                    Kind::CubeFaces,
                    &path,
                    &path,
                    format!(
                        "{path} is {} × {}, but the faces of a cube are squares of one size ({} × {} for face 0)",
                        size[0], size[1], first[0], first[1]
                    ),
                    "square faces (width = height), all the size of face 0",
                ));
            }
            if matches!(face, Texels::Image(_)) != images {
                return Err(self.error(
                    Kind::CubeFaces,
                    &path,
                    &path,
                    format!(
                        "{path} is {}, but face 0 is {}: a cube's faces are all images or all patterns",
                        if images { "a pattern" } else { "an image" },
                        if images { "an image" } else { "a pattern" },
                    ),
                    "six `Image(...)` faces, or six patterns",
                ));
            }
            if let Texels::Pattern(texture) = face {
                self.pattern(&path, texture)?;
            }
        }
        Ok(())
    }

    /// A pattern at `name`: its size, its colours, its texel count.
    fn pattern(&self, name: &str, texture: &super::Texture) -> Result<(), SpecError> {
        use super::Texture;
        let size = texture.size();
        for (k, &n) in size.iter().enumerate() {
            self.number(
                &format!("{name}.size[{k}]"),
                f64::from(n),
                Allowed::TextureSize,
            )?;
        }
        let texel = |path: String, colour: &[f64; 4]| -> Result<(), SpecError> {
            for (c, &x) in colour.iter().enumerate() {
                self.number(&format!("{path}[{c}]"), x, Allowed::Unit)?;
            }
            Ok(())
        };
        match texture {
            Texture::Checker { a, b, .. } => {
                texel(format!("{name}.a"), a)?;
                texel(format!("{name}.b"), b)?;
            }
            Texture::Gradient { from, to, .. } => {
                texel(format!("{name}.from"), from)?;
                texel(format!("{name}.to"), to)?;
            }
            Texture::Texels { texels, .. } => {
                let expected = size[0] as usize * size[1] as usize;
                if texels.len() != expected {
                    let field = format!("{name}.texels");
                    return Err(self.error(
                        Kind::TexelCount,
                        &field,
                        &field,
                        format!(
                            "{field} has {} texels, but a {} × {} texture has {expected}",
                            texels.len(),
                            size[0],
                            size[1]
                        ),
                        "exactly width × height colours, row by row",
                    ));
                }
                for (k, colour) in texels.iter().enumerate() {
                    texel(format!("{name}.texels[{k}]"), colour)?;
                }
            }
        }
        Ok(())
    }

    /// The declared ranges: numbers, order, consistency, and the scene's
    /// own model-view inside them.
    fn ranges(&self, scene: &Scene) -> Result<(), SpecError> {
        let ranges = &scene.ranges;
        if let Some(corners) = ranges.position {
            for (k, corner) in corners.iter().enumerate() {
                self.vector(&format!("ranges.position[{k}]"), corner)?;
            }
            if let Some(axis) = (0..3).find(|&i| corners[0][i] > corners[1][i]) {
                return Err(self.error(
                    Kind::EmptyRange,
                    "ranges.position",
                    "ranges.position",
                    format!(
                        "ranges.position's least corner {} is above its greatest {} along {}",
                        tuple(&corners[0]),
                        tuple(&corners[1]),
                        ["x", "y", "z"][axis]
                    ),
                    "the least corner first: each coordinate at most the greatest corner's",
                ));
            }
        }
        for (field, value, allowed) in [
            ("normal_length", ranges.normal_length, Allowed::NonNegative),
            (
                "model_view_scale",
                ranges.model_view_scale,
                Allowed::Positive,
            ),
            ("eye_distance", ranges.eye_distance, Allowed::NonNegative),
            ("eye_depth", ranges.eye_depth, Allowed::Any),
        ] {
            let Some([lo, hi]) = value else { continue };
            let path = format!("ranges.{field}");
            self.number(&format!("{path}[0]"), lo, allowed)?;
            self.number(&format!("{path}[1]"), hi, allowed)?;
            if lo > hi {
                return Err(self.error(
                    Kind::EmptyRange,
                    &path,
                    &path,
                    format!(
                        "{path} is ({}, {}): its least value is above its greatest",
                        number(lo),
                        number(hi)
                    ),
                    "`(lo, hi)` with lo ≤ hi",
                ));
            }
        }
        if let Some(spread) = ranges.normal_spread {
            self.number("ranges.normal_spread", spread, Allowed::Spread)?;
        }
        if let (Some([_, far]), Some([near, deepest])) = (ranges.eye_distance, ranges.eye_depth) {
            // |V| ≥ |V.z|: the nearest depth must be reachable within the distance.
            let least_depth = if near <= 0.0 && deepest >= 0.0 {
                0.0
            } else {
                near.abs().min(deepest.abs())
            };
            if least_depth > far {
                return Err(self.error(
                    Kind::EmptyRange,
                    "ranges.eye_depth",
                    "ranges.eye_depth",
                    format!(
                        "no point meets both ranges: eye_depth ({}, {}) puts every point at least {} from the eye, and eye_distance at most {}",
                        number(near),
                        number(deepest),
                        number(least_depth),
                        number(far)
                    ),
                    "an eye_depth whose nearest value is within eye_distance's greatest",
                ));
            }
        }
        if let Some([lo, hi]) = ranges.model_view_scale {
            let (least, greatest) = singular_values(&scene.model_view);
            // The uniform holds the matrix in f32: allow its rounding.
            let slack = 1e-6;
            if least < lo * (1.0 - slack) || greatest > hi * (1.0 + slack) {
                return Err(self.error(
                    Kind::OutsideRanges,
                    "model_view",
                    "model_view",
                    format!(
                        "model_view scales by {} to {}, outside ranges.model_view_scale ({}, {})",
                        number(significant(least)),
                        number(significant(greatest)),
                        number(lo),
                        number(hi)
                    ),
                    "a model_view whose upper 3x3 scales by lo to hi along every direction, the ranges the scene declares",
                ));
            }
        }
        Ok(())
    }

    fn model_view(&self, m: &[[f64; 4]; 4]) -> Result<(), SpecError> {
        let last_row = [m[0][3], m[1][3], m[2][3], m[3][3]];
        if let Some(column) = (0..4).find(|&c| last_row[c] != if c == 3 { 1.0 } else { 0.0 }) {
            return Err(self.error(
                Kind::NotAffine,
                "model_view",
                &format!("model_view[{column}][3]"),
                format!(
                    "model_view is not affine: its last row is {}",
                    tuple(&last_row)
                ),
                "a last row (element [3] of each column) of exactly (0, 0, 0, 1)",
            ));
        }
        // The shaders see the matrix rounded to f32, where a tiny entry may become 0.
        let rounded = m.map(|column| column.map(|x| f64::from(x as f32)));
        let (determinant, inverse) = inverse3(&rounded);
        let fits =
            determinant != 0.0 && inverse.iter().flatten().all(|&x| x.abs() <= MAX_MAGNITUDE);
        if !fits {
            let message = if determinant == 0.0 {
                "model_view's upper 3x3 is singular (determinant 0)".to_owned()
            } else {
                format!(
                    "model_view's upper 3x3 is too close to singular (determinant {}): its inverse transpose has entries beyond 2^126",
                    number(significant(determinant))
                )
            };
            return Err(self.error(
                Kind::Singular,
                "model_view",
                "model_view",
                message,
                "an invertible upper 3x3, whose inverse transpose carries the normals",
            ));
        }
        Ok(())
    }
}

/// The determinant of the upper 3×3 of column-major `m`, and its inverse (column-major).
fn inverse3(m: &[[f64; 4]; 4]) -> (f64, [[f64; 3]; 3]) {
    // a[row][column]
    let a = |row: usize, column: usize| m[column][row];
    let cofactor = |row: usize, column: usize| {
        let (r0, r1) = ((row + 1) % 3, (row + 2) % 3);
        let (c0, c1) = ((column + 1) % 3, (column + 2) % 3);
        a(r0, c0) * a(r1, c1) - a(r0, c1) * a(r1, c0)
    };
    let determinant = (0..3)
        .map(|column| a(0, column) * cofactor(0, column))
        .sum::<f64>();
    let mut inverse = [[0.0; 3]; 3];
    // The inverse is the transposed cofactor matrix over the determinant, so the
    // cofactor at (row, column) is the inverse's entry at (column, row): stored
    // column-major, that is inverse[row][column].
    for (row, inverse_column) in inverse.iter_mut().enumerate() {
        for (column, value) in inverse_column.iter_mut().enumerate() {
            *value = cofactor(row, column) / determinant;
        }
    }
    (determinant, inverse)
}

/// The least and greatest singular values of the upper 3×3 of column-major
/// `m`: the square roots of the extreme eigenvalues of `AᵀA`, by Jacobi
/// rotations (exact to f64 rounding for a 3×3).
pub(crate) fn singular_values(m: &[[f64; 4]; 4]) -> (f64, f64) {
    // g = AᵀA, symmetric: g[i][j] = column i · column j.
    let mut g = [[0.0; 3]; 3];
    for (i, row) in g.iter_mut().enumerate() {
        for (j, value) in row.iter_mut().enumerate() {
            *value = (0..3).map(|k| m[i][k] * m[j][k]).sum();
        }
    }
    for _ in 0..64 {
        let (mut p, mut q, mut largest) = (0, 1, 0.0);
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            if g[i][j].abs() > largest {
                (p, q, largest) = (i, j, g[i][j].abs());
            }
        }
        if largest <= 1e-300 + 1e-17 * (g[0][0].abs() + g[1][1].abs() + g[2][2].abs()) {
            break;
        }
        let theta = (g[q][q] - g[p][p]) / (2.0 * g[p][q]);
        let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
        let t = if theta == 0.0 { 1.0 } else { t };
        let (c, s) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
        let mut h = g;
        for k in 0..3 {
            h[k][p] = c * g[k][p] - s * g[k][q];
            h[k][q] = s * g[k][p] + c * g[k][q];
        }
        let mut out = h;
        for k in 0..3 {
            out[p][k] = c * h[p][k] - s * h[q][k];
            out[q][k] = s * h[p][k] + c * h[q][k];
        }
        g = out;
    }
    let eigen = [g[0][0], g[1][1], g[2][2]].map(|e| e.max(0.0).sqrt());
    (
        eigen.iter().copied().fold(f64::INFINITY, f64::min),
        eigen.iter().copied().fold(0.0, f64::max),
    )
}

/// Whether `v` has a direction: some component is non-zero in `f32`.
///
/// The shaders normalise by first dividing by the largest component
/// (`docs/spec-format.md`, "Numerical guards"), so any vector with a
/// non-zero f32 component normalises accurately, however long or short.
fn normalisable(v: &[f64]) -> bool {
    v.iter().any(|&x| x as f32 != 0.0)
}

/// A number as a person would write it: `95`, `0.5`, `1e-40`, `NaN`.
pub(crate) fn number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `x` to 7 significant digits, about an f32's precision, for reading rather than round-tripping.
fn significant(x: f64) -> f64 {
    format!("{x:.6e}").parse().unwrap_or(x)
}

fn tuple(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|&x| number(x)).collect();
    format!("({})", parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_scale() {
        let mut m = super::super::IDENTITY;
        m[0][0] = 2.0;
        m[1][1] = 4.0;
        m[2][0] = 1.0; // z's column has an x component: a shear.
        let (determinant, inverse) = inverse3(&m);
        assert_eq!(determinant, 8.0);
        // A · A⁻¹ = I, with both stored column-major.
        for (row, column) in (0..3).flat_map(|row| (0..3).map(move |column| (row, column))) {
            let product: f64 = (0..3).map(|k| m[k][row] * inverse[column][k]).sum();
            assert_eq!(
                product,
                if row == column { 1.0 } else { 0.0 },
                "({row}, {column})"
            );
        }
    }

    #[test]
    fn singular_values_of_scales_and_rotations() {
        let mut m = super::super::IDENTITY;
        m[0][0] = 2.0;
        m[1][1] = 0.5;
        m[2][2] = 3.0;
        assert_eq!(singular_values(&m), (0.5, 3.0));
        // A rotation about z by 30 degrees, scaled by 2: both 2.
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let r = [
            [2.0 * c, 2.0 * s, 0.0, 0.0],
            [-2.0 * s, 2.0 * c, 0.0, 0.0],
            [0.0, 0.0, 2.0, 0.0],
            [5.0, 6.0, 7.0, 1.0],
        ];
        let (lo, hi) = singular_values(&r);
        assert!(
            (lo - 2.0).abs() < 1e-12 && (hi - 2.0).abs() < 1e-12,
            "{lo} {hi}"
        );
        // A shear: singular values of [[1, 1], [0, 1]] are the golden ratio and its inverse.
        let mut shear = super::super::IDENTITY;
        shear[1][0] = 1.0;
        let (lo, hi) = singular_values(&shear);
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        assert!(
            (lo - 1.0 / phi).abs() < 1e-12 && (hi - phi).abs() < 1e-12,
            "{lo} {hi}"
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(number(95.0), "95");
        assert_eq!(number(-0.5), "-0.5");
        assert_eq!(number(1e-40), "1e-40");
        assert_eq!(number(1e39), "1e39");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn defaults_pass() {
        assert!(check(&Scene::default()).is_ok());
    }
}
