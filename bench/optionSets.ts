// The option sets the speed/accuracy benchmark measures (bench/speedAccuracy.bench.ts): each a
// full RenderQuality, so that the table and the report say exactly what was drawn. Each varies one
// option away from the seed's set (split lighting, full resolution, all 8 lights, highp, standard
// spheres) for lighting modes that matter, so a row's cost and error belong to that one option;
// the presets are there as the player meets them.

import { QUALITY_DEFAULTS, QUALITY_NAMES, QUALITY_PRESETS, type RenderQuality } from '../src/settings/quality';

export interface OptionSet {
  label: string;
  quality: RenderQuality;
}

const seed: RenderQuality = { ...QUALITY_PRESETS.high };

function variant(label: string, change: Partial<RenderQuality>): OptionSet {
  return { label, quality: { ...seed, ...QUALITY_DEFAULTS, ...change } };
}

const split = { lighting: 'split' } as const;
const fragment = { lighting: 'fragment' } as const;
const vertex = { lighting: 'vertex' } as const;

// The seed's own set first: the standard-tessellation reference is taken there, before any other.
export const OPTION_SETS: readonly OptionSet[] = [
  variant('split 100% b8', split),
  variant('fragment 100% b8', fragment),
  variant('vertex 100% b8', vertex),
  variant('split 75%', { ...split, resolutionScale: 0.75 }),
  variant('split 50%', { ...split, resolutionScale: 0.5 }),
  variant('fragment 75%', { ...fragment, resolutionScale: 0.75 }),
  variant('fragment 50%', { ...fragment, resolutionScale: 0.5 }),
  variant('vertex 50%', { ...vertex, resolutionScale: 0.5 }),
  variant('split b4', { ...split, lightBudget: 4 }),
  variant('split b2', { ...split, lightBudget: 2 }),
  variant('fragment b4', { ...fragment, lightBudget: 4 }),
  variant('split cut 0.02', { ...split, lightCutoff: 0.02 }),
  variant('fragment cut 0.02', { ...fragment, lightCutoff: 0.02 }),
  variant('split mediump', { ...split, precision: 'mediump' }),
  variant('fragment mediump', { ...fragment, precision: 'mediump' }),
  variant('split coarse', { ...split, tessellation: 'coarse' }),
  variant('fragment coarse', { ...fragment, tessellation: 'coarse' }),
  variant('split fine', { ...split, tessellation: 'fine' }),
  // Every sphere at its own mesh, the triangles the peers draw: level of detail's cost in error.
  variant('fragment lod 0', { ...fragment, lodPixelError: 0 }),
  // "high" is the same quality as "split 100% b8": measured twice, the pair shows the run's noise.
  ...QUALITY_NAMES.map((name): OptionSet => ({ label: name, quality: { ...QUALITY_PRESETS[name] } })),
];

const FEW_LABELS = ['split 100% b8', 'fragment 100% b8', 'fragment 75%', 'vertex 50%', 'fragment lod 0', ...QUALITY_NAMES];

/** What is measured at 5,000 objects, where every set would take too long on SwiftShader. */
export const FEW_OPTION_SETS: readonly OptionSet[] = OPTION_SETS.filter((set) => FEW_LABELS.includes(set.label));

/** The columns of the report's table: every field, so that no row hides a setting. */
export function optionColumns(quality: RenderQuality): Record<string, string | number> {
  return {
    lighting: quality.lighting,
    scale: `${Math.round(quality.resolutionScale * 100)}%`,
    budget: quality.lightBudget,
    cutoff: quality.lightCutoff,
    precision: quality.precision,
    tessellation: quality.tessellation,
    lod: quality.lodPixelError,
  };
}
