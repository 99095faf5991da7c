struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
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
    let _e14 = (_e8 * normal);
    let _e33 = max(dot(_e14, vec3<f32>(-0.57735026f, 0.57735026f, 0.57735026f)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((_e33 * vec3<f32>(0.2f, 0.6f, 0.3f)) + (select(0f, pow(max((dot(_e14, vec3<f32>(-0.57735026f, 0.57735026f, 1.5773503f)) * 0.56301624f), 0.000000000000000000000000000000000000011754944f), 12f), (_e33 > 0f)) * vec3(0.5f)))), vec3(0f), vec3(1f)), 1f), _e11.xyz);
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e8 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e14 = bitcast<f32>(max(max(_e8.x, _e8.y), _e8.z));
    let _e19 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(_e14))));
    let _e20 = dot(_e19, _e19);
    let _e28 = (min(((_e20 * inverseSqrt(max(_e20, 0.000000000000000000000000000000000000011754944f))) * _e14), 340282350000000000000000000000000000000f) * 0.3f);
    let _e35 = vec3(0.9f);
    return vec4<f32>((_e35 + ((varying0_.xyz - _e35) * clamp(exp2(((_e28 * _e28) * -1.442695f)), 0f, 1f))), varying0_.w);
}
