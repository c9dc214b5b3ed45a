// The interactive viewer of GRASP's HTML reports (`grasp plan FILE --html OUT.html`,
// `grasp contacts FILE --html OUT.html`). The report is one self-contained file: the C++ writer
// (src/report/html_report.cpp) puts the report's data in
//   <script type="application/json" id="grasp-data">{DATA}</script>
// and this bundle (web/CMakeLists.txt: esbuild, one minified IIFE) after it; the script builds the
// whole page from DATA. No network, no other file: it works from file:// offline.
//
// Test API (tests/web/report_test.mjs and scripts/bench-report use it; keep it stable):
//   window.graspReport = {
//     ready,            // true once the page is built and its first frame drawn
//     firstFrameMs,     // performance.now() once the first frame of the 3-D view has been
//                       // painted (ms since navigation start)
//     stepCount(),      // the number of assembly steps n (0 for kind "contacts" or no sequence)
//     setTime(tau),     // pauses, leaves an arc's playback, shows time tau ∈ [0, n] (clamped);
//                       // the scene is updated synchronously (render() draws it)
//     time(),           // the time shown
//     partMatrix(i),    // 16 numbers, column-major (three.js Matrix4.elements): part i's
//                       // placement, assembled pose -> now, without the exploded-view offset
//     partVisible(i),   // whether part i is drawn now
//     playArc(i),       // what clicking AND-arc i's dot does: plays that operation alone
//     setArcParameter(u), // pauses the arc's playback at u (1 apart, 0 in place)
//     state(),          // {mode: "sequence"|"arc", arc, u, tau, playing}
//     render(),         // draws a frame now
//   };
// Every AND-arc dot of the AND/OR graph is an SVG element with data-arc="<arc index>".
//
// Time: step k (assembly order) plays during [k, k + 1]; u_k = clamp(k + 1 - tau, 0, 1), 1 apart,
// 0 in place (animation.js). At an integral time k the view shows step k about to be done: its
// moving side apart, highlighted, with its trajectory drawn.

import { Matrix4 } from 'three';
import { SequenceAnimation, markerPath, stepPlacement, stepTurns } from './animation.js';
import { AndOrGraph, connectionGraph, partsLabel } from './graphs.js';
import { Viewer } from './viewer.js';

const t0 = performance.now();
// Where the time to the first frame goes (graspReport.timings: ms per phase, for the bench;
// `start` is the time from navigation start to this script's start).
const timings = { start: Math.round(t0 * 10) / 10 };
let lastMark = t0;
function mark(name) {
  const now = performance.now();
  timings[name] = Math.round((now - lastMark) * 10) / 10;
  lastMark = now;
}

// The buttons' icons (no font has to hold the symbols).
const icon = (d) => `<svg viewBox="0 0 16 16" width="16" height="16" aria-hidden="true"><path fill="currentColor" d="${d}"/></svg>`;
const ICONS = {
  back: icon('M3 3h2v10H3zM13 3v10L6 8z'),
  play: icon('M4.5 2.5v11l9-5.5z'),
  pause: icon('M4 3h3v10H4zM9 3h3v10H9z'),
  forward: icon('M11 3h2v10h-2zM3 3v10l7-5z'),
};

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'text') e.textContent = v;
    else if (k.startsWith('on') && typeof v === 'function') e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    e.appendChild(typeof c === 'string' || typeof c === 'number' ? document.createTextNode(String(c)) : c);
  }
  return e;
}

// "1 node", "2 nodes" (n a number or a decimal string).
function plural(n, word) {
  return `${n} ${word}${String(n) === '1' ? '' : 's'}`;
}

function readData() {
  const node = document.getElementById('grasp-data');
  if (!node) throw new Error('no #grasp-data element');
  return JSON.parse(node.textContent);
}

