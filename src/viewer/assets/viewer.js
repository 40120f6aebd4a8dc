// The baxter-kinematics viewer: a client of the service's own HTTP API (and of its WebSocket
// stream when the server has one). Everything it loads comes from this origin.
//
// Frames: the scene is the robot's base frame (z up, metres). Each arm joint's frame is the
// URDF child link frame that POST /fk answers with "links": true; the robot's visuals are
// placed in those frames by the matrices of robot.json (made by scripts/viewer_assets.py).
//
// Automation: window.baxterViewer = {ready, state(), setJoints(arm, array), setTarget(arm, pose),
// addObstacle(spec), clearObstacles(), settled(), rested(), metrics}.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const JOINTS = ['s0', 's1', 'e0', 'e1', 'w0', 'w1', 'w2'];
const ARMS = ['left', 'right'];
// The Baxter SDK's named poses [rad].
const POSES = {
  untucked: { left: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5], right: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5] },
  tucked: { left: [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], right: [1.0, -2.07, -3.0, 2.55, -0.0, 0.01, 0.0] },
  zero: { left: [0, 0, 0, 0, 0, 0, 0], right: [0, 0, 0, 0, 0, 0, 0] },
};
const RED = new THREE.Color(0xff2a2a);
const $ = (id) => document.getElementById(id);
const other = (arm) => (arm === 'left' ? 'right' : 'left');

// Times are performance.now() [ms since navigation start]; marks break down the start.
// slider_ms: a slider's input event to the first frame drawn with the arm at the new joints;
// slider_fk_ms: the same event to the readout showing /fk's answer for them.
const metrics = { t_ready_ms: null, marks: { script: performance.now() }, slider_ms: [], slider_fk_ms: [], ik_updates: [], frames: 0, rest_frames: 0, partial_frames: 0, requests: 0 };
const viewer = { ready: false, metrics };
window.baxterViewer = viewer;

// ---------------------------------------------------------------------------------------------
// Talking to the service

const token = (() => {
  const m = /(?:^|[#&])token=([^&]+)/.exec(location.hash);
  if (m) {
    sessionStorage.setItem('baxter-token', decodeURIComponent(m[1]));
    history.replaceState(null, '', location.pathname + location.search);
  }
  return sessionStorage.getItem('baxter-token');
})();

// A token typed into the address bar of an open page (a fragment change, no reload): start over.
window.addEventListener('hashchange', () => { if (/(?:^|[#&])token=/.test(location.hash)) location.reload(); });

class ApiFailure extends Error {
  constructor(path, status, body) {
    const detail = body && (body.detail || body.title);
    super(`${path}: ${status}${detail ? ' ' + detail : ''}`);
    this.status = status;
    this.body = body;
  }
}

async function http(method, path, body) {
  metrics.requests++;
  const headers = { Accept: 'application/json' };
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  if (token) headers.Authorization = `Bearer ${token}`;
  const res = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const text = await res.text();
  let json = null;
  try { json = text ? JSON.parse(text) : null; } catch { json = { detail: text }; }
  if (!res.ok) throw new ApiFailure(path, res.status, json);
  return json;
}

// The WebSocket stream (GET /ws): one request per message, answered in order.
const stream = {
  socket: null,
  next: 1,
  waiting: new Map(),
  async open() {
    const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
    const socket = new WebSocket(url);
    await new Promise((resolve, reject) => {
      socket.onopen = resolve;
      socket.onerror = () => reject(new Error('the WebSocket did not open'));
    });
    socket.onmessage = (ev) => {
      const msg = JSON.parse(ev.data);
      const w = this.waiting.get(msg.id);
      if (!w) return;
      this.waiting.delete(msg.id);
      if (msg.status >= 200 && msg.status < 300) w.resolve(msg.body);
      else w.reject(new ApiFailure(`ws ${w.op}`, msg.status, msg.body));
    };
    socket.onclose = () => {
      this.socket = null;
      for (const w of this.waiting.values()) w.reject(new Error('the WebSocket closed'));
      this.waiting.clear();
    };
    this.socket = socket;
  },
  call(op, body) {
    metrics.requests++;
    const id = this.next++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject, op });
      this.socket.send(JSON.stringify({ id, op, body }));
    });
  },
};

// POST /<op>, over the stream when it is open.
function call(op, body) {
  if (stream.socket && stream.socket.readyState === WebSocket.OPEN) return stream.call(op, body);
  return http('POST', `/${op}`, body);
}

// Runs `job` again whenever asked while it runs, once: the latest state wins, no queue builds up.
// The promise returned resolves when a run that started after the call has finished.
const busy = new Set();
let settleWaiters = [];
function coalesced(name, job) {
  let running = false;
  let queued = null;
  const kick = () => {
    const waiters = queued;
    queued = null;
    running = true;
    busy.add(name);
    job().catch(showError).finally(() => {
      running = false;
      waiters.resolve();
      if (queued) kick();
      else {
        busy.delete(name);
        if (busy.size === 0) { const w = settleWaiters; settleWaiters = []; w.forEach((f) => f()); }
      }
    });
  };
  return () => {
    if (!queued) {
      let resolve;
      const promise = new Promise((r) => { resolve = r; });
      queued = { promise, resolve };
    }
    const p = queued.promise;
    if (!running) kick();
    return p;
  };
}
function settled() {
  return new Promise((resolve) => {
    const check = () => (busy.size === 0 ? resolve() : settleWaiters.push(check));
    // Let work started in this task register first.
    setTimeout(check, 0);
  });
}

function showError(e) {
  console.error(e);
  setStatus(String(e.message || e), true);
}
function setStatus(text, bad = false) {
  const el = $('status');
  el.textContent = text;
  el.classList.toggle('error', bad);
}

// ---------------------------------------------------------------------------------------------
// Numbers and poses

const fmt = (v, d = 4) => (Math.abs(v) < 0.5 * 10 ** -d ? 0 : v).toFixed(d);
const unitAngle = (rad) => (S.unit === 'deg' ? (rad * 180) / Math.PI : rad);
const fromUnit = (v) => (S.unit === 'deg' ? (v * Math.PI) / 180 : v);
const jointsObject = (arr) => Object.fromEntries(JOINTS.map((j, k) => [j, arr[k]]));
const jointsArray = (obj) => JOINTS.map((j) => obj[j]);

function poseMatrix(pose) {
  const p = pose.position;
  const q = pose.orientation;
  return new THREE.Matrix4().compose(new THREE.Vector3(p.x, p.y, p.z), new THREE.Quaternion(q.x, q.y, q.z, q.w), new THREE.Vector3(1, 1, 1));
}

function rowMajor(m16) {
  return new THREE.Matrix4().set(...m16);
}

// A pose input (position plus orientation, rotation or rpy, in `frame`) to a base-frame matrix;
// without an orientation, `keep` (a quaternion) is used.
function poseInputToBase(arm, pose, keep) {
  const p = pose.position;
  if (!p || ![p.x, p.y, p.z].every(Number.isFinite)) throw new Error('setTarget: pose.position needs finite x, y, z [m]');
  let q;
  if (pose.orientation) {
    const o = pose.orientation;
    q = new THREE.Quaternion(o.x, o.y, o.z, o.w).normalize();
  } else if (pose.rotation) {
    const r = pose.rotation;
    q = new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().set(r[0][0], r[0][1], r[0][2], 0, r[1][0], r[1][1], r[1][2], 0, r[2][0], r[2][1], r[2][2], 0, 0, 0, 0, 1));
  } else if (pose.rpy) {
    // Fixed-axis XYZ (ROS): R = Rz(yaw) Ry(pitch) Rx(roll), the intrinsic 'ZYX' Euler order.
    q = new THREE.Quaternion().setFromEuler(new THREE.Euler(pose.rpy.roll, pose.rpy.pitch, pose.rpy.yaw, 'ZYX'));
  } else {
    q = keep.clone();
  }
  const m = new THREE.Matrix4().compose(new THREE.Vector3(p.x, p.y, p.z), q, new THREE.Vector3(1, 1, 1));
  const frame = pose.frame || 'base';
  if (frame === 'base') return m;
  const f = S.robot.arms[arm].frames[frame];
  if (!f) throw new Error(`setTarget: unknown frame ${frame}`);
  return poseMatrix(f).multiply(m);
}

function matrixToPoseInput(m) {
  const p = new THREE.Vector3();
  const q = new THREE.Quaternion();
  m.decompose(p, q, new THREE.Vector3());
  return { position: { x: p.x, y: p.y, z: p.z }, orientation: { x: q.x, y: q.y, z: q.z, w: q.w } };
}

// Symmetric 3×3 eigen-decomposition (cyclic Jacobi): values and column vectors.
function eigenSym3(a) {
  const A = a.map((r) => r.slice());
  const V = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let sweep = 0; sweep < 50; sweep++) {
    const off = A[0][1] ** 2 + A[0][2] ** 2 + A[1][2] ** 2;
    if (off < 1e-30) break;
    for (const [p, q] of [[0, 1], [0, 2], [1, 2]]) {
      if (Math.abs(A[p][q]) < 1e-300) continue;
      const theta = (A[q][q] - A[p][p]) / (2 * A[p][q]);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      for (let k = 0; k < 3; k++) {
        const akp = A[k][p], akq = A[k][q];
        A[k][p] = c * akp - s * akq;
        A[k][q] = s * akp + c * akq;
      }
      for (let k = 0; k < 3; k++) {
        const apk = A[p][k], aqk = A[q][k];
        A[p][k] = c * apk - s * aqk;
        A[q][k] = s * apk + c * aqk;
      }
      for (let k = 0; k < 3; k++) {
        const vkp = V[k][p], vkq = V[k][q];
        V[k][p] = c * vkp - s * vkq;
        V[k][q] = s * vkp + c * vkq;
      }
    }
  }
  return { values: [A[0][0], A[1][1], A[2][2]], vectors: V };
}

// ---------------------------------------------------------------------------------------------
// State

const S = {
  robot: null,
  features: {},
  frame: 'base',
  unit: 'rad',
  joints: { left: POSES.untucked.left.slice(), right: POSES.untucked.right.slice() },
  limits: { left: [], right: [] },
  pose: { left: null, right: null }, // the /fk answer's pose, in S.frame
  handBase: { left: new THREE.Matrix4(), right: new THREE.Matrix4() },
  ik: { left: null, right: null },
  collision: null, // the latest /collision answer, with the joints it was for
  obstacles: [],
  waypoints: [],
  trajectory: null,
  driver: { left: 'joints', right: 'joints' }, // what moved the arm last: 'joints' or 'target'
  headPan: 0, // head_pan [rad]: draws the head and goes to /collision
  head: null, // the head_pan joint: {x_base_joint, axis, lower, upper}, from robot.json
  kin: { left: null, right: null }, // each arm's local FK, learned from /fk (see learnKinematics)
};

// ---------------------------------------------------------------------------------------------
// Scene

const canvas = $('canvas');
// Software rasterisers (SwiftShader, llvmpipe) pay dearly for multisampling: no antialiasing there.
const softwareGl = (() => {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  if (gl) gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
})();
// Partial redraw (see drawFrame) keeps the last frame in the drawing buffer: only on software GL.
const PARTIAL = softwareGl && !/[?&]partial=0/.test(location.search);
// What the page waits for, said in the status line (boot.js, a classic script, keeps it current).
const boot = window.baxterBoot || { waiting() {}, failed() {} };
boot.waiting('WebGL (the 3D canvas)', 'WebGL may be turned off in this browser: enable hardware acceleration, or try another browser');
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ canvas, antialias: !softwareGl, preserveDrawingBuffer: PARTIAL });
} catch (e) {
  boot.failed();
  setStatus(`WebGL is not available in this browser, so the robot cannot be drawn: ${e.message || e}`, true);
  throw e;
}
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setClearColor(0x2b2f36);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 50);
camera.up.set(0, 0, 1);
camera.position.set(2.1, -1.3, 1.05);
const orbit = new OrbitControls(camera, canvas);
orbit.target.set(0.3, 0, 0.2);
orbit.update();
orbit.addEventListener('change', () => { interacting(); requestRender(); });

