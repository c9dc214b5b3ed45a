// The HTML report in a real browser: every bundled example's `grasp plan --html` page opened in
// headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core from build/web), its
// animation checked against the plan JSON by this file's own reading of it, an AND-arc played
// by a mouse click, and a screenshot of the crate's report compared with a stored one.
//
//   node tests/web/report_test.mjs --grasp build/bin/grasp --data data \
//        --node-modules build/web/node_modules --out /tmp/report-test \
//        --reference tests/data/report/crate.png [--update] [--only NAME]
//
// --update writes the reference screenshot instead of comparing with it. The expected placements
// are computed here from X.json's `sequence` (disassembly order; the assembly steps are its
// reverse) and the `travel`/`direction` of the page's DATA steps, with this file's own matrix and
// quaternion code (nothing imported from web/src): the rules of docs/report.md, "The animation".

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

// ------------------------------------------------------------------------------------------------
// Arguments

function parseArgs(argv) {
  const args = { update: false, only: null };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === '--update') args.update = true;
    else if (a.startsWith('--')) args[a.slice(2).replace(/-([a-z])/g, (_, c) => c.toUpperCase())] = argv[++i];
  }
  for (const k of ['grasp', 'data', 'nodeModules', 'out', 'reference']) {
    if (!args[k]) throw new Error(`report_test.mjs: --${k.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)} is required`);
  }
  return args;
}

const args = parseArgs(process.argv.slice(2));
const requireFromWeb = createRequire(path.join(path.resolve(args.nodeModules), '..', 'package.json'));
const { chromium } = requireFromWeb('playwright-core');

const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--use-gl=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-gpu-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic',
];
const VIEWPORT = { width: 1200, height: 800 };
const LOAD_TIMEOUT = 180000;

// How each example is planned: the full AND/OR graph where it is small enough to build in a
// second or two; one AND-tree (and PARTITION where generate-and-test is slow) for the others
// (README.md, the products table).
const PLAN_OPTIONS = {
  simple: [],
  crate: [],
  bearing: [],
  'bearing-angular': [],
  clevis: [],
  'transmission-11': [],
  'model-engine-12': [],
  'doorbell-17': [],
  doorbell: ['--graph', 'one'],
  'model-engine-30': ['--graph', 'one'],
  'transmission-21': ['--graph', 'one', '--method', 'partition'],
  'friction-tester': ['--graph', 'one', '--method', 'partition'],
  'model-engine-42': ['--graph', 'one', '--method', 'partition'],
};
const DEFAULT_OPTIONS = ['--graph', 'one', '--method', 'partition'];

const examples = fs.readdirSync(path.join(args.data, 'assemblies'))
  .filter((f) => f.endsWith('.grasp.json'))
  .map((f) => f.slice(0, -'.grasp.json'.length))
  .filter((name) => !args.only || name.includes(args.only))
  .sort();

// ------------------------------------------------------------------------------------------------
// Rigid motions: 4×4 matrices, column-major arrays of 16 (element (row r, column c) at 4c + r)

const identity = () => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function mul(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c) {
    for (let r = 0; r < 4; ++r) {
      let s = 0;
      for (let k = 0; k < 4; ++k) s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
  }
  return out;
}

function shift(v, s = 1) {
  const m = identity();
  m[12] = v[0] * s;
  m[13] = v[1] * s;
  m[14] = v[2] * s;
  return m;
}

function unit(v) {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
}

// From a 3×3 rotation given by rows.
function fromRows(R, t = [0, 0, 0]) {
  return [R[0][0], R[1][0], R[2][0], 0, R[0][1], R[1][1], R[2][1], 0, R[0][2], R[1][2], R[2][2], 0, t[0], t[1], t[2], 1];
}

// Rodrigues: a right-handed turn by `angle` about the unit axis a.
function turn(axis, angle) {
  const [x, y, z] = unit(axis);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const C = 1 - c;
  return fromRows([
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ]);
}

// A turn about the line through p: x -> p + R (x - p).
function turnAbout(p, axis, angle) {
  return mul(shift(p), mul(turn(axis, angle), shift(p, -1)));
}

// Quaternions as [w, x, y, z].
function qnormalise(q) {
  const n = Math.hypot(...q);
  return q.map((v) => v / n);
}

