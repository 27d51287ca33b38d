// The tauwalk viewer: plays a run's scene.glb (served by `tauwalk view DIR` under /run/) with the
// footprints of trace.json on the ground and each decision labelled at its obstacle from the
// moment it was made. URL parameters: t (start time, s), paused (1), speed, follow (an actor id,
// or "none" for a free orbit camera).
//
// World axes are glTF's and tauwalk's: Y up, metres; a trace position [x, z] is (x, 0, z).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const kFootColour = { left: 0x2f6fd6, right: 0xd8513b };
const kDecisionColour = { step_over: 0xb86f00, walk_around: 0x557530 };  // As in viewer.css.
const kFootWidth = 0.1;          // [m] drawn width of a footprint
const kLabelSeconds = 4.0;       // A decision label stays this long after it was made. [s]
// Labels float this far above their obstacle's top, and at least above a walker's head, on a pin
// down to the obstacle, so that they never cover the feet crossing it. [m]
const kLabelLift = 0.35;
const kLabelLowest = 2.1;
const kFrameStep = 1 / 30;       // The arrow keys move this far in time. [s]

const params = new URLSearchParams(location.search);
const ui = {
  view: document.getElementById('view'),
  labels: document.getElementById('labels'),
  status: document.getElementById('status'),
  sceneName: document.getElementById('scene-name'),
  play: document.getElementById('play'),
  scrub: document.getElementById('scrub'),
  clock: document.getElementById('clock'),
  speed: document.getElementById('speed'),
  camera: document.getElementById('camera'),
  footprints: document.getElementById('footprints'),
};

// What tests and scripts can drive (window.tauwalk); filled in as the run loads.
const api = { ready: false, error: null };
window.tauwalk = api;

function fail(message) {
  api.error = message;
  ui.status.textContent = message;
  ui.status.classList.add('error');
  console.error(`tauwalk viewer: ${message}`);
}

async function fetchJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.json();
}

function loadGlb(url) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().load(url, resolve, undefined,
        (e) => reject(new Error(`${url}: ${e.message || e}`)));
  });
}

// The heading of a trace yaw as three.js turns an object about +Y (both right-handed, +X toward
// -Z), from a foot's swing when it moved, else `fallback`.
function swingYaw(step, fallback) {
  const dx = step.to[0] - step.from[0];
  const dz = step.to[1] - step.from[1];
  return Math.hypot(dx, dz) > 1e-3 ? Math.atan2(-dz, dx) : fallback;
}

// Every footprint of every actor in landing order, one instanced mesh per foot: drawing the prints
// landed by time t is setting each mesh's count, however many actors there are.
class Footprints {
  constructor(trace, parent) {
    const prints = { left: [], right: [] };
    for (const actor of trace.actors) {
      let yaw = 0;
      for (const step of actor.footsteps) {
        yaw = swingYaw(step, yaw);
        prints[step.foot].push({ t: step.land_s, x: step.to[0], z: step.to[1], yaw,
                                 length: actor.body.foot_length });
      }
    }
    this.meshes = [];
    this.landings = [];
    const matrix = new THREE.Matrix4();
    const rotation = new THREE.Quaternion();
    const up = new THREE.Vector3(0, 1, 0);
    for (const foot of ['left', 'right']) {
      const list = prints[foot].sort((a, b) => a.t - b.t);
      const geometry = new THREE.BoxGeometry(1, 0.004, kFootWidth);
      const material = new THREE.MeshBasicMaterial({ color: kFootColour[foot] });
      const mesh = new THREE.InstancedMesh(geometry, material, Math.max(1, list.length));
      mesh.name = `footprints_${foot}`;
      list.forEach((p, i) => {
        rotation.setFromAxisAngle(up, p.yaw);
        matrix.compose(new THREE.Vector3(p.x, 0.003, p.z), rotation,
                       new THREE.Vector3(p.length, 1, 1));
        mesh.setMatrixAt(i, matrix);
      });
      mesh.count = 0;
      mesh.frustumCulled = false;
      parent.add(mesh);
      this.meshes.push(mesh);
      this.landings.push(list.map((p) => p.t));
    }
  }

  // Shows the prints of the feet landed by `t`.
  update(t, visible) {
    this.meshes.forEach((mesh, k) => {
      mesh.visible = visible;
      mesh.count = upperBound(this.landings[k], t);
    });
  }
}

