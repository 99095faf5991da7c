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
    uvec3 _e31 = (floatBitsToUint(_e27) & uvec3(2139095040u));
    vec3 _e42 = (_e27 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e31.x, _e31.y), _e31.z))))));
    vec3 _e47 = (_e42 * inversesqrt(max(dot(_e42, _e42), 1.1754944e-38)));
    vec3 _e53 = (vec3(1.0, 2.0, 3.0) - _e13);
    uvec3 _e57 = (floatBitsToUint(_e53) & uvec3(2139095040u));
    float _e63 = uintBitsToFloat(max(max(_e57.x, _e57.y), _e57.z));
    vec3 _e68 = (_e53 * uintBitsToFloat((2130706432u - floatBitsToUint(_e63))));
    float _e69 = dot(_e68, _e68);
    float _e71 = inversesqrt(max(_e69, 1.1754944e-38));
    vec3 _e72 = (_e68 * _e71);
    float _e79 = max(dot(_e14, _e72), 0.0);
    vec3 _e81 = (_e72 + _e47);
    vec3 _e98 = vec3(-0.6666667, 0.33333334, 0.6666667);
    float _e100 = max(dot(_e14, _e98), 0.0);
    vec3 _e108 = (_e98 + _e47);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((vec3(0.04) + ((1.0 / (1.0 + (((_e69 * _e71) * _e63) * 0.05))) * ((_e79 * vec3(0.2, 0.5, 0.3)) + (((_e79 > 0.0) ? pow(max((dot(_e14, _e81) * inversesqrt(max(dot(_e81, _e81), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * _e21)))) + ((_e100 * vec3(0.04, 0.1, 0.09)) + (((_e100 > 0.0) ? pow(max((dot(_e14, _e108) * inversesqrt(max(dot(_e108, _e108), 1.1754944e-38))), 1.1754944e-38), 96.0) : 0.0) * vec3(0.3)))), vec3(0.0), _e21), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