function qslerp(a, b, t) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  let bb = b;
  if (d < 0) {
    d = -d;
    bb = b.map((v) => -v);
  }
  if (d > 1 - 1e-12) return qnormalise(a.map((v, i) => v + (bb[i] - v) * t));
  const theta = Math.acos(Math.min(1, d));
  const s = Math.sin(theta);
  const wa = Math.sin((1 - t) * theta) / s;
  const wb = Math.sin(t * theta) / s;
  return a.map((v, i) => wa * v + wb * bb[i]);
}

function qmatrix(q, t) {
  const [w, x, y, z] = qnormalise(q);
  return fromRows([
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ], t);
}

function apply(m, p) {
  return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
}

// The moving side after a fraction u of its removal (docs/report.md, "One step's placement").
function placement(motion, travel, direction, u) {
  const type = motion ? motion.type : 'unspecified';
  if (type === 'translation') return shift(motion.direction, u * travel);
  if (type === 'twist') {
    const s = u * travel;
    return mul(shift(unit(motion.axis), s), turnAbout(motion.axis_point, motion.axis, (2 * Math.PI * s) / motion.pitch));
  }
  if (type === 'rotation') {
    if (u <= 0.5) return turnAbout(motion.axis_point, motion.axis, 2 * u * motion.angle);
    return mul(shift(motion.exit, (2 * u - 1) * travel), turnAbout(motion.axis_point, motion.axis, motion.angle));
  }
  if (type === 'path') {
    const poses = motion.poses || [];
    if (!poses.length) return identity();
    const t = u * poses.length;
    const i = Math.min(Math.floor(t), poses.length - 1);
    const f = t - i;
    const a = i === 0 ? { position: [0, 0, 0], quaternion: [1, 0, 0, 0] } : poses[i - 1];
    const b = poses[i];
    const pos = a.position.map((v, j) => v + (b.position[j] - v) * f);
    return qmatrix(qslerp(qnormalise(a.quaternion), qnormalise(b.quaternion), f), pos);
  }
  return shift(direction, u * travel);
}

const clamp01 = (x) => Math.min(1, Math.max(0, x));

// Where part p is at time tau, from the assembly steps (the reversed disassembly sequence).
function expectedMatrix(steps, p, tau) {
  let m = identity();
  steps.forEach((step, k) => {
    if (step.moving.includes(p)) m = mul(placement(step.motion, step.travel, step.direction, clamp01(k + 1 - tau)), m);
  });
  return m;
}

function corners(bbox) {
  const out = [];
  for (const x of [bbox.min[0], bbox.max[0]]) {
    for (const y of [bbox.min[1], bbox.max[1]]) {
      for (const z of [bbox.min[2], bbox.max[2]]) out.push([x, y, z]);
    }
  }
  return out;
}

// The largest distance between where the two motions put the corners of the assembly's box.
function discrepancy(a, b, points) {
  let worst = 0;
  for (const p of points) {
    const pa = apply(a, p);
    const pb = apply(b, p);
    worst = Math.max(worst, Math.hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]));
  }
  return worst;
}

// ------------------------------------------------------------------------------------------------
// The browser

let context;
let userDataDir;

before(async () => {
  fs.mkdirSync(args.out, { recursive: true });
  userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'grasp-report-chromium-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: VIEWPORT,
    deviceScaleFactor: 1,
    timeout: LOAD_TIMEOUT,
  });
});

after(async () => {
  if (context) await context.close();
  if (userDataDir) fs.rmSync(userDataDir, { recursive: true, force: true });
});

async function openReport(html) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  // Nothing but the file itself: any other request is a failure.
  const requests = [];
  page.on('request', (r) => {
    if (r.url() !== pathToFileURL(html).href) requests.push(r.url());
  });
  await page.goto(pathToFileURL(html).href, { timeout: LOAD_TIMEOUT });
  await page.waitForFunction(() => window.graspReport && (window.graspReport.ready || window.graspReport.error),
    null, { timeout: LOAD_TIMEOUT });
  const error = await page.evaluate(() => window.graspReport.error);
  assert.equal(error, null, `the page failed: ${error}`);
  return { page, errors, requests };
}

function runGrasp(argv) {
  execFileSync(args.grasp, argv, { stdio: ['ignore', 'ignore', 'pipe'], timeout: 600000, maxBuffer: 64 << 20 });
}

function firstSteps(steps, partCount) {
  const first = new Array(partCount).fill(-1);
  steps.forEach((step, k) => {
    for (const p of [...step.moving, ...step.still]) if (first[p] === -1) first[p] = k;
  });
  return first;
}

