// The lit variants' typed key: each variant has its own index in the renderer's program array, and
// a key no program has is refused by name.

import { describe, expect, it } from 'vitest';
import { MAX_LIGHT_COUNT } from '../../src/lighting/limits';
import {
  ALL_FEATURES, allLitVariants, FEATURE_ATTENUATION, FEATURE_SETS, FEATURE_SPECULAR, LIT_VARIANT_INDICES, litVariant, litVariantIndex, litVariantLabel,
} from '../../src/render/litVariant';
import { FRAGMENT_PRECISIONS, LIGHTING_MODES } from '../../src/render/options';

describe('litVariantIndex', () => {
  const variants = allLitVariants();

  it('lists every variant: the split once per precision, the slotted modes per count and feature set', () => {
    // Per count every feature set, and the mirrored and reflective roles with every feature; the split once per role.
    const perSlottedMode = (MAX_LIGHT_COUNT + 1) * (FEATURE_SETS + 2);
    expect(variants.length).toBe(FRAGMENT_PRECISIONS.length * (3 + 2 * perSlottedMode));
    for (const lighting of LIGHTING_MODES) {
      for (const precision of FRAGMENT_PRECISIONS) {
        const found = variants.filter((variant) => variant.lighting === lighting && variant.precision === precision);
        expect(found.length, `${lighting}, ${precision}`).toBe(lighting === 'split' ? 3 : perSlottedMode);
      }
    }
  });

  it('gives each variant its own index inside the array, in list order', () => {
    const indices = variants.map(litVariantIndex);
    expect(new Set(indices).size).toBe(variants.length);
    for (const index of indices) {
      expect(Number.isInteger(index)).toBe(true);
      expect(index).toBeGreaterThanOrEqual(0);
      expect(index).toBeLessThan(LIT_VARIANT_INDICES);
    }
    expect([...indices].sort((a, b) => a - b)).toEqual(indices);
  });

  it('gives each variant its own label, the names messages and the browser tests show', () => {
    expect(new Set(variants.map(litVariantLabel)).size).toBe(variants.length);
    expect(litVariantLabel(litVariant('split', 'highp'))).toBe('lit');
    expect(litVariantLabel(litVariant('split', 'mediump'))).toBe('lit.mediump');
    expect(litVariantLabel(litVariant('fragment', 'highp', 8))).toBe('litPerFragment.8');
    expect(litVariantLabel(litVariant('vertex', 'mediump', 0, FEATURE_ATTENUATION))).toBe('litPerVertex.mediump.0.diffuse');
    expect(litVariantLabel(litVariant('fragment', 'highp', 3, FEATURE_SPECULAR))).toBe('litPerFragment.3.unattenuated');
    expect(litVariantLabel(litVariant('fragment', 'highp', 3, 0))).toBe('litPerFragment.3.diffuse.unattenuated');
    expect(litVariantLabel(litVariant('fragment', 'highp', 3, ALL_FEATURES, 'mirrored'))).toBe('litPerFragment.3.mirrored');
    expect(litVariantLabel(litVariant('split', 'mediump', 0, ALL_FEATURES, 'reflective'))).toBe('lit.mediump.reflective');
  });

  it("folds the split's counts and feature sets into its one program", () => {
    const seed = litVariantIndex(litVariant('split', 'highp'));
    expect(litVariantIndex(litVariant('split', 'highp', 2, 0))).toBe(seed);
    expect(litVariant('split', 'mediump', 0, 0)).toEqual({ lighting: 'split', precision: 'mediump', slots: MAX_LIGHT_COUNT, features: ALL_FEATURES, mirror: 'none' });
  });

  it('refuses a key no program has, saying which field and what would be right', () => {
    expect(() => litVariant('fragment', 'highp', MAX_LIGHT_COUNT + 1)).toThrow('litVariant: slots is 9; expected a whole number from 0 to MAX_LIGHT_COUNT (8)');
    expect(() => litVariant('fragment', 'highp', 1.5)).toThrow('litVariant: slots is 1.5');
    expect(() => litVariant('vertex', 'highp', 2, ALL_FEATURES + 1)).toThrow('litVariant: features is 4; expected FEATURE_* bits, a whole number from 0 to 3');
    expect(() => litVariant('per-pixel' as never, 'highp')).toThrow('litVariant: lighting is "per-pixel"; expected one of vertex, split, fragment');
    expect(() => litVariant('fragment', 'lowp' as never)).toThrow('litVariant: precision is "lowp"; expected one of highp, mediump');
    expect(() => litVariant('fragment', 'highp', 2, 0, 'reflective')).toThrow('litVariant: a reflective variant has features 0; mirror roles come with every feature only (ALL_FEATURES, 3)');
    expect(() => litVariant('fragment', 'highp', 2, ALL_FEATURES, 'shiny' as never)).toThrow('litVariant: mirror is "shiny"; expected one of none, mirrored, reflective');
  });
});
