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
    let _e30 = vec3(0.01f);
    let _e31 = -(varying0_);
    let _e35 = (bitcast<vec3<u32>>(_e31) & vec3(2139095040u));
    let _e46 = (_e31 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e35.x, _e35.y), _e35.z))))));
    let _e57 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e61 = (bitcast<vec3<u32>>(_e57) & vec3(2139095040u));
    let _e67 = bitcast<f32>(max(max(_e61.x, _e61.y), _e61.z));
    let _e72 = (_e57 * bitcast<f32>((2130706432u - bitcast<u32>(_e67))));
    let _e73 = dot(_e72, _e72);
    let _e75 = inverseSqrt(max(_e73, 0.000000000000000000000000000000000000011754944f));
    let _e76 = (_e72 * _e75);
    let _e78 = ((_e73 * _e75) * _e67);
    let _e90 = dot(_e76, vec3<f32>(-0f, 0.70710677f, 0.70710677f));
    let _e97 = max(dot(_e22, _e76), 0f);
    let _e106 = (_e76 + (_e46 * inverseSqrt(max(dot(_e46, _e46), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((_e30 + (((1f / (1f + (_e78 * (0.1f + (0.02f * _e78))))) * select(0f, pow(max(_e90, 0.8660254f), 8f), (_e90 >= 0.8660254f))) * ((_e30 + (_e97 * vec3<f32>(0.6f, 0.57f, 0.56f))) + (select(0f, pow(max((dot(_e22, _e106) * inverseSqrt(max(dot(_e106, _e106), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e97 > 0f)) * vec3(0.8f))))), vec3(0f), vec3(1f)), 1f);
}
