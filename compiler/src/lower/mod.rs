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
//! The scene's [`Abi`] chooses the locations, formats, slots and names;
//! the default is lightc's ABI before it could be chosen, byte for byte.
//!
//! The module form (`module.rs`) lowers the same program as functions
//! with no entry points: the DAG is cut where the transforms end (the
//! eye-space position and normal) or at the varyings, and each function
//! is the part downstream of its cut, so it computes exactly what the
//! whole shaders compute from the same eye-space values.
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
mod module;

use interface::TextureGlobals;
use naga::{
    Binding, BuiltIn, Expression, Function, FunctionArgument, FunctionResult, Handle, Literal,
    MathFunction, Module, Span, Statement, StructMember, TypeInner, VectorSize, proc::Emitter,
};

use crate::abi::{self, Abi, AttributeKind, Form, Interface};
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
    /// The program cannot be cut into the module form's functions (a
    /// lightc bug: a function would need the transforms or the attributes).
    #[error("cannot lower the module form: {0}")]
    Module(String),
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
    /// The uniform block's layout (no members when the shaders declare no
    /// block).
    pub layout: abi::UniformLayout,
    /// Whether the module computes in `f16` (the `Half` tier), which GLSL
    /// output cannot express.
    pub half: bool,
    /// What the shaders bind, under the scene's ABI.
    pub interface: Interface,
    /// The ABI it was lowered with.
    pub abi: Abi,
    /// The clip-space depth its vertex stage writes.
    pub depth: ClipDepth,
}

/// Whether naga's WGSL writer would rename `name` for being a WGSL
/// keyword, reserved word or built-in name (naga's own lists), which the
/// spec's ABI checks refuse.
pub fn reserved_in_wgsl(name: &str) -> bool {
    naga::keywords::wgsl::RESERVED.contains(&name)
        || naga::keywords::wgsl::BUILTIN_IDENTIFIERS.contains(&name)
}

/// The uniform block's layout for `program` in `form` under `abi`: the
/// transforms first when the block holds them (whole shaders with
/// `transforms: Block`), then the parameters.
pub fn layout_for(program: &Program, abi: &Abi, form: Form) -> abi::UniformLayout {
    let transforms = form == Form::Whole && abi.transforms_in_block();
    abi::layout(&program.params, transforms, &abi.uniforms.member_prefix)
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
    /// refuse a module with overrides, so such a module is WGSL only. Whole
    /// shaders only: the module form refuses them.
    pub overrides: Vec<u16>,
    /// The ABI: locations, formats, slots and names (lightc's by default).
    pub abi: Abi,
    /// Whole shaders, or the module form's functions.
    pub form: Form,
    /// The frequency the program was built for, which the module form's
    /// functions follow.
    pub shading: crate::Shading,
}

/// Lowers a verified program with lightc's default ABI, as whole shaders
/// in WebGPU's clip space, and validates the result with naga.
pub fn lower(program: &Program) -> Result<Lowered, LowerError> {
    lower_with(program, &LowerOptions::default())
}

