// petrel-view's page: draws what the server's WebSocket (/ws) sends.
// Messages in: {"type": "hello"|"time"|"reset"|"error", ...} and samples
// {"topic", "t_ns", "sample"} (docs/view.md). Plain DOM and SVG, no framework.
'use strict';

const SVG_NS = 'http://www.w3.org/2000/svg';
const TEAM_COLOURS = { cyan: '#00bcd4', magenta: '#e040fb' };

const view = {
  mode: null,         // "live" or "recording"
  field: null,        // /field.json
  frameTeam: null,    // the team whose field frame is the drawing's (the world frame)
  robots: new Map(),  // "team/robot" -> {team, robot, info, netState, truth, seenNs}
  truth: null,        // the newest GroundTruth sample
  referee: [],        // every RefereeCommand sample, in order
  selected: '',
  start_ns: 0, end_ns: 0, t_ns: 0, playing: false, speed: 1,  // a recording's playback
  timeMessages: 0,    // playback times heard
  socket: null,
  errors: [],         // the server's error replies
  messages: 0,        // messages heard
  dirty: true,
};
window.petrelView = view;  // for tests and the console

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function teamColour(team) {
  if (TEAM_COLOURS[team]) return TEAM_COLOURS[team];
  let h = 0;
  for (const c of team) h = (h * 31 + c.charCodeAt(0)) % 360;
  return `hsl(${h}, 70%, 55%)`;
}

// A pose [x, y, theta] in @p team's field frame, in the drawing's frame: the
// first team's (the simulator's world frame); the other team's is turned by pi.
function toWorld(team, x, y, theta = 0) {
  if (view.frameTeam === null) view.frameTeam = team;
  if (team === view.frameTeam) return [x, y, theta];
  return [-x, -y, theta + Math.PI];
}

//---------------------------------------- the field -----------------------------------------

async function loadField() {
  const response = await fetch('field.json');
  view.field = await response.json();
  const f = view.field;
  const svg = document.getElementById('field');
  const hx = f.length / 2 + f.run_off, hy = f.width / 2 + f.run_off;
  svg.setAttribute('viewBox', `${-hx} ${-hy} ${2 * hx} ${2 * hy}`);
  const lines = el('g', { class: 'lines', 'stroke-width': f.line_width }, svg);
  for (const [ax, ay, bx, by] of f.segments) {
    el('line', { class: 'line', x1: ax, y1: -ay, x2: bx, y2: -by }, lines);
  }
  for (const [cx, cy, r, a0, a1] of f.arcs) {
    if (a1 - a0 >= 2 * Math.PI - 1e-9) {
      el('circle', { class: 'line', cx, cy: -cy, r }, lines);
      continue;
    }
    const p0 = [cx + r * Math.cos(a0), -(cy + r * Math.sin(a0))];
    const p1 = [cx + r * Math.cos(a1), -(cy + r * Math.sin(a1))];
    const large = a1 - a0 > Math.PI ? 1 : 0;
    el('path', { class: 'line', d: `M ${p0[0]} ${p0[1]} A ${r} ${r} 0 ${large} 0 ${p1[0]} ${p1[1]}` },
       lines);
  }
  for (const [x, y] of f.spots) el('circle', { class: 'spot', cx: x, cy: -y, r: 0.1 }, lines);
  for (const side of [-1, 1]) {
    const gx = side * f.length / 2, d = side * f.goal_depth, w = f.goal_width / 2;
    el('path', { class: 'goal', 'stroke-width': 0.08,
                 d: `M ${gx} ${-w} L ${gx + d} ${-w} L ${gx + d} ${w} L ${gx} ${w}` }, lines);
  }
  el('g', { id: 'beliefs' }, svg);
  el('g', { id: 'robots' }, svg);
  el('g', { id: 'truths' }, svg);  // above the robots: a true pose shows where the estimate errs
  el('circle', { id: 'ball', class: 'ball', r: f.ball_radius * 1.5, 'stroke-width': 0.03,
                 visibility: 'hidden' }, svg);
}

function robotEntry(team, robot) {
  const key = `${team}/${robot}`;
  let r = view.robots.get(key);
  if (!r) {
    r = { key, team, robot, info: null, netState: null, truth: null, seenNs: 0 };
    view.robots.set(key, r);
    const select = document.getElementById('robot-select');
    const option = document.createElement('option');
    option.value = key;
    option.textContent = `${team} ${robot}`;
    select.appendChild(option);
    const options = [...select.options].slice(1).sort((a, b) => a.value.localeCompare(b.value));
    for (const o of options) select.appendChild(o);
    select.value = view.selected;
  }
  return r;
}