scene.add(new THREE.HemisphereLight(0xdde6f0, 0x3a3530, 2.2));
{
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(2, -1.5, 3);
  scene.add(sun);
  const back = new THREE.DirectionalLight(0xffffff, 0.8);
  back.position.set(-2, 2, 1);
  scene.add(back);
  const grid = new THREE.GridHelper(4, 20, 0x59606b, 0x3b4048);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = -0.925;
  scene.add(grid);
  const axes = new THREE.AxesHelper(0.25);
  axes.position.z = -0.92;
  scene.add(axes);
}

// One group per API frame ("base", "left:s0" … "left:hand", same for right); the group's matrix
// is the frame's pose in the base frame.
const frames = new Map();
function frameGroup(name) {
  let g = frames.get(name);
  if (!g) {
    g = new THREE.Group();
    g.name = name;
    g.matrixAutoUpdate = false;
    scene.add(g);
    frames.set(name, g);
  }
  return g;
}
// Link name -> meshes drawing it (for collision colouring).
const linkMeshes = new Map();
function addLinkMesh(link, mesh) {
  if (!linkMeshes.has(link)) linkMeshes.set(link, []);
  linkMeshes.get(link).push(mesh);
  mesh.userData.baseColor = mesh.material.color.clone();
}

// The robot's material: flat facets lit by a key light and a headlight fixed to the camera (both
// in view space), in one short fragment shader: with SwiftShader a frame cost about 20 ms less
// than with MeshLambertMaterial and its three scene lights (flat shaded too). It needs no vertex
// normals: the facet normal comes from screen-space derivatives of the view-space position. `color` is a THREE.Color (linear), as on three's own
// materials, so that collision colouring can set it.
class FacetMaterial extends THREE.ShaderMaterial {
  constructor(color, opacity = 1) {
    super({
      uniforms: { color: { value: color }, opacity: { value: opacity } },
      vertexShader: `varying vec3 vViewPosition;
void main() {
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  vViewPosition = mv.xyz;
  gl_Position = projectionMatrix * mv;
}`,
      fragmentShader: `uniform vec3 color;
uniform float opacity;
varying vec3 vViewPosition;
const vec3 KEY = vec3(0.40, 0.75, 0.53); // view space, unit: above, right of and behind the camera
void main() {
  vec3 n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
  float light = 0.30 + 0.25 * abs(n.z) + 0.95 * max(dot(n, KEY), 0.0);
  gl_FragColor = vec4(color * light, opacity);
  #include <colorspace_fragment>
}`,
      transparent: opacity < 1,
    });
  }

  get color() { return this.uniforms.color.value; }
}

function material(rgba) {
  const [r, g, b, a] = rgba;
  return new FacetMaterial(new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace), a);
}

function primitive(g) {
  if (g.type === 'box') return new THREE.BoxGeometry(g.size[0], g.size[1], g.size[2]);
  if (g.type === 'sphere') return new THREE.SphereGeometry(g.radius, 16, 12);
  if (g.type === 'cylinder' || g.type === 'capsule') {
    // three's cylinders run along y; URDF's along z.
    const geo = g.type === 'capsule' ? new THREE.CapsuleGeometry(g.radius, g.length, 4, 16) : new THREE.CylinderGeometry(g.radius, g.radius, g.length, 24);
    geo.rotateX(Math.PI / 2);
    return geo;
  }
  return null;
}

function loadMeshes(manifest) {
  return Promise.all([manifest, new GLTFLoader().loadAsync('/viewer/robot/robot.glb')]);
}

// The head_pan joint of robot.json (the description's; the API does not move it): the head frame
// in the base frame is x_base_joint · Rot(axis, head_pan).
function readHead(manifest) {
  const h = manifest && manifest.head;
  if (!h || h.frame !== 'base') return null;
  return { x_base_joint: rowMajor(h.x_frame_joint), axis: new THREE.Vector3(...h.axis).normalize(), lower: h.lower, upper: h.upper };
}

function placeHead() {
  if (!S.head) return;
  frameGroup('head').matrix.copy(S.head.x_base_joint).multiply(new THREE.Matrix4().makeRotationAxis(S.head.axis, S.headPan));
  requestRender();
}

async function buildFromMeshes(loading) {
  const [manifest, gltf] = await loading;
  const geometries = new Map();
  gltf.scene.traverse((o) => { if (o.isMesh) geometries.set(o.name, o.geometry); });
  let triangles = 0;
  for (const v of manifest.visuals) {
    const geo = v.geometry.type === 'mesh' ? geometries.get(v.geometry.mesh) : primitive(v.geometry);
    if (!geo) continue;
    const mesh = new THREE.Mesh(geo, material(v.color));
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(rowMajor(v.x_frame_visual));
    mesh.name = v.link;
    frameGroup(v.frame).add(mesh);
    addLinkMesh(v.link, mesh);
    triangles += (geo.index ? geo.index.count : geo.attributes.position.count) / 3;
  }
  S.aliases = manifest.aliases || {};
  S.triangles = Math.round(triangles);
  frameGroup('base').matrix.identity();
}