// Opens a plan's report and checks it against the plan JSON: every part's placement and
// visibility at u = 1, ½ and 0 of every step, then an AND-arc played by a click.
async function checkReport(name, html, plan) {
  const { page, errors, requests } = await openReport(html);
  try {
    const data = await page.evaluate(() => {
      const d = JSON.parse(document.getElementById('grasp-data').textContent);
      return {
        kind: d.kind,
        bbox: d.bbox,
        partCount: d.parts.length,
        steps: ((d.animation && d.animation.steps) || []).map((s) => ({ travel: s.travel, direction: s.direction })),
        firstStep: (d.animation && d.animation.first_step) || [],
      };
    });
    assert.equal(data.kind, 'plan');
    const P = plan.parts.length;
    assert.equal(data.partCount, P, 'DATA has every part');
    const n = plan.sequence.length;
    assert.equal(await page.evaluate(() => window.graspReport.stepCount()), n, 'one step per operation');
    assert.equal(data.steps.length, n);
    // Assembly order: the disassembly sequence reversed, with the page's travel and direction.
    const steps = plan.sequence.slice().reverse().map((op, k) => ({
      moving: op.moving, still: op.still, motion: op.motion, travel: data.steps[k].travel, direction: data.steps[k].direction,
    }));
    for (const s of steps) assert.ok(Number.isFinite(s.travel) && s.travel >= 0, 'a travel for every step');
    const first = firstSteps(steps, P);
    if (n) assert.deepEqual(data.firstStep, first, 'first_step: the first step that involves each part');

    const diag = Math.hypot(...[0, 1, 2].map((i) => data.bbox.max[i] - data.bbox.min[i]));
    const tol = 1e-6 * diag;
    const points = corners(data.bbox);
    const taus = [];
    for (let k = 0; k < n; ++k) for (const u of [1, 0.5, 0]) taus.push(k + 1 - u);
    if (!n) taus.push(0);
    const shown = await page.evaluate(({ taus: ts, P: count }) => ts.map((t) => {
      window.graspReport.setTime(t);
      const r = window.graspReport;
      return {
        tau: r.time(),
        matrices: Array.from({ length: count }, (_, p) => r.partMatrix(p)),
        visible: Array.from({ length: count }, (_, p) => r.partVisible(p)),
      };
    }), { taus, P });
    let worst = 0;
    shown.forEach((s, j) => {
      const tau = taus[j];
      assert.ok(Math.abs(s.tau - tau) < 1e-12, `time() after setTime(${tau})`);
      for (let p = 0; p < P; ++p) {
        const expected = expectedMatrix(steps, p, tau);
        assert.equal(s.matrices[p].length, 16);
        const d = discrepancy(s.matrices[p], expected, points);
        worst = Math.max(worst, d);
        assert.ok(d <= tol, `${plan.parts[p]} at tau ${tau}: off by ${d} (tolerance ${tol})`);
        const visible = first[p] === -1 || tau >= first[p];
        assert.equal(s.visible[p], visible, `${plan.parts[p]} at tau ${tau}: visible`);
      }
    });

    // An AND-arc, played by a click on its dot.
    const arcs = plan.graph.arcs;
    if (arcs.length) {
      const candidates = await page.evaluate(() => Array.from(document.querySelectorAll('[data-arc]')).map((e) => ({
        arc: Number(e.getAttribute('data-arc')), chosen: e.classList.contains('chosen'),
      })));
      assert.ok(candidates.length > 0, 'the AND/OR graph shows AND-arc dots');
      // Prefer an arc of the chosen sequence with a screw or a turn, then any chosen, then any.
      const interesting = (c) => ['twist', 'rotation', 'path'].includes((arcs[c.arc].motion || {}).type);
      const pick = candidates.find((c) => c.chosen && interesting(c)) || candidates.find((c) => c.chosen) || candidates[0];
      const i = pick.arc;
      await page.click(`[data-arc="${i}"]`, { timeout: 30000 });
      const state = await page.evaluate(() => window.graspReport.state());
      assert.equal(state.mode, 'arc', 'a click on an AND-arc plays it');
      assert.equal(state.arc, i);
      const arcData = await page.evaluate((k) => {
        const d = JSON.parse(document.getElementById('grasp-data').textContent);
        return d.arc_animation[k];
      }, i);
      const arc = arcs[i];
      const got = await page.evaluate(({ count }) => {
        window.graspReport.setArcParameter(0.5);
        const r = window.graspReport;
        return {
          state: r.state(),
          matrices: Array.from({ length: count }, (_, p) => r.partMatrix(p)),
          visible: Array.from({ length: count }, (_, p) => r.partVisible(p)),
        };
      }, { count: P });
      assert.equal(got.state.mode, 'arc');
      assert.ok(Math.abs(got.state.u - 0.5) < 1e-12);
      assert.equal(got.state.playing, false, 'setArcParameter pauses');
      const moving = placement(arc.motion, arcData.travel, arcData.direction, 0.5);
      const node = new Set(plan.graph.nodes[arc.node]);
      for (let p = 0; p < P; ++p) {
        assert.equal(got.visible[p], node.has(p), `arc ${i}: ${plan.parts[p]} shown only when in the node`);
        if (!node.has(p)) continue;
        const expected = arc.moving.includes(p) ? moving : identity();
        const d = discrepancy(got.matrices[p], expected, points);
        assert.ok(d <= tol, `arc ${i}: ${plan.parts[p]} off by ${d}`);
      }
      await page.evaluate(() => window.graspReport.setTime(0));
      assert.equal((await page.evaluate(() => window.graspReport.state())).mode, 'sequence');
    }
    assert.deepEqual(errors, [], 'no errors on the page');
    assert.deepEqual(requests, [], 'the page loads nothing else');
    console.log(`# ${name}: ${n} steps, ${P} parts, ${arcs.length} AND-arcs; worst placement error ${worst.toExponential(2)} (tolerance ${tol.toExponential(2)})`);
  } finally {
    await page.close();
  }
}

