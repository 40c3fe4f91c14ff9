// Helpers shared by the browser checks: waiting for a published widget to settle, scrolling it
// into view, dropping files on the canvas.
//
//   import { settled, reveal, dropFiles } from './ui.mjs';

// The state once widget `key` is published and has not moved for 300 ms (a collapsing section
// animates open: a rectangle read during the animation is stale by the time of the click). The
// pointer is moved over the status line each time so that egui draws frames (an idle app does not
// repaint, and a layout that settles one frame later would otherwise never be published).
export async function settled(page, key, { readState, waitState, canvasBox }, ms = 10_000) {
  let st = await waitState(page, (s) => s.widgets && s.widgets[key], ms);
  for (let i = 0; i < 40; i++) {
    await page.mouse.move(canvasBox.x + canvasBox.width - 4 - (i % 2) * 3, canvasBox.y + canvasBox.height - 4);
    await page.waitForTimeout(300);
    const next = await readState(page);
    if (next.frame < st.frame + 2) continue; // not yet two new frames: compare later
    const a = st.widgets[key], b = next.widgets && next.widgets[key];
    st = next;
    if (a && b && a.x === b.x && a.y === b.y && a.w === b.w && a.h === b.h) break;
  }
  return st;
}

// Scrolls the panel under `key` until the widget lies inside the canvas, and returns the state.
// The wheel goes to the innermost scroll area under the pointer: over an inner list (the
// Calibrate panel's parameters) it scrolls the list, not the panel, so when the widget did not
// move the next wheel is given near the top of the canvas.
export async function reveal(page, key, ctx) {
  const { canvasBox } = ctx;
  let st = await settled(page, key, ctx);
  let stuck = 0;
  for (let i = 0; i < 12; i++) {
    const w = st.widgets[key];
    if (!w) break;
    const s = st.pixels_per_point / (await page.evaluate(() => window.devicePixelRatio));
    const top = w.y * s, bottom = (w.y + w.h) * s;
    // in view: below the top bar and above the status bar (each about 24 px) with a margin
    const low = canvasBox.height - 30;
    if (top > 40 && bottom < low) return st;
    const y = stuck % 2 === 0 ? Math.min(Math.max(top, 60), canvasBox.height - 60) : 80;
    // Hover first and stay while egui's smooth scrolling plays out: the scroll goes to the
    // area under the pointer frame by frame, and `settled` moves the pointer away.
    await page.mouse.move(canvasBox.x + (w.x + w.w / 2) * s, canvasBox.y + y);
    await page.waitForTimeout(300);
    await page.mouse.move(canvasBox.x + (w.x + w.w / 2) * s + 2, canvasBox.y + y);
    await page.mouse.wheel(0, bottom >= low ? 300 : -300);
    for (let k = 0; k < 4; k++) {
      await page.mouse.move(canvasBox.x + (w.x + w.w / 2) * s + 3 + (k % 2), canvasBox.y + y);
      await page.waitForTimeout(200);
    }
    const next = await settled(page, key, ctx);
    const b = next.widgets[key];
    stuck = b && b.x === w.x && b.y === w.y ? stuck + 1 : 0;
    if (process.env.UAM_E2E_DEBUG) console.log('reveal', key, i, y, JSON.stringify(w), JSON.stringify(b), stuck);
    st = next;
  }
  return st;
}

// Drops files ([{name, text, type}]) on the canvas together, the way a browser delivers a drag
// from the desktop (one DataTransfer: the app reads files dropped together together).
export async function dropFiles(page, files) {
  await page.evaluate((files) => {
    const dt = new DataTransfer();
    for (const f of files) dt.items.add(new File([f.text], f.name, { type: f.type || 'text/plain' }));
    const canvas = document.getElementById('the_canvas_id');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  }, files);
}

// Clicks widget `key` (where it settled; `find` = `reveal` for a widget in a scrolled panel)
// until the state satisfies `pred`, at most `tries` times, each given `ms` to show its effect;
// returns { st, attempts }. egui takes a press and release more than 0.8 s apart for a drag,
// not a click, and on a loaded machine a software-rendered frame can fall between the two
// (frames of about 1 s were measured): the click is then lost, and is made again.
export async function clickUntil(page, key, pred, ctx, { tries = 3, ms = 5_000, find = settled } = {}) {
  for (let attempt = 1; attempt <= tries; attempt++) {
    const st = await find(page, key, ctx);
    await ctx.clickWidget(page, st, key);
    const deadline = Date.now() + ms;
    while (Date.now() < deadline) {
      const s = await ctx.readState(page);
      if (pred(s)) return { st: s, attempts: attempt };
      await page.waitForTimeout(100);
    }
  }
  throw new Error(`clicking '${key}' ${tries} times had no effect`);
}
