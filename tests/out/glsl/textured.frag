#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
    vec3 varying1_;
    vec2 varying2_;
};
uniform sampler2D _group_1_binding_1_fs;

uniform sampler2D _group_1_binding_2_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec2 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec2 varying2_ = _vs2fs_location2;
    uvec3 _e7 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e18 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e7.x, _e7.y), _e7.z))))));
    vec3 _e23 = (_e18 * inversesqrt(max(dot(_e18, _e18), 1.1754944e-38)));
    vec4 _e36 = texture(_group_1_binding_1_fs, vec2(varying2_));
    vec3 _e37 = _e36.xyz;
    vec3 _e40 = (vec3(0.9) * _e37);
    vec4 _e43 = texture(_group_1_binding_2_fs, vec2(varying2_));
    vec3 _e48 = -(varying0_);
    uvec3 _e52 = (floatBitsToUint(_e48) & uvec3(2139095040u));
    vec3 _e63 = (_e48 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e52.x, _e52.y), _e52.z))))));
    vec3 _e73 = (vec3(1.0, 2.0, 3.0) - varying0_);
    uvec3 _e77 = (floatBitsToUint(_e73) & uvec3(2139095040u));
    float _e83 = uintBitsToFloat(max(max(_e77.x, _e77.y), _e77.z));
    vec3 _e88 = (_e73 * uintBitsToFloat((2130706432u - floatBitsToUint(_e83))));
    float _e89 = dot(_e88, _e88);
    float _e91 = inversesqrt(max(_e89, 1.1754944e-38));
    vec3 _e92 = (_e88 * _e91);
    float _e99 = max(dot(_e23, _e92), 0.0);
    vec3 _e101 = (_e92 + (_e63 * inversesqrt(max(dot(_e63, _e63), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((((vec3(0.3) * _e37) * vec3(0.2)) + ((1.0 / (1.0 + (((_e89 * _e91) * _e83) * 0.05))) * ((_e99 * _e40) + (((_e99 > 0.0) ? pow(max((dot(_e23, _e101) * inversesqrt(max(dot(_e101, _e101), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * _e43.xyz)))) + (max(dot(_e23, vec3(-0.6666667, 0.33333334, 0.6666667)), 0.0) * (_e40 * vec3(0.3, 0.3, 0.4)))), vec3(0.0), vec3(1.0)), _e36.w);
    return;
}

