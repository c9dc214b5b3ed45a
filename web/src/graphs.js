// The two graphs as SVG: the connection graph (parts and their contacts) and the AND/OR graph
// (fig. 2.13 of the thesis: nodes as boxes of parts, each AND-arc a dot joining a node to its
// two children). Both layouts are deterministic: the same DATA draws the same picture.

const SVG = 'http://www.w3.org/2000/svg';

export function svg(tag, attrs, ...children) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v !== undefined && v !== null) e.setAttribute(k, String(v));
  }
  for (const c of children) {
    if (c === null || c === undefined) continue;
    e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  }
  return e;
}

function title(text) {
  return svg('title', {}, text);
}

const round = (x) => Math.round(x * 10) / 10;

// ---------------------------------------------------------------------------------------------
// Connection graph

export function contactTypes(link) {
  const types = [];
  for (const c of link.contacts || []) if (!types.includes(c.type)) types.push(c.type);
  return types;
}

// A force layout (Fruchterman–Reingold) from the parts on a circle: no randomness.
function layoutCircleForce(n, edges, width, height) {
  const pos = [];
  for (let i = 0; i < n; ++i) {
    const a = (2 * Math.PI * i) / n - Math.PI / 2;
    pos.push([Math.cos(a), Math.sin(a)]);
  }
  if (n <= 3) return pos;
  const k = Math.sqrt(4 / n);
  const iterations = 250;
  for (let it = 0; it < iterations; ++it) {
    const t = 0.1 * (1 - it / iterations) + 0.002;
    const disp = pos.map(() => [0, 0]);
    for (let i = 0; i < n; ++i) {
      for (let j = i + 1; j < n; ++j) {
        let dx = pos[i][0] - pos[j][0];
        let dy = pos[i][1] - pos[j][1];
        let d = Math.hypot(dx, dy);
        if (d < 1e-6) {
          dx = 1e-3 * (i - j);
          dy = 1e-3;
          d = Math.hypot(dx, dy);
        }
        const f = (k * k) / d;
        disp[i][0] += (dx / d) * f;
        disp[i][1] += (dy / d) * f;
        disp[j][0] -= (dx / d) * f;
        disp[j][1] -= (dy / d) * f;
      }
    }
    for (const [a, b] of edges) {
      const dx = pos[a][0] - pos[b][0];
      const dy = pos[a][1] - pos[b][1];
      const d = Math.max(Math.hypot(dx, dy), 1e-6);
      const f = (d * d) / k;
      disp[a][0] -= (dx / d) * f;
      disp[a][1] -= (dy / d) * f;
      disp[b][0] += (dx / d) * f;
      disp[b][1] += (dy / d) * f;
    }
    for (let i = 0; i < n; ++i) {
      // A weak pull to the centre keeps separate islands in the picture.
      disp[i][0] -= pos[i][0] * 0.05 * k;
      disp[i][1] -= pos[i][1] * 0.05 * k;
      const d = Math.hypot(disp[i][0], disp[i][1]);
      if (d > 0) {
        const s = Math.min(d, t) / d;
        pos[i][0] += disp[i][0] * s;
        pos[i][1] += disp[i][1] * s;
      }
    }
  }
  return pos;
}

