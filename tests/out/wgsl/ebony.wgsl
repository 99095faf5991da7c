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
    let _e2 = abs(varying0_);
    let _e14 = (varying0_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e2.x, _e2.y), _e2.z)) & 2139095040u))));
    let _e19 = (_e14 * inverseSqrt(max(dot(_e14, _e14), 0.000000000000000000000000000000000000011754944f)));
    let _e33 = max(dot(_e19, vec3<f32>(0.33333334f, 0.6666667f, 0.6666667f)), 0f);
    return vec4<f32>(clamp(((_e33 * vec3(0.01f)) + (select(0f, pow(max((dot(_e19, vec3<f32>(0.33333334f, 0.6666667f, 1.6666666f)) * 0.5477226f), 0.000000000000000000000000000000000000011754944f), 32f), (_e33 > 0f)) * vec3(0.5f))), vec3(0f), vec3(1f)), 1f);
}
