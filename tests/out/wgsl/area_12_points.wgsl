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
    let _e54 = (vec3<f32>(-0.3f, 2.8f, 2f) - varying0_);
    let _e58 = (bitcast<vec3<u32>>(_e54) & vec3(2139095040u));
    let _e64 = bitcast<f32>(max(max(_e58.x, _e58.y), _e58.z));
    let _e69 = (_e54 * bitcast<f32>((2130706432u - bitcast<u32>(_e64))));
    let _e70 = dot(_e69, _e69);
    let _e72 = inverseSqrt(max(_e70, 0.000000000000000000000000000000000000011754944f));
    let _e73 = (_e69 * _e72);
    let _e75 = ((_e70 * _e72) * _e64);
    let _e81 = max(dot(_e22, _e73), 0f);
    let _e83 = vec3(0.06666667f);
    let _e86 = vec3(0.041666668f);
    let _e87 = (_e73 + _e48);
    let _e105 = (vec3<f32>(-0.1f, 2.8f, 2f) - varying0_);
    let _e109 = (bitcast<vec3<u32>>(_e105) & vec3(2139095040u));
    let _e115 = bitcast<f32>(max(max(_e109.x, _e109.y), _e109.z));
    let _e120 = (_e105 * bitcast<f32>((2130706432u - bitcast<u32>(_e115))));
    let _e121 = dot(_e120, _e120);
    let _e123 = inverseSqrt(max(_e121, 0.000000000000000000000000000000000000011754944f));
    let _e124 = (_e120 * _e123);
    let _e126 = ((_e121 * _e123) * _e115);
    let _e132 = max(dot(_e22, _e124), 0f);
    let _e134 = (_e124 + _e48);
    let _e152 = (vec3<f32>(0.1f, 2.8f, 2f) - varying0_);
    let _e156 = (bitcast<vec3<u32>>(_e152) & vec3(2139095040u));
    let _e162 = bitcast<f32>(max(max(_e156.x, _e156.y), _e156.z));
    let _e167 = (_e152 * bitcast<f32>((2130706432u - bitcast<u32>(_e162))));
    let _e168 = dot(_e167, _e167);
    let _e170 = inverseSqrt(max(_e168, 0.000000000000000000000000000000000000011754944f));
    let _e171 = (_e167 * _e170);
    let _e173 = ((_e168 * _e170) * _e162);
    let _e179 = max(dot(_e22, _e171), 0f);
    let _e181 = (_e171 + _e48);
    let _e199 = (vec3<f32>(0.3f, 2.8f, 2f) - varying0_);
    let _e203 = (bitcast<vec3<u32>>(_e199) & vec3(2139095040u));
    let _e209 = bitcast<f32>(max(max(_e203.x, _e203.y), _e203.z));
    let _e214 = (_e199 * bitcast<f32>((2130706432u - bitcast<u32>(_e209))));
    let _e215 = dot(_e214, _e214);
    let _e217 = inverseSqrt(max(_e215, 0.000000000000000000000000000000000000011754944f));
    let _e218 = (_e214 * _e217);
    let _e220 = ((_e215 * _e217) * _e209);
    let _e226 = max(dot(_e22, _e218), 0f);
    let _e228 = (_e218 + _e48);
    let _e246 = (vec3<f32>(-0.3f, 3f, 2f) - varying0_);
    let _e250 = (bitcast<vec3<u32>>(_e246) & vec3(2139095040u));
    let _e256 = bitcast<f32>(max(max(_e250.x, _e250.y), _e250.z));
    let _e261 = (_e246 * bitcast<f32>((2130706432u - bitcast<u32>(_e256))));
    let _e262 = dot(_e261, _e261);
    let _e264 = inverseSqrt(max(_e262, 0.000000000000000000000000000000000000011754944f));
    let _e265 = (_e261 * _e264);
    let _e267 = ((_e262 * _e264) * _e256);
    let _e273 = max(dot(_e22, _e265), 0f);
    let _e275 = (_e265 + _e48);
    let _e293 = (vec3<f32>(-0.1f, 3f, 2f) - varying0_);
    let _e297 = (bitcast<vec3<u32>>(_e293) & vec3(2139095040u));
    let _e303 = bitcast<f32>(max(max(_e297.x, _e297.y), _e297.z));
    let _e308 = (_e293 * bitcast<f32>((2130706432u - bitcast<u32>(_e303))));
    let _e309 = dot(_e308, _e308);
    let _e311 = inverseSqrt(max(_e309, 0.000000000000000000000000000000000000011754944f));
    let _e312 = (_e308 * _e311);
    let _e314 = ((_e309 * _e311) * _e303);
    let _e320 = max(dot(_e22, _e312), 0f);
    let _e322 = (_e312 + _e48);
    let _e340 = (vec3<f32>(0.1f, 3f, 2f) - varying0_);
    let _e344 = (bitcast<vec3<u32>>(_e340) & vec3(2139095040u));
    let _e350 = bitcast<f32>(max(max(_e344.x, _e344.y), _e344.z));
    let _e355 = (_e340 * bitcast<f32>((2130706432u - bitcast<u32>(_e350))));
    let _e356 = dot(_e355, _e355);
    let _e358 = inverseSqrt(max(_e356, 0.000000000000000000000000000000000000011754944f));
    let _e359 = (_e355 * _e358);
    let _e361 = ((_e356 * _e358) * _e350);
    let _e367 = max(dot(_e22, _e359), 0f);
    let _e369 = (_e359 + _e48);
    let _e387 = (vec3<f32>(0.3f, 3f, 2f) - varying0_);
    let _e391 = (bitcast<vec3<u32>>(_e387) & vec3(2139095040u));
    let _e397 = bitcast<f32>(max(max(_e391.x, _e391.y), _e391.z));
    let _e402 = (_e387 * bitcast<f32>((2130706432u - bitcast<u32>(_e397))));
    let _e403 = dot(_e402, _e402);
    let _e405 = inverseSqrt(max(_e403, 0.000000000000000000000000000000000000011754944f));
    let _e406 = (_e402 * _e405);
    let _e408 = ((_e403 * _e405) * _e397);
    let _e414 = max(dot(_e22, _e406), 0f);
    let _e416 = (_e406 + _e48);
    let _e434 = (vec3<f32>(-0.3f, 3.2f, 2f) - varying0_);
    let _e438 = (bitcast<vec3<u32>>(_e434) & vec3(2139095040u));
    let _e444 = bitcast<f32>(max(max(_e438.x, _e438.y), _e438.z));
    let _e449 = (_e434 * bitcast<f32>((2130706432u - bitcast<u32>(_e444))));
    let _e450 = dot(_e449, _e449);
    let _e452 = inverseSqrt(max(_e450, 0.000000000000000000000000000000000000011754944f));
    let _e453 = (_e449 * _e452);
    let _e455 = ((_e450 * _e452) * _e444);
    let _e461 = max(dot(_e22, _e453), 0f);
    let _e463 = (_e453 + _e48);
    let _e481 = (vec3<f32>(-0.1f, 3.2f, 2f) - varying0_);
    let _e485 = (bitcast<vec3<u32>>(_e481) & vec3(2139095040u));
    let _e491 = bitcast<f32>(max(max(_e485.x, _e485.y), _e485.z));
    let _e496 = (_e481 * bitcast<f32>((2130706432u - bitcast<u32>(_e491))));
    let _e497 = dot(_e496, _e496);
    let _e499 = inverseSqrt(max(_e497, 0.000000000000000000000000000000000000011754944f));
    let _e500 = (_e496 * _e499);
    let _e502 = ((_e497 * _e499) * _e491);
    let _e508 = max(dot(_e22, _e500), 0f);
    let _e510 = (_e500 + _e48);
    let _e528 = (vec3<f32>(0.1f, 3.2f, 2f) - varying0_);
    let _e532 = (bitcast<vec3<u32>>(_e528) & vec3(2139095040u));
    let _e538 = bitcast<f32>(max(max(_e532.x, _e532.y), _e532.z));
    let _e543 = (_e528 * bitcast<f32>((2130706432u - bitcast<u32>(_e538))));
    let _e544 = dot(_e543, _e543);
    let _e546 = inverseSqrt(max(_e544, 0.000000000000000000000000000000000000011754944f));
    let _e547 = (_e543 * _e546);
    let _e549 = ((_e544 * _e546) * _e538);
    let _e555 = max(dot(_e22, _e547), 0f);
    let _e557 = (_e547 + _e48);
    let _e575 = (vec3<f32>(0.3f, 3.2f, 2f) - varying0_);
    let _e579 = (bitcast<vec3<u32>>(_e575) & vec3(2139095040u));
    let _e585 = bitcast<f32>(max(max(_e579.x, _e579.y), _e579.z));
    let _e590 = (_e575 * bitcast<f32>((2130706432u - bitcast<u32>(_e585))));
    let _e591 = dot(_e590, _e590);
    let _e593 = inverseSqrt(max(_e591, 0.000000000000000000000000000000000000011754944f));
    let _e594 = (_e590 * _e593);
    let _e596 = ((_e591 * _e593) * _e585);
    let _e602 = max(dot(_e22, _e594), 0f);
    let _e604 = (_e594 + _e48);
    return vec4<f32>(clamp(((((((((((((vec3(0.04f) + ((1f / (1f + (_e75 * (0.02f * _e75)))) * ((_e81 * _e83) + (select(0f, pow(max((dot(_e22, _e87) * inverseSqrt(max(dot(_e87, _e87), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e81 > 0f)) * _e86)))) + ((1f / (1f + (_e126 * (0.02f * _e126)))) * ((_e132 * _e83) + (select(0f, pow(max((dot(_e22, _e134) * inverseSqrt(max(dot(_e134, _e134), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e132 > 0f)) * _e86)))) + ((1f / (1f + (_e173 * (0.02f * _e173)))) * ((_e179 * _e83) + (select(0f, pow(max((dot(_e22, _e181) * inverseSqrt(max(dot(_e181, _e181), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e179 > 0f)) * _e86)))) + ((1f / (1f + (_e220 * (0.02f * _e220)))) * ((_e226 * _e83) + (select(0f, pow(max((dot(_e22, _e228) * inverseSqrt(max(dot(_e228, _e228), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e226 > 0f)) * _e86)))) + ((1f / (1f + (_e267 * (0.02f * _e267)))) * ((_e273 * _e83) + (select(0f, pow(max((dot(_e22, _e275) * inverseSqrt(max(dot(_e275, _e275), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e273 > 0f)) * _e86)))) + ((1f / (1f + (_e314 * (0.02f * _e314)))) * ((_e320 * _e83) + (select(0f, pow(max((dot(_e22, _e322) * inverseSqrt(max(dot(_e322, _e322), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e320 > 0f)) * _e86)))) + ((1f / (1f + (_e361 * (0.02f * _e361)))) * ((_e367 * _e83) + (select(0f, pow(max((dot(_e22, _e369) * inverseSqrt(max(dot(_e369, _e369), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e367 > 0f)) * _e86)))) + ((1f / (1f + (_e408 * (0.02f * _e408)))) * ((_e414 * _e83) + (select(0f, pow(max((dot(_e22, _e416) * inverseSqrt(max(dot(_e416, _e416), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e414 > 0f)) * _e86)))) + ((1f / (1f + (_e455 * (0.02f * _e455)))) * ((_e461 * _e83) + (select(0f, pow(max((dot(_e22, _e463) * inverseSqrt(max(dot(_e463, _e463), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e461 > 0f)) * _e86)))) + ((1f / (1f + (_e502 * (0.02f * _e502)))) * ((_e508 * _e83) + (select(0f, pow(max((dot(_e22, _e510) * inverseSqrt(max(dot(_e510, _e510), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e508 > 0f)) * _e86)))) + ((1f / (1f + (_e549 * (0.02f * _e549)))) * ((_e555 * _e83) + (select(0f, pow(max((dot(_e22, _e557) * inverseSqrt(max(dot(_e557, _e557), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e555 > 0f)) * _e86)))) + ((1f / (1f + (_e596 * (0.02f * _e596)))) * ((_e602 * _e83) + (select(0f, pow(max((dot(_e22, _e604) * inverseSqrt(max(dot(_e604, _e604), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 16f), (_e602 > 0f)) * _e86)))), vec3(0f), vec3(1f)), 1f);
}
