// The layout's rules, held on the import graph of src/ (tests/layout/imports.ts): no file imports
// itself back through others, and each folder imports only from itself and the layers below it.
// The engine sits at the bottom, the game and the page above it:
//   core ← lighting ← render ← ecs ← scene ← maze ← settings, audio ← ui ← app ← embed, testing ← main.ts
// testing/ (the e2e instruments) is loaded by the test pages alone, so the library never ships it.

import { describe, expect, it } from 'vitest';
import { importCycles, importGraph, sourceFiles, type ImportEdge } from './imports';

/** Each top-level folder of src/ (and the page entry) with its layer; a layer imports only lower ones. */
const LAYERS: Readonly<Record<string, number>> = {
  core: 0,
  lighting: 1,
  render: 2,
  ecs: 3,
  scene: 4,
  maze: 5,
  settings: 6,
  audio: 6,
  ui: 7,
  app: 8,
  embed: 9,
  testing: 9,
  'main.ts': 10,
};

const folderOf = (file: string): string => file.split('/')[0]!;

/** The imports that break the layering: upward, or sideways between two folders of one layer. */
function layerViolations(edges: readonly ImportEdge[]): string[] {
  const problems: string[] = [];
  for (const { from, to, specifier, line } of edges) {
    const source = folderOf(from);
    const target = folderOf(to);
    if (source === target) continue;
    const sourceLayer = LAYERS[source];
    const targetLayer = LAYERS[target];
    if (sourceLayer === undefined || targetLayer === undefined) {
      problems.push(`src/${from}:${line}: '${specifier}' joins a folder the layout has no layer for (${sourceLayer === undefined ? source : target}); add it to LAYERS`);
    } else if (targetLayer >= sourceLayer) {
      problems.push(`src/${from}:${line}: ${source}/ (layer ${sourceLayer}) imports ${target}/ (layer ${targetLayer}) through '${specifier}'; a folder imports only from layers below it`);
    }
  }
  return problems;
}

/** Every file reachable from `entry` by its imports. */
function reachableFrom(entry: string, edges: readonly ImportEdge[]): Set<string> {
  const seen = new Set([entry]);
  const queue = [entry];
  while (queue.length > 0) {
    const file = queue.shift()!;
    for (const edge of edges) if (edge.from === file && !seen.has(edge.to)) {
      seen.add(edge.to);
      queue.push(edge.to);
    }
  }
  return seen;
}

describe('the layout of src/', () => {
  const edges = importGraph();

  it('reads every file\'s imports (the graph is not empty, and finds a known edge)', () => {
    expect(sourceFiles().length).toBeGreaterThan(100);
    expect(edges.some(({ from, to }) => from === 'maze/pipeline.ts' && to === 'ecs/pipeline.ts')).toBe(true);
    // Type-only and dynamic imports count too.
    expect(edges.some(({ from, to }) => from === 'render/frameInputs.ts' && to === 'render/geometry.ts')).toBe(true);
    expect(edges.some(({ from, to }) => from === 'main.ts' && to === 'testing/instruments.ts')).toBe(true);
  });

  it('has no import cycles', () => {
    expect(importCycles(edges).map((cycle) => cycle.join(' → '))).toEqual([]);
  });

  it('imports only downward: core ← lighting ← render ← ecs ← scene ← maze ← settings, audio ← ui ← app ← embed', () => {
    expect(layerViolations(edges)).toEqual([]);
  });

  it('keeps the test instruments out of the library: nothing reachable from src/embed/index.ts is in testing/', () => {
    const library = reachableFrom('embed/index.ts', edges);
    expect(library.size).toBeGreaterThan(50);
    expect([...library].filter((file) => folderOf(file) === 'testing')).toEqual([]);
  });

  it("names every file it imports with '.js', so the shipped declarations resolve under moduleResolution nodenext", () => {
    const unnamed = edges.filter(({ specifier }) => !specifier.endsWith('.js')).map(({ from, line, specifier }) => `src/${from}:${line}: '${specifier}'`);
    expect(unnamed).toEqual([]);
  });

  it('catches what it is there to catch: a cycle, an upward import, a folder with no layer', () => {
    const edge = (from: string, to: string): ImportEdge => ({ from, to, specifier: to, line: 1 });
    expect(importCycles([edge('a.ts', 'b.ts'), edge('b.ts', 'c.ts'), edge('c.ts', 'a.ts')])).toEqual([['a.ts', 'b.ts', 'c.ts']]);
    expect(importCycles([edge('a.ts', 'a.ts')])).toEqual([['a.ts']]);
    expect(importCycles([edge('a.ts', 'b.ts'), edge('b.ts', 'c.ts')])).toEqual([]);
    expect(layerViolations([edge('render/renderer.ts', 'ecs/world.ts')])).toHaveLength(1);
    expect(layerViolations([edge('settings/quality.ts', 'audio/sounds.ts')])).toHaveLength(1);
    expect(layerViolations([edge('embed/mount.ts', 'testing/instruments.ts')])).toHaveLength(1);
    expect(layerViolations([edge('game/x.ts', 'core/errors.ts')])[0]).toContain('add it to LAYERS');
    expect(layerViolations([edge('ecs/world.ts', 'render/renderer.ts'), edge('maze/state.ts', 'maze/grid.ts')])).toEqual([]);
  });
});
