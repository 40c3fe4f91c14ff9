//! Off-screen render of the 3-D vehicle view on a software adapter (Mesa lavapipe), read back
//! and checked against where the camera projects the geometry.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used)]

mod vehicle {
    use uam_comfort::dynamics::assembly::assemble;
    use uam_comfort::dynamics::modes::modal_analysis;
    use uam_comfort::model::VehicleSpec;
    use uam_comfort::render::camera::{OrbitCamera, ViewPreset};
    use uam_comfort::render::offscreen::{headless_device, render_vehicle_rgba};
    use uam_comfort::render::scene::{
        GpuVertex, Scene, displacement_at_phase, display_scale, real_shapes,
    };
    use uam_comfort::render::vehicle_view::{FrameInput, VehicleRenderer, mesh_uniforms};

    const BG: [f64; 4] = [0.1, 0.1, 0.12, 1.0];

    fn device() -> Option<(
        eframe::egui_wgpu::wgpu::Adapter,
        eframe::egui_wgpu::wgpu::Device,
        eframe::egui_wgpu::wgpu::Queue,
    )> {
        match headless_device() {
            Ok(d) => Some(d),
            Err(e) => {
                if std::env::var_os("UAM_REQUIRE_GPU").is_some() {
                    panic!("UAM_REQUIRE_GPU is set but no adapter: {e}");
                }
                eprintln!("SKIPPED: no wgpu adapter ({e}); install mesa-vulkan-drivers");
                None
            }
        }
    }

    /// Bounding box and count of pixels differing from the clear colour by more than 12/255.
    fn drawn(pixels: &[u8], w: u32, h: u32) -> (usize, [u32; 4]) {
        let bg = BG.map(|c| (c * 255.0).round() as i32);
        let (mut n, mut bb) = (0usize, [u32::MAX, u32::MAX, 0, 0]);
        for y in 0..h {
            for x in 0..w {
                let i = ((y * w + x) * 4) as usize;
                if (0..3).any(|c| (pixels[i + c] as i32 - bg[c]).abs() > 12) {
                    n += 1;
                    bb = [bb[0].min(x), bb[1].min(y), bb[2].max(x), bb[3].max(y)];
                }
            }
        }
        (n, bb)
    }

