//! The hand-written baselines the benches hold lightc's output to: each a
//! scene (`NAME.ron`, with the ranges the throughput grid draws within)
//! and a WGSL shader of it written by hand (`NAME.wgsl`, the same ABI), and
//! the variants of lightc's shader compared with it.
//!
//! `gpu_throughput` times them on one adapter; `instructions` counts their
//! SPIR-V after `spirv-opt -O`.

#![allow(dead_code, reason = "each bench uses part of this module")]

use lightc::{Accuracy, Compiled, Options, Scene};

/// One hand-written baseline.
pub struct Baseline {
    /// Its name, the files' stem.
    pub name: &'static str,
    /// The scene, as RON.
    pub spec: &'static str,
    /// The hand-written WGSL.
    pub wgsl: &'static str,
}

/// Every baseline: the metal of `specs/brass.ron`, whose shininess is not
/// whole; `specs/lambert.ron`, which has no power; a positional light with
/// quadratic attenuation and a local viewer; and a spotlight.
pub const BASELINES: [Baseline; 4] = [
    Baseline {
        name: "brass_per_fragment",
        spec: include_str!("brass_per_fragment.ron"),
        wgsl: include_str!("brass_per_fragment.wgsl"),
    },
    Baseline {
        name: "lambert_per_fragment",
        spec: include_str!("lambert_per_fragment.ron"),
        wgsl: include_str!("lambert_per_fragment.wgsl"),
    },
    Baseline {
        name: "point_light",
        spec: include_str!("point_light.ron"),
        wgsl: include_str!("point_light.wgsl"),
    },
    Baseline {
        name: "spotlight",
        spec: include_str!("spotlight.ron"),
        wgsl: include_str!("spotlight.wgsl"),
    },
];

/// The pipeline floor (`floor.wgsl`): the baselines' vertex stage and
/// varyings, and a fragment stage that lights nothing.
pub const FLOOR_WGSL: &str = include_str!("floor.wgsl");

/// One of lightc's shaders of a baseline's scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    /// The accuracy tier.
    pub tier: Accuracy,
    /// Whether the scene keeps its declared ranges.
    pub ranges: bool,
}

impl Variant {
    /// The variants compared with each baseline, in the tables' order.
    pub const ALL: [Variant; 4] = [
        Variant {
            tier: Accuracy::Fast,
            ranges: true,
        },
        Variant {
            tier: Accuracy::Exact,
            ranges: true,
        },
        Variant {
            tier: Accuracy::Fast,
            ranges: false,
        },
        Variant {
            tier: Accuracy::Exact,
            ranges: false,
        },
    ];

    /// `Fast, ranges`, `Exact, no ranges`.
    pub fn label(self) -> String {
        format!(
            "{}, {}",
            self.tier.name(),
            if self.ranges { "ranges" } else { "no ranges" }
        )
    }
}

impl Baseline {
    /// The scene as its file gives it.
    pub fn scene(&self) -> Scene {
        let file = format!("runtime/benches/hand/{}.ron", self.name);
        lightc::spec::parse(self.spec.as_bytes(), &file).expect("a baseline's spec parses")
    }

    /// lightc's shader of the scene in one variant.
    pub fn compile(&self, variant: Variant) -> Compiled {
        let mut scene = self.scene();
        scene.accuracy = variant.tier;
        if !variant.ranges {
            scene.ranges = Default::default();
        }
        lightc::compile(&scene, &Options::default()).expect("a baseline's spec compiles")
    }

    /// The hand-written shader as SPIR-V, written by naga with the options
    /// lightc's own SPIR-V has (`lightc::emit::spirv_of`).
    pub fn hand_spirv(&self) -> Vec<u32> {
        spirv_of_wgsl(self.wgsl)
    }
}

/// A hand-written WGSL shader as SPIR-V, written by naga with the options
/// lightc's own SPIR-V has (`lightc::emit::spirv_of`).
pub fn spirv_of_wgsl(wgsl: &str) -> Vec<u32> {
    let module = naga::front::wgsl::parse_str(wgsl).expect("the hand shader parses");
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .expect("the hand shader validates");
    lightc::emit::spirv_of(&module, &info, Default::default()).expect("naga writes SPIR-V")
}
