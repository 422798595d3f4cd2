#!/usr/bin/env node
// The viewer's screenshot in docs/viewer.md (docs/images/viewer_live.png):
//   scripts/screenshot_viewer.mjs [OUT.png]
// Serves experiments/assembly_response_threshold.xml (build/bin/swarmanoid), opens the page in
// headless chromium (puppeteer-core from third_party/webview), turns trails and FSM colours on,
// lets the run go for a while at x5, selects a robot, pauses and takes the picture.
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const out = process.argv[2] || path.join(root, 'docs/images/viewer_live.png');
const require = createRequire(path.join(root, 'third_party/webview/package.json'));
const puppeteer = require('puppeteer-core');
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'swarmanoid_screenshot_'));
const child = spawn(path.join(root, 'build/bin/swarmanoid'), ['run', path.join(root, 'experiments/assembly_response_threshold.xml'),
  '--serve', '0', '--out', path.join(work, 'out'), '--quiet'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let text = '';
  child.stdout.on('data', (d) => { text += d; const m = text.match(/viewer at (http:\/\/[^ ]+\/)/); if (m) resolve(m[1]); });
});
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const chromium = ['chromium', 'chromium-browser'].map((c) => spawnSync('sh', ['-c', `command -v ${c}`]).stdout.toString().trim()).find((p) => p);
const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,720'],
  defaultViewport: { width: 1280, height: 720 } });
try {
  const page = await browser.newPage();
  await page.goto(url);
  await page.waitForFunction(() => window.viewer.poses.length > 0);
  await page.click('#trails');
  await page.click('#fsm-colors');
  await page.select('#speed', '5');
  await sleep(12000);
  const robot = await page.evaluate(() => window.viewer.scene.entities.find((e) => e.robot).id);
  await page.evaluate((id) => window.viewer.select(id), robot);
  await page.click('#pause');
  await page.waitForFunction((id) => window.viewer.inspected && window.viewer.inspected.id === id, {}, robot);
  await sleep(1000);
  await page.screenshot({ path: out });
  console.log(`wrote ${out} (${robot} selected)`);
} finally {
  await browser.close();
  child.kill('SIGINT');
  await new Promise((r) => child.on('exit', r));
  fs.rmSync(work, { recursive: true, force: true });
}
