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
    vec3 _e21 = -(_e13);
    vec3 _e22 = abs(_e21);
    vec3 _e31 = (_e21 * (1.0 / max(max(max(_e22.x, _e22.y), _e22.z), 1.1754944e-38)));
    vec3 _e35 = (_e31 * inversesqrt(max(dot(_e31, _e31), 1.1754944e-38)));
    vec3 _e39 = vec3(0.24913643, 0.49827287, 0.8304548);
    float _e41 = max(dot(_e14, _e39), 0.0);
    vec3 _e47 = (_e39 + _e35);
    vec3 _e63 = vec3(-0.9805807, 0.0, 0.19611613);
    float _e65 = max(dot(_e14, _e63), 0.0);
    vec3 _e75 = (_e63 + _e35);
    vec3 _e93 = (vec3(2.0, 1.0, 2.0) - _e13);
    vec3 _e94 = abs(_e93);
    float _e99 = max(max(_e94.x, _e94.y), _e94.z);
    vec3 _e102 = (_e93 * (1.0 / max(_e99, 1.1754944e-38)));
    float _e103 = dot(_e102, _e102);
    float _e105 = inversesqrt(max(_e103, 1.1754944e-38));
    vec3 _e106 = (_e102 * _e105);
    float _e113 = max(dot(_e14, _e106), 0.0);
    vec3 _e123 = (_e106 + _e35);
    vec3 _e143 = (vec3(-2.0, -1.0, 3.0) - _e13);
    vec3 _e144 = abs(_e143);
    float _e149 = max(max(_e144.x, _e144.y), _e144.z);
    vec3 _e152 = (_e143 * (1.0 / max(_e149, 1.1754944e-38)));
    float _e153 = dot(_e152, _e152);
    float _e155 = inversesqrt(max(_e153, 1.1754944e-38));
    vec3 _e156 = (_e152 * _e155);
    float _e158 = (_e149 * (_e153 * _e155));
    float _e168 = max(dot(_e14, _e156), 0.0);
    vec3 _e179 = (_e156 + _e35);
    vec3 _e198 = (vec3(0.0, 4.0, 1.0) - _e13);
    vec3 _e199 = abs(_e198);
    float _e204 = max(max(_e199.x, _e199.y), _e199.z);
    vec3 _e207 = (_e198 * (1.0 / max(_e204, 1.1754944e-38)));
    float _e208 = dot(_e207, _e207);
    float _e210 = inversesqrt(max(_e208, 1.1754944e-38));
    vec3 _e211 = (_e207 * _e210);
    float _e223 = dot(_e211, vec3(-0.0, 0.9701425, 0.24253562));
    float _e230 = max(dot(_e14, _e211), 0.0);
    vec3 _e240 = (_e211 + _e35);
    vec3 _e258 = (vec3(3.0, 0.0, 0.0) - _e13);
    vec3 _e259 = abs(_e258);
    vec3 _e267 = (_e258 * (1.0 / max(max(max(_e259.x, _e259.y), _e259.z), 1.1754944e-38)));
    vec3 _e271 = (_e267 * inversesqrt(max(dot(_e267, _e267), 1.1754944e-38)));
    float _e284 = max(dot(_e14, _e271), 0.0);
    vec3 _e295 = (_e271 + _e35);
    vec3 _e313 = (vec3(0.0, -3.0, 1.0) - _e13);
    vec3 _e314 = abs(_e313);
    float _e319 = max(max(_e314.x, _e314.y), _e314.z);
    vec3 _e322 = (_e313 * (1.0 / max(_e319, 1.1754944e-38)));
    float _e323 = dot(_e322, _e322);
    float _e325 = inversesqrt(max(_e323, 1.1754944e-38));
    vec3 _e326 = (_e322 * _e325);
    float _e328 = (_e319 * (_e323 * _e325));
    float _e339 = max(dot(_e14, _e326), 0.0);
    vec3 _e349 = (_e326 + _e35);
    VertexOutput _tmp_return = VertexOutput(vec4(_e12.x, _e12.y, ((_e12.z * 2.0) - _e12.w), _e12.w), vec4(clamp(((((((((vec3(0.04) + ((_e41 * vec3(0.28)) + (((_e41 > 0.0) ? pow(max((dot(_e14, _e47) * inversesqrt(max(dot(_e47, _e47), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.3)))) + ((_e65 * vec3(0.35, 0.0, 0.0)) + (((_e65 > 0.0) ? pow(max((dot(_e14, _e75) * inversesqrt(max(dot(_e75, _e75), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.18, 0.0, 0.0)))) + ((1.0 / (1.0 + ((_e99 * (_e103 * _e105)) * 0.25))) * ((_e113 * vec3(0.0, 0.42, 0.0)) + (((_e113 > 0.0) ? pow(max((dot(_e14, _e123) * inversesqrt(max(dot(_e123, _e123), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.3, 0.0))))) + ((1.0 / (0.5 + (_e158 * (0.1 * _e158)))) * ((vec3(0.0, 0.0, 0.02) + (_e168 * vec3(0.0, 0.0, 0.56))) + (((_e168 > 0.0) ? pow(max((dot(_e14, _e179) * inversesqrt(max(dot(_e179, _e179), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.12, 0.12, 0.48))))) + (((1.0 / (1.0 + ((_e204 * (_e208 * _e210)) * 0.05))) * ((_e223 >= 0.70710677) ? pow(max(_e223, 0.70710677), 4.0) : 0.0)) * ((_e230 * vec3(0.63, 0.49, 0.28)) + (((_e230 > 0.0) ? pow(max((dot(_e14, _e240) * inversesqrt(max(dot(_e240, _e240), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.54, 0.48, 0.36))))) + (((_e271.x >= 0.9659258) ? pow(max(_e271.x, 0.9659258), 32.0) : 0.0) * ((vec3(0.0, 0.01, 0.01) + (_e284 * vec3(0.0, 0.49, 0.49))) + (((_e284 > 0.0) ? pow(max((dot(_e14, _e295) * inversesqrt(max(dot(_e295, _e295), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.0, 0.6, 0.6))))) + (((1.0 / (1.0 + (_e328 * (0.05 * _e328)))) * ((-(_e326.y) >= 0.0) ? 1.0 : 0.0)) * ((_e339 * vec3(0.28, 0.0, 0.28)) + (((_e339 > 0.0) ? pow(max((dot(_e14, _e349) * inversesqrt(max(dot(_e349, _e349), 1.1754944e-38))), 1.1754944e-38), 24.0) : 0.0) * vec3(0.24, 0.0, 0.24))))) + vec3(0.02)), vec3(0.0), vec3(1.0)), 1.0));
    gl_Position = _tmp_return.clip_position;
    _vs2fs_location0 = _tmp_return.varying0_;
    return;
}

