"""Side-by-side timing and accuracy of uam-comfort against Python peers (run by scripts/compare-peers).

FRF: the paper's UAM state space as `uam-comfort export-ss --json` writes it, on one linear grid
(the same doubles as Rust's `linear_grid`), evaluated by
  - python-control `frequency_response` (slycot's TB05AD: Hessenberg once, then per frequency),
  - python-control without slycot (its own fallback: one `solve` per frequency),
  - numpy, batched direct solve of (jw I - A) X = B, H = C X + D,
  - uam-comfort `frf_fast` timed in-process by examples/peer_timing.rs.
Every method is timed call by call on data already in memory (no process start-up, no file
I/O), in interleaved rounds (uam-comfort, then each Python method, `rounds` times) so that all
see the same load on a shared machine; the median over all calls is reported. Accuracy: per input/output pair, max_k |H_a - H_b| / max_k |H_b|, and the
largest over the pairs; numpy's direct solve (backward stable, no transformation) is the reference.

ISO 2631-1: a one-hour three-axis 1024 Hz record, rated by uam-comfort (streaming biquads) and by a
small independent implementation here: the Annex A analogue weightings (parameters typed in from
ISO 2631-1 Table A.1, not read from the Rust code), each section mapped with scipy.signal.bilinear
pre-warped at the same frequency as the Rust design, applied with scipy.signal.sosfilt; a_w, VDV,
MTVV (1 s running RMS, full windows) per axis with numpy.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy
import scipy.signal

import control as ct


def summarise(times):
    return {
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "repeats": len(times),
        "times": list(times),
    }


def median_time(fn, repeats):
    times = []
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, summarise(times)


def linear_grid(f_min, f_max, n):
    """The same doubles as uam_comfort::dynamics::frf::linear_grid."""
    step = (f_max - f_min) / (n - 1)
    return np.array([f_min + step * i for i in range(n - 1)] + [f_max])


def pair_rel_diff(h, ref):
    """max over (o, i) of max_k |h - ref| / max_k |ref|; arrays (n_f, n_out, n_in)."""
    num = np.max(np.abs(h - ref), axis=0)
    den = np.max(np.abs(ref), axis=0)
    return float(np.max(num / den))


def frf_compare(args, peer_timing):
    with open(args.ss) as f:
        ss = json.load(f)
    a = np.array(ss["a"], dtype=float)
    b = np.array(ss["b"], dtype=float)
    c = np.array(ss["c"], dtype=float)
    d = np.array(ss["d"], dtype=float)
    n, m, p = a.shape[0], b.shape[1], c.shape[0]
    freqs = linear_grid(args.f_min, args.f_max, args.points)
    omega = 2 * np.pi * freqs
    out_bin = os.path.join(args.out_dir, "frf-rust.f64")
    sys_ct = ct.ss(a, b, c, d)

    def pc_slycot():
        return ct.frequency_response(sys_ct, omega).complex  # (p, m, n_f)

    try:
        import slycot  # noqa: F401
        have_slycot = True
    except ImportError:
        have_slycot = False

    # python-control's own fallback (what users without slycot get): disable TB05AD.
    def no_slycot(self, x):
        raise ImportError("slycot disabled for this timing")

    def pc_fallback():
        saved = ct.StateSpace.slycot_laub
        ct.StateSpace.slycot_laub = no_slycot
        try:
            return pc_slycot()
        finally:
            ct.StateSpace.slycot_laub = saved

    eye = np.eye(n)

    def numpy_direct():
        h = np.empty((len(omega), p, m), dtype=complex)
        chunk = 256
        for k0 in range(0, len(omega), chunk):
            w = omega[k0:k0 + chunk]
            mat = 1j * w[:, None, None] * eye[None] - a[None]
            x = np.linalg.solve(mat, np.broadcast_to(b, (len(w), n, m)))
            h[k0:k0 + chunk] = c[None] @ x + d[None]
        return h

    # Interleaved rounds, so that every method sees the same (shared, noisy) machine: each round
    # runs uam-comfort (separate process, timed inside), then each Python method, a few times.
    rounds = max(1, args.rounds)
    per_round = max(1, args.repeats // rounds)
    times = {"rust": [], "pc": [], "pn": [], "np": []}
    rust = None
    for _ in range(rounds):
        run = subprocess.run(
            [peer_timing, "frf", args.scenario, repr(args.f_min), repr(args.f_max),
             str(args.points), str(per_round), out_bin],
            check=True, capture_output=True, text=True)
        rust = json.loads(run.stdout)
        times["rust"] += rust["timing"]["times_s"]
        h_pc, t = median_time(pc_slycot, per_round)
        times["pc"] += t["times"]
        h_pn, t = median_time(pc_fallback, max(1, per_round // 4))
        times["pn"] += t["times"]
        h_np, t = median_time(numpy_direct, per_round)
        times["np"] += t["times"]
    raw = np.fromfile(out_bin, dtype="<f8")
    h_rust = (raw[0::2] + 1j * raw[1::2]).reshape(args.points, p, m)
    assert rust["states"] == n and rust["inputs"] == m and rust["outputs"] == p
    h_pc = np.transpose(h_pc, (2, 0, 1))
    h_pn = np.transpose(h_pn, (2, 0, 1))
    t_rust, t_pc, t_pn, t_np = (summarise(times[k]) for k in ("rust", "pc", "pn", "np"))
    rust["timing"] = t_rust

    rows = [
        ("uam-comfort frf_fast (" + rust["method"] + ")", rust["timing"], h_rust),
        ("python-control frequency_response" + (" (slycot TB05AD)" if have_slycot else " (slycot missing: own fallback)"),
         t_pc, h_pc),
        ("python-control without slycot (solve per frequency)", t_pn, h_pn),
        ("numpy batched direct solve", t_np, h_np),
    ]
    t_rust = t_rust["median_s"]
    result = {
        "model": {"states": n, "inputs": m, "outputs": p, "points": args.points,
                  "f_min_hz": args.f_min, "f_max_hz": args.f_max},
        "slycot": have_slycot,
        "methods": [],
    }
    for name, t, h in rows:
        result["methods"].append({
            "method": name,
            "timing": t,
            "slower_than_uam_comfort": t["median_s"] / t_rust,
            "max_pair_rel_diff_vs_numpy": pair_rel_diff(h, h_np),
            "max_pair_rel_diff_vs_uam_comfort": pair_rel_diff(h, h_rust),
        })
    return result


# ISO 2631-1 Table A.1 (frequencies Hz, Q, gain K) typed in independently of the Rust code.
ISO_TABLE_A1 = {
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91, k=1.0),
    "Wd": dict(f1=0.4, f2=100.0, f3=2.0, f4=2.0, q4=0.63, k=1.0),
    "Wf": dict(f1=0.08, f2=0.63, f3=None, f4=0.25, q4=0.86, f5=0.0625, q5=0.80, f6=0.1, q6=0.80, k=1.0),
}


def analogue_sections(p):
    """(num, den, prewarp_hz) per Annex A section; polynomials in s, highest power first."""
    w = lambda f: 2 * math.pi * f  # noqa: E731
    w1, w2 = w(p["f1"]), w(p["f2"])
    secs = [
        ([1.0, 0.0, 0.0], [1.0, math.sqrt(2) * w1, w1 * w1], p["f1"]),  # high-pass
        ([w2 * w2], [1.0, math.sqrt(2) * w2, w2 * w2], p["f2"]),  # low-pass
    ]
    w4 = w(p["f4"])
    # a-v transition (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), times w4^2 top and bottom
    num = [w4 * w4 / w(p["f3"]), w4 * w4] if p.get("f3") else [w4 * w4]
    secs.append((num, [1.0, w4 / p["q4"], w4 * w4], p["f4"]))
    if p.get("f5"):
        w5, w6 = w(p["f5"]), w(p["f6"])
        # upward step: DC gain (w5/w6)^2, high-frequency gain 1
        secs.append(([1.0, w5 / p["q5"], w5 * w5], [1.0, w6 / p["q6"], w6 * w6],
                     math.sqrt(p["f5"] * p["f6"])))
    return secs


def weighting_sos(name, fs):
    p = ISO_TABLE_A1[name]
    sos = []
    for num, den, f0 in analogue_sections(p):
        f0 = min(f0, fs / 4)
        w0 = 2 * math.pi * f0
        fs_warp = w0 / math.tan(w0 / (2 * fs)) / 2  # s = 2 fs_warp (z-1)/(z+1): exact at f0
        bz, az = scipy.signal.bilinear(num, den, fs=fs_warp)
        bz = np.concatenate([bz, np.zeros(3 - len(bz))])
        az = np.concatenate([az, np.zeros(3 - len(az))])
        sos.append(np.concatenate([bz / az[0], az / az[0]]))
    sos = np.array(sos)
    sos[0, :3] *= p["k"]
    return sos


def analogue_magnitude(name, f):
    s = 2j * math.pi * f
    h = ISO_TABLE_A1[name]["k"]
    for num, den, _ in analogue_sections(ISO_TABLE_A1[name]):
        h *= np.polyval(num, s) / np.polyval(den, s)
    return abs(h)


def iso_metrics_python(x, fs):
    """Per axis x (Wd), y (Wd), z (Wk): a_w, VDV, MTVV; plus MSDV of z with Wf (as the Rust rating)."""
    win = int(round(fs))
    out = []
    for axis, wname, sig in zip("xyz", ("Wd", "Wd", "Wk"), x):
        y = scipy.signal.sosfilt(weighting_sos(wname, fs), sig - sig.mean())
        sq = y * y
        cs = np.concatenate([[0.0], np.cumsum(sq)])
        running = (cs[win:] - cs[:-win]) / win
        out.append({"axis": axis, "weighting": wname,
                    "a_w_m_s2": math.sqrt(sq.mean()),
                    "vdv_m_s1_75": (np.sum(sq * sq) / fs) ** 0.25,
                    "mtvv_m_s2": math.sqrt(running.max())})
    yf = scipy.signal.sosfilt(weighting_sos("Wf", fs), x[2] - x[2].mean())
    msdv = math.sqrt(np.sum(yf * yf) / fs)
    return out, msdv


def iso_compare(args, peer_timing):
    # ISO 2631-1 Table 3 spot values (Wk, Wd; printed x1000) the Python weightings must reproduce to 3 digits.
    for name, f, table in [("Wk", 1.0, 0.482), ("Wk", 2.0, 0.531), ("Wk", 4.0, 0.967),
                           ("Wk", 8.0, 1.036), ("Wk", 16.0, 0.768), ("Wd", 1.0, 1.011),
                           ("Wd", 2.0, 0.890), ("Wd", 4.0, 0.512), ("Wd", 8.0, 0.253)]:
        got = analogue_magnitude(name, f)
        assert abs(got - table) <= 0.0015, f"{name} at {f} Hz: {got} vs table {table}"
    fs = 1024.0
    n = int(args.record_s * fs)
    rng = np.random.default_rng(20261213)
    t = np.arange(n) / fs
    x = np.stack([
        0.3 * np.sin(2 * np.pi * 3.0 * t) + 0.1 * rng.standard_normal(n),
        0.3 * np.sin(2 * np.pi * 5.0 * t) + 0.1 * rng.standard_normal(n),
        9.81 + 0.3 * np.sin(2 * np.pi * 10.0 * t) + 0.1 * rng.standard_normal(n)
        + 0.4 * np.sin(2 * np.pi * 6.0 * t) * (np.sin(2 * np.pi * t / 600.0) > 0.9),
    ])
    rec = os.path.join(args.out_dir, "record-1h-3axis-1024hz.f64")
    x.astype("<f8").tofile(rec)
    t_rust, t_python = [], []
    for _ in range(max(1, args.iso_repeats)):  # interleaved, one call each per round
        run = subprocess.run([peer_timing, "rate", rec, repr(fs), "1"],
                             check=True, capture_output=True, text=True)
        rust = json.loads(run.stdout)
        t_rust += rust["timing"]["times_s"]
        (py, msdv), t = median_time(lambda: iso_metrics_python(x, fs), 1)
        t_python += t["times"]
    rust["timing"] = summarise(t_rust)
    t_py = summarise(t_python)
    metrics = []
    worst = 0.0
    for r, q in zip(rust["axes"], py):
        for key in ("a_w_m_s2", "vdv_m_s1_75", "mtvv_m_s2"):
            rel = abs(r[key] - q[key]) / abs(q[key])
            worst = max(worst, rel)
            metrics.append({"axis": q["axis"], "weighting": q["weighting"], "metric": key,
                            "uam_comfort": r[key], "python": q[key], "rel_diff": rel})
    os.remove(rec)
    return {
        "record": {"duration_s": args.record_s, "sample_rate_hz": fs, "samples_per_axis": n},
        "uam_comfort": rust["timing"],
        "python_scipy": t_py,
        "python_slower": t_py["median_s"] / rust["timing"]["median_s"],
        "metrics": metrics,
        "max_rel_diff": worst,
        "note": "both sides also compute MSDV of z with Wf (4 filter passes each)",
        "python_msdv_z": msdv,
    }


def fmt_t(t):
    return f"{1e3 * t['median_s']:.2f} ms ({1e3 * t['min_s']:.2f}-{1e3 * t['max_s']:.2f}, n={t['repeats']})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ss", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--peer-timing", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--points", type=int, default=2048)
    ap.add_argument("--f-min", type=float, default=0.5)
    ap.add_argument("--f-max", type=float, default=80.0)
    ap.add_argument("--repeats", type=int, default=40)
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--record-s", type=float, default=3600.0)
    ap.add_argument("--iso-repeats", type=int, default=5)
    args = ap.parse_args()
    env = {
        "python": sys.version.split()[0], "numpy": np.__version__, "scipy": scipy.__version__,
        "control": ct.__version__,
        "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS"),
        "nproc": os.cpu_count(),
    }
    try:
        import slycot
        env["slycot"] = slycot.__version__
    except ImportError:
        env["slycot"] = None
    frf = frf_compare(args, args.peer_timing)
    iso = iso_compare(args, args.peer_timing)
    result = {"environment": env, "frf": frf, "iso2631": iso}
    with open(os.path.join(args.out_dir, "results.json"), "w") as f:
        json.dump(result, f, indent=1)

    m = frf["model"]
    lines = [f"FRF of the paper's UAM: {m['states']} states, {m['inputs']} inputs x {m['outputs']} outputs, "
             f"{m['points']} frequencies {m['f_min_hz']}-{m['f_max_hz']} Hz",
             f"| method | median (min-max) | time / uam-comfort | max rel diff vs numpy | vs uam-comfort |",
             "|---|---|---|---|---|"]
    for r in frf["methods"]:
        lines.append(f"| {r['method']} | {fmt_t(r['timing'])} | {r['slower_than_uam_comfort']:.1f} | "
                     f"{r['max_pair_rel_diff_vs_numpy']:.2e} | {r['max_pair_rel_diff_vs_uam_comfort']:.2e} |")
    lines += ["", f"ISO 2631-1 rating of a {iso['record']['duration_s']:.0f} s three-axis "
              f"{iso['record']['sample_rate_hz']:.0f} Hz record ({iso['record']['samples_per_axis']} samples per axis)",
              "| implementation | median (min-max) | time / uam-comfort |", "|---|---|---|",
              f"| uam-comfort rate_record (streaming biquads) | {fmt_t(iso['uam_comfort'])} | 1.0 |",
              f"| Python scipy.signal.sosfilt + numpy | {fmt_t(iso['python_scipy'])} | {iso['python_slower']:.1f} |",
              "", "| axis | weighting | metric | uam-comfort | Python | rel diff |", "|---|---|---|---|---|---|"]
    for r in iso["metrics"]:
        lines.append(f"| {r['axis']} | {r['weighting']} | {r['metric']} | {r['uam_comfort']:.12g} | "
                     f"{r['python']:.12g} | {r['rel_diff']:.1e} |")
    lines.append(f"\nlargest relative difference of the ISO metrics: {iso['max_rel_diff']:.1e}")
    text = "\n".join(lines)
    with open(os.path.join(args.out_dir, "results.md"), "w") as f:
        f.write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
