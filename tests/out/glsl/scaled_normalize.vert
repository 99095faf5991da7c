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
    vec3 _e27 = (_e14 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e15.x, _e15.y), _e15.z)) & 2139095040u))));
    vec3 _e32 = (_e27 * inversesqrt(max(dot(_e27, _e27), 1.1754944e-38)));
    vec3 _e41 = vec3(0.0);
    float _e54 = max(dot(_e32, vec3(0.33333334, 0.6666667, 0.6666667)), 0.0);
    vec3 _e73 = (_e41 - _e11.xyz);
    vec3 _e74 = abs(_e73);
    float _e79 = max(max(_e74.x, _e74.y), _e74.z);
    vec3 _e86 = (_e73 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e79) & 2139095040u))));
    float _e87 = dot(_e86, _e86);
    float _e89 = inversesqrt(max(_e87, 1.1754944e-38));
    vec3 _e90 = (_e86 * _e89);
    float _e101 = max(dot(_e32, _e90), 0.0);
    vec3 _e109 = (_e90 + vec3(0.0, 0.0, 1.0));
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((_e54 * vec3(0.8, 0.6, 0.2)) + (((_e54 > 0.0) ? pow(max((dot(_e32, vec3(0.33333334, 0.6666667, 1.6666666)) * 0.5477226), 1.1754944e-38), 30.0) : 0.0) * vec3(0.7)))) + ((1.0 / (1.0 + (((_e87 * _e89) * uintBitsToFloat((floatBitsToUint(_e79) & 2139095040u))) * 0.1))) * ((_e101 * vec3(0.32, 0.24, 0.08)) + (((_e101 > 0.0) ? pow(max((dot(_e32, _e109) * inversesqrt(max(dot(_e109, _e109), 1.1754944e-38))), 1.1754944e-38), 30.0) : 0.0) * vec3(0.28))))), _e41, vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

