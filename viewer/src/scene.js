// The 3D stage: every dancer as bones (cylinders) and joints (spheres), tinted by the colour of the
// segment it is in, on a floor grid, with orbit controls and a camera that follows the dancers.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { point_at, segment_at, segment_colour } from './data.js';

// True when this browser can make a WebGL context (checked on a throwaway canvas so that a failure
// does not make three.js log an error).
export function webgl_available() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch (e) {
    return false;
  }
}

const k_up = new THREE.Vector3(0, 1, 0);

// The dancers' mean facing direction on the floor [x, z] (unit; +Z when they cancel out).
export function mean_forward(data) {
  let fx = 0, fz = 0;
  for (const d of data.dancers) { fx += d.forward[0]; fz += d.forward[1]; }
  const len = Math.hypot(fx, fz);
  return len < 1e-6 ? [0, 1] : [fx / len, fz / len];
}

// Half width of the window of the travel that "side by side" takes out (s): steps and sways within
// a few counts stay visible, the walk across the stage over a phrase does not move the dancer out
// of its place in the row.
const k_travel_half_s = 2.0;

// The root's floor position [x, z] per frame, averaged over +-k_travel_half_s (prefix sums; a
// leading reference pose is left out of the averages).
export function travel_of(d) {
  const n = d.num_frames, first = d.reference_pose_frame === 0 && n > 1 ? 1 : 0;
  const cx = new Float64Array(n + 1), cz = new Float64Array(n + 1);
  const p = [0, 0, 0];
  for (let f = 0; f < n; f++) {
    point_at(d, Math.max(f, first) * d.frame_time_s, d.root_point, p);
    cx[f + 1] = cx[f] + p[0]; cz[f + 1] = cz[f] + p[2];
  }
  const h = Math.max(1, Math.round(k_travel_half_s / d.frame_time_s));
  const out = new Float32Array(n * 2);
  for (let f = 0; f < n; f++) {
    const a = Math.max(first, f - h), b = Math.min(n, f + h + 1);
    out[f * 2] = (cx[b] - cx[a]) / (b - a);
    out[f * 2 + 1] = (cz[b] - cz[a]) / (b - a);
  }
  return out;
}

// Placement of the dancers on the floor. `side_by_side`: a row across the camera's view
// (perpendicular to their mean facing direction, the first on the left), each dancer's slow travel
// (travel_of) taken out so it stays in its slot; otherwise where they were captured, the group
// centred. Returns { slots: [[x, z]], travel: [Float32Array] or null, width: row length (m) }.
export function layout_offsets(data, side_by_side) {
  const n = data.dancers.length;
  if (!side_by_side) {
    let sx = 0, sz = 0, k = 0;
    const p = [0, 0, 0];
    for (const d of data.dancers) {
      for (let f = d.reference_pose_frame === 0 ? 1 : 0; f < d.num_frames; f += 4) {
        point_at(d, f * d.frame_time_s, d.root_point, p);
        sx += p[0]; sz += p[2]; k++;
      }
    }
    return { slots: data.dancers.map(() => (k ? [-sx / k, -sz / k] : [0, 0])), travel: null, width: 0 };
  }
  const travel = data.dancers.map((d) => travel_of(d));
  // The camera looks along -forward; its right is (fz, -fx) on the floor.
  const [fx, fz] = mean_forward(data);
  const rx = fz, rz = -fx;
  // Spacing: the widest sideways sway left after taking out the travel, plus room for the arms.
  let sway = 0;
  data.dancers.forEach((d, i) => {
    const p = [0, 0, 0];
    let lo = 0, hi = 0;
    for (let f = 0; f < d.num_frames; f += 2) {
      point_at(d, f * d.frame_time_s, d.root_point, p);
      const side = (p[0] - travel[i][f * 2]) * rx + (p[2] - travel[i][f * 2 + 1]) * rz;
      lo = Math.min(lo, side); hi = Math.max(hi, side);
    }
    sway = Math.max(sway, Math.min(hi - lo, 2.0));
  });
  const spacing = Math.max(1.3, sway + 1.1);
  const slots = data.dancers.map((d, i) => {
    const a = (i - (n - 1) / 2) * spacing;
    return [a * rx, a * rz];
  });
  return { slots, travel, width: (n - 1) * spacing };
}

