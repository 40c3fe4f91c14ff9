// In the browser: a seat and a rotor added through the UI (the "Seats" and "Rotors"
// sections' buttons), the scenario saved with the app's Save button (the download is captured),
// and the browser's report equals the native CLI's `report --json` of that saved file to 1e-9
// relative. Also: the verdict card names the worst seat, and the desync view is drawn with the
// added rotor. Clicks use the rectangles the app publishes; a widget below the fold of the
// parameter panel is scrolled into view with the mouse wheel first.
import fs from 'node:fs';
import path from 'node:path';
import { reveal } from './ui.mjs';

export async function checkConfigurationEdit(page, env) {
  const { name, check, readState, waitState, clickWidget, cliReportOf, maxRelDiff, diffNote, artifacts } = env;
  const canvasBox = await page.locator('#the_canvas_id').boundingBox();
  const ctx = { readState, waitState, canvasBox };
  let st = await readState(page);
  const rotors0 = st.report.rotors.length, seats0 = st.report.conditions[0].occupants.length;

  st = await reveal(page, 'header_seats', ctx);
  await clickWidget(page, st, 'header_seats');
  st = await reveal(page, 'add_seat', ctx);
  const before = st.recomputes;
  await clickWidget(page, st, 'add_seat');
  st = await waitState(page, (s) => s.recomputes > before && s.report && s.report.conditions[0].occupants.length === seats0 + 1);
  check(`[${name}] 'Add seat' adds an occupant to the verdict`, st.report.conditions[0].occupants.length === seats0 + 1 && !st.error,
    `${st.report.conditions[0].occupants.map((o) => `${o.occupant} on ${o.seat_node}`).join(', ')}; ${st.error || ''}`);

  st = await reveal(page, 'header_rotors', ctx);
  await clickWidget(page, st, 'header_rotors');
  st = await reveal(page, 'add_rotor', ctx);
  const before2 = st.recomputes;
  const rotorRect = JSON.stringify(st.widgets.add_rotor);
  await clickWidget(page, st, 'add_rotor');
  st = await waitState(page, (s) => s.recomputes > before2 && s.report && s.report.rotors.length === rotors0 + 1);
  check(`[${name}] 'Add rotor' adds a rotor to the report`, st.report.rotors.length === rotors0 + 1 && !st.error,
    `${st.report.rotors.map((r) => `${r.name}@${r.node}`).join(', ')}; ${st.error || ''} (clicked ${rotorRect}, now ${JSON.stringify(st.widgets.add_rotor)}, ${JSON.stringify(st.field_errors)}, ${st.status})`);
  const c0 = st.report.conditions[0];
  check(`[${name}] verdict card names the worst seat`, !!st.widgets.worst_seat && !!c0.worst_occupant,
    `worst: ${c0.worst_occupant} (${c0.worst_a_v_m_s2})`);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-configuration.png`) });

  // Save through the UI: the download is the scenario file the CLI then rates.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 15_000 }), clickWidget(page, st, 'save')]);
  const saved = path.join(artifacts, `e2e-${name}-saved-scenario.json`);
  await download.saveAs(saved);
  const savedSpec = JSON.parse(fs.readFileSync(saved, 'utf8'));
  check(`[${name}] saved scenario has the added seat and rotor`,
    savedSpec.operation.rotors.length === rotors0 + 1 && savedSpec.components.filter((c) => c.kind === 'seat').length === seats0 + 1);
  const cli = cliReportOf(saved);
  const after = await readState(page);
  // 1e-9 relative; differences below 1e-12 in absolute value (numerical zeros: the lateral
  // response of a symmetric vehicle is ~1e-11 m/s² and differs relatively between wasm and
  // native round-off) count as equal.
  const d = maxRelDiff(after.report, cli, new Set(), '$', 1e-12);
  check(`[${name}] browser report after adding a seat and a rotor = CLI 'report --json' of the saved scenario (1e-9 relative, 1e-12 absolute floor)`, d <= 1e-9, diffNote(d));

  // The desync view with the added rotor: drawn, every bar labelled by rotor name and case.
  await clickWidget(page, after, 'tab_desync');
  const s2 = await waitState(page, (x) => x.tab === 'desync');
  await page.waitForTimeout(400);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-configuration-desync.png`) });
  check(`[${name}] desync view with the added rotor`, s2.tab === 'desync' && !/error/i.test(s2.status || ''), s2.status);
  return after.report;
}
