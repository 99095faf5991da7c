//! Running a [`Plan`] on one target: each render drawn on the GPU, and
//! every pixel held to its expectation in a [`Report`].

use super::plan::{Probe, Render};
use super::report::Report;
use super::{Plan, Target, ValidateError};
use crate::{Depth, Draw, Gpu, Layout, Shaders, Surface, TextureSet, Topology};
use lightc::interp::Textures;
use lightc::{Compiled, Sample};

impl Plan {
    /// Renders every draw on `gpu` with `target`'s shaders, read through
    /// the compiled scene's own [`Layout`] (its ABI's locations, formats
    /// and bindings), with the plan's textures bound, and checks every
    /// planned pixel, and that nothing
    /// else was drawn.
    pub fn run(
        &self,
        compiled: &Compiled,
        gpu: &Gpu,
        target: Target,
    ) -> Result<Report, ValidateError> {
        self.run_with(compiled, gpu, target, &self.textures, &[])
    }

    /// [`Plan::run`] with values for the WGSL module's `override`
    /// constants (the ubershader's override form, `lightc::uber`); every
    /// uniform set of the plan is drawn with them.
    pub fn run_with_constants(
        &self,
        compiled: &Compiled,
        gpu: &Gpu,
        target: Target,
        constants: &[(String, f64)],
    ) -> Result<Report, ValidateError> {
        self.run_with(compiled, gpu, target, &self.textures, constants)
    }

    /// [`Plan::run`] with `textures` bound instead of the plan's, held to
    /// the plan's expectations: a check that must fail when they differ.
    pub fn run_with_textures(
        &self,
        compiled: &Compiled,
        gpu: &Gpu,
        target: Target,
        textures: &Textures,
    ) -> Result<Report, ValidateError> {
        self.run_with(compiled, gpu, target, textures, &[])
    }

    /// [`Plan::run`] with `textures` bound and values for the module's
    /// `override` constants.
    fn run_with(
        &self,
        compiled: &Compiled,
        gpu: &Gpu,
        target: Target,
        textures: &Textures,
        constants: &[(String, f64)],
    ) -> Result<Report, ValidateError> {
        if target.backend() != Some(gpu.backend()) {
            return Err(ValidateError::Setup(format!(
                "{} does not run on the {:?} backend",
                target.name(),
                gpu.backend()
            )));
        }
        if compiled.interface().module.is_some() {
            return Err(ValidateError::Setup(
                "the module form has no entry points: validate it through a shader of its \
                 user's (`validate_module`)"
                    .into(),
            ));
        }
        if target == Target::SpirV && compiled.options().spirv.flip_y {
            return Err(ValidateError::Setup(
                "SPIR-V emitted with --spirv-flip-y is for a positive viewport height; wgpu flips with a negative one".into(),
            ));
        }
        let shaders = target.shaders(compiled)?;
        let layout = Layout::of(compiled.interface())?;
        let mut report = Report::new(target, compiled.scene().shading);
        let textures = TextureSet::of_program(compiled.program(), textures.clone());
        self.draw_and_check(
            gpu,
            &shaders,
            &layout,
            &|u| compiled.draw_bytes(u),
            &textures,
            constants,
            &mut report,
        )?;
        Ok(report)
    }

    /// Draws every render with `shaders` through `layout`, each draw's
    /// uniform bytes from `pack`, with `textures` bound and values for the
    /// module's `override` constants, and checks every planned pixel.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn draw_and_check(
        &self,
        gpu: &Gpu,
        shaders: &Shaders,
        layout: &Layout,
        pack: &dyn Fn(&lightc::interp::Uniforms<f64>) -> Vec<u8>,
        textures: &TextureSet,
        constants: &[(String, f64)],
        report: &mut Report,
    ) -> Result<(), ValidateError> {
        let reads_surfaces = layout.buffers.iter().any(|b| b.reads_surfaces());
        let mut pipelines: Vec<(Topology, crate::Pipeline)> = Vec::new();
        for render in &self.renders {
            if !pipelines.iter().any(|(t, _)| *t == render.topology) {
                let pipeline = gpu.pipeline_for(
                    shaders,
                    layout,
                    render.topology,
                    Depth::Off,
                    textures,
                    constants,
                )?;
                pipelines.push((render.topology, pipeline));
            }
            let pipeline = &pipelines
                .iter()
                .find(|(t, _)| *t == render.topology)
                .expect("built above")
                .1;
            let surfaces = match (reads_surfaces, render.surfaces.is_empty()) {
                (false, _) => Vec::new(),
                // A user shader may read a texture coordinate the scene does not.
                (true, true) => vec![Surface::default(); render.vertices.len()],
                (true, false) => render.surfaces.clone(),
            };
            let draws: Vec<Draw> = render
                .draws
                .iter()
                .map(|(uniforms, range)| Draw {
                    uniforms: pack(uniforms),
                    range: range.clone(),
                })
                .collect();
            let frame = gpu.textured_frame(
                pipeline,
                render.size,
                &render.vertices,
                &surfaces,
                None,
                &draws,
                (!textures.is_empty()).then_some(textures),
            )?;
            gpu.draw(&frame, 1)?;
            let pixels = gpu.read(&frame)?;
            self.check(render, &pixels, report);
        }
        Ok(())
    }

    /// Holds one render's pixels to the plan: each expected pixel drawn
    /// (unless on an edge) and inside its bound, nothing drawn elsewhere.
    pub(super) fn check(&self, render: &Render, pixels: &[[f32; 4]], report: &mut Report) {
        let mut expected_at = vec![None; pixels.len()];
        for (k, e) in render.expected.iter().enumerate() {
            expected_at[e.pixel] = Some(k);
        }
        for (p, &rgba) in pixels.iter().enumerate() {
            let drawn = rgba != crate::CLEAR;
            match expected_at[p] {
                None if drawn => report.stray(
                    p as u32 % render.size.width,
                    p as u32 / render.size.width,
                    rgba,
                ),
                None => {}
                Some(k) => {
                    let e = &render.expected[k];
                    let on_edge = matches!(e.probe, Probe::Fragment { on_edge: true, .. });
                    if !drawn {
                        if !on_edge {
                            report.missing(describe(&e.probe, &self.samples, e.uniforms));
                        }
                        report.values.push(None);
                        continue;
                    }
                    report.values.push(Some(rgba));
                    let point = match e.probe {
                        Probe::Point { sample } => Some((e.uniforms, sample)),
                        Probe::Fragment { .. } => None,
                    };
                    report.add(
                        describe(&e.probe, &self.samples, e.uniforms),
                        point,
                        rgba,
                        e.interp,
                        &e.bound,
                    );
                    if let Probe::Fragment { front: false, .. } = e.probe {
                        report.back_faces += 1;
                    }
                }
            }
        }
    }
}

/// A short description of a probe's inputs, for the failure table.
pub(super) fn describe(probe: &Probe, samples: &[Sample], uniforms: usize) -> String {
    let v = |x: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", x[0], x[1], x[2]);
    match *probe {
        Probe::Point { sample } => {
            let s = &samples[sample];
            format!(
                "point #{sample} mv{uniforms} p={} n={}",
                v(s.position),
                v(s.normal)
            )
        }
        Probe::Fragment {
            vertices,
            pixel,
            barycentrics: b,
            front,
            ..
        } => format!(
            "{} tri {:?} mv{uniforms} px=({}, {}) b=({:.3}, {:.3}, {:.3})",
            if front { "front" } else { "back" },
            vertices,
            pixel.0,
            pixel.1,
            b[0],
            b[1],
            b[2]
        ),
    }
}
