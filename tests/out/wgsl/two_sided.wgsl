struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
    @location(1) varying1_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    let _e14 = (_e8 * normal);
    let _e23 = vec3(0f);
    let _e34 = vec3(1f);
    let _e36 = vec3(0.57735026f);
    let _e38 = max(dot(_e14, _e36), 0f);
    let _e45 = max(dot(_e14, vec3<f32>(0.3250576f, 0.3250576f, 0.88807386f)), 0f);
    let _e58 = (vec3<f32>(-2f, 0f, -2f) - _e11.xyz);
    let _e59 = abs(_e58);
    let _e64 = max(max(_e59.x, _e59.y), _e59.z);
    let _e65 = (_e64 > 0f);
    let _e70 = select(_e23, normalize((_e58 / vec3(select(1f, _e64, _e65)))), _e65);
    let _e72 = max(dot(_e14, _e70), 0f);
    let _e80 = (_e70 + vec3<f32>(0f, 0f, 1f));
    let _e81 = abs(_e80);
    let _e86 = max(max(_e81.x, _e81.y), _e81.z);
    let _e87 = (_e86 > 0f);
    let _e94 = max(dot(_e14, select(_e23, normalize((_e80 / vec3(select(1f, _e86, _e87)))), _e87)), 0f);
    let _e110 = -(_e14);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3<f32>(0.01f, 0.01f, 0.04f) + ((_e38 * vec3<f32>(0.1f, 0.2f, 0.8f)) + (select(0f, select(0f, pow(_e45, 40f), (_e45 > 0f)), (_e38 > 0f)) * vec3(0.8f)))) + ((_e72 * vec3<f32>(0.05f, 0.1f, 0.4f)) + (select(0f, select(0f, pow(_e94, 40f), (_e94 > 0f)), (_e72 > 0f)) * vec3(0.4f)))), _e23, _e34), 1f), vec4<f32>(clamp(((vec3<f32>(0.04f, 0.02f, 0f) + (max(dot(_e110, _e36), 0f) * vec3<f32>(0.8f, 0.4f, 0.1f))) + (max(dot(_e110, _e70), 0f) * vec3<f32>(0.4f, 0.2f, 0.05f))), _e23, _e34), 0.5f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>, @location(1) varying1_: vec4<f32>, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    return select(varying1_, varying0_, front_facing);
}
