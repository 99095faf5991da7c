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
    vec3 _e47 = (vec3(-2.0, 1.0, 1.0) - varying0_);
    uvec3 _e51 = (floatBitsToUint(_e47) & uvec3(2139095040u));
    float _e57 = uintBitsToFloat(max(max(_e51.x, _e51.y), _e51.z));
    vec3 _e62 = (_e47 * uintBitsToFloat((2130706432u - floatBitsToUint(_e57))));
    float _e63 = dot(_e62, _e62);
    float _e65 = inversesqrt(max(_e63, 1.1754944e-38));
    _fs2p_location0 = vec4(clamp(((vec3(0.02, 0.03, 0.02) + (max(dot(_e22, vec3(0.57735026)), 0.0) * vec3(0.3, 0.8, 0.4))) + ((1.0 / (1.0 + (((_e63 * _e65) * _e57) * 0.1))) * (max(dot(_e22, (_e62 * _e65)), 0.0) * vec3(0.15, 0.32, 0.12)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

