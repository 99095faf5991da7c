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
    vec3 _e34 = (vec3(2.5, 1.5, -1.5) - varying0_);
    vec3 _e35 = abs(_e34);
    vec3 _e47 = (_e34 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e35.x, _e35.y), _e35.z)) & 2139095040u))));
    _fs2p_location0 = vec4(clamp((vec3(0.005) + (max(dot((_e15 * inversesqrt(max(dot(_e15, _e15), 1.1754944e-38))), (_e47 * inversesqrt(max(dot(_e47, _e47), 1.1754944e-38)))), 0.0) * vec3(0.85, 0.85, 0.8))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