function formatNumber(v) {
  if (typeof v !== 'number') return String(v);
  if (Number.isInteger(v)) return v.toLocaleString('en-US').replace(/,/g, '\u202f');
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e7)) return v.toExponential(3);
  return String(Number(v.toPrecision(4)));
}

// plan.stats flattened: nested objects become dotted keys.
function flatten(obj, prefix, out) {
  for (const [k, v] of Object.entries(obj || {})) {
    const key = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === 'object' && !Array.isArray(v)) flatten(v, key, out);
    else out.push([key, Array.isArray(v) ? v.map(formatNumber).join(', ') : formatNumber(v)]);
  }
  return out;
}

function motionWords(motion) {
  if (!motion) return 'unspecified motion';
  const v = (a) => `(${a.map((x) => formatNumber(x)).join(', ')})`;
  switch (motion.type) {
    case 'translation': return `translation along ${v(motion.direction)}`;
    case 'twist': return `twist about ${v(motion.axis)} through ${v(motion.axis_point)}, pitch ${formatNumber(motion.pitch)}`;
    case 'rotation': return `rotation by ${formatNumber((motion.angle * 180) / Math.PI)}° about ${v(motion.axis)} through ${v(motion.axis_point)}, then along ${v(motion.exit)}`;
    case 'path': return `a path of ${motion.poses ? motion.poses.length : 0} poses`;
    default: return 'unspecified motion';
  }
}

class Report {
  constructor(data) {
    this.data = data;
    this.kind = data.kind === 'contacts' ? 'contacts' : 'plan';
    this.names = data.parts.map((p) => p.name);
    this.partCount = data.parts.length;
    const anim = (this.kind === 'plan' && data.animation) || { steps: [], first_step: [] };
    this.animation = new SequenceAnimation(anim.steps, anim.first_step, this.partCount);
    this.n = this.animation.length;
    this.mode = 'sequence';
    this.tau = this.n; // the assembled product first
    this.arc = null;
    this.u = 0;
    this.playing = false;
    this.placements = this.data.parts.map(() => new Matrix4());
    this.visible = this.data.parts.map(() => true);
    this.build();
  }

  // ----------------------------------------------------------------------------------------
  // The page

