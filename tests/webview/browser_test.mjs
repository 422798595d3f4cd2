// The browser viewer in a real browser: Debian's chromium, headless with its software WebGL,
// driven by puppeteer-core (third_party/webview, installed by scripts/setup).
//
//   node browser_test.mjs SWARMANOID_CLI SOURCE_DIR live|replay
//
// live:   `swarmanoid run experiments/diffusion.xml --serve 0`; the page shows the robot count,
//         pauses, steps once (the tick goes up by exactly one), selects a robot by clicking it
//         (the inspector's pose is the text output's for that tick), draws something (the
//         screenshot is not blank), and a robot dragged onto another is refused with the reason.
// replay: a recording made with --record, replayed by `swarmanoid view`, seeks on the timeline.
// Exit 77 (ctest: skipped) when chromium or puppeteer-core is missing, saying which.
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [cli, source, mode] = process.argv.slice(2);
const require = createRequire(path.join(source, 'third_party/webview/package.json'));
let puppeteer;
try {
  puppeteer = require('puppeteer-core');
} catch {
  console.log('SKIP: puppeteer-core is not installed (scripts/setup runs npm ci in third_party/webview)');
  process.exit(77);
}
const chromium = ['chromium', 'chromium-browser'].map((c) => spawnSync('sh', ['-c', `command -v ${c}`]).stdout.toString().trim()).find((p) => p);
if (!chromium) {
  console.log('SKIP: chromium is not installed (scripts/packages/webview.txt; run scripts/setup)');
  process.exit(77);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'swarmanoid_browser_'));
const children = [];
let browser;
function fail(message) {
  console.error(`FAIL: ${message}`);
  cleanup();
  process.exit(1);
}
function cleanup() {
  for (const c of children) if (c.exitCode === null) c.kill('SIGKILL');
  fs.rmSync(work, { recursive: true, force: true });
}
function check(condition, message) {
  if (!condition) fail(message);
  console.log(`ok: ${message}`);
}

// Starts swarmanoid and waits for the line with the viewer's address (port 0: a free one).
function serve(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    children.push(child);
    let out = '', err = '';
    const timer = setTimeout(() => reject(new Error(`no viewer address within 30 s: ${out} ${err}`)), 30000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/viewer at (http:\/\/[^ ]+\/)/);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1], stderr: () => err }); }
    });
    child.stderr.on('data', (d) => { err += d; });
    child.on('exit', (code) => reject(new Error(`swarmanoid exited (${code}): ${err}`)));
  });
}

async function statusOf(page) {
  const text = await page.$eval('#status', (e) => e.textContent);
  const tick = text.match(/tick (\d+)/), robots = text.match(/robots (\d+)/);
  return { text, tick: tick ? Number(tick[1]) : -1, robots: robots ? Number(robots[1]) : -1, paused: /paused|finished/.test(text) };
}
async function waitStatus(page, want, what) {
  const end = Date.now() + 30000;
  let s;
  while (Date.now() < end) {
    s = await statusOf(page);
    if (want(s)) return s;
    await new Promise((r) => setTimeout(r, 50));
  }
  fail(`${what}: the status still says "${s && s.text}"`);
}

async function openPage(url) {
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1024,640'],
    defaultViewport: { width: 1024, height: 640 },
  });
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  return { page, errors };
}

// How much of the view is drawn: the share of pixels unlike the background, and how many
// colours there are.
async function drawnShare(page) {
  return page.evaluate(() => {
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width; c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const bg = [d[0], d[1], d[2]];
    let other = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 16) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 12) other++;
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { share: other / (d.length / 16), colours: colours.size };
  });
}

