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
    let _e6 = (bitcast<vec3<u32>>(varying1_) & vec3(2139095040u));
    let _e17 = (varying1_ * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e6.x, _e6.y), _e6.z))))));
    let _e22 = (_e17 * inverseSqrt(max(dot(_e17, _e17), 0.000000000000000000000000000000000000011754944f)));
    let _e27 = vec3<f32>(0.6f, 0.6f, 0.65f);
    let _e33 = -(varying0_);
    let _e37 = (bitcast<vec3<u32>>(_e33) & vec3(2139095040u));
    let _e48 = (_e33 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e37.x, _e37.y), _e37.z))))));
    let _e52 = (_e48 * inverseSqrt(max(dot(_e48, _e48), 0.000000000000000000000000000000000000011754944f)));
    let _e55 = transforms.lights_0_position;
    let _e57 = _e55.xyz;
    let _e59 = (_e55.w == 0f);
    let _e63 = ((_e57 / vec3(select(_e55.w, 1f, _e59))) - varying0_);
    let _e67 = (bitcast<vec3<u32>>(_e63) & vec3(2139095040u));
    let _e73 = bitcast<f32>(max(max(_e67.x, _e67.y), _e67.z));
    let _e78 = (_e63 * bitcast<f32>((2130706432u - bitcast<u32>(_e73))));
    let _e79 = dot(_e78, _e78);
    let _e81 = inverseSqrt(max(_e79, 0.000000000000000000000000000000000000011754944f));
    let _e91 = (bitcast<vec3<u32>>(_e57) & vec3(2139095040u));
    let _e102 = (_e57 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e91.x, _e91.y), _e91.z))))));
    let _e107 = select((_e78 * _e81), (_e102 * inverseSqrt(max(dot(_e102, _e102), 0.000000000000000000000000000000000000011754944f))), _e59);
    let _e110 = max(dot(_e22, _e107), 0f);
    let _e112 = transforms.lights_0_diffuse;
    let _e120 = (_e107 + _e52);
    let _e135 = transforms.lights_1_position;
    let _e136 = _e135.xyz;
    let _e138 = (_e135.w == 0f);
    let _e142 = ((_e136 / vec3(select(_e135.w, 1f, _e138))) - varying0_);
    let _e146 = (bitcast<vec3<u32>>(_e142) & vec3(2139095040u));
    let _e152 = bitcast<f32>(max(max(_e146.x, _e146.y), _e146.z));
    let _e157 = (_e142 * bitcast<f32>((2130706432u - bitcast<u32>(_e152))));
    let _e158 = dot(_e157, _e157);
    let _e160 = inverseSqrt(max(_e158, 0.000000000000000000000000000000000000011754944f));
    let _e170 = (bitcast<vec3<u32>>(_e136) & vec3(2139095040u));
    let _e181 = (_e136 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e170.x, _e170.y), _e170.z))))));
    let _e186 = select((_e157 * _e160), (_e181 * inverseSqrt(max(dot(_e181, _e181), 0.000000000000000000000000000000000000011754944f))), _e138);
    let _e189 = max(dot(_e22, _e186), 0f);
    let _e191 = transforms.lights_1_diffuse;
    let _e199 = (_e186 + _e52);
    return vec4<f32>(clamp(((vec3(0.04f) + (select((1f / (1f + (((_e79 * _e81) * _e73) * 0.05f))), 1f, _e59) * ((_e110 * (_e27 * _e112.xyz)) + (select(0f, pow(max((dot(_e22, _e120) * inverseSqrt(max(dot(_e120, _e120), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e110 > 0f)) * vec3<f32>(0.8f, 0.64f, 0.48f))))) + (select((1f / (1f + (((_e158 * _e160) * _e152) * 0.05f))), 1f, _e138) * ((_e189 * (_e27 * _e191.xyz)) + (select(0f, pow(max((dot(_e22, _e199) * inverseSqrt(max(dot(_e199, _e199), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e189 > 0f)) * vec3<f32>(0.48f, 0.56f, 0.8f))))), vec3(0f), vec3(1f)), 1f);
}
