// The RoomPainter run page: the textured room, unlit (textures as painted) or lit (the GLB's own standard
// materials, with the PBR maps where the run made them, under a room environment light), orbit and walk
// cameras, the texture modes (final, stage 1, painted coverage), per-instance visibility, the run's prompt,
// model, metrics and contact sheets, and live progress while the run paints. Everything comes from the run
// folder through the server.
//
// URL parameters: ?view=N starts from preview camera N (default: the preview that sees the most instances,
// info.start_view), ?ui=0 hides the panel (for screenshots), ?lit=1 starts lit.
// window.roompainter reports the page's state for tests: {ready, meshes, textures, instances, errors, lit,
// pbrMaterials (meshes shown with a roughness and a metalness map)}.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { PointerLockControls } from 'three/addons/controls/PointerLockControls.js';

const state = window.roompainter = { ready: false, meshes: 0, textures: 0, instances: 0, errors: [], lit: false,
  pbrMaterials: 0 };
window.addEventListener('error', (e) => state.errors.push(String(e.message || e)));
window.addEventListener('unhandledrejection', (e) => state.errors.push(String(e.reason)));

const params = new URLSearchParams(location.search);
if (params.get('ui') === '0') document.body.classList.add('noui');
const $ = (id) => document.getElementById(id);
const api = (p) => fetch(p, { cache: 'no-store' }).then((r) => {
  if (!r.ok) throw new Error(`${p}: HTTP ${r.status}`);
  return r.json();
});

const canvas = $('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x000000);
const camera = new THREE.PerspectiveCamera(70, 1, 0.02, 100);
const orbit = new OrbitControls(camera, canvas);
const walk = new PointerLockControls(camera, document.body);
const keys = new Set();
let info = null, room = null, stamp = null, mode = 'final', lit = params.get('lit') === '1';
const perInstance = new Map();      // index -> {meshes: [], final: Texture, stage1, mask}
let environment = null;             // the lit mode's environment map, made on first use
const loader = new THREE.TextureLoader();

function asPainted(tex) {
  // As the project's own renderer samples them: bilinear, no mipmaps; sRGB values shown as stored.
  tex.flipY = false;
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.minFilter = THREE.LinearFilter;
  tex.magFilter = THREE.LinearFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}

function loadTexture(url) {
  return new Promise((resolve, reject) => loader.load(url, (t) => resolve(asPainted(t)), undefined,
    () => reject(new Error(`${url}: texture did not load`))));
}

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}

function setCamera(i) {
  const c = info && info.cameras[i];
  if (!c) return;
  camera.fov = c.fov_deg;
  camera.near = c.near;
  camera.far = c.far;
  camera.up.set(...c.up);
  camera.position.set(...c.eye);
  orbit.target.set(...c.target);
  camera.lookAt(...c.target);
  orbit.update();
  resize();
}

function setLighting() {
  // Lit: each mesh's material as the GLB has it (MeshStandardMaterial: base colour, roughness and metalness
  // maps), lit by a room environment; unlit: the painted texture on a basic material.
  if (lit && !environment) {
    const pmrem = new THREE.PMREMGenerator(renderer);
    environment = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
    pmrem.dispose();
  }
  scene.environment = lit ? environment : null;
  renderer.toneMapping = lit ? THREE.ACESFilmicToneMapping : THREE.NoToneMapping;
  let pbr = 0;
  for (const inst of perInstance.values()) {
    for (const m of inst.meshes) {
      m.material = lit ? m.userData.standard : m.userData.basic;
      if (lit && m.material.roughnessMap && m.material.metalnessMap) pbr += 1;
    }
  }
  state.lit = lit;
  state.pbrMaterials = pbr;
}

async function applyMode() {
  for (const [k, inst] of perInstance) {
    let tex = inst.final;
    const meta = info.instances.find((x) => x.index === k);
    if (mode === 'final' && info.pbr && meta && meta.texture) {
      // The GLB's base colour is the albedo where the run made PBR maps: unlit shows the painting itself.
      inst.painted = inst.painted || await loadTexture(`files/${meta.texture}`);
      tex = inst.painted;
    } else if (mode === 'stage1' && meta && meta.stage1_texture) {
      inst.stage1 = inst.stage1 || await loadTexture(`files/${meta.stage1_texture}`);
      tex = inst.stage1;
    } else if (mode === 'mask' && meta) {
      inst.mask = inst.mask || await loadTexture(meta.mask);
      tex = inst.mask;
    }
    for (const m of inst.meshes) { m.userData.basic.map = tex; m.userData.basic.needsUpdate = true; }
  }
  setLighting();
}

function instanceIndex(gltf, mesh) {
  // A user's own glTF given back (export_gltf.py) names the instance in its materials' extras; the export of
  // other inputs names its meshes "<k>_<name>" (k: the instance's index, three digits).
  const k = mesh.material && mesh.material.userData ? mesh.material.userData.roompainter_instance : undefined;
  if (Number.isInteger(k)) return k;
  const a = gltf.parser.associations.get(mesh);
  const def = a && a.meshes !== undefined ? gltf.parser.json.meshes[a.meshes] : null;
  const m = def && /^(\d{3})_/.exec(def.name || '');
  return m ? parseInt(m[1], 10) : -1;
}

