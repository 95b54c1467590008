// What a game tells the page that runs it: each event, with what it carries. The game fires them
// (game.ts); the embedding API (embed/) hands them to the page's listeners and the element's DOM events.

/** Events an embedded game fires, with what each carries. */
export interface GhostlightEventMap {
  /** The score changed (a pellet, an orb, a ghost eaten). */
  score: { score: number; points: number };
  /** The player touched a ghost. */
  'life-lost': { lives: number };
  /** Every pellet of a level was eaten; `level` is 1-based. */
  'level-complete': { level: number; levelName: string; score: number };
  'game-over': { score: number; level: number };
  /** The browser took the WebGL context away; the game waits, paused, with its state kept. */
  'context-lost': Record<string, never>;
  /** The context is back and every GL resource rebuilt; the game shows its pause screen. */
  'context-restored': Record<string, never>;
  /**
   * A value went bad while the game ran (NaN, Infinity, out of its limits): that one entity is no
   * longer drawn, lit or simulated, and the game goes on. Once per entity; a console warning too.
   */
  'entity-isolated': { name: string; component: string; field: string; frame: number; message: string };
  /** The levels are loaded and the first frame is drawn: `ready` resolves with this. */
  ready: Record<string, never>;
  /**
   * The game came into view or left it: its element scrolled into or out of the viewport, or its
   * tab shown or hidden. Unseen, it draws nothing and runs no loop, and a game being played pauses.
   */
  visibility: { visible: boolean };
  /** Mounting failed (bad options, a bad level) or a frame failed; the host page goes on. */
  error: { error: Error; message: string };
}

export type GhostlightEventType = keyof GhostlightEventMap;

/**
 * Every event a game fires: for on() and off() to refuse a misspelt one, and for the element to
 * re-dispatch. `satisfies` plus the check below keep it complete as events are added to the API.
 */
export const EVENT_TYPES = [
  'score', 'life-lost', 'level-complete', 'game-over', 'context-lost', 'context-restored', 'entity-isolated', 'ready', 'visibility', 'error',
] as const satisfies readonly GhostlightEventType[];
type MissingEvents = Exclude<GhostlightEventType, (typeof EVENT_TYPES)[number]>;
const everyEventListed: MissingEvents extends never ? true : never = true;
void everyEventListed;
