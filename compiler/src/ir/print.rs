//! The IR's text form, for `lightc ir` and the golden files.
//!
//! One node a line, in arena order:
//!
//! ```text
//! vs %4: vec4<f32> = mul %1, %3
//! ```
//!
//! The first column is the stage (`vs`, `fs`, or blank for a node either
//! stage may compute). Constants print in Rust's shortest round-trip form
//! of their f64 value, so the text is exact and deterministic.

use std::fmt::{self, Write};

use super::{Binary, Builtin, Const, Expr, Input, Program, Stage, Unary, Uniform};

impl fmt::Display for Const {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Const::Bool(b) => write!(f, "{b}"),
            Const::Float { value, n: 1, .. } => write!(f, "{:?}", value[0]),
            Const::Float { value, n, .. } => {
                f.write_char('(')?;
                for (i, x) in value[..n as usize].iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{x:?}")?;
                }
                f.write_char(')')
            }
        }
    }
}

fn op_name(expr: &Expr) -> String {
    match expr {
        Expr::Const(c) => format!("const {c}"),
        Expr::Input(Input::Position) => "input position".into(),
        Expr::Input(Input::Normal) => "input normal".into(),
        Expr::Input(Input::TexCoord) => "input texcoord".into(),
        Expr::Input(Input::Tangent) => "input tangent".into(),
        Expr::Sample { texture, .. } => format!("sample texture{texture}"),
        Expr::TextureSize(texture) => format!("size texture{texture}"),
        Expr::Builtin(Builtin::FrontFacing) => "builtin front_facing".into(),
        Expr::Uniform(u) => match (u.name(), u) {
            (Some(name), _) => format!("uniform {name}"),
            (None, Uniform::Param { index, .. }) => format!("uniform param{index}"),
            (None, _) => unreachable!("only parameters are unnamed"),
        },
        Expr::Varying(_) => "varying".into(),
        Expr::Compose(_) => "compose".into(),
        Expr::Splat(_, n) => format!("splat{n}"),
        Expr::Column(_, k) => format!("column{k}"),
        Expr::Convert(_, scalar) => format!("convert.{}", super::Type::Scalar(*scalar)),
        Expr::Swizzle(_, pattern) => {
            let names: String = pattern
                .iter()
                .map(|&i| ['x', 'y', 'z', 'w'][i as usize])
                .collect();
            format!("swizzle.{names}")
        }
        Expr::Unary(op, _) => match op {
            Unary::Neg => "neg",
            Unary::Abs => "abs",
            Unary::Sqrt => "sqrt",
            Unary::Normalize => "normalize",
            Unary::InverseSqrt => "inverse_sqrt",
            Unary::Exp2 => "exp2",
            Unary::Length => "length",
            Unary::Floor => "floor",
            Unary::BinadeScale => "binade_scale",
            Unary::MaxBinade => "max_binade",
        }
        .into(),
        Expr::Binary(op, _, _) => match op {
            Binary::Add => "add",
            Binary::Sub => "sub",
            Binary::Mul => "mul",
            Binary::Div => "div",
            Binary::Max => "max",
            Binary::Min => "min",
            Binary::Pow => "pow",
            Binary::Dot => "dot",
            Binary::Reflect => "reflect",
            Binary::Less => "lt",
            Binary::LessEqual => "le",
            Binary::Greater => "gt",
            Binary::GreaterEqual => "ge",
            Binary::Equal => "eq",
        }
        .into(),
        Expr::Clamp(..) => "clamp".into(),
        Expr::Select { .. } => "select".into(),
    }
}

impl fmt::Display for Program {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let stages = self.stages();
        writeln!(f, "; lightc IR, {} nodes", self.nodes.len())?;
        for (index, param) in self.params.iter().enumerate() {
            let ty = super::Type::float(param.width);
            writeln!(f, "param{index}: {ty} = {}", param.ident)?;
        }
        for (index, s) in self.samplers.iter().enumerate() {
            let filter = |f: super::Filter| match f {
                super::Filter::Nearest => "nearest",
                super::Filter::Linear => "linear",
            };
            let address = |a: super::Address| match a {
                super::Address::Repeat => "repeat",
                super::Address::ClampToEdge => "clamp",
                super::Address::MirroredRepeat => "mirror",
            };
            let sampler = &s.sampler;
            writeln!(
                f,
                "sampler{index}: {}, mipmaps {}, {}/{} @binding({}) = {}",
                filter(sampler.filter),
                sampler.mipmaps.map_or("none", filter),
                address(sampler.address[0]),
                address(sampler.address[1]),
                s.binding,
                s.name
            )?;
        }
        for (index, t) in self.textures.iter().enumerate() {
            writeln!(
                f,
                "texture{index}: {} sampler{} @binding({}) = {}",
                if t.is_cube() { "cube" } else { "2d" },
                t.sampler,
                t.binding,
                t.name
            )?;
        }
        for (i, node) in self.nodes.iter().enumerate() {
            let stage = match stages[i] {
                Stage::Any => "  ",
                Stage::Vertex => "vs",
                Stage::Fragment => "fs",
            };
            write!(f, "{stage} %{i}: {} = {}", node.ty, op_name(&node.expr))?;
            for (k, h) in node.expr.operands().iter().enumerate() {
                f.write_str(if k == 0 { " " } else { ", " })?;
                write!(f, "{h}")?;
            }
            f.write_char('\n')?;
        }
        writeln!(f, "position = {}", self.position)?;
        writeln!(f, "color = {}", self.color)
    }
}
