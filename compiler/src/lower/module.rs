//! The module form: the lighting as WGSL functions with no entry points
//! (`docs/abi.md`, "Module form").
//!
//! The whole shaders' DAG is cut where the application's own shader takes
//! over, and each function is lowered from the part downstream of its
//! cut, node for node as the entry points are:
//!
//! - per fragment, at the varyings: `PREFIX_shade(position_eye,
//!   normal_eye, front_facing[, texcoord][, tangent_eye])` is the fragment
//!   stage, each varying an argument, named by the one attribute it is
//!   computed from; `PREFIX_normal(normal_eye)` is what the vertex stage
//!   does to the eye-space normal before it is interpolated (it returns
//!   its argument unless the scene normalises per vertex first);
//! - per vertex, where the transforms end: `PREFIX_vertex(position_eye,
//!   normal_eye)` takes the eye-space position (`(model_view × (p,
//!   1)).xyz`) and normal (`normal_matrix × n`) in place of those two
//!   nodes and returns the colour varyings (a `PREFIX_Colors` of `front`
//!   and `back` for a two-sided scene), and `PREFIX_fragment(front[,
//!   back], front_facing[, position_eye])` is the fragment stage, the
//!   eye position an argument when fog reads it.
//!
//! A function that would still need an attribute or a transform is a
//! lightc bug, reported as [`LowerError::Module`].

use naga::{Expression, FunctionArgument, FunctionResult, Handle, Module, Span, TypeInner};

use super::{FunctionLowerer, LowerError, Types, declare_globals};
use crate::abi::{Abi, Form, ModuleFunction, ModuleInterface, Port, Returns, UniformLayout};
use crate::ir::{Binary, Expr, Input, Program, Stage, Uniform};
use crate::spec::Shading;

/// What a node depends on, as a bit set.
const POSITION: u8 = 1;
const NORMAL: u8 = 2;
const TEXCOORD: u8 = 4;
const TANGENT: u8 = 8;

/// Builds the module form's naga module and its functions' interface.
pub(super) fn build(
    program: &Program,
    half: bool,
    abi: &Abi,
    layout: &UniformLayout,
    shading: Shading,
) -> Result<(Module, ModuleInterface), LowerError> {
    let mut module = Module::default();
    let types = Types::new(&mut module, half);
    let globals = declare_globals(&mut module, &types, program, abi, Form::Module, layout);
    let stages = program.stages();
    let mut cx = Cx {
        program,
        stages: &stages,
        types: &types,
        layout,
        globals: &globals,
        abi,
        module: &mut module,
        functions: Vec::new(),
        colors: None,
    };
    match shading {
        Shading::PerFragment => cx.per_fragment()?,
        Shading::PerVertex => cx.per_vertex()?,
    }
    let functions = ModuleInterface {
        functions: cx.functions,
        colors: cx.colors,
    };
    Ok((module, functions))
}

struct Cx<'a> {
    program: &'a Program,
    stages: &'a [Stage],
    types: &'a Types,
    layout: &'a UniformLayout,
    globals: &'a super::Globals,
    abi: &'a Abi,
    module: &'a mut Module,
    functions: Vec<ModuleFunction>,
    colors: Option<String>,
}

