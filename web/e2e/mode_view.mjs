// Browser check of the 3-D mode viewer, called by web/e2e.mjs once per backend:
//
//   import { checkModeView } from './e2e/mode_view.mjs';
//   await checkModeView(page, { name, readState, toCss, decodePng, nonBackground, diffCount, check, artifacts });
//
// It clicks a mode row of the viewer's mode list (rectangle published by the app as
// `mode_row_<i>` in the state hook), waits until the hook reports that mode selected, then checks
// that the 3-D view area (`mode_view`) is not blank and that it changes between two animation
// frames; a screenshot is saved as web/artifacts/mode-view-<backend>.png.
import fs from 'node:fs';
import path from 'node:path';

export async function checkModeView(page, ctx) {
  const { name, readState, toCss, decodePng, nonBackground, diffCount, check, artifacts } = ctx;
  let st = await readState();
  const mv = st.mode_viewer;
  check(`[${name}] mode viewer reported`, !!mv, mv ? `${mv.vertices} vertices, ${mv.triangles} triangles, MSAA ${mv.samples}` : 'no mode_viewer in state');
  if (!mv) return;
  if (mv.notes && mv.notes.length) console.log(`     [${name}] mode viewer notes: ${mv.notes.join(' | ')}`);
  // Pick an elastic mode other than the current one: the 9th entry (index 8), the first
  // airframe-dominated mode of the paper vehicle; fall back to any other published row.
  const rows = Object.keys(st.widgets).filter((k) => k.startsWith('mode_row_'))
    .map((k) => Number(k.slice('mode_row_'.length))).sort((a, b) => a - b);
  let target = rows.includes(8) && mv.selected_mode !== 8 ? 8 : rows.find((i) => i !== mv.selected_mode && i >= 6);
  check(`[${name}] mode rows published`, rows.length > 0 && target !== undefined, `${rows.length} rows`);
  if (target === undefined) return;
  const r = toCss(st.widgets[`mode_row_${target}`]);
  await page.mouse.click(r.x + Math.min(40, r.w / 2), r.y + r.h / 2);
  for (let i = 0; i < 40 && st.mode_viewer.selected_mode !== target; i++) { await page.waitForTimeout(100); st = await readState(); }
  check(`[${name}] mode selected through the UI`, st.mode_viewer.selected_mode === target,
    `mode ${st.mode_viewer.selected_mode} (${st.mode_viewer.frequency_hz && st.mode_viewer.frequency_hz.toFixed(3)} Hz, ${st.mode_viewer.label})`);
  // Move the pointer off the view so that no hover tooltip covers it.
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  st = await readState();
  const view = toCss(st.widgets.mode_view);
  const scale = 1; // deviceScaleFactor 1 in e2e.mjs: screenshot pixels = CSS pixels
  const shot = path.join(artifacts, `mode-view-${name}.png`);
  const img1 = decodePng(await page.screenshot({ path: shot }));
  const nb = nonBackground(img1, view, img1.width / (await page.viewportSize()).width * scale);
  check(`[${name}] 3-D view not blank`, nb.n > 0.01 * nb.total, `${nb.n} of ${nb.total} px differ from rgb(${nb.bg})`);
  const phase1 = st.mode_viewer.phase_rad;
  await page.waitForTimeout(400);
  const img2 = decodePng(await page.screenshot());
  const st2 = await readState();
  const moved = diffCount(img1, img2, view, img1.width / (await page.viewportSize()).width * scale);
  check(`[${name}] 3-D view animates`, moved > 50 && st2.mode_viewer.phase_rad !== phase1,
    `${moved} px changed in 0.4 s; phase ${phase1.toFixed(2)} -> ${st2.mode_viewer.phase_rad.toFixed(2)} rad; ${st2.mode_viewer.frames_drawn - st.mode_viewer.frames_drawn} frames`);
  fs.writeFileSync(path.join(artifacts, `mode-view-${name}.json`), JSON.stringify(st2.mode_viewer, null, 2));
}
