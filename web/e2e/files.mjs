// Files in the browser, called by web/e2e.mjs once per backend on a fresh page:
//
//   import { checkFiles } from './e2e/files.mjs';
//   await checkFiles(page, { name, check, readState, waitState, clickWidget, cliJson, maxRelDiff,
//     decodePng, colouredPixels, artifacts });
//
// 1. The bad-input corpus (tests/fixtures/bad/*.json, the CLI's own refusal corpus) opened one
//    after another through the page's file input after an edit: each is refused with the
//    validator's message (its `.expected` sidecar), and the edited model survives (same origin,
//    the same report exactly). `corpusStride` n > 1 opens every n-th file only (the second
//    backend: the refusals are the core's, the same on both; what differs is the page).
// 2. A CSV record dropped on the canvas (a DataTransfer drop, as a file manager sends it): the
//    Measured tab opens and rates it; its a_v equals the native CLI's `rate-signal --json` of the
//    same file to 1e-9 relative (the same code on two platforms), and the ISO 2631-1 value of a
//    sine, |Wk(4 Hz)| · A/√2 with |Wk(4 Hz)| = 0.967 (Table 3), to 1 % (filter start-up over
//    20 s, the table's 3 printed digits). A bad CSV dropped next is refused and the rated record
//    stays.
// 0. A universal file with a time record and an FRF (pyuff's tests/fixtures/uff/record58.unv)
//    dropped on the paper's UAM: the record is rated and the FRF overlaid on the model's; the
//    comparison (FRAC, magnitude difference, peaks) for the pair the tab offers equals the native
//    CLI's `frf --measured … --json` to 1e-9 relative, and the overlay is drawn (screenshot
//    e2e-<backend>-measured-frf.png).
// 3. Export PNG: the download is a PNG of the plot area (its size within 2 px of the published
//    plot rectangle in physical pixels, drawn curves in it).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { dropFiles, clickUntil } from './ui.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const corpus = path.join(here, '..', '..', 'tests', 'fixtures', 'bad');

// 20 s of a 4 Hz, 0.5 m/s² vertical sine at 200 Hz plus gravity (removed with the mean).
function sineCsv() {
  const fs_hz = 200, lines = ['t,ax,ay,az'];
  for (let i = 0; i < 20 * fs_hz; i++) {
    const t = i / fs_hz;
    lines.push(`${t.toFixed(6)},0,0,${(9.81 + 0.5 * Math.sin(2 * Math.PI * 4 * t)).toFixed(9)}`);
  }
  return lines.join('\n') + '\n';
}

const dropFile = (page, name, text) => dropFiles(page, [{ name, text, type: 'text/csv' }]);

// Opens a file through the page's hidden <input id="open-file"> (what "Open…" clicks).
async function openFile(page, file) {
  await page.setInputFiles('#open-file', { name: path.basename(file), mimeType: 'application/json',
    buffer: fs.readFileSync(file) });
}

// Check 0 (above).
async function checkMeasuredFrf(page, ctx) {
  const { name, check, waitState, cliJson, decodePng, colouredPixels, artifacts } = ctx;
  const file = path.join(here, '..', '..', 'tests', 'fixtures', 'uff', 'record58.unv');
  await dropFiles(page, [{ name: 'record58.unv', text: fs.readFileSync(file, 'utf8') }]);
  const st = await waitState(page, (x) => x.tab === 'measured' && x.measured_frf && x.measured_frf.comparison, 20_000);
  const m = st.measured_frf, c = m.comparison;
  const scenario = path.join(here, '..', '..', 'assets', 'scenarios', 'paper-uam.json');
  const cli = cliJson(['frf', scenario, '--input', m.input, '--output', m.output, '--measured', file, '--json']).comparison;
  const keys = ['frac', 'max_magnitude_rel_diff', 'peak_measured_hz', 'peak_model_hz', 'peak_magnitude_ratio'];
  const worst = Math.max(...keys.map((k) => Math.abs(c[k] - cli[k]) / Math.abs(cli[k])));
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  const shot = decodePng(await page.screenshot({ path: path.join(artifacts, `e2e-${name}-measured-frf.png`) }));
  const box = await page.locator('#the_canvas_id').boundingBox();
  const k = st.pixels_per_point / (await page.evaluate(() => window.devicePixelRatio));
  const pr = st.widgets.plot;
  const g = colouredPixels(shot, { x: box.x + pr.x * k, y: box.y + pr.y * k, w: pr.w * k, h: pr.h * k }, 1);
  check(`[${name}] universal file dropped: record rated, FRF overlaid; comparison = CLI 'frf --measured' (1e-9), drawn`,
    st.measured_a_v_m_s2 > 0 && worst <= 1e-9 && c.points === cli.points && g.n >= 0.0005 * g.total,
    `${m.input} → ${m.output}: FRAC ${c.frac.toExponential(6)}, largest difference ${worst.toExponential(2)} from the CLI, ${g.n} coloured px`);
}

