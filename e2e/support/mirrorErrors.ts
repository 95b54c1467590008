// A mirror's error against the ray cast, by what it shows: a comparison's mirror interior split by
// the entity the reflected ray hits, so that one kind of object (a pellet's coarse facets) can be
// reported apart from the rest.

import { toDisplayByte } from '../../src/lighting/model';
import type { PixelReadback } from '../../src/testing/instruments';
import type { RayCastImage } from './rayCastReference';

/** The mirror's interior pixels grouped by what they show (the ray cast's reflected entity, named by `group`): count and worst channel error. */
export function mirrorErrorByReflected(frame: PixelReadback, image: RayCastImage, mask: Uint8Array, group: (entity: number) => string): Map<string, { pixels: number; worst: number }> {
  const groups = new Map<string, { pixels: number; worst: number }>();
  for (let pixel = 0; pixel < frame.width * frame.height; pixel++) {
    if (!image.mirror[pixel] || mask[pixel]) continue;
    let worst = 0;
    for (let channel = 0; channel < 3; channel++) worst = Math.max(worst, Math.abs(frame.rgba[pixel * 4 + channel]! - toDisplayByte(image.rgb[pixel * 3 + channel]!)));
    const name = group(image.reflectedEntity[pixel]!);
    const entry = groups.get(name) ?? { pixels: 0, worst: 0 };
    entry.pixels++;
    entry.worst = Math.max(entry.worst, worst);
    groups.set(name, entry);
  }
  return groups;
}

