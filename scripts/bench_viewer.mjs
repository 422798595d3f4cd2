#!/usr/bin/env -S node --experimental-websocket
// The browser viewer's figures (docs/viewer.md), a benchmark, not a test:
//   scripts/bench_viewer.mjs [--sizes 100,1000,10000] [--ticks 300] [--fps-sizes 1000,10000]
//                            [--only stream,serving,record,page] [--repeat 3]
// on experiments/benchmarks/diffusion_N.xml (N foot-bots at ~1 robot/m2), with build/bin/swarmanoid:
//   stream    bytes per tick and MB/s a page receives at real time (10 ticks/s), for each N
//   serving   robot-steps/s of `run --ticks T` headless against `run --serve` driven as fast as
//             possible by one client ("speed 0", "run T"), N = 1000
//   record    robot-steps/s with and without --record, N = 1000, and the recording's size
//   page      frames/s the page draws in headless chromium (software WebGL), for each N, of the
//             whole arena from above and zoomed in on its centre
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const bin = process.env.SWARMANOID_BIN || path.join(root, 'build/bin/swarmanoid');
const xml = path.join(root, 'experiments/benchmarks/diffusion_N.xml');
const opt = (name, def) => { const i = process.argv.indexOf(name); return i > 0 ? process.argv[i + 1] : def; };
const sizes = opt('--sizes', '100,1000,10000').split(',').map(Number);
const fpsSizes = opt('--fps-sizes', '1000,10000').split(',').map(Number);
const ticks = Number(opt('--ticks', '300'));
const only = opt('--only', 'stream,serving,record,page').split(',');
const repeat = Number(opt('--repeat', '3'));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'swarmanoid_bench_viewer_'));
process.on('exit', () => fs.rmSync(work, { recursive: true, force: true }));

// The --set list that makes diffusion_N.xml hold N robots (as scripts/bench does).
function sets(n) {
  const side = Math.sqrt(n), wall = side / 2 - 0.05, inner = side / 2 - 0.3, q = side / 4;
  const s = [`arena/@size=${side},${side},1`,
    `arena/box[@id='wall_n']/@size=${side},0.1,0.5`, `arena/box[@id='wall_n']/body/@position=0,${wall},0`,
    `arena/box[@id='wall_s']/@size=${side},0.1,0.5`, `arena/box[@id='wall_s']/body/@position=0,-${wall},0`,
    `arena/box[@id='wall_e']/@size=0.1,${side},0.5`, `arena/box[@id='wall_e']/body/@position=${wall},0,0`,
    `arena/box[@id='wall_w']/@size=0.1,${side},0.5`, `arena/box[@id='wall_w']/body/@position=-${wall},0,0`,
    `arena/cylinder[@id='p1']/body/@position=${q},${q},0`, `arena/cylinder[@id='p2']/body/@position=-${q},${q},0`,
    `arena/cylinder[@id='p3']/body/@position=${q},-${q},0`, `arena/cylinder[@id='p4']/body/@position=-${q},-${q},0`,
    `arena/distribute/position/@min=-${inner},-${inner},0`, `arena/distribute/position/@max=${inner},${inner},0`,
    `arena/distribute/entity/@quantity=${n}`];
  return s.flatMap((x) => ['--set', x]);
}

