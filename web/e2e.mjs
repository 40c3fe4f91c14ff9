// End-to-end test of the built web app (dist/) in Debian's headless Chromium, driven by
// playwright-core. Serves dist/ on 127.0.0.1, runs once per graphics backend (WebGPU through
// SwiftShader Vulkan, WebGL2 through ANGLE/SwiftShader), and checks: the page loads without
// console errors on the expected backend; the paper's UAM computed in the page equals the native
// CLI's `report --json` to 1e-9; a UI edit (cushion topology) gives the CLI's numbers for the
// matching preset; an impossible typed value is refused inline; every view draws; a click on the
// weighting tab gives ISO 2631-1 Table 3 values; the wgpu view draws and animates; reload
// restores the autosave; a share link reproduces the state in a fresh page; a broken link is
// reported; a seat and a rotor added through the UI and saved with Save give the CLI's report of
// the saved file (web/e2e/configuration.mjs); the bad-input corpus opened file after file is
// refused without losing an edit, a dropped CSV is rated on the Measured tab, Export PNG gives the
// plot (web/e2e/files.mjs); a targets file dropped, calibrated, accepted and undone in the
// Calibrate panel gives the CLI's `calibrate --json` (web/e2e/calibrate.mjs); a NASTRAN
// .f06 + .pch + .dat dropped together, mapped in the import dialog and applied gives the CLI's
// `import nastran` + `report --json` (web/e2e/import.mjs); the lift+cruise preset's Transient
// tab rates its lift rotors stopping as the CLI's `simulate --schedule --json` does
// (web/e2e/transient.mjs). Clicks use the widget rectangles the app publishes. Screenshots and
// the measured timings (load, edit recompute, the file, calibration and transient checks, total,
// .wasm size) go to web/artifacts/timings.json.
//
// Usage: node web/e2e.mjs [--dist DIR] [--backend webgpu|webgl]   (prints "N passed, N failed")
import { chromium } from 'playwright-core';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { execFile, execFileSync } from 'node:child_process';
import { promisify } from 'node:util';
import { checkModeView } from './e2e/mode_view.mjs';
import { checkConfigurationEdit } from './e2e/configuration.mjs';
import { checkFiles } from './e2e/files.mjs';
import { checkTransient } from './e2e/transient.mjs';
import { checkCalibrate } from './e2e/calibrate.mjs';
import { checkImport } from './e2e/import.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : dflt; };
const dist = path.resolve(opt('--dist', path.join(here, '..', 'dist')));
const only = opt('--backend', null);
const artifacts = path.join(here, 'artifacts');
fs.mkdirSync(artifacts, { recursive: true });

// ISO 2631-1 Table 3 (factors x 1000 at nominal band frequencies): Wk 4 Hz = 967, Wd 4 Hz = 512.
// Independent of the code; the table is printed to 3 digits, hence the 0.0006 tolerance.
const TABLE = { Wk: 0.967, Wd: 0.512 };
const TABLE_TOL = 0.0006;
// A drawn view has at least this share of its plot area in saturated (curve) colours (a 2 px
// curve across the plot is about 0.3 %; axes and labels alone give none).
const GEOMETRY_MIN_FRACTION = 0.0005;

