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
    vec3 _e23 = vec3(1.0);
    vec3 _e29 = -(varying0_);
    vec3 _e30 = abs(_e29);
    vec3 _e38 = (_e29 * (1.0 / max(max(max(_e30.x, _e30.y), _e30.z), 1.1754944e-38)));
    vec3 _e42 = (_e38 * inversesqrt(max(dot(_e38, _e38), 1.1754944e-38)));
    vec3 _e48 = (vec3(1.0, 2.0, 3.0) - varying0_);
    vec3 _e49 = abs(_e48);
    float _e54 = max(max(_e49.x, _e49.y), _e49.z);
    vec3 _e57 = (_e48 * (1.0 / max(_e54, 1.1754944e-38)));
    float _e58 = dot(_e57, _e57);
    float _e60 = inversesqrt(max(_e58, 1.1754944e-38));
    vec3 _e61 = (_e57 * _e60);
    float _e68 = max(dot(_e16, _e61), 0.0);
    vec3 _e70 = (_e61 + _e42);
    vec3 _e87 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e89 = max(dot(_e16, _e87), 0.0);
    vec3 _e97 = (_e87 + _e42);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + ((_e54 * (_e58 * _e60)) * 0.05))) * ((_e68 * vec3(0.2, 0.5, 0.3)) + (((_e68 > 0.0) ? pow(max((dot(_e16, _e70) * inversesqrt(max(dot(_e70, _e70), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * _e23)))) + ((_e89 * vec3(0.04, 0.1, 0.09)) + (((_e89 > 0.0) ? pow(max((dot(_e16, _e97) * inversesqrt(max(dot(_e97, _e97), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * vec3(0.3)))), vec3(0.0), _e23), 1.0);
    return;
}

