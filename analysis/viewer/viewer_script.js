// The episode viewer (analysis/episode_html.hpp states what it shows). SVG is in world
// coordinates (a group flips y), so a robot's cx, cy are its position exactly.
const episodes = JSON.parse(document.getElementById('episode-data').textContent);
const NS = 'http://www.w3.org/2000/svg';
const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
                 '#bcbd22', '#17becf'];
const kindColor = {box_blocked: '#e00000', box_swept: '#ff8c00', robot: '#c000c0', wall: '#5050ff'};
// Three or more episodes at a smaller size, so that three fit a row.
document.documentElement.style.setProperty('--panel', episodes.length > 2 ? '430px' : '560px');
const last = Math.max(...episodes.map(e => e.frames.length - 1));
const el = (parent, name, attrs) => {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  parent.appendChild(e);
  return e;
};
const thin = {'vector-effect': 'non-scaling-stroke'};
const tip = document.getElementById('tip');
let frame = 0, playing = false, timer = null;

function build(ep, index) {
  const box = document.createElement('div');
  box.className = 'episode';
  box.innerHTML = '<h2></h2>';
  box.querySelector('h2').textContent = ep.title;
  document.getElementById('episodes').appendChild(box);
  const svg = el(box, 'svg', {viewBox: `0 0 ${ep.w} ${ep.w}`, 'data-episode': index});
  const g = el(svg, 'g', {transform: `matrix(1 0 0 -1 0 ${ep.w})`});
  const status = document.createElement('div');
  status.className = 'status';
  box.appendChild(status);
  const n = ep.frames[0].r.length / 2, nb = ep.sides.length;
  const view = {ep, status, boxes: [], goals: [], rings: [], trails: [], ranges: [], robots: [], marks: null};
  for (let b = 0; b < nb; ++b) {
    const track = ep.frames.map(f => `${f.b[2 * b]},${f.b[2 * b + 1]}`).join(' ');
    el(g, 'polyline', {points: track, fill: 'none', stroke: '#bbb', 'stroke-width': 1, ...thin});
    view.boxes.push(el(g, 'rect', {width: ep.sides[b], height: ep.sides[b], fill: '#777', 'fill-opacity': 0.55,
                                   stroke: '#333', class: 'box', ...thin}));
  }
  for (let i = 0; i < n; ++i) {
    const color = palette[i % palette.length];
    view.trails.push(el(g, 'polyline', {fill: 'none', stroke: color, 'stroke-width': 1.5, ...thin}));
    view.goals.push(el(g, 'path', {stroke: color, 'stroke-width': 2.5, class: 'goal', ...thin}));
    view.rings.push(el(g, 'circle', {r: 2.2 * ep.r, fill: 'none', stroke: color, 'stroke-width': 2, ...thin}));
    view.ranges.push(el(g, 'circle', {r: ep.rs, fill: color, 'fill-opacity': 0.06, stroke: color,
                                      'stroke-opacity': 0.3, class: 'sensing', ...thin}));
  }
  for (let i = 0; i < n; ++i) {
    const c = el(g, 'circle', {r: Math.max(ep.r, ep.w / 250), fill: palette[i % palette.length], stroke: 'black',
                               class: 'robot', 'data-episode': index, 'data-robot': i, ...thin});
    c.addEventListener('mousemove', ev => showTip(view, i, ev));
    c.addEventListener('mouseleave', () => { tip.hidden = true; });
    view.robots.push(c);
  }
  view.marks = el(g, 'g', {class: 'collisions'});
  return view;
}
const views = episodes.map(build);

function showTip(view, i, ev) {
  const f = view.ep.frames[Math.min(frame, view.ep.frames.length - 1)];
  const dist = Math.hypot(f.g[2 * i] - f.r[2 * i], f.g[2 * i + 1] - f.r[2 * i + 1]);
  tip.textContent = `robot ${i} at t = ${f.t}\nTPD so far ${f.tpd[i].toFixed(2)}\n` +
                    `distance to goal ${dist.toFixed(2)}${f.c[i] ? ' (captured)' : ''}`;
  tip.style.left = (ev.clientX + 12) + 'px';
  tip.style.top = (ev.clientY + 12) + 'px';
  tip.hidden = false;
}

