struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
    @location(1) varying1_: vec4<f32>,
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
    let _e23 = vec3(0f);
    let _e34 = vec3(1f);
    let _e37 = vec3(0.57735026f);
    let _e39 = max(dot(_e14, _e37), 0f);
    let _e59 = (vec3<f32>(-2f, 0f, -2f) - _e11.xyz);
    let _e63 = (bitcast<vec3<u32>>(_e59) & vec3(2139095040u));
    let _e74 = (_e59 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e63.x, _e63.y), _e63.z))))));
    let _e78 = (_e74 * inverseSqrt(max(dot(_e74, _e74), 0.000000000000000000000000000000000000011754944f)));
    let _e80 = max(dot(_e14, _e78), 0f);
    let _e88 = (_e78 + vec3<f32>(0f, 0f, 1f));
    let _e108 = -(_e14);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3<f32>(0.01f, 0.01f, 0.04f) + ((_e39 * vec3<f32>(0.1f, 0.2f, 0.8f)) + (select(0f, pow(max((dot(_e14, vec3<f32>(0.57735026f, 0.57735026f, 1.5773503f)) * 0.56301624f), 0.000000000000000000000000000000000000011754944f), 40f), (_e39 > 0f)) * vec3(0.8f)))) + ((_e80 * vec3<f32>(0.05f, 0.1f, 0.4f)) + (select(0f, pow(max((dot(_e14, _e88) * inverseSqrt(max(dot(_e88, _e88), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e80 > 0f)) * vec3(0.4f)))), _e23, _e34), 1f), vec4<f32>(clamp(((vec3<f32>(0.04f, 0.02f, 0f) + (max(dot(_e108, _e37), 0f) * vec3<f32>(0.8f, 0.4f, 0.1f))) + (max(dot(_e108, _e78), 0f) * vec3<f32>(0.4f, 0.2f, 0.05f))), _e23, _e34), 0.5f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>, @location(1) varying1_: vec4<f32>, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    return select(varying1_, varying0_, front_facing);
}
