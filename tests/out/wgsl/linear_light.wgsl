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
    let _e23 = -(varying0_);
    let _e24 = abs(_e23);
    let _e32 = (_e23 * (1f / max(max(max(_e24.x, _e24.y), _e24.z), 0.000000000000000000000000000000000000011754944f)));
    let _e36 = (_e32 * inverseSqrt(max(dot(_e32, _e32), 0.000000000000000000000000000000000000011754944f)));
    let _e42 = (vec3<f32>(-1.3125f, 2f, -2f) - varying0_);
    let _e43 = abs(_e42);
    let _e48 = max(max(_e43.x, _e43.y), _e43.z);
    let _e51 = (_e42 * (1f / max(_e48, 0.000000000000000000000000000000000000011754944f)));
    let _e52 = dot(_e51, _e51);
    let _e54 = inverseSqrt(max(_e52, 0.000000000000000000000000000000000000011754944f));
    let _e55 = (_e51 * _e54);
    let _e62 = max(dot(_e16, _e55), 0f);
    let _e66 = vec3<f32>(0.0375f, 0.059375f, 0.07875f);
    let _e71 = vec3<f32>(0.075f, 0.07125f, 0.0675f);
    let _e72 = (_e55 + _e36);
    let _e90 = (vec3<f32>(-0.9375f, 2f, -2f) - varying0_);
    let _e91 = abs(_e90);
    let _e96 = max(max(_e91.x, _e91.y), _e91.z);
    let _e99 = (_e90 * (1f / max(_e96, 0.000000000000000000000000000000000000011754944f)));
    let _e100 = dot(_e99, _e99);
    let _e102 = inverseSqrt(max(_e100, 0.000000000000000000000000000000000000011754944f));
    let _e103 = (_e99 * _e102);
    let _e110 = max(dot(_e16, _e103), 0f);
    let _e112 = (_e103 + _e36);
    let _e130 = (vec3<f32>(-0.5625f, 2f, -2f) - varying0_);
    let _e131 = abs(_e130);
    let _e136 = max(max(_e131.x, _e131.y), _e131.z);
    let _e139 = (_e130 * (1f / max(_e136, 0.000000000000000000000000000000000000011754944f)));
    let _e140 = dot(_e139, _e139);
    let _e142 = inverseSqrt(max(_e140, 0.000000000000000000000000000000000000011754944f));
    let _e143 = (_e139 * _e142);
    let _e150 = max(dot(_e16, _e143), 0f);
    let _e152 = (_e143 + _e36);
    let _e170 = (vec3<f32>(-0.1875f, 2f, -2f) - varying0_);
    let _e171 = abs(_e170);
    let _e176 = max(max(_e171.x, _e171.y), _e171.z);
    let _e179 = (_e170 * (1f / max(_e176, 0.000000000000000000000000000000000000011754944f)));
    let _e180 = dot(_e179, _e179);
    let _e182 = inverseSqrt(max(_e180, 0.000000000000000000000000000000000000011754944f));
    let _e183 = (_e179 * _e182);
    let _e190 = max(dot(_e16, _e183), 0f);
    let _e192 = (_e183 + _e36);
    let _e210 = (vec3<f32>(0.1875f, 2f, -2f) - varying0_);
    let _e211 = abs(_e210);
    let _e216 = max(max(_e211.x, _e211.y), _e211.z);
    let _e219 = (_e210 * (1f / max(_e216, 0.000000000000000000000000000000000000011754944f)));
    let _e220 = dot(_e219, _e219);
    let _e222 = inverseSqrt(max(_e220, 0.000000000000000000000000000000000000011754944f));
    let _e223 = (_e219 * _e222);
    let _e230 = max(dot(_e16, _e223), 0f);
    let _e232 = (_e223 + _e36);
    let _e250 = (vec3<f32>(0.5625f, 2f, -2f) - varying0_);
    let _e251 = abs(_e250);
    let _e256 = max(max(_e251.x, _e251.y), _e251.z);
    let _e259 = (_e250 * (1f / max(_e256, 0.000000000000000000000000000000000000011754944f)));
    let _e260 = dot(_e259, _e259);
    let _e262 = inverseSqrt(max(_e260, 0.000000000000000000000000000000000000011754944f));
    let _e263 = (_e259 * _e262);
    let _e270 = max(dot(_e16, _e263), 0f);
    let _e272 = (_e263 + _e36);
    let _e290 = (vec3<f32>(0.9375f, 2f, -2f) - varying0_);
    let _e291 = abs(_e290);
    let _e296 = max(max(_e291.x, _e291.y), _e291.z);
    let _e299 = (_e290 * (1f / max(_e296, 0.000000000000000000000000000000000000011754944f)));
    let _e300 = dot(_e299, _e299);
    let _e302 = inverseSqrt(max(_e300, 0.000000000000000000000000000000000000011754944f));
    let _e303 = (_e299 * _e302);
    let _e310 = max(dot(_e16, _e303), 0f);
    let _e312 = (_e303 + _e36);
    let _e330 = (vec3<f32>(1.3125f, 2f, -2f) - varying0_);
    let _e331 = abs(_e330);
    let _e336 = max(max(_e331.x, _e331.y), _e331.z);
    let _e339 = (_e330 * (1f / max(_e336, 0.000000000000000000000000000000000000011754944f)));
    let _e340 = dot(_e339, _e339);
    let _e342 = inverseSqrt(max(_e340, 0.000000000000000000000000000000000000011754944f));
    let _e343 = (_e339 * _e342);
    let _e350 = max(dot(_e16, _e343), 0f);
    let _e352 = (_e343 + _e36);
    return vec4<f32>(clamp(((((((((vec3(0.04f) + ((1f / (1f + ((_e48 * (_e52 * _e54)) * 0.1f))) * ((_e62 * _e66) + (select(0f, pow(max((dot(_e16, _e72) * inverseSqrt(max(dot(_e72, _e72), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e62 > 0f)) * _e71)))) + ((1f / (1f + ((_e96 * (_e100 * _e102)) * 0.1f))) * ((_e110 * _e66) + (select(0f, pow(max((dot(_e16, _e112) * inverseSqrt(max(dot(_e112, _e112), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e110 > 0f)) * _e71)))) + ((1f / (1f + ((_e136 * (_e140 * _e142)) * 0.1f))) * ((_e150 * _e66) + (select(0f, pow(max((dot(_e16, _e152) * inverseSqrt(max(dot(_e152, _e152), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e150 > 0f)) * _e71)))) + ((1f / (1f + ((_e176 * (_e180 * _e182)) * 0.1f))) * ((_e190 * _e66) + (select(0f, pow(max((dot(_e16, _e192) * inverseSqrt(max(dot(_e192, _e192), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e190 > 0f)) * _e71)))) + ((1f / (1f + ((_e216 * (_e220 * _e222)) * 0.1f))) * ((_e230 * _e66) + (select(0f, pow(max((dot(_e16, _e232) * inverseSqrt(max(dot(_e232, _e232), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e230 > 0f)) * _e71)))) + ((1f / (1f + ((_e256 * (_e260 * _e262)) * 0.1f))) * ((_e270 * _e66) + (select(0f, pow(max((dot(_e16, _e272) * inverseSqrt(max(dot(_e272, _e272), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e270 > 0f)) * _e71)))) + ((1f / (1f + ((_e296 * (_e300 * _e302)) * 0.1f))) * ((_e310 * _e66) + (select(0f, pow(max((dot(_e16, _e312) * inverseSqrt(max(dot(_e312, _e312), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e310 > 0f)) * _e71)))) + ((1f / (1f + ((_e336 * (_e340 * _e342)) * 0.1f))) * ((_e350 * _e66) + (select(0f, pow(max((dot(_e16, _e352) * inverseSqrt(max(dot(_e352, _e352), 0.000000000000000000000000000000000000011754944f))), 0.000000000000000000000000000000000000011754944f), 40f), (_e350 > 0f)) * _e71)))), vec3(0f), vec3(1f)), 1f);
}
