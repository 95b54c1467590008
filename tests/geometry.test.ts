// The built-in geometry: triangles wound counter-clockwise around their normals, unit sizes, and
// bad geometry refused with the vertex that is wrong.

import { describe, expect, it } from 'vitest';
import { addGeometry, boxGeometry, createMeshLibrary, planeGeometry, sphereGeometry, type Geometry } from '../src/render/geometry';

function vertex(values: Float32Array, index: number): [number, number, number] {
  return [values[index * 3]!, values[index * 3 + 1]!, values[index * 3 + 2]!];
}

function checkWinding(geometry: Geometry): void {
  for (let t = 0; t < geometry.indices.length; t += 3) {
    const [i0, i1, i2] = [geometry.indices[t]!, geometry.indices[t + 1]!, geometry.indices[t + 2]!];
    const [a, b, c] = [vertex(geometry.positions, i0), vertex(geometry.positions, i1), vertex(geometry.positions, i2)];
    const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const face = [e1[1]! * e2[2]! - e1[2]! * e2[1]!, e1[2]! * e2[0]! - e1[0]! * e2[2]!, e1[0]! * e2[1]! - e1[1]! * e2[0]!];
    const area = Math.hypot(face[0]!, face[1]!, face[2]!);
    expect(area, `${geometry.name} triangle ${t / 3} is degenerate`).toBeGreaterThan(1e-6);
    for (const index of [i0, i1, i2]) {
      const n = vertex(geometry.normals, index);
      const facing = (face[0]! * n[0] + face[1]! * n[1] + face[2]! * n[2]) / area;
      expect(facing, `${geometry.name} triangle ${t / 3} faces away from vertex ${index}'s normal`).toBeGreaterThan(0.5);
    }
  }
}

describe('built-in geometry', () => {
  for (const geometry of [boxGeometry(), sphereGeometry(), sphereGeometry(6, 8), planeGeometry()]) {
    it(`${geometry.name}: counter-clockwise around its normals`, () => checkWinding(geometry));
  }

  it('box spans -0.5..0.5 with unit normals on each of six faces', () => {
    const box = boxGeometry();
    expect(box.positions.length / 3).toBe(24);
    expect(Math.max(...box.positions)).toBe(0.5);
    expect(Math.min(...box.positions)).toBe(-0.5);
    for (let i = 0; i < 24; i++) expect(Math.hypot(...vertex(box.normals, i))).toBe(1);
  });

  it('sphere vertices lie on the unit sphere, with the radius as normal', () => {
    const sphere = sphereGeometry();
    for (let i = 0; i < sphere.positions.length / 3; i++) {
      expect(Math.hypot(...vertex(sphere.positions, i))).toBeCloseTo(1, 6);
      expect(vertex(sphere.normals, i)).toEqual(vertex(sphere.positions, i));
    }
  });
});

describe('geometry checks', () => {
  const good = planeGeometry();

  it('refuses a non-finite normal, naming the vertex', () => {
    const normals = good.normals.slice();
    normals[7] = Number.NaN;
    expect(() => addGeometry(createMeshLibrary(), { ...good, name: 'bad', normals })).toThrow(
      'geometry "bad": normals[7] (vertex 2) is NaN; expected a finite number',
    );
  });

  it('refuses an index past the last vertex and a partial triangle', () => {
    expect(() => addGeometry(createMeshLibrary(), { ...good, name: 'far', indices: new Uint16Array([0, 1, 4]) })).toThrow(
      'geometry "far": indices[2] is 4; expected a vertex below 4',
    );
    expect(() => addGeometry(createMeshLibrary(), { ...good, name: 'partial', indices: new Uint16Array([0, 1]) })).toThrow(
      /2 indices; expected whole triangles/,
    );
  });

  it('adds a geometry once per name and leaves the library untouched on refusal', () => {
    const library = createMeshLibrary();
    expect(addGeometry(library, good)).toBe(0);
    expect(addGeometry(library, planeGeometry())).toBe(0);
    expect(() => addGeometry(library, { ...good, name: 'broken', positions: new Float32Array(5) })).toThrow();
    expect(library.geometries.length).toBe(1);
  });
});
