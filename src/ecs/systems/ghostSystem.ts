// The seed's GhostSystem: distributes the light effect over random ghosts by enabling and disabling
// their Lights. At random intervals it picks up to `budget` ghosts, from the world's seeded
// generator, to shine until the next pick, so the same seed and time step give the same flicker.

import type { GhostlightWorld } from '../world';

export function ghostSystem(world: GhostlightWorld): void {
  const flicker = world.ghostFlicker;
  flicker.countdown -= world.time.delta;
  if (flicker.countdown > 0) return;
  const { random } = world;
  flicker.countdown += random.range(flicker.minInterval, flicker.maxInterval);
  if (flicker.countdown <= 0) flicker.countdown = flicker.minInterval;

  const ghosts = world.queries.ghosts();
  const enabled = world.components.Light.enabled;
  for (const eid of ghosts) enabled[eid] = false;
  // Each pick takes a uniformly random ghost among those still dark, found by walking to it, so
  // no list of candidates is copied or shuffled.
  let remaining = ghosts.length;
  const picks = Math.min(flicker.budget, remaining);
  for (let pick = 0; pick < picks; pick++) {
    let index = random.integer(remaining);
    // Walk to the index-th ghost that is still dark.
    for (const eid of ghosts) {
      if (enabled[eid]) continue;
      if (index-- === 0) {
        enabled[eid] = true;
        break;
      }
    }
    remaining--;
  }
}
