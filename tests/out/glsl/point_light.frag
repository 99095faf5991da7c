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
    vec3 _e36 = (vec3(2.5, 1.5, -1.5) - varying0_);
    uvec3 _e40 = (floatBitsToUint(_e36) & uvec3(2139095040u));
    vec3 _e51 = (_e36 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e40.x, _e40.y), _e40.z))))));
    _fs2p_location0 = vec4(clamp((vec3(0.005) + (max(dot((_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38))), (_e51 * inversesqrt(max(dot(_e51, _e51), 1.1754944e-38)))), 0.0) * vec3(0.85, 0.85, 0.8))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

