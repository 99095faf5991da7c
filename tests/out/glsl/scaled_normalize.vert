#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
};
struct VertexOutput {
    vec4 clip_position;
    vec4 varying0_;
};
layout(std140) uniform Transforms_block_0Vertex { Transforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec4 _vs2fs_location0;

void main() {
    vec3 position = _p2vs_location0;
    vec3 normal = _p2vs_location1;
    mat4x4 _e4 = _group_0_binding_0_vs.model_view;
    mat4x4 _e6 = _group_0_binding_0_vs.projection;
    mat3x3 _e8 = _group_0_binding_0_vs.normal_matrix;
    vec4 _e11 = (_e4 * vec4(position, 1.0));
    vec4 _e12 = (_e6 * _e11);
    vec3 _e14 = (_e8 * normal);
    vec3 _e15 = abs(_e14);
    float _e20 = max(max(_e15.x, _e15.y), _e15.z);
    bool _e22 = (_e20 > 0.0);
    vec3 _e28 = vec3(0.0);
    vec3 _e29 = (_e22 ? normalize((_e14 / vec3((_e22 ? _e20 : 1.0)))) : _e28);
    float _e48 = max(dot(_e29, vec3(0.33333334, 0.6666667, 0.6666667)), 0.0);
    float _e58 = max(dot(_e29, vec3(0.18257418, 0.36514837, 0.91287094)), 0.0);
    vec3 _e68 = (_e28 - _e11.xyz);
    vec3 _e69 = abs(_e68);
    float _e74 = max(max(_e69.x, _e69.y), _e69.z);
    bool _e75 = (_e74 > 0.0);
    vec3 _e78 = (_e68 / vec3((_e75 ? _e74 : 1.0)));
    float _e79 = length(_e78);
    vec3 _e82 = (_e75 ? (_e78 / vec3(_e79)) : _e28);
    float _e88 = max(dot(_e29, _e82), 0.0);
    vec3 _e96 = (_e82 + vec3(0.0, 0.0, 1.0));
    float _e102 = max(dot(_e29, (_e96 * inversesqrt(max(dot(_e96, _e96), 1.1754944e-38)))), 0.0);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((_e48 * vec3(0.8, 0.6, 0.2)) + (((_e48 > 0.0) ? ((_e58 > 0.0) ? pow(_e58, 30.0) : 0.0) : 0.0) * vec3(0.7)))) + ((1.0 / (1.0 + ((_e74 * _e79) * 0.1))) * ((_e88 * vec3(0.32, 0.24, 0.08)) + (((_e88 > 0.0) ? ((_e102 > 0.0) ? pow(_e102, 30.0) : 0.0) : 0.0) * vec3(0.28))))), _e28, vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

