// `tauwalk view RUN_DIR` in Chromium: the viewer loads the run with no console errors, draws it
// (the canvas is not blank), the actor is somewhere else at two times (pixels differ where it
// walked), a step-over label appears at its obstacle when the decision is made, the controls play,
// scrub and change speed, and the server refuses whatever is not a file of the run or the viewer.
// Usage: node browser_viewer.mjs TAUWALK RUN_DIR ARTIFACTS_DIR
import { readFileSync } from 'node:fs';
import { request } from 'node:http';
import { join } from 'node:path';
import { artifactsDir, check, openBrowser, startViewer, stopViewer } from './browser.mjs';

const [tauwalk, runDir, artifacts] = process.argv.slice(2);
if (!tauwalk || !runDir || !artifacts) {
  console.error('usage: node browser_viewer.mjs TAUWALK RUN_DIR ARTIFACTS_DIR');
  process.exit(2);
}
artifactsDir(artifacts);
const trace = JSON.parse(readFileSync(join(runDir, 'trace.json'), 'utf8'));
const actor = trace.actors[0];
const stepOver = actor.decisions.find((d) => d.action === 'step_over');
const crossing = actor.crossings[0];
check(stepOver && crossing, `the run has a step-over to look at (${actor.id})`);

// A raw GET, the path sent exactly as written (no URL normalisation on the way).
function get(port, path) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, method: 'GET' }, (res) => {
      res.resume();
      res.on('end', () => resolve(res.statusCode));
    });
    req.on('error', reject);
    req.end();
  });
}

// The canvas' pixels, read back in the page (the renderer keeps its drawing buffer).
async function pixels(page) {
  return page.evaluate(() => {
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width; c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    return { width: c.width, height: c.height,
             data: Array.from(ctx.getImageData(0, 0, c.width, c.height).data) };
  });
}

function differingPixels(a, b) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
              Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 48) ++n;
  }
  return n;
}

