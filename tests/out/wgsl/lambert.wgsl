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
    let _e3 = abs(varying1_);
    let _e15 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    let _e20 = (_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f)));
    let _e45 = (vec3<f32>(-2f, 1f, 1f) - varying0_);
    let _e46 = abs(_e45);
    let _e51 = max(max(_e46.x, _e46.y), _e46.z);
    let _e58 = (_e45 * bitcast<f32>((2130706432u - (bitcast<u32>(_e51) & 2139095040u))));
    let _e59 = dot(_e58, _e58);
    let _e61 = inverseSqrt(max(_e59, 0.000000000000000000000000000000000000011754944f));
    return vec4<f32>(clamp(((vec3<f32>(0.02f, 0.03f, 0.02f) + (max(dot(_e20, vec3(0.57735026f)), 0f) * vec3<f32>(0.3f, 0.8f, 0.4f))) + ((1f / (1f + (((_e59 * _e61) * bitcast<f32>((bitcast<u32>(_e51) & 2139095040u))) * 0.1f))) * (max(dot(_e20, (_e58 * _e61)), 0f) * vec3<f32>(0.15f, 0.32f, 0.12f)))), vec3(0f), vec3(1f)), 1f);
}