impl Cx<'_> {
    fn lowerer(&self) -> FunctionLowerer<'_> {
        FunctionLowerer::new(
            self.program,
            self.stages,
            self.types,
            self.layout,
            self.globals,
        )
    }

    fn name(&self, function: &str) -> String {
        format!("{}_{function}", self.abi.prefix)
    }

    fn port_type(&self, port: Port) -> Handle<naga::Type> {
        match port {
            Port::PositionEye | Port::NormalEye => self.types.vectors[1],
            Port::FrontFacing => self.types.bool,
            Port::TexCoord => self.types.vectors[0],
            Port::TangentEye | Port::Front | Port::Back => self.types.vectors[2],
        }
    }

    /// Declares the arguments of `params` on `f`, a function of `stage`,
    /// and returns their names: each port's own, or `STAGE_NAME` when an
    /// earlier function took it (naga's WGSL writer names arguments in one
    /// scope for the whole module and would append `_1`).
    fn arguments(&self, f: &mut FunctionLowerer<'_>, params: &[Port], stage: &str) -> Vec<String> {
        let mut names = Vec::new();
        for &port in params {
            let taken = self
                .functions
                .iter()
                .any(|function| function.names.iter().any(|n| n == port.name()));
            let name = if taken {
                format!("{stage}_{}", port.name())
            } else {
                port.name().to_owned()
            };
            f.function.arguments.push(FunctionArgument {
                name: Some(name.clone()),
                ty: self.port_type(port),
                binding: None,
            });
            names.push(name);
        }
        names
    }

    fn push(&mut self, function: naga::Function, interface: ModuleFunction) {
        self.module.functions.append(function, Span::UNDEFINED);
        self.functions.push(interface);
    }

    /// `PREFIX_shade`: the fragment stage, each varying an argument.
    fn per_fragment(&mut self) -> Result<(), LowerError> {
        let program = self.program;
        let mut params = vec![Port::PositionEye, Port::NormalEye, Port::FrontFacing];
        if program.uses(&Expr::Input(Input::TexCoord)) {
            params.push(Port::TexCoord);
        }
        if program.uses(&Expr::Input(Input::Tangent)) {
            params.push(Port::TangentEye);
        }
        let depends = dependencies(program);
        let mut f = self.lowerer();
        let names = self.arguments(&mut f, &params, "fragment");
        let index_of = |port: Port| params.iter().position(|&p| p == port).map(|i| i as u32);
        for v in program.varyings() {
            let Expr::Varying(inner) = program.node(v).expr else {
                unreachable!("varyings() returns varyings")
            };
            let port = match depends[inner.index()] {
                POSITION => Port::PositionEye,
                NORMAL => Port::NormalEye,
                TEXCOORD => Port::TexCoord,
                TANGENT => Port::TangentEye,
                mask => {
                    return Err(LowerError::Module(format!(
                        "the varying {v} depends on the attributes {mask:#06b}, not on one"
                    )));
                }
            };
            let index = index_of(port).ok_or_else(|| {
                LowerError::Module(format!("no argument carries the varying {v}"))
            })?;
            f.bind_argument(v, index);
        }
        f.facing = index_of(Port::FrontFacing);
        let name = self.name("shade");
        check_cut(&f, &[program.color], &name)?;
        f.lower_reachable(&[program.color], Stage::Fragment);
        let color = f.value(program.color);
        let function = f.finish(color, self.vec4_result(), &name);
        self.push(
            function,
            ModuleFunction {
                name,
                params,
                names,
                returns: Returns::Color,
            },
        );
        self.vertex_normal()
    }

    /// `PREFIX_normal(normal_eye)`: the vertex stage's part of the normal
    /// varying, from `normal_matrix × normal` to the value interpolated.
    fn vertex_normal(&mut self) -> Result<(), LowerError> {
        let program = self.program;
        let cut = eye_normal(program);
        let depends = dependencies(program);
        let varying = program
            .varyings()
            .into_iter()
            .find_map(|v| match program.node(v).expr {
                Expr::Varying(inner) if depends[inner.index()] == NORMAL => Some(inner),
                _ => None,
            });
        let mut f = self.lowerer();
        let names = self.arguments(&mut f, &[Port::NormalEye], "vertex");
        if let Some(cut) = cut {
            f.bind_argument(cut, 0);
        }
        let name = self.name("normal");
        let value = match varying {
            Some(inner) => {
                check_cut(&f, &[inner], &name)?;
                f.lower_reachable(&[inner], Stage::Vertex);
                f.value(inner)
            }
            // No normal reaches the fragment stage: nothing to prepare.
            None => f.pre_emitted(Expression::FunctionArgument(0)),
        };
        let result = FunctionResult {
            ty: self.types.vectors[1],
            binding: None,
        };
        let function = f.finish(value, result, &name);
        self.push(
            function,
            ModuleFunction {
                name,
                params: vec![Port::NormalEye],
                names,
                returns: Returns::Normal,
            },
        );
        Ok(())
    }

    /// `PREFIX_vertex` and `PREFIX_fragment`.
    fn per_vertex(&mut self) -> Result<(), LowerError> {
        let program = self.program;
        let eye = eye_position(program);
        let normal = eye_normal(program);
        let mut colors = Vec::new();
        let mut fog = None;
        for v in program.varyings() {
            let Expr::Varying(inner) = program.node(v).expr else {
                unreachable!("varyings() returns varyings")
            };
            if Some(inner) == eye {
                fog = Some(v);
            } else {
                colors.push((v, inner));
            }
        }
        if colors.len() > 2 {
            return Err(LowerError::Module(format!(
                "{} colours are interpolated; a scene has a front and a back",
                colors.len()
            )));
        }

        // The vertex side: the eye-space position and normal in place of
        // the nodes that compute them, the colours out.
        let params = [Port::PositionEye, Port::NormalEye];
        let colors_ty = (colors.len() == 2).then(|| self.colors_type());
        let mut f = self.lowerer();
        let names = self.arguments(&mut f, &params, "vertex");
        for (node, index) in [(eye, 0), (normal, 1)] {
            if let Some(node) = node {
                f.bind_argument(node, index);
            }
        }
        let roots: Vec<_> = colors.iter().map(|&(_, inner)| inner).collect();
        let vertex_name = self.name("vertex");
        check_cut(&f, &roots, &vertex_name)?;
        f.lower_reachable(&roots, Stage::Vertex);
        let (value, result, returns) = if let Some(ty) = colors_ty {
            let components = roots.iter().map(|&h| f.value(h)).collect();
            let value = f.emitted(Expression::Compose { ty, components });
            (value, FunctionResult { ty, binding: None }, Returns::Colors)
        } else {
            // A colour that does not vary is computed by the fragment side:
            // nothing is interpolated, and `front` is ignored.
            let value = match roots.first() {
                Some(&h) => f.value(h),
                None => f.zero_vec4(),
            };
            (value, self.vec4_result(), Returns::Color)
        };
        let function = f.finish(value, result, &vertex_name);
        self.push(
            function,
            ModuleFunction {
                name: vertex_name,
                params: params.to_vec(),
                names,
                returns,
            },
        );

        // The fragment side: the interpolated colours (and eye position).
        let mut params = vec![Port::Front];
        if colors.len() == 2 {
            params.push(Port::Back);
        }
        params.push(Port::FrontFacing);
        if fog.is_some() {
            params.push(Port::PositionEye);
        }
        let mut f = self.lowerer();
        let names = self.arguments(&mut f, &params, "fragment");
        for (k, &(v, _)) in colors.iter().enumerate() {
            f.bind_argument(v, k as u32);
        }
        let index_of = |port: Port| params.iter().position(|&p| p == port).map(|i| i as u32);
        if let (Some(v), Some(index)) = (fog, index_of(Port::PositionEye)) {
            f.bind_argument(v, index);
        }
        f.facing = index_of(Port::FrontFacing);
        let name = self.name("fragment");
        check_cut(&f, &[program.color], &name)?;
        f.lower_reachable(&[program.color], Stage::Fragment);
        let color = f.value(program.color);
        let function = f.finish(color, self.vec4_result(), &name);
        self.push(
            function,
            ModuleFunction {
                name,
                params,
                names,
                returns: Returns::Color,
            },
        );
        Ok(())
    }

    fn vec4_result(&self) -> FunctionResult {
        FunctionResult {
            ty: self.types.vectors[2],
            binding: None,
        }
    }

    /// `struct PREFIX_Colors { front: vec4<f32>, back: vec4<f32> }`.
    fn colors_type(&mut self) -> Handle<naga::Type> {
        let name = self.abi.global_name(Form::Module, "Colors");
        self.colors = Some(name.clone());
        let member = |name: &str, offset| naga::StructMember {
            name: Some(name.into()),
            ty: self.types.vectors[2],
            binding: None,
            offset,
        };
        let members = vec![member("front", 0), member("back", 16)];
        self.module.types.insert(
            naga::Type {
                name: Some(name),
                inner: TypeInner::Struct { members, span: 32 },
            },
            Span::UNDEFINED,
        )
    }
}

