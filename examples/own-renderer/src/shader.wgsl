// The renderer's own shader. Its vertices, instances and camera are its
// own; the lighting is lightc's module, whose text the renderer puts in
// front of this one (`lit_shade`, `lit_normal`, and their bind group 1).

struct Camera {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    // The inverse transpose of the view's upper 3x3, columns padded to 16 bytes.
    normal_matrix: mat3x3<f32>,
}

@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexIn {
    @location(3) position: vec3<f32>,
    @location(4) normal: vec3<f32>,
    @location(5) uv: vec2<f32>,
}

struct Instance {
    @location(8) model_0: vec4<f32>,
    @location(9) model_1: vec4<f32>,
    @location(10) model_2: vec4<f32>,
    @location(11) model_3: vec4<f32>,
    @location(12) normal_0: vec3<f32>,
    @location(13) normal_1: vec3<f32>,
    @location(14) normal_2: vec3<f32>,
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) position_eye: vec3<f32>,
    @location(1) normal_eye: vec3<f32>,
    @location(2) uv: vec2<f32>,
}

@vertex
fn vs_main(v: VertexIn, i: Instance) -> Varyings {
    let model = mat4x4<f32>(i.model_0, i.model_1, i.model_2, i.model_3);
    let model_normal = mat3x3<f32>(i.normal_0, i.normal_1, i.normal_2);
    let eye4 = camera.view * (model * vec4<f32>(v.position, 1.0));
    var out: Varyings;
    out.clip = camera.projection * eye4;
    out.position_eye = eye4.xyz;
    // What lightc's vertex stage does to the normal before it is interpolated.
    out.normal_eye = lit_normal(camera.normal_matrix * (model_normal * v.normal));
    out.uv = v.uv;
    return out;
}

@fragment
fn fs_main(in: Varyings, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    return lit_shade(in.position_eye, in.normal_eye, front_facing, in.uv);
}
