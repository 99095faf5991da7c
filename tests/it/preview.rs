//! `lightc preview` on a real driver (WGSL on lavapipe): the picture is the
//! right way up and the right way round, the sphere is round and centred,
//! the far side is hidden, the background is untouched, and the lecture's
//! materials look as the lecture says.
//!
//! The device and its lock are `gpu.rs`'s: one GPU test at a time, and
//! `LIGHTC_SKIP_GPU=1` skips these too.

use lightc::{Options, Scene};
use lightc_runtime::preview::{self, BACKGROUND, Image, PreviewOptions};
use lightc_runtime::{Backend, Target};

/// The side of the test images: small, so a render takes milliseconds.
const SIZE: u32 = 96;

fn scene(ron: &str) -> Scene {
    lightc::spec::parse(ron.as_bytes(), "preview-test.ron").expect("a valid test scene")
}

fn spec(name: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../specs")
        .join(name);
    lightc::spec::load(&path).expect("the spec loads")
}

/// The scene's preview at `size`, or `None` when GPU tests are skipped.
fn render(scene: &Scene, size: u32) -> Option<Image> {
    let devices = crate::gpu::devices()?;
    let gpu = devices.get(Backend::Vulkan).expect("devices() opened it");
    let compiled = lightc_tests::compile(scene, &Options::default()).expect("compiles");
    let options = PreviewOptions {
        size,
        target: Target::Wgsl,
        ..PreviewOptions::default()
    };
    Some(preview::render(&compiled, gpu, &options).expect("renders"))
}

fn luminance(rgb: [u8; 3]) -> f64 {
    0.2126 * f64::from(rgb[0]) + 0.7152 * f64::from(rgb[1]) + 0.0722 * f64::from(rgb[2])
}

/// The pixels the sphere covers (those not left at the background), as
/// `(x, y, rgb)`.
fn disc(image: &Image) -> Vec<(u32, u32, [u8; 3])> {
    let mut out = Vec::new();
    for y in 0..image.height {
        for x in 0..image.width {
            let rgb = image.pixel(x, y);
            if rgb != BACKGROUND {
                out.push((x, y, rgb));
            }
        }
    }
    out
}

/// The mean luminance of the disc's pixels that `keep` selects, by their
/// offset from the image centre (x right, y down).
fn mean_where(image: &Image, keep: impl Fn(f64, f64) -> bool) -> f64 {
    let c = f64::from(image.width) / 2.0;
    let picked: Vec<f64> = disc(image)
        .into_iter()
        .filter(|&(x, y, _)| keep(f64::from(x) + 0.5 - c, f64::from(y) + 0.5 - c))
        .map(|(_, _, rgb)| luminance(rgb))
        .collect();
    assert!(!picked.is_empty());
    picked.iter().sum::<f64>() / picked.len() as f64
}

/// A diffuse-only white sphere lit by one directional light from `dir`.
fn lit_from(dir: [f64; 3]) -> Scene {
    scene(&format!(
        "Scene(front: (diffuse: (0.8, 0.8, 0.8, 1.0)), lights: [(position: ({:?}, {:?}, {:?}, 0.0))])",
        dir[0], dir[1], dir[2]
    ))
}

#[test]
fn preview_light_above_lights_the_top() {
    let Some(image) = render(&lit_from([0.0, 1.0, 0.0]), SIZE) else {
        return;
    };
    let (top, bottom) = (
        mean_where(&image, |_, y| y < 0.0),
        mean_where(&image, |_, y| y > 0.0),
    );
    eprintln!("light at +y: top {top:.1}, bottom {bottom:.1}");
    // The bottom half gets the ambient term only (0.2 · 0.2 of full scale).
    assert!(top > bottom + 60.0, "top {top}, bottom {bottom}");
    assert!(bottom < 12.0, "bottom {bottom}");
}

#[test]
fn preview_light_right_lights_the_right() {
    let Some(image) = render(&lit_from([1.0, 0.0, 0.0]), SIZE) else {
        return;
    };
    let (left, right) = (
        mean_where(&image, |x, _| x < 0.0),
        mean_where(&image, |x, _| x > 0.0),
    );
    eprintln!("light at +x: left {left:.1}, right {right:.1}");
    assert!(right > left + 60.0, "left {left}, right {right}");
}

