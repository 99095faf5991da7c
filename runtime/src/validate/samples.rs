//! Deterministic samples and model-views for `lightc validate`: spread
//! over the scene, plus the cases the numerical guards exist for; within
//! the scene's declared ranges where it declares any (`ranged.rs`).

use lightc::{Sample, Scene, Surface};

mod ranged;

/// A tiny deterministic generator (SplitMix64), so `validate` checks the
/// same samples on every machine.
pub(super) struct Rng(pub(super) u64);

impl Rng {
    pub(super) fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    pub(super) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// `count` samples for a scene, in object space: positions spread over
/// [−3, 3]³ with non-unit normals, and among the first ones the guards'
/// cases: a vertex at each positional light (with the identity
/// model-view), normals along and against each light direction, and a
/// normal along the viewer's axis.
///
/// A scene with declared ranges gets samples within them instead
/// (`ranged::samples`).
pub fn samples(scene: &Scene, count: usize) -> Vec<Sample> {
    if scene.ranges.any() {
        return ranged::samples(scene, count);
    }
    let mut rng = Rng(0x5eed_0f11_6475);
    let mut out = Vec::with_capacity(count);
    for light in &scene.lights {
        let [x, y, z, w] = light.position;
        if w != 0.0 {
            out.push(Sample {
                position: [x / w, y / w, z / w],
                normal: [0.0, 0.0, 1.0],
            });
        } else {
            out.push(Sample {
                position: [0.5, -0.25, 1.0],
                normal: [x, y, z],
            });
            out.push(Sample {
                position: [-1.0, 0.75, 0.5],
                normal: [-x, -y, -z],
            });
        }
    }
    out.push(Sample {
        position: [0.0, 0.0, 0.0],
        normal: [0.0, 0.0, 1.0],
    });
    out.truncate(count / 4);
    while out.len() < count {
        let position = [
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
        ];
        let length = rng.range(0.25, 4.0);
        let direction = loop {
            let d = [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ];
            let l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if l2 > 1e-4 && l2 <= 1.0 {
                let l = l2.sqrt();
                break [d[0] / l, d[1] / l, d[2] / l];
            }
        };
        out.push(Sample {
            position,
            normal: direction.map(|d| d * length),
        });
    }
    out
}

/// One texture-space frame per sample: a texture coordinate spread over
/// [−1.5, 2.5]² (so that repeat wrapping and negative coordinates are
/// exercised), and a tangent perpendicular to the sample's normal (of
/// length 0.5 to 2, the bitangent sign alternating).
pub fn surfaces(samples: &[Sample]) -> Vec<Surface> {
    let mut rng = Rng(0x7e11_c00d);
    samples
        .iter()
        .enumerate()
        .map(|(k, sample)| {
            let texcoord = [rng.range(-1.5, 2.5), rng.range(-1.5, 2.5)];
            let n = sample.normal;
            let r = [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ];
            // r × n is perpendicular to n; fall back to an axis when it vanishes.
            let mut t = [
                r[1] * n[2] - r[2] * n[1],
                r[2] * n[0] - r[0] * n[2],
                r[0] * n[1] - r[1] * n[0],
            ];
            let mut length = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
            if length < 1e-3 {
                t = [n[1] + n[2], -n[0], -n[0]];
                length = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt().max(1e-300);
            }
            let scale = rng.range(0.5, 2.0) / length;
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            Surface {
                texcoord,
                tangent: [t[0] * scale, t[1] * scale, t[2] * scale, sign],
            }
        })
        .collect()
}

/// `count` model-views: the scene's own first, then it composed with
/// rotations, non-uniform scales and translations, as an animated scene
/// would write them at run time. A scene with declared ranges gets
/// model-views that keep [`samples`]' points within them
/// (`ranged::model_views`).
pub fn model_views(scene: &Scene, count: usize) -> Vec<[[f64; 4]; 4]> {
    use glam::{DMat4, DQuat, DVec3};
    if scene.ranges.any() {
        return ranged::model_views(scene, count);
    }
    let base = DMat4::from_cols_array_2d(&scene.model_view);
    let mut rng = Rng(0x00a1_1fe5);
    let mut out = vec![scene.model_view];
    for k in 1..count {
        let axis = DVec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0) + 1.5,
        )
        .normalize();
        let rotation = DQuat::from_axis_angle(axis, rng.range(0.2, 3.0));
        let scale = if k % 2 == 0 {
            DVec3::splat(rng.range(0.5, 2.0))
        } else {
            DVec3::new(
                rng.range(0.5, 2.0),
                rng.range(0.5, 2.0),
                rng.range(0.5, 2.0),
            )
        };
        let translation = DVec3::new(
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(-4.0, 0.0),
        );
        let m = DMat4::from_scale_rotation_translation(scale, rotation, translation) * base;
        out.push(m.to_cols_array_2d());
    }
    out
}