// contacts: the `grasp contacts --json` document; parts: DATA.parts (names, colours).
export function connectionGraph(contacts, parts, events) {
  const names = (contacts && contacts.parts) || parts.map((p) => p.name);
  const links = (contacts && contacts.links) || [];
  const n = names.length;
  let width = Math.max(420, Math.min(980, 160 + n * 26));
  let height = Math.max(320, Math.min(760, 120 + n * 20));
  const margin = 70;
  const edges = links.map((l) => l.parts);
  const raw = layoutCircleForce(n, edges, width, height);
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (const [x, y] of raw) {
    minX = Math.min(minX, x); maxX = Math.max(maxX, x);
    minY = Math.min(minY, y); maxY = Math.max(maxY, y);
  }
  const sx = maxX > minX ? (width - 2 * margin) / (maxX - minX) : 1;
  const sy = maxY > minY ? (height - 2 * margin) / (maxY - minY) : 1;
  const pos = raw.map(([x, y]) => [
    round(maxX > minX ? margin + (x - minX) * sx : width / 2),
    round(maxY > minY ? margin + (y - minY) * sy : height / 2),
  ]);

  // Names must not overlap: push apart the boxes of node and label that do (a few sweeps), then
  // fit the picture around them.
  const boxW = names.map((nm) => Math.max(28, nm.length * 6.8 + 10));
  const boxH = 30;
  for (let it = 0; it < 300; ++it) {
    let moved = false;
    for (let i = 0; i < n; ++i) {
      for (let j = i + 1; j < n; ++j) {
        const dx = pos[j][0] - pos[i][0];
        const dy = pos[j][1] - pos[i][1];
        const ox = (boxW[i] + boxW[j]) / 2 + 4 - Math.abs(dx);
        const oy = boxH - Math.abs(dy);
        if (ox <= 0 || oy <= 0) continue;
        moved = true;
        if (ox < oy * 2.5) {
          const sx2 = (dx > 0 || (dx === 0 && i < j) ? 1 : -1) * (ox / 2 + 0.5);
          pos[i][0] -= sx2;
          pos[j][0] += sx2;
        } else {
          const sy2 = (dy > 0 || (dy === 0 && i < j) ? 1 : -1) * (oy / 2 + 0.5);
          pos[i][1] -= sy2;
          pos[j][1] += sy2;
        }
      }
    }
    if (!moved) break;
  }
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  pos.forEach(([x, y], i) => {
    x0 = Math.min(x0, x - boxW[i] / 2); x1 = Math.max(x1, x + boxW[i] / 2);
    y0 = Math.min(y0, y - 24); y1 = Math.max(y1, y + 10);
  });
  const pad = 16;
  for (const p of pos) {
    p[0] = round(p[0] - x0 + pad);
    p[1] = round(p[1] - y0 + pad);
  }
  width = Math.ceil(Math.max(x1 - x0 + 2 * pad, 200));
  height = Math.ceil(Math.max(y1 - y0 + 2 * pad, 120));

  const root = svg('svg', { class: 'cgraph', width, height, viewBox: `0 0 ${width} ${height}`, role: 'img' });
  root.appendChild(title(`Connection graph: ${n} parts, ${links.length} links`));
  const showLabels = links.length <= 40;
  const edgeLayer = svg('g', { class: 'edges' });
  const labelLayer = svg('g', { class: 'edge-labels' });
  const nodeLayer = svg('g', { class: 'nodes' });
  root.append(edgeLayer, labelLayer, nodeLayer);
  links.forEach((link, li) => {
    const [a, b] = link.parts;
    const types = contactTypes(link).join(', ');
    const cls = contactTypes(link).every((t) => t === 'clearance' || t === 'interference')
      ? `edge ${contactTypes(link)[0] || ''}` : 'edge';
    const line = svg('line', {
      class: cls, x1: pos[a][0], y1: pos[a][1], x2: pos[b][0], y2: pos[b][1], 'data-link': li,
    }, title(`${names[a]} – ${names[b]}: ${types}; ${link.constraints} constraints`));
    edgeLayer.appendChild(line);
    if (showLabels) {
      labelLayer.appendChild(svg('text', {
        class: 'edge-label', x: round((pos[a][0] + pos[b][0]) / 2), y: round((pos[a][1] + pos[b][1]) / 2 + 3.5),
        'text-anchor': 'middle',
      }, types));
    }
  });
  names.forEach((name, i) => {
    const colour = (parts[i] && parts[i].colour) || '#888';
    const g = svg('g', { class: 'cnode', 'data-part': i, transform: `translate(${pos[i][0]},${pos[i][1]})` },
      title(`${name} (part ${i})`),
      svg('circle', { r: 7, fill: colour }),
      svg('text', { class: 'node-label', x: 0, y: -11, 'text-anchor': 'middle' }, name));
    g.addEventListener('click', () => events && events.onPart && events.onPart(i));
    nodeLayer.appendChild(g);
  });
  return root;
}

// ---------------------------------------------------------------------------------------------
// AND/OR graph

// A part set's key: its indices in increasing order (as the plan JSON writes them).
function keyOf(parts) {
  for (let i = 1; i < parts.length; ++i) {
    if (parts[i - 1] > parts[i]) return [...parts].sort((a, b) => a - b).join(',');
  }
  return parts.join(',');
}

