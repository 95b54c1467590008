// The game's handle as a page sees it, and what its state reads as: types only, over plain data, so
// that the embedding API's declarations carry no engine type (and need none of its packages).

import type { MazeReadout } from '../maze/mazeReadout.js';
import type { QualityName } from '../settings/quality.js';
import type { MenuScreen } from '../ui/gameUi.js';
import type { GhostlightEventMap, GhostlightEventType } from './events.js';

/**
 * What a test or a curious player can read about the game (state(), the deterministic test API):
 * the maze's state (maze/readout.ts) and the screens'.
 */
export interface GhostlightState extends MazeReadout {
  screen: MenuScreen['kind'] | 'playing';
  /** 1-based. */
  level: number;
  levelCount: number;
  soundsPlayed: number;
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
