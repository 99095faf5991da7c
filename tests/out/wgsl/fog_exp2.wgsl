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
    let _e35 = max(dot(_e14, vec3<f32>(-0.57735026f, 0.57735026f, 0.57735026f)), 0f);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp((vec3(0.04f) + ((_e35 * vec3<f32>(0.2f, 0.6f, 0.3f)) + (select(0f, pow(max((dot(_e14, vec3<f32>(-0.57735026f, 0.57735026f, 1.5773503f)) * 0.56301624f), 0.000000000000000000000000000000000000011754944f), 12f), (_e35 > 0f)) * vec3(0.5f)))), vec3(0f), vec3(1f)), 1f), _e11.xyz);
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e5 = abs(varying1_);
    let _e10 = max(max(_e5.x, _e5.y), _e5.z);
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(_e10) & 2139095040u))));
    let _e18 = dot(_e17, _e17);
    let _e30 = (min(((_e18 * inverseSqrt(max(_e18, 0.000000000000000000000000000000000000011754944f))) * bitcast<f32>((bitcast<u32>(_e10) & 2139095040u))), 340282350000000000000000000000000000000f) * 0.3f);
    let _e37 = vec3(0.9f);
    return vec4<f32>((_e37 + ((varying0_.xyz - _e37) * clamp(exp2(((_e30 * _e30) * -1.442695f)), 0f, 1f))), varying0_.w);
}
