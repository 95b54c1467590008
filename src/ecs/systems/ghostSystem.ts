// The seed's GhostSystem: distributes the light effect over random ghosts by enabling and disabling
// their Lights. At random intervals it picks up to `budget` ghosts, from the world's seeded
// generator, to shine until the next pick, so the same seed and time step give the same flicker.

import type { GhostlightWorld } from '../world.js';

export function ghostSystem(world: GhostlightWorld): void {
  const flicker = world.ghostFlicker;
  flicker.countdown -= world.time.delta;
  if (flicker.countdown > 0) return;
  const { random } = world;
  // random.range's sum written out: its arguments and result would be boxed on the heap (this
  // call is too rare for V8 to inline), while next() takes nothing.
  flicker.countdown += flicker.minInterval + (flicker.maxInterval - flicker.minInterval) * random.next();
  if (flicker.countdown <= 0) flicker.countdown = flicker.minInterval;

  const ghosts = world.queries.ghosts();
  const enabled = world.components.Light.enabled;
  for (let i = 0; i < ghosts.length; i++) enabled[ghosts[i]!] = false;
  // Each pick takes a uniformly random ghost among those still dark, found by walking to it, so
  // no list of candidates is copied or shuffled.
  let remaining = ghosts.length;
  const picks = Math.min(flicker.budget, remaining);
  for (let pick = 0; pick < picks; pick++) {
    let index = random.integer(remaining);
    // Walk to the index-th ghost that is still dark.
    for (let i = 0; i < ghosts.length; i++) {
      const eid = ghosts[i]!;
      if (enabled[eid]) continue;
      if (index-- === 0) {
        enabled[eid] = true;
        break;
      }
    }
    remaining--;
  }
}
