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
    vec3 _e3 = abs(varying1_);
    vec3 _e15 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    vec3 _e20 = (_e15 * inversesqrt(max(dot(_e15, _e15), 1.1754944e-38)));
    vec3 _e35 = -(varying0_);
    vec3 _e36 = abs(_e35);
    vec3 _e48 = (_e35 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e36.x, _e36.y), _e36.z)) & 2139095040u))));
    vec3 _e57 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e58 = abs(_e57);
    vec3 _e70 = (_e57 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e58.x, _e58.y), _e58.z)) & 2139095040u))));
    vec3 _e74 = (_e70 * inversesqrt(max(dot(_e70, _e70), 1.1754944e-38)));
    float _e76 = max(dot(_e20, _e74), 0.0);
    vec3 _e80 = (_e74 + (_e48 * inversesqrt(max(dot(_e48, _e48), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.01, 0.01, 0.016) + ((_e76 * vec3(0.5, 0.3, 0.2)) + (((_e76 * 6.7708335) * pow(max((dot(_e20, _e80) * inversesqrt(max(dot(_e80, _e80), 1.1754944e-38))), 1.1754944e-38), 48.0)) * vec3(0.5)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

