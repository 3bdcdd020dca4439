// Helmsman live view: draws what helmsman_view sends over /ws on a canvas
// and sends the instructor's controls back. Plain JavaScript, no libraries.
// World frame: x east, y north, metres; headings in radians from east,
// counter-clockwise; people read and type courses in nautical degrees.
'use strict';

const $ = (id) => document.getElementById(id);
const canvas = $('chart');
const ctx = canvas.getContext('2d');

const view = { cx: 0, cy: 0, scale: 0.15, fitted: false };  // centre [m], scale [px/m]
let scenario = null;
let state = null;
let selected = '';
let goalMode = false;
let ws = null;
const helm = { course_deg: 0, speed_mps: 0 };

// ------------------------------------------------------------ conversions

const deg = (rad) => rad * 180 / Math.PI;
// Courses come from the server as course_deg (nautical, converted there by
// the one shared function); the page never converts headings itself.
function toScreen(x, y) {
  return [canvas.clientWidth / 2 + (x - view.cx) * view.scale, canvas.clientHeight / 2 - (y - view.cy) * view.scale];
}
function toWorld(px, py) {
  return [view.cx + (px - canvas.clientWidth / 2) / view.scale, view.cy - (py - canvas.clientHeight / 2) / view.scale];
}
const fmt = (v, d = 0) => (v === null || v === undefined || !isFinite(v) ? '–' : Number(v).toFixed(d));

// ------------------------------------------------------------ bus link

function connect() {
  document.body.dataset.ws = 'connecting';
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onopen = () => { document.body.dataset.ws = 'open'; setStatus('connected'); };
  ws.onclose = () => {
    document.body.dataset.ws = 'closed';
    setStatus('disconnected: retrying');
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    let msg;
    try { msg = JSON.parse(ev.data); } catch (e) { return; }
    if (msg.type === 'scenario') onScenario(msg);
    else if (msg.type === 'state') onState(msg);
    else if (msg.type === 'ack') onAck(msg);
  };
}

function send(cmd) {
  if (!ws || ws.readyState !== WebSocket.OPEN) { setStatus('not connected'); return; }
  ws.send(JSON.stringify(cmd));
}

function setStatus(text) { $('status').textContent = text; }

function onAck(msg) {
  document.body.dataset.lastAck = (msg.ok ? 'ok: ' : 'refused: ') + msg.text;
  setStatus((msg.ok ? 'sent: ' : 'refused: ') + msg.text);
}

function onScenario(msg) {
  if (!msg.known) return;
  scenario = msg;
  $('run-name').textContent = msg.name;
  if (!view.fitted) fit();
  draw();
}

function onState(msg) {
  if (!msg.has_world) { state = msg; return; }
  state = msg;
  const b = document.body.dataset;
  b.tick = msg.tick;
  b.paused = msg.paused;
  b.replay = msg.replay;
  b.worldStates = msg.world_states_received;
  if (!selected && msg.ships.length) select(msg.ships[0].name, false);
  updatePanels();
  draw();
}

// ------------------------------------------------------------ drawing

function fit() {
  if (!scenario) return;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  view.cx = 0; view.cy = 0;
  view.scale = 0.95 * Math.min(w / scenario.area_length_m, h / scenario.area_width_m);
  view.fitted = true;
}

