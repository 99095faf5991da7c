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
    vec3 _e45 = (vec3(-2.0, 1.0, 1.0) - varying0_);
    vec3 _e46 = abs(_e45);
    float _e51 = max(max(_e46.x, _e46.y), _e46.z);
    vec3 _e58 = (_e45 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e51) & 2139095040u))));
    float _e59 = dot(_e58, _e58);
    float _e61 = inversesqrt(max(_e59, 1.1754944e-38));
    _fs2p_location0 = vec4(clamp(((vec3(0.02, 0.03, 0.02) + (max(dot(_e20, vec3(0.57735026)), 0.0) * vec3(0.3, 0.8, 0.4))) + ((1.0 / (1.0 + (((_e59 * _e61) * uintBitsToFloat((floatBitsToUint(_e51) & 2139095040u))) * 0.1))) * (max(dot(_e20, (_e58 * _e61)), 0.0) * vec3(0.15, 0.32, 0.12)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

