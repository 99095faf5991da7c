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
    let _e31 = -(_e11.xyz);
    let _e35 = (bitcast<vec3<u32>>(_e31) & vec3(2139095040u));
    let _e46 = (_e31 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e35.x, _e35.y), _e35.z))))));
    let _e55 = vec3<f32>(-0.26726124f, 0.5345225f, 0.80178374f);
    let _e57 = max(dot(_e14, _e55), 0f);
    let _e61 = (_e55 + (_e46 * inverseSqrt(max(dot(_e46, _e46), 0.000000000000000000000000000000000000011754944f))));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3<f32>(0.0658824f, 0.0447058f, 0.0054902f) + ((_e57 * vec3<f32>(0.780392f, 0.568627f, 0.113725f)) + (select(0f, pow(max((dot(_e14, _e61) * inverseSqrt(max(dot(_e61, _e61), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 27.8974f), (_e57 > 0f)) * vec3<f32>(0.992157f, 0.941176f, 0.807843f)))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
