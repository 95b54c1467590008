// The speed/accuracy benchmark's report: which option sets are worth having (the Pareto front of
// frame time against error), a markdown table per workload, and an SVG plot of the trade-off.
// Everything but writeReport is a pure function of the results, so the report can be tested
// without a browser and regenerated from a saved JSON file.

import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

export interface ResultPoint {
  /** "ghostlight" or "three.js". */
  renderer: string;
  /** A short label of the option set, e.g. "split · 100% · 8 lights · highp". */
  label: string;
  /** Option values, for the table's columns (any keys; strings or numbers). */
  options: Record<string, string | number | boolean>;
  size: { width: number; height: number };
  objects: number;
  lights: number;
  /** Milliseconds. */
  frameTime: { median: number; worst: number; frames: number };
  /** In 1/255 steps; over2 is a share 0..1 of the pixels more than 2/255 off; null when not measured. */
  error: { worst: number; mean: number; psnr: number; over2: number } | null;
  /**
   * How deep the sphere meshes' facets fall inside the true spheres, as a share of the radius
   * (src/render/sphereMeshError.ts): the surface error the pixel error cannot see. Absent: not known.
   */
  meshError?: number;
  /**
   * The frame against the ray cast of the described scene (e2e/support/rayCastReference.ts), in
   * 1/255 steps: the interior's worst and mean, the silhouette's mean (pixels within 1 px of an
   * edge), and interior pixels showing the wrong surface or background. It sees what the
   * reference of the rasterised points cannot: level of detail, tessellation, interpolation drift.
   * Absent: not measured.
   */
  rayCast?: { worst: number; mean: number; silhouetteMean: number; mismatches: number };
}

export interface BenchResults {
  date: string;
  machine: string;
  points: ResultPoint[];
  notes?: string[];
  /**
   * The mesh error of the scene as the reference draws it: a point whose meshes are coarser than
   * this draws a different surface, so it is kept off the front (see paretoFront).
   */
  referenceMeshError?: number;
}

/** The renderer name of the peer that the ratio column compares against. */
export const PEER = 'three.js';

const defaultError = (p: ResultPoint): number => p.error?.mean ?? Infinity;

/**
 * Errors that differ by less than ERROR_RESOLUTION steps (the table shows the mean to 3 decimals)
 * count as equal: two exact renderings that differ in the fourth decimal of a step are equally
 * exact, and the faster must win, not the one that rounded luckier.
 */
export const ERROR_RESOLUTION = 1e-3;

function comparableError(error: number): number {
  return Number.isFinite(error) ? Math.round(error / ERROR_RESOLUTION) * ERROR_RESOLUTION : error;
}

/**
 * The points that no other point beats on both median frame time and error (at least as good on
 * both, better on one). Points whose error is not a finite number are left out: an unmeasured
 * point would otherwise sit on the front by being fast alone. So are points whose meshError is
 * above `maxMeshError`: a coarser mesh is faster with no pixel error against a reference of its
 * own surface, and would otherwise win by drawing a different scene. Errors are compared at
 * ERROR_RESOLUTION. Identical points are all kept, so two option sets that measure the same both show up as worth having. Sorted by frame
 * time, then error.
 */
export function paretoFront(
  points: readonly ResultPoint[], error: (p: ResultPoint) => number = defaultError, maxMeshError = Infinity,
): ResultPoint[] {
  const measured = points
    .filter((point) => !((point.meshError ?? 0) > maxMeshError))
    .map((point) => ({ point, time: point.frameTime.median, error: comparableError(error(point)) }))
    .filter((m) => Number.isFinite(m.time) && Number.isFinite(m.error));
  const front = measured.filter(
    (p) => !measured.some((q) => q.time <= p.time && q.error <= p.error && (q.time < p.time || q.error < p.error)),
  );
  front.sort((a, b) => a.time - b.time || a.error - b.error);
  return front.map((m) => m.point);
}

/** One row of the flicker case: a renderer under one kind of ghost-light flicker. */
export interface FlickerRow {
  renderer: string;
  /** "GhostSystem" (exactly budget on) or "independent" (periods). */
  flicker: string;
  programLinksAtLoad: number;
  programLinksDuringRun: number;
  median: number;
  worst: number;
  worstOverMedian: number;
  /** How many ghost lights shone, over the run's frames (min–max). */
  ghostsOn: string;
  /** Frames whose mask differs from the one before. */
  switches: number;
  frames: number;
}

// ---------------------------------------------------------------------------------------------
// Markdown

function workloadKey(p: ResultPoint): string {
  return `${p.size.width}x${p.size.height}/${p.objects}/${p.lights}`;
}

/**
 * The peer's median per workload (size, objects, lights). The fastest peer point is taken when
 * there are several, so that a ratio below 1 always means "faster than three.js at its best".
 */
