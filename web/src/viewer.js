// The 3-D view: the parts as flat-shaded meshes in their DATA colours, orbit/pan/zoom, hover
// names, click to isolate, section plane, exploded view, the current step's trajectory.

import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  DoubleSide,
  Float32BufferAttribute,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshPhongMaterial,
  PerspectiveCamera,
  Plane,
  Quaternion,
  Raycaster,
  Scene,
  SRGBColorSpace,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

function decodeBase64(text) {
  if (!text) return new Uint8Array(0);
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

const littleEndian = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

function uint16s(bytes) {
  const n = bytes.length >> 1;
  if (littleEndian && bytes.byteOffset % 2 === 0) return new Uint16Array(bytes.buffer, bytes.byteOffset, n);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = new Uint16Array(n);
  for (let i = 0; i < n; ++i) out[i] = view.getUint16(2 * i, true);
  return out;
}

function uint32s(bytes) {
  const n = bytes.length >> 2;
  if (littleEndian && bytes.byteOffset % 4 === 0) return new Uint32Array(bytes.buffer, bytes.byteOffset, n);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = new Uint32Array(n);
  for (let i = 0; i < n; ++i) out[i] = view.getUint32(4 * i, true);
  return out;
}

// The feature edges of an indexed mesh whose equal vertices share one index: the edges of one
// triangle only, and those between faces turned by more than `degrees`. Returns corner pairs
// (an index buffer for LineSegments on the mesh's own positions).
export function featureEdges(geometry, degrees) {
  const pos = geometry.getAttribute('position').array;
  const index = geometry.getIndex().array;
  const nv = pos.length / 3;
  const cosLimit = Math.cos((degrees * Math.PI) / 180);
  const triangles = index.length / 3;
  const normals = new Float32Array(triangles * 3);
  const first = new Map(); // edge key -> the first triangle on it
  const out = [];
  for (let t = 0; t < triangles; ++t) {
    const a = index[3 * t], b = index[3 * t + 1], c = index[3 * t + 2];
    const ux = pos[3 * b] - pos[3 * a], uy = pos[3 * b + 1] - pos[3 * a + 1], uz = pos[3 * b + 2] - pos[3 * a + 2];
    const vx = pos[3 * c] - pos[3 * a], vy = pos[3 * c + 1] - pos[3 * a + 1], vz = pos[3 * c + 2] - pos[3 * a + 2];
    let nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const len = Math.hypot(nx, ny, nz);
    if (len > 0) {
      nx /= len; ny /= len; nz /= len;
    }
    normals[3 * t] = nx; normals[3 * t + 1] = ny; normals[3 * t + 2] = nz;
    for (let e = 0; e < 3; ++e) {
      const p = index[3 * t + e];
      const q = index[3 * t + ((e + 1) % 3)];
      if (p === q) continue;
      const key = p < q ? p * nv + q : q * nv + p;
      const other = first.get(key);
      if (other === undefined) {
        first.set(key, t);
        continue;
      }
      first.delete(key);
      const dot = nx * normals[3 * other] + ny * normals[3 * other + 1] + nz * normals[3 * other + 2];
      if (dot < cosLimit) out.push(p, q);
    }
  }
  for (const key of first.keys()) out.push(Math.floor(key / nv), key % nv);
  return nv > 65535 ? new Uint32Array(out) : new Uint16Array(out);
}

// A part's mesh in world coordinates at the assembled pose: position = origin + q * step.
export function partGeometry(part, quantisation) {
  const q = uint16s(decodeBase64(part.positions));
  const origin = quantisation.origin;
  const step = quantisation.step;
  const positions = new Float32Array(q.length);
  for (let i = 0; i < q.length; i += 3) {
    positions[i] = origin[0] + q[i] * step[0];
    positions[i + 1] = origin[1] + q[i + 1] * step[1];
    positions[i + 2] = origin[2] + q[i + 2] * step[2];
  }
  const bytes = decodeBase64(part.indices);
  const indices = part.index_bytes === 4 ? uint32s(bytes) : uint16s(bytes);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setIndex(new BufferAttribute(indices, 1));
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
  return geometry;
}

const HIGHLIGHT = new Color('#e8590c'); // the moving side's edges
const EDGE_LIMIT = 400000; // triangles in all: above, no feature edges (their cost at load)

export class Viewer {
  // container: the element the canvas fills; data: DATA; events: {onHover(i|null), onPick(i|null)}
  constructor(container, data, events) {
    this.container = container;
    this.data = data;
    this.events = events || {};
    this.frame = data.frame || { right: [1, 0, 0], back: [0, 1, 0], up: [0, 0, 1] };
    const bmin = new Vector3().fromArray(data.bbox.min);
    const bmax = new Vector3().fromArray(data.bbox.max);
    this.centre = bmin.clone().add(bmax).multiplyScalar(0.5);
    this.radius = Math.max(bmax.distanceTo(bmin) / 2, 1e-9);
    this.bmin = bmin;
    this.bmax = bmax;

    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.localClippingEnabled = true;
    this.renderer.setClearColor(new Color('#f4f6f9'), 1);
    container.appendChild(this.renderer.domElement);
    this.renderer.domElement.className = 'view-canvas';
    // three.js restores its state after a lost context (a resize can lose it); draw again then.
    this.renderer.domElement.addEventListener('webglcontextrestored', () => this.requestRender());

    this.scene = new Scene();
    this.camera = new PerspectiveCamera(35, 1, this.radius / 100, this.radius * 100);
    this.camera.up.fromArray(this.frame.up);
    this.scene.add(this.camera);
    const sky = new HemisphereLight(0xffffff, 0x9a9a9a, 1.5);
    sky.position.fromArray(this.frame.up);
    this.scene.add(sky);
    this.scene.add(new AmbientLight(0xffffff, 0.35));
    const head = new DirectionalLight(0xffffff, 1.6);
    head.position.set(0.4, 0.8, 1); // above and beside the eye, in camera space
    this.camera.add(head);
    this.camera.add(head.target);

    this.sectionPlane = new Plane(new Vector3(1, 0, 0), 0);
    this.sectionOn = false;
    this.explode = 0;
    this.isolated = null;
    this.highlighted = new Set();

    const totalTriangles = data.parts.reduce((s, p) => s + (p.triangles || 0), 0);
    const withEdges = totalTriangles <= EDGE_LIMIT;
    this.parts = data.parts.map((part, i) => this._makePart(part, i, data.quantisation, withEdges));

    this._makeTrajectory();

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.requestRender());

    this.raycaster = new Raycaster();
    this._pointer = new Vector2();
    this._installPointer();

    this.resize();
    this.fitCamera();
    if (typeof ResizeObserver === 'function') {
      this._resizeObserver = new ResizeObserver(() => {
        if (this.resize()) this.render();
      });
      this._resizeObserver.observe(container);
    }
  }

  _makePart(part, i, quantisation, withEdges) {
    const geometry = partGeometry(part, quantisation);
    const colour = new Color(part.colour || '#888888');
    const material = new MeshPhongMaterial({
      color: colour,
      flatShading: true,
      side: DoubleSide,
      shininess: 18,
      specular: new Color(0x222222),
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
      clippingPlanes: [],
    });
    const mesh = new Mesh(geometry, material);
    mesh.matrixAutoUpdate = false;
    mesh.userData.part = i;
    this.scene.add(mesh);
    let edges = null;
    if (withEdges) {
      const edgeMaterial = new LineBasicMaterial({
        color: colour.clone().multiplyScalar(0.45),
        transparent: true,
        opacity: 0.55,
        clippingPlanes: [],
      });
      const edgeGeometry = new BufferGeometry();
      edgeGeometry.setAttribute('position', geometry.getAttribute('position'));
      edgeGeometry.setIndex(new BufferAttribute(featureEdges(geometry, 25), 1));
      edgeGeometry.boundingSphere = geometry.boundingSphere;
      edges = new LineSegments(edgeGeometry, edgeMaterial);
      edges.matrixAutoUpdate = false;
      this.scene.add(edges);
    }
    const centre = new Vector3();
    geometry.boundingBox.getCenter(centre);
    return {
      name: part.name,
      mesh,
      edges,
      material,
      colour,
      centre,
      placement: new Matrix4(),
      visible: true, // by the animation
      userHidden: false,
    };
  }

  _makeTrajectory() {
    // Drawn twice: solid where it is in front of the parts, faint where they hide it.
    const solid = new LineBasicMaterial({ color: 0xc0392b });
    const hidden = new LineBasicMaterial({ color: 0xc0392b, depthTest: false, depthWrite: false, transparent: true, opacity: 0.3 });
    this.trajectoryLine = new Line(new BufferGeometry(), solid);
    this.trajectoryLine.renderOrder = 10;
    this.trajectoryLine.frustumCulled = false;
    this.trajectoryLine.visible = false;
    this.scene.add(this.trajectoryLine);
    this.trajectoryGhost = new Line(this.trajectoryLine.geometry, hidden);
    this.trajectoryGhost.renderOrder = 9;
    this.trajectoryGhost.frustumCulled = false;
    this.trajectoryGhost.visible = false;
    this.scene.add(this.trajectoryGhost);
    const headSize = this.radius * 0.035;
    const cone = new ConeGeometry(headSize * 0.45, headSize * 1.4, 16);
    cone.translate(0, -headSize * 0.7, 0); // tip at the origin, pointing along +y
    this.trajectoryHead = new Mesh(cone, new MeshBasicMaterial({ color: 0xc0392b, depthTest: false, transparent: true }));
    this.trajectoryHead.renderOrder = 11;
    this.trajectoryHead.visible = false;
    this.scene.add(this.trajectoryHead);
  }

  // points: Vector3[] from apart to in place (the assembly direction), or null.
  setTrajectory(points) {
    if (!points || points.length < 2) {
      this.trajectoryLine.visible = false;
      this.trajectoryGhost.visible = false;
      this.trajectoryHead.visible = false;
      return;
    }
    const flat = new Float32Array(points.length * 3);
    points.forEach((p, i) => p.toArray(flat, 3 * i));
    this.trajectoryLine.geometry.dispose();
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute(flat, 3));
    this.trajectoryLine.geometry = g;
    this.trajectoryGhost.geometry = g;
    this.trajectoryLine.visible = true;
    this.trajectoryGhost.visible = true;
    // The head at the end, along the last step of the path that has a length.
    const end = points[points.length - 1];
    let dir = null;
    for (let i = points.length - 2; i >= 0; --i) {
      const d = end.clone().sub(points[i]);
      if (d.length() > this.radius * 1e-6) {
        dir = d.normalize();
        break;
      }
    }
    if (!dir) {
      this.trajectoryHead.visible = false;
      return;
    }
    this.trajectoryHead.position.copy(end);
    this.trajectoryHead.quaternion.copy(new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), dir));
    this.trajectoryHead.visible = true;
  }

  // placements: Matrix4 per part (assembled -> now); visible: bool per part.
  setPlacements(placements, visible) {
    this.parts.forEach((part, i) => {
      part.placement.copy(placements[i]);
      part.visible = !!visible[i];
    });
    this._applyPlacements();
  }

  _applyPlacements() {
    const offset = new Vector3();
    for (const part of this.parts) {
      const m = part.mesh.matrix;
      m.copy(part.placement);
      if (this.explode > 0) {
        // The part's centre where it is now, moved away from the assembly's centre.
        offset.copy(part.centre).applyMatrix4(part.placement).sub(this.centre).multiplyScalar(this.explode);
        m.premultiply(new Matrix4().makeTranslation(offset.x, offset.y, offset.z));
      }
      part.mesh.matrixWorldNeedsUpdate = true;
      const shown = part.visible && !part.userHidden;
      part.mesh.visible = shown;
      if (part.edges) {
        part.edges.matrix.copy(m);
        part.edges.matrixWorldNeedsUpdate = true;
        part.edges.visible = shown;
      }
    }
    this.requestRender();
  }

  setExplode(f) {
    this.explode = Math.max(0, f);
    this._applyPlacements();
  }

  setHighlight(partSet) {
    this.highlighted = new Set(partSet || []);
    this._applyLooks();
  }

  isolate(i) {
    this.isolated = i === null || i === undefined ? null : i;
    this._applyLooks();
    if (this.events.onIsolate) this.events.onIsolate(this.isolated);
  }

  setUserHidden(i, hidden) {
    this.parts[i].userHidden = !!hidden;
    this._applyPlacements();
  }

  _applyLooks() {
    this.parts.forEach((part, i) => {
      const faded = this.isolated !== null && this.isolated !== i;
      const mat = part.material;
      mat.transparent = faded;
      mat.opacity = faded ? 0.13 : 1;
      mat.depthWrite = !faded;
      const hot = this.highlighted.has(i) && !faded;
      // The moving side: its own colour, brighter, with outlined edges.
      if (hot) mat.emissive.copy(part.colour).multiplyScalar(0.3);
      else mat.emissive.setRGB(0, 0, 0);
      mat.needsUpdate = true;
      if (part.edges) {
        part.edges.material.opacity = faded ? 0.08 : hot ? 1 : 0.55;
        part.edges.material.color.copy(hot ? HIGHLIGHT : part.colour.clone().multiplyScalar(0.45));
      }
      part.mesh.renderOrder = faded ? 2 : 0;
    });
    this.requestRender();
  }

  // axis: null (off) or 0, 1, 2; t in [0, 1] across the bounding box; flip keeps the other side.
  setSection(axis, t, flip) {
    this.sectionOn = axis !== null && axis !== undefined;
    const planes = [];
    if (this.sectionOn) {
      const n = new Vector3();
      n.setComponent(axis, flip ? 1 : -1);
      const lo = this.bmin.getComponent(axis) - this.radius * 0.01;
      const hi = this.bmax.getComponent(axis) + this.radius * 0.01;
      const c = lo + (hi - lo) * t;
      // Kept: n·x + constant >= 0, i.e. x_axis <= c (or >= c when flipped).
      this.sectionPlane.set(n, flip ? -c : c);
      planes.push(this.sectionPlane);
    }
    for (const part of this.parts) {
      part.material.clippingPlanes = planes;
      part.material.needsUpdate = true;
      if (part.edges) {
        part.edges.material.clippingPlanes = planes;
        part.edges.material.needsUpdate = true;
      }
    }
    this.requestRender();
  }

  // The default view: the bounding box from the front, right and above (DATA.frame).
  fitCamera() {
    const f = this.frame;
    const right = new Vector3().fromArray(f.right);
    const back = new Vector3().fromArray(f.back);
    const up = new Vector3().fromArray(f.up);
    const dir = right.multiplyScalar(0.95).add(back.multiplyScalar(-1.35)).add(up.multiplyScalar(0.85)).normalize();
    const vfov = (this.camera.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const fov = Math.min(vfov, hfov);
    const dist = (this.radius / Math.sin(fov / 2)) * 1.02;
    this.camera.up.copy(up.normalize());
    this.camera.position.copy(this.centre).addScaledVector(dir, dist);
    this.camera.near = dist / 200;
    this.camera.far = dist + this.radius * 60;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(this.centre);
    this.controls.update();
    this.requestRender();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    if (this._w === w && this._h === h) return false;
    this._w = w;
    this._h = h;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
    return true;
  }

  requestRender() {
    if (this._pending) return;
    this._pending = true;
    requestAnimationFrame(() => {
      this._pending = false;
      this.render();
    });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  // The part under the client point, or null.
  pick(clientX, clientY) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    this._pointer.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(this._pointer, this.camera);
    const meshes = this.parts.filter((p) => p.mesh.visible).map((p) => p.mesh);
    const hits = this.raycaster.intersectObjects(meshes, false);
    for (const hit of hits) {
      if (this.sectionOn && this.sectionPlane.distanceToPoint(hit.point) < 0) continue;
      const i = hit.object.userData.part;
      if (this.isolated !== null && i !== this.isolated) continue; // faded parts let clicks through
      return i;
    }
    return null;
  }

  _installPointer() {
    const el = this.renderer.domElement;
    let down = null;
    let hoverQueued = null;
    el.addEventListener('pointerdown', (e) => {
      down = { x: e.clientX, y: e.clientY, button: e.button };
    });
    el.addEventListener('pointerup', (e) => {
      if (!down || down.button !== 0) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved > 4) return;
      const i = this.pick(e.clientX, e.clientY);
      if (this.events.onPick) this.events.onPick(i);
    });
    el.addEventListener('pointermove', (e) => {
      if (e.buttons) {
        if (this.events.onHover) this.events.onHover(null, e);
        return;
      }
      if (hoverQueued) {
        hoverQueued = e;
        return;
      }
      hoverQueued = e;
      requestAnimationFrame(() => {
        const ev = hoverQueued;
        hoverQueued = null;
        const i = this.pick(ev.clientX, ev.clientY);
        if (this.events.onHover) this.events.onHover(i, ev);
      });
    });
    el.addEventListener('pointerleave', (e) => {
      if (this.events.onHover) this.events.onHover(null, e);
    });
  }
}
