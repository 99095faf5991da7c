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
    let _e28 = abs(_e27);
    let _e40 = (_e27 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e28.x, _e28.y), _e28.z)) & 2139095040u))));
    let _e53 = (vec3<f32>(1.5f, 2f, 2.5f) - _e13);
    let _e54 = abs(_e53);
    let _e59 = max(max(_e54.x, _e54.y), _e54.z);
    let _e66 = (_e53 * bitcast<f32>((2130706432u - (bitcast<u32>(_e59) & 2139095040u))));
    let _e67 = dot(_e66, _e66);
    let _e69 = inverseSqrt(max(_e67, 0.000000000000000000000000000000000000011754944f));
    let _e70 = (_e66 * _e69);
    let _e76 = ((_e67 * _e69) * bitcast<f32>((bitcast<u32>(_e59) & 2139095040u)));
    let _e85 = max(dot(_e14, _e70), 0f);
    let _e90 = (_e70 + (_e40 * inverseSqrt(max(dot(_e40, _e40), 0.000000000000000000000000000000000000011754944f))));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((1f / (0.5f + (_e76 * (0.2f + (0.05f * _e76))))) * ((vec3(0.02f) + (_e85 * vec3<f32>(0.7f, 0.5f, 0.3f))) + (select(0f, pow(max((dot(_e14, _e90) * inverseSqrt(max(dot(_e90, _e90), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 64f), (_e85 > 0f)) * vec3(0.9f))))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