// The frame group of a frame named by GET /robot's collision model: "base", "head", a joint's full
// name ("left_s0": that joint's child link frame, as POST /fk "links" answers it) or
// "left_hand"/"right_hand"; null for a name this page does not know.
function shapeFrame(name) {
  if (name === 'base' || name === 'head') return name;
  const m = /^(left|right)_(s0|s1|e0|e1|w0|w1|w2|hand)$/.exec(String(name));
  return m ? `${m[1]}:${m[2]}` : null;
}

// The shapes of GET /robot's collision model, when it lists them ("collision": {"links": [{"name",
// "frame", "shapes": [{"shape", "size", "radius", "length", "pose"}]}], "checked_pairs",
// "disabled_pairs"}; base frame z up, metres): for a robot loaded from another URDF, whose meshes
// this page does not have.
function robotShapes(robot) {
  const links = robot.collision && Array.isArray(robot.collision.links) ? robot.collision.links : [];
  const out = [];
  for (const l of links) {
    for (const s of l.shapes || []) out.push({ link: l.name, frame: shapeFrame(l.frame), shape: s });
  }
  return out;
}

// A box (full lengths x, y, z), sphere, cylinder (along z, full length) or capsule (along z, the
// length of its flat part) in its own frame; null for a mesh (its vertices are not in GET /robot)
// or an unknown shape.
function shapeGeometry(s) {
  if (s.shape === 'box' && s.size) return primitive({ type: 'box', size: [s.size.x, s.size.y, s.size.z] });
  if (['sphere', 'cylinder', 'capsule'].includes(s.shape)) return primitive({ type: s.shape, radius: s.radius, length: s.length });
  return null;
}

// Collision shapes from /robot, or (when it lists none) a stick figure along the joint frames.
function buildFromShapes(firstLinks) {
  const shapes = robotShapes(S.robot);
  let drawn = 0;
  S.shapes = { listed: shapes.length, drawn: 0, skipped: [] };
  for (const { link, frame, shape } of shapes) {
    const geo = shapeGeometry(shape);
    if (!geo || !frame) {
      S.shapes.skipped.push(`${link} (${shape.shape}${frame ? '' : ', unknown frame'})`);
      continue;
    }
    const mesh = new THREE.Mesh(geo, material([0.55, 0.6, 0.68, 1]));
    mesh.matrixAutoUpdate = false;
    if (shape.pose) mesh.matrix.copy(poseMatrix(shape.pose));
    mesh.name = link;
    frameGroup(frame).add(mesh);
    addLinkMesh(link, mesh);
    drawn++;
  }
  S.shapes.drawn = drawn;
  if (drawn > 0) return;
  // A stick figure: a sphere at each joint frame, a cylinder to the next (the next frame's origin
  // is fixed in this one: a revolute joint turns about its own origin).
  for (const arm of ARMS) {
    const names = [...JOINTS, 'hand'];
    for (let k = 0; k < names.length; k++) {
      const g = frameGroup(`${arm}:${names[k]}`);
      const link = S.robot.arms[arm].joints[k] ? S.robot.arms[arm].joints[k].full_name : `${arm}_hand`;
      const ball = new THREE.Mesh(new THREE.SphereGeometry(0.045, 16, 12), material([0.5, 0.1, 0.1, 1]));
      g.add(ball);
      addLinkMesh(link, ball);
      if (k + 1 < names.length) {
        const a = firstLinks[arm][names[k]];
        const b = firstLinks[arm][names[k + 1]];
        const p = new THREE.Vector3().setFromMatrixPosition(b).applyMatrix4(a.clone().invert());
        const len = p.length();
        if (len < 1e-6) continue;
        const geo = new THREE.CylinderGeometry(0.03, 0.03, len, 16);
        geo.translate(0, len / 2, 0);
        const bar = new THREE.Mesh(geo, material([0.6, 0.6, 0.6, 1]));
        bar.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), p.clone().normalize());
        g.add(bar);
        addLinkMesh(link, bar);
      }
    }
  }
}

// Hand targets: an axes marker per hand, moved by a transform gizmo.
const targets = {};
const gizmos = {};
for (const arm of ARMS) {
  const t = new THREE.Group();
  t.name = `${arm}-target`;
  const ball = new THREE.Mesh(new THREE.SphereGeometry(0.018, 16, 12), new THREE.MeshBasicMaterial({ color: 0x39c0ff }));
  t.add(ball);
  t.add(new THREE.AxesHelper(0.09));
  t.userData.ball = ball;
  scene.add(t);
  targets[arm] = t;
  const tc = new TransformControls(camera, canvas);
  tc.setSize(0.55);
  tc.setSpace('local');
  tc.attach(t);
  tc.addEventListener('dragging-changed', (e) => { orbit.enabled = !e.value; });
  tc.addEventListener('change', () => requestRender());
  tc.addEventListener('objectChange', () => {
    interacting();
    S.driver[arm] = 'target';
    trackTarget(arm);
  });
  scene.add(tc.getHelper());
  gizmos[arm] = tc;
}
const obstacleGizmo = new TransformControls(camera, canvas);
obstacleGizmo.setSize(0.45);
obstacleGizmo.addEventListener('dragging-changed', (e) => { orbit.enabled = !e.value; });
obstacleGizmo.addEventListener('change', () => requestRender());
obstacleGizmo.addEventListener('objectChange', () => { interacting(); checkCollisions(); });
scene.add(obstacleGizmo.getHelper());
window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement) return;
  const mode = { t: 'translate', r: 'rotate' }[e.key];
  if (mode) { for (const g of [...Object.values(gizmos), obstacleGizmo]) g.setMode(mode); requestRender(); }
});

// Overlays.
const closestLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]), new THREE.LineBasicMaterial({ color: 0xffd400 }));
closestLine.visible = false;
scene.add(closestLine);
const ellipsoid = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16), new THREE.MeshPhongMaterial({ color: 0x40d0a0, transparent: true, opacity: 0.35, depthWrite: false }));
ellipsoid.matrixAutoUpdate = false;
ellipsoid.visible = false;
scene.add(ellipsoid);
let workspaceCloud = null;
let handPath = null;

// Rendering on demand: a frame is drawn when something changed; waiters learn when it is drawn.
// A lazy request (a change that may wait: the closest-distance line moving a little) rides on the
// next frame drawn for any other reason, or gets its own after LAZY_MS: a software rasteriser
// takes tens of ms per frame, and a frame drawn for it alone would delay the next slider move's.
const LAZY_MS = 100;
let needsRender = true;
// The drawing buffer was reallocated (a new size or pixel ratio; a lost context): nothing to keep.
let bufferLost = true;
canvas.addEventListener('webglcontextrestored', () => { bufferLost = true; });
let lazySince = 0;
let frameWaiters = [];
function requestRender(lazy = false) {
  if (!lazy) needsRender = true;
  else if (!lazySince) lazySince = performance.now();
}
function nextFrame() {
  requestRender();
  return new Promise((resolve) => frameWaiters.push(resolve));
}
function resize() {
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    bufferLost = true;
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    needsRender = true;
  }
}
// Dynamic resolution: while the user interacts (a slider, an orbit, a gizmo drag) frames are drawn
// at INTERACTIVE_SCALE of the pixel ratio (a quarter of the pixels; the compositor scales the
// canvas up to its size on the page), and REST_MS after the last interaction one frame is drawn at
// the full ratio, so the picture at rest is always at full resolution. With SwiftShader a frame of
// this scene at 920×800 costs about 10–15 ms more than at 460×400 (the rest goes to its 31,000
// triangles and to compositing the page). Only on software GL: a GPU draws the full frame in well
// under a frame's time. `/?dynres=0` turns it off (to compare).
const FULL_RATIO = renderer.getPixelRatio();
const INTERACTIVE_SCALE = 0.5;
const REST_MS = 200;
const DYNAMIC_RESOLUTION = softwareGl && !/[?&]dynres=0/.test(location.search);
let lastInteraction = 0;
let reduced = false; // drawing at the reduced ratio
let restPending = false; // back at the full ratio, its first frame not drawn yet
let restWaiters = [];
function interacting() {
  if (!DYNAMIC_RESOLUTION) return;
  lastInteraction = performance.now();
  if (!reduced) {
    reduced = true;
    renderer.setPixelRatio(FULL_RATIO * INTERACTIVE_SCALE);
    bufferLost = true;
    needsRender = true;
  }
}
// At rest again: back to the full ratio, and a frame drawn with it (metrics.rest_frames counts them).
function restIfIdle() {
  if (!reduced || performance.now() - lastInteraction < REST_MS) return;
  reduced = false;
  renderer.setPixelRatio(FULL_RATIO);
  bufferLost = true;
  needsRender = true;
  restPending = true;
}
// Resolves once no interaction is going on and the frame at full resolution is drawn.
function rested() {
  if (!reduced && !restPending) return Promise.resolve(performance.now());
  return new Promise((resolve) => restWaiters.push(resolve));
}