function peerMedians(points: readonly ResultPoint[]): Map<string, number> {
  const medians = new Map<string, number>();
  for (const p of points) {
    if (p.renderer !== PEER || !(p.frameTime.median > 0)) continue;
    const key = workloadKey(p);
    const known = medians.get(key);
    if (known === undefined || p.frameTime.median < known) medians.set(key, p.frameTime.median);
  }
  return medians;
}

function cell(value: string): string {
  // A pipe would end the cell, a newline the row.
  return value.replace(/\\/g, '\\\\').replace(/\|/g, '\\|').replace(/\r?\n/g, ' ');
}

function fixed(value: number, digits: number): string {
  if (Number.isNaN(value)) return 'NaN';
  if (value === Infinity) return '∞';
  if (value === -Infinity) return '-∞';
  return value.toFixed(digits);
}

/**
 * One row per point, in the order given. The ★ marks the Pareto front of the rows shown (after the
 * filter), which is why callers filter to one workload: across sizes, the smaller one would win.
 * The ratio compares with three.js on the same size, objects and lights, looked up among all of
 * the results so that a filter that hides the peer's row still gets its ratio.
 */
export function markdownTable(results: BenchResults, filter?: (p: ResultPoint) => boolean): string {
  const points = filter ? results.points.filter(filter) : results.points.slice();
  const front = new Set(paretoFront(points, defaultError, results.referenceMeshError));
  const peers = peerMedians(results.points);
  const optionKeys: string[] = [];
  for (const p of points) for (const key of Object.keys(p.options)) if (!optionKeys.includes(key)) optionKeys.push(key);

  const header = [
    'renderer',
    'label',
    ...optionKeys,
    'size',
    'objects',
    'lights',
    'median ms',
    'worst ms',
    'worst err',
    'mean err',
    'PSNR dB',
    '>2/255 %',
    'mesh err %',
    'ray-cast worst',
    'ray-cast mean',
    'ray-cast edge mean',
    'ray-cast wrong px',
    'front',
    `× ${PEER}`,
  ];
  const rows = points.map((p) => {
    const e = p.error;
    const peer = peers.get(workloadKey(p));
    return [
      p.renderer,
      p.label,
      ...optionKeys.map((key) => (key in p.options ? String(p.options[key]) : '')),
      `${p.size.width}×${p.size.height}`,
      String(p.objects),
      String(p.lights),
      fixed(p.frameTime.median, 2),
      fixed(p.frameTime.worst, 2),
      e ? fixed(e.worst, 2) : '–',
      e ? fixed(e.mean, 3) : '–',
      e ? fixed(e.psnr, 1) : '–',
      e ? fixed(e.over2 * 100, 2) : '–',
      p.meshError !== undefined ? fixed(p.meshError * 100, 3) : '–',
      p.rayCast ? fixed(p.rayCast.worst, 2) : '–',
      p.rayCast ? fixed(p.rayCast.mean, 3) : '–',
      p.rayCast ? fixed(p.rayCast.silhouetteMean, 3) : '–',
      p.rayCast ? String(p.rayCast.mismatches) : '–',
      front.has(p) ? '★' : '',
      peer !== undefined ? `${fixed(p.frameTime.median / peer, 2)}×` : '–',
    ];
  });
  const line = (cells: string[]): string => `| ${cells.map(cell).join(' | ')} |`;
  const numeric = new Set([
    'objects', 'lights', 'median ms', 'worst ms', 'worst err', 'mean err', 'PSNR dB', '>2/255 %', 'mesh err %',
    'ray-cast worst', 'ray-cast mean', 'ray-cast edge mean', 'ray-cast wrong px', `× ${PEER}`,
  ]);
  const rule = `| ${header.map((h) => (numeric.has(h) ? '---:' : '---')).join(' | ')} |`;
  return [line(header), rule, ...rows.map(line)].join('\n') + '\n';
}

/** The flicker case as a markdown table. */
export function flickerTable(rows: readonly FlickerRow[]): string {
  const lines = [
    `| renderer | flicker | ghosts on | switches | links at load | links during run | median ms | worst ms | worst/median |`,
    `| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |`,
    ...rows.map(
      (r) =>
        `| ${r.renderer} | ${r.flicker} | ${r.ghostsOn} | ${r.switches} | ${r.programLinksAtLoad} | ${r.programLinksDuringRun} | ` +
        `${r.median.toFixed(2)} | ${r.worst.toFixed(2)} | ${r.worstOverMedian.toFixed(2)} |`,
    ),
  ];
  return lines.join('\n') + '\n';
}

// ---------------------------------------------------------------------------------------------
// Scales and ticks

