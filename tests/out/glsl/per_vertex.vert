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
    vec3 _e13 = _e11.xyz;
    vec3 _e14 = (_e8 * normal);
    vec3 _e21 = vec3(1.0);
    vec3 _e23 = vec3(0.0);
    vec3 _e27 = -(_e13);
    vec3 _e28 = abs(_e27);
    float _e33 = max(max(_e28.x, _e28.y), _e28.z);
    bool _e34 = (_e33 > 0.0);
    vec3 _e39 = (_e34 ? normalize((_e27 / vec3((_e34 ? _e33 : 1.0)))) : _e23);
    vec3 _e45 = (vec3(1.0, 2.0, 3.0) - _e13);
    vec3 _e46 = abs(_e45);
    float _e51 = max(max(_e46.x, _e46.y), _e46.z);
    bool _e52 = (_e51 > 0.0);
    vec3 _e55 = (_e45 / vec3((_e52 ? _e51 : 1.0)));
    float _e56 = length(_e55);
    vec3 _e59 = (_e52 ? (_e55 / vec3(_e56)) : _e23);
    float _e65 = max(dot(_e14, _e59), 0.0);
    vec3 _e67 = (_e59 + _e39);
    float _e74 = max(dot(_e14, (_e67 * inversesqrt(max(dot(_e67, _e67), 1.1754944e-38)))), 0.0);
    vec3 _e87 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e89 = max(dot(_e14, _e87), 0.0);
    vec3 _e97 = (_e87 + _e39);
    float _e103 = max(dot(_e14, (_e97 * inversesqrt(max(dot(_e97, _e97), 1.1754944e-38)))), 0.0);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + ((_e51 * _e56) * 0.05))) * ((_e65 * vec3(0.2, 0.5, 0.3)) + (((_e65 > 0.0) ? ((_e74 > 0.0) ? pow(_e74, 96.0) : 0.0) : 0.0) * _e21)))) + ((_e89 * vec3(0.04, 0.1, 0.09)) + (((_e89 > 0.0) ? ((_e103 > 0.0) ? pow(_e103, 96.0) : 0.0) : 0.0) * vec3(0.3)))), _e23, _e21), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

