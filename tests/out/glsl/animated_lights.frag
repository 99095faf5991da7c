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
    uvec3 _e6 = (floatBitsToUint(varying1_) & uvec3(2139095040u));
    vec3 _e17 = (varying1_ * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e6.x, _e6.y), _e6.z))))));
    vec3 _e22 = (_e17 * inversesqrt(max(dot(_e17, _e17), 1.1754944e-38)));
    vec3 _e27 = vec3(0.6, 0.6, 0.65);
    vec3 _e33 = -(varying0_);
    uvec3 _e37 = (floatBitsToUint(_e33) & uvec3(2139095040u));
    vec3 _e48 = (_e33 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e37.x, _e37.y), _e37.z))))));
    vec3 _e52 = (_e48 * inversesqrt(max(dot(_e48, _e48), 1.1754944e-38)));
    vec4 _e55 = _group_0_binding_0_fs.lights_0_position;
    vec3 _e57 = _e55.xyz;
    bool _e59 = (_e55.w == 0.0);
    vec3 _e63 = ((_e57 / vec3((_e59 ? 1.0 : _e55.w))) - varying0_);
    uvec3 _e67 = (floatBitsToUint(_e63) & uvec3(2139095040u));
    float _e73 = uintBitsToFloat(max(max(_e67.x, _e67.y), _e67.z));
    vec3 _e78 = (_e63 * uintBitsToFloat((2130706432u - floatBitsToUint(_e73))));
    float _e79 = dot(_e78, _e78);
    float _e81 = inversesqrt(max(_e79, 1.1754944e-38));
    uvec3 _e91 = (floatBitsToUint(_e57) & uvec3(2139095040u));
    vec3 _e102 = (_e57 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e91.x, _e91.y), _e91.z))))));
    vec3 _e107 = (_e59 ? (_e102 * inversesqrt(max(dot(_e102, _e102), 1.1754944e-38))) : (_e78 * _e81));
    float _e110 = max(dot(_e22, _e107), 0.0);
    vec4 _e112 = _group_0_binding_0_fs.lights_0_diffuse;
    vec3 _e120 = (_e107 + _e52);
    vec4 _e135 = _group_0_binding_0_fs.lights_1_position;
    vec3 _e136 = _e135.xyz;
    bool _e138 = (_e135.w == 0.0);
    vec3 _e142 = ((_e136 / vec3((_e138 ? 1.0 : _e135.w))) - varying0_);
    uvec3 _e146 = (floatBitsToUint(_e142) & uvec3(2139095040u));
    float _e152 = uintBitsToFloat(max(max(_e146.x, _e146.y), _e146.z));
    vec3 _e157 = (_e142 * uintBitsToFloat((2130706432u - floatBitsToUint(_e152))));
    float _e158 = dot(_e157, _e157);
    float _e160 = inversesqrt(max(_e158, 1.1754944e-38));
    uvec3 _e170 = (floatBitsToUint(_e136) & uvec3(2139095040u));
    vec3 _e181 = (_e136 * uintBitsToFloat((2130706432u - floatBitsToUint(uintBitsToFloat(max(max(_e170.x, _e170.y), _e170.z))))));
    vec3 _e186 = (_e138 ? (_e181 * inversesqrt(max(dot(_e181, _e181), 1.1754944e-38))) : (_e157 * _e160));
    float _e189 = max(dot(_e22, _e186), 0.0);
    vec4 _e191 = _group_0_binding_0_fs.lights_1_diffuse;
    vec3 _e199 = (_e186 + _e52);
    _fs2p_location0 = vec4(clamp(((vec3(0.04) + ((_e59 ? 1.0 : (1.0 / (1.0 + (((_e79 * _e81) * _e73) * 0.05)))) * ((_e110 * (_e27 * _e112.xyz)) + (((_e110 > 0.0) ? pow(max((dot(_e22, _e120) * inversesqrt(max(dot(_e120, _e120), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.8, 0.64, 0.48))))) + ((_e138 ? 1.0 : (1.0 / (1.0 + (((_e158 * _e160) * _e152) * 0.05)))) * ((_e189 * (_e27 * _e191.xyz)) + (((_e189 > 0.0) ? pow(max((dot(_e22, _e199) * inversesqrt(max(dot(_e199, _e199), 1.1754944e-38))), 1.1754944e-38), 40.0) : 0.0) * vec3(0.48, 0.56, 0.8))))), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

