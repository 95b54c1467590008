// The three.js page's mirror floor: the lit floor (MeshPhongMaterial, the objects' mapping) and
// three's Reflector laid over it, blended by r as Ghostlight blends (bench/scenes/mirrorFloor.ts
// says why each setting).

import * as THREE from 'three';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import { threeMaterial } from '../scenes/benchScene';
import type { BenchMirrorFloor } from '../scenes/mirrorFloor';
import type { BenchSize } from './three';

/** ReflectorShader's output line, and what it becomes: the picture clamped (as RGBA8 would), alpha r for the blend. */
const OVERLAY_LINE = 'gl_FragColor = vec4( blendOverlay( base.rgb, color ), 1.0 );';
const BLEND_LINE = 'gl_FragColor = vec4( clamp( base.rgb, 0.0, 1.0 ), opacity );';

interface ReflectorShader {
  name: string;
  uniforms: Record<string, THREE.IUniform>;
  vertexShader: string;
  fragmentShader: string;
}

function blendingShader(): ReflectorShader {
  // The static is in Reflector.js but not in @types/three's declaration.
  const shader = (Reflector as unknown as { ReflectorShader: ReflectorShader }).ReflectorShader;
  // Fails loudly if three's shader changed, rather than drawing its overlay unblended.
  if (!shader.fragmentShader.includes(OVERLAY_LINE)) throw new Error('three.js ReflectorShader no longer writes the line the bench replaces (bench/pages/threeMirrorFloor.ts)');
  return {
    ...shader,
    uniforms: { ...shader.uniforms, opacity: { value: 1 } },
    fragmentShader: shader.fragmentShader.replace('uniform vec3 color;', 'uniform vec3 color;\n\t\tuniform float opacity;').replace(OVERLAY_LINE, BLEND_LINE),
  };
}

export interface ThreeMirrorFloor {
  dispose(): void;
}

export function addThreeMirrorFloor(scene: THREE.Scene, floor: BenchMirrorFloor, size: BenchSize, color: (value: readonly [number, number, number]) => THREE.Color): ThreeMirrorFloor {
  // three's plane lies in xy facing +z, which is the normal Reflector mirrors about: turned to face +y.
  const geometry = new THREE.PlaneGeometry(1, 1);
  const place = (mesh: THREE.Mesh): void => {
    mesh.position.set(...floor.position);
    mesh.rotation.x = -Math.PI / 2;
    mesh.scale.set(floor.size[0], floor.size[1], 1);
  };
  const values = threeMaterial(floor.material);
  const litMaterial = new THREE.MeshPhongMaterial({ color: color(values.color), specular: color(values.specular), shininess: values.shininess });
  const lit = new THREE.Mesh(geometry, litMaterial);
  place(lit);
  scene.add(lit);

  const reflector = new Reflector(geometry, { textureWidth: size.width, textureHeight: size.height, multisample: 0, clipBias: 0, shader: blendingShader() });
  place(reflector);
  const material = reflector.material as THREE.ShaderMaterial;
  material.uniforms.opacity!.value = floor.reflectance;
  material.transparent = true;
  // The lit floor lies on the mirror's plane: left out of the mirrored scene, as Ghostlight leaves the mirror out.
  const renderMirror = reflector.onBeforeRender.bind(reflector);
  reflector.onBeforeRender = (...args) => {
    lit.visible = false;
    try {
      renderMirror(...args);
    } finally {
      lit.visible = true;
    }
  };
  scene.add(reflector);
  return {
    dispose() {
      reflector.dispose();
      litMaterial.dispose();
      geometry.dispose();
    },
  };
}
