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
    let _e15 = abs(_e14);
    let _e27 = (_e14 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e15.x, _e15.y), _e15.z)) & 2139095040u))));
    let _e32 = (_e27 * inverseSqrt(max(dot(_e27, _e27), 0.000000000000000000000000000000000000011754944f)));
    let _e41 = vec3(0f);
    let _e54 = max(dot(_e32, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    let _e73 = (_e41 - _e11.xyz);
    let _e74 = abs(_e73);
    let _e79 = max(max(_e74.x, _e74.y), _e74.z);
    let _e86 = (_e73 * bitcast<f32>((2130706432u - (bitcast<u32>(_e79) & 2139095040u))));
    let _e87 = dot(_e86, _e86);
    let _e89 = inverseSqrt(max(_e87, 0.000000000000000000000000000000000000011754944f));
    let _e90 = (_e86 * _e89);
    let _e101 = max(dot(_e32, _e90), 0f);
    let _e109 = (_e90 + vec3<f32>(0f, 0f, 1f));
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((vec3(0.04f) + ((_e54 * vec3<f32>(0.8f, 0.6f, 0.2f)) + (select(0f, pow(max((dot(_e32, vec3<f32>(0.33333334f, 0.6666667f, 1.6666666f)) * 0.5477226f), 0.000000000000000000000000000000000000011754944f), 30f), (_e54 > 0f)) * vec3(0.7f)))) + ((1f / (1f + (((_e87 * _e89) * bitcast<f32>((bitcast<u32>(_e79) & 2139095040u))) * 0.1f))) * ((_e101 * vec3<f32>(0.32f, 0.24f, 0.08f)) + (select(0f, pow(max((dot(_e32, _e109) * inverseSqrt(max(dot(_e109, _e109), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 30f), (_e101 > 0f)) * vec3(0.28f))))), _e41, vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
