// The input resource: what the player asks for, as named actions, whatever device it came from.
// Device adapters (src/app/keyboard.ts) write into it; game control and the cameras read it.

export type Action = 'forward' | 'back' | 'left' | 'right' | 'up' | 'down' | 'toggleCamera';

export interface Input {
  /** Actions held down now. */
  readonly held: Set<Action>;
  /** Actions that went down since the last frame; cleared at the end of each frame. */
  readonly pressed: Set<Action>;
}

export function createInput(): Input {
  return { held: new Set(), pressed: new Set() };
}

export function pressAction(input: Input, action: Action): void {
  if (!input.held.has(action)) {
    // Moved to the end on a second press in one frame: `pressed` keeps the order of the presses.
    input.pressed.delete(action);
    input.pressed.add(action);
  }
  input.held.add(action);
}

export function releaseAction(input: Input, action: Action): void {
  input.held.delete(action);
}

/** -1, 0 or 1 from a pair of opposite actions. */
export function axis(input: Input, negative: Action, positive: Action): number {
  return (input.held.has(positive) ? 1 : 0) - (input.held.has(negative) ? 1 : 0);
}