#[test]
fn preview_gl_defaults_is_a_centred_disc_brightest_in_the_middle() {
    let Some(image) = render(&spec("gl_defaults.ron"), SIZE) else {
        return;
    };
    // Light 0 shines along +z, straight at the viewer: 0.2·0.2 + 0.8 at the
    // centre, falling off symmetrically, with no highlight (no specular).
    let centre = preview::to_8bit(0.84);
    let c = SIZE / 2;
    for (x, y) in [(c, c), (c - 1, c), (c, c - 1), (c - 1, c - 1)] {
        let p = image.pixel(x, y);
        assert!(
            p.iter().all(|&v| v.abs_diff(centre) <= 1),
            "{p:?} at ({x}, {y})"
        );
    }
    let max = disc(&image)
        .iter()
        .map(|&(_, _, rgb)| rgb[0])
        .max()
        .expect("drawn");
    assert!(
        max.abs_diff(centre) <= 1,
        "brightest {max}, centre {centre}"
    );
    for d in [8, 16, 24, 32] {
        let around = [
            image.pixel(c + d, c)[0],
            image.pixel(c - 1 - d, c)[0],
            image.pixel(c, c + d)[0],
            image.pixel(c, c - 1 - d)[0],
        ];
        let (lo, hi) = (around.iter().min().unwrap(), around.iter().max().unwrap());
        assert!(hi - lo <= 2, "not symmetric {d} px out: {around:?}");
        assert!(*hi < centre, "not falling off {d} px out: {around:?}");
    }
}

#[test]
fn preview_background_is_untouched_at_the_corners() {
    let Some(image) = render(&spec("gl_defaults.ron"), SIZE) else {
        return;
    };
    let m = SIZE - 1;
    for (x, y) in [(0, 0), (m, 0), (0, m), (m, m), (4, 4), (m - 4, m - 4)] {
        assert_eq!(image.pixel(x, y), BACKGROUND, "({x}, {y})");
    }
}

#[test]
fn preview_disc_is_round_and_centred() {
    // Pure emission: every covered pixel is white, whatever its normal.
    let scene = scene(
        "Scene(scene_ambient: (0.0, 0.0, 0.0, 1.0), \
         front: (ambient: (0.0, 0.0, 0.0, 1.0), diffuse: (0.0, 0.0, 0.0, 1.0), emission: (1.0, 1.0, 1.0, 1.0)), \
         lights: [])",
    );
    let size = 128;
    let Some(image) = render(&scene, size) else {
        return;
    };
    let covered = disc(&image);
    assert!(covered.iter().all(|&(_, _, rgb)| rgb == [255; 3]));
    let r = preview::disc_radius(size);
    let expected = std::f64::consts::PI * r * r;
    let area = covered.len() as f64;
    let n = area;
    let cx = covered
        .iter()
        .map(|&(x, _, _)| f64::from(x) + 0.5)
        .sum::<f64>()
        / n;
    let cy = covered
        .iter()
        .map(|&(_, y, _)| f64::from(y) + 0.5)
        .sum::<f64>()
        / n;
    let (x0, x1) = (
        covered.iter().map(|p| p.0).min().unwrap(),
        covered.iter().map(|p| p.0).max().unwrap(),
    );
    let (y0, y1) = (
        covered.iter().map(|p| p.1).min().unwrap(),
        covered.iter().map(|p| p.1).max().unwrap(),
    );
    eprintln!(
        "disc: {area} px, π r² = {expected:.1} (r = {r:.2}), centroid ({cx:.2}, {cy:.2}), box {}×{}",
        x1 - x0 + 1,
        y1 - y0 + 1
    );
    assert!(
        (area - expected).abs() / expected < 0.02,
        "area {area}, π r² {expected}"
    );
    let half = f64::from(size) / 2.0;
    assert!((cx - half).abs() < 0.25 && (cy - half).abs() < 0.25);
    assert!(
        (x1 - x0).abs_diff(y1 - y0) <= 1,
        "box {x0}..{x1} × {y0}..{y1}"
    );
    assert!((f64::from(x1 - x0 + 1) - 2.0 * r).abs() <= 2.0);
}

