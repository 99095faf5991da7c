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
    let _e13 = _e11.xyz;
    let _e14 = (_e8 * normal);
    let _e27 = -(_e13);
    let _e31 = (bitcast<vec3<u32>>(_e27) & vec3(2139095040u));
    let _e42 = (_e27 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e31.x, _e31.y), _e31.z))))));
    let _e55 = (vec3<f32>(1.5f, 2f, 2.5f) - _e13);
    let _e59 = (bitcast<vec3<u32>>(_e55) & vec3(2139095040u));
    let _e65 = bitcast<f32>(max(max(_e59.x, _e59.y), _e59.z));
    let _e70 = (_e55 * bitcast<f32>((2130706432u - bitcast<u32>(_e65))));
    let _e71 = dot(_e70, _e70);
    let _e73 = inverseSqrt(max(_e71, 0.000000000000000000000000000000000000011754944f));
    let _e74 = (_e70 * _e73);
    let _e76 = ((_e71 * _e73) * _e65);
    let _e85 = max(dot(_e14, _e74), 0f);
    let _e90 = (_e74 + (_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f))));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((1f / (0.5f + (_e76 * (0.2f + (0.05f * _e76))))) * ((vec3(0.02f) + (_e85 * vec3<f32>(0.7f, 0.5f, 0.3f))) + (select(0f, pow(max((dot(_e14, _e90) * inverseSqrt(max(dot(_e90, _e90), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 64f), (_e85 > 0f)) * vec3(0.9f))))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
