// SPDX-License-Identifier: GPL-2.0-or-later
// vsrover operator console: plain JavaScript, no framework. Polls /api/state, shows the image
// that came down the link, sends commands as POSTs (they travel on the uplink).
//
// Notices (docs/operator.md): every command's answer and /api/state carry notices with an id
// (larger for a newer command) and a sequence number (larger for every change). Each box shows
// the newest notice it has seen and replaces it only with a higher id, or the same id at a
// higher sequence number; a poll that was answered before a command's POST returned therefore
// never brings back an older state. A message of the page's own (an HTTP error, "nothing
// changed") stays until a newer notice than any seen arrives.
'use strict';

const $ = (id) => document.getElementById(id);
const view = {
  state: null,      // latest /api/state
  imageSeq: 0,      // image shown
  imageStamp: NaN,  // its capture time (the designation's stamp)
  imageW: 0, imageH: 0,
  hist: { t: [], score: [], range: [], state: [] },
  traj: { t: [], x: [], y: [] },
  lastT: -1e300,
  panoCount: 0,
  logCount: -1,
  paramsFilled: -1,
  busyImage: false,
  polls: 0,         // answered polls (tests wait on it)
  noticeId: 0,      // the highest notice id seen
  shown: {},        // box element id -> { id, seq } of the notice it shows
};
window.consoleView = view;  // for tests and the screenshot script

async function post(path, payload) {
  const res = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                  body: JSON.stringify(payload || {}) });
  let r;
  try { r = await res.json(); } catch (e) { r = null; }
  if (!r || typeof r.message !== 'string') {
    r = { queued: false, message: (r && r.error) || 'HTTP ' + res.status };
  }
  return r;
}

function fmt(v, d) { return (v === null || v === undefined || !isFinite(v)) ? '—' : Number(v).toFixed(d); }

// ---- camera ---------------------------------------------------------------------------------
async function refreshImage(seq) {
  if (view.busyImage || seq === view.imageSeq) return;
  view.busyImage = true;
  try {
    const res = await fetch('/api/image.jpg?seq=' + seq, { cache: 'no-store' });
    if (res.ok) {
      const stamp = parseFloat(res.headers.get('X-Image-Stamp'));
      const s = parseInt(res.headers.get('X-Image-Seq'), 10);
      const blob = await res.blob();
      const url = URL.createObjectURL(blob);
      const img = $('camera');
      await new Promise((ok) => { img.onload = ok; img.onerror = ok; img.src = url; });
      if (img.dataset.url) URL.revokeObjectURL(img.dataset.url);
      img.dataset.url = url;
      view.imageSeq = s; view.imageStamp = stamp;
      view.imageW = img.naturalWidth; view.imageH = img.naturalHeight;
      img.dataset.seq = String(s);
      $('image-info').textContent = 'frame t = ' + fmt(stamp, 2) + ' s, ' + view.imageW + 'x' + view.imageH;
      drawOverlay();
    }
  } finally { view.busyImage = false; }
}

function drawOverlay() {
  const img = $('camera'), c = $('overlay');
  c.width = img.clientWidth; c.height = img.clientHeight;
  const g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  if (!view.imageW) return;
  const k = c.width / view.imageW;
  const s = view.state && view.state.status;
  if (s && s.tracking) {
    // The template's size in the full image (it is given in the tracker's subsampled pixels).
    const f = (view.state.parameters.servo && view.state.parameters.servo.fields) || {};
    let w = 32, h = 32;
    if (f.template_size) {
      const sub = Array.isArray(f.subsample) ? f.subsample : [view.imageW, view.imageH];
      w = f.template_size[0] * view.imageW / sub[0]; h = f.template_size[1] * view.imageH / sub[1];
    }
    g.strokeStyle = '#3cf06e'; g.lineWidth = 2;
    g.strokeRect((s.u - w / 2) * k, (s.v - h / 2) * k, w * k, h * k);
    g.beginPath(); g.arc(s.u * k, s.v * k, 3, 0, 7); g.stroke();
  }
  const d = view.state && view.state.designation;
  if (d && d.u !== undefined && d.outcome === 'pending') {
    g.strokeStyle = '#ffd24a'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(d.u * k - 10, d.v * k); g.lineTo(d.u * k + 10, d.v * k);
    g.moveTo(d.u * k, d.v * k - 10); g.lineTo(d.u * k, d.v * k + 10); g.stroke();
  }
}