    /// The paper vehicle, fitted in the side view of a 480 × 240 target, is drawn where the camera
    /// projects its vertices: the bounding box of drawn pixels matches the projected vertex bounds
    /// to 3 px (tube silhouettes and MSAA edge blending), and it covers a plausible share of the
    /// target (a stick model: a few per cent, not a filled screen). Also measures the frame time
    /// (CPU expansion + upload + draw + read-back wait) over 20 animated frames.
    #[test]
    fn paper_vehicle_is_drawn_where_the_camera_says() {
        let Some((adapter, device, queue)) = device() else {
            return;
        };
        let info = adapter.get_info();
        eprintln!("adapter: {} ({:?})", info.name, info.backend);
        let json = include_str!("../assets/scenarios/paper-uam.json");
        let spec: VehicleSpec = serde_json::from_str(json).unwrap();
        let sys = assemble(&spec).unwrap().system;
        let modes = modal_analysis(&sys, &Default::default()).unwrap();
        let scene = Scene::build(&sys, &spec);
        let (w, h) = (480u32, 240u32);
        let aspect = w as f32 / h as f32;
        let mut cam = OrbitCamera::default();
        cam.set_preset(ViewPreset::Side);
        let pts: Vec<_> = scene.vertices.iter().map(|v| v.base).collect();
        cam.fit_points(&scene.bounds.unwrap(), &pts, aspect, 1.05);
        let mut renderer = VehicleRenderer::new(
            &device,
            Some(&adapter),
            eframe::egui_wgpu::wgpu::TextureFormat::Rgba8Unorm,
            1,
        );
        eprintln!(
            "MSAA samples: {} {:?}",
            renderer.samples(),
            renderer.notes()
        );
        let colors = vec![[0.9, 0.8, 0.2]; scene.vertices.len()];
        let undeformed: Vec<GpuVertex> = scene.deformed_vertices(&[], &colors);
        fn frame_of<'a>(
            v: &'a [GpuVertex],
            cam: &OrbitCamera,
            indices: &'a [u32],
            size: [u32; 2],
        ) -> FrameInput<'a> {
            FrameInput {
                size_px: size,
                uniforms: mesh_uniforms(cam, size[0] as f32 / size[1] as f32),
                background: BG,
                vertices: v,
                indices,
                index_revision: 1,
            }
        }
        let pixels = render_vehicle_rgba(
            &device,
            &queue,
            &mut renderer,
            &frame_of(&undeformed, &cam, &scene.indices, [w, h]),
        )
        .unwrap();
        assert_eq!(pixels.len(), (w * h * 4) as usize);
        let (n, bb) = drawn(&pixels, w, h);
        // Where the camera says: projected bounds of every vertex.
        let mut pb = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];
        for v in &undeformed {
            let q = cam
                .project_px(&v.position.into(), w as f32, h as f32)
                .unwrap();
            pb = [
                pb[0].min(q[0]),
                pb[1].min(q[1]),
                pb[2].max(q[0]),
                pb[3].max(q[1]),
            ];
        }
        eprintln!("drawn {n} px, bbox {bb:?}, projected {pb:?}");
        let near = |px: u32, f: f32| (px as f32 - f).abs() <= 3.0;
        assert!(
            near(bb[0], pb[0]) && near(bb[1], pb[1]) && near(bb[2], pb[2]) && near(bb[3], pb[3]),
            "drawn bbox {bb:?} vs projected {pb:?}"
        );
        let share = n as f64 / (w * h) as f64;
        assert!((0.04..0.5).contains(&share), "share {share}");

        // Animated frames of mode 9: the picture changes between phases 0 and π/2 ... and timing.
        let shapes = real_shapes(&modes.modes[8].node_shapes);
        let s = display_scale(&shapes, scene.size_m, 0.08);
        let render_at = |renderer: &mut VehicleRenderer, phase: f64| {
            let d = displacement_at_phase(&shapes, phase, s);
            let v = scene.deformed_vertices(&d, &colors);
            render_vehicle_rgba(
                &device,
                &queue,
                renderer,
                &frame_of(&v, &cam, &scene.indices, [w, h]),
            )
            .unwrap()
        };
        let a = render_at(&mut renderer, 0.0);
        let b = render_at(&mut renderer, std::f64::consts::PI);
        let changed = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
        assert!(
            changed > 200,
            "only {changed} px changed between phases 0 and π"
        );
        let frames = 20;
        let t0 = std::time::Instant::now();
        for k in 0..frames {
            let d = displacement_at_phase(&shapes, k as f64 * 0.3, s);
            std::hint::black_box(scene.deformed_vertices(&d, &colors));
        }
        let cpu_ms = t0.elapsed().as_secs_f64() * 1e3 / frames as f64;
        let t0 = std::time::Instant::now();
        for k in 0..frames {
            render_at(&mut renderer, k as f64 * 0.3);
        }
        let ms = t0.elapsed().as_secs_f64() * 1e3 / frames as f64;
        eprintln!("FRAME TIME CPU expansion alone: {cpu_ms:.2} ms/frame");
        eprintln!(
            "FRAME TIME paper vehicle {w}x{h}, {} vertices, {} triangles, {} samples: {ms:.2} ms/frame (incl. read-back)",
            scene.vertices.len(),
            scene.indices.len() / 3,
            renderer.samples()
        );
    }

    /// Depth testing: a far red quad drawn after a near green one does not cover it.
    #[test]
    fn nearer_surface_wins_whatever_the_draw_order() {
        let Some((adapter, device, queue)) = device() else {
            return;
        };
        let cam = OrbitCamera {
            target: nalgebra::Point3::origin(),
            distance_m: 10.0,
            yaw_rad: 0.0,
            pitch_rad: 0.0,
            fov_y_rad: 0.6,
        };
        // Camera on +x looking at the origin: quads in the y-z plane at x = +1 (near) and −1 (far).
        let quad = |x: f32, c: [f32; 3]| {
            [
                [-1.0, -1.0],
                [1.0, -1.0],
                [1.0, 1.0],
                [-1.0, -1.0],
                [1.0, 1.0],
                [-1.0, 1.0],
            ]
            .map(|[y, z]| GpuVertex {
                position: [x, y, z],
                normal: [1.0, 0.0, 0.0],
                color: c,
            })
        };
        let mut v = quad(1.0, [0.0, 1.0, 0.0]).to_vec();
        v.extend(quad(-1.0, [1.0, 0.0, 0.0]));
        let idx: Vec<u32> = (0..12).collect();
        let mut renderer = VehicleRenderer::new(
            &device,
            Some(&adapter),
            eframe::egui_wgpu::wgpu::TextureFormat::Rgba8Unorm,
            1,
        );
        let (w, h) = (64u32, 64u32);
        let px = render_vehicle_rgba(
            &device,
            &queue,
            &mut renderer,
            &FrameInput {
                size_px: [w, h],
                uniforms: mesh_uniforms(&cam, 1.0),
                background: BG,
                vertices: &v,
                indices: &idx,
                index_revision: 7,
            },
        )
        .unwrap();
        let c = ((32 * w + 32) * 4) as usize;
        assert!(
            px[c + 1] > 100 && px[c] < 30,
            "centre pixel {:?}",
            &px[c..c + 4]
        );
    }
}
