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
    let _e47 = (_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f)));
    let _e51 = (vec3(2f) - _e13);
    let _e55 = (bitcast<vec3<u32>>(_e51) & vec3(2139095040u));
    let _e61 = bitcast<f32>(max(max(_e55.x, _e55.y), _e55.z));
    let _e66 = (_e51 * bitcast<f32>((2130706432u - bitcast<u32>(_e61))));
    let _e67 = dot(_e66, _e66);
    let _e69 = inverseSqrt(max(_e67, 0.000000000000000000000000000000000000011754944f));
    let _e70 = (_e66 * _e69);
    let _e72 = ((_e67 * _e69) * _e61);
    let _e78 = max(dot(_e14, _e70), 0f);
    let _e98 = max(dot(_e14, vec3<f32>(-0.6666667f, 0.6666667f, 0.33333334f)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (_e72 * (0.02f * _e72)))) * ((_e78 * vec3<f32>(0.6f, 0.3f, 0.6f)) + (select(0f, pow(max(dot(reflect(-(_e70), _e14), _e47), 0.000000000000000000000000000000000000011754944f), 20f), (_e78 > 0f)) * vec3(0.9f))))) + ((_e98 * vec3<f32>(0.18f, 0.09f, 0.18f)) + (select(0f, pow(max(dot(reflect(vec3<f32>(0.6666667f, -0.6666667f, -0.33333334f), _e14), _e47), 0.000000000000000000000000000000000000011754944f), 20f), (_e98 > 0f)) * vec3(0.54f)))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
