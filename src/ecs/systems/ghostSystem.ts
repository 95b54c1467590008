// The seed's GhostSystem: distributes the light effect over random ghosts by enabling and disabling
// their Lights. At random intervals it picks up to `budget` ghosts, from the world's seeded
// generator, to shine until the next pick, so the same seed and time step give the same flicker.

import type { GhostlightWorld } from '../world.js';

/**
 * Reduced flashing (WCAG 2.3.1, under three flashes a second): a light fades over FADE_SECONDS
 * instead of switching, and picks come at least REDUCED_MIN_INTERVAL apart, so a light changes at
 * most 1.25 times a second. The seed's switching is the default.
 */
export const FADE_SECONDS = 0.5;
export const REDUCED_MIN_INTERVAL = 0.8;

/** Turns reduced flashing on or off between frames; the lights go on from where they are, without a jump. */
export function setReducedFlashing(world: GhostlightWorld, reduced: boolean): void {
  const flicker = world.ghostFlicker;
  if (flicker.reduced === reduced) return;
  flicker.reduced = reduced;
  const enabled = world.components.Light.enabled;
  for (const eid of world.queries.ghosts()) {
    if (reduced) {
      flicker.lit[eid] = enabled[eid] === true;
      flicker.level[eid] = enabled[eid] ? 1 : 0;
    } else {
      enabled[eid] = flicker.lit[eid] === true;
    }
  }
}

export function ghostSystem(world: GhostlightWorld): void {
  const flicker = world.ghostFlicker;
  flicker.countdown -= world.time.delta;
  if (flicker.countdown <= 0) redistribute(world);
  if (flicker.reduced) fade(world);
}

/** Reduced: each ghost's level one frame nearer to whether it is lit; it shines while above 0. */
function fade(world: GhostlightWorld): void {
  const { level, lit } = world.ghostFlicker;
  const step = world.time.delta / FADE_SECONDS;
  const ghosts = world.queries.ghosts();
  const enabled = world.components.Light.enabled;
  for (let i = 0; i < ghosts.length; i++) {
    const eid = ghosts[i]!;
    const now = level[eid] ?? 0;
    level[eid] = lit[eid] ? Math.min(1, now + step) : Math.max(0, now - step);
    enabled[eid] = level[eid]! > 0;
  }
}

function redistribute(world: GhostlightWorld): void {
  const flicker = world.ghostFlicker;
  const { random } = world;
  // random.range's sum written out: its arguments and result would be boxed on the heap (this
  // call is too rare for V8 to inline), while next() takes nothing.
  flicker.countdown += flicker.minInterval + (flicker.maxInterval - flicker.minInterval) * random.next();
  if (flicker.countdown <= 0) flicker.countdown = flicker.minInterval;
  if (flicker.reduced && flicker.countdown < REDUCED_MIN_INTERVAL) flicker.countdown = REDUCED_MIN_INTERVAL;

  const ghosts = world.queries.ghosts();
  // Reduced: the pick says which ghosts to fade in (fade() moves the lights); else it switches them.
  const enabled = flicker.reduced ? flicker.lit : world.components.Light.enabled;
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
