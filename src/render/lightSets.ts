// The frame's distinct light selections, each packed once into one uniform buffer: a draw binds its
// selection's range as the Lights block (lightSum.glsl). Objects lit by the same lights (in a scene
// of at most eight, every object) share one set, and so can share a draw. The buffer is written and
// uploaded once per frame.

import type { LightSetup } from '../lighting/lightSetup.js';
import { MAX_LIGHT_COUNT } from '../lighting/limits.js';
import type { LightSelection } from './lightSelection.js';
import { UNIFORM_BLOCK_BINDINGS } from './bindings.js';
import { isUnattenuated } from './sceneFeatures.js';
import { FEATURE_ATTENUATION } from './litVariant.js';

/** Bytes of one light in the block: position, colour and attenuation, a vec4 each (std140). */
const LIGHT_BYTES = 48;

export interface LightSets {
  readonly buffer: WebGLBuffer;
  /** Where a range may start in a uniform buffer (UNIFORM_BUFFER_OFFSET_ALIGNMENT). */
  readonly alignment: number;
  /** Sets this frame. */
  count: number;
  /** Per set: its light count, its LightSetup slots (MAX_LIGHT_COUNT a set), its byte offset. */
  lightCount: Int32Array;
  /** Per set: FEATURE_ATTENUATION if any of its lights is attenuated, else 0 (sceneFeatures.ts). */
  features: Int32Array;
  slots: Int32Array;
  byteOffset: Int32Array;
  /** The packed blocks, and the bytes used this frame. */
  data: Float32Array;
  usedBytes: number;
  /** Open addressing by the selection's hash: set + 1, 0 for empty. Twice the capacity, a power of two. */
  table: Int32Array;
  /** Bytes the GPU buffer has room for. */
  gpuBytes: number;
}

export function createLightSets(gl: WebGL2RenderingContext): LightSets {
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('could not create the lights uniform buffer (context lost?)');
  const alignment = Math.max(4, Number(gl.getParameter(gl.UNIFORM_BUFFER_OFFSET_ALIGNMENT)));
  const capacity = 16;
  return {
    buffer, alignment, count: 0,
    lightCount: new Int32Array(capacity), features: new Int32Array(capacity), slots: new Int32Array(capacity * MAX_LIGHT_COUNT), byteOffset: new Int32Array(capacity),
    data: new Float32Array((capacity * setStride(alignment, MAX_LIGHT_COUNT)) / 4), usedBytes: 0,
    table: new Int32Array(capacity * 2), gpuBytes: 0,
  };
}

/** Bytes a set of `lights` lights takes, rounded up to where the next may start. */
function setStride(alignment: number, lights: number): number {
  return Math.ceil((lights * LIGHT_BYTES) / alignment) * alignment;
}

export function resetLightSets(sets: LightSets): void {
  sets.count = 0;
  sets.usedBytes = 0;
  sets.table.fill(0);
}

function hashSelection(selection: LightSelection): number {
  let hash = selection.count;
  for (let i = 0; i < selection.count; i++) hash = Math.imul(hash ^ selection.indices[i]!, 0x9e3779b1) + 0x7f4a7c15;
  return (hash ^ (hash >>> 15)) >>> 0;
}

function matches(sets: LightSets, set: number, selection: LightSelection): boolean {
  if (sets.lightCount[set] !== selection.count) return false;
  const base = set * MAX_LIGHT_COUNT;
  for (let i = 0; i < selection.count; i++) if (sets.slots[base + i] !== selection.indices[i]) return false;
  return true;
}

function grow(sets: LightSets): void {
  const capacity = sets.lightCount.length * 2;
  const lightCount = new Int32Array(capacity);
  lightCount.set(sets.lightCount);
  const slots = new Int32Array(capacity * MAX_LIGHT_COUNT);
  slots.set(sets.slots);
  const byteOffset = new Int32Array(capacity);
  byteOffset.set(sets.byteOffset);
  const features = new Int32Array(capacity);
  features.set(sets.features);
  const data = new Float32Array((capacity * setStride(sets.alignment, MAX_LIGHT_COUNT)) / 4);
  data.set(sets.data);
  Object.assign(sets, { lightCount, features, slots, byteOffset, data, table: new Int32Array(capacity * 2) });
  // Re-filed at the new table size.
  for (let set = 0; set < sets.count; set++) file(sets, set, hashFromSlots(sets, set));
}

