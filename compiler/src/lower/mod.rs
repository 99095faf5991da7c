//! From the IR to a validated `naga::Module` with a vertex and a fragment
//! entry point.
//!
//! The IR's one DAG is split at its varyings: the vertex entry point
//! computes the clip position and every varying's value, and the fragment
//! entry point computes the colour from the varyings. A node either stage
//! may compute (a constant, a uniform) is lowered into each stage that
//! uses it. Nodes are lowered in arena order, which is a topological order,
//! with [`naga::proc::Emitter`] ranges around the expressions that need
//! them.
//!
//! The shader ABI (documented in `docs/abi.md`) is [`crate::abi`]; `interface.rs` declares it in naga's terms.
//!
//! A program with `f16` nodes (the `Half` tier) gets naga's `f16` types,
//! literals and `As` conversions, and is validated with
//! `Capabilities::SHADER_FLOAT16`; the WGSL writer then adds `enable f16;`
//! and the SPIR-V writer the `Float16` capability. The ABI stays `f32`:
//! uniforms, attributes and varyings never hold `f16`. A program without
//! `f16` nodes is lowered exactly as before the tier existed.
//!
//! The clip position leaves the vertex stage in WebGPU's clip space (depth
//! 0 to 1), or, with [`ClipDepth::MinusOneToOne`], in GL's: the lowering
//! then writes `(x, y, 2z − w, w)`, so that GL's depth range maps the same
//! points to the same window depth. That module is the GLSL writer's input
//! for plain GL and WebGL2 (`emit::glsl`); WGSL, SPIR-V and the GLSL for
//! wgpu's GL backend read the WebGPU one.

mod interface;

use interface::TextureGlobals;
use naga::{
    Binding, BuiltIn, Expression, Function, FunctionArgument, FunctionResult, Handle, Literal,
    MathFunction, Module, Span, Statement, StructMember, TypeInner, VectorSize, proc::Emitter,
};

use crate::abi;
use crate::ir::{self, Binary, Builtin, Const, Expr, Input, Program, Stage, Unary};

/// A lowering failure: the IR broke an invariant, or naga rejected the module.
#[derive(Debug, thiserror::Error)]
pub enum LowerError {
    /// The IR failed its verifier.
    #[error("invalid IR: {0}")]
    Ir(#[from] ir::VerifyError),
    /// naga's validator rejected the lowered module (a lightc bug).
    #[error("naga rejected the lowered module: {0}")]
    Validation(String),
    /// `LowerOptions::overrides` named a parameter that is not a scalar.
    #[error("parameter {0} cannot be an override: only a scalar parameter can")]
    Override(u16),
}

/// The clip-space depth convention the vertex stage writes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ClipDepth {
    /// WebGPU's, Vulkan's, D3D's and Metal's: `0 ≤ z ≤ w`; the IR's own
    /// clip position, unchanged.
    #[default]
    ZeroToOne,
    /// GL's: `−w ≤ z ≤ w`. The lowering writes `z' = 2z − w` (GL's default
    /// depth range then puts `z/w = ½` at window depth ½, as WebGPU does).
    MinusOneToOne,
}

/// A lowered module and the validator's analysis, which every backend needs.
#[derive(Debug)]
pub struct Lowered {
    /// The module.
    pub module: Module,
    /// `naga::valid::Validator::validate`'s result for it.
    pub info: naga::valid::ModuleInfo,
    /// The uniform block's layout.
    pub layout: abi::UniformLayout,
    /// Whether the module computes in `f16` (the `Half` tier), which GLSL
    /// output cannot express.
    pub half: bool,
    /// The clip-space depth its vertex stage writes.
    pub depth: ClipDepth,
}

/// How a program is lowered beyond what it says itself.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct LowerOptions {
    /// The clip-space depth the vertex stage writes.
    pub depth: ClipDepth,
    /// Scalar runtime parameters (indices into `Program::params`) read as
    /// WGSL `override` constants, named by their identifiers and without
    /// defaults, instead of from the uniform block: the ubershader's
    /// switches (`docs/variants.md`). They keep their members in the block,
    /// so both forms take the same bytes; naga's SPIR-V and GLSL writers
    /// refuse a module with overrides, so such a module is WGSL only.
    pub overrides: Vec<u16>,
}

