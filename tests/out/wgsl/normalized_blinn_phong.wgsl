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
    let _e37 = -(varying0_);
    let _e41 = (bitcast<vec3<u32>>(_e37) & vec3(2139095040u));
    let _e52 = (_e37 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e41.x, _e41.y), _e41.z))))));
    let _e61 = (vec3<f32>(2f, 3f, 4f) - varying0_);
    let _e65 = (bitcast<vec3<u32>>(_e61) & vec3(2139095040u));
    let _e76 = (_e61 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e65.x, _e65.y), _e65.z))))));
    let _e80 = (_e76 * inverseSqrt(max(dot(_e76, _e76), 0.000000000000000000000000000000000000011754944f)));
    let _e82 = max(dot(_e22, _e80), 0f);
    let _e86 = (_e80 + (_e52 * inverseSqrt(max(dot(_e52, _e52), 0.000000000000000000000000000000000000011754944f))));
    return vec4<f32>(clamp((vec3<f32>(0.01f, 0.01f, 0.016f) + ((_e82 * vec3<f32>(0.5f, 0.3f, 0.2f)) + (((_e82 * 6.7708335f) * pow(max((dot(_e22, _e86) * inverseSqrt(max(dot(_e86, _e86), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 48f)) * vec3(0.5f)))), vec3(0f), vec3(1f)), 1f);
}