// The number of values of the sorted array `values` that are <= x.
function upperBound(values, x) {
  let lo = 0;
  let hi = values.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (values[mid] <= x) lo = mid + 1; else hi = mid;
  }
  return lo;
}

// The decisions of every actor as labels over their obstacles, each shown from when it was made
// for kLabelSeconds.
class DecisionLabels {
  constructor(trace, sceneDesc, container, parent) {
    const obstacles = new Map(sceneDesc.obstacles.map((o) => [o.id, o]));
    this.labels = [];
    for (const actor of trace.actors) {
      for (const d of actor.decisions) {
        const o = obstacles.get(d.obstacle);
        if (!o) continue;
        const el = document.createElement('div');
        el.className = `decision ${d.action}`;
        el.dataset.actor = actor.id;
        el.dataset.obstacle = d.obstacle;
        el.textContent = `${actor.id}: ${d.action === 'step_over' ? 'step over' : 'walk around'} ` +
            `${d.obstacle} · τ ${d.tau_s.toFixed(2)} s · ${d.height_over_leg.toFixed(2)} L`;
        el.title = d.reason;
        el.hidden = true;
        container.appendChild(el);
        const at = new THREE.Vector3(o.center[0], Math.max(o.height + kLabelLift, kLabelLowest),
                                     o.center[1]);
        const pin = new THREE.Line(
            new THREE.BufferGeometry().setFromPoints(
                [new THREE.Vector3(o.center[0], o.height, o.center[1]), at]),
            new THREE.LineBasicMaterial({ color: kDecisionColour[d.action] }));
        pin.visible = false;
        parent.add(pin);
        this.labels.push({ el, pin, t: d.t_s, at });
      }
    }
    this.projected = new THREE.Vector3();
  }

  update(t, camera, width, height) {
    for (const label of this.labels) {
      const age = t - label.t;
      let show = age >= 0 && age <= kLabelSeconds;
      if (show) {
        this.projected.copy(label.at).project(camera);
        show = this.projected.z < 1 && Math.abs(this.projected.x) <= 1.1 &&
               Math.abs(this.projected.y) <= 1.1;
      }
      label.el.hidden = !show;
      label.pin.visible = show;
      if (!show) continue;
      label.el.style.left = `${((this.projected.x + 1) / 2 * width).toFixed(1)}px`;
      label.el.style.top = `${((1 - this.projected.y) / 2 * height).toFixed(1)}px`;
      label.el.style.opacity = age > kLabelSeconds - 0.5 ? '0.4' : '1';
    }
  }

  visibleTexts() {
    return this.labels.filter((l) => !l.el.hidden).map((l) => l.el.textContent);
  }
}

// The extent of what the actors walked (routes, footsteps, goals), and with `sceneDesc` of the
// obstacles too. [x0, z0, x1, z1]
function walkedBounds(trace, sceneDesc = null) {
  const b = [Infinity, Infinity, -Infinity, -Infinity];
  const add = (p) => {
    b[0] = Math.min(b[0], p[0]); b[1] = Math.min(b[1], p[1]);
    b[2] = Math.max(b[2], p[0]); b[3] = Math.max(b[3], p[1]);
  };
  for (const actor of trace.actors) {
    actor.route.forEach(add);
    actor.footsteps.forEach((s) => add(s.to));
    add(actor.goal);
  }
  for (const o of sceneDesc ? sceneDesc.obstacles : []) {
    const r = o.shape === 'box' ? Math.hypot(o.size[0], o.size[1]) / 2 : o.radius;
    add([o.center[0] - r, o.center[1] - r]);
    add([o.center[0] + r, o.center[1] + r]);
  }
  if (!Number.isFinite(b[0])) return [-5, -5, 5, 5];
  return b;
}

// The direction an actor sets off in, as a unit vector on the ground.
function walkingDirection(actor) {
  const to = actor.route.length > 1 ? actor.route[1] : actor.goal;
  const from = actor.route.length > 0 ? actor.route[0] : actor.footsteps[0]?.from ?? [0, 0];
  const v = new THREE.Vector3(to[0] - from[0], 0, to[1] - from[1]);
  return v.lengthSq() > 1e-9 ? v.normalize() : new THREE.Vector3(1, 0, 0);
}

