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
    vec3 _e26 = (vec3(2.5, 0.5625, -2.4375) - varying0_);
    vec3 _e27 = abs(_e26);
    vec3 _e35 = (_e26 * (1.0 / max(max(max(_e27.x, _e27.y), _e27.z), 1.1754944e-38)));
    vec3 _e47 = vec3(0.053125, 0.053125, 0.05);
    vec3 _e54 = (vec3(2.5, 0.5625, -1.8125) - varying0_);
    vec3 _e55 = abs(_e54);
    vec3 _e63 = (_e54 * (1.0 / max(max(max(_e55.x, _e55.y), _e55.z), 1.1754944e-38)));
    vec3 _e76 = (vec3(2.5, 0.5625, -1.1875) - varying0_);
    vec3 _e77 = abs(_e76);
    vec3 _e85 = (_e76 * (1.0 / max(max(max(_e77.x, _e77.y), _e77.z), 1.1754944e-38)));
    vec3 _e98 = (vec3(2.5, 0.5625, -0.5625) - varying0_);
    vec3 _e99 = abs(_e98);
    vec3 _e107 = (_e98 * (1.0 / max(max(max(_e99.x, _e99.y), _e99.z), 1.1754944e-38)));
    vec3 _e120 = (vec3(2.5, 1.1875, -2.4375) - varying0_);
    vec3 _e121 = abs(_e120);
    vec3 _e129 = (_e120 * (1.0 / max(max(max(_e121.x, _e121.y), _e121.z), 1.1754944e-38)));
    vec3 _e142 = (vec3(2.5, 1.1875, -1.8125) - varying0_);
    vec3 _e143 = abs(_e142);
    vec3 _e151 = (_e142 * (1.0 / max(max(max(_e143.x, _e143.y), _e143.z), 1.1754944e-38)));
    vec3 _e164 = (vec3(2.5, 1.1875, -1.1875) - varying0_);
    vec3 _e165 = abs(_e164);
    vec3 _e173 = (_e164 * (1.0 / max(max(max(_e165.x, _e165.y), _e165.z), 1.1754944e-38)));
    vec3 _e186 = (vec3(2.5, 1.1875, -0.5625) - varying0_);
    vec3 _e187 = abs(_e186);
    vec3 _e195 = (_e186 * (1.0 / max(max(max(_e187.x, _e187.y), _e187.z), 1.1754944e-38)));
    vec3 _e208 = (vec3(2.5, 1.8125, -2.4375) - varying0_);
    vec3 _e209 = abs(_e208);
    vec3 _e217 = (_e208 * (1.0 / max(max(max(_e209.x, _e209.y), _e209.z), 1.1754944e-38)));
    vec3 _e230 = (vec3(2.5, 1.8125, -1.8125) - varying0_);
    vec3 _e231 = abs(_e230);
    vec3 _e239 = (_e230 * (1.0 / max(max(max(_e231.x, _e231.y), _e231.z), 1.1754944e-38)));
    vec3 _e252 = (vec3(2.5, 1.8125, -1.1875) - varying0_);
    vec3 _e253 = abs(_e252);
    vec3 _e261 = (_e252 * (1.0 / max(max(max(_e253.x, _e253.y), _e253.z), 1.1754944e-38)));
    vec3 _e274 = (vec3(2.5, 1.8125, -0.5625) - varying0_);
    vec3 _e275 = abs(_e274);
    vec3 _e283 = (_e274 * (1.0 / max(max(max(_e275.x, _e275.y), _e275.z), 1.1754944e-38)));
    vec3 _e296 = (vec3(2.5, 2.4375, -2.4375) - varying0_);
    vec3 _e297 = abs(_e296);
    vec3 _e305 = (_e296 * (1.0 / max(max(max(_e297.x, _e297.y), _e297.z), 1.1754944e-38)));
    vec3 _e318 = (vec3(2.5, 2.4375, -1.8125) - varying0_);
    vec3 _e319 = abs(_e318);
    vec3 _e327 = (_e318 * (1.0 / max(max(max(_e319.x, _e319.y), _e319.z), 1.1754944e-38)));
    vec3 _e340 = (vec3(2.5, 2.4375, -1.1875) - varying0_);
    vec3 _e341 = abs(_e340);
    vec3 _e349 = (_e340 * (1.0 / max(max(max(_e341.x, _e341.y), _e341.z), 1.1754944e-38)));
    vec3 _e362 = (vec3(2.5, 2.4375, -0.5625) - varying0_);
    vec3 _e363 = abs(_e362);
    vec3 _e371 = (_e362 * (1.0 / max(max(max(_e363.x, _e363.y), _e363.z), 1.1754944e-38)));
    _fs2p_location0 = vec4(clamp(((((((((((((((((vec3(0.005) + (max(dot(_e16, (_e35 * inversesqrt(max(dot(_e35, _e35), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e63 * inversesqrt(max(dot(_e63, _e63), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e85 * inversesqrt(max(dot(_e85, _e85), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e107 * inversesqrt(max(dot(_e107, _e107), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e129 * inversesqrt(max(dot(_e129, _e129), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e151 * inversesqrt(max(dot(_e151, _e151), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e173 * inversesqrt(max(dot(_e173, _e173), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e195 * inversesqrt(max(dot(_e195, _e195), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e217 * inversesqrt(max(dot(_e217, _e217), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e239 * inversesqrt(max(dot(_e239, _e239), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e261 * inversesqrt(max(dot(_e261, _e261), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e283 * inversesqrt(max(dot(_e283, _e283), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e305 * inversesqrt(max(dot(_e305, _e305), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e327 * inversesqrt(max(dot(_e327, _e327), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e349 * inversesqrt(max(dot(_e349, _e349), 1.1754944e-38)))), 0.0) * _e47)) + (max(dot(_e16, (_e371 * inversesqrt(max(dot(_e371, _e371), 1.1754944e-38)))), 0.0) * _e47)), vec3(0.0), vec3(1.0)), 1.0);
    return;
}