/// Lowers a verified program to WebGPU's clip space and validates the
/// result with naga.
pub fn lower(program: &Program) -> Result<Lowered, LowerError> {
    lower_with(program, &LowerOptions::default())
}

/// Lowers a verified program with `options` and validates the result.
pub fn lower_with(program: &Program, options: &LowerOptions) -> Result<Lowered, LowerError> {
    program.verify()?;
    if let Some(&bad) = options
        .overrides
        .iter()
        .find(|&&i| program.params.get(i as usize).is_none_or(|p| p.width != 1))
    {
        return Err(LowerError::Override(bad));
    }
    let half = program.nodes.iter().any(|node| node.ty.is_half());
    let module = build_module(program, half, options);
    let capabilities = if half {
        naga::valid::Capabilities::SHADER_FLOAT16
    } else {
        naga::valid::Capabilities::empty()
    };
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities);
    let info = validator
        .validate(&module)
        .map_err(|e| LowerError::Validation(format!("{:?}", e.into_inner())))?;
    let layout = abi::uniform_layout(&program.params);
    Ok(Lowered {
        module,
        info,
        layout,
        half,
        depth: options.depth,
    })
}

struct Types {
    f32: Handle<naga::Type>,
    bool: Handle<naga::Type>,
    vectors: [Handle<naga::Type>; 3],
    mat3: Handle<naga::Type>,
    mat4: Handle<naga::Type>,
    /// `f16` and its vectors, in a module that uses them (and only then,
    /// so that other modules stay as they were).
    half: Option<(Handle<naga::Type>, [Handle<naga::Type>; 3])>,
}

impl Types {
    fn new(module: &mut Module, half: bool) -> Types {
        let mut add = |inner: TypeInner| {
            module
                .types
                .insert(naga::Type { name: None, inner }, Span::UNDEFINED)
        };
        let scalar = naga::Scalar::F32;
        let vec = |n| TypeInner::Vector { size: n, scalar };
        let mat = |n| TypeInner::Matrix {
            columns: n,
            rows: n,
            scalar,
        };
        Types {
            f32: add(TypeInner::Scalar(scalar)),
            bool: add(TypeInner::Scalar(naga::Scalar::BOOL)),
            vectors: [
                add(vec(VectorSize::Bi)),
                add(vec(VectorSize::Tri)),
                add(vec(VectorSize::Quad)),
            ],
            mat3: add(mat(VectorSize::Tri)),
            mat4: add(mat(VectorSize::Quad)),
            half: half.then(|| {
                let scalar = naga::Scalar::F16;
                let vec = |n| TypeInner::Vector { size: n, scalar };
                (
                    add(TypeInner::Scalar(scalar)),
                    [
                        add(vec(VectorSize::Bi)),
                        add(vec(VectorSize::Tri)),
                        add(vec(VectorSize::Quad)),
                    ],
                )
            }),
        }
    }

    fn half(&self) -> (Handle<naga::Type>, [Handle<naga::Type>; 3]) {
        self.half
            .expect("f16 types are added to modules with f16 nodes")
    }

    fn of(&self, ty: ir::Type) -> Handle<naga::Type> {
        match ty {
            ir::Type::Scalar(ir::Scalar::F32) => self.f32,
            ir::Type::Scalar(ir::Scalar::F16) => self.half().0,
            ir::Type::Scalar(ir::Scalar::Bool) => self.bool,
            ir::Type::Vector(n, ir::Scalar::F16) => self.half().1[n as usize - 2],
            ir::Type::Vector(n, _) => self.vectors[n as usize - 2],
            ir::Type::Matrix { columns: 3, .. } => self.mat3,
            ir::Type::Matrix { .. } => self.mat4,
        }
    }
}

