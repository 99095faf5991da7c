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

uniform sampler2D _group_1_binding_2_fs;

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
    vec4 _e45 = texture(_group_1_binding_2_fs, vec2(varying3_));
    vec3 _e49 = vec3(1.0);
    vec3 _e51 = ((_e45.xyz * 2.0) - _e49);
    vec3 _e59 = (((_e33 * _e51.x) + ((((_e18.yzx * _e33.zxy) - (_e18.zxy * _e33.yzx)) * varying2_.w) * _e51.y)) + (_e18 * _e51.z));
    vec3 _e60 = abs(_e59);
    vec3 _e68 = (_e59 * (1.0 / max(max(max(_e60.x, _e60.y), _e60.z), 1.1754944e-38)));
    vec3 _e72 = (_e68 * inversesqrt(max(dot(_e68, _e68), 1.1754944e-38)));
    vec4 _e84 = texture(_group_1_binding_1_fs, vec2(varying3_));
    vec3 _e85 = _e84.xyz;
    vec3 _e91 = -(varying0_);
    vec3 _e92 = abs(_e91);
    vec3 _e100 = (_e91 * (1.0 / max(max(max(_e92.x, _e92.y), _e92.z), 1.1754944e-38)));
    vec3 _e110 = (vec3(2.0, 2.5, 3.0) - varying0_);
    vec3 _e111 = abs(_e110);
    float _e116 = max(max(_e111.x, _e111.y), _e111.z);
    vec3 _e119 = (_e110 * (1.0 / max(_e116, 1.1754944e-38)));
    float _e120 = dot(_e119, _e119);
    float _e122 = inversesqrt(max(_e120, 1.1754944e-38));
    vec3 _e123 = (_e119 * _e122);
    float _e130 = max(dot(_e72, _e123), 0.0);
    vec3 _e132 = (_e123 + (_e100 * inversesqrt(max(dot(_e100, _e100), 1.1754944e-38))));
    vec4 _e160 = vec4(clamp(((((vec3(0.35) * _e85) * vec3(0.2)) + ((1.0 / (1.0 + ((_e116 * (_e120 * _e122)) * 0.02))) * ((_e130 * _e85) + (((_e130 > 0.0) ? pow(max((dot(_e72, _e132) * inversesqrt(max(dot(_e132, _e132), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.5, 0.5, 0.45))))) + (max(dot(_e72, vec3(-0.6666667, -0.33333334, 0.6666667)), 0.0) * (_e85 * vec3(0.25, 0.25, 0.3)))), vec3(0.0), _e49), _e84.w);
    _fs2p_location0 = vec4(((_e160.x <= 0.0031308) ? (_e160.x * 12.92) : ((pow(max(_e160.x, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e160.y <= 0.0031308) ? (_e160.y * 12.92) : ((pow(max(_e160.y, 0.0031308), 0.41666666) * 1.055) - 0.055)), ((_e160.z <= 0.0031308) ? (_e160.z * 12.92) : ((pow(max(_e160.z, 0.0031308), 0.41666666) * 1.055) - 0.055)), _e160.w);
    return;
}

