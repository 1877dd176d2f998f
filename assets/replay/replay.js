// The replay page's script (docs/rendering.md, "Replay"): draws the run that
// sim/replay/replay_data.cpp wrote into #replay-data with three.js. The world stays; every view
// of the run (the slider) draws its robot, view pair, detections, the path driven so far and,
// for a step of the ASR loop, its predicted poses with their lines of sight and the scenes'
// relations. The fragment #step=N opens view N (1-based) and follows the slider, so a link
// or a headless browser can show any view. Redraws only when something changes.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// A page that cannot draw (no WebGL) says so beside the console.
window.addEventListener('error', (e) => {
  document.getElementById('error').textContent = `The replay could not be drawn: ${e.message}`;
});
const data = JSON.parse(document.getElementById('replay-data').textContent);
const views = data.views;
const LINE_OF_SIGHT_M = 0.1;  // as the step overview draws them
const MARKER_HEIGHT_M = 0.3;  // scene markers above their reference, as the step overview
const PATH_WIDTH_M = 0.035;
const PLAY_INTERVAL_MS = 900;

// ---- poses: [x, y, z, qw, qx, qy, qz], metres ----
function position(p) { return new THREE.Vector3(p[0], p[1], p[2]); }
function rotation(p) { return new THREE.Quaternion(p[4], p[5], p[6], p[3]); }
function matrix(p, scale = 1) {
  return new THREE.Matrix4().compose(position(p), rotation(p), new THREE.Vector3(scale, scale, scale));
}
function placed(object, p) {
  object.position.copy(position(p));
  object.quaternion.copy(rotation(p));
  return object;
}
function color(hex) { return new THREE.Color(hex); }
const palette = Object.fromEntries(Object.entries(data.colors).map(([k, v]) => [k, color(v)]));

// ---- geometry, built once ----
const meshGeometries = data.meshes.map((m) => {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(m.positions, 3));
  if (m.colors) {
    const c = new THREE.Color();
    const linear = [];
    for (let i = 0; i + 2 < m.colors.length; i += 3) {
      c.setRGB(m.colors[i], m.colors[i + 1], m.colors[i + 2], THREE.SRGBColorSpace);
      linear.push(c.r, c.g, c.b);
    }
    g.setAttribute('color', new THREE.Float32BufferAttribute(linear, 3));
  }
  g.setIndex(m.indices);
  g.computeVertexNormals();
  return g;
});
const unitBox = new THREE.BoxGeometry(1, 1, 1);
const unitBoxEdges = new THREE.EdgesGeometry(unitBox);

// A type's model in its object frame, its bounding box's centre and size.
const types = data.types.map((t) => {
  const min = new THREE.Vector3(t.box[0], t.box[1], t.box[2]);
  const max = new THREE.Vector3(t.box[3], t.box[4], t.box[5]);
  const size = max.clone().sub(min);
  const centre = min.clone().add(max).multiplyScalar(0.5);
  const model = t.mesh >= 0 ? meshGeometries[t.mesh]
    : unitBox.clone().scale(size.x, size.y, size.z).translate(centre.x, centre.y, centre.z);
  const edges = unitBoxEdges.clone().scale(size.x, size.y, size.z).translate(centre.x, centre.y, centre.z);
  const lines = t.lines.map((l) => new THREE.Vector3(l[0], l[1], l[2]));
  return { name: t.name, color: color(t.color), model, edges, centre, lines };
});

const materials = new Map();
function lit(hex, vertexColors = false) {
  const key = hex + vertexColors;
  if (!materials.has(key)) materials.set(key, new THREE.MeshLambertMaterial({ color: color(hex), vertexColors }));
  return materials.get(key);
}
// Unlit surfaces, all two-sided so that they share one shader program: each program costs a
// compile at the first frame, much of the load time on a CPU renderer.
function flat(c, opacity = 1) {
  return new THREE.MeshBasicMaterial({
    color: c, side: THREE.DoubleSide, transparent: opacity < 1, opacity, depthWrite: opacity === 1,
    forceSinglePass: true });  // translucent two-sided ones would take a program per side
}
function lineMaterial(c) {
  return new THREE.LineBasicMaterial({ color: c, side: THREE.DoubleSide });
}

