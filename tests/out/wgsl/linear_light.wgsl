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
    let _e39 = (vec3<f32>(-1.3125f, 2f, -2f) - varying0_);
    let _e40 = abs(_e39);
    let _e45 = max(max(_e40.x, _e40.y), _e40.z);
    let _e46 = (_e45 > 0f);
    let _e49 = (_e39 / vec3(select(1f, _e45, _e46)));
    let _e50 = length(_e49);
    let _e53 = select(_e16, (_e49 / vec3(_e50)), _e46);
    let _e59 = max(dot(_e17, _e53), 0f);
    let _e63 = vec3<f32>(0.0375f, 0.059375f, 0.07875f);
    let _e68 = vec3<f32>(0.075f, 0.07125f, 0.0675f);
    let _e69 = (_e53 + _e33);
    let _e76 = max(dot(_e17, (_e69 * inverseSqrt(max(dot(_e69, _e69), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e90 = (vec3<f32>(-0.9375f, 2f, -2f) - varying0_);
    let _e91 = abs(_e90);
    let _e96 = max(max(_e91.x, _e91.y), _e91.z);
    let _e97 = (_e96 > 0f);
    let _e100 = (_e90 / vec3(select(1f, _e96, _e97)));
    let _e101 = length(_e100);
    let _e104 = select(_e16, (_e100 / vec3(_e101)), _e97);
    let _e110 = max(dot(_e17, _e104), 0f);
    let _e112 = (_e104 + _e33);
    let _e118 = max(dot(_e17, (_e112 * inverseSqrt(max(dot(_e112, _e112), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e132 = (vec3<f32>(-0.5625f, 2f, -2f) - varying0_);
    let _e133 = abs(_e132);
    let _e138 = max(max(_e133.x, _e133.y), _e133.z);
    let _e139 = (_e138 > 0f);
    let _e142 = (_e132 / vec3(select(1f, _e138, _e139)));
    let _e143 = length(_e142);
    let _e146 = select(_e16, (_e142 / vec3(_e143)), _e139);
    let _e152 = max(dot(_e17, _e146), 0f);
    let _e154 = (_e146 + _e33);
    let _e160 = max(dot(_e17, (_e154 * inverseSqrt(max(dot(_e154, _e154), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e174 = (vec3<f32>(-0.1875f, 2f, -2f) - varying0_);
    let _e175 = abs(_e174);
    let _e180 = max(max(_e175.x, _e175.y), _e175.z);
    let _e181 = (_e180 > 0f);
    let _e184 = (_e174 / vec3(select(1f, _e180, _e181)));
    let _e185 = length(_e184);
    let _e188 = select(_e16, (_e184 / vec3(_e185)), _e181);
    let _e194 = max(dot(_e17, _e188), 0f);
    let _e196 = (_e188 + _e33);
    let _e202 = max(dot(_e17, (_e196 * inverseSqrt(max(dot(_e196, _e196), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e216 = (vec3<f32>(0.1875f, 2f, -2f) - varying0_);
    let _e217 = abs(_e216);
    let _e222 = max(max(_e217.x, _e217.y), _e217.z);
    let _e223 = (_e222 > 0f);
    let _e226 = (_e216 / vec3(select(1f, _e222, _e223)));
    let _e227 = length(_e226);
    let _e230 = select(_e16, (_e226 / vec3(_e227)), _e223);
    let _e236 = max(dot(_e17, _e230), 0f);
    let _e238 = (_e230 + _e33);
    let _e244 = max(dot(_e17, (_e238 * inverseSqrt(max(dot(_e238, _e238), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e258 = (vec3<f32>(0.5625f, 2f, -2f) - varying0_);
    let _e259 = abs(_e258);
    let _e264 = max(max(_e259.x, _e259.y), _e259.z);
    let _e265 = (_e264 > 0f);
    let _e268 = (_e258 / vec3(select(1f, _e264, _e265)));
    let _e269 = length(_e268);
    let _e272 = select(_e16, (_e268 / vec3(_e269)), _e265);
    let _e278 = max(dot(_e17, _e272), 0f);
    let _e280 = (_e272 + _e33);
    let _e286 = max(dot(_e17, (_e280 * inverseSqrt(max(dot(_e280, _e280), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e300 = (vec3<f32>(0.9375f, 2f, -2f) - varying0_);
    let _e301 = abs(_e300);
    let _e306 = max(max(_e301.x, _e301.y), _e301.z);
    let _e307 = (_e306 > 0f);
    let _e310 = (_e300 / vec3(select(1f, _e306, _e307)));
    let _e311 = length(_e310);
    let _e314 = select(_e16, (_e310 / vec3(_e311)), _e307);
    let _e320 = max(dot(_e17, _e314), 0f);
    let _e322 = (_e314 + _e33);
    let _e328 = max(dot(_e17, (_e322 * inverseSqrt(max(dot(_e322, _e322), 0.000000000000000000000000000000000000011754944f)))), 0f);
    let _e342 = (vec3<f32>(1.3125f, 2f, -2f) - varying0_);
    let _e343 = abs(_e342);
    let _e348 = max(max(_e343.x, _e343.y), _e343.z);
    let _e349 = (_e348 > 0f);
    let _e352 = (_e342 / vec3(select(1f, _e348, _e349)));
    let _e353 = length(_e352);
    let _e356 = select(_e16, (_e352 / vec3(_e353)), _e349);
    let _e362 = max(dot(_e17, _e356), 0f);
    let _e364 = (_e356 + _e33);
    let _e370 = max(dot(_e17, (_e364 * inverseSqrt(max(dot(_e364, _e364), 0.000000000000000000000000000000000000011754944f)))), 0f);
    return vec4<f32>(clamp(((((((((vec3(0.04f) + ((1f / (1f + ((_e45 * _e50) * 0.1f))) * ((_e59 * _e63) + (select(0f, select(0f, pow(_e76, 40f), (_e76 > 0f)), (_e59 > 0f)) * _e68)))) + ((1f / (1f + ((_e96 * _e101) * 0.1f))) * ((_e110 * _e63) + (select(0f, select(0f, pow(_e118, 40f), (_e118 > 0f)), (_e110 > 0f)) * _e68)))) + ((1f / (1f + ((_e138 * _e143) * 0.1f))) * ((_e152 * _e63) + (select(0f, select(0f, pow(_e160, 40f), (_e160 > 0f)), (_e152 > 0f)) * _e68)))) + ((1f / (1f + ((_e180 * _e185) * 0.1f))) * ((_e194 * _e63) + (select(0f, select(0f, pow(_e202, 40f), (_e202 > 0f)), (_e194 > 0f)) * _e68)))) + ((1f / (1f + ((_e222 * _e227) * 0.1f))) * ((_e236 * _e63) + (select(0f, select(0f, pow(_e244, 40f), (_e244 > 0f)), (_e236 > 0f)) * _e68)))) + ((1f / (1f + ((_e264 * _e269) * 0.1f))) * ((_e278 * _e63) + (select(0f, select(0f, pow(_e286, 40f), (_e286 > 0f)), (_e278 > 0f)) * _e68)))) + ((1f / (1f + ((_e306 * _e311) * 0.1f))) * ((_e320 * _e63) + (select(0f, select(0f, pow(_e328, 40f), (_e328 > 0f)), (_e320 > 0f)) * _e68)))) + ((1f / (1f + ((_e348 * _e353) * 0.1f))) * ((_e362 * _e63) + (select(0f, select(0f, pow(_e370, 40f), (_e370 > 0f)), (_e362 > 0f)) * _e68)))), _e16, vec3(1f)), 1f);
}
