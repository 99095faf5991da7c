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
    let _e45 = (_e40 * inverseSqrt(max(dot(_e40, _e40), 0.000000000000000000000000000000000000011754944f)));
    let _e49 = (vec3(2f) - _e13);
    let _e50 = abs(_e49);
    let _e55 = max(max(_e50.x, _e50.y), _e50.z);
    let _e62 = (_e49 * bitcast<f32>((2130706432u - (bitcast<u32>(_e55) & 2139095040u))));
    let _e63 = dot(_e62, _e62);
    let _e65 = inverseSqrt(max(_e63, 0.000000000000000000000000000000000000011754944f));
    let _e66 = (_e62 * _e65);
    let _e72 = ((_e63 * _e65) * bitcast<f32>((bitcast<u32>(_e55) & 2139095040u)));
    let _e78 = max(dot(_e14, _e66), 0f);
    let _e98 = max(dot(_e14, vec3<f32>(-0.6666667f, 0.6666667f, 0.33333334f)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((1f / (1f + (_e72 * (0.02f * _e72)))) * ((_e78 * vec3<f32>(0.6f, 0.3f, 0.6f)) + (select(0f, pow(max(dot(reflect(-(_e66), _e14), _e45), 0.000000000000000000000000000000000000011754944f), 20f), (_e78 > 0f)) * vec3(0.9f))))) + ((_e98 * vec3<f32>(0.18f, 0.09f, 0.18f)) + (select(0f, pow(max(dot(reflect(vec3<f32>(0.6666667f, -0.6666667f, -0.33333334f), _e14), _e45), 0.000000000000000000000000000000000000011754944f), 20f), (_e98 > 0f)) * vec3(0.54f)))), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