  build() {
    const d = this.data;
    document.title = d.title ? `${d.title} — GRASP ${this.kind === 'plan' ? 'plan' : 'contacts'}` : 'GRASP report';
    const body = document.body;
    body.classList.add('grasp-report', `kind-${this.kind}`);

    const inputs = d.inputs || {};
    const plan = d.plan;
    const summary = [];
    summary.push(`${this.partCount} part${this.partCount === 1 ? '' : 's'}`);
    if (d.contacts && d.contacts.links) summary.push(`${d.contacts.links.length} link${d.contacts.links.length === 1 ? '' : 's'}`);
    if (this.kind === 'plan') {
      if (this.n) summary.push(`${this.n} step${this.n === 1 ? '' : 's'}`);
      else summary.push('no sequence');
    }
    const header = el('header', { class: 'top' },
      el('div', { class: 'brand' }, 'GRASP'),
      el('h1', {}, d.title || 'assembly'),
      el('div', { class: 'summary' }, summary.join(' · ')),
      el('div', { class: 'file', title: inputs.command || '' }, inputs.file || ''));
    body.appendChild(header);

    // The stage: the 3-D view and the side panel.
    this.viewBox = el('div', { class: 'view' });
    this.tooltip = el('div', { class: 'tooltip', hidden: true });
    this.viewBox.appendChild(this.tooltip);
    const tools = this.buildViewTools();
    const view = el('div', { class: 'view-wrap' }, this.viewBox, tools);
    const side = el('aside', { class: 'side' });
    if (this.kind === 'plan') side.appendChild(this.buildSequencePanel());
    side.appendChild(this.buildPartList());
    const stage = el('section', { class: 'stage' }, view, side);
    body.appendChild(stage);

    const main = el('main', { class: 'sections' });
    body.appendChild(main);
    mark('page');
    this.cgraphHolder = el('div', { class: 'graph-scroll' });
    main.appendChild(this.card('Connection graph', 'cgraph-card',
      el('p', { class: 'hint' }, 'Parts and the contacts that link them. Click a part to isolate it in the 3-D view.'),
      this.cgraphHolder));

    if (this.kind === 'plan' && plan) {
      main.appendChild(this.buildAndOrCard(plan));
      if (d.text) main.appendChild(this.card('The plan in words', 'words-card', el('pre', { class: 'plan-text' }, d.text)));
      const stats = flatten(plan.stats, '', []);
      if (plan.counts) flatten({ counts: plan.counts }, '', []).forEach((r) => stats.unshift(r));
      if (plan.cost) flatten({ cost: plan.cost }, '', []).forEach((r) => stats.push(r));
      main.appendChild(this.card('Statistics', 'stats-card',
        el('table', { class: 'stats' }, el('tbody', {}, stats.map(([k, v]) => el('tr', {}, el('th', {}, k), el('td', {}, v)))))));
    }
    const warnings = [];
    for (const w of [...(d.warnings || []), ...((plan && plan.warnings) || [])]) if (!warnings.includes(w)) warnings.push(w);
    main.appendChild(this.card('Warnings', 'warnings-card', warnings.length
      ? el('ul', { class: 'warnings' }, warnings.map((w) => el('li', {}, w)))
      : el('p', { class: 'none' }, 'None.')));
    main.appendChild(this.card('Inputs', 'inputs-card', el('table', { class: 'inputs' }, el('tbody', {},
      el('tr', {}, el('th', {}, 'file'), el('td', {}, el('code', {}, inputs.file || ''))),
      el('tr', {}, el('th', {}, 'command'), el('td', {}, el('code', {}, inputs.command || ''))),
      el('tr', {}, el('th', {}, 'version'), el('td', {}, inputs.version || '')),
      el('tr', {}, el('th', {}, 'up'), el('td', {}, d.up || '+z')),
      el('tr', {}, el('th', {}, 'format'), el('td', {}, d.format || ''))))));

    // The 3-D view last: it measures the laid-out page.
    mark('sections');
    this.viewer = new Viewer(this.viewBox, d, {
      onHover: (i, e) => this.hover(i, e),
      onPick: (i) => this.isolate(i, false),
      onIsolate: (i) => this.updatePartList(i),
    });
    mark('viewer');
    this.update();
  }

  card(title, cls, ...children) {
    return el('section', { class: `card ${cls}` }, el('h2', {}, title), ...children);
  }

  buildViewTools() {
    const axisSelect = el('select', { 'aria-label': 'section axis' },
      el('option', { value: '' }, 'off'), el('option', { value: '0' }, 'x'),
      el('option', { value: '1' }, 'y'), el('option', { value: '2' }, 'z'));
    const sectionSlider = el('input', { type: 'range', min: 0, max: 1000, value: 500, disabled: true, 'aria-label': 'section position' });
    const flip = el('input', { type: 'checkbox', 'aria-label': 'flip section' });
    const applySection = () => {
      const axis = axisSelect.value === '' ? null : Number(axisSelect.value);
      sectionSlider.disabled = axis === null;
      this.viewer.setSection(axis, Number(sectionSlider.value) / 1000, flip.checked);
    };
    axisSelect.addEventListener('change', applySection);
    sectionSlider.addEventListener('input', applySection);
    flip.addEventListener('change', applySection);
    const explode = el('input', { type: 'range', min: 0, max: 1000, value: 0, 'aria-label': 'exploded view' });
    explode.addEventListener('input', () => this.viewer.setExplode((Number(explode.value) / 1000) * 1.5));
    const reset = el('button', { type: 'button', class: 'small', onclick: () => this.viewer.fitCamera() }, 'Reset view');
    return el('div', { class: 'view-tools' },
      el('label', {}, 'Section ', axisSelect), sectionSlider, el('label', { class: 'flip' }, flip, ' flip'),
      el('span', { class: 'sep' }),
      el('label', {}, 'Explode ', explode),
      el('span', { class: 'sep' }),
      reset);
  }

