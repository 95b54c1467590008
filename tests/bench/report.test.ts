// The benchmark report: the Pareto front on hand-made points, the markdown table's figures and
// ratio column computed by hand, the SVG checked as XML (with a small checker, to add no
// dependency) and against the front, and the files writeReport leaves behind.

import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import {
  errorFloor,
  linearTicks,
  logTicks,
  markdownTable,
  ERROR_RESOLUTION,
  paretoFront,
  parseResults,
  placeLabels,
  svgLinePlot,
  svgPlot,
  useLogTime,
  writeReport,
  type BenchResults,
  type Box,
  type ResultPoint,
} from '../../bench/report';

function point(label: string, median: number, mean: number | null, more: Partial<ResultPoint> = {}): ResultPoint {
  return {
    renderer: 'ghostlight',
    label,
    options: {},
    size: { width: 640, height: 360 },
    objects: 10,
    lights: 4,
    frameTime: { median, worst: median * 1.5, frames: 60 },
    error: mean === null ? null : { worst: mean * 4, mean, psnr: 40, over2: 0.01 },
    ...more,
  };
}

function results(points: ResultPoint[]): BenchResults {
  return { date: '2025-01-02', machine: 'test machine', points };
}

const labels = (points: readonly ResultPoint[]): string[] => points.map((p) => p.label);

describe('paretoFront', () => {
  it('removes dominated points and sorts by frame time', () => {
    const a = point('a', 1, 5);
    const b = point('b', 2, 2);
    const c = point('c', 3, 3); // slower and worse than b
    const d = point('d', 4, 0.5);
    const e = point('e', 5, 0.5); // as accurate as d, slower
    expect(labels(paretoFront([e, d, c, b, a]))).toEqual(['a', 'b', 'd']);
  });

  it('keeps exact ties but not a point that is only equal on one axis', () => {
    const b1 = point('b1', 2, 2);
    const b2 = point('b2', 2, 2);
    const sameTimeWorse = point('same time, worse', 2, 3);
    const sameErrorSlower = point('same error, slower', 2.5, 2);
    expect(labels(paretoFront([sameTimeWorse, b1, sameErrorSlower, b2]))).toEqual(['b1', 'b2']);
  });

  it('leaves out points without an error, which neither join nor dominate the front', () => {
    const fastUnmeasured = point('unmeasured', 0.1, null);
    const a = point('a', 1, 1);
    const nan = point('nan', 0.5, Number.NaN);
    expect(labels(paretoFront([fastUnmeasured, a, nan]))).toEqual(['a']);
    expect(paretoFront([fastUnmeasured])).toEqual([]);
  });

  it('keeps points with a coarser mesh than the reference off the front, and lets them dominate nothing', () => {
    const coarse = point('coarse', 1, 0, { meshError: 0.04 });
    const standard = point('standard', 3, 0, { meshError: 0.01 });
    const smaller = point('50%', 2, 5, { meshError: 0.01 });
    const fine = point('fine', 6, 0, { meshError: 0.002 });
    // By pixels alone the coarse mesh wins outright.
    expect(labels(paretoFront([coarse, standard, smaller, fine]))).toEqual(['coarse']);
    expect(labels(paretoFront([coarse, standard, smaller, fine], undefined, 0.01))).toEqual(['50%', 'standard']);
    // A point whose mesh error is unknown counts as exact.
    expect(labels(paretoFront([point('three.js', 2.5, 1)], undefined, 0.01))).toEqual(['three.js']);
  });

  it('counts errors within ERROR_RESOLUTION as equal, so the faster of two exact renderings wins', () => {
    const fast = point('fast', 1, 0.0004);
    const slow = point('slow', 2, 0.0001);
    expect(ERROR_RESOLUTION).toBe(1e-3);
    expect(labels(paretoFront([slow, fast]))).toEqual(['fast']);
    // A real difference still counts.
    expect(labels(paretoFront([slow, point('fast but worse', 1, 0.002)]))).toEqual(['fast but worse', 'slow']);
  });

  it('is the point itself for one point, and empty for none', () => {
    const only = point('only', 3, 7);
    expect(paretoFront([only])).toEqual([only]);
    expect(paretoFront([])).toEqual([]);
  });

  it('uses the error accessor it is given', () => {
    const a = point('a', 1, 1, { error: { worst: 9, mean: 1, psnr: 40, over2: 0 } });
    const b = point('b', 2, 2, { error: { worst: 3, mean: 2, psnr: 40, over2: 0 } });
    const c = point('c', 3, 0.5, { error: { worst: 4, mean: 0.5, psnr: 40, over2: 0 } });
    // By mean error b is beaten by a; by worst error c is beaten by b.
    expect(labels(paretoFront([a, b, c]))).toEqual(['a', 'c']);
    expect(labels(paretoFront([a, b, c], (p) => p.error!.worst))).toEqual(['a', 'b']);
  });
});