#[test]
fn preview_depth_test_hides_the_far_side() {
    // Two-sided, pure emission: front faces green, back faces red. The far
    // hemisphere's back faces are drawn after the near front faces; only a
    // depth test keeps them hidden.
    let scene = scene(
        "Scene(two_side: true, scene_ambient: (0.0, 0.0, 0.0, 1.0), \
         front: (ambient: (0.0, 0.0, 0.0, 1.0), diffuse: (0.0, 0.0, 0.0, 1.0), emission: (0.0, 1.0, 0.0, 1.0)), \
         back: (ambient: (0.0, 0.0, 0.0, 1.0), diffuse: (0.0, 0.0, 0.0, 1.0), emission: (1.0, 0.0, 0.0, 1.0)), \
         lights: [])",
    );
    let Some(image) = render(&scene, SIZE) else {
        return;
    };
    let covered = disc(&image);
    let red = covered.iter().filter(|&&(_, _, rgb)| rgb[0] > 0).count();
    assert!(covered.len() > 3000);
    assert_eq!(
        red,
        0,
        "{red} of {} pixels show the far side",
        covered.len()
    );
}

/// A material's preview: its brightest pixel (the highlight), the median
/// pixel of the disc by luminance (the body), and the share of the disc
/// brighter than a quarter of full scale.
struct Look {
    highlight: [u8; 3],
    body: [u8; 3],
    bright: f64,
}

fn look(image: &Image) -> Look {
    let mut covered: Vec<[u8; 3]> = disc(image).into_iter().map(|(_, _, rgb)| rgb).collect();
    covered.sort_by(|a, b| luminance(*a).total_cmp(&luminance(*b)));
    let bright = covered.iter().filter(|p| luminance(**p) > 64.0).count();
    Look {
        highlight: *covered.last().expect("drawn"),
        body: covered[covered.len() / 2],
        bright: bright as f64 / covered.len() as f64,
    }
}

#[test]
fn preview_materials_look_as_the_lecture_says() {
    let mut looks = Vec::new();
    for name in ["plastic", "copper", "brass", "ebony"] {
        let Some(image) = render(&spec(&format!("{name}.ron")), 128) else {
            return;
        };
        let l = look(&image);
        eprintln!(
            "{name}: highlight {:?}, body {:?}, bright {:.3}",
            l.highlight, l.body, l.bright
        );
        looks.push(l);
    }
    let [plastic, copper, brass, ebony] = &looks[..] else {
        unreachable!()
    };
    // Plastic: a red body, a highlight in the light's (white) colour: its
    // green and blue, which the body lacks, come from the specular alone.
    assert!(plastic.body[0] > 4 * plastic.body[1].max(plastic.body[2]).max(1));
    assert!(plastic.highlight[1] > 120 && plastic.highlight[2] > 120);
    // Copper: the highlight is tinted by the metal, orange, not white.
    let [r, g, b] = copper.highlight;
    assert!(
        r > g && g > b && f64::from(b) < 0.5 * f64::from(r),
        "copper {:?}",
        copper.highlight
    );
    // Brass: a yellow body and a pale-gold highlight, blue weakest.
    let [r, g, b] = brass.highlight;
    assert!(r >= g && g > b + 10, "brass {:?}", brass.highlight);
    assert!(brass.body[2] < brass.body[1] / 2);
    // Ebony: a near-black body and a neutral highlight on a small part of it.
    assert!(
        ebony.body.iter().all(|&c| c <= 8),
        "ebony body {:?}",
        ebony.body
    );
    let [r, g, b] = ebony.highlight;
    assert!(
        r.abs_diff(g) <= 1 && g.abs_diff(b) <= 1 && r > 100,
        "ebony {:?}",
        ebony.highlight
    );
    assert!(ebony.bright < 0.1, "ebony bright share {}", ebony.bright);
}