async function loadRoom() {
  if (!info.glb) return;
  const gltf = await new GLTFLoader().loadAsync(`files/${info.glb}?t=${info.status.stamp}`);
  if (room) scene.remove(room);
  perInstance.clear();
  room = gltf.scene;
  let meshes = 0, textures = 0;
  room.traverse((o) => {
    if (!o.isMesh) return;
    const k = instanceIndex(gltf, o);
    o.userData.standard = o.material;
    o.material.side = THREE.DoubleSide;
    const map = o.material.map ? asPainted(o.material.map.clone()) : null;
    o.userData.basic = o.material = new THREE.MeshBasicMaterial({ map, side: THREE.DoubleSide });
    meshes += 1;
    if (map) textures += 1;
    if (!perInstance.has(k)) perInstance.set(k, { meshes: [], final: map });
    perInstance.get(k).meshes.push(o);
  });
  scene.add(room);
  state.meshes = meshes;
  state.textures = textures;
  state.instances = perInstance.size;
  buildInstanceList();
  await applyMode();
}

function buildInstanceList() {
  const box = $('instances');
  box.innerHTML = '';
  for (const meta of info.instances) {
    const label = document.createElement('label');
    const cb = document.createElement('input');
    cb.type = 'checkbox';
    cb.checked = true;
    cb.dataset.index = meta.index;
    cb.addEventListener('change', () => {
      for (const m of (perInstance.get(meta.index) || { meshes: [] }).meshes) m.visible = cb.checked;
    });
    label.append(cb, ` ${meta.name} `);
    const cat = document.createElement('span');
    cat.className = 'cat';
    cat.textContent = `${meta.category}${meta.edited ? ' (edited)' : ''}`;
    label.append(cat);
    box.append(label);
  }
}

function showInfo() {
  $('title').textContent = info.title;
  $('prompt').textContent = info.prompt ? `“${info.prompt}”` : '';
  $('model').textContent = `model: ${info.model || '?'}`;
  $('note').hidden = !info.note;
  $('note').textContent = info.note ? `Note: ${info.note}.` : '';
  const t = $('metrics');
  t.innerHTML = '';
  for (const [k, v] of Object.entries(info.metrics)) {
    const tr = t.insertRow();
    tr.insertCell().textContent = k;
    tr.insertCell().textContent = typeof v === 'number' ? (Number.isInteger(v) ? v : v.toFixed(4)) : String(v);
  }
  // The reference images the run was painted from, beside the room (the room's, then each instance's own).
  const refs = $('references');
  refs.innerHTML = '';
  for (const r of info.references || []) {
    const fig = document.createElement('figure');
    const img = document.createElement('img');
    img.src = `files/${r.file}`;
    img.alt = img.title = r.instance ? `reference of ${r.instance}` : 'reference of the room';
    const cap = document.createElement('figcaption');
    cap.textContent = (r.instance ? `${r.instance}: ` : 'reference: ') + r.image.split('/').pop();
    fig.append(img, cap);
    refs.append(fig);
  }
  const sheets = $('sheets');
  sheets.innerHTML = '';
  for (const [name, rel] of Object.entries(info.sheets)) {
    const a = document.createElement('a');
    a.href = `files/${rel}`;
    a.target = '_blank';
    const img = document.createElement('img');
    img.src = `files/${rel}?t=${info.status.stamp}`;
    img.alt = `${name} contact sheet`;
    img.title = `${name} contact sheet`;
    a.append(img);
    sheets.append(a);
  }
  const sel = $('camera');
  sel.innerHTML = '';
  info.cameras.forEach((c, i) => sel.add(new Option(
    `preview view ${i}` + (c.instances_seen ? ` (${c.instances_seen} instances)` : ''), String(i))));
  $('status').textContent = info.status.message;
}

async function refresh(first) {
  info = await api('api/info');
  stamp = info.status.stamp;
  showInfo();
  await loadRoom();
  if (first) {
    const asked = parseInt(params.get('view') ?? '', 10);
    const v = Number.isFinite(asked) ? asked : (info.start_view || 0);
    setCamera(v);
    $('camera').value = String(v);
  }
  renderer.render(scene, camera);
  state.ready = Boolean(room) || !info.glb;
  document.body.dataset.ready = state.ready ? '1' : '0';
}

async function poll() {
  try {
    const st = await api('api/status');
    $('status').textContent = st.message;
    if (st.complete && st.stamp !== stamp) await refresh(false);
  } catch (e) {
    $('status').textContent = `server unreachable (${e.message})`;
  }
  setTimeout(poll, 2000);
}

document.querySelectorAll('input[name=mode]').forEach((r) => r.addEventListener('change', async () => {
  mode = r.value;
  await applyMode();
}));
document.querySelectorAll('input[name=lighting]').forEach((r) => {
  r.checked = (r.value === 'lit') === lit;
  r.addEventListener('change', () => { lit = r.value === 'lit'; setLighting(); });
});
$('camera').addEventListener('change', (e) => setCamera(parseInt(e.target.value, 10)));
$('walk').addEventListener('click', () => walk.lock());
walk.addEventListener('lock', () => { orbit.enabled = false; });
walk.addEventListener('unlock', () => {
  orbit.enabled = true;
  const dir = new THREE.Vector3();
  camera.getWorldDirection(dir);
  orbit.target.copy(camera.position).add(dir);
  orbit.update();
});
document.addEventListener('keydown', (e) => keys.add(e.code));
document.addEventListener('keyup', (e) => keys.delete(e.code));
window.addEventListener('resize', resize);

const clock = new THREE.Clock();
function frame() {
  const dt = Math.min(clock.getDelta(), 0.1);
  if (walk.isLocked) {
    const speed = 1.5 * dt;           // metres per second
    if (keys.has('KeyW')) walk.moveForward(speed);
    if (keys.has('KeyS')) walk.moveForward(-speed);
    if (keys.has('KeyD')) walk.moveRight(speed);
    if (keys.has('KeyA')) walk.moveRight(-speed);
  }
  resize();
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}

refresh(true).then(() => { frame(); poll(); }).catch((e) => {
  state.errors.push(String(e.message || e));
  $('status').textContent = `could not load the run: ${e.message}`;
  document.body.dataset.ready = 'error';
});