export function sameSet(a, b) {
  return keyOf(a) === keyOf(b);
}

// The arcs of the chosen sequence: for each operation, the arc with its moving and still sides.
export function sequenceArcs(plan) {
  const arcs = (plan && plan.graph && plan.graph.arcs) || [];
  const index = new Map();
  arcs.forEach((arc, i) => {
    const k = `${keyOf(arc.moving)}|${keyOf(arc.still)}`;
    if (!index.has(k)) index.set(k, i);
  });
  const out = new Set();
  for (const op of (plan && plan.sequence) || []) {
    const i = index.get(`${keyOf(op.moving)}|${keyOf(op.still)}`);
    if (i !== undefined) out.add(i);
  }
  return out;
}

// A set of parts by name when that is short (at most `budget` characters), else "n parts".
export function partsLabel(parts, names, budget = 26) {
  const text = parts.map((p) => names[p]).join(', ');
  if (parts.length <= 1 || text.length <= budget) return text;
  return `${parts.length} parts`;
}

const FULL_LIMIT = 60; // nodes: all of the graph below, expand on click above
const OPEN_LEVELS = 2; // levels of the chosen tree open at first in a large graph
const ARCS_PER_NODE = 16; // shown under an expanded node of a large graph (the chosen ones too)

export class AndOrGraph {
  // plan: the plan JSON; names: part names; chosen: the arcs of the chosen sequence (a Set, or
  // null to find them); events: {onArc(i), onNode(i)}
  constructor(container, plan, names, chosen, events) {
    this.container = container;
    this.plan = plan;
    this.names = names;
    this.events = events || {};
    this.nodes = plan.graph.nodes;
    this.arcs = plan.graph.arcs;
    this.nodeIndex = new Map();
    this.nodes.forEach((parts, i) => {
      const k = keyOf(parts);
      if (!this.nodeIndex.has(k)) this.nodeIndex.set(k, i);
    });
    this.arcsOf = this.nodes.map(() => []);
    this.arcs.forEach((arc, i) => {
      if (this.arcsOf[arc.node]) this.arcsOf[arc.node].push(i);
    });
    this._children = new Map();
    this.chosen = chosen || sequenceArcs(plan);
    this.full = this.nodes.length <= FULL_LIMIT;
    // A large graph opens the root and the chosen tree's first levels.
    this.expanded = new Set(this.nodes.length ? [0] : []);
    if (!this.full && this.nodes.length) {
      let front = [0];
      for (let d = 0; d < OPEN_LEVELS && front.length; ++d) {
        const next = [];
        for (const v of front) {
          this.expanded.add(v);
          for (const a of this.arcsOf[v]) {
            if (!this.chosen.has(a)) continue;
            for (const c of this.children(a)) if (c >= 0 && !this.expanded.has(c)) next.push(c);
          }
        }
        front = next;
      }
    }
    this.activeArc = null;
    this.draw();
  }

  // The two child nodes of arc a (moving, still), -1 where the side is not a node; found when
  // first needed (a large graph shows a few of its arcs).
  children(a) {
    let c = this._children.get(a);
    if (!c) {
      const arc = this.arcs[a];
      const m = this.nodeIndex.get(keyOf(arc.moving));
      const st = this.nodeIndex.get(keyOf(arc.still));
      c = [m === undefined ? -1 : m, st === undefined ? -1 : st];
      this._children.set(a, c);
    }
    return c;
  }

