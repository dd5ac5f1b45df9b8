// tests/view: petrel-view's page in headless Chromium (puppeteer-core) on a
// running simulated match. Every step awaits a condition on the page with a
// timeout; none sleeps.
//   node view-test.mjs --url URL --robots N --screenshot FILE [--chromium PATH]
import { connect } from 'node:net';
import { parseArgs } from 'node:util';

import { awaitPage, launchBrowser, step } from './browser.mjs';

const { values: args } = parseArgs({
  options: {
    url: { type: 'string' },
    robots: { type: 'string', default: '4' },
    screenshot: { type: 'string' },
    chromium: { type: 'string', default: '/usr/bin/chromium' },
  },
});
if (!args.url || !args.screenshot) {
  console.error('usage: view-test.mjs --url URL --robots N --screenshot FILE [--chromium PATH]');
  process.exit(2);
}
const robots = Number(args.robots);

const browser = await launchBrowser(args.chromium);
let failed = false;
let page = null;
try {
  page = await browser.newPage();
  page.on('pageerror', (e) => { console.error(`page error: ${e.message}`); failed = true; });
  await page.goto(args.url, { waitUntil: 'load' });
  step(`opened ${args.url}`);

  await awaitPage(page, 'the field lines', () => document.querySelectorAll('#field .line').length > 10,
                  10000);
  await awaitPage(page, `${robots} robots on the field`,
                  (n) => document.querySelectorAll('#robots .robot').length >= n, 30000, robots);
  step('robots drawn');
  await awaitPage(page, 'the true ball', () =>
    document.getElementById('ball').getAttribute('visibility') === 'visible', 10000);
  step('ball drawn');

  // Robots move: some robot is 10 cm from where it was first drawn.
  const before = await page.evaluate(() => Object.fromEntries(
    [...document.querySelectorAll('#robots .robot')].map((g) => [g.id, [+g.dataset.x, +g.dataset.y]])));
  await awaitPage(page, 'a robot to move 0.1 m', (start) => {
    for (const g of document.querySelectorAll('#robots .robot')) {
      const p = start[g.id];
      if (p && Math.hypot(+g.dataset.x - p[0], +g.dataset.y - p[1]) > 0.1) return true;
    }
    return false;
  }, 30000, before);
  step('robots move');
  const ball = await page.evaluate(() => {
    const b = document.getElementById('ball');
    return [+b.dataset.x, +b.dataset.y];
  });
  await awaitPage(page, 'the ball to move 0.05 m', (start) => {
    const b = document.getElementById('ball');
    return Math.hypot(+b.dataset.x - start[0], +b.dataset.y - start[1]) > 0.05;
  }, 30000, ball);
  step('ball moves');

  // The referee's state is shown.
  await awaitPage(page, 'the referee state', () =>
    document.getElementById('referee').dataset.command !== '', 10000);

  // Select a robot by clicking it: its nets are drawn, with their marking.
  // The robots move: a click aimed at where one was can land beside it on a
  // loaded machine, so aim again, up to five times. (CI once saw every click
  // land on the ball, drawn over the robot that held it; the ball no longer
  // takes clicks.)
  for (let attempt = 1; attempt <= 5; ++attempt) {
    await page.click('#robots .robot');
    try {
      await page.waitForFunction(() => window.petrelView.selected !== '',
        { timeout: 1000, polling: 50 });
      break;
    } catch (e) {
      step(`click ${attempt} selected nothing (the robot moved)`);
    }
  }
  await awaitPage(page, 'a selected robot', () => window.petrelView.selected !== '', 5000);
  const selected = await page.evaluate(() => window.petrelView.selected);
  step(`selected ${selected}`);
  await awaitPage(page, 'the selected robot\'s three nets drawn', () =>
    document.querySelectorAll('#nets .net[data-loaded="true"]').length >= 3, 30000);
  await awaitPage(page, 'marked places with tokens', () =>
    [...document.querySelectorAll('#nets .net')].some((d) => +d.dataset.marked > 0) &&
    document.querySelectorAll('#nets g.node.marked text.tokens').length > 0, 15000);
  const marking = await page.evaluate(() =>
    [...document.querySelectorAll('#nets .net')].map((d) => `${d.dataset.net}: ${d.dataset.marking}`));
  step(`marking: ${marking.join(' | ')}`);
  // The markings move as the robots play: some robot's NetState, as the page
  // holds it, changes its marked places (required); the selected robot's
  // drawing follows when its own does (said, not required: it may hold still).
  const markings = () => [...window.petrelView.robots.values()]
    .map((r) => JSON.stringify((r.netState?.nets ?? []).map((n) => n.marked))).join('|');
  const firstMarkings = await page.evaluate(markings);
  await page.waitForFunction((f, m) => eval(f)() !== m,
    { timeout: 30000, polling: 100 }, `(${markings.toString()})`, firstMarkings);
  step('a robot\'s marking changed');
  try {
    await page.waitForFunction((m) => [...document.querySelectorAll('#nets .net')]
      .map((d) => `${d.dataset.net}: ${d.dataset.marking}`).join('|') !== m.join('|'),
    { timeout: 10000, polling: 100 }, marking);
    step('the selected robot\'s drawn marking changed');
  } catch (e) {
    step('the selected robot\'s drawn marking did not change in 10 s (it exists, with tokens)');
  }

  // A malformed message is answered with an error, and the page stays connected.
  await page.evaluate(() => window.petrelView.socket.send('not json'));
  await awaitPage(page, 'an error reply to "not json"', () =>
    window.petrelView.errors.some((e) => e.includes('bad message')), 5000);
  await awaitPage(page, 'the page still connected', () =>
    window.petrelView.socket.readyState === WebSocket.OPEN, 1000);
  step('malformed message answered with an error');

  // Clients that go away at any moment: half a request, a WebSocket closed
  // abruptly after its handshake, a page closed while it streams. The server
  // serves on, and this page keeps hearing it.
  const { hostname, port } = new URL(args.url);
  const rawClient = (text) => new Promise((resolve) => {
    const socket = connect(Number(port), hostname, () => {
      socket.write(text, () => { socket.destroy(); resolve(); });
    });
    socket.on('error', resolve);
  });
  await rawClient('GET /field.json HTTP/1.1\r\nHost: x\r\nConn');
  await rawClient('GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n' +
                  'Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n');
  const other = await browser.newPage();
  await other.goto(args.url, { waitUntil: 'load' });
  await other.waitForFunction(() => window.petrelView && window.petrelView.messages > 10,
                              { timeout: 10000, polling: 50 });
  await other.close();
  const heard = await page.evaluate(() => window.petrelView.messages);
  await awaitPage(page, 'messages after other clients went away', (n) =>
    window.petrelView.messages > n + 20 && window.petrelView.socket.readyState === WebSocket.OPEN,
  10000, heard);
  const field = await page.evaluate(async () => (await fetch('field.json')).ok);
  if (!field) throw new Error('the server no longer serves /field.json');
  step('clients that went away at any moment: the server serves on');

  await awaitPage(page, 'every net drawn', () =>
    [...document.querySelectorAll('#nets .net')].every((d) => d.dataset.loaded === 'true'), 20000);
  await page.screenshot({ path: args.screenshot });
  step(`screenshot ${args.screenshot}`);
  if (failed) throw new Error('the page threw an error');
} catch (e) {
  console.error(`FAILED: ${e.message}`);
  failed = true;
  if (page) {
    const shot = args.screenshot.replace(/\.png$/, '') + '-failed.png';
    await page.screenshot({ path: shot }).catch(() => {});
    console.error(`the page as it was: ${shot}`);
  }
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
