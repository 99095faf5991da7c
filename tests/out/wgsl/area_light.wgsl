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
    let _e32 = (vec3<f32>(2.5f, 0.5625f, -2.4375f) - varying0_);
    let _e36 = (bitcast<vec3<u32>>(_e32) & vec3(2139095040u));
    let _e47 = (_e32 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e36.x, _e36.y), _e36.z))))));
    let _e59 = vec3<f32>(0.053125f, 0.053125f, 0.05f);
    let _e66 = (vec3<f32>(2.5f, 0.5625f, -1.8125f) - varying0_);
    let _e70 = (bitcast<vec3<u32>>(_e66) & vec3(2139095040u));
    let _e81 = (_e66 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e70.x, _e70.y), _e70.z))))));
    let _e94 = (vec3<f32>(2.5f, 0.5625f, -1.1875f) - varying0_);
    let _e98 = (bitcast<vec3<u32>>(_e94) & vec3(2139095040u));
    let _e109 = (_e94 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e98.x, _e98.y), _e98.z))))));
    let _e122 = (vec3<f32>(2.5f, 0.5625f, -0.5625f) - varying0_);
    let _e126 = (bitcast<vec3<u32>>(_e122) & vec3(2139095040u));
    let _e137 = (_e122 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e126.x, _e126.y), _e126.z))))));
    let _e150 = (vec3<f32>(2.5f, 1.1875f, -2.4375f) - varying0_);
    let _e154 = (bitcast<vec3<u32>>(_e150) & vec3(2139095040u));
    let _e165 = (_e150 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e154.x, _e154.y), _e154.z))))));
    let _e178 = (vec3<f32>(2.5f, 1.1875f, -1.8125f) - varying0_);
    let _e182 = (bitcast<vec3<u32>>(_e178) & vec3(2139095040u));
    let _e193 = (_e178 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e182.x, _e182.y), _e182.z))))));
    let _e206 = (vec3<f32>(2.5f, 1.1875f, -1.1875f) - varying0_);
    let _e210 = (bitcast<vec3<u32>>(_e206) & vec3(2139095040u));
    let _e221 = (_e206 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e210.x, _e210.y), _e210.z))))));
    let _e234 = (vec3<f32>(2.5f, 1.1875f, -0.5625f) - varying0_);
    let _e238 = (bitcast<vec3<u32>>(_e234) & vec3(2139095040u));
    let _e249 = (_e234 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e238.x, _e238.y), _e238.z))))));
    let _e262 = (vec3<f32>(2.5f, 1.8125f, -2.4375f) - varying0_);
    let _e266 = (bitcast<vec3<u32>>(_e262) & vec3(2139095040u));
    let _e277 = (_e262 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e266.x, _e266.y), _e266.z))))));
    let _e290 = (vec3<f32>(2.5f, 1.8125f, -1.8125f) - varying0_);
    let _e294 = (bitcast<vec3<u32>>(_e290) & vec3(2139095040u));
    let _e305 = (_e290 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e294.x, _e294.y), _e294.z))))));
    let _e318 = (vec3<f32>(2.5f, 1.8125f, -1.1875f) - varying0_);
    let _e322 = (bitcast<vec3<u32>>(_e318) & vec3(2139095040u));
    let _e333 = (_e318 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e322.x, _e322.y), _e322.z))))));
    let _e346 = (vec3<f32>(2.5f, 1.8125f, -0.5625f) - varying0_);
    let _e350 = (bitcast<vec3<u32>>(_e346) & vec3(2139095040u));
    let _e361 = (_e346 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e350.x, _e350.y), _e350.z))))));
    let _e374 = (vec3<f32>(2.5f, 2.4375f, -2.4375f) - varying0_);
    let _e378 = (bitcast<vec3<u32>>(_e374) & vec3(2139095040u));
    let _e389 = (_e374 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e378.x, _e378.y), _e378.z))))));
    let _e402 = (vec3<f32>(2.5f, 2.4375f, -1.8125f) - varying0_);
    let _e406 = (bitcast<vec3<u32>>(_e402) & vec3(2139095040u));
    let _e417 = (_e402 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e406.x, _e406.y), _e406.z))))));
    let _e430 = (vec3<f32>(2.5f, 2.4375f, -1.1875f) - varying0_);
    let _e434 = (bitcast<vec3<u32>>(_e430) & vec3(2139095040u));
    let _e445 = (_e430 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e434.x, _e434.y), _e434.z))))));
    let _e458 = (vec3<f32>(2.5f, 2.4375f, -0.5625f) - varying0_);
    let _e462 = (bitcast<vec3<u32>>(_e458) & vec3(2139095040u));
    let _e473 = (_e458 * bitcast<f32>((2130706432u - bitcast<u32>(bitcast<f32>(max(max(_e462.x, _e462.y), _e462.z))))));
    return vec4<f32>(clamp(((((((((((((((((vec3(0.005f) + (max(dot(_e22, (_e47 * inverseSqrt(max(dot(_e47, _e47), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e81 * inverseSqrt(max(dot(_e81, _e81), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e109 * inverseSqrt(max(dot(_e109, _e109), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e137 * inverseSqrt(max(dot(_e137, _e137), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e165 * inverseSqrt(max(dot(_e165, _e165), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e193 * inverseSqrt(max(dot(_e193, _e193), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e221 * inverseSqrt(max(dot(_e221, _e221), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e249 * inverseSqrt(max(dot(_e249, _e249), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e277 * inverseSqrt(max(dot(_e277, _e277), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e305 * inverseSqrt(max(dot(_e305, _e305), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e333 * inverseSqrt(max(dot(_e333, _e333), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e361 * inverseSqrt(max(dot(_e361, _e361), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e389 * inverseSqrt(max(dot(_e389, _e389), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e417 * inverseSqrt(max(dot(_e417, _e417), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e445 * inverseSqrt(max(dot(_e445, _e445), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)) + (max(dot(_e22, (_e473 * inverseSqrt(max(dot(_e473, _e473), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e59)), vec3(0f), vec3(1f)), 1f);
}
