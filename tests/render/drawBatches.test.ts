// Objects into instanced draw calls: one batch per (light set, mesh), in the order of each batch's
// first object, each batch's objects in the order they came (nearest first), every record used once.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { addToBatch, createDrawBatches, layOutBatches, placeInBatch, resetDrawBatches } from '../../src/render/drawBatches';

/** The batches and records a plain Map gives, the slow way. */
function expectedLayout(objects: readonly [number, number][], base: number) {
  const order: string[] = [];
  const members = new Map<string, number[]>();
  objects.forEach(([set, mesh], index) => {
    const key = `${set}/${mesh}`;
    if (!members.has(key)) {
      order.push(key);
      members.set(key, []);
    }
    members.get(key)!.push(index);
  });
  const record = new Array<number>(objects.length);
  let next = base;
  for (const key of order) for (const index of members.get(key)!) record[index] = next++;
  return { batches: order.map((key) => ({ key, size: members.get(key)!.length })), record, end: next };
}

describe('draw batches', () => {
  it('match a plain grouping for any objects, light sets and meshes, frame after frame', () => {
    const batches = createDrawBatches();
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.nat(40), fc.nat(6)), { maxLength: 300 }), fc.nat(1000), (objects, base) => {
        resetDrawBatches(batches);
        for (const [set, mesh] of objects) addToBatch(batches, set, mesh);
        const end = layOutBatches(batches, base);
        const records = objects.map((_, index) => placeInBatch(batches, index));
        const expected = expectedLayout(objects, base);
        expect(end).toBe(expected.end);
        expect(records).toEqual(expected.record);
        const found = Array.from({ length: batches.count }, (_, batch) => ({ key: `${batches.lightSet[batch]}/${batches.mesh[batch]}`, size: batches.size[batch] }));
        expect(found).toEqual(expected.batches);
      }),
      { numRuns: 300 },
    );
  });

  it('holds thousands of batches (the tables grow)', () => {
    const batches = createDrawBatches();
    for (let i = 0; i < 5000; i++) addToBatch(batches, i, i % 3);
    for (let i = 0; i < 5000; i++) addToBatch(batches, i, i % 3);
    expect(batches.count).toBe(5000);
    expect(layOutBatches(batches, 0)).toBe(10_000);
    const records = Array.from({ length: 10_000 }, (_, object) => placeInBatch(batches, object));
    // Object 5001 is batch 1's second: after batch 0's two records and batch 1's first.
    expect(records[5001]).toBe(3);
    expect(new Set(records).size).toBe(10_000);
  });
});
