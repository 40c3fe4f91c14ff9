//! The CSV reader streams: its peak heap use is set by the samples it keeps, not by the size of
//! the text, and a file without newlines costs at most one line buffer. Measured with a counting
//! global allocator (this test binary only).
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Read;
use std::sync::atomic::{AtomicUsize, Ordering};

use uam_comfort::iso2631::signal_csv::{CsvError, CsvOptions, MAX_LINE_BYTES, read_accel_csv};

struct Counting;
static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator; only counts bytes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
        PEAK.fetch_max(now, Ordering::SeqCst);
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        CURRENT.fetch_sub(layout.size(), Ordering::SeqCst);
        // SAFETY: ptr was allocated by System with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A generated CSV, produced on the fly (never held in memory as a whole).
struct Generated {
    rows: usize,
    next: usize,
    pending: Vec<u8>,
    produced: usize,
}

impl Read for Generated {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        if self.pending.is_empty() {
            if self.next == 0 {
                self.pending.extend_from_slice(b"t,ax,ay,az\n");
            }
            while self.pending.len() < 4096 && self.next < self.rows {
                let t = self.next as f64 / 500.0;
                let line = format!(
                    "{t:.6},{:.6},{:.6},{:.6}\n",
                    0.1 * (31.4 * t).sin(),
                    0.2 * (12.0 * t).cos(),
                    9.81 + 0.3 * (50.0 * t).sin()
                );
                self.pending.extend_from_slice(line.as_bytes());
                self.next += 1;
            }
        }
        let n = out.len().min(self.pending.len());
        out[..n].copy_from_slice(&self.pending[..n]);
        self.pending.drain(..n);
        self.produced += n;
        Ok(n)
    }
}

/// Peak heap growth while reading.
fn peak_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let base = CURRENT.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let r = f();
    (r, PEAK.load(Ordering::SeqCst).saturating_sub(base))
}

/// 200 000 rows (about 8 MB of text): the peak is within the bound of the kept samples
/// (`rows × (16 + 3 × 8)` bytes, × 2 for `Vec` doubling, plus 1 MB) and well below the text size.
#[test]
fn multi_megabyte_file_is_read_with_memory_bounded_by_the_samples() {
    let rows = 200_000;
    let mut gen_reader = Generated {
        rows,
        next: 0,
        pending: Vec::new(),
        produced: 0,
    };
    let (record, peak) = peak_during(|| {
        read_accel_csv(
            std::io::BufReader::new(&mut gen_reader),
            &CsvOptions::default(),
        )
    });
    let record = record.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(record.len(), rows);
    let text_bytes = gen_reader.produced;
    let bound = 2 * rows * (16 + 3 * 8) + (1 << 20);
    println!("text {text_bytes} B, peak heap {peak} B, bound {bound} B");
    assert!(text_bytes > 7_000_000, "{text_bytes}");
    assert!(peak <= bound, "peak {peak} B > bound {bound} B");
}

/// 100 MB without a newline: refused at the line limit having used about one line buffer.
#[test]
fn a_file_without_newlines_costs_one_line_buffer() {
    let endless = std::io::repeat(b'7').take(100_000_000);
    let (r, peak) =
        peak_during(|| read_accel_csv(std::io::BufReader::new(endless), &CsvOptions::default()));
    assert_eq!(
        r,
        Err(CsvError::LineTooLong {
            line: 1,
            max: MAX_LINE_BYTES
        })
    );
    println!("peak heap {peak} B");
    assert!(peak < 4 * MAX_LINE_BYTES, "peak {peak} B");
}
