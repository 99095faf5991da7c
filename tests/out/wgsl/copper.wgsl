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
    let _e39 = -(varying0_);
    let _e43 = (bitcast<vec3<u32>>(_e39) & vec3(2139095040u));
    let _e54 = (_e39 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e43.x, _e43.y), _e43.z))))));
    let _e63 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e67 = (bitcast<vec3<u32>>(_e63) & vec3(2139095040u));
    let _e78 = (_e63 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e67.x, _e67.y), _e67.z))))));
    let _e82 = (_e78 * inverseSqrt(max(dot(_e78, _e78), 0.000000000000000000000000000000000000011754944f)));
    let _e84 = max(dot(_e22, _e82), 0f);
    let _e88 = (_e82 + (_e54 * inverseSqrt(max(dot(_e54, _e54), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.03825f, 0.0147f, 0.0045f) + ((_e84 * vec3<f32>(0.7038f, 0.27048f, 0.0828f)) + (select(0f, pow(max((dot(_e22, _e88) * inverseSqrt(max(dot(_e88, _e88), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 12.8f), (_e84 > 0f)) * vec3<f32>(0.256777f, 0.137622f, 0.086014f)))), vec3(0f), vec3(1f)), 1f);
}