function buildStage(bounds) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe3e6);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d80, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-20, 40, 25);
  scene.add(sun);
  const margin = 10;
  const sx = bounds[2] - bounds[0] + 2 * margin;
  const sz = bounds[3] - bounds[1] + 2 * margin;
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(sx, sz),
                                new THREE.MeshLambertMaterial({ color: 0xc9ccc4 }));
  ground.name = 'ground';
  ground.rotation.x = -Math.PI / 2;
  ground.position.set((bounds[0] + bounds[2]) / 2, 0, (bounds[1] + bounds[3]) / 2);
  scene.add(ground);
  // One metre squares, to judge step lengths and clearances by eye; coarser on a large ground,
  // where fine lines would only shimmer.
  const cell = Math.max(sx, sz) <= 120 ? 1 : 5;
  const size = cell * Math.ceil(Math.max(sx, sz) / cell);
  const grid = new THREE.GridHelper(size, size / cell, 0x9aa09a, 0xb4b8b0);
  grid.position.set(ground.position.x, 0.001, ground.position.z);
  scene.add(grid);
  return scene;
}

// The root joint (pelvis) of each actor's armature in the loaded glTF, by actor id.
function findPelvises(gltfScene, trace) {
  const pelvises = new Map();
  for (const actor of trace.actors) {
    const armature = gltfScene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(actor.id));
    const root = armature && armature.children.find((c) => c.isBone);
    if (root) pelvises.set(actor.id, root);
  }
  return pelvises;
}

