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
    vec3 _e27 = vec3(1.0);
    vec3 _e33 = -(varying0_);
    vec3 _e34 = abs(_e33);
    vec3 _e46 = (_e33 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e34.x, _e34.y), _e34.z)) & 2139095040u))));
    vec3 _e50 = (_e46 * inversesqrt(max(dot(_e46, _e46), 1.1754944e-38)));
    vec3 _e56 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e57 = abs(_e56);
    float _e62 = max(max(_e57.x, _e57.y), _e57.z);
    vec3 _e69 = (_e56 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e62) & 2139095040u))));
    float _e70 = dot(_e69, _e69);
    float _e72 = inversesqrt(max(_e70, 1.1754944e-38));
    vec3 _e73 = (_e69 * _e72);
    float _e84 = max(dot(_e20, _e73), 0.0);
    vec3 _e86 = (_e73 + _e50);
    vec3 _e103 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e105 = max(dot(_e20, _e103), 0.0);
    vec3 _e113 = (_e103 + _e50);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + (((_e70 * _e72) * uintBitsToFloat((floatBitsToUint(_e62) & 2139095040u))) * 0.05))) * ((_e84 * vec3(0.2, 0.5, 0.3)) + (((_e84 > 0.0) ? pow(max((dot(_e20, _e86) * inversesqrt(max(dot(_e86, _e86), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * _e27)))) + ((_e105 * vec3(0.04, 0.1, 0.09)) + (((_e105 > 0.0) ? pow(max((dot(_e20, _e113) * inversesqrt(max(dot(_e113, _e113), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * vec3(0.3)))), vec3(0.0), _e27), 1.0);
    return;
}

