// BuildTransformationMatrix: each Transformation becomes a model matrix, and the normal matrix
// (the inverse transpose of its upper 3×3) that keeps normals perpendicular under uneven scale.

import { mat3, mat4 } from 'gl-matrix';
import { GhostlightInputError } from '../../core/errors.js';
import { isolate } from '../isolation.js';
import type { GhostlightWorld } from '../world.js';

export function buildTransformationMatrixSystem(world: GhostlightWorld): void {
  const { Transformation, TransformationMatrix } = world.components;
  const transformed = world.queries.transformed();
  // Indexed loops throughout the frame: for…of makes an iterator wherever V8 has not optimised it away.
  for (let i = 0; i < transformed.length; i++) {
    const eid = transformed[i]!;
    const model = TransformationMatrix.model[eid]!;
    mat4.fromRotationTranslationScale(model, Transformation.rotation[eid]!, Transformation.position[eid]!, Transformation.scale[eid]!);
    // IsolateBadValues holds scale to [1e-6, 1e6] and rotation to unit length, so the inverse
    // exists; this is the last guard, should a step after it break that. The render system's
    // query leaves the entity out from this frame on.
    if (!mat3.normalFromMat4(TransformationMatrix.normal[eid]!, model)) isolate(world, eid, 'Transformation', 'matrix', model, noInverse);
  }
}

function noInverse(where: string, field: string, value: unknown): never {
  throw new GhostlightInputError(`${where}: its ${field} has no inverse (a scale of 0?), so normals cannot be transformed`, field, value);
}
