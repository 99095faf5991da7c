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
    let _e50 = (vec3<f32>(-1.3125f, 2f, -2f) - varying0_);
    let _e51 = abs(_e50);
    let _e56 = max(max(_e51.x, _e51.y), _e51.z);
    let _e63 = (_e50 * bitcast<f32>((2130706432u - (bitcast<u32>(_e56) & 2139095040u))));
    let _e64 = dot(_e63, _e63);
    let _e66 = inverseSqrt(max(_e64, 0.000000000000000000000000000000000000011754944f));
    let _e67 = (_e63 * _e66);
    let _e78 = max(dot(_e20, _e67), 0f);
    let _e82 = vec3<f32>(0.0375f, 0.059375f, 0.07875f);
    let _e87 = vec3<f32>(0.075f, 0.07125f, 0.0675f);
    let _e88 = (_e67 + _e44);
    let _e106 = (vec3<f32>(-0.9375f, 2f, -2f) - varying0_);
    let _e107 = abs(_e106);
    let _e112 = max(max(_e107.x, _e107.y), _e107.z);
    let _e119 = (_e106 * bitcast<f32>((2130706432u - (bitcast<u32>(_e112) & 2139095040u))));
    let _e120 = dot(_e119, _e119);
    let _e122 = inverseSqrt(max(_e120, 0.000000000000000000000000000000000000011754944f));
    let _e123 = (_e119 * _e122);
    let _e134 = max(dot(_e20, _e123), 0f);
    let _e136 = (_e123 + _e44);
    let _e154 = (vec3<f32>(-0.5625f, 2f, -2f) - varying0_);
    let _e155 = abs(_e154);
    let _e160 = max(max(_e155.x, _e155.y), _e155.z);
    let _e167 = (_e154 * bitcast<f32>((2130706432u - (bitcast<u32>(_e160) & 2139095040u))));
    let _e168 = dot(_e167, _e167);
    let _e170 = inverseSqrt(max(_e168, 0.000000000000000000000000000000000000011754944f));
    let _e171 = (_e167 * _e170);
    let _e182 = max(dot(_e20, _e171), 0f);
    let _e184 = (_e171 + _e44);
    let _e202 = (vec3<f32>(-0.1875f, 2f, -2f) - varying0_);
    let _e203 = abs(_e202);
    let _e208 = max(max(_e203.x, _e203.y), _e203.z);
    let _e215 = (_e202 * bitcast<f32>((2130706432u - (bitcast<u32>(_e208) & 2139095040u))));
    let _e216 = dot(_e215, _e215);
    let _e218 = inverseSqrt(max(_e216, 0.000000000000000000000000000000000000011754944f));
    let _e219 = (_e215 * _e218);
    let _e230 = max(dot(_e20, _e219), 0f);
    let _e232 = (_e219 + _e44);
    let _e250 = (vec3<f32>(0.1875f, 2f, -2f) - varying0_);
    let _e251 = abs(_e250);
    let _e256 = max(max(_e251.x, _e251.y), _e251.z);
    let _e263 = (_e250 * bitcast<f32>((2130706432u - (bitcast<u32>(_e256) & 2139095040u))));
    let _e264 = dot(_e263, _e263);
    let _e266 = inverseSqrt(max(_e264, 0.000000000000000000000000000000000000011754944f));
    let _e267 = (_e263 * _e266);
    let _e278 = max(dot(_e20, _e267), 0f);
    let _e280 = (_e267 + _e44);
    let _e298 = (vec3<f32>(0.5625f, 2f, -2f) - varying0_);
    let _e299 = abs(_e298);
    let _e304 = max(max(_e299.x, _e299.y), _e299.z);
    let _e311 = (_e298 * bitcast<f32>((2130706432u - (bitcast<u32>(_e304) & 2139095040u))));
    let _e312 = dot(_e311, _e311);
    let _e314 = inverseSqrt(max(_e312, 0.000000000000000000000000000000000000011754944f));
    let _e315 = (_e311 * _e314);
    let _e326 = max(dot(_e20, _e315), 0f);
    let _e328 = (_e315 + _e44);
    let _e346 = (vec3<f32>(0.9375f, 2f, -2f) - varying0_);
    let _e347 = abs(_e346);
    let _e352 = max(max(_e347.x, _e347.y), _e347.z);
    let _e359 = (_e346 * bitcast<f32>((2130706432u - (bitcast<u32>(_e352) & 2139095040u))));
    let _e360 = dot(_e359, _e359);
    let _e362 = inverseSqrt(max(_e360, 0.000000000000000000000000000000000000011754944f));
    let _e363 = (_e359 * _e362);
    let _e374 = max(dot(_e20, _e363), 0f);
    let _e376 = (_e363 + _e44);
    let _e394 = (vec3<f32>(1.3125f, 2f, -2f) - varying0_);
    let _e395 = abs(_e394);
    let _e400 = max(max(_e395.x, _e395.y), _e395.z);
    let _e407 = (_e394 * bitcast<f32>((2130706432u - (bitcast<u32>(_e400) & 2139095040u))));
    let _e408 = dot(_e407, _e407);
    let _e410 = inverseSqrt(max(_e408, 0.000000000000000000000000000000000000011754944f));
    let _e411 = (_e407 * _e410);
    let _e422 = max(dot(_e20, _e411), 0f);
    let _e424 = (_e411 + _e44);
    return vec4<f32>(clamp(((((((((vec3(0.04f) + ((1f / (1f + (((_e64 * _e66) * bitcast<f32>((bitcast<u32>(_e56) & 2139095040u))) * 0.1f))) * ((_e78 * _e82) + (select(0f, pow(max((dot(_e20, _e88) * inverseSqrt(max(dot(_e88, _e88), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e78 > 0f)) * _e87)))) + ((1f / (1f + (((_e120 * _e122) * bitcast<f32>((bitcast<u32>(_e112) & 2139095040u))) * 0.1f))) * ((_e134 * _e82) + (select(0f, pow(max((dot(_e20, _e136) * inverseSqrt(max(dot(_e136, _e136), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e134 > 0f)) * _e87)))) + ((1f / (1f + (((_e168 * _e170) * bitcast<f32>((bitcast<u32>(_e160) & 2139095040u))) * 0.1f))) * ((_e182 * _e82) + (select(0f, pow(max((dot(_e20, _e184) * inverseSqrt(max(dot(_e184, _e184), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e182 > 0f)) * _e87)))) + ((1f / (1f + (((_e216 * _e218) * bitcast<f32>((bitcast<u32>(_e208) & 2139095040u))) * 0.1f))) * ((_e230 * _e82) + (select(0f, pow(max((dot(_e20, _e232) * inverseSqrt(max(dot(_e232, _e232), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e230 > 0f)) * _e87)))) + ((1f / (1f + (((_e264 * _e266) * bitcast<f32>((bitcast<u32>(_e256) & 2139095040u))) * 0.1f))) * ((_e278 * _e82) + (select(0f, pow(max((dot(_e20, _e280) * inverseSqrt(max(dot(_e280, _e280), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e278 > 0f)) * _e87)))) + ((1f / (1f + (((_e312 * _e314) * bitcast<f32>((bitcast<u32>(_e304) & 2139095040u))) * 0.1f))) * ((_e326 * _e82) + (select(0f, pow(max((dot(_e20, _e328) * inverseSqrt(max(dot(_e328, _e328), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e326 > 0f)) * _e87)))) + ((1f / (1f + (((_e360 * _e362) * bitcast<f32>((bitcast<u32>(_e352) & 2139095040u))) * 0.1f))) * ((_e374 * _e82) + (select(0f, pow(max((dot(_e20, _e376) * inverseSqrt(max(dot(_e376, _e376), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e374 > 0f)) * _e87)))) + ((1f / (1f + (((_e408 * _e410) * bitcast<f32>((bitcast<u32>(_e400) & 2139095040u))) * 0.1f))) * ((_e422 * _e82) + (select(0f, pow(max((dot(_e20, _e424) * inverseSqrt(max(dot(_e424, _e424), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e422 > 0f)) * _e87)))), vec3(0f), vec3(1f)), 1f);
}
