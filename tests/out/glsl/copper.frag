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
    vec3 _e37 = -(varying0_);
    vec3 _e38 = abs(_e37);
    vec3 _e50 = (_e37 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e38.x, _e38.y), _e38.z)) & 2139095040u))));
    vec3 _e59 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e60 = abs(_e59);
    vec3 _e72 = (_e59 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e60.x, _e60.y), _e60.z)) & 2139095040u))));
    vec3 _e76 = (_e72 * inversesqrt(max(dot(_e72, _e72), 1.1754944e-38)));
    float _e78 = max(dot(_e20, _e76), 0.0);
    vec3 _e82 = (_e76 + (_e50 * inversesqrt(max(dot(_e50, _e50), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.03825, 0.0147, 0.0045) + ((_e78 * vec3(0.7038, 0.27048, 0.0828)) + (((_e78 > 0.0) ? pow(max((dot(_e20, _e82) * inversesqrt(max(dot(_e82, _e82), 1.1754944e-38))), 1.1754944e-38), 12.8) : 0.0) * vec3(0.256777, 0.137622, 0.086014)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

