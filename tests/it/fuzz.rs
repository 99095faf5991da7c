//! The bounded, seeded fuzz slice of the normal suite: structure-aware
//! specs from the documented grammar and byte mutations of `specs/*.ron`,
//! each held to the oracle of `lightc_tests::fuzz` (no panic, no internal
//! error, WGSL and SPIR-V read back by naga's front ends and validated,
//! no NaN and a finite colour at sampled points). The long sweep is
//! `lightc-fuzz` (`fuzz/README.md`); this slice costs about a minute.

use lightc_tests::fuzz::{self, Outcome};
use lightc_tests::random::Rng;

/// Generated and mutated inputs each; fixed seeds, so a failure reproduces.
const GENERATED: usize = 1500;
const MUTATED: usize = 3000;

fn run(inputs: impl Iterator<Item = Vec<u8>>) -> (usize, usize, Vec<String>) {
    let (mut accepted, mut total) = (0, 0);
    let mut failures = Vec::new();
    for bytes in inputs {
        total += 1;
        match fuzz::check(&bytes, false) {
            Ok((Outcome::Accepted { .. }, _)) => accepted += 1,
            Ok((Outcome::Rejected(_), _)) => {}
            Err(finding) => failures.push(format!(
                "{}: {}\n--- input ---\n{}",
                finding.what,
                finding.detail.chars().take(3000).collect::<String>(),
                String::from_utf8_lossy(&bytes)
            )),
        }
    }
    (accepted, total, failures)
}

#[test]
fn generated_specs_pass_the_oracle() {
    let mut rng = Rng::new(0x9e4e_7a7e);
    let (accepted, total, failures) =
        run((0..GENERATED).map(|_| fuzz::generate(&mut rng).into_bytes()));
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // The generator writes valid specs, mostly: the oracle must see many.
    assert!(
        accepted * 10 >= total * 8,
        "only {accepted} of {total} accepted"
    );
    eprintln!("generated: {accepted} of {total} accepted");
}

#[test]
fn mutated_specs_pass_the_oracle() {
    let seeds = lightc_tests::fuzz_seeds();
    let mut rng = Rng::new(0x3a7e_d00d);
    let (accepted, total, failures) = run((0..MUTATED).map(|_| {
        let seed = &seeds[rng.below(seeds.len())];
        fuzz::mutate(seed, &mut rng)
    }));
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    assert!(
        accepted > 0 && accepted < total,
        "{accepted} of {total} accepted"
    );
    eprintln!("mutated: {accepted} of {total} accepted");
}

/// Every finding the fuzzing has made, kept as a regression: each file in
/// `tests/in/fuzz/` is named for what it broke and must now pass.
#[test]
fn fuzz_findings_stay_fixed() {
    let dir = lightc_tests::workspace_root().join("tests/in/fuzz");
    let mut names = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("tests/in/fuzz is readable") {
        let path = entry.expect("entry").path();
        let bytes = std::fs::read(&path).expect("read finding");
        if let Err(finding) = fuzz::check(&bytes, false) {
            panic!("{}: {}: {}", path.display(), finding.what, finding.detail);
        }
        names.push(path);
    }
    assert!(!names.is_empty());
}