/** The table's rows as header name → cell text. */
function parseTable(markdown: string): Record<string, string>[] {
  const split = (line: string): string[] =>
    line
      .slice(2, -2)
      .split(/(?<!\\) \| /)
      .map((c) => c.replace(/\\\|/g, '|'));
  const lines = markdown.trimEnd().split('\n');
  const header = split(lines[0]!);
  expect(lines[1]).toMatch(/^\|( ---:?)( \| ---:?)* \|$/);
  return lines.slice(2).map((line) => {
    const cells = split(line);
    expect(cells).toHaveLength(header.length);
    return Object.fromEntries(header.map((h, i) => [h, cells[i]!]));
  });
}

describe('markdownTable', () => {
  const peer = point('three.js default', 4, 0.8, { renderer: 'three.js', error: { worst: 6, mean: 0.8, psnr: 44.44, over2: 0.0125 } });
  const split = point('split | 100%', 3, 0.5, {
    options: { lighting: 'split', scale: 1 }, error: { worst: 3.5, mean: 0.5, psnr: Infinity, over2: 0 }, rayCast: { worst: 12, mean: 0.25, silhouetteMean: 7.5, mismatches: 3 },
  });
  const vertex = point('vertex', 1.5, 2.25, { options: { lighting: 'vertex', budget: 4 } });
  const slowWorse = point('slow', 5, 3);
  const unmeasured = point('unmeasured', 2, null);
  const otherScene = point('other scene', 6, 1, { lights: 8 });
  const all = results([peer, split, vertex, slowWorse, unmeasured, otherScene]);

  it('has one row per point with the figures and the ratio to three.js on the same scene', () => {
    const rows = parseTable(markdownTable(all));
    expect(rows).toHaveLength(6);
    const [rPeer, rSplit, rVertex, rSlow, rUnmeasured, rOther] = rows as [Record<string, string>, ...Record<string, string>[]];
    expect(rSplit).toMatchObject({
      renderer: 'ghostlight',
      label: 'split | 100%',
      lighting: 'split',
      scale: '1',
      budget: '',
      size: '640×360',
      objects: '10',
      lights: '4',
      'median ms': '3.00',
      'worst ms': '4.50',
      'worst err': '3.50',
      'mean err': '0.500',
      'PSNR dB': '∞',
      '>2/255 %': '0.00',
      'ray-cast worst': '12.00',
      'ray-cast mean': '0.250',
      'ray-cast edge mean': '7.500',
      'ray-cast wrong px': '3',
      '× three.js': '0.75×', // 3 / 4
    });
    expect(rPeer).toMatchObject({ renderer: 'three.js', 'PSNR dB': '44.4', '>2/255 %': '1.25', '× three.js': '1.00×' });
    expect(rVertex!['× three.js']).toBe('0.38×'); // 1.5 / 4 = 0.375
    expect(rVertex!.budget).toBe('4');
    expect(rSlow!['× three.js']).toBe('1.25×');
    expect(rUnmeasured).toMatchObject({ 'worst err': '–', 'mean err': '–', 'PSNR dB': '–', '>2/255 %': '–', 'ray-cast mean': '–', front: '', '× three.js': '0.50×' });
    // Eight lights: a different scene, with no three.js point to compare with.
    expect(rOther!['× three.js']).toBe('–');
  });

  it('marks the front of the rows shown', () => {
    const rows = parseTable(markdownTable(all, (p) => p.lights === 4));
    // vertex (1.5 ms, 2.25) and split (3 ms, 0.5) are the front; three.js is slower and worse than split.
    expect(rows.filter((r) => r.front === '★').map((r) => r.label)).toEqual(['split | 100%', 'vertex']);
    // With the fast one filtered away, the slow one is still dominated by split.
    const without = parseTable(markdownTable(all, (p) => p !== vertex && p.lights === 4));
    expect(without.filter((r) => r.front === '★').map((r) => r.label)).toEqual(['split | 100%']);
  });

  it('finds the three.js median among all the results even when the filter hides its row', () => {
    const rows = parseTable(markdownTable(all, (p) => p.renderer === 'ghostlight' && p.lights === 4));
    expect(rows.map((r) => r.renderer)).not.toContain('three.js');
    expect(rows.find((r) => r.label === 'split | 100%')!['× three.js']).toBe('0.75×');
  });

  it('compares with the fastest three.js point when a scene has several', () => {
    const slowPeer = point('three.js slow', 8, 0.1, { renderer: 'three.js' });
    const rows = parseTable(markdownTable(results([peer, slowPeer, split])));
    expect(rows.map((r) => r['× three.js'])).toEqual(['1.00×', '2.00×', '0.75×']);
  });

  it('escapes a pipe in a label so that the row keeps its cells', () => {
    expect(markdownTable(all)).toContain('split \\| 100%');
  });
});

