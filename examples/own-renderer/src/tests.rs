//! The example against lightc: the PNG's pixels at known spheres against
//! the interpreter, within the 8-bit rounding, and the validation samples
//! drawn through this example's own shader, held to the GPU check's bounds.

use super::*;
use glam::DVec3;
use lightc::abi::{Form, Slot, VertexFormat};
use lightc_runtime::{Attribute, Backend, Devices, Plan, PlanOptions, Source, UserShader};

const SPEC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/own_renderer.ron");

fn module() -> lightc::Compiled {
    let options = lightc::Options {
        form: Form::Module,
        ..lightc::Options::default()
    };
    lightc::compile_file(SPEC, &options).unwrap()
}

/// The render as the PNG file `main` writes holds it (written, then read
/// back), or `None` (said) when there is no adapter and
/// `LIGHTC_SKIP_GPU=1` asks to skip.
fn rendered(mesh: &Mesh) -> Option<Image> {
    let image = match render(mesh, &uniforms()) {
        Err(Error::NoAdapter) if std::env::var("LIGHTC_SKIP_GPU").as_deref() == Ok("1") => {
            eprintln!("skipped: no adapter, and LIGHTC_SKIP_GPU=1");
            return None;
        }
        other => other.unwrap().0,
    };
    let path = std::env::temp_dir().join(format!("own-renderer-{}.png", std::process::id()));
    image.write_png(&path).unwrap();
    let decoded = read_png(&path);
    std::fs::remove_file(&path).unwrap();
    assert_eq!(
        decoded.rgba, image.rgba,
        "the PNG holds the rendered pixels"
    );
    Some(decoded)
}

/// An 8-bit RGBA PNG's pixels.
fn read_png(path: &std::path::Path) -> Image {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut rgba = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut rgba).unwrap();
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight)
    );
    rgba.truncate(info.buffer_size());
    Image {
        width: info.width,
        height: info.height,
        rgba,
    }
}

/// Where the ray from the eye through pixel `(x, y)`'s centre first meets
/// the front of `mesh` under `model_view`: the triangle's three vertex
/// indices and the hit's barycentrics, which are what perspective-correct
/// interpolation gives the pixel.
fn hit(mesh: &Mesh, model_view: glam::DMat4, x: u32, y: u32) -> Option<([usize; 3], [f64; 3])> {
    let ndc = |p: u32| (f64::from(p) + 0.5) / f64::from(SIZE) * 2.0 - 1.0;
    let inverse = projection().as_dmat4().inverse();
    let near = inverse * glam::DVec4::new(ndc(x), -ndc(y), 0.0, 1.0);
    let direction = (near.truncate() / near.w).normalize();
    let eye = |i: u32| {
        let p = mesh.vertices[i as usize].position.map(f64::from);
        model_view.transform_point3(DVec3::from(p))
    };
    let mut best: Option<(f64, [usize; 3], [f64; 3])> = None;
    for t in mesh.indices.chunks_exact(3) {
        let (a, b, c) = (eye(t[0]), eye(t[1]), eye(t[2]));
        let (e1, e2) = (b - a, c - a);
        if e1.cross(e2).dot(direction) >= 0.0 {
            continue; // a back face, culled
        }
        let p = direction.cross(e2);
        let det = e1.dot(p);
        let s = -a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = direction.dot(q) / det;
        let distance = e2.dot(q) / det;
        if u < 0.0 || v < 0.0 || u + v > 1.0 || distance <= 0.0 {
            continue;
        }
        if best.is_none_or(|(d, _, _)| distance < d) {
            let indices = [t[0] as usize, t[1] as usize, t[2] as usize];
            best = Some((distance, indices, [1.0 - u - v, u, v]));
        }
    }
    best.map(|(_, indices, b)| (indices, b))
}

