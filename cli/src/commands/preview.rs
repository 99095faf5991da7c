//! `lightc preview`: a lit sphere per spec, rendered with the spec's own
//! shaders on a real driver, as one PNG or a labelled sheet.

use lightc::Options;
use lightc_runtime::Gpu;
use lightc_runtime::preview::{self, PreviewOptions, View};

use crate::args::PreviewArgs;
use crate::error::{input, usage};
use crate::io;

/// Every spec is checked before a driver is opened; exit 1 for a bad spec,
/// a driver that cannot be opened or an output that cannot be written.
pub fn run(args: PreviewArgs) -> anyhow::Result<()> {
    if args.specs.len() > 1 && !args.sheet {
        return Err(usage(
            "several specs make a sheet: add --sheet, or give one spec",
        ));
    }
    io::one_stdin(&args.specs)?;
    let target = args.target.runtime();
    let options = PreviewOptions {
        size: args.size,
        target,
        view: if args.spec_model_view {
            View::Spec
        } else {
            View::Standard
        },
        ..PreviewOptions::default()
    };
    let compiled = args
        .specs
        .iter()
        .map(|spec| io::compile(spec, &Options::default()))
        .collect::<Result<Vec<_>, _>>()?;
    let gpu = Gpu::new(target.backend().expect("preview targets run on wgpu"))?;
    let mut cells = Vec::new();
    for (spec, compiled) in args.specs.iter().zip(&compiled) {
        let image = preview::render(compiled, &gpu, &options)
            .map_err(|e| input(format!("error: {}: {e}", spec.name())))?;
        cells.push((spec.label(), image));
    }
    let image = match cells.pop() {
        Some((_, image)) if !args.sheet => image,
        Some(last) => {
            cells.push(last);
            preview::sheet_in_rows(&cells, args.columns)
        }
        None => return Err(usage("no spec to preview")),
    };
    let output = &args.output;
    let png = image
        .encode_png()
        .map_err(|e| input(format!("error: cannot encode {}: {e}", output.display())))?;
    io::write_file(output, &png)?;
    io::write_stdout(
        format!(
            "wrote {} ({}x{}, {} on {})\n",
            output.display(),
            image.width,
            image.height,
            target.name(),
            gpu.adapter_name()
        )
        .as_bytes(),
    )
}