// ---- the scene ----
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color('#ffffff');
const camera = new THREE.PerspectiveCamera(THREE.MathUtils.radToDeg(data.camera.fovy), 1, 0.05,
  8 * Math.hypot(data.room[0], data.room[1], data.room[2]));
camera.up.set(0, 0, 1);  // the world's z is up (docs/conventions.md)
scene.add(camera);
// Light from above, as the pictures' (0.4, 0.3, 1), and a headlight so no face is black.
scene.add(new THREE.AmbientLight(0xffffff, 1.1));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(0.4, 0.3, 1);
scene.add(sun);
const headlight = new THREE.DirectionalLight(0xffffff, 0.9);
camera.add(headlight);
const controls = new OrbitControls(camera, renderer.domElement);

// The scenario's overview camera (that of overview.png) turned the same way but moved so that
// the room's floor and cut walls fill the canvas: the distance by bisection, then the target
// shifted to the middle of what is seen, a few times over.
function frameRoom() {
  const target = position(data.camera.target);
  const away = position(data.camera.eye).sub(target).normalize();
  const corners = [];
  for (const x of [0, data.room[0]]) for (const y of [0, data.room[1]]) for (const z of [0, data.wall_cut])
    corners.push(new THREE.Vector3(x, y, z));
  const seen = corners.map(() => new THREE.Vector3());
  const projected = (distance) => {
    camera.position.copy(target).addScaledVector(away, distance);
    camera.lookAt(target);
    camera.updateMatrixWorld();
    corners.forEach((c, i) => seen[i].copy(c).project(camera));
    return seen;
  };
  const fits = (distance) => projected(distance).every(
    (p) => p.z < 1 && Math.abs(p.x) <= 0.96 && Math.abs(p.y) <= 0.96);
  let distance = 10 * Math.hypot(data.room[0], data.room[1]);
  for (let round = 0; round < 3; ++round) {
    let near = 0.1, far = distance;
    for (let k = 0; k < 24; ++k) {  // to a millimetre or so
      const mid = (near + far) / 2;
      if (fits(mid)) far = mid; else near = mid;
    }
    distance = far;
    const p = projected(distance);
    const middle = (axis) => (Math.min(...p.map((q) => q[axis])) + Math.max(...p.map((q) => q[axis]))) / 2;
    const halfHeight = distance * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    target.addScaledVector(right, middle('x') * halfHeight * camera.aspect)
      .addScaledVector(up, middle('y') * halfHeight);
  }
  projected(distance);
  controls.target.copy(target);
  controls.update();
}

function addFloor() {
  const [x, y] = data.room;
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(x, y), lit(data.colors.floor));
  floor.position.set(x / 2, y / 2, -0.001);
  scene.add(floor);
  const grid = [];
  for (let i = 1; i < x; ++i) grid.push(i, 0, 0.002, i, y, 0.002);
  for (let j = 1; j < y; ++j) grid.push(0, j, 0.002, x, j, 0.002);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(grid, 3));
  scene.add(new THREE.LineSegments(g, lineMaterial(palette.grid)));
}

// Walls cut at knee height (as overview.png) unless shown full.
const walls = new THREE.Group();
scene.add(walls);
function buildWalls(full) {
  walls.clear();
  for (const w of data.walls) {
    const height = full ? w.size[2] : Math.min(data.wall_cut, w.size[2]);
    const m = placed(new THREE.Mesh(unitBox, lit(w.color)), w.pose);
    m.position.z += (height - w.size[2]) / 2;
    m.scale.set(w.size[0], w.size[1], height);
    walls.add(m);
  }
}

function addFurnitureAndObjects() {
  for (const f of data.furniture) {
    if (f.mesh !== undefined) {
      scene.add(placed(new THREE.Mesh(meshGeometries[f.mesh], lit(f.color, !!data.meshes[f.mesh].colors)), f.pose));
      continue;
    }
    const m = placed(new THREE.Mesh(unitBox, lit(f.color)), f.pose);
    m.scale.set(f.size[0], f.size[1], f.size[2]);
    scene.add(m);
  }
  for (const o of data.objects) {
    const t = types[o.type];
    scene.add(placed(new THREE.Mesh(t.model, lit(data.types[o.type].color)), o.pose));
  }
}

