// unseam drape viewer: shows the glTF binary embedded in the page, orbitable, with no network.
//
// The page (written by crates/drape/src/viewer.rs) holds:
//   <div id="unseam-view">                      where the canvas goes
//   <div id="unseam-status">                    status line (loading / loaded / error)
//   <script id="unseam-glb" type="application/octet-stream">BASE64</script>
// This script decodes the base64 glb, parses it with three.js' GLTFLoader (embedded PNG textures
// become blob: URLs, never a network request), frames the camera on the model's bounding box,
// lights it, and hands the view to OrbitControls. When the first frame is drawn it sets
// `window.__unseamReady = true` and `data-state="ready"` on <body>; on any failure it shows the
// message, sets `window.__unseamError` and `data-state="error"`, and calls console.error.

import {
  Box3,
  Color,
  DirectionalLight,
  HemisphereLight,
  PerspectiveCamera,
  Scene,
  Sphere,
  Vector3,
  WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0xdcdcdc; // neutral light grey: print colours read true against it
const FOV_DEG = 35;
// The camera looks at the model from the front (+z, the body's facing direction), a little from
// the right and from above, far enough for the bounding sphere to fill the view.
const VIEW_DIRECTION = new Vector3(0.45, 0.25, 1).normalize();
// garment3d.glb's body proxy node (crates/drape/src/glb.rs BODY_NODE): shown, but the camera is
// framed on the garment alone.
const BODY_NODE = 'body_proxy';
const MARGIN = 1.12; // room for the title and status lines

function setStatus(text, state) {
  const status = document.getElementById('unseam-status');
  if (status) status.textContent = text;
  document.body.dataset.state = state;
}

function fail(err) {
  const message = 'Could not show the model: ' + (err && err.message ? err.message : String(err));
  window.__unseamError = message;
  setStatus(message, 'error');
  console.error(message);
}

function decodeBase64(text) {
  const bin = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

// Camera distance along `dir` (unit, from the target towards the camera) at which every corner
// of `box` lies inside the view frustum, looking at `target`.
function fitDistance(box, target, dir, camera) {
  const tanV = Math.tan((camera.fov * Math.PI) / 360);
  const tanH = tanV * camera.aspect;
  const up = new Vector3(0, 1, 0);
  const right = new Vector3().crossVectors(up, dir).normalize();
  const trueUp = new Vector3().crossVectors(dir, right);
  let distance = 0;
  const corner = new Vector3();
  for (let i = 0; i < 8; i++) {
    corner.set(
      i & 1 ? box.max.x : box.min.x,
      i & 2 ? box.max.y : box.min.y,
      i & 4 ? box.max.z : box.min.z,
    );
    corner.sub(target);
    const toward = corner.dot(dir);
    const x = Math.abs(corner.dot(right));
    const y = Math.abs(corner.dot(trueUp));
    distance = Math.max(distance, toward + x / tanH, toward + y / tanV);
  }
  return MARGIN * distance;
}

function isBody(o) {
  for (let p = o; p; p = p.parent) if (p.name === BODY_NODE) return true;
  return false;
}

// The garment's meshes (everything but the body proxy), their triangles and bounding box.
function garmentOf(root) {
  const box = new Box3();
  let triangles = 0;
  let meshes = 0;
  let body = false;
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    if (!o.isMesh || !o.geometry) return;
    if (isBody(o)) {
      body = true;
      return;
    }
    meshes += 1;
    const g = o.geometry;
    triangles += (g.index ? g.index.count : g.attributes.position.count) / 3;
    box.expandByObject(o);
  });
  if (box.isEmpty()) box.setFromObject(root);
  return { box, meshes, triangles, body };
}

async function show() {
  const source = document.getElementById('unseam-glb');
  const host = document.getElementById('unseam-view');
  if (!source || !host) throw new Error('the page has no embedded model (#unseam-glb)');
  const data = decodeBase64(source.textContent || '');
  if (data.byteLength === 0) throw new Error('the embedded model is empty');
  const magic = String.fromCharCode(...new Uint8Array(data, 0, Math.min(4, data.byteLength)));
  if (magic !== 'glTF') throw new Error('the embedded data is not a glTF binary (.glb)');

  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setSize(host.clientWidth, host.clientHeight);
  host.appendChild(renderer.domElement);

  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  scene.add(new HemisphereLight(0xffffff, 0x8a8a8a, 1.6));
  const camera = new PerspectiveCamera(FOV_DEG, host.clientWidth / host.clientHeight, 0.01, 100);
  // Key light rides with the camera (the side you look at is always lit); a fill from behind.
  const key = new DirectionalLight(0xffffff, 1.6);
  key.position.set(0.5, 1, 1);
  key.target.position.set(0, 0, -1); // shines along the view, from above right of the camera
  camera.add(key, key.target);
  scene.add(camera);
  const back = new DirectionalLight(0xffffff, 0.6);
  back.position.set(-1, 0.5, -1);
  scene.add(back);

  const gltf = await new GLTFLoader().parseAsync(data, '');
  scene.add(gltf.scene);

  const { box, meshes, triangles, body } = garmentOf(gltf.scene);
  if (box.isEmpty()) throw new Error('the model has no geometry');
  const sphere = box.getBoundingSphere(new Sphere());
  const radius = Math.max(sphere.radius, 1e-3);
  const fit = fitDistance(box, sphere.center, VIEW_DIRECTION, camera);
  const distance = Math.max(fit, radius / 50);
  camera.position.copy(sphere.center).addScaledVector(VIEW_DIRECTION, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  controls.minDistance = radius * 0.2;
  controls.maxDistance = distance * 10;
  controls.update();

  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    camera.aspect = host.clientWidth / host.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(host.clientWidth, host.clientHeight);
    render();
  });
  render();

  const size = box.getSize(new Vector3());
  const cm = (v) => (v * 100).toFixed(1);
  setStatus(
    `${meshes} pieces${body ? ' on the body proxy' : ''}, ${triangles} triangles, ` +
      `${cm(size.x)} × ${cm(size.y)} × ${cm(size.z)} cm · drag: orbit, scroll: zoom, ` +
      'right-drag: pan',
    'ready',
  );
  requestAnimationFrame(() => {
    window.__unseamReady = true;
  });
}

function start() {
  show().catch(fail);
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
