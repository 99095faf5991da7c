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
    vec3 _e27 = -(_e13);
    vec3 _e28 = abs(_e27);
    vec3 _e37 = (_e27 * (1.0 / max(max(max(_e28.x, _e28.y), _e28.z), 1.1754944e-38)));
    vec3 _e41 = (_e37 * inversesqrt(max(dot(_e37, _e37), 1.1754944e-38)));
    vec3 _e47 = (vec3(1.0, 2.0, 3.0) - _e13);
    vec3 _e48 = abs(_e47);
    float _e53 = max(max(_e48.x, _e48.y), _e48.z);
    vec3 _e56 = (_e47 * (1.0 / max(_e53, 1.1754944e-38)));
    float _e57 = dot(_e56, _e56);
    float _e59 = inversesqrt(max(_e57, 1.1754944e-38));
    vec3 _e60 = (_e56 * _e59);
    float _e67 = max(dot(_e14, _e60), 0.0);
    vec3 _e69 = (_e60 + _e41);
    vec3 _e86 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e88 = max(dot(_e14, _e86), 0.0);
    vec3 _e96 = (_e86 + _e41);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + ((_e53 * (_e57 * _e59)) * 0.05))) * ((_e67 * vec3(0.2, 0.5, 0.3)) + (((_e67 > 0.0) ? pow(max((dot(_e14, _e69) * inversesqrt(max(dot(_e69, _e69), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * _e21)))) + ((_e88 * vec3(0.04, 0.1, 0.09)) + (((_e88 > 0.0) ? pow(max((dot(_e14, _e96) * inversesqrt(max(dot(_e96, _e96), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * vec3(0.3)))), vec3(0.0), _e21), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

