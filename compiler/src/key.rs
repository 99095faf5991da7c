//! The variant key: a digest of exactly what decides a shader's bytes.
//!
//! Two scenes need the same shader exactly when they specialise to the same
//! program: the lighting build (`lighting::build`, with its folding and
//! dead-code elimination) has already applied the defaults, made every
//! specialisation decision and dropped what the scene makes zero, and the
//! lowering and the backends are pure functions of that program, the
//! target and the target's options. So the key is a SHA-256 of:
//!
//! 1. a format tag and lightc's version (a persisted key never matches the
//!    output of another lightc);
//! 2. the target, with the options that target reads, and no others
//!    (`SpirvOptions::flip_y` is in a SPIR-V key, not in a WGSL one);
//! 3. the program, encoded canonically: every node's type and operation,
//!    operands by index, each float constant as the bits of the literal the
//!    lowering writes (its `f32`, or its `f16` for an `f16` node), not its
//!    `f64` (two values that round to one `f32` are one shader), then the
//!    runtime parameters' names and widths, the textures' names, bindings,
//!    sizes and layers, and the two results.
//!
//! What the encoding leaves out is what the shader does not contain: the
//! values of `dynamic` parameters and of the `model_view` (they are
//! uniforms), the texels (bound data; the interpreter reads them from the
//! program, the shader from its textures), and every value the build
//! folded away. The encoding destructures every IR type exhaustively, so
//! a field added to the IR fails to compile here until it is encoded or
//! argued away.
//!
//! Computing a key builds the IR but neither lowers it nor emits it:
//! `docs/variants.md` has the cost beside a full compile's.

use std::fmt;

use sha2::{Digest, Sha256};

use crate::abi::{Abi, Attribute, Form, Slot, TransformSource, UniformBlock};
use crate::emit::{GlslOptions, GlslVersion, SpirvOptions};
use crate::ir::{
    Address, Binary, Builtin, Const, Expr, Filter, Handle, Input, Node, ParamDecl, Program,
    Sampler, SamplerDecl, Scalar, Texture, Type, Unary, Uniform,
};
use crate::lower::{ClipDepth, LowerOptions};
use crate::{Options, Scene};

/// The output a key is for: the shader text or binary one target gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// WGSL, both entry points.
    Wgsl,
    /// A SPIR-V binary holding both entry points, and its disassembly
    /// (the same module, written out as text).
    Spirv,
    /// GLSL of this version, the vertex and the fragment stage together
    /// (a GLSL program is the pair).
    Glsl(GlslVersion),
}

impl Target {
    /// WGSL, SPIR-V and GLSL 450 (the version the runtime checks).
    pub const MAIN: [Target; 3] = [
        Target::Wgsl,
        Target::Spirv,
        Target::Glsl(GlslVersion::Desktop(450)),
    ];
}

/// A variant key: equal keys give byte-identical shaders, and shaders that
/// differ have different keys (up to SHA-256 collisions).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VariantKey([u8; 32]);

impl VariantKey {
    /// The key of a scene compiled with `options` for `target`: the scene's
    /// program is built (and optimised), not lowered or emitted.
    pub fn new(scene: &Scene, options: &Options, target: Target) -> VariantKey {
        let program = crate::build_program(scene, options);
        VariantKey::of_program(scene, &program, options, target)
    }

    /// The key of `scene`'s built program (`crate::build_program`)
    /// compiled with `options` for `target`: the program, the options'
    /// form, and the scene's ABI and shading frequency, which the lowering
    /// reads beside the program.
    pub fn of_program(
        scene: &Scene,
        program: &Program,
        options: &Options,
        target: Target,
    ) -> VariantKey {
        of_lowering(
            program,
            options,
            &crate::lowering_for(scene, options),
            target,
        )
    }

    /// The digest's bytes.
    pub fn bytes(&self) -> &[u8; 32] {
        &self.0
    }
}

