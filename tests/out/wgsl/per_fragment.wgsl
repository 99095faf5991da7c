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
    let _e27 = vec3(1f);
    let _e33 = -(varying0_);
    let _e34 = abs(_e33);
    let _e46 = (_e33 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e34.x, _e34.y), _e34.z)) & 2139095040u))));
    let _e50 = (_e46 * inverseSqrt(max(dot(_e46, _e46), 0.000000000000000000000000000000000000011754944f)));
    let _e56 = (vec3<f32>(1f, 2f, 3f) - varying0_);
    let _e57 = abs(_e56);
    let _e62 = max(max(_e57.x, _e57.y), _e57.z);
    let _e69 = (_e56 * bitcast<f32>((2130706432u - (bitcast<u32>(_e62) & 2139095040u))));
    let _e70 = dot(_e69, _e69);
    let _e72 = inverseSqrt(max(_e70, 0.000000000000000000000000000000000000011754944f));
    let _e73 = (_e69 * _e72);
    let _e84 = max(dot(_e20, _e73), 0f);
    let _e86 = (_e73 + _e50);
    let _e103 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e105 = max(dot(_e20, _e103), 0f);
    let _e113 = (_e103 + _e50);
    return vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (((_e70 * _e72) * bitcast<f32>((bitcast<u32>(_e62) & 2139095040u))) * 0.05f))) * ((_e84 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, pow(max((dot(_e20, _e86) * inverseSqrt(max(dot(_e86, _e86), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e84 > 0f)) * _e27)))) + ((_e105 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, pow(max((dot(_e20, _e113) * inverseSqrt(max(dot(_e113, _e113), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e105 > 0f)) * vec3(0.3f)))), vec3(0f), _e27), 1f);
}
