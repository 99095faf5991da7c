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
    vec3 _e31 = -(varying0_);
    vec3 _e32 = abs(_e31);
    vec3 _e40 = (_e31 * (1.0 / max(max(max(_e32.x, _e32.y), _e32.z), 1.1754944e-38)));
    vec3 _e49 = (vec3(2.0, 3.0, 4.0) - varying0_);
    vec3 _e50 = abs(_e49);
    vec3 _e58 = (_e49 * (1.0 / max(max(max(_e50.x, _e50.y), _e50.z), 1.1754944e-38)));
    vec3 _e62 = (_e58 * inversesqrt(max(dot(_e58, _e58), 1.1754944e-38)));
    float _e64 = max(dot(_e16, _e62), 0.0);
    vec3 _e68 = (_e62 + (_e40 * inversesqrt(max(dot(_e40, _e40), 1.1754944e-38))));
    _fs2p_location0 = vec4(clamp((vec3(0.01, 0.01, 0.016) + ((_e64 * vec3(0.5, 0.3, 0.2)) + (((_e64 * 6.7708335) * pow(max((dot(_e16, _e68) * inversesqrt(max(dot(_e68, _e68), 1.1754944e-38))), 1.1754944e-38), 48.0)) * vec3(0.5)))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

