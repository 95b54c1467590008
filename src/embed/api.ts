// The embedding API's types: what a page that embeds Ghostlight passes in (the options; their
// checks are options.ts) and gets back (the game's handle and events, defined with the game in
// app/). mount.ts checks the options; the custom element (element.ts) is a thin layer over it.

import type { QualityName } from '../settings/quality.js';

export type { GhostlightEventMap, GhostlightEventType } from '../app/events.js';

/**
 * The options of mount(). They are read once, as the object's own properties, and checked before
 * anything starts: a bad one rejects `ready` with a GhostlightInputError naming it and what it
 * takes, whatever was passed (a getter that throws, a Proxy, a cycle, a BigInt, a megabyte string;
 * a message quotes at most a value's first 40 characters). An option inherited from the object's
 * prototype is refused; one on Object.prototype itself (another script's pollution) is never read.
 */
export interface GhostlightMountOptions {
  /**
   * What to play: a bundled level's name ("level1", "level2", "level3": from there on, then the
   * rest of the bundled levels), a URL of a level file (absolute, or relative to the page), or
   * the text of a level itself (anything with a line break). Default: the bundled levels from 1.
   * A URL is at most 2048 characters (MAX_LEVEL_URL_LENGTH); a level's text at most 64 KiB.
   */
  level?: string;
  /** Seed of the game's random generator: a whole number from 0 to 4294967295. */
  seed?: number;
  /** Quality preset; default the player's saved setting, else high. */
  quality?: QualityName;
  /** Sound off; default false (true in deterministic mode). */
  muted?: boolean;
  /** Keyboard, touch and gamepad input; default true. Off, the page drives the game by the API. */
  controls?: boolean;
  /** Cap on the device pixel ratio of the drawing buffer: a number from 0.25 to 8; default 2. */
  maxPixelRatio?: number;
  /** Fixed time step, frames only on step(), input only by press/hold/release when controls are off. */
  deterministic?: boolean;
  /** Seconds per deterministic frame, a number in (0, 1]; default 1/60. */
  fixedStep?: number;
  /**
   * A fixed drawing-buffer size in pixels (before the quality's resolution scale): only width and
   * height, whole numbers from 1 to 8192. The game keeps its own copy.
   */
  size?: { width: number; height: number };
  /** Start playing at once instead of on the title screen; default false. */
  skipTitle?: boolean;
  /**
   * Ghost lights fade in and out instead of switching, and the end-of-fright warning pulses slowly
   * instead of flashing: under three light changes a second (WCAG 2.3.1). Default: on where the
   * browser prefers reduced motion (prefers-reduced-motion: reduce), off otherwise.
   */
  reduceFlashing?: boolean;
  /**
   * Its menus take focus when they open, even when the player is elsewhere on the page; default
   * false: nothing in the game takes focus by itself, and Tab goes through it and out.
   */
  autofocus?: boolean;
  /** The game's accessible name (1 to 200 characters); default a short description of the game and its keys. */
  label?: string;
  /**
   * "lazy": the game is built only when its container comes within 200 px of the viewport, with a
   * still title card (drawn without WebGL) shown until then: no context, no shader and no level
   * fetched before. Default "eager", built at once.
   */
  loading?: 'eager' | 'lazy';
  /** Where settings are kept (an object with getItem and setItem); default localStorage, null for nowhere. */
  storage?: Storage | null;
}

export type { GhostlightGame, GhostlightState } from '../app/gameApi.js';