/// Each node's attributes, as a bit set of [`POSITION`], [`NORMAL`],
/// [`TEXCOORD`] and [`TANGENT`].
fn dependencies(program: &Program) -> Vec<u8> {
    let mut depends: Vec<u8> = Vec::with_capacity(program.nodes.len());
    for node in &program.nodes {
        let own = match node.expr {
            Expr::Input(Input::Position) => POSITION,
            Expr::Input(Input::Normal) => NORMAL,
            Expr::Input(Input::TexCoord) => TEXCOORD,
            Expr::Input(Input::Tangent) => TANGENT,
            ref expr => expr
                .operands()
                .iter()
                .fold(0, |mask, h| mask | depends[h.index()]),
        };
        depends.push(own);
    }
    depends
}

/// The eye-space position node, `(model_view × (position, 1)).xyz`, if live.
fn eye_position(program: &Program) -> Option<crate::ir::Handle> {
    let is = |h: crate::ir::Handle, expr: &Expr| program.node(h).expr == *expr;
    (0..program.nodes.len())
        .map(crate::ir::Handle::new)
        .find(|&h| {
            let Expr::Swizzle(eye4, ref pattern) = program.node(h).expr else {
                return false;
            };
            let Expr::Binary(Binary::Mul, mv, object) = program.node(eye4).expr else {
                return false;
            };
            let Expr::Compose(ref parts) = program.node(object).expr else {
                return false;
            };
            pattern[..] == [0, 1, 2]
                && is(mv, &Expr::Uniform(Uniform::ModelView))
                && parts.len() == 2
                && is(parts[0], &Expr::Input(Input::Position))
        })
}

