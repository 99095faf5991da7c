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
    let _e29 = -(varying0_);
    let _e33 = (bitcast<vec3<u32>>(_e29) & vec3(2139095040u));
    let _e44 = (_e29 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e33.x, _e33.y), _e33.z))))));
    let _e48 = (_e44 * inverseSqrt(max(dot(_e44, _e44), 0.000000000000000000000000000000000000011754944f)));
    let _e54 = (vec3<f32>(-1.3125f, 2f, -2f) - varying0_);
    let _e58 = (bitcast<vec3<u32>>(_e54) & vec3(2139095040u));
    let _e64 = bitcast<f32>(max(max(_e58.x, _e58.y), _e58.z));
    let _e69 = (_e54 * bitcast<f32>((2130706432u - bitcast<u32>(_e64))));
    let _e70 = dot(_e69, _e69);
    let _e72 = inverseSqrt(max(_e70, 0.000000000000000000000000000000000000011754944f));
    let _e73 = (_e69 * _e72);
    let _e80 = max(dot(_e22, _e73), 0f);
    let _e84 = vec3<f32>(0.0375f, 0.059375f, 0.07875f);
    let _e89 = vec3<f32>(0.075f, 0.07125f, 0.0675f);
    let _e90 = (_e73 + _e48);
    let _e108 = (vec3<f32>(-0.9375f, 2f, -2f) - varying0_);
    let _e112 = (bitcast<vec3<u32>>(_e108) & vec3(2139095040u));
    let _e118 = bitcast<f32>(max(max(_e112.x, _e112.y), _e112.z));
    let _e123 = (_e108 * bitcast<f32>((2130706432u - bitcast<u32>(_e118))));
    let _e124 = dot(_e123, _e123);
    let _e126 = inverseSqrt(max(_e124, 0.000000000000000000000000000000000000011754944f));
    let _e127 = (_e123 * _e126);
    let _e134 = max(dot(_e22, _e127), 0f);
    let _e136 = (_e127 + _e48);
    let _e154 = (vec3<f32>(-0.5625f, 2f, -2f) - varying0_);
    let _e158 = (bitcast<vec3<u32>>(_e154) & vec3(2139095040u));
    let _e164 = bitcast<f32>(max(max(_e158.x, _e158.y), _e158.z));
    let _e169 = (_e154 * bitcast<f32>((2130706432u - bitcast<u32>(_e164))));
    let _e170 = dot(_e169, _e169);
    let _e172 = inverseSqrt(max(_e170, 0.000000000000000000000000000000000000011754944f));
    let _e173 = (_e169 * _e172);
    let _e180 = max(dot(_e22, _e173), 0f);
    let _e182 = (_e173 + _e48);
    let _e200 = (vec3<f32>(-0.1875f, 2f, -2f) - varying0_);
    let _e204 = (bitcast<vec3<u32>>(_e200) & vec3(2139095040u));
    let _e210 = bitcast<f32>(max(max(_e204.x, _e204.y), _e204.z));
    let _e215 = (_e200 * bitcast<f32>((2130706432u - bitcast<u32>(_e210))));
    let _e216 = dot(_e215, _e215);
    let _e218 = inverseSqrt(max(_e216, 0.000000000000000000000000000000000000011754944f));
    let _e219 = (_e215 * _e218);
    let _e226 = max(dot(_e22, _e219), 0f);
    let _e228 = (_e219 + _e48);
    let _e246 = (vec3<f32>(0.1875f, 2f, -2f) - varying0_);
    let _e250 = (bitcast<vec3<u32>>(_e246) & vec3(2139095040u));
    let _e256 = bitcast<f32>(max(max(_e250.x, _e250.y), _e250.z));
    let _e261 = (_e246 * bitcast<f32>((2130706432u - bitcast<u32>(_e256))));
    let _e262 = dot(_e261, _e261);
    let _e264 = inverseSqrt(max(_e262, 0.000000000000000000000000000000000000011754944f));
    let _e265 = (_e261 * _e264);
    let _e272 = max(dot(_e22, _e265), 0f);
    let _e274 = (_e265 + _e48);
    let _e292 = (vec3<f32>(0.5625f, 2f, -2f) - varying0_);
    let _e296 = (bitcast<vec3<u32>>(_e292) & vec3(2139095040u));
    let _e302 = bitcast<f32>(max(max(_e296.x, _e296.y), _e296.z));
    let _e307 = (_e292 * bitcast<f32>((2130706432u - bitcast<u32>(_e302))));
    let _e308 = dot(_e307, _e307);
    let _e310 = inverseSqrt(max(_e308, 0.000000000000000000000000000000000000011754944f));
    let _e311 = (_e307 * _e310);
    let _e318 = max(dot(_e22, _e311), 0f);
    let _e320 = (_e311 + _e48);
    let _e338 = (vec3<f32>(0.9375f, 2f, -2f) - varying0_);
    let _e342 = (bitcast<vec3<u32>>(_e338) & vec3(2139095040u));
    let _e348 = bitcast<f32>(max(max(_e342.x, _e342.y), _e342.z));
    let _e353 = (_e338 * bitcast<f32>((2130706432u - bitcast<u32>(_e348))));
    let _e354 = dot(_e353, _e353);
    let _e356 = inverseSqrt(max(_e354, 0.000000000000000000000000000000000000011754944f));
    let _e357 = (_e353 * _e356);
    let _e364 = max(dot(_e22, _e357), 0f);
    let _e366 = (_e357 + _e48);
    let _e384 = (vec3<f32>(1.3125f, 2f, -2f) - varying0_);
    let _e388 = (bitcast<vec3<u32>>(_e384) & vec3(2139095040u));
    let _e394 = bitcast<f32>(max(max(_e388.x, _e388.y), _e388.z));
    let _e399 = (_e384 * bitcast<f32>((2130706432u - bitcast<u32>(_e394))));
    let _e400 = dot(_e399, _e399);
    let _e402 = inverseSqrt(max(_e400, 0.000000000000000000000000000000000000011754944f));
    let _e403 = (_e399 * _e402);
    let _e410 = max(dot(_e22, _e403), 0f);
    let _e412 = (_e403 + _e48);
    return vec4<f32>(clamp(((((((((vec3(0.04f) + ((1f / (1f + (((_e70 * _e72) * _e64) * 0.1f))) * ((_e80 * _e84) + (select(0f, pow(max((dot(_e22, _e90) * inverseSqrt(max(dot(_e90, _e90), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e80 > 0f)) * _e89)))) + ((1f / (1f + (((_e124 * _e126) * _e118) * 0.1f))) * ((_e134 * _e84) + (select(0f, pow(max((dot(_e22, _e136) * inverseSqrt(max(dot(_e136, _e136), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e134 > 0f)) * _e89)))) + ((1f / (1f + (((_e170 * _e172) * _e164) * 0.1f))) * ((_e180 * _e84) + (select(0f, pow(max((dot(_e22, _e182) * inverseSqrt(max(dot(_e182, _e182), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e180 > 0f)) * _e89)))) + ((1f / (1f + (((_e216 * _e218) * _e210) * 0.1f))) * ((_e226 * _e84) + (select(0f, pow(max((dot(_e22, _e228) * inverseSqrt(max(dot(_e228, _e228), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e226 > 0f)) * _e89)))) + ((1f / (1f + (((_e262 * _e264) * _e256) * 0.1f))) * ((_e272 * _e84) + (select(0f, pow(max((dot(_e22, _e274) * inverseSqrt(max(dot(_e274, _e274), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e272 > 0f)) * _e89)))) + ((1f / (1f + (((_e308 * _e310) * _e302) * 0.1f))) * ((_e318 * _e84) + (select(0f, pow(max((dot(_e22, _e320) * inverseSqrt(max(dot(_e320, _e320), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e318 > 0f)) * _e89)))) + ((1f / (1f + (((_e354 * _e356) * _e348) * 0.1f))) * ((_e364 * _e84) + (select(0f, pow(max((dot(_e22, _e366) * inverseSqrt(max(dot(_e366, _e366), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e364 > 0f)) * _e89)))) + ((1f / (1f + (((_e400 * _e402) * _e394) * 0.1f))) * ((_e410 * _e84) + (select(0f, pow(max((dot(_e22, _e412) * inverseSqrt(max(dot(_e412, _e412), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e410 > 0f)) * _e89)))), vec3(0f), vec3(1f)), 1f);
}
