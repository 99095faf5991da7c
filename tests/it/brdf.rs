//! The lecture's three physical properties of a BRDF, checked for each
//! lighting model (`lightc::brdf`), with the GL models' failures asserted
//! as the documented facts they are.

use lightc::brdf::{self, Brdf, Lobe};
use lightc_tests::random::Rng;

const SHININESS: [f64; 9] = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0];

/// A direction uniform on the upper hemisphere.
fn hemisphere(rng: &mut Rng) -> [f64; 3] {
    let mu = rng.unit();
    let phi = 2.0 * std::f64::consts::PI * rng.unit();
    brdf::direction(mu.acos(), phi)
}

/// A lobe of reflectance 1 in the model's own term (diffuse for Lambert).
fn unit_lobe(model: Brdf, shininess: f64) -> Lobe {
    match model {
        Brdf::Lambert => Lobe {
            diffuse: 1.0,
            specular: 0.0,
            shininess,
        },
        _ => Lobe {
            diffuse: 0.0,
            specular: 1.0,
            shininess,
        },
    }
}

struct Row {
    min_value: f64,
    max_asymmetry: f64,
    max_albedo: f64,
    albedo_error: f64,
}

fn measure(model: Brdf) -> Row {
    let mut rng = Rng::new(0xb7df);
    let (mut min_value, mut max_asymmetry) = (f64::INFINITY, 0.0f64);
    for &m in &SHININESS {
        let lobe = Lobe {
            diffuse: 0.5,
            specular: 0.5,
            shininess: m,
        };
        for _ in 0..2000 {
            let (l, v) = (hemisphere(&mut rng), hemisphere(&mut rng));
            let (f, g) = (model.eval(lobe, l, v), model.eval(lobe, v, l));
            min_value = min_value.min(f);
            max_asymmetry = max_asymmetry.max((f - g).abs() / f.abs().max(1.0));
        }
    }
    let (mut max_albedo, mut albedo_error) = (0.0f64, 0.0f64);
    for &m in &SHININESS {
        for k in 0..12 {
            // 0° to 88°, denser towards grazing.
            let theta = (88.0f64 * (k as f64 / 11.0).sqrt()).to_radians();
            let (a, e) = brdf::albedo(model, unit_lobe(model, m), theta, 192);
            if a > max_albedo {
                (max_albedo, albedo_error) = (a, e);
            }
        }
    }
    Row {
        min_value,
        max_asymmetry,
        max_albedo,
        albedo_error,
    }
}

#[test]
fn brdf_property_table() {
    let mut table = String::from(
        "| model | non-negative (min f) | reciprocal (max |f(l,v) − f(v,l)|) | energy (max albedo ± quadrature) |\n|---|---|---|---|\n",
    );
    for model in Brdf::ALL {
        let row = measure(model);
        let verdict = |ok: bool| if ok { "pass" } else { "FAIL" };
        let nonnegative = row.min_value >= 0.0;
        let reciprocal = row.max_asymmetry <= 1e-12;
        let conserving = row.max_albedo <= 1.0 + row.albedo_error.max(1e-9);
        table.push_str(&format!(
            "| {model:?} | {} ({:.3e}) | {} ({:.3e}) | {} ({:.6} ± {:.1e}) |\n",
            verdict(nonnegative),
            row.min_value,
            verdict(reciprocal),
            row.max_asymmetry,
            verdict(conserving),
            row.max_albedo,
            row.albedo_error,
        ));
        // Every model is non-negative.
        assert!(nonnegative, "{model:?}");
        match model {
            // The physically based ones pass everything.
            Brdf::Lambert | Brdf::NormalizedBlinnPhong => {
                assert!(reciprocal && conserving, "{model:?}: {table}");
            }
            // GL's specular term is not weighted by n·l: its BRDF carries
            // 1/(n·l), which breaks reciprocity, and at m = 0 its lobe
            // reflects 2s, twice what arrives.
            Brdf::BlinnPhong | Brdf::Phong => {
                assert!(!reciprocal, "{model:?} is documented as not reciprocal");
                assert!(
                    !conserving && row.max_albedo > 1.9,
                    "{model:?} is documented as not energy-conserving"
                );
            }
        }
    }
    eprintln!("{table}");
}

#[test]
fn common_normalisation_overshoots_and_ours_does_not() {
    // (m + 8) / (8π) is the usual choice; at normal incidence its lobe
    // reflects more than arrives for m ≥ 1. Ours peaks at exactly 1.
    let lobe = |m| Lobe {
        diffuse: 0.0,
        specular: 1.0,
        shininess: m,
    };
    for m in [1.0, 4.0, 16.0, 64.0] {
        let (ours, err) = brdf::albedo(Brdf::NormalizedBlinnPhong, lobe(m), 0.0, 256);
        let common = ours / brdf::normalization(m) * (m + 8.0) / (8.0 * std::f64::consts::PI);
        assert!(
            (ours - 1.0).abs() <= err.max(1e-9) * 10.0,
            "m = {m}: {ours}"
        );
        assert!(common > 1.01, "m = {m}: (m+8)/(8π) gives {common}");
    }
}