  // The nodes and arcs shown: all of them, or those reached from the root through expanded nodes.
  _visible() {
    if (this.full) {
      return {
        nodes: this.nodes.map((_, i) => i),
        arcs: this.arcs.map((_, i) => i),
        hidden: new Map(),
      };
    }
    const nodes = [];
    const seen = new Set();
    const arcs = [];
    const hidden = new Map(); // node -> arcs not shown
    const queue = this.nodes.length ? [0] : [];
    seen.add(0);
    while (queue.length) {
      const v = queue.shift();
      nodes.push(v);
      if (!this.expanded.has(v)) continue;
      const all = this.arcsOf[v];
      let shown = all.filter((a) => this.chosen.has(a));
      const limit = Math.max(ARCS_PER_NODE, shown.length);
      for (const a of all) {
        if (shown.length >= limit) break;
        if (!this.chosen.has(a)) shown.push(a);
      }
      shown = shown.sort((a, b) => a - b);
      if (all.length > shown.length) hidden.set(v, all.length - shown.length);
      for (const a of shown) {
        arcs.push(a);
        for (const c of this.children(a)) {
          if (c >= 0 && !seen.has(c)) {
            seen.add(c);
            queue.push(c);
          }
        }
      }
    }
    return { nodes, arcs, hidden };
  }

  toggle(node) {
    if (this.full) return;
    if (this.expanded.has(node)) this.expanded.delete(node);
    else this.expanded.add(node);
    this.draw();
  }

  setActiveArc(i) {
    this.activeArc = i;
    for (const e of this.container.querySelectorAll('[data-arc]')) {
      e.classList.toggle('active', Number(e.getAttribute('data-arc')) === i);
    }
  }

