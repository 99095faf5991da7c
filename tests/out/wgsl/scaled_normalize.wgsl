struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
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
    let _e18 = (bitcast<vec3<u32>>(_e14) & vec3(2139095040u));
    let _e29 = (_e14 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e18.x, _e18.y), _e18.z))))));
    let _e34 = (_e29 * inverseSqrt(max(dot(_e29, _e29), 0.000000000000000000000000000000000000011754944f)));
    let _e43 = vec3(0f);
    let _e56 = max(dot(_e34, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    let _e75 = (_e43 - _e11.xyz);
    let _e79 = (bitcast<vec3<u32>>(_e75) & vec3(2139095040u));
    let _e85 = bitcast<f32>(max(max(_e79.x, _e79.y), _e79.z));
    let _e90 = (_e75 * bitcast<f32>((2130706432u - bitcast<u32>(_e85))));
    let _e91 = dot(_e90, _e90);
    let _e93 = inverseSqrt(max(_e91, 0.000000000000000000000000000000000000011754944f));
    let _e94 = (_e90 * _e93);
    let _e101 = max(dot(_e34, _e94), 0f);
    let _e109 = (_e94 + vec3<f32>(0f, 0f, 1f));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((_e56 * vec3<f32>(0.8f, 0.6f, 0.2f)) + (select(0f, pow(max((dot(_e34, vec3<f32>(0.33333334f, 0.6666667f, 1.6666666f)) * 0.5477226f), 0.000000000000000000000000000000000000011754944f), 30f), (_e56 > 0f)) * vec3(0.7f)))) + ((1f / (1f + (((_e91 * _e93) * _e85) * 0.1f))) * ((_e101 * vec3<f32>(0.32f, 0.24f, 0.08f)) + (select(0f, pow(max((dot(_e34, _e109) * inverseSqrt(max(dot(_e109, _e109), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 30f), (_e101 > 0f)) * vec3(0.28f))))), _e43, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
