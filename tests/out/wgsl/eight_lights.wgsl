struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    let _e13 = _e11.xyz;
    let _e14 = (_e8 * normal);
    let _e21 = -(_e13);
    let _e22 = abs(_e21);
    let _e31 = (_e21 * (1f / max(max(max(_e22.x, _e22.y), _e22.z), 0.000000000000000000000000000000000000011754944f)));
    let _e35 = (_e31 * inverseSqrt(max(dot(_e31, _e31), 0.000000000000000000000000000000000000011754944f)));
    let _e39 = vec3<f32>(0.24913643f, 0.49827287f, 0.8304548f);
    let _e41 = max(dot(_e14, _e39), 0f);
    let _e47 = (_e39 + _e35);
    let _e63 = vec3<f32>(-0.9805807f, 0f, 0.19611613f);
    let _e65 = max(dot(_e14, _e63), 0f);
    let _e75 = (_e63 + _e35);
    let _e93 = (vec3<f32>(2f, 1f, 2f) - _e13);
    let _e94 = abs(_e93);
    let _e99 = max(max(_e94.x, _e94.y), _e94.z);
    let _e102 = (_e93 * (1f / max(_e99, 0.000000000000000000000000000000000000011754944f)));
    let _e103 = dot(_e102, _e102);
    let _e105 = inverseSqrt(max(_e103, 0.000000000000000000000000000000000000011754944f));
    let _e106 = (_e102 * _e105);
    let _e113 = max(dot(_e14, _e106), 0f);
    let _e123 = (_e106 + _e35);
    let _e143 = (vec3<f32>(-2f, -1f, 3f) - _e13);
    let _e144 = abs(_e143);
    let _e149 = max(max(_e144.x, _e144.y), _e144.z);
    let _e152 = (_e143 * (1f / max(_e149, 0.000000000000000000000000000000000000011754944f)));
    let _e153 = dot(_e152, _e152);
    let _e155 = inverseSqrt(max(_e153, 0.000000000000000000000000000000000000011754944f));
    let _e156 = (_e152 * _e155);
    let _e158 = (_e149 * (_e153 * _e155));
    let _e168 = max(dot(_e14, _e156), 0f);
    let _e179 = (_e156 + _e35);
    let _e198 = (vec3<f32>(0f, 4f, 1f) - _e13);
    let _e199 = abs(_e198);
    let _e204 = max(max(_e199.x, _e199.y), _e199.z);
    let _e207 = (_e198 * (1f / max(_e204, 0.000000000000000000000000000000000000011754944f)));
    let _e208 = dot(_e207, _e207);
    let _e210 = inverseSqrt(max(_e208, 0.000000000000000000000000000000000000011754944f));
    let _e211 = (_e207 * _e210);
    let _e223 = dot(_e211, vec3<f32>(-0f, 0.9701425f, 0.24253562f));
    let _e230 = max(dot(_e14, _e211), 0f);
    let _e240 = (_e211 + _e35);
    let _e258 = (vec3<f32>(3f, 0f, 0f) - _e13);
    let _e259 = abs(_e258);
    let _e267 = (_e258 * (1f / max(max(max(_e259.x, _e259.y), _e259.z), 0.000000000000000000000000000000000000011754944f)));
    let _e271 = (_e267 * inverseSqrt(max(dot(_e267, _e267), 0.000000000000000000000000000000000000011754944f)));
    let _e284 = max(dot(_e14, _e271), 0f);
    let _e295 = (_e271 + _e35);
    let _e313 = (vec3<f32>(0f, -3f, 1f) - _e13);
    let _e314 = abs(_e313);
    let _e319 = max(max(_e314.x, _e314.y), _e314.z);
    let _e322 = (_e313 * (1f / max(_e319, 0.000000000000000000000000000000000000011754944f)));
    let _e323 = dot(_e322, _e322);
    let _e325 = inverseSqrt(max(_e323, 0.000000000000000000000000000000000000011754944f));
    let _e326 = (_e322 * _e325);
    let _e328 = (_e319 * (_e323 * _e325));
    let _e339 = max(dot(_e14, _e326), 0f);
    let _e349 = (_e326 + _e35);
    return VertexOutput((_e6 * _e11), vec4<f32>(clamp(((((((((vec3(0.04f) + ((_e41 * vec3(0.28f)) + (select(0f, pow(max((dot(_e14, _e47) * inverseSqrt(max(dot(_e47, _e47), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e41 > 0f)) * vec3(0.3f)))) + ((_e65 * vec3<f32>(0.35f, 0f, 0f)) + (select(0f, pow(max((dot(_e14, _e75) * inverseSqrt(max(dot(_e75, _e75), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e65 > 0f)) * vec3<f32>(0.18f, 0f, 0f)))) + ((1f / (1f + ((_e99 * (_e103 * _e105)) * 0.25f))) * ((_e113 * vec3<f32>(0f, 0.42f, 0f)) + (select(0f, pow(max((dot(_e14, _e123) * inverseSqrt(max(dot(_e123, _e123), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e113 > 0f)) * vec3<f32>(0f, 0.3f, 0f))))) + ((1f / (0.5f + (_e158 * (0.1f * _e158)))) * ((vec3<f32>(0f, 0f, 0.02f) + (_e168 * vec3<f32>(0f, 0f, 0.56f))) + (select(0f, pow(max((dot(_e14, _e179) * inverseSqrt(max(dot(_e179, _e179), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e168 > 0f)) * vec3<f32>(0.12f, 0.12f, 0.48f))))) + (((1f / (1f + ((_e204 * (_e208 * _e210)) * 0.05f))) * select(0f, pow(max(_e223, 0.70710677f), 4f), (_e223 >= 0.70710677f))) * ((_e230 * vec3<f32>(0.63f, 0.49f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e240) * inverseSqrt(max(dot(_e240, _e240), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e230 > 0f)) * vec3<f32>(0.54f, 0.48f, 0.36f))))) + (select(0f, pow(max(_e271.x, 0.9659258f), 32f), (_e271.x >= 0.9659258f)) * ((vec3<f32>(0f, 0.01f, 0.01f) + (_e284 * vec3<f32>(0f, 0.49f, 0.49f))) + (select(0f, pow(max((dot(_e14, _e295) * inverseSqrt(max(dot(_e295, _e295), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e284 > 0f)) * vec3<f32>(0f, 0.6f, 0.6f))))) + (((1f / (1f + (_e328 * (0.05f * _e328)))) * select(0f, 1f, (-(_e326.y) >= 0f))) * ((_e339 * vec3<f32>(0.28f, 0f, 0.28f)) + (select(0f, pow(max((dot(_e14, _e349) * inverseSqrt(max(dot(_e349, _e349), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 24f), (_e339 > 0f)) * vec3<f32>(0.24f, 0f, 0.24f))))) + vec3(0.02f)), vec3(0f), vec3(1f)), 1f));
}

@fragment 
fn fs_main(@location(0) varying0_: vec4<f32>) -> @location(0) vec4<f32> {
    return varying0_;
}