/// The eye-space normal node, `normal_matrix × normal`, if live; with
/// `GL_RESCALE_NORMAL` (`normalize: Rescale`) the rescaled one, `f ·
/// (normal_matrix × normal)`: GL rescales as part of the normal's
/// transformation (GL 2.1 §2.11.3), so the factor, which reads the normal
/// matrix, is the transforms' and the application passes the rescaled
/// normal.
fn eye_normal(program: &Program) -> Option<crate::ir::Handle> {
    let is = |h: crate::ir::Handle, expr: &Expr| program.node(h).expr == *expr;
    let handles = || (0..program.nodes.len()).map(crate::ir::Handle::new);
    let transformed = handles().find(|&h| match program.node(h).expr {
        Expr::Binary(Binary::Mul, nm, n) => {
            is(nm, &Expr::Uniform(Uniform::NormalMatrix)) && is(n, &Expr::Input(Input::Normal))
        }
        _ => false,
    })?;
    // The rescale factor: `inverseSqrt(dot(c, c))`, `c` the normal
    // matrix's third column.
    let is_factor = |g: crate::ir::Handle| match program.node(g).expr {
        Expr::Unary(crate::ir::Unary::InverseSqrt, d) => match program.node(d).expr {
            Expr::Binary(Binary::Dot, a, b) => {
                a == b
                    && matches!(program.node(a).expr, Expr::Column(m, 2)
                        if is(m, &Expr::Uniform(Uniform::NormalMatrix)))
            }
            _ => false,
        },
        _ => false,
    };
    let rescaled = handles().find(|&h| match program.node(h).expr {
        Expr::Binary(Binary::Mul, a, b) => {
            (a == transformed && is_factor(b)) || (b == transformed && is_factor(a))
        }
        _ => false,
    });
    Some(rescaled.unwrap_or(transformed))
}

/// Fails when the nodes `roots` need, below the arguments already bound,
/// read an attribute or a transform.
fn check_cut(
    f: &FunctionLowerer<'_>,
    roots: &[crate::ir::Handle],
    name: &str,
) -> Result<(), LowerError> {
    let program = f.program;
    let mut needed = vec![false; program.nodes.len()];
    for root in roots {
        needed[root.index()] = true;
    }
    for i in (0..needed.len()).rev() {
        if !needed[i] || f.values[i].is_some() {
            continue;
        }
        let expr = &program.nodes[i].expr;
        let outside = match expr {
            Expr::Input(input) => Some(format!("the attribute {input:?}")),
            Expr::Uniform(u) if !matches!(u, Uniform::Param { .. }) => {
                Some(format!("the transform {u:?}"))
            }
            _ => None,
        };
        if let Some(what) = outside {
            return Err(LowerError::Module(format!("`{name}` would read {what}")));
        }
        if let Expr::Varying(_) = expr {
            return Err(LowerError::Module(format!(
                "`{name}` reaches the varying %{i}, which no argument carries"
            )));
        }
        for h in expr.operands() {
            needed[h.index()] = true;
        }
    }
    Ok(())
}
