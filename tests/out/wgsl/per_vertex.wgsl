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
    let _e21 = vec3(1f);
    let _e27 = -(_e13);
    let _e31 = (bitcast<vec3<u32>>(_e27) & vec3(2139095040u));
    let _e42 = (_e27 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e31.x, _e31.y), _e31.z))))));
    let _e47 = (_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f)));
    let _e53 = (vec3<f32>(1f, 2f, 3f) - _e13);
    let _e57 = (bitcast<vec3<u32>>(_e53) & vec3(2139095040u));
    let _e63 = bitcast<f32>(max(max(_e57.x, _e57.y), _e57.z));
    let _e68 = (_e53 * bitcast<f32>((2130706432u - bitcast<u32>(_e63))));
    let _e69 = dot(_e68, _e68);
    let _e71 = inverseSqrt(max(_e69, 0.000000000000000000000000000000000000011754944f));
    let _e72 = (_e68 * _e71);
    let _e79 = max(dot(_e14, _e72), 0f);
    let _e81 = (_e72 + _e47);
    let _e98 = vec3<f32>(-0.6666667f, 0.33333334f, 0.6666667f);
    let _e100 = max(dot(_e14, _e98), 0f);
    let _e108 = (_e98 + _e47);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (((_e69 * _e71) * _e63) * 0.05f))) * ((_e79 * vec3<f32>(0.2f, 0.5f, 0.3f)) + (select(0f, pow(max((dot(_e14, _e81) * inverseSqrt(max(dot(_e81, _e81), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e79 > 0f)) * _e21)))) + ((_e100 * vec3<f32>(0.04f, 0.1f, 0.09f)) + (select(0f, pow(max((dot(_e14, _e108) * inverseSqrt(max(dot(_e108, _e108), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 96f), (_e100 > 0f)) * vec3(0.3f)))), vec3(0f), _e21), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
