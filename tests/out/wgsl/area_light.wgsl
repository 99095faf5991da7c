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
    let _e20 = (_e15 * inverseSqrt(max(dot(_e15, _e15), 0.000000000000000000000000000000000000011754944f)));
    let _e30 = (vec3<f32>(2.5f, 0.5625f, -2.4375f) - varying0_);
    let _e31 = abs(_e30);
    let _e43 = (_e30 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e31.x, _e31.y), _e31.z)) & 2139095040u))));
    let _e55 = vec3<f32>(0.053125f, 0.053125f, 0.05f);
    let _e62 = (vec3<f32>(2.5f, 0.5625f, -1.8125f) - varying0_);
    let _e63 = abs(_e62);
    let _e75 = (_e62 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e63.x, _e63.y), _e63.z)) & 2139095040u))));
    let _e88 = (vec3<f32>(2.5f, 0.5625f, -1.1875f) - varying0_);
    let _e89 = abs(_e88);
    let _e101 = (_e88 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e89.x, _e89.y), _e89.z)) & 2139095040u))));
    let _e114 = (vec3<f32>(2.5f, 0.5625f, -0.5625f) - varying0_);
    let _e115 = abs(_e114);
    let _e127 = (_e114 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e115.x, _e115.y), _e115.z)) & 2139095040u))));
    let _e140 = (vec3<f32>(2.5f, 1.1875f, -2.4375f) - varying0_);
    let _e141 = abs(_e140);
    let _e153 = (_e140 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e141.x, _e141.y), _e141.z)) & 2139095040u))));
    let _e166 = (vec3<f32>(2.5f, 1.1875f, -1.8125f) - varying0_);
    let _e167 = abs(_e166);
    let _e179 = (_e166 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e167.x, _e167.y), _e167.z)) & 2139095040u))));
    let _e192 = (vec3<f32>(2.5f, 1.1875f, -1.1875f) - varying0_);
    let _e193 = abs(_e192);
    let _e205 = (_e192 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e193.x, _e193.y), _e193.z)) & 2139095040u))));
    let _e218 = (vec3<f32>(2.5f, 1.1875f, -0.5625f) - varying0_);
    let _e219 = abs(_e218);
    let _e231 = (_e218 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e219.x, _e219.y), _e219.z)) & 2139095040u))));
    let _e244 = (vec3<f32>(2.5f, 1.8125f, -2.4375f) - varying0_);
    let _e245 = abs(_e244);
    let _e257 = (_e244 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e245.x, _e245.y), _e245.z)) & 2139095040u))));
    let _e270 = (vec3<f32>(2.5f, 1.8125f, -1.8125f) - varying0_);
    let _e271 = abs(_e270);
    let _e283 = (_e270 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e271.x, _e271.y), _e271.z)) & 2139095040u))));
    let _e296 = (vec3<f32>(2.5f, 1.8125f, -1.1875f) - varying0_);
    let _e297 = abs(_e296);
    let _e309 = (_e296 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e297.x, _e297.y), _e297.z)) & 2139095040u))));
    let _e322 = (vec3<f32>(2.5f, 1.8125f, -0.5625f) - varying0_);
    let _e323 = abs(_e322);
    let _e335 = (_e322 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e323.x, _e323.y), _e323.z)) & 2139095040u))));
    let _e348 = (vec3<f32>(2.5f, 2.4375f, -2.4375f) - varying0_);
    let _e349 = abs(_e348);
    let _e361 = (_e348 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e349.x, _e349.y), _e349.z)) & 2139095040u))));
    let _e374 = (vec3<f32>(2.5f, 2.4375f, -1.8125f) - varying0_);
    let _e375 = abs(_e374);
    let _e387 = (_e374 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e375.x, _e375.y), _e375.z)) & 2139095040u))));
    let _e400 = (vec3<f32>(2.5f, 2.4375f, -1.1875f) - varying0_);
    let _e401 = abs(_e400);
    let _e413 = (_e400 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e401.x, _e401.y), _e401.z)) & 2139095040u))));
    let _e426 = (vec3<f32>(2.5f, 2.4375f, -0.5625f) - varying0_);
    let _e427 = abs(_e426);
    let _e439 = (_e426 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e427.x, _e427.y), _e427.z)) & 2139095040u))));
    return vec4<f32>(clamp(((((((((((((((((vec3(0.005f) + (max(dot(_e20, (_e43 * inverseSqrt(max(dot(_e43, _e43), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e75 * inverseSqrt(max(dot(_e75, _e75), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e101 * inverseSqrt(max(dot(_e101, _e101), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e127 * inverseSqrt(max(dot(_e127, _e127), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e153 * inverseSqrt(max(dot(_e153, _e153), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e179 * inverseSqrt(max(dot(_e179, _e179), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e205 * inverseSqrt(max(dot(_e205, _e205), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e231 * inverseSqrt(max(dot(_e231, _e231), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e257 * inverseSqrt(max(dot(_e257, _e257), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e283 * inverseSqrt(max(dot(_e283, _e283), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e309 * inverseSqrt(max(dot(_e309, _e309), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e335 * inverseSqrt(max(dot(_e335, _e335), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e361 * inverseSqrt(max(dot(_e361, _e361), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e387 * inverseSqrt(max(dot(_e387, _e387), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e413 * inverseSqrt(max(dot(_e413, _e413), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)) + (max(dot(_e20, (_e439 * inverseSqrt(max(dot(_e439, _e439), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e55)), vec3(0f), vec3(1f)), 1f);
}