#[test]
fn a_textured_sphere_shows_its_checker() {
    // textured.ron's checker is yellow (r > b) and blue (b > r) squares,
    // 8 round the equator and 4 from pole to pole: both colours show, and
    // the same scene without maps has its grey material's hue (the second
    // light is bluish, so r = g ≤ b).
    let textured = spec("textured.ron");
    let Some(image) = render(&textured, SIZE) else {
        return;
    };
    let pixels = disc(&image);
    let r = |c: &[u8; 3]| i32::from(c[0]);
    let b = |c: &[u8; 3]| i32::from(c[2]);
    let yellow = pixels.iter().filter(|(_, _, c)| r(c) > b(c) + 40).count();
    let blue = pixels.iter().filter(|(_, _, c)| b(c) > r(c) + 40).count();
    assert!(
        yellow > pixels.len() / 5 && blue > pixels.len() / 5,
        "{yellow} yellow and {blue} blue of {} pixels",
        pixels.len()
    );
    let plain = Scene {
        textures: Default::default(),
        ..textured
    };
    let image = render(&plain, SIZE).expect("rendered above");
    assert!(
        disc(&image)
            .iter()
            .all(|(_, _, c)| c[0].abs_diff(c[1]) <= 1 && c[0] <= c[2]),
        "an untextured grey sphere has r = g <= b"
    );
}

#[test]
fn a_sphere_with_png_maps_shows_their_image() {
    // tiles.ron's colour map (a PNG) is terracotta (r well above g) and
    // sand (g near r) tiles: both show, in the image's proportions
    // (half each, give or take the joints and the shading), and the
    // joints are dark; without its maps the sphere is its white
    // material's grey (r = g).
    let tiles = spec("tiles.ron");
    let Some(image) = render(&tiles, SIZE) else {
        return;
    };
    let pixels = disc(&image);
    let (r, g) = (|c: &[u8; 3]| i32::from(c[0]), |c: &[u8; 3]| i32::from(c[1]));
    let terracotta = pixels.iter().filter(|(_, _, c)| r(c) > g(c) + 50).count();
    let sand = pixels
        .iter()
        .filter(|(_, _, c)| r(c) > 60 && (r(c) - g(c)).abs() < 35)
        .count();
    let n = pixels.len();
    assert!(
        terracotta > n / 4 && sand > n / 4,
        "{terracotta} terracotta and {sand} sand of {n} pixels"
    );
    let plain = Scene {
        textures: Default::default(),
        ..tiles
    };
    let image = render(&plain, SIZE).expect("rendered above");
    assert!(
        disc(&image)
            .iter()
            .all(|(_, _, c)| c[0].abs_diff(c[1]) <= 1),
        "an untextured white sphere has r = g"
    );
}

/// Renders `name` and the same scene without its maps: the outlines match
/// (a map moves no geometry) and more than a fifth of the disc differs
/// visibly. `None` when there is no adapter (the skip is reported).
fn differs_from_its_unmapped_self(name: &str) -> Option<()> {
    let mapped = spec(name);
    let image = render(&mapped, SIZE)?;
    let plain = Scene {
        textures: Default::default(),
        ..mapped
    };
    let flat = render(&plain, SIZE).expect("rendered above");
    let (a, b) = (disc(&image), disc(&flat));
    assert_eq!(a.len(), b.len(), "{name}");
    let differ = a
        .iter()
        .zip(&b)
        .filter(|((_, _, p), (_, _, q))| (luminance(*p) - luminance(*q)).abs() > 10.0)
        .count();
    assert!(
        differ > a.len() / 5,
        "{name}: {differ} of {} pixels differ",
        a.len()
    );
    Some(())
}

#[test]
fn a_normal_mapped_sphere_is_faceted() {
    // normal_mapped.ron's map tilts alternate squares east and west.
    differs_from_its_unmapped_self("normal_mapped.ron");
}

#[test]
fn a_bumped_sphere_shows_its_bumps() {
    // bumped.ron's height field is a grid of round bumps.
    differs_from_its_unmapped_self("bumped.ron");
}