function headless(n, extra = []) {
  const r = spawnSync(bin, ['run', xml, '--ticks', String(ticks), '--out', path.join(work, 'out'), ...sets(n), ...extra], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(r.stderr);
  return Number(r.stdout.match(/robot-steps\/s\s+(\d+)/)[1]);
}

function serve(n, extra = []) {
  return new Promise((resolve, reject) => {
    const child = spawn(bin, ['run', xml, '--serve', '0', '--out', path.join(work, 'out'), '--ticks', '100000000', ...sets(n), ...extra],
      { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/viewer at http:\/\/([^ ]+)\//);
      if (m) resolve({ child, host: m[1] });
    });
    child.on('exit', (c) => reject(new Error(`swarmanoid exited ${c}`)));
  });
}
const stop = (child) => new Promise((r) => { child.on('exit', r); child.kill('SIGINT'); });

// A page's stream without a browser (Node's WebSocket).
function connect(host) {
  const ws = new WebSocket(`ws://${host}/ws`);
  ws.binaryType = 'arraybuffer';
  const c = { ws, bytes: 0, frames: 0, status: null, listeners: [] };
  ws.onmessage = (e) => {
    if (typeof e.data === 'string') {
      const m = JSON.parse(e.data);
      if (m.type === 'status') { c.status = m; c.listeners.forEach((f) => f(m)); }
    } else { c.bytes += e.data.byteLength; c.frames++; }
  };
  return new Promise((r) => { ws.onopen = () => r(c); });
}
const until = (c, want) => new Promise((r) => { const f = (m) => { if (want(m)) { c.listeners.splice(c.listeners.indexOf(f), 1); r(m); } }; c.listeners.push(f); });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

console.log(`# ${new Date().toISOString().slice(0, 10)}, ${os.cpus().length} cores, ${bin}`);
if (only.includes('stream')) console.log('\n## stream at real time (10 ticks/s), one page');
for (const n of only.includes('stream') ? sizes : []) {
  const { child, host } = await serve(n);
  const c = await connect(host);
  await until(c, (s) => s.tick >= 20);
  const b0 = c.bytes, t0 = c.status.tick, w0 = Date.now();
  await sleep(10000);
  const dt = c.status.tick - t0, wall = (Date.now() - w0) / 1000;
  console.log(`N=${n}: ${((c.bytes - b0) / dt / 1000).toFixed(1)} kB/tick, ${((c.bytes - b0) / wall / 1e6).toFixed(2)} MB/s at ${(dt / wall).toFixed(1)} ticks/s`);
  c.ws.close();
  await stop(child);
}

// Served runs and headless ones alternate, so that a change of the machine's load hits both.
if (only.includes('serving')) {
  console.log('\n## serving overhead, N=1000');
  const plain = [], served = [];
  for (let r = 0; r < repeat; r++) {
    plain.push(headless(1000));
    const { child, host } = await serve(1000, ['--paused']);
    const c = await connect(host);
    await until(c, (s) => s.tick === 0);
    c.ws.send('speed 0');
    const w0 = Date.now();
    c.ws.send(`run ${ticks}`);
    await until(c, (s) => s.tick >= ticks && !s.running);
    served.push(1000 * ticks / ((Date.now() - w0) / 1000));
    c.ws.close();
    await stop(child);
  }
  const p = median(plain), s = median(served);
  console.log(`headless ${p} robot-steps/s; served to one page ${s.toFixed(0)} robot-steps/s (${(100 * (1 - s / p)).toFixed(1)} % slower; medians of ${repeat}: ${plain.join(' ')} / ${served.map((x) => x.toFixed(0)).join(' ')})`);
}

if (only.includes('record')) {
  console.log('\n## recording overhead, N=1000');
  const plain = [], recorded = [];
  for (let r = 0; r < repeat; r++) {
    plain.push(headless(1000));
    recorded.push(headless(1000, ['--record', 'run.swrec']));
  }
  const p = median(plain), rec = median(recorded);
  const size = fs.statSync(path.join(work, 'out/run.swrec')).size;
  console.log(`headless ${p} robot-steps/s; with --record ${rec} (${(100 * (1 - rec / p)).toFixed(1)} % slower; medians of ${repeat}: ${plain.join(' ')} / ${recorded.join(' ')}); ${(size / ticks / 1000).toFixed(1)} kB/tick on disk`);
}

if (only.includes('page')) {
  console.log('\n## page frames/s in headless chromium (software WebGL)');
  const require = createRequire(path.join(root, 'third_party/webview/package.json'));
  const puppeteer = require('puppeteer-core');
  for (const n of fpsSizes) {
    const { child, host } = await serve(n);
    const chromium = ['chromium', 'chromium-browser'].map((c) => spawnSync('sh', ['-c', `command -v ${c}`]).stdout.toString().trim()).find((p) => p);
    const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
      args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'], defaultViewport: { width: 1280, height: 720 } });
    const page = await browser.newPage();
    await page.goto(`http://${host}/`);
    await page.waitForFunction(() => window.viewer.poses.length > 0, { timeout: 60000 });
    // Three one-second windows after the page settled; the median. First the whole arena from
    // above (the robots a few pixels wide: dots), then zoomed in on its centre (a few dozen
    // robots in view, drawn in full).
    const sample = async (what) => {
      const samples = [];
      for (let k = 0; k < 3; k++) {
        await sleep(1100);
        samples.push(await page.evaluate(() => ({ fps: window.viewer.fps, ...window.viewer.timing })));
      }
      const m = samples.sort((a, b) => a.fps - b.fps)[1];
      console.log(`N=${n}, ${what}: ${m.fps.toFixed(1)} frames/s (1280x720, the robots moving at real time; ` +
        `${samples.map((x) => x.fps.toFixed(1)).join(' ')}); per frame: render call ${m.render_ms.toFixed(1)} ms, ` +
        `${m.rebuilds_per_s.toFixed(1)} rebuilds/s of ${m.rebuild_ms.toFixed(1)} ms`);
    };
    await sleep(6000);
    await sample('whole arena');
    await page.mouse.move(640, 400);
    const steps = Math.round(6 + 3 * Math.log2(n / 1000));
    for (let k = 0; k < steps; k++) { await page.mouse.wheel({ deltaY: -400 }); await sleep(100); }
    await sleep(2000);
    const shown = await page.evaluate(() => window.viewer.drawnInFull);
    await sample(`zoomed in (${shown} robots drawn in full)`);
    await browser.close();
    await stop(child);
  }
}