fn vector_size(n: usize) -> VectorSize {
    match n {
        2 => VectorSize::Bi,
        3 => VectorSize::Tri,
        _ => VectorSize::Quad,
    }
}

fn build_module(program: &Program, half: bool, options: &LowerOptions) -> Module {
    let LowerOptions { depth, overrides } = options;
    let mut module = Module::default();
    let types = Types::new(&mut module, half);
    let mut override_of = vec![None; program.params.len()];
    for &index in overrides {
        // `lower_with` checked that it is a scalar.
        let param = &program.params[index as usize];
        override_of[index as usize] = Some(module.overrides.append(
            naga::Override {
                name: Some(param.ident.clone()),
                id: None,
                ty: types.f32,
                init: None,
            },
            Span::UNDEFINED,
        ));
    }
    let layout = abi::uniform_layout(&program.params);
    let transforms = interface::add_uniforms(&mut module, &layout, |ty| types.of(ty));
    let textures = interface::add_textures(&mut module, &program.samplers, &program.textures);
    let stages = program.stages();
    let varyings = program.varyings();
    let uses_facing = program.uses(&Expr::Builtin(Builtin::FrontFacing));

    // The vertex stage's output struct: clip position, then each varying.
    let mut members = vec![StructMember {
        name: Some(abi::CLIP_POSITION.into()),
        ty: types.vectors[2],
        binding: Some(Binding::BuiltIn(BuiltIn::Position { invariant: false })),
        offset: 0,
    }];
    let mut offset: u32 = 16;
    for (location, &v) in varyings.iter().enumerate() {
        let ty = program.node(v).ty;
        let (size, align) = match ty.width() {
            Some(1) => (4, 4),
            Some(2) => (8, 8),
            Some(3) => (12, 16),
            _ => (16, 16),
        };
        offset = offset.div_ceil(align) * align;
        members.push(StructMember {
            name: Some(abi::varying_name(location)),
            ty: types.of(ty),
            binding: Some(interface::varying_binding(location as u32)),
            offset,
        });
        offset += size;
    }
    let output_ty = module.types.insert(
        naga::Type {
            name: Some(abi::VERTEX_OUTPUT.into()),
            inner: TypeInner::Struct {
                members,
                span: offset.div_ceil(16) * 16,
            },
        },
        Span::UNDEFINED,
    );

    // Vertex entry point.
    let mut vs = FunctionLowerer::new(program, &stages, &types, transforms, textures.clone());
    vs.overrides = override_of.clone();
    vs.function.arguments = vec![
        FunctionArgument {
            name: Some(abi::POSITION.into()),
            ty: types.vectors[1],
            binding: Some(interface::attribute_binding(abi::POSITION_LOCATION)),
        },
        FunctionArgument {
            name: Some(abi::NORMAL.into()),
            ty: types.vectors[1],
            binding: Some(interface::attribute_binding(abi::NORMAL_LOCATION)),
        },
    ];
    // Textured scenes only: one vertex layout still serves every untextured spec.
    if program.uses(&Expr::Input(Input::TexCoord)) {
        vs.texcoord = Some(vs.function.arguments.len() as u32);
        vs.function.arguments.push(FunctionArgument {
            name: Some(abi::TEXCOORD.into()),
            ty: types.vectors[0],
            binding: Some(interface::attribute_binding(abi::TEXCOORD_LOCATION)),
        });
    }
    if program.uses(&Expr::Input(Input::Tangent)) {
        vs.tangent = Some(vs.function.arguments.len() as u32);
        vs.function.arguments.push(FunctionArgument {
            name: Some(abi::TANGENT.into()),
            ty: types.vectors[2],
            binding: Some(interface::attribute_binding(abi::TANGENT_LOCATION)),
        });
    }
    let mut roots = vec![program.position];
    roots.extend(varyings.iter().map(|&v| match program.node(v).expr {
        Expr::Varying(inner) => inner,
        _ => unreachable!("varyings() returns varyings"),
    }));
    vs.lower_reachable(&roots, Stage::Vertex);
    let clip = vs.value(program.position);
    let clip = match depth {
        ClipDepth::ZeroToOne => clip,
        ClipDepth::MinusOneToOne => vs.gl_depth(clip),
    };
    let mut parts = vec![clip];
    parts.extend(roots[1..].iter().map(|&h| vs.value(h)));
    let result = vs.emitted(Expression::Compose {
        ty: output_ty,
        components: parts,
    });
    let vs_function = vs.finish(
        result,
        FunctionResult {
            ty: output_ty,
            binding: None,
        },
        "vs_main",
    );

    // Fragment entry point: each varying, then front_facing when used.
    let mut fs = FunctionLowerer::new(program, &stages, &types, transforms, textures);
    fs.overrides = override_of;
    for (location, &v) in varyings.iter().enumerate() {
        let index = fs.function.arguments.len() as u32;
        fs.function.arguments.push(FunctionArgument {
            name: Some(abi::varying_name(location)),
            ty: types.of(program.node(v).ty),
            binding: Some(interface::varying_binding(location as u32)),
        });
        fs.bind_argument(v, index);
    }
    if uses_facing {
        let index = fs.function.arguments.len() as u32;
        fs.function.arguments.push(FunctionArgument {
            name: Some(abi::FRONT_FACING.into()),
            ty: types.bool,
            binding: Some(Binding::BuiltIn(BuiltIn::FrontFacing)),
        });
        fs.facing = Some(index);
    }
    fs.lower_reachable(&[program.color], Stage::Fragment);
    let color = fs.value(program.color);
    let fs_function = fs.finish(
        color,
        FunctionResult {
            ty: types.vectors[2],
            binding: Some(interface::color_binding()),
        },
        "fs_main",
    );

    for (name, stage, function) in [
        (abi::VERTEX_ENTRY, naga::ShaderStage::Vertex, vs_function),
        (
            abi::FRAGMENT_ENTRY,
            naga::ShaderStage::Fragment,
            fs_function,
        ),
    ] {
        module.entry_points.push(naga::EntryPoint {
            name: name.into(),
            stage,
            early_depth_test: None,
            workgroup_size: [0; 3],
            workgroup_size_overrides: None,
            function,
            mesh_info: None,
            task_payload: None,
            incoming_ray_payload: None,
        });
    }
    module
}

