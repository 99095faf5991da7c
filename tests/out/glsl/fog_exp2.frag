#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
    vec3 varying1_;
};
smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec4 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    uvec3 _e8 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    float _e14 = uintBitsToFloat(max(max(_e8.x, _e8.y), _e8.z));
    vec3 _e19 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(_e14))));
    float _e20 = dot(_e19, _e19);
    float _e28 = (min(((_e20 * inversesqrt(max(_e20, 1.1754944e-38))) * _e14), 3.4028235e38) * 0.3);
    vec3 _e35 = vec3(0.9);
    _fs2p_location0 = vec4((_e35 + ((varying0_.xyz - _e35) * clamp(exp2(((_e28 * _e28) * -1.442695)), 0.0, 1.0))), varying0_.w);
    return;
}