function drawRobot(r) {
  let g = document.getElementById(`robot-${r.key}`);
  if (!g) {
    g = el('g', { id: `robot-${r.key}`, class: 'robot', 'data-team': r.team, 'data-robot': r.robot },
           document.getElementById('robots'));
    el('circle', { class: 'body', r: 0.26, fill: teamColour(r.team), 'stroke-width': 0.04 }, g);
    el('line', { class: 'heading', x1: 0, y1: 0, x2: 0.26, y2: 0, 'stroke-width': 0.06 }, g);
    const number = el('text', { class: 'number', 'font-size': 0.3 }, g);
    number.textContent = r.robot;
    el('text', { class: 'label', 'font-size': 0.28, x: 0.35, y: -0.3 }, g);
    el('text', { class: 'label', 'font-size': 0.28, x: 0.35, y: 0.05 }, g);
    g.addEventListener('click', () => select(r.key));
  }
  const [x, y, theta] = toWorld(r.team, ...r.info.pose);
  g.setAttribute('transform', `translate(${x} ${-y})`);
  g.dataset.x = x.toFixed(3);
  g.dataset.y = y.toFixed(3);
  g.classList.toggle('selected', r.key === view.selected);
  const heading = g.querySelector('.heading');
  heading.setAttribute('x2', 0.4 * Math.cos(theta));
  heading.setAttribute('y2', -0.4 * Math.sin(theta));
  const [role, behavior] = g.querySelectorAll('.label');
  role.textContent = (r.info.role || '—').replace(/^Role/, '');
  behavior.textContent = (r.info.behavior || '—').replace(/^Behavior/, '');

  // Its belief of the ball, beside it: where it thinks the ball is.
  let b = document.getElementById(`belief-${r.key}`);
  if (!b) {
    b = el('g', { id: `belief-${r.key}`, class: 'belief-mark' }, document.getElementById('beliefs'));
    el('circle', { class: 'belief', r: view.field.ball_radius * 2.2, 'stroke-width': 0.05 }, b);
    const label = el('text', { class: 'belief-label', 'font-size': 0.2, x: 0.26, y: -0.15 }, b);
    label.textContent = `${r.team[0]}${r.robot}`;
  }
  const ball = r.info.ball;
  if (ball && ball.visible) {
    const [bx, by] = toWorld(r.team, ball.position[0], ball.position[1]);
    b.setAttribute('transform', `translate(${bx} ${-by})`);
    b.setAttribute('visibility', 'visible');
    b.querySelector('circle').setAttribute('stroke', teamColour(r.team));
  } else {
    b.setAttribute('visibility', 'hidden');
  }
}

function drawTruth() {
  const t = view.truth;
  if (!t) return;
  const ball = document.getElementById('ball');
  ball.setAttribute('cx', t.ball.position[0]);
  ball.setAttribute('cy', -t.ball.position[1]);
  ball.dataset.x = t.ball.position[0].toFixed(3);
  ball.dataset.y = t.ball.position[1].toFixed(3);
  ball.setAttribute('visibility', 'visible');
  const group = document.getElementById('truths');
  for (const body of t.robots) {
    const id = `truth-${body.team}/${body.robot}`;
    let c = document.getElementById(id);
    if (!c) c = el('circle', { id, class: 'truth', r: 0.26, 'stroke-width': 0.03 }, group);
    c.setAttribute('cx', body.pose[0]);
    c.setAttribute('cy', -body.pose[1]);
  }
}

//---------------------------------------- referee and score ---------------------------------

function drawReferee() {
  const goals = new Map();
  for (const c of view.referee) {
    if (!c.target_team) continue;
    if (!goals.has(c.target_team)) goals.set(c.target_team, 0);
    if (c.command === 'GOAL') goals.set(c.target_team, goals.get(c.target_team) + 1);
    if (c.command === 'SUBGOAL') goals.set(c.target_team, Math.max(0, goals.get(c.target_team) - 1));
  }
  const teams = new Set([...goals.keys(), ...[...view.robots.values()].map((r) => r.team)]);
  const score = document.getElementById('score');
  score.textContent = [...teams].sort().map((t) => `${t} ${goals.get(t) || 0}`).join(' : ');
  const last = view.referee[view.referee.length - 1];
  const referee = document.getElementById('referee');
  referee.textContent = last ?
    `referee: ${last.command}${last.target_team ? ' ' + last.target_team : ''}` : 'referee: —';
  referee.dataset.command = last ? last.command : '';
}

//---------------------------------------- the selected robot's nets -------------------------

function select(key) {
  view.selected = key;
  document.getElementById('robot-select').value = key;
  for (const g of document.querySelectorAll('#robots .robot')) {
    g.classList.toggle('selected', g.id === `robot-${key}`);
  }
  view.dirty = true;
}

