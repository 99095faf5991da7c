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
    let _e3 = abs(varying1_);
    let _e15 = (varying1_ * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    let _e25 = vec3<f16>((_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f))));
    let _e29 = -(varying0_);
    let _e30 = abs(_e29);
    let _e42 = (_e29 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e30.x, _e30.y), _e30.z)) & 2139095040u))));
    let _e47 = vec3<f16>((_e42 * inverseSqrt(max(dot(_e42, _e42), 0.000000000000000000000000000000000000011754944f))));
    let _e53 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e54 = abs(_e53);
    let _e59 = max(max(_e54.x, _e54.y), _e54.z);
    let _e66 = (_e53 * bitcast<f32>((2130706432u - (bitcast<u32>(_e59) & 2139095040u))));
    let _e67 = dot(_e66, _e66);
    let _e69 = inverseSqrt(max(_e67, 0.000000000000000000000000000000000000011754944f));
    let _e80 = vec3<f16>((_e66 * _e69));
    let _e85 = dot(_e80, vec3<f16>(-0h, 0.70703125h, 0.70703125h));
    let _e96 = max(dot(_e25, _e80), 0h);
    let _e105 = (_e80 + _e47);
    let _e112 = max((dot(_e25, _e105) * inverseSqrt(max(dot(_e105, _e105), 0.000061035156h))), 0h);
    let _e127 = vec3<f16>(-0.6665039h, 0.33325195h, 0.6665039h);
    let _e129 = max(dot(_e25, _e127), 0h);
    let _e138 = (_e127 + _e47);
    let _e144 = max((dot(_e25, _e138) * inverseSqrt(max(dot(_e138, _e138), 0.000061035156h))), 0h);
    return vec4<f32>(clamp(((vec3(0.01f) + (((1f / (1f + (((_e67 * _e69) * bitcast<f32>((bitcast<u32>(_e59) & 2139095040u))) * 0.1f))) * f32(select(0h, select(0h, pow(_e85, 8h), (_e85 > 0h)), (_e85 >= 0.7661133h)))) * ((f32(_e96) * vec3<f32>(0.6f, 0.4275f, 0.24f)) + (f32(select(0h, select(0h, pow(_e112, 48h), (_e112 > 0h)), (_e96 > 0h))) * vec3(0.9f))))) + ((f32(_e129) * vec3<f32>(0.12f, 0.09f, 0.09f)) + (f32(select(0h, select(0h, pow(_e144, 48h), (_e144 > 0h)), (_e129 > 0h))) * vec3(0.27f)))), vec3(0f), vec3(1f)), 1f);
}