/// Lowers the nodes of one stage into one naga function.
struct FunctionLowerer<'a> {
    program: &'a Program,
    stages: &'a [Stage],
    types: &'a Types,
    transforms: Handle<naga::GlobalVariable>,
    function: Function,
    emitter: Emitter,
    values: Vec<Option<Handle<Expression>>>,
    facing: Option<u32>,
    /// The texture-coordinate and tangent arguments' indices, when declared.
    texcoord: Option<u32>,
    tangent: Option<u32>,
    global: Option<Handle<Expression>>,
    /// The override each parameter is read from, if it is one.
    overrides: Vec<Option<Handle<naga::Override>>>,
    /// The samplers' and the textures' globals, for a textured program.
    textures: Option<TextureGlobals>,
}

impl<'a> FunctionLowerer<'a> {
    fn new(
        program: &'a Program,
        stages: &'a [Stage],
        types: &'a Types,
        transforms: Handle<naga::GlobalVariable>,
        textures: Option<TextureGlobals>,
    ) -> Self {
        let function = Function::default();
        let mut emitter = Emitter::default();
        emitter.start(&function.expressions);
        FunctionLowerer {
            program,
            stages,
            types,
            transforms,
            function,
            emitter,
            values: vec![None; program.nodes.len()],
            facing: None,
            texcoord: None,
            tangent: None,
            global: None,
            overrides: Vec::new(),
            textures,
        }
    }

    fn value(&self, h: ir::Handle) -> Handle<Expression> {
        self.values[h.index()].expect("operand lowered before its user")
    }

    /// Binds a varying node to a fragment function argument.
    fn bind_argument(&mut self, varying: ir::Handle, index: u32) {
        let expr = self.pre_emitted(Expression::FunctionArgument(index));
        self.values[varying.index()] = Some(expr);
    }