// Readouts written at the next animation frame, in the same task as the frame drawn then: every
// change of the page costs a compositor frame (tens of ms with a software rasteriser), so an
// answer's text joins the next move's picture instead of taking a frame of its own. Keyed: a
// newer write of the same readout replaces an older one still waiting.
const panelWrites = new Map();
let panelWaiters = [];
function writeLater(key, write) { panelWrites.set(key, write); }
// Resolves once the writes waiting now (if any) are on the page [performance.now() ms].
function panelWritten() { return new Promise((resolve) => panelWaiters.push(resolve)); }
function flushPanel() {
  const writes = [...panelWrites.values()];
  panelWrites.clear();
  writes.forEach((w) => w());
  const t = performance.now();
  const w = panelWaiters;
  panelWaiters = [];
  w.forEach((f) => f(t));
}

// Partial redraw ("dirty rectangles"): a slider move changes one arm, its hand target and little
// else, while SwiftShader's cost follows the triangles drawn. With the drawing buffer preserved
// between frames (colour and depth), a frame redraws only the screen rectangle that changed: the
// union of the old and the new screen rectangles of every drawable (mesh, line, points) whose world
// matrix, visibility, colour, opacity or geometry changed; it clears that rectangle (scissor) and
// draws in it every drawable whose screen rectangle meets it, in three's usual order, the others
// skipped for that frame (moved to layer 31). Outside the rectangle nothing changed; inside it
// every drawable that covers a pixel of it is drawn: the picture equals a full redraw. A drawable's
// rectangle is its bounding box projected (conservative, plus a pixel); points and any box reaching
// behind the camera count as the whole canvas. A full redraw when the camera, the canvas size or
// the pixel ratio changed (the buffer is reallocated), on the first frame, and when the rectangle
// would cover most of the canvas. Lights and the clear colour never change on this page. Measured
// (scripts/viewer_ab.py, SwiftShader): about 6–9 ms off a slider move's p50, 5–10 % less Chromium
// CPU; tests/browser/test_viewer.py compares partial frames with full redraws pixel for pixel.
// `/?partial=0` turns it off; metrics.partial_frames counts the partial frames.
const SKIP_LAYER = 31;
let lastPartial = false; // the last frame drawn was a partial one
const drawn = new Map(); // drawable -> {sig, rect} as last drawn
const boxVersion = new WeakMap(); // geometry -> its position attribute's version at computeBoundingBox
let lastView = null;
const corner = new THREE.Vector3();
const viewProj = new THREE.Matrix4();
function signature(o, visible) {
  const m = o.material;
  const parts = [visible ? 1 : 0, ...o.matrixWorld.elements, o.geometry.id];
  for (const a of Object.values(o.geometry.attributes)) parts.push(a.version);
  if (o.geometry.index) parts.push(o.geometry.index.version);
  parts.push(o.geometry.drawRange.start, o.geometry.drawRange.count);
  for (const mm of Array.isArray(m) ? m : [m]) {
    parts.push(mm.id, mm.version, mm.visible ? 1 : 0, mm.opacity);
    const c = mm.color;
    if (c) parts.push(c.r, c.g, c.b);
  }
  return parts.join(',');
}
// [x0, y0, x1, y1] in drawing-buffer pixels (origin bottom left), or null for the whole canvas.
function screenRect(o, w, h) {
  if (o.isPoints || o.isSprite) return null;
  const g = o.geometry;
  // Recomputed when the positions changed (the closest-distance line's do).
  const version = g.attributes.position ? g.attributes.position.version : 0;
  if (!g.boundingBox || boxVersion.get(g) !== version) { g.computeBoundingBox(); boxVersion.set(g, version); }
  const b = g.boundingBox;
  if (b.isEmpty()) return [0, 0, 0, 0];
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < 8; i++) {
    corner.set(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z).applyMatrix4(o.matrixWorld);
    const e = viewProj.elements;
    const cw = e[3] * corner.x + e[7] * corner.y + e[11] * corner.z + e[15];
    if (cw <= camera.near * 0.5) return null;
    corner.applyMatrix4(viewProj);
    const x = ((corner.x + 1) / 2) * w;
    const y = ((corner.y + 1) / 2) * h;
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  return [Math.floor(x0) - 1, Math.floor(y0) - 1, Math.ceil(x1) + 1, Math.ceil(y1) + 1];
}
const meets = (a, b) => a === null || b === null || (a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]);
function drawFrame() {
  if (!PARTIAL) {
    renderer.render(scene, camera);
    return;
  }
  const w = canvas.width;
  const h = canvas.height;
  scene.updateMatrixWorld();
  camera.updateMatrixWorld();
  viewProj.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  const view = [w, h, ...viewProj.elements].join(',');
  const now = new Map();
  scene.traverseVisible((o) => {
    if (!(o.isMesh || o.isLine || o.isPoints || o.isSprite)) return;
    const shown = [].concat(o.material).some((mm) => mm.visible);
    now.set(o, { sig: signature(o, shown), rect: shown ? screenRect(o, w, h) : [0, 0, 0, 0] });
  });
  let dirty = [Infinity, Infinity, -Infinity, -Infinity];
  let full = bufferLost || view !== lastView;
  bufferLost = false;
  const grow = (r) => {
    if (r === null) { full = true; return; }
    if (r[2] <= r[0] || r[3] <= r[1]) return;
    dirty = [Math.min(dirty[0], r[0]), Math.min(dirty[1], r[1]), Math.max(dirty[2], r[2]), Math.max(dirty[3], r[3])];
  };
  if (!full) {
    for (const [o, d] of now) {
      const before = drawn.get(o);
      if (!before) grow(d.rect);
      else if (before.sig !== d.sig) { grow(before.rect); grow(d.rect); }
    }
    for (const [o, before] of drawn) if (!now.has(o)) grow(before.rect);
  }
  drawn.clear();
  for (const [o, d] of now) drawn.set(o, d);
  lastView = view;
  if (!full) {
    dirty = [Math.max(0, dirty[0]), Math.max(0, dirty[1]), Math.min(w, dirty[2]), Math.min(h, dirty[3])];
    if (dirty[2] <= dirty[0] || dirty[3] <= dirty[1]) return; // nothing changed: the last frame stands
    if ((dirty[2] - dirty[0]) * (dirty[3] - dirty[1]) > 0.7 * w * h) full = true;
  }
  lastPartial = !full;
  if (full) {
    renderer.render(scene, camera);
    return;
  }
  const skipped = [];
  for (const [o, d] of now) {
    if (meets(d.rect, dirty)) continue;
    skipped.push([o, o.layers.mask]);
    o.layers.set(SKIP_LAYER);
  }
  const r = renderer.getPixelRatio();
  renderer.setScissor(dirty[0] / r, dirty[1] / r, (dirty[2] - dirty[0]) / r, (dirty[3] - dirty[1]) / r);
  renderer.setScissorTest(true);
  try {
    renderer.render(scene, camera);
  } finally {
    renderer.setScissorTest(false);
    for (const [o, mask] of skipped) o.layers.mask = mask;
  }
  metrics.partial_frames++;
}

function loop() {
  restIfIdle();
  resize();
  flushPanel();
  if (needsRender || (lazySince && performance.now() - lazySince >= LAZY_MS)) {
    needsRender = false;
    lazySince = 0;
    drawFrame();
    metrics.frames++;
    const t = performance.now();
    if (restPending && !reduced) {
      restPending = false;
      metrics.rest_frames++;
      const rw = restWaiters;
      restWaiters = [];
      rw.forEach((f) => f(t));
    }
    const w = frameWaiters;
    frameWaiters = [];
    w.forEach((f) => f(t));
  }
  requestAnimationFrame(loop);
}

// ---------------------------------------------------------------------------------------------
// Panel