const BASE_FLAGS = ['--headless', '--no-sandbox', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--disable-quic'];
const BACKENDS = {
  webgpu: { query: '', flags: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'], expect: 'webgpu' },
  webgl: { query: '?backend=webgl', flags: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'], expect: 'webgl2' },
};

const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.css': 'text/css',
  '.json': 'application/json', '.png': 'image/png', '.svg': 'image/svg+xml', '.ico': 'image/x-icon' };

function serve(root) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let file = path.join(root, decodeURIComponent(url.pathname));
    if (!file.startsWith(root)) { res.writeHead(403); res.end(); return; }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!fs.existsSync(file)) { res.writeHead(404); res.end('not found'); return; }
    res.writeHead(200, { 'Content-Type': MIME[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Minimal PNG decoder (8-bit RGB/RGBA, non-interlaced: what Chromium writes) -> {width, height, rgba}.
function decodePng(buf) {
  let off = 8, width = 0, height = 0, colorType = 0;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off); const type = buf.toString('ascii', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') { width = data.readUInt32BE(0); height = data.readUInt32BE(4); colorType = data[9];
      if (data[8] !== 8 || data[12] !== 0) throw new Error('unsupported PNG'); }
    else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    off += 12 + len;
  }
  const bpp = colorType === 6 ? 4 : colorType === 2 ? 3 : 0;
  if (!bpp) throw new Error(`unsupported PNG colour type ${colorType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * bpp; const out = Buffer.alloc(width * height * 4); let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)]; const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let p = 0;
      if (f === 1) p = a; else if (f === 2) p = b; else if (f === 3) p = (a + b) >> 1;
      else if (f === 4) { const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
        p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      line[i] = (line[i] + p) & 255;
    }
    for (let x = 0; x < width; x++) {
      out[(y * width + x) * 4] = line[x * bpp]; out[(y * width + x) * 4 + 1] = line[x * bpp + 1];
      out[(y * width + x) * 4 + 2] = line[x * bpp + 2]; out[(y * width + x) * 4 + 3] = bpp === 4 ? line[x * bpp + 3] : 255;
    }
    prev = line;
  }
  return { width, height, rgba: out };
}

// Pixels in a CSS-pixel rectangle that differ from the rectangle's corner colour.
function nonBackground(img, r, scale) {
  const x0 = Math.floor(r.x * scale), y0 = Math.floor(r.y * scale);
  const x1 = Math.min(img.width, Math.floor((r.x + r.w) * scale)), y1 = Math.min(img.height, Math.floor((r.y + r.h) * scale));
  const bi = ((y0 + 3) * img.width + x0 + 3) * 4; const bg = [img.rgba[bi], img.rgba[bi + 1], img.rgba[bi + 2]];
  let n = 0, total = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    total++; const i = (y * img.width + x) * 4;
    if (Math.abs(img.rgba[i] - bg[0]) + Math.abs(img.rgba[i + 1] - bg[1]) + Math.abs(img.rgba[i + 2] - bg[2]) > 40) n++;
  }
  return { n, total, bg };
}

// Pixels in a CSS-pixel rectangle whose colour is saturated (max − min channel > 60): the curves,
// bands and markers of a plot. Axes, grid lines and labels are grey in the app's theme, so a plot
// with only its frame drawn has none of these.
function colouredPixels(img, r, scale) {
  let n = 0, total = 0;
  for (let y = Math.floor(r.y * scale); y < Math.min(img.height, (r.y + r.h) * scale); y++)
    for (let x = Math.floor(r.x * scale); x < Math.min(img.width, (r.x + r.w) * scale); x++) {
      const i = (y * img.width + x) * 4; total++;
      const c = [img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]];
      if (Math.max(...c) - Math.min(...c) > 60) n++;
    }
  return { n, total };
}

// Distinct colours (quantised to 5 bits per channel) covering at least 0.1 % of a rectangle.
function colourCount(img, r, scale) {
  const counts = new Map(); let total = 0;
  for (let y = Math.floor(r.y * scale); y < Math.min(img.height, (r.y + r.h) * scale); y++)
    for (let x = Math.floor(r.x * scale); x < Math.min(img.width, (r.x + r.w) * scale); x++) {
      const i = (y * img.width + x) * 4; total++;
      const k = ((img.rgba[i] >> 3) << 10) | ((img.rgba[i + 1] >> 3) << 5) | (img.rgba[i + 2] >> 3);
      counts.set(k, (counts.get(k) || 0) + 1);
    }
  return [...counts.values()].filter((n) => n >= 0.001 * total).length;
}

function diffCount(a, b, r, scale) {
  let n = 0;
  for (let y = Math.floor(r.y * scale); y < Math.min(a.height, (r.y + r.h) * scale); y++)
    for (let x = Math.floor(r.x * scale); x < Math.min(a.width, (r.x + r.w) * scale); x++) {
      const i = (y * a.width + x) * 4;
      if (Math.abs(a.rgba[i] - b.rgba[i]) + Math.abs(a.rgba[i + 1] - b.rgba[i + 1]) + Math.abs(a.rgba[i + 2] - b.rgba[i + 2]) > 40) n++;
    }
  return n;
}

let passed = 0, failed = 0;
// Budgets of the timing checks (docs/performance.md): each check fails when its budget is missed.
// These defaults are what the 2-core e2e machine (headless Chromium, SwiftShader, no GPU) meets
// when idle, with about 2x margin, so a regression fails CI; the product targets (8 ms edit,
// 1.5 s load, 3 MB gzip) are not met yet and docs/performance.md says by how much. Overridable
// for another machine, e.g. UAM_EDIT_BUDGET_MS=8 to hold the target.
const BUDGET = {
  edit_ms: Number(process.env.UAM_EDIT_BUDGET_MS || 50),
  load_ms: Number(process.env.UAM_LOAD_BUDGET_MS || 2500),
  min_fps: Number(process.env.UAM_MIN_FPS || 2),
  wasm_gzip_bytes: Number(process.env.UAM_WASM_GZIP_BUDGET || 3.7e6),
};

function check(name, ok, detail) {
  if (ok) { passed++; console.log(`ok   ${name}${detail ? ' - ' + detail : ''}`); }
  else { failed++; console.log(`FAIL ${name}${detail ? ' - ' + detail : ''}`); }
}

// Newest modification time (ms) of the files under `dir` (recursively) and of `extra` files.
function newestMtime(dir, extra = []) {
  let t = 0;
  const walk = (d) => { for (const e of fs.readdirSync(d, { withFileTypes: true })) {
    const p = path.join(d, e.name);
    if (e.isDirectory()) walk(p); else t = Math.max(t, fs.statSync(p).mtimeMs);
  } };
  walk(dir);
  for (const f of extra) if (fs.existsSync(f)) t = Math.max(t, fs.statSync(f).mtimeMs);
  return t;
}

// The native CLI binary, never older than the sources: the one `cargo test` built (scripts/test
// runs it first, same features, so nothing is rebuilt) when it is newer than every file under
// src/ and Cargo.toml/Cargo.lock; otherwise `cargo build` brings it up to date first. Checked once.
let cliBinary = null;
function freshCli() {
  if (cliBinary) return cliBinary;
  const repo = path.join(here, '..');
  const targetDir = process.env.CARGO_TARGET_DIR ? path.resolve(repo, process.env.CARGO_TARGET_DIR) : path.join(repo, 'target');
  const built = path.join(targetDir, 'debug', 'uam-comfort');
  const sources = newestMtime(path.join(repo, 'src'), [path.join(repo, 'Cargo.toml'), path.join(repo, 'Cargo.lock')]);
  if (!fs.existsSync(built) || fs.statSync(built).mtimeMs < sources) {
    console.log(`     CLI binary ${fs.existsSync(built) ? 'older than the sources' : 'missing'}: cargo build --bin uam-comfort`);
    execFileSync('cargo', ['build', '-q', '--locked', '--bin', 'uam-comfort'], { cwd: repo, stdio: 'inherit' });
  }
  // (cargo is the judge after that: a file under src/ that no target reads does not relink it)
  if (!fs.existsSync(built)) throw new Error(`no ${built} after cargo build`);
  cliBinary = built;
  return built;
}

// The native CLI's JSON output of `args` (run in the repository).
function cliJson(args) {
  const out = execFileSync(freshCli(), args, { cwd: path.join(here, '..'), encoding: 'utf8', maxBuffer: 64 << 20 });
  return JSON.parse(out);
}

// The same without blocking the page checks (a long CLI run overlaps them).
async function cliJsonAsync(args) {
  const { stdout } = await promisify(execFile)(freshCli(), args, { cwd: path.join(here, '..'), encoding: 'utf8', maxBuffer: 256 << 20 });
  return JSON.parse(stdout);
}

// The native CLI's report of a scenario (the reference the browser must match to 1e-9).
const cliReport = (file) => cliJson(['report', path.resolve(here, '..', file), '--json']);

// Largest relative difference between the numbers of two JSON values of the same shape
// (Infinity if the shapes or strings differ); keys in `skip` are ignored.
let lastMismatch = '', worst = { d: -1, at: '' };
// `absFloor`: differences at most this large count as 0 (numerical zeros, e.g. a lateral
// acceleration of 1e-11 m/s² that is zero by symmetry, differ relatively between wasm and native).
function maxRelDiff(a, b, skip = new Set(), at = '$', absFloor = 0) {
  if (at === '$') worst = { d: -1, at: '' };
  if (typeof a === 'number' && typeof b === 'number') {
    const s = Math.max(Math.abs(a), Math.abs(b));
    const d = s === 0 || Math.abs(a - b) <= absFloor ? 0 : Math.abs(a - b) / s;
    if (d > worst.d) worst = { d, at: `${at} (${a} vs ${b})` };
    return d;
  }
  const mismatch = (why) => { lastMismatch = `${at}: ${why}`; return Infinity; };
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) return mismatch(`lengths ${a.length} vs ${b.length}`);
    return a.reduce((m, x, i) => Math.max(m, maxRelDiff(x, b[i], skip, `${at}[${i}]`, absFloor)), 0);
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const ka = Object.keys(a).filter((k) => !skip.has(k)).sort(), kb = Object.keys(b).filter((k) => !skip.has(k)).sort();
    if (ka.join() !== kb.join()) return mismatch(`keys ${ka} vs ${kb}`);
    return ka.reduce((m, k) => Math.max(m, maxRelDiff(a[k], b[k], skip, `${at}.${k}`, absFloor)), 0);
  }
  return a === b ? 0 : mismatch(`${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
}
const diffNote = (d) => `max rel diff ${d.toExponential(2)} at ${d === Infinity ? lastMismatch : worst.at}`;

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s.length ? s[Math.floor(s.length / 2)] : NaN; };
const pilotAv = (st, flight = 0) => st.report && st.report.conditions[flight].occupants[0].a_v_m_s2;

async function openApp(browser, url, cfg) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 860 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  const st = await waitState(page, (s) => s.ready && !!s.report, 90_000);
  return { context, page, errors, st, loadMs: Date.now() - t0 };
}

const readState = (page) => page.evaluate(() => window.wasmBindings && window.wasmBindings.app_state_json
  ? JSON.parse(window.wasmBindings.app_state_json()) : { ready: false });

// The first state satisfying `pred`; throws when `ms` pass without one (a check must not go on
// with a state that never came: the backend's run fails, naming the condition and the last state).
async function waitState(page, pred, ms = 10_000) {
  let st = { ready: false };
  const deadline = Date.now() + ms;
  while (Date.now() < deadline) { st = await readState(page); if (pred(st)) return st; await page.waitForTimeout(100); }
  throw new Error(`waitState: no state within ${ms} ms satisfies ${pred.toString().replace(/\s+/g, ' ')}; `
    + `last: ready ${st.ready}, tab ${st.tab}, origin ${st.origin}, status ${JSON.stringify(st.status)}, error ${JSON.stringify(st.error)}`);
}

async function clickWidget(page, st, key) {
  const w = st.widgets[key];
  if (!w) throw new Error(`no published widget '${key}'`);
  const box = await page.locator('#the_canvas_id').boundingBox();
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  const s = st.pixels_per_point / dpr;
  await page.mouse.click(box.x + (w.x + w.w / 2) * s, box.y + (w.y + w.h / 2) * s);
}

function cssRect(st, key, box, dpr) {
  const r = st.widgets[key]; const s = st.pixels_per_point / dpr;
  return { x: box.x + r.x * s, y: box.y + r.y * s, w: r.w * s, h: r.h * s };
}

// The second backend opens every CORPUS_STRIDE-th file of the bad-input corpus (the refusals
// are the core's, identical on both; the page's file path is what is exercised).
const CORPUS_STRIDE = 4;

async function runBackend(base, name, reference, first) {
  const cfg = BACKENDS[name];
  const tBackend = Date.now();
  // playwright's launch() gives every browser a fresh temporary profile (--user-data-dir); each
  // newContext() has its own storage, so autosave does not leak between the "fresh page" checks.
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
    args: [...BASE_FLAGS, ...cfg.flags] });
  const timings = { backend: name };
  try {
    const url = `${base}/index.html${cfg.query}`;
    const { context, page, errors, st, loadMs } = await openApp(browser, url, cfg);
    timings.load_to_first_frame_ms = loadMs;
    check(`[${name}] app reports ready with results`, st.ready && !!st.report, `after ${loadMs} ms (first frame with the paper's UAM computed), frame ${st.frame}`);
    check(`[${name}] first results within the load budget`, st.ready && !!st.report && loadMs <= BUDGET.load_ms,
      `${loadMs} ms from navigation to the first frame with results, budget ${BUDGET.load_ms} ms`);
    if (!st.ready) { check(`[${name}] console clean`, false, errors.join(' | ')); return timings; }
    check(`[${name}] backend`, st.backend === cfg.expect, `${st.backend}`);
    check(`[${name}] wgpu view pipeline`, st.view_ready === true);
    check(`[${name}] paper UAM computed in the page`, st.origin === 'paper-uam.json' && st.report && !st.error,
      `recompute ${st.recompute_ms} ms, error ${st.error}`);
    const d0 = maxRelDiff(st.report, reference.paper);
    check(`[${name}] browser report = native CLI 'report --json' (1e-9 relative)`, d0 <= 1e-9, diffNote(d0));
    const dom = JSON.parse(await page.textContent('#app-state'));
    check(`[${name}] hidden element mirrors the state`, dom.ready === true && maxRelDiff(dom.report, st.report) === 0);

    const dpr = await page.evaluate(() => window.devicePixelRatio);
    const box = await page.locator('#the_canvas_id').boundingBox();
    const scale = 1;
    const shot1 = path.join(artifacts, `e2e-${name}.png`);
    const img1 = decodePng(await page.screenshot({ path: shot1 }));
    const pr = cssRect(st, 'plot', box, dpr);
    const np = nonBackground(img1, pr, scale);
    const nc = colourCount(img1, pr, scale);
    check(`[${name}] response plot drawn (ISO bands, curves, marks)`, np.n > 0.005 * np.total && nc >= 8,
      `${np.n} of ${np.total} px differ from the corner, ${nc} distinct colours`);

    // A parameter changed through the UI: the cushion topology → the cushion-replace preset's numbers.
    await clickWidget(page, st, 'topology_replace');
    let st2 = await waitState(page, (s) => s.report && Math.abs(pilotAv(s) - pilotAv(st)) > 1e-6);
    const d1 = maxRelDiff(st2.report, reference.replace, new Set(['title']));
    check(`[${name}] UI edit (cushion 'replace') = CLI report of paper-uam-cushion-replace.json`, d1 <= 1e-9,
      `a_v ${pilotAv(st).toFixed(4)} → ${pilotAv(st2).toFixed(4)} m/s², ${diffNote(d1)}`);
    // Recompute time after edits of the seat model, measured in the page (performance.now around the core).
    const recompute = [st2.recompute_ms];
    for (let i = 0; i < 4; i++) for (const t of ['topology_parallel', 'topology_series', 'topology_replace']) {
      const before = st2.recomputes;
      await clickWidget(page, st2, t);
      st2 = await waitState(page, (s) => s.recomputes > before);
      recompute.push(st2.recompute_ms);
    }
    timings.edit_recompute_ms = { median: median(recompute), min: Math.min(...recompute), max: Math.max(...recompute), n: recompute.length };
    check(`[${name}] edit recompute time measured`, recompute.every((x) => x > 0) && median(recompute) <= BUDGET.edit_ms,
      `median ${median(recompute).toFixed(1)} ms (min ${Math.min(...recompute).toFixed(1)}, max ${Math.max(...recompute).toFixed(1)}, n ${recompute.length}), budget ${BUDGET.edit_ms} ms`);
    const edited = st2.report;

    // An impossible value typed into a field is refused inline; the model keeps the last valid one.
    await clickWidget(page, st2, 'field_cushion_stiffness_n_m');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('-5');
    await page.keyboard.press('Enter');
    const st3 = await waitState(page, (s) => s.field_errors && s.field_errors.cushion_stiffness_n_m);
    check(`[${name}] negative stiffness refused inline, model kept`, !!(st3.field_errors || {}).cushion_stiffness_n_m
      && maxRelDiff(st3.report, edited) === 0, JSON.stringify(st3.field_errors));
    await page.screenshot({ path: path.join(artifacts, `e2e-${name}-refused.png`) });

    // Views: each tab draws something.
    for (const tab of ['seat_vs_floor', 'weighted', 'flights', 'desync', 'phases', 'time']) {
      const s = await readState(page);
      await clickWidget(page, s, `tab_${tab}`);
      const s2 = await waitState(page, (x) => x.tab === tab);
      await page.waitForTimeout(300);
      const img = decodePng(await page.screenshot({ path: path.join(artifacts, `e2e-${name}-${tab}.png`) }));
      const n = nonBackground(img, cssRect(s2, 'plot', box, dpr), scale);
      const c = colourCount(img, cssRect(s2, 'plot', box, dpr), scale);
      const g = colouredPixels(img, cssRect(s2, 'plot', box, dpr), scale);
      check(`[${name}] view '${tab}' drawn (curves, not only axes)`, s2.tab === tab && n.n > 0.003 * n.total && c >= 4
        && g.n >= GEOMETRY_MIN_FRACTION * g.total,
      `${n.n} of ${n.total} px, ${c} colours, ${g.n} coloured px (${(100 * g.n / g.total).toFixed(2)} %)`);
    }

    // The weighting tab: a click on an egui widget changes the core value (ISO 2631-1 Table 3).
    let s = await readState(page);
    await clickWidget(page, s, 'tab_weightings');
    s = await waitState(page, (x) => x.tab === 'weightings' && x.widgets.weighting_Wd);
    check(`[${name}] hook: |Wk(4 Hz)| vs ISO 2631-1 Table 3`, Math.abs(s.weighting_magnitude - TABLE.Wk) <= TABLE_TOL, `${s.weighting_magnitude}`);
    await clickWidget(page, s, 'weighting_Wd');
    s = await waitState(page, (x) => x.weighting === 'Wd');
    check(`[${name}] click on 'Wd' → |Wd(4 Hz)| vs Table 3`, s.weighting === 'Wd' && Math.abs(s.weighting_magnitude - TABLE.Wd) <= TABLE_TOL, `${s.weighting_magnitude}`);

    // The mode view: select a mode through the UI; the 3-D view draws and animates.
    await clickWidget(page, s, 'tab_modes');
    s = await waitState(page, (x) => x.tab === 'modes' && x.widgets.mode_view);
    await page.waitForTimeout(300);
    await checkModeView(page, { name, readState: () => readState(page), toCss: (r) => {
      const k = s.pixels_per_point / dpr; return { x: box.x + r.x * k, y: box.y + r.y * k, w: r.w * k, h: r.h * k }; },
    decodePng, nonBackground, diffCount, check, artifacts });
    // Frame rate with the animation running, measured in the page (requestAnimationFrame over 2 s).
    const f0 = (await readState(page)).mode_viewer;
    const fps = await page.evaluate(() => new Promise((resolve) => {
      let n = 0; const t0 = performance.now();
      const tick = () => { n++; if (performance.now() - t0 < 2000) requestAnimationFrame(tick); else resolve(n / ((performance.now() - t0) / 1000)); };
      requestAnimationFrame(tick);
    }));
    const frames = await readState(page);
    const drawn = frames.mode_viewer && f0 ? (frames.mode_viewer.frames_drawn - f0.frames_drawn) / 2 : NaN;
    timings.mode_view_fps = { raf_per_s: fps, viewer_frames_per_s: drawn };
    check(`[${name}] animation frame rate measured`, fps > 0 && drawn > 0 && Math.min(fps, drawn) >= BUDGET.min_fps,
      `${fps.toFixed(1)} rAF/s, ${drawn.toFixed(1)} viewer frames/s with the 3-D view animating (software rendering), budget ${BUDGET.min_fps} frames/s`);
    s = frames;

    // Reload: the autosave restores the edited model.
    await page.reload({ waitUntil: 'load' });
    const r = await waitState(page, (x) => x.ready && !!x.report, 60_000);
    check(`[${name}] reload restores the edited state (autosave)`, r.origin === 'autosave' && maxRelDiff(r.report, edited) <= 1e-12,
      `origin ${r.origin}`);
    // Share link: made through the UI, opened in a fresh context (no autosave there).
    await clickWidget(page, r, 'share');
    s = await waitState(page, (x) => !!x.share_link);
    check(`[${name}] share link made`, !!s.share_link && s.share_link.includes('#s='), `${(s.share_link || '').length} chars`);
    check(`[${name}] no console errors`, errors.length === 0, errors.join(' | '));
    await context.close();

    if (s.share_link) {
      const linkUrl = s.share_link.replace(/^https?:\/\/[^/]+/, base);
      const fresh = await openApp(browser, linkUrl, cfg);
      check(`[${name}] share link reproduces the state in a fresh page`, fresh.st.origin === 'share link'
        && maxRelDiff(fresh.st.report, edited) <= 1e-12, `origin ${fresh.st.origin}`);
      // A broken link: the app says so and opens the default model.
      await fresh.page.goto(`${base}/index.html${cfg.query}${cfg.query ? '&' : '?'}x=1#s=broken*link`, { waitUntil: 'load' });
      const b = await waitState(fresh.page, (x) => x.ready && !!x.report, 60_000);
      check(`[${name}] broken share link: message, no crash`, b.ready && /share link/.test(b.status || ''), b.status);
      check(`[${name}] no console errors (fresh page)`, fresh.errors.length === 0, fresh.errors.join(' | '));
      await fresh.context.close();
    }

    // A seat and a rotor added through the UI, saved, rated by the CLI (fresh page).
    const cfgPage = await openApp(browser, url, cfg);
    await checkConfigurationEdit(cfgPage.page, { name, check, readState, waitState, clickWidget,
      cliReportOf: cliReport, maxRelDiff, diffNote, artifacts });
    check(`[${name}] no console errors (configuration edit)`, cfgPage.errors.length === 0, cfgPage.errors.join(' | '));
    await cfgPage.context.close();

    // Files: the bad-input corpus refused without losing an edit, a dropped CSV rated on the
    // Measured tab, Export PNG (fresh page). The whole corpus on the first backend, every
    // CORPUS_STRIDE-th file on the others (UAM_E2E_FULL_CORPUS=1: all on every backend).
    // UAM_E2E_QUICK=1 skips the files, Calibrate, import and Transient checks (local runs).
    const extended = !process.env.UAM_E2E_QUICK;
    let t = Date.now();
    if (extended) {
    const filePage = await openApp(browser, url, cfg);
    timings.files = await checkFiles(filePage.page, { name, check, readState, waitState, clickWidget, cliJson, maxRelDiff,
      decodePng, colouredPixels, artifacts, corpusStride: first || process.env.UAM_E2E_FULL_CORPUS ? 1 : CORPUS_STRIDE });
    check(`[${name}] no console errors (files)`, filePage.errors.length === 0, filePage.errors.join(' | '));
    await filePage.context.close();
    timings.files.total_ms = Date.now() - t;

    // Calibrate panel, then the import dialog, on one fresh page of the paper's UAM (each
    // check ends with Undo back to the paper's model).
    t = Date.now();
    const workPage = await openApp(browser, url, cfg);
    const env = { name, check, readState, waitState, clickWidget, cliJson, cliJsonAsync, cliReportOf: cliReport,
      maxRelDiff, diffNote, artifacts, paper: reference.paper };
    timings.calibrate = await checkCalibrate(workPage.page, env);
    timings.calibrate.total_ms = Date.now() - t;
    t = Date.now();
    await checkImport(workPage.page, env);
    timings.import_ms = Date.now() - t;
    check(`[${name}] no console errors (calibrate, import)`, workPage.errors.length === 0, workPage.errors.join(' | '));
    await workPage.context.close();
    } else {
      console.log(`skip [${name}] files, calibrate, import, transient (UAM_E2E_QUICK is set)`);
    }

    // The generated vehicles open in the app (`?preset=`), every occupant rated as the CLI rates
    // it, and draw (screenshots for the docs).
    for (const [preset, ref] of Object.entries(reference.vehicles)) {
      const v = await openApp(browser, `${base}/index.html${cfg.query}${cfg.query ? '&' : '?'}preset=${preset}`, cfg);
      // These beam models are ill-conditioned (the validator warns: stiff axial and torsional DOFs
      // of short light elements, κ ≈ 1e10), so WASM and native agree to ε·κ ≈ 1e-6, not 1e-9: the
      // tolerance is 1e-5. Their left/right modes are degenerate, so mode shapes and labels are not
      // unique and are not compared. Below 1e-12 m/s² (zero by symmetry) differences count as equal.
      const dv = maxRelDiff(v.st.report, ref, new Set(['modes', 'dominant_mode']), '$', 1e-12);
      const occupants = (v.st.report && v.st.report.conditions[0].occupants.length) || 0;
      check(`[${name}] preset ${preset}: opens, browser report = CLI report (1e-5, modes not compared), every occupant`,
        v.st.origin === preset && !v.st.error && dv <= 1e-5 && occupants === ref.conditions[0].occupants.length,
        `${occupants} occupants, ${diffNote(dv)}`);
      await v.page.waitForTimeout(300);
      await v.page.screenshot({ path: path.join(artifacts, `e2e-${name}-${preset.replace('.json', '')}.png`) });
      // The Transient check compares numbers (the same WebAssembly on either backend) and takes
      // about 30 s in the page: on the first backend only (UAM_E2E_FULL_CORPUS=1: both).
      if (extended && (first || process.env.UAM_E2E_FULL_CORPUS) && preset === 'lift-cruise.json') {
        const t1 = Date.now();
        timings.transient = await checkTransient(v.page, { name, check, readState, waitState, clickWidget, cliJsonAsync,
          maxRelDiff, diffNote, artifacts });
        timings.transient.total_ms = Date.now() - t1;
      }
      check(`[${name}] no console errors (preset ${preset})`, v.errors.length === 0, v.errors.join(' | '));
      await v.context.close();
    }
  } finally {
    await browser.close();
  }
  timings.backend_total_ms = Date.now() - tBackend;
  return timings;
}