// The nets to show for @p r: NetState's when heard, else the role and
// behaviour WorldInfo names (no marking).
function netsOf(r) {
  if (r.netState) return r.netState.nets;
  if (!r.info) return [];
  return [r.info.role, r.info.behavior].filter((n) => n).map((net) => ({ net, path: net }));
}

async function loadDrawing(div, name) {
  div.dataset.net = name;
  div.dataset.loaded = '';
  div.querySelector('h3').textContent = name;
  const drawing = div.querySelector('.drawing');
  drawing.textContent = 'drawing…';
  try {
    const [svgResponse, placesResponse] = await Promise.all([
      fetch(`net/${encodeURIComponent(name)}.svg`), fetch(`net/${encodeURIComponent(name)}.json`)]);
    if (!svgResponse.ok) throw new Error(await svgResponse.text());
    const text = await svgResponse.text();
    const places = await placesResponse.json();
    if (div.dataset.net !== name) return;  // another net was asked for meanwhile
    const svg = new DOMParser().parseFromString(text, 'image/svg+xml').documentElement;
    drawing.replaceChildren(document.importNode(svg, true));
    div.nodeOf = new Map();
    for (const p of places.places) {
      div.nodeOf.set(p.name, p.node);
      div.nodeOf.set(p.id, p.node);
    }
    div.nodes = new Map();
    for (const g of drawing.querySelectorAll('g.node')) {
      const title = g.querySelector('title');
      if (title) div.nodes.set(title.textContent, g);
    }
    div.dataset.loaded = 'true';
    div.applied = false;
    view.dirty = true;
  } catch (e) {
    drawing.innerHTML = '';
    const error = document.createElement('div');
    error.className = 'error';
    error.textContent = `cannot draw ${name}: ${e.message}`;
    drawing.appendChild(error);
  }
}

// Highlights the marked places of the net in @p div and writes their tokens.
function applyMarking(div, net) {
  if (div.dataset.loaded !== 'true') return;
  const marking = (net.marked || []).map((m) => `${m.place}=${m.tokens}`).join(',');
  const fired = (net.fired || []).join(', ');
  if (div.applied && div.dataset.marking === marking && div.dataset.firedText === fired) return;
  div.applied = true;
  div.dataset.firedText = fired;
  for (const g of div.querySelectorAll('g.node.marked')) {
    g.classList.remove('marked');
    delete g.dataset.tokens;
  }
  for (const t of div.querySelectorAll('text.tokens')) t.remove();
  let marked = 0;
  for (const m of net.marked || []) {
    const g = div.nodes.get(div.nodeOf.get(m.place));
    if (!g) continue;
    g.classList.add('marked');
    g.dataset.tokens = m.tokens;
    const shape = g.querySelector('ellipse');
    if (shape) {
      const t = el('text', { class: 'tokens', x: shape.getAttribute('cx'), y: shape.getAttribute('cy') }, g);
      t.textContent = m.tokens;
    }
    ++marked;
  }
  div.dataset.marked = marked;
  div.dataset.marking = marking;
  // Keep a marked place in sight when the drawing is taller than its box.
  const first = div.querySelector('g.node.marked');
  const drawing = div.querySelector('.drawing');
  if (first && drawing.scrollHeight > drawing.clientHeight) {
    const box = drawing.getBoundingClientRect();
    const at = first.getBoundingClientRect();
    if (at.top < box.top || at.bottom > box.bottom) {
      drawing.scrollTop += at.top - box.top - drawing.clientHeight / 2;
    }
  }
  div.querySelector('.fired').textContent = fired ? `fired: ${fired}` : '';
}

function drawNets() {
  const container = document.getElementById('nets');
  const info = document.getElementById('robot-info');
  const r = view.robots.get(view.selected);
  if (!r) {
    container.replaceChildren();
    info.textContent = view.robots.size ? 'Click a robot to see its nets.' : 'No robot heard yet.';
    return;
  }
  const w = r.info;
  const rows = [['robot', `${r.team} ${r.robot}`]];
  if (w) {
    rows.push(['role', w.role || '—'], ['behaviour', w.behavior || '—'],
              ['pose', w.pose.map((v) => v.toFixed(2)).join(', ')],
              ['has ball', w.has_ball ? 'yes' : 'no'],
              ['ball', w.ball.visible ? w.ball.position.map((v) => v.toFixed(2)).join(', ') : 'not seen']);
  }
  if (r.netState) rows.push(['tick', r.netState.tick]);
  else rows.push(['nets', 'no NetState heard: the role and behaviour nets, unmarked']);
  const table = document.createElement('table');
  for (const [k, v] of rows) {
    const tr = table.insertRow();
    tr.insertCell().textContent = k;
    tr.insertCell().textContent = v;
  }
  info.replaceChildren(table);

  const nets = netsOf(r);
  while (container.children.length > nets.length) container.lastChild.remove();
  nets.forEach((net, i) => {
    let div = container.children[i];
    if (!div) {
      div = document.createElement('div');
      div.className = 'net';
      div.innerHTML = '<h3></h3><div class="fired"></div><div class="drawing"></div>';
      container.appendChild(div);
    }
    div.dataset.path = net.path || net.net;
    if (div.dataset.net !== net.net) loadDrawing(div, net.net);
    applyMarking(div, net);
  });
}