// The driven path as a flat ribbon on the floor, one quad per segment, so a draw range shows
// the part driven by a view; the rest of the run's path is drawn pale.
function ribbon(points, material) {
  const positions = [];
  for (let i = 0; i + 3 < points.length; i += 2) {
    const [x0, y0, x1, y1] = [points[i], points[i + 1], points[i + 2], points[i + 3]];
    const length = Math.hypot(x1 - x0, y1 - y0) || 1;
    const nx = -(y1 - y0) / length * PATH_WIDTH_M / 2, ny = (x1 - x0) / length * PATH_WIDTH_M / 2;
    const z = 0.004;
    positions.push(x0 + nx, y0 + ny, z, x0 - nx, y0 - ny, z, x1 - nx, y1 - ny, z,
      x0 + nx, y0 + ny, z, x1 - nx, y1 - ny, z, x1 + nx, y1 + ny, z);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  return new THREE.Mesh(g, material);
}
const drivenPath = ribbon(data.path, flat(palette.path));
const futurePath = ribbon(data.path, flat(palette.grid));
futurePath.position.z = -0.001;
scene.add(drivenPath, futurePath);

// The two camera frustums of a view pair: solid edges, translucent faces.
function frustums(pair, c) {
  const { fovx, fovy, ncp, fcp } = data.frustum;
  const corners = [];
  for (const d of [ncp, fcp])
    for (const [sy, sz] of [[1, 1], [-1, 1], [-1, -1], [1, -1]])
      corners.push(new THREE.Vector3(d, sy * d * Math.tan(fovx / 2), sz * d * Math.tan(fovy / 2)));
  const edge = [];
  for (let k = 0; k < 4; ++k) edge.push(corners[k], corners[(k + 1) % 4], corners[4 + k],
    corners[4 + (k + 1) % 4], corners[k], corners[4 + k]);
  const face = [];
  const quad = (a, b, c2, d) => face.push(corners[a], corners[b], corners[c2], corners[a], corners[c2], corners[d]);
  quad(0, 1, 5, 4); quad(1, 2, 6, 5); quad(2, 3, 7, 6); quad(3, 0, 4, 7); quad(4, 5, 6, 7);
  const edges = new THREE.BufferGeometry().setFromPoints(edge);
  const faces = new THREE.BufferGeometry().setFromPoints(face);
  const group = new THREE.Group();
  for (const camera of pair) {
    const g = placed(new THREE.Group(), camera);
    g.add(new THREE.LineSegments(edges, lineMaterial(c)));
    g.add(new THREE.Mesh(faces, flat(c, 0.12)));
    group.add(g);
  }
  return group;
}

function robot(poses) {
  const group = new THREE.Group();
  group.add(placed(new THREE.Mesh(meshGeometries[data.robot.base], lit(data.colors.robot)), poses[0]));
  group.add(placed(new THREE.Mesh(meshGeometries[data.robot.ptu], lit(data.colors.ptu)), poses[1]));
  group.add(placed(new THREE.Mesh(meshGeometries[data.robot.head], lit(data.colors.ptu)), poses[2]));
  return group;
}

// Wire boxes of detected objects (their type's box at the measured pose).
function wireBoxes(detections, c) {
  const group = new THREE.Group();
  const material = lineMaterial(c);
  for (const d of detections) {
    const box = new THREE.LineSegments(types[d.type].edges, material);
    box.applyMatrix4(matrix(d.pose));
    group.add(box);
  }
  return group;
}

// Predicted poses at half size about their box centre, in their type's colour when the NBV's
// view pair holds them and greyed otherwise, with their active lines of sight.
function predictions(list) {
  const group = new THREE.Group();
  const byType = new Map();
  for (const p of list) {
    if (!byType.has(p[0])) byType.set(p[0], []);
    byType.get(p[0]).push(p);
  }
  const toCentre = new THREE.Matrix4();
  const lines = [];
  for (const [type, poses] of byType) {
    const t = types[type];
    const instances = new THREE.InstancedMesh(t.model, new THREE.MeshLambertMaterial(), poses.length);
    toCentre.makeTranslation(-t.centre.x, -t.centre.y, -t.centre.z);
    poses.forEach((p, i) => {
      instances.setMatrixAt(i, matrix(p[1], 0.5).multiply(toCentre));
      instances.setColorAt(i, p[2] ? t.color : t.color.clone().lerp(palette.grey, 0.75));
      const from = position(p[1]), turn = rotation(p[1]);
      t.lines.forEach((l, k) => {
        if (p[3][k] !== '1') return;
        const to = l.clone().applyQuaternion(turn).multiplyScalar(LINE_OF_SIGHT_M).add(from);
        lines.push(from.x, from.y, from.z, to.x, to.y, to.z);
      });
    });
    group.add(instances);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
  group.add(new THREE.LineSegments(g, lineMaterial(palette.line_of_sight)));
  return group;
}

// Each scene's best instance: a marker above its reference and lines to the matched objects,
// green when all matched, red when none did.
function relations(scenes) {
  const group = new THREE.Group();
  for (const s of scenes) {
    const top = position(s.reference).add(new THREE.Vector3(0, 0, MARKER_HEIGHT_M));
    const marker = new THREE.Mesh(new THREE.SphereGeometry(0.03, 12, 8), flat(color(s.color)));
    marker.position.copy(top);
    group.add(marker);
    const points = [];
    for (const m of s.matched) points.push(top, position(m));
    group.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points), lineMaterial(color(s.color))));
  }
  return group;
}

