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
    vec2 varying2_;
};
uniform sampler2D _group_1_binding_1_fs;

uniform sampler2D _group_1_binding_2_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec2 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec2 varying2_ = _vs2fs_location2;
    vec3 _e4 = abs(varying1_);
    vec3 _e13 = (varying1_ * (1.0 / max(max(max(_e4.x, _e4.y), _e4.z), 1.1754944e-38)));
    vec3 _e17 = (_e13 * inversesqrt(max(dot(_e13, _e13), 1.1754944e-38)));
    vec4 _e30 = texture(_group_1_binding_1_fs, vec2(varying2_));
    vec3 _e31 = _e30.xyz;
    vec3 _e34 = (vec3(0.9) * _e31);
    vec4 _e37 = texture(_group_1_binding_2_fs, vec2(varying2_));
    vec3 _e42 = -(varying0_);
    vec3 _e43 = abs(_e42);
    vec3 _e51 = (_e42 * (1.0 / max(max(max(_e43.x, _e43.y), _e43.z), 1.1754944e-38)));
    vec3 _e61 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e62 = abs(_e61);
    float _e67 = max(max(_e62.x, _e62.y), _e62.z);
    vec3 _e70 = (_e61 * (1.0 / max(_e67, 1.1754944e-38)));
    float _e71 = dot(_e70, _e70);
    float _e73 = inversesqrt(max(_e71, 1.1754944e-38));
    vec3 _e74 = (_e70 * _e73);
    float _e81 = max(dot(_e17, _e74), 0.0);
    vec3 _e83 = (_e74 + (_e51 * inversesqrt(max(dot(_e51, _e51), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((((vec3(0.3) * _e31) * vec3(0.2)) + ((1.0 / (1.0 + ((_e67 * (_e71 * _e73)) * 0.05))) * ((_e81 * _e34) + (((_e81 > 0.0) ? pow(max((dot(_e17, _e83) * inversesqrt(max(dot(_e83, _e83), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * _e37.xyz)))) + (max(dot(_e17, vec3(-0.6666667, 0.33333334, 0.6666667)), 0.0) * (_e34 * vec3(0.3, 0.3, 0.4)))), vec3(0.0), vec3(1.0)), _e30.w);
    return;
}

