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
    vec3 _e12 = (varying1_ * (1.0 / max(max(max(_e3.x, _e3.y), _e3.z), 1.1754944e-38)));
    vec3 _e16 = (_e12 * inversesqrt(max(dot(_e12, _e12), 1.1754944e-38)));
    vec3 _e29 = -(varying0_);
    vec3 _e30 = abs(_e29);
    vec3 _e38 = (_e29 * (1.0 / max(max(max(_e30.x, _e30.y), _e30.z), 1.1754944e-38)));
    vec3 _e47 = (vec3(2.0, 2.0, 1.0) - varying0_);
    vec3 _e48 = abs(_e47);
    vec3 _e56 = (_e47 * (1.0 / max(max(max(_e48.x, _e48.y), _e48.z), 1.1754944e-38)));
    vec3 _e60 = (_e56 * inversesqrt(max(dot(_e56, _e56), 1.1754944e-38)));
    float _e62 = max(dot(_e16, _e60), 0.0);
    vec3 _e66 = (_e60 + (_e38 * inversesqrt(max(dot(_e38, _e38), 1.1754944e-38))));
    vec4 _e80 = vec4(clamp((vec3(0.04) + ((_e62 * vec3(0.8, 0.15, 0.1)) + (((_e62 > 0.0) ? pow(max((dot(_e16, _e66) * inversesqrt(max(dot(_e66, _e66), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.7)))), vec3(0.0), vec3(1.0)), 1.0);
    vec3 _e81 = abs(varying0_);
    float _e86 = max(max(_e81.x, _e81.y), _e81.z);
    vec3 _e89 = (varying0_ * (1.0 / max(_e86, 1.1754944e-38)));
    float _e90 = dot(_e89, _e89);
    vec3 _e105 = vec3(0.55, 0.6, 0.7);
    _fs2p_location0 = vec4((_e105 + ((_e80.xyz - _e105) * clamp(((4.5 - min((_e86 * (_e90 * inversesqrt(max(_e90, 1.1754944e-38)))), 3.4028235e38)) * 0.4), 0.0, 1.0))), _e80.w);
    return;
}

