// A canvas with a three.js scene and a camera circling a target point, the origin unless moved
// (← → turn it while the canvas has the focus), resized with its element and drawn on demand.
// The 3D views build on it.
import * as THREE from 'three';

export class View3D {
  constructor(canvas, { fov, distance, height, azimuth }) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xeef2f7);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(fov, 16 / 10, 0.1, 100);
    this.orbit = { distance, height, azimuth };
    this.target = new THREE.Vector3();
    this.place();
    canvas.addEventListener('keydown', e => {
      if (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') return;
      this.orbit.azimuth += e.key === 'ArrowLeft' ? -0.1 : 0.1;
      this.place();
      this.render();
      e.preventDefault();
    });
    new ResizeObserver(() => this.resize()).observe(canvas);
  }

  place() {
    const { distance, height, azimuth } = this.orbit;
    this.camera.position.set(distance * Math.sin(azimuth), height, distance * Math.cos(azimuth)).add(this.target);
    this.camera.lookAt(this.target);
  }

  resize() {
    const c = this.renderer.domElement, w = c.clientWidth, h = c.clientHeight;
    if (!w || !h) return;  // hidden (the other tab)
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
