// An entity's bounding sphere in world space: its mesh's (centred on the mesh's origin), moved and
// scaled like the entity (a rotation keeps a sphere). Culling and light selection both judge an
// object by it, the render system and the instruments alike.

import type { FrameInputs } from './frameInputs.js';

/** Writes the centre into `centre` and returns the radius. */
export function boundingSphere(frame: FrameInputs, eid: number, centre: Float64Array | number[]): number {
  const model = frame.components.TransformationMatrix.model[eid]!;
  const scale = frame.components.Transformation.scale[eid]!;
  centre[0] = model[12]!;
  centre[1] = model[13]!;
  centre[2] = model[14]!;
  return frame.meshes.radius[frame.components.MeshRef.mesh[eid]!]! * Math.max(Math.abs(scale[0]!), Math.abs(scale[1]!), Math.abs(scale[2]!));
}