async function main() {
  let trace;
  let sceneDesc;
  let gltf;
  try {
    [trace, sceneDesc, gltf] = await Promise.all(
        [fetchJson('/run/trace.json'), fetchJson('/run/scene.json'), loadGlb('/run/scene.glb')]);
  } catch (e) {
    fail(`could not load the run: ${e.message}`);
    return;
  }
  document.title = `tauwalk · ${trace.scene || 'run'}`;
  ui.sceneName.textContent = trace.scene || 'tauwalk';

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  ui.view.appendChild(renderer.domElement);

  // The ground under everything; the overview camera on what the actors walked (a SteerSuite
  // case's outer walls can be far away).
  const stage = buildStage(walkedBounds(trace, sceneDesc));
  const bounds = walkedBounds(trace);
  stage.add(gltf.scene);
  // A skinned body's bounds are those of its rest pose at the origin: three.js would cull a walker
  // that has walked away from there.
  gltf.scene.traverse((o) => { if (o.isSkinnedMesh) o.frustumCulled = false; });
  const footprints = new Footprints(trace, stage);
  const labels = new DecisionLabels(trace, sceneDesc, ui.labels, stage);
  const pelvises = findPelvises(gltf.scene, trace);
  const headings = new Map(trace.actors.map((a) => [a.id, walkingDirection(a)]));

  const mixer = new THREE.AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) mixer.clipAction(clip).play();
  // Folded, not spread into arguments: a trace of many thousand actors would exceed the limit.
  const duration = [...gltf.animations.map((c) => c.duration), ...trace.actors.map((a) => a.time_s)]
      .reduce((most, d) => Math.max(most, d), 0);

  const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 2000);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  const centre = new THREE.Vector3((bounds[0] + bounds[2]) / 2, 0, (bounds[1] + bounds[3]) / 2);
  const extent = Math.max(bounds[2] - bounds[0], bounds[3] - bounds[1], 6);

  // Camera: a free orbit over the whole run, or following one actor's pelvis from its side (the
  // user can still orbit round it, and the camera keeps that offset as the actor walks on).
  let followed = null;
  const lastTarget = new THREE.Vector3();
  function frameAll() {
    followed = null;
    controls.target.copy(centre);
    // Steeply from above (about 75 degrees), so that tall buildings hide little of the ground.
    camera.position.set(centre.x, 1.1 * extent, centre.z + 0.3 * extent);
    controls.update();
  }
  // Following starts behind the actor's right shoulder, far enough to see the coming few steps
  // and the obstacle being decided about (about 3 s ahead at walking speed).
  function follow(id) {
    const pelvis = pelvises.get(id);
    if (!pelvis) { frameAll(); return; }
    followed = pelvis;
    pelvis.getWorldPosition(lastTarget);
    const heading = headings.get(id);
    const right = new THREE.Vector3(-heading.z, 0, heading.x);
    controls.target.copy(lastTarget);
    camera.position.copy(lastTarget).addScaledVector(heading, -3.5).addScaledVector(right, 6.0);
    camera.position.y = 2.6;
    controls.update();
  }
  for (const actor of trace.actors) {
    if (!pelvises.has(actor.id)) continue;
    const option = document.createElement('option');
    option.value = actor.id;
    option.textContent = `follow ${actor.id}`;
    ui.camera.appendChild(option);
  }

  let t = Math.min(Math.max(Number(params.get('t')) || 0, 0), duration);
  let playing = params.get('paused') !== '1';
  let speed = Number(params.get('speed')) || 1;
  ui.speed.value = String(speed);
  ui.scrub.max = String(duration);
  ui.scrub.step = String(Math.max(0.01, duration / 2000));

  function setPlaying(on) {
    playing = on;
    ui.play.textContent = playing ? 'Pause' : 'Play';
  }
  function setTime(seconds) {
    t = Math.min(Math.max(seconds, 0), duration);
    draw();
  }
  function resize() {
    const w = ui.view.clientWidth;
    const h = ui.view.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }

  const target = new THREE.Vector3();
  function draw() {
    mixer.setTime(t);
    if (followed) {
      followed.getWorldPosition(target);
      target.y = Math.min(target.y, 1.2);
      camera.position.add(target.clone().sub(lastTarget));
      controls.target.copy(target);
      lastTarget.copy(target);
    }
    controls.update();
    footprints.update(t, ui.footprints.checked);
    camera.updateMatrixWorld();
    labels.update(t, camera, ui.view.clientWidth, ui.view.clientHeight);
    renderer.render(stage, camera);
    ui.scrub.value = String(t);
    ui.clock.textContent = `${t.toFixed(2)} / ${duration.toFixed(2)} s`;
  }

  ui.play.addEventListener('click', () => setPlaying(!playing));
  ui.scrub.addEventListener('input', () => { setPlaying(false); setTime(Number(ui.scrub.value)); });
  ui.speed.addEventListener('change', () => { speed = Number(ui.speed.value); });
  ui.camera.addEventListener('change', () => {
    if (ui.camera.value) follow(ui.camera.value); else frameAll();
    draw();
  });
  ui.footprints.addEventListener('change', draw);
  window.addEventListener('resize', () => { resize(); draw(); });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    if (e.key === ' ') { setPlaying(!playing); e.preventDefault(); }
    if (e.key === 'ArrowRight') { setPlaying(false); setTime(t + kFrameStep); }
    if (e.key === 'ArrowLeft') { setPlaying(false); setTime(t - kFrameStep); }
  });

  resize();
  const wanted = params.get('follow');
  const first = trace.actors.find((a) => pelvises.has(a.id));
  if (wanted === 'none' || (!wanted && (trace.actors.length > 5 || !first))) {
    frameAll();
  } else {
    const id = pelvises.has(wanted) ? wanted : first.id;
    ui.camera.value = id;
    follow(id);
  }
  setPlaying(playing);
  draw();

  let last = performance.now();
  function tick(now) {
    const elapsed = Math.min((now - last) / 1000, 0.1);
    last = now;
    if (playing) {
      t += elapsed * speed;
      if (t > duration) t = 0;  // Loop.
      draw();
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);

  Object.assign(api, {
    duration,
    actors: trace.actors.map((a) => a.id),
    time: () => t,
    setTime: (seconds) => { setPlaying(false); setTime(seconds); },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    follow: (id) => { if (id) follow(id); else frameAll(); ui.camera.value = id || ''; draw(); },
    actorPosition: (id) => {
      const pelvis = pelvises.get(id);
      if (!pelvis) return null;
      const p = pelvis.getWorldPosition(new THREE.Vector3());
      return [p.x, p.y, p.z];
    },
    visibleLabels: () => labels.visibleTexts(),
    footprintsShown: () => footprints.meshes.reduce((n, m) => n + m.count, 0),
  });
  ui.status.textContent = `${trace.actors.length} actor${trace.actors.length === 1 ? '' : 's'}, ` +
      `${duration.toFixed(1)} s`;
  api.ready = true;
}

main().catch((e) => fail(e.message || String(e)));
