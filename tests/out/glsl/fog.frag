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
    vec3 _e33 = -(varying0_);
    vec3 _e34 = abs(_e33);
    vec3 _e46 = (_e33 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e34.x, _e34.y), _e34.z)) & 2139095040u))));
    vec3 _e55 = (vec3(2.0, 2.0, 1.0) - varying0_);
    vec3 _e56 = abs(_e55);
    vec3 _e68 = (_e55 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e56.x, _e56.y), _e56.z)) & 2139095040u))));
    vec3 _e72 = (_e68 * inversesqrt(max(dot(_e68, _e68), 1.1754944e-38)));
    float _e74 = max(dot(_e20, _e72), 0.0);
    vec3 _e78 = (_e72 + (_e46 * inversesqrt(max(dot(_e46, _e46), 1.1754944e-38))));
    vec4 _e92 = vec4(clamp((vec3(0.04) + ((_e74 * vec3(0.8, 0.15, 0.1)) + (((_e74 > 0.0) ? pow(max((dot(_e20, _e78) * inversesqrt(max(dot(_e78, _e78), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.7)))), vec3(0.0), vec3(1.0)), 1.0);
    vec3 _e93 = abs(varying0_);
    float _e98 = max(max(_e93.x, _e93.y), _e93.z);
    vec3 _e105 = (varying0_ * uintBitsToFloat((2130706432u - (floatBitsToUint(_e98) & 2139095040u))));
    float _e106 = dot(_e105, _e105);
    vec3 _e125 = vec3(0.55, 0.6, 0.7);
    _fs2p_location0 = vec4((_e125 + ((_e92.xyz - _e125) * clamp(((4.5 - min(((_e106 * inversesqrt(max(_e106, 1.1754944e-38))) * uintBitsToFloat((floatBitsToUint(_e98) & 2139095040u))), 3.4028235e38)) * 0.4), 0.0, 1.0))), _e92.w);
    return;
}