function buildPanel() {
  for (const arm of ARMS) {
    const box = $(`joints-${arm}`);
    box.textContent = '';
    const info = S.robot.arms[arm].joints;
    info.forEach((j, k) => {
      S.limits[arm][k] = [j.lower, j.upper];
      const row = document.createElement('div');
      row.className = 'joint';
      const label = document.createElement('span');
      label.textContent = j.name;
      label.title = `${j.full_name}: [${j.lower.toFixed(4)}, ${j.upper.toFixed(4)}] rad`;
      const range = document.createElement('input');
      range.type = 'range';
      range.name = j.full_name;
      range.min = j.lower;
      range.max = j.upper;
      range.step = 'any';
      range.value = S.joints[arm][k];
      const num = document.createElement('input');
      num.type = 'number';
      num.name = `${j.full_name}_value`;
      num.step = 'any';
      range.addEventListener('input', () => {
        const t0 = performance.now();
        interacting();
        S.joints[arm][k] = Number(range.value);
        S.driver[arm] = 'joints';
        showJointValues(arm);
        const predicted = drawPredicted(arm);
        const confirmed = updateArm(arm);
        confirmed.then(panelWritten).then((t) => metrics.slider_fk_ms.push(t - t0));
        (predicted ? nextFrame() : confirmed.then(nextFrame)).then((t) => metrics.slider_ms.push(t - t0));
      });
      num.addEventListener('change', () => {
        const v = fromUnit(Number(num.value));
        if (!Number.isFinite(v)) { showJointValues(arm); return; }
        S.joints[arm][k] = Math.min(j.upper, Math.max(j.lower, v));
        S.driver[arm] = 'joints';
        showJointValues(arm);
        moveArm(arm);
      });
      row.append(label, range, num);
      box.append(row);
    });
    showJointValues(arm);
  }
  buildHeadControl();
}

// head_pan: a slider and a numeric field like an arm joint's; it turns the head and screen and
// goes to /collision.
function buildHeadControl() {
  const box = $('joints-head');
  box.textContent = '';
  $('head-section').hidden = !S.head;
  if (!S.head) return;
  const { lower, upper } = S.head;
  const row = document.createElement('div');
  row.className = 'joint';
  const label = document.createElement('span');
  label.textContent = 'pan';
  label.title = `head_pan: [${lower.toFixed(4)}, ${upper.toFixed(4)}] rad`;
  const range = document.createElement('input');
  Object.assign(range, { type: 'range', name: 'head_pan', min: lower, max: upper, step: 'any', value: S.headPan });
  const num = document.createElement('input');
  Object.assign(num, { type: 'number', name: 'head_pan_value', step: 'any' });
  range.addEventListener('input', () => { interacting(); setHeadPan(Number(range.value)); });
  num.addEventListener('change', () => {
    const v = fromUnit(Number(num.value));
    if (Number.isFinite(v)) setHeadPan(Math.min(upper, Math.max(lower, v)));
    else showHeadValue();
  });
  row.append(label, range, num);
  box.append(row);
  showHeadValue();
}

function showHeadValue() {
  const row = $('joints-head').querySelector('.joint');
  if (!row) return;
  const [range, num] = row.querySelectorAll('input');
  if (Number(range.value) !== S.headPan) range.value = S.headPan;
  if (document.activeElement !== num) num.value = fmt(unitAngle(S.headPan), S.unit === 'deg' ? 2 : 4);
}

function setHeadPan(v) {
  S.headPan = v;
  showHeadValue();
  placeHead();
  return checkCollisions();
}

function showJointValues(arm) {
  const box = $(`joints-${arm}`);
  const d = S.unit === 'deg' ? 2 : 4;
  box.querySelectorAll('.joint').forEach((row, k) => {
    const [range, num] = row.querySelectorAll('input');
    if (Number(range.value) !== S.joints[arm][k]) range.value = S.joints[arm][k];
    if (document.activeElement !== num) num.value = fmt(unitAngle(S.joints[arm][k]), d);
  });
}

function showPose(arm) {
  const pose = S.pose[arm];
  const el = $(`pose-${arm}`);
  if (!pose) { el.textContent = ''; return; }
  const p = pose.position;
  const q = pose.orientation;
  const r = pose.rpy;
  const u = S.unit;
  const d = u === 'deg' ? 3 : 5;
  el.textContent =
    `hand in ${S.frame}\n` +
    `xyz  ${fmt(p.x, 5)} ${fmt(p.y, 5)} ${fmt(p.z, 5)} m\n` +
    `rpy  ${fmt(unitAngle(r.roll), d)} ${fmt(unitAngle(r.pitch), d)} ${fmt(unitAngle(r.yaw), d)} ${u}\n` +
    `quat ${fmt(q.x, 5)} ${fmt(q.y, 5)} ${fmt(q.z, 5)} ${fmt(q.w, 5)}`;
  el.dataset.frame = S.frame;
  el.dataset.pose = JSON.stringify(pose);
}

// ---------------------------------------------------------------------------------------------
// Updates

// Local FK of one arm, to draw a move at once while POST /fk answers. Every arm joint turns about
// its child link frame's z axis (as in the Baxter URDF), so the frame of joint k in the base frame
// is x_base_k(q) = x_base_(k-1)(q) · x_(k-1)_k · Rz(q_k), with x_base_(-1) the identity; the fixed
// parts x_(k-1)_k, and x_w2_hand, are read off one /fk answer with "links": true at joints q0:
// x_(k-1)_k = x_base_(k-1)(q0)⁻¹ · x_base_k(q0) · Rz(-q0_k). Each later answer is compared with the
// prediction for its joints: past 1e-9 (a model whose axes are not z) the prediction is off for
// that arm for good. The readout and the frame at rest are always /fk's.
const rotZ = (angle) => new THREE.Matrix4().makeRotationZ(angle);
function learnKinematics(joints, links) {
  const byName = new Map(links.map((l) => [l.name, poseMatrix(l.pose)]));
  const x = JOINTS.map((j) => byName.get(j));
  const hand = byName.get('hand');
  if (x.some((m) => !m) || !hand) return null;
  const fixed = x.map((m, k) => (k === 0 ? m.clone() : x[k - 1].clone().invert().multiply(m)).multiply(rotZ(-joints[k])));
  return { fixed, x_w2_hand: x[6].clone().invert().multiply(hand), ok: true, error: 0 };
}
function predictLinks(kin, joints) {
  const out = {};
  let m = new THREE.Matrix4();
  JOINTS.forEach((j, k) => {
    m = m.clone().multiply(kin.fixed[k]).multiply(rotZ(joints[k]));
    out[j] = m;
  });
  out.hand = m.clone().multiply(kin.x_w2_hand);
  return out;
}
function matrixDiff(a, b) {
  let d = 0;
  for (let i = 0; i < 16; i++) d = Math.max(d, Math.abs(a.elements[i] - b.elements[i]));
  return d;
}

// Draws the arm at S.joints[arm] from the local FK, when it has one; true if it did.
// `/?predict=0` turns the prediction off (to compare).
const PREDICT = !/[?&]predict=0/.test(location.search);
function drawPredicted(arm) {
  if (!PREDICT) return false;
  const kin = S.kin[arm];
  if (!kin || !kin.ok) return false;
  const links = predictLinks(kin, S.joints[arm]);
  for (const [name, m] of Object.entries(links)) frameGroup(`${arm}:${name}`).matrix.copy(m);
  if (S.driver[arm] === 'joints') placeTarget(arm, links.hand, true);
  requestRender();
  return true;
}

// A move of the arm's joints (S.joints[arm] already set): drawn at once when the local FK can,
// confirmed by /fk (the promise resolves when its answer is applied; its readout is written at the
// next animation frame).
function moveArm(arm) {
  drawPredicted(arm);
  return updateArm(arm);
}

// FK of one arm: every joint frame in the base frame (to draw), and the hand in S.frame.
function armUpdater(arm) {
  return coalesced(`fk-${arm}`, async () => {
    const joints = S.joints[arm].slice();
    const frame = S.frame;
    // The collision check needs only the joints: it goes out with /fk, not after it.
    const collided = checkCollisions();
    // Without the local prediction, the frame waits for both answers: one frame per move.
    const [base, chosen] = await Promise.all([
      call('fk', { arm, joints, links: true }),
      frame === 'base' ? null : call('fk', { arm, joints, frame }),
      PREDICT ? null : collided,
    ]);
    const kin = S.kin[arm];
    const answer = base.links.map((l) => [l.name, poseMatrix(l.pose)]);
    if (!kin) S.kin[arm] = learnKinematics(joints, base.links);
    else if (kin.ok) {
      const predicted = predictLinks(kin, joints);
      const error = Math.max(...answer.map(([name, m]) => (predicted[name] ? matrixDiff(predicted[name], m) : Infinity)));
      if (error > 1e-9) Object.assign(kin, { ok: false, error });
    }
    // Joints moved on since this request: the newer prediction stays on screen, a newer /fk is queued.
    const current = S.joints[arm].every((v, k) => v === joints[k]);
    if (current || !(S.kin[arm] && S.kin[arm].ok)) {
      let moved = false;
      for (const [name, m] of answer) {
        const g = frameGroup(`${arm}:${name}`);
        if (matrixDiff(g.matrix, m) > 1e-9) moved = true;
        g.matrix.copy(m);
      }
      if (moved) requestRender();
    }
    S.handBase[arm] = poseMatrix(base.pose);
    S.pose[arm] = (chosen || base).pose;
    S.poseJoints = S.poseJoints || {};
    S.poseJoints[arm] = joints;
    if (S.driver[arm] === 'joints' && current) placeTarget(arm, S.handBase[arm], true);
    writeLater(`pose-${arm}`, () => showPose(arm));
    if ($('show-ellipsoid').checked && $('overlay-arm').value === arm) updateEllipsoid();
  });
}
const updaters = { left: armUpdater('left'), right: armUpdater('right') };
const updateArm = (arm) => updaters[arm]();

