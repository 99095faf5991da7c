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
    vec2 _e40 = (vec2(1.0) / vec2(uvec2(textureSize(_group_1_binding_1_fs, 0).xy)));
    vec2 _e42 = vec2(_e40.x, 0.0);
    vec2 _e44 = vec2(0.0, _e40.y);
    vec4 _e48 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e42)));
    vec4 _e53 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e42)));
    vec4 _e58 = texture(_group_1_binding_1_fs, vec2((varying3_ + _e44)));
    vec4 _e63 = texture(_group_1_binding_1_fs, vec2((varying3_ - _e44)));
    vec3 _e69 = _e18.yzx;
    vec3 _e70 = _e33.zxy;
    vec3 _e71 = _e18.zxy;
    vec3 _e72 = _e33.yzx;
    vec3 _e75 = ((_e69 * _e70) - (_e71 * _e72));
    vec3 _e87 = ((_e18 + (((_e69 * _e75.zxy) - (_e71 * _e75.yzx)) * (_e48.x - _e53.x))) + (((_e72 * _e71) - (_e70 * _e69)) * ((_e58.x - _e63.x) * -(varying2_.w))));
    vec3 _e88 = abs(_e87);
    vec3 _e96 = (_e87 * (1.0 / max(max(max(_e88.x, _e88.y), _e88.z), 1.1754944e-38)));
    vec3 _e100 = (_e96 * inversesqrt(max(dot(_e96, _e96), 1.1754944e-38)));
    vec3 _e112 = -(varying0_);
    vec3 _e113 = abs(_e112);
    vec3 _e121 = (_e112 * (1.0 / max(max(max(_e113.x, _e113.y), _e113.z), 1.1754944e-38)));
    vec3 _e130 = (vec3(2.0, 2.0, 3.0) - varying0_);
    vec3 _e131 = abs(_e130);
    vec3 _e139 = (_e130 * (1.0 / max(max(max(_e131.x, _e131.y), _e131.z), 1.1754944e-38)));
    vec3 _e143 = (_e139 * inversesqrt(max(dot(_e139, _e139), 1.1754944e-38)));
    float _e145 = max(dot(_e100, _e143), 0.0);
    vec3 _e149 = (_e143 + (_e121 * inversesqrt(max(dot(_e121, _e121), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e145 * vec3(0.8, 0.55, 0.35)) + (((_e145 > 0.0) ? pow(max((dot(_e100, _e149) * inversesqrt(max(dot(_e149, _e149), 1.1754944e-38))), 1.1754944e-38), 32.0) : 0.0) * vec3(0.5)))) + (max(dot(_e100, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * vec3(0.12, 0.0825, 0.0875))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