async function live() {
  const out = path.join(work, 'out');
  const { child, url } = await serve(['run', path.join(source, 'experiments/diffusion.xml'), '--serve', '0', '--out', out,
    '--ticks', '100000', '--set', 'visualization/text/@period=1', '--quiet']);
  const { page, errors } = await openPage(url);
  await waitStatus(page, (s) => s.robots === 21, 'the page shows the experiment\'s 21 robots');
  console.log('ok: the status shows 21 robots');
  await page.click('#pause');
  const paused = await waitStatus(page, (s) => s.paused, 'pause');
  await page.click('#step');
  const stepped = await waitStatus(page, (s) => s.tick === paused.tick + 1 && s.paused, `one step from tick ${paused.tick}`);
  await new Promise((r) => setTimeout(r, 500));
  check((await statusOf(page)).tick === paused.tick + 1, `one step: tick ${paused.tick} -> ${stepped.tick}, and no further`);

  // Click fb0 where the page drew it.
  await page.waitForFunction(() => window.viewer.poses.length > 0 && !window.viewer.dirty);
  const at = await page.evaluate(() => window.viewer.screenOf('fb0'));
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction(() => window.viewer.inspected && window.viewer.inspected.id === 'fb0');
  const inspected = await page.evaluate(() => window.viewer.inspected);
  check(inspected.tick === stepped.tick, `clicking fb0 opens its inspector at tick ${inspected.tick}`);
  const inspectorText = await page.$eval('#inspector', (e) => e.textContent);
  check(inspectorText.includes(`x ${inspected.pose.x}`), 'the inspector shows the pose');
  check(/footbot_proximity  values( [0-9.]+){24}/.test(inspectorText) && /differential_steering  velocity_cm_s/.test(inspectorText),
    'the inspector shows the proximity readings and the wheels\' last command');
  await page.waitForFunction(() => window.viewer.overlaySegments >= 24, { timeout: 10000 });
  console.log('ok: the selected robot\'s 24 proximity rays are drawn');

  const shot = path.join(work, 'live.png');
  await page.screenshot({ path: shot });
  const drawn = await drawnShare(page);
  check(fs.statSync(shot).size > 10000 && drawn.share > 0.05 && drawn.colours > 20,
    `the screenshot is not blank (${(100 * drawn.share).toFixed(0)} % drawn, ${drawn.colours} colours)`);
  if (process.env.SWARMANOID_SCREENSHOT) fs.copyFileSync(shot, process.env.SWARMANOID_SCREENSHOT);

  // Drag fb0 onto the nearest other robot: refused, with the reason.
  const target = await page.evaluate(() => {
    const v = window.viewer, me = v.poses[v.scene.entities.findIndex((e) => e.id === 'fb0')];
    let best = null, bestD = 1e9;
    v.scene.entities.forEach((e, i) => {
      if (!e.robot || e.id === 'fb0') return;
      const p = v.poses[i], d = Math.hypot(p.p[0] - me.p[0], p.p[1] - me.p[1]);
      if (d < bestD) { bestD = d; best = e.id; }
    });
    return { id: best, at: v.screenOf(best) };
  });
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await page.mouse.move((at.x + target.at.x) / 2, (at.y + target.at.y) / 2);
  await page.mouse.move(target.at.x, target.at.y);
  await page.mouse.up();
  await page.waitForFunction(() => window.viewer.lastMessage && /move/.test(window.viewer.lastMessage.text), { timeout: 20000 });
  const refusal = await page.evaluate(() => window.viewer.lastMessage);
  check(refusal.kind === 'refused' && refusal.text.includes(`would overlap '${target.id}'`),
    `dragging fb0 onto ${target.id} is refused: "${refusal.text}"`);
  // Trails and FSM colours: drawn while the run goes on.
  await page.click('#trails');
  await page.click('#fsm-colors');
  await page.click('#play');
  await page.waitForFunction(() => [...window.viewer.trails.values()].some((t) => t.length >= 6), { timeout: 20000 });
  console.log('ok: trails follow the robots');
  check(errors.length === 0, `no script errors on the page ${errors.join('; ')}`);

  // The simulator's own output for that tick: the text output's row of fb0 (written when the
  // run ends: Ctrl-C keeps it as poses.csv.partial).
  await browser.close();
  browser = null;
  child.kill('SIGINT');
  await new Promise((r) => child.on('exit', r));
  const rows = fs.readFileSync(path.join(out, 'poses.csv.partial'), 'utf8').split('\n');
  const row = rows.find((r) => r.startsWith(`${inspected.tick},fb0,`));
  check(row, `the text output has fb0 at tick ${inspected.tick}`);
  const [, , , x, y, z, yaw] = row.split(',');
  check(Number(x) === inspected.pose.x && Number(y) === inspected.pose.y && Number(z) === inspected.pose.z &&
        Number(yaw) === inspected.pose.yaw,
    `the inspector's pose (${inspected.pose.x}, ${inspected.pose.y}, ${inspected.pose.yaw}) is the text output's (${x}, ${y}, ${yaw})`);
}

async function replay() {
  const out = path.join(work, 'out');
  const made = spawnSync(cli, ['run', path.join(source, 'experiments/diffusion.xml'), '--ticks', '120', '--out', out,
    '--record', 'run.swrec', '--quiet']);
  check(made.status === 0, `a run recorded: ${made.stderr}`);
  const { url } = await serve(['view', path.join(out, 'run.swrec'), '--serve', '0']);
  const { page, errors } = await openPage(url);
  await waitStatus(page, (s) => s.robots === 21, 'the replay shows 21 robots');
  await page.click('#pause');
  await waitStatus(page, (s) => s.paused, 'pause the replay');
  check(await page.$eval('#timeline', (e) => getComputedStyle(e).display !== 'none'), 'the replay has a timeline');
  const before = await page.evaluate(() => JSON.stringify(window.viewer.poses[6].p));
  await page.$eval('#scrubber', (e) => { e.value = 60; e.dispatchEvent(new Event('input')); });
  await waitStatus(page, (s) => s.tick === 60, 'seek to tick 60');
  await page.waitForFunction((b) => JSON.stringify(window.viewer.poses[6].p) !== b, { timeout: 10000 }, before);
  console.log('ok: seeking to tick 60 moved the robots');
  await page.$eval('#scrubber', (e) => { e.value = 5; e.dispatchEvent(new Event('input')); });
  await waitStatus(page, (s) => s.tick === 5, 'seek back to tick 5');
  await page.click('#step');
  await waitStatus(page, (s) => s.tick === 6, 'step the replay');
  const drawn = await drawnShare(page);
  check(drawn.share > 0.05, 'the replay is drawn');
  check(errors.length === 0, `no script errors on the page ${errors.join('; ')}`);
}

try {
  await (mode === 'replay' ? replay() : live());
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
}
cleanup();
console.log('PASS');
