//! Samples and model-views within a scene's declared ranges
//! (`lightc::spec::Ranges`): the inputs the shader was proven exact over,
//! so the GPU check holds it to the interpreter there and nowhere else.
//!
//! Every sample lies in one ball of object space, `B(c, ρ)`, inside the
//! declared position box; every model-view scales within the declared
//! `model_view_scale` and carries `c` to an eye-space point whose ball of
//! radius `s_max ρ` lies inside the declared `eye_distance` shell and
//! `eye_depth` slab. A ball's image is inside that ball, and a ball is
//! convex, so every point of every triangle of samples (not only its
//! vertices) is within the ranges, as the declarations ask. Normals come
//! in threes (the plan's triangles are consecutive samples), each within
//! half the declared `normal_spread` of a common axis, with lengths in
//! `normal_length`. The spec's own model-view comes first where it can
//! see such a ball; else it is left out.

use glam::{DMat3, DMat4, DQuat, DVec3};
use lightc::{Sample, Scene};

use super::Rng;

/// Eye distances and depths used where the scene declares no bound: a
/// view's worth, so the samples stay representative.
const UNDECLARED_FAR: f64 = 8.0;

/// Where the samples and the model-views put them.
struct Region {
    /// The object-space ball's centre and radius.
    centre: DVec3,
    radius: f64,
    /// The singular values the generated model-views take.
    scale: (f64, f64),
    /// Eye distance and depth, each `(lo, hi)`, finite.
    distance: (f64, f64),
    depth: (f64, f64),
    /// Whether the spec's model-view keeps the ball within the ranges.
    own_view: bool,
}

impl Region {
    fn new(scene: &Scene) -> Region {
        let ranges = &scene.ranges;
        let scale = ranges
            .model_view_scale
            .map_or((0.5, 2.0), |[lo, hi]| (lo, hi));
        let depth = ranges.eye_depth.map(|[lo, hi]| (lo, hi));
        let distance = ranges.eye_distance.map(|[lo, hi]| (lo, hi));
        let far = distance
            .map(|d| d.1)
            .or(depth.map(|d| d.1.abs()))
            .unwrap_or(UNDECLARED_FAR);
        let far = if far.is_finite() { far } else { UNDECLARED_FAR };
        let distance = distance.map_or((0.0, far), |(lo, hi)| (lo, hi.min(far.max(lo))));
        let depth = depth.map_or((-far, far), |(lo, hi)| (lo.max(-far), hi.min(far)));
        let (box_centre, half) = match ranges.position {
            Some([lo, hi]) => {
                let (lo, hi) = (DVec3::from(lo), DVec3::from(hi));
                ((lo + hi) / 2.0, ((hi - lo) / 2.0).min_element())
            }
            None => (DVec3::ZERO, 1.0),
        };
        let mut region = Region {
            centre: box_centre,
            radius: half.clamp(0.0, 1.0),
            scale,
            distance,
            depth,
            own_view: false,
        };
        // Shrink the ball until some eye-space centre holds its image.
        let mut rng = Rng(0x4a11_0c47);
        for _ in 0..40 {
            if region.eye_centre(&mut rng, scale.1).is_some() {
                break;
            }
            region.radius /= 2.0;
        }
        region.own_view = region.fits(&scene.model_view);
        if !region.own_view {
            // Another centre in the box may put the ball where the spec's
            // own view sees it within the ranges.
            if let Some([lo, hi]) = ranges.position {
                let margin = DVec3::splat(region.radius);
                let (lo, hi) = (DVec3::from(lo) + margin, DVec3::from(hi) - margin);
                for _ in 0..400 {
                    let c = DVec3::new(
                        rng.range(lo.x, hi.x),
                        rng.range(lo.y, hi.y),
                        rng.range(lo.z, hi.z),
                    );
                    let candidate = Region {
                        centre: c,
                        ..region
                    };
                    if candidate.fits(&scene.model_view) {
                        region = Region {
                            own_view: true,
                            ..candidate
                        };
                        break;
                    }
                }
            }
        }
        region
    }

    /// Whether eye-space point `c` holds a ball of radius `r` within the ranges.
    fn holds(&self, c: DVec3, r: f64) -> bool {
        let length = c.length();
        let depth = -c.z;
        length - r >= self.distance.0
            && length + r <= self.distance.1
            && depth - r >= self.depth.0
            && depth + r <= self.depth.1
    }

