struct Transforms {
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) varying0_: vec3<f32>,
    @location(1) varying1_: vec3<f32>,
}

@group(0) @binding(0) 
var<uniform> transforms: Transforms;

@vertex 
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let _e4 = transforms.model_view;
    let _e6 = transforms.projection;
    let _e8 = transforms.normal_matrix;
    let _e11 = (_e4 * vec4<f32>(position, 1f));
    return VertexOutput((_e6 * _e11), _e11.xyz, (_e8 * normal));
}

@fragment 
fn fs_main(@location(0) varying0_: vec3<f32>, @location(1) varying1_: vec3<f32>) -> @location(0) vec4<f32> {
    let _e3 = abs(varying1_);
    let _e8 = max(max(_e3.x, _e3.y), _e3.z);
    let _e10 = (_e8 > 0f);
    let _e16 = vec3(0f);
    let _e17 = select(_e16, normalize((varying1_ / vec3(select(1f, _e8, _e10)))), _e10);
    let _e22 = vec3(0.01f);
    let _e23 = -(varying0_);
    let _e24 = abs(_e23);
    let _e29 = max(max(_e24.x, _e24.y), _e24.z);
    let _e30 = (_e29 > 0f);
    let _e40 = (vec3<f32>(0f, 3f, 3f) - varying0_);
    let _e41 = abs(_e40);
    let _e46 = max(max(_e41.x, _e41.y), _e41.z);
    let _e47 = (_e46 > 0f);
    let _e50 = (_e40 / vec3(select(1f, _e46, _e47)));
    let _e51 = length(_e50);
    let _e54 = select(_e16, (_e50 / vec3(_e51)), _e47);
    let _e55 = (_e46 * _e51);
    let _e67 = dot(_e54, vec3<f32>(-0f, 0.70710677f, 0.70710677f));
    let _e77 = max(dot(_e17, _e54), 0f);
    let _e86 = (_e54 + select(_e16, normalize((_e23 / vec3(select(1f, _e29, _e30)))), _e30));
    let _e87 = abs(_e86);
    let _e92 = max(max(_e87.x, _e87.y), _e87.z);
    let _e93 = (_e92 > 0f);
    let _e100 = max(dot(_e17, select(_e16, normalize((_e86 / vec3(select(1f, _e92, _e93)))), _e93)), 0f);
    return vec4<f32>(clamp((_e22 + (((1f / (1f + (_e55 * (0.1f + (0.02f * _e55))))) * select(0f, select(0f, pow(_e67, 8f), (_e67 > 0f)), (_e67 >= 0.8660254f))) * ((_e22 + (_e77 * vec3<f32>(0.6f, 0.57f, 0.56f))) + (select(0f, select(0f, pow(_e100, 48f), (_e100 > 0f)), (_e77 > 0f)) * vec3(0.8f))))), _e16, vec3(1f)), 1f);
}
