// Objects into draw calls: one batch per (light set, mesh, shader features), so every object of a
// batch draws with the same program, the same Lights range and the same geometry.
// Batches keep the order of their nearest object and each keeps its objects nearest first, so the
// depth test still rejects hidden fragments early. A counting sort: no allocation per frame.

export interface DrawBatches {
  /** Batches this frame. */
  count: number;
  /** Per batch: its light set (lightSets.ts), its mesh, its shader features (sceneFeatures.ts), its first instance, its instances. */
  lightSet: Int32Array;
  mesh: Int32Array;
  features: Int32Array;
  first: Int32Array;
  size: Int32Array;
  /** Per object, in the order added: its batch. */
  batchOf: Int32Array;
  objects: number;
  /** Per batch: the instances placed so far (placeInBatch). */
  placed: Int32Array;
  /** Open addressing by (light set, mesh): batch + 1, 0 for empty; twice the capacity, a power of two. */
  table: Int32Array;
}

export function createDrawBatches(): DrawBatches {
  const capacity = 16;
  return {
    count: 0, lightSet: new Int32Array(capacity), mesh: new Int32Array(capacity), features: new Int32Array(capacity), first: new Int32Array(capacity), size: new Int32Array(capacity),
    batchOf: new Int32Array(64), objects: 0, placed: new Int32Array(capacity), table: new Int32Array(capacity * 2),
  };
}

export function resetDrawBatches(batches: DrawBatches): void {
  batches.count = 0;
  batches.objects = 0;
  batches.table.fill(0);
}

function hashKey(lightSet: number, mesh: number, features: number): number {
  const hash = Math.imul(lightSet, 0x9e3779b1) ^ Math.imul(mesh + 0x7f4a7c15, 0x85ebca6b) ^ Math.imul(features + 1, 0xc2b2ae35);
  return (hash ^ (hash >>> 13)) >>> 0;
}

function widen(from: Int32Array, length: number): Int32Array {
  const to = new Int32Array(length);
  to.set(from);
  return to;
}

function file(batches: DrawBatches, batch: number): void {
  const mask = batches.table.length - 1;
  let at = hashKey(batches.lightSet[batch]!, batches.mesh[batch]!, batches.features[batch]!) & mask;
  while (batches.table[at] !== 0) at = (at + 1) & mask;
  batches.table[at] = batch + 1;
}

function growBatches(batches: DrawBatches): void {
  const capacity = batches.lightSet.length * 2;
  batches.lightSet = widen(batches.lightSet, capacity);
  batches.mesh = widen(batches.mesh, capacity);
  batches.features = widen(batches.features, capacity);
  batches.first = widen(batches.first, capacity);
  batches.size = widen(batches.size, capacity);
  batches.placed = widen(batches.placed, capacity);
  batches.table = new Int32Array(capacity * 2);
  for (let batch = 0; batch < batches.count; batch++) file(batches, batch);
}

/** Adds the next object (drawn with `mesh`, lit by `lightSet`, needing shader `features`) to its batch. */
export function addToBatch(batches: DrawBatches, lightSet: number, mesh: number, features = 0): void {
  const mask = batches.table.length - 1;
  let batch = -1;
  for (let at = hashKey(lightSet, mesh, features) & mask; batches.table[at] !== 0; at = (at + 1) & mask) {
    const candidate = batches.table[at]! - 1;
    if (batches.lightSet[candidate] === lightSet && batches.mesh[candidate] === mesh && batches.features[candidate] === features) {
      batch = candidate;
      break;
    }
  }
  if (batch < 0) {
    if (batches.count === batches.lightSet.length) growBatches(batches);
    batch = batches.count++;
    batches.lightSet[batch] = lightSet;
    batches.mesh[batch] = mesh;
    batches.features[batch] = features;
    batches.size[batch] = 0;
    file(batches, batch);
  }
  batches.size[batch]!++;
  if (batches.objects === batches.batchOf.length) batches.batchOf = widen(batches.batchOf, batches.objects * 2);
  batches.batchOf[batches.objects++] = batch;
}

/** Lays the batches out one after another from instance `base`; returns the instance after the last. */
export function layOutBatches(batches: DrawBatches, base: number): number {
  let next = base;
  for (let batch = 0; batch < batches.count; batch++) {
    batches.first[batch] = next;
    batches.placed[batch] = 0;
    next += batches.size[batch]!;
  }
  return next;
}

/** The instance (record) of the `object`-th object added, once the batches are laid out. */
export function placeInBatch(batches: DrawBatches, object: number): number {
  const batch = batches.batchOf[object]!;
  return batches.first[batch]! + batches.placed[batch]!++;
}