    /// Appends an expression that must sit inside an `Emit` range.
    fn emitted(&mut self, expr: Expression) -> Handle<Expression> {
        self.function.expressions.append(expr, Span::UNDEFINED)
    }

    /// Appends an expression that must not sit inside an `Emit` range
    /// (literals, arguments, globals), closing and reopening the range.
    fn pre_emitted(&mut self, expr: Expression) -> Handle<Expression> {
        let statement = self.emitter.finish(&self.function.expressions);
        self.function.body.extend(statement);
        let h = self.function.expressions.append(expr, Span::UNDEFINED);
        self.emitter.start(&self.function.expressions);
        h
    }

    /// Lowers, in arena order, every node the roots need in `stage`.
    fn lower_reachable(&mut self, roots: &[ir::Handle], stage: Stage) {
        let mut needed = vec![false; self.program.nodes.len()];
        for root in roots {
            needed[root.index()] = true;
        }
        for i in (0..needed.len()).rev() {
            if !needed[i] || self.values[i].is_some() {
                continue;
            }
            if let Expr::Varying(_) = self.program.nodes[i].expr {
                // A varying is an argument here; its operand belongs to the other stage.
                continue;
            }
            for h in self.program.nodes[i].expr.operands() {
                needed[h.index()] = true;
            }
        }
        for (i, &needed) in needed.iter().enumerate() {
            if needed && self.values[i].is_none() {
                debug_assert!(self.stages[i] == Stage::Any || self.stages[i] == stage);
                let h = self.lower_node(ir::Handle::new(i));
                self.values[i] = Some(h);
            }
        }
    }

    fn literal(&mut self, c: Const) -> Handle<Expression> {
        // An f16 literal is the f64 value rounded to f16 directly (not
        // through f32), as the interpreter's `Real::of_half` rounds it;
        // the conversion of that f16 value to `half::f16` is then exact.
        let float = |x: f64, half: bool| {
            if half {
                Literal::F16(half::f16::from_f64(crate::interp::bounds::nearest16(x)))
            } else {
                Literal::F32(x as f32)
            }
        };
        match c {
            Const::Bool(b) => self.pre_emitted(Expression::Literal(Literal::Bool(b))),
            Const::Float {
                value, n: 1, half, ..
            } => self.pre_emitted(Expression::Literal(float(value[0], half))),
            Const::Float { value, n, half } => {
                let first = value[0];
                if value[..n as usize]
                    .iter()
                    .all(|x| x.to_bits() == first.to_bits())
                {
                    let scalar = self.pre_emitted(Expression::Literal(float(first, half)));
                    return self.emitted(Expression::Splat {
                        size: vector_size(n as usize),
                        value: scalar,
                    });
                }
                let components: Vec<_> = value[..n as usize]
                    .iter()
                    .map(|&x| self.pre_emitted(Expression::Literal(float(x, half))))
                    .collect();
                let ty = self.types.of(c.ty());
                self.emitted(Expression::Compose { ty, components })
            }
        }
    }

