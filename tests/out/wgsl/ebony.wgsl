struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    return VertexOutput((_e6 * (_e4 * vec4<f32>(position, 1f))), (_e8 * normal));
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e5 = (bitcast<vec3<u32>>(varying0_) & vec3(2139095040u));
    let _e16 = (varying0_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e5.x, _e5.y), _e5.z))))));
    let _e21 = (_e16 * inverseSqrt(max(dot(_e16, _e16), 0.000000000000000000000000000000000000011754944f)));
    let _e35 = max(dot(_e21, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    return vec4<f32>(clamp(((_e35 * vec3(0.01f)) + (select(0f, pow(max((dot(_e21, vec3<f32>(0.33333334f, 0.6666667f, 1.6666666f)) * 0.5477226f), 0.000000000000000000000000000000000000011754944f), 32f), (_e35 > 0f)) * vec3(0.5f))), vec3(0f), vec3(1f)), 1f);
}
