// The report of a run opens in Chromium with no console errors and shows its map: one footprint
// mark per footstep of trace.json, every obstacle the actors met, the decisions labelled.
// Usage: node browser_report.mjs RUN_DIR ARTIFACTS_DIR
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { artifactsDir, check, openBrowser } from './browser.mjs';

const [runDir, artifacts] = process.argv.slice(2);
if (!runDir || !artifacts) {
  console.error('usage: node browser_report.mjs RUN_DIR ARTIFACTS_DIR');
  process.exit(2);
}
const trace = JSON.parse(readFileSync(join(runDir, 'trace.json'), 'utf8'));
const footsteps = trace.actors.reduce((n, a) => n + a.footsteps.length, 0);
const decisions = trace.actors.reduce((n, a) => n + a.decisions.length, 0);

const { page, errors, close } = await openBrowser({ width: 1400, height: 900 });
try {
  // Nothing but the file itself may be loaded: the report is self-contained.
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  const url = pathToFileURL(resolve(runDir, 'report.html')).href;
  await page.goto(url, { waitUntil: 'load' });
  check(requests.length === 1 && requests[0] === url,
        `the report loads nothing but itself (${requests.length} request(s))`);
  const map = page.locator('svg.map');
  check(await map.count() === 1, 'the report has one map');
  const box = await map.boundingBox();
  check(box && box.width > 400 && box.height > 100,
        `the map is drawn large enough to read (${box && box.width.toFixed(0)} × ${box && box.height.toFixed(0)} px)`);
  const prints = await page.locator('svg.map .fl, svg.map .fr').count();
  check(prints === footsteps, `the map marks every footstep (${prints} of ${footsteps})`);
  const left = await page.locator('svg.map .fl').count();
  check(left > 0 && left < prints, `left and right footprints are told apart (${left} left)`);
  const labels = await page.locator('svg.map .decision').count();
  check(labels === decisions, `every decision is labelled on the map (${labels} of ${decisions})`);
  const obstacles = await page.locator('svg.map .ob').count();
  check(obstacles > 0, `the obstacles are drawn (${obstacles})`);
  await page.screenshot({ path: join(artifactsDir(artifacts), 'report.png'), fullPage: true });
  await map.screenshot({ path: join(artifacts, 'report-map.png') });
  check(errors.length === 0, `no console errors${errors.length ? `: ${errors.join(' | ')}` : ''}`);
} finally {
  await close();
}