/**
 * A small well-formedness check, enough for what svgPlot writes: an optional XML declaration,
 * one root element, balanced tags, double-quoted attributes, and `&` only in entities and `<` only
 * in tags (in text and attributes alike).
 */
function checkXml(xml: string): void {
  const entity = /&(?!(?:amp|lt|gt|quot|apos|#\d+|#x[0-9a-fA-F]+);)/;
  const rest = xml.replace(/^<\?xml [^?]*\?>/, '');
  const tag = /<(\/?)([A-Za-z_][\w:.-]*)((?:\s+[A-Za-z_][\w:.-]*="[^"<]*")*)\s*(\/?)>/y;
  const stack: string[] = [];
  let roots = 0;
  let i = 0;
  for (;;) {
    const lt = rest.indexOf('<', i);
    const text = rest.slice(i, lt < 0 ? undefined : lt);
    if (entity.test(text)) throw new Error(`unescaped & in text ${JSON.stringify(text)}`);
    if (text.includes('>')) throw new Error(`stray > in text ${JSON.stringify(text)}`);
    if (stack.length === 0 && text.trim() !== '') throw new Error(`text outside the root ${JSON.stringify(text)}`);
    if (lt < 0) break;
    tag.lastIndex = lt;
    const m = tag.exec(rest);
    if (!m) throw new Error(`bad tag at ${JSON.stringify(rest.slice(lt, lt + 60))}`);
    const [whole, closing, name, attributes, selfClosing] = m as unknown as [string, string, string, string, string];
    if (entity.test(attributes)) throw new Error(`unescaped & in attributes of <${name}>`);
    const attributeNames = [...attributes.matchAll(/([A-Za-z_][\w:.-]*)=/g)].map((a) => a[1]);
    if (new Set(attributeNames).size !== attributeNames.length) throw new Error(`repeated attribute in <${name}>`);
    if (closing) {
      if (attributes.trim() || selfClosing) throw new Error(`bad closing tag ${whole}`);
      const open = stack.pop();
      if (open !== name) throw new Error(`</${name}> closes <${open}>`);
    } else {
      if (stack.length === 0) roots++;
      if (!selfClosing) stack.push(name);
    }
    i = lt + whole.length;
  }
  if (stack.length > 0) throw new Error(`unclosed <${stack.join('>, <')}>`);
  if (roots !== 1) throw new Error(`${roots} root elements`);
}

interface Marker {
  renderer: string;
  x: number;
  y: number;
  front: boolean;
  element: string;
}

function markers(svg: string): Marker[] {
  return [...svg.matchAll(/<(circle|rect|path) [^>]*class="marker"[^>]*>/g)].map((m) => {
    const attr = (name: string): string | undefined => new RegExp(` ${name}="([^"]*)"`).exec(m[0])?.[1];
    return { renderer: attr('data-renderer')!, x: Number(attr('data-x')), y: Number(attr('data-y')), front: attr('data-front') === 'true', element: m[1]! };
  });
}

/** The corners of the front's path (M, H and V commands, absolute). */
function frontVertices(svg: string): { x: number; y: number }[] {
  const d = /<path class="front" d="([^"]*)"/.exec(svg)?.[1];
  if (d === undefined) return [];
  const vertices: { x: number; y: number }[] = [];
  let x = 0;
  let y = 0;
  for (const [, command, args] of d.matchAll(/([MHV])([^MHV]*)/g)) {
    const values = args!.trim().split(/\s+/).map(Number);
    if (command === 'M') [x, y] = values as [number, number];
    else if (command === 'H') x = values[0]!;
    else y = values[0]!;
    vertices.push({ x, y });
  }
  return vertices;
}

function textOf(svg: string, className: string): string[] {
  return [...svg.matchAll(new RegExp(`<text class="${className}"[^>]*>([^<]*)</text>`, 'g'))].map((m) => m[1]!);
}

describe('the XML checker', () => {
  it('rejects what it is there to catch', () => {
    expect(() => checkXml('<svg><g></svg>')).toThrow();
    expect(() => checkXml('<svg><text>a < b</text></svg>')).toThrow();
    expect(() => checkXml('<svg><text>a & b</text></svg>')).toThrow();
    expect(() => checkXml('<svg><text a="x & y"/></svg>')).toThrow();
    expect(() => checkXml('<svg/><svg/>')).toThrow();
    expect(() => checkXml('<?xml version="1.0"?>\n<svg><text a="&amp;">a &lt; b</text></svg>\n')).not.toThrow();
  });
});

describe('svgPlot', () => {
  const nasty = 'a<b & "c">d';
  const points = [
    point('fast', 0.8, 4),
    point(nasty, 2, 1.2),
    point('dominated', 3, 2),
    point('exact', 9, 0),
    point('three.js', 12, 0.6, { renderer: 'three.js' }),
    point('no error', 1.5, null),
  ];
  const svg = svgPlot(results(points), { title: 'Plot <test> & more', width: 800, height: 500 });

  it('is well-formed XML with the text escaped', () => {
    checkXml(svg);
    expect(svg).toContain('a&lt;b &amp; &quot;c&quot;&gt;d');
    expect(svg).not.toContain(nasty);
    expect(svg).toContain('Plot &lt;test&gt; &amp; more');
    expect(svg).not.toMatch(/<script|@import|url\(|href=/);
  });

  it('has one marker per point, a shape per renderer, and a legend', () => {
    const found = markers(svg);
    expect(found).toHaveLength(points.length);
    expect(found.filter((m) => m.renderer === 'ghostlight').every((m) => m.element === 'circle')).toBe(true);
    expect(found.filter((m) => m.renderer === 'three.js').map((m) => m.element)).toEqual(['rect']);
    expect(svg).toMatch(/<g class="legend"[\s\S]*>ghostlight<[\s\S]*>three\.js<[\s\S]*>Pareto front</);
    // Every point labelled.
    expect(textOf(svg, 'label').sort()).toEqual(points.map((p) => p.label.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;')).sort());
  });

  it('gives each peer engine a colour of its own and its tuned configuration a triangle', () => {
    const peers = ['Babylon.js', 'Babylon.js (frozen)', 'PlayCanvas', 'PlayCanvas (clustered)'];
    const withPeers = svgPlot(results(peers.map((renderer, i) => point(renderer, 2 + i, 1 + i, { renderer }))), { title: 'peers' });
    const found = markers(withPeers);
    expect(peers.map((renderer) => found.find((m) => m.renderer === renderer)?.element)).toEqual(['rect', 'path', 'rect', 'path']);
    const fills = peers.map((renderer) => new RegExp(`data-renderer="${renderer.replace(/[().]/g, '\\$&')}"[^>]*fill="(#[0-9a-f]{6})"`).exec(withPeers)?.[1]);
    expect(fills[0]).toBe(fills[1]);
    expect(fills[2]).toBe(fills[3]);
    expect(new Set([fills[0], fills[2], '#6b6b6b']).size).toBe(3);
  });

  it('draws the front through exactly the front points, as a staircase', () => {
    const front = paretoFront(points);
    expect(labels(front)).toEqual(['fast', nasty, 'exact']);
    const found = markers(svg);
    const frontMarkers = found.filter((m) => m.front);
    expect(frontMarkers).toHaveLength(3);
    const vertices = frontVertices(svg);
    // M, then H and V for each later point: the V ends land on the points, the H ends are corners.
    expect(vertices).toHaveLength(2 * front.length - 1);
    const at = (v: { x: number; y: number }, m: Marker): boolean => Math.abs(v.x - m.x) < 0.01 && Math.abs(v.y - m.y) < 0.01;
    const onPath = found.filter((m) => vertices.some((v) => at(v, m)));
    expect(onPath).toEqual(frontMarkers);
    // The points in order along the path, left to right and down.
    const stops = vertices.filter((_, i) => i % 2 === 0);
    stops.forEach((v, i) => expect(at(v, frontMarkers.sort((a, b) => a.x - b.x)[i]!)).toBe(true));
    for (let i = 1; i < stops.length; i++) {
      // The corner before each point keeps the previous point's error out to this point's time:
      // the outline of what the front dominates (slower and worse), not of what it leaves out.
      expect(vertices[2 * i - 1]).toEqual({ x: stops[i]!.x, y: stops[i - 1]!.y });
      expect(stops[i]!.x).toBeGreaterThan(stops[i - 1]!.x);
      expect(stops[i]!.y).toBeGreaterThan(stops[i - 1]!.y); // lower error is further down
    }
  });

  it('uses log axes where it says so, with zero errors drawn at a floor', () => {
    // 0.8 to 12 ms is more than 10×.
    expect(textOf(svg, 'x-title')[0]).toBe('median frame time (ms, log scale)');
    expect(textOf(svg, 'y-title')[0]).toBe('mean error (1/255 steps, log scale; 0 drawn at 0.01)');
    expect(svg).toContain('not measured');
    const exact = markers(svg).find((_, i) => points[i]!.label === 'exact')!;
    const floorTick = /<text class="y-tick" x="[^"]*" y="([^"]*)"[^>]*>0 \(0\.01\)<\/text>/.exec(svg);
    expect(floorTick).not.toBeNull();
    expect(Math.abs(Number(floorTick![1]) - 4 - exact.y)).toBeLessThan(0.01);

    const narrow = svgPlot(results([point('a', 2, 1), point('b', 10, 0.5)]), { title: 'narrow' });
    checkXml(narrow);
    expect(textOf(narrow, 'x-title')[0]).toBe('median frame time (ms)');
    expect(textOf(narrow, 'y-title')[0]).toBe('mean error (1/255 steps, log scale)');
    expect(textOf(narrow, 'x-tick')).toEqual(['2', '4', '6', '8', '10']);
    expect(narrow).not.toContain('not measured');
  });

  it('keeps labels of crowded points apart', () => {
    const crowd = [point('one crowded label', 2, 1), point('two crowded label', 2.01, 1.01), point('three crowded label', 2.02, 0.99), point('far', 20, 5)];
    const crowded = svgPlot(results(crowd), { title: 'crowd' });
    checkXml(crowded);
    const boxes = [...crowded.matchAll(/<text class="label" x="([^"]*)" y="([^"]*)"[^>]*>([^<]*)</g)].map((m) => ({
      x: Number(m[1]),
      y: Number(m[2]) - 11 * 1.2 * 0.8,
      width: m[3]!.length * 11 * 0.62,
      height: 11 * 1.2,
    }));
    expect(boxes).toHaveLength(4);
    for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) expect(overlapArea(boxes[i]!, boxes[j]!), `labels ${i} and ${j}`).toBe(0);
  });

  it('filters, and draws an empty plot without failing', () => {
    const filtered = svgPlot(results(points), { title: 't', filter: (p) => p.renderer === 'three.js' });
    expect(markers(filtered)).toHaveLength(1);
    const empty = svgPlot(results([]), { title: 'empty' });
    checkXml(empty);
    expect(markers(empty)).toHaveLength(0);
    expect(empty).toContain('no points');
  });
});

function overlapArea(a: Box, b: Box): number {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

describe('svgLinePlot', () => {
  const svg = svgLinePlot({
    title: 'Lines <test> & more',
    xTitle: 'objects',
    series: [
      { label: 'ghostlight 640×480', renderer: 'ghostlight', points: [{ x: 100, y: 5 }, { x: 20_000, y: 900 }, { x: 1_000, y: 40 }] },
      { label: 'three.js <128>', renderer: 'three.js', dashed: true, points: [{ x: 100, y: 6 }], failed: [20_000] },
    ],
  });

  it('is well-formed XML with the text escaped', () => {
    checkXml(svg);
    expect(svg).toContain('Lines &lt;test&gt; &amp; more');
    expect(svg).toContain('three.js &lt;128&gt;');
  });

  it('draws a marker per point, a line through a series of two or more (left to right), a cross per failure, and a legend', () => {
    const found = markers(svg);
    expect(found.map((m) => m.renderer)).toEqual(['ghostlight', 'ghostlight', 'ghostlight', 'three.js']);
    const lines = [...svg.matchAll(/<path class="line" [^>]*d="([^"]*)"/g)].map((m) => m[1]!);
    expect(lines).toHaveLength(1);
    const xs = [...lines[0]!.matchAll(/[ML]([\d.]+) /g)].map((m) => Number(m[1]));
    expect(xs).toEqual([...xs].sort((a, b) => a - b));
    expect(svg.match(/class="failed"/g)).toHaveLength(1);
    expect(svg).toMatch(/<g class="legend"[\s\S]*ghostlight 640×480[\s\S]*failed \(top edge\)/);
  });

  it('ticks every x measured, on log axes titled as such', () => {
    expect(textOf(svg, 'x-tick')).toEqual(['100', '1,000', '20,000']);
    expect(textOf(svg, 'x-title')).toEqual(['objects (log scale)']);
    expect(textOf(svg, 'y-title')).toEqual(['median frame time (ms, log scale)']);
  });
});

describe('scales', () => {
  it('chooses decades, then 1-2-5, then 1…9 on a log axis', () => {
    expect(logTicks(0.5, 200)).toEqual([1, 10, 100]);
    expect(logTicks(1.5, 30)).toEqual([2, 5, 10, 20]);
    expect(logTicks(0.03, 0.3)).toEqual([0.05, 0.1, 0.2]);
    expect(logTicks(3, 8)).toEqual([3, 4, 5, 6, 7, 8]);
    // Thirteen decades are too many to label: every other one.
    expect(logTicks(1e-3, 1e9)).toEqual([1e-3, 0.1, 10, 1e3, 1e5, 1e7, 1e9]);
    expect(logTicks(0, 10)).toEqual([]);
  });

  it('steps a linear axis by 1, 2 or 5 times a power of ten', () => {
    expect(linearTicks(0, 10)).toEqual([0, 2, 4, 6, 8, 10]);
    expect(linearTicks(0.13, 0.61)).toEqual([0.2, 0.3, 0.4, 0.5, 0.6]);
    expect(linearTicks(3, 3)).toEqual([3]);
  });

  it('goes log on frame time past a 10× range only', () => {
    expect(useLogTime([1, 10])).toBe(false);
    expect(useLogTime([1, 5, 10.5])).toBe(true);
    expect(useLogTime([0, 50])).toBe(false); // log of zero
    expect(useLogTime([])).toBe(false);
  });

  it('puts zero errors a decade below the smallest non-zero one', () => {
    expect(errorFloor([0, 0.34, 2])).toBe(0.01);
    expect(errorFloor([5, 0])).toBe(0.1);
    expect(errorFloor([0])).toBe(0.01);
  });

  it('places a label on the side where it fits', () => {
    const bounds = { x: 0, y: 0, width: 200, height: 100 };
    const [rightEdge] = placeLabels([{ x: 195, y: 50, text: 'label' }], bounds);
    expect(rightEdge!.x + rightEdge!.width).toBeLessThanOrEqual(195);
    const [open, twin] = placeLabels(
      [
        { x: 100, y: 50, text: 'label' },
        { x: 100, y: 50, text: 'label' },
      ],
      bounds,
    );
    expect(overlapArea(open!, twin!)).toBe(0);
  });
});

describe('writeReport', () => {
  let directory = '';
  afterEach(() => {
    if (directory) rmSync(directory, { recursive: true, force: true });
  });

  it('writes the JSON, the markdown and one SVG per size and object count', () => {
    directory = mkdtempSync(join(tmpdir(), 'ghostlight-report-'));
    const big = { width: 1280, height: 720 };
    const data: BenchResults = {
      ...results([
        point('small a', 1, 1),
        point('small b', 2, 0.5),
        point('small three', 3, 0.6, { renderer: 'three.js' }),
        point('big a', 4, 0, { size: big, error: { worst: 0, mean: 0, psnr: Infinity, over2: 0 } }),
        point('big many', 8, 1, { size: big, objects: 40 }),
      ]),
      notes: ['SwiftShader'],
    };
    const out = writeReport(data, join(directory, 'nested'), 'run-1');
    expect(basename(out.json)).toBe('run-1.json');
    expect(basename(out.markdown)).toBe('run-1.md');
    expect(out.svg.map((p) => basename(p))).toEqual(['run-1-640x360-10obj.svg', 'run-1-1280x720-10obj.svg', 'run-1-1280x720-40obj.svg']);
    for (const path of [out.json, out.markdown, ...out.svg]) expect(existsSync(path), path).toBe(true);

    const json = readFileSync(out.json, 'utf8');
    expect(parseResults(json)).toEqual(data);
    // Infinity survives as a string in the file, not as null.
    expect(JSON.parse(json).points[3].error.psnr).toBe('Infinity');

    const md = readFileSync(out.markdown, 'utf8');
    expect(md).toContain('- machine: test machine');
    expect(md).toContain('- SwiftShader');
    const sections = md.split('\n## ').slice(1);
    expect(sections.map((s) => s.split('\n')[0])).toEqual(['640×360, 10 objects', '1280×720, 10 objects', '1280×720, 40 objects']);
    sections.forEach((section, i) => expect(section).toContain(`](${basename(out.svg[i]!)})`));
    expect(parseTable(sections[0]!.slice(sections[0]!.indexOf('| renderer'))).map((r) => r.label)).toEqual(['small a', 'small b', 'small three']);

    for (const path of out.svg) {
      const svg = readFileSync(path, 'utf8');
      checkXml(svg);
    }
    expect(markers(readFileSync(out.svg[0]!, 'utf8'))).toHaveLength(3);
  });

  it('refuses a name that would write outside the directory', () => {
    directory = mkdtempSync(join(tmpdir(), 'ghostlight-report-'));
    expect(() => writeReport(results([]), directory, '../escape')).toThrow(/bad report name/);
    expect(() => writeReport(results([]), directory, '')).toThrow(/bad report name/);
  });
});
