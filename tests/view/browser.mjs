// What the view's browser tests share: Debian's Chromium driven by
// puppeteer-core from tests/js (never a browser download), a step log on
// stdout, and page conditions awaited with a timeout (never a sleep).
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(here, '..', 'js', 'package.json'));
const puppeteer = require('puppeteer-core');

// Prints @p text with the seconds since the test started.
export function step(text) {
  console.log(`[${process.uptime().toFixed(1)} s] ${text}`);
}

// Awaits @p fn on the page, failing with @p what when @p timeout ms pass.
export async function awaitPage(page, what, fn, timeout, ...fnArgs) {
  try {
    return await page.waitForFunction(fn, { timeout, polling: 50 }, ...fnArgs);
  } catch (e) {
    throw new Error(`timed out after ${timeout / 1000} s waiting for ${what}`);
  }
}

// Headless Chromium at @p executablePath, 1600 x 1000 (root needs --no-sandbox).
export function launchBrowser(executablePath) {
  return puppeteer.launch({
    executablePath,
    headless: 'new',
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--window-size=1600,1000'],
    defaultViewport: { width: 1600, height: 1000 },
  });
}