// The [dx, dz] to add to dancer i's positions at time t_s under `layout` (from layout_offsets).
export function offset_at(layout, i, d, t_s, out) {
  const slot = layout.slots[i];
  if (!layout.travel) { out[0] = slot[0]; out[1] = slot[1]; return out; }
  const f = Math.min(Math.max(Math.round(t_s / d.frame_time_s), 0), d.num_frames - 1);
  out[0] = slot[0] - layout.travel[i][f * 2];
  out[1] = slot[1] - layout.travel[i][f * 2 + 1];
  return out;
}

function name_sprite(text) {
  const c = document.createElement('canvas');
  c.width = 512; c.height = 96;
  const g = c.getContext('2d');
  g.font = '600 54px system-ui, sans-serif';
  g.textAlign = 'center'; g.textBaseline = 'middle';
  g.fillStyle = 'rgba(20,22,27,0.65)';
  const w = Math.min(500, g.measureText(text).width + 40);
  g.beginPath(); g.roundRect((512 - w) / 2, 8, w, 80, 20); g.fill();
  g.fillStyle = '#e6e8ee'; g.fillText(text, 256, 50);
  const tex = new THREE.CanvasTexture(c);
  tex.colorSpace = THREE.SRGBColorSpace;
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  s.scale.set(0.8, 0.15, 1);
  s.renderOrder = 10;
  return s;
}

// A dancer's meshes.
class figure {
  constructor(d, scene) {
    this.d = d;
    this.group = new THREE.Group();
    scene.add(this.group);
    const scale = Math.max(0.5, Math.min(d.height_m || 1.7, 2.5)) / 1.7;
    this.bone_mat = new THREE.MeshStandardMaterial({ color: 0x7aa6d6, roughness: 0.45, metalness: 0.05 });
    this.joint_mat = new THREE.MeshStandardMaterial({ color: 0xf4f1ea, roughness: 0.35 });
    const bone_geo = new THREE.CylinderGeometry(0.022 * scale, 0.022 * scale, 1, 10, 1);
    const joint_geo = new THREE.SphereGeometry(0.032 * scale, 14, 10);
    this.bones = [];
    this.joints = [];
    this.head = null;
    for (let i = 0; i < d.num_points; i++) {
      const parent = d.parents[i];
      if (parent >= 0) {
        const m = new THREE.Mesh(bone_geo, this.bone_mat);
        m.castShadow = true;
        this.group.add(m);
        this.bones.push({ mesh: m, a: parent, b: i });
      }
      if (!d.end_site[i]) {
        const j = new THREE.Mesh(joint_geo, this.joint_mat);
        j.castShadow = true;
        this.group.add(j);
        this.joints.push({ mesh: j, p: i });
      }
    }
    if (d.head_point >= 0) {
      this.head = new THREE.Mesh(new THREE.SphereGeometry(1, 20, 14), this.bone_mat);
      this.head.castShadow = true;
      this.group.add(this.head);
    }
    this.label = name_sprite(d.name);
    this.group.add(this.label);
    this.pts = new Float32Array(d.num_points * 3);
    this.offset = [0, 0];
    this.layout = null;   // set by stage.set_layout
    this.index = 0;
    this.colour_index = -2;
  }

