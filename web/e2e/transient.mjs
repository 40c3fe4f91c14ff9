// The Transient tab in the browser, called by web/e2e.mjs once per backend on a fresh page of
// the lift+cruise preset (`?preset=lift-cruise.json`):
//
//   await checkTransient(page, { name, check, readState, waitState, clickWidget, cliJsonAsync,
//     maxRelDiff, diffNote, artifacts });
//
// "Run" with the tab's default event (the lift rotors stop over 10 s in the transition flight)
// simulates the scenario in the page; the app publishes the schedule it ran and the ISO 2631-1
// rating it shows (`panels.transient`). The schedule is written out in the CLI's format and
// `uam-comfort simulate lift-cruise.json --schedule FILE --json` (the native CLI, same code)
// must give the same a_w, MTVV, VDV, crest factor per axis, a_v and MSDV.
//
// Tolerance 1e-5 relative (differences below 1e-12 m/s² count as equal), the bound the preset
// reports are held to: the same code on two platforms, but the lift+cruise beams are
// ill-conditioned (κ ≈ 1e10, the validator warns), so wasm and native round-off (different SIMD
// summation orders in faer) is amplified to ε·κ ≈ 2e-6 in the modes and the state space.
// Measured: 1.63e-6 (z MTVV). The MSDV is held to an absolute bound instead (see below).
import fs from 'node:fs';
import path from 'node:path';
import { clickUntil } from './ui.mjs';

// The rating fields both sides print (the CLI's `rating` has more: labels, health guidance).
function ratingSubset(r) {
  if (!r) return r;
  const axes = Object.fromEntries(Object.entries(r.axes).map(([k, a]) =>
    [k, { a_w: a.a_w, mtvv: a.mtvv, vdv: a.vdv, crest_factor: a.crest_factor }]));
  return { sample_rate_hz: r.sample_rate_hz, duration_s: r.duration_s, axes, a_v: r.a_v, msdv_z: r.msdv_z, flags: r.flags };
}

// CLI results by schedule text: both backends run the same event, the CLI runs it once.
const cliRuns = new Map();