function placeTarget(arm, m, reached) {
  const t = targets[arm];
  m.decompose(t.position, t.quaternion, new THREE.Vector3());
  t.userData.ball.material.color.set(reached ? 0x39c0ff : 0xff5030);
}

// Tracking IK: the arm follows its target, seeded by its current joints.
function ikTracker(arm) {
  return coalesced(`ik-${arm}`, async () => {
    const t = targets[arm];
    t.updateMatrix();
    const body = { arm, frame: 'base', target: matrixToPoseInput(t.matrix), seed: S.joints[arm].slice() };
    if (S.features.ikAvoid && $('avoid').checked) {
      body.avoid_collisions = true;
      body.other_arm = S.joints[other(arm)].slice();
      if (S.obstacles.length) body.obstacles = obstacleSpecs();
    }
    const res = await call('ik', body);
    const el = $(`ik-${arm}`);
    let joints;
    if (res.status === 'solved' && res.solutions && res.solutions.length) {
      const s = res.solutions[0];
      joints = jointsArray(s.joints);
      el.className = 'ik ok';
      el.textContent = `IK solved: ${(s.position_error * 1000).toFixed(3)} mm, ${((s.orientation_error * 180) / Math.PI).toFixed(3)}°`;
      t.userData.ball.material.color.set(0x39c0ff);
    } else {
      const c = res.closest;
      let why = res.reason ? `${res.status} (${res.reason})` : res.status;
      if (res.reason === 'collision') why += ': every solution found collides';
      else if (res.closest && res.closest.position_error > 0.01) why += ': the target is out of reach';
      else if (res.closest) why += ': that orientation cannot be held there';
      el.className = 'ik bad';
      if (c) {
        joints = jointsArray(c.joints);
        let text = `unreachable: ${why}; closest pose ${(c.position_error * 1000).toFixed(1)} mm, ${((c.orientation_error * 180) / Math.PI).toFixed(1)}° away`;
        const pairs = res.colliding || (c && c.colliding);
        if (pairs && pairs.length) text += `; collides: ${pairs.map((p) => `${p.a}–${p.b}`).join(', ')}`;
        el.textContent = text;
      } else {
        el.textContent = `unreachable: ${why}`;
      }
      t.userData.ball.material.color.set(0xff5030);
    }
    S.ik[arm] = { status: res.status, reason: res.reason || null, position_error: res.status === 'solved' ? res.solutions[0].position_error : res.closest && res.closest.position_error };
    if (joints) {
      S.joints[arm] = joints;
      showJointValues(arm);
      await moveArm(arm);
      metrics.ik_updates.push(performance.now());
    }
  });
}
const trackers = { left: ikTracker('left'), right: ikTracker('right') };
const trackTarget = (arm) => trackers[arm]();

// Collisions of the whole robot (both arms, obstacles), when the server has POST /collision.
const checkCollisions = coalesced('collision', async () => {
  if (!S.features.collision) return;
  const joints = { left: S.joints.left.slice(), right: S.joints.right.slice() };
  const body = { arm: 'both', joints, distances: true };
  if (S.head) body.head_pan = S.headPan;
  if (S.obstacles.length) body.obstacles = obstacleSpecs();
  const res = await call('collision', body);
  S.collision = { ...res, joints, head_pan: body.head_pan };
  showCollisions();
});

function linkFor(name) {
  if (linkMeshes.has(name)) return name;
  if (S.aliases && S.aliases[name] && linkMeshes.has(S.aliases[name])) return S.aliases[name];
  return null;
}

let shownRed = '';
function showCollisions() {
  const res = S.collision;
  const colliding = (res && res.colliding) || [];
  const red = new Set();
  for (const c of colliding) {
    for (const n of [c.a, c.b]) {
      const link = linkFor(n);
      if (link) red.add(`link:${link}`);
      if (S.obstacles.some((x) => x.name === n)) red.add(`obstacle:${n}`);
    }
  }
  for (const [link, meshes] of linkMeshes) for (const m of meshes) m.material.color.copy(red.has(`link:${link}`) ? RED : m.userData.baseColor);
  for (const o of S.obstacles) o.mesh.material.color.set(red.has(`obstacle:${o.name}`) ? RED : 0x8899aa);
  // Colours that changed are drawn at once; the closest-distance line alone may wait (lazy).
  const key = [...red].sort().join(',') + '|' + S.obstacles.map((o) => o.name).join(',');
  const recoloured = key !== shownRed;
  shownRed = key;
  const info = $('collision-info');
  if (!res) { info.textContent = S.features.collision ? '…' : 'this server has no POST /collision'; requestRender(); return; }
  writeLater('collision', () => showCollisionText(res, colliding));
  const cl = res.closest;
  if (cl && cl.point_a && cl.point_b) {
    // Witness points in the base frame, [x, y, z] in metres.
    const [a, b] = [cl.point_a, cl.point_b].map((p) => (Array.isArray(p) ? p : [p.x, p.y, p.z]));
    const pos = closestLine.geometry.attributes.position;
    pos.setXYZ(0, a[0], a[1], a[2]);
    pos.setXYZ(1, b[0], b[1], b[2]);
    pos.needsUpdate = true;
    closestLine.geometry.computeBoundingSphere();
    closestLine.visible = true;
  } else {
    closestLine.visible = false;
  }
  requestRender(!recoloured);
}

function showCollisionText(res, colliding) {
  const info = $('collision-info');
  const lines = [];
  lines.push(colliding.length ? `IN COLLISION: ${colliding.length} pair(s)` : 'no collision');
  for (const c of colliding.slice(0, 8)) lines.push(`  ${c.a} – ${c.b}${c.depth != null ? ` (${(c.depth * 1000).toFixed(1)} mm deep)` : ''}`);
  if (res.min_distance != null) {
    const cl = res.closest;
    lines.push(`min distance ${(res.min_distance * 1000).toFixed(1)} mm${cl ? ` (${cl.a} – ${cl.b})` : ''}`);
  }
  info.textContent = lines.join('\n');
  info.className = colliding.length ? 'bad' : 'ok';
  info.style.whiteSpace = 'pre-wrap';
}

// ---------------------------------------------------------------------------------------------
// Obstacles

function obstacleSpecs() {
  return S.obstacles.map((o) => {
    o.mesh.updateMatrix();
    return { name: o.name, shape: 'box', size: { ...o.size }, pose: matrixToPoseInput(o.mesh.matrix) };
  });
}

function addObstacle(spec) {
  const size = spec.size || { x: 0.2, y: 0.2, z: 0.2 };
  if (![size.x, size.y, size.z].every((v) => Number.isFinite(v) && v > 0)) throw new Error('addObstacle: size needs x, y, z > 0 [m]');
  const name = spec.name || `box${S.obstacles.length + 1}`;
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(size.x, size.y, size.z), new THREE.MeshPhongMaterial({ color: 0x8899aa, transparent: true, opacity: 0.8, flatShading: true }));
  const p = (spec.pose && spec.pose.position) || { x: 0.8, y: 0, z: 0 };
  mesh.position.set(p.x, p.y, p.z);
  const q = spec.pose && spec.pose.orientation;
  if (q) mesh.quaternion.set(q.x, q.y, q.z, q.w).normalize();
  mesh.name = name;
  scene.add(mesh);
  S.obstacles.push({ name, size: { ...size }, mesh });
  obstacleGizmo.attach(mesh);
  showObstacles();
  requestRender();
  return checkCollisions();
}

function clearObstacles() {
  for (const o of S.obstacles) { scene.remove(o.mesh); o.mesh.geometry.dispose(); }
  S.obstacles = [];
  obstacleGizmo.detach();
  showObstacles();
  requestRender();
  return checkCollisions();
}