  buildSequencePanel() {
    const n = this.n;
    const plan = this.data.plan;
    const panel = el('div', { class: 'panel sequence' });
    panel.appendChild(el('h2', {}, 'Assembly sequence'));
    if (!n) {
      const reason = plan && plan.reason ? plan.reason : 'The plan has no assembly sequence.';
      panel.appendChild(el('p', { class: 'no-sequence' }, `No assembly sequence: ${reason}`));
      this.seq = null;
      return panel;
    }
    const back = el('button', { type: 'button', title: 'Step back', 'aria-label': 'step back', onclick: () => this.stepBy(-1) });
    back.innerHTML = ICONS.back;
    const play = el('button', { type: 'button', class: 'play', title: 'Play / pause', 'aria-label': 'play', onclick: () => this.togglePlay() });
    play.innerHTML = ICONS.play;
    const fwd = el('button', { type: 'button', title: 'Step forward', 'aria-label': 'step forward', onclick: () => this.stepBy(1) });
    fwd.innerHTML = ICONS.forward;
    const slider = el('input', { type: 'range', class: 'scrub', min: 0, max: n * 1000, value: n * 1000, 'aria-label': 'time' });
    slider.addEventListener('input', () => {
      if (this.mode === 'arc') this.setArcParameter(1 - Number(slider.value) / 1000);
      else this.setTime(Number(slider.value) / 1000);
    });
    const counter = el('span', { class: 'counter' });
    const mode = el('div', { class: 'mode-line', hidden: true },
      el('span', { class: 'mode-text' }),
      el('button', { type: 'button', class: 'small', onclick: () => this.setTime(this.tau) }, 'Back to the sequence'));
    const notes = el('ul', { class: 'notes' });
    const words = el('p', { class: 'words' });
    const list = el('ol', { class: 'steps' }, this.animation.steps.map((s, k) => el('li', {
      'data-step': k, title: 'Show this step', onclick: () => this.setTime(k),
    }, s.words || `Step ${k + 1}`)));
    panel.append(el('div', { class: 'controls' }, back, play, fwd, counter), slider, mode,
      el('div', { class: 'current' }, notes, words), list);
    this.seq = { back, play, fwd, slider, counter, mode, notes, words, list };
    return panel;
  }

  buildPartList() {
    const panel = el('div', { class: 'panel parts' });
    panel.appendChild(el('h2', {}, 'Parts'));
    const all = el('input', { type: 'checkbox', checked: true, 'aria-label': 'show all parts' });
    all.addEventListener('change', () => {
      this.partRows.forEach((row, i) => {
        row.box.checked = all.checked;
        this.viewer.setUserHidden(i, !all.checked);
      });
    });
    panel.appendChild(el('label', { class: 'all' }, all, ' all'));
    this.partRows = this.data.parts.map((part, i) => {
      const box = el('input', { type: 'checkbox', checked: true, 'aria-label': `show ${part.name}` });
      box.addEventListener('change', () => this.viewer.setUserHidden(i, !box.checked));
      const name = el('button', { type: 'button', class: 'part-name', title: `Isolate ${part.name}`, onclick: () => this.isolate(i, true) }, part.name);
      const row = el('li', { 'data-part': i }, box, el('span', { class: 'swatch', style: `background:${part.colour || '#888'}` }), name,
        el('span', { class: 'tri' }, `${formatNumber(part.triangles || 0)} △`));
      return { row, box, name };
    });
    panel.appendChild(el('ul', { class: 'part-list' }, this.partRows.map((r) => r.row)));
    return panel;
  }