/// Each sphere's centre pixel, moved to a neighbour whose texture
/// coordinate lies at least a twentieth of a texel from the checker's
/// edges (where the nearest texel could go either way), is within one
/// 8-bit step of the interpreter's colour at the surface point the pixel
/// shows.
#[test]
fn pixels_at_known_spheres_match_the_interpreter() {
    let mesh = sphere(32, 64);
    let Some(image) = rendered(&mesh) else { return };
    let compiled = module();
    let [tw, th] = lighting::DIFFUSE_MAP_SIZE.map(f64::from);
    let mut checked = 0;
    let mut worst = 0u8;
    for (k, instance) in instances().iter().enumerate() {
        let model = Mat4::from_cols_array_2d(&instance.model);
        let model_view = (view() * model).as_dmat4();
        let centre = projection().as_dmat4() * model_view * glam::DVec4::W;
        let to_pixel = |c: f64| ((c / centre.w + 1.0) / 2.0 * f64::from(SIZE)) as i64;
        let (cx, cy) = (to_pixel(centre.x), i64::from(SIZE) - 1 - to_pixel(centre.y));
        let mut uniforms = compiled.default_uniforms();
        uniforms.set_model_view(model_view.to_cols_array_2d());
        // The render's only runtime parameter: light 0 where `uniforms()` puts it.
        assert_eq!(compiled.params().len(), 1);
        uniforms.params[0] = light().as_dvec4().to_array();
        let mut found = None;
        'search: for dy in -3..=3 {
            for dx in -3..=3 {
                let (x, y) = ((cx + dx) as u32, (cy + dy) as u32);
                let Some((v, b)) = hit(&mesh, model_view, x, y) else {
                    continue;
                };
                let lerp = |f: &dyn Fn(&Vertex) -> Vec<f32>| -> Vec<f64> {
                    let values: Vec<Vec<f32>> = v.iter().map(|&i| f(&mesh.vertices[i])).collect();
                    (0..values[0].len())
                        .map(|c| (0..3).map(|j| b[j] * f64::from(values[j][c])).sum())
                        .collect()
                };
                let uv = lerp(&|v| v.uv.to_vec());
                let edge = |t: f64| (t - t.round()).abs();
                if edge(uv[0] * tw) < 0.05 || edge(uv[1] * th) < 0.05 {
                    continue;
                }
                let p = lerp(&|v| v.position.to_vec());
                let n = lerp(&|v| v.normal.to_vec());
                found = Some((x, y, [p[0], p[1], p[2]], [n[0], n[1], n[2]], [uv[0], uv[1]]));
                break 'search;
            }
        }
        let (x, y, position, normal, texcoord) =
            found.unwrap_or_else(|| panic!("sphere {k}: no pixel near ({cx}, {cy}) to check"));
        let sample = lightc::Sample { position, normal };
        let surface = lightc::Surface {
            texcoord,
            ..lightc::Surface::default()
        };
        let want = compiled.eval_at(
            &sample,
            &surface,
            lightc::Face::Front,
            lightc::Precision::F32,
            &uniforms,
        );
        let want = want.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
        let got = image.pixel(x, y);
        assert_ne!(got, BACKGROUND, "sphere {k}: ({x}, {y}) is background");
        for c in 0..4 {
            let difference = got[c].abs_diff(want[c]);
            worst = worst.max(difference);
            assert!(
                difference <= 1,
                "sphere {k} at ({x}, {y}): the PNG has {got:?}, the interpreter {want:?}"
            );
        }
        checked += 1;
    }
    eprintln!(
        "{checked} spheres checked against the interpreter; the largest difference is {worst} in 255"
    );
    assert_eq!(checked, 9);
}

/// The validation samples drawn through this example's own shader (its
/// locations, its instance buffer of identities, its camera at group 0),
/// held to the same bounds as lightc's whole shaders, on Vulkan and GL.
#[test]
fn the_examples_shader_passes_the_gpu_check() {
    let compiled = module();
    let constant = |c: usize, format, location| {
        let mut column = [0.0; 4];
        column[c] = 1.0;
        Attribute {
            source: Source::Constant(column),
            format,
            location,
        }
    };
    let attribute = |source, format, location| Attribute {
        source,
        format,
        location,
    };
    let vertex = vec![
        attribute(Source::Position, VertexFormat::Float32x3, LOCATIONS[0]),
        attribute(Source::Normal, VertexFormat::Float32x3, LOCATIONS[1]),
        attribute(Source::TexCoord, VertexFormat::Float32x2, LOCATIONS[2]),
    ];
    let mut instance: Vec<Attribute> = (0..4)
        .map(|c| constant(c, VertexFormat::Float32x4, INSTANCE_LOCATIONS[c]))
        .collect();
    instance
        .extend((0..3).map(|c| constant(c, VertexFormat::Float32x3, INSTANCE_LOCATIONS[4 + c])));
    let camera = lightc_runtime::Camera {
        slot: Slot {
            group: 0,
            binding: 0,
        },
        size: size_of::<Camera>() as u32,
        view: 0,
        projection: 64,
        normal_matrix: 128,
    };
    let layout = lightc_runtime::validate::module::user_layout(
        &compiled, camera, "vs_main", "fs_main", vertex, instance,
    );
    let user = UserShader {
        wgsl: SHADER.into(),
        layout,
        camera,
    };
    assert_eq!(
        lightc_runtime::validate::module::composed(&compiled, &user).unwrap(),
        source(),
        "the check draws what the example draws"
    );
    let scene = compiled.scene();
    let defaults = compiled.default_uniforms();
    let uniforms: Vec<_> = lightc_runtime::model_views(scene, 3)
        .into_iter()
        .map(|mv| {
            let mut u = defaults.clone();
            u.set_model_view(mv);
            u
        })
        .collect();
    let plan = Plan::new(
        &compiled,
        &lightc_runtime::samples(scene, 128),
        &uniforms,
        PlanOptions::default(),
    );
    let devices = Devices::new();
    for backend in [Backend::Vulkan, Backend::Gl] {
        let report =
            match lightc_runtime::validate_module(&compiled, &plan, &devices, backend, &user) {
                Err(e) if std::env::var("LIGHTC_SKIP_GPU").as_deref() == Ok("1") => {
                    eprintln!("skipped: {e}, and LIGHTC_SKIP_GPU=1");
                    return;
                }
                other => other.unwrap(),
            };
        eprintln!("{}", report.summary());
        assert!(report.passed(), "{}", report.details());
    }
}
