// ctl preview in a real browser: headless Chromium, driven over the DevTools protocol on
// --remote-debugging-pipe (no npm package, no browser download). It loads the page, takes
// a screenshot, scrubs to a frame with the page's own slider (key presses), checks the
// frame shown is the one asked for and is the file on disk, plays and pauses, sees a save
// with an error reach the page and go again, and asks for files outside the output
// folder (404). Exit 77 (ctest: skipped) when Chromium is not installed.
//   node preview_browser_test.mjs CTL SOURCE_ROOT WORK_DIR DOCS_SCREENSHOT.png
// The screenshot goes to WORK_DIR/preview.png, or to DOCS_SCREENSHOT.png with
// CTL_UPDATE_SCREENSHOT=1 (docs/seeing.md shows it).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const [ctl, root, work, screenshotPath] = process.argv.slice(2);
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(chromium)) {
  console.log(`skipped: ${chromium} is not installed (scripts/setup installs Debian's chromium)`);
  process.exit(77);
}
const LIMIT = 60000;  // generous: each wait ends as soon as its condition holds
let passed = 0, failed = 0;
const check = (ok, what) => {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok' : 'FAILED'}: ${what}`);
};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function until(f, what) {
  const end = Date.now() + LIMIT;
  for (;;) {
    const v = await f();
    if (v) return v;
    if (Date.now() > end) throw new Error(`gave up waiting for ${what}`);
    await sleep(50);
  }
}

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const script = path.join(work, 'procession.ctl');
const original = fs.readFileSync(path.join(root, 'examples/procession.ctl'), 'utf8');
fs.writeFileSync(script, original);
const pattern = path.join(work, 'out', 'frame.####.png');
const frameFile = (n) => path.join(work, 'out', `frame.${String(n).padStart(4, '0')}.png`);

const children = [];
process.on('exit', () => children.forEach((c) => c.exitCode === null && c.kill('SIGKILL')));

// ctl preview on any free port; it prints the address after its first build.
const preview = spawn(ctl, ['preview', script, '--port', '0', '--frames', '1-100x5', '-o', pattern],
                      { stdio: ['ignore', 'pipe', 'inherit'] });
children.push(preview);
let previewOut = '';
preview.stdout.on('data', (d) => { previewOut += d; process.stdout.write(d); });
const base = await until(() => (previewOut.match(/http:\/\/127\.0\.0\.1:\d+\//) || [])[0],
                         'ctl preview to print its address');

function get(rawPath) {  // the path sent as it is, not normalised
  return new Promise((resolve, reject) => {
    const u = new URL(base);
    http.get({ host: u.hostname, port: u.port, path: rawPath }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, body: Buffer.concat(chunks) }));
    }).on('error', reject);
  });
}

for (const bad of ['/../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/frame/..%2f..%2fetc%2fpasswd',
                   '/frame/../../../etc/passwd', '/frame/999', '/frame/2', '/frame/abc',
                   '/out/frame.0001.png', '/..%252f..%252fetc%252fpasswd']) {
  const r = await get(bad);
  check(r.status === 404 && !r.body.toString().includes('root:'), `GET ${bad} is 404 (${r.status})`);
}
check((await get('/frame/6')).status === 200, 'GET /frame/6 (a frame of 1-100x5) is 200');

// Chromium, talking DevTools protocol on fds 3 (to it) and 4 (from it), NUL-separated.
const profile = fs.mkdtempSync(path.join(work, 'chromium-profile-'));
const browser = spawn(chromium, [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--disable-dev-shm-usage', `--user-data-dir=${profile}`, '--remote-debugging-pipe',
  '--window-size=1280,860', 'about:blank',
], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
children.push(browser);
const toBrowser = browser.stdio[3], fromBrowser = browser.stdio[4];
let nextId = 1, pending = new Map(), buffered = '';
fromBrowser.on('data', (d) => {
  buffered += d.toString('utf8');
  let at;
  while ((at = buffered.indexOf('\0')) >= 0) {
    const msg = JSON.parse(buffered.slice(0, at));
    buffered = buffered.slice(at + 1);
    if (msg.id && pending.has(msg.id)) {
      const { resolve, reject } = pending.get(msg.id);
      pending.delete(msg.id);
      msg.error ? reject(new Error(JSON.stringify(msg.error))) : resolve(msg.result);
    }
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  toBrowser.write(JSON.stringify({ id, method, params, ...(sessionId && { sessionId }) }) + '\0');
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject }));
}