// ---- one view ----
let current = 0;  // index into views
const layer = new THREE.Group();
scene.add(layer);

// Frees what the last view made for itself; the world's geometry and the lit materials stay.
const sharedGeometry = new Set([unitBox, unitBoxEdges, ...meshGeometries, ...types.flatMap((t) => [t.model, t.edges])]);
function disposeLayer() {
  const shared = new Set(materials.values());
  layer.traverse((o) => {
    if (o.isInstancedMesh) o.dispose();
    if (o.geometry && !sharedGeometry.has(o.geometry)) o.geometry.dispose();
    if (o.material && !shared.has(o.material)) o.material.dispose();
  });
  layer.clear();
}

function drawView(index) {
  current = Math.max(0, Math.min(views.length - 1, index));
  disposeLayer();
  const v = views[current];
  const pathEnd = v ? v.path_end : 1;
  const segments = Math.max(0, pathEnd - 1);
  drivenPath.geometry.setDrawRange(0, 6 * segments);
  futurePath.geometry.setDrawRange(6 * segments, Infinity);
  if (!v) {  // a run without views: the robot at its start
    layer.add(robot(data.robot.start));
    showCaption(['No view: the run ended before its first detection.']);
    render();
    return;
  }
  layer.add(robot(v.robot));
  layer.add(frustums(v.cameras, palette.view));
  const before = views.slice(0, current).flatMap((w) => w.detected);
  layer.add(wireBoxes(before, palette.detected.clone().lerp(new THREE.Color('#ffffff'), 0.6)));
  layer.add(wireBoxes(v.detected, palette.detected));
  if (v.step) {
    layer.add(predictions(v.step.predictions));
    layer.add(relations(v.step.scenes));
  }
  for (let k = 0; k <= current; ++k) {  // where each view so far was taken from
    const dot = new THREE.Mesh(new THREE.CircleGeometry(k === current ? 0.09 : 0.06, 20),
      flat(k === current ? palette.view : palette.path));
    dot.position.set(views[k].reached[0], views[k].reached[1], 0.006);
    layer.add(dot);
  }
  showCaption(v.caption);
  render();
}

// ---- the page around it ----
const slider = document.getElementById('slider');
const label = document.getElementById('label');
const playButton = document.getElementById('play');
let playing = null;

function showCaption(lines) { document.getElementById('caption').textContent = lines.join('\n'); }

function render() {
  renderer.render(scene, camera);
}

function fitCanvas() {
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}

function go(index, fromSlider = false) {
  drawView(index);
  if (!fromSlider) slider.value = String(current + 1);
  label.textContent = views.length ? `view ${current + 1} of ${views.length}` : 'no views';
  history.replaceState(null, '', `#step=${current + 1}`);
}

function stepFromFragment() {
  const m = /step=(\d+)/.exec(location.hash);
  return m ? Number(m[1]) - 1 : 0;
}

