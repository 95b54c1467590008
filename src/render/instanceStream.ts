// The per-instance records of the instanced programs, one per object drawn this frame, in one
// vertex buffer: the object's model and normal matrices and its ObjectMaterial (an emitter's record
// holds its model matrix and emission colour). Records are compared as they are written, and only
// the span of those that changed goes to the GPU: a still scene uploads nothing.

import type { GhostlightWorld } from '../ecs/world';
import { ATTRIBUTE_LOCATIONS } from './bindings';

/** Floats per record: model 16, normal matrix 9, colour (diffuse or emission) 3, specular 3, ambient 3, shininess 1 (a uint). */
const RECORD_FLOATS = 35;
const RECORD_BYTES = RECORD_FLOATS * 4;
const MODEL = 0;
const NORMAL_MATRIX = 16;
const COLOUR = 25;
const SPECULAR = 28;
const AMBIENT = 31;
const SHININESS = 34;

export interface InstanceStream {
  readonly buffer: WebGLBuffer;
  /** The records as floats, and the same bytes as words (shininess is a uint). */
  floats: Float32Array;
  words: Uint32Array;
  /** Records the GPU buffer has room for. */
  gpuCapacity: number;
  /** The floats written since the last upload that differ from what the GPU holds: [from, to). */
  changedFrom: number;
  changedTo: number;
  /** Bytes uploaded by the last uploadInstances (for tests and the benchmarks). */
  uploadedBytes: number;
}

export function createInstanceStream(gl: WebGL2RenderingContext): InstanceStream {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('could not create the instance buffer (context lost?)');
  const floats = new Float32Array(64 * RECORD_FLOATS);
  return { buffer, floats, words: new Uint32Array(floats.buffer), gpuCapacity: 0, changedFrom: Infinity, changedTo: 0, uploadedBytes: 0 };
}

/** Room for `count` records, kept from frame to frame (grown by doubling, with what was written). */
export function reserveInstances(stream: InstanceStream, count: number): void {
  if (count * RECORD_FLOATS <= stream.floats.length) return;
  let records = stream.floats.length / RECORD_FLOATS;
  while (records < count) records *= 2;
  const floats = new Float32Array(records * RECORD_FLOATS);
  floats.set(stream.floats);
  stream.floats = floats;
  stream.words = new Uint32Array(floats.buffer);
}

function markChanged(stream: InstanceStream, from: number, to: number): void {
  if (from < stream.changedFrom) stream.changedFrom = from;
  if (to > stream.changedTo) stream.changedTo = to;
}

/** Copies `length` values into the record's floats at `at`; whether any differed from what was there. */
function put(floats: Float32Array, at: number, values: ArrayLike<number>, length: number): boolean {
  let changed = false;
  for (let k = 0; k < length; k++) {
    const value = values[k]!;
    // NaN never equals itself, so a NaN is rewritten (and uploaded) each time: harmless.
    if (floats[at + k] !== value) {
      floats[at + k] = value;
      changed = true;
    }
  }
  return changed;
}

/** Record `index` becomes lit entity `eid`'s TransformationMatrix and ObjectMaterial. */
export function writeLitInstance(stream: InstanceStream, index: number, world: GhostlightWorld, eid: number): void {
  const { TransformationMatrix, ObjectMaterial } = world.components;
  const { floats, words } = stream;
  const at = index * RECORD_FLOATS;
  let changed = put(floats, at + MODEL, TransformationMatrix.model[eid]!, 16);
  changed = put(floats, at + NORMAL_MATRIX, TransformationMatrix.normal[eid]!, 9) || changed;
  changed = put(floats, at + COLOUR, ObjectMaterial.diffuse[eid]!, 3) || changed;
  changed = put(floats, at + SPECULAR, ObjectMaterial.specular[eid]!, 3) || changed;
  changed = put(floats, at + AMBIENT, ObjectMaterial.ambient[eid]!, 3) || changed;
  const shininess = ObjectMaterial.shininess[eid]!;
  if (words[at + SHININESS] !== shininess) {
    words[at + SHININESS] = shininess;
    changed = true;
  }
  if (changed) markChanged(stream, at, at + RECORD_FLOATS);
}

