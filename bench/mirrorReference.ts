// What the mirror-floor benchmarks hold every renderer's frame to: the ray cast of the BenchScene
// with one mirror bounce (e2e/support/rayCastReference.ts, the seed's model in float64), and
// Ghostlight's quality for the comparison row (the mirror at full resolution, every object in it).

import { compareToRayCast, rayCast, rayCastSceneFromDescription, type RayCastComparison, type RayCastImage } from '../e2e/support/rayCastReference';
import { QUALITY_PRESETS, type RenderQuality } from '../src/settings/quality';
import type { BenchSize, PixelFrame } from './pages/threeDriver';
import { toSceneDescription, type BenchScene } from './scenes/benchScene';

/** The floor's r in the mirror benchmarks: the mirror and the lit floor weigh alike. */
export const MIRROR_REFLECTANCE = 0.5;

/** Ghostlight's high preset with its mirror drawn as the peers draw theirs: full size, all objects, no distance limit. */
export function mirrorQuality(): RenderQuality {
  return { ...QUALITY_PRESETS.high, reflection: 'full', reflectedObjects: 'all', reflectionDistance: Infinity };
}

/** The ray cast of the scene as Ghostlight's description spawns it (its light order, its floor). */
export function rayCastOfBenchScene(scene: BenchScene, size: BenchSize): RayCastImage {
  return rayCast(rayCastSceneFromDescription(toSceneDescription(scene), size.width, size.height));
}

export interface MirrorError {
  interior: { worst: number; mean: number; pixels: number };
  mirror: { worst: number; mean: number; pixels: number };
  silhouette: { worst: number; mean: number; pixels: number };
}

export function mirrorError(frame: PixelFrame, reference: RayCastImage): MirrorError {
  const result: RayCastComparison = compareToRayCast(frame, reference);
  const pick = ({ worst, mean, pixels }: RayCastComparison['interior']): MirrorError['interior'] => ({ worst, mean, pixels });
  return { interior: pick(result.interior), mirror: pick(result.mirror), silhouette: pick(result.silhouette) };
}

/** "against the ray cast: interior worst 3, mean 0.41; mirror worst …", in 1/255 steps. */
export function rayCastText(frame: PixelFrame, reference: RayCastImage): string {
  const e = mirrorError(frame, reference);
  const region = (name: string, stats: MirrorError['interior']): string => `${name} worst ${stats.worst}, mean ${stats.mean.toFixed(2)} (${stats.pixels} px)`;
  return `against the ray cast: ${region('interior', e.interior)}; ${region('mirror', e.mirror)}; ${region('edges', e.silhouette)}`;
}