for (const name of examples) {
  test(`${name}: the animation follows the plan`, { timeout: 900000 }, async () => {
    const input = path.join(args.data, 'assemblies', `${name}.grasp.json`);
    const html = path.join(args.out, `${name}.html`);
    const json = path.join(args.out, `${name}.json`);
    runGrasp(['plan', input, '--html', html, '--json', json, '--quiet', ...(PLAN_OPTIONS[name] || DEFAULT_OPTIONS)]);
    await checkReport(name, html, JSON.parse(fs.readFileSync(json, 'utf8')));
  });
}

// The bundled examples plan translations and twists only. The crate's page with its four steps'
// motions replaced (in DATA's steps and in the plan's sequence alike) by a rotation, a path, an
// unspecified motion and a left-handed twist checks the viewer's other rules.
if (!args.only || 'crate'.includes(args.only)) {
  test('crate with a rotation, a path, an unspecified motion and a left-hand twist', { timeout: 300000 }, async () => {
    const html = path.join(args.out, 'crate-motions.html');
    const base = path.join(args.out, 'crate-motions-base.html');
    runGrasp(['plan', path.join(args.data, 'assemblies', 'crate.grasp.json'), '--html', base, '--quiet']);
    const page = fs.readFileSync(base, 'utf8');
    const open = '<script type="application/json" id="grasp-data">';
    const start = page.indexOf(open) + open.length;
    const end = page.indexOf('</script>', start);
    assert.ok(start >= open.length && end > start, 'the report holds its data');
    const data = JSON.parse(page.slice(start, end));
    const n = data.animation.steps.length;
    assert.equal(n, 4);
    const h = (a) => [Math.cos(a / 2), Math.sin(a / 2)];
    const motions = [
      { type: 'rotation', axis_point: [50, 30, 30], axis: [0, 0, 1], angle: 1.1, exit: [-1, 0, 0] },
      { type: 'path', poses: [
        { position: [0, 0, 20], quaternion: [1, 0, 0, 0] },
        { position: [-30, 0, 40], quaternion: [h(0.8)[0], 0, h(0.8)[1], 0] },
        { position: [-60, 10, 40], quaternion: [h(1.8)[0], 0.6 * h(1.8)[1], 0, 0.8 * h(1.8)[1]] },
      ] },
      { type: 'unspecified' },
      { type: 'twist', axis_point: [0, 45, 5], axis: [-1, 0, 0], pitch: -2 },
    ];
    motions.forEach((m, k) => {
      data.animation.steps[k].motion = m;
      data.plan.sequence[n - 1 - k].motion = m;
    });
    const text = JSON.stringify(data).replace(/<\//g, '<\\/');
    fs.writeFileSync(html, page.slice(0, start) + text + page.slice(end));
    await checkReport('crate (other motions)', html, data.plan);
  });
}

if (!args.only || 'crate'.includes(args.only)) {
  test('crate: the contacts report shows the parts and the connection graph', { timeout: 300000 }, async () => {
    const html = path.join(args.out, 'crate-contacts.html');
    runGrasp(['contacts', path.join(args.data, 'assemblies', 'crate.grasp.json'), '--html', html, '--quiet']);
    const { page, errors } = await openReport(html);
    try {
      const r = await page.evaluate(() => ({
        kind: JSON.parse(document.getElementById('grasp-data').textContent).kind,
        steps: window.graspReport.stepCount(),
        visible: [0, 1, 2, 3, 4].map((p) => window.graspReport.partVisible(p)),
        links: document.querySelectorAll('svg.cgraph [data-link]').length,
        arcs: document.querySelectorAll('[data-arc]').length,
      }));
      assert.equal(r.kind, 'contacts');
      assert.equal(r.steps, 0);
      assert.deepEqual(r.visible, [true, true, true, true, true]);
      assert.equal(r.links, 6, 'the crate has 6 links');
      assert.equal(r.arcs, 0);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });

  test('crate: the report looks as it did', { timeout: 300000 }, async () => {
    const html = path.join(args.out, 'crate.html');
    if (!fs.existsSync(html)) {
      runGrasp(['plan', path.join(args.data, 'assemblies', 'crate.grasp.json'), '--html', html, '--quiet']);
    }
    const { page, errors } = await openReport(html);
    let png;
    try {
      await page.evaluate(() => {
        const r = window.graspReport;
        r.setTime(r.stepCount());
        r.render();
      });
      png = await page.screenshot({ type: 'png' });
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
    const actual = path.join(args.out, 'crate.png');
    fs.writeFileSync(actual, png);
    if (args.update) {
      fs.mkdirSync(path.dirname(args.reference), { recursive: true });
      fs.writeFileSync(args.reference, png);
      console.log(`# wrote ${args.reference}`);
      return;
    }
    assert.ok(fs.existsSync(args.reference), `no reference ${args.reference}: run with --update`);
    const reference = fs.readFileSync(args.reference);
    const cmp = await context.newPage();
    try {
      const result = await cmp.evaluate(async ({ a, b }) => {
        const load = (src) => new Promise((resolve, reject) => {
          const img = new Image();
          img.onload = () => resolve(img);
          img.onerror = () => reject(new Error('cannot decode a PNG'));
          img.src = src;
        });
        const pixels = (img) => {
          const c = document.createElement('canvas');
          c.width = img.naturalWidth;
          c.height = img.naturalHeight;
          const g = c.getContext('2d');
          g.drawImage(img, 0, 0);
          return g.getImageData(0, 0, c.width, c.height);
        };
        const [ia, ib] = await Promise.all([load(a), load(b)]);
        if (ia.naturalWidth !== ib.naturalWidth || ia.naturalHeight !== ib.naturalHeight) {
          return { size: [ia.naturalWidth, ia.naturalHeight, ib.naturalWidth, ib.naturalHeight] };
        }
        const pa = pixels(ia).data;
        const pb = pixels(ib).data;
        let differing = 0;
        for (let i = 0; i < pa.length; i += 4) {
          if (Math.abs(pa[i] - pb[i]) > 24 || Math.abs(pa[i + 1] - pb[i + 1]) > 24 || Math.abs(pa[i + 2] - pb[i + 2]) > 24
              || Math.abs(pa[i + 3] - pb[i + 3]) > 24) differing += 1;
        }
        return { differing, total: pa.length / 4 };
      }, { a: `data:image/png;base64,${png.toString('base64')}`, b: `data:image/png;base64,${reference.toString('base64')}` });
      assert.ok(!result.size, `the screenshot is ${result.size && result.size.slice(0, 2).join('×')}, the reference ${result.size && result.size.slice(2).join('×')}`);
      const share = result.differing / result.total;
      console.log(`# crate screenshot: ${result.differing} of ${result.total} pixels differ (${(100 * share).toFixed(3)} %)`);
      assert.ok(share <= 0.01, `${(100 * share).toFixed(2)} % of the pixels differ from ${args.reference} (at most 1 %); the page is ${actual}`);
    } finally {
      await cmp.close();
    }
  });
}
