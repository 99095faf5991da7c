enable f16;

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
    let _e27 = vec3<f16>((_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f))));
    let _e31 = -(varying0_);
    let _e35 = (bitcast<vec3<u32>>(_e31) & vec3(2139095040u));
    let _e46 = (_e31 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e35.x, _e35.y), _e35.z))))));
    let _e51 = vec3<f16>((_e46 * inverseSqrt(max(dot(_e46, _e46), 0.000000000000000000000000000000000000011754944f))));
    let _e57 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e61 = (bitcast<vec3<u32>>(_e57) & vec3(2139095040u));
    let _e67 = bitcast<f32>(max(max(_e61.x, _e61.y), _e61.z));
    let _e72 = (_e57 * bitcast<f32>((2130706432u - bitcast<u32>(_e67))));
    let _e73 = dot(_e72, _e72);
    let _e75 = inverseSqrt(max(_e73, 0.000000000000000000000000000000000000011754944f));
    let _e82 = vec3<f16>((_e72 * _e75));
    let _e87 = dot(_e82, vec3<f16>(-0h, 0.70703125h, 0.70703125h));
    let _e98 = max(dot(_e27, _e82), 0h);
    let _e107 = (_e82 + _e51);
    let _e114 = max((dot(_e27, _e107) * inverseSqrt(max(dot(_e107, _e107), 0.000061035156h))), 0h);
    let _e129 = vec3<f16>(-0.6665039h, 0.33325195h, 0.6665039h);
    let _e131 = max(dot(_e27, _e129), 0h);
    let _e140 = (_e129 + _e51);
    let _e146 = max((dot(_e27, _e140) * inverseSqrt(max(dot(_e140, _e140), 0.000061035156h))), 0h);
    return vec4<f32>(clamp(((vec3(0.01f) + (((1f / (1f + (((_e73 * _e75) * _e67) * 0.1f))) * f32(select(0h, select(0h, pow(_e87, 8h), (_e87 > 0h)), (_e87 >= 0.7661133h)))) * ((f32(_e98) * vec3<f32>(0.6f, 0.4275f, 0.24f)) + (f32(select(0h, select(0h, pow(_e114, 48h), (_e114 > 0h)), (_e98 > 0h))) * vec3(0.9f))))) + ((f32(_e131) * vec3<f32>(0.12f, 0.09f, 0.09f)) + (f32(select(0h, select(0h, pow(_e146, 48h), (_e146 > 0h)), (_e131 > 0h))) * vec3(0.27f)))), vec3(0f), vec3(1f)), 1f);
}
