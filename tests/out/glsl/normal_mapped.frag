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
    vec4 varying2_;
    vec2 varying3_;
};
uniform sampler2D _group_1_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec4 _vs2fs_location2;
smooth in vec2 _vs2fs_location3;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec4 varying2_ = _vs2fs_location2;
    vec2 varying3_ = _vs2fs_location3;
    vec3 _e5 = abs(varying1_);
    vec3 _e14 = (varying1_ * (1.0 / max(max(max(_e5.x, _e5.y), _e5.z), 1.1754944e-38)));
    vec3 _e18 = (_e14 * inversesqrt(max(dot(_e14, _e14), 1.1754944e-38)));
    vec3 _e20 = varying2_.xyz;
    vec3 _e21 = abs(_e20);
    vec3 _e29 = (_e20 * (1.0 / max(max(max(_e21.x, _e21.y), _e21.z), 1.1754944e-38)));
    vec3 _e33 = (_e29 * inversesqrt(max(dot(_e29, _e29), 1.1754944e-38)));
    vec4 _e45 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e49 = vec3(1.0);
    vec3 _e51 = ((_e45.xyz * 2.0) - _e49);
    vec3 _e59 = (((_e33 * _e51.x) + ((((_e18.yzx * _e33.zxy) - (_e18.zxy * _e33.yzx)) * varying2_.w) * _e51.y)) + (_e18 * _e51.z));
    vec3 _e60 = abs(_e59);
    vec3 _e68 = (_e59 * (1.0 / max(max(max(_e60.x, _e60.y), _e60.z), 1.1754944e-38)));
    vec3 _e72 = (_e68 * inversesqrt(max(dot(_e68, _e68), 1.1754944e-38)));
    vec3 _e84 = -(varying0_);
    vec3 _e85 = abs(_e84);
    vec3 _e93 = (_e84 * (1.0 / max(max(max(_e85.x, _e85.y), _e85.z), 1.1754944e-38)));
    vec3 _e102 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e103 = abs(_e102);
    vec3 _e111 = (_e102 * (1.0 / max(max(max(_e103.x, _e103.y), _e103.z), 1.1754944e-38)));
    vec3 _e115 = (_e111 * inversesqrt(max(dot(_e111, _e111), 1.1754944e-38)));
    float _e117 = max(dot(_e72, _e115), 0.0);
    vec3 _e119 = (_e115 + (_e93 * inversesqrt(max(dot(_e93, _e93), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e117 * vec3(0.7, 0.7, 0.75)) + (((_e117 > 0.0) ? pow(max((dot(_e72, _e119) * inversesqrt(max(dot(_e119, _e119), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.6)))) + (max(dot(_e72, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.14, 0.14, 0.225))), vec3(0.0), _e49), 1.0);
    return;
}

