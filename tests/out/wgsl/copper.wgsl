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
    let _e37 = -(varying0_);
    let _e38 = abs(_e37);
    let _e50 = (_e37 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e38.x, _e38.y), _e38.z)) & 2139095040u))));
    let _e59 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e60 = abs(_e59);
    let _e72 = (_e59 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e60.x, _e60.y), _e60.z)) & 2139095040u))));
    let _e76 = (_e72 * inverseSqrt(max(dot(_e72, _e72), 0.000000000000000000000000000000000000011754944f)));
    let _e78 = max(dot(_e20, _e76), 0f);
    let _e82 = (_e76 + (_e50 * inverseSqrt(max(dot(_e50, _e50), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.03825f, 0.0147f, 0.0045f) + ((_e78 * vec3<f32>(0.7038f, 0.27048f, 0.0828f)) + (select(0f, pow(max((dot(_e20, _e82) * inverseSqrt(max(dot(_e82, _e82), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 12.8f), (_e78 > 0f)) * vec3<f32>(0.256777f, 0.137622f, 0.086014f)))), vec3(0f), vec3(1f)), 1f);
}