export async function checkFiles(page, ctx) {
  const { name, check, readState, waitState, clickWidget, cliJson, maxRelDiff, decodePng, colouredPixels, artifacts } = ctx;
  await checkMeasuredFrf(page, ctx);
  // An edit the refusals must not lose.
  let st = await readState(page);
  const before = st.recomputes;
  await clickWidget(page, st, 'topology_parallel');
  st = await waitState(page, (s) => s.recomputes > before && !!s.report);
  const edited = st.report, origin = st.origin;

  const all = fs.readdirSync(corpus).filter((f) => f.endsWith('.json')).sort();
  const stride = ctx.corpusStride || 1;
  const files = all.filter((_, i) => i % stride === 0);
  const failures = [];
  const t0 = Date.now();
  for (const f of files) {
    const expected = fs.readFileSync(path.join(corpus, f.replace(/\.json$/, '.expected')), 'utf8').split('\n')[0];
    await openFile(page, path.join(corpus, f));
    const s = await waitState(page, (x) => (x.status || '').includes(f));
    const kept = s.origin === origin && maxRelDiff(s.report, edited) === 0;
    if (!kept || !s.status.includes('your work is kept') || !s.status.includes(expected)) {
      failures.push(`${f}: origin ${s.origin}, report ${kept ? 'kept' : 'changed'}, status ${JSON.stringify(s.status)}, expected ${JSON.stringify(expected)}`);
    }
    st = s;
  }
  const corpusMs = Date.now() - t0;
  check(`[${name}] bad-input corpus (${files.length} of ${all.length} scenarios) opened one after another after an edit: each refused with its message, the edit kept`,
    files.length >= Math.min(25, Math.floor(all.length / stride)) && failures.length === 0,
    failures.length ? failures.join('\n       ') : `${files.length} refused in ${corpusMs} ms`);

  // A CSV record dropped on the page.
  const csvPath = path.join(artifacts, `e2e-${name}-sine.csv`);
  const csv = sineCsv();
  fs.writeFileSync(csvPath, csv);
  const cli = cliJson(['rate-signal', csvPath, '--json']);
  await dropFile(page, 'sine.csv', csv);
  // (The universal file of check 0 left a rated record: wait for this file's rating.)
  st = await waitState(page, (x) => x.tab === 'measured' && (x.status || '').startsWith('rated sine.csv'), 20_000);
  const aV = st.measured_a_v_m_s2, iso = 0.967 * 0.5 / Math.SQRT2;
  const dCli = Math.abs(aV - cli.a_v) / cli.a_v;
  check(`[${name}] CSV dropped on the page: Measured tab, a_v = CLI 'rate-signal --json' (1e-9) = |Wk(4 Hz)|·A/√2 (1 %)`,
    dCli <= 1e-9 && Math.abs(aV - iso) <= 0.01 * iso, `a_v ${aV} m/s², CLI ${cli.a_v}, ISO ${iso.toFixed(4)}`);
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  const shot = decodePng(await page.screenshot({ path: path.join(artifacts, `e2e-${name}-measured.png`) }));
  const box = await page.locator('#the_canvas_id').boundingBox();
  const k = st.pixels_per_point / (await page.evaluate(() => window.devicePixelRatio));
  const pr = st.widgets.plot;
  const plotCss = { x: box.x + pr.x * k, y: box.y + pr.y * k, w: pr.w * k, h: pr.h * k };
  const g = colouredPixels(shot, plotCss, 1);
  check(`[${name}] Measured tab draws the record`, g.n >= 0.0005 * g.total, `${g.n} coloured px of ${g.total}`);
  const badCsv = 'csv-non-numeric.csv';
  const badExpected = fs.readFileSync(path.join(corpus, 'csv-non-numeric.expected'), 'utf8').split('\n')[0];
  await dropFile(page, badCsv, fs.readFileSync(path.join(corpus, badCsv), 'utf8'));
  const sb = await waitState(page, (x) => (x.status || '').includes(badCsv));
  check(`[${name}] bad CSV dropped: refused with its message, the rated record kept`,
    sb.status.includes('not rated') && sb.status.includes(badExpected) && sb.measured_a_v_m_s2 === aV, sb.status);

  // Export PNG of the current plot, clicked where the top bar settled after the status change
  // and again if the click was lost (`clickUntil`): done when the app says it downloaded it.
  const downloaded = page.waitForEvent('download', { timeout: 60_000 });
  await clickUntil(page, 'export_png', (x) => /^downloaded .*\.png$/.test(x.status || ''),
    { readState, waitState, canvasBox: box, clickWidget }, { ms: 12_000 });
  const download = await downloaded;
  const pngPath = path.join(artifacts, `e2e-${name}-export.png`);
  await download.saveAs(pngPath);
  const png = decodePng(fs.readFileSync(pngPath));
  const want = { w: pr.w * sb.pixels_per_point, h: pr.h * sb.pixels_per_point };
  const gp = colouredPixels(png, { x: 0, y: 0, w: png.width, h: png.height }, 1);
  check(`[${name}] Export PNG: the plot area as a PNG (size within 2 px, curves drawn)`,
    Math.abs(png.width - want.w) <= 2 && Math.abs(png.height - want.h) <= 2 && gp.n >= 0.0005 * gp.total,
    `${download.suggestedFilename()} ${png.width}×${png.height} px (plot ${want.w.toFixed(0)}×${want.h.toFixed(0)}), ${gp.n} coloured px`);
  return { corpus_files: files.length, corpus_ms: corpusMs };
}