  update(t_s) {
    const d = this.d, P = this.pts, tmp = [0, 0, 0];
    if (this.layout) offset_at(this.layout, this.index, d, t_s, this.offset);
    for (let i = 0; i < d.num_points; i++) {
      point_at(d, t_s, i, tmp);
      P[i * 3] = tmp[0] + this.offset[0]; P[i * 3 + 1] = tmp[1]; P[i * 3 + 2] = tmp[2] + this.offset[1];
    }
    const va = new THREE.Vector3(), vb = new THREE.Vector3(), dir = new THREE.Vector3();
    for (const b of this.bones) {
      va.fromArray(P, b.a * 3); vb.fromArray(P, b.b * 3);
      dir.subVectors(vb, va);
      const len = dir.length();
      if (len < 1e-4 || b.b === d.head_end_point) { b.mesh.visible = false; continue; }
      b.mesh.visible = true;
      b.mesh.position.addVectors(va, vb).multiplyScalar(0.5);
      b.mesh.quaternion.setFromUnitVectors(k_up, dir.multiplyScalar(1 / len));
      b.mesh.scale.set(1, len, 1);
    }
    for (const j of this.joints) j.mesh.position.fromArray(P, j.p * 3);
    if (this.head) {
      va.fromArray(P, d.head_point * 3);
      let r = 0.1 * (d.height_m || 1.7) / 1.7;
      if (d.head_end_point >= 0) {
        vb.fromArray(P, d.head_end_point * 3);
        r = Math.max(0.06, Math.min(0.14, va.distanceTo(vb) * 0.55));
        this.head.position.addVectors(va, vb).multiplyScalar(0.5);
      } else {
        this.head.position.copy(va);
      }
      this.head.scale.setScalar(r);
    }
    // Label above the highest point.
    let top = 0;
    for (let i = 0; i < d.num_points; i++) top = Math.max(top, P[i * 3 + 1]);
    this.label.position.set(P[d.root_point * 3], top + 0.22, P[d.root_point * 3 + 2]);
    const seg = segment_at(d, t_s);
    if (seg !== this.colour_index) {
      this.colour_index = seg;
      this.bone_mat.color.set(seg >= 0 ? segment_colour(seg) : '#8a90a0');
    }
  }

  root_world(out) {
    out.fromArray(this.pts, this.d.root_point * 3);
    return out;
  }
}

// The three.js stage.
export class stage {
  constructor(canvas, data) {
    this.canvas = canvas;
    this.data = data;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFSoftShadowMap;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1a1d24);
    this.scene.fog = new THREE.Fog(0x1a1d24, 12, 30);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.target.set(0, 0.9, 0);