/** Record `index` becomes emitter `eid`'s model matrix and Emissive colour. */
export function writeEmitterInstance(stream: InstanceStream, index: number, world: GhostlightWorld, eid: number): void {
  const { TransformationMatrix, Emissive } = world.components;
  const at = index * RECORD_FLOATS;
  let changed = put(stream.floats, at + MODEL, TransformationMatrix.model[eid]!, 16);
  changed = put(stream.floats, at + COLOUR, Emissive.color[eid]!, 3) || changed;
  if (changed) markChanged(stream, at + MODEL, at + COLOUR + 3);
}

/** Sends the changed span of the first `count` records (all of them when the GPU buffer must grow). */
export function uploadInstances(gl: WebGL2RenderingContext, stream: InstanceStream, count: number): void {
  gl.bindBuffer(gl.ARRAY_BUFFER, stream.buffer);
  stream.uploadedBytes = 0;
  if (count > stream.gpuCapacity) {
    stream.gpuCapacity = stream.floats.length / RECORD_FLOATS;
    gl.bufferData(gl.ARRAY_BUFFER, stream.floats, gl.DYNAMIC_DRAW);
    stream.uploadedBytes = stream.floats.byteLength;
  } else {
    const to = Math.min(stream.changedTo, count * RECORD_FLOATS);
    if (to > stream.changedFrom) {
      gl.bufferSubData(gl.ARRAY_BUFFER, stream.changedFrom * 4, stream.floats, stream.changedFrom, to - stream.changedFrom);
      stream.uploadedBytes = (to - stream.changedFrom) * 4;
    }
  }
  stream.changedFrom = Infinity;
  stream.changedTo = 0;
}

/**
 * Turns the per-instance attributes on in the bound vertex array, advancing once per instance.
 * Where they point is set per draw (pointInstanceAttributes).
 */
export function enableInstanceAttributes(gl: WebGL2RenderingContext): void {
  const first = ATTRIBUTE_LOCATIONS.model;
  for (let location = first; location <= ATTRIBUTE_LOCATIONS.shininess; location++) {
    gl.enableVertexAttribArray(location);
    gl.vertexAttribDivisor(location, 1);
  }
}

/**
 * Points the bound vertex array's per-instance attributes at the records from `first` on: WebGL2
 * has no base instance, so each draw of a batch starts the attributes at its own record.
 */
export function pointInstanceAttributes(gl: WebGL2RenderingContext, stream: InstanceStream, first: number): void {
  gl.bindBuffer(gl.ARRAY_BUFFER, stream.buffer);
  const base = first * RECORD_BYTES;
  const L = ATTRIBUTE_LOCATIONS;
  for (let column = 0; column < 4; column++) gl.vertexAttribPointer(L.model + column, 4, gl.FLOAT, false, RECORD_BYTES, base + (MODEL + column * 4) * 4);
  for (let column = 0; column < 3; column++) gl.vertexAttribPointer(L.normal_matrix + column, 3, gl.FLOAT, false, RECORD_BYTES, base + (NORMAL_MATRIX + column * 3) * 4);
  gl.vertexAttribPointer(L.diffuse, 3, gl.FLOAT, false, RECORD_BYTES, base + COLOUR * 4);
  gl.vertexAttribPointer(L.specular, 3, gl.FLOAT, false, RECORD_BYTES, base + SPECULAR * 4);
  gl.vertexAttribPointer(L.ambient, 3, gl.FLOAT, false, RECORD_BYTES, base + AMBIENT * 4);
  gl.vertexAttribIPointer(L.shininess, 1, gl.UNSIGNED_INT, RECORD_BYTES, base + SHININESS * 4);
}

export function deleteInstanceStream(gl: WebGL2RenderingContext, stream: InstanceStream): void {
  gl.deleteBuffer(stream.buffer);
}
