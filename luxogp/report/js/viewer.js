// The 3-D motion viewer of a run report: three.js playing the run's own .glb, one clip at a time,
// frame by frame at the clip's fps if asked, over a 10 cm grid with a contact shadow under the
// character (so distance and flight can be judged), the camera following it if asked.
import {
  AmbientLight, AnimationMixer, Box3, CanvasTexture, Color, DirectionalLight, GridHelper, HemisphereLight,
  LoopOnce, LoopRepeat, Mesh, MeshBasicMaterial, PerspectiveCamera, PlaneGeometry, Scene, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const GRID_STEP = 0.1;  // m: the grid's squares
const SHADOW_FADE = 0.25;  // m: the height at which the contact shadow has faded to its faintest

/** A soft round shadow texture, drawn on a canvas (nothing fetched). */
function shadowTexture() {
  const canvas = document.createElement('canvas');
  canvas.width = 128;
  canvas.height = 128;
  const g = canvas.getContext('2d');
  const gradient = g.createRadialGradient(64, 64, 0, 64, 64, 64);
  gradient.addColorStop(0, 'rgba(0,0,0,1)');
  gradient.addColorStop(0.55, 'rgba(0,0,0,0.45)');
  gradient.addColorStop(1, 'rgba(0,0,0,0)');
  g.fillStyle = gradient;
  g.fillRect(0, 0, 128, 128);
  return new CanvasTexture(canvas);
}

export class MotionViewer {
  /** A viewer filling `container`; `onFrame(viewer)` is called every drawn frame, `onEnd()` when a clip
   * that does not loop has played to its end. */
  constructor(container, { onFrame = () => {}, onEnd = () => {} } = {}) {
    this.container = container;
    this.onFrame = onFrame;
    this.onEnd = onEnd;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.scene = new Scene();
    this.scene.background = new Color(0xeef0f3);
    this.scene.add(new HemisphereLight(0xffffff, 0x8a8f99, 1.6));
    this.scene.add(new AmbientLight(0xffffff, 0.3));
    const sun = new DirectionalLight(0xffffff, 2.2);
    sun.position.set(1.5, 3, 2);
    this.scene.add(sun);
    this.camera = new PerspectiveCamera(35, 1, 0.01, 100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.shadow = new Mesh(new PlaneGeometry(1, 1), new MeshBasicMaterial({
      map: shadowTexture(), transparent: true, depthWrite: false, opacity: 0.5 }));
    this.shadow.rotation.x = -Math.PI / 2;
    this.shadow.renderOrder = 2;
    this.scene.add(this.shadow);
    this.clips = [];
    this.generationClips = [];
    this.action = null;
    this.playing = true;
    this.loop = true;
    this.speed = 1;
    this.follow = false;
    this.fps = 24;
    this.clearance = 0;  // m: the character's lowest point above the ground, this frame
    this.last = performance.now();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.renderer.setAnimationLoop(() => this.tick());
  }

  /** Load a binary glTF (an ArrayBuffer) of the run's export; resolves to the names of its clips. */
  async load(buffer) {
    const gltf = await new GLTFLoader().parseAsync(buffer, '');
    if (this.root) this.scene.remove(this.root);
    this.root = gltf.scene;
    this.scene.add(this.root);
    this.character = this.root.children[0];  // luxogp's export: the character first, then ground, goal, props
    // a skeleton export (export.skeleton): the character node holds the joints, its one skinned mesh is a root
    // node of its own (as glTF asks), moved by those joints
    this.skins = [];
    this.root.traverse((node) => {
      if (node.isSkinnedMesh && this.character.getObjectById(node.skeleton.bones[0]?.id)) this.skins.push(node);
    });
    this.fps = Number(gltf.asset?.extras?.fps) || 24;
    this.mixer = new AnimationMixer(this.root);
    this.mixer.timeScale = this.speed;
    this.mixer.addEventListener('finished', () => { this.playing = false; this.onEnd(); });
    this.clips = gltf.animations;
    this.addGrid();
    if (this.clips.length) this.select(0);
    this.frame();
    return this.clips.map((clip) => clip.name);
  }

  /** Load the clips of another glTF of the same character (`generations.glb`) to play on this one. */
  async loadGenerations(buffer) {
    const gltf = await new GLTFLoader().parseAsync(buffer, '');
    this.generationClips = gltf.animations;
    this.generationCase = gltf.asset?.extras?.clips?.[0]?.goal;  // the one case they all play
    return this.generationClips.map((clip) => clip.name);
  }

  addGrid() {
    if (this.grid) this.scene.remove(this.grid);
    const ground = this.root.getObjectByName('Ground');
    const box = ground ? new Box3().setFromObject(ground) : new Box3(new Vector3(-1, 0, -1), new Vector3(1, 0, 1));
    const center = box.getCenter(new Vector3());
    const cells = Math.max(Math.round(Math.max(box.max.x - box.min.x, box.max.z - box.min.z, 1) / GRID_STEP), 10);
    this.grid = new GridHelper(cells * GRID_STEP, cells, 0x6e7781, 0xb6bec8);
    this.grid.position.set(Math.round(center.x / GRID_STEP) * GRID_STEP, 0.0008,
      Math.round(center.z / GRID_STEP) * GRID_STEP);
    this.grid.material.transparent = true;
    this.grid.material.opacity = 0.7;
    this.scene.add(this.grid);
  }

  characterBox() {
    const box = new Box3().setFromObject(this.character || this.root);
    for (const skin of this.skins || []) {  // where the bones put the skin this frame (three.js caches its box)
      skin.computeBoundingBox();
      box.union(skin.boundingBox.clone().applyMatrix4(skin.matrixWorld));
    }
    return box;
  }

  /** Point the camera at the character and the goal, seen from the side, as it stands now. */
  frame() {
    this.root.updateMatrixWorld(true);
    const box = new Box3();
    this.root.traverse((node) => {  // the character, the goal and any props: not the ground
      if (node.isMesh && node.name !== 'Ground') box.expandByObject(node);
    });
    if (box.isEmpty()) box.setFromObject(this.root);
    const center = box.getCenter(new Vector3());
    const size = Math.max(box.getSize(new Vector3()).length(), 0.7);
    this.camera.position.set(center.x + 0.1 * size, center.y + 0.4 * size, center.z + 1.3 * size);
    this.controls.target.copy(center);
    this.controls.update();
    this.followed = this.characterBox().getCenter(new Vector3());
  }

  /** The first view again, at the clip's start pose's place. */
  resetCamera() {
    const time = this.time;
    this.seek(0);
    this.frame();
    this.seek(time);
  }

  play(clip, index) {
    if (!this.mixer || !clip) return;
    this.mixer.stopAllAction();
    this.action = this.mixer.clipAction(clip);
    this.action.setLoop(this.loop ? LoopRepeat : LoopOnce, Infinity);
    this.action.clampWhenFinished = true;
    this.action.play();
    this.action.paused = !this.playing;
    this.mixer.update(0);
    this.index = index;
  }

  /** Stop drawing and let the browser have its WebGL context back (a gallery's viewers, when a round goes). */
  dispose() {
    this.renderer.setAnimationLoop(null);
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.renderer.domElement.remove();
  }

  /** Play the export's clip `index` (a fitness case). */
  select(index) {
    this.play(this.clips[index], index);
    this.generation = null;
  }

  /** Play the kept generation `index`'s best (of `generations.glb`). */
  selectGeneration(index) {
    const time = this.time;
    this.play(this.generationClips[index], this.index);
    this.generation = index;
    this.seek(time);
  }

  get duration() { return this.action ? this.action.getClip().duration : 0; }
  get time() { return this.action ? this.action.time : 0; }
  get frameNumber() { return Math.round(this.time * this.fps); }
  get frames() { return Math.round(this.duration * this.fps) + 1; }

  setPlaying(playing) {
    if (playing && !this.loop && this.time >= this.duration - 1e-6) this.seek(0);
    this.playing = playing;
    if (this.action) {
      this.action.enabled = true;
      this.action.paused = !playing;
    }
  }

  setLoop(loop) {
    this.loop = loop;
    if (this.action) this.action.setLoop(loop ? LoopRepeat : LoopOnce, Infinity);
  }

  setSpeed(speed) {
    this.speed = speed;
    if (this.mixer) this.mixer.timeScale = speed;
  }

  setFollow(follow) {
    this.follow = follow;
    this.followed = this.characterBox().getCenter(new Vector3());
  }

  seek(time) {
    if (!this.action) return;
    this.action.enabled = true;
    this.action.time = Math.min(Math.max(time, 0), this.duration);
    this.mixer.update(0);
  }

  /** Pause and go `count` frames on (or back, negative) at the clip's fps. */
  step(count) {
    this.setPlaying(false);
    const frame = Math.min(Math.max(this.frameNumber + count, 0), this.frames - 1);
    this.seek(frame / this.fps);
  }

  resize() {
    const width = this.container.clientWidth || 640;
    const height = this.container.clientHeight || 400;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  /** The contact shadow under the character: darker and tighter the nearer it is to the ground. */
  placeShadow() {
    if (!this.character) return;
    const box = this.characterBox();
    const center = box.getCenter(new Vector3());
    const size = box.getSize(new Vector3());
    this.clearance = Math.max(box.min.y, 0);
    const near = Math.max(0, 1 - this.clearance / SHADOW_FADE);
    const width = Math.max(size.x, size.z, 0.05) * (1.6 - 0.5 * near);
    this.shadow.position.set(center.x, 0.0015, center.z);
    this.shadow.scale.set(width, width, 1);
    this.shadow.material.opacity = 0.12 + 0.48 * near;
    if (this.follow && this.followed) {
      const dx = center.x - this.followed.x;
      const dz = center.z - this.followed.z;
      this.camera.position.x += dx;
      this.camera.position.z += dz;
      this.controls.target.x += dx;
      this.controls.target.z += dz;
    }
    this.followed = center;
  }

  tick() {
    const now = performance.now();
    const dt = Math.min((now - this.last) / 1000, 0.1);
    this.last = now;
    if (this.mixer) this.mixer.update(dt);
    this.placeShadow();
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    this.onFrame(this);
  }
}

/** The bytes of a base64 string, as an ArrayBuffer. */
export function base64Buffer(text) {
  const raw = atob(text);
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i += 1) bytes[i] = raw.charCodeAt(i);
  return bytes.buffer;
}
