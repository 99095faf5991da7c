//! Building a [`Program`]: the arena, type inference and hash-consing.
//!
//! [`Builder::push`] infers a node's type and stage and stores it, unless
//! an equal expression is stored already, whose handle it returns instead:
//! hash-consing, which is the common-subexpression elimination. It rewrites
//! nothing; the optimiser's builder (`opt::Builder`) wraps this one and
//! applies its rules before each push.

use std::collections::HashMap;

use super::{
    Binary, Expr, Handle, Node, ParamDecl, Program, SamplerDecl, Stage, Texture, Type, Unary,
};

/// Builds a [`Program`] node by node, storing each distinct expression once.
#[derive(Debug, Default)]
pub struct Builder {
    nodes: Vec<Node>,
    stages: Vec<Stage>,
    memo: HashMap<Expr, Handle>,
    textures: Vec<Texture>,
    samplers: Vec<SamplerDecl>,
}

impl Builder {
    /// An empty builder.
    pub fn new() -> Builder {
        Builder::default()
    }

    /// Declares a texture for [`Expr::Sample`] to index, returning its index.
    pub fn texture(&mut self, texture: Texture) -> u16 {
        self.textures.push(texture);
        u16::try_from(self.textures.len() - 1).expect("textures fit in u16")
    }

    /// Declares a sampler for a [`Texture`] to name, returning its index.
    pub fn sampler(&mut self, sampler: SamplerDecl) -> u16 {
        self.samplers.push(sampler);
        u16::try_from(self.samplers.len() - 1).expect("samplers fit in u16")
    }

    /// The node behind a handle built so far.
    pub fn node(&self, h: Handle) -> &Node {
        &self.nodes[h.index()]
    }

    /// How many nodes are built so far.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether no node is built yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The textures declared so far.
    pub fn textures(&self) -> &[Texture] {
        &self.textures
    }

    /// The type of a node built so far.
    pub fn ty(&self, h: Handle) -> Type {
        self.nodes[h.index()].ty
    }

    /// The stage of a node built so far, derived as [`Program::stages`] does.
    pub fn stage(&self, h: Handle) -> Stage {
        self.stages[h.index()]
    }

    /// Adds an expression as it is, returning its handle, or the handle of
    /// the equal expression added before.
    pub fn push(&mut self, expr: Expr) -> Handle {
        if let Some(&h) = self.memo.get(&expr) {
            return h;
        }
        let ty = self.infer(&expr);
        let stage = match expr {
            Expr::Input(_) => Stage::Vertex,
            Expr::Builtin(_) | Expr::Varying(_) => Stage::Fragment,
            ref e => e
                .operands()
                .iter()
                .map(|h| self.stages[h.index()])
                .max()
                .unwrap_or(Stage::Any),
        };
        let h = Handle::new(self.nodes.len());
        self.nodes.push(Node {
            expr: expr.clone(),
            ty,
        });
        self.stages.push(stage);
        self.memo.insert(expr, h);
        h
    }

    /// Finishes the program with its two results, keeping every node built,
    /// live or not.
    pub fn finish(self, position: Handle, color: Handle, params: Vec<ParamDecl>) -> Program {
        Program {
            nodes: self.nodes,
            params,
            textures: self.textures,
            samplers: self.samplers,
            position,
            color,
        }
    }

    /// The type `expr` would have, from its operands' types.
    pub fn infer(&self, expr: &Expr) -> Type {
        let t = |h: &Handle| self.nodes[h.index()].ty;
        match expr {
            Expr::Const(c) => c.ty(),
            Expr::Input(input) => input.ty(),
            Expr::Sample { .. } => Type::VEC4,
            Expr::TextureSize(_) => Type::Vector(2, super::Scalar::F32),
            Expr::Builtin(_) => Type::BOOL,
            Expr::Uniform(u) => u.ty(),
            Expr::Varying(h) => t(h),
            Expr::Compose(parts) => {
                let n: u8 = parts.iter().map(|h| t(h).width().unwrap_or(0)).sum();
                Type::float_of(n, t(&parts[0]).float_scalar())
            }
            Expr::Splat(h, n) => Type::float_of(*n, t(h).float_scalar()),
            Expr::Swizzle(h, pattern) => Type::float_of(pattern.len() as u8, t(h).float_scalar()),
            Expr::Column(h, _) => match t(h) {
                Type::Matrix { rows, .. } => Type::float(rows),
                other => other,
            },
            Expr::Convert(h, scalar) => t(h).with_scalar(*scalar),
            Expr::Unary(Unary::Length, h) => Type::Scalar(t(h).float_scalar()),
            Expr::Unary(Unary::MaxBinade, _) => Type::Scalar(super::Scalar::F32),
            Expr::Unary(_, h) => t(h),
            Expr::Binary(op, a, b) => match op {
                _ if op.is_comparison() => Type::BOOL,
                Binary::Dot => Type::Scalar(t(a).float_scalar()),
                Binary::Mul => match (t(a), t(b)) {
                    (Type::Matrix { rows, .. }, _) => Type::float(rows),
                    (ta, tb) => {
                        if ta.width() >= tb.width() {
                            ta
                        } else {
                            tb
                        }
                    }
                },
                Binary::Div => t(a),
                _ => t(a),
            },
            Expr::Clamp(x, _, _) => t(x),
            Expr::Select { accept, .. } => t(accept),
        }
    }
}
