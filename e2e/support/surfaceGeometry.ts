// An independent check of the vertex stage's geometry: every pixel the surface probe reports must
// lie on the surface the scene description says is there (box faces, spheres, planes), placed by
// the entity's Transformation, with a normal pointing the way that surface faces. The
// fragment-stage comparison cannot see a wrong model matrix, normal matrix or attribute binding;
// this can.

import { quat, vec3 } from 'gl-matrix';
import { PROBE_KIND } from '../../src/testing/probeLabels';
import type { ShadingInputsReadback, SurfaceProbeReadback } from '../../src/testing/instruments';
import type { SceneDescription } from '../../src/scene/description';

export interface SurfaceGeometryCheck {
  /** Pixels checked (covered by a box, sphere or plane of the description). */
  checked: number;
  /** Worst distance from a pixel's point to its entity's surface, in units of the entity's size. */
  worstOffSurface: number;
  /** Worst angle, in degrees, between a pixel's normal and its surface's true normal. */
  worstNormalAngle: number;
  /** Where each worst case is. */
  worstOffSurfaceAt: string;
  worstNormalAngleAt: string;
}

/**
 * How far inside the unit sphere a rings × segments mesh's flat quads reach: at a quad's centre, to
 * cos(180° / rings / 2) · cos(360° / segments / 2) (16 × 24: 0.9867). The mesh is the one the
 * entity was drawn with: a sphere small on screen is drawn with a coarser level.
 */
function sphereInnermost(drawnMesh: string | undefined): number {
  const [, rings, segments] = /^sphere-(\d+)x(\d+)$/.exec(drawnMesh ?? '') ?? [];
  if (!rings || !segments) throw new Error(`surface check: a sphere drawn with mesh "${drawnMesh}"; expected a built-in "sphere-RxS"`);
  return Math.cos(Math.PI / (2 * Number(rings))) * Math.cos(Math.PI / Number(segments));
}

const degrees = (cosine: number): number => (Math.acos(Math.min(1, Math.max(-1, cosine))) * 180) / Math.PI;

export function checkSurfaceGeometry(probe: SurfaceProbeReadback, inputs: ShadingInputsReadback, scene: SceneDescription): SurfaceGeometryCheck {
  const byName = new Map(scene.entities.map((entity) => [entity.name, entity]));
  const result: SurfaceGeometryCheck = { checked: 0, worstOffSurface: 0, worstNormalAngle: 0, worstOffSurfaceAt: '', worstNormalAngleAt: '' };
  const local = vec3.create();
  const normal = vec3.create();
  const inverse = quat.create();
  const scale = vec3.create();
  for (let pixel = 0; pixel < probe.width * probe.height; pixel++) {
    const eid = probe.toCameraAndEntity[pixel * 4 + 3]!;
    if (probe.normal[pixel * 4 + 3] !== PROBE_KIND.lit) continue;
    const entity = byName.get(inputs.names[eid] ?? '');
    const transformation = inputs.transformations[eid];
    if (!entity || typeof entity.mesh !== 'string' || !transformation) continue;
    vec3.set(scale, ...transformation.scale);
    quat.invert(inverse, transformation.rotation);
    // The point and normal in the entity's own unit-mesh frame.
    for (let k = 0; k < 3; k++) local[k] = inputs.camera[k]! - probe.toCameraAndEntity[pixel * 4 + k]! - transformation.position[k]!;
    vec3.transformQuat(local, local, inverse);
    vec3.divide(local, local, scale);
    vec3.set(normal, probe.normal[pixel * 4]!, probe.normal[pixel * 4 + 1]!, probe.normal[pixel * 4 + 2]!);
    vec3.normalize(normal, vec3.transformQuat(normal, normal, inverse));

    let offSurface: number;
    let cosine: number;
    if (entity.mesh === 'sphere') {
      // Radius 1 in the unit frame; the mesh's flat quads reach inside it, to its innermost. Outside that band is off.
      const length = vec3.length(local);
      offSurface = Math.max(length - 1, sphereInnermost(inputs.drawnMeshes[eid]) - length, 0);
      cosine = vec3.dot(normal, vec3.normalize(vec3.create(), local));
    } else if (entity.mesh === 'plane') {
      offSurface = Math.max(Math.abs(local[1]!), Math.abs(local[0]!) - 0.5, Math.abs(local[2]!) - 0.5, 0);
      cosine = normal[1]!;
    } else {
      // A box face: the normal's own axis is where the point is at ±0.5, and the rest within.
      const axis = [0, 1, 2].reduce((best, k) => (Math.abs(normal[k]!) > Math.abs(normal[best]!) ? k : best), 0);
      offSurface = Math.abs(Math.abs(local[axis]!) - 0.5);
      for (let k = 0; k < 3; k++) if (k !== axis) offSurface = Math.max(offSurface, Math.abs(local[k]!) - 0.5);
      cosine = Math.abs(normal[axis]!) * (Math.sign(normal[axis]!) === Math.sign(local[axis]!) ? 1 : -1);
    }
    const angle = degrees(cosine);
    result.checked++;
    const where = `pixel (${pixel % probe.width}, ${Math.floor(pixel / probe.width)}) on "${entity.name}"`;
    if (offSurface > result.worstOffSurface) {
      result.worstOffSurface = offSurface;
      result.worstOffSurfaceAt = where;
    }
    if (angle > result.worstNormalAngle) {
      result.worstNormalAngle = angle;
      result.worstNormalAngleAt = where;
    }
  }
  return result;
}