function togglePlay() {
  if (playing) {
    clearInterval(playing);
    playing = null;
    playButton.textContent = 'Play';
    return;
  }
  if (current >= views.length - 1) go(0);
  playButton.textContent = 'Pause';
  playing = setInterval(() => {
    if (current >= views.length - 1) return togglePlay();
    go(current + 1);
  }, PLAY_INTERVAL_MS);
}

function legend() {
  const entries = [
    [data.colors.view, 'view pair reached (stereo frustums)'],
    [data.colors.detected, 'detected at this view; paler: before'],
    [data.colors.line_of_sight, 'active lines of sight'],
    [null, 'predicted poses (ASR steps), half size:'],
    [null, '  own colour inside the NBV, grey outside'],
    [data.colors.relation_complete, 'scene relations, all matched'],
    [data.colors.relation_empty, '  .. none matched'],
    [data.colors.path, 'path driven so far'],
    [data.colors.grid, 'path still to drive (1 m floor grid)'],
  ];
  const box = document.getElementById('legend');
  for (const [c, text] of entries) {
    const row = document.createElement('div');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    if (c) swatch.style.background = c; else swatch.style.visibility = 'hidden';
    row.append(swatch, text);
    box.append(row);
  }
}

document.title = `${data.title} - asr-sim replay`;
document.getElementById('title').textContent = data.title;
document.getElementById('summary').textContent = data.summary.join('\n');
legend();
addFloor();
buildWalls(false);
addFurnitureAndObjects();
slider.max = String(Math.max(1, views.length));
slider.addEventListener('input', () => go(Number(slider.value) - 1, true));
document.getElementById('prev').addEventListener('click', () => go(current - 1));
document.getElementById('next').addEventListener('click', () => go(current + 1));
playButton.addEventListener('click', togglePlay);
document.getElementById('reset').addEventListener('click', () => {
  moved = false;
  frameRoom();
  render();
});
document.getElementById('walls').addEventListener('change', (e) => { buildWalls(e.target.checked); render(); });
// The scene as drawn now (the world, this view's layer, the lights and the camera) as binary
// glTF 2.0: three.js's own exporter, so a run's view opens in Blender and other 3-D tools. Loaded
// when first asked for, not with the page: it is not needed to draw.
async function sceneAsGlb() {
  const { GLTFExporter } = await import('three/addons/exporters/GLTFExporter.js');
  return new GLTFExporter().parseAsync(scene, { binary: true });
}
document.getElementById('gltf').addEventListener('click', () => {
  sceneAsGlb().then((glb) => {
    const link = document.createElement('a');
    link.href = URL.createObjectURL(new Blob([glb], { type: 'model/gltf-binary' }));
    link.download = `${data.title.replace(/[^A-Za-z0-9_-]+/g, '-')}-view-${current + 1}.glb`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 60000);  // once the download has begun
  }).catch((e) => {
    document.getElementById('error').textContent = `glTF export failed: ${e.message}`;
  });
});
window.replaySceneAsGlb = sceneAsGlb;  // for the browser test
window.addEventListener('keydown', (e) => {
  if (e.target === slider) return;  // the slider steps by itself
  if (e.key === 'ArrowLeft') go(current - 1);
  if (e.key === 'ArrowRight') go(current + 1);
});
window.addEventListener('hashchange', () => { if (stepFromFragment() !== current) go(stepFromFragment()); });
fitCanvas();  // before the first frame: each frame costs on a CPU renderer
frameRoom();
go(stepFromFragment());
controls.addEventListener('change', render);  // after the first frame, which go() drew
// Observing calls back once at once; that first call finds the size already right. Until the
// camera is moved by hand, a new size frames the room anew.
let fitted = [container.clientWidth, container.clientHeight];
let moved = false;
controls.addEventListener('start', () => { moved = true; });
new ResizeObserver(() => {
  if (fitted[0] === container.clientWidth && fitted[1] === container.clientHeight) return;
  fitted = [container.clientWidth, container.clientHeight];
  fitCanvas();
  if (!moved) frameRoom();
  render();
}).observe(container);
// For tests and the benchmark (docs/benchmarks.md): drawn, and how long after navigation.
document.body.dataset.ready = String(Math.round(performance.now()));
