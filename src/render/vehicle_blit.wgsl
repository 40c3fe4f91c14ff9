// Copies the off-screen 3-D view (Rgba8Unorm, sRGB-encoded values as egui's) into egui's render
// pass: one full-viewport triangle (egui sets the viewport to the callback's rectangle).

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var src_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> VertexOutput {
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    var out: VertexOutput;
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

// Target stores encoded values (Rgba8Unorm on the web): pass through.
@fragment
fn fs_blit_unorm(in: VertexOutput) -> @location(0) vec4<f32> {
    return textureSample(src, src_sampler, in.uv);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

// Target is an sRGB format (the hardware encodes on write): decode first.
@fragment
fn fs_blit_srgb(in: VertexOutput) -> @location(0) vec4<f32> {
    let c = textureSample(src, src_sampler, in.uv);
    return vec4<f32>(srgb_to_linear(c.rgb), c.a);
}
