// spotlight.ron written by hand the way a graphics programmer would: one
// spotlight with linear attenuation and an ambient part, Blinn-Phong with
// the infinite viewer, shininess 32, the material as constants. Same ABI
// as lightc's output, so one pipeline setup runs both; the gpu_throughput
// bench checks that it draws the same colours.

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

// GL's scene ambient 0.2 times the material's ambient 0.1.
const GLOBAL_AMBIENT = vec3<f32>(0.02, 0.02, 0.02);
const AMBIENT = vec3<f32>(0.1, 0.1, 0.1);
const DIFFUSE = vec3<f32>(0.6, 0.6, 0.7);
const SPECULAR = vec3<f32>(0.8, 0.8, 0.8);
const SHININESS = 32.0;
// The spotlight: at (0, 0.5, 1), pointing along (0, -0.1, -1) (normalised
// here), a 15 degree cutoff (its cosine) and exponent 8; attenuated by
// 1 / (1 + 0.2 d); ambient 0.05, white diffuse and specular.
const LIGHT_POSITION = vec3<f32>(0.0, 0.5, 1.0);
const LIGHT_AMBIENT = vec3<f32>(0.05, 0.05, 0.05);
const SPOT_DIRECTION = vec3<f32>(0.0, -0.09950372, -0.99503719);
const SPOT_COS_CUTOFF = 0.96592583;
const SPOT_EXPONENT = 8.0;
const LINEAR_ATTENUATION = 0.2;
// The infinite viewer looks along -z.
const TO_VIEWER = vec3<f32>(0.0, 0.0, 1.0);

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = normalize(in.eye_normal);
    let to_light = LIGHT_POSITION - in.eye_position;
    let d = length(to_light);
    let l = to_light / d;
    let attenuation = 1.0 / (1.0 + LINEAR_ATTENUATION * d);
    let spot_cos = dot(-l, SPOT_DIRECTION);
    var spot = 0.0;
    if spot_cos >= SPOT_COS_CUTOFF {
        spot = pow(spot_cos, SPOT_EXPONENT);
    }
    let n_dot_l = max(dot(n, l), 0.0);
    var highlight = 0.0;
    if n_dot_l > 0.0 {
        let h = normalize(l + TO_VIEWER);
        highlight = pow(max(dot(n, h), 0.0), SHININESS);
    }
    let lit = LIGHT_AMBIENT * AMBIENT + n_dot_l * DIFFUSE + highlight * SPECULAR;
    let color = GLOBAL_AMBIENT + attenuation * spot * lit;
    return vec4<f32>(clamp(color, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}
