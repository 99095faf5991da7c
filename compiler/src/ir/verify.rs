//! The IR verifier: the invariants every pass may assume.
//!
//! [`Program::verify`] checks, for every node:
//!
//! 1. its operands are earlier nodes (the arena is in topological order);
//! 2. its operands have the types its operation needs, and its recorded
//!    type is the one those operands give;
//! 3. it does not combine a vertex-stage value with a fragment-stage one
//!    except through a [`Expr::Varying`], and a varying's operand is not a
//!    fragment value;
//! 4. constants are finite and stay finite rounded to f32 (to f16, for
//!    `f16` constants), as [`fits`](super::fits) defines it;
//! 5. operands of one operation share one float precision; only
//!    [`Expr::Convert`] changes it, and matrices are `f32`;
//! 6. a sample names a declared texture and sampler, at a `vec2<f32>`
//!    coordinate (a `vec3<f32>` direction for a cube map) that is a
//!    fragment value (its level of detail comes from the coordinate's
//!    screen-space derivatives, which only the fragment stage has);
//!
//! and that `position` is a vertex-stage (or constant) `vec4<f32>` and
//! `color` a `vec4<f32>`.

use super::{Binary, Const, Expr, Handle, Program, Scalar, Stage, Type, Unary};

/// A broken invariant, naming the node.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("IR node {node}: {message}")]
pub struct VerifyError {
    /// The offending node.
    pub node: Handle,
    /// What is wrong.
    pub message: String,
}