    this.scene.add(new THREE.HemisphereLight(0xdfe7ff, 0x30281f, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(3, 8, 5);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    const sc = sun.shadow.camera;
    sc.left = -6; sc.right = 6; sc.top = 6; sc.bottom = -6; sc.near = 0.5; sc.far = 30;
    this.scene.add(sun);
    this.scene.add(sun.target);
    this.sun = sun;

    const floor = new THREE.Mesh(new THREE.CircleGeometry(30, 64),
      new THREE.MeshStandardMaterial({ color: 0x262a33, roughness: 0.95 }));
    floor.rotation.x = -Math.PI / 2;
    floor.receiveShadow = true;
    this.scene.add(floor);
    const grid = new THREE.GridHelper(30, 30, 0x4a5163, 0x343946);
    grid.position.y = 0.002;
    this.scene.add(grid);

    this.figures = data.dancers.map((d) => new figure(d, this.scene));
    this.set_layout(true);
    this.follow = true;
    this.resize();
    this.place_camera();
  }

  set_layout(side_by_side) {
    const layout = layout_offsets(this.data, side_by_side);
    this.figures.forEach((f, i) => { f.layout = layout; f.index = i; });
    this.layout_width = layout.width;
  }

  // Puts the camera in front of the dancers (their mean facing direction), far enough to see them all.
  place_camera() {
    const [fx, fz] = mean_forward(this.data);
    const width = this.layout_width || 0;
    // Frame the group: the tallest dancer fills about 70 % of the height, and the row of dancers
    // (plus an arm span each side) fits the width.
    const tallest = Math.max(...this.data.dancers.map((d) => Math.min(Math.max(d.height_m || 1.7, 0.5), 2.5)));
    const view_h = 2 * Math.tan((this.camera.fov * Math.PI) / 360);   // view height per metre of distance
    const dist = Math.max((tallest * 1.25) / (view_h * 0.7), (width + 1.8) / (view_h * this.camera.aspect * 0.9));
    const t = this.controls.target;
    t.y = tallest * 0.5;
    this.camera.position.set(t.x + fx * dist, tallest * 0.75 + dist * 0.08, t.z + fz * dist);
    this.camera.lookAt(t);
    this.controls.update();
  }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const w = Math.max(1, Math.floor(r.width)), h = Math.max(1, Math.floor(r.height));
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  render(t_s) {
    const centre = new THREE.Vector3(), v = new THREE.Vector3();
    for (const f of this.figures) { f.update(t_s); centre.add(f.root_world(v)); }
    centre.multiplyScalar(1 / this.figures.length);
    if (this.follow) {
      const tgt = this.controls.target;
      const dx = (centre.x - tgt.x) * 0.12, dz = (centre.z - tgt.z) * 0.12;
      tgt.x += dx; tgt.z += dz;
      this.camera.position.x += dx; this.camera.position.z += dz;
    }
    this.sun.position.set(centre.x + 3, 8, centre.z + 5);
    this.sun.target.position.set(centre.x, 0, centre.z);
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // Jumps the follow camera to the dancers at once (after a seek or a layout change).
  snap(t_s) {
    const centre = new THREE.Vector3(), v = new THREE.Vector3();
    for (const f of this.figures) { f.update(t_s); centre.add(f.root_world(v)); }
    centre.multiplyScalar(1 / this.figures.length);
    const tgt = this.controls.target;
    const dx = centre.x - tgt.x, dz = centre.z - tgt.z;
    tgt.x += dx; tgt.z += dz;
    this.camera.position.x += dx; this.camera.position.z += dz;
  }
}

// A plain 2D drawing of the same figures (front orthographic view) for browsers without WebGL.
export class flat_stage {
  constructor(canvas, data) {
    this.canvas = canvas;
    this.data = data;
    this.g = canvas.getContext('2d');
    this.layout = layout_offsets(data, true);
    this.follow = true;
    this.resize();
  }
  set_layout(side_by_side) { this.layout = layout_offsets(this.data, side_by_side); }
  place_camera() {}
  snap() {}
  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const k = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.floor(r.width * k));
    this.canvas.height = Math.max(1, Math.floor(r.height * k));
  }
  render(t_s) {
    const g = this.g, W = this.canvas.width, H = this.canvas.height;
    g.fillStyle = '#1a1d24'; g.fillRect(0, 0, W, H);
    const n = this.data.dancers.length;
    const span = Math.max(2.5, n * 1.6);
    const s = Math.min(W / span, H / 2.4);
    const p = [0, 0, 0], q = [0, 0, 0];
    g.strokeStyle = '#343946'; g.beginPath(); g.moveTo(0, H * 0.9); g.lineTo(W, H * 0.9); g.stroke();
    const off = [0, 0];
    this.data.dancers.forEach((d, di) => {
      offset_at(this.layout, di, d, t_s, off);
      const seg = segment_at(d, t_s);
      g.strokeStyle = seg >= 0 ? segment_colour(seg) : '#8a90a0';
      g.lineWidth = Math.max(2, s * 0.03); g.lineCap = 'round';
      const x0 = W / 2, y0 = H * 0.9;
      for (let i = 0; i < d.num_points; i++) {
        if (d.parents[i] < 0) continue;
        point_at(d, t_s, d.parents[i], p); point_at(d, t_s, i, q);
        g.beginPath();
        g.moveTo(x0 + (p[0] + off[0]) * s, y0 - p[1] * s);
        g.lineTo(x0 + (q[0] + off[0]) * s, y0 - q[1] * s);
        g.stroke();
      }
    });
  }
}