function cross(parent, x, y, a, color, opacity) {
  el(parent, 'path', {d: `M${x - a},${y - a}L${x + a},${y + a}M${x - a},${y + a}L${x + a},${y - a}`,
                      stroke: color, 'stroke-width': 3, 'stroke-opacity': opacity, ...thin});
}

function draw(view) {
  const ep = view.ep, k = Math.min(frame, ep.frames.length - 1), f = ep.frames[k];
  ep.sides.forEach((s, b) => {
    view.boxes[b].setAttribute('x', f.b[2 * b] - s / 2);
    view.boxes[b].setAttribute('y', f.b[2 * b + 1] - s / 2);
  });
  const a = 1.6 * ep.r;
  view.robots.forEach((c, i) => {
    const x = f.r[2 * i], y = f.r[2 * i + 1], gx = f.g[2 * i], gy = f.g[2 * i + 1];
    c.setAttribute('cx', x);
    c.setAttribute('cy', y);
    view.ranges[i].setAttribute('cx', x);
    view.ranges[i].setAttribute('cy', y);
    view.ranges[i].style.visibility = f.c[i] ? 'hidden' : '';  // a docked robot senses nothing
    view.goals[i].setAttribute('d', `M${gx - a},${gy}L${gx + a},${gy}M${gx},${gy - a}L${gx},${gy + a}`);
    view.rings[i].setAttribute('cx', gx);
    view.rings[i].setAttribute('cy', gy);
    view.rings[i].style.display = f.c[i] ? '' : 'none';
    view.trails[i].setAttribute('points', ep.frames.slice(0, k + 1).map(p => `${p.r[2 * i]},${p.r[2 * i + 1]}`).join(' '));
  });
  view.marks.replaceChildren();
  view.boxes.forEach(r => r.setAttribute('stroke', '#333'));
  let shown = 0;
  for (const [step, robot, other, kind] of ep.collisions) {
    if (step > k || step < k - 4) continue;  // at its step, then fading for four frames
    const at = ep.frames[step];
    cross(view.marks, at.r[2 * robot], at.r[2 * robot + 1], 1.5 * ep.r, kindColor[kind], 1 - (k - step) / 5);
    if (step === k) ++shown;
    if (step === k && kind.startsWith('box')) view.boxes[other].setAttribute('stroke', kindColor[kind]);
  }
  const captured = f.c.reduce((s, c) => s + c, 0), so_far = ep.collisions.filter(c => c[0] <= k).length;
  const tpd = f.tpd.reduce((s, v) => s + v, 0);
  view.status.textContent = `t = ${f.t}${k === ep.frames.length - 1 ? ' (ended)' : ''}; captured ${captured}/` +
      `${f.c.length}; TPD so far ${tpd.toFixed(1)}; collisions ${so_far} (${shown} now); run TPD ${ep.tpd.toFixed(1)}`;
}

function show(k) {
  frame = Math.max(0, Math.min(last, k));
  views.forEach(draw);
  document.getElementById('scrub').value = frame;
  document.getElementById('frame').textContent = `frame ${frame} / ${last}`;
  document.body.dataset.frame = frame;
}
function setPlaying(on) {
  playing = on;
  document.getElementById('play').textContent = on ? 'pause' : 'play';
  clearInterval(timer);
  if (on) {
    const speed = Number(document.getElementById('speed').value);
    timer = setInterval(() => { if (frame >= last) setPlaying(false); else show(frame + 1); }, 100 / speed);
  }
}
function fromHash() {
  const m = /frame=(\d+)/.exec(location.hash);
  if (!m) return false;
  setPlaying(false);
  show(Number(m[1]));
  return true;
}

const scrub = document.getElementById('scrub');
scrub.max = last;
scrub.addEventListener('input', () => { setPlaying(false); show(Number(scrub.value)); });
document.getElementById('play').addEventListener('click', () => {
  if (!playing && frame >= last) show(0);
  setPlaying(!playing);
});
document.getElementById('step').addEventListener('click', () => { setPlaying(false); show(frame + 1); });
document.getElementById('back').addEventListener('click', () => { setPlaying(false); show(frame - 1); });
document.getElementById('speed').addEventListener('change', () => { if (playing) setPlaying(true); });
document.getElementById('sensing').addEventListener('change', e => {
  document.body.classList.toggle('show-sensing', e.target.checked);
});
window.addEventListener('hashchange', fromHash);
if (!fromHash()) { show(0); setPlaying(true); }
