// point_light.ron written by hand the way a graphics programmer would:
// one positional light with quadratic attenuation, Blinn-Phong with a
// local viewer, shininess 64, the material as constants. Same ABI as
// lightc's output (the `Transforms` block at group 0 binding 0, position
// and normal at locations 0 and 1, `vs_main` and `fs_main`), so one
// pipeline setup runs both. The gpu_throughput bench checks that it draws
// the same colours.

struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

@group(0) @binding(0)
var<uniform> transforms: Transforms;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye_position: vec3<f32>,
    @location(1) eye_normal: vec3<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let eye = transforms.model_view * vec4<f32>(position, 1.0);
    return VertexOutput(transforms.projection * eye, eye.xyz, transforms.normal_matrix * normal);
}

// GL's default ambient: the scene's 0.2 times the material's 0.2.
const GLOBAL_AMBIENT = vec3<f32>(0.04, 0.04, 0.04);
const DIFFUSE = vec3<f32>(0.75, 0.2, 0.1);
const SPECULAR = vec3<f32>(0.9, 0.9, 0.9);
const SHININESS = 64.0;
// Light 0 at (2, 3, 4) in eye space, white, attenuated by 1 / (1 + 0.01 d²).
const LIGHT_POSITION = vec3<f32>(2.0, 3.0, 4.0);
const QUADRATIC_ATTENUATION = 0.01;

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = normalize(in.eye_normal);
    let to_light = LIGHT_POSITION - in.eye_position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(-in.eye_position);
    let h = normalize(l + v);
    let attenuation = 1.0 / (1.0 + QUADRATIC_ATTENUATION * d * d);
    let n_dot_l = max(dot(n, l), 0.0);
    var highlight = 0.0;
    if n_dot_l > 0.0 {
        highlight = pow(max(dot(n, h), 0.0), SHININESS);
    }
    let color = GLOBAL_AMBIENT + attenuation * (n_dot_l * DIFFUSE + highlight * SPECULAR);
    return vec4<f32>(clamp(color, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}
