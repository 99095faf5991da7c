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
    vec3 _e27 = -(_e13);
    vec3 _e28 = abs(_e27);
    vec3 _e37 = (_e27 * (1.0 / max(max(max(_e28.x, _e28.y), _e28.z), 1.1754944e-38)));
    vec3 _e41 = (_e37 * inversesqrt(max(dot(_e37, _e37), 1.1754944e-38)));
    vec3 _e45 = (vec3(2.0) - _e13);
    vec3 _e46 = abs(_e45);
    float _e51 = max(max(_e46.x, _e46.y), _e46.z);
    vec3 _e54 = (_e45 * (1.0 / max(_e51, 1.1754944e-38)));
    float _e55 = dot(_e54, _e54);
    float _e57 = inversesqrt(max(_e55, 1.1754944e-38));
    vec3 _e58 = (_e54 * _e57);
    float _e60 = (_e51 * (_e55 * _e57));
    float _e66 = max(dot(_e14, _e58), 0.0);
    float _e86 = max(dot(_e14, vec3(-0.6666667, 0.6666667, 0.33333334)), 0.0);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + (_e60 * (0.02 * _e60)))) * ((_e66 * vec3(0.6, 0.3, 0.6)) + (((_e66 > 0.0) ? pow(max(dot(reflect(-(_e58), _e14), _e41), 1.1754944e-38), 20.0) : 0.0) * vec3(0.9))))) + ((_e86 * vec3(0.18, 0.09, 0.18)) + (((_e86 > 0.0) ? pow(max(dot(reflect(vec3(0.6666667, -0.6666667, -0.33333334), _e14), _e41), 1.1754944e-38), 20.0) : 0.0) * vec3(0.54)))), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

