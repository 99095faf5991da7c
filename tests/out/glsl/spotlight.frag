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
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e30 = vec3(0.01);
    vec3 _e31 = -(varying0_);
    uvec3 _e35 = (floatBitsToUint(_e31) & uvec3(2139095040u));
    vec3 _e46 = (_e31 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e35.x, _e35.y), _e35.z))))));
    vec3 _e57 = (vec3(0.0, 3.0, 3.0) - varying0_);
    uvec3 _e61 = (floatBitsToUint(_e57) & uvec3(2139095040u));
    float _e67 = uintBitsToFloat(max(max(_e61.x, _e61.y), _e61.z));
    vec3 _e72 = (_e57 * uintBitsToFloat((2130706432u - floatBitsToUint(_e67))));
    float _e73 = dot(_e72, _e72);
    float _e75 = inversesqrt(max(_e73, 1.1754944e-38));
    vec3 _e76 = (_e72 * _e75);
    float _e78 = ((_e73 * _e75) * _e67);
    float _e90 = dot(_e76, vec3(-0.0, 0.70710677, 0.70710677));
    float _e97 = max(dot(_e22, _e76), 0.0);
    vec3 _e106 = (_e76 + (_e46 * inversesqrt(max(dot(_e46, _e46), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((_e30 + (((1.0 / (1.0 + (_e78 * (0.1 + (0.02 * _e78))))) * ((_e90 >= 0.8660254) ? pow(max(_e90, 0.8660254), 8.0) : 0.0)) * ((_e30 + (_e97 * vec3(0.6, 0.57, 0.56))) + (((_e97 > 0.0) ? pow(max((dot(_e22, _e106) * inversesqrt(max(dot(_e106, _e106), 1.1754944e-38))), 1.1754944e-38), 48.0) : 0.0) * vec3(0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

