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
    vec3 _e37 = -(varying0_);
    uvec3 _e41 = (floatBitsToUint(_e37) & uvec3(2139095040u));
    vec3 _e52 = (_e37 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e41.x, _e41.y), _e41.z))))));
    vec3 _e61 = (vec3(2.0, 3.0, 4.0) - varying0_);
    uvec3 _e65 = (floatBitsToUint(_e61) & uvec3(2139095040u));
    vec3 _e76 = (_e61 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e65.x, _e65.y), _e65.z))))));
    vec3 _e80 = (_e76 * inversesqrt(max(dot(_e76, _e76), 1.1754944e-38)));
    float _e82 = max(dot(_e22, _e80), 0.0);
    vec3 _e86 = (_e80 + (_e52 * inversesqrt(max(dot(_e52, _e52), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.01, 0.01, 0.016) + ((_e82 * vec3(0.5, 0.3, 0.2)) + (((_e82 * 6.7708335) * pow(max((dot(_e22, _e86) * inversesqrt(max(dot(_e86, _e86), 1.1754944e-38))), 1.1754944e-38), 48.0)) * vec3(0.5)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

