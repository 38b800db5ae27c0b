// SPDX-License-Identifier: GPL-2.0-or-later
// The operator console in a real headless Chromium, driven over chromedriver's WebDriver HTTP
// protocol (plain fetch, no npm packages). Starts the simulated rover and the console
// (vsr-operator --launch: vsr-world --lockstep, vsr-drive, vsr-pantilt, vsr-camera, vsr-servo)
// and chromedriver itself, on 127.0.0.1 with free ports, in a random DDS domain and a namespace
// of its own; opens the console; sends a parameter set the rover accepts and one it refuses and
// checks both echoes; pans the head and back, and checks that a look-around beyond the head's
// limits shows as the pan-tilt's refusal; clicks on the scenario's feature in the image; checks
// that the designation's acceptance reaches the page; starts the drive; checks that the arrival
// reaches the page with the telemetry (score, range, trajectory); the emergency stop, a
// designation refused while it is in force (the refusal stays through later polls), the reset;
// ends everything by pid.
//
//   node console_test.mjs --operator BIN --scenario FILE [--delay S] [--screenshots DIR]
//                         [--timeout S] [--chromedriver BIN] [--chromium BIN]
//
// With --delay the link delays uplink and downlink by S simulated seconds each; the test then
// also checks that the designation reached the rover no earlier than the round trip.
// With --screenshots it saves PNGs of the console at each stage (docs/images/operator).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const operatorBin = args.operator;
const scenario = args.scenario;
const delay = parseFloat(args.delay || '0');
const shots = args.screenshots || '';
const timeout = parseFloat(args.timeout || '480');
const chromedriverBin = args.chromedriver || '/usr/bin/chromedriver';
const chromiumBin = args.chromium || '/usr/bin/chromium';
const t0 = Date.now();
const elapsed = () => ((Date.now() - t0) / 1000).toFixed(1);
const log = (...m) => console.log(`[${elapsed()} s]`, ...m);

let failures = 0;
function check(ok, what) {
  if (ok) { log('ok  ', what); } else { failures++; log('FAIL', what); }
  return ok;
}
function need(file, how) {
  if (!file || !fs.existsSync(file)) { console.error(`console_test: ${file || '(none)'} not found: ${how}`); process.exit(2); }
}
need(operatorBin, 'give --operator (the vsr-operator program)');
need(scenario, 'give --scenario (a scenario YAML)');
need(chromedriverBin, 'install Debian\'s chromium-driver (scripts/setup.sh does)');
need(chromiumBin, 'install Debian\'s chromium (scripts/setup.sh does)');

const freePort = () => new Promise((ok, fail) => {
  const s = net.createServer();
  s.on('error', fail);
  s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => ok(p)); });
});
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'vsr_operator_test_'));
const children = [];
function start(name, bin, argv) {
  const out = fs.openSync(path.join(work, name + '.log'), 'w');
  const p = spawn(bin, argv, { stdio: ['ignore', out, out] });
  p.exitCode_ = null;
  p.on('exit', (code, sig) => { p.exitCode_ = code !== null ? code : 128 + (os.constants.signals[sig] || 0); });
  children.push({ name, p });
  log(`started ${name} (pid ${p.pid}), log ${path.join(work, name + '.log')}`);
  return p;
}
async function endAll() {
  for (const { name, p } of children.reverse()) {
    if (p.exitCode_ === null) {
      process.kill(p.pid, 'SIGTERM');
      for (let i = 0; i < 600 && p.exitCode_ === null; i++) await sleep(50);
      if (p.exitCode_ === null) { process.kill(p.pid, 'SIGKILL'); await sleep(200); }
    }
    log(`${name} (pid ${p.pid}) ended with code ${p.exitCode_}`);
  }
}
function dumpLogs() {
  for (const f of fs.readdirSync(work)) {
    const file = path.join(work, f);
    if (!fs.statSync(file).isFile()) continue;
    const text = fs.readFileSync(file, 'utf8');
    console.log(`----- ${f} (last lines) -----\n` + text.split('\n').slice(-40).join('\n'));
  }
  const launchLogs = path.join(work, 'rover', 'logs');
  if (fs.existsSync(launchLogs)) {
    for (const f of fs.readdirSync(launchLogs)) {
      const text = fs.readFileSync(path.join(launchLogs, f), 'utf8');
      console.log(`----- rover/logs/${f} (last lines) -----\n` + text.split('\n').slice(-25).join('\n'));
    }
  }
}