const tStart = Date.now();
if (!fs.existsSync(path.join(dist, 'index.html'))) { console.error(`no ${dist}/index.html: run trunk build first`); process.exit(2); }
const server = await serve(dist);
const base = `http://127.0.0.1:${server.address().port}`;
const reference = {
  paper: cliReport('assets/scenarios/paper-uam.json'),
  replace: cliReport('assets/scenarios/paper-uam-cushion-replace.json'),
  vehicles: Object.fromEntries(['multicopter.json', 'lift-cruise.json', 'tiltrotor.json']
    .map((f) => [f, cliReport(`assets/scenarios/${f}`)])),
};
const allTimings = [];
try {
  const names = only ? [only] : Object.keys(BACKENDS);
  for (const name of names) {
    try { allTimings.push(await runBackend(base, name, reference, name === names[0])); } catch (e) { check(`[${name}] run`, false, String(e && e.stack || e)); }
  }
} finally { server.close(); }
const wasm = fs.readdirSync(dist).filter((f) => f.endsWith('.wasm')).map((f) => {
  const b = fs.readFileSync(path.join(dist, f)); return { file: f, raw_bytes: b.length, gzip_bytes: zlib.gzipSync(b, { level: 9 }).length };
});
for (const w of wasm) {
  check(`.wasm ${w.file} within the size budget`, w.gzip_bytes <= BUDGET.wasm_gzip_bytes,
    `${w.raw_bytes} B raw, ${w.gzip_bytes} B gzip -9, budget ${BUDGET.wasm_gzip_bytes} B`);
}
const totalMs = Date.now() - tStart;
fs.writeFileSync(path.join(artifacts, 'timings.json'), JSON.stringify({ total_ms: totalMs, backends: allTimings, wasm, budgets: BUDGET }, null, 2));
console.log(`e2e total ${(totalMs / 1000).toFixed(1)} s`);
console.log(`timings: ${JSON.stringify({ backends: allTimings, wasm })}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
