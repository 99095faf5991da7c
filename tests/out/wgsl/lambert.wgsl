struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal));
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e6 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e6.x, _e6.y), _e6.z))))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e47 = (vec3<f32>(-2f, 1f, 1f) - varying0_);
    let _e51 = (bitcast<vec3<u32>>(_e47) & vec3(2139095040u));
    let _e57 = bitcast<f32>(max(max(_e51.x, _e51.y), _e51.z));
    let _e62 = (_e47 * bitcast<f32>((2130706432u - bitcast<u32>(_e57))));
    let _e63 = dot(_e62, _e62);
    let _e65 = inverseSqrt(max(_e63, 0.000000000000000000000000000000000000011754944f));
    return vec4<f32>(clamp(((vec3<f32>(0.02f, 0.03f, 0.02f) + (max(dot(_e22, vec3(0.57735026f)), 0f) * vec3<f32>(0.3f, 0.8f, 0.4f))) + ((1f / (1f + (((_e63 * _e65) * _e57) * 0.1f))) * (max(dot(_e22, (_e62 * _e65)), 0f) * vec3<f32>(0.15f, 0.32f, 0.12f)))), vec3(0f), vec3(1f)), 1f);
}
