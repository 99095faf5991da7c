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
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e21 = -(varying0_);
    let _e22 = abs(_e21);
    let _e27 = max(max(_e22.x, _e22.y), _e22.z);
    let _e28 = (_e27 > 0f);
    let _e33 = select(_e16, normalize((_e21 / vec3(select(1f, _e27, _e28)))), _e28);
    let _e39 = (vec3<f32>(-0.3f, 2.8f, 2f) - varying0_);
    let _e40 = abs(_e39);
    let _e45 = max(max(_e40.x, _e40.y), _e40.z);
    let _e46 = (_e45 > 0f);
    let _e49 = (_e39 / vec3(select(1f, _e45, _e46)));
    let _e50 = length(_e49);
    let _e53 = select(_e16, (_e49 / vec3(_e50)), _e46);
    let _e54 = (_e45 * _e50);
    let _e60 = max(dot(_e17, _e53), 0f);
    let _e62 = vec3(0.06666667f);
    let _e65 = vec3(0.041666668f);
    let _e66 = (_e53 + _e33);
    let _e67 = abs(_e66);
    let _e72 = max(max(_e67.x, _e67.y), _e67.z);
    let _e73 = (_e72 > 0f);
    let _e80 = max(dot(_e17, select(_e16, normalize((_e66 / vec3(select(1f, _e72, _e73)))), _e73)), 0f);
    let _e94 = (vec3<f32>(-0.1f, 2.8f, 2f) - varying0_);
    let _e95 = abs(_e94);
    let _e100 = max(max(_e95.x, _e95.y), _e95.z);
    let _e101 = (_e100 > 0f);
    let _e104 = (_e94 / vec3(select(1f, _e100, _e101)));
    let _e105 = length(_e104);
    let _e108 = select(_e16, (_e104 / vec3(_e105)), _e101);
    let _e109 = (_e100 * _e105);
    let _e115 = max(dot(_e17, _e108), 0f);
    let _e117 = (_e108 + _e33);
    let _e118 = abs(_e117);
    let _e123 = max(max(_e118.x, _e118.y), _e118.z);
    let _e124 = (_e123 > 0f);
    let _e131 = max(dot(_e17, select(_e16, normalize((_e117 / vec3(select(1f, _e123, _e124)))), _e124)), 0f);
    let _e145 = (vec3<f32>(0.1f, 2.8f, 2f) - varying0_);
    let _e146 = abs(_e145);
    let _e151 = max(max(_e146.x, _e146.y), _e146.z);
    let _e152 = (_e151 > 0f);
    let _e155 = (_e145 / vec3(select(1f, _e151, _e152)));
    let _e156 = length(_e155);
    let _e159 = select(_e16, (_e155 / vec3(_e156)), _e152);
    let _e160 = (_e151 * _e156);
    let _e166 = max(dot(_e17, _e159), 0f);
    let _e168 = (_e159 + _e33);
    let _e169 = abs(_e168);
    let _e174 = max(max(_e169.x, _e169.y), _e169.z);
    let _e175 = (_e174 > 0f);
    let _e182 = max(dot(_e17, select(_e16, normalize((_e168 / vec3(select(1f, _e174, _e175)))), _e175)), 0f);
    let _e196 = (vec3<f32>(0.3f, 2.8f, 2f) - varying0_);
    let _e197 = abs(_e196);
    let _e202 = max(max(_e197.x, _e197.y), _e197.z);
    let _e203 = (_e202 > 0f);
    let _e206 = (_e196 / vec3(select(1f, _e202, _e203)));
    let _e207 = length(_e206);
    let _e210 = select(_e16, (_e206 / vec3(_e207)), _e203);
    let _e211 = (_e202 * _e207);
    let _e217 = max(dot(_e17, _e210), 0f);
    let _e219 = (_e210 + _e33);
    let _e220 = abs(_e219);
    let _e225 = max(max(_e220.x, _e220.y), _e220.z);
    let _e226 = (_e225 > 0f);
    let _e233 = max(dot(_e17, select(_e16, normalize((_e219 / vec3(select(1f, _e225, _e226)))), _e226)), 0f);
    let _e247 = (vec3<f32>(-0.3f, 3f, 2f) - varying0_);
    let _e248 = abs(_e247);
    let _e253 = max(max(_e248.x, _e248.y), _e248.z);
    let _e254 = (_e253 > 0f);
    let _e257 = (_e247 / vec3(select(1f, _e253, _e254)));
    let _e258 = length(_e257);
    let _e261 = select(_e16, (_e257 / vec3(_e258)), _e254);
    let _e262 = (_e253 * _e258);
    let _e268 = max(dot(_e17, _e261), 0f);
    let _e270 = (_e261 + _e33);
    let _e271 = abs(_e270);
    let _e276 = max(max(_e271.x, _e271.y), _e271.z);
    let _e277 = (_e276 > 0f);
    let _e284 = max(dot(_e17, select(_e16, normalize((_e270 / vec3(select(1f, _e276, _e277)))), _e277)), 0f);
    let _e298 = (vec3<f32>(-0.1f, 3f, 2f) - varying0_);
    let _e299 = abs(_e298);
    let _e304 = max(max(_e299.x, _e299.y), _e299.z);
    let _e305 = (_e304 > 0f);
    let _e308 = (_e298 / vec3(select(1f, _e304, _e305)));
    let _e309 = length(_e308);
    let _e312 = select(_e16, (_e308 / vec3(_e309)), _e305);
    let _e313 = (_e304 * _e309);
    let _e319 = max(dot(_e17, _e312), 0f);
    let _e321 = (_e312 + _e33);
    let _e322 = abs(_e321);
    let _e327 = max(max(_e322.x, _e322.y), _e322.z);
    let _e328 = (_e327 > 0f);
    let _e335 = max(dot(_e17, select(_e16, normalize((_e321 / vec3(select(1f, _e327, _e328)))), _e328)), 0f);
    let _e349 = (vec3<f32>(0.1f, 3f, 2f) - varying0_);
    let _e350 = abs(_e349);
    let _e355 = max(max(_e350.x, _e350.y), _e350.z);
    let _e356 = (_e355 > 0f);
    let _e359 = (_e349 / vec3(select(1f, _e355, _e356)));
    let _e360 = length(_e359);
    let _e363 = select(_e16, (_e359 / vec3(_e360)), _e356);
    let _e364 = (_e355 * _e360);
    let _e370 = max(dot(_e17, _e363), 0f);
    let _e372 = (_e363 + _e33);
    let _e373 = abs(_e372);
    let _e378 = max(max(_e373.x, _e373.y), _e373.z);
    let _e379 = (_e378 > 0f);
    let _e386 = max(dot(_e17, select(_e16, normalize((_e372 / vec3(select(1f, _e378, _e379)))), _e379)), 0f);
    let _e400 = (vec3<f32>(0.3f, 3f, 2f) - varying0_);
    let _e401 = abs(_e400);
    let _e406 = max(max(_e401.x, _e401.y), _e401.z);
    let _e407 = (_e406 > 0f);
    let _e410 = (_e400 / vec3(select(1f, _e406, _e407)));
    let _e411 = length(_e410);
    let _e414 = select(_e16, (_e410 / vec3(_e411)), _e407);
    let _e415 = (_e406 * _e411);
    let _e421 = max(dot(_e17, _e414), 0f);
    let _e423 = (_e414 + _e33);
    let _e424 = abs(_e423);
    let _e429 = max(max(_e424.x, _e424.y), _e424.z);
    let _e430 = (_e429 > 0f);
    let _e437 = max(dot(_e17, select(_e16, normalize((_e423 / vec3(select(1f, _e429, _e430)))), _e430)), 0f);
    let _e451 = (vec3<f32>(-0.3f, 3.2f, 2f) - varying0_);
    let _e452 = abs(_e451);
    let _e457 = max(max(_e452.x, _e452.y), _e452.z);
    let _e458 = (_e457 > 0f);
    let _e461 = (_e451 / vec3(select(1f, _e457, _e458)));
    let _e462 = length(_e461);
    let _e465 = select(_e16, (_e461 / vec3(_e462)), _e458);
    let _e466 = (_e457 * _e462);
    let _e472 = max(dot(_e17, _e465), 0f);
    let _e474 = (_e465 + _e33);
    let _e475 = abs(_e474);
    let _e480 = max(max(_e475.x, _e475.y), _e475.z);
    let _e481 = (_e480 > 0f);
    let _e488 = max(dot(_e17, select(_e16, normalize((_e474 / vec3(select(1f, _e480, _e481)))), _e481)), 0f);
    let _e502 = (vec3<f32>(-0.1f, 3.2f, 2f) - varying0_);
    let _e503 = abs(_e502);
    let _e508 = max(max(_e503.x, _e503.y), _e503.z);
    let _e509 = (_e508 > 0f);
    let _e512 = (_e502 / vec3(select(1f, _e508, _e509)));
    let _e513 = length(_e512);
    let _e516 = select(_e16, (_e512 / vec3(_e513)), _e509);
    let _e517 = (_e508 * _e513);
    let _e523 = max(dot(_e17, _e516), 0f);
    let _e525 = (_e516 + _e33);
    let _e526 = abs(_e525);
    let _e531 = max(max(_e526.x, _e526.y), _e526.z);
    let _e532 = (_e531 > 0f);
    let _e539 = max(dot(_e17, select(_e16, normalize((_e525 / vec3(select(1f, _e531, _e532)))), _e532)), 0f);
    let _e553 = (vec3<f32>(0.1f, 3.2f, 2f) - varying0_);
    let _e554 = abs(_e553);
    let _e559 = max(max(_e554.x, _e554.y), _e554.z);
    let _e560 = (_e559 > 0f);
    let _e563 = (_e553 / vec3(select(1f, _e559, _e560)));
    let _e564 = length(_e563);
    let _e567 = select(_e16, (_e563 / vec3(_e564)), _e560);
    let _e568 = (_e559 * _e564);
    let _e574 = max(dot(_e17, _e567), 0f);
    let _e576 = (_e567 + _e33);
    let _e577 = abs(_e576);
    let _e582 = max(max(_e577.x, _e577.y), _e577.z);
    let _e583 = (_e582 > 0f);
    let _e590 = max(dot(_e17, select(_e16, normalize((_e576 / vec3(select(1f, _e582, _e583)))), _e583)), 0f);
    let _e604 = (vec3<f32>(0.3f, 3.2f, 2f) - varying0_);
    let _e605 = abs(_e604);
    let _e610 = max(max(_e605.x, _e605.y), _e605.z);
    let _e611 = (_e610 > 0f);
    let _e614 = (_e604 / vec3(select(1f, _e610, _e611)));
    let _e615 = length(_e614);
    let _e618 = select(_e16, (_e614 / vec3(_e615)), _e611);
    let _e619 = (_e610 * _e615);
    let _e625 = max(dot(_e17, _e618), 0f);
    let _e627 = (_e618 + _e33);
    let _e628 = abs(_e627);
    let _e633 = max(max(_e628.x, _e628.y), _e628.z);
    let _e634 = (_e633 > 0f);
    let _e641 = max(dot(_e17, select(_e16, normalize((_e627 / vec3(select(1f, _e633, _e634)))), _e634)), 0f);
    return vec4<f32>(clamp(((((((((((((vec3(0.04f) + ((1f / (1f + (_e54 * (0.02f * _e54)))) * ((_e60 * _e62) + (select(0f, select(0f, pow(_e80, 16f), (_e80 > 0f)), (_e60 > 0f)) * _e65)))) + ((1f / (1f + (_e109 * (0.02f * _e109)))) * ((_e115 * _e62) + (select(0f, select(0f, pow(_e131, 16f), (_e131 > 0f)), (_e115 > 0f)) * _e65)))) + ((1f / (1f + (_e160 * (0.02f * _e160)))) * ((_e166 * _e62) + (select(0f, select(0f, pow(_e182, 16f), (_e182 > 0f)), (_e166 > 0f)) * _e65)))) + ((1f / (1f + (_e211 * (0.02f * _e211)))) * ((_e217 * _e62) + (select(0f, select(0f, pow(_e233, 16f), (_e233 > 0f)), (_e217 > 0f)) * _e65)))) + ((1f / (1f + (_e262 * (0.02f * _e262)))) * ((_e268 * _e62) + (select(0f, select(0f, pow(_e284, 16f), (_e284 > 0f)), (_e268 > 0f)) * _e65)))) + ((1f / (1f + (_e313 * (0.02f * _e313)))) * ((_e319 * _e62) + (select(0f, select(0f, pow(_e335, 16f), (_e335 > 0f)), (_e319 > 0f)) * _e65)))) + ((1f / (1f + (_e364 * (0.02f * _e364)))) * ((_e370 * _e62) + (select(0f, select(0f, pow(_e386, 16f), (_e386 > 0f)), (_e370 > 0f)) * _e65)))) + ((1f / (1f + (_e415 * (0.02f * _e415)))) * ((_e421 * _e62) + (select(0f, select(0f, pow(_e437, 16f), (_e437 > 0f)), (_e421 > 0f)) * _e65)))) + ((1f / (1f + (_e466 * (0.02f * _e466)))) * ((_e472 * _e62) + (select(0f, select(0f, pow(_e488, 16f), (_e488 > 0f)), (_e472 > 0f)) * _e65)))) + ((1f / (1f + (_e517 * (0.02f * _e517)))) * ((_e523 * _e62) + (select(0f, select(0f, pow(_e539, 16f), (_e539 > 0f)), (_e523 > 0f)) * _e65)))) + ((1f / (1f + (_e568 * (0.02f * _e568)))) * ((_e574 * _e62) + (select(0f, select(0f, pow(_e590, 16f), (_e590 > 0f)), (_e574 > 0f)) * _e65)))) + ((1f / (1f + (_e619 * (0.02f * _e619)))) * ((_e625 * _e62) + (select(0f, select(0f, pow(_e641, 16f), (_e641 > 0f)), (_e625 > 0f)) * _e65)))), _e16, vec3(1f)), 1f);
}
