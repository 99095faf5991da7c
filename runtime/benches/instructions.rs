//! SPIR-V instruction counts after `spirv-opt -O`: lightc's shaders of each
//! hand-written baseline's scene (`benches/hand/`), in `Fast` and `Exact`,
//! with the scene's declared ranges and without, against the hand-written
//! WGSL compiled by naga with the same SPIR-V options.
//!
//! The count is of the instructions inside each entry point's function
//! (`OpFunction` to `OpFunctionEnd`), as `lightc stats` counts code, after
//! `spirv-opt -O` has had its go at both: what is left is what neither
//! lightc's IR nor a hand could leave out and the optimiser could not
//! remove. The issue's test: generated ≤ hand for every baseline, in
//! `Fast` and in `Exact` with ranges. It is reported, never asserted. The
//! last row is the pipeline floor (`hand/floor.wgsl`, no lighting): what
//! every baseline's vertex stage and varyings cost without any lighting.
//!
//! ```sh
//! cargo bench -p lightc-runtime --bench instructions
//! ```

mod hand;

use std::path::PathBuf;
use std::process::Command;

use hand::{BASELINES, FLOOR_WGSL, Variant};

/// The SPIR-V optimiser run on both sides.
const SPIRV_OPT: &str = "spirv-opt";

/// `spirv-opt -O` on a module, through temporary files.
fn optimized(name: &str, words: &[u32]) -> Vec<u32> {
    let dir = std::env::temp_dir().join(format!("lightc-instructions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let input: PathBuf = dir.join(format!("{name}.spv"));
    let output: PathBuf = dir.join(format!("{name}.opt.spv"));
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    std::fs::write(&input, bytes).expect("writes the module");
    let status = Command::new(SPIRV_OPT)
        .arg("-O")
        .arg(&input)
        .arg("-o")
        .arg(&output)
        .status()
        .unwrap_or_else(|e| {
            eprintln!("error: cannot run {SPIRV_OPT} ({e}); install spirv-tools");
            std::process::exit(1)
        });
    assert!(status.success(), "{SPIRV_OPT} -O failed on {name}");
    let bytes = std::fs::read(&output).expect("reads the optimised module");
    let _ = std::fs::remove_dir_all(&dir);
    bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

/// The instructions inside the vertex and the fragment entry point's
/// functions, found by their `OpEntryPoint`s.
fn stage_counts(words: &[u32]) -> (usize, usize) {
    const OP_ENTRY_POINT: u32 = 15;
    const OP_FUNCTION: u32 = 54;
    const OP_FUNCTION_END: u32 = 56;
    const VERTEX: u32 = 0;
    const FRAGMENT: u32 = 4;
    let mut models = Vec::new();
    let mut counts: Vec<(u32, usize)> = Vec::new();
    let mut at = 5;
    let mut current: Option<usize> = None;
    while at < words.len() {
        let (length, opcode) = ((words[at] >> 16) as usize, words[at] & 0xffff);
        if length == 0 {
            break;
        }
        match opcode {
            OP_ENTRY_POINT => models.push((words[at + 2], words[at + 1])),
            OP_FUNCTION => {
                counts.push((words[at + 2], 0));
                current = Some(counts.len() - 1);
            }
            _ => {}
        }
        if let Some(k) = current {
            counts[k].1 += 1;
        }
        if opcode == OP_FUNCTION_END {
            current = None;
        }
        at += length;
    }
    let of = |model: u32| -> usize {
        models
            .iter()
            .filter(|&&(_, m)| m == model)
            .filter_map(|&(id, _)| counts.iter().find(|(f, _)| *f == id))
            .map(|&(_, n)| n)
            .sum()
    };
    (of(VERTEX), of(FRAGMENT))
}

fn main() {
    println!(
        "instructions after `{SPIRV_OPT} -O`, inside each entry point (vertex + fragment); \
         hand-written WGSL through naga with lightc's SPIR-V options\n"
    );
    println!("| baseline | shader | vertex | fragment | total | vs hand |");
    println!("|---|---|---:|---:|---:|---:|");
    let mut verdicts = Vec::new();
    for baseline in &BASELINES {
        let hand = stage_counts(&optimized(
            &format!("{}_hand", baseline.name),
            &baseline.hand_spirv(),
        ));
        let hand_total = hand.0 + hand.1;
        println!(
            "| {} | hand-written | {} | {} | {hand_total} | 1.00 |",
            baseline.name, hand.0, hand.1
        );
        for variant in Variant::ALL {
            let compiled = baseline.compile(variant);
            let words = compiled.spirv().expect("lightc writes SPIR-V");
            let counts = stage_counts(&optimized(
                &format!("{}_{:?}_{}", baseline.name, variant.tier, variant.ranges),
                &words,
            ));
            let total = counts.0 + counts.1;
            println!(
                "| {} | lightc {} | {} | {} | {total} | {:.2} |",
                baseline.name,
                variant.label(),
                counts.0,
                counts.1,
                total as f64 / hand_total as f64
            );
            if variant.ranges || variant.tier == lightc::Accuracy::Fast {
                verdicts.push(format!(
                    "{}: lightc {} {total} vs hand {hand_total}: {}",
                    baseline.name,
                    variant.label(),
                    if total <= hand_total {
                        "generated <= hand"
                    } else {
                        "generated > hand"
                    }
                ));
            }
        }
    }
    let floor = stage_counts(&optimized("floor", &hand::spirv_of_wgsl(FLOOR_WGSL)));
    println!(
        "| (all) | pipeline floor (no lighting) | {} | {} | {} | |",
        floor.0,
        floor.1,
        floor.0 + floor.1
    );
    println!("\n{}", verdicts.join("\n"));
}
