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
    let _e12 = (varying1_ * (1f / max(max(max(_e3.x, _e3.y), _e3.z), 0.000000000000000000000000000000000000011754944f)));
    let _e16 = (_e12 * inverseSqrt(max(dot(_e12, _e12), 0.000000000000000000000000000000000000011754944f)));
    let _e26 = (vec3<f32>(2.5f, 0.5625f, -2.4375f) - varying0_);
    let _e27 = abs(_e26);
    let _e35 = (_e26 * (1f / max(max(max(_e27.x, _e27.y), _e27.z), 0.000000000000000000000000000000000000011754944f)));
    let _e47 = vec3<f32>(0.053125f, 0.053125f, 0.05f);
    let _e54 = (vec3<f32>(2.5f, 0.5625f, -1.8125f) - varying0_);
    let _e55 = abs(_e54);
    let _e63 = (_e54 * (1f / max(max(max(_e55.x, _e55.y), _e55.z), 0.000000000000000000000000000000000000011754944f)));
    let _e76 = (vec3<f32>(2.5f, 0.5625f, -1.1875f) - varying0_);
    let _e77 = abs(_e76);
    let _e85 = (_e76 * (1f / max(max(max(_e77.x, _e77.y), _e77.z), 0.000000000000000000000000000000000000011754944f)));
    let _e98 = (vec3<f32>(2.5f, 0.5625f, -0.5625f) - varying0_);
    let _e99 = abs(_e98);
    let _e107 = (_e98 * (1f / max(max(max(_e99.x, _e99.y), _e99.z), 0.000000000000000000000000000000000000011754944f)));
    let _e120 = (vec3<f32>(2.5f, 1.1875f, -2.4375f) - varying0_);
    let _e121 = abs(_e120);
    let _e129 = (_e120 * (1f / max(max(max(_e121.x, _e121.y), _e121.z), 0.000000000000000000000000000000000000011754944f)));
    let _e142 = (vec3<f32>(2.5f, 1.1875f, -1.8125f) - varying0_);
    let _e143 = abs(_e142);
    let _e151 = (_e142 * (1f / max(max(max(_e143.x, _e143.y), _e143.z), 0.000000000000000000000000000000000000011754944f)));
    let _e164 = (vec3<f32>(2.5f, 1.1875f, -1.1875f) - varying0_);
    let _e165 = abs(_e164);
    let _e173 = (_e164 * (1f / max(max(max(_e165.x, _e165.y), _e165.z), 0.000000000000000000000000000000000000011754944f)));
    let _e186 = (vec3<f32>(2.5f, 1.1875f, -0.5625f) - varying0_);
    let _e187 = abs(_e186);
    let _e195 = (_e186 * (1f / max(max(max(_e187.x, _e187.y), _e187.z), 0.000000000000000000000000000000000000011754944f)));
    let _e208 = (vec3<f32>(2.5f, 1.8125f, -2.4375f) - varying0_);
    let _e209 = abs(_e208);
    let _e217 = (_e208 * (1f / max(max(max(_e209.x, _e209.y), _e209.z), 0.000000000000000000000000000000000000011754944f)));
    let _e230 = (vec3<f32>(2.5f, 1.8125f, -1.8125f) - varying0_);
    let _e231 = abs(_e230);
    let _e239 = (_e230 * (1f / max(max(max(_e231.x, _e231.y), _e231.z), 0.000000000000000000000000000000000000011754944f)));
    let _e252 = (vec3<f32>(2.5f, 1.8125f, -1.1875f) - varying0_);
    let _e253 = abs(_e252);
    let _e261 = (_e252 * (1f / max(max(max(_e253.x, _e253.y), _e253.z), 0.000000000000000000000000000000000000011754944f)));
    let _e274 = (vec3<f32>(2.5f, 1.8125f, -0.5625f) - varying0_);
    let _e275 = abs(_e274);
    let _e283 = (_e274 * (1f / max(max(max(_e275.x, _e275.y), _e275.z), 0.000000000000000000000000000000000000011754944f)));
    let _e296 = (vec3<f32>(2.5f, 2.4375f, -2.4375f) - varying0_);
    let _e297 = abs(_e296);
    let _e305 = (_e296 * (1f / max(max(max(_e297.x, _e297.y), _e297.z), 0.000000000000000000000000000000000000011754944f)));
    let _e318 = (vec3<f32>(2.5f, 2.4375f, -1.8125f) - varying0_);
    let _e319 = abs(_e318);
    let _e327 = (_e318 * (1f / max(max(max(_e319.x, _e319.y), _e319.z), 0.000000000000000000000000000000000000011754944f)));
    let _e340 = (vec3<f32>(2.5f, 2.4375f, -1.1875f) - varying0_);
    let _e341 = abs(_e340);
    let _e349 = (_e340 * (1f / max(max(max(_e341.x, _e341.y), _e341.z), 0.000000000000000000000000000000000000011754944f)));
    let _e362 = (vec3<f32>(2.5f, 2.4375f, -0.5625f) - varying0_);
    let _e363 = abs(_e362);
    let _e371 = (_e362 * (1f / max(max(max(_e363.x, _e363.y), _e363.z), 0.000000000000000000000000000000000000011754944f)));
    return vec4<f32>(clamp(((((((((((((((((vec3(0.005f) + (max(dot(_e16, (_e35 * inverseSqrt(max(dot(_e35, _e35), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e63 * inverseSqrt(max(dot(_e63, _e63), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e85 * inverseSqrt(max(dot(_e85, _e85), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e107 * inverseSqrt(max(dot(_e107, _e107), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e129 * inverseSqrt(max(dot(_e129, _e129), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e151 * inverseSqrt(max(dot(_e151, _e151), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e173 * inverseSqrt(max(dot(_e173, _e173), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e195 * inverseSqrt(max(dot(_e195, _e195), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e217 * inverseSqrt(max(dot(_e217, _e217), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e239 * inverseSqrt(max(dot(_e239, _e239), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e261 * inverseSqrt(max(dot(_e261, _e261), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e283 * inverseSqrt(max(dot(_e283, _e283), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e305 * inverseSqrt(max(dot(_e305, _e305), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e327 * inverseSqrt(max(dot(_e327, _e327), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e349 * inverseSqrt(max(dot(_e349, _e349), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)) + (max(dot(_e16, (_e371 * inverseSqrt(max(dot(_e371, _e371), 0.000000000000000000000000000000000000011754944f)))), 0f) * _e47)), vec3(0f), vec3(1f)), 1f);
}