export async function checkTransient(page, env) {
  const { name, check, readState, waitState, clickWidget, cliJsonAsync, maxRelDiff, diffNote, artifacts } = env;
  const ctx = { readState, waitState, clickWidget, canvasBox: await page.locator('#the_canvas_id').boundingBox() };
  // The first frames' layout is not final: click only a rectangle that has settled.
  await clickUntil(page, 'tab_transient', (s) => s.tab === 'transient' && !!s.widgets.transient_run, ctx);
  const t0 = Date.now();
  await clickUntil(page, 'transient_run', (s) => !!((s.widgets && s.widgets.transient_cancel) || (s.panels && s.panels.transient)), ctx);
  let st = await waitState(page, (s) => !!(s.panels && s.panels.transient), 300_000);
  const browserMs = Date.now() - t0;
  const tr = st.panels.transient;
  const lift = (tr.schedule && tr.schedule.rotors) || [];
  const stops = lift.length > 0 && lift.every((r) => r.speed_hz.length === 3 && r.speed_hz[2][1] === 0
    && r.speed_hz[0][1] > 0 && r.speed_hz[2][0] - r.speed_hz[1][0] === 10);
  check(`[${name}] Transient tab on lift+cruise: the lift rotors stop over 10 s in the transition, rated in the page`,
    !tr.error && stops && tr.schedule.flight === 'transition' && !!tr.rating,
    `${lift.length} rotors (${lift.map((r) => r.select).join(', ')}), flight ${tr.schedule && tr.schedule.flight}, `
    + `${tr.sample_rate_hz} Hz, ${browserMs} ms in the page; ${tr.error || tr.rating_error || ''}`);
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-transient.png`) });
  if (!tr.rating) return { browser_ms: browserMs };
  const replay = await checkReplay(page, name, tr, ctx, env);

  const scheduleText = JSON.stringify(tr.schedule, null, 1);
  const file = path.join(artifacts, 'e2e-lift-cruise-rotors-stop.json');
  if (!cliRuns.has(scheduleText)) {
    fs.writeFileSync(file, scheduleText);
    const c0 = Date.now();
    cliRuns.set(scheduleText, cliJsonAsync(['simulate', 'assets/scenarios/lift-cruise.json', '--schedule', file,
      '--output', 'pilot/seat_pad/uz', '--json']).then((v) => ({ v, ms: Date.now() - c0 })));
  }
  const { v: cli, ms: cliMs } = await cliRuns.get(scheduleText);
  const want = ratingSubset(cli.rating), got = ratingSubset(tr.rating);
  const d = maxRelDiff(got, want, new Set(['msdv_z']), '$', 1e-12);
  const note = diffNote(d);
  const z = got.axes.z || {};
  // MSDV weights with Wf (0.1-0.5 Hz), where this signal is small (MSDV/√T ≈ 6e-6 m/s² on the
  // lift+cruise event, against MTVV 0.033 m/s²), so a difference of 1e-6 of the z signal is
  // far more than 1e-6 of the MSDV (measured: 7e-5 relative): it is held to the absolute
  // difference that a 1e-6 relative difference of the Wk-weighted z signal would give,
  // 1e-6 · a_w,z · √T (m/s^1.5), not to 1e-6 of itself.
  const msdvTol = 1e-6 * (want.axes.z ? want.axes.z.a_w : 0) * Math.sqrt(want.duration_s || 0);
  const dMsdv = Math.abs((got.msdv_z || 0) - (want.msdv_z || 0));
  check(`[${name}] Transient MTVV and VDV in the browser = CLI 'simulate --schedule --json' (1e-5 relative; MSDV to 1e-6 · a_w,z · √T)`,
    d <= 1e-5 && dMsdv <= msdvTol,
    `z: MTVV ${z.mtvv} m/s², VDV ${z.vdv} m/s^1.75; a_v ${got.a_v} m/s²; CLI ${cliMs} ms (debug build, run once); ${note}; `
    + `MSDV ${got.msdv_z} vs ${want.msdv_z} m/s^1.5 (difference ${dMsdv.toExponential(2)}, bound ${msdvTol.toExponential(2)})`);
  return { browser_ms: browserMs, cli_ms: cliMs, max_rel_diff: d, replay };
}

// "Replay in the 3-D view": the Modes tab replays the run's motion, 30 frames per second of
// record (the app's contract, `REPLAY_FRAMES_PER_S`), playing (the replay time and the frames
// drawn advance), about the mean axes first (the free vehicle's drift left out).
async function checkReplay(page, name, tr, ctx, { check, readState, artifacts }) {
  await clickUntil(page, 'transient_replay', (s) => s.tab === 'modes' && !!s.mode_viewer && s.mode_viewer.kind === 'replay', ctx);
  const a = (await readState(page)).mode_viewer;
  await page.waitForTimeout(1500);
  const b = (await readState(page)).mode_viewer;
  // One frame per round(fs/30) samples from t = 0: 30 T + 1 frames when fs/30 is an integer.
  const frames = Math.round(30 * tr.rating.duration_s) + 1;
  check(`[${name}] Replay in the 3-D view: the transient's motion plays on the Modes tab (30 frames per second of record)`,
    a.kind === 'replay' && Math.abs(a.replay_frames - frames) <= 1 && a.replay_with_rigid === false
      && b.replay_time_s !== a.replay_time_s && b.frames_drawn > a.frames_drawn && a.max_amplitude > 0,
    `${a.replay_frames} frames (expected ${frames}), t ${a.replay_time_s} → ${b.replay_time_s} s, `
    + `${b.frames_drawn - a.frames_drawn} frames drawn in 1.5 s, largest translation ${(a.max_amplitude * 1e3).toFixed(3)} mm`);
  await page.mouse.move(2, 2);
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(artifacts, `e2e-${name}-replay.png`) });
  return { frames: a.replay_frames, max_translation_m: a.max_amplitude };
}