/// The key of a program lowered with `lowering` (the ubershader's
/// override form reads its switches from pipeline constants).
pub(crate) fn of_lowering(
    program: &Program,
    options: &Options,
    lowering: &LowerOptions,
    target: Target,
) -> VariantKey {
    let mut w = Writer(Sha256::new());
    w.str("lightc variant key 3");
    w.str(env!("CARGO_PKG_VERSION"));
    // `Options::specialize` is in the program already; only the
    // target's own options are added.
    // `Options::form` is in `lowering` (`crate::lowering_for`).
    let Options {
        spirv,
        glsl,
        specialize: _,
        form: _,
    } = *options;
    match target {
        Target::Wgsl => w.u8(0),
        Target::Spirv => {
            let SpirvOptions { flip_y, point_size } = spirv;
            w.u8(1);
            w.bool(flip_y);
            w.bool(point_size);
        }
        Target::Glsl(version) => {
            let GlslOptions { flip_y, point_size } = glsl;
            w.u8(2);
            w.bool(flip_y);
            w.bool(point_size);
            match version {
                GlslVersion::Desktop(v) => {
                    w.u8(0);
                    w.u32(v.into());
                }
                GlslVersion::Es(v) => {
                    w.u8(1);
                    w.u32(v.into());
                }
            }
        }
    }
    w.program(program);
    let LowerOptions {
        depth,
        overrides,
        abi,
        form,
        shading,
    } = lowering;
    w.u8(match depth {
        ClipDepth::ZeroToOne => 0,
        ClipDepth::MinusOneToOne => 1,
    });
    w.len(overrides.len());
    overrides.iter().for_each(|&i| w.u32(i.into()));
    w.u8(match form {
        Form::Whole => 0,
        Form::Module => 1,
    });
    w.u8(match shading {
        crate::Shading::PerVertex => 0,
        crate::Shading::PerFragment => 1,
    });
    w.abi(abi);
    VariantKey(w.0.finalize().into())
}

impl fmt::Display for VariantKey {
    /// 64 lower-case hex digits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.iter().try_for_each(|b| write!(f, "{b:02x}"))
    }
}

impl fmt::Debug for VariantKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "VariantKey({self})")
    }
}

/// The canonical encoding, written straight into the digest. Every item is
/// self-delimiting (lengths before lists and strings), so two different
/// programs cannot encode to one byte string.
struct Writer(Sha256);

impl Writer {
    fn u8(&mut self, x: u8) {
        self.0.update([x]);
    }

    fn bool(&mut self, x: bool) {
        self.u8(u8::from(x));
    }

    fn u32(&mut self, x: u32) {
        self.0.update(x.to_le_bytes());
    }

    fn len(&mut self, n: usize) {
        self.u32(u32::try_from(n).expect("IR lists fit in u32"));
    }

    fn str(&mut self, s: &str) {
        self.len(s.len());
        self.0.update(s.as_bytes());
    }

    fn handle(&mut self, h: Handle) {
        self.len(h.index());
    }

    fn handles(&mut self, hs: &[Handle]) {
        self.len(hs.len());
        hs.iter().for_each(|&h| self.handle(h));
    }

    fn scalar(&mut self, s: Scalar) {
        self.u8(match s {
            Scalar::F32 => 0,
            Scalar::F16 => 1,
            Scalar::Bool => 2,
        });
    }

    fn ty(&mut self, ty: Type) {
        match ty {
            Type::Scalar(s) => {
                self.u8(0);
                self.scalar(s);
            }
            Type::Vector(n, s) => {
                self.u8(1);
                self.u8(n);
                self.scalar(s);
            }
            Type::Matrix { columns, rows } => {
                self.u8(2);
                self.u8(columns);
                self.u8(rows);
            }
        }
    }

    /// A constant as the literal the lowering writes: `f32` bits, or the
    /// `f16` bits of the value rounded straight from `f64` to `f16`.
    fn constant(&mut self, c: Const) {
        match c {
            Const::Float { value, n, half } => {
                self.u8(0);
                self.u8(n);
                self.bool(half);
                for &x in &value[..n as usize] {
                    if half {
                        let h = half::f16::from_f64(crate::ir::nearest16(x));
                        self.u32(h.to_bits().into());
                    } else {
                        self.u32((x as f32).to_bits());
                    }
                }
            }
            Const::Bool(b) => {
                self.u8(1);
                self.bool(b);
            }
        }
    }

    fn uniform(&mut self, u: Uniform) {
        match u {
            Uniform::ModelView => self.u8(0),
            Uniform::Projection => self.u8(1),
            Uniform::NormalMatrix => self.u8(2),
            Uniform::Param { index, width } => {
                self.u8(3);
                self.u32(index.into());
                self.u8(width);
            }
        }
    }

