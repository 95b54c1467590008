// The reflection options' rows (bench/reflections.bench.ts) as a report: the table with its Pareto
// front, written to bench/results/reflections.md and appended to the speed/accuracy report, so the
// reflection options sit on the fronts with the other options.

import { existsSync, readFileSync } from 'node:fs';

/** A frame's error against the one-bounce ray cast: off the mirror, on its interior, and what is held apart. */
export interface ReflectionError {
  interior: { worst: number; mean: number };
  mirror: { worst: number; mean: number; pixels: number };
  apart: { label: string; worst: number; pixels: number } | null;
}

export interface ReflectionRow extends ReflectionError {
  workload: string;
  option: string;
  medianMs: number;
  /** Median over rounds of (this option's median frame / "off"'s in the same round), and the range. */
  costOverOff: number;
  costRange: [number, number];
  mirroredDrawCalls: number;
  drawCalls: number;
}

export const REFLECTION_RESULTS = 'bench/results/reflections.json';

export interface ReflectionResults {
  date: string;
  rounds: number;
  framesPerRound: number;
  rows: ReflectionRow[];
}

export function readReflectionRows(path = REFLECTION_RESULTS): ReflectionResults | null {
  return existsSync(path) ? (JSON.parse(readFileSync(path, 'utf8')) as ReflectionResults) : null;
}

/**
 * The rows of one workload that no other beats: none is at most as costly and at most as far off
 * on both the mirror's and the rest's mean error, and better in one. Cost is the per-round ratio
 * to "off", measured side by side, rather than the noisier absolute time.
 */
export function reflectionFront(rows: readonly ReflectionRow[]): Set<ReflectionRow> {
  const axes = (row: ReflectionRow): number[] => [row.costOverOff, row.mirror.mean, row.interior.mean];
  const front = new Set<ReflectionRow>();
  for (const row of rows) {
    const a = axes(row);
    const beaten = rows.some((other) => {
      if (other === row || other.workload !== row.workload) return false;
      const b = axes(other);
      return b.every((value, i) => value <= a[i]!) && b.some((value, i) => value < a[i]!);
    });
    if (!beaten) front.add(row);
  }
  return front;
}

export function reflectionTable(rows: readonly ReflectionRow[]): string {
  const front = reflectionFront(rows);
  return [
    '| workload | option | median ms | cost over off | draw calls (mirrored) | interior worst / mean | mirror worst / mean | reflected pellets worst | front |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |',
    ...rows.map((row) =>
      `| ${row.workload} | ${row.option} | ${row.medianMs.toFixed(1)} | ${row.costOverOff.toFixed(2)} (${row.costRange.map((r) => r.toFixed(2)).join('–')}) | ${row.drawCalls} (${row.mirroredDrawCalls}) | ` +
        `${row.interior.worst} / ${row.interior.mean.toFixed(3)} | ${row.mirror.worst} / ${row.mirror.mean.toFixed(3)} | ${row.apart ? row.apart.worst : '–'} | ${front.has(row) ? '★' : ''} |`),
  ].join('\n');
}

export function reflectionReport(rounds: number, framesPerRound: number, rows: readonly ReflectionRow[]): string {
  return [
    `Written by bench/reflections.bench.ts (${rounds} interleaved rounds of ${framesPerRound} frames per option; medians). The default preset (high) with one reflection option changed, and the medium and low presets as the player meets them. ` +
      'Cost: the median over rounds of the option\'s median frame over "off"\'s in the same round. Error: against the float64 ray cast with one mirror bounce, in 1/255; "mirror" is the mirror\'s interior, "interior" the rest, edges left out. ' +
      'On level 1 the ray cast\'s pellets are exact spheres (the GPU draws 6×8 facets): the mirror\'s worst leaves their reflections out, given apart. A preset drawing at less than full resolution is upscaled bilinearly first, as the browser shows it. ' +
      '★ marks the front within each workload: no other row is as cheap and as close on both the mirror\'s and the rest\'s mean error, and better in one.',
    '',
    reflectionTable(rows),
  ].join('\n');
}
