// Shared by the browser tests: Debian's Chromium, headless, driven by playwright-core, and a
// `tauwalk view` server started and stopped around a test. A test prints what it checks and exits
// non-zero on the first failure; screenshots go to an artifacts folder.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, existsSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const kChromium = '/usr/bin/chromium';
// The exit code that tells CTest a test was skipped (SKIP_RETURN_CODE).
export const kSkipped = 77;

// The flags Chromium needs here to run headless with WebGL through SwiftShader and without
// reaching the network (../shared/DEPENDENCIES.md).
const kFlags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                '--disable-background-networking', '--disable-component-update', '--disable-sync'];

export function check(condition, what) {
  if (!condition) {
    console.error(`FAIL: ${what}`);
    process.exitCode = 1;
    throw new Error(what);
  }
  console.log(`ok: ${what}`);
}

// A fresh browser profile and a page that records every console error and uncaught exception.
export async function openBrowser({ width = 1280, height = 720 } = {}) {
  if (!existsSync(kChromium)) {
    console.log(`SKIP: ${kChromium} is missing (scripts/setup.sh installs Debian's chromium)`);
    process.exit(kSkipped);
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch {
    console.log('SKIP: playwright-core is missing (scripts/setup.sh runs npm ci in tools/consumers)');
    process.exit(kSkipped);
  }
  const profile = mkdtempSync(join(tmpdir(), 'tauwalk-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: kChromium, headless: true, args: kFlags,
    viewport: { width, height }, deviceScaleFactor: 1,
  });
  const page = context.pages()[0] ?? await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const close = async () => {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { page, errors, close };
}

export function artifactsDir(dir) {
  mkdirSync(dir, { recursive: true });
  return dir;
}

// Starts `tauwalk view DIR --port 0`; resolves with its address once it has printed it.
export function startViewer(tauwalk, runDir) {
  return new Promise((resolve, reject) => {
    const server = spawn(tauwalk, ['view', runDir, '--port', '0'],
                         { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const log = { stderr: '' };
    server.stderr.on('data', (d) => { log.stderr += d; });
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ server, url: m[0], port: Number(m[1]), log });
    });
    server.on('exit', (code) => reject(new Error(`tauwalk view exited (${code}): ${log.stderr}`)));
  });
}

export function stopViewer(viewer) {
  return new Promise((resolve) => {
    viewer.server.removeAllListeners('exit');
    viewer.server.on('exit', (code, signal) => resolve({ code, signal }));
    viewer.server.kill('SIGTERM');
  });
}