const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
const page = (method, params) => send(method, params, sessionId);
const evaluate = async (expression) =>
  (await page('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true })).result.value;
await page('Emulation.setDeviceMetricsOverride', { width: 1280, height: 860, deviceScaleFactor: 1, mobile: false });
await page('Page.navigate', { url: base });

const first = await until(() => evaluate('window.ctlPreview && window.ctlPreview.shownFrame'),
                          'the page to show its first frame');
check(first === 1, `the page opens on the first frame (${first})`);
const st = await evaluate('window.ctlPreview.state');
check(st.frames.length === 20 && st.frames[3] === 16, `the scrubber spans 1-100x5 (${st.frames.length} frames)`);
check(st.fps === 25, 'the state has the scene\'s fps');
check(await evaluate("document.getElementById('plan').naturalWidth > 0 || new Promise(r => document.getElementById('plan').onload = () => r(true))"),
      'the plan view is shown');
check((await evaluate("document.getElementById('diagnostics').textContent")).length > 0,
      'the diagnostics panel is filled');

// Scrub with the keyboard, as a person would: focus the slider, Home, then → seven times.
async function key(keyName, code, vk) {
  for (const type of ['keyDown', 'keyUp'])
    await page('Input.dispatchKeyEvent', { type, key: keyName, code, windowsVirtualKeyCode: vk, nativeVirtualKeyCode: vk });
}
await evaluate("document.getElementById('scrub').focus()");
await key('Home', 'Home', 36);
for (let i = 0; i < 7; i++) await key('ArrowRight', 'ArrowRight', 39);
const target = st.frames[7];  // frame 36
const shown = await until(async () => {
  const s = await evaluate('window.ctlPreview.shownFrame');
  return s === target ? s : null;
}, `frame ${target} to be shown`);
check(shown === target, `scrubbing seven steps shows frame ${target}`);
check(await evaluate("document.getElementById('label').textContent") === `frame ${target}`, 'the label names it');
check(await evaluate("document.getElementById('frame').dataset.frame") === String(target), 'the image element holds it');
check(await evaluate("document.getElementById('frame').naturalWidth") === 320, 'the frame picture is 320 wide');
const served = await get(`/frame/${target}`);
check(served.body.equals(fs.readFileSync(frameFile(target))), `the picture is ${path.basename(frameFile(target))} as written`);

const shot = await page('Page.captureScreenshot', { format: 'png' });
const screenshot = process.env.CTL_UPDATE_SCREENSHOT ? screenshotPath : path.join(work, 'preview.png');
fs.writeFileSync(screenshot, Buffer.from(shot.data, 'base64'));
check(fs.statSync(screenshot).size > 10000, `screenshot written: ${screenshot}`);

// Play, see the frame move on, pause.
await evaluate("document.getElementById('play').click()");
await until(async () => (await evaluate('window.ctlPreview.shownFrame')) !== target, 'playing to move on');
await evaluate("document.getElementById('play').click()");
const paused = await evaluate('window.ctlPreview.frame');
await sleep(300);
check(await evaluate('window.ctlPreview.frame') === paused, 'pause holds the frame');

// A save with an error reaches the page; the fix clears it.
const generation = st.generation;
fs.writeFileSync(script + '.new', original + '\ncast oops = no_such_model\n');
fs.renameSync(script + '.new', script);
await until(() => evaluate(`window.ctlPreview.state.generation > ${generation} && !window.ctlPreview.state.ok`),
            'the error to reach the page');
const diagText = await evaluate("document.getElementById('diagnostics').textContent");
check(/procession\.ctl:\d+:\d+: error/.test(diagText), 'the page shows the error with its place');
check(await evaluate("document.getElementById('status').className") === 'status error', 'the status says error');
fs.writeFileSync(script + '.new', original);
fs.renameSync(script + '.new', script);
await until(() => evaluate('window.ctlPreview.state.ok'), 'the fix to reach the page');
check(true, 'the fix clears it');

browser.kill('SIGTERM');
preview.kill('SIGINT');
const code = await new Promise((r) => preview.on('exit', (c) => r(c)));
check(code === 0, `ctl preview stops cleanly on Ctrl-C (exit ${code})`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
