// The import dialog in the browser, called by web/e2e.mjs once per backend on a page showing the
// paper's UAM:
//
//   await checkImport(page, { name, check, readState, waitState, clickWidget, cliJson, cliReportOf,
//     maxRelDiff, diffNote, artifacts, paper });
//
// The NASTRAN-95 run of the stick airframe (tests/fixtures/nastran/stick.f06, .pch and the bulk
// data .dat, written by the NASTRAN-95 solver) is dropped on the page as three files together;
// the dialog reads them together, the paper's attachment nodes are mapped to the stick's grids by
// typing into the dialog, and "Apply import" replaces the airframe. The browser's report must
// equal the native CLI's `uam-comfort import nastran ... --json` component put in place of the
// airframe of paper-uam.json and rated with `report --json` (1e-9 relative, as for the paper's
// report: the same code on another platform; this model is well conditioned). Undo restores the
// paper's report.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { settled, clickUntil, dropFiles } from './ui.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.join(here, '..', '..');
const fixtures = path.join(repo, 'tests', 'fixtures', 'nastran');
const FILES = ['stick.f06', 'stick.pch', 'stick.dat'];
// The paper's attachment nodes on the stick's grids: the wing roots on the wing-root grids, the
// pilot floor on fuselage grid 2 (the mapping tests/app_import.rs uses natively).
const MAPPING = [['pilot_floor', 2], ['wing_attach_left', 11], ['wing_attach_right', 21]];

let cliRun = null;

// The CLI's component and the report of paper-uam.json with it as the airframe (computed once).
function cliReference(artifacts, cliJson, cliReportOf) {
  if (!cliRun) {
    const args = ['import', 'nastran', '--f06', path.join(fixtures, FILES[0]), '--pch', path.join(fixtures, FILES[1]),
      '--bdf', path.join(fixtures, FILES[2]), ...MAPPING.flatMap(([n, g]) => ['--node', `${n}=${g}`]), '--name', 'airframe', '--json'];
    const entry = cliJson(args);
    const scenario = JSON.parse(fs.readFileSync(path.join(repo, 'assets', 'scenarios', 'paper-uam.json'), 'utf8'));
    const slot = scenario.components.findIndex((c) => c.name === 'airframe');
    scenario.components[slot] = entry;
    const file = path.join(artifacts, 'e2e-paper-uam-stick-airframe.json');
    fs.writeFileSync(file, JSON.stringify(scenario, null, 1));
    cliRun = { entry, report: cliReportOf(file) };
  }
  return cliRun;
}

// Types `text` into the dialog's field for node `node`, scrolling the node list to it first.
async function typeInto(page, node, text, ctx) {
  const key = `import_node_${node}`;
  const { readState, canvasBox } = ctx;
  let st = await readState(page);
  for (let i = 0; i < 20 && !st.widgets[key]; i++) {
    const list = st.widgets.import_nodes;
    if (!list) throw new Error('the import dialog shows no node list');
    const s = st.pixels_per_point / (await page.evaluate(() => window.devicePixelRatio));
    await page.mouse.move(canvasBox.x + (list.x + list.w / 2) * s, canvasBox.y + (list.y + list.h / 2) * s);
    await page.mouse.wheel(0, 60);
    await page.waitForTimeout(200);
    st = await readState(page);
  }
  st = await settled(page, key, ctx);
  await ctx.clickWidget(page, st, key);
  await page.keyboard.press('Control+A');
  await page.keyboard.type(String(text));
  await page.waitForTimeout(100);
}

export async function checkImport(page, env) {
  const { name, check, readState, waitState, clickWidget, cliJson, cliReportOf, maxRelDiff, diffNote, artifacts, paper } = env;
  const canvasBox = await page.locator('#the_canvas_id').boundingBox();
  const ctx = { readState, waitState, canvasBox, clickWidget };
  const ref = cliReference(artifacts, cliJson, cliReportOf);

  await dropFiles(page, FILES.map((f) => ({ name: f, text: fs.readFileSync(path.join(fixtures, f), 'utf8') })));
  let st = await waitState(page, (s) => s.panels && s.panels.import && s.panels.import.open
    && s.panels.import.files.length + s.panels.import.read_errors.length === FILES.length, 20_000);
  const imp = st.panels.import;
  check(`[${name}] NASTRAN .f06 + .pch + .dat dropped together: the import dialog reads them together`,
    imp.files.length === 3 && imp.read_errors.length === 0 && imp.grids > 0 && imp.modes > 0,
    `${imp.files.join(' + ')}: ${imp.grids} grids, ${imp.modes} modes; ${imp.read_errors.join('; ')}`);

  for (const [node, grid] of MAPPING) await typeInto(page, node, grid, ctx);
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-import.png`) });
  const before = st.recomputes;
  ({ st } = await clickUntil(page, 'import_apply', (s) => (s.recomputes > before && !s.panels.import.open)
    || !!s.panels.import.error, ctx, { ms: 30_000 }));
  const d = maxRelDiff(st.report, ref.report, new Set(), '$', 1e-12);
  check(`[${name}] Apply import: browser report = CLI 'import nastran' + 'report --json' of the same scenario (1e-9)`,
    !st.panels.import.open && !st.error && d <= 1e-9,
    `${st.status}; ${st.panels.import.error || ''} pilot a_v ${st.report.conditions[0].occupants[0].a_v_m_s2} m/s², ${diffNote(d)}`);

  const undoFrom = st.recomputes;
  ({ st } = await clickUntil(page, 'undo', (s) => s.recomputes > undoFrom && !!s.report, ctx));
  const du = maxRelDiff(st.report, paper);
  check(`[${name}] Undo after the import restores the paper's model (report = CLI's of paper-uam.json, 1e-9)`, du <= 1e-9, diffNote(du));
}
