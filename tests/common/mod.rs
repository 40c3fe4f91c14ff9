//! Scaffolding shared by the CLI integration tests (`mod common;` in each): the binary run
//! under a memory cap, paths of the shipped scenarios, JSON parsing. Each test crate uses a
//! subset.
#![allow(dead_code)]

#[cfg(feature = "app")]
pub mod app;
pub mod import;

use std::os::unix::process::ExitStatusExt as _;
use std::process::Command;
use std::time::{Duration, Instant};

/// Address-space cap of every CLI run, KiB (`ulimit -v`): 2 GiB. `report` of the paper scenario
/// runs within 0.3 GiB of address space in a debug build (measured with `ulimit -v 300000`); the
/// inputs the bounded-resource tests feed ran to 3.3 GB and 2.9 TB requests before the model-size
/// budget, so any regression of that kind dies here (an allocation failure aborts: no exit
/// code, reported below as a signal) instead of swapping the CI machine.
pub const MEMORY_CAP_KIB: u64 = 2 << 20;

/// One finished CLI run.
#[derive(Debug)]
pub struct Run {
    /// Exit code; −signal when killed by one (e.g. −6 for the abort of a failed allocation).
    pub code: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
    /// Wall time.
    pub took: Duration,
}

/// Runs `uam-comfort args…` under [`MEMORY_CAP_KIB`] (through `sh -c 'ulimit -v …; exec …'`,
/// POSIX), with `RUST_BACKTRACE=1` so that a panic cannot hide its backtrace from the checks.
pub fn cli(args: &[&str]) -> Run {
    capped(env!("CARGO_BIN_EXE_uam-comfort"), args)
}

/// Runs `program args…` under [`MEMORY_CAP_KIB`] (see [`cli`]).
pub fn capped(program: &str, args: &[&str]) -> Run {
    let t = Instant::now();
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {MEMORY_CAP_KIB} && exec \"$0\" \"$@\""))
        .arg(program)
        .args(args)
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {program}: {e}"));
    Run {
        code: out
            .status
            .code()
            .unwrap_or_else(|| -out.status.signal().unwrap_or(0)),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        took: t.elapsed(),
    }
}

/// [`cli`] as (exit code, stdout, stderr).
pub fn run(args: &[&str]) -> (i32, String, String) {
    let r = cli(args);
    (r.code, r.stdout, r.stderr)
}

/// The path of a shipped scenario, `assets/scenarios/<name>`.
pub fn scenario(name: &str) -> String {
    format!("{}/assets/scenarios/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Parses JSON output, or fails naming the text.
pub fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// Runs the CLI, expects exit 0 and JSON on stdout.
pub fn json_of(args: &[&str]) -> serde_json::Value {
    let r = cli(args);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    json(&r.stdout)
}
