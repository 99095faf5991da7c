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
    let _e27 = -(varying0_);
    let _e28 = abs(_e27);
    let _e40 = (_e27 * bitcast<f32>((2130706432u - (bitcast<u32>(max(max(_e28.x, _e28.y), _e28.z)) & 2139095040u))));
    let _e44 = (_e40 * inverseSqrt(max(dot(_e40, _e40), 0.000000000000000000000000000000000000011754944f)));
    let _e50 = (vec3<f32>(-0.3f, 2.8f, 2f) - varying0_);
    let _e51 = abs(_e50);
    let _e56 = max(max(_e51.x, _e51.y), _e51.z);
    let _e63 = (_e50 * bitcast<f32>((2130706432u - (bitcast<u32>(_e56) & 2139095040u))));
    let _e64 = dot(_e63, _e63);
    let _e66 = inverseSqrt(max(_e64, 0.000000000000000000000000000000000000011754944f));
    let _e67 = (_e63 * _e66);
    let _e73 = ((_e64 * _e66) * bitcast<f32>((bitcast<u32>(_e56) & 2139095040u)));
    let _e79 = max(dot(_e20, _e67), 0f);
    let _e81 = vec3(0.06666667f);
    let _e84 = vec3(0.041666668f);
    let _e85 = (_e67 + _e44);
    let _e103 = (vec3<f32>(-0.1f, 2.8f, 2f) - varying0_);
    let _e104 = abs(_e103);
    let _e109 = max(max(_e104.x, _e104.y), _e104.z);
    let _e116 = (_e103 * bitcast<f32>((2130706432u - (bitcast<u32>(_e109) & 2139095040u))));
    let _e117 = dot(_e116, _e116);
    let _e119 = inverseSqrt(max(_e117, 0.000000000000000000000000000000000000011754944f));
    let _e120 = (_e116 * _e119);
    let _e126 = ((_e117 * _e119) * bitcast<f32>((bitcast<u32>(_e109) & 2139095040u)));
    let _e132 = max(dot(_e20, _e120), 0f);
    let _e134 = (_e120 + _e44);
    let _e152 = (vec3<f32>(0.1f, 2.8f, 2f) - varying0_);
    let _e153 = abs(_e152);
    let _e158 = max(max(_e153.x, _e153.y), _e153.z);
    let _e165 = (_e152 * bitcast<f32>((2130706432u - (bitcast<u32>(_e158) & 2139095040u))));
    let _e166 = dot(_e165, _e165);
    let _e168 = inverseSqrt(max(_e166, 0.000000000000000000000000000000000000011754944f));
    let _e169 = (_e165 * _e168);
    let _e175 = ((_e166 * _e168) * bitcast<f32>((bitcast<u32>(_e158) & 2139095040u)));
    let _e181 = max(dot(_e20, _e169), 0f);
    let _e183 = (_e169 + _e44);
    let _e201 = (vec3<f32>(0.3f, 2.8f, 2f) - varying0_);
    let _e202 = abs(_e201);
    let _e207 = max(max(_e202.x, _e202.y), _e202.z);
    let _e214 = (_e201 * bitcast<f32>((2130706432u - (bitcast<u32>(_e207) & 2139095040u))));
    let _e215 = dot(_e214, _e214);
    let _e217 = inverseSqrt(max(_e215, 0.000000000000000000000000000000000000011754944f));
    let _e218 = (_e214 * _e217);
    let _e224 = ((_e215 * _e217) * bitcast<f32>((bitcast<u32>(_e207) & 2139095040u)));
    let _e230 = max(dot(_e20, _e218), 0f);
    let _e232 = (_e218 + _e44);
    let _e250 = (vec3<f32>(-0.3f, 3f, 2f) - varying0_);
    let _e251 = abs(_e250);
    let _e256 = max(max(_e251.x, _e251.y), _e251.z);
    let _e263 = (_e250 * bitcast<f32>((2130706432u - (bitcast<u32>(_e256) & 2139095040u))));
    let _e264 = dot(_e263, _e263);
    let _e266 = inverseSqrt(max(_e264, 0.000000000000000000000000000000000000011754944f));
    let _e267 = (_e263 * _e266);
    let _e273 = ((_e264 * _e266) * bitcast<f32>((bitcast<u32>(_e256) & 2139095040u)));
    let _e279 = max(dot(_e20, _e267), 0f);
    let _e281 = (_e267 + _e44);
    let _e299 = (vec3<f32>(-0.1f, 3f, 2f) - varying0_);
    let _e300 = abs(_e299);
    let _e305 = max(max(_e300.x, _e300.y), _e300.z);
    let _e312 = (_e299 * bitcast<f32>((2130706432u - (bitcast<u32>(_e305) & 2139095040u))));
    let _e313 = dot(_e312, _e312);
    let _e315 = inverseSqrt(max(_e313, 0.000000000000000000000000000000000000011754944f));
    let _e316 = (_e312 * _e315);
    let _e322 = ((_e313 * _e315) * bitcast<f32>((bitcast<u32>(_e305) & 2139095040u)));
    let _e328 = max(dot(_e20, _e316), 0f);
    let _e330 = (_e316 + _e44);
    let _e348 = (vec3<f32>(0.1f, 3f, 2f) - varying0_);
    let _e349 = abs(_e348);
    let _e354 = max(max(_e349.x, _e349.y), _e349.z);
    let _e361 = (_e348 * bitcast<f32>((2130706432u - (bitcast<u32>(_e354) & 2139095040u))));
    let _e362 = dot(_e361, _e361);
    let _e364 = inverseSqrt(max(_e362, 0.000000000000000000000000000000000000011754944f));
    let _e365 = (_e361 * _e364);
    let _e371 = ((_e362 * _e364) * bitcast<f32>((bitcast<u32>(_e354) & 2139095040u)));
    let _e377 = max(dot(_e20, _e365), 0f);
    let _e379 = (_e365 + _e44);
    let _e397 = (vec3<f32>(0.3f, 3f, 2f) - varying0_);
    let _e398 = abs(_e397);
    let _e403 = max(max(_e398.x, _e398.y), _e398.z);
    let _e410 = (_e397 * bitcast<f32>((2130706432u - (bitcast<u32>(_e403) & 2139095040u))));
    let _e411 = dot(_e410, _e410);
    let _e413 = inverseSqrt(max(_e411, 0.000000000000000000000000000000000000011754944f));
    let _e414 = (_e410 * _e413);
    let _e420 = ((_e411 * _e413) * bitcast<f32>((bitcast<u32>(_e403) & 2139095040u)));
    let _e426 = max(dot(_e20, _e414), 0f);
    let _e428 = (_e414 + _e44);
    let _e446 = (vec3<f32>(-0.3f, 3.2f, 2f) - varying0_);
    let _e447 = abs(_e446);
    let _e452 = max(max(_e447.x, _e447.y), _e447.z);
    let _e459 = (_e446 * bitcast<f32>((2130706432u - (bitcast<u32>(_e452) & 2139095040u))));
    let _e460 = dot(_e459, _e459);
    let _e462 = inverseSqrt(max(_e460, 0.000000000000000000000000000000000000011754944f));
    let _e463 = (_e459 * _e462);
    let _e469 = ((_e460 * _e462) * bitcast<f32>((bitcast<u32>(_e452) & 2139095040u)));
    let _e475 = max(dot(_e20, _e463), 0f);
    let _e477 = (_e463 + _e44);
    let _e495 = (vec3<f32>(-0.1f, 3.2f, 2f) - varying0_);
    let _e496 = abs(_e495);
    let _e501 = max(max(_e496.x, _e496.y), _e496.z);
    let _e508 = (_e495 * bitcast<f32>((2130706432u - (bitcast<u32>(_e501) & 2139095040u))));
    let _e509 = dot(_e508, _e508);
    let _e511 = inverseSqrt(max(_e509, 0.000000000000000000000000000000000000011754944f));
    let _e512 = (_e508 * _e511);
    let _e518 = ((_e509 * _e511) * bitcast<f32>((bitcast<u32>(_e501) & 2139095040u)));
    let _e524 = max(dot(_e20, _e512), 0f);
    let _e526 = (_e512 + _e44);
    let _e544 = (vec3<f32>(0.1f, 3.2f, 2f) - varying0_);
    let _e545 = abs(_e544);
    let _e550 = max(max(_e545.x, _e545.y), _e545.z);
    let _e557 = (_e544 * bitcast<f32>((2130706432u - (bitcast<u32>(_e550) & 2139095040u))));
    let _e558 = dot(_e557, _e557);
    let _e560 = inverseSqrt(max(_e558, 0.000000000000000000000000000000000000011754944f));
    let _e561 = (_e557 * _e560);
    let _e567 = ((_e558 * _e560) * bitcast<f32>((bitcast<u32>(_e550) & 2139095040u)));
    let _e573 = max(dot(_e20, _e561), 0f);
    let _e575 = (_e561 + _e44);
    let _e593 = (vec3<f32>(0.3f, 3.2f, 2f) - varying0_);
    let _e594 = abs(_e593);
    let _e599 = max(max(_e594.x, _e594.y), _e594.z);
    let _e606 = (_e593 * bitcast<f32>((2130706432u - (bitcast<u32>(_e599) & 2139095040u))));
    let _e607 = dot(_e606, _e606);
    let _e609 = inverseSqrt(max(_e607, 0.000000000000000000000000000000000000011754944f));
    let _e610 = (_e606 * _e609);
    let _e616 = ((_e607 * _e609) * bitcast<f32>((bitcast<u32>(_e599) & 2139095040u)));
    let _e622 = max(dot(_e20, _e610), 0f);
    let _e624 = (_e610 + _e44);
    return vec4<f32>(clamp(((((((((((((vec3(0.04f) + ((1f / (1f + (_e73 * (0.02f * _e73)))) * ((_e79 * _e81) + (select(0f, pow(max((dot(_e20, _e85) * inverseSqrt(max(dot(_e85, _e85), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e79 > 0f)) * _e84)))) + ((1f / (1f + (_e126 * (0.02f * _e126)))) * ((_e132 * _e81) + (select(0f, pow(max((dot(_e20, _e134) * inverseSqrt(max(dot(_e134, _e134), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e132 > 0f)) * _e84)))) + ((1f / (1f + (_e175 * (0.02f * _e175)))) * ((_e181 * _e81) + (select(0f, pow(max((dot(_e20, _e183) * inverseSqrt(max(dot(_e183, _e183), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e181 > 0f)) * _e84)))) + ((1f / (1f + (_e224 * (0.02f * _e224)))) * ((_e230 * _e81) + (select(0f, pow(max((dot(_e20, _e232) * inverseSqrt(max(dot(_e232, _e232), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e230 > 0f)) * _e84)))) + ((1f / (1f + (_e273 * (0.02f * _e273)))) * ((_e279 * _e81) + (select(0f, pow(max((dot(_e20, _e281) * inverseSqrt(max(dot(_e281, _e281), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e279 > 0f)) * _e84)))) + ((1f / (1f + (_e322 * (0.02f * _e322)))) * ((_e328 * _e81) + (select(0f, pow(max((dot(_e20, _e330) * inverseSqrt(max(dot(_e330, _e330), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e328 > 0f)) * _e84)))) + ((1f / (1f + (_e371 * (0.02f * _e371)))) * ((_e377 * _e81) + (select(0f, pow(max((dot(_e20, _e379) * inverseSqrt(max(dot(_e379, _e379), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e377 > 0f)) * _e84)))) + ((1f / (1f + (_e420 * (0.02f * _e420)))) * ((_e426 * _e81) + (select(0f, pow(max((dot(_e20, _e428) * inverseSqrt(max(dot(_e428, _e428), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e426 > 0f)) * _e84)))) + ((1f / (1f + (_e469 * (0.02f * _e469)))) * ((_e475 * _e81) + (select(0f, pow(max((dot(_e20, _e477) * inverseSqrt(max(dot(_e477, _e477), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e475 > 0f)) * _e84)))) + ((1f / (1f + (_e518 * (0.02f * _e518)))) * ((_e524 * _e81) + (select(0f, pow(max((dot(_e20, _e526) * inverseSqrt(max(dot(_e526, _e526), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e524 > 0f)) * _e84)))) + ((1f / (1f + (_e567 * (0.02f * _e567)))) * ((_e573 * _e81) + (select(0f, pow(max((dot(_e20, _e575) * inverseSqrt(max(dot(_e575, _e575), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e573 > 0f)) * _e84)))) + ((1f / (1f + (_e616 * (0.02f * _e616)))) * ((_e622 * _e81) + (select(0f, pow(max((dot(_e20, _e624) * inverseSqrt(max(dot(_e624, _e624), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e622 > 0f)) * _e84)))), vec3(0f), vec3(1f)), 1f);
}
