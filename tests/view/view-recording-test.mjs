// tests/view: petrel-view --mcap's page in headless Chromium (puppeteer-core).
// On view_write_recording's 10 s recording: it plays (robots move), speeds up,
// the goal at 5 s shows in the score, a seek back to 2 s resets it, pause
// stops the clock, and the selected robot's nets show its marking. With
// --recorded N the file is a petrel-record recording of a match of N robots
// (view-test.sh makes one): its robots, ball and nets must show after a seek
// into the match. Every step awaits a condition on the page with a timeout;
// none sleeps.
//   node view-recording-test.mjs --url URL --screenshot FILE [--recorded N] [--chromium PATH]
import { parseArgs } from 'node:util';

import { awaitPage, launchBrowser, step } from './browser.mjs';

const { values: args } = parseArgs({
  options: {
    url: { type: 'string' },
    screenshot: { type: 'string' },
    chromium: { type: 'string', default: '/usr/bin/chromium' },
    recorded: { type: 'string' },
  },
});
if (!args.url || !args.screenshot) {
  console.error('usage: view-recording-test.mjs --url URL --screenshot FILE [--recorded N]');
  process.exit(2);
}
const SECOND = 1e9;

// Pauses and seeks to @p t_ns, awaiting the server's time there.
async function seek(page, t_ns) {
  await page.evaluate((t) => {
    window.petrelView.socket.send(JSON.stringify({ type: 'pause' }));
    window.petrelView.socket.send(JSON.stringify({ type: 'seek', t_ns: t }));
  }, t_ns);
  await awaitPage(page, `the seek to ${t_ns}`, (t) =>
    !window.petrelView.playing && Math.abs(window.petrelView.t_ns - t) < 1e6, 5000, t_ns);
}

// view_write_recording's 10 s recording.
async function checkSyntheticRecording(page) {
  const span = await page.evaluate(() => window.petrelView.end_ns - window.petrelView.start_ns);
  if (Math.abs(span - 10 * SECOND) > 0.1 * SECOND) throw new Error(`recording spans ${span} ns, not 10 s`);
  step('recording mode, 10 s');
  await awaitPage(page, 'two robots', () => document.querySelectorAll('#robots .robot').length === 2, 10000);
  const x0 = await page.$eval('#robots .robot', (g) => +g.dataset.x);
  await awaitPage(page, 'a robot to move while playing', (x) =>
    Math.abs(+document.querySelector('#robots .robot').dataset.x - x) > 0.05, 10000, x0);
  step('playing: robots move');

  await page.select('#speed', '4');
  await awaitPage(page, 'speed 4', () => window.petrelView.speed === 4, 5000);
  await awaitPage(page, 'the goal at 5 s in the score', () =>
    document.getElementById('score').textContent.includes('cyan 1'), 10000);
  step(`score ${await page.$eval('#score', (e) => e.textContent)}`);

  // Seek back to 2 s: the page is reset and the score is 0 again.
  await seek(page, (await page.evaluate(() => window.petrelView.start_ns)) + 2 * SECOND);
  await awaitPage(page, 'the score reset by the seek', () =>
    document.getElementById('score').textContent.includes('cyan 0') &&
    document.querySelectorAll('#robots .robot').length === 2, 5000);
  step('sought to 2 s: score reset');

  // Paused: the clock stands.
  const [t, heard] = await page.evaluate(() => [window.petrelView.t_ns, window.petrelView.timeMessages]);
  await awaitPage(page, 'time messages while paused', (n) => window.petrelView.timeMessages > n + 3,
                  2000, heard);
  if ((await page.evaluate(() => window.petrelView.t_ns)) !== t) throw new Error('the clock ran while paused');

  // cyan 1's nets with its marking (NetState at 2 s).
  await page.select('#robot-select', 'cyan/1');
  await awaitPage(page, 'three nets with marked places', () =>
    document.querySelectorAll('#nets .net[data-loaded="true"]').length === 3 &&
    document.querySelectorAll('#nets g.node.marked text.tokens').length >= 3, 20000);
  step(`marking: ${await page.$$eval('#nets .net', (ds) => ds.map((d) => d.dataset.marking).join(' | '))}`);

  // Malformed control messages are answered with errors.
  await page.evaluate(() => window.petrelView.socket.send(JSON.stringify({ type: 'seek', t_ns: 'soon' })));
  await awaitPage(page, 'an error reply to a bad seek', () =>
    window.petrelView.errors.some((e) => e.includes('t_ns')), 5000);
  step('bad seek answered with an error');
}

// A petrel-record recording of a match of @p robots robots.
async function checkRecordedMatch(page, robots) {
  const [start, end] = await page.evaluate(() => [window.petrelView.start_ns, window.petrelView.end_ns]);
  step(`recording of ${((end - start) / SECOND).toFixed(1)} s`);
  await seek(page, start + Math.round(0.7 * (end - start)));
  await awaitPage(page, `${robots} robots and the ball at 70 %`, (n) =>
    document.querySelectorAll('#robots .robot').length >= n &&
    document.getElementById('ball').getAttribute('visibility') === 'visible', 10000, robots);
  step('robots and ball after a seek into the match');
  await page.click('#robots .robot');
  await awaitPage(page, 'the selected robot\'s three nets with marked places', () =>
    document.querySelectorAll('#nets .net[data-loaded="true"]').length >= 3 &&
    document.querySelectorAll('#nets g.node.marked text.tokens').length > 0, 20000);
  step(`marked: ${await page.$$eval('#nets .net', (ds) => ds.map((d) => `${d.dataset.net} ${d.dataset.marked}`).join(' | '))}`);
}

const browser = await launchBrowser(args.chromium);
let failed = false;
let page = null;
try {
  page = await browser.newPage();
  page.on('pageerror', (e) => { console.error(`page error: ${e.message}`); failed = true; });
  await page.goto(args.url, { waitUntil: 'load' });
  await awaitPage(page, 'the recording mode', () => window.petrelView.mode === 'recording' &&
    !document.getElementById('playback').hidden, 10000);
  if (args.recorded) await checkRecordedMatch(page, Number(args.recorded));
  else await checkSyntheticRecording(page);
  await page.screenshot({ path: args.screenshot });
  step(`screenshot ${args.screenshot}`);
  if (failed) throw new Error('the page threw an error');
} catch (e) {
  console.error(`FAILED: ${e.message}`);
  failed = true;
  if (page) {
    await page.screenshot({ path: args.screenshot.replace(/\.png$/, '') + '-failed.png' }).catch(() => {});
  }
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