function showObstacles() {
  const box = $('obstacle-list');
  box.textContent = '';
  for (const o of S.obstacles) {
    const b = document.createElement('button');
    b.textContent = `${o.name} ${o.size.x}×${o.size.y}×${o.size.z} m`;
    b.title = 'move it with the gizmo (t: translate, r: rotate)';
    b.addEventListener('click', () => { obstacleGizmo.attach(o.mesh); requestRender(); });
    box.append(b);
  }
}

// ---------------------------------------------------------------------------------------------
// Overlays: workspace cloud, manipulability ellipsoid, trajectory

async function showWorkspace() {
  if (workspaceCloud) { scene.remove(workspaceCloud); workspaceCloud.geometry.dispose(); workspaceCloud = null; }
  if (!$('show-workspace').checked) { requestRender(); return; }
  const arm = $('overlay-arm').value;
  $('overlay-info').textContent = `sampling the ${arm} arm's workspace…`;
  const res = await http('POST', '/workspace', { arm, samples: 200000, seed: 1, resolution: 0.04, max_points: 20000 });
  const pts = res.points || [];
  const xyz = new Float32Array(pts.length * 3);
  pts.forEach((p, i) => { xyz[3 * i] = p.x; xyz[3 * i + 1] = p.y; xyz[3 * i + 2] = p.z; });
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
  workspaceCloud = new THREE.Points(geo, new THREE.PointsMaterial({ color: arm === 'left' ? 0x58b4ff : 0xffb050, size: 0.012, transparent: true, opacity: 0.45, depthWrite: false }));
  scene.add(workspaceCloud);
  $('overlay-info').textContent = `workspace (${arm}): ${res.samples} samples, ${pts.length} voxels of ${(0.04).toFixed(2)} m shown, volume ${res.volume.toFixed(3)} m³`;
  requestRender();
}

const updateEllipsoid = coalesced('jacobian', async () => {
  if (!$('show-ellipsoid').checked) { ellipsoid.visible = false; requestRender(); return; }
  const arm = $('overlay-arm').value;
  const res = await call('jacobian', { arm, joints: S.joints[arm].slice() });
  const J = res.jacobian;
  // Linear velocity ellipsoid: semi-axes sqrt(eig(Jv Jvᵀ)) [m/s per rad/s], drawn at the hand.
  const A = [0, 1, 2].map((i) => [0, 1, 2].map((j) => J[i].reduce((s, v, k) => s + v * J[j][k], 0)));
  const { values, vectors } = eigenSym3(A);
  const scale = 0.25;
  const ax = values.map((v) => Math.sqrt(Math.max(v, 0)) * scale + 1e-4);
  const m = new THREE.Matrix4().set(
    vectors[0][0] * ax[0], vectors[0][1] * ax[1], vectors[0][2] * ax[2], 0,
    vectors[1][0] * ax[0], vectors[1][1] * ax[1], vectors[1][2] * ax[2], 0,
    vectors[2][0] * ax[0], vectors[2][1] * ax[1], vectors[2][2] * ax[2], 0,
    0, 0, 0, 1);
  m.setPosition(new THREE.Vector3().setFromMatrixPosition(S.handBase[arm]));
  ellipsoid.matrix.copy(m);
  ellipsoid.visible = true;
  $('overlay-info').textContent = `manipulability (${arm}) ${res.manipulability.toExponential(3)}, condition ${res.condition_number == null ? '∞' : res.condition_number.toFixed(1)}; ellipsoid of hand speed per unit joint speed, ×${scale}`;
  requestRender();
});

function showWaypoints() {
  const box = $('wp-list');
  const arm = $('overlay-arm').value;
  box.textContent = S.waypoints.length ? S.waypoints.map((w, i) => `${i + 1}. ${arm} [${w.map((v) => v.toFixed(2)).join(', ')}]`).join('\n') : 'no waypoint: pose the arm, then "add waypoint"';
  box.style.whiteSpace = 'pre';
}

async function planTrajectory() {
  const arm = $('overlay-arm').value;
  if (S.waypoints.length < 2) { $('traj-info').textContent = 'at least 2 waypoints'; return; }
  const res = await http('POST', '/trajectory', { arm, waypoints: S.waypoints, dt: 0.02 });
  const positions = res.positions.map(jointsArray);
  S.trajectory = { arm, times: res.times, positions, duration: res.duration };
  const slider = $('traj-time');
  slider.max = res.duration;
  slider.step = 'any';
  slider.value = 0;
  slider.disabled = false;
  // The hand's path: batch FK of the samples (at most 500 of them).
  const stride = Math.max(1, Math.ceil(positions.length / 500));
  const configurations = positions.filter((_, i) => i % stride === 0 || i === positions.length - 1);
  const fk = await http('POST', '/fk', { arm, configurations });
  if (handPath) { scene.remove(handPath); handPath.geometry.dispose(); }
  const pts = fk.results.map((r) => new THREE.Vector3(r.pose.position.x, r.pose.position.y, r.pose.position.z));
  handPath = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0xffe066 }));
  scene.add(handPath);
  $('traj-info').textContent = `${S.waypoints.length} waypoints, ${res.profile}, ${res.duration.toFixed(2)} s, within limits: ${res.within_limits}`;
  requestRender();
}

function trajectoryAt(t) {
  const tr = S.trajectory;
  if (!tr) return null;
  let i = tr.times.findIndex((x) => x >= t);
  if (i < 0) i = tr.times.length - 1;
  return tr.positions[i];
}

let playing = null;
function play() {
  if (!S.trajectory) return;
  if (playing) { cancelAnimationFrame(playing); playing = null; return; }
  const slider = $('traj-time');
  const start = performance.now() - Number(slider.value) * 1000;
  const step = () => {
    const t = (performance.now() - start) / 1000;
    slider.value = Math.min(t, S.trajectory.duration);
    setArmFromTrajectory(Number(slider.value));
    playing = t < S.trajectory.duration ? requestAnimationFrame(step) : null;
  };
  playing = requestAnimationFrame(step);
}

function setArmFromTrajectory(t) {
  const q = trajectoryAt(t);
  if (!q) return;
  const arm = S.trajectory.arm;
  S.joints[arm] = q.slice();
  S.driver[arm] = 'joints';
  showJointValues(arm);
  moveArm(arm);
}

// ---------------------------------------------------------------------------------------------
// Automation

function checkJoints(arm, array) {
  if (!ARMS.includes(arm)) throw new Error(`arm must be left or right, not ${arm}`);
  const q = Array.isArray(array) ? array : jointsArray(array || {});
  if (q.length !== 7 || !q.every(Number.isFinite)) throw new Error('joints: 7 finite numbers [rad] in the order s0 s1 e0 e1 w0 w1 w2');
  q.forEach((v, k) => {
    const [lo, hi] = S.limits[arm][k];
    if (v < lo - 1e-9 || v > hi + 1e-9) throw new Error(`${arm}_${JOINTS[k]} = ${v} is outside [${lo}, ${hi}]`);
  });
  return q;
}

viewer.state = () => ({
  joints: { left: jointsObject(S.joints.left), right: jointsObject(S.joints.right) },
  pose: { left: S.pose.left, right: S.pose.right },
  frame: S.frame,
  head_pan: S.headPan,
  collisions: (S.collision && S.collision.colliding) || [],
  in_collision: S.collision ? Boolean(S.collision.in_collision) : null,
  min_distance: S.collision && S.collision.min_distance != null ? S.collision.min_distance : null,
  ik: { left: S.ik.left, right: S.ik.right },
  obstacles: S.obstacles.map((o) => o.name),
  features: { ...S.features },
  triangles: S.triangles || null,
  shapes: S.shapes || null,
  local_fk: { left: S.kin.left ? S.kin.left.ok : null, right: S.kin.right ? S.kin.right.ok : null },
});

viewer.setJoints = async (arm, array) => {
  const q = checkJoints(arm, array);
  S.joints[arm] = q.slice();
  S.driver[arm] = 'joints';
  showJointValues(arm);
  await moveArm(arm);
  await settled();
  await nextFrame();
  return viewer.state();
};

viewer.setTarget = async (arm, pose) => {
  if (!ARMS.includes(arm)) throw new Error(`arm must be left or right, not ${arm}`);
  const m = poseInputToBase(arm, pose, targets[arm].quaternion);
  placeTarget(arm, m, true);
  S.driver[arm] = 'target';
  await trackTarget(arm);
  await settled();
  await nextFrame();
  return viewer.state();
};