/** The numbers 10^k·m inside [lo, hi], m from `mantissas`, without float noise (0.1·3 ≠ 0.3). */
function logCandidates(lo: number, hi: number, mantissas: readonly number[]): number[] {
  const ticks: number[] = [];
  const eps = 1e-9;
  for (let k = Math.floor(Math.log10(lo)) - 1; k <= Math.ceil(Math.log10(hi)); k++) {
    for (const m of mantissas) {
      const v = Number((m * 10 ** k).toPrecision(12));
      if (v >= lo * (1 - eps) && v <= hi * (1 + eps)) ticks.push(v);
    }
  }
  return ticks;
}

/**
 * Ticks for a log axis over [lo, hi] (both > 0): the decades when at least three fall inside (every
 * other decade, or every third, when there are too many to read), else 1-2-5 in each decade, else
 * 1…9, so that a short range still gets some ticks to read values off.
 */
export function logTicks(lo: number, hi: number): number[] {
  if (!(lo > 0) || !(hi >= lo) || !Number.isFinite(hi)) return [];
  const decades = logCandidates(lo, hi, [1]);
  if (decades.length >= 3) {
    const stride = Math.ceil(decades.length / 8);
    return decades.filter((_, i) => i % stride === 0);
  }
  const oneTwoFive = logCandidates(lo, hi, [1, 2, 5]);
  if (oneTwoFive.length >= 3) return oneTwoFive;
  return logCandidates(lo, hi, [1, 2, 3, 4, 5, 6, 7, 8, 9]);
}

/** About `target` ticks on a linear axis, at steps of 1, 2 or 5 times a power of ten. */
export function linearTicks(lo: number, hi: number, target = 6): number[] {
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || hi < lo) return [];
  if (hi === lo) return [lo];
  const raw = (hi - lo) / target;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = ([1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power);
  const ticks: number[] = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) ticks.push(Number(v.toPrecision(12)));
  return ticks;
}

interface Scale {
  log: boolean;
  lo: number;
  hi: number;
  toPixel(v: number): number;
  ticks: number[];
}

/**
 * Maps values onto [p0, p1], with a little room beyond the extreme points so that their markers
 * are not cut by the axes. A single value (or all equal) gets a range around it.
 */
function makeScale(values: readonly number[], log: boolean, p0: number, p1: number): Scale {
  const finite = values.filter((v) => Number.isFinite(v) && (!log || v > 0));
  let lo: number;
  let hi: number;
  if (finite.length === 0) {
    [lo, hi] = log ? [1, 10] : [0, 1];
  } else {
    const min = Math.min(...finite);
    const max = Math.max(...finite);
    if (log) {
      const span = Math.log10(max) - Math.log10(min);
      const pad = span === 0 ? 0.3 : Math.max(0.05, span * 0.06);
      lo = 10 ** (Math.log10(min) - pad);
      hi = 10 ** (Math.log10(max) + pad);
    } else if (max === min) {
      const pad = max === 0 ? 1 : Math.abs(max) * 0.1;
      [lo, hi] = [min - pad, max + pad];
    } else {
      const pad = (max - min) * 0.06;
      // Frame times are positive: an axis that starts below zero only wastes room.
      lo = min >= 0 ? Math.max(0, min - pad) : min - pad;
      hi = max + pad;
    }
  }
  const t = log ? Math.log10 : (v: number): number => v;
  const [tlo, thi] = [t(lo), t(hi)];
  return {
    log,
    lo,
    hi,
    toPixel: (v) => p0 + ((t(v) - tlo) / (thi - tlo)) * (p1 - p0),
    ticks: log ? logTicks(lo, hi) : linearTicks(lo, hi),
  };
}

/** Whether frame times spanning [min, max] are read better on a log axis (more than 10× apart). */
export function useLogTime(times: readonly number[]): boolean {
  const finite = times.filter((v) => Number.isFinite(v));
  if (finite.length === 0 || finite.some((v) => v <= 0)) return false;
  return Math.max(...finite) / Math.min(...finite) > 10;
}

/**
 * Where zero errors are drawn on the log error axis: a decade below the smallest non-zero error
 * (so zero stays visibly apart from it), rounded to a power of ten so the axis can say "0 drawn
 * at 0.01"; 0.01 steps when nothing is above zero.
 */
export function errorFloor(errors: readonly number[]): number {
  const positive = errors.filter((e) => Number.isFinite(e) && e > 0);
  if (positive.length === 0) return 0.01;
  return 10 ** (Math.floor(Math.log10(Math.min(...positive))) - 1);
}

function formatTick(v: number): string {
  return String(Number(v.toPrecision(3)));
}

// ---------------------------------------------------------------------------------------------
// Labels

export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

export interface LabelRequest {
  /** The marker's centre, in pixels. */
  x: number;
  y: number;
  text: string;
}

