// clothwild's offline viewer: the reconstruction's scene.glb, embedded in the page as
// base64, shown with three.js (bundled into clothwild/assets/viewer/viewer.js by build.sh).
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

function decode(b64) {
  const raw = atob(b64);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out.buffer;
}

function start() {
  const data = document.getElementById("clothwild-glb").textContent.trim();
  const root = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(root.clientWidth, root.clientHeight);
  root.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, 2, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(35, root.clientWidth / root.clientHeight, 0.01, 100);
  const controls = new OrbitControls(camera, renderer.domElement);
  const list = document.getElementById("parts");
  new GLTFLoader().parse(decode(data), "", (gltf) => {
    const model = gltf.scene;
    scene.add(model);
    const box = new THREE.Box3().setFromObject(model);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    controls.target.copy(centre);
    camera.position.copy(centre).add(new THREE.Vector3(0, 0, 1.6 * size));
    camera.near = size / 100; camera.far = size * 10; camera.updateProjectionMatrix();
    model.traverse((o) => {
      if (!o.isMesh) return;
      const label = document.createElement("label");
      const box = document.createElement("input");
      box.type = "checkbox"; box.checked = true;
      box.onchange = () => { o.visible = box.checked; };
      label.appendChild(box);
      label.appendChild(document.createTextNode(" " + o.name));
      list.appendChild(label);
    });
    document.body.dataset.loaded = "true";
  }, (err) => { console.error("clothwild viewer: " + err); });
  window.addEventListener("resize", () => {
    camera.aspect = root.clientWidth / root.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(root.clientWidth, root.clientHeight);
  });
  renderer.setAnimationLoop(() => { controls.update(); renderer.render(scene, camera); });
}

window.addEventListener("DOMContentLoaded", start);
