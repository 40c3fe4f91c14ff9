// End-to-end test of the built web app (dist/) in Debian's headless Chromium, driven by
// playwright-core. Serves dist/ on 127.0.0.1, runs once per graphics backend (WebGPU through
// SwiftShader Vulkan, WebGL2 through ANGLE/SwiftShader), and checks: no console errors, the app
// reports ready on the expected backend, the core's value read through the hook is right, a click
// on an egui widget (coordinates published by the app) changes the state, and the wgpu view is
// neither blank nor frozen. Screenshots are kept in web/artifacts/.
//
// Usage: node web/e2e.mjs [--dist DIR] [--backend webgpu|webgl]   (prints "N passed, N failed")
import { chromium } from 'playwright-core';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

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
function check(name, ok, detail) {
  if (ok) { passed++; console.log(`ok   ${name}${detail ? ' - ' + detail : ''}`); }
  else { failed++; console.log(`FAIL ${name}${detail ? ' - ' + detail : ''}`); }
}

async function runBackend(base, name) {
  const cfg = BACKENDS[name];
  // playwright's launch() gives every browser a fresh temporary profile (--user-data-dir).
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
    args: [...BASE_FLAGS, ...cfg.flags] });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const t0 = Date.now();
    await page.goto(`${base}/index.html${cfg.query}`, { waitUntil: 'load' });
    const readState = () => page.evaluate(() => window.wasmBindings && window.wasmBindings.app_state_json
      ? JSON.parse(window.wasmBindings.app_state_json()) : { ready: false });
    let st = { ready: false };
    const deadline = Date.now() + 90_000;
    while (Date.now() < deadline) { st = await readState(); if (st.ready && st.frame > 3) break; await page.waitForTimeout(250); }
    const loadMs = Date.now() - t0;
    check(`[${name}] app reports ready`, st.ready && st.frame > 3, `after ${loadMs} ms, frame ${st.frame}`);
    if (!st.ready) { check(`[${name}] console clean`, false, errors.join(' | ')); return; }
    check(`[${name}] backend`, st.backend === cfg.expect, `${st.backend}`);
    check(`[${name}] wgpu view pipeline`, st.view_ready === true);
    check(`[${name}] hook: core value |Wk(4 Hz)| vs ISO 2631-1 Table 3`, st.weighting === 'Wk'
      && Math.abs(st.freq_hz - 4) < 1e-12 && Math.abs(st.weighting_magnitude - TABLE.Wk) <= TABLE_TOL,
      `${st.weighting_magnitude} vs ${TABLE.Wk}`);
    const dom = JSON.parse(await page.textContent('#app-state'));
    check(`[${name}] hidden element mirrors the state`, dom.weighting === st.weighting && dom.ready === true);

    const dpr = await page.evaluate(() => window.devicePixelRatio);
    const canvasBox = await page.locator('#the_canvas_id').boundingBox();
    const toCss = (r) => { const s = st.pixels_per_point / dpr; return { x: canvasBox.x + r.x * s, y: canvasBox.y + r.y * s, w: r.w * s, h: r.h * s }; };
    const shot1 = path.join(artifacts, `e2e-${name}.png`);
    const img1 = decodePng(await page.screenshot({ path: shot1 }));
    const view = toCss(st.widgets.mode_view);
    const nb = nonBackground(img1, view, img1.width / 1280);
    check(`[${name}] wgpu view not blank`, nb.n > 0.01 * nb.total, `${nb.n} of ${nb.total} px differ from background rgb(${nb.bg})`);
    // The plot's frame: grid, curve and marker on the plot background; neither empty nor a solid fill.
    const np = nonBackground(img1, toCss(st.widgets.plot), img1.width / 1280);
    check(`[${name}] plot drawn`, np.n > 0.005 * np.total && np.n < 0.5 * np.total, `${np.n} of ${np.total} px`);
    await page.waitForTimeout(700);
    const img2 = decodePng(await page.screenshot());
    const moved = diffCount(img1, img2, view, img1.width / 1280);
    check(`[${name}] wgpu view animates`, moved > 50, `${moved} px changed in 0.7 s`);

    const btn = toCss(st.widgets.weighting_Wd);
    await page.mouse.click(btn.x + btn.w / 2, btn.y + btn.h / 2);
    let st2 = st;
    for (let i = 0; i < 40 && st2.weighting !== 'Wd'; i++) { await page.waitForTimeout(100); st2 = await readState(); }
    check(`[${name}] click on egui widget changes the state`, st2.weighting === 'Wd'
      && Math.abs(st2.weighting_magnitude - TABLE.Wd) <= TABLE_TOL, `${st2.weighting} |W| = ${st2.weighting_magnitude}`);
    await page.screenshot({ path: path.join(artifacts, `e2e-${name}-after-click.png`) });
    check(`[${name}] no console errors`, errors.length === 0, errors.join(' | '));
    fs.writeFileSync(path.join(artifacts, `e2e-${name}.json`), JSON.stringify({ load_ms: loadMs, state: st2 }, null, 2));
  } finally {
    await browser.close();
  }
}

if (!fs.existsSync(path.join(dist, 'index.html'))) { console.error(`no ${dist}/index.html: run trunk build first`); process.exit(2); }
const server = await serve(dist);
const base = `http://127.0.0.1:${server.address().port}`;
try {
  for (const name of only ? [only] : Object.keys(BACKENDS)) {
    try { await runBackend(base, name); } catch (e) { check(`[${name}] run`, false, String(e && e.stack || e)); }
  }
} finally { server.close(); }
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