viewer.setHeadPan = async (rad) => {
  if (!S.head) throw new Error('setHeadPan: this robot has no head_pan joint');
  if (!Number.isFinite(rad) || rad < S.head.lower - 1e-9 || rad > S.head.upper + 1e-9) throw new Error(`head_pan = ${rad} is outside [${S.head.lower}, ${S.head.upper}]`);
  await setHeadPan(rad);
  await settled();
  await nextFrame();
  return viewer.state();
};
viewer.addObstacle = async (spec) => { await addObstacle(spec || {}); await settled(); return viewer.state(); };
viewer.clearObstacles = async () => { await clearObstacles(); await settled(); return viewer.state(); };
viewer.settled = settled;
viewer.nextFrame = nextFrame;
viewer.rested = rested;
viewer.pixelRatio = () => renderer.getPixelRatio();
// For tests: where a hand target is on the canvas [CSS px from its top left], and which overlays show.
viewer._project = (arm) => {
  const v = new THREE.Vector3().setFromMatrixPosition(targets[arm].matrixWorld).project(camera);
  return [((v.x + 1) / 2) * canvas.clientWidth, ((1 - v.y) / 2) * canvas.clientHeight];
};
viewer._debug = () => ({ scene, renderer, camera, THREE, gizmos, targets });
// For tests: the drawing buffer as it is (the last frame) against a full redraw of the scene now.
viewer._compareFullRedraw = () => {
  const gl = renderer.getContext();
  const w = canvas.width;
  const h = canvas.height;
  const read = () => { const px = new Uint8Array(w * h * 4); gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px); return px; };
  const before = read();
  const partial = lastPartial;
  renderer.render(scene, camera);
  lastPartial = false;
  const after = read();
  let differing = 0;
  let max = 0;
  for (let i = 0; i < before.length; i += 4) {
    const d = Math.max(Math.abs(before[i] - after[i]), Math.abs(before[i + 1] - after[i + 1]), Math.abs(before[i + 2] - after[i + 2]));
    if (d) { differing++; max = Math.max(max, d); }
  }
  return { partial, width: w, height: h, differing, max };
};
viewer._overlays = () => ({ ellipsoid: ellipsoid.visible, workspace: Boolean(workspaceCloud), path: Boolean(handPath) });

// ---------------------------------------------------------------------------------------------
// Start

function wire() {
  $('frame').addEventListener('change', () => { S.frame = $('frame').value; ARMS.forEach(updateArm); });
  $('unit').addEventListener('change', () => { S.unit = $('unit').value; ARMS.forEach((a) => { showJointValues(a); showPose(a); }); showHeadValue(); });
  $('gizmos').addEventListener('change', () => {
    const on = $('gizmos').checked;
    for (const arm of ARMS) { gizmos[arm].enabled = on; gizmos[arm].getHelper().visible = on; targets[arm].visible = on; }
    requestRender();
  });
  for (const name of Object.keys(POSES)) {
    $(`pose-${name}`).addEventListener('click', () => {
      for (const arm of ARMS) {
        S.joints[arm] = POSES[name][arm].map((v, k) => Math.min(S.limits[arm][k][1], Math.max(S.limits[arm][k][0], v)));
        S.driver[arm] = 'joints';
        showJointValues(arm);
        moveArm(arm);
      }
    });
  }
  $('add-box').addEventListener('click', () => addObstacle({ size: { x: 0.2, y: 0.2, z: 0.2 }, pose: { position: { x: 0.75, y: 0.3, z: 0.1 } } }));
  $('add-table').addEventListener('click', () => addObstacle({ name: `table${S.obstacles.length + 1}`, size: { x: 0.8, y: 1.4, z: 0.05 }, pose: { position: { x: 0.95, y: 0, z: -0.2 } } }));
  $('clear-obstacles').addEventListener('click', () => clearObstacles());
  $('show-workspace').addEventListener('change', () => showWorkspace().catch(showError));
  $('show-ellipsoid').addEventListener('change', () => updateEllipsoid());
  $('overlay-arm').addEventListener('change', () => {
    S.waypoints = [];
    showWaypoints();
    if ($('show-workspace').checked) showWorkspace().catch(showError);
    updateEllipsoid();
  });
  $('wp-add').addEventListener('click', () => { S.waypoints.push(S.joints[$('overlay-arm').value].slice()); showWaypoints(); });
  $('wp-clear').addEventListener('click', () => { S.waypoints = []; S.trajectory = null; $('traj-time').disabled = true; if (handPath) { scene.remove(handPath); handPath = null; } showWaypoints(); requestRender(); });
  $('traj-plan').addEventListener('click', () => planTrajectory().catch(showError));
  $('traj-play').addEventListener('click', play);
  $('traj-time').addEventListener('input', () => { interacting(); setArmFromTrajectory(Number($('traj-time').value)); });
}

async function start() {
  // The meshes load while the model and the API description arrive; they are used only for the
  // embedded robot (a --urdf robot is drawn from its collision shapes).
  const shapesOnly = /[?&]shapes=collision/.test(location.search);
  boot.waiting('the model (GET /robot, GET /openapi.json, /viewer/robot/robot.json)', 'the server does not answer: is it still running? See its log');
  const manifest = http('GET', '/viewer/robot/robot.json');
  const meshes = shapesOnly ? null : loadMeshes(manifest);
  if (meshes) meshes.catch(() => {});
  const [robot, doc, description] = await Promise.all([http('GET', '/robot'), http('GET', '/openapi.json'), manifest]);
  metrics.marks.model = performance.now();
  S.robot = robot;
  S.head = readHead(description);
  const paths = doc.paths || {};
  const text = JSON.stringify(doc);
  S.features = {
    collision: '/collision' in paths,
    ws: '/ws' in paths,
    trajectory: '/trajectory' in paths,
    workspace: '/workspace' in paths,
    jacobian: '/jacobian' in paths,
    ikAvoid: text.includes('"avoid_collisions"'),
  };
  // A browser cannot put the bearer token in a WebSocket upgrade's Authorization header, and the
  // server takes it only there: with a token the page stays on POST.
  if (token) S.features.ws = false;
  if (S.features.ws) {
    boot.waiting('the WebSocket stream (GET /ws)', 'a proxy may be holding the upgrade; the page goes on over HTTP when it fails');
    await stream.open().catch(() => { S.features.ws = false; });
  }
  buildPanel();
  wire();
  showWaypoints();
  if (!S.features.ikAvoid) {
    // This server's /ik takes no avoid_collisions: say so rather than offer a switch that does nothing.
    $('avoid').checked = false;
    $('avoid').disabled = true;
    $('avoid').parentElement.title = "this server's POST /ik has no avoid_collisions";
  }
  if (!S.features.collision) {
    $('avoid').disabled = true;
    $('collision-info').textContent = 'this server has no POST /collision';
  }
  const useMeshes = robot.source === 'embedded' && !shapesOnly;
  if (useMeshes) {
    boot.waiting('the robot meshes (/viewer/robot/robot.glb)', 'the meshes are slow to arrive: is the connection to the server slow?');
    await buildFromMeshes(meshes);
  }
  placeHead();
  metrics.marks.meshes = performance.now();
  boot.waiting('the first poses (POST /fk)', 'the server does not answer: is it still running? See its log');
  await Promise.all(ARMS.map(updateArm));
  metrics.marks.fk = performance.now();
  if (!useMeshes) {
    const first = {};
    for (const arm of ARMS) {
      first[arm] = {};
      for (const [name, g] of frames) if (name.startsWith(`${arm}:`)) first[arm][name.slice(arm.length + 1)] = g.matrix.clone();
    }
    buildFromShapes(first);
  }
  boot.waiting('the first frame (WebGL drawing)', 'the browser is drawing slowly or not at all: a software renderer can take several seconds, a hidden tab draws nothing');
  requestAnimationFrame(loop);
  await settled();
  await nextFrame();
  metrics.t_ready_ms = performance.now();
  viewer.ready = true;
  let drawnAs = `${S.triangles} triangles`;
  if (!useMeshes) {
    const sh = S.shapes;
    drawnAs = sh && sh.drawn ? `${sh.drawn} collision shapes${sh.skipped.length ? ` (${sh.skipped.length} not drawn: meshes, whose vertices GET /robot does not list)` : ''}` : 'stick figure (GET /robot lists no collision shapes)';
  }
  setStatus(`${robot.name} (${robot.source}) · ${drawnAs} · ${S.features.ws ? 'WebSocket' : 'HTTP'}${S.features.collision ? ' · collisions' : ''}`);
  $('hud').textContent = 'drag: orbit · gizmo: move a hand target (t translate, r rotate)';
}

start().catch((e) => {
  boot.failed();
  showError(e);
  if (e.status === 401) setStatus('this server wants a token: open /#token=YOUR_TOKEN', true);
});