  buildAndOrCard(plan) {
    const graph = plan.graph || { nodes: [], arcs: [] };
    const counts = plan.counts || {};
    const parts = [];
    parts.push(`${plural(graph.nodes.length, 'node')}, ${plural(graph.arcs.length, 'AND-arc')}${counts.trees !== undefined ? `, ${plural(counts.trees, 'AND-tree')}` : ''}`);
    if (plan.cost) parts.push(`chosen for ${plan.cost.prefer || 'least cost'}: ${plural(plan.cost.reorientations, 'reorientation')}, ${plural(plan.cost.subassembly_operations, 'subassembly operation')}, depth ${plan.cost.depth}`);
    const holder = el('div', { class: 'graph-scroll ao' });
    const card = this.card('AND/OR graph', 'aograph-card',
      el('p', { class: 'hint' }, parts.join('; '), '. ',
        graph.nodes.length > 60 ? 'A large graph: the chosen tree\'s first levels are open; click a node marked ▸ to open it, again to close it. ' : '',
        'Each dot is an AND-arc joining a node to its two children: solid to the moving side, dashed to the still side; the chosen sequence in blue. Click a dot to play that operation.'),
      holder);
    this.aoHolder = holder;
    if (!graph.nodes.length) holder.appendChild(el('p', { class: 'none' }, 'The graph is empty.'));
    return card;
  }

  // The graphs, drawn after the first frame of the 3-D view (they are below it).
  buildGraphs() {
    const d = this.data;
    this.cgraphHolder.appendChild(connectionGraph(d.contacts, d.parts, { onPart: (i) => this.isolate(i, true) }));
    const plan = d.plan;
    if (this.kind === 'plan' && plan && plan.graph && plan.graph.nodes.length) {
      // The chosen arcs: each step names its AND-arc (else the graph finds them by their sides).
      const arcs = this.animation.steps.map((s) => s.arc);
      const chosen = arcs.length && arcs.every((a) => Number.isInteger(a) && a >= 0 && a < plan.graph.arcs.length)
        ? new Set(arcs) : null;
      this.aograph = new AndOrGraph(this.aoHolder, plan, this.names, chosen, { onArc: (i) => this.playArc(i) });
    }
    mark('graphs');
  }

  // ----------------------------------------------------------------------------------------
  // Interaction

  hover(i, e) {
    if (i === null || i === undefined || !e) {
      this.tooltip.hidden = true;
      return;
    }
    const rect = this.viewBox.getBoundingClientRect();
    this.tooltip.textContent = this.names[i];
    this.tooltip.style.left = `${e.clientX - rect.left + 14}px`;
    this.tooltip.style.top = `${e.clientY - rect.top + 10}px`;
    this.tooltip.hidden = false;
  }

  isolate(i, toggle) {
    if (toggle && this.viewer.isolated === i) i = null;
    this.viewer.isolate(i);
  }

  updatePartList(i) {
    this.partRows.forEach((r, j) => r.row.classList.toggle('isolated', i === j));
  }

  stepBy(dir) {
    if (!this.n) return;
    if (this.mode === 'arc') {
      this.setArcParameter(dir > 0 ? 0 : 1);
      return;
    }
    const t = dir > 0 ? Math.floor(this.tau + 1e-9) + 1 : Math.ceil(this.tau - 1e-9) - 1;
    this.setTime(Math.min(this.n, Math.max(0, t)));
  }

