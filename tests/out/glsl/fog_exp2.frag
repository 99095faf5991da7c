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
    vec3 _e5 = abs(varying1_);
    float _e10 = max(max(_e5.x, _e5.y), _e5.z);
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(_e10) & 2139095040u))));
    float _e18 = dot(_e17, _e17);
    float _e30 = (min(((_e18 * inversesqrt(max(_e18, 1.1754944e-38))) * uintBitsToFloat((floatBitsToUint(_e10) & 2139095040u))), 3.4028235e38) * 0.3);
    vec3 _e37 = vec3(0.9);
    _fs2p_location0 = vec4((_e37 + ((varying0_.xyz - _e37) * clamp(exp2(((_e30 * _e30) * -1.442695)), 0.0, 1.0))), varying0_.w);
    return;
}