function overlap(a: Box, b: Box): number {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

function outside(box: Box, bounds: Box): number {
  const inside = overlap(box, bounds);
  return box.width * box.height - inside;
}

/**
 * Greedy placement: each label, in the order given (callers put the important ones first), takes
 * the first of eight spots around its marker that overlaps no label already placed, no marker, none
 * of the `obstacles` (the front's line) and does not leave the bounds; when every spot collides,
 * the one that collides least, labels weighing most since text on text is unreadable. Text width is
 * estimated from the character count (no font metrics without a browser), generously, so an
 * estimate that is too small does not cause overlaps.
 */
export function placeLabels(
  requests: readonly LabelRequest[],
  bounds: Box,
  fontSize = 11,
  markerRadius = 5,
  obstacles: readonly Box[] = [],
): Box[] {
  const charWidth = fontSize * 0.62;
  const height = fontSize * 1.2;
  const gap = markerRadius + 3;
  const markers: Box[] = requests.map((r) => ({ x: r.x - markerRadius, y: r.y - markerRadius, width: 2 * markerRadius, height: 2 * markerRadius }));
  const placed: Box[] = [];
  return requests.map((r, index) => {
    const width = Math.max(1, r.text.length) * charWidth;
    const candidates: Box[] = [
      { x: r.x + gap, y: r.y - height / 2, width, height }, // right
      { x: r.x - gap - width, y: r.y - height / 2, width, height }, // left
      { x: r.x - width / 2, y: r.y - gap - height, width, height }, // above
      { x: r.x - width / 2, y: r.y + gap, width, height }, // below
      { x: r.x + gap * 0.7, y: r.y - gap * 0.7 - height, width, height }, // upper right
      { x: r.x + gap * 0.7, y: r.y + gap * 0.7, width, height }, // lower right
      { x: r.x - gap * 0.7 - width, y: r.y - gap * 0.7 - height, width, height }, // upper left
      { x: r.x - gap * 0.7 - width, y: r.y + gap * 0.7, width, height }, // lower left
    ];
    let best = candidates[0]!;
    let bestCost = Infinity;
    for (const box of candidates) {
      let cost = outside(box, bounds) * 10;
      for (const other of placed) cost += overlap(box, other) * 4;
      markers.forEach((m, i) => {
        if (i !== index) cost += overlap(box, m) * 2;
      });
      for (const o of obstacles) cost += overlap(box, o);
      if (cost < bestCost) [best, bestCost] = [box, cost];
      if (cost === 0) break;
    }
    placed.push(best);
    return best;
  });
}

// ---------------------------------------------------------------------------------------------
// SVG

/** Text for XML content and attribute values alike. */
export function escapeXml(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&apos;');
}

const px = (v: number): string => String(Number(v.toFixed(2)));

const STYLE: Record<string, { colour: string; shape: 'circle' | 'square' | 'triangle' }> = {
  ghostlight: { colour: '#2f6fd0', shape: 'circle' },
  [PEER]: { colour: '#e07a1f', shape: 'square' },
  // The other peers (bench/pages/peerDriver.ts), each engine a colour, its tuned configuration a triangle.
  'Babylon.js': { colour: '#b8336a', shape: 'square' },
  'Babylon.js (frozen)': { colour: '#b8336a', shape: 'triangle' },
  PlayCanvas: { colour: '#2e9e5b', shape: 'square' },
  'PlayCanvas (clustered)': { colour: '#2e9e5b', shape: 'triangle' },
};
const OTHER_STYLE = { colour: '#6b6b6b', shape: 'triangle' as const };
const styleOf = (renderer: string): { colour: string; shape: 'circle' | 'square' | 'triangle' } => STYLE[renderer] ?? OTHER_STYLE;

/** A marker centred on (x, y); data-x/data-y carry the centre so the front can be checked against it. */
function marker(x: number, y: number, renderer: string, extra: string): string {
  const { colour, shape } = styleOf(renderer);
  const common = `class="marker" data-renderer="${escapeXml(renderer)}" data-x="${px(x)}" data-y="${px(y)}" fill="${colour}" stroke="#ffffff" stroke-width="1"${extra}`;
  const r = 4.5;
  if (shape === 'circle') return `<circle cx="${px(x)}" cy="${px(y)}" r="${r}" ${common}/>`;
  if (shape === 'square') return `<rect x="${px(x - r)}" y="${px(y - r)}" width="${px(2 * r)}" height="${px(2 * r)}" ${common}/>`;
  return `<path d="M${px(x)} ${px(y - r * 1.15)} L${px(x + r)} ${px(y + r * 0.85)} L${px(x - r)} ${px(y + r * 0.85)} Z" ${common}/>`;
}

export interface PlotOptions {
  width?: number;
  height?: number;
  title: string;
  filter?: (p: ResultPoint) => boolean;
}

/** The SVG's opening: the element, its title, a white background and the title text. */
function svgOpening(width: number, height: number, fontSize: number, title: string, titleX: number): string[] {
  return [
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="system-ui, -apple-system, 'Segoe UI', sans-serif" font-size="${fontSize}">`,
    `<title>${escapeXml(title)}</title>`,
    `<rect x="0" y="0" width="${width}" height="${height}" fill="#ffffff"/>`,
    `<text x="${titleX}" y="22" font-size="15" font-weight="bold" fill="#222222">${escapeXml(title)}</text>`,
  ];
}

interface AxisSpec {
  scale: Scale;
  ticks: readonly number[];
  label(tick: number): string;
  title: string;
}

/** Grid lines at the ticks, the plot's frame, the tick labels and both axis titles. */
function svgAxes(plot: Box, x: AxisSpec, y: AxisSpec, height: number): string[] {
  const out: string[] = [];
  out.push(`<g class="axes" stroke="#e3e3e3" stroke-width="1">`);
  for (const t of x.ticks) out.push(`<line x1="${px(x.scale.toPixel(t))}" y1="${plot.y}" x2="${px(x.scale.toPixel(t))}" y2="${plot.y + plot.height}"/>`);
  for (const t of y.ticks) out.push(`<line x1="${plot.x}" y1="${px(y.scale.toPixel(t))}" x2="${plot.x + plot.width}" y2="${px(y.scale.toPixel(t))}"/>`);
  out.push(`</g>`);
  out.push(`<rect x="${plot.x}" y="${plot.y}" width="${plot.width}" height="${plot.height}" fill="none" stroke="#555555" stroke-width="1"/>`);
  out.push(`<g class="ticks" fill="#333333">`);
  for (const t of x.ticks) {
    out.push(`<text class="x-tick" x="${px(x.scale.toPixel(t))}" y="${plot.y + plot.height + 15}" text-anchor="middle">${escapeXml(x.label(t))}</text>`);
  }
  for (const t of y.ticks) {
    out.push(`<text class="y-tick" x="${plot.x - 6}" y="${px(y.scale.toPixel(t) + 4)}" text-anchor="end">${escapeXml(y.label(t))}</text>`);
  }
  out.push(`</g>`);
  out.push(`<text class="x-title" x="${px(plot.x + plot.width / 2)}" y="${height - 12}" text-anchor="middle" fill="#222222">${escapeXml(x.title)}</text>`);
  out.push(
    `<text class="y-title" x="0" y="0" transform="translate(16 ${px(plot.y + plot.height / 2)}) rotate(-90)" text-anchor="middle" fill="#222222">${escapeXml(y.title)}</text>`,
  );
  return out;
}

/**
 * A standalone SVG of frame time (x) against mean error (y). The error axis is always a log scale:
 * the interesting errors run from fractions of a step to tens of steps, and zero errors are drawn
 * at a floor a decade below the smallest non-zero one, which the axis title says. Points without
 * an error get their own strip above the plot, so every point still has a marker. The front is a
 * staircase: from each front point across to the next one's frame time, then down to its error,
 * which outlines the region the front dominates.
 */
export function svgPlot(results: BenchResults, options: PlotOptions): string {
  const width = options.width ?? 860;
  const height = options.height ?? 540;
  const points = options.filter ? results.points.filter(options.filter) : results.points.slice();
  const measured = points.filter((p) => p.error !== null && Number.isFinite(p.error.mean));
  const unmeasured = points.filter((p) => !measured.includes(p));
  const front = paretoFront(points, defaultError, results.referenceMeshError);
  const frontSet = new Set(front);

  const fontSize = 11;
  const strip = unmeasured.length > 0 ? 26 : 0;
  const margin = { left: 84, right: 24, top: 44 + strip, bottom: 52 };
  const plot: Box = { x: margin.left, y: margin.top, width: width - margin.left - margin.right, height: height - margin.top - margin.bottom };

  const times = points.map((p) => p.frameTime.median);
  const xScale = makeScale(times, useLogTime(times), plot.x, plot.x + plot.width);
  const errors = measured.map((p) => p.error!.mean);
  const floor = errorFloor(errors);
  const hasZero = errors.some((e) => e <= 0);
  const shownError = (e: number): number => (e > 0 ? e : floor);
  const yScale = makeScale(errors.map(shownError), true, plot.y + plot.height, plot.y);

  const position = new Map<ResultPoint, { x: number; y: number }>();
  for (const p of measured) position.set(p, { x: xScale.toPixel(p.frameTime.median), y: yScale.toPixel(shownError(p.error!.mean)) });
  const stripY = margin.top - strip / 2 - 2;
  for (const p of unmeasured) position.set(p, { x: xScale.toPixel(p.frameTime.median), y: stripY });

  const out: string[] = svgOpening(width, height, fontSize, options.title, margin.left);
  // Grid and ticks.
  out.push(
    ...svgAxes(
      plot,
      { scale: xScale, ticks: xScale.ticks, label: formatTick, title: `median frame time (ms${xScale.log ? ', log scale' : ''})` },
      {
        scale: yScale,
        ticks: yScale.ticks,
        label: (t) => (hasZero && Math.abs(t - floor) <= floor * 1e-9 ? `0 (${formatTick(t)})` : formatTick(t)),
        title: `mean error (1/255 steps, log scale${hasZero ? `; 0 drawn at ${formatTick(floor)}` : ''})`,
      },
      height,
    ),
  );
  if (strip > 0) {
    out.push(`<text x="${plot.x - 6}" y="${px(stripY + 4)}" text-anchor="end" fill="#777777" font-size="10" font-style="italic">not measured</text>`);
    out.push(`<line x1="${plot.x}" y1="${px(stripY)}" x2="${plot.x + plot.width}" y2="${px(stripY)}" stroke="#cccccc" stroke-dasharray="3 3"/>`);
  }

  // The front, under the markers so that it does not hide them. Its segments are axis-aligned, so
  // thin boxes along them let the label placement keep text off the line.
  const frontSegments: Box[] = [];
  const ringRadius = 8;
  if (front.length > 0) {
    const corners = front.map((p) => position.get(p)!);
    let d = `M${px(corners[0]!.x)} ${px(corners[0]!.y)}`;
    for (let i = 1; i < corners.length; i++) {
      const [from, to] = [corners[i - 1]!, corners[i]!];
      d += ` H${px(to.x)} V${px(to.y)}`;
      frontSegments.push({ x: Math.min(from.x, to.x), y: from.y - 1.5, width: Math.abs(to.x - from.x), height: 3 });
      frontSegments.push({ x: to.x - 1.5, y: Math.min(from.y, to.y), width: 3, height: Math.abs(to.y - from.y) });
    }
    out.push(`<path class="front" d="${d}" fill="none" stroke="#2a9d5b" stroke-width="2" stroke-linejoin="round"/>`);
    for (const c of corners) out.push(`<circle class="front-ring" cx="${px(c.x)}" cy="${px(c.y)}" r="${ringRadius}" fill="none" stroke="#2a9d5b" stroke-width="2"/>`);
  }

  // Front points first, so they get the best label spots; then left to right.
  const order = [...points].sort((a, b) => Number(frontSet.has(b)) - Number(frontSet.has(a)) || a.frameTime.median - b.frameTime.median);
  const labelBounds: Box = { x: plot.x + 2, y: margin.top - strip, width: plot.width + margin.right - 4, height: plot.height + strip };
  const boxes = placeLabels(
    order.map((p) => ({ ...position.get(p)!, text: p.label })),
    labelBounds,
    fontSize,
    ringRadius,
    frontSegments,
  );
  out.push(`<g class="points">`);
  for (const p of points) {
    const at = position.get(p)!;
    out.push(marker(at.x, at.y, p.renderer, frontSet.has(p) ? ' data-front="true"' : ''));
  }
  out.push(`</g>`);
  out.push(`<g class="labels" fill="#222222">`);
  order.forEach((p, i) => {
    const box = boxes[i]!;
    const weight = frontSet.has(p) ? ' font-weight="bold"' : '';
    out.push(`<text class="label" x="${px(box.x)}" y="${px(box.y + box.height * 0.8)}"${weight}>${escapeXml(p.label)}</text>`);
  });
  out.push(`</g>`);

  // Legend, in the title row so that it never covers a point.
  const renderers = [...new Set(points.map((p) => p.renderer))];
  const entries = [...renderers.map((r) => ({ text: r, renderer: r as string | null })), { text: 'Pareto front', renderer: null }];
  const entryWidth = (text: string): number => 24 + text.length * fontSize * 0.62;
  let lx = width - margin.right - entries.reduce((sum, e) => sum + entryWidth(e.text), 0);
  out.push(`<g class="legend" fill="#222222">`);
  for (const e of entries) {
    if (e.renderer !== null) out.push(marker(lx + 6, 18, e.renderer, ' data-legend="true"').replace('class="marker"', 'class="legend-marker"'));
    else out.push(`<line x1="${px(lx)}" y1="18" x2="${px(lx + 14)}" y2="18" stroke="#2a9d5b" stroke-width="2"/>`);
    out.push(`<text x="${px(lx + 18)}" y="22">${escapeXml(e.text)}</text>`);
    lx += entryWidth(e.text);
  }
  out.push(`</g>`);
  if (points.length === 0) {
    out.push(`<text x="${px(plot.x + plot.width / 2)}" y="${px(plot.y + plot.height / 2)}" text-anchor="middle" fill="#777777">no points</text>`);
  }
  out.push(`</svg>`);
  return out.join('\n') + '\n';
}

export interface LineSeries {
  /** The legend's text, e.g. "ghostlight 640×480". */
  label: string;
  /** Picks the colour and marker shape, as in svgPlot ("ghostlight", "three.js"). */
  renderer: string;
  /** Dashed line (to tell a second size of the same renderer apart). */
  dashed?: boolean;
  /** Measured points; x > 0 (the x axis is a log scale). */
  points: { x: number; y: number }[];
  /** x values where the point could not be measured: a cross on the plot's top edge. */
  failed?: number[];
}

export interface LinePlotOptions {
  title: string;
  xTitle: string;
  /** Default "median frame time (ms…)". */
  yTitle?: string;
  series: readonly LineSeries[];
  width?: number;
  height?: number;
}

/**
 * A standalone SVG of lines through measured points: x on a log scale with a tick at every x
 * measured, y (frame time) on a log scale when it spans more than 10×, one line per series in its
 * renderer's colour and marker, dashed where the series asks, and a legend row under the title.
 * A failed point is a cross on the top edge in the series' colour, so it is seen, not left out.
 */
export function svgLinePlot(options: LinePlotOptions): string {
  const width = options.width ?? 860;
  const height = options.height ?? 540;
  const fontSize = 11;
  const margin = { left: 84, right: 24, top: 64, bottom: 52 };
  const plot: Box = { x: margin.left, y: margin.top, width: width - margin.left - margin.right, height: height - margin.top - margin.bottom };
  const xs = options.series.flatMap((s) => [...s.points.map((p) => p.x), ...(s.failed ?? [])]).filter((x) => x > 0);
  const ys = options.series.flatMap((s) => s.points.map((p) => p.y));
  const xScale = makeScale(xs, true, plot.x, plot.x + plot.width);
  const yScale = makeScale(ys, useLogTime(ys), plot.y + plot.height, plot.y);
  const xTicks = [...new Set(xs)].sort((a, b) => a - b);

  const out: string[] = svgOpening(width, height, fontSize, options.title, margin.left);
  out.push(
    ...svgAxes(
      plot,
      { scale: xScale, ticks: xTicks, label: (t) => t.toLocaleString('en-US'), title: `${options.xTitle} (log scale)` },
      { scale: yScale, ticks: yScale.ticks, label: formatTick, title: options.yTitle ?? `median frame time (ms${yScale.log ? ', log scale' : ''})` },
      height,
    ),
  );

  out.push(`<g class="series">`);
  for (const s of options.series) {
    const { colour } = styleOf(s.renderer);
    const dash = s.dashed ? ' stroke-dasharray="6 4"' : '';
    const points = [...s.points].sort((a, b) => a.x - b.x).map((p) => ({ x: xScale.toPixel(p.x), y: yScale.toPixel(p.y) }));
    if (points.length > 1) {
      const d = points.map((p, i) => `${i === 0 ? 'M' : 'L'}${px(p.x)} ${px(p.y)}`).join(' ');
      out.push(`<path class="line" data-series="${escapeXml(s.label)}" d="${d}" fill="none" stroke="${colour}" stroke-width="2"${dash}/>`);
    }
    for (const p of points) out.push(marker(p.x, p.y, s.renderer, ` data-series="${escapeXml(s.label)}"`));
    for (const x of s.failed ?? []) {
      const [cx, cy, r] = [xScale.toPixel(x), plot.y, 5];
      out.push(
        `<path class="failed" data-series="${escapeXml(s.label)}" d="M${px(cx - r)} ${px(cy - r)} L${px(cx + r)} ${px(cy + r)} M${px(cx - r)} ${px(cy + r)} L${px(cx + r)} ${px(cy - r)}" stroke="${colour}" stroke-width="2"/>`,
      );
    }
  }
  out.push(`</g>`);

  // Legend: a row under the title, so it never covers a point.
  const entries: { text: string; series: LineSeries | null }[] = options.series.map((s) => ({ text: s.label, series: s }));
  if (options.series.some((s) => (s.failed ?? []).length > 0)) entries.push({ text: 'failed (top edge)', series: null });
  const entryWidth = (text: string): number => 40 + text.length * fontSize * 0.62;
  let lx = margin.left;
  out.push(`<g class="legend" fill="#222222">`);
  for (const e of entries) {
    if (e.series) {
      const { colour } = styleOf(e.series.renderer);
      const dash = e.series.dashed ? ' stroke-dasharray="6 4"' : '';
      out.push(`<line x1="${px(lx)}" y1="42" x2="${px(lx + 26)}" y2="42" stroke="${colour}" stroke-width="2"${dash}/>`);
      out.push(marker(lx + 13, 42, e.series.renderer, '').replace('class="marker"', 'class="legend-marker"'));
    } else {
      out.push(`<path d="M${px(lx + 8)} 37 L${px(lx + 18)} 47 M${px(lx + 8)} 47 L${px(lx + 18)} 37" stroke="#555555" stroke-width="2"/>`);
    }
    out.push(`<text x="${px(lx + 32)}" y="46">${escapeXml(e.text)}</text>`);
    lx += entryWidth(e.text);
  }
  out.push(`</g>`);
  if (xs.length === 0) {
    out.push(`<text x="${px(plot.x + plot.width / 2)}" y="${px(plot.y + plot.height / 2)}" text-anchor="middle" fill="#777777">no points</text>`);
  }
  out.push(`</svg>`);
  return out.join('\n') + '\n';
}

// ---------------------------------------------------------------------------------------------
// Files

// JSON has no Infinity (a PSNR of identical images) or NaN: they would come back as null.
const NUMERIC_KEYS = new Set(['median', 'worst', 'frames', 'mean', 'psnr', 'over2', 'width', 'height', 'objects', 'lights']);

/** The results as JSON, with non-finite numbers kept as "Infinity", "-Infinity" or "NaN". */
export function stringifyResults(results: BenchResults): string {
  return JSON.stringify(results, (_key, value: unknown) => (typeof value === 'number' && !Number.isFinite(value) ? String(value) : value), 2) + '\n';
}

/** The inverse of stringifyResults; only the numeric fields are revived, so a label "NaN" stays a string. */
export function parseResults(json: string): BenchResults {
  return JSON.parse(json, (key, value: unknown) =>
    NUMERIC_KEYS.has(key) && (value === 'Infinity' || value === '-Infinity' || value === 'NaN') ? Number(value) : value,
  ) as BenchResults;
}

interface Group {
  width: number;
  height: number;
  objects: number;
  points: ResultPoint[];
}

function groups(points: readonly ResultPoint[]): Group[] {
  const byKey = new Map<string, Group>();
  for (const p of points) {
    const key = `${p.size.width}x${p.size.height}/${p.objects}`;
    let group = byKey.get(key);
    if (!group) byKey.set(key, (group = { width: p.size.width, height: p.size.height, objects: p.objects, points: [] }));
    group.points.push(p);
  }
  return [...byKey.values()].sort((a, b) => a.width * a.height - b.width * b.height || a.width - b.width || a.objects - b.objects);
}

/**
 * Writes `${name}.json` (the raw results, readable with parseResults), `${name}.md` (one section and
 * table per size and object count, each with its plot) and one SVG per such group, next to the
 * markdown so the image links are relative and the directory can be moved as a whole.
 */
/** `appendix`: markdown sections that follow the groups' tables (another bench's rows, such as the reflection options). */
export function writeReport(results: BenchResults, directory: string, name: string, appendix: readonly string[] = []): { json: string; markdown: string; svg: string[] } {
  // The name becomes file names: a separator would write outside the directory.
  if (name === '' || /[\\/]/.test(name) || name === '.' || name === '..') throw new Error(`writeReport: bad report name ${JSON.stringify(name)}`);
  mkdirSync(directory, { recursive: true });
  const json = join(directory, `${name}.json`);
  writeFileSync(json, stringifyResults(results));

  const svg: string[] = [];
  const md: string[] = [`# ${name}`, '', `- date: ${results.date}`, `- machine: ${results.machine}`];
  for (const note of results.notes ?? []) md.push(`- ${note}`);
  md.push(
    '',
    'Frame times in ms (median and worst of the frames timed); errors in 1/255 steps against the float64 reference; ' +
      `★ marks the Pareto front of frame time and mean error within each table; × ${PEER} is the median time over three.js's on the same scene.`,
  );
  for (const g of groups(results.points)) {
    const heading = `${g.width}×${g.height}, ${g.objects} objects`;
    const file = `${name}-${g.width}x${g.height}-${g.objects}obj.svg`;
    const inGroup = (p: ResultPoint): boolean => p.size.width === g.width && p.size.height === g.height && p.objects === g.objects;
    const path = join(directory, file);
    writeFileSync(path, svgPlot(results, { title: `${name}: ${heading}`, filter: inGroup }));
    svg.push(path);
    md.push('', `## ${heading}`, '', `![${heading}: frame time against mean error](${encodeURI(file)})`, '', markdownTable(results, inGroup).trimEnd());
  }
  for (const section of appendix) md.push('', section.trimEnd());
  const markdown = join(directory, `${name}.md`);
  writeFileSync(markdown, md.join('\n') + '\n');
  return { json, markdown, svg };
}
