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
    vec3 _e41 = (vec3(-2.0, 1.0, 1.0) - varying0_);
    vec3 _e42 = abs(_e41);
    float _e47 = max(max(_e42.x, _e42.y), _e42.z);
    vec3 _e50 = (_e41 * (1.0 / max(_e47, 1.1754944e-38)));
    float _e51 = dot(_e50, _e50);
    float _e53 = inversesqrt(max(_e51, 1.1754944e-38));
    _fs2p_location0 = vec4(clamp(((vec3(0.02, 0.03, 0.02) + (max(dot(_e16, vec3(0.57735026)), 0.0) * vec3(0.3, 0.8, 0.4))) + ((1.0 / (1.0 + ((_e47 * (_e51 * _e53)) * 0.1))) * (max(dot(_e16, (_e50 * _e53)), 0.0) * vec3(0.15, 0.32, 0.12)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

