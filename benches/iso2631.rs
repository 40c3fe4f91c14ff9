//! Rate a 1-hour three-axis record at 1024 Hz (≈ 3.7 M samples per axis) with the streaming
//! digital-filter path. Target: < 1 s native.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use uam_comfort::iso2631::rating::{RatingOptions, rate_record};
use uam_comfort::iso2631::signal_csv::AccelRecord;

fn record_1h() -> AccelRecord {
    let fs = 1024.0;
    let n = 3600 * 1024;
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut noise = move || {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let mut axis = |offset: f64, f_hz: f64| -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 / fs;
                offset + 0.3 * (2.0 * std::f64::consts::PI * f_hz * t).sin() + 0.1 * noise()
            })
            .collect()
    };
    AccelRecord {
        sample_rate_hz: fs,
        t0_s: 0.0,
        axes: [
            Some(axis(0.0, 3.0)),
            Some(axis(0.0, 5.0)),
            Some(axis(9.81, 10.0)),
        ],
        resampled: false,
        dt_rel_std: 0.0,
    }
}

fn bench(c: &mut Criterion) {
    let record = record_1h();
    let options = RatingOptions::default();
    let mut group = c.benchmark_group("iso2631");
    group.sample_size(10);
    group.bench_function("rate_1h_3axis_1024hz_digital", |b| {
        b.iter(|| rate_record(black_box(&record), black_box(&options)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
