// Which lit program a draw needs, as a typed key (lighting mode, precision, light slots, features)
// mapped to a dense index: the renderer keeps its built programs in an array by that index, and a
// program's name is only a label for messages, never parsed back.

import { MAX_LIGHT_COUNT } from '../lighting/limits.js';
import { FRAGMENT_PRECISIONS, LIGHTING_MODES, type FragmentPrecision, type LightingMode } from './options.js';

/**
 * Which terms of the seed's formula a variant with light slots computes, as bits: the specular
 * term, and the attenuation. A scene without them gets variants without their code (built when the
 * scene loads, sceneFeatures.ts): ".diffuse" for materials of zero specular, ".unattenuated" for
 * lights at attenuation (0, 0, 1), where attFactor is 1. Dropping either is exact there: the term
 * is 0 · (a finite value), or the division by 1.
 */
export const FEATURE_SPECULAR = 1;
export const FEATURE_ATTENUATION = 2;
export const ALL_FEATURES = FEATURE_SPECULAR | FEATURE_ATTENUATION;
/** Feature sets are 0 to ALL_FEATURES. */
export const FEATURE_SETS = ALL_FEATURES + 1;

/**
 * A lit program's part in planar reflections: none (every scene without a reflective material
 * uses only these), drawing the scene mirrored in the plane with everything behind the plane cut
 * away ('mirrored'), or drawing the reflective plane itself, blended with the mirror image
 * ('reflective'). The two mirror roles come with every feature only (ALL_FEATURES): few draws use
 * them, and one program per light count keeps what a reflective scene builds small.
 */
export type MirrorRole = 'none' | 'mirrored' | 'reflective';
export const MIRROR_ROLES: readonly MirrorRole[] = ['none', 'mirrored', 'reflective'];

/**
 * A lit program. The seed's split is one program for any number of lights (looped to the uniform
 * light_count), with every feature; the Gouraud ('vertex') and fully per-fragment ('fragment')
 * modes come one program per number of lights an object evaluates, `slots`, their sum unrolled with
 * constant indices: on SwiftShader a loop with a run-time end, and an array read through a run-time
 * index, cost more.
 */
export interface LitVariant {
  readonly lighting: LightingMode;
  readonly precision: FragmentPrecision;
  /** 0 to MAX_LIGHT_COUNT; the split's is MAX_LIGHT_COUNT (its arrays' size). */
  readonly slots: number;
  /** FEATURE_* bits; the split's is ALL_FEATURES, and so is a mirror role's. */
  readonly features: number;
  readonly mirror: MirrorRole;
}

const SLOT_CHOICES = MAX_LIGHT_COUNT + 1;

/** Whether the lighting mode's programs come one per light count (all but the seed's split). */
export function hasLightSlotVariants(lighting: LightingMode): boolean {
  return lighting !== 'split';
}

/**
 * The variant that draws `slots` lights with `features` in a mode and precision; for the split, its
 * one program whatever the count. Throws for a count or feature set no program has.
 */
export function litVariant(lighting: LightingMode, precision: FragmentPrecision, slots: number = MAX_LIGHT_COUNT, features: number = ALL_FEATURES, mirror: MirrorRole = 'none'): LitVariant {
  if (!LIGHTING_MODES.includes(lighting)) throw new RangeError(`litVariant: lighting is "${String(lighting)}"; expected one of ${LIGHTING_MODES.join(', ')}`);
  if (!FRAGMENT_PRECISIONS.includes(precision)) throw new RangeError(`litVariant: precision is "${String(precision)}"; expected one of ${FRAGMENT_PRECISIONS.join(', ')}`);
  if (!MIRROR_ROLES.includes(mirror)) throw new RangeError(`litVariant: mirror is "${String(mirror)}"; expected one of ${MIRROR_ROLES.join(', ')}`);
  if (!hasLightSlotVariants(lighting)) return { lighting, precision, slots: MAX_LIGHT_COUNT, features: ALL_FEATURES, mirror };
  if (!Number.isInteger(slots) || slots < 0 || slots > MAX_LIGHT_COUNT) {
    throw new RangeError(`litVariant: slots is ${slots}; expected a whole number from 0 to MAX_LIGHT_COUNT (${MAX_LIGHT_COUNT})`);
  }
  if (!Number.isInteger(features) || features < 0 || features > ALL_FEATURES) {
    throw new RangeError(`litVariant: features is ${features}; expected FEATURE_* bits, a whole number from 0 to ${ALL_FEATURES}`);
  }
  if (mirror !== 'none' && features !== ALL_FEATURES) {
    throw new RangeError(`litVariant: a ${mirror} variant has features ${features}; mirror roles come with every feature only (ALL_FEATURES, ${ALL_FEATURES})`);
  }
  return { lighting, precision, slots, features, mirror };
}

/** How many indices litVariantIndex can return (not every one is a variant: the split has one per precision). */
export const LIT_VARIANT_INDICES = LIGHTING_MODES.length * FRAGMENT_PRECISIONS.length * SLOT_CHOICES * FEATURE_SETS * MIRROR_ROLES.length;

/** The variant's place in the renderer's program array: one multiply-add per field, no string built. */
export function litVariantIndex(variant: LitVariant): number {
  const mode = LIGHTING_MODES.indexOf(variant.lighting);
  const precision = FRAGMENT_PRECISIONS.indexOf(variant.precision);
  const base = ((mode * FRAGMENT_PRECISIONS.length + precision) * SLOT_CHOICES + variant.slots) * FEATURE_SETS + variant.features;
  return base * MIRROR_ROLES.length + MIRROR_ROLES.indexOf(variant.mirror);
}

/** Every lit variant the renderer can build, in index order (the shader validation test walks them all). */
export function allLitVariants(): LitVariant[] {
  return LIGHTING_MODES.flatMap((lighting) =>
    FRAGMENT_PRECISIONS.flatMap((precision) =>
      hasLightSlotVariants(lighting)
        ? Array.from({ length: SLOT_CHOICES }, (_, slots) => [
            ...Array.from({ length: FEATURE_SETS }, (_, features) => litVariant(lighting, precision, slots, features)),
            ...MIRROR_ROLES.filter((role) => role !== 'none').map((role) => litVariant(lighting, precision, slots, ALL_FEATURES, role)),
          ]).flat()
        : MIRROR_ROLES.map((role) => litVariant(lighting, precision, MAX_LIGHT_COUNT, ALL_FEATURES, role)),
    ),
  );
}

const BASE_LABELS: Readonly<Record<LightingMode, string>> = { split: 'lit', vertex: 'litPerVertex', fragment: 'litPerFragment' };

/** The program's name in messages and tests: "lit", "litPerFragment.mediump.3.diffuse.unattenuated". */
export function litVariantLabel(variant: LitVariant): string {
  const precision = variant.precision === 'highp' ? '' : `.${variant.precision}`;
  const base = `${BASE_LABELS[variant.lighting]}${precision}`;
  const role = variant.mirror === 'none' ? '' : `.${variant.mirror}`;
  if (!hasLightSlotVariants(variant.lighting)) return `${base}${role}`;
  const diffuse = variant.features & FEATURE_SPECULAR ? '' : '.diffuse';
  const unattenuated = variant.features & FEATURE_ATTENUATION ? '' : '.unattenuated';
  return `${base}.${variant.slots}${diffuse}${unattenuated}${role}`;
}