    /// A random eye-space centre for a ball of object radius `radius`
    /// under a scale of at most `scale`, if one is found.
    fn eye_centre(&self, rng: &mut Rng, scale: f64) -> Option<DVec3> {
        let r = scale * self.radius * (1.0 + 1e-9);
        for _ in 0..400 {
            let z = -rng.range(self.depth.0 + r, self.depth.1 - r);
            let reach = rng.range(self.distance.0 + r, self.distance.1 - r);
            let side = (reach * reach - z * z).max(0.0).sqrt();
            let angle = rng.range(0.0, std::f64::consts::TAU);
            let c = DVec3::new(side * angle.cos(), side * angle.sin(), z);
            if self.holds(c, r) {
                return Some(c);
            }
        }
        None
    }

    /// Whether `m` scales within the ranges and carries the ball inside them.
    fn fits(&self, m: &[[f64; 4]; 4]) -> bool {
        let m = DMat4::from_cols_array_2d(m);
        let a = DMat3::from_mat4(m);
        let (lo, hi) = singular_values(a);
        let c = m.transform_point3(self.centre);
        lo >= self.scale.0 * (1.0 - 1e-6)
            && hi <= self.scale.1 * (1.0 + 1e-6)
            && self.holds(c, hi * self.radius)
    }
}

/// The least and greatest singular values of `a`: square roots of the
/// eigenvalues of `aᵀa`, from its characteristic polynomial.
fn singular_values(a: DMat3) -> (f64, f64) {
    let g = a.transpose() * a;
    // Eigenvalues of a symmetric 3×3 (Smith's trigonometric method).
    let p1 = g.x_axis.y.powi(2) + g.x_axis.z.powi(2) + g.y_axis.z.powi(2);
    let q = (g.x_axis.x + g.y_axis.y + g.z_axis.z) / 3.0;
    if p1 <= 1e-30 * q * q {
        let e = [g.x_axis.x, g.y_axis.y, g.z_axis.z];
        let lo = e.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = e.iter().copied().fold(0.0, f64::max);
        return (lo.max(0.0).sqrt(), hi.sqrt());
    }
    let p2 =
        (g.x_axis.x - q).powi(2) + (g.y_axis.y - q).powi(2) + (g.z_axis.z - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = (g - DMat3::from_diagonal(DVec3::splat(q))) * (1.0 / p);
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let largest = q + 2.0 * p * phi.cos();
    let smallest = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    (smallest.max(0.0).sqrt(), largest.max(0.0).sqrt())
}

/// `count` samples within the declared ranges (see the module documentation).
pub(super) fn samples(scene: &Scene, count: usize) -> Vec<Sample> {
    let region = Region::new(scene);
    let ranges = &scene.ranges;
    let mut rng = Rng(0x5eed_0f11_6475);
    let (short, long) = ranges
        .normal_length
        .map_or((0.25, 4.0), |[lo, hi]| (lo, hi));
    let half_spread = ranges
        .normal_spread
        .map_or(std::f64::consts::PI, |degrees| (degrees / 2.0).to_radians());
    // The first triples lean along the guards' directions: each light's
    // and the viewer's axis.
    let mut axes: Vec<DVec3> = scene
        .lights
        .iter()
        .map(|l| DVec3::new(l.position[0], l.position[1], l.position[2]))
        .filter(|v| v.length() > 0.0)
        .map(DVec3::normalize)
        .collect();
    axes.push(DVec3::Z);
    let mut out = Vec::with_capacity(count);
    let mut triple = 0;
    while out.len() < count {
        let axis = axes.get(triple).copied().unwrap_or_else(|| unit(&mut rng));
        triple += 1;
        for _ in 0..3 {
            let offset = loop {
                let d = DVec3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                );
                if d.length_squared() <= 1.0 {
                    break d;
                }
            };
            let position = region.centre + region.radius * offset;
            let direction = within(&mut rng, axis, half_spread);
            let length = rng.range(short, long);
            out.push(Sample {
                position: position.to_array(),
                normal: (direction * length).to_array(),
            });
        }
    }
    out.truncate(count);
    out
}

/// A random unit vector.
fn unit(rng: &mut Rng) -> DVec3 {
    loop {
        let d = DVec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        let l = d.length();
        if l > 1e-2 && l <= 1.0 {
            return d / l;
        }
    }
}

