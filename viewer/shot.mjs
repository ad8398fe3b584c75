// Open a drape.html in headless Chromium (software WebGL), wait until the viewer says it is
// ready, and take a screenshot. Used by crates/drape/tests/browser.rs; runnable by hand:
//
//   node shot.mjs PAGE.html SHOT.png [PAGE2.html SHOT2.png ...]   (CHROMIUM=... to override)
//
// Every page gets its own tab in one browser. Prints one JSON array on stdout, one object per page:
// { page, ready, error, state, status, webgl, consoleErrors, pageErrors, externalRequests,
// consoleWarnings }. Exit code 0 when every page became ready with no console error, no page
// error and no request other than file:, blob: or data:; 1 otherwise; 2 when Chromium could not
// be started at all.
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const pairs = process.argv.slice(2);
if (pairs.length === 0 || pairs.length % 2 !== 0) {
  console.error('usage: node shot.mjs PAGE.html SHOT.png [PAGE2.html SHOT2.png ...]');
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const args = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  // No GPU here or in CI: WebGL runs on SwiftShader (software), which Chromium only allows when
  // asked for explicitly.
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];
const READY_TIMEOUT_MS = 60000;

const results = [];
// A fresh profile every run (Playwright takes it as the persistent context's directory, which it
// passes to Chromium as --user-data-dir).
const profile = mkdtempSync(join(tmpdir(), 'unseam-chromium-'));
let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath,
    headless: true,
    args,
    viewport: { width: 800, height: 600 },
    deviceScaleFactor: 1,
    timeout: 30000,
  });
} catch (e) {
  rmSync(profile, { recursive: true, force: true });
  console.log(JSON.stringify([{ error: `could not start Chromium at ${executablePath}: ${e.message}` }]));
  process.exit(2);
}

async function visit(page_path, shot_path) {
  const result = {
    page: page_path,
    ready: false,
    error: null,
    state: null,
    status: null,
    webgl: null,
    consoleErrors: [],
    pageErrors: [],
    externalRequests: [],
    consoleWarnings: [],
  };
  const page = await context.newPage();
  page.on('request', (r) => {
    if (!/^(file|blob|data):/.test(r.url())) result.externalRequests.push(r.url());
  });
  page.on('console', (m) => {
    const text = m.text();
    if (m.type() === 'error') result.consoleErrors.push(text);
    else if (m.type() === 'warning') result.consoleWarnings.push(text);
  });
  page.on('pageerror', (e) => result.pageErrors.push(String(e && e.stack ? e.stack : e)));
  try {
    await page.goto(pathToFileURL(resolve(page_path)).href, { waitUntil: 'load' });
    await page.waitForFunction(
      () => window.__unseamReady === true || typeof window.__unseamError === 'string',
      null,
      { timeout: READY_TIMEOUT_MS },
    );
    Object.assign(
      result,
      await page.evaluate(() => {
        const gl = document.querySelector('#unseam-view canvas')?.getContext('webgl2');
        const ext = gl && gl.getExtension('WEBGL_debug_renderer_info');
        return {
          ready: window.__unseamReady === true,
          error: window.__unseamError ?? null,
          state: document.body.dataset.state ?? null,
          status: document.getElementById('unseam-status')?.textContent ?? null,
          webgl: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl ? 'webgl2' : null,
        };
      }),
    );
    await page.screenshot({ path: shot_path });
  } catch (e) {
    result.error = result.error ?? String(e && e.message ? e.message : e);
  } finally {
    await page.close();
  }
  return result;
}

try {
  for (let i = 0; i < pairs.length; i += 2) results.push(await visit(pairs[i], pairs[i + 1]));
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(results));
const ok = results.every(
  (r) =>
    r.ready &&
    !r.error &&
    r.consoleErrors.length === 0 &&
    r.pageErrors.length === 0 &&
    r.externalRequests.length === 0,
);
process.exit(ok ? 0 : 1);