function hashFromSlots(sets: LightSets, set: number): number {
  scratch.count = sets.lightCount[set]!;
  scratch.indices.set(sets.slots.subarray(set * MAX_LIGHT_COUNT, (set + 1) * MAX_LIGHT_COUNT));
  return hashSelection(scratch);
}

const scratch: LightSelection = { count: 0, indices: new Int32Array(MAX_LIGHT_COUNT), leading: false };

function file(sets: LightSets, set: number, hash: number): void {
  const mask = sets.table.length - 1;
  let at = hash & mask;
  while (sets.table[at] !== 0) at = (at + 1) & mask;
  sets.table[at] = set + 1;
}

/**
 * The set of this selection's lights: found if an earlier object of the frame had the same,
 * otherwise added, its lights packed from the LightSetup in slot order (positions relative to `camera`).
 */
export function lightSetOf(sets: LightSets, selection: LightSelection, setup: LightSetup, camera: ArrayLike<number>): number {
  const hash = hashSelection(selection);
  const mask = sets.table.length - 1;
  for (let at = hash & mask; sets.table[at] !== 0; at = (at + 1) & mask) {
    const set = sets.table[at]! - 1;
    if (matches(sets, set, selection)) return set;
  }
  if (sets.count === sets.lightCount.length) grow(sets);
  const set = sets.count++;
  const count = selection.count;
  sets.lightCount[set] = count;
  sets.slots.set(selection.indices, set * MAX_LIGHT_COUNT);
  sets.byteOffset[set] = sets.usedBytes;
  let attenuated = false;
  for (let i = 0; i < count; i++) if (!isUnattenuated(setup.attenuation, selection.indices[i]! * 3)) attenuated = true;
  sets.features[set] = attenuated ? FEATURE_ATTENUATION : 0;
  packLights(sets.data, sets.usedBytes / 4, selection, setup, camera);
  sets.usedBytes += setStride(sets.alignment, count);
  file(sets, set, hash);
  return set;
}

/**
 * light_position[count], light_color[count], light_attenuation[count], vec4s, from float `at`; the
 * positions relative to `camera`, subtracted in float64 before they become float32.
 */
function packLights(data: Float32Array, at: number, selection: LightSelection, setup: LightSetup, camera: ArrayLike<number>): void {
  const count = selection.count;
  for (let i = 0; i < count; i++) {
    const slot = selection.indices[i]! * 3;
    for (let k = 0; k < 3; k++) {
      data[at + i * 4 + k] = setup.position[slot + k]! - camera[k]!;
      data[at + (count + i) * 4 + k] = setup.color[slot + k]!;
      data[at + (2 * count + i) * 4 + k] = setup.attenuation[slot + k]!;
    }
  }
}

/** This frame's sets to the GPU, in one upload. */
export function uploadLightSets(gl: WebGL2RenderingContext, sets: LightSets): void {
  if (sets.usedBytes === 0) return;
  gl.bindBuffer(gl.UNIFORM_BUFFER, sets.buffer);
  if (sets.usedBytes > sets.gpuBytes) {
    sets.gpuBytes = sets.data.byteLength;
    gl.bufferData(gl.UNIFORM_BUFFER, sets.data, gl.DYNAMIC_DRAW);
  } else {
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, sets.data, 0, sets.usedBytes / 4);
  }
}

/** Binds a set's range as the Lights block; a set of no lights binds nothing (its program has no block). */
export function bindLightSet(gl: WebGL2RenderingContext, sets: LightSets, set: number): void {
  const count = sets.lightCount[set]!;
  if (count === 0) return;
  gl.bindBufferRange(gl.UNIFORM_BUFFER, UNIFORM_BLOCK_BINDINGS.Lights, sets.buffer, sets.byteOffset[set]!, count * LIGHT_BYTES);
}

export function deleteLightSets(gl: WebGL2RenderingContext, sets: LightSets): void {
  gl.deleteBuffer(sets.buffer);
}