$('camera').addEventListener('click', async (e) => {
  if (!view.imageW) return;
  const img = $('camera');
  const r = img.getBoundingClientRect();
  const u = (e.clientX - r.left) * view.imageW / r.width;
  const v = (e.clientY - r.top) * view.imageH / r.height;
  const mode = document.querySelector('input[name=mode]:checked').value;
  const sd = parseFloat($('stop-distance').value) || 0;
  let res;
  if (mode === 'sequence') {
    const pans = $('pano-pans').value.split(',').map(Number).filter((x) => isFinite(x));
    res = await post('/api/sequence', { u, v, stamp: view.imageStamp, stopping_distance: sd,
                                        pan_deg: pans, tilt_deg: parseFloat($('pano-tilt').value) });
  } else {
    res = await post('/api/designate', { u, v, stamp: view.imageStamp, approach: mode === 'approach',
                                         stopping_distance: sd });
  }
  showReceipt($('designation'), res);
});

// Shows notice n in box el unless what el shows is newer (see the file comment).
function showNotice(el, n) {
  if (!n) return;
  view.noticeId = Math.max(view.noticeId, n.id);
  const cur = view.shown[el.id];
  if (cur && (n.id < cur.id || (n.id === cur.id && n.seq <= cur.seq))) return;
  view.shown[el.id] = { id: n.id, seq: n.seq };
  el.textContent = n.message;
  el.className = 'outcome ' + n.outcome;
  el.dataset.notice = String(n.id);
}

// A message of the page's own: it stays until a notice newer than any seen so far.
function showLocal(el, message) {
  view.shown[el.id] = { id: view.noticeId, seq: Infinity };
  el.textContent = message;
  el.className = 'outcome refused';
  el.dataset.notice = '';
}

// A command's answer: its notice, or the HTTP error it got instead.
function showReceipt(el, r) {
  if (r.notice) showNotice(el, r.notice); else showLocal(el, r.message);
}

// ---- commands -------------------------------------------------------------------------------
$('drive').addEventListener('click', async () => showReceipt($('designation'), await post('/api/approach')));
$('stop').addEventListener('click', async () => showReceipt($('designation'), await post('/api/stop')));
$('estop').addEventListener('click', async () => showReceipt($('designation'), await post('/api/estop')));
$('estop-reset').addEventListener('click', async () => showReceipt($('designation'), await post('/api/estop/reset')));
for (const b of document.querySelectorAll('[data-look]')) {
  b.addEventListener('click', async () => {
    const [dp, dt] = b.dataset.look.split(',').map(Number);
    const h = view.state && view.state.head;
    const pan = (h ? h.pan_deg : 0) + dp, tilt = (h ? h.tilt_deg : 0) + dt;
    $('pan').value = pan.toFixed(1); $('tilt').value = tilt.toFixed(1);
    showReceipt($('designation'), await post('/api/look', { pan_deg: pan, tilt_deg: tilt }));
  });
}
$('look').addEventListener('click', async () => {
  showReceipt($('designation'), await post('/api/look', { pan_deg: parseFloat($('pan').value),
                                                          tilt_deg: parseFloat($('tilt').value) }));
});

// Parameters: only the fields changed from the rover's echo are sent, as YAML onto vsr-servo's
// options; the rover validates them and echoes what is in force.
$('params').addEventListener('submit', async (e) => {
  e.preventDefault();
  const f = e.target.elements;
  const echo = (view.state && view.state.parameters.servo && view.state.parameters.servo.fields) || {};
  const pair = (s) => s.split(',').map((x) => x.trim()).filter((x) => x.length);
  const lines = [];
  const changed = (name, text) => String(echo[name]) !== text;
  if (f.stop_distance.value !== '' && changed('stop_distance', f.stop_distance.value)) lines.push('drive: {stop_distance: ' + f.stop_distance.value + '}');
  if (f.max_speed.value !== '' && changed('max_speed', f.max_speed.value)) lines.push('limits: {max_speed: ' + f.max_speed.value + '}');
  const track = [];
  if (f.dog.value !== '' && changed('dog', pair(f.dog.value).join(','))) track.push('front_end: {dog: [' + pair(f.dog.value).join(', ') + ']}');
  if (f.template_size.value !== '' && changed('template_size', pair(f.template_size.value).join(','))) track.push('template_size: [' + pair(f.template_size.value).join(', ') + ']');
  if (f.min_score.value !== '' && changed('min_score', f.min_score.value)) track.push('accept: {min_score: ' + f.min_score.value + '}');
  if (changed('refresh_policy', f.refresh_policy.value)) track.push('refresh: {policy: ' + f.refresh_policy.value + '}');
  if (track.length) lines.push('track: {' + track.join(', ') + '}');
  if (!lines.length) { showLocal($('param-answer'), 'nothing changed'); return; }
  const r = await post('/api/parameters', { yaml: lines.join('\n') + '\n' });
  showReceipt($('param-answer'), r);
  view.paramsFilled = -1;  // refill from the echo
});