const viewer = await startViewer(tauwalk, runDir);
const { page, errors, close } = await openBrowser();
try {
  console.log(`viewer at ${viewer.url}`);
  await page.goto(`${viewer.url}?paused=1&t=0`);
  await page.waitForFunction(() => window.tauwalk.ready || window.tauwalk.error, null,
                             { timeout: 90000 });
  check(!(await page.evaluate(() => window.tauwalk.error)), 'the viewer loads the run');
  const duration = await page.evaluate(() => window.tauwalk.duration);
  check(Math.abs(duration - actor.time_s) < 0.2,
        `it plays the whole walk (${duration.toFixed(2)} s; the trace ends at ${actor.time_s.toFixed(2)} s)`);

  // Not blank: most of a frame of the whole street is something other than one colour.
  await page.evaluate(() => window.tauwalk.follow(null));
  const first = await pixels(page);
  const counts = new Map();
  for (let i = 0; i < first.data.length; i += 4) {
    const key = (first.data[i] >> 4) << 8 | (first.data[i + 1] >> 4) << 4 | first.data[i + 2] >> 4;
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const commonest = Math.max(...counts.values()) / (first.width * first.height);
  check(counts.size > 12 && commonest < 0.9,
        `the canvas is not blank (${counts.size} colours; the commonest covers ${(100 * commonest).toFixed(0)} %)`);

  // The same camera at two times, without footprints and labels: only the walker moves.
  await page.uncheck('#footprints');
  const t1 = 0.25 * actor.time_s;
  const t2 = 0.5 * actor.time_s;
  await page.evaluate((t) => window.tauwalk.setTime(t), t1);
  const p1 = await page.evaluate((id) => window.tauwalk.actorPosition(id), actor.id);
  const at1 = await pixels(page);
  await page.screenshot({ path: join(artifacts, 'viewer-overview-1.png') });
  await page.evaluate((t) => window.tauwalk.setTime(t), t2);
  const p2 = await page.evaluate((id) => window.tauwalk.actorPosition(id), actor.id);
  const at2 = await pixels(page);
  await page.screenshot({ path: join(artifacts, 'viewer-overview-2.png') });
  const moved = Math.hypot(p2[0] - p1[0], p2[2] - p1[2]);
  check(moved > 3, `the walker's pelvis moved ${moved.toFixed(2)} m between ${t1.toFixed(1)} s and ${t2.toFixed(1)} s`);
  const changed = differingPixels(at1, at2);
  check(changed > 100, `the frames at the two times differ in ${changed} pixels`);
  await page.check('#footprints');

  // Following the walker to its first step-over: the label appears when the decision is made.
  await page.evaluate((id) => window.tauwalk.follow(id), actor.id);
  await page.evaluate((t) => window.tauwalk.setTime(t), stepOver.t_s - 0.2);
  const before = await page.evaluate(() => window.tauwalk.visibleLabels());
  check(!before.some((l) => l.includes(`step over ${stepOver.obstacle}`)),
        `no label for ${stepOver.obstacle} before the decision (${stepOver.t_s.toFixed(2)} s)`);
  await page.evaluate((t) => window.tauwalk.setTime(t), stepOver.t_s + 0.3);
  const label = page.locator(`.decision.step_over[data-obstacle="${stepOver.obstacle}"]`);
  check(await label.isVisible(), `a step-over label for ${stepOver.obstacle} appears after it`);
  const text = await label.textContent();
  check(text.includes(`τ ${stepOver.tau_s.toFixed(2)} s`), `the label gives τ: "${text}"`);
  const box = await label.boundingBox();
  check(box && box.x >= 0 && box.y >= 0 && box.x + box.width <= 1280 && box.y + box.height <= 720,
        'the label is on the screen');
  await page.screenshot({ path: join(artifacts, 'viewer-decision.png') });

  // At the crossing: the lead foot over the obstacle, footprints behind.
  const lead = actor.footsteps[crossing.lead_step];
  const tCross = lead.lift_s + crossing.lead_fraction * (lead.land_s - lead.lift_s);
  await page.evaluate((t) => window.tauwalk.setTime(t), tCross);
  const shown = await page.evaluate(() => window.tauwalk.footprintsShown());
  const landed = actor.footsteps.filter((s) => s.land_s <= tCross).length;
  check(shown === landed, `the footprints landed by ${tCross.toFixed(2)} s are on the ground (${shown} of ${landed})`);
  await page.screenshot({ path: join(artifacts, 'viewer-crossing.png') });

  // The controls: play runs the clock, the scrub bar sets it, speed changes the rate.
  await page.selectOption('#speed', '2');
  await page.evaluate(() => window.tauwalk.setTime(1));
  await page.click('#play');
  await page.waitForTimeout(600);
  await page.click('#play');
  const played = await page.evaluate(() => window.tauwalk.time()) - 1;
  check(played > 0.6, `play at 2× ran the clock ${played.toFixed(2)} s in about 0.6 s`);
  // As a drag of the bar does: a new value, then an input event (playwright-core's fill refuses a
  // value the range's step rounds).
  await page.locator('#scrub').evaluate((bar, value) => {
    bar.value = value;
    bar.dispatchEvent(new Event('input', { bubbles: true }));
  }, String(0.75 * duration));
  const scrubbed = await page.evaluate(() => window.tauwalk.time());
  check(Math.abs(scrubbed - 0.75 * duration) < 0.05, `the scrub bar moved the clock to ${scrubbed.toFixed(2)} s`);

  check(errors.length === 0, `no console errors${errors.length ? `: ${errors.join(' | ')}` : ''}`);

  // The server: files of the run and of the viewer, nothing else.
  check(await get(viewer.port, '/run/trace.json') === 200, 'the run\'s trace.json is served');
  const traversals = ['/run/../CMakeLists.txt', '/run/%2e%2e/%2e%2e/etc/passwd',
                      '/run/..%2ftrace.json', '/viewer/../package.json',
                      '/three/../../package-lock.json', '/etc/passwd', '//etc/passwd',
                      '/run/%2fetc%2fpasswd', '/run/trace.json%00.html'];
  const refusals = () => (viewer.log.stderr.match(/^view: refused GET /gm) || []).length;
  const refused_before = refusals();
  for (const path of traversals) {
    check(await get(viewer.port, path) === 404, `${path} is refused with 404`);
  }
  // The log line is written before the answer, but may reach this process after it.
  const refused = () => refusals() - refused_before;
  for (let i = 0; i < 40 && refused() < traversals.length; ++i) {
    await new Promise((r) => setTimeout(r, 50));
  }
  check(refused() === traversals.length,
        `each refusal is logged on the server's stderr (${refused()} lines)`);
} finally {
  await close();
  const stopped = await stopViewer(viewer);
  console.log(`tauwalk view stopped (${stopped.code ?? stopped.signal})`);
}