//---------------------------------------- messages ------------------------------------------

function reset() {
  view.robots.clear();
  view.truth = null;
  view.referee = [];
  view.frameTeam = null;
  for (const id of ['robots', 'beliefs', 'truths']) document.getElementById(id).replaceChildren();
  document.getElementById('ball').setAttribute('visibility', 'hidden');
  const select = document.getElementById('robot-select');
  while (select.options.length > 1) select.remove(1);
  select.value = view.selected;
  view.dirty = true;
}

function onSample(m) {
  const s = m.sample;
  switch (m.topic) {
    case 'world_info': {
      const r = robotEntry(s.team, s.robot);
      r.info = s;
      r.seenNs = m.t_ns;
      break;
    }
    case 'net_state': {
      const r = robotEntry(s.team, s.robot);
      r.netState = s;
      break;
    }
    case 'ground_truth':
      view.truth = s;
      if (s.robots.length) view.frameTeam = s.robots[0].team;
      break;
    case 'referee':
      view.referee.push(s);
      break;
    default:
      return;
  }
  view.dirty = true;
}

function onControl(m) {
  switch (m.type) {
    case 'hello':
      view.mode = m.mode;
      reset();
      document.getElementById('playback').hidden = m.mode !== 'recording';
      view.start_ns = m.start_ns || 0;
      view.end_ns = m.end_ns || 0;
      break;
    case 'reset':
      reset();
      break;
    case 'time':
      ++view.timeMessages;
      view.t_ns = m.t_ns;
      view.playing = m.playing;
      view.speed = m.speed;
      drawPlayback();
      break;
    case 'error':
      view.errors.push(m.message);
      console.warn('petrel-view:', m.message);
      break;
  }
}

function drawPlayback() {
  const span = Math.max(1, view.end_ns - view.start_ns);
  const slider = document.getElementById('slider');
  if (!slider.dragging) slider.value = Math.round(1000 * (view.t_ns - view.start_ns) / span);
  document.getElementById('clock').textContent =
    `${((view.t_ns - view.start_ns) / 1e9).toFixed(1)} / ${(span / 1e9).toFixed(1)} s`;
  document.getElementById('play').textContent = view.playing ? 'pause' : 'play';
}

function send(message) {
  if (view.socket && view.socket.readyState === WebSocket.OPEN) view.socket.send(JSON.stringify(message));
}

function connect() {
  const status = document.getElementById('connection');
  const socket = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`);
  view.socket = socket;
  socket.onopen = () => { status.textContent = 'connected'; status.className = 'connection up'; };
  socket.onmessage = (event) => {
    const m = JSON.parse(event.data);
    ++view.messages;
    if (m.type) onControl(m);
    else onSample(m);
  };
  socket.onclose = () => {
    status.textContent = 'disconnected, retrying…';
    status.className = 'connection down';
    setTimeout(connect, 1000);
  };
}

function render() {
  if (view.dirty && view.field) {
    view.dirty = false;
    for (const r of view.robots.values()) if (r.info) drawRobot(r);
    drawTruth();
    drawReferee();
    drawNets();
  }
  requestAnimationFrame(render);
}

function setUpControls() {
  document.getElementById('robot-select').addEventListener('change', (e) => select(e.target.value));
  document.getElementById('play').addEventListener('click', () => send({ type: view.playing ? 'pause' : 'play' }));
  const slider = document.getElementById('slider');
  slider.addEventListener('input', () => { slider.dragging = true; });
  slider.addEventListener('change', () => {
    slider.dragging = false;
    const t = view.start_ns + Math.round((view.end_ns - view.start_ns) * slider.value / 1000);
    send({ type: 'seek', t_ns: t });
  });
  document.getElementById('speed').addEventListener('change', (e) =>
    send({ type: 'speed', value: Number(e.target.value) }));
}

loadField().then(() => {
  setUpControls();
  connect();
  requestAnimationFrame(render);
});
