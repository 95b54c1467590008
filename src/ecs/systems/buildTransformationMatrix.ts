// BuildTransformationMatrix: each Transformation becomes a model matrix, and the normal matrix
// (the inverse transpose of its upper 3×3) that keeps normals perpendicular under uneven scale.

import { mat3, mat4 } from 'gl-matrix';
import type { GhostlightWorld } from '../world';

export function buildTransformationMatrixSystem(world: GhostlightWorld): void {
  const { Transformation, TransformationMatrix } = world.components;
  for (const eid of world.queries.transformed()) {
    const model = TransformationMatrix.model[eid]!;
    mat4.fromRotationTranslationScale(model, Transformation.rotation[eid]!, Transformation.position[eid]!, Transformation.scale[eid]!);
    // Scale is checked non-zero when set, so the inverse exists.
    mat3.normalFromMat4(TransformationMatrix.normal[eid]!, model);
  }
}