  draw() {
    const { nodes, arcs, hidden } = this._visible();
    const names = this.names;
    // Levels: the longest path from the root over the arcs shown, so that every arc goes down
    // and a tree is drawn as one. A child is smaller than its parent: by decreasing size, every
    // parent's level is final before its children's.
    const level = new Map(nodes.map((v) => [v, 0]));
    const arcsFrom = new Map();
    for (const a of arcs) {
      const v = this.arcs[a].node;
      if (!arcsFrom.has(v)) arcsFrom.set(v, []);
      arcsFrom.get(v).push(a);
    }
    const bySize = [...nodes].sort((p, q) => this.nodes[q].length - this.nodes[p].length || p - q);
    for (const v of bySize) {
      for (const a of arcsFrom.get(v) || []) {
        for (const c of this.children(a)) {
          if (c >= 0 && level.has(c)) level.set(c, Math.max(level.get(c), level.get(v) + 1));
        }
      }
    }
    const depth = Math.max(0, ...level.values());
    const rows = Array.from({ length: depth + 1 }, () => []);
    for (const v of nodes) rows[level.get(v)].push(v);

    const label = (v) => {
      const more = hidden.get(v);
      const base = partsLabel(this.nodes[v], names);
      if (!this.full && !this.expanded.has(v) && this.arcsOf[v].length) return `${base} ▸`;
      return more ? `${base} (+${more} arcs)` : base;
    };
    const boxW = (v) => Math.min(190, Math.max(44, 7 * label(v).length + 16));
    const boxH = 22;
    const rowGap = 74;
    const gap = 14;
    const margin = 20;

    // Parents of each node among the shown arcs, for the ordering within a row.
    const parents = new Map();
    for (const a of arcs) {
      for (const c of this.children(a)) {
        if (c < 0) continue;
        if (!parents.has(c)) parents.set(c, []);
        parents.get(c).push(this.arcs[a].node);
      }
    }
    const x = new Map();
    const place = () => {
      let widest = 0;
      const widths = rows.map((row) => row.reduce((s, v) => s + boxW(v), 0) + gap * Math.max(0, row.length - 1));
      widest = Math.max(...widths, 0);
      rows.forEach((row, r) => {
        let cx = margin + (widest - widths[r]) / 2;
        for (const v of row) {
          const w = boxW(v);
          x.set(v, cx + w / 2);
          cx += w + gap;
        }
      });
      return widest;
    };
    place();
    // Two sweeps of barycentres, top down: children under their parents.
    for (let sweep = 0; sweep < 2; ++sweep) {
      for (let r = 1; r < rows.length; ++r) {
        const bary = new Map();
        rows[r].forEach((v, i) => {
          const ps = parents.get(v) || [];
          bary.set(v, ps.length ? ps.reduce((s, p) => s + x.get(p), 0) / ps.length : i * 1e-3);
        });
        rows[r].sort((a, b) => bary.get(a) - bary.get(b) || a - b);
      }
      place();
    }
    const widest = place();
    const width = Math.ceil(widest + 2 * margin);
    const height = Math.ceil(margin * 2 + Math.max(0, rows.length - 1) * rowGap + boxH + 8);
    const y = new Map();
    rows.forEach((row, r) => row.forEach((v) => y.set(v, margin + r * rowGap)));

    const root = svg('svg', { class: 'aograph', width, height, viewBox: `0 0 ${width} ${height}` });
    const lineLayer = svg('g', { class: 'ao-lines' });
    const nodeLayer = svg('g', { class: 'ao-nodes' });
    const dotLayer = svg('g', { class: 'ao-dots' });
    root.append(lineLayer, nodeLayer, dotLayer);

    // Dots under each parent, ordered by where their children are, so that lines do not cross.
    const byParent = new Map();
    for (const a of arcs) {
      const v = this.arcs[a].node;
      if (!byParent.has(v)) byParent.set(v, []);
      byParent.get(v).push(a);
    }
    const childX = (a) => {
      const cs = this.children(a).filter((c) => c >= 0 && x.has(c));
      return cs.length ? cs.reduce((s, c) => s + x.get(c), 0) / cs.length : x.get(this.arcs[a].node);
    };
    for (const [v, list] of byParent) {
      list.sort((a, b) => childX(a) - childX(b) || a - b);
      const w = boxW(v);
      const px = x.get(v);
      const py = y.get(v) + boxH;
      list.forEach((a, j) => {
        const spread = px - w / 2 + ((j + 1) * w) / (list.length + 1);
        const cx = childX(a);
        const dx = round(spread + (cx - spread) * 0.18);
        const dy = round(py + 16);
        const chosen = this.chosen.has(a);
        const cls = chosen ? ' chosen' : '';
        lineLayer.appendChild(svg('line', { class: `ao-stem${cls}`, x1: round(spread), y1: round(py), x2: dx, y2: dy }));
        const [mc, sc] = this.children(a);
        if (mc >= 0 && x.has(mc)) {
          lineLayer.appendChild(svg('line', { class: `ao-moving${cls}`, x1: dx, y1: dy, x2: round(x.get(mc)), y2: round(y.get(mc)) }));
        }
        if (sc >= 0 && x.has(sc)) {
          lineLayer.appendChild(svg('line', { class: `ao-still${cls}`, x1: dx, y1: dy, x2: round(x.get(sc)), y2: round(y.get(sc)) }));
        }
        const arc = this.arcs[a];
        const motion = arc.motion ? arc.motion.type : 'unspecified';
        const dot = svg('circle', {
          class: `ao-dot${cls}${this.activeArc === a ? ' active' : ''}`, cx: dx, cy: dy, r: chosen ? 5.5 : 4.5, 'data-arc': a,
        }, title(`AND-arc ${a}: ${partsLabel(arc.moving, names, 60)} leaves ${partsLabel(arc.still, names, 60)} (${motion})${chosen ? ', in the chosen sequence' : ''}. Click to play.`));
        dot.addEventListener('click', (e) => {
          e.stopPropagation();
          if (this.events.onArc) this.events.onArc(a);
        });
        dotLayer.appendChild(dot);
      });
    }

    const chosenNodes = new Set();
    for (const a of this.chosen) for (const c of this.children(a)) chosenNodes.add(c);
    for (const v of nodes) {
      const w = boxW(v);
      const onChosen = v === 0 || chosenNodes.has(v);
      const expandable = !this.full && this.arcsOf[v].length > 0;
      const g = svg('g', {
        class: `ao-node${onChosen ? ' chosen' : ''}${expandable ? ' expandable' : ''}`,
        'data-node': v,
        transform: `translate(${round(x.get(v) - w / 2)},${round(y.get(v))})`,
      },
      title(`Node ${v}: ${this.nodes[v].map((p) => names[p]).join(', ')}${expandable ? (this.expanded.has(v) ? ' (click to collapse)' : ' (click to expand)') : ''}`),
      svg('rect', { width: w, height: boxH, rx: 4 }),
      svg('text', { x: w / 2, y: 15, 'text-anchor': 'middle' }, label(v)));
      g.addEventListener('click', () => {
        if (expandable) this.toggle(v);
        if (this.events.onNode) this.events.onNode(v);
      });
      nodeLayer.appendChild(g);
    }

    this.container.replaceChildren(root);
  }
}
