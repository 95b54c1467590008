// BuildTransformationMatrix: each Transformation becomes a model matrix, and the normal matrix
// (the inverse transpose of its upper 3×3) that keeps normals perpendicular under uneven scale.

import { mat3, mat4 } from 'gl-matrix';
import { describeEntity, GhostlightInputError } from '../../lighting/validate';
import type { GhostlightWorld } from '../world';

export function buildTransformationMatrixSystem(world: GhostlightWorld): void {
  const { Transformation, TransformationMatrix } = world.components;
  const transformed = world.queries.transformed();
  // Indexed loops throughout the frame: for…of makes an iterator wherever V8 has not optimised it away.
  for (let i = 0; i < transformed.length; i++) {
    const eid = transformed[i]!;
    const model = TransformationMatrix.model[eid]!;
    mat4.fromRotationTranslationScale(model, Transformation.rotation[eid]!, Transformation.position[eid]!, Transformation.scale[eid]!);
    // Scale is held to [1e-6, 1e6] when set, so the inverse exists; a direct write may break that.
    if (!mat3.normalFromMat4(TransformationMatrix.normal[eid]!, model)) {
      throw new GhostlightInputError(
        `Transformation of ${describeEntity(eid, world.components.Name[eid])}: its matrix has no inverse (a scale of 0?), so normals cannot be transformed`,
      );
    }
  }
}