// ---- WebDriver over HTTP ----------------------------------------------------------------------
const ELEMENT = 'element-6066-11e4-a52e-4f735466cecf';
let wd = '';
let session = '';
async function call(method, url, body) {
  const res = await fetch(wd + url, { method, headers: { 'Content-Type': 'application/json' },
                                      body: body === undefined ? undefined : JSON.stringify(body) });
  const j = await res.json();
  if (!res.ok) throw new Error(`WebDriver ${method} ${url}: ${JSON.stringify(j.value).slice(0, 400)}`);
  return j.value;
}
const s = (url) => `/session/${session}${url}`;
const find = async (css) => (await call('POST', s('/element'), { using: 'css selector', value: css }))[ELEMENT];
const text = async (css) => call('GET', s(`/element/${await find(css)}/text`));
const click = async (css) => call('POST', s(`/element/${await find(css)}/click`), {});
const exec = async (script, a = []) => call('POST', s('/execute/sync'), { script, args: a });
async function waitFor(what, pred, seconds) {
  const end = Date.now() + seconds * 1000;
  let last;
  while (Date.now() < end) {
    try { last = await pred(); if (last) return last; } catch (e) { last = e.message; }
    for (const { name, p } of children) {
      if (p.exitCode_ !== null) throw new Error(`${name} ended (code ${p.exitCode_}) while waiting for ${what}`);
    }
    await sleep(200);
  }
  throw new Error(`timed out after ${seconds} s waiting for ${what}`);
}
// Clicks the camera image at (dx, dy) from its centre (CSS pixels).
async function clickImage(dx, dy) {
  const img = await find('#camera');
  await call('POST', s('/actions'), { actions: [{ type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' },
    actions: [{ type: 'pointerMove', duration: 0, origin: { [ELEMENT]: img }, x: dx, y: dy },
              { type: 'pointerDown', button: 0 }, { type: 'pointerUp', button: 0 }] }] });
  await call('DELETE', s('/actions'));
}
// The notice the box shows: its id, class and text.
const notice = async (id) => exec(`const e = document.getElementById("${id}");
  return { id: e.dataset.notice || '', cls: e.className, text: e.textContent };`);

async function screenshot(name) {
  if (!shots) return;
  fs.mkdirSync(shots, { recursive: true });
  const png = await call('GET', s('/screenshot'));
  fs.writeFileSync(path.join(shots, name + '.png'), Buffer.from(png, 'base64'));
  log(`screenshot ${path.join(shots, name + '.png')}`);
}