function fillParams(p) {
  if (!p || !p.fields || view.paramsFilled === p.revision) return;
  const f = $('params').elements, x = p.fields;
  if (x.stop_distance !== undefined) f.stop_distance.value = x.stop_distance;
  if (x.max_speed !== undefined) f.max_speed.value = x.max_speed;
  if (x.dog) f.dog.value = x.dog.join(',');
  if (x.template_size) f.template_size.value = x.template_size.join(',');
  if (x.min_score !== undefined) f.min_score.value = x.min_score;
  if (x.refresh_policy) f.refresh_policy.value = x.refresh_policy;
  view.paramsFilled = p.revision;
}

// ---- charts ---------------------------------------------------------------------------------
function chart(canvas, t, y, color, yMin, yMax) {
  const g = canvas.getContext('2d'), W = canvas.width, H = canvas.height, L = 34, B = 16;
  g.clearRect(0, 0, W, H);
  g.fillStyle = '#8b96a3'; g.font = '10px sans-serif';
  const pts = [];
  for (let i = 0; i < t.length; i++) if (y[i] !== null && isFinite(y[i])) pts.push([t[i], y[i]]);
  if (!t.length) return;
  const t0 = t[0], t1 = Math.max(t[t.length - 1], t0 + 1);
  let lo = yMin, hi = yMax;
  if (lo === undefined) { lo = Math.min(...pts.map((p) => p[1]), 0); hi = Math.max(...pts.map((p) => p[1]), 1); }
  const X = (v) => L + (v - t0) / (t1 - t0) * (W - L - 4), Y = (v) => H - B - (v - lo) / (hi - lo || 1) * (H - B - 6);
  g.strokeStyle = '#3a414b'; g.beginPath(); g.moveTo(L, 4); g.lineTo(L, H - B); g.lineTo(W, H - B); g.stroke();
  g.fillText(hi.toFixed(hi < 2 ? 2 : 0), 2, 12); g.fillText(lo.toFixed(lo < 2 && lo > -2 ? 2 : 0), 2, H - B);
  g.fillText(t0.toFixed(0) + ' s', L, H - 3); g.fillText(t1.toFixed(0) + ' s', W - 40, H - 3);
  g.strokeStyle = color; g.lineWidth = 1.5; g.beginPath();
  let first = true;
  for (let i = 0; i < t.length; i++) {
    if (y[i] === null || !isFinite(y[i])) { first = true; continue; }
    if (first) g.moveTo(X(t[i]), Y(y[i])); else g.lineTo(X(t[i]), Y(y[i]));
    first = false;
  }
  g.stroke();
}

function drawTrajectory() {
  const c = $('trajectory'), g = c.getContext('2d'), W = c.width, H = c.height;
  g.clearRect(0, 0, W, H);
  const xs = view.traj.x, ys = view.traj.y;
  if (!xs.length) { g.fillStyle = '#8b96a3'; g.fillText('no trajectory (no simulator truth)', 10, 20); return; }
  let x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const span = Math.max(x1 - x0, y1 - y0, 2) * 1.2, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const k = Math.min(W, H) / span;
  const X = (x) => W / 2 + (x - cx) * k, Y = (y) => H / 2 - (y - cy) * k;  // x right, y up
  g.strokeStyle = '#3a414b'; g.strokeRect(0.5, 0.5, W - 1, H - 1);
  g.strokeStyle = '#6cb6ff'; g.lineWidth = 2; g.beginPath();
  for (let i = 0; i < xs.length; i++) { if (i) g.lineTo(X(xs[i]), Y(ys[i])); else g.moveTo(X(xs[i]), Y(ys[i])); }
  g.stroke();
  const t = view.state && view.state.truth;
  if (t) {
    g.fillStyle = '#3cf06e'; g.beginPath(); g.arc(X(t.x), Y(t.y), 4, 0, 7); g.fill();
    g.strokeStyle = '#3cf06e'; g.beginPath(); g.moveTo(X(t.x), Y(t.y));
    g.lineTo(X(t.x + Math.cos(t.yaw) * 12 / k), Y(t.y + Math.sin(t.yaw) * 12 / k)); g.stroke();
  }
  g.fillStyle = '#8b96a3'; g.fillText((span / 1.2).toFixed(1) + ' m span', 6, H - 6);
}

