// The per-object records of the instanced programs, one per object drawn this frame, in one
// uniform buffer: the object's model matrix relative to the camera, its normal matrix and its
// ObjectMaterial (an emitter's record holds its model matrix and emission colour), laid out as
// instance.glsl reads them. A draw binds
// the range of its objects' records as the Instances block. Records are compared as they are
// written, and only the span of those that changed goes to the GPU: a still scene under a still
// camera uploads nothing (a camera that moves moves every record relative to it).

import type { FrameInputs } from './frameInputs.js';
import { INSTANCE_RECORD_BYTES, INSTANCE_RECORD_VEC4S, INSTANCES_PER_DRAW, UNIFORM_BLOCK_BINDINGS } from './bindings.js';

const RECORD_WORDS = INSTANCE_RECORD_VEC4S * 4;
// Where each value starts in a record, in 32-bit words (instance.glsl's instance_vector(k) is word 4k).
const MODEL = 0;
const NORMAL_MATRIX = 16;
const COLOUR = 28;
const SPECULAR = 32;
const AMBIENT = 36;
const SHININESS = 40;
const REFLECTANCE = 41;

export interface InstanceStream {
  readonly buffer: WebGLBuffer;
  /** The records as floats, and the same bytes as words (shininess is a uint). */
  floats: Float32Array;
  words: Uint32Array;
  /** Bytes the GPU buffer has room for. */
  gpuBytes: number;
  /** The words written since the last upload that differ from what the GPU holds: [from, to). */
  changedFrom: number;
  changedTo: number;
}

export function createInstanceStream(gl: WebGL2RenderingContext): InstanceStream {
  const alignment = Number(gl.getParameter(gl.UNIFORM_BUFFER_OFFSET_ALIGNMENT));
  if (!(INSTANCE_RECORD_BYTES % alignment === 0)) {
    throw new Error(`this GPU aligns uniform buffer ranges to ${alignment} bytes; Ghostlight's records need a divisor of ${INSTANCE_RECORD_BYTES} (WebGL2 allows at most 256)`);
  }
  const buffer = gl.createBuffer();
  if (!buffer) throw new Error('could not create the instance buffer (context lost?)');
  const words = new Uint32Array(INSTANCES_PER_DRAW * RECORD_WORDS);
  return { buffer, floats: new Float32Array(words.buffer), words, gpuBytes: 0, changedFrom: Infinity, changedTo: 0 };
}

/**
 * Room for `count` records and a whole draw's range past the last one starting (a bound range is
 * INSTANCES_PER_DRAW records, whatever the draw uses), kept from frame to frame (grown by
 * doubling, with what was written).
 */
export function reserveInstances(stream: InstanceStream, count: number): void {
  const needed = (count + INSTANCES_PER_DRAW) * RECORD_WORDS;
  if (needed <= stream.words.length) return;
  let length = stream.words.length;
  while (length < needed) length *= 2;
  const words = new Uint32Array(length);
  words.set(stream.words);
  stream.words = words;
  stream.floats = new Float32Array(words.buffer);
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

/**
 * The float64 model matrix as the GPU takes it: its translation less the camera's position, formed
 * in float64 before it becomes float32, so the shaders work with the camera at the origin.
 */
function putRelativeModel(floats: Float32Array, at: number, model: ArrayLike<number>, camera: ArrayLike<number>): boolean {
  let changed = false;
  for (let k = 0; k < 16; k++) {
    const value = k >= 12 && k < 15 ? model[k]! - camera[k - 12]! : model[k]!;
    if (floats[at + k] !== Math.fround(value)) {
      floats[at + k] = value;
      changed = true;
    }
  }
  return changed;
}

/** The normal matrix's three columns, each at the start of its vec4. */
function putColumns(floats: Float32Array, at: number, matrix: ArrayLike<number>): boolean {
  let changed = false;
  for (let column = 0; column < 3; column++) {
    for (let row = 0; row < 3; row++) {
      const value = matrix[column * 3 + row]!;
      if (floats[at + column * 4 + row] !== value) {
        floats[at + column * 4 + row] = value;
        changed = true;
      }
    }
  }
  return changed;
}

/** Record `index` becomes lit entity `eid`'s TransformationMatrix (its model as drawn: `model`) and ObjectMaterial. */
export function writeLitInstance(stream: InstanceStream, index: number, frame: FrameInputs, eid: number, model: ArrayLike<number>): void {
  const { TransformationMatrix, ObjectMaterial } = frame.components;
  const { floats, words } = stream;
  const at = index * RECORD_WORDS;
  let changed = putRelativeModel(floats, at + MODEL, model, frame.view.cameraPosition);
  changed = putColumns(floats, at + NORMAL_MATRIX, TransformationMatrix.normal[eid]!) || changed;
  changed = put(floats, at + COLOUR, ObjectMaterial.diffuse[eid]!, 3) || changed;
  changed = put(floats, at + SPECULAR, ObjectMaterial.specular[eid]!, 3) || changed;
  changed = put(floats, at + AMBIENT, ObjectMaterial.ambient[eid]!, 3) || changed;
  const shininess = ObjectMaterial.shininess[eid]!;
  if (words[at + SHININESS] !== shininess) {
    words[at + SHININESS] = shininess;
    changed = true;
  }
  const reflectance = ObjectMaterial.reflectance[eid] ?? 0;
  if (floats[at + REFLECTANCE] !== Math.fround(reflectance)) {
    floats[at + REFLECTANCE] = reflectance;
    changed = true;
  }
  if (changed) markChanged(stream, at, at + REFLECTANCE + 1);
}

/** Record `index` becomes emitter `eid`'s model matrix (as drawn: `model`) and Emissive colour. */
export function writeEmitterInstance(stream: InstanceStream, index: number, frame: FrameInputs, eid: number, model: ArrayLike<number>): void {
  const { Emissive } = frame.components;
  const at = index * RECORD_WORDS;
  let changed = putRelativeModel(stream.floats, at + MODEL, model, frame.view.cameraPosition);
  changed = put(stream.floats, at + COLOUR, Emissive.color[eid]!, 3) || changed;
  if (changed) markChanged(stream, at + MODEL, at + COLOUR + 3);
}

/** Sends the changed span of the records (all of them when the GPU buffer must grow). */
export function uploadInstances(gl: WebGL2RenderingContext, stream: InstanceStream): void {
  gl.bindBuffer(gl.UNIFORM_BUFFER, stream.buffer);
  if (stream.words.byteLength > stream.gpuBytes) {
    stream.gpuBytes = stream.words.byteLength;
    gl.bufferData(gl.UNIFORM_BUFFER, stream.words, gl.DYNAMIC_DRAW);
  } else if (stream.changedTo > stream.changedFrom) {
    gl.bufferSubData(gl.UNIFORM_BUFFER, stream.changedFrom * 4, stream.words, stream.changedFrom, stream.changedTo - stream.changedFrom);
  }
  stream.changedFrom = Infinity;
  stream.changedTo = 0;
}

/** Binds the INSTANCES_PER_DRAW records from `first` on as the Instances block. */
export function bindInstanceRange(gl: WebGL2RenderingContext, stream: InstanceStream, first: number): void {
  gl.bindBufferRange(gl.UNIFORM_BUFFER, UNIFORM_BLOCK_BINDINGS.Instances, stream.buffer, first * INSTANCE_RECORD_BYTES, INSTANCES_PER_DRAW * INSTANCE_RECORD_BYTES);
}

export function deleteInstanceStream(gl: WebGL2RenderingContext, stream: InstanceStream): void {
  gl.deleteBuffer(stream.buffer);
}
