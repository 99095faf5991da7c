#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
};
smooth in vec3 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    uvec3 _e5 = (floatBitsToUint(varying0_) & uvec3(2139095040u));
    vec3 _e16 = (varying0_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e5.x, _e5.y), _e5.z))))));
    vec3 _e21 = (_e16 * inversesqrt(max(dot(_e16, _e16), 1.1754944e-38)));
    float _e35 = max(dot(_e21, vec3(0.33333334, 0.6666667, 0.6666667)), 0.0);
    _fs2p_location0 = vec4(clamp(((_e35 * vec3(0.01)) + (((_e35 > 0.0) ? pow(max((dot(_e21, vec3(0.33333334, 0.6666667, 1.6666666)) * 0.5477226), 1.1754944e-38), 32.0) : 0.0) * vec3(0.5))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

