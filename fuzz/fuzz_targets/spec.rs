//! spec → compile → every target → WGSL and SPIR-V read back by naga's
//! front ends and validated, the interpreter finite at sampled points: the
//! oracle of `tests/src/fuzz.rs`, driven by libFuzzer.
//!
//! An input whose first byte is even is a spec's text (the rest of it;
//! seed the corpus with `specs/*.ron`, `fuzz/README.md`); an odd first byte
//! makes the rest a seed for the structure-aware generator, so libFuzzer's
//! mutations explore the grammar too.
#![no_main]

// The oracle and the generator, shared with the test suite, which are
// plain source over lightc and naga; `lightc-tests` itself would bring in
// wgpu, which a sanitised fuzz build does not need.
#[allow(dead_code, missing_docs)]
#[path = "../../tests/src/fuzz.rs"]
mod fuzz;
#[allow(dead_code, missing_docs)]
#[path = "../../tests/src/random.rs"]
mod random;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let bytes = if first % 2 == 0 {
        rest.to_vec()
    } else {
        let seed = rest.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
            (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
        });
        fuzz::generate(&mut random::Rng::new(seed)).into_bytes()
    };
    if let Err(finding) = fuzz::check(&bytes, false) {
        panic!(
            "{}: {}\n--- input ---\n{}",
            finding.what,
            finding.detail,
            String::from_utf8_lossy(&bytes)
        );
    }
});