async function main() {
  const domain = 1 + Math.floor(Math.random() * 230);
  const ns = 'op' + process.pid;
  const port = await freePort();
  const wdPort = await freePort();
  const opArgs = ['--launch', scenario, '--launch-out', path.join(work, 'rover'), '--port', String(port),
                  '--domain', String(domain), '--namespace', ns];
  if (delay > 0) opArgs.push('--delay', String(delay));
  start('vsr-operator', operatorBin, opArgs);
  const url = `http://127.0.0.1:${port}/`;
  start('chromedriver', chromedriverBin, [`--port=${wdPort}`, '--allowed-ips=127.0.0.1']);
  wd = `http://127.0.0.1:${wdPort}`;
  await waitFor('chromedriver', async () => (await fetch(wd + '/status')).ok, 30);
  const caps = { capabilities: { alwaysMatch: { browserName: 'chrome', 'goog:chromeOptions': {
    binary: chromiumBin,
    args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
           '--window-size=1500,1700', `--user-data-dir=${path.join(work, 'chromium-profile')}`,
           '--no-first-run', '--no-default-browser-check'] } } } };
  session = (await call('POST', '/session', caps)).sessionId;
  log(`WebDriver session ${session}`);

  // The console and the rover's first image.
  await waitFor('the console page', async () => {
    try { await call('POST', s('/url'), { url }); } catch (e) { return false; }
    return (await exec('return document.body.dataset.ready === "1";'));
  }, 180);
  await waitFor('the first camera image on the page', async () => (await exec('return window.consoleView.imageSeq;')) > 0, 240);
  await waitFor('the servo status on the page', async () => (await text('#state')) === 'idle', 120);
  check(true, 'the page shows the live left image and the servo is idle');
  await screenshot('console-idle');

  // Parameters: one the rover accepts (echoed back), one it refuses (its reason shown).
  await exec('const f = document.getElementById("params").elements; f.stop_distance.value = "2.2";');
  await click('#params button[type=submit]');
  const accepted = await waitFor('the accepted parameter echo', async () => {
    const t = await text('#param-answer');
    return /accepted, in force/.test(t) ? t : false;
  }, 60 + 2 * delay);
  check(/revision \d+ accepted/.test(accepted), `parameters accepted and echoed: "${accepted}"`);
  const echoed = await exec('return window.consoleView.state.parameters.servo.fields.stop_distance;');
  check(Math.abs(echoed - 2.2) < 1e-9, `the rover echoes stop_distance ${echoed}`);
  await exec('const f = document.getElementById("params").elements; f.min_score.value = "7";');
  await click('#params button[type=submit]');
  const refused = await waitFor('the refused parameter answer', async () => {
    const cls = await exec('return document.getElementById("param-answer").className;');
    const t = await text('#param-answer');
    return /refused/.test(cls) && /^rover: /.test(t) ? t : false;
  }, 60 + 2 * delay);
  check(/minScore = 7 is outside/.test(refused), `the rover refuses min_score 7, naming it: "${refused.slice(0, 200)}"`);
  const kept = await exec('return window.consoleView.state.parameters.servo.fields.min_score;');
  check(Math.abs(kept - 0.65) < 1e-9, `the rover keeps min_score ${kept} in force`);

  // Look around: the head pans left 10 degrees and back (pan is positive to the left).
  const pan0 = (await exec('return window.consoleView.state.head.pan_deg;'));
  await click('#pan-left');
  await waitFor('the head 10 deg to the left', async () => {
    const h = await exec('return window.consoleView.state.head;');
    return h && Math.abs(h.pan_deg - (pan0 + 10)) < 0.5;
  }, 60 + 2 * delay);
  check(true, `look around: the head panned from ${pan0.toFixed(1)} to ${(pan0 + 10).toFixed(1)} deg and the page shows it`);
  await click('#pan-right');
  await waitFor('the head back', async () => {
    const h = await exec('return window.consoleView.state.head;');
    return h && Math.abs(h.pan_deg - pan0) < 0.5;
  }, 60 + 2 * delay);
  // Beyond the head's limits: the pan-tilt refuses it, and the page says so (it once said only
  // that the command reached the rover).
  await exec('document.getElementById("pan").value = "400";');
  await click('#look');
  const lookRefused = await waitFor('the pan-tilt\'s refusal on the page', async () => {
    const n = await notice('designation');
    return /refused/.test(n.cls) && /pan-tilt/.test(n.text) ? n.text : false;
  }, 60 + 2 * delay);
  check(/head to pan 400 deg, tilt \S+ deg: refused by the pan-tilt: pan angle = \S+ rad is outside/.test(lookRefused),
        `a look-around beyond the head's limits shows as the pan-tilt's refusal: "${lookRefused}"`);
  await sleep(500);

  // Click on the feature where the simulator's truth shows it in the image shown.
  const truth = await exec('return window.consoleView.state.truth;');
  check(truth && truth.target_in_image, 'the scenario\'s target is in the image');
  const img = await find('#camera');
  const rect = await call('GET', s(`/element/${img}/rect`));
  const w = await exec('return window.consoleView.imageW;');
  const h = await exec('return window.consoleView.imageH;');
  const dx = Math.round(truth.target_u * rect.width / w - rect.width / 2);
  const dy = Math.round(truth.target_v * rect.height / h - rect.height / 2);
  const before = (await notice('designation')).id;
  await clickImage(dx, dy);
  log(`clicked at (${truth.target_u.toFixed(1)}, ${truth.target_v.toFixed(1)}) in the ${w}x${h} image`);
  const clickedAt = await exec('return window.consoleView.state.time;');
  const outcome = await waitFor('the designation\'s outcome on the page', async () => {
    const n = await notice('designation');
    return n.id !== before && /accepted|refused/.test(n.cls) ? { cls: n.cls, t: n.text } : false;
  }, 120 + 2 * delay);
  check(/accepted/.test(outcome.cls) && /designation \d+ accepted: fixate/.test(outcome.t),
        `the designation reached the page: "${outcome.t}"`);
  if (delay > 0) {
    const seenAt = await exec('return window.consoleView.state.time;');
    check(seenAt - clickedAt >= 2 * delay - 1e-6,
          `the answer came back ${(seenAt - clickedAt).toFixed(1)} s (rover time) after the click, round trip ${2 * delay} s`);
  }
  await waitFor('tracking on the page', async () => /^yes/.test(await text('#tracking')), 60 + 2 * delay);
  await screenshot('console-designated');

  // Drive.
  await click('#drive');
  await waitFor('the approach on the page', async () => (await text('#state')) === 'approaching', 120 + 2 * delay);
  check(true, 'the page shows the approach');
  await waitFor('half way', async () => {
    const st = await exec('return window.consoleView.state.status;');
    return st && st.range > 0 && st.range < 3.2;
  }, timeout);
  await screenshot('console-approaching');
  await waitFor('the arrival on the page', async () => (await text('#state')) === 'arrived', timeout);
  check(true, 'the arrival reached the page');
  const v = await exec(`const v = window.consoleView; return { hist: v.hist.t.length,
      scores: v.hist.score.filter((x) => x !== null).length, ranges: v.hist.range.filter((x) => x !== null).length,
      traj: v.traj.x.length, x0: v.traj.x[0], x1: v.traj.x[v.traj.x.length - 1],
      log: document.getElementById('log').textContent };`);
  check(v.scores > 10, `tracker score history on the page (${v.scores} points)`);
  check(v.ranges > 5, `range history on the page (${v.ranges} points)`);
  check(v.traj > 5 && v.x1 - v.x0 > 2.5, `trajectory on the page: ${v.traj} points, x ${v.x0.toFixed(2)} -> ${v.x1.toFixed(2)} m`);
  check(/approaching -> arrived/.test(v.log), 'the log shows the transition approaching -> arrived');
  const tmpl = await exec('const t = document.getElementById("template"); return t.complete && t.naturalWidth > 0;');
  check(tmpl, 'the tracked template is shown');
  await screenshot('console-arrived');

  // Emergency stop: the drive's limits go to 0 (its parameters echo it), reset restores them.
  await click('#estop');
  await waitFor('the drive\'s answer to the emergency stop', async () =>
    /drive parameters revision 1: accepted/.test(await text('#log')), 60 + 2 * delay);
  const limit = await exec('return window.consoleView.state.parameters.drive.yaml;');
  check(/max_speed: 0(\.0+)?\n/.test(limit), 'emergency stop: vsr-drive reports max_speed 0');
  check(await exec('return !document.getElementById("estop-reset").hidden;'), 'the reset button shows');
  // A designation while it is in force: refused by the console, and the refusal stays through
  // later polls (it once gave way to the previous designation's "accepted" within 0.1 s).
  const beforeRefusal = (await notice('designation')).id;
  await clickImage(0, 0);
  const refusal = await waitFor('the console\'s refusal on the page', async () => {
    const n = await notice('designation');
    return n.id !== beforeRefusal && /refused/.test(n.cls) ? n : false;
  }, 30);
  check(/emergency stop in force/.test(refusal.text), `a designation during the emergency stop is refused: "${refusal.text}"`);
  const polls0 = await exec('return window.consoleView.polls;');
  await waitFor('eight more polls', async () => (await exec('return window.consoleView.polls;')) >= polls0 + 8, 60);
  const still = await notice('designation');
  check(still.id === refusal.id && still.text === refusal.text && /refused/.test(still.cls),
        `the refusal is still shown eight polls later: "${still.text}"`);
  await click('#estop-reset');
  await waitFor('the drive\'s answer to the reset', async () =>
    /drive parameters revision 2: accepted/.test(await text('#log')), 60 + 2 * delay);
  const restored = await exec('return window.consoleView.state.parameters.drive.yaml;');
  check(/max_speed: 0\.09/.test(restored), 'reset: vsr-drive\'s max_speed is back to 0.09');
}

let code = 0;
try {
  await main();
} catch (e) {
  failures++;
  console.error('console_test:', e.message);
  try {
    const page = await exec(`const t = (id) => { const e = document.getElementById(id); return e ? e.className + ' | ' + e.textContent : null; };
      return { state: t('state'), designation: t('designation'), params: t('param-answer'),
               log: (document.getElementById('log').textContent || '').slice(-2000) };`);
    console.error('the page:', JSON.stringify(page, null, 1));
  } catch (e2) { console.error('could not read the page:', e2.message); }
}
try { if (session) await call('DELETE', s('')); } catch (e) { /* browser already gone */ }
await endAll();
const op = children.find((c) => c.name === 'vsr-operator');
if (op) check(op.p.exitCode_ === 0, `vsr-operator and the rover it launched ended cleanly (code ${op.p.exitCode_})`);
if (failures) { dumpLogs(); code = 1; }
log(failures ? `${failures} check(s) failed` : 'all checks passed', `in ${elapsed()} s`);
if (!failures) fs.rmSync(work, { recursive: true, force: true });
process.exit(code);
