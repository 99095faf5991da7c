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
    let _e28 = vec3(0.01f);
    let _e29 = -(varying0_);
    let _e30 = abs(_e29);
    let _e42 = (_e29 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e30.x, _e30.y), _e30.z)) & 2139095040u))));
    let _e53 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e54 = abs(_e53);
    let _e59 = max(max(_e54.x, _e54.y), _e54.z);
    let _e66 = (_e53 * bitcast<f32>((2130706432u - (bitcast<u32>(_e59) & 2139095040u))));
    let _e67 = dot(_e66, _e66);
    let _e69 = inverseSqrt(max(_e67, 0.000000000000000000000000000000000000011754944f));
    let _e70 = (_e66 * _e69);
    let _e76 = ((_e67 * _e69) * bitcast<f32>((bitcast<u32>(_e59) & 2139095040u)));
    let _e88 = dot(_e70, vec3<f32>(-0f, 0.70710677f, 0.70710677f));
    let _e95 = max(dot(_e20, _e70), 0f);
    let _e104 = (_e70 + (_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((_e28 + (((1f / (1f + (_e76 * (0.1f + (0.02f * _e76))))) * select(0f, pow(max(_e88, 0.8660254f), 8f), (_e88 >= 0.8660254f))) * ((_e28 + (_e95 * vec3<f32>(0.6f, 0.57f, 0.56f))) + (select(0f, pow(max((dot(_e20, _e104) * inverseSqrt(max(dot(_e104, _e104), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f), (_e95 > 0f)) * vec3(0.8f))))), vec3(0f), vec3(1f)), 1f);
}
