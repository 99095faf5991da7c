#version 330 core
struct Transforms {
    mat4x4 model_view;
    mat4x4 projection;
    mat3x3 normal_matrix;
    vec4 lights_0_position;
    vec4 lights_0_diffuse;
    vec4 lights_1_position;
    vec4 lights_1_diffuse;
};
struct VertexOutput {
    vec4 clip_position;
    vec3 varying0_;
    vec3 varying1_;
};
layout(std140) uniform Transforms_block_0Fragment { Transforms _group_0_binding_0_fs; };

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    vec3 varying0_ = _vs2fs_location0;
    vec3 varying1_ = _vs2fs_location1;
    vec3 _e3 = abs(varying1_);
    vec3 _e15 = (varying1_ * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e3.x, _e3.y), _e3.z)) & 2139095040u))));
    vec3 _e20 = (_e15 * inversesqrt(max(dot(_e15, _e15), 1.1754944e-38)));
    vec3 _e25 = vec3(0.6, 0.6, 0.65);
    vec3 _e31 = -(varying0_);
    vec3 _e32 = abs(_e31);
    vec3 _e44 = (_e31 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e32.x, _e32.y), _e32.z)) & 2139095040u))));
    vec3 _e48 = (_e44 * inversesqrt(max(dot(_e44, _e44), 1.1754944e-38)));
    vec4 _e51 = _group_0_binding_0_fs.lights_0_position;
    vec3 _e53 = _e51.xyz;
    bool _e55 = (_e51.w == 0.0);
    vec3 _e59 = ((_e53 / vec3((_e55 ? 1.0 : _e51.w))) - varying0_);
    vec3 _e60 = abs(_e59);
    float _e65 = max(max(_e60.x, _e60.y), _e60.z);
    vec3 _e72 = (_e59 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e65) & 2139095040u))));
    float _e73 = dot(_e72, _e72);
    float _e75 = inversesqrt(max(_e73, 1.1754944e-38));
    vec3 _e86 = abs(_e53);
    vec3 _e98 = (_e53 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e86.x, _e86.y), _e86.z)) & 2139095040u))));
    vec3 _e103 = (_e55 ? (_e98 * inversesqrt(max(dot(_e98, _e98), 1.1754944e-38))) : (_e72 * _e75));
    float _e106 = max(dot(_e20, _e103), 0.0);
    vec4 _e108 = _group_0_binding_0_fs.lights_0_diffuse;
    vec3 _e116 = (_e103 + _e48);
    vec4 _e131 = _group_0_binding_0_fs.lights_1_position;
    vec3 _e132 = _e131.xyz;
    bool _e134 = (_e131.w == 0.0);
    vec3 _e138 = ((_e132 / vec3((_e134 ? 1.0 : _e131.w))) - varying0_);
    vec3 _e139 = abs(_e138);
    float _e144 = max(max(_e139.x, _e139.y), _e139.z);
    vec3 _e151 = (_e138 * uintBitsToFloat((2130706432u - (floatBitsToUint(_e144) & 2139095040u))));
    float _e152 = dot(_e151, _e151);
    float _e154 = inversesqrt(max(_e152, 1.1754944e-38));
    vec3 _e165 = abs(_e132);
    vec3 _e177 = (_e132 * uintBitsToFloat((2130706432u - (floatBitsToUint(max(max(_e165.x, _e165.y), _e165.z)) & 2139095040u))));
    vec3 _e182 = (_e134 ? (_e177 * inversesqrt(max(dot(_e177, _e177), 1.1754944e-38))) : (_e151 * _e154));
    float _e185 = max(dot(_e20, _e182), 0.0);
    vec4 _e187 = _group_0_binding_0_fs.lights_1_diffuse;
    vec3 _e195 = (_e182 + _e48);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e55 ? 1.0 : (1.0 / (1.0 + (((_e73 * _e75) * uintBitsToFloat((floatBitsToUint(_e65) & 2139095040u))) * 0.05)))) * ((_e106 * (_e25 * _e108.xyz)) + (((_e106 > 0.0) ? pow(max((dot(_e20, _e116) * inversesqrt(max(dot(_e116, _e116), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.8, 0.64, 0.48))))) + ((_e134 ? 1.0 : (1.0 / (1.0 + (((_e152 * _e154) * uintBitsToFloat((floatBitsToUint(_e144) & 2139095040u))) * 0.05)))) * ((_e185 * (_e25 * _e187.xyz)) + (((_e185 > 0.0) ? pow(max((dot(_e20, _e195) * inversesqrt(max(dot(_e195, _e195), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.48, 0.56, 0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

