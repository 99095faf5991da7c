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
};
uniform samplerCube _group_1_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    uvec3 _e6 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e6.x, _e6.y), _e6.z))))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    uvec3 _e26 = (floatBitsToUint(varying0_) & uvec3(2139095040u));
    vec3 _e37 = (varying0_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e26.x, _e26.y), _e26.z))))));
    vec3 _e41 = (_e37 * inversesqrt(max(dot(_e37, _e37), 1.1754944e-38)));
    vec4 _e49 = texture(_group_1_binding_1_fs, vec3((_e41 - ((2.0 * dot(_e41, _e22)) * _e22))));
    vec3 _e58 = vec3(0.0);
    vec3 _e70 = (vec3(2.0, 2.0, 3.0) - varying0_);
    uvec3 _e74 = (floatBitsToUint(_e70) & uvec3(2139095040u));
    vec3 _e85 = (_e70 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e74.x, _e74.y), _e74.z))))));
    vec3 _e89 = (_e85 * inversesqrt(max(dot(_e85, _e85), 1.1754944e-38)));
    float _e91 = max(dot(_e22, _e89), 0.0);
    vec3 _e93 = vec3(1.0);
    vec3 _e95 = (_e89 + vec3(0.0, 0.0, 1.0));
    vec4 _e109 = vec4(clamp((vec3(0.02) + ((_e91 * vec3(0.35, 0.35, 0.4)) + (((_e91 > 0.0) ? pow(max((dot(_e22, _e95) * inversesqrt(max(dot(_e95, _e95), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.6)))), _e58, _e93), 1.0);
    _fs2p_location0 = vec4(clamp((_e109.xyz + (vec3(0.5) * _e49.xyz)), _e58, _e93), _e109.w);
    return;
}