    fn lower_node(&mut self, h: ir::Handle) -> Handle<Expression> {
        let node = &self.program.nodes[h.index()];
        let v = |i: ir::Handle| self.values[i.index()].expect("operand lowered first");
        match node.expr {
            Expr::Const(c) => self.literal(c),
            Expr::Input(Input::Position) => self.pre_emitted(Expression::FunctionArgument(0)),
            Expr::Input(Input::Normal) => self.pre_emitted(Expression::FunctionArgument(1)),
            Expr::Input(Input::TexCoord) => {
                let index = self.texcoord.expect("texcoord argument declared");
                self.pre_emitted(Expression::FunctionArgument(index))
            }
            Expr::Input(Input::Tangent) => {
                let index = self.tangent.expect("tangent argument declared");
                self.pre_emitted(Expression::FunctionArgument(index))
            }
            Expr::Sample { texture, coord } => {
                let coordinate = v(coord);
                let (samplers, images) = self.textures.clone().expect("textures declared");
                let sampler = samplers[self.program.textures[texture as usize].sampler as usize];
                let image = self.pre_emitted(Expression::GlobalVariable(images[texture as usize]));
                let sampler = self.pre_emitted(Expression::GlobalVariable(sampler));
                // `textureSample`: the level of detail from the coordinate's
                // derivatives, under the sampler's filters and clamps.
                self.emitted(Expression::ImageSample {
                    image,
                    sampler,
                    gather: None,
                    coordinate,
                    array_index: None,
                    offset: None,
                    level: naga::SampleLevel::Auto,
                    depth_ref: None,
                    clamp_to_edge: false,
                })
            }
            Expr::TextureSize(texture) => {
                let (_, images) = self.textures.clone().expect("textures declared");
                let image = self.pre_emitted(Expression::GlobalVariable(images[texture as usize]));
                let size = self.emitted(Expression::ImageQuery {
                    image,
                    query: naga::ImageQuery::Size { level: None },
                });
                self.emitted(Expression::As {
                    expr: size,
                    kind: naga::ScalarKind::Float,
                    convert: Some(4),
                })
            }
            Expr::Builtin(Builtin::FrontFacing) => {
                let index = self.facing.expect("front_facing argument declared");
                self.pre_emitted(Expression::FunctionArgument(index))
            }
            Expr::Uniform(ir::Uniform::Param { index, .. })
                if self
                    .overrides
                    .get(index as usize)
                    .is_some_and(Option::is_some) =>
            {
                let o = self.overrides[index as usize].expect("checked above");
                self.pre_emitted(Expression::Override(o))
            }
            Expr::Uniform(u) => {
                let global = match self.global {
                    Some(g) => g,
                    None => {
                        let g = self.pre_emitted(Expression::GlobalVariable(self.transforms));
                        self.global = Some(g);
                        g
                    }
                };
                let pointer = self.emitted(Expression::AccessIndex {
                    base: global,
                    index: abi::member_index(u),
                });
                self.emitted(Expression::Load { pointer })
            }
            Expr::Varying(_) => unreachable!("varyings are bound as fragment arguments"),
            Expr::Compose(ref parts) => {
                let components = parts.iter().map(|&p| v(p)).collect();
                let ty = self.types.of(node.ty);
                self.emitted(Expression::Compose { ty, components })
            }
            Expr::Splat(x, n) => {
                let value = v(x);
                self.emitted(Expression::Splat {
                    size: vector_size(n as usize),
                    value,
                })
            }
            Expr::Convert(x, scalar) => {
                let expr = v(x);
                let width = match scalar {
                    ir::Scalar::F16 => 2,
                    _ => 4,
                };
                self.emitted(Expression::As {
                    expr,
                    kind: naga::ScalarKind::Float,
                    convert: Some(width),
                })
            }
            Expr::Swizzle(x, ref pattern) => {
                let vector = v(x);
                if pattern.len() == 1 {
                    return self.emitted(Expression::AccessIndex {
                        base: vector,
                        index: pattern[0] as u32,
                    });
                }
                let mut components = [naga::SwizzleComponent::X; 4];
                for (c, &p) in components.iter_mut().zip(pattern.iter()) {
                    *c = naga::SwizzleComponent::XYZW[p as usize];
                }
                let size = vector_size(pattern.len());
                self.emitted(Expression::Swizzle {
                    size,
                    vector,
                    pattern: components,
                })
            }
            Expr::Column(m, k) => {
                let base = v(m);
                self.emitted(Expression::AccessIndex {
                    base,
                    index: u32::from(k),
                })
            }
            Expr::Unary(op, x) => {
                let arg = v(x);
                let fun = match op {
                    Unary::Neg => {
                        return self.emitted(Expression::Unary {
                            op: naga::UnaryOperator::Negate,
                            expr: arg,
                        });
                    }
                    Unary::Abs => MathFunction::Abs,
                    Unary::Sqrt => MathFunction::Sqrt,
                    Unary::Normalize => MathFunction::Normalize,
                    Unary::InverseSqrt => MathFunction::InverseSqrt,
                    Unary::Exp2 => MathFunction::Exp2,
                    Unary::Length => MathFunction::Length,
                    Unary::Floor => MathFunction::Floor,
                };
                self.emitted(Expression::Math {
                    fun,
                    arg,
                    arg1: None,
                    arg2: None,
                    arg3: None,
                })
            }
            Expr::Binary(op, a, b) => {
                let (left, mut right) = (v(a), v(b));
                // naga's IR divides only like by like; WGSL's `vec / f32` is a splat.
                let (ta, tb) = (self.program.node(a).ty, self.program.node(b).ty);
                if op == Binary::Div && ta.width() > Some(1) && tb.width() == Some(1) {
                    let size = vector_size(ta.width().unwrap_or(1) as usize);
                    right = self.emitted(Expression::Splat { size, value: right });
                }
                use naga::BinaryOperator as B;
                let binary = |op| Expression::Binary { op, left, right };
                let math = |fun| Expression::Math {
                    fun,
                    arg: left,
                    arg1: Some(right),
                    arg2: None,
                    arg3: None,
                };
                let expr = match op {
                    Binary::Add => binary(B::Add),
                    Binary::Sub => binary(B::Subtract),
                    Binary::Mul => binary(B::Multiply),
                    Binary::Div => binary(B::Divide),
                    Binary::Less => binary(B::Less),
                    Binary::LessEqual => binary(B::LessEqual),
                    Binary::Greater => binary(B::Greater),
                    Binary::GreaterEqual => binary(B::GreaterEqual),
                    Binary::Equal => binary(B::Equal),
                    Binary::Max => math(MathFunction::Max),
                    Binary::Min => math(MathFunction::Min),
                    Binary::Pow => math(MathFunction::Pow),
                    Binary::Dot => math(MathFunction::Dot),
                    Binary::Reflect => math(MathFunction::Reflect),
                };
                self.emitted(expr)
            }
            Expr::Clamp(x, lo, hi) => {
                let (arg, arg1, arg2) = (v(x), v(lo), v(hi));
                self.emitted(Expression::Math {
                    fun: MathFunction::Clamp,
                    arg,
                    arg1: Some(arg1),
                    arg2: Some(arg2),
                    arg3: None,
                })
            }
            Expr::Select {
                condition,
                accept,
                reject,
            } => {
                let (condition, accept, reject) = (v(condition), v(accept), v(reject));
                self.emitted(Expression::Select {
                    condition,
                    accept,
                    reject,
                })
            }
        }
    }