  togglePlay() {
    if (this.playing) {
      this.pause();
      return;
    }
    if (this.mode === 'sequence' && this.tau >= this.n) this.tau = 0;
    if (this.mode === 'arc' && this.u <= 0) this.u = 1;
    this.playing = true;
    this._last = null;
    this.update();
    const tick = (now) => {
      if (!this.playing) return;
      if (this._last !== null) {
        const dt = Math.min(0.1, (now - this._last) / 1000);
        if (this.mode === 'sequence') {
          const k = Math.min(this.n - 1, Math.floor(this.tau));
          this.tau = Math.min(this.n, this.tau + dt / this.stepSeconds(this.animation.steps[k]));
          if (this.tau >= this.n) this.playing = false;
        } else {
          this.u = Math.max(0, this.u - dt / this.stepSeconds(this.arcStep));
          if (this.u <= 0) this.playing = false;
        }
        this.update();
        this.viewer.render();
      }
      this._last = now;
      if (this.playing) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    this.update();
  }

  // Seconds to play a step: longer for a twist of many turns.
  stepSeconds(step) {
    return 1.4 + Math.min(40, stepTurns(step)) * 0.12;
  }

  setTime(tau) {
    this.playing = false;
    this.mode = 'sequence';
    this.arc = null;
    if (this.aograph) this.aograph.setActiveArc(null);
    const t = Number(tau);
    this.tau = Number.isFinite(t) ? Math.min(this.n, Math.max(0, t)) : 0;
    this.update();
  }

  playArc(i) {
    const plan = this.data.plan;
    if (!plan || !plan.graph || !plan.graph.arcs[i]) return;
    const arc = plan.graph.arcs[i];
    const extra = (this.data.arc_animation && this.data.arc_animation[i]) || {};
    this.mode = 'arc';
    this.arc = i;
    this.arcStep = { motion: arc.motion, moving: arc.moving, still: arc.still, node: arc.node,
      travel: extra.travel || 0, direction: extra.direction, marker: extra.marker };
    if (this.aograph) this.aograph.setActiveArc(i);
    this.u = 1;
    this.playing = false;
    this.update();
    this.viewBox.scrollIntoView({ block: 'nearest' });
    this.togglePlay();
  }

  setArcParameter(u) {
    if (this.mode !== 'arc') return;
    this.playing = false;
    const v = Number(u);
    this.u = Number.isFinite(v) ? Math.min(1, Math.max(0, v)) : 0;
    this.update();
  }

  // ----------------------------------------------------------------------------------------
  // The scene and the panel from the state

  update() {
    const P = this.partCount;
    let highlight = [];
    let trajectory = null;
    if (this.mode === 'arc') {
      const step = this.arcStep;
      const node = new Set(this.data.plan.graph.nodes[step.node] || [...step.moving, ...step.still]);
      const moving = new Set(step.moving);
      const m = stepPlacement(step, this.u);
      for (let p = 0; p < P; ++p) {
        this.placements[p] = moving.has(p) ? m.clone() : new Matrix4();
        this.visible[p] = node.has(p);
      }
      highlight = step.moving;
      trajectory = step.marker ? markerPath(step, null) : null;
    } else {
      for (let p = 0; p < P; ++p) {
        this.placements[p] = this.animation.placement(p, this.tau);
        this.visible[p] = this.animation.visible(p, this.tau);
      }
      if (this.n && this.tau < this.n) {
        const k = Math.floor(this.tau);
        highlight = this.animation.steps[k].moving || [];
        if (this.animation.steps[k].marker) trajectory = this.animation.trajectory(k);
      }
    }
    this.viewer.setPlacements(this.placements, this.visible);
    this.viewer.setHighlight(highlight);
    this.viewer.setTrajectory(trajectory);
    this.updatePanel();
  }

  updatePanel() {
    const s = this.seq;
    if (!s) return;
    const n = this.n;
    const icon = this.playing ? 'pause' : 'play';
    if (s.play.dataset.icon !== icon) {
      s.play.innerHTML = ICONS[icon];
      s.play.dataset.icon = icon;
    }
    s.play.setAttribute('aria-label', this.playing ? 'pause' : 'play');
    if (this.mode === 'arc') {
      const step = this.arcStep;
      s.slider.max = 1000;
      s.slider.value = String(Math.round((1 - this.u) * 1000));
      s.counter.textContent = `AND-arc ${this.arc}`;
      s.mode.hidden = false;
      s.mode.querySelector('.mode-text').textContent = 'Playing one AND-arc of the graph.';
      s.notes.replaceChildren();
      s.words.textContent = `Join ${partsLabel(step.moving, this.names, 80)} to ${partsLabel(step.still, this.names, 80)} (${motionWords(step.motion)}).`;
      for (const li of s.list.children) li.classList.remove('current', 'done');
      return;
    }
    s.mode.hidden = true;
    s.slider.max = n * 1000;
    s.slider.value = String(Math.round(this.tau * 1000));
    const k = Math.min(n - 1, Math.floor(this.tau));
    const done = this.tau >= n;
    s.counter.textContent = done ? `All ${n} steps done` : `Step ${k + 1} of ${n}`;
    const step = this.animation.steps[k];
    s.notes.replaceChildren(...(done ? [] : (step.notes || []).map((t) => el('li', {}, t))));
    s.words.textContent = done ? `${this.data.title || 'The product'} is assembled.` : (step.words || '');
    Array.from(s.list.children).forEach((li, j) => {
      li.classList.toggle('current', !done && j === k);
      li.classList.toggle('done', j < k || done);
    });
    if (this._shownStep !== (done ? -1 : k)) {
      this._shownStep = done ? -1 : k;
      const li = s.list.children[k];
      if (li && !done && li.scrollIntoView && s.list.scrollHeight > s.list.clientHeight) {
        const top = li.offsetTop - s.list.offsetTop;
        if (top < s.list.scrollTop || top + li.offsetHeight > s.list.scrollTop + s.list.clientHeight) {
          s.list.scrollTop = top - s.list.clientHeight / 3;
        }
      }
    }
  }

  state() {
    return { mode: this.mode, arc: this.arc, u: this.mode === 'arc' ? this.u : null, tau: this.tau, playing: this.playing };
  }
}

function start() {
  const api = {
    ready: false,
    firstFrameMs: null,
    error: null,
    timings,
    stepCount: () => 0,
    setTime: () => {},
    time: () => 0,
    partMatrix: () => null,
    partVisible: () => false,
    playArc: () => {},
    setArcParameter: () => {},
    state: () => null,
    render: () => {},
  };
  window.graspReport = api;
  let report;
  try {
    const data = readData();
    mark('parse');
    report = new Report(data);
  } catch (e) {
    api.error = String(e && e.stack ? e.stack : e);
    document.body.appendChild(el('pre', { class: 'fatal' }, `The report could not be shown: ${e}`));
    throw e;
  }
  Object.assign(api, {
    stepCount: () => report.n,
    setTime: (tau) => report.setTime(tau),
    time: () => report.tau,
    partMatrix: (i) => (report.placements[i] ? Array.from(report.placements[i].elements) : null),
    partVisible: (i) => !!report.visible[i] && !report.viewer.parts[i].userHidden,
    playArc: (i) => report.playArc(i),
    setArcParameter: (u) => report.setArcParameter(u),
    state: () => report.state(),
    render: () => report.viewer.render(),
    report,
  });
  report.viewer.render();
  mark('render');
  // The first frame is on the screen once the browser has painted after this task: a timeout
  // queued from the next animation frame runs after that paint. Then the rest of the page (the
  // graphs below the view), and ready at the frame after.
  requestAnimationFrame(() => {
    setTimeout(() => {
      api.firstFrameMs = performance.now();
      mark('paint');
      try {
        report.buildGraphs();
      } catch (e) {
        api.error = String(e && e.stack ? e.stack : e);
        throw e;
      }
      requestAnimationFrame(() => {
        api.ready = true;
      });
    }, 0);
  });
}

// The script comes after the data and is the last element of the body: the page can be built at
// once, without waiting for the parser to finish.
if (document.getElementById('grasp-data') || document.readyState !== 'loading') start();
else document.addEventListener('DOMContentLoaded', start);
