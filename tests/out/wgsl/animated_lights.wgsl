struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
    lights_0_position: vec4<f32>,
    lights_0_diffuse: vec4<f32>,
    lights_1_position: vec4<f32>,
    lights_1_diffuse: vec4<f32>,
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
    let _e20 = (_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f)));
    let _e25 = vec3<f32>(0.6f, 0.6f, 0.65f);
    let _e31 = -(varying0_);
    let _e32 = abs(_e31);
    let _e44 = (_e31 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e32.x, _e32.y), _e32.z)) & 2139095040u))));
    let _e48 = (_e44 * inverseSqrt(max(dot(_e44, _e44), 0.000000000000000000000000000000000000011754944f)));
    let _e51 = transforms.lights_0_position;
    let _e53 = _e51.xyz;
    let _e55 = (_e51.w == 0f);
    let _e59 = ((_e53 / vec3(select(_e51.w, 1f, _e55))) - varying0_);
    let _e60 = abs(_e59);
    let _e65 = max(max(_e60.x, _e60.y), _e60.z);
    let _e72 = (_e59 * bitcast<f32>((2130706432u - (bitcast<u32>(_e65) & 2139095040u))));
    let _e73 = dot(_e72, _e72);
    let _e75 = inverseSqrt(max(_e73, 0.000000000000000000000000000000000000011754944f));
    let _e86 = abs(_e53);
    let _e98 = (_e53 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e86.x, _e86.y), _e86.z)) & 2139095040u))));
    let _e103 = select((_e72 * _e75), (_e98 * inverseSqrt(max(dot(_e98, _e98), 0.000000000000000000000000000000000000011754944f))), _e55);
    let _e106 = max(dot(_e20, _e103), 0f);
    let _e108 = transforms.lights_0_diffuse;
    let _e116 = (_e103 + _e48);
    let _e131 = transforms.lights_1_position;
    let _e132 = _e131.xyz;
    let _e134 = (_e131.w == 0f);
    let _e138 = ((_e132 / vec3(select(_e131.w, 1f, _e134))) - varying0_);
    let _e139 = abs(_e138);
    let _e144 = max(max(_e139.x, _e139.y), _e139.z);
    let _e151 = (_e138 * bitcast<f32>((2130706432u - (bitcast<u32>(_e144) & 2139095040u))));
    let _e152 = dot(_e151, _e151);
    let _e154 = inverseSqrt(max(_e152, 0.000000000000000000000000000000000000011754944f));
    let _e165 = abs(_e132);
    let _e177 = (_e132 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e165.x, _e165.y), _e165.z)) & 2139095040u))));
    let _e182 = select((_e151 * _e154), (_e177 * inverseSqrt(max(dot(_e177, _e177), 0.000000000000000000000000000000000000011754944f))), _e134);
    let _e185 = max(dot(_e20, _e182), 0f);
    let _e187 = transforms.lights_1_diffuse;
    let _e195 = (_e182 + _e48);
    return vec4<f32>(clamp(((vec3(0.04f) + (select((1f / (1f + (((_e73 * _e75) * bitcast<f32>((bitcast<u32>(_e65) & 2139095040u))) * 0.05f))), 1f, _e55) * ((_e106 * (_e25 * _e108.xyz)) + (select(0f, pow(max((dot(_e20, _e116) * inverseSqrt(max(dot(_e116, _e116), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e106 > 0f)) * vec3<f32>(0.8f, 0.64f, 0.48f))))) + (select((1f / (1f + (((_e152 * _e154) * bitcast<f32>((bitcast<u32>(_e144) & 2139095040u))) * 0.05f))), 1f, _e134) * ((_e185 * (_e25 * _e187.xyz)) + (select(0f, pow(max((dot(_e20, _e195) * inverseSqrt(max(dot(_e195, _e195), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e185 > 0f)) * vec3<f32>(0.48f, 0.56f, 0.8f))))), vec3(0f), vec3(1f)), 1f);
}