/// Lowers a verified program with `options` (its form, under its ABI) and
/// validates the result.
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
    let abi = &options.abi;
    let form = options.form;
    if form == Form::Module && !options.overrides.is_empty() {
        return Err(LowerError::Module(
            "override constants (the ubershader's switches) are for whole shaders only".into(),
        ));
    }
    let layout = layout_for(program, abi, form);
    let (module, functions) = match form {
        Form::Whole => (build_module(program, half, options, &layout), None),
        Form::Module => {
            let (module, functions) = module::build(program, half, abi, &layout, options.shading)?;
            (module, Some(functions))
        }
    };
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
    let interface = Interface::new(abi, form, program, &layout, functions);
    Ok(Lowered {
        module,
        info,
        layout,
        half,
        interface,
        abi: abi.clone(),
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

/// The module's globals: the uniform block, the application's
/// transforms, the samplers and the textures, as the ABI places them.
struct Globals {
    uniforms: Option<Handle<naga::GlobalVariable>>,
    transforms: Option<Handle<naga::GlobalVariable>>,
    textures: Option<TextureGlobals>,
}

fn declare_globals(
    module: &mut Module,
    types: &Types,
    program: &Program,
    abi: &Abi,
    form: Form,
    layout: &abi::UniformLayout,
) -> Globals {
    let uniforms = (!layout.is_empty()).then(|| {
        let names = interface::BlockNames {
            struct_name: abi.uniform_struct(form),
            var: abi.uniforms_var(form),
            slot: abi.uniforms.slot,
        };
        interface::add_uniforms(module, layout, &names, |ty| types.of(ty))
    });
    let transforms = match (form, abi.user_transforms()) {
        (Form::Whole, Some(user)) => Some(interface::add_user_transforms(
            module,
            user,
            [types.mat4, types.mat4, types.mat3],
        )),
        _ => None,
    };
    let textures = interface::add_textures(module, &program.samplers, &program.textures, abi, form);
    Globals {
        uniforms,
        transforms,
        textures,
    }
}

fn build_module(
    program: &Program,
    half: bool,
    options: &LowerOptions,
    layout: &abi::UniformLayout,
) -> Module {
    let LowerOptions {
        depth,
        overrides,
        abi,
        ..
    } = options;
    let mut module = Module::default();
    let types = Types::new(&mut module, half);
    let globals = declare_globals(&mut module, &types, program, abi, Form::Whole, layout);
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
    let mut vs = FunctionLowerer::new(program, &stages, &types, layout, &globals);
    vs.overrides = override_of.clone();
    let attribute = |vs: &mut FunctionLowerer<'_>, kind: AttributeKind| {
        let choice = abi.attributes.get(kind);
        let index = vs.function.arguments.len() as u32;
        vs.function.arguments.push(FunctionArgument {
            name: Some(kind.name().into()),
            ty: types.vectors[usize::from(choice.format.components()) - 2],
            binding: Some(interface::attribute_binding(choice.location)),
        });
        vs.attributes
            .push((kind, index, choice.format.components()));
    };
    attribute(&mut vs, AttributeKind::Position);
    attribute(&mut vs, AttributeKind::Normal);
    // Textured scenes only: one vertex layout still serves every untextured spec.
    if program.uses(&Expr::Input(Input::TexCoord)) {
        attribute(&mut vs, AttributeKind::TexCoord);
    }
    if program.uses(&Expr::Input(Input::Tangent)) {
        attribute(&mut vs, AttributeKind::Tangent);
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
    let mut fs = FunctionLowerer::new(program, &stages, &types, layout, &globals);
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
        (&abi.vertex_entry, naga::ShaderStage::Vertex, vs_function),
        (
            &abi.fragment_entry,
            naga::ShaderStage::Fragment,
            fs_function,
        ),
    ] {
        module.entry_points.push(naga::EntryPoint {
            name: name.clone(),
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
    layout: &'a abi::UniformLayout,
    globals: &'a Globals,
    function: Function,
    emitter: Emitter,
    values: Vec<Option<Handle<Expression>>>,
    facing: Option<u32>,
    /// Each declared attribute, its argument's index and its width.
    attributes: Vec<(AttributeKind, u32, u8)>,
    /// The uniform block's and the transforms' global expressions, once used.
    global: Option<Handle<Expression>>,
    transforms: Option<Handle<Expression>>,
    /// The override each parameter is read from, if it is one.
    overrides: Vec<Option<Handle<naga::Override>>>,
}

impl<'a> FunctionLowerer<'a> {
    fn new(
        program: &'a Program,
        stages: &'a [Stage],
        types: &'a Types,
        layout: &'a abi::UniformLayout,
        globals: &'a Globals,
    ) -> Self {
        let function = Function::default();
        let mut emitter = Emitter::default();
        emitter.start(&function.expressions);
        FunctionLowerer {
            program,
            stages,
            types,
            layout,
            globals,
            function,
            emitter,
            values: vec![None; program.nodes.len()],
            facing: None,
            attributes: Vec::new(),
            global: None,
            transforms: None,
            overrides: Vec::new(),
        }
    }

    /// The value of an attribute: its argument, or that argument's first
    /// components when the format is wider than the lighting reads.
    fn attribute(&mut self, input: Input) -> Handle<Expression> {
        let kind = match input {
            Input::Position => AttributeKind::Position,
            Input::Normal => AttributeKind::Normal,
            Input::TexCoord => AttributeKind::TexCoord,
            Input::Tangent => AttributeKind::Tangent,
        };
        let &(_, index, width) = self
            .attributes
            .iter()
            .find(|(k, _, _)| *k == kind)
            .expect("the attribute is declared");
        let argument = self.pre_emitted(Expression::FunctionArgument(index));
        let needed = kind.components();
        if width == needed {
            return argument;
        }
        let mut pattern = [naga::SwizzleComponent::X; 4];
        pattern[..usize::from(needed)]
            .copy_from_slice(&naga::SwizzleComponent::XYZW[..usize::from(needed)]);
        self.emitted(Expression::Swizzle {
            size: vector_size(usize::from(needed)),
            vector: argument,
            pattern,
        })
    }

    /// The expression of a uniform: a member of lightc's block, or of the
    /// application's transforms struct.
    fn uniform(&mut self, u: ir::Uniform) -> Handle<Expression> {
        let (base, index) = match (self.layout.index_of(u), self.globals.transforms) {
            (Some(index), _) => {
                let global = self.globals.uniforms.expect("the block is declared");
                let base = match self.global {
                    Some(g) => g,
                    None => {
                        let g = self.pre_emitted(Expression::GlobalVariable(global));
                        self.global = Some(g);
                        g
                    }
                };
                (base, index)
            }
            (None, Some(global)) => {
                let base = match self.transforms {
                    Some(g) => g,
                    None => {
                        let g = self.pre_emitted(Expression::GlobalVariable(global));
                        self.transforms = Some(g);
                        g
                    }
                };
                let index = abi::TRANSFORMS_MEMBERS
                    .iter()
                    .position(|&(m, _)| m == u)
                    .expect("only transforms live outside the block")
                    as u32;
                (base, index)
            }
            (None, None) => unreachable!("the module form's cut keeps the transforms out"),
        };
        let pointer = self.emitted(Expression::AccessIndex { base, index });
        self.emitted(Expression::Load { pointer })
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

    /// `vec4<f32>(0)`.
    fn zero_vec4(&mut self) -> Handle<Expression> {
        let zero = self.pre_emitted(Expression::Literal(Literal::F32(0.0)));
        self.emitted(Expression::Splat {
            size: VectorSize::Quad,
            value: zero,
        })
    }

    /// A `u32` literal, splat to `width` components.
    fn uint_literal(&mut self, k: u32, width: usize) -> Handle<Expression> {
        let k = self.pre_emitted(Expression::Literal(Literal::U32(k)));
        if width > 1 {
            self.emitted(Expression::Splat {
                size: vector_size(width),
                value: k,
            })
        } else {
            k
        }
    }

    /// `bitcast<u32>` or `bitcast<f32>` of `x`, by `kind`.
    fn bitcast(&mut self, x: Handle<Expression>, kind: naga::ScalarKind) -> Handle<Expression> {
        self.emitted(Expression::As {
            expr: x,
            kind,
            convert: None,
        })
    }

    /// `bitcast<u32>(x) & 0x7F800000u`, component-wise: the exponent field.
    fn exponent_bits(&mut self, x: Handle<Expression>, width: usize) -> Handle<Expression> {
        let mask = self.uint_literal(0x7F80_0000, width);
        let bits = self.bitcast(x, naga::ScalarKind::Uint);
        self.emitted(Expression::Binary {
            op: naga::BinaryOperator::And,
            left: bits,
            right: mask,
        })
    }

    /// [`Unary::BinadeScale`]: `bitcast<f32>(0x7F000000u −
    /// (bitcast<u32>(x) & 0x7F800000u))`, component-wise; without `mask`
    /// for an `x` that is an exponent field already (a power of two or 0).
    fn binade_scale(
        &mut self,
        x: Handle<Expression>,
        width: usize,
        mask: bool,
    ) -> Handle<Expression> {
        let base = self.uint_literal(0x7F00_0000, width);
        let exponent = if mask {
            self.exponent_bits(x, width)
        } else {
            self.bitcast(x, naga::ScalarKind::Uint)
        };
        let scale = self.emitted(Expression::Binary {
            op: naga::BinaryOperator::Subtract,
            left: base,
            right: exponent,
        });
        self.bitcast(scale, naga::ScalarKind::Float)
    }

    /// [`Unary::MaxBinade`]: the unsigned `max` of the components'
    /// exponent fields, as an `f32`.
    fn max_binade(&mut self, x: Handle<Expression>, width: usize) -> Handle<Expression> {
        let exponents = self.exponent_bits(x, width);
        let mut most = exponents;
        if width > 1 {
            most = self.emitted(Expression::AccessIndex {
                base: exponents,
                index: 0,
            });
            for index in 1..width as u32 {
                let next = self.emitted(Expression::AccessIndex {
                    base: exponents,
                    index,
                });
                most = self.emitted(Expression::Math {
                    fun: MathFunction::Max,
                    arg: most,
                    arg1: Some(next),
                    arg2: None,
                    arg3: None,
                });
            }
        }
        self.bitcast(most, naga::ScalarKind::Float)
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
            Expr::Input(input) => self.attribute(input),
            Expr::Sample { texture, coord } => {
                let coordinate = v(coord);
                let (samplers, images) = self.globals.textures.clone().expect("textures declared");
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
                let (_, images) = self.globals.textures.clone().expect("textures declared");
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
            Expr::Uniform(u) => self.uniform(u),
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
            Expr::Unary(Unary::BinadeScale, x) => {
                let arg = v(x);
                let width = self.program.node(x).ty.width().unwrap_or(1) as usize;
                // A MaxBinade is an exponent field already: no mask.
                let exponent_only =
                    matches!(self.program.node(x).expr, Expr::Unary(Unary::MaxBinade, _));
                self.binade_scale(arg, width, !exponent_only)
            }
            Expr::Unary(Unary::MaxBinade, x) => {
                let arg = v(x);
                let width = self.program.node(x).ty.width().unwrap_or(1) as usize;
                self.max_binade(arg, width)
            }
            Expr::Unary(op, x) => {
                let arg = v(x);
                let fun = match op {
                    Unary::BinadeScale | Unary::MaxBinade => unreachable!("lowered above"),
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