    /// `(x, y, 2z − w, w)` of a clip position: WebGPU's depth in GL's
    /// clip space. `2z` is exact, so the one rounding is the subtraction's,
    /// as in naga's own `gl_Position.z * 2.0 - gl_Position.w`.
    fn gl_depth(&mut self, clip: Handle<Expression>) -> Handle<Expression> {
        let two = self.pre_emitted(Expression::Literal(Literal::F32(2.0)));
        let [x, y, z, w] =
            [0, 1, 2, 3].map(|index| self.emitted(Expression::AccessIndex { base: clip, index }));
        let doubled = self.emitted(Expression::Binary {
            op: naga::BinaryOperator::Multiply,
            left: z,
            right: two,
        });
        let depth = self.emitted(Expression::Binary {
            op: naga::BinaryOperator::Subtract,
            left: doubled,
            right: w,
        });
        self.emitted(Expression::Compose {
            ty: self.types.vectors[2],
            components: vec![x, y, depth, w],
        })
    }

    fn finish(mut self, value: Handle<Expression>, result: FunctionResult, name: &str) -> Function {
        let statement = self.emitter.finish(&self.function.expressions);
        self.function.body.extend(statement);
        self.function
            .body
            .push(Statement::Return { value: Some(value) }, Span::UNDEFINED);
        self.function.name = Some(name.into());
        self.function.result = Some(result);
        self.function
    }
}
