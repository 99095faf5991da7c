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
    let _e73 = max(dot(_e17, (_e66 * inverseSqrt(max(dot(_e66, _e66), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e87 = (vec3<f32>(-0.1f, 2.8f, 2f) - varying0_);
    let _e88 = abs(_e87);
    let _e93 = max(max(_e88.x, _e88.y), _e88.z);
    let _e94 = (_e93 > 0f);
    let _e97 = (_e87 / vec3(select(1f, _e93, _e94)));
    let _e98 = length(_e97);
    let _e101 = select(_e16, (_e97 / vec3(_e98)), _e94);
    let _e102 = (_e93 * _e98);
    let _e108 = max(dot(_e17, _e101), 0f);
    let _e110 = (_e101 + _e33);
    let _e116 = max(dot(_e17, (_e110 * inverseSqrt(max(dot(_e110, _e110), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e130 = (vec3<f32>(0.1f, 2.8f, 2f) - varying0_);
    let _e131 = abs(_e130);
    let _e136 = max(max(_e131.x, _e131.y), _e131.z);
    let _e137 = (_e136 > 0f);
    let _e140 = (_e130 / vec3(select(1f, _e136, _e137)));
    let _e141 = length(_e140);
    let _e144 = select(_e16, (_e140 / vec3(_e141)), _e137);
    let _e145 = (_e136 * _e141);
    let _e151 = max(dot(_e17, _e144), 0f);
    let _e153 = (_e144 + _e33);
    let _e159 = max(dot(_e17, (_e153 * inverseSqrt(max(dot(_e153, _e153), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e173 = (vec3<f32>(0.3f, 2.8f, 2f) - varying0_);
    let _e174 = abs(_e173);
    let _e179 = max(max(_e174.x, _e174.y), _e174.z);
    let _e180 = (_e179 > 0f);
    let _e183 = (_e173 / vec3(select(1f, _e179, _e180)));
    let _e184 = length(_e183);
    let _e187 = select(_e16, (_e183 / vec3(_e184)), _e180);
    let _e188 = (_e179 * _e184);
    let _e194 = max(dot(_e17, _e187), 0f);
    let _e196 = (_e187 + _e33);
    let _e202 = max(dot(_e17, (_e196 * inverseSqrt(max(dot(_e196, _e196), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e216 = (vec3<f32>(-0.3f, 3f, 2f) - varying0_);
    let _e217 = abs(_e216);
    let _e222 = max(max(_e217.x, _e217.y), _e217.z);
    let _e223 = (_e222 > 0f);
    let _e226 = (_e216 / vec3(select(1f, _e222, _e223)));
    let _e227 = length(_e226);
    let _e230 = select(_e16, (_e226 / vec3(_e227)), _e223);
    let _e231 = (_e222 * _e227);
    let _e237 = max(dot(_e17, _e230), 0f);
    let _e239 = (_e230 + _e33);
    let _e245 = max(dot(_e17, (_e239 * inverseSqrt(max(dot(_e239, _e239), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e259 = (vec3<f32>(-0.1f, 3f, 2f) - varying0_);
    let _e260 = abs(_e259);
    let _e265 = max(max(_e260.x, _e260.y), _e260.z);
    let _e266 = (_e265 > 0f);
    let _e269 = (_e259 / vec3(select(1f, _e265, _e266)));
    let _e270 = length(_e269);
    let _e273 = select(_e16, (_e269 / vec3(_e270)), _e266);
    let _e274 = (_e265 * _e270);
    let _e280 = max(dot(_e17, _e273), 0f);
    let _e282 = (_e273 + _e33);
    let _e288 = max(dot(_e17, (_e282 * inverseSqrt(max(dot(_e282, _e282), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e302 = (vec3<f32>(0.1f, 3f, 2f) - varying0_);
    let _e303 = abs(_e302);
    let _e308 = max(max(_e303.x, _e303.y), _e303.z);
    let _e309 = (_e308 > 0f);
    let _e312 = (_e302 / vec3(select(1f, _e308, _e309)));
    let _e313 = length(_e312);
    let _e316 = select(_e16, (_e312 / vec3(_e313)), _e309);
    let _e317 = (_e308 * _e313);
    let _e323 = max(dot(_e17, _e316), 0f);
    let _e325 = (_e316 + _e33);
    let _e331 = max(dot(_e17, (_e325 * inverseSqrt(max(dot(_e325, _e325), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e345 = (vec3<f32>(0.3f, 3f, 2f) - varying0_);
    let _e346 = abs(_e345);
    let _e351 = max(max(_e346.x, _e346.y), _e346.z);
    let _e352 = (_e351 > 0f);
    let _e355 = (_e345 / vec3(select(1f, _e351, _e352)));
    let _e356 = length(_e355);
    let _e359 = select(_e16, (_e355 / vec3(_e356)), _e352);
    let _e360 = (_e351 * _e356);
    let _e366 = max(dot(_e17, _e359), 0f);
    let _e368 = (_e359 + _e33);
    let _e374 = max(dot(_e17, (_e368 * inverseSqrt(max(dot(_e368, _e368), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e388 = (vec3<f32>(-0.3f, 3.2f, 2f) - varying0_);
    let _e389 = abs(_e388);
    let _e394 = max(max(_e389.x, _e389.y), _e389.z);
    let _e395 = (_e394 > 0f);
    let _e398 = (_e388 / vec3(select(1f, _e394, _e395)));
    let _e399 = length(_e398);
    let _e402 = select(_e16, (_e398 / vec3(_e399)), _e395);
    let _e403 = (_e394 * _e399);
    let _e409 = max(dot(_e17, _e402), 0f);
    let _e411 = (_e402 + _e33);
    let _e417 = max(dot(_e17, (_e411 * inverseSqrt(max(dot(_e411, _e411), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e431 = (vec3<f32>(-0.1f, 3.2f, 2f) - varying0_);
    let _e432 = abs(_e431);
    let _e437 = max(max(_e432.x, _e432.y), _e432.z);
    let _e438 = (_e437 > 0f);
    let _e441 = (_e431 / vec3(select(1f, _e437, _e438)));
    let _e442 = length(_e441);
    let _e445 = select(_e16, (_e441 / vec3(_e442)), _e438);
    let _e446 = (_e437 * _e442);
    let _e452 = max(dot(_e17, _e445), 0f);
    let _e454 = (_e445 + _e33);
    let _e460 = max(dot(_e17, (_e454 * inverseSqrt(max(dot(_e454, _e454), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e474 = (vec3<f32>(0.1f, 3.2f, 2f) - varying0_);
    let _e475 = abs(_e474);
    let _e480 = max(max(_e475.x, _e475.y), _e475.z);
    let _e481 = (_e480 > 0f);
    let _e484 = (_e474 / vec3(select(1f, _e480, _e481)));
    let _e485 = length(_e484);
    let _e488 = select(_e16, (_e484 / vec3(_e485)), _e481);
    let _e489 = (_e480 * _e485);
    let _e495 = max(dot(_e17, _e488), 0f);
    let _e497 = (_e488 + _e33);
    let _e503 = max(dot(_e17, (_e497 * inverseSqrt(max(dot(_e497, _e497), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e517 = (vec3<f32>(0.3f, 3.2f, 2f) - varying0_);
    let _e518 = abs(_e517);
    let _e523 = max(max(_e518.x, _e518.y), _e518.z);
    let _e524 = (_e523 > 0f);
    let _e527 = (_e517 / vec3(select(1f, _e523, _e524)));
    let _e528 = length(_e527);
    let _e531 = select(_e16, (_e527 / vec3(_e528)), _e524);
    let _e532 = (_e523 * _e528);
    let _e538 = max(dot(_e17, _e531), 0f);
    let _e540 = (_e531 + _e33);
    let _e546 = max(dot(_e17, (_e540 * inverseSqrt(max(dot(_e540, _e540), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((((((((((((vec3(0.04f) + ((1f / (1f + (_e54 * (0.02f * _e54)))) * ((_e60 * _e62) + (select(0f, select(0f, pow(_e73, 16f), (_e73 > 0f)), (_e60 > 0f)) * _e65)))) + ((1f / (1f + (_e102 * (0.02f * _e102)))) * ((_e108 * _e62) + (select(0f, select(0f, pow(_e116, 16f), (_e116 > 0f)), (_e108 > 0f)) * _e65)))) + ((1f / (1f + (_e145 * (0.02f * _e145)))) * ((_e151 * _e62) + (select(0f, select(0f, pow(_e159, 16f), (_e159 > 0f)), (_e151 > 0f)) * _e65)))) + ((1f / (1f + (_e188 * (0.02f * _e188)))) * ((_e194 * _e62) + (select(0f, select(0f, pow(_e202, 16f), (_e202 > 0f)), (_e194 > 0f)) * _e65)))) + ((1f / (1f + (_e231 * (0.02f * _e231)))) * ((_e237 * _e62) + (select(0f, select(0f, pow(_e245, 16f), (_e245 > 0f)), (_e237 > 0f)) * _e65)))) + ((1f / (1f + (_e274 * (0.02f * _e274)))) * ((_e280 * _e62) + (select(0f, select(0f, pow(_e288, 16f), (_e288 > 0f)), (_e280 > 0f)) * _e65)))) + ((1f / (1f + (_e317 * (0.02f * _e317)))) * ((_e323 * _e62) + (select(0f, select(0f, pow(_e331, 16f), (_e331 > 0f)), (_e323 > 0f)) * _e65)))) + ((1f / (1f + (_e360 * (0.02f * _e360)))) * ((_e366 * _e62) + (select(0f, select(0f, pow(_e374, 16f), (_e374 > 0f)), (_e366 > 0f)) * _e65)))) + ((1f / (1f + (_e403 * (0.02f * _e403)))) * ((_e409 * _e62) + (select(0f, select(0f, pow(_e417, 16f), (_e417 > 0f)), (_e409 > 0f)) * _e65)))) + ((1f / (1f + (_e446 * (0.02f * _e446)))) * ((_e452 * _e62) + (select(0f, select(0f, pow(_e460, 16f), (_e460 > 0f)), (_e452 > 0f)) * _e65)))) + ((1f / (1f + (_e489 * (0.02f * _e489)))) * ((_e495 * _e62) + (select(0f, select(0f, pow(_e503, 16f), (_e503 > 0f)), (_e495 > 0f)) * _e65)))) + ((1f / (1f + (_e532 * (0.02f * _e532)))) * ((_e538 * _e62) + (select(0f, select(0f, pow(_e546, 16f), (_e546 > 0f)), (_e538 > 0f)) * _e65)))), _e16, vec3(1f)), 1f);
}
