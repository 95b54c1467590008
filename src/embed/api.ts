// The embedding API's types: what a page that embeds Ghostlight passes in and gets back. The
// implementation is mount.ts; the custom element (element.ts) is a thin layer over it.

import type { GhostlightEventMap, GhostlightEventType } from '../app/events';
import type { GameReadout } from '../app/game';
import type { QualityName } from '../settings/quality';

export type { GhostlightEventMap, GhostlightEventType } from '../app/events';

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
  /** Where settings are kept (an object with getItem and setItem); default localStorage, null for nowhere. */
  storage?: Storage | null;
}

/** The state read-out of the deterministic test API. */
export interface GhostlightState extends GameReadout {
  /** World positions (x, z) of the player and the ghosts, in tiles from the maze's centre. */
  playerPosition: { x: number; z: number };
  ghostPositions: { x: number; z: number }[];
  /** Every light of the scene by entity name, and whether it shines now. */
  lights: { name: string; on: boolean }[];
}

export interface GhostlightGame {
  /** Resolves when the levels are loaded and the game is drawn; rejects (and fires `error`) otherwise. */
  readonly ready: Promise<GhostlightGame>;
  /** Null until ready, and after destroy. */
  readonly canvas: HTMLCanvasElement | null;
  readonly destroyed: boolean;
  pause(): void;
  resume(): void;
  restart(): void;
  /** This game's quality preset from now on; the player's saved setting stays as it is. */
  setQuality(quality: QualityName): void;
  setMuted(muted: boolean): void;
  /**
   * Releases every GL object, listener, timer and animation frame; the container is left as it
   * was. A game that failed to start leaves nothing in its container but its error panel (laid out
   * inside the container even when that is not positioned), and destroy() takes that away too; a
   * later mount into the same container that starts replaces a panel left there.
   */
  destroy(): void;
  /** Adds a listener; returns the function that removes it. An unknown type or a listener that is not a function throws a GhostlightInputError. */
  on<K extends GhostlightEventType>(type: K, listener: (detail: GhostlightEventMap[K]) => void): () => void;
  off<K extends GhostlightEventType>(type: K, listener: (detail: GhostlightEventMap[K]) => void): void;

  // The deterministic test API (deterministic: true).
  /** Advances `frames` fixed steps (menus included) and draws each. */
  step(frames?: number): void;
  /** A key press between frames, by KeyboardEvent.code: "ArrowLeft", "KeyW", "Enter", "Escape", "KeyP", ... */
  press(code: string): void;
  /** Holds a key down until release(code). */
  hold(code: string): void;
  release(code: string): void;
  /** The current frame as PNG bytes, read from the GL drawing buffer. */
  capture(): Promise<Uint8Array>;
  state(): GhostlightState;
}