function path(points, close) {
  ctx.beginPath();
  points.forEach((p, i) => {
    const [sx, sy] = toScreen(p[0], p[1]);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  if (close) ctx.closePath();
}

function navmeshToDraw() {
  if (!scenario) return [];
  const ship = state && state.ships.find((s) => s.name === selected);
  const cls = scenario.classes.find((c) => ship && c.name === ship.class && c.navmesh.length);
  if (cls) return cls.navmesh;
  if (scenario.navmesh.length) return scenario.navmesh;
  const any = scenario.classes.find((c) => c.navmesh.length);
  return any ? any.navmesh : [];
}

function drawTsa(t) {
  const a = t.angle_rad, d = [Math.cos(a), Math.sin(a)], n = [-Math.sin(a), Math.cos(a)];  // n: left
  const corner = (u, v) => [t.center[0] + d[0] * u + n[0] * v, t.center[1] + d[1] * u + n[1] * v];
  const L = t.length_m / 2, W = t.width_m / 2, S = t.separation_width_m / 2;
  ctx.fillStyle = 'rgba(190, 80, 190, 0.10)';
  ctx.strokeStyle = 'rgba(150, 40, 150, 0.8)';
  ctx.setLineDash([6, 4]);
  path([corner(-L, -W), corner(L, -W), corner(L, W), corner(-L, W)], true);
  ctx.fill(); ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = 'rgba(150, 40, 150, 0.25)';
  path([corner(-L, -S), corner(L, -S), corner(L, S), corner(-L, S)], true);
  ctx.fill();
  // Lane arrows: the right lane (seen along angle_rad) runs along it, the left one against it.
  const laneOff = S + (W - S) / 2;
  ctx.strokeStyle = 'rgba(150, 40, 150, 0.9)';
  ctx.lineWidth = 2;
  for (const [side, dir] of [[-1, 1], [1, -1]]) {
    for (let k = -1; k <= 1; k++) {
      const u0 = k * L / 2, len = Math.min(L / 5, 300);
      const tail = corner(u0 - dir * len / 2, side * laneOff), head = corner(u0 + dir * len / 2, side * laneOff);
      const [tx, ty] = toScreen(...tail), [hx, hy] = toScreen(...head);
      const ang = Math.atan2(hy - ty, hx - tx);
      ctx.beginPath(); ctx.moveTo(tx, ty); ctx.lineTo(hx, hy);
      ctx.lineTo(hx - 9 * Math.cos(ang - 0.45), hy - 9 * Math.sin(ang - 0.45));
      ctx.moveTo(hx, hy);
      ctx.lineTo(hx - 9 * Math.cos(ang + 0.45), hy - 9 * Math.sin(ang + 0.45));
      ctx.stroke();
    }
  }
  ctx.lineWidth = 1;
}

function drawScaleBar() {
  const target = 120 / view.scale;  // [m] about 120 px
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  const len = [1, 2, 5, 10].map((k) => k * p).filter((v) => v <= target).pop() || p;
  const x0 = 16, y0 = canvas.clientHeight - 18, px = len * view.scale;
  ctx.strokeStyle = '#1b2733'; ctx.fillStyle = '#1b2733'; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(x0, y0 - 5); ctx.lineTo(x0, y0); ctx.lineTo(x0 + px, y0); ctx.lineTo(x0 + px, y0 - 5);
  ctx.stroke();
  ctx.font = '12px sans-serif';
  ctx.fillText(len >= 1000 ? `${len / 1000} km` : `${len} m`, x0 + px / 2 - 14, y0 - 7);
  ctx.lineWidth = 1;
}

// Hull outline at true scale: a pointed bow over the forward beam's length.
function hullPoints(s) {
  const L = s.length_m / 2, B = s.beam_m / 2, bow = Math.min(s.beam_m, L);
  const c = Math.cos(s.heading_rad), sn = Math.sin(s.heading_rad);
  return [[L, 0], [L - bow, B], [-L, B], [-L, -B], [L - bow, -B]]
    .map(([u, v]) => [s.x_m + u * c - v * sn, s.y_m + u * sn + v * c]);
}

function shipColour(s) {
  if (s.collided) return '#c0161b';
  if (s.control === 'manual') return '#d98a00';
  if (s.control === 'course_keeping') return '#5a6672';
  return '#1560bd';
}

function draw() {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#cfe3f3';
  ctx.fillRect(0, 0, w, h);
  if (scenario) {
    const A = scenario.area_length_m / 2, B = scenario.area_width_m / 2;
    ctx.strokeStyle = '#7b8d9e';
    path([[-A, -B], [A, -B], [A, B], [-A, B]], true); ctx.stroke();
    if ($('layer-navmesh').checked) {
      ctx.strokeStyle = 'rgba(40, 110, 60, 0.35)';
      for (const poly of navmeshToDraw()) { path(poly, true); ctx.stroke(); }
    }
    for (const t of scenario.tsas) drawTsa(t);
    ctx.fillStyle = '#e8dcb5'; ctx.strokeStyle = '#8c7a4b';
    for (const poly of scenario.land) { path(poly, true); ctx.fill(); ctx.stroke(); }
  }
  const drawn = [];
  if (state && state.has_world) {
    if ($('layer-routes').checked) {
      for (const [name, r] of Object.entries(state.routes)) {
        if (!r.valid) continue;
        ctx.strokeStyle = name === selected ? 'rgba(21, 96, 189, 0.9)' : 'rgba(21, 96, 189, 0.45)';
        ctx.setLineDash([8, 6]);
        path(r.path, false); ctx.stroke();
        ctx.setLineDash([]);
        const [gx, gy] = toScreen(r.goal[0], r.goal[1]);
        ctx.beginPath(); ctx.arc(gx, gy, 5, 0, 2 * Math.PI); ctx.stroke();
      }
    }
    if ($('layer-plans').checked) {
      ctx.strokeStyle = '#0c8a3c'; ctx.lineWidth = 2;
      for (const pts of Object.values(state.plans)) { path(pts, false); ctx.stroke(); }
      ctx.lineWidth = 1;
    }
    for (const s of state.ships) {
      if ($('layer-trails').checked && s.trail.length) {
        ctx.strokeStyle = 'rgba(27, 39, 51, 0.35)';
        path(s.trail.concat([[s.x_m, s.y_m]]), false); ctx.stroke();
      }
    }
    for (const s of state.ships) {
      const [px, py] = toScreen(s.x_m, s.y_m);
      const colour = shipColour(s);
      // speed vector: one minute ahead at the present speed; heading line: twice the length, at least 18 px
      const c = Math.cos(s.heading_rad), sn = Math.sin(s.heading_rad);
      const [vx, vy] = toScreen(s.x_m + c * s.speed_mps * 60, s.y_m + sn * s.speed_mps * 60);
      ctx.strokeStyle = colour; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(vx, vy); ctx.stroke();
      const hl = Math.max(18, 2 * s.length_m * view.scale);
      ctx.setLineDash([2, 3]);
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(px + c * hl, py - sn * hl); ctx.stroke();
      ctx.setLineDash([]);
      ctx.lineWidth = 1;
      ctx.fillStyle = colour;
      path(hullPoints(s), true); ctx.fill();
      if (s.length_m * view.scale < 6) {  // too small to see at true scale: a marker round it
        ctx.beginPath(); ctx.arc(px, py, 4, 0, 2 * Math.PI); ctx.stroke();
      }
      if (s.name === selected) {
        ctx.strokeStyle = '#e0a800'; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(px, py, Math.max(10, s.length_m * view.scale * 0.7), 0, 2 * Math.PI); ctx.stroke();
        ctx.lineWidth = 1;
      }
      if ($('layer-names').checked) {
        ctx.fillStyle = '#1b2733'; ctx.font = '12px sans-serif';
        ctx.fillText(s.name, px + 8, py - 8);
      }
      drawn.push({ s, px, py });
    }
  }
  drawScaleBar();
  exposeDrawn(drawn);
}

// The drawn state for tests: one <li> per ship with its world position, the
// tick it belongs to and the canvas pixel (CSS px from the canvas's top left).
function exposeDrawn(drawn) {
  const list = $('drawn');
  list.textContent = '';
  for (const { s, px, py } of drawn) {
    const li = document.createElement('li');
    const d = li.dataset;
    d.ship = s.name; d.tick = state.tick; d.xM = s.x_m; d.yM = s.y_m;
    d.headingRad = s.heading_rad; d.speedMps = s.speed_mps; d.control = s.control;
    d.px = px.toFixed(1); d.py = py.toFixed(1);
    li.textContent = s.name;
    list.appendChild(li);
  }
  list.dataset.tick = state ? state.tick : -1;
}

// ------------------------------------------------------------ panels

function cpa(a, b) {
  const va = [Math.cos(a.heading_rad) * a.speed_mps, Math.sin(a.heading_rad) * a.speed_mps];
  const vb = [Math.cos(b.heading_rad) * b.speed_mps, Math.sin(b.heading_rad) * b.speed_mps];
  const r = [b.x_m - a.x_m, b.y_m - a.y_m], v = [vb[0] - va[0], vb[1] - va[1]];
  const vv = v[0] * v[0] + v[1] * v[1];
  const tcpa = vv > 1e-9 ? -(r[0] * v[0] + r[1] * v[1]) / vv : 0;
  const t = Math.max(0, tcpa);
  const range = Math.hypot(r[0], r[1]);
  let brg = deg(Math.atan2(r[0], r[1]));
  if (brg < 0) brg += 360;
  return { range, brg, dcpa: Math.hypot(r[0] + v[0] * t, r[1] + v[1] * t), tcpa };
}

function situationsHtml(list) {
  return (list || []).map((s) => `<span class="sit ${s.role}">${s.rule} ${s.role.replace('_', '-')} ↔ ${s.other}</span>`).join('');
}

function updatePanels() {
  $('run-id').textContent = state.run_id;
  const t = state.t_s;
  $('hud-time').textContent = `tick ${state.tick} · t = ${fmt(t, 1)} s`;
  $('hud-mode').textContent = (state.paused ? 'PAUSED' : '') + (state.replay ? ' replay' : '');
  const allowed = state.controls_allowed;
  document.querySelectorAll('#clock-controls button, #helm button').forEach((b) => { b.disabled = !allowed; });
  $('controls-off').hidden = allowed;
  $('seek-row').hidden = !state.replay;
  const range = $('seek-range');
  if (Number(range.max) < t) range.max = Math.ceil(t);
  if (document.activeElement !== range) range.value = t;

  // Rows are kept and only their cells rewritten: a row replaced 10 times a
  // second would swallow clicks.
  const body = $('ship-list').tBodies[0];
  const names = new Set(state.ships.map((s) => s.name));
  for (const tr of Array.from(body.rows)) if (!names.has(tr.dataset.ship)) tr.remove();
  for (const s of state.ships) {
    let tr = body.querySelector(`tr[data-ship="${CSS.escape(s.name)}"]`);
    if (!tr) {
      tr = body.insertRow();
      tr.dataset.ship = s.name;
      for (let i = 0; i < 5; i++) tr.insertCell();
      tr.onclick = () => select(s.name, true);
    }
    tr.className = s.name === selected ? 'sel' : '';
    const cells = [s.name, s.control, fmt(s.course_deg), fmt(s.speed_mps * 1.943844, 1)];
    cells.forEach((text, i) => { if (tr.cells[i].textContent !== text) tr.cells[i].textContent = text; });
    const sits = situationsHtml(state.situations[s.name]);
    if (tr.cells[4].innerHTML !== sits) tr.cells[4].innerHTML = sits;
  }

  const me = state.ships.find((s) => s.name === selected);
  $('selected').hidden = !me;
  if (!me) return;
  $('sel-name').textContent = me.name;
  $('sel-info').textContent = `${me.class} · ${me.control}${me.collided ? ' · COLLIDED' : ''} · ` +
    `(${fmt(me.x_m)}, ${fmt(me.y_m)}) m · course ${fmt(me.course_deg)}° · ${fmt(me.speed_mps, 1)} m/s`;
  $('sel-situations').innerHTML = situationsHtml(state.situations[me.name]) || '<span class="dim">no active situation</span>';
  const cpaBody = $('cpa-table').tBodies[0];
  cpaBody.textContent = '';
  for (const o of state.ships) {
    if (o.name === me.name) continue;
    const c = cpa(me, o);
    const tr = document.createElement('tr');
    tr.dataset.ship = o.name;
    tr.innerHTML = `<td>${o.name}</td><td>${fmt(c.range)}</td><td>${fmt(c.brg)}</td><td>${fmt(c.dcpa)}</td><td>${fmt(c.tcpa)}</td>`;
    cpaBody.appendChild(tr);
  }
  const cls = scenario && scenario.classes.find((c) => c.name === me.class);
  if (cls) { $('speedo-range').min = cls.v_min_mps; $('speedo-range').max = cls.v_max_mps; }
  updateEvents();
}

function updateEvents() {
  const ol = $('events');
  if (ol.dataset.total === String(state.events_total)) return;
  ol.dataset.total = state.events_total;
  ol.textContent = '';
  for (const e of state.events.slice().reverse()) {
    const li = document.createElement('li');
    li.className = e.kind;
    li.textContent = `${fmt(e.t_s, 1)} s ${e.kind}${e.ship ? ' ' + e.ship : ''}${e.other ? ' / ' + e.other : ''}` +
      `${e.rule ? ' ' + e.rule : ''}: ${e.text}`;
    ol.appendChild(li);
  }
}

function select(name, fromUser) {
  selected = name;
  document.body.dataset.selected = name;
  const me = state && state.ships.find((s) => s.name === name);
  if (me) setHelm(me.course_deg, me.speed_mps);
  if (fromUser && state) updatePanels();
  draw();
}

function setHelm(course, speed) {
  helm.course_deg = ((Math.round(course) % 360) + 360) % 360;
  helm.speed_mps = Math.round(speed * 10) / 10;
  $('course-range').value = helm.course_deg; $('course-deg').value = helm.course_deg;
  $('speedo-range').value = helm.speed_mps; $('speed-mps').value = helm.speed_mps;
}

function orderHelm() {
  if (!selected) return;
  send({ cmd: 'manual', ship: selected, course_deg: helm.course_deg, speed_mps: helm.speed_mps });
}

// ------------------------------------------------------------ input

let drag = null;
canvas.addEventListener('mousedown', (e) => { drag = { x: e.offsetX, y: e.offsetY, moved: false }; });
canvas.addEventListener('mousemove', (e) => {
  if (!drag) return;
  const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
  if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
  if (!drag.moved) return;
  view.cx -= dx / view.scale; view.cy += dy / view.scale;
  drag.x = e.offsetX; drag.y = e.offsetY;
  draw();
});
canvas.addEventListener('mouseup', (e) => {
  const click = drag && !drag.moved;
  drag = null;
  if (click) onChartClick(e.offsetX, e.offsetY);
});
canvas.addEventListener('mouseleave', () => { drag = null; });
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  const [wx, wy] = toWorld(e.offsetX, e.offsetY);
  view.scale *= Math.exp(-e.deltaY * 0.0015);
  view.scale = Math.min(Math.max(view.scale, 1e-4), 50);
  // keep the point under the cursor where it is
  view.cx = wx - (e.offsetX - canvas.clientWidth / 2) / view.scale;
  view.cy = wy + (e.offsetY - canvas.clientHeight / 2) / view.scale;
  draw();
}, { passive: false });

