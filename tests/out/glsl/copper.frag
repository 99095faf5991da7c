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
smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    uvec3 _e6 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e6.x, _e6.y), _e6.z))))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e39 = -(varying0_);
    uvec3 _e43 = (floatBitsToUint(_e39) & uvec3(2139095040u));
    vec3 _e54 = (_e39 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e43.x, _e43.y), _e43.z))))));
    vec3 _e63 = (vec3(2.0, 3.0, 4.0) - varying0_);
    uvec3 _e67 = (floatBitsToUint(_e63) & uvec3(2139095040u));
    vec3 _e78 = (_e63 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e67.x, _e67.y), _e67.z))))));
    vec3 _e82 = (_e78 * inversesqrt(max(dot(_e78, _e78), 1.1754944e-38)));
    float _e84 = max(dot(_e22, _e82), 0.0);
    vec3 _e88 = (_e82 + (_e54 * inversesqrt(max(dot(_e54, _e54), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.03825, 0.0147, 0.0045) + ((_e84 * vec3(0.7038, 0.27048, 0.0828)) + (((_e84 > 0.0) ? pow(max((dot(_e22, _e88) * inversesqrt(max(dot(_e88, _e88), 1.1754944e-38))), 1.1754944e-38), 12.8) : 0.0) * vec3(0.256777, 0.137622, 0.086014)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

