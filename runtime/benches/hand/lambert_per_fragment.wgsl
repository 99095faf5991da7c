// lambert_per_fragment.ron (specs/lambert.ron) written by hand the way a
// graphics programmer would: diffuse only, a white directional light and a
// positional one with linear attenuation, the material as constants. Same
// ABI as lightc's output, so one pipeline setup runs both; the
// gpu_throughput bench checks that it draws the same colours.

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

// GL's scene ambient 0.2 times the material's ambient.
const GLOBAL_AMBIENT = vec3<f32>(0.02, 0.03, 0.02);
const DIFFUSE = vec3<f32>(0.3, 0.8, 0.4);
// Light 0: directional, towards (1, 1, 1), white.
const TO_LIGHT_0 = vec3<f32>(1.0, 1.0, 1.0);
// Light 1: at (-2, 1, 1), diffuse (0.5, 0.4, 0.3), attenuated by 1 / (1 + 0.1 d).
const LIGHT_1_POSITION = vec3<f32>(-2.0, 1.0, 1.0);
const LIGHT_1_DIFFUSE = vec3<f32>(0.5, 0.4, 0.3);
const LIGHT_1_LINEAR_ATTENUATION = 0.1;

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = normalize(in.eye_normal);
    let l0 = normalize(TO_LIGHT_0);
    let to_light_1 = LIGHT_1_POSITION - in.eye_position;
    let d1 = length(to_light_1);
    let l1 = to_light_1 / d1;
    let attenuation_1 = 1.0 / (1.0 + LIGHT_1_LINEAR_ATTENUATION * d1);
    let color = GLOBAL_AMBIENT
        + max(dot(n, l0), 0.0) * DIFFUSE
        + attenuation_1 * max(dot(n, l1), 0.0) * (LIGHT_1_DIFFUSE * DIFFUSE);
    return vec4<f32>(clamp(color, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}