function onChartClick(px, py) {
  if (goalMode) {
    const [x, y] = toWorld(px, py);
    send({ cmd: 'goal', ship: selected, x_m: Math.round(x), y_m: Math.round(y) });
    setGoalMode(false);
    return;
  }
  if (!state || !state.has_world) return;
  let best = null, bestD = Infinity;
  for (const s of state.ships) {
    const [sx, sy] = toScreen(s.x_m, s.y_m);
    const d = Math.hypot(sx - px, sy - py), reach = Math.max(12, s.length_m * view.scale * 0.6);
    if (d <= reach && d < bestD) { best = s; bestD = d; }
  }
  if (best) select(best.name, true);
}

function setGoalMode(on) {
  goalMode = on;
  canvas.classList.toggle('goal-mode', on);
  $('btn-goal').textContent = on ? 'Click the chart… (Esc: cancel)' : 'Set goal by click';
}

$('btn-zoom').onclick = () => {
  const me = state && state.ships.find((s) => s.name === selected);
  if (!me) return;
  view.cx = me.x_m; view.cy = me.y_m;
  view.scale = Math.max(view.scale, 0.6);  // [px/m] hulls of 40 m as 24 px
  draw();
};
$('btn-pause').onclick = () => send({ cmd: 'pause' });
$('btn-resume').onclick = () => send({ cmd: 'resume' });
$('btn-step').onclick = () => send({ cmd: 'step', steps: 1 });
$('btn-speed').onclick = () => send({ cmd: 'speed', factor: Number($('speed-factor').value) });
$('btn-seek').onclick = () => send({ cmd: 'seek', t_s: Number($('seek-s').value) });
$('seek-range').onchange = () => { $('seek-s').value = $('seek-range').value; send({ cmd: 'seek', t_s: Number($('seek-range').value) }); };
$('btn-take').onclick = () => { if (selected) send({ cmd: 'take', ship: selected }); };
$('btn-auto').onclick = () => { if (selected) send({ cmd: 'handover', ship: selected, mode: 'autonomous' }); };
$('btn-order').onclick = orderHelm;
$('btn-goal').onclick = () => setGoalMode(!goalMode);
$('course-range').oninput = () => { helm.course_deg = Number($('course-range').value); $('course-deg').value = helm.course_deg; };
$('course-range').onchange = orderHelm;
$('course-deg').onchange = () => { helm.course_deg = Number($('course-deg').value) % 360; $('course-range').value = helm.course_deg; };
$('speedo-range').oninput = () => { helm.speed_mps = Number($('speedo-range').value); $('speed-mps').value = helm.speed_mps; };
$('speedo-range').onchange = orderHelm;
$('speed-mps').onchange = () => { helm.speed_mps = Number($('speed-mps').value); $('speedo-range').value = helm.speed_mps; };
for (const id of ['layer-navmesh', 'layer-routes', 'layer-plans', 'layer-trails', 'layer-names']) $(id).onchange = draw;

document.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement && e.target.type !== 'checkbox' && e.target.type !== 'range') return;
  if (e.key === 'Escape') { setGoalMode(false); return; }
  const me = state && state.ships.find((s) => s.name === selected);
  if (!me || me.control !== 'manual') return;
  const steer = { ArrowLeft: [-5, 0], ArrowRight: [5, 0], ArrowUp: [0, 0.5], ArrowDown: [0, -0.5] }[e.key];
  if (!steer) return;
  e.preventDefault();
  setHelm(helm.course_deg + steer[0], helm.speed_mps + steer[1]);
  orderHelm();
});
window.addEventListener('resize', draw);

connect();
draw();
