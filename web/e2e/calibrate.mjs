// The Calibrate panel in the browser, called by web/e2e.mjs once per backend on a fresh page of
// the paper's UAM:
//
//   await checkCalibrate(page, { name, check, readState, waitState, clickWidget, cliJsonAsync,
//     cliReportOf, maxRelDiff, diffNote, artifacts, paper });
//
// A targets file in the CLI's format (the paper's Table 5 seat mode, 2.37 Hz undamped; the pilot
// cushion stiffness free within a decade of its value) is dropped on the page; the panel is
// opened, run and its result accepted through the UI. Checked against the native CLI's
// `uam-comfort calibrate paper-uam.json --targets T.json --json` (the same code on another
// platform): the status and iteration count equal, the final parameter and the paired model
// frequency to 1e-9 relative (the fit converges to a residual of ~1e-13 Hz, so round-off
// differences between wasm and native move the final value by far less), the residuals both
// below 1e-9. After Accept the browser's report equals the CLI's `report --json` of the CLI's
// calibrated scenario (1e-9, as for the paper's report), and Undo restores the paper's report.
import fs from 'node:fs';
import path from 'node:path';
import { reveal, clickUntil, dropFiles } from './ui.mjs';

const PATH = 'components[3].seat.cushion_stiffness_n_m';
const K0 = 37_700; // the paper's cushion stiffness, N/m (assets/scenarios/paper-uam.json)
const TARGETS = { modes: [{ frequency_hz: 2.37, label: 'seat (Table 5)' }],
  parameters: [{ path: PATH, min: K0 / 10, max: K0 * 10 }] };

let cliRun = null; // the CLI's calibration and the report of its scenario, computed once

function cliReference(artifacts, cliJsonAsync, cliReportOf) {
  if (!cliRun) {
    const file = path.join(artifacts, 'e2e-calibrate-targets.json');
    fs.writeFileSync(file, JSON.stringify(TARGETS, null, 1));
    cliRun = cliJsonAsync(['calibrate', 'assets/scenarios/paper-uam.json', '--targets', file, '--json']).then((v) => {
      const calibrated = path.join(artifacts, 'e2e-calibrated-by-cli.json');
      fs.writeFileSync(calibrated, JSON.stringify(v.scenario, null, 1));
      return { v, report: cliReportOf(calibrated) };
    });
  }
  return cliRun;
}

export async function checkCalibrate(page, env) {
  const { name, check, readState, waitState, clickWidget, cliJsonAsync, cliReportOf, maxRelDiff, diffNote, artifacts, paper } = env;
  const canvasBox = await page.locator('#the_canvas_id').boundingBox();
  const ctx = { readState, waitState, canvasBox, clickWidget };
  const reference = cliReference(artifacts, cliJsonAsync, cliReportOf);

  await dropFiles(page, [{ name: 'targets.json', text: JSON.stringify(TARGETS), type: 'application/json' }]);
  let st = await waitState(page, (s) => (s.status || '').startsWith('targets.json'));
  check(`[${name}] targets file dropped: loaded into the Calibrate panel`, /1 target\(s\), 1 parameter\(s\)/.test(st.status), st.status);

  st = await reveal(page, 'header_calibrate', ctx);
  await clickWidget(page, st, 'header_calibrate');
  const t0 = Date.now();
  await clickUntil(page, 'calibrate_run', (s) => s.panels && s.panels.calibrate && (s.panels.calibrate.running
    || !!s.panels.calibrate.result || /not calibrated/.test(s.panels.calibrate.message || '')), ctx, { find: reveal });
  st = await waitState(page, (s) => s.panels && s.panels.calibrate && !s.panels.calibrate.running
    && (s.panels.calibrate.result || /not calibrated/.test(s.panels.calibrate.message || '')), 120_000);
  const runMs = Date.now() - t0;
  const got = st.panels.calibrate.result;
  const { v: cli, report: cliReport } = await reference;
  const ok = got && got.status === cli.status && got.iterations === cli.iterations
    && got.parameters.length === 1 && got.parameters[0].path === PATH && got.residual < 1e-9 && cli.residual < 1e-9;
  const dp = ok ? maxRelDiff(got.parameters.map((p) => [p.initial, p.final]), cli.parameters.map((p) => [p.initial, p.final])) : Infinity;
  const dm = ok ? maxRelDiff(got.modes.map((m) => [m.target_hz, m.model_hz]), cli.modes.map((m) => [m.target_hz, m.model_hz])) : Infinity;
  check(`[${name}] Calibrate in the browser = CLI 'calibrate --json' (status, iterations; parameter and frequency 1e-9 relative)`,
    ok && dp <= 1e-9 && dm <= 1e-9,
    got ? `${got.status}, ${got.iterations} iterations in ${runMs} ms, ${PATH} ${got.parameters[0].initial} → ${got.parameters[0].final} N/m `
      + `(CLI ${cli.parameters[0].final}), mode ${got.modes[0].model_hz} Hz; parameters ${diffNote(dp)}; modes ${diffNote(dm)}`
      : `no result: ${st.panels.calibrate.message}`);
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-calibrate.png`) });
  if (!got) return { run_ms: runMs };

  const before = st.recomputes;
  await clickUntil(page, 'calibrate_accept', (s) => !s.panels.calibrate.result, ctx, { find: reveal });
  st = await waitState(page, (s) => s.recomputes > before && !!s.report && !s.panels.calibrate.result);
  const da = maxRelDiff(st.report, cliReport, new Set(), '$', 1e-12);
  check(`[${name}] Accept: browser report = CLI 'report --json' of the CLI's calibrated scenario (1e-9)`, da <= 1e-9 && !st.error,
    `pilot a_v ${st.report.conditions[0].occupants[0].a_v_m_s2} m/s², ${diffNote(da)}`);

  // The top bar lays out again after Accept (a frame later): Undo is clicked where it settled.
  const undoRecomputes = st.recomputes;
  ({ st } = await clickUntil(page, 'undo', (s) => s.recomputes > undoRecomputes && !!s.report, ctx));
  const du = maxRelDiff(st.report, paper);
  check(`[${name}] Undo after the calibration restores the paper's model (report = CLI's of paper-uam.json, 1e-9)`, du <= 1e-9, diffNote(du));
  return { run_ms: runMs, iterations: got.iterations };
}