    fn expr(&mut self, expr: &Expr) {
        match *expr {
            Expr::Const(c) => {
                self.u8(0);
                self.constant(c);
            }
            Expr::Input(input) => {
                self.u8(1);
                self.u8(match input {
                    Input::Position => 0,
                    Input::Normal => 1,
                    Input::TexCoord => 2,
                    Input::Tangent => 3,
                });
            }
            Expr::Builtin(Builtin::FrontFacing) => self.u8(2),
            Expr::Uniform(u) => {
                self.u8(3);
                self.uniform(u);
            }
            Expr::Varying(h) => {
                self.u8(4);
                self.handle(h);
            }
            Expr::Compose(ref parts) => {
                self.u8(5);
                self.handles(parts);
            }
            Expr::Splat(h, n) => {
                self.u8(6);
                self.handle(h);
                self.u8(n);
            }
            Expr::Swizzle(h, ref pattern) => {
                self.u8(7);
                self.handle(h);
                self.len(pattern.len());
                pattern.iter().for_each(|&i| self.u8(i));
            }
            Expr::Convert(h, s) => {
                self.u8(8);
                self.handle(h);
                self.scalar(s);
            }
            Expr::Unary(op, h) => {
                self.u8(9);
                self.u8(match op {
                    Unary::Neg => 0,
                    Unary::Abs => 1,
                    Unary::Sqrt => 2,
                    Unary::InverseSqrt => 3,
                    Unary::Exp2 => 4,
                    Unary::Normalize => 5,
                    Unary::Length => 6,
                    Unary::Floor => 7,
                    Unary::BinadeScale => 8,
                    Unary::MaxBinade => 9,
                });
                self.handle(h);
            }
            Expr::Binary(op, a, b) => {
                self.u8(10);
                self.u8(match op {
                    Binary::Add => 0,
                    Binary::Sub => 1,
                    Binary::Mul => 2,
                    Binary::Div => 3,
                    Binary::Max => 4,
                    Binary::Min => 5,
                    Binary::Pow => 6,
                    Binary::Dot => 7,
                    Binary::Reflect => 8,
                    Binary::Less => 9,
                    Binary::LessEqual => 10,
                    Binary::Greater => 11,
                    Binary::GreaterEqual => 12,
                    Binary::Equal => 13,
                });
                self.handle(a);
                self.handle(b);
            }
            Expr::Clamp(x, lo, hi) => {
                self.u8(11);
                self.handles(&[x, lo, hi]);
            }
            Expr::Sample { texture, coord } => {
                self.u8(12);
                self.u32(texture.into());
                self.handle(coord);
            }
            Expr::TextureSize(texture) => {
                self.u8(14);
                self.u32(u32::from(texture));
            }
            Expr::Column(h, k) => {
                self.u8(15);
                self.handle(h);
                self.u8(k);
            }
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                self.u8(13);
                self.handles(&[condition, accept, reject]);
            }
        }
    }

    fn sampler(&mut self, sampler: &Sampler) {
        let Sampler {
            filter,
            mipmaps,
            address,
        } = *sampler;
        let filter_code = |f: Filter| match f {
            Filter::Nearest => 0,
            Filter::Linear => 1,
        };
        self.u8(filter_code(filter));
        self.u8(mipmaps.map_or(2, filter_code));
        for a in address {
            self.u8(match a {
                Address::Repeat => 0,
                Address::ClampToEdge => 1,
                Address::MirroredRepeat => 2,
            });
        }
    }

    /// Every ABI choice, field by field (destructured, so that a new field
    /// cannot be left out).
    fn abi(&mut self, abi: &Abi) {
        let Abi {
            prefix,
            import_path,
            vertex_entry,
            fragment_entry,
            attributes,
            uniforms,
            textures,
            transforms,
        } = abi;
        self.str(prefix);
        match import_path {
            None => self.u8(0),
            Some(path) => {
                self.u8(1);
                self.str(path);
            }
        }
        self.str(vertex_entry);
        self.str(fragment_entry);
        for kind in crate::abi::AttributeKind::ALL {
            let Attribute { location, format } = attributes.get(kind);
            self.u32(location);
            self.str(format.name());
        }
        let UniformBlock {
            slot,
            struct_name,
            member_prefix,
        } = uniforms;
        self.slot(*slot);
        match struct_name {
            None => self.u8(0),
            Some(name) => {
                self.u8(1);
                self.str(name);
            }
        }
        self.str(member_prefix);
        let crate::abi::TextureBindings {
            group,
            sampler,
            first,
        } = *textures;
        self.u32(group);
        self.u32(sampler);
        self.u32(first);
        match transforms {
            TransformSource::Block => self.u8(0),
            TransformSource::User(user) => {
                self.u8(1);
                self.slot(user.slot);
                self.str(&user.struct_name);
                user.members().iter().for_each(|m| self.str(m));
            }
        }
    }

    fn slot(&mut self, slot: Slot) {
        self.u32(slot.group);
        self.u32(slot.binding);
    }

    fn program(&mut self, program: &Program) {
        let Program {
            nodes,
            params,
            textures,
            samplers,
            position,
            color,
        } = program;
        self.len(nodes.len());
        for Node { expr, ty } in nodes {
            self.ty(*ty);
            self.expr(expr);
        }
        self.len(params.len());
        for ParamDecl { ident, width } in params {
            self.str(ident);
            self.u8(*width);
        }
        // The texels and sizes are bound data, not code: a program holds
        // neither.
        self.len(textures.len());
        for Texture {
            name,
            binding,
            sampler,
            cube,
        } in textures
        {
            self.str(name);
            self.u32(*binding);
            self.u32(u32::from(*sampler));
            self.u8(u8::from(*cube));
        }
        self.len(samplers.len());
        for SamplerDecl {
            name,
            binding,
            sampler,
        } in samplers
        {
            self.str(name);
            self.u32(*binding);
            self.sampler(sampler);
        }
        self.handle(*position);
        self.handle(*color);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(text: &str, target: Target) -> VariantKey {
        let scene = crate::spec::parse(text.as_bytes(), "key.ron").unwrap();
        VariantKey::new(&scene, &Options::default(), target)
    }

    #[test]
    fn dynamic_values_do_not_change_the_key() {
        let a = key(
            "Scene(lights: [(position: (1.0, 2.0, 3.0, 1.0))], dynamic: [\"lights[0].position\"])",
            Target::Wgsl,
        );
        let b = key(
            "Scene(lights: [(position: (4.0, 5.0, 6.0, 1.0))], dynamic: [\"lights[0].position\"])",
            Target::Wgsl,
        );
        assert_eq!(a, b);
        let c = key(
            "Scene(lights: [(position: (4.0, 5.0, 6.0, 1.0))])",
            Target::Wgsl,
        );
        assert_ne!(a, c);
    }

    #[test]
    fn the_target_and_only_its_options_are_in_the_key() {
        let scene = Scene::default();
        let flipped = Options {
            spirv: SpirvOptions {
                flip_y: true,
                point_size: false,
            },
            ..Options::default()
        };
        let gl_flipped = Options {
            glsl: GlslOptions {
                flip_y: true,
                point_size: false,
            },
            ..Options::default()
        };
        let plain = Options::default();
        let glsl = Target::Glsl(GlslVersion::Desktop(330));
        assert_eq!(
            VariantKey::new(&scene, &plain, Target::Wgsl),
            VariantKey::new(&scene, &flipped, Target::Wgsl)
        );
        assert_ne!(
            VariantKey::new(&scene, &plain, Target::Spirv),
            VariantKey::new(&scene, &flipped, Target::Spirv)
        );
        assert_eq!(
            VariantKey::new(&scene, &plain, glsl),
            VariantKey::new(&scene, &flipped, glsl)
        );
        assert_ne!(
            VariantKey::new(&scene, &plain, glsl),
            VariantKey::new(&scene, &gl_flipped, glsl)
        );
        assert_eq!(
            VariantKey::new(&scene, &plain, Target::Spirv),
            VariantKey::new(&scene, &gl_flipped, Target::Spirv)
        );
        assert_ne!(
            VariantKey::new(&scene, &plain, Target::Wgsl),
            VariantKey::new(&scene, &plain, Target::Spirv)
        );
        assert_ne!(
            VariantKey::new(&scene, &plain, Target::Glsl(GlslVersion::Desktop(450))),
            VariantKey::new(&scene, &plain, Target::Glsl(GlslVersion::Es(300)))
        );
    }

    #[test]
    fn constants_are_keyed_by_their_f32() {
        // 0.1 and the next f64 above it are one f32: one shader.
        let next = f64::from_bits(0.1f64.to_bits() + 1);
        let a = key(
            "Scene(front: (diffuse: (0.1, 0.5, 0.5, 1.0)))",
            Target::Wgsl,
        );
        let b = key(
            &format!("Scene(front: (diffuse: ({next:?}, 0.5, 0.5, 1.0)))"),
            Target::Wgsl,
        );
        assert_eq!(a, b);
    }

    #[test]
    fn prints_as_hex() {
        let k = key("Scene()", Target::Wgsl);
        let text = k.to_string();
        assert_eq!(text.len(), 64);
        assert!(text.bytes().all(|c| c.is_ascii_hexdigit()));
    }
}