// ---- polling --------------------------------------------------------------------------------
function append(dst, src, keys) {
  const t = src.t || [];
  for (let i = 0; i < t.length; i++) {
    if (dst.t.length && t[i] <= dst.t[dst.t.length - 1]) continue;
    dst.t.push(t[i]);
    for (const k of keys) dst[k].push(src[k][i]);
  }
}

function render(s) {
  const st = s.status;
  const state = st ? st.state : '—';
  $('state').textContent = state; $('state').className = 'badge ' + state;
  $('time').textContent = fmt(s.time, 1);
  $('link').textContent = 'link: up ' + s.link.uplink_delay + ' s, down ' + s.link.downlink_delay + ' s' +
    (s.sim_clock ? ' (simulated time)' : ' (wall clock)');
  $('estop-reset').hidden = !s.emergency_stop;
  if (st) {
    $('tracking').textContent = st.tracking ? 'yes (' + fmt(st.u, 1) + ', ' + fmt(st.v, 1) + ')' : 'no';
    $('score').textContent = st.tracking ? fmt(st.score, 3) : '—';
    $('range').textContent = st.range > 0 ? fmt(st.range, 2) + ' m ± ' + fmt(st.range_sigma, 2) : '—';
    $('command').textContent = 'v ' + fmt(st.v_command, 3) + ' m/s, w ' + fmt(st.w_command, 3) + ' rad/s';
    $('message').textContent = st.message;
  }
  if (s.head) $('head-info').textContent = 'pan ' + fmt(s.head.pan_deg, 1) + '°, tilt ' + fmt(s.head.tilt_deg, 1) + '°';
  if (s.notices) {
    showNotice($('designation'), s.notices.command);
    showNotice($('param-answer'), s.notices.parameters);
  }
  append(view.hist, s.history, ['score', 'range', 'state']);
  append(view.traj, s.trajectory, ['x', 'y']);
  chart($('score-chart'), view.hist.t, view.hist.score, '#3cf06e', 0, 1);
  chart($('range-chart'), view.hist.t, view.hist.range, '#ffb347');
  drawTrajectory();
  drawOverlay();
  if (st && st.tracking) $('template').src = '/api/template.jpg?t=' + st.time;
  const p = s.parameters.servo;
  if (p) {
    $('param-info').textContent = 'revision ' + p.revision + (p.accepted ? ' accepted' : ' refused');
    fillParams(p);
  }
  const ul = $('uplink'); ul.innerHTML = '';
  for (const u of s.link.uplink) {
    const li = document.createElement('li');
    li.textContent = u.label + ' — arrives in ' + fmt(u.due - s.time, 1) + ' s';
    ul.appendChild(li);
  }
  $('uplink-info').textContent = s.link.uplink.length + ' on the way up, ' + s.link.downlink_items + ' on the way down';
  if (s.log.length !== view.logCount || (s.log.length && s.log[s.log.length - 1].t !== view.lastLogT)) {
    const ol = $('log'); ol.innerHTML = '';
    for (const e of s.log) {
      const li = document.createElement('li'); li.className = e.source;
      li.textContent = 't=' + fmt(e.t, 1) + ' ' + e.source + ': ' + e.text; ol.appendChild(li);
    }
    ol.scrollTop = ol.scrollHeight;
    view.logCount = s.log.length; view.lastLogT = s.log.length ? s.log[s.log.length - 1].t : null;
  }
  if (s.panorama.length !== view.panoCount) {
    const box = $('panorama'); box.innerHTML = '';
    for (const im of s.panorama) {
      const img = document.createElement('img'); img.src = '/api/panorama/' + im.index + '.jpg';
      img.title = im.label; box.appendChild(img);
    }
    view.panoCount = s.panorama.length;
    $('pano-info').textContent = s.panorama.length + ' images came down';
  }
  $('report').textContent = s.reports.length ? 'report: ' + s.reports[s.reports.length - 1] : '';
}

async function poll() {
  try {
    const since = Math.min(view.hist.t.length ? view.hist.t[view.hist.t.length - 1] : -1e300,
                           view.traj.t.length ? view.traj.t[view.traj.t.length - 1] : -1e300);
    // Encoded: the server reads '+' in a query as a space ("1e+21").
    const q = since > -1e299 ? '?since=' + encodeURIComponent(String(since)) : '';
    const res = await fetch('/api/state' + q, { cache: 'no-store' });
    const s = await res.json();
    if (!res.ok) throw new Error(s.error || 'HTTP ' + res.status);
    view.state = s;
    view.polls++;
    render(s);
    if (s.image.seq > 0) refreshImage(s.image.seq);
    document.body.dataset.ready = '1';
  } catch (e) {
    $('message').textContent = 'console not reachable: ' + e;
  }
  setTimeout(poll, 250);
}
poll();