impl Program {
    /// Checks the invariants listed in this module's documentation.
    pub fn verify(&self) -> Result<(), VerifyError> {
        let stages = self.stages();
        for (i, node) in self.nodes.iter().enumerate() {
            let here = Handle::new(i);
            let fail = |message: String| {
                Err(VerifyError {
                    node: here,
                    message,
                })
            };
            let operands = node.expr.operands();
            if let Some(h) = operands.iter().find(|h| h.index() >= i) {
                return fail(format!("operand {h} is not an earlier node"));
            }
            let t = |h: &Handle| self.nodes[h.index()].ty;
            let mixed = operands.iter().any(|h| stages[h.index()] == Stage::Vertex)
                && operands
                    .iter()
                    .any(|h| stages[h.index()] == Stage::Fragment);
            if mixed {
                return fail("mixes vertex and fragment values without a varying".into());
            }
            let expected = match &node.expr {
                Expr::Const(c) => {
                    if let Const::Float { value, half, .. } = c {
                        let name = if *half { "f16" } else { "f32" };
                        if !value.iter().all(|&x| super::fits(x, *half)) {
                            return fail(format!("constant {c} is not a finite {name}"));
                        }
                    }
                    c.ty()
                }
                Expr::Input(input) => input.ty(),
                Expr::Sample { texture, coord } => {
                    let Some(tex) = self.textures.get(*texture as usize) else {
                        return fail(format!("texture {texture} is not declared"));
                    };
                    if self.samplers.get(tex.sampler as usize).is_none() {
                        return fail(format!("texture {texture}'s sampler is not declared"));
                    }
                    let width = if tex.is_cube() { 3 } else { 2 };
                    if stages[coord.index()] != Stage::Fragment {
                        return fail("sample of a coordinate that is not a fragment value".into());
                    }
                    if t(coord) != Type::Vector(width, Scalar::F32) {
                        return fail(format!("sample needs a vec{width}<f32> coordinate"));
                    }
                    Type::VEC4
                }
                Expr::TextureSize(texture) => {
                    if self.textures.get(*texture as usize).is_none() {
                        return fail(format!("texture {texture} is not declared"));
                    }
                    Type::Vector(2, Scalar::F32)
                }
                Expr::Builtin(_) => Type::BOOL,
                Expr::Uniform(u) => {
                    if let super::Uniform::Param { index, width } = *u {
                        match self.params.get(index as usize) {
                            Some(decl) if decl.width == width => {}
                            _ => {
                                return fail(format!(
                                    "parameter {index} is not declared with width {width}"
                                ));
                            }
                        }
                    }
                    u.ty()
                }
                Expr::Varying(h) => {
                    if stages[h.index()] == Stage::Fragment {
                        return fail("varying of a fragment value".into());
                    }
                    if !t(h).is_float() {
                        return fail("varying of a non-float".into());
                    }
                    t(h)
                }
                Expr::Compose(parts) => {
                    if parts.iter().any(|p| !t(p).is_float()) {
                        return fail("compose of a non-float".into());
                    }
                    let scalar = t(&parts[0]).scalar();
                    if parts.iter().any(|p| t(p).scalar() != scalar) {
                        return fail("compose of mixed precisions".into());
                    }
                    let n: u8 = parts.iter().map(|p| t(p).width().unwrap_or(0)).sum();
                    if !(2..=4).contains(&n) {
                        return fail(format!("compose of {n} components"));
                    }
                    Type::float_of(n, scalar.unwrap_or(Scalar::F32))
                }
                Expr::Splat(h, n) => {
                    if !t(h).is_float() || t(h).width() != Some(1) || !(2..=4).contains(n) {
                        return fail("splat needs a float scalar and a width of 2 to 4".into());
                    }
                    Type::float_of(*n, t(h).scalar().unwrap_or(Scalar::F32))
                }
                Expr::Convert(h, scalar) => {
                    if !t(h).is_float() || !matches!(scalar, Scalar::F32 | Scalar::F16) {
                        return fail("convert needs a float and a float precision".into());
                    }
                    t(h).with_scalar(*scalar)
                }
                Expr::Swizzle(h, pattern) => {
                    let width = t(h).width().unwrap_or(0);
                    if width < 2 || pattern.is_empty() || pattern.len() > 4 {
                        return fail("swizzle needs a vector and 1 to 4 components".into());
                    }
                    if pattern.iter().any(|&p| p >= width) {
                        return fail("swizzle component out of range".into());
                    }
                    Type::float_of(pattern.len() as u8, t(h).scalar().unwrap_or(Scalar::F32))
                }
                Expr::Column(h, k) => match t(h) {
                    Type::Matrix { columns, rows } if *k < columns => Type::float(rows),
                    Type::Matrix { .. } => return fail("matrix column out of range".into()),
                    _ => return fail("column of a non-matrix".into()),
                },
                Expr::Unary(op, h) => {
                    let ty = t(h);
                    if !ty.is_float() {
                        return fail("unary operation on a non-float".into());
                    }
                    match op {
                        Unary::Length if ty.width() > Some(1) => {
                            Type::Scalar(ty.scalar().unwrap_or(Scalar::F32))
                        }
                        Unary::Normalize | Unary::Length if ty.width() == Some(1) => {
                            return fail("normalize and length need a vector".into());
                        }
                        Unary::BinadeScale | Unary::MaxBinade
                            if ty.scalar() != Some(Scalar::F32) =>
                        {
                            return fail("max_binade and binade_scale need f32".into());
                        }
                        Unary::MaxBinade => Type::Scalar(Scalar::F32),
                        _ => ty,
                    }
                }
                Expr::Binary(op, a, b) => match binary_type(*op, t(a), t(b)) {
                    Some(ty) => ty,
                    None => return fail(format!("{op:?} of {} and {}", t(a), t(b))),
                },
                Expr::Clamp(x, lo, hi) => {
                    if !t(x).is_float() || t(lo) != t(x) || t(hi) != t(x) {
                        return fail("clamp needs three equal float types".into());
                    }
                    t(x)
                }
                Expr::Select {
                    condition,
                    accept,
                    reject,
                } => {
                    if t(condition) != Type::BOOL || t(accept) != t(reject) {
                        return fail("select needs a bool and two equal types".into());
                    }
                    t(accept)
                }
            };
            if expected != node.ty {
                return fail(format!(
                    "recorded type {} but operands give {expected}",
                    node.ty
                ));
            }
        }
        let check_root = |h: Handle, name: &str| {
            let bad = |message: String| Err(VerifyError { node: h, message });
            match self.nodes.get(h.index()) {
                None => bad(format!("{name} is out of the arena")),
                Some(node) if node.ty != Type::VEC4 => bad(format!("{name} is {}", node.ty)),
                Some(_) => Ok(()),
            }
        };
        check_root(self.position, "position")?;
        check_root(self.color, "color")?;
        if stages[self.position.index()] == Stage::Fragment {
            return Err(VerifyError {
                node: self.position,
                message: "position is a fragment value".into(),
            });
        }
        Ok(())
    }
}

fn binary_type(op: Binary, a: Type, b: Type) -> Option<Type> {
    // Both floats of one precision.
    let float = a.is_float() && b.is_float() && a.scalar() == b.scalar();
    match op {
        Binary::Add | Binary::Sub | Binary::Max | Binary::Min | Binary::Pow => {
            (float && a == b).then_some(a)
        }
        Binary::Mul => match (a, b) {
            (Type::Matrix { columns, rows }, Type::Vector(n, Scalar::F32)) if columns == n => {
                Some(Type::float(rows))
            }
            _ if float && a == b => Some(a),
            _ if float && a.width() == Some(1) => Some(b),
            _ if float && b.width() == Some(1) => Some(a),
            _ => None,
        },
        Binary::Div => (float && (a == b || b.width() == Some(1))).then_some(a),
        Binary::Dot => (float && a == b && a.width() > Some(1))
            .then(|| Type::Scalar(a.scalar().unwrap_or(Scalar::F32))),
        Binary::Reflect => (float && a == b && a.width() > Some(1)).then_some(a),
        Binary::Less
        | Binary::LessEqual
        | Binary::Greater
        | Binary::GreaterEqual
        | Binary::Equal => (float && a == b && a.width() == Some(1)).then_some(Type::BOOL),
    }
}