/// A random unit vector within `angle` (radians, up to π) of unit `axis`.
fn within(rng: &mut Rng, axis: DVec3, angle: f64) -> DVec3 {
    let angle = angle.min(std::f64::consts::PI);
    let theta = rng.range(0.0, angle);
    let phi = rng.range(0.0, std::f64::consts::TAU);
    let helper = if axis.x.abs() < 0.9 {
        DVec3::X
    } else {
        DVec3::Y
    };
    let u = axis.cross(helper).normalize();
    let v = axis.cross(u);
    (axis * theta.cos() + (u * phi.cos() + v * phi.sin()) * theta.sin()).normalize()
}

/// `count` model-views within the declared ranges: the spec's own first
/// where it keeps the samples within them, then rotations and scales (a
/// uniform scale on even ones, three on odd ones) carrying the samples'
/// ball to random places within the eye-space ranges.
pub(super) fn model_views(scene: &Scene, count: usize) -> Vec<[[f64; 4]; 4]> {
    let region = Region::new(scene);
    let mut rng = Rng(0x00a1_1fe5);
    let mut out = Vec::with_capacity(count);
    if region.own_view && count > 0 {
        out.push(scene.model_view);
    }
    let (lo, hi) = region.scale;
    let mut k = out.len();
    let mut tries = 0;
    while out.len() < count && tries < 64 * count.max(1) {
        tries += 1;
        let axis = unit(&mut rng);
        let rotation = DQuat::from_axis_angle(axis, rng.range(0.0, std::f64::consts::TAU));
        let scale = if k % 2 == 0 {
            DVec3::splat(rng.range(lo, hi))
        } else {
            DVec3::new(rng.range(lo, hi), rng.range(lo, hi), rng.range(lo, hi))
        };
        let Some(c) = region.eye_centre(&mut rng, scale.max_element()) else {
            continue;
        };
        let m = DMat4::from_translation(c)
            * DMat4::from_scale_rotation_translation(scale, rotation, DVec3::ZERO)
            * DMat4::from_translation(-region.centre);
        let m = m.to_cols_array_2d();
        if region.fits(&m) {
            out.push(m);
            k += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ranged() -> Scene {
        lightc::spec::parse(
            b"Scene(shading: PerFragment, lights: [(position: (2, 3, 4, 1))], ranges: (
                position: ((-2, -2, -2), (2, 2, 2)), normal_length: (0.5, 2),
                normal_spread: 40, model_view_scale: (0.5, 1.5),
                eye_distance: (2, 6), eye_depth: (1.5, 5)))",
            "ranged.ron",
        )
        .unwrap()
    }

    /// Every sample, every point between three consecutive ones, under
    /// every model-view, is within the ranges.
    #[test]
    fn samples_and_views_stay_within_the_ranges() {
        let scene = ranged();
        let samples = samples(&scene, 96);
        let views = model_views(&scene, 6);
        assert_eq!(views.len(), 6);
        for triple in samples.chunks(3) {
            let normals: Vec<DVec3> = triple.iter().map(|s| DVec3::from(s.normal)).collect();
            for n in &normals {
                assert!((0.5..=2.0).contains(&n.length()), "{n}");
            }
            for a in &normals {
                for b in &normals {
                    let cos = a.dot(*b) / (a.length() * b.length());
                    assert!(cos >= 40f64.to_radians().cos() - 1e-12, "{a} {b}");
                }
            }
            for view in &views {
                let m = DMat4::from_cols_array_2d(view);
                let (lo, hi) = singular_values(DMat3::from_mat4(m));
                assert!(lo >= 0.5 * (1.0 - 1e-6) && hi <= 1.5 * (1.0 + 1e-6));
                for (u, v) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.3, 0.3), (0.5, 0.5)] {
                    let p = DVec3::from(triple[0].position) * (1.0 - u - v)
                        + DVec3::from(triple[1].position) * u
                        + DVec3::from(triple[2].position) * v;
                    assert!(p.abs().max_element() <= 2.0);
                    let e = m.transform_point3(p);
                    assert!((2.0..=6.0).contains(&e.length()), "{e}");
                    assert!((1.5..=5.0).contains(&-e.z), "{e}");
                }
            }
        }
    }

    #[test]
    fn singular_values_match_the_scales() {
        let m = DMat3::from_quat(DQuat::from_axis_angle(
            DVec3::new(1.0, 2.0, 3.0).normalize(),
            0.7,
        )) * DMat3::from_diagonal(DVec3::new(0.5, 2.0, 1.25));
        let (lo, hi) = singular_values(m);
        assert!(
            (lo - 0.5).abs() < 1e-9 && (hi - 2.0).abs() < 1e-9,
            "{lo} {hi}"
        );
    }
}
