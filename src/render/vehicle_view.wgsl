// 3-D vehicle view: lit, depth-tested triangles with per-vertex colour (the displacement colour map).
// NOTE: keep in sync with scene.rs (`GpuVertex`) and vehicle_view.rs (`MeshUniforms`).

struct MeshUniforms {
    clip_from_world: mat4x4<f32>,
    // Unit direction towards the light (a head light above the camera), world frame; w unused.
    light_dir: vec4<f32>,
    // x: ambient share (0…1); y, z, w unused.
    params: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: MeshUniforms;

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec3<f32>,
};

@vertex
fn vs_mesh(in: VertexInput) -> VertexOutput {
    var out: VertexOutput;
    out.clip = u.clip_from_world * vec4<f32>(in.position, 1.0);
    out.normal = in.normal;
    out.color = in.color;
    return out;
}

@fragment
fn fs_mesh(in: VertexOutput) -> @location(0) vec4<f32> {
    // Two-sided Lambert: tubes are open and the cushion is seen from below too.
    let n = normalize(in.normal);
    let diffuse = abs(dot(n, u.light_dir.xyz));
    let ambient = u.params.x;
    let shade = ambient + (1.0 - ambient) * diffuse;
    return vec4<f32>(in.color * shade, 1.0);
}
